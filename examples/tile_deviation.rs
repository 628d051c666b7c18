//! How far the MJCF export's collision geometry of an object reaches outside its exact mesh:
//! the convex tiles of `grasp_viz::judge::export::tiles` (what `grasp-viz export mjcf` writes) against
//! the V-HACD convex decomposition it replaced.
//!
//! ```text
//! cargo run --release --example tile_deviation                      # every scene's object
//! cargo run --release --example tile_deviation -- MESH SIZE [MESH SIZE ...]
//! ```
//!
//! Each object is normalised to SIZE m (by default every mesh of `scenes/*.toml` at its scene's
//! `object.size`).
//! Every convex part is measured on its hull vertices and on samples of each hull face at most
//! [`SPACING`] apart for the tiles (twice as fine as the tiler's own 1 mm check), 2 mm for
//! V-HACD's parts: a point's outward deviation is its distance to the mesh when it is outside,
//! 0 inside. Inside is decided by parry's pseudo-normal test, and by the generalised winding
//! number (right for the mug's handle, a second shell whose ends lie in the cup wall) for a
//! point that test puts more than 0.2 mm outside. It prints per object and method the part
//! count, the largest deviation (mm) and the sampled points outside by more than 0.2 mm (the
//! tiles' tolerance).

use std::path::{Path, PathBuf};
use std::time::Instant;

use grasp_viz::judge::export::tiles::{face_samples, surface_tiles, winding_number, TileParams};
use grasp_viz::model::collision::ObjectShape;
use grasp_viz::model::mesh::{self, NormalizedMesh, TriMesh};
use grasp_viz::model::scene::Scene;
use nalgebra::Point3;
use parry3d_f64::transformation::vhacd::{VHACDParameters, VHACD};
use rayon::prelude::*;

/// Sampling of a tile's faces, m (`face_samples`; 2 mm on V-HACD's parts, whose
/// deviation is millimetres). Between samples a flat face over a surface of curvature radius
/// `R` can stand out by `spacing² / 8R` more: 3 µm for the torus tube's R = 1 cm.
const SPACING: f64 = 0.0005;

/// Points farther than this outside the surface by parry's pseudo-normal test get the winding
/// number (m): nearer ones count as outside as they are, which can only overstate a deviation
/// (the pseudo-normal test never calls an outside point inside, see `export::tiles`).
const CHECK_BEYOND: f64 = 0.0002;

/// The largest outward deviation (m) and the count of points beyond `limit`, of `points`.
fn deviation(
    object: &TriMesh,
    shape: &ObjectShape,
    points: &[Point3<f64>],
    limit: f64,
) -> (f64, usize) {
    points
        .par_iter()
        .map(|p| {
            let projection = shape.project(p);
            let distance = (projection.point - p).norm();
            let outside = !projection.is_inside
                && (distance <= CHECK_BEYOND || winding_number(object, p) < 0.5);
            let d = if outside { distance } else { 0.0 };
            (d, usize::from(d > limit))
        })
        .reduce(|| (0.0, 0), |a, b| (a.0.max(b.0), a.1 + b.1))
}

/// A hull's vertices and its face samples (`export::tiles::face_samples`).
fn hull_points(hull: &TriMesh, spacing: f64) -> Vec<Point3<f64>> {
    let mut points = hull.vertices.clone();
    points.extend(face_samples(hull, spacing));
    points
}

/// V-HACD's parts as main exported them before the tiles (32 hulls at most, hulls of the
/// original triangles of each part).
fn vhacd_parts(mesh: &TriMesh) -> Vec<TriMesh> {
    let params = VHACDParameters {
        max_convex_hulls: 32,
        ..VHACDParameters::default()
    };
    VHACD::decompose(&params, &mesh.vertices, &mesh.triangles, true)
        .compute_exact_convex_hulls(&mesh.vertices, &mesh.triangles)
        .into_iter()
        .map(|(vertices, triangles)| TriMesh {
            vertices,
            triangles,
        })
        .filter(|part| part.signed_volume() > 0.0)
        .collect()
}

/// Prints one line: the method, its parts, the largest deviation and the share beyond 0.2 mm.
fn report(method: &str, object: &NormalizedMesh, parts: &[TriMesh], spacing: f64, seconds: f64) {
    let shape = ObjectShape::new(&object.mesh).expect("a mesh parry can query");
    let points: Vec<Point3<f64>> = parts.iter().flat_map(|p| hull_points(p, spacing)).collect();
    let limit = TileParams::default().tolerance;
    let (largest, beyond) = deviation(&object.mesh, &shape, &points, limit);
    println!(
        "  {method:<6} {:5} parts in {seconds:6.1} s: largest outward deviation {:8.4} mm, \
         {beyond} of {} points ({:.3} %) beyond {} mm",
        parts.len(),
        largest * 1e3,
        points.len(),
        100.0 * beyond as f64 / points.len() as f64,
        limit * 1e3
    );
}

/// The object and size of every scene in `scenes/` (each mesh once, at its first scene's size,
/// in file-name order).
fn bundled_objects() -> Vec<(PathBuf, f64)> {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)
        .expect("the scenes folder")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    let mut objects: Vec<(PathBuf, f64)> = Vec::new();
    for file in files {
        let scene = Scene::load(&file).unwrap_or_else(|e| panic!("{e}"));
        if !objects.iter().any(|(mesh, _)| *mesh == scene.object.mesh) {
            objects.push((scene.object.mesh, scene.object.size));
        }
    }
    objects
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let objects: Vec<(PathBuf, f64)> = if args.is_empty() {
        bundled_objects()
    } else {
        args.chunks(2)
            .map(|pair| match pair {
                [mesh, size] => (PathBuf::from(mesh), size.parse().expect("SIZE in metres")),
                _ => panic!("give MESH SIZE pairs"),
            })
            .collect()
    };
    for (path, size) in objects {
        let loaded = TriMesh::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let object = mesh::normalize(&loaded, size).unwrap_or_else(|e| panic!("{e}"));
        println!(
            "{} at {size} m ({} triangles)",
            path.display(),
            object.mesh.triangles.len()
        );
        let began = Instant::now();
        let tiling = surface_tiles(&object.mesh, &TileParams::default()).expect("tiles");
        let seconds = began.elapsed().as_secs_f64();
        report("tiles", &object, &tiling.tiles, SPACING, seconds);
        println!(
            "         (the tiler's own check: {:.4} mm, {} triangles uncovered)",
            tiling.max_outside * 1e3,
            tiling.uncovered
        );
        let began = Instant::now();
        let parts = vhacd_parts(&object.mesh);
        let seconds = began.elapsed().as_secs_f64();
        report("V-HACD", &object, &parts, 4.0 * SPACING, seconds);
    }
}
