//! grasp-viz: power-grasp planning as an infinite program under complementary constraints
//! (Pan et al., "Planning of Power Grasps Using Infinite Program Under Complementary
//! Constraints"; equation numbers in the docs refer to that paper).
//!
//! One folder per stage of the pipeline, in the order data flows through them; each uses only
//! the folders listed before it (the suite's `layout` test checks it):
//! - [`util`]: seeded random streams and whole-file writes, used by every stage;
//! - [`model`]: what is planned on: the scene file, meshes and their samples, the robot from
//!   its URDF, forward kinematics and its Jacobians, exact collision queries;
//! - [`ipcc`]: the paper's method: wrench directions, the kernel sums, G_d and its Jacobian,
//!   the barriers, the problem, the SQP and the alpha continuation;
//! - [`judge`]: the verdict on a grasp, independent of the optimiser: contacts on the exact
//!   mesh, Q1, the hold test, and the MuJoCo export that a simulation judges;
//! - [`plan`]: from a scene to a chosen grasp: setup, approaches, the planner driver, closing,
//!   stage selection, refinement, the pipeline and the result file;
//! - [`baselines`]: the other planners over the same pipeline (closeness, annealing);
//! - [`viz`]: the Rerun recording of a plan, the only code that knows `rerun`;
//! - [`commands`]: the command line, one file per command.

pub mod baselines;
pub mod commands;
pub mod ipcc;
pub mod judge;
pub mod model;
pub mod plan;
pub mod util;
pub mod viz;
