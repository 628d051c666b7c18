//! The integration tests, as one test binary: one link step instead of one per file, so the
//! README's test command builds quickly after the main build. Each module tests one part of
//! the crate through its public interface.

mod common;

mod allowed;
mod approach;
mod barrier;
mod baselines;
mod batch;
mod bench;
mod budgets;
mod bundled;
mod closing;
mod collision;
mod compare;
mod evaluation;
mod families;
mod kernel;
mod layout;
mod mesh;
mod mjcf;
mod mutation;
mod objects;
mod placement;
mod planner;
mod quality;
mod refine;
mod robot_fixtures;
mod robot_urdf;
mod scene;
mod screen;
mod selection;
mod shadow;
mod sqp;
mod steer;
mod sweep_plot;
mod viz;
mod wrench;
