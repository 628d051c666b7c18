//! grasp-viz: power-grasp planning as an infinite program under complementary constraints
//! (Pan et al., "Planning of Power Grasps Using Infinite Program Under Complementary
//! Constraints"; equation numbers in the docs refer to that paper).
//!
//! Data flows one way: [`scene`] -> [`robot`] + [`mesh`] samples ([`setup`]) -> planner.

pub mod anneal;
pub mod approach;
pub mod barrier;
pub mod batch;
pub mod bench;
pub mod cli;
pub mod closing;
pub mod collision;
pub mod continuation;
pub mod export;
pub mod kernel;
pub mod kinematics;
pub mod mesh;
pub mod metrics;
pub mod pipeline;
pub mod planner;
pub mod problem;
pub mod quality;
pub mod refine;
pub mod report;
pub mod rng;
pub mod robot;
pub mod scene;
pub mod selection;
pub mod setup;
pub mod sqp;
pub mod summary;
pub mod sweep;
pub mod viz;
pub mod wrench;
