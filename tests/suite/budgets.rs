//! Every budget is bounded before it is spent: each numeric field of a scene set in turn to 0,
//! -1, 1e12, NaN and a value just past its range gives a named error (exit 2, the field named)
//! or a plan (exit 0 or 3), within seconds, and never a signal. Run through the binary, so an
//! abort or an allocation failure would show as a signal rather than take the suite down.

use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use grasp_viz::model::scene::{
    MAX_ANNEAL_STATES, MAX_APPROACHES, MAX_DIRECTION_COUNT, MAX_ITERATIONS, MAX_REFINE_STATES,
};

/// A run longer than this failed the bound ("within seconds"; generous for a loaded machine).
const RUN_LIMIT: Duration = Duration::from_secs(60);

/// What a field's value is read as.
#[derive(Clone, Copy)]
enum Kind {
    /// A float; a value just past its range, if it has one beyond `> 0`.
    Real(Option<f64>),
    /// A whole number and the largest it may be.
    Count(Option<usize>),
    /// Element 0 of a float array.
    Array,
}

/// Every numeric field of a scene (README, "Scenes").
fn fields() -> Vec<(&'static str, &'static str, Kind)> {
    use Kind::*;
    vec![
        ("", "seed", Count(None)),
        ("robot", "base_translation", Array),
        ("robot", "base_rotation_xyzw", Array),
        ("object", "size", Real(None)),
        ("sampling", "radius", Real(None)),
        ("kernel", "alpha", Real(None)),
        ("kernel", "alpha_min", Real(None)),
        ("kernel", "alpha_shrink", Real(Some(1.0))),
        (
            "kernel",
            "alpha_stage_iterations",
            Count(Some(MAX_ITERATIONS)),
        ),
        ("kernel", "tolerance", Real(Some(0.02))),
        ("barrier", "object_d0", Real(None)),
        ("barrier", "self_d0", Real(None)),
        ("barrier", "weight", Real(None)),
        ("wrench", "friction", Real(None)),
        ("wrench", "count", Count(Some(MAX_DIRECTION_COUNT))),
        ("wrench", "torque_length", Real(None)),
        ("solver", "max_iterations", Count(Some(MAX_ITERATIONS))),
        ("solver", "armijo", Real(Some(1.0))),
        ("solver", "backtrack", Real(Some(1.0))),
        ("solver", "merit_gamma", Real(Some(1.0))),
        ("solver", "tolerance", Real(None)),
        ("solver", "max_hessian_condition", Real(Some(0.5))),
        ("solver", "max_step_translation", Real(None)),
        ("solver", "max_step_rotation", Real(None)),
        ("solver", "max_step_joint", Real(None)),
        ("solver", "contact_tolerance", Real(None)),
        ("solver", "stall_window", Count(Some(MAX_ITERATIONS))),
        ("solver", "stall_tolerance", Real(None)),
        ("closing", "step", Real(None)),
        ("closing", "contact_gap", Real(None)),
        ("search", "approaches", Count(Some(MAX_APPROACHES))),
        ("evaluation", "friction", Real(None)),
        ("evaluation", "density", Real(None)),
        ("anneal", "states", Count(Some(MAX_ANNEAL_STATES))),
        ("anneal", "initial_temperature", Real(None)),
        ("anneal", "cooling", Real(Some(1.0))),
        ("anneal", "step_translation", Real(None)),
        ("anneal", "step_rotation", Real(None)),
        ("anneal", "step_posture", Real(None)),
        ("refine", "states", Count(Some(MAX_REFINE_STATES))),
        ("refine", "step_translation", Real(None)),
        ("refine", "step_rotation", Real(None)),
        ("refine", "step_posture", Real(None)),
    ]
}

/// The default scene, made quick (3 SQP iterations, one approach, two refinement states) so
/// that every mutant's plan takes seconds; the annealing's fields are tried with
/// `method = "anneal"` and two states.
fn base_scene(root: &Path, anneal: bool) -> BTreeMap<&'static str, BTreeMap<&'static str, String>> {
    let path = |p: &str| format!("\"{}\"", root.join(p).display());
    let mut scene: BTreeMap<&str, BTreeMap<&str, String>> = BTreeMap::new();
    let mut set = |section, key, value: String| {
        scene.entry(section).or_default().insert(key, value);
    };
    set("", "seed", "0".into());
    set("robot", "urdf", path("robots/barrett/barrett.urdf"));
    set(
        "robot",
        "base_translation",
        "[-0.0039, -0.1150, 0.0095]".into(),
    );
    set(
        "robot",
        "base_rotation_xyzw",
        "[-0.5, -0.5, -0.5, 0.5]".into(),
    );
    set("object", "mesh", path("objects/mug.obj"));
    set("object", "size", "0.12".into());
    set("solver", "max_iterations", "3".into());
    set("search", "approaches", "1".into());
    set("refine", "states", "2".into());
    if anneal {
        set("", "method", "\"anneal\"".into());
        set("anneal", "states", "2".into());
    }
    scene
}

fn render(scene: &BTreeMap<&str, BTreeMap<&str, String>>) -> String {
    let mut text = String::new();
    for (section, keys) in scene {
        if !section.is_empty() {
            text.push_str(&format!("[{section}]\n"));
        }
        for (key, value) in keys {
            text.push_str(&format!("{key} = {value}\n"));
        }
    }
    text
}

/// The values tried for a field, as TOML.
fn values(kind: Kind) -> Vec<String> {
    let mut tried: Vec<String> = ["0", "-1", "1e12", "nan"].map(String::from).to_vec();
    match kind {
        Kind::Real(Some(past)) => tried.push(format!("{past:?}")),
        Kind::Count(max) => {
            tried[2] = "1000000000000".into();
            if let Some(max) = max {
                tried.push((max + 1).to_string());
            }
        }
        Kind::Real(None) | Kind::Array => {}
    }
    tried
}

/// The field set to `value` (for an array, its element 0).
fn mutant(
    root: &Path,
    section: &'static str,
    key: &'static str,
    kind: Kind,
    value: &str,
) -> String {
    let mut scene = base_scene(root, section == "anneal");
    let keys = scene.entry(section).or_default();
    let text = match kind {
        Kind::Array => {
            let old = keys.get(key).cloned().unwrap_or_else(|| "[0, 0, 0]".into());
            let rest = old
                .trim_start_matches('[')
                .split_once(',')
                .map_or("", |(_, r)| r);
            format!("[{value},{rest}")
        }
        _ => value.to_string(),
    };
    keys.insert(key, text);
    render(&scene)
}

/// What one run did: its exit code (`None`: a signal), its time and its standard error.
struct Run {
    code: Option<i32>,
    time: Duration,
    stderr: String,
}

fn plan(binary: &Path, scene: &Path, out: &Path) -> Run {
    let clock = Instant::now();
    let mut child = Command::new(binary)
        .arg("plan")
        .arg(scene)
        .arg("--out")
        .arg(out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if clock.elapsed() > RUN_LIMIT {
            let _ = child.kill();
            break child.wait().unwrap();
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut stderr = String::new();
    use std::io::Read as _;
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    Run {
        code: status.code(),
        time: clock.elapsed(),
        stderr,
    }
}

#[test]
#[ignore = "slow tier: `cargo test --release -- --ignored` (CI runs it)"]
fn every_numeric_field_out_of_range_is_a_named_error_or_a_plan_in_seconds() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let binary = Path::new(env!("CARGO_BIN_EXE_grasp-viz"));
    let dir = tempfile::tempdir().unwrap();
    let mut cases = Vec::new();
    for (section, key, kind) in fields() {
        for value in values(kind) {
            cases.push((
                section,
                key,
                value.clone(),
                mutant(root, section, key, kind, &value),
            ));
        }
    }
    let next = AtomicUsize::new(0);
    let failures = Mutex::new(Vec::new());
    let slowest = Mutex::new((Duration::ZERO, String::new()));
    let counts = Mutex::new([0usize; 2]);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some((section, key, value, text)) = cases.get(i) else {
                    break;
                };
                let scene = dir.path().join(format!("case{i}.toml"));
                std::fs::write(&scene, text).unwrap();
                let run = plan(binary, &scene, &dir.path().join(format!("case{i}.json")));
                let field = if section.is_empty() {
                    key.to_string()
                } else {
                    format!("{section}.{key}")
                };
                let what = format!("`{field} = {value}`");
                let verdict = match run.code {
                    _ if run.time > RUN_LIMIT => {
                        Err(format!("{what}: still running after {RUN_LIMIT:?}"))
                    }
                    None => Err(format!("{what}: ended by a signal after {:?}", run.time)),
                    Some(2) if !run.stderr.contains(key) => Err(format!(
                        "{what}: the error does not name the field: {}",
                        run.stderr.trim()
                    )),
                    Some(code @ (0 | 2 | 3)) => Ok(code),
                    Some(code) => Err(format!("{what}: exit {code}: {}", run.stderr.trim())),
                };
                match verdict {
                    Ok(code) => {
                        counts.lock().unwrap()[usize::from(code == 2)] += 1;
                        let mut slow = slowest.lock().unwrap();
                        if run.time > slow.0 {
                            *slow = (run.time, what);
                        }
                    }
                    Err(e) => failures.lock().unwrap().push(e),
                }
            });
        }
    });
    let [planned, refused] = *counts.lock().unwrap();
    let (time, what) = slowest.into_inner().unwrap();
    println!(
        "{} cases: {planned} planned, {refused} refused by name; slowest {what} in {time:.1?}",
        cases.len()
    );
    let failures = failures.into_inner().unwrap();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Runs the binary with `args` and returns its exit code and standard error.
fn grasp_viz(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("the binary runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn command_line_counts_are_bounded_before_anything_is_planned() {
    let mug = "scenes/barrett_mug.toml";
    let too_many_iterations = (MAX_ITERATIONS + 1).to_string();
    let too_many_states = (MAX_REFINE_STATES + 1).to_string();
    for (args, names) in [
        (
            vec!["plan", mug, "--max-iters", &too_many_iterations],
            "--max-iters",
        ),
        (
            vec!["plan", mug, "--refine-states", &too_many_states],
            "--refine-states",
        ),
        (
            vec!["plan", mug, "--memory-budget", "-1"],
            "--memory-budget",
        ),
        (vec!["batch", mug, "--jobs", "100000"], "--jobs"),
        (
            vec!["batch", mug, "--max-iters", &too_many_iterations],
            "--max-iters",
        ),
    ] {
        let clock = Instant::now();
        let (code, stderr) = grasp_viz(&args);
        assert_eq!(code, Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(names), "{args:?}: {stderr}");
        assert!(
            clock.elapsed() < Duration::from_secs(10),
            "{args:?} took its time"
        );
    }
    // A grid of 1001 runs is refused before the first plan.
    let alphas: Vec<String> = (1..=1001).map(|k| format!("{k}e-6")).collect();
    let (code, stderr) = grasp_viz(&[
        "sweep",
        mug,
        "--alpha",
        &alphas.join(","),
        "--radius",
        "0.01",
    ]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("1001 runs") && stderr.contains("at most 1000"),
        "{stderr}"
    );
}

#[test]
fn a_scene_over_the_memory_budget_is_refused_before_it_is_sampled() {
    // The mug at r = 2 mm with 4096 directions: a support table of about 0.3 GiB.
    let dir = tempfile::tempdir().unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut scene = base_scene(root, false);
    scene
        .entry("wrench")
        .or_default()
        .insert("count", "4096".into());
    scene
        .entry("sampling")
        .or_default()
        .insert("radius", "0.002".into());
    let path = dir.path().join("big.toml");
    std::fs::write(&path, render(&scene)).unwrap();
    let path = path.to_string_lossy().into_owned();
    let clock = Instant::now();
    let (code, stderr) = grasp_viz(&["plan", &path, "--memory-budget", "0.1"]);
    // Refused before the samples and the table are made (which take seconds).
    assert!(clock.elapsed() < Duration::from_secs(10));
    assert_eq!(code, Some(2), "{stderr}");
    for named in [
        "wrench.count",
        "sampling.radius",
        "--memory-budget",
        "over the memory budget of 0.10 GiB",
    ] {
        assert!(stderr.contains(named), "`{named}` missing: {stderr}");
    }
    // The same scene within the default budget plans (here only loaded and checked).
    let (code, stderr) = grasp_viz(&["inspect", &path]);
    assert_eq!(code, Some(0), "{stderr}");
}

#[test]
fn brute_force_on_a_dense_scene_is_refused_by_its_pair_count() {
    let (code, stderr) = grasp_viz(&[
        "plan",
        "scenes/barrett_mug.toml",
        "--kernel",
        "brute",
        "--radius",
        "0.0003",
    ]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("kernel.method") && stderr.contains("sampling.radius"),
        "{stderr}"
    );
}

#[test]
fn a_urdf_with_more_links_than_a_hand_could_have_is_refused() {
    use grasp_viz::model::robot::Robot;
    let dir = tempfile::tempdir().unwrap();
    let mut urdf = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=1000 {
        urdf.push_str(&format!(
            "<link name=\"l{i}\"/>\n<joint name=\"j{i}\" type=\"fixed\"><parent link=\"l{}\"/>\
             <child link=\"l{i}\"/></joint>\n",
            i - 1
        ));
    }
    urdf.push_str("</robot>\n");
    let path = dir.path().join("chain.urdf");
    std::fs::write(&path, urdf).unwrap();
    let Err(error) = Robot::load(&path) else {
        panic!("a URDF of 1001 links was loaded");
    };
    let message = error.to_string();
    assert!(
        message.contains("1001 links") && message.contains("at most 1000"),
        "{message}"
    );
}
