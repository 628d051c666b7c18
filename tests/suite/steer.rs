//! The default command steered through a pipe, no terminal or viewer: `--watch` plans again
//! when the scene is saved, `p` then `s` advances exactly one iterate, `q` writes the result,
//! and neither a pause nor `--watch` changes the result.

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{channel, Receiver};
use std::time::Duration;

use crate::common::repo;

/// How long a test waits for a line before it fails.
const PATIENCE: Duration = Duration::from_secs(120);

/// The torus scene in `dir` with absolute paths, one approach and no refinement (quick).
fn quick_scene(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(repo().join("scenes/barrett_torus.toml")).unwrap();
    let text = text.replace("\"../", &format!("\"{}/", repo().display()));
    let path = dir.join("torus.toml");
    std::fs::write(
        &path,
        format!("{text}\n[search]\napproaches = 1\n\n[refine]\nstates = 0\n"),
    )
    .unwrap();
    path
}

/// The program running with its standard input a pipe, its output lines (stdout and stderr)
/// read on threads.
struct Session {
    child: Child,
    stdin: ChildStdin,
    lines: Receiver<String>,
    seen: Vec<String>,
}

impl Session {
    fn start(args: &[&str]) -> Session {
        let mut child = Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
            .args(args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let (send, lines) = channel();
        let out = child.stdout.take().unwrap();
        let err = child.stderr.take().unwrap();
        let send_err = send.clone();
        std::thread::spawn(move || {
            for line in BufReader::new(out).lines().map_while(Result::ok) {
                let _ = send.send(line);
            }
        });
        std::thread::spawn(move || {
            for line in BufReader::new(err).lines().map_while(Result::ok) {
                let _ = send_err.send(line);
            }
        });
        let stdin = child.stdin.take().unwrap();
        Session {
            child,
            stdin,
            lines,
            seen: Vec::new(),
        }
    }

    fn send(&mut self, command: &str) {
        writeln!(self.stdin, "{command}").unwrap();
        self.stdin.flush().unwrap();
    }

    /// The next line that satisfies `wanted`.
    fn expect(&mut self, what: &str, wanted: impl Fn(&str) -> bool) -> String {
        loop {
            let Ok(line) = self.lines.recv_timeout(PATIENCE) else {
                let _ = self.child.kill();
                panic!("no line {what}; the output:\n{}", self.seen.join("\n"));
            };
            self.seen.push(line.clone());
            if wanted(&line) {
                return line;
            }
        }
    }

    fn exit_code(mut self) -> i32 {
        drop(self.stdin);
        self.child.wait().unwrap().code().unwrap()
    }
}

/// The iteration a `paused at iteration K: ...` line names.
fn paused_at(line: &str) -> usize {
    let rest = line.strip_prefix("paused at iteration ").unwrap();
    rest[..rest.find(':').unwrap()].parse().unwrap()
}

/// A result file's JSON without what differs between equal runs (timings, the output paths).
fn result_without_timing(path: &Path) -> serde_json::Value {
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    v.as_object_mut().unwrap().remove("timing");
    v
}

#[test]
fn watch_plans_again_when_the_scene_is_saved_and_names_what_changed() {
    let dir = tempfile::tempdir().unwrap();
    let scene = quick_scene(dir.path());
    let (out, rrd) = (dir.path().join("t.result.json"), dir.path().join("t.rrd"));
    let mut session = Session::start(&[
        scene.to_str().unwrap(),
        "--watch",
        "--save",
        rrd.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--max-iters",
        "20",
    ]);
    let first = session.expect("`run 1:`", |l| l.starts_with("run 1:"));
    assert!(first.contains("iterations"), "{first}");
    // The files' times were taken before the run: a save from now on plans again.
    let text = std::fs::read_to_string(&scene).unwrap();
    std::fs::write(&scene, text.replace("alpha = 1e-3", "alpha = 5e-4")).unwrap();
    let second = session.expect("`run 2:`", |l| l.starts_with("run 2:"));
    assert!(
        second.contains("changed: parameters.alpha_m2 0.001 -> 5.00000e-4"),
        "{second}"
    );
    session.send("q");
    assert_eq!(
        session.exit_code(),
        0,
        "`q` while watching ends the program"
    );
    for k in [1, 2] {
        for file in [format!("t-run{k}.result.json"), format!("t-run{k}.rrd")] {
            assert!(dir.path().join(&file).is_file(), "{file} is missing");
        }
    }
}

#[test]
fn a_step_while_paused_advances_exactly_one_iterate_and_q_writes_the_result() {
    let dir = tempfile::tempdir().unwrap();
    let scene = quick_scene(dir.path());
    let out = dir.path().join("t.result.json");
    let rrd = dir.path().join("t.rrd");
    let mut session = Session::start(&[
        scene.to_str().unwrap(),
        "--save",
        rrd.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    session.expect("the help line", |l| l.starts_with("commands"));
    session.send("p");
    let first = paused_at(&session.expect("a pause", |l| l.starts_with("paused at")));
    session.send("s");
    let second = paused_at(&session.expect("a pause", |l| l.starts_with("paused at")));
    assert_eq!(second, first + 1, "`s` runs exactly one more iterate");
    session.send("q");
    assert_eq!(
        session.exit_code(),
        130,
        "a plan stopped by `q` is interrupted"
    );
    let result = result_without_timing(&out);
    assert_eq!(result["status"], "interrupted");
}

#[test]
fn neither_a_pause_nor_watch_changes_the_result() {
    let dir = tempfile::tempdir().unwrap();
    let scene = quick_scene(dir.path());
    let planned = dir.path().join("planned.result.json");
    let status = Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .args(["plan", scene.to_str().unwrap(), "--max-iters", "60"])
        .arg("--out")
        .arg(&planned)
        .status()
        .unwrap();
    assert!(status.success());
    let watched = dir.path().join("watched.result.json");
    let rrd = dir.path().join("t.rrd");
    let mut session = Session::start(&[
        scene.to_str().unwrap(),
        "--watch",
        "--max-iters",
        "60",
        "--save",
        rrd.to_str().unwrap(),
        "--out",
        watched.to_str().unwrap(),
    ]);
    session.send("p");
    session.expect("a pause", |l| l.starts_with("paused at"));
    std::thread::sleep(Duration::from_millis(500));
    session.send("c");
    session.expect("`run 1:`", |l| l.starts_with("run 1:"));
    session.send("q");
    assert_eq!(session.exit_code(), 0);
    assert_eq!(
        result_without_timing(&planned),
        result_without_timing(&dir.path().join("watched-run1.result.json"))
    );
}
