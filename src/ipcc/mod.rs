//! The paper's method: the sampled wrench directions and the friction-cone support g_d
//! ([`wrench`], Eq. 1, 5), the kernel sums ([`kernel`], Sec. V) and the kernel-integral quality
//! G_d with its Jacobian ([`quality`], Eq. 6), the collision barriers and separating planes
//! ([`barrier`], Eq. 7, Sec. IV-A), the NLP they make ([`problem`], Eq. 9), the line-search
//! SQP ([`sqp`], Eq. 15-17) and the alpha continuation ([`continuation`]).

pub mod barrier;
pub mod continuation;
pub mod kernel;
pub mod problem;
pub mod quality;
pub mod sqp;
pub mod wrench;
