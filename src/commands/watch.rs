//! `grasp-viz SCENE`: the plan streamed to the Rerun viewer or recorded, then the result file;
//! steered from standard input ([`super::steer`]) and, with `--watch`, planned again whenever
//! the scene, its mesh or its URDF is saved.

use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use super::compare;
use super::output::default_output;
use super::plan::{finish_plan, load_for_planning, progress_line};
use super::steer::{Steering, HELP};
use super::{exit, Error, Overrides, INTERRUPTED};
use crate::baselines;
use crate::model::scene::Scene;
use crate::plan::iterate::Iterate;
use crate::plan::observer::{Observer, Sink};
use crate::plan::report::PlanReport;
use crate::viz;

/// The default command: plan with the viewer.
#[derive(clap::Args, Debug)]
pub struct WatchArgs {
    /// The scene file.
    #[arg(required = true)]
    pub scene: Option<PathBuf>,
    /// Start a viewer (`rerun` on PATH) and stream to it.
    #[arg(long)]
    pub spawn: bool,
    /// Stream to a running viewer (default address rerun+http://127.0.0.1:9876/proxy).
    #[arg(long, num_args = 0..=1, default_missing_value = viz::DEFAULT_CONNECT_URL, value_name = "URL")]
    pub connect: Option<String>,
    /// Record to an .rrd file.
    #[arg(long, value_name = "FILE.rrd")]
    pub save: Option<PathBuf>,
    /// Where to write the result (default: `results/<scene name>.result.json`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// After a run, wait, and plan again whenever the scene file, its mesh or its URDF is
    /// saved (or on `r`). Run K's result and recording get `-run<K>` before their extension
    /// (`results/mug-run2.result.json`, `F-run2.rrd`); each run is a recording of its own in
    /// the viewer, named `<scene> run <K>`. Ends on `q` or Ctrl-C.
    #[arg(long)]
    pub watch: bool,
    #[command(flatten)]
    pub overrides: Overrides,
}

/// The commands of standard input, over the program's plan control.
static STEERING: Steering = Steering::new(&INTERRUPTED);

/// How often `--watch` looks at the watched files' modification times.
const WATCH_POLL: Duration = Duration::from_millis(250);

/// What the run line compares with the run before.
struct RunFigures {
    result: PathBuf,
    q_inf: f64,
    q1: Option<f64>,
    held: Option<usize>,
    iterations: usize,
    seconds: f64,
}

/// `grasp-viz SCENE`: the plan with the viewer (see [`crate::viz`]), steered from standard
/// input, once or (`--watch`) on every save.
pub fn run(args: WatchArgs) -> Result<u8, Error> {
    let scene = args
        .scene
        .clone()
        .expect("clap requires the scene when no subcommand is given");
    STEERING.listen();
    eprintln!("{HELP}");
    let mut previous: Option<RunFigures> = None;
    let mut k = 1;
    loop {
        INTERRUPTED.reset();
        let watched = watched_files(&scene);
        let stamp = stamps(&watched);
        let numbered = args.watch || k > 1;
        let code = match plan_once(&args, &scene, numbered.then_some(k)) {
            Ok((code, report, result)) => {
                if numbered {
                    let figures = figures(&report, result);
                    println!("{}", run_line(k, &figures, previous.as_ref()));
                    previous = Some(figures);
                }
                code
            }
            Err(e) if args.watch => {
                eprintln!("run {k}: error: {e}");
                e.exit_code()
            }
            Err(e) => return Err(e),
        };
        if STEERING.take_restart() {
            k += 1;
            continue;
        }
        if !args.watch || STEERING.quit() || INTERRUPTED.stopped() {
            return Ok(code);
        }
        eprintln!(
            "watching {} for changes (`r` plans again, `q` ends)",
            list(&watched)
        );
        match wait_for_change(&watched, &stamp) {
            Wake::Changed | Wake::Restart => k += 1,
            Wake::Quit => return Ok(exit::SUCCESS),
            Wake::Interrupted => return Ok(exit::INTERRUPTED),
        }
    }
}

/// One plan with the viewer; run `Some(k)` writes its files numbered. Returns the exit code,
/// the report and where the result went.
fn plan_once(
    args: &WatchArgs,
    scene: &Path,
    run: Option<usize>,
) -> Result<(u8, PlanReport, PathBuf), Error> {
    let (setup, out) = load_for_planning(scene, args.out.clone(), &args.overrides)?;
    let mut sinks = viz::Sinks {
        spawn: args.spawn,
        connect: args.connect.clone(),
        save: args.save.clone(),
    };
    if sinks.is_empty() {
        sinks = viz::Sinks::default_for(default_output(&setup.scene.name, ".rrd")?);
    }
    let (out, name) = match run {
        Some(k) => {
            sinks.save = sinks.save.map(|path| numbered(&path, k));
            (numbered(&out, k), format!("{} run {k}", setup.scene.name))
        }
        None => (out, setup.scene.name.clone()),
    };
    let (streams, warnings) = viz::recording(&name, &sinks);
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    let mut progress = progress_line();
    let mut observer = Sink::sqp(|it: &Iterate| {
        progress.observe(it);
        STEERING.at_iterate(it.iteration);
    });
    let report = if streams.is_empty() {
        eprintln!("warning: no viewer or recording: planning without one");
        baselines::plan_on_the_pool(&setup, &INTERRUPTED, &mut observer)?
    } else {
        let (report, warnings) = viz::plan_with_recording(
            &setup,
            streams,
            &INTERRUPTED,
            &mut observer,
            sinks.save.as_deref(),
        );
        for w in warnings {
            eprintln!("warning: {w}");
        }
        report?
    };
    let code = finish_plan(&setup, &report, &out)?;
    if let Some(path) = &sinks.save {
        println!(
            "recording in {}; open it with: rerun {}",
            path.display(),
            path.display()
        );
    }
    Ok((code, report, out))
}

/// `path` with `-run<k>` before its extension (`.result.json` counts as one).
fn numbered(path: &Path, k: usize) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let cut = [".result.json", ".rrd"]
        .iter()
        .find_map(|ext| name.strip_suffix(ext).map(|stem| stem.len()))
        .or_else(|| name.rfind('.').filter(|&i| i > 0))
        .unwrap_or(name.len());
    path.with_file_name(format!("{}-run{k}{}", &name[..cut], &name[cut..]))
}

/// The files a plan of `scene` reads: the scene, and its mesh, URDF and SRDF when the scene
/// can be read.
fn watched_files(scene: &Path) -> Vec<PathBuf> {
    let mut files = vec![scene.to_path_buf()];
    if let Ok(s) = Scene::load(scene) {
        files.push(s.object.mesh);
        files.push(s.robot.urdf);
        files.extend(s.robot.srdf);
    }
    files
}

/// Each file's modification time and length (`None` while it is missing).
fn stamps(files: &[PathBuf]) -> Vec<Option<(SystemTime, u64)>> {
    files
        .iter()
        .map(|f| {
            let meta = std::fs::metadata(f).ok()?;
            Some((meta.modified().ok()?, meta.len()))
        })
        .collect()
}

/// What ended a wait.
enum Wake {
    Changed,
    Restart,
    Quit,
    Interrupted,
}

/// Waits until a watched file differs from `before` (taken before the run, so a save during
/// the run plans again at once), or a command or Ctrl-C. Polls: a few files' times every
/// quarter second cost nothing, and behave alike on every platform and file system.
fn wait_for_change(files: &[PathBuf], before: &[Option<(SystemTime, u64)>]) -> Wake {
    loop {
        if STEERING.quit() {
            return Wake::Quit;
        }
        if STEERING.take_restart() {
            return Wake::Restart;
        }
        if INTERRUPTED.stopped() {
            return Wake::Interrupted;
        }
        if stamps(files) != before {
            // An editor may write in parts: let the save finish.
            std::thread::sleep(WATCH_POLL);
            return Wake::Changed;
        }
        std::thread::sleep(WATCH_POLL);
    }
}

fn list(files: &[PathBuf]) -> String {
    let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
    names.join(", ")
}

fn figures(report: &PlanReport, result: PathBuf) -> RunFigures {
    let evaluation = report.evaluation.as_ref();
    RunFigures {
        result,
        q_inf: report.q_inf.final_,
        q1: evaluation.map(|e| e.q1),
        held: evaluation.map(|e| e.judgement().directions_held),
        iterations: report.iterations,
        seconds: report.timing.total_s,
    }
}

/// `run K: Q_inf .., Q1 .., holds in D of 6 directions, N iterations, T s; changed: ..; moved:
/// ..`:
/// the parameters that differ from the run before (from the two result files, as `compare`
/// reads them) and the figures that moved.
fn run_line(k: usize, now: &RunFigures, before: Option<&RunFigures>) -> String {
    let show = |x: Option<f64>| x.map_or("–".to_string(), |x| format!("{x:.4e}"));
    let held = now.held.map_or("–".to_string(), |h| h.to_string());
    let mut line = format!(
        "run {k}: Q_inf {:.4e}, Q1 {}, holds in {held} of 6 directions, {} iterations, {:.1} s",
        now.q_inf,
        show(now.q1),
        now.iterations,
        now.seconds
    );
    let Some(before) = before else {
        return line;
    };
    let changed = match (
        compare::fields(&before.result),
        compare::fields(&now.result),
    ) {
        (Ok(a), Ok(b)) => compare::setup_differences(&a, &b),
        _ => vec!["(a result file could not be read)".to_string()],
    };
    line.push_str(&format!(
        "; changed: {}",
        if changed.is_empty() {
            "nothing".to_string()
        } else {
            changed.join(", ")
        }
    ));
    let mut moved = Vec::new();
    let mut relative = |name: &str, a: Option<f64>, b: Option<f64>| {
        if let (Some(a), Some(b)) = (a, b) {
            if a != b {
                let change = if a != 0.0 {
                    format!(" ({:+.1}%)", (b - a) / a.abs() * 100.0)
                } else {
                    String::new()
                };
                moved.push(format!("{name} {a:.4e} -> {b:.4e}{change}"));
            }
        }
    };
    relative("Q_inf", Some(before.q_inf), Some(now.q_inf));
    relative("Q1", before.q1, now.q1);
    if before.held != now.held {
        moved.push(format!("held {} -> {held}", before.held.unwrap_or(0)));
    }
    if before.iterations != now.iterations {
        moved.push(format!(
            "iterations {} -> {}",
            before.iterations, now.iterations
        ));
    }
    line.push_str(&format!(
        "; moved: {}",
        if moved.is_empty() {
            "nothing".to_string()
        } else {
            moved.join(", ")
        }
    ));
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_files_are_numbered_before_their_extension() {
        let n = |p: &str| numbered(Path::new(p), 2).display().to_string();
        assert_eq!(n("results/mug.result.json"), "results/mug-run2.result.json");
        assert_eq!(n("out/F.rrd"), "out/F-run2.rrd");
        assert_eq!(n("out/run.json"), "out/run-run2.json");
        assert_eq!(n("noext"), "noext-run2");
    }
}
