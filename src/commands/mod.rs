//! The command line, one file per command: parsing flags and printing; the work is the
//! library's ([`crate::plan::pipeline`] and what it uses). Every error is typed ([`Error`])
//! and ends the program with the exit code of [`exit`].

pub mod batch;
pub mod bench;
pub mod compare;
mod error;
pub mod evaluate;
pub mod export;
pub mod families;
pub mod inspect;
pub mod new_scene;
pub mod output;
mod overrides;
pub mod plan;
pub mod steer;
pub mod summary;
pub mod sweep;
pub mod watch;

use clap::{Parser, Subcommand};

use crate::plan::control::Control;
pub use error::{exit, Error};
pub use overrides::{load, positive_flag, OverrideError, Overrides};

#[derive(Parser, Debug)]
#[command(
    name = "grasp-viz",
    version,
    about = "Power-grasp planner (IPCC) and visual debugger",
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// `grasp-viz SCENE`: plan the scene and watch it in the Rerun viewer.
    #[command(flatten)]
    pub watch: watch::WatchArgs,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Plan a grasp for a scene and write the result file (JSON).
    Plan(plan::PlanArgs),
    /// Judge a grasp by what keeps the object in the hand: contacts on the exact mesh, the
    /// Ferrari-Canny Q1 and the static hold test under gravity along six directions, for any
    /// result file (the planner's, or one written by hand with a base pose and joint values).
    Evaluate(evaluate::EvaluateArgs),
    /// Export a grasp for a physics simulator.
    #[command(subcommand)]
    Export(export::Export),
    /// Plan many scenes, several at once, into one folder: a result file per scene and
    /// `summary.csv` and `summary.md`. A failing scene is reported and the rest go on; scenes
    /// whose result is already there are skipped (resume) unless `--force`.
    Batch(batch::BatchArgs),
    /// Plan one scene over a grid of initial kernel widths and sample radii: a batch of runs
    /// named `<scene>-alpha<A>-r<R>`, the summary, and SVG plots of Q_inf, Q1, iterations and
    /// time against alpha and against the relative density.
    Sweep(sweep::SweepArgs),
    /// Merge the results in one or more folders (e.g. a batch's shards) into one summary.
    Summarize(summary::SummarizeArgs),
    /// Benchmarks of the kernel methods at relative densities k (r = 0.01 / k m).
    #[command(subcommand)]
    Bench(bench::Bench),
    /// Load a scene (or a bare URDF) and print the robot and the object as the planner sees them.
    Inspect(inspect::InspectArgs),
    /// Write a complete scene for any hand (URDF) and object (mesh): the hand placed
    /// automatically, palm toward the object, and the sampling radius from its fingers.
    NewScene(new_scene::NewSceneArgs),
    /// Two result files side by side: the set-up (scene, method, parameters, kernel, robot)
    /// first, then the figures, every field that differs marked with `≠`.
    Compare(compare::CompareArgs),
    /// Generate the benchmark of object families (meshes, a scene per hand and object, split
    /// into tuning and validation) for objects no setting was tuned on.
    Families(families::FamiliesArgs),
}

/// The requests to the running plan: Ctrl-C stops it at the end of the current iteration,
/// and the default command's `--watch` steers it from standard input.
static INTERRUPTED: Control = Control::new();

/// Installs the Ctrl-C handler that sets [`INTERRUPTED`]. A handler that cannot be installed
/// (a second run in one process) leaves the default.
fn catch_interrupts() {
    let _ = ctrlc::set_handler(|| INTERRUPTED.stop());
}

/// Runs a command and returns the exit code ([`exit`]); the error is a message for the user.
pub fn run(cli: Cli) -> Result<u8, Error> {
    let Some(command) = cli.command else {
        return watch::run(cli.watch);
    };
    match command {
        Command::Plan(args) => plan::run(args),
        Command::Evaluate(args) => evaluate::run(args),
        Command::Export(export) => export::run(export),
        Command::Batch(args) => batch::run(args),
        Command::Sweep(args) => sweep::run(args),
        Command::Summarize(args) => summary::run(args),
        Command::Bench(bench) => bench::run(bench),
        Command::Inspect(args) => inspect::run(args),
        Command::NewScene(args) => new_scene::run(args),
        Command::Families(args) => families::run(args),
        Command::Compare(args) => compare::run(args),
    }
}
