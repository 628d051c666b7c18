//! Tests of `grasp_viz::model::mesh`. Every mesh file is generated inside its test, in a temporary
//! directory.

use std::{
    f64::consts::PI,
    fmt::Write as _,
    fs,
    path::{Path, PathBuf},
};

use grasp_viz::model::mesh::{
    normalize, poisson_disk, CentreKind, MeshError, SurfaceSamples, TriMesh,
    EXPECTED_AREA_PER_SAMPLE_FACTOR, IN_MEMORY,
};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tempfile::TempDir;

use crate::common::{box_corners, box_mesh, BOX_QUADS};

mod sampling;

// ---------------------------------------------------------------------------------------------
// Test meshes and writers

/// A cube of side `side` centred at the origin.
fn cube(side: f64) -> TriMesh {
    let h = side / 2.0;
    box_mesh(Point3::new(-h, -h, -h), Point3::new(h, h, h))
}

/// A UV sphere of radius `radius` centred at the origin, outward oriented.
fn uv_sphere(radius: f64, rings: u32, segments: u32) -> TriMesh {
    let mut vertices = vec![Point3::new(0.0, 0.0, radius)];
    for j in 1..rings {
        let theta = PI * f64::from(j) / f64::from(rings);
        for k in 0..segments {
            let phi = 2.0 * PI * f64::from(k) / f64::from(segments);
            vertices.push(Point3::new(
                radius * theta.sin() * phi.cos(),
                radius * theta.sin() * phi.sin(),
                radius * theta.cos(),
            ));
        }
    }
    let south = vertices.len() as u32;
    vertices.push(Point3::new(0.0, 0.0, -radius));
    let ring = |j: u32, k: u32| 1 + (j - 1) * segments + k % segments;
    let mut triangles = Vec::new();
    for k in 0..segments {
        triangles.push([0, ring(1, k), ring(1, k + 1)]);
        for j in 1..rings - 1 {
            let (u0, u1, l0, l1) = (
                ring(j, k),
                ring(j, k + 1),
                ring(j + 1, k),
                ring(j + 1, k + 1),
            );
            triangles.push([u0, l0, l1]);
            triangles.push([u0, l1, u1]);
        }
        triangles.push([south, ring(rings - 1, k + 1), ring(rings - 1, k)]);
    }
    TriMesh {
        vertices,
        triangles,
    }
}

fn corners(mesh: &TriMesh) -> impl Iterator<Item = [Point3<f64>; 3]> + '_ {
    (0..mesh.triangles.len()).map(|i| mesh.triangle(i).unwrap())
}

fn write_binary_stl(path: &Path, mesh: &TriMesh) {
    let mut bytes = vec![0u8; 80];
    bytes.extend((mesh.triangles.len() as u32).to_le_bytes());
    for t in corners(mesh) {
        bytes.extend([0f32; 3].iter().flat_map(|c| c.to_le_bytes()));
        for p in t {
            bytes.extend(
                [p.x, p.y, p.z]
                    .iter()
                    .flat_map(|&c| (c as f32).to_le_bytes()),
            );
        }
        bytes.extend([0u8; 2]);
    }
    fs::write(path, bytes).unwrap();
}

fn write_ascii_stl(path: &Path, mesh: &TriMesh) {
    let mut text = String::from("solid test\n");
    for t in corners(mesh) {
        text.push_str("  facet normal 0 0 0\n    outer loop\n");
        for p in t {
            writeln!(text, "      vertex {} {} {}", p.x, p.y, p.z).unwrap();
        }
        text.push_str("    endloop\n  endfacet\n");
    }
    text.push_str("endsolid test\n");
    fs::write(path, text).unwrap();
}

fn tmp() -> TempDir {
    tempfile::tempdir().unwrap()
}

fn write(dir: &TempDir, name: &str, content: &str) -> PathBuf {
    let path = dir.path().join(name);
    fs::write(&path, content).unwrap();
    path
}

fn assert_close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{a} != {b} (tolerance {tol})");
}

fn assert_points_close(a: &Point3<f64>, b: &Point3<f64>, tol: f64) {
    assert!((a - b).norm() <= tol, "{a} != {b} (tolerance {tol})");
}

/// Area-weighted centroid of the surface.
fn area_centroid(mesh: &TriMesh) -> Point3<f64> {
    let (mut sum, mut area) = (Vector3::zeros(), 0.0);
    for [a, b, c] in corners(mesh) {
        let da = (b - a).cross(&(c - a)).norm() / 2.0;
        sum += (a.coords + b.coords + c.coords) * (da / 3.0);
        area += da;
    }
    (sum / area).into()
}

/// `n` area-uniform random points on the surface.
fn random_surface_points(mesh: &TriMesh, n: usize, seed: u64) -> Vec<Point3<f64>> {
    let tris: Vec<_> = corners(mesh).collect();
    let areas: Vec<f64> = tris
        .iter()
        .map(|[a, b, c]| (b - a).cross(&(c - a)).norm() / 2.0)
        .collect();
    let total: f64 = areas.iter().sum();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let mut target = rng.random::<f64>() * total;
            let k = areas
                .iter()
                .position(|&a| {
                    target -= a;
                    target < 0.0
                })
                .unwrap_or(tris.len() - 1);
            let (mut u, mut v) = (rng.random::<f64>(), rng.random::<f64>());
            if u + v > 1.0 {
                (u, v) = (1.0 - u, 1.0 - v);
            }
            let [a, b, c] = tris[k];
            a + (b - a) * u + (c - a) * v
        })
        .collect()
}

fn min_distance(points: &[Point3<f64>]) -> f64 {
    let mut min = f64::INFINITY;
    for (i, p) in points.iter().enumerate() {
        for q in &points[i + 1..] {
            min = min.min((p - q).norm());
        }
    }
    min
}

fn error_text(result: Result<impl std::fmt::Debug, MeshError>) -> String {
    let text = result.unwrap_err().to_string();
    println!("error message: {text}");
    text
}

// ---------------------------------------------------------------------------------------------
// Loading

/// A box whose coordinates are exact in f32, off the origin.
fn exact_box() -> TriMesh {
    box_mesh(Point3::new(0.5, -0.25, 1.0), Point3::new(1.5, 0.75, 1.125))
}

#[test]
fn binary_stl_loads_exact_coordinates() {
    let dir = tmp();
    let path = dir.path().join("box.stl");
    let source = exact_box();
    write_binary_stl(&path, &source);
    let mesh = TriMesh::load(&path).unwrap();
    assert_eq!(mesh.triangles.len(), 12);
    let loaded: Vec<_> = corners(&mesh).collect();
    let expected: Vec<_> = corners(&source).collect();
    assert_eq!(loaded, expected);
    assert_close(mesh.area(), source.area(), 1e-12);
    assert_close(mesh.signed_volume(), 0.125, 1e-12);
    // STL repeats shared vertices per triangle: the closedness test welds them.
    let normalized = normalize(&mesh, 1.0).unwrap();
    assert!(normalized.closed);
    assert_eq!(normalized.centre, CentreKind::Volume);
}

#[test]
fn ascii_stl_loads_like_binary() {
    let dir = tmp();
    let (ascii, binary) = (dir.path().join("a.stl"), dir.path().join("b.stl"));
    write_ascii_stl(&ascii, &exact_box());
    write_binary_stl(&binary, &exact_box());
    let mesh = TriMesh::load(&ascii).unwrap();
    assert_eq!(mesh, TriMesh::load(&binary).unwrap());
    assert_eq!(mesh.aabb(), exact_box().aabb());
}

#[test]
fn obj_polygons_are_triangulated_and_groups_concatenated() {
    let dir = tmp();
    // A unit cube of six quads in two material groups (two sub-meshes in mesh-loader).
    let mut text = String::from("# cube\n");
    for p in box_corners(Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 1.0)) {
        writeln!(text, "v {} {} {}", p.x, p.y, p.z).unwrap();
    }
    for (k, q) in BOX_QUADS.iter().enumerate() {
        if k % 3 == 0 {
            writeln!(text, "usemtl m{k}").unwrap();
        }
        writeln!(
            text,
            "f {} {} {} {}",
            q[0] + 1,
            q[1] + 1,
            q[2] + 1,
            q[3] + 1
        )
        .unwrap();
    }
    let cube = TriMesh::load(&write(&dir, "cube.obj", &text)).unwrap();
    assert_eq!(cube.triangles.len(), 12);
    assert_close(cube.area(), 6.0, 1e-12);
    assert_close(cube.signed_volume(), 1.0, 1e-12);
    assert!(normalize(&cube, 1.0).unwrap().closed);

    // A convex pentagon of area 3 becomes a fan of three triangles.
    let pentagon = "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n";
    let mesh = TriMesh::load(&write(&dir, "pentagon.obj", pentagon)).unwrap();
    assert_eq!(mesh.triangles.len(), 3);
    assert_close(mesh.area(), 3.0, 1e-12);
    assert!((0..3).all(|i| mesh.triangle_normal(i).unwrap().z > 0.0));
}

/// Real exports mix faces with and without texture/normal indices (the dex-urdf Shadow Hand's
/// `th_proximal_E3M5.obj` does), and use negative (relative) indices.
#[test]
fn obj_with_mixed_face_forms_and_negative_indices_loads() {
    let dir = tmp();
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 -1\n\
                f 1/1/1 3/3/1 2/2/1\nf 1//1 2//1 4//1\nf 2 3 4\nf -4 -1 -2\n";
    let mesh = TriMesh::load(&write(&dir, "mixed.obj", text)).unwrap();
    assert_eq!(mesh.triangles.len(), 4);
    assert_close(mesh.signed_volume(), 1.0 / 6.0, 1e-12);
}

/// A COLLADA document in millimetres with geometries `a` (a triangle in the xy plane) and `b` (a
/// triangle in the xz plane), the given visual-scene nodes and `<library_nodes>` content.
fn collada_document(up_axis: Option<&str>, scene_nodes: &str, library_nodes: &str) -> String {
    let up = up_axis.map_or(String::new(), |a| format!("<up_axis>{a}</up_axis>"));
    let geometry = |id: &str, positions: &str| {
        format!(
            r##"<geometry id="{id}" name="{id}"><mesh>
      <source id="{id}-pos">
        <float_array id="{id}-pos-array" count="9">{positions}</float_array>
        <technique_common><accessor source="#{id}-pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="{id}-vtx"><input semantic="POSITION" source="#{id}-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#{id}-vtx" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>"##
        )
    };
    format!(
        r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/>{up}</asset>
  <library_geometries>
    {a}
    {b}
  </library_geometries>
  <library_nodes>{library_nodes}</library_nodes>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">{scene_nodes}</visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
"##,
        a = geometry("a", "0 0 0 100 0 0 0 200 0"),
        b = geometry("b", "0 0 0 100 0 0 0 0 100"),
    )
}

/// Geometry `a` under a translating `<matrix>` node, `b` under a node that rotates 90° about z
/// and translates.
fn collada(up_axis: Option<&str>) -> String {
    let nodes = r##"
      <node id="na" name="na">
        <matrix sid="transform">1 0 0 10 0 1 0 20 0 0 1 30 0 0 0 1</matrix>
        <instance_geometry url="#a"/>
      </node>
      <node id="nb" name="nb">
        <matrix sid="transform">0 -1 0 5 1 0 0 0 0 0 1 0 0 0 0 1</matrix>
        <instance_geometry url="#b"/>
      </node>"##;
    collada_document(up_axis, nodes, "")
}

#[test]
fn collada_applies_unit_node_transforms_and_up_axis() {
    // Z-up coordinates in metres: geometry a translated by (10, 20, 30) mm, geometry b mapped by
    // (x, y, z) -> (5 - y, x, z) mm. The unit scales the node translations too.
    let z_up = [
        [0.010, 0.020, 0.030],
        [0.110, 0.020, 0.030],
        [0.010, 0.220, 0.030],
        [0.005, 0.000, 0.000],
        [0.005, 0.100, 0.000],
        [0.005, 0.000, 0.100],
    ];
    type ToZUp = fn([f64; 3]) -> [f64; 3];
    let cases: [(Option<&str>, ToZUp); 4] = [
        (None, |p| p),
        (Some("Z_UP"), |p| p),
        (Some("Y_UP"), |[x, y, z]| [x, -z, y]),
        (Some("X_UP"), |[x, y, z]| [-z, y, x]),
    ];
    let dir = tmp();
    for (up_axis, to_z_up) in cases {
        let path = write(&dir, "parts.dae", &collada(up_axis));
        let mesh = TriMesh::load(&path).unwrap();
        assert_eq!(mesh.triangles, vec![[0, 1, 2], [3, 4, 5]], "{up_axis:?}");
        for (p, expected) in mesh.vertices.iter().zip(z_up) {
            let [x, y, z] = to_z_up(expected);
            assert_points_close(p, &Point3::new(x, y, z), 1e-7);
        }
    }
}

#[test]
fn collada_nested_nodes_compose_parent_first_and_instances_repeat() {
    // The parent rotates 90° about z, its child translates by 10 mm along x: the child's origin
    // lands at (0, 10, 0) mm. Geometry a is instanced twice; b through <instance_node>, mirrored.
    let nodes = r##"
      <node id="parent">
        <rotate>0 0 1 90</rotate>
        <node id="child">
          <translate>10 0 0</translate>
          <instance_geometry url="#a"/>
        </node>
        <instance_geometry url="#a"/>
      </node>
      <node id="user"><instance_node url="#mirror"/></node>"##;
    let library =
        r##"<node id="mirror"><scale>-1 1 1</scale><instance_geometry url="#b"/></node>"##;
    let dir = tmp();
    let mesh = TriMesh::load(&write(
        &dir,
        "nested.dae",
        &collada_document(None, nodes, library),
    ))
    .unwrap();
    assert_eq!(mesh.triangles.len(), 3);
    let expected = [
        [0.0, 0.010, 0.0],
        [0.0, 0.110, 0.0],
        [-0.2, 0.010, 0.0],
        [0.0, 0.0, 0.0],
        [0.0, 0.100, 0.0],
        [-0.2, 0.0, 0.0],
    ];
    for (p, [x, y, z]) in mesh.vertices.iter().zip(expected) {
        assert_points_close(p, &Point3::new(x, y, z), 1e-7);
    }
    assert_points_close(&mesh.vertices[7], &Point3::new(-0.1, 0.0, 0.0), 1e-7);
    // Mirroring keeps the winding consistent with the geometry: b's normal -y stays -y.
    assert_eq!(mesh.triangles[2], [6, 8, 7]);
    assert!(mesh.triangle_normal(2).unwrap().y < -0.99);
}

#[test]
fn upper_and_mixed_case_extensions_load() {
    let dir = tmp();
    let upper = dir.path().join("BOX.STL");
    write_binary_stl(&upper, &exact_box());
    assert_eq!(TriMesh::load(&upper).unwrap().triangles.len(), 12);
    let mixed = write(&dir, "tri.Obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    assert_close(TriMesh::load(&mixed).unwrap().area(), 0.5, 1e-15);
    let dae = write(&dir, "PARTS.DAE", &collada(Some("Y_UP")));
    assert_eq!(TriMesh::load(&dae).unwrap().triangles.len(), 2);
}

// ---------------------------------------------------------------------------------------------
// Mesh operations

#[test]
fn validate_drops_zero_area_triangles_among_good_ones() {
    let vertices = vec![
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(0.0, 1.0, 0.0),
        Point3::new(2.0, 0.0, 0.0),
    ];
    // A good triangle, a repeated-index one and a collinear one.
    let triangles = vec![[0, 1, 2], [0, 0, 1], [0, 1, 3]];
    let mesh = TriMesh::from_parts(vertices, triangles, "three").unwrap();
    assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
}

#[test]
fn scaled_and_transformed_keep_orientation() {
    let cube = cube(0.1);
    let mirrored = cube.scaled(&Vector3::new(-2.0, 1.0, 3.0));
    assert_close(mirrored.signed_volume(), 6.0e-3, 1e-15);
    assert_points_close(&mirrored.aabb().1, &Point3::new(0.1, 0.05, 0.15), 1e-15);
    let iso = Isometry3::new(Vector3::new(1.0, 2.0, 3.0), Vector3::new(0.3, -0.2, 0.1));
    let moved = cube.transformed(&iso);
    assert_close(moved.signed_volume(), 1e-3, 1e-15);
    assert_close(moved.area(), 0.06, 1e-15);
    let n = moved.triangle_normal(0).unwrap();
    assert_close(
        (n.into_inner() - iso.rotation * -Vector3::z()).norm(),
        0.0,
        1e-12,
    );
}

// ---------------------------------------------------------------------------------------------
// Normalisation

#[test]
fn normalize_centres_and_scales_an_offset_box() {
    let source = box_mesh(Point3::new(1.0, 2.0, -1.0), Point3::new(3.0, 2.5, 0.0));
    let n = normalize(&source, 0.3).unwrap();
    assert!(n.closed);
    assert_eq!(n.centre, CentreKind::Volume);
    assert_close(n.scale, 0.15, 1e-15);
    let (lo, hi) = n.mesh.aabb();
    assert_close((hi - lo).max(), 0.3, 1e-15);
    assert_points_close(&nalgebra::center(&lo, &hi), &Point3::origin(), 1e-15);
    assert_points_close(
        &Point3::from(n.translation),
        &Point3::new(-0.3, -0.3375, 0.075),
        1e-15,
    );
    for (p, q) in source.vertices.iter().zip(&n.mesh.vertices) {
        assert_points_close(&(p * n.scale + n.translation), q, 1e-15);
    }
    assert_close(n.mesh.signed_volume(), 0.3 * 0.075 * 0.15, 1e-15);
}

#[test]
fn normalize_uses_the_volume_centroid_of_a_closed_mesh() {
    // The volume centroid of this tetrahedron is (1/4, 1/4, 1/4); its area centroid is not.
    let tetra = TriMesh {
        vertices: vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, 0.0, 1.0),
        ],
        triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    };
    let n = normalize(&tetra, 2.0).unwrap();
    assert_eq!((n.centre, n.closed), (CentreKind::Volume, true));
    assert_points_close(&n.mesh.vertices[0], &Point3::new(-0.5, -0.5, -0.5), 1e-15);
    assert!(area_centroid(&n.mesh).coords.norm() > 0.01);
}

#[test]
fn normalize_flips_an_inward_wound_box() {
    let mut inward = cube(2.0);
    inward.triangles.iter_mut().for_each(|t| t.swap(1, 2));
    assert!(inward.signed_volume() < 0.0);
    let n = normalize(&inward, 1.0).unwrap();
    assert!(n.closed);
    assert_close(n.mesh.signed_volume(), 1.0, 1e-15);
    assert_eq!(
        n.mesh.triangles,
        normalize(&cube(2.0), 1.0).unwrap().mesh.triangles
    );
}

#[test]
fn normalize_falls_back_to_the_area_centroid_of_an_open_mesh() {
    // A box without its top: the area centroid lies below the box centre.
    let mut open = box_mesh(Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 1.0));
    open.triangles.drain(2..4);
    let n = normalize(&open, 1.0).unwrap();
    assert!(!n.closed);
    assert_eq!(n.centre, CentreKind::Area);
    assert_points_close(&area_centroid(&n.mesh), &Point3::origin(), 1e-15);
    assert_close(n.translation.z, -0.4, 1e-15);
}

/// A sheet has no weight to hold: a watertight but flat (zero-volume) double-sided square,
/// whose convex hull is flat too, is refused by name with the fix; a single open triangle as
/// well. (It had planned: zero samples' worth of kernel, no mass to judge the grasp by.)
#[test]
fn a_flat_mesh_is_refused_as_no_solid() {
    let square = TriMesh {
        vertices: box_corners(Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 0.0))[..4].to_vec(),
        triangles: vec![[0, 2, 3], [0, 3, 1], [0, 1, 2], [1, 3, 2]],
    };
    let triangle = TriMesh {
        vertices: square.vertices[..3].to_vec(),
        triangles: vec![[0, 1, 2]],
    };
    for flat in [square, triangle] {
        let error = normalize(&flat, 1.0).unwrap_err();
        assert!(matches!(error, MeshError::Flat { .. }), "{error:?}");
        let text = error.with_origin("sheet.obj").to_string();
        assert!(
            text.starts_with("sheet.obj: the mesh is flat") && text.contains("give a solid"),
            "{text}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Bad input

#[test]
fn missing_file_is_an_io_error() {
    let path = tmp().path().join("absent.stl");
    let text = error_text(TriMesh::load(&path));
    assert!(text.contains(&path.display().to_string()) && text.contains("cannot read"));
}

#[test]
fn unsupported_extensions_are_rejected() {
    let dir = tmp();
    for name in ["mesh.ply", "mesh"] {
        let path = write(&dir, name, "ply\n");
        let text = error_text(TriMesh::load(&path));
        assert!(text.contains(&path.display().to_string()));
        assert!(text.contains("unsupported mesh file extension") && text.contains(".stl"));
    }
}

#[test]
fn empty_files_have_no_triangles() {
    let dir = tmp();
    let obj = write(&dir, "empty.obj", "");
    let text = error_text(TriMesh::load(&obj));
    assert!(text.contains(&obj.display().to_string()) && text.contains("no triangles"));
    let obj = write(&dir, "points.obj", "v 0 0 0\nv 1 0 0\n");
    assert!(error_text(TriMesh::load(&obj)).contains("no triangles"));
    let stl = write(&dir, "empty.stl", "");
    let text = error_text(TriMesh::load(&stl));
    assert!(text.contains(&stl.display().to_string()) && text.contains("STL"));
}

#[test]
fn nan_vertex_is_rejected() {
    let dir = tmp();
    let path = write(&dir, "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    let text = error_text(TriMesh::load(&path));
    assert!(text.contains(&path.display().to_string()));
    assert!(text.contains("vertex 0 has a non-finite coordinate"));
}

#[test]
fn out_of_range_index_is_rejected() {
    let dir = tmp();
    let path = write(&dir, "index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    let text = error_text(TriMesh::load(&path));
    assert!(text.contains(&path.display().to_string()) && text.contains("index out of bounds"));
    let mesh = TriMesh::from_parts(
        vec![
            Point3::origin(),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
        ],
        vec![[0, 1, 2], [0, 1, 3]],
        "link_3 visual",
    );
    let text = error_text(mesh);
    assert!(text.contains("link_3 visual") && text.contains("triangle 1 refers to vertex index 3"));
}

#[test]
fn all_degenerate_mesh_is_rejected() {
    let dir = tmp();
    let obj = "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n";
    let path = write(&dir, "flat.obj", obj);
    let text = error_text(TriMesh::load(&path));
    assert!(text.contains(&path.display().to_string()) && text.contains("zero area"));
}

#[test]
fn garbage_is_a_parse_error() {
    let dir = tmp();
    let stl = dir.path().join("garbage.stl");
    fs::write(
        &stl,
        (0..1000u32)
            .map(|i| (i * 7919 % 251) as u8)
            .collect::<Vec<_>>(),
    )
    .unwrap();
    let text = error_text(TriMesh::load(&stl));
    assert!(text.contains(&stl.display().to_string()) && text.contains("cannot parse as STL"));
    let dae = write(&dir, "garbage.dae", "<COLLADA><asset>");
    let text = error_text(TriMesh::load(&dae));
    assert!(text.contains(&dae.display().to_string()) && text.contains("cannot parse as COLLADA"));
    // An index past the positions makes mesh-loader panic; that must surface as an error.
    let bad_index = collada(Some("Z_UP")).replace("<p>0 1 2</p>", "<p>0 1 7</p>");
    let dae = write(&dir, "bad_index.dae", &bad_index);
    let text = error_text(TriMesh::load(&dae));
    assert!(text.contains(&dae.display().to_string()));
}

#[test]
fn bad_radius_is_rejected() {
    let cube = cube(0.1);
    for radius in [0.0, -0.01, f64::NAN, f64::INFINITY] {
        let result = poisson_disk(&cube, radius, 0).map_err(|e| e.with_origin("cube.stl"));
        let text = error_text(result);
        assert!(text.contains("cube.stl") && text.contains("radius must be finite and > 0"));
    }
}

#[test]
fn bad_size_is_rejected() {
    let cube = cube(0.1);
    for size in [0.0, -1.0, f64::NAN] {
        let text = error_text(normalize(&cube, size));
        assert!(text.contains(IN_MEMORY) && text.contains("size must be finite and > 0"));
    }
}

#[test]
fn too_small_radius_suggests_one() {
    let result = poisson_disk(&cube(1.0), 1e-6, 0).map_err(|e| e.with_origin("big.obj"));
    let err = result.unwrap_err();
    let text = err.to_string();
    println!("error message: {text}");
    assert!(text.contains("big.obj") && text.contains("too small"));
    let MeshError::RadiusTooSmall { suggested, .. } = err else {
        panic!("unexpected error {err:?}");
    };
    assert_close(
        suggested,
        (6.0 / (EXPECTED_AREA_PER_SAMPLE_FACTOR * 1e6)).sqrt(),
        1e-12,
    );
    assert!(text.contains(&format!("{suggested:.3e}")));
}

// ---------------------------------------------------------------------------------------------
// Real robot meshes (from the shared fixtures, when present)

#[test]
fn real_robot_meshes_load() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/fixtures/robots");
    // With the <mesh scale> of their URDFs: the Barrett palm is in metres, the Shadow one in mm.
    for (file, scale) in [
        ("barrett_bh282_robotnik/meshes/palm_282.stl", 1.0),
        ("shadow_hand_dexurdf/meshes/visual/palm_E3M5.obj", 1e-3),
    ] {
        let path = root.join(file);
        if !path.exists() {
            println!("skipped: {} is absent", path.display());
            continue;
        }
        let mesh = TriMesh::load(&path)
            .unwrap()
            .scaled(&Vector3::repeat(scale));
        let (lo, hi) = mesh.aabb();
        println!(
            "{file}: {} vertices, {} triangles, extent {:.4?} m, area {:.4e} m^2",
            mesh.vertices.len(),
            mesh.triangles.len(),
            (hi - lo).as_slice(),
            mesh.area()
        );
        // A palm is some centimetres large.
        assert!((0.02..0.3).contains(&(hi - lo).max()));
        let n = normalize(&mesh, 0.1).unwrap();
        println!("  closed: {}, centre: {:?}", n.closed, n.centre);
        let samples = poisson_disk(&n.mesh, 0.004, 0).unwrap();
        assert!(samples.len() > 10);
    }
}
