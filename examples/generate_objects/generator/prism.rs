//! Prisms: planar outlines extruded along z, solid or with a through-hole.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use super::mesh::{Mesh, Ring, P3};

/// A planar outline, counter-clockwise, in metres.
pub type Outline = Vec<[f64; 2]>;

/// The point at fraction `s` (of the perimeter, from (a, 0), counter-clockwise) of the rounded
/// rectangle with half-sizes `a`, `b` and corner radius `c` (c <= min(a, b)).
pub fn rounded_rect_at(a: f64, b: f64, c: f64, s: f64) -> [f64; 2] {
    let (ea, eb) = (a - c, b - c); // half-lengths of the straight edges
    let perimeter = 4.0 * (ea + eb) + TAU * c;
    let mut d = s.rem_euclid(1.0) * perimeter;
    // The outline from (a, 0): half the right edge, then per quadrant an arc and an edge.
    let edges = [eb, 2.0 * ea, 2.0 * eb, 2.0 * ea, eb];
    let corners = [(ea, eb), (-ea, eb), (-ea, -eb), (ea, -eb)];
    let starts = [[a, 0.0], [ea, b], [-a, eb], [-ea, -b], [a, -eb]];
    let dirs = [[0.0, 1.0], [-1.0, 0.0], [0.0, -1.0], [1.0, 0.0], [0.0, 1.0]];
    for k in 0..5 {
        if d <= edges[k] || k == 4 {
            let d = d.min(edges[k]);
            return [starts[k][0] + dirs[k][0] * d, starts[k][1] + dirs[k][1] * d];
        }
        d -= edges[k];
        let arc = FRAC_PI_2 * c;
        if k < 4 && d <= arc {
            let angle = FRAC_PI_2 * k as f64 + d / c;
            let (cx, cy) = corners[k];
            return [cx + c * angle.cos(), cy + c * angle.sin()];
        }
        d -= arc;
    }
    unreachable!()
}

/// The rounded rectangle with `n` points evenly spaced along its perimeter.
pub fn rounded_rect(a: f64, b: f64, c: f64, n: usize) -> Outline {
    (0..n)
        .map(|k| rounded_rect_at(a, b, c, k as f64 / n as f64))
        .collect()
}

/// The closed polygon through `corners` (counter-clockwise), each edge split into `per_edge`
/// segments so the faces along it are not needle-thin.
pub fn polygon(corners: &[[f64; 2]], per_edge: usize) -> Outline {
    let n = corners.len();
    (0..n)
        .flat_map(|i| {
            let (p, q) = (corners[i], corners[(i + 1) % n]);
            (0..per_edge).map(move |j| {
                let t = j as f64 / per_edge as f64;
                [p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t]
            })
        })
        .collect()
}

/// A star with `points` tips at radius `outer` (the first on +y) and notches at `inner`,
/// each straight edge split into `per_edge` segments.
pub fn star(points: usize, outer: f64, inner: f64, per_edge: usize) -> Outline {
    let corners: Vec<[f64; 2]> = (0..2 * points)
        .map(|i| {
            let a = FRAC_PI_2 + PI * i as f64 / points as f64;
            let r = if i % 2 == 0 { outer } else { inner };
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    polygon(&corners, per_edge)
}

/// A spur-gear outline as a radius over the angle: `teeth` trapezoidal teeth between the root
/// radius and the tip radius. Returns the sample angles (shared with a concentric bore) and
/// the radii. Each pitch is root land, flank, tip land, flank, with `per_land` segments per land.
pub fn gear(teeth: usize, root: f64, tip: f64, per_land: usize) -> Vec<(f64, f64)> {
    let pitch = TAU / teeth as f64;
    // Fractions of the pitch: root land [0, 0.3), rising flank, tip land [0.42, 0.58), flank.
    let marks = [
        (0.0, root),
        (0.3, root),
        (0.42, tip),
        (0.58, tip),
        (0.7, root),
    ];
    let mut out = Vec::new();
    for tooth in 0..teeth {
        let base = pitch * tooth as f64;
        for (m, &(f0, r0)) in marks.iter().enumerate() {
            let (f1, r1) = marks.get(m + 1).copied().unwrap_or((1.0, root));
            // Lands are arcs (several segments); flanks are straight (one segment).
            let n = if r0 == r1 { per_land } else { 1 };
            for j in 0..n {
                let t = j as f64 / n as f64;
                out.push((base + pitch * (f0 + (f1 - f0) * t), r0 + (r1 - r0) * t));
            }
        }
    }
    out
}

/// A solid prism between heights `z0` and `z1`, with a chamfer of `chamfer` (m) at both ends.
/// `outline(inset)` gives the outline shrunk by `inset` with the same point count; it must be
/// star-shaped about the origin (the end faces are fans to it).
pub fn prism(outline: &dyn Fn(f64) -> Outline, z0: f64, z1: f64, chamfer: f64) -> Mesh {
    let layer =
        |inset: f64, z: f64| Ring::Loop(outline(inset).iter().map(|p| [p[0], p[1], z]).collect());
    let mut rings = vec![Ring::Pole([0.0, 0.0, z0])];
    if chamfer > 0.0 {
        rings.push(layer(chamfer, z0));
    }
    rings.push(layer(0.0, z0 + chamfer));
    rings.push(layer(0.0, z1 - chamfer));
    if chamfer > 0.0 {
        rings.push(layer(chamfer, z1));
    }
    rings.push(Ring::Pole([0.0, 0.0, z1]));
    Mesh::sweep(&rings, false)
}

/// A prism with a through-hole between heights `z0` and `z1`: `outer` and `inner` have the
/// same point count and point k of one faces point k of the other, so the end faces are bands
/// of quads between them (genus 1).
pub fn holed_prism(outer: &[[f64; 2]], inner: &[[f64; 2]], z0: f64, z1: f64) -> Mesh {
    assert_eq!(outer.len(), inner.len());
    let layer = |outline: &[[f64; 2]], z: f64| {
        Ring::Loop(outline.iter().map(|p| [p[0], p[1], z]).collect::<Vec<P3>>())
    };
    let rings = [
        layer(outer, z0),
        layer(outer, z1),
        layer(inner, z1),
        layer(inner, z0),
    ];
    Mesh::sweep(&rings, true)
}
