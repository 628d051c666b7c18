//! `cargo bench --bench collision -- [SCENE...] [--poses N]`: the exact object-to-hull distance
//! measured three ways side by side in one run, on every link hull of each scene's hand at random
//! poses near the object's surface (a random mesh vertex, an offset of up to 4 cm, a random
//! rotation):
//! - parry's mesh-to-shape distance, `parry3d_f64::query::distance` (the reference);
//! - `ObjectShape::distance`, the same figure by the bounded search;
//! - `ObjectShape::distance_within` at the scene's barrier reach (`barrier.object_d0`), which is
//!   what the barriers of every SQP trial and the closing stage ask.
//!
//! Each time is the best of three passes over all the queries. Without a scene it measures every
//! bundled scene.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use grasp_viz::model::scene::Scene;
use grasp_viz::plan::setup::Setup;
use grasp_viz::util::rng::SplitMix64;
use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use parry3d_f64::shape::{TriMesh as ParryTriMesh, TriMeshFlags};

/// The best of three passes, seconds, and what the last pass returned.
fn best_of_three<T>(mut pass: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut result = pass();
    for _ in 0..3 {
        let start = Instant::now();
        result = pass();
        best = best.min(start.elapsed().as_secs_f64());
    }
    (best, result)
}

fn run() -> Result<(), String> {
    let mut scenes = Vec::new();
    let mut poses = 200usize;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--bench" => {}
            "--poses" => {
                poses = args
                    .next()
                    .ok_or("--poses needs a value")?
                    .parse()
                    .map_err(|e| format!("--poses: {e}"))?
            }
            other if !other.starts_with("--") => scenes.push(PathBuf::from(other)),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    if scenes.is_empty() {
        let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes"));
        let mut found: Vec<PathBuf> = std::fs::read_dir(&dir)
            .map_err(|e| format!("{}: {e}", dir.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        found.sort();
        scenes = found;
    }
    println!(
        "{:<22} {:>9} {:>7} {:>13} {:>13} {:>7} {:>13} {:>7} {:>10}",
        "scene",
        "triangles",
        "queries",
        "parry us/q",
        "distance us/q",
        "ratio",
        "within us/q",
        "ratio",
        "max diff m"
    );
    let (mut total_parry, mut total_within) = (0.0, 0.0);
    for path in &scenes {
        let scene = Scene::load(path).map_err(|e| e.to_string())?;
        let reach = scene.object_d0();
        let setup = Setup::load(scene).map_err(|e| e.to_string())?;
        let mesh = &setup.object.mesh;
        let flags = TriMeshFlags::MERGE_DUPLICATE_VERTICES
            | TriMeshFlags::DELETE_DEGENERATE_TRIANGLES
            | TriMeshFlags::ORIENTED;
        let reference =
            ParryTriMesh::with_flags(mesh.vertices.clone(), mesh.triangles.clone(), flags)
                .map_err(|e| format!("{e:?}"))?;
        let mut rng = SplitMix64::new(1);
        let mut queries = Vec::new();
        for hull in setup.robot.links.iter().filter_map(|l| l.hull.as_ref()) {
            for _ in 0..poses {
                let vertex = (rng.uniform() * mesh.vertices.len() as f64) as usize;
                let offset = Vector3::new(rng.symmetric(), rng.symmetric(), rng.symmetric())
                    * (0.04 * rng.uniform());
                let rotation = UnitQuaternion::from_scaled_axis(
                    Vector3::new(rng.symmetric(), rng.symmetric(), rng.symmetric()) * 3.0,
                );
                let at = mesh.vertices[vertex.min(mesh.vertices.len() - 1)] + offset;
                queries.push((hull, Isometry3::from_parts(at.coords.into(), rotation)));
            }
        }
        let object = &setup.object_shape;
        let (parry_s, parry) = best_of_three(|| {
            queries
                .iter()
                .map(|(hull, pose)| {
                    parry3d_f64::query::distance(
                        &Isometry3::identity(),
                        &reference,
                        pose,
                        &hull.polyhedron,
                    )
                    .unwrap_or(0.0)
                })
                .collect::<Vec<f64>>()
        });
        let (distance_s, distance) = best_of_three(|| {
            queries
                .iter()
                .map(|(hull, pose)| object.distance(hull, pose))
                .collect::<Vec<f64>>()
        });
        let (within_s, _) = best_of_three(|| {
            queries
                .iter()
                .map(|(hull, pose)| object.distance_within(hull, pose, reach))
                .collect::<Vec<Option<f64>>>()
        });
        // The reference does not test containment: compare where it found a gap and the
        // bounded search did too (a hull wholly inside reads 0 there).
        let max_diff = parry
            .iter()
            .zip(&distance)
            .filter(|(p, d)| **p > 0.0 && **d > 0.0)
            .map(|(p, d)| (p - d).abs())
            .fold(0.0, f64::max);
        let per_query = |s: f64| 1e6 * s / queries.len() as f64;
        println!(
            "{:<22} {:>9} {:>7} {:>13.2} {:>13.2} {:>7.1} {:>13.2} {:>7.1} {:>10.1e}",
            path.file_stem().unwrap_or_default().to_string_lossy(),
            mesh.triangles.len(),
            queries.len(),
            per_query(parry_s),
            per_query(distance_s),
            parry_s / distance_s,
            per_query(within_s),
            parry_s / within_s,
            max_diff
        );
        total_parry += parry_s;
        total_within += within_s;
    }
    println!(
        "all scenes: distance_within at the barrier reach {:.1} times faster than parry's distance",
        total_parry / total_within
    );
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
