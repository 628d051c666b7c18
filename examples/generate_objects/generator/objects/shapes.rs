//! Shapes: a flat box, a curved tube, prisms with sharp and tiny features, a knot and a blob.

use std::f64::consts::{PI, TAU};

use super::super::mesh::{add, dot, rotation, scale, sub, Mesh, Ring, P3};
use super::super::prism::{gear, holed_prism, prism, rounded_rect, star};
use super::super::tube::{End, Tube};

/// Book: FLAT and CONVEX, 0.150 x 0.105 x 0.025 m, with 4 mm rounded corners and 1.5 mm
/// chamfered edges.
pub fn book() -> Mesh {
    prism(
        &|inset| rounded_rect(0.075 - inset, 0.0525 - inset, 0.004 - inset, 160),
        0.0,
        0.025,
        0.0015,
    )
}

/// Banana: a LONG CURVED TUBE, 0.19 m along a 100-degree arc of radius 0.12 m (concave side
/// +z). A stem (r 4.5 mm, flat end) swells to r 0.018 mid-way and tapers to a rounded tip; five
/// shallow ridges (5 % of the radius) run along the body.
pub fn banana() -> Mesh {
    let radius = 0.12;
    let centre = move |t: f64| {
        let a = (-50.0 + 100.0 * t).to_radians();
        [radius * a.sin(), 0.0, radius * (1.0 - a.cos())]
    };
    let section = |t: f64, psi: f64| {
        let u = ((t - 0.07) / 0.93).clamp(0.0, 1.0);
        let swell = (PI * u).sin().powf(0.6);
        let r = (0.0045 + 0.0135 * swell) * (1.0 + 0.05 * swell * (5.0 * psi).cos());
        [r * psi.cos(), r * psi.sin()]
    };
    Tube {
        centre: &centre,
        section: &section,
        normal: [0.0, 0.0, 1.0],
        along: 96,
        around: 40,
    }
    .open(End::Flat, End::Round(0.005))
}

/// Star: a five-pointed star prism with SHARP TIPS and RE-ENTRANT CORNERS, tips at r 0.045,
/// notches at r 0.019, 0.030 thick, 1.5 mm chamfers.
pub fn star_prism() -> Mesh {
    prism(
        &|inset| star(5, 0.045 - 2.0 * inset, 0.019 - inset, 8),
        0.0,
        0.030,
        0.0015,
    )
}

/// Gear: a spur gear with TINY FEATURES (18 teeth, 5.5 mm high, 3.9 mm wide at the tip) and a
/// bore (genus 1): tip r 0.040, root r 0.0345, bore r 0.009, 0.014 thick.
pub fn gear_wheel() -> Mesh {
    let profile = gear(18, 0.0345, 0.040, 4);
    let outer: Vec<[f64; 2]> = profile
        .iter()
        .map(|&(a, r)| [r * a.cos(), r * a.sin()])
        .collect();
    let bore: Vec<[f64; 2]> = profile
        .iter()
        .map(|&(a, _)| [0.009 * a.cos(), 0.009 * a.sin()])
        .collect();
    holed_prism(&outer, &bore, 0.0, 0.014)
}

/// Trefoil knot: a KNOTTED TUBE (genus 1, but no straight way through), tube r 6.5 mm round
/// the curve 0.012 (sin u + 2 sin 2u, cos u - 2 cos 2u, -1.5 sin 3u) m; the strands pass
/// 4.6 mm apart where they cross. 0.079 x 0.074 x 0.049 m.
pub fn trefoil() -> Mesh {
    let a = 0.012;
    let centre = move |t: f64| {
        let u = TAU * t;
        [
            a * (u.sin() + 2.0 * (2.0 * u).sin()),
            a * (u.cos() - 2.0 * (2.0 * u).cos()),
            -1.5 * a * (3.0 * u).sin(),
        ]
    };
    Tube {
        centre: &centre,
        section: &|_, psi| [0.0065 * psi.cos(), 0.0065 * psi.sin()],
        normal: [0.0, 0.0, 1.0],
        along: 288,
        around: 24,
    }
    .closed()
}

/// Rubber duck: a smooth BLOB, NON-CONVEX at the neck, made of four ellipsoids (body 0.10 x
/// 0.07 x 0.056 m, head r 0.022, a flat beak, a tilted tail) but built as ONE closed surface:
/// the union is star-shaped about a point inside both body and head, so its boundary is the
/// radial surface r(direction) over a sphere of directions about that point (checked ray by
/// ray), with no surface hidden inside the solid. 0.120 x 0.070 x 0.084 m.
pub fn duck() -> Mesh {
    let parts = [
        Ellipsoid::new([0.050, 0.035, 0.028], [0.0, 0.0, 0.028], rotation::z(0.0)),
        Ellipsoid::new([0.022, 0.022, 0.022], [0.030, 0.0, 0.062], rotation::z(0.0)),
        Ellipsoid::new([0.014, 0.010, 0.005], [0.052, 0.0, 0.060], rotation::z(0.0)),
        Ellipsoid::new(
            [0.015, 0.012, 0.008],
            [-0.040, 0.0, 0.036],
            rotation::y(-0.5),
        ),
    ];
    let centre = [0.025, 0.0, 0.052];
    let (polar, around) = (96, 128);
    let point = |theta: f64, phi: f64| {
        let (st, ct) = theta.sin_cos();
        let (sp, cp) = phi.sin_cos();
        let d = [st * cp, st * sp, ct];
        add(centre, scale(d, union_reach(&parts, centre, d)))
    };
    let mut rings = vec![Ring::Pole(point(0.0, 0.0))];
    for i in 1..polar {
        let theta = PI * i as f64 / polar as f64;
        rings.push(Ring::Loop(
            (0..around)
                .map(|k| point(theta, TAU * k as f64 / around as f64))
                .collect(),
        ));
    }
    rings.push(Ring::Pole(point(PI, 0.0)));
    Mesh::sweep(&rings, false)
}

/// An ellipsoid: the unit sphere scaled by `semi`, turned by `rotation` (rows) and moved to
/// `centre`.
struct Ellipsoid {
    semi: P3,
    centre: P3,
    rotation: [P3; 3],
}

impl Ellipsoid {
    fn new(semi: P3, centre: P3, rotation: [P3; 3]) -> Self {
        Ellipsoid {
            semi,
            centre,
            rotation,
        }
    }

    /// The interval of t where `origin + t d` is inside, if the line meets it: in the
    /// ellipsoid's unit-sphere coordinates the line is `o + t e`, and |o + t e| = 1 is a
    /// quadratic in t.
    fn interval(&self, origin: P3, d: P3) -> Option<(f64, f64)> {
        // Into the local frame: the transpose of the rotation, then the scaling.
        let local = |v: P3| {
            let r = &self.rotation;
            [0, 1, 2].map(|j| (r[0][j] * v[0] + r[1][j] * v[1] + r[2][j] * v[2]) / self.semi[j])
        };
        let (o, e) = (local(sub(origin, self.centre)), local(d));
        let (a, b, c) = (dot(e, e), dot(o, e), dot(o, o) - 1.0);
        let disc = b * b - a * c;
        (disc > 0.0).then(|| ((-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a))
    }
}

/// How far from `origin` along the unit direction `d` the union of `parts` ends, asserting
/// that the union meets the ray in one interval starting at `origin` (star-shapedness).
fn union_reach(parts: &[Ellipsoid], origin: P3, d: P3) -> f64 {
    let mut spans: Vec<(f64, f64)> = parts
        .iter()
        .filter_map(|p| p.interval(origin, d))
        .filter(|&(_, t1)| t1 > 0.0)
        .collect();
    spans.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut reach = 0.0;
    for (t0, t1) in spans {
        assert!(
            t0 <= reach,
            "duck: not star-shaped about its centre along {d:?} (a gap from {reach} to {t0} m)"
        );
        reach = f64::max(reach, t1);
    }
    assert!(reach > 0.0, "duck: the centre is outside the union");
    reach
}
