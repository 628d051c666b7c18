//! Why a command could not be done, and the exit code it ends with.

use std::path::PathBuf;

use super::batch::BatchError;
use super::bench::BenchError;
use super::compare::CompareError;
use super::overrides::OverrideError;
use super::summary::SummaryError;
use super::sweep::SweepError;
use crate::judge::export::mjcf::ExportError;
use crate::judge::families::ShapeError;
use crate::judge::result_file::ResultFileError;
use crate::model::robot::RobotError;
use crate::model::scene::SceneError;
use crate::plan::pipeline::PlanError;
use crate::plan::setup::SetupError;

/// Why a run could not be made; [`Error::exit_code`] tells the command line how to end.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error(transparent)]
    Setup(#[from] SetupError),
    #[error(transparent)]
    Override(#[from] OverrideError),
    #[error(transparent)]
    Robot(#[from] RobotError),
    #[error(transparent)]
    ResultFile(#[from] ResultFileError),
    #[error(transparent)]
    Export(#[from] ExportError),
    #[error(transparent)]
    Batch(#[from] BatchError),
    #[error(transparent)]
    Summary(#[from] SummaryError),
    #[error(transparent)]
    Sweep(#[from] SweepError),
    #[error(transparent)]
    Bench(#[from] Box<BenchError>),
    #[error(transparent)]
    Plan(#[from] PlanError),
    #[error(transparent)]
    Shape(#[from] ShapeError),
    #[error(transparent)]
    Compare(#[from] CompareError),
    #[error("cannot write {}: {source}; check that the folder exists and is writable", path.display())]
    Output {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
}

/// Exit codes of the command line.
pub mod exit {
    /// The plan converged or reached its iteration limit; the result is written.
    pub const SUCCESS: u8 = 0;
    /// An output file could not be written.
    pub const OUTPUT: u8 = 1;
    /// Bad input: a command-line value, the scene, a URDF or a mesh, or an initial pose in
    /// collision. Nothing was planned.
    pub const BAD_INPUT: u8 = 2;
    /// The plan failed (the result is written with `"status": "failed"`); for `batch`: some
    /// scene failed (bad input or a failed plan), the others were planned.
    pub const PLAN_FAILED: u8 = 3;
    /// Interrupted by Ctrl-C (the result is written with `"status": "interrupted"`).
    pub const INTERRUPTED: u8 = 130;
}

impl Error {
    /// The exit code for this error ([`exit`]).
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Output { .. }
            | Error::Export(ExportError::Io { .. })
            | Error::Summary(SummaryError::Read { .. })
            | Error::Sweep(SweepError::Write { .. } | SweepError::Figures(_)) => exit::OUTPUT,
            _ => exit::BAD_INPUT,
        }
    }
}
