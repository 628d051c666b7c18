//! `grasp-viz bench grasp SCENE...`: whole grasps, one at a time, each one's time split by
//! phase: loading and sampling, the search's approaches, the SQP, what the stage ends' closing
//! and judging added, the final closing, the selection, the refinement, the final evaluation,
//! and the rest; with the iterations, the approaches tried and the verdict; medians per hand.
//! With `--against BINARY`, another build (the one before a change) plans each scene too,
//! alternating with this one, and the table sets the two side by side: the plans' times, the
//! refinements', and whether the two result files agree but for their timings.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use super::BenchError;
use crate::baselines;
use crate::commands::{load, Error, Overrides};
use crate::plan::control::Control;
use crate::plan::observer::Silent;
use crate::plan::report::{PhaseSeconds, PlanReport};

/// One grasp's figures; times in s.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspBenchRow {
    pub scene: String,
    pub hand: String,
    pub status: String,
    /// Loading and sampling to the plan's end.
    pub total_s: f64,
    /// Loading the scene, the hand and the object, and sampling them.
    pub sampling_s: f64,
    /// The plan's phases (its result file's `timing.phases`).
    pub phases: PhaseSeconds,
    /// The plan's wall time that no phase accounts for (observers, bookkeeping).
    pub rest_s: f64,
    pub iterations: usize,
    /// Approaches planned from (1 without a search).
    pub approaches: usize,
    /// Gravity directions of 6 the grasp holds against (the verdict), if it was evaluated.
    pub held: Option<usize>,
    /// The other build's plan of the scene, with `--against`.
    pub against: Option<Against>,
}

/// Another build's plan of a scene: its result file's `timing`, and whether the result is this
/// build's but for the timings.
#[derive(Clone, Debug, PartialEq)]
pub struct Against {
    /// The plan's `timing.total_s` (without the loading and sampling), and this build's.
    pub total_s: f64,
    pub this_total_s: f64,
    pub refinement_s: f64,
    pub same_result: bool,
}

/// The phases of a row, in the table's order, with their headings.
const PHASES: [&str; 9] = [
    "sampling",
    "search",
    "sqp",
    "stage ends",
    "closing",
    "selection",
    "refine",
    "evaluate",
    "rest",
];

impl GraspBenchRow {
    fn phases(&self) -> [f64; 9] {
        let p = &self.phases;
        [
            self.sampling_s,
            p.search_s,
            p.sqp_s,
            p.stage_ends_s,
            p.closing_s,
            p.selection_s,
            p.refinement_s,
            p.evaluation_s,
            self.rest_s,
        ]
    }
}

/// Plans each scene (with `overrides`) on rayon's pool, one at a time, as `grasp-viz plan`
/// does, and measures it; with `against`, that binary plans it too (`plan SCENE --out ...`
/// with the same flags), first for every other scene, so drift in the machine's speed is
/// shared.
pub fn grasp_bench(
    scenes: &[PathBuf],
    overrides: &Overrides,
    against: Option<&Path>,
) -> Result<Vec<GraspBenchRow>, Error> {
    let mut rows = Vec::new();
    for (k, path) in scenes.iter().enumerate() {
        let run_other = || {
            against
                .map(|binary| plan_with(binary, path, overrides))
                .transpose()
        };
        let mut other = if k % 2 == 1 { run_other()? } else { None };
        let (mut row, report) = measured(path, overrides)?;
        if other.is_none() {
            other = run_other()?;
        }
        row.against = other.map(|(timing, result)| Against {
            total_s: timing.0,
            this_total_s: report.timing.total_s,
            refinement_s: timing.1,
            same_result: without_timing(&report.to_json()) == result,
        });
        eprintln!("{}: {:.1} s", row.scene, row.total_s);
        rows.push(row);
    }
    Ok(rows)
}

/// This build's plan of the scene at `path`, measured, and its report.
fn measured(path: &Path, overrides: &Overrides) -> Result<(GraspBenchRow, PlanReport), Error> {
    let clock = Instant::now();
    let setup = load(path, overrides, 1)?;
    let sampling_s = clock.elapsed().as_secs_f64();
    let planning = Instant::now();
    let report = baselines::plan_on_the_pool(&setup, &Control::new(), &mut Silent)?;
    let wall = planning.elapsed().as_secs_f64();
    let p = report.timing.phases.clone();
    let accounted = p.search_s
        + p.sqp_s
        + p.stage_ends_s
        + p.closing_s
        + p.selection_s
        + p.refinement_s
        + p.evaluation_s;
    let row = GraspBenchRow {
        scene: setup.scene.name.clone(),
        hand: setup.robot.name.clone(),
        status: report.status.clone(),
        total_s: sampling_s + wall,
        sampling_s,
        phases: p,
        rest_s: (wall - accounted).max(0.0),
        iterations: report.iterations,
        approaches: report.search.as_ref().map_or(1, |s| s.approaches.len()),
        held: report
            .evaluation
            .as_ref()
            .map(|e| e.judgement().directions_held),
        against: None,
    };
    Ok((row, report))
}

/// `binary plan SCENE` with the flags of `overrides`, into a temporary result file: its
/// `timing.total_s` and `timing.refinement_s`, and the result without its timings.
fn plan_with(
    binary: &Path,
    scene: &Path,
    overrides: &Overrides,
) -> Result<((f64, f64), serde_json::Value), Error> {
    let failed = |message: String| {
        Error::Bench(Box::new(BenchError::Against {
            binary: binary.to_path_buf(),
            scene: scene.to_path_buf(),
            message,
        }))
    };
    let dir = tempfile::tempdir().map_err(|e| failed(e.to_string()))?;
    let out = dir.path().join("result.json");
    let run = Command::new(binary)
        .arg("plan")
        .arg(scene)
        .args(overrides.to_args())
        .arg("--out")
        .arg(&out)
        .output()
        .map_err(|e| failed(format!("cannot run it: {e}")))?;
    if !run.status.success() {
        let stderr = String::from_utf8_lossy(&run.stderr);
        return Err(failed(format!(
            "it exited with {}: {}",
            run.status,
            stderr.lines().last().unwrap_or("")
        )));
    }
    let text = std::fs::read_to_string(&out).map_err(|e| failed(e.to_string()))?;
    let value: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| failed(format!("its result: {e}")))?;
    let seconds = |key: &str| value["timing"][key].as_f64().unwrap_or(f64::NAN);
    let timing = (seconds("total_s"), seconds("refinement_s"));
    Ok((timing, without_timing(&text)))
}

/// A result file's JSON without its `timing`.
fn without_timing(json: &str) -> serde_json::Value {
    let mut value: serde_json::Value = serde_json::from_str(json).unwrap_or_default();
    if let Some(fields) = value.as_object_mut() {
        fields.remove("timing");
    }
    value
}

/// The rows as an aligned table, then the medians per hand.
pub fn grasp_table(rows: &[GraspBenchRow]) -> String {
    let mut out = format!("{:<28} {:>7}", "scene", "total");
    for phase in PHASES {
        let _ = write!(out, " {phase:>10}");
    }
    let _ = writeln!(out, " {:>6} {:>5} {:>5}", "iters", "appr", "held");
    for r in rows {
        let _ = write!(out, "{:<28} {:>7.2}", r.scene, r.total_s);
        for t in r.phases() {
            let _ = write!(out, " {t:>10.2}");
        }
        let held = r.held.map_or("-".to_string(), |h| h.to_string());
        let _ = writeln!(out, " {:>6} {:>5} {held:>5}", r.iterations, r.approaches);
    }
    let mut hands: Vec<&str> = rows.iter().map(|r| r.hand.as_str()).collect();
    hands.sort();
    hands.dedup();
    for hand in hands {
        let of: Vec<&GraspBenchRow> = rows.iter().filter(|r| r.hand == hand).collect();
        let label = format!("median, {hand} ({})", of.len());
        let _ = write!(
            out,
            "{label:<28} {:>7.2}",
            median(of.iter().map(|r| r.total_s))
        );
        for k in 0..PHASES.len() {
            let _ = write!(out, " {:>10.2}", median(of.iter().map(|r| r.phases()[k])));
        }
        let iterations = median(of.iter().map(|r| r.iterations as f64));
        let held = of.iter().filter(|r| r.held == Some(6)).count();
        let _ = writeln!(
            out,
            " {iterations:>6.0} {:>5} {:>5}",
            "",
            format!("{held}/{}", of.len())
        );
    }
    out.push_str(&against_table(rows));
    out
}

/// The side-by-side table of `--against` (empty without): each scene's plan time (the result
/// files' `timing.total_s`) and refinement time in the other build and in this one, their
/// ratios, and whether the results agree; then the sums and the medians.
fn against_table(rows: &[GraspBenchRow]) -> String {
    let pairs: Vec<(&GraspBenchRow, &Against)> = rows
        .iter()
        .filter_map(|r| Some((r, r.against.as_ref()?)))
        .collect();
    if pairs.is_empty() {
        return String::new();
    }
    let mut out = format!(
        "\n{:<28} {:>10} {:>10} {:>7} {:>12} {:>12} {:>7} {:>5}\n",
        "against the other build",
        "plan other",
        "plan this",
        "ratio",
        "refine other",
        "refine this",
        "ratio",
        "same"
    );
    for (r, a) in &pairs {
        let _ = writeln!(
            out,
            "{:<28} {:>10.2} {:>10.2} {:>7.2} {:>12.2} {:>12.2} {:>7.2} {:>5}",
            r.scene,
            a.total_s,
            a.this_total_s,
            a.total_s / a.this_total_s,
            a.refinement_s,
            r.phases.refinement_s,
            a.refinement_s / r.phases.refinement_s,
            if a.same_result { "yes" } else { "NO" }
        );
    }
    let sum = |f: &dyn Fn(&(&GraspBenchRow, &Against)) -> f64| pairs.iter().map(f).sum::<f64>();
    let (other, this) = (sum(&|p| p.1.total_s), sum(&|p| p.1.this_total_s));
    let (other_r, this_r) = (
        sum(&|p| p.1.refinement_s),
        sum(&|p| p.0.phases.refinement_s),
    );
    let same = pairs.iter().filter(|p| p.1.same_result).count();
    let _ = writeln!(
        out,
        "{:<28} {other:>10.2} {this:>10.2} {:>7.2} {other_r:>12.2} {this_r:>12.2} {:>7.2} {:>5}",
        "sum",
        other / this,
        other_r / this_r,
        format!("{same}/{}", pairs.len())
    );
    let _ = writeln!(
        out,
        "{:<28} {:>10.2} {:>10.2} {:>7.2}",
        "median",
        median(pairs.iter().map(|p| p.1.total_s)),
        median(pairs.iter().map(|p| p.1.this_total_s)),
        median(pairs.iter().map(|p| p.1.total_s / p.1.this_total_s))
    );
    out
}

/// The rows as CSV.
pub fn grasp_csv(rows: &[GraspBenchRow]) -> String {
    let mut csv = String::from(
        "scene,hand,status,total_s,sampling_s,search_s,sqp_s,stage_ends_s,closing_s,\
         selection_s,refinement_s,evaluation_s,rest_s,iterations,approaches,held,\
         against_plan_s,this_plan_s,against_refinement_s,same_result\n",
    );
    for r in rows {
        let _ = write!(csv, "{},{},{},{}", r.scene, r.hand, r.status, r.total_s);
        for t in r.phases() {
            let _ = write!(csv, ",{t}");
        }
        let held = r.held.map_or(String::new(), |h| h.to_string());
        let against = r.against.as_ref().map_or(",,,".to_string(), |a| {
            format!(
                "{},{},{},{}",
                a.total_s, a.this_total_s, a.refinement_s, a.same_result
            )
        });
        let _ = writeln!(csv, ",{},{},{held},{against}", r.iterations, r.approaches);
    }
    csv
}

/// The median of `values` (the mean of the middle two for an even count; NaN for none).
fn median(values: impl Iterator<Item = f64>) -> f64 {
    let mut v: Vec<f64> = values.collect();
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_median_of_an_even_count_is_the_middle_mean() {
        assert_eq!(median([3.0, 1.0, 2.0].into_iter()), 2.0);
        assert_eq!(median([4.0, 1.0, 3.0, 2.0].into_iter()), 2.5);
        assert!(median(std::iter::empty()).is_nan());
    }
}
