//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test binary uses a different subset

use std::path::PathBuf;

use grasp_viz::model::mesh::TriMesh;
use grasp_viz::util::rng::SplitMix64;
use nalgebra::Point3;

/// The repository root.
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A third-party hand description in `../shared/fixtures/robots/` (present in CI beside the
/// clone). `None`, with a note on stderr, when it is absent.
pub fn fixture(relative: &str) -> Option<PathBuf> {
    let path = repo().join("../shared/fixtures/robots").join(relative);
    if path.is_file() {
        Some(path)
    } else {
        eprintln!(
            "SKIPPED: fixture {} is absent (expected at ../shared/fixtures/robots)",
            path.display()
        );
        None
    }
}

/// A small deterministic generator for random test configurations: the crate's SplitMix64.
pub struct TestRng(SplitMix64);

impl TestRng {
    pub fn new(seed: u64) -> Self {
        TestRng(SplitMix64::new(seed))
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.0.uniform()
    }
}

/// Corners of the box `[lo, hi]` by bits (x, y, z) of the index.
pub fn box_corners(lo: Point3<f64>, hi: Point3<f64>) -> Vec<Point3<f64>> {
    (0..8)
        .map(|i| {
            let pick = |bit: usize, l: f64, h: f64| if i & bit == 0 { l } else { h };
            Point3::new(
                pick(1, lo.x, hi.x),
                pick(2, lo.y, hi.y),
                pick(4, lo.z, hi.z),
            )
        })
        .collect()
}

/// The six faces of `box_corners` as quads, counter-clockwise seen from outside.
pub const BOX_QUADS: [[u32; 4]; 6] = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
];

/// A closed box with shared vertices and outward orientation.
pub fn box_mesh(lo: Point3<f64>, hi: Point3<f64>) -> TriMesh {
    TriMesh {
        vertices: box_corners(lo, hi),
        triangles: BOX_QUADS
            .iter()
            .flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]])
            .collect(),
    }
}

/// Runs the grasp-viz binary in the repository with `args`: its exit code, stdout and stderr.
pub fn grasp_viz(args: &[&str]) -> (Option<i32>, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .current_dir(repo())
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
