//! The object generator (`examples/generate_objects`): it writes the same bytes on every run,
//! those bytes are the files in `objects/`, and every object loads at a size a hand can hold.

use crate::common;

use grasp_viz::model::mesh::TriMesh;

#[path = "../../examples/generate_objects/generator/mod.rs"]
#[allow(dead_code)] // the generator's helpers serve objects this test does not inspect one by one
mod generator;

#[test]
fn the_generator_is_deterministic_and_objects_are_up_to_date() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let written = generator::write_all(a.path()).unwrap();
    generator::write_all(b.path()).unwrap();
    assert_eq!(written.len(), 20, "the benchmark has 20 objects");
    for s in &written {
        let first = std::fs::read(a.path().join(s.file)).unwrap();
        assert_eq!(
            first,
            std::fs::read(b.path().join(s.file)).unwrap(),
            "{}: two runs differ",
            s.file
        );
        assert_eq!(
            first,
            std::fs::read(common::repo().join("objects").join(s.file)).unwrap(),
            "objects/{} is not what the generator writes: run `cargo run --release --example \
             generate_objects`",
            s.file
        );
        // No temporary file is left behind.
        assert!(!a.path().join(format!("{}.tmp", s.file)).exists());
        // Real-world sizes: from a 5 cm pipe to a 31 cm ladle, and a positive volume (the
        // generator has checked that every piece is closed, manifold and wound outward).
        let largest = s.extent.iter().cloned().fold(0.0, f64::max);
        assert!((0.04..=0.32).contains(&largest), "{}: {largest} m", s.file);
        assert!(
            s.volume > 0.0 && s.triangles > 0 && s.vertices > 0,
            "{}",
            s.file
        );
        // The crate's loader reads it with the same counts.
        let mesh = TriMesh::load(&a.path().join(s.file)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(mesh.triangles.len(), s.triangles, "{}", s.file);
    }
}
