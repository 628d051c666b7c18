//! `bench grasp`: a whole grasp's time split by phase, the phases within the total, the table's
//! medians and the CSV's columns.

use crate::common::repo;

use grasp_viz::commands::bench::{grasp_bench, grasp_csv, grasp_table};
use grasp_viz::commands::Overrides;

#[test]
fn a_grasp_is_timed_phase_by_phase_within_its_total() {
    let overrides = Overrides {
        max_iterations: Some(12),
        radius: Some(0.012),
        refine_states: Some(4),
        ..Overrides::default()
    };
    let rows = grasp_bench(
        &[repo().join("scenes/barrett_torus.toml")],
        &overrides,
        None,
    )
    .unwrap();
    assert_eq!(rows.len(), 1);
    let r = &rows[0];
    let phases = [
        r.sampling_s,
        r.phases.search_s,
        r.phases.sqp_s,
        r.phases.stage_ends_s,
        r.phases.closing_s,
        r.phases.selection_s,
        r.phases.refinement_s,
        r.phases.evaluation_s,
        r.rest_s,
    ];
    assert!(phases.iter().all(|&t| t >= 0.0), "{r:?}");
    assert!(
        r.phases.sqp_s > 0.0 && r.sampling_s > 0.0 && r.phases.evaluation_s >= 0.0,
        "{r:?}"
    );
    // The phases inside the plan are disjoint stretches of its wall time.
    let inside: f64 = phases[1..8].iter().sum();
    let wall = r.total_s - r.sampling_s;
    assert!(
        inside <= wall + 1e-6,
        "{inside} s of phases in {wall} s: {r:?}"
    );
    let sum: f64 = phases.iter().sum();
    assert!((sum - r.total_s).abs() <= 1e-9 * r.total_s, "{r:?}");
    assert!(
        r.iterations > 0 && r.approaches >= 1 && r.held.is_some(),
        "{r:?}"
    );
    let table = grasp_table(&rows);
    assert!(table.contains("median, barrett_bh282 (1)"), "{table}");
    let csv = grasp_csv(&rows);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 2, "{csv}");
    assert_eq!(lines[0].split(',').count(), lines[1].split(',').count());
    assert!(lines[0].starts_with("scene,hand,status,total_s,sampling_s"));
}

#[test]
fn against_another_build_the_two_plans_sit_side_by_side_and_agree() {
    // The other build is this one: the two results must agree but for their timings.
    let overrides = Overrides {
        max_iterations: Some(8),
        radius: Some(0.012),
        refine_states: Some(2),
        ..Overrides::default()
    };
    let binary = std::path::PathBuf::from(env!("CARGO_BIN_EXE_grasp-viz"));
    let scenes = [
        repo().join("scenes/barrett_torus.toml"),
        repo().join("scenes/barrett_bottle.toml"),
    ];
    let rows = grasp_bench(&scenes, &overrides, Some(&binary)).unwrap();
    for r in &rows {
        let against = r.against.as_ref().expect("the other build's plan");
        assert!(against.same_result, "{r:?}");
        assert!(against.total_s > 0.0 && against.this_total_s > 0.0, "{r:?}");
    }
    let table = grasp_table(&rows);
    assert!(
        table.contains("against the other build") && table.contains("2/2"),
        "{table}"
    );
    let missing = grasp_bench(
        &scenes[..1],
        &overrides,
        Some(std::path::Path::new("/no/such")),
    );
    let message = missing.unwrap_err().to_string();
    assert!(
        message.contains("--against /no/such") && message.contains("cannot run it"),
        "{message}"
    );
}
