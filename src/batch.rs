//! Many scenes in one run: `grasp-viz batch`. Each scene goes through the one pipeline
//! ([`crate::pipeline`]) and leaves `<scene>.result.json` (or `<scene>.error.json` when it
//! could not be planned) in the output folder; the summary is read back from those files
//! ([`crate::summary`]), so a resumed run, a shard and `summarize` agree.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;

use thiserror::Error;

use crate::pipeline::{self, Overrides};
use crate::report::write_atomically;
use crate::scene::PlanMethod;
use crate::summary::{ErrorRecord, SummaryRow, ERROR_SUFFIX, RESULT_SUFFIX};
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

#[derive(Debug, Error, PartialEq)]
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

/// The scene name of a scene file: its stem (as [`crate::scene::Scene::name`]).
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
/// and ends. A job that fails is recorded and the rest go on; `stop` ends the batch after the
/// running plans (which are written, interrupted). Returns the runs in the order of `jobs`.
pub fn run(
    jobs: &[Job],
    options: &BatchOptions,
    stop: &AtomicBool,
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
                if i >= jobs.len() || stop.load(Ordering::Relaxed) {
                    break;
                }
                on_start(&jobs[i]);
                let outcome = run_job(&jobs[i], options, stop);
                on_done(&jobs[i], &outcome);
                runs.lock().expect("a worker panicked")[i] = Some(outcome);
            });
        }
    });
    let runs = runs.into_inner().expect("a worker panicked");
    Ok(runs.into_iter().flatten().collect())
}

/// Plans one job into `options.out`, or skips it when its complete result is there.
fn run_job(job: &Job, options: &BatchOptions, stop: &AtomicBool) -> SceneRun {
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
    match plan_job(job, &result_path, options, stop) {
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
    stop: &AtomicBool,
) -> Result<(), pipeline::Error> {
    let mut setup = pipeline::load(&job.scene, &job.overrides)?;
    setup.scene.name = job.name.clone();
    pipeline::check_writable(result_path)?;
    let report = if options.save_rrd {
        let rrd = options.out.join(format!("{}.rrd", job.name));
        let sinks = viz::Sinks {
            save: Some(rrd.clone()),
            ..viz::Sinks::default()
        };
        let (streams, mut warnings) = viz::recording(&job.name, &sinks);
        let (report, more) =
            viz::plan_with_recording(&setup, streams, stop, &mut |_| {}, Some(&rrd));
        warnings.extend(more);
        for w in warnings {
            eprintln!("warning: {}: {w}", job.name);
        }
        report?
    } else {
        pipeline::plan(&setup, stop, &mut |_| {})?
    };
    pipeline::write_report(&report, result_path)
}
