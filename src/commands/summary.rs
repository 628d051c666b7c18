//! The summary of many plans: one row per scene, read back from the result files (so that a
//! batch, its shards and a later `summarize` of their folders all give the same table), written
//! as CSV for scripts and as a markdown table for people.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::output::{create_folder, write_output};
use super::{exit, Error};

/// One scene's row.
#[derive(Clone, Debug, PartialEq)]
pub struct SummaryRow {
    /// The scene name (the scene file's stem).
    pub scene: String,
    /// The object mesh's file stem.
    pub object: String,
    /// The URDF's robot name.
    pub hand: String,
    /// The planner (`ipcc`, `closeness`, `anneal`; empty for a scene that could not be planned).
    pub method: String,
    /// `converged`, `max_iterations`, `interrupted`, `failed`, or `error` when the scene could
    /// not be planned at all.
    pub status: String,
    pub figures: Option<Figures>,
    /// Why the scene failed (bad input, or the planner's failure).
    pub error: Option<String>,
}

/// The figures of a plan that ran.
#[derive(Clone, Debug, PartialEq)]
pub struct Figures {
    /// Q_inf at the scene's alpha, paper units.
    pub q_inf: f64,
    /// Ferrari-Canny Q1 of the evaluation (`None` when the evaluation failed).
    pub q1: Option<f64>,
    /// Gravity directions (of six) in which the grasp holds its weight (in the simulated squeeze
    /// and load; by the squeezed or the static test in result files older than it).
    pub hold_directions: Option<usize>,
    /// The verdict (`evaluation.holds`: all six directions, and form closure or Q1 of at least
    /// [`crate::judge::FIRM_Q1`]; `None` when not evaluated).
    pub holds: Option<bool>,
    /// Whether the contacts hold the object without friction (`None`: not evaluated, or a
    /// result file older than the form-closure test).
    pub form_closure: Option<bool>,
    pub iterations: usize,
    pub time_s: f64,
    /// The run's Poisson-disk radius (m) and initial kernel width (m^2).
    pub radius_m: f64,
    pub alpha_m2: f64,
    /// Smallest distance between the object mesh and a link hull, m.
    pub min_gap_m: f64,
    pub max_penetration_m: f64,
    pub self_collision: bool,
    /// The physics check beside the result (`<run>.physics.json`, written by
    /// `tools/hold_in_mujoco.py --batch`), when there is one.
    pub physics: Option<Physics>,
}

/// What a physics simulation saw of a grasp (`<run>.physics.json`): the directions of six in
/// which the squeezed grasp held the object's weight, and the largest displacement of the
/// object over the six, m.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct Physics {
    pub held: usize,
    pub max_displacement_m: f64,
}

/// The subset of a result file (`crate::plan::report::PlanReport`) the summary reads.
#[derive(Deserialize)]
struct ResultFile {
    scene: NameOnly,
    /// Absent in result files written before the baselines: those are IPCC's.
    #[serde(default = "ipcc")]
    method: String,
    status: String,
    failure: Option<String>,
    iterations: usize,
    q_inf: ResultQInf,
    collision: ResultCollision,
    contact: ResultContact,
    timing: ResultTiming,
    parameters: ResultParameters,
    robot: NameOnly,
    object: ResultObject,
    evaluation: Option<ResultEvaluation>,
}

fn ipcc() -> String {
    crate::model::scene::PlanMethod::Ipcc.name().to_string()
}

#[derive(Deserialize)]
struct NameOnly {
    name: String,
}

#[derive(Deserialize)]
struct ResultQInf {
    #[serde(rename = "final")]
    final_: f64,
}

#[derive(Deserialize)]
struct ResultCollision {
    max_penetration_m: f64,
    self_collision: bool,
}

#[derive(Deserialize)]
struct ResultContact {
    min_gap_m: f64,
}

#[derive(Deserialize)]
struct ResultTiming {
    total_s: f64,
}

#[derive(Deserialize)]
struct ResultParameters {
    radius_m: f64,
    alpha_m2: f64,
}

#[derive(Deserialize)]
struct ResultObject {
    mesh: String,
}

#[derive(Deserialize)]
struct ResultEvaluation {
    q1: f64,
    hold: Vec<ResultHold>,
    #[serde(default)]
    squeezed: Vec<ResultHold>,
    #[serde(default)]
    simulated: Option<ResultSimulated>,
    form_closure: Option<bool>,
    /// The verdict, as the evaluation that wrote the file judged it.
    holds: Option<bool>,
}

#[derive(Deserialize)]
struct ResultSimulated {
    loads: Vec<ResultHold>,
}

#[derive(Deserialize)]
struct ResultHold {
    holds: bool,
}

/// The record a batch leaves for a scene it could not plan (`<scene>.error.json`), so that
/// `summarize` reports it too.
#[derive(Debug, serde::Serialize, Deserialize)]
pub struct ErrorRecord {
    pub scene: String,
    pub path: String,
    pub error: String,
}

#[derive(Debug, thiserror::Error)]
pub enum SummaryError {
    #[error("cannot read {}: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{} is not a result file of grasp-viz: {source}", path.display())]
    Parse {
        path: PathBuf,
        source: serde_json::Error,
    },
    #[error(
        "two results for scene `{scene}` ({} and {}); summarize folders of distinct scenes",
        first.display(),
        second.display()
    )]
    Duplicate {
        scene: String,
        first: PathBuf,
        second: PathBuf,
    },
}

/// Suffix of result files and of error records.
pub const RESULT_SUFFIX: &str = ".result.json";
pub const ERROR_SUFFIX: &str = ".error.json";
/// Suffix of the physics check of a result (`tools/hold_in_mujoco.py --batch`).
pub const PHYSICS_SUFFIX: &str = ".physics.json";

/// The JSON file at `path` as a `T`.
fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, SummaryError> {
    let text = std::fs::read_to_string(path).map_err(|source| SummaryError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    serde_json::from_str(&text).map_err(|source| SummaryError::Parse {
        path: path.to_path_buf(),
        source,
    })
}

fn file_stem(path: &str) -> String {
    Path::new(path)
        .file_stem()
        .map_or_else(|| path.to_string(), |s| s.to_string_lossy().into_owned())
}

impl SummaryRow {
    /// The row of the result file at `path`.
    pub fn from_result_file(path: &Path) -> Result<SummaryRow, SummaryError> {
        let r: ResultFile = read_json(path)?;
        Ok(SummaryRow {
            scene: r.scene.name,
            object: file_stem(&r.object.mesh),
            hand: r.robot.name,
            method: r.method,
            status: r.status,
            figures: Some(Figures {
                q_inf: r.q_inf.final_,
                q1: r.evaluation.as_ref().map(|e| e.q1),
                hold_directions: r.evaluation.as_ref().map(|e| {
                    // The verdict's test: the simulation; in older files the squeezed test, or the
                    // static one.
                    let hold = match (&e.simulated, e.squeezed.is_empty()) {
                        (Some(s), _) => &s.loads,
                        (None, false) => &e.squeezed,
                        (None, true) => &e.hold,
                    };
                    hold.iter().filter(|h| h.holds).count()
                }),
                holds: r.evaluation.as_ref().and_then(|e| e.holds),
                form_closure: r.evaluation.as_ref().and_then(|e| e.form_closure),
                iterations: r.iterations,
                time_s: r.timing.total_s,
                radius_m: r.parameters.radius_m,
                alpha_m2: r.parameters.alpha_m2,
                min_gap_m: r.contact.min_gap_m,
                max_penetration_m: r.collision.max_penetration_m,
                self_collision: r.collision.self_collision,
                physics: physics_beside(path)?,
            }),
            error: r.failure.as_deref().map(one_line),
        })
    }

    /// The row of an error record at `path`.
    pub fn from_error_file(path: &Path) -> Result<SummaryRow, SummaryError> {
        let e: ErrorRecord = read_json(path)?;
        Ok(SummaryRow::error(e.scene, e.error))
    }

    /// The row of a scene that could not be planned.
    pub fn error(scene: String, error: String) -> SummaryRow {
        SummaryRow {
            scene,
            object: String::new(),
            hand: String::new(),
            method: String::new(),
            status: "error".into(),
            figures: None,
            error: Some(one_line(&error)),
        }
    }

    /// Whether the scene was planned to its end (converged or at its iteration limit).
    pub fn succeeded(&self) -> bool {
        matches!(
            self.status.as_str(),
            "converged" | "max_iterations" | "judged"
        )
    }
}

/// The physics check beside the result file at `path`, if there is one (an unreadable one is
/// an error: a table must not drop a column silently).
fn physics_beside(path: &Path) -> Result<Option<Physics>, SummaryError> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let Some(run) = name.strip_suffix(RESULT_SUFFIX) else {
        return Ok(None);
    };
    let physics = path.with_file_name(format!("{run}{PHYSICS_SUFFIX}"));
    if !physics.is_file() {
        return Ok(None);
    }
    read_json(&physics).map(Some)
}

/// A message on one line (a table cell): its lines joined by spaces.
fn one_line(text: &str) -> String {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The rows of every result file and error record in `folders`, sorted by scene. A scene
/// with a result and an older error record counts as its result.
pub fn summarize(folders: &[PathBuf]) -> Result<Vec<SummaryRow>, SummaryError> {
    let mut found: Vec<(SummaryRow, PathBuf)> = Vec::new();
    let mut errors: Vec<(SummaryRow, PathBuf)> = Vec::new();
    for folder in folders {
        let entries = std::fs::read_dir(folder).map_err(|source| SummaryError::Read {
            path: folder.clone(),
            source,
        })?;
        let mut paths: Vec<PathBuf> = entries.filter_map(|e| Some(e.ok()?.path())).collect();
        paths.sort();
        for path in paths {
            let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
            match name {
                Some(n) if n.ends_with(RESULT_SUFFIX) => {
                    found.push((SummaryRow::from_result_file(&path)?, path))
                }
                Some(n) if n.ends_with(ERROR_SUFFIX) => {
                    errors.push((SummaryRow::from_error_file(&path)?, path))
                }
                _ => {}
            }
        }
    }
    found.sort_by(|a, b| a.0.scene.cmp(&b.0.scene));
    for pair in found.windows(2) {
        if pair[0].0.scene == pair[1].0.scene {
            return Err(SummaryError::Duplicate {
                scene: pair[0].0.scene.clone(),
                first: pair[0].1.clone(),
                second: pair[1].1.clone(),
            });
        }
    }
    let mut rows: Vec<SummaryRow> = found.into_iter().map(|(row, _)| row).collect();
    for (row, _) in errors {
        if !rows.iter().any(|r| r.scene == row.scene) {
            rows.push(row);
        }
    }
    rows.sort_by(|a, b| a.scene.cmp(&b.scene));
    Ok(rows)
}

/// Column names of [`to_csv`].
pub const CSV_COLUMNS: &str =
    "scene,object,hand,method,status,q_inf,q1,hold_directions,holds,form_closure,iterations,\
                               time_s,radius_m,alpha_m2,min_gap_mm,penetration_mm,\
                               self_collision,error,mujoco_held,mujoco_displacement_mm";

/// The rows as CSV ([`CSV_COLUMNS`]); empty fields where a figure is missing.
pub fn to_csv(rows: &[SummaryRow]) -> String {
    let mut out = format!("{CSV_COLUMNS}\n");
    for r in rows {
        let f = r.figures.as_ref();
        let physics = f.and_then(|f| f.physics.as_ref());
        let fields = [
            r.scene.clone(),
            r.object.clone(),
            r.hand.clone(),
            r.method.clone(),
            r.status.clone(),
            f.map_or(String::new(), |f| format!("{:e}", f.q_inf)),
            f.and_then(|f| f.q1)
                .map_or(String::new(), |q| format!("{q:e}")),
            f.and_then(|f| f.hold_directions)
                .map_or(String::new(), |n| n.to_string()),
            f.and_then(|f| f.holds)
                .map_or(String::new(), |h| h.to_string()),
            f.and_then(|f| f.form_closure)
                .map_or(String::new(), |c| c.to_string()),
            f.map_or(String::new(), |f| f.iterations.to_string()),
            f.map_or(String::new(), |f| format!("{:.3}", f.time_s)),
            f.map_or(String::new(), |f| format!("{:e}", f.radius_m)),
            f.map_or(String::new(), |f| format!("{:e}", f.alpha_m2)),
            f.map_or(String::new(), |f| format!("{:.4}", f.min_gap_m * 1e3)),
            f.map_or(String::new(), |f| {
                format!("{:.4}", f.max_penetration_m * 1e3)
            }),
            f.map_or(String::new(), |f| f.self_collision.to_string()),
            r.error.clone().unwrap_or_default(),
            physics.map_or(String::new(), |p| p.held.to_string()),
            physics.map_or(String::new(), |p| {
                format!("{:.2}", p.max_displacement_m * 1e3)
            }),
        ];
        let quoted: Vec<String> = fields.iter().map(|s| csv_field(s)).collect();
        out.push_str(&quoted.join(","));
        out.push('\n');
    }
    out
}

/// A CSV field, quoted when it holds a comma, a quote or a line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The rows as a markdown table, with a line of totals.
pub fn to_markdown(rows: &[SummaryRow]) -> String {
    let mut out = String::from(
        "| scene | object | hand | method | status | Q_inf | Q1 | holds (of 6) | verdict | form closure \
         | iterations | time (s) | min gap (mm) | penetration (mm) | self-collision \
         | MuJoCo holds (of 6) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let line = match &r.figures {
            Some(f) => format!(
                "| {} | {} | {} | {} | {} | {:.3e} | {} | {} | {} | {} | {} | {:.1} | {:.3} | {:.3} | {} | {} |\n",
                r.scene,
                r.object,
                r.hand,
                r.method,
                r.status,
                f.q_inf,
                f.q1.map_or("–".into(), |q| format!("{q:.3}")),
                f.hold_directions.map_or("–".into(), |n| n.to_string()),
                f.holds
                    .map_or("–", |h| if h { "holds" } else { "drops" }),
                f.form_closure
                    .map_or("–", |c| if c { "yes" } else { "no" }),
                f.iterations,
                f.time_s,
                f.min_gap_m * 1e3,
                f.max_penetration_m * 1e3,
                if f.self_collision { "yes" } else { "no" },
                f.physics.as_ref().map_or("–".into(), |p| p.held.to_string())
            ),
            None => format!(
                "| {} | | | | error: {} | | | | | | | | | | | |\n",
                r.scene,
                r.error.as_deref().unwrap_or("").replace('|', "\\|")
            ),
        };
        out.push_str(&line);
    }
    let planned: Vec<&Figures> = rows.iter().filter_map(|r| r.figures.as_ref()).collect();
    let holding = planned.iter().filter(|f| f.holds == Some(true)).count();
    let caging = planned
        .iter()
        .filter(|f| f.form_closure == Some(true))
        .count();
    let free = planned
        .iter()
        .filter(|f| f.max_penetration_m == 0.0 && !f.self_collision)
        .count();
    let time: f64 = planned.iter().map(|f| f.time_s).sum();
    out.push_str(&format!(
        "\n{} scenes: {} planned, {} hold (the verdict), {} in form closure, {} \
         collision-free; planning time {:.1} s in all.\n",
        rows.len(),
        planned.len(),
        holding,
        caging,
        free,
        time
    ));
    let simulated: Vec<&Physics> = planned.iter().filter_map(|f| f.physics.as_ref()).collect();
    if !simulated.is_empty() {
        let agree = planned
            .iter()
            .filter_map(|f| Some((f.physics.as_ref()?.held == 6, f.holds?)))
            .filter(|(physics, judged)| physics == judged)
            .count();
        out.push_str(&format!(
            "Physics: {} of {} simulated hold in all six directions; the evaluation's verdict \
             (holds or not) agrees on {}.\n",
            simulated.iter().filter(|p| p.held == 6).count(),
            simulated.len(),
            agree
        ));
    }
    out
}

/// Merge the results in one or more folders (e.g. a batch's shards) into one summary.
#[derive(clap::Args, Debug)]
pub struct SummarizeArgs {
    /// Folders with `*.result.json` files.
    #[arg(required = true)]
    pub folders: Vec<PathBuf>,
    /// Write `summary.csv` and `summary.md` into this folder (default: print the table).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Summarises the folders' results: printed, or written into `--out`.
pub fn run(args: SummarizeArgs) -> Result<u8, Error> {
    let rows = summarize(&args.folders)?;
    match args.out {
        Some(folder) => write_summary(&folder, &rows)?,
        None => print!("{}", to_markdown(&rows)),
    }
    Ok(exit::SUCCESS)
}

/// Writes `summary.csv` and `summary.md` of `rows` into `folder`, each whole.
pub fn write_summary(folder: &Path, rows: &[SummaryRow]) -> Result<(), Error> {
    create_folder(folder)?;
    for (name, text) in [
        ("summary.csv", to_csv(rows)),
        ("summary.md", to_markdown(rows)),
    ] {
        write_output(&folder.join(name), &text)?;
    }
    Ok(())
}
