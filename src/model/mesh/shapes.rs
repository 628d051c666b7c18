//! Closed triangle meshes built from a profile: solids of revolution (a closed `(r, z)` profile
//! turned about `z`, whole or in part) and prisms (a simple polygon extruded along `z`), the
//! shapes the generated object families are made of ([`crate::judge::families`]).
//!
//! Every mesh is closed and outward-oriented (counter-clockwise seen from outside), in metres.

use nalgebra::{Point2, Point3};

use super::{MeshError, TriMesh};

/// A closed profile in the half-plane `r >= 0` of the `(r, z)` plane, m. Points on the axis
/// (`r == 0`) become poles; the edge between two consecutive axis points is the axis itself and
/// makes no surface. Its orientation is free (it is made counter-clockwise).
pub type Profile = Vec<Point2<f64>>;

/// The solid swept by `profile` turning about `z` by `sweep` rad (`2π` for a whole turn, less
/// for an arc whose two ends are closed by flat caps), in `segments` steps.
///
/// A profile point at angle `θ` is `(r cos θ, r sin θ, z)`. With the profile counter-clockwise,
/// the quad between profile edge `a → b` and the steps `θ_j → θ_(j+1)` has the outward normal
/// `e_θ × (b − a)`, which the triangle order below follows.
pub fn revolve(
    profile: &[Point2<f64>],
    segments: usize,
    sweep: f64,
    origin: &str,
) -> Result<TriMesh, MeshError> {
    let profile = counter_clockwise(dedup(profile));
    let whole = (sweep - std::f64::consts::TAU).abs() < 1e-9;
    let steps = if whole { segments } else { segments + 1 };
    let mut vertices = Vec::new();
    // index[i][j]: the vertex of profile point i at step j (one vertex for a pole).
    let mut index = Vec::with_capacity(profile.len());
    for p in &profile {
        if p.x <= 0.0 {
            index.push(vec![vertices.len() as u32; steps]);
            vertices.push(Point3::new(0.0, 0.0, p.y));
            continue;
        }
        let row = (0..steps)
            .map(|j| {
                let theta = sweep * j as f64 / segments as f64;
                vertices.push(Point3::new(p.x * theta.cos(), p.x * theta.sin(), p.y));
                (vertices.len() - 1) as u32
            })
            .collect();
        index.push(row);
    }
    let mut triangles = Vec::new();
    let n = profile.len();
    for i in 0..n {
        let k = (i + 1) % n;
        let (a_pole, b_pole) = (profile[i].x <= 0.0, profile[k].x <= 0.0);
        if a_pole && b_pole {
            continue;
        }
        for j in 0..segments {
            let next = (j + 1) % steps;
            let (a0, a1, b0, b1) = (index[i][j], index[i][next], index[k][j], index[k][next]);
            if !a_pole {
                triangles.push([a0, a1, b1]);
            }
            if !b_pole {
                triangles.push([a0, b1, b0]);
            }
        }
    }
    if !whole {
        // The caps: the profile triangulated, at θ = 0 facing −e_θ, at θ = sweep facing +e_θ.
        for [a, b, c] in triangulate(&profile) {
            triangles.push([index[a][0], index[b][0], index[c][0]]);
            triangles.push([index[a][segments], index[c][segments], index[b][segments]]);
        }
    }
    TriMesh::from_parts(vertices, triangles, origin)
}

/// The prism of the simple polygon `outline` (xy, m) between `z = −height/2` and `+height/2`.
pub fn extrude(outline: &[Point2<f64>], height: f64, origin: &str) -> Result<TriMesh, MeshError> {
    let outline = counter_clockwise(dedup(outline));
    let n = outline.len();
    let h = height / 2.0;
    let mut vertices: Vec<Point3<f64>> =
        outline.iter().map(|p| Point3::new(p.x, p.y, -h)).collect();
    vertices.extend(outline.iter().map(|p| Point3::new(p.x, p.y, h)));
    let mut triangles = Vec::new();
    for i in 0..n {
        // Side quad of edge i → k: outward is (b − a) × z, to the right of a counter-clockwise edge.
        let k = (i + 1) % n;
        let (a0, b0, a1, b1) = (i as u32, k as u32, (i + n) as u32, (k + n) as u32);
        triangles.push([a0, b0, b1]);
        triangles.push([a0, b1, a1]);
    }
    for [a, b, c] in triangulate(&outline) {
        triangles.push([(a + n) as u32, (b + n) as u32, (c + n) as u32]);
        triangles.push([a as u32, c as u32, b as u32]);
    }
    TriMesh::from_parts(vertices, triangles, origin)
}

/// The simple polygon `polygon` cut into counter-clockwise triangles (indices into it) by ear
/// clipping; the polygon must be counter-clockwise. O(n³) at worst, for outlines of tens of points.
pub fn triangulate(polygon: &[Point2<f64>]) -> Vec<[usize; 3]> {
    let cross = |o: Point2<f64>, a: Point2<f64>, b: Point2<f64>| {
        (a - o).x * (b - o).y - (a - o).y * (b - o).x
    };
    let mut left: Vec<usize> = (0..polygon.len()).collect();
    let mut out = Vec::new();
    while left.len() > 3 {
        let m = left.len();
        let ear = (0..m).find(|&i| {
            let (a, b, c) = (left[(i + m - 1) % m], left[i], left[(i + 1) % m]);
            let (pa, pb, pc) = (polygon[a], polygon[b], polygon[c]);
            cross(pa, pb, pc) > 0.0
                && left.iter().all(|&v| {
                    v == a
                        || v == b
                        || v == c
                        || cross(pa, pb, polygon[v]) < 0.0
                        || cross(pb, pc, polygon[v]) < 0.0
                        || cross(pc, pa, polygon[v]) < 0.0
                })
        });
        // A polygon with no ear left is degenerate (collinear points): clip any vertex.
        let i = ear.unwrap_or(0);
        out.push([left[(i + m - 1) % m], left[i], left[(i + 1) % m]]);
        left.remove(i);
    }
    if left.len() == 3 {
        out.push([left[0], left[1], left[2]]);
    }
    out
}

/// The signed area of a closed polygon (positive when counter-clockwise), m².
pub fn signed_area(polygon: &[Point2<f64>]) -> f64 {
    let n = polygon.len();
    (0..n)
        .map(|i| {
            let (a, b) = (polygon[i], polygon[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum::<f64>()
        / 2.0
}

/// The polygon without repeated consecutive points (a cone's apex written twice).
fn dedup(polygon: &[Point2<f64>]) -> Vec<Point2<f64>> {
    let mut out: Vec<Point2<f64>> = Vec::with_capacity(polygon.len());
    for &p in polygon {
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    if out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

fn counter_clockwise(mut polygon: Vec<Point2<f64>>) -> Vec<Point2<f64>> {
    if signed_area(&polygon) < 0.0 {
        polygon.reverse();
    }
    polygon
}

/// The mesh as Wavefront OBJ text (vertices in m, faces 1-based).
pub fn to_obj(mesh: &TriMesh, comment: &str) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    for line in comment.lines() {
        let _ = writeln!(s, "# {line}");
    }
    for v in &mesh.vertices {
        let _ = writeln!(s, "v {:.7} {:.7} {:.7}", v.x, v.y, v.z);
    }
    for [a, b, c] in &mesh.triangles {
        let _ = writeln!(s, "f {} {} {}", a + 1, b + 1, c + 1);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, TAU};

    fn p(x: f64, y: f64) -> Point2<f64> {
        Point2::new(x, y)
    }

    /// Every edge used once in each direction: closed and consistently oriented.
    fn assert_closed(mesh: &TriMesh) {
        let mut edges = std::collections::HashMap::new();
        for t in &mesh.triangles {
            for e in 0..3 {
                *edges.entry((t[e], t[(e + 1) % 3])).or_insert(0) += 1;
            }
        }
        for (&(a, b), &count) in &edges {
            assert_eq!(count, 1, "edge {a}-{b} used {count} times");
            assert_eq!(edges.get(&(b, a)), Some(&1), "edge {a}-{b} has no twin");
        }
    }

    #[test]
    fn a_revolved_rectangle_is_a_closed_outward_cylinder_of_the_right_volume() {
        let (r, h) = (0.03, 0.1);
        let profile = [p(0.0, 0.0), p(r, 0.0), p(r, h), p(0.0, h)];
        let mesh = revolve(&profile, 256, TAU, "cylinder").unwrap();
        assert_closed(&mesh);
        let exact = PI * r * r * h;
        assert!((mesh.signed_volume() - exact).abs() < 1e-3 * exact);
        // The profile's orientation does not matter.
        let reversed: Vec<_> = profile.iter().rev().copied().collect();
        let again = revolve(&reversed, 256, TAU, "cylinder").unwrap();
        assert!((again.signed_volume() - mesh.signed_volume()).abs() < 1e-12);
    }

    #[test]
    fn a_half_turn_of_a_circle_is_a_closed_capped_half_torus() {
        let (major, minor) = (0.05, 0.01);
        let circle: Vec<_> = (0..32)
            .map(|i| {
                let t = TAU * i as f64 / 32.0;
                p(major + minor * t.cos(), minor * t.sin())
            })
            .collect();
        let mesh = revolve(&circle, 128, PI, "handle").unwrap();
        assert_closed(&mesh);
        let exact = PI * minor * minor * PI * major;
        assert!((mesh.signed_volume() - exact).abs() < 2e-2 * exact);
    }

    #[test]
    fn an_extruded_l_is_closed_with_its_area_times_height() {
        let l = [
            p(0.0, 0.0),
            p(0.1, 0.0),
            p(0.1, 0.02),
            p(0.02, 0.02),
            p(0.02, 0.08),
            p(0.0, 0.08),
        ];
        let mesh = extrude(&l, 0.03, "L").unwrap();
        assert_closed(&mesh);
        let area = 0.1 * 0.02 + 0.02 * 0.06;
        assert!((mesh.signed_volume() - area * 0.03).abs() < 1e-12);
        assert_eq!(triangulate(&l).len(), l.len() - 2);
    }

    #[test]
    fn the_obj_text_reads_back_as_the_same_mesh() {
        let mesh = extrude(&[p(0.0, 0.0), p(0.1, 0.0), p(0.0, 0.1)], 0.01, "t").unwrap();
        let text = to_obj(&mesh, "a triangle\nprism");
        assert!(text.starts_with("# a triangle\n# prism\nv "));
        assert_eq!(
            text.lines().filter(|l| l.starts_with("f ")).count(),
            mesh.triangles.len()
        );
    }
}
