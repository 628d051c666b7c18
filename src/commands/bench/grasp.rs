//! `grasp-viz bench grasp SCENE...`: whole grasps, one at a time, each one's time split by
//! phase: loading and sampling, the search's approaches, the SQP, what the stage ends' closing
//! and judging added, the final closing, the selection, the refinement, the final evaluation,
//! and the rest; with the iterations, the approaches tried and the verdict; medians per hand.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use crate::baselines;
use crate::commands::{load, Error, Overrides};
use crate::plan::control::Control;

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
    pub search_s: f64,
    pub sqp_s: f64,
    pub stage_ends_s: f64,
    pub closing_s: f64,
    pub selection_s: f64,
    pub refinement_s: f64,
    pub evaluation_s: f64,
    /// The plan's wall time that no phase accounts for (observers, bookkeeping).
    pub rest_s: f64,
    pub iterations: usize,
    /// Approaches planned from (1 without a search).
    pub approaches: usize,
    /// Gravity directions of 6 the grasp holds against (the verdict), if it was evaluated.
    pub held: Option<usize>,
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
        [
            self.sampling_s,
            self.search_s,
            self.sqp_s,
            self.stage_ends_s,
            self.closing_s,
            self.selection_s,
            self.refinement_s,
            self.evaluation_s,
            self.rest_s,
        ]
    }
}

/// Plans each scene (with `overrides`) on rayon's pool, one at a time, as `grasp-viz plan`
/// does, and measures it.
pub fn grasp_bench(scenes: &[PathBuf], overrides: &Overrides) -> Result<Vec<GraspBenchRow>, Error> {
    let mut rows = Vec::new();
    for path in scenes {
        let clock = Instant::now();
        let setup = load(path, overrides, 1)?;
        let sampling_s = clock.elapsed().as_secs_f64();
        let planning = Instant::now();
        let report = baselines::plan_on_the_pool(&setup, &Control::new(), &mut |_| {})?;
        let wall = planning.elapsed().as_secs_f64();
        let p = &report.timing.phases;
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
            search_s: p.search_s,
            sqp_s: p.sqp_s,
            stage_ends_s: p.stage_ends_s,
            closing_s: p.closing_s,
            selection_s: p.selection_s,
            refinement_s: p.refinement_s,
            evaluation_s: p.evaluation_s,
            rest_s: (wall - accounted).max(0.0),
            iterations: report.iterations,
            approaches: report.search.as_ref().map_or(1, |s| s.approaches.len()),
            held: report
                .evaluation
                .as_ref()
                .map(|e| e.judgement().directions_held),
        };
        eprintln!("{}: {:.1} s", row.scene, row.total_s);
        rows.push(row);
    }
    Ok(rows)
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
    out
}

/// The rows as CSV.
pub fn grasp_csv(rows: &[GraspBenchRow]) -> String {
    let mut csv = String::from(
        "scene,hand,status,total_s,sampling_s,search_s,sqp_s,stage_ends_s,closing_s,\
         selection_s,refinement_s,evaluation_s,rest_s,iterations,approaches,held\n",
    );
    for r in rows {
        let _ = write!(csv, "{},{},{},{}", r.scene, r.hand, r.status, r.total_s);
        for t in r.phases() {
            let _ = write!(csv, ",{t}");
        }
        let held = r.held.map_or(String::new(), |h| h.to_string());
        let _ = writeln!(csv, ",{},{},{held}", r.iterations, r.approaches);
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
