//! Many scenes in one run: `grasp-viz batch`. Each scene goes through the one pipeline
//! ([`crate::plan::pipeline`]) and leaves `<scene>.result.json` (or `<scene>.error.json` when it
//! could not be planned) in the output folder; the summary is read back from those files
//! ([`crate::commands::summary`]), so a resumed run, a shard and `summarize` agree.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use std::sync::Mutex;

use super::output::{check_writable, create_folder, write_report};
use super::overrides::count_flag;
use super::summary::{self, write_summary, ErrorRecord, SummaryRow, ERROR_SUFFIX, RESULT_SUFFIX};
use super::{catch_interrupts, exit, load, Error, OverrideError, Overrides, INTERRUPTED};
use crate::baselines;
use crate::judge::BELOW_THE_FLOOR;
use crate::model::scene::PlanMethod;
use crate::plan::control::Control;
use crate::plan::observer::Silent;
use crate::util::atomic_write::write_atomically;
use crate::viz;

/// The environment variables that `--shard env/N` reads the shard index from: a Slurm job
/// array, then a Kubernetes indexed Job.
pub const SHARD_INDEX_VARIABLES: [&str; 2] = ["SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"];

/// The `index`-th of `count` slices of the scene list (0-based): scenes `index`,
/// `index + count`, `index + 2 count`, ... of the list as given.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum BatchError {
    #[error("--shard {0}: give K/N with 0 <= K < N (e.g. 0/4), or env/N to read K from {vars}", vars = SHARD_INDEX_VARIABLES.join(" or "))]
    Shard(String),
    #[error("--shard env/N: none of {} is set to a shard index", SHARD_INDEX_VARIABLES.join(", "))]
    ShardIndexMissing,
    #[error("two scenes are named `{name}` ({first} and {second}): their results would share a file; batch them into different --out folders")]
    DuplicateName {
        name: String,
        first: String,
        second: String,
    },
    #[error("--jobs 0: give at least 1")]
    NoJobs,
}

impl Shard {
    /// Parses `K/N`, or `env/N` with K from [`SHARD_INDEX_VARIABLES`] (read through `env`).
    pub fn parse(text: &str, env: impl Fn(&str) -> Option<String>) -> Result<Shard, BatchError> {
        let bad = || BatchError::Shard(text.to_string());
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        let index: usize = if k.trim() == "env" {
            let value = SHARD_INDEX_VARIABLES
                .iter()
                .find_map(|v| env(v))
                .ok_or(BatchError::ShardIndexMissing)?;
            value
                .trim()
                .parse()
                .map_err(|_| BatchError::Shard(format!("{text} (index `{value}`)")))?
        } else {
            k.trim().parse().map_err(|_| bad())?
        };
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// This shard's scenes, in the given order.
    pub fn select<T: Clone>(&self, items: &[T]) -> Vec<T> {
        items
            .iter()
            .skip(self.index)
            .step_by(self.count)
            .cloned()
            .collect()
    }
}

/// One run of a batch: a scene under a name, with its own overrides (a sweep's grid point).
#[derive(Clone, Debug, PartialEq)]
pub struct Job {
    pub scene: PathBuf,
    /// The run's name: its files are `<name>.result.json`, ... and the result's `scene.name`.
    pub name: String,
    pub overrides: Overrides,
}

impl Job {
    /// The scene under its own name (the file stem) with `overrides`.
    pub fn of_scene(scene: &Path, overrides: &Overrides) -> Job {
        Job {
            scene: scene.to_path_buf(),
            name: scene_name(scene),
            overrides: overrides.clone(),
        }
    }
}

/// The jobs of `scenes` for each of `methods`: with several methods a run per scene and
/// method, named `<scene>.<method>` so their files do not collide; with one, or none (each
/// scene's own `method`), a run per scene under the scene's name, as always, so an earlier
/// batch's results are found again.
pub fn jobs(scenes: &[PathBuf], overrides: &Overrides, methods: &[PlanMethod]) -> Vec<Job> {
    match methods {
        [] => scenes.iter().map(|s| Job::of_scene(s, overrides)).collect(),
        [method] => {
            let overrides = Overrides {
                method: Some(*method),
                ..overrides.clone()
            };
            scenes
                .iter()
                .map(|s| Job::of_scene(s, &overrides))
                .collect()
        }
        _ => scenes
            .iter()
            .flat_map(|scene| {
                methods.iter().map(move |&method| Job {
                    scene: scene.clone(),
                    name: format!("{}.{method}", scene_name(scene)),
                    overrides: Overrides {
                        method: Some(method),
                        ..overrides.clone()
                    },
                })
            })
            .collect(),
    }
}

/// How a batch runs.
#[derive(Clone, Debug)]
pub struct BatchOptions {
    /// The folder of the result files, error records, recordings and the summary.
    pub out: PathBuf,
    /// Scenes planned at once.
    pub jobs: usize,
    /// Record every plan to `<scene>.rrd` in `out`.
    pub save_rrd: bool,
    /// Plan scenes whose result is already there.
    pub force: bool,
}

/// What happened to one scene.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneRun {
    /// Planned in this run.
    Planned(SummaryRow),
    /// A complete result was already there (resumed run without `--force`).
    Skipped(SummaryRow),
    /// Could not be planned (bad input or an unwritable output); recorded as an error.
    Failed(SummaryRow),
}

impl SceneRun {
    pub fn row(&self) -> &SummaryRow {
        match self {
            SceneRun::Planned(r) | SceneRun::Skipped(r) | SceneRun::Failed(r) => r,
        }
    }
}

/// The scene name of a scene file: its stem (as [`crate::model::scene::Scene::name`]).
pub fn scene_name(path: &Path) -> String {
    path.file_stem().map_or_else(
        || path.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}

/// Checks that no two jobs share a name (their results would overwrite each other).
pub fn check_names(jobs: &[Job]) -> Result<(), BatchError> {
    for (i, a) in jobs.iter().enumerate() {
        if let Some(b) = jobs[..i].iter().find(|b| b.name == a.name) {
            return Err(BatchError::DuplicateName {
                name: a.name.clone(),
                first: b.scene.display().to_string(),
                second: a.scene.display().to_string(),
            });
        }
    }
    Ok(())
}

/// Runs `jobs` with `options.jobs` workers; `on_start` and `on_done` see each job as it starts
/// and ends. A job that fails is recorded and the rest go on; `control`'s stop ends the batch
/// after the running plans (which are written, interrupted). Returns the runs in the order of
/// `jobs`.
pub fn run_jobs(
    jobs: &[Job],
    options: &BatchOptions,
    control: &Control,
    on_start: &(dyn Fn(&Job) + Sync),
    on_done: &(dyn Fn(&Job, &SceneRun) + Sync),
) -> Result<Vec<SceneRun>, BatchError> {
    if options.jobs == 0 {
        return Err(BatchError::NoJobs);
    }
    check_names(jobs)?;
    let next = AtomicUsize::new(0);
    let runs: Mutex<Vec<Option<SceneRun>>> = Mutex::new(vec![None; jobs.len()]);
    std::thread::scope(|s| {
        for _ in 0..options.jobs.min(jobs.len()) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                if i >= jobs.len() || control.stopped() {
                    break;
                }
                on_start(&jobs[i]);
                let outcome = run_job(&jobs[i], options, control);
                on_done(&jobs[i], &outcome);
                runs.lock().expect("a worker panicked")[i] = Some(outcome);
            });
        }
    });
    let runs = runs.into_inner().expect("a worker panicked");
    Ok(runs.into_iter().flatten().collect())
}

/// Plans one job into `options.out`, or skips it when its complete result is there.
fn run_job(job: &Job, options: &BatchOptions, control: &Control) -> SceneRun {
    let name = job.name.clone();
    let result_path = options.out.join(format!("{name}{RESULT_SUFFIX}"));
    let error_path = options.out.join(format!("{name}{ERROR_SUFFIX}"));
    if !options.force {
        if let Ok(row) = SummaryRow::from_result_file(&result_path) {
            if row.status != "interrupted" {
                return SceneRun::Skipped(row);
            }
        }
    }
    match plan_job(job, &result_path, options, control) {
        Ok(()) => {
            // A job that failed before and now ran leaves no stale error record.
            let _ = std::fs::remove_file(&error_path);
            match SummaryRow::from_result_file(&result_path) {
                Ok(row) => SceneRun::Planned(row),
                Err(e) => SceneRun::Failed(SummaryRow::error(name, e.to_string())),
            }
        }
        Err(e) => {
            let record = ErrorRecord {
                scene: name.clone(),
                path: job.scene.display().to_string(),
                error: e.to_string(),
            };
            let json = serde_json::to_string_pretty(&record).expect("serialisable");
            let mut row = SummaryRow::error(name, e.to_string());
            if let Err(w) = write_atomically(&error_path, &json) {
                row.error = Some(format!("{e} (and the error record: {w})"));
            }
            SceneRun::Failed(row)
        }
    }
}

fn plan_job(
    job: &Job,
    result_path: &Path,
    options: &BatchOptions,
    control: &Control,
) -> Result<(), Error> {
    let mut setup = load(&job.scene, &job.overrides, options.jobs)?;
    setup.scene.name = job.name.clone();
    check_writable(result_path)?;
    let report = if options.save_rrd {
        let rrd = options.out.join(format!("{}.rrd", job.name));
        let sinks = viz::Sinks {
            save: Some(rrd.clone()),
            ..viz::Sinks::default()
        };
        let (streams, mut warnings) = viz::recording(&job.name, &sinks);
        let (report, more) =
            viz::plan_with_recording(&setup, streams, control, &mut Silent, Some(&rrd));
        warnings.extend(more);
        for w in warnings {
            eprintln!("warning: {}: {w}", job.name);
        }
        report?
    } else {
        baselines::plan(&setup, control, &mut Silent)?
    };
    write_report(&report, result_path)
}

/// Plan many scenes, several at once, into one folder: a result file per scene and
/// `summary.csv` and `summary.md`. A failing scene is reported and the rest go on; scenes
/// whose result is already there are skipped (resume) unless `--force`.
#[derive(clap::Args, Debug)]
pub struct BatchArgs {
    /// The scene files (their names, the file stems, must differ).
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
    /// The output folder (created if needed).
    #[arg(long, default_value = "results/batch")]
    pub out: PathBuf,
    #[command(flatten)]
    pub runs: RunFlags,
    /// Run only the K-th of N slices of the scene list (0 <= K < N): `--shard 0/4`; with
    /// `env/N`, K is read from SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Plan every scene with each of these planners, comma-separated
    /// (`--methods ipcc,closeness,anneal`): runs named `<scene>.<method>`. With one, the
    /// same as `--method`.
    #[arg(
        long,
        value_delimiter = ',',
        value_name = "M,..",
        conflicts_with = "method"
    )]
    pub methods: Vec<PlanMethod>,
    #[command(flatten)]
    pub overrides: Overrides,
}

/// The most plans `--jobs` runs at once.
pub const MAX_JOBS: usize = 256;

/// How the runs of `batch` and `sweep` go.
#[derive(clap::Args, Debug)]
pub struct RunFlags {
    /// Runs at once (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Record every run to `<run>.rrd` in the output folder: recordings of one application, so
    /// one viewer lists the runs side by side (`rerun DIR/*.rrd`).
    #[arg(long)]
    pub save_rrd: bool,
    /// Plan runs whose result is already there.
    #[arg(long)]
    pub force: bool,
}

impl RunFlags {
    /// The batch options of these flags, into the folder `out`.
    pub fn options(self, out: PathBuf) -> Result<BatchOptions, OverrideError> {
        let jobs = match self.jobs {
            Some(n) => count_flag("--jobs", n, (1, MAX_JOBS), "plans at once, each in memory")?,
            None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        };
        Ok(BatchOptions {
            out,
            jobs,
            save_rrd: self.save_rrd,
            force: self.force,
        })
    }
}

/// Plans the (sharded) scene list with each method and writes the summary.
pub fn run(args: BatchArgs) -> Result<u8, Error> {
    args.overrides.check()?;
    let options = args.runs.options(args.out)?;
    let scenes = match args.shard {
        Some(text) => Shard::parse(&text, |v| std::env::var(v).ok())?.select(&args.scenes),
        None => args.scenes,
    };
    let jobs = jobs(&scenes, &args.overrides, &args.methods);
    let rows = run_with_progress(&jobs, &options)?;
    Ok(exit_code(&rows, jobs.len()))
}

/// Runs the jobs of `batch` or `sweep` with a progress bar, writes `summary.csv` and
/// `summary.md` of their rows into the output folder and prints the table.
pub fn run_with_progress(jobs: &[Job], options: &BatchOptions) -> Result<Vec<SummaryRow>, Error> {
    create_folder(&options.out)?;
    catch_interrupts();
    let bar = indicatif::ProgressBar::new(jobs.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    let running = std::sync::Mutex::new(Vec::<String>::new());
    let show_running =
        |list: &Vec<String>| bar.set_message(format!("running: {}", list.join(", ")));
    let on_start = |job: &Job| {
        let mut list = running.lock().expect("no panic while held");
        list.push(job.name.clone());
        show_running(&list);
    };
    let on_done = |job: &Job, run: &SceneRun| {
        let mut list = running.lock().expect("no panic while held");
        list.retain(|n| *n != job.name);
        show_running(&list);
        let line = describe_scene_run(run);
        if bar.is_hidden() {
            eprintln!("{line}");
        } else {
            bar.println(line);
        }
        bar.inc(1);
    };
    let runs = run_jobs(jobs, options, &INTERRUPTED, &on_start, &on_done)?;
    bar.finish_and_clear();
    let rows: Vec<SummaryRow> = runs.iter().map(|r| r.row().clone()).collect();
    write_summary(&options.out, &rows)?;
    print!("{}", summary::to_markdown(&rows));
    println!(
        "results and summary.csv, summary.md in {}",
        options.out.display()
    );
    Ok(rows)
}

/// The exit code of a batch of `expected` jobs that gave `rows`.
pub fn exit_code(rows: &[SummaryRow], expected: usize) -> u8 {
    if INTERRUPTED.stopped() {
        exit::INTERRUPTED
    } else if rows.len() == expected && rows.iter().all(SummaryRow::succeeded) {
        exit::SUCCESS
    } else {
        exit::PLAN_FAILED
    }
}

/// One line per finished scene of a batch.
fn describe_scene_run(run: &SceneRun) -> String {
    let row = run.row();
    let what = match run {
        SceneRun::Planned(_) => "planned",
        SceneRun::Skipped(_) => "skipped (result already there; --force plans it again)",
        SceneRun::Failed(_) => "FAILED",
    };
    match (&row.figures, &row.error) {
        (_, Some(error)) => format!("{}: {what}: {error}", row.scene),
        (Some(f), None) => format!(
            "{}: {what}, {} after {} iterations, {:.1} s, holds in {} of 6 directions{}",
            row.scene,
            row.status,
            f.iterations,
            f.time_s,
            f.hold_directions.map_or("?".into(), |n| n.to_string()),
            match (f.hold_directions, f.holds) {
                (Some(6), Some(false)) => format!(" (drops: {BELOW_THE_FLOOR})"),
                _ => String::new(),
            }
        ),
        (None, None) => format!("{}: {what}", row.scene),
    }
}
