//! `batch` and `summarize`: a batch resumes, a corrupt scene among good ones is reported while
//! the rest finish, two shards cover the scenes exactly once and the summary of their folders
//! equals the summary of one run.

use crate::common;

use std::path::{Path, PathBuf};

use grasp_viz::commands::batch::{self, BatchError, BatchOptions, Job, SceneRun, Shard};
use grasp_viz::commands::summary::{self, SummaryRow};
use grasp_viz::commands::Overrides;
use grasp_viz::model::scene::DEFAULT_APPROACHES;
use grasp_viz::plan::control::Control;

/// Copies of bundled scenes with absolute paths, and a corrupt one, in `dir`.
fn scenes(dir: &Path, names: &[&str]) -> Vec<PathBuf> {
    let repo = common::repo();
    names
        .iter()
        .map(|name| {
            let path = dir.join(format!("{name}.toml"));
            let text = match std::fs::read_to_string(repo.join(format!("scenes/{name}.toml"))) {
                Ok(t) => t.replace("\"../", &format!("\"{}/", repo.display())),
                Err(_) => "seed = 0\n[robot\nurdf = \"nowhere.urdf\"\n".to_string(),
            };
            std::fs::write(&path, text).unwrap();
            path
        })
        .collect()
}

fn options(out: &Path) -> BatchOptions {
    BatchOptions {
        out: out.to_path_buf(),
        jobs: 2,
        save_rrd: false,
        force: false,
    }
}

/// Each scene, coarse and short.
fn jobs(scenes: &[PathBuf]) -> Vec<Job> {
    let overrides = Overrides {
        radius: Some(0.012),
        max_iterations: Some(3),
        refine_states: Some(2),
        ..Overrides::default()
    };
    scenes
        .iter()
        .map(|s| Job::of_scene(s, &overrides))
        .collect()
}

fn run(scenes: &[PathBuf], options: &BatchOptions) -> Vec<SceneRun> {
    std::fs::create_dir_all(&options.out).unwrap();
    let jobs = jobs(scenes);
    batch::run_jobs(&jobs, options, &Control::new(), &|_| {}, &|_, _| {}).unwrap()
}

/// The summary CSV without its time column (times differ between runs).
fn without_times(rows: &[SummaryRow]) -> String {
    let mut rows = rows.to_vec();
    for r in &mut rows {
        if let Some(f) = r.figures.as_mut() {
            f.time_s = 0.0;
        }
    }
    summary::to_csv(&rows)
}

#[test]
fn a_batch_resumes_and_reports_a_corrupt_scene_while_the_rest_finish() {
    let dir = tempfile::tempdir().unwrap();
    let scenes = scenes(
        dir.path(),
        &["barrett_torus", "not_a_scene", "barrett_bottle"],
    );
    let out = dir.path().join("out");
    let first = run(&scenes, &options(&out));
    assert_eq!(first.len(), 3);
    assert!(matches!(first[0], SceneRun::Planned(_)), "{first:?}");
    assert!(matches!(first[2], SceneRun::Planned(_)), "{first:?}");
    let SceneRun::Failed(failed) = &first[1] else {
        panic!("the corrupt scene: {:?}", first[1]);
    };
    let error = failed.error.as_deref().unwrap();
    assert!(error.contains("not_a_scene.toml"), "{error}");
    assert!(out.join("not_a_scene.error.json").is_file());
    for row in [first[0].row(), first[2].row()] {
        assert!(row.succeeded(), "{row:?}");
        let f = row.figures.as_ref().unwrap();
        // 3 iterations (the override) from each approach the search plans.
        assert!(
            f.iterations >= 3 && f.iterations <= 3 * DEFAULT_APPROACHES,
            "{}",
            f.iterations
        );
        assert!(f.hold_directions.is_some() && f.form_closure.is_some());
    }

    // The second run plans only what failed.
    let second = run(&scenes, &options(&out));
    assert!(matches!(second[0], SceneRun::Skipped(_)), "{second:?}");
    assert!(matches!(second[1], SceneRun::Failed(_)), "{second:?}");
    assert!(matches!(second[2], SceneRun::Skipped(_)), "{second:?}");
    assert_eq!(second[0].row(), first[0].row());

    // --force plans again, with the same result (determinism), timing aside.
    let forced = run(
        &scenes[..1],
        &BatchOptions {
            force: true,
            ..options(&out)
        },
    );
    assert!(matches!(forced[0], SceneRun::Planned(_)));
    assert_eq!(
        without_times(&[forced[0].row().clone()]),
        without_times(&[first[0].row().clone()])
    );

    // summarize reads the results and the error record back.
    let rows = summary::summarize(&[out]).unwrap();
    let names: Vec<&str> = rows.iter().map(|r| r.scene.as_str()).collect();
    assert_eq!(names, ["barrett_bottle", "barrett_torus", "not_a_scene"]);
    assert_eq!(rows[2].status, "error");
    let md = summary::to_markdown(&rows);
    assert!(md.contains("3 scenes: 2 planned"), "{md}");
}

#[test]
fn two_shards_cover_the_scenes_once_and_summarize_to_one_run() {
    let dir = tempfile::tempdir().unwrap();
    let scenes = scenes(dir.path(), &["barrett_torus", "barrett_mug"]);
    let shards: Vec<Vec<PathBuf>> = (0..2)
        .map(|k| Shard { index: k, count: 2 }.select(&scenes))
        .collect();
    let mut covered: Vec<PathBuf> = shards.concat();
    covered.sort();
    let mut all = scenes.clone();
    all.sort();
    assert_eq!(covered, all);

    let folders: Vec<PathBuf> = (0..2)
        .map(|k| dir.path().join(format!("shard{k}")))
        .collect();
    for (shard, folder) in shards.iter().zip(&folders) {
        run(shard, &options(folder));
    }
    let single = dir.path().join("single");
    let runs = run(&scenes, &options(&single));
    let mut one_run: Vec<SummaryRow> = runs.iter().map(|r| r.row().clone()).collect();
    one_run.sort_by(|a, b| a.scene.cmp(&b.scene));
    let merged = summary::summarize(&folders).unwrap();
    assert_eq!(without_times(&merged), without_times(&one_run));
}

#[test]
fn shard_specifications_are_checked() {
    let no_env = |_: &str| None;
    assert_eq!(
        Shard::parse("1/3", no_env),
        Ok(Shard { index: 1, count: 3 })
    );
    for bad in ["3/3", "1", "a/2", "0/0", "-1/2"] {
        assert!(
            matches!(Shard::parse(bad, no_env), Err(BatchError::Shard(_))),
            "{bad}"
        );
    }
    assert_eq!(
        Shard::parse("env/3", no_env),
        Err(BatchError::ShardIndexMissing)
    );
    let slurm = |v: &str| (v == "SLURM_ARRAY_TASK_ID").then(|| "2".to_string());
    assert_eq!(
        Shard::parse("env/3", slurm),
        Ok(Shard { index: 2, count: 3 })
    );
    let k8s = |v: &str| (v == "JOB_COMPLETION_INDEX").then(|| "0".to_string());
    assert_eq!(Shard::parse("env/4", k8s), Ok(Shard { index: 0, count: 4 }));
    let names = jobs(&[PathBuf::from("a/x.toml"), PathBuf::from("b/x.toml")]);
    assert!(matches!(
        batch::check_names(&names),
        Err(BatchError::DuplicateName { .. })
    ));
}

#[test]
fn the_batch_command_exits_nonzero_when_a_scene_fails_and_writes_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let scenes = scenes(dir.path(), &["barrett_torus", "not_a_scene"]);
    let out = dir.path().join("out");
    let result = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .arg("batch")
        .args(&scenes)
        .args(["--radius", "0.012", "--max-iters", "2", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("not_a_scene"), "{stderr}");
    let md = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(md.contains("barrett_torus") && md.contains("error"), "{md}");
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(csv.lines().next(), Some(summary::CSV_COLUMNS));
    assert_eq!(csv.lines().count(), 3);
}

#[test]
fn a_sweep_runs_its_grid_and_draws_its_plots() {
    let dir = tempfile::tempdir().unwrap();
    let scene = &scenes(dir.path(), &["barrett_torus"])[0];
    let out = dir.path().join("sweep");
    let result = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .arg("sweep")
        .arg(scene)
        .args([
            "--alpha",
            "1e-3,5e-4",
            "--radius",
            "0.014,0.012",
            "--max-iters",
            "2",
            "--save-rrd",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(0), "{stderr}");
    let rows = summary::summarize(std::slice::from_ref(&out)).unwrap();
    assert_eq!(rows.len(), 4);
    // Recorded: a recording per run, and the figures in one of their own, which holds the
    // PNGs whole (where a font let them be drawn).
    let recordings = std::fs::read_dir(&out)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "rrd")
        })
        .count();
    assert_eq!(recordings, 5, "four runs and the figures");
    let pngs: u64 = ["q_inf", "q1", "iterations", "time"]
        .iter()
        .filter_map(|m| std::fs::metadata(out.join(format!("sweep_{m}.png"))).ok())
        .map(|m| m.len())
        .sum();
    assert!(std::fs::metadata(out.join("sweep.rrd")).unwrap().len() > pngs);
    let mut grid: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| {
            let f = r.figures.as_ref().unwrap();
            (f.alpha_m2, f.radius_m)
        })
        .collect();
    grid.sort_by(|a, b| a.partial_cmp(b).unwrap());
    assert_eq!(
        grid,
        [(5e-4, 0.012), (5e-4, 0.014), (1e-3, 0.012), (1e-3, 0.014)]
    );
    for metric in ["q_inf", "q1", "iterations", "time"] {
        let svg = std::fs::read_to_string(out.join(format!("sweep_{metric}.svg"))).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("<polyline"),
            "{metric}"
        );
        assert!(svg.contains("relative density"), "{metric}");
    }
    assert!(out.join("summary.md").is_file() && out.join("summary.csv").is_file());
    // Bad grid values are refused before anything runs.
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .arg("sweep")
        .arg(scene)
        .args(["--alpha", "1e-3,-1", "--radius", "0.01"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--alpha -1"));
}
