//! The source layout keeps its rules (README, "Layout"): one folder per pipeline stage, each
//! using only the folders before it; no file over 700 lines and no function over 100; no
//! stringly typed errors. Read from the sources themselves, so a change that breaks a rule
//! fails here with the file and line.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The folders of `src/`, in the order data flows through them: each may use only those
/// before it (lib.rs says what each holds).
const LAYERS: [&str; 8] = [
    "util",
    "model",
    "ipcc",
    "judge",
    "plan",
    "baselines",
    "viz",
    "commands",
];

const MAX_FILE_LINES: usize = 700;
const MAX_FUNCTION_LINES: usize = 100;

fn source_files(folder: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(folder).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            source_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every `.rs` file under `src/` with its top-level folder (`None` for lib.rs and main.rs).
fn files() -> Vec<(PathBuf, Option<String>, String)> {
    let mut paths = Vec::new();
    source_files(&src(), &mut paths);
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let relative = p.strip_prefix(src()).unwrap();
            let folder = (relative.components().count() > 1)
                .then(|| relative.components().next().unwrap())
                .map(|c| c.as_os_str().to_string_lossy().into_owned());
            let text = std::fs::read_to_string(&p).unwrap();
            (p, folder, text)
        })
        .collect()
}

/// The top-level folders that `code` names as `crate::<folder>`, comments left out.
fn crate_references(code: &str) -> Vec<String> {
    let code = code.split("//").next().unwrap_or("");
    code.match_indices("crate::")
        .map(|(at, _)| {
            code[at + "crate::".len()..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect()
        })
        .collect()
}

#[test]
fn every_source_file_is_in_a_stage_folder() {
    for entry in std::fs::read_dir(src()).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.is_dir() {
            assert!(
                LAYERS.contains(&name.as_str()),
                "src/{name}/ is not one of the stage folders {LAYERS:?}"
            );
        } else {
            assert!(
                name == "lib.rs" || name == "main.rs",
                "src/{name}: a top-level source file outside the stage folders"
            );
        }
    }
    let lib = std::fs::read_to_string(src().join("lib.rs")).unwrap();
    for layer in LAYERS {
        assert!(
            lib.contains(&format!("pub mod {layer};")) && lib.contains(&format!("[`{layer}`]")),
            "lib.rs declares and documents every folder: `{layer}` is missing"
        );
    }
}

#[test]
fn folders_use_only_the_folders_before_them() {
    let rank = |name: &str| LAYERS.iter().position(|l| *l == name);
    let mut used: BTreeSet<(String, String)> = BTreeSet::new();
    let mut upward = Vec::new();
    for (path, folder, text) in files() {
        let Some(folder) = folder else { continue };
        let own = rank(&folder).unwrap();
        for (n, line) in text.lines().enumerate() {
            for other in crate_references(line) {
                let Some(theirs) = rank(&other) else { continue };
                if theirs == own {
                    continue;
                }
                used.insert((folder.clone(), other.clone()));
                if theirs > own {
                    upward.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
                }
            }
        }
    }
    assert!(
        upward.is_empty(),
        "a folder uses one after it in {LAYERS:?}:\n{}",
        upward.join("\n")
    );
    // The pipeline's shape: the planner core never knows the viewer or the command line.
    for core in ["model", "ipcc", "judge", "plan", "baselines"] {
        for top in ["viz", "commands"] {
            assert!(!used.contains(&(core.to_string(), top.to_string())));
        }
    }
    assert!(used.contains(&("plan".to_string(), "judge".to_string())));
}

#[test]
fn only_viz_names_rerun() {
    for (path, folder, text) in files() {
        if folder.as_deref() == Some("viz") {
            continue;
        }
        assert!(
            !text.contains("rerun::"),
            "{} names rerun outside viz/",
            path.display()
        );
    }
}

#[test]
fn no_file_or_function_is_too_long() {
    for (path, _, text) in files() {
        let lines: Vec<&str> = text.lines().collect();
        assert!(
            lines.len() <= MAX_FILE_LINES,
            "{} has {} lines (at most {MAX_FILE_LINES}): split it by idea",
            path.display(),
            lines.len()
        );
        // rustfmt closes a function's body with `}` at the indentation of its `fn`.
        let mut i = 0;
        while i < lines.len() {
            let line = lines[i];
            let code = line.trim_start();
            let is_fn = [
                "fn ",
                "pub fn ",
                "pub(crate) fn ",
                "pub(super) fn ",
                "const fn ",
                "pub const fn ",
            ]
            .iter()
            .any(|start| code.starts_with(start));
            if !is_fn {
                i += 1;
                continue;
            }
            let indent = &line[..line.len() - code.len()];
            let Some(open) = (i..lines.len()).find(|&j| {
                let l = lines[j].trim_end();
                l.ends_with('{') || l.ends_with(';')
            }) else {
                break;
            };
            if lines[open].trim_end().ends_with(';') {
                i = open + 1;
                continue;
            }
            let close = (open + 1..lines.len())
                .find(|&j| lines[j].trim_end() == format!("{indent}}}"))
                .unwrap_or(lines.len() - 1);
            let length = close - i + 1;
            assert!(
                length <= MAX_FUNCTION_LINES,
                "{}:{}: a function of {length} lines (at most {MAX_FUNCTION_LINES})",
                path.display(),
                i + 1
            );
            i += 1;
        }
    }
}

#[test]
fn errors_are_typed() {
    for (path, _, text) in files() {
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            let stringly = code.contains("Result<")
                && (code.contains(", String>") || code.contains(", (String, String)>"));
            assert!(
                !stringly,
                "{}:{}: a `Result` with a string error; give it a thiserror type",
                path.display(),
                n + 1
            );
        }
    }
}
