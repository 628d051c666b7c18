//! `grasp-viz compare A.result.json B.result.json`: two runs side by side, the parameters first
//! (what was changed) and then the figures (what moved), every differing field marked.
//!
//! The fields are the result files' own, flattened to dotted paths (`parameters.alpha_m2`,
//! `evaluation.squeezed.-z`): numbers, strings and flags as they are; the hold tests per gravity
//! direction as their weight multiples; short lists of numbers (a pose) inline; longer lists
//! (contacts, stages, approaches) as their length. Two values differ when they are not equal
//! bit for bit, so a deterministic rerun marks only its timings; numbers are shown to six
//! significant digits.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::{exit, Error};

/// Compare two result files: parameters and figures side by side, differences marked.
#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    /// The first result file.
    pub a: PathBuf,
    /// The second result file.
    pub b: PathBuf,
    /// Print only the fields that differ.
    #[arg(long)]
    pub changed: bool,
}

/// A result file that cannot be compared.
#[derive(Debug, thiserror::Error)]
pub enum CompareError {
    #[error("cannot read {}: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{} is not JSON: {source}", path.display())]
    Parse {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error("{} is not a result file of grasp-viz (no `parameters` section)", path.display())]
    NotAResult { path: PathBuf },
}

/// The sections that say how a run was set up, printed first.
const SETUP: [&str; 5] = ["scene", "method", "parameters", "kernel", "robot"];

/// Prints the comparison.
pub fn run(args: CompareArgs) -> Result<u8, Error> {
    let (a, b) = (fields(&args.a)?, fields(&args.b)?);
    print!("{}", table(&args.a, &a, &args.b, &b, args.changed));
    Ok(exit::SUCCESS)
}

/// The comparison as text: a line per field, `≠` before a field that differs, then the count.
pub fn table(a_path: &Path, a: &Fields, b_path: &Path, b: &Fields, changed_only: bool) -> String {
    let rows = rows(a, b);
    let width = rows
        .iter()
        .map(|r| r.name.chars().count())
        .max()
        .unwrap_or(5);
    let value_width = a
        .values()
        .map(|v| v.1.chars().count())
        .max()
        .unwrap_or(1)
        .min(40);
    let mut out = String::new();
    let _ = writeln!(out, "  {:width$}  A: {}", "", a_path.display());
    let _ = writeln!(out, "  {:width$}  B: {}", "", b_path.display());
    for row in rows.iter().filter(|r| r.differs || !changed_only) {
        let _ = writeln!(
            out,
            "{} {:width$}  {:value_width$}  {}",
            if row.differs { "≠" } else { " " },
            row.name,
            row.a,
            row.b
        );
    }
    let differ = rows.iter().filter(|r| r.differs).count();
    let setup: Vec<&str> = rows
        .iter()
        .filter(|r| r.differs && is_setup(r.name))
        .map(|r| r.name)
        .collect();
    let _ = writeln!(
        out,
        "{differ} of the fields differ; in the set-up: {}",
        if setup.is_empty() {
            "none".to_string()
        } else {
            setup.join(", ")
        }
    );
    out
}

/// The set-up fields that differ between `a` and `b`, each as `name A -> B` (`–` where a file
/// has no such field): what was changed between two runs.
pub fn setup_differences(a: &Fields, b: &Fields) -> Vec<String> {
    rows(a, b)
        .into_iter()
        .filter(|r| r.differs && is_setup(r.name))
        .map(|r| format!("{} {} -> {}", r.name, r.a, r.b))
        .collect()
}

/// A field of two files: its name, the values as shown (`–` where a file has none), and
/// whether the full values differ.
struct Row<'a> {
    name: &'a str,
    a: &'a str,
    b: &'a str,
    differs: bool,
}

/// Every field of either file, the set-up first, then by name.
fn rows<'a>(a: &'a Fields, b: &'a Fields) -> Vec<Row<'a>> {
    let mut names: Vec<&String> = a.keys().chain(b.keys()).collect();
    names.sort_by_key(|n| (!is_setup(n), n.as_str()));
    names.dedup();
    let shown = |v: Option<&'a (String, String)>| v.map_or("–", |v| v.1.as_str());
    names
        .into_iter()
        .map(|name| {
            let (x, y) = (a.get(name), b.get(name));
            Row {
                name,
                a: shown(x),
                b: shown(y),
                differs: x.map(|v| &v.0) != y.map(|v| &v.0),
            }
        })
        .collect()
}

/// Whether the field at dotted path `name` says how the run was set up ([`SETUP`]).
fn is_setup(name: &str) -> bool {
    SETUP.contains(&name.split('.').next().unwrap_or(""))
}

/// A result file's fields by dotted path: the value in full (compared) and as shown.
pub type Fields = BTreeMap<String, (String, String)>;

/// The result file at `path`, flattened (see the module documentation).
pub fn fields(path: &Path) -> Result<Fields, CompareError> {
    let text = std::fs::read_to_string(path).map_err(|source| CompareError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    let value: Value = serde_json::from_str(&text).map_err(|source| CompareError::Parse {
        path: path.to_path_buf(),
        source,
    })?;
    if value.get("parameters").is_none() {
        return Err(CompareError::NotAResult {
            path: path.to_path_buf(),
        });
    }
    let mut out = BTreeMap::new();
    flatten("", &value, &mut out);
    Ok(out)
}

fn flatten(prefix: &str, value: &Value, out: &mut Fields) {
    let join = |key: &str| {
        if prefix.is_empty() {
            key.to_string()
        } else {
            format!("{prefix}.{key}")
        }
    };
    match value {
        Value::Object(map) => {
            for (key, v) in map {
                flatten(&join(key), v, out);
            }
        }
        Value::Array(items) => {
            // A hold test: one weight multiple per gravity direction.
            let per_direction: Option<Vec<(&str, &Value)>> = items
                .iter()
                .map(|h| Some((h.get("gravity")?.as_str()?, h.get("weight_multiple")?)))
                .collect();
            match per_direction {
                Some(rows) if !rows.is_empty() => {
                    for (gravity, multiple) in rows {
                        out.insert(join(gravity), scalar(multiple));
                    }
                }
                _ if items.len() <= 4 && items.iter().all(|v| !v.is_object() && !v.is_array()) => {
                    let (full, shown): (Vec<String>, Vec<String>) =
                        items.iter().map(scalar).unzip();
                    let list = |v: Vec<String>| format!("[{}]", v.join(", "));
                    out.insert(prefix.to_string(), (list(full), list(shown)));
                }
                _ => {
                    let count = items.len().to_string();
                    out.insert(format!("{prefix} (count)"), (count.clone(), count));
                }
            }
        }
        v => {
            out.insert(prefix.to_string(), scalar(v));
        }
    }
}

/// A value in full and as shown.
fn scalar(value: &Value) -> (String, String) {
    match value {
        Value::String(s) => (s.clone(), s.clone()),
        Value::Number(n) => match n.as_f64() {
            Some(x) if n.is_f64() => (n.to_string(), short(x)),
            _ => (n.to_string(), n.to_string()),
        },
        other => (other.to_string(), other.to_string()),
    }
}

/// `x` to six significant digits: fixed between 0.001 and 10⁵, else in exponent form.
fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return x.to_string();
    }
    if (1e-3..1e5).contains(&x.abs()) {
        let digits = (5 - x.abs().log10().floor() as i32).max(0) as usize;
        let fixed = format!("{x:.digits$}");
        let trimmed = fixed.trim_end_matches('0').trim_end_matches('.');
        trimmed.to_string()
    } else {
        format!("{x:.5e}")
    }
}
