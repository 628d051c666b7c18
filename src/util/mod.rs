//! Small helpers every stage uses: seeded random streams ([`rng`]) and whole-file writes
//! ([`atomic_write`]).

pub mod atomic_write;
pub mod rng;
