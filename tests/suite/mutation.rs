//! Mutation test of the input parsers: thousands of random byte flips, truncations and splices of
//! the bundled scene, URDF and mesh files. Every mutant must be read or rejected with an error
//! that names its file; none may panic. Bounded in time per format, so it stays quick.

use crate::common;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use grasp_viz::model::mesh::{normalize, TriMesh};
use grasp_viz::model::robot::Robot;
use grasp_viz::model::scene::Scene;
use grasp_viz::util::rng::SplitMix64;

/// Mutants tried per input at most, and the time spent per input at most.
const CASES: usize = 1500;
const BUDGET: Duration = Duration::from_secs(6);

/// One random mutation of `bytes`: flip a few bytes, truncate, splice a chunk elsewhere,
/// delete a chunk, or duplicate a line.
fn mutate(bytes: &[u8], rng: &mut SplitMix64) -> Vec<u8> {
    let mut out = bytes.to_vec();
    let len = out.len().max(1);
    let at = |rng: &mut SplitMix64| (rng.next_u64() % len as u64) as usize;
    match rng.next_u64() % 5 {
        0 => {
            for _ in 0..1 + rng.next_u64() % 4 {
                let i = at(rng).min(out.len().saturating_sub(1));
                if let Some(b) = out.get_mut(i) {
                    *b ^= 1 << (rng.next_u64() % 8);
                }
            }
        }
        1 => out.truncate(at(rng)),
        2 => {
            let (from, to) = (at(rng), at(rng));
            let n = (rng.next_u64() % 64) as usize;
            let chunk: Vec<u8> = out.iter().skip(from).take(n).copied().collect();
            let to = to.min(out.len());
            out.splice(to..to, chunk);
        }
        3 => {
            let from = at(rng).min(out.len());
            let to = (from + (rng.next_u64() % 256) as usize).min(out.len());
            out.drain(from..to);
        }
        _ => {
            // A copy of a random line, or a digit replaced by a sign, a letter or a huge number.
            let i = at(rng).min(out.len());
            let replacement: &[u8] = match rng.next_u64() % 4 {
                0 => b"-",
                1 => b"nan",
                2 => b"1e308",
                _ => b"99999999999",
            };
            out.splice(i..i, replacement.iter().copied());
        }
    }
    out
}

/// Runs `check` on mutants of `original` until the case count or the time budget is reached;
/// returns the number of cases.
fn fuzz(
    name: &str,
    original: &[u8],
    seed: u64,
    mut check: impl FnMut(&[u8]) -> Result<(), String>,
) -> usize {
    let mut rng = SplitMix64::new(seed);
    let clock = Instant::now();
    let mut cases = 0;
    while cases < CASES && clock.elapsed() < BUDGET {
        let mutant = mutate(original, &mut rng);
        match catch_unwind(AssertUnwindSafe(|| check(&mutant))) {
            Ok(Ok(())) => {}
            Ok(Err(e)) => panic!("{name}, case {cases}: {e}"),
            Err(_) => panic!(
                "{name}, case {cases}: the parser panicked on this input:\n{}",
                String::from_utf8_lossy(&mutant)
            ),
        }
        cases += 1;
    }
    eprintln!(
        "{name}: {cases} mutants, {:.1} s",
        clock.elapsed().as_secs_f64()
    );
    cases
}

/// An error must name the file it is about.
fn names(message: &str, file: &Path) -> Result<(), String> {
    if message.contains(&file.display().to_string()) {
        Ok(())
    } else {
        Err(format!(
            "the error does not name {}: {message}",
            file.display()
        ))
    }
}

#[test]
fn mutated_scenes_are_read_or_rejected_by_name() {
    let path = common::repo().join("scenes/barrett_mug.toml");
    let original = std::fs::read(&path).unwrap();
    let cases = fuzz("scene", &original, 1, |bytes| {
        let text = String::from_utf8_lossy(bytes);
        match Scene::parse(&text, &path) {
            Ok(_) => Ok(()),
            Err(e) => names(&e.to_string(), &path),
        }
    });
    assert!(cases >= 100, "only {cases} cases ran");
}

/// Copies a robot folder (URDF and its meshes) into a temporary folder and returns the URDF's
/// path there, so mutants can be written beside the meshes they refer to.
fn robot_copy(dir: &Path, urdf: &Path) -> PathBuf {
    let source = urdf.parent().unwrap();
    copy_dir(source, dir);
    dir.join(urdf.file_name().unwrap())
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

fn fuzz_urdf(name: &str, urdf: &Path, seed: u64) -> usize {
    let dir = tempfile::tempdir().unwrap();
    let copy = robot_copy(dir.path(), urdf);
    let original = std::fs::read(&copy).unwrap();
    let mutant_path = dir.path().join("mutant.urdf");
    fuzz(name, &original, seed, |bytes| {
        std::fs::write(&mutant_path, bytes).unwrap();
        match Robot::load(&mutant_path) {
            Ok(_) => Ok(()),
            Err(e) => names(&e.to_string(), &mutant_path),
        }
    })
}

#[test]
#[ignore = "slow tier: `cargo test --release -- --ignored` (CI runs it)"]
fn mutated_urdfs_are_read_or_rejected_by_name() {
    let barrett = fuzz_urdf(
        "barrett urdf",
        &common::repo().join("robots/barrett/barrett.urdf"),
        2,
    );
    let shadow = fuzz_urdf(
        "shadow urdf",
        &common::repo().join("robots/shadow/shadow_hand_right.urdf"),
        3,
    );
    assert!(
        barrett >= 50 && shadow >= 50,
        "{barrett} and {shadow} cases"
    );
}

/// Loads and normalises a mutated mesh written as `file`.
fn fuzz_mesh(name: &str, original: &[u8], extension: &str, seed: u64) -> usize {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join(format!("mutant.{extension}"));
    fuzz(name, original, seed, |bytes| {
        std::fs::write(&file, bytes).unwrap();
        let loaded = TriMesh::load(&file).and_then(|m| {
            normalize(&m, 0.1).map_err(|e| e.with_origin(file.display().to_string()))
        });
        match loaded {
            Ok(_) => Ok(()),
            Err(e) => names(&e.to_string(), &file),
        }
    })
}

#[test]
#[ignore = "slow tier: `cargo test --release -- --ignored` (CI runs it)"]
fn mutated_meshes_are_read_or_rejected_by_name() {
    let repo = common::repo();
    let obj = std::fs::read(repo.join("objects/torus.obj")).unwrap();
    let stl = std::fs::read(repo.join("objects/bottle.stl")).unwrap();
    let dae = COLLADA.as_bytes();
    let counts = [
        fuzz_mesh("obj", &obj, "obj", 4),
        fuzz_mesh("stl", &stl, "stl", 5),
        fuzz_mesh("dae", dae, "dae", 6),
    ];
    assert!(counts.iter().all(|&c| c >= 50), "cases: {counts:?}");
}

/// A malformed COLLADA file that makes mesh-loader panic (an index past the vertex count) is an
/// error naming the file, and the panic message does not reach the user's terminal.
#[test]
fn a_malformed_collada_file_prints_no_panic() {
    let dir = tempfile::tempdir().unwrap();
    let broken = COLLADA.replace("<p>0 1 2 0 2 3</p>", "<p>0 1 2 0 2 7</p>");
    std::fs::write(dir.path().join("broken.dae"), broken).unwrap();
    let urdf = common::repo().join("robots/barrett/barrett.urdf");
    let scene = format!(
        "[robot]\nurdf = \"{}\"\nbase_translation = [0.0, 0.0, -0.5]\n[object]\nmesh = \"broken.dae\"\nsize = 0.1\n",
        urdf.display()
    );
    std::fs::write(dir.path().join("scene.toml"), scene).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .arg("inspect")
        .arg(dir.path().join("scene.toml"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(grasp_viz::commands::exit::BAD_INPUT as i32),
        "{err}"
    );
    assert!(
        err.contains("broken.dae") && err.contains("COLLADA"),
        "{err}"
    );
    assert!(
        !err.contains("panicked"),
        "a panic message reached stderr: {err}"
    );
}

/// A small COLLADA document: a unit square (two triangles) in millimetres under a node
/// transform.
const COLLADA: &str = r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="g" name="g"><mesh>
      <source id="g-pos">
        <float_array id="g-pos-array" count="12">0 0 0 10 0 0 10 10 0 0 10 5</float_array>
        <technique_common><accessor source="#g-pos-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="g-vtx"><input semantic="POSITION" source="#g-pos"/></vertices>
      <triangles count="2"><input semantic="VERTEX" source="#g-vtx" offset="0"/><p>0 1 2 0 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">
      <node id="n" name="n">
        <translate>1 2 3</translate>
        <rotate>0 0 1 90</rotate>
        <instance_geometry url="#g"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
"##;
