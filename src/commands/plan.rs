//! `grasp-viz plan SCENE`: plan a grasp with a progress line per iteration and write the result
//! file; what the default command shares with it (loading, the progress line, the summary).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use super::output::{check_writable, default_output, write_report};
use super::{catch_interrupts, exit, load, Error, Overrides, INTERRUPTED};
use crate::baselines;
use crate::plan::iterate::Iterate;
use crate::plan::observer::{Observer, Sink};
use crate::plan::report::PlanReport;
use crate::plan::setup::Setup;

/// Plan a grasp for a scene and write the result file (JSON).
#[derive(clap::Args, Debug)]
pub struct PlanArgs {
    /// The scene file.
    pub scene: PathBuf,
    /// Where to write the result (default: `results/<scene name>.result.json`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
}

/// Plans the scene on rayon's pool with the progress line, then writes the result.
pub fn run(args: PlanArgs) -> Result<u8, Error> {
    let (setup, out) = load_for_planning(&args.scene, args.out, &args.overrides)?;
    let report = baselines::plan_on_the_pool(&setup, &INTERRUPTED, &mut progress_line())?;
    finish_plan(&setup, &report, &out)
}

/// The terminal progress line: rewritten in place on a terminal, one line per 10 iterations
/// otherwise (logs).
pub(super) fn progress_line() -> impl Observer {
    let tty = std::io::stderr().is_terminal();
    Sink::sqp(move |it: &Iterate| {
        let line = it.summary();
        if tty {
            eprint!("\r{line}");
        } else if it.iteration.is_multiple_of(10) {
            eprintln!("{line}");
        }
        for note in &it.notes {
            if tty {
                eprintln!();
            }
            eprintln!("  {note}");
        }
    })
}

/// Loads a scene with the command-line overrides, checks that the result can be written,
/// and installs the Ctrl-C handler.
pub(super) fn load_for_planning(
    scene: &Path,
    out: Option<PathBuf>,
    overrides: &Overrides,
) -> Result<(Setup, PathBuf), Error> {
    let setup = load(scene, overrides, 1)?;
    let out = match out {
        Some(path) => path,
        None => default_output(&setup.scene.name, ".result.json")?,
    };
    check_writable(&out)?;
    catch_interrupts();
    Ok((setup, out))
}

/// Writes the result file, prints the one-line summary and returns the exit code of the status.
pub(super) fn finish_plan(setup: &Setup, report: &PlanReport, out: &Path) -> Result<u8, Error> {
    write_report(report, out)?;
    eprintln!();
    println!(
        "{}: {} after {} iterations, Q_inf {:.4e} -> {:.4e}; result in {}",
        setup.scene.name,
        report.status,
        report.iterations,
        report.q_inf.initial,
        report.q_inf.final_,
        out.display()
    );
    if let Some(why) = &report.failure {
        eprintln!("the plan failed: {why}");
    }
    Ok(match report.status.as_str() {
        "failed" => exit::PLAN_FAILED,
        "interrupted" => exit::INTERRUPTED,
        _ => exit::SUCCESS,
    })
}
