//! Planar profiles in (r, z) and the surfaces of revolution made from them.

use std::f64::consts::TAU;

use super::mesh::{Mesh, Ring, P3};

/// One piece of a profile: a map from [0, 1] to (r, z).
type Curve = Box<dyn Fn(f64) -> (f64, f64)>;

/// A planar curve in (r, z), the half-profile of a surface of revolution about the z axis.
/// `pieces` are evaluated at parameter values in [0, 1]; consecutive pieces share their end
/// points. Splitting the curve into pieces keeps its corners (chamfers, rims) as vertices.
pub struct Profile {
    /// Each piece with the least number of segments it is sampled with (arcs need a few even
    /// when short, or a 4 mm rim would become a flat step).
    pieces: Vec<(Curve, usize)>,
}

impl Profile {
    pub fn new() -> Self {
        Self { pieces: Vec::new() }
    }

    pub fn line(mut self, a: (f64, f64), b: (f64, f64)) -> Self {
        let f = move |t: f64| (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
        self.pieces.push((Box::new(f), 1));
        self
    }

    /// Circular arc about `c` from angle `a0` to `a1` (radians, measured from +r toward +z).
    pub fn arc(mut self, c: (f64, f64), radius: f64, a0: f64, a1: f64) -> Self {
        let f = move |t: f64| {
            let a = a0 + (a1 - a0) * t;
            (c.0 + radius * a.cos(), c.1 + radius * a.sin())
        };
        self.pieces.push((Box::new(f), 6));
        self
    }

    pub fn curve(mut self, f: impl Fn(f64) -> (f64, f64) + 'static) -> Self {
        self.pieces.push((Box::new(f), 8));
        self
    }

    /// Cubic Bézier from `p[0]` to `p[3]` with control points `p[1]`, `p[2]` (its end tangents
    /// point at the control points, which is how the pieces are joined smoothly).
    pub fn cubic(self, p: [(f64, f64); 4]) -> Self {
        self.curve(move |t| {
            let s = 1.0 - t;
            let w = [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t];
            (
                (0..4).map(|i| w[i] * p[i].0).sum(),
                (0..4).map(|i| w[i] * p[i].1).sum(),
            )
        })
    }

    /// Samples the profile with points about `step` apart along the curve, keeping every
    /// piece's end points.
    pub fn sample(&self, step: f64) -> Vec<(f64, f64)> {
        const FINE: usize = 512;
        let mut out: Vec<(f64, f64)> = Vec::new();
        for (piece, min_segments) in &self.pieces {
            // Cumulative arc length along a fine polyline, to place points evenly along the curve.
            let mut cumulative = vec![0.0];
            let mut prev = piece(0.0);
            for i in 1..=FINE {
                let p = piece(i as f64 / FINE as f64);
                let last = cumulative[i - 1];
                cumulative.push(last + (p.0 - prev.0).hypot(p.1 - prev.1));
                prev = p;
            }
            let length = cumulative[FINE];
            let n = ((length / step).round() as usize).max(*min_segments);
            // The first point of a piece is the last point of the previous one.
            let start = if out.is_empty() { 0 } else { 1 };
            for i in start..=n {
                let t = if i == n {
                    1.0
                } else {
                    let target = length * i as f64 / n as f64;
                    let j = cumulative.partition_point(|&s| s < target).clamp(1, FINE);
                    let (s0, s1) = (cumulative[j - 1], cumulative[j]);
                    let frac = if s1 > s0 {
                        (target - s0) / (s1 - s0)
                    } else {
                        0.0
                    };
                    ((j - 1) as f64 + frac) / FINE as f64
                };
                out.push(piece(t));
            }
        }
        out
    }
}

/// Panics if the polyline `points` (closed when `closed`) crosses or touches itself: a profile
/// that folds over would revolve into a self-intersecting surface.
pub fn assert_simple(points: &[(f64, f64)], closed: bool, name: &str) {
    let n = points.len();
    let segments = if closed { n } else { n - 1 };
    let seg = |i: usize| (points[i], points[(i + 1) % n]);
    for i in 0..segments {
        for j in i + 2..segments {
            if closed && i == 0 && j == segments - 1 {
                continue; // the closing segment shares the first point
            }
            let (a, b) = seg(i);
            let (c, d) = seg(j);
            assert!(
                !segments_meet(a, b, c, d),
                "{name}: profile segments {i} and {j} cross"
            );
        }
    }
}

/// Whether the closed segments ab and cd share a point (proper crossings and touching ends).
fn segments_meet(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> bool {
    let orient = |p: (f64, f64), q: (f64, f64), r: (f64, f64)| {
        (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0)
    };
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    let box_overlap = a.0.min(b.0) <= c.0.max(d.0)
        && c.0.min(d.0) <= a.0.max(b.0)
        && a.1.min(b.1) <= c.1.max(d.1)
        && c.1.min(d.1) <= a.1.max(b.1);
    box_overlap && d1 * d2 <= 0.0 && d3 * d4 <= 0.0
}

/// The rings of the surface obtained by revolving `profile` about the z axis with `segments`
/// vertices per turn. Profile points on the axis (r = 0) become poles.
pub fn revolve(profile: &[(f64, f64)], segments: usize) -> Vec<Ring> {
    profile
        .iter()
        .map(|&(r, z)| {
            if r.abs() < 1e-12 {
                Ring::Pole([0.0, 0.0, z])
            } else {
                Ring::Loop(
                    (0..segments)
                        .map(|k| {
                            let phi = TAU * k as f64 / segments as f64;
                            [r * phi.cos(), r * phi.sin(), z]
                        })
                        .collect::<Vec<P3>>(),
                )
            }
        })
        .collect()
}

/// A closed surface of revolution; `profile` must start and end on the axis and must not cross
/// itself.
pub fn solid_of_revolution(profile: &Profile, step: f64, segments: usize) -> Mesh {
    let points = profile.sample(step);
    assert!(points.first().unwrap().0.abs() < 1e-12 && points.last().unwrap().0.abs() < 1e-12);
    assert_simple(&points, false, "solid of revolution");
    Mesh::sweep(&revolve(&points, segments), false)
}

/// A closed surface of revolution of genus 1 (a ring): `profile` is a closed loop off the axis
/// (its last point repeats its first) that must not cross itself.
pub fn ring_of_revolution(profile: &Profile, step: f64, segments: usize) -> Mesh {
    let mut points = profile.sample(step);
    let (first, last) = (points[0], *points.last().unwrap());
    assert!(
        (first.0 - last.0).hypot(first.1 - last.1) < 1e-12,
        "the profile must close"
    );
    points.pop();
    assert!(
        points.iter().all(|p| p.0 > 0.0),
        "the profile must stay off the axis"
    );
    assert_simple(&points, true, "ring of revolution");
    Mesh::sweep(&revolve(&points, segments), true)
}
