//! Tools: long, flat and L-shaped objects built from tubes, prisms and solids of revolution.

use std::f64::consts::{FRAC_PI_2, TAU};

use super::super::mesh::{rotation, Mesh};
use super::super::prism::{polygon, prism, rounded_rect};
use super::super::profile::{solid_of_revolution, Profile};
use super::super::tube::{bezier, circle, ellipse, rounded_rect as rr_section, segment, End, Tube};

/// Hammer: LONG and T-SHAPED, 0.30 m. An elliptical handle (32 x 24 mm at the grip, tapering
/// to 24 x 20 mm) with a rounded butt, under a head of revolution across it (0.118 m: a
/// striking face r 0.016, a tapered peen). The handle's flat top end lies inside the head.
pub fn hammer() -> Mesh {
    let shaft = segment([0.0, 0.0, 0.008], [0.0, 0.0, 0.285]);
    let mut mesh = Tube {
        centre: &shaft,
        section: &|t, psi| ellipse(0.016 - 0.004 * t, 0.012 - 0.002 * t, psi),
        normal: [1.0, 0.0, 0.0],
        along: 48,
        around: 32,
    }
    .open(End::Round(0.008), End::Flat);
    // The head along its own z (profile coordinate s), turned onto x.
    let profile = Profile::new()
        .line((0.0, -0.050), (0.014, -0.050))
        .line((0.014, -0.050), (0.016, -0.046))
        .line((0.016, -0.046), (0.016, -0.020))
        .line((0.016, -0.020), (0.013, -0.012))
        .line((0.013, -0.012), (0.013, 0.020))
        .line((0.013, 0.020), (0.005, 0.064))
        .arc((0.0, 0.064), 0.005, 0.0, FRAC_PI_2);
    let head = solid_of_revolution(&profile, 0.003, 48);
    mesh.append(head.placed(rotation::y(FRAC_PI_2), [0.0, 0.0, 0.285]));
    mesh
}

/// Combination spanner: LONG and FLAT (0.163 x 0.034 x 0.007 m) with a HOLE (genus 1): a ring
/// end (bore r 0.007) and an open jaw (a C opening to +x), joined by a 6 mm thick handle. The
/// ring and the jaw are 7 mm thick, so no face of the handle is coplanar with theirs.
pub fn wrench() -> Mesh {
    let mut mesh = prism(
        &|inset| rounded_rect(0.055 - inset, 0.009 - inset, 0.004 - inset, 128),
        -0.003,
        0.003,
        0.0008,
    );
    let (ring_x, jaw_x) = (-0.068, 0.066);
    let ring = move |t: f64| {
        let (s, c) = (TAU * t).sin_cos();
        [ring_x + 0.0115 * c, 0.0115 * s, 0.0]
    };
    mesh.append(
        Tube {
            centre: &ring,
            section: &|_, psi| rr_section(0.0045, 0.0035, 0.0012, psi),
            normal: [1.0, 0.0, 0.0],
            along: 72,
            around: 24,
        }
        .closed(),
    );
    let (a0, a1) = (40f64.to_radians(), 320f64.to_radians());
    let jaw = move |t: f64| {
        let (s, c) = (a0 + (a1 - a0) * t).sin_cos();
        [jaw_x + 0.012 * c, 0.012 * s, 0.0]
    };
    mesh.append(
        Tube {
            centre: &jaw,
            section: &|_, psi| rr_section(0.005, 0.0035, 0.0012, psi),
            normal: [40f64.to_radians().cos(), 40f64.to_radians().sin(), 0.0],
            along: 56,
            around: 24,
        }
        .open(End::Flat, End::Flat),
    );
    mesh
}

/// Scissors (closed): GENUS 2 and FLAT. Two ring handles (tube r 3.5 mm round 4 x 2 cm
/// ellipses, 4 mm apart) on flattened shanks, a 4 mm thick pointed blade 0.10 m long, and a
/// pivot screw standing 1 mm proud of it (a tiny feature).
pub fn scissors() -> Mesh {
    // The blade outline about its own centre (x = 0.04 in the object).
    let blade = polygon(
        &[
            [-0.040, -0.011],
            [-0.010, -0.010],
            [0.058, -0.0015],
            [0.060, 0.0],
            [0.058, 0.0015],
            [-0.010, 0.010],
            [-0.040, 0.011],
        ],
        6,
    );
    let mut mesh = prism(&|_| blade.clone(), -0.002, 0.002, 0.0).translated([0.04, 0.0, 0.0]);
    let screw = Profile::new()
        .line((0.0, -0.003), (0.0045, -0.003))
        .line((0.0045, -0.003), (0.0045, 0.003))
        .line((0.0045, 0.003), (0.0, 0.003));
    mesh.append(solid_of_revolution(&screw, 0.001, 24).translated([0.020, 0.0, 0.0]));
    for side in [-1.0, 1.0] {
        let ring = move |t: f64| {
            let (s, c) = (TAU * t).sin_cos();
            [-0.032 + 0.020 * c, side * 0.016 + 0.0105 * s, 0.0]
        };
        mesh.append(
            Tube {
                centre: &ring,
                section: &|_, psi| circle(0.0035, psi),
                normal: [1.0, 0.0, 0.0],
                along: 72,
                around: 20,
            }
            .closed(),
        );
        let shank = segment([0.006, side * 0.006, 0.0], [-0.013, side * 0.016, 0.0]);
        mesh.append(
            Tube {
                centre: &shank,
                section: &|_, psi| ellipse(0.003, 0.0018, psi),
                normal: [0.0, 1.0, 0.0],
                along: 8,
                around: 20,
            }
            .open(End::Flat, End::Flat),
        );
    }
    mesh
}

/// Cordless drill: an L SHAPE. A barrel of revolution along x (r 0.028, a chuck and a THIN BIT
/// r 4 mm), a slanted elliptical grip (32 x 26 mm), a small trigger, and a battery block; the
/// grip's ends lie inside the barrel and the battery. 0.21 x 0.07 x 0.20 m.
pub fn drill() -> Mesh {
    let profile = Profile::new()
        .curve(|t| {
            let a = FRAC_PI_2 * t;
            (0.028 * a.sin(), -0.040 - 0.025 * a.cos())
        })
        .line((0.028, -0.040), (0.028, 0.045))
        .line((0.028, 0.045), (0.020, 0.055))
        .line((0.020, 0.055), (0.016, 0.055))
        .line((0.016, 0.055), (0.016, 0.085))
        .line((0.016, 0.085), (0.010, 0.092))
        .line((0.010, 0.092), (0.004, 0.092))
        .line((0.004, 0.092), (0.004, 0.135))
        .line((0.004, 0.135), (0.0, 0.138));
    let barrel = solid_of_revolution(&profile, 0.003, 64);
    let mut mesh = barrel.placed(rotation::y(FRAC_PI_2), [0.0, 0.0, 0.170]);
    let grip = segment([-0.012, 0.0, 0.172], [-0.035, 0.0, 0.045]);
    mesh.append(
        Tube {
            centre: &grip,
            section: &|_, psi| ellipse(0.016, 0.013, psi),
            normal: [1.0, 0.0, 0.0],
            along: 40,
            around: 32,
        }
        .open(End::Flat, End::Flat),
    );
    let trigger = bezier([
        [-0.006, 0.0, 0.142],
        [0.004, 0.0, 0.140],
        [0.008, 0.0, 0.130],
        [0.006, 0.0, 0.120],
    ]);
    mesh.append(
        Tube {
            centre: &trigger,
            section: &|_, psi| rr_section(0.003, 0.005, 0.0015, psi),
            normal: [0.0, 0.0, 1.0],
            along: 16,
            around: 24,
        }
        .open(End::Flat, End::Round(0.003)),
    );
    let battery = prism(
        &|inset| rounded_rect(0.045 - inset, 0.035 - inset, 0.010 - inset, 128),
        0.0,
        0.050,
        0.004,
    );
    mesh.append(battery.translated([-0.030, 0.0, 0.0]));
    mesh
}
