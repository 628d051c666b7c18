//! Shapes: a flat box, a curved tube, prisms with sharp and tiny features, a knot and a blob.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use super::super::mesh::{rotation, Mesh, P3};
use super::super::prism::{gear, holed_prism, prism, rounded_rect, star};
use super::super::profile::{solid_of_revolution, Profile};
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

/// Rubber duck: a BLOB of four overlapping closed ellipsoids (body 0.10 x 0.07 x 0.056 m, head
/// r 0.022, a flat beak, a tilted tail); smooth but NON-CONVEX at the neck. 0.127 x 0.070 x
/// 0.084 m.
pub fn duck() -> Mesh {
    let mut mesh = ellipsoid([0.050, 0.035, 0.028], [0.0, 0.0, 0.028]);
    mesh.append(ellipsoid([0.022, 0.022, 0.022], [0.030, 0.0, 0.062]));
    mesh.append(ellipsoid([0.014, 0.010, 0.005], [0.055, 0.0, 0.060]));
    let tail = ellipsoid([0.015, 0.012, 0.008], [0.0; 3]);
    mesh.append(tail.placed(rotation::y(-0.5), [-0.044, 0.0, 0.040]));
    mesh
}

/// The ellipsoid with semi-axes `semi` about `centre`: a unit sphere of revolution, stretched.
fn ellipsoid(semi: P3, centre: P3) -> Mesh {
    let sphere = Profile::new().arc((0.0, 0.0), 1.0, -FRAC_PI_2, FRAC_PI_2);
    solid_of_revolution(&sphere, 0.06, 64).stretched(semi, centre)
}
