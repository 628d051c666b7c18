//! `grasp-viz compare`: two results side by side, the set-up's differences named.

use crate::common;

#[test]
fn compare_names_the_alpha_that_differs_and_nothing_in_a_file_against_itself() {
    let dir = tempfile::tempdir().unwrap();
    let golden = common::repo().join("tests/golden/barrett_mug.r10.i40.json");
    let mut result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&golden).unwrap()).unwrap();
    result["parameters"]["alpha_m2"] = serde_json::json!(5e-4);
    let other = dir.path().join("other.result.json");
    std::fs::write(&other, serde_json::to_string_pretty(&result).unwrap()).unwrap();
    let (a, b) = (golden.display().to_string(), other.display().to_string());

    let (code, stdout, stderr) = common::grasp_viz(&["compare", &a, &b]);
    assert_eq!(code, Some(0), "{stderr}");
    let line = stdout
        .lines()
        .find(|l| l.contains("parameters.alpha_m2"))
        .unwrap_or_else(|| panic!("no alpha line:\n{stdout}"));
    assert!(
        line.starts_with('≠') && line.contains("0.001") && line.contains("5.00000e-4"),
        "{line}"
    );
    assert!(
        stdout.contains("1 of the fields differ; in the set-up: parameters.alpha_m2"),
        "{stdout}"
    );
    // Equal fields are listed unmarked, and only with --changed left out.
    assert!(
        stdout.lines().any(|l| l.starts_with("  evaluation.q1 ")),
        "{stdout}"
    );
    let (_, changed, _) = common::grasp_viz(&["compare", &a, &b, "--changed"]);
    assert_eq!(changed.lines().count(), 4, "{changed}");

    let (_, itself, _) = common::grasp_viz(&["compare", &a, &a]);
    assert!(
        itself.contains("0 of the fields differ; in the set-up: none"),
        "{itself}"
    );

    let (code, _, stderr) = common::grasp_viz(&["compare", &a, "absent.result.json"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("absent.result.json"), "{stderr}");
}
