//! The first four objects: convex (bottle), non-convex with a through-hole (mug), genus 1
//! (torus) and non-convex genus 0 (hourglass).

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use super::super::mesh::{Mesh, Ring, P3};
use super::super::profile::{solid_of_revolution, Profile};

/// Bottle: CONVEX. A cylinder with a flat bottom chamfered at its edge and a rounded shoulder
/// (a quarter ellipse) that runs straight into a flat top. There is deliberately no neck: a neck
/// would put a concave corner (a waist) into the profile. The profile is a convex curve, and
/// revolving it gives planar trapezoid quads, so the mesh is a convex polyhedron.
pub fn bottle() -> Mesh {
    let radius = 0.035; // 70 mm diameter
    let height = 0.200;
    let chamfer = 0.003;
    let shoulder_start = 0.140; // the wall is straight up to here
    let top_radius = 0.012; // flat top disc
    let profile = Profile::new()
        .line((0.0, 0.0), (radius - chamfer, 0.0))
        .line((radius - chamfer, 0.0), (radius, chamfer))
        .line((radius, chamfer), (radius, shoulder_start))
        .curve(move |t| {
            let a = FRAC_PI_2 * t;
            (
                top_radius + (radius - top_radius) * a.cos(),
                shoulder_start + (height - shoulder_start) * a.sin(),
            )
        })
        .line((top_radius, height), (0.0, height));
    solid_of_revolution(&profile, 0.004, 96)
}

/// Mug: NON-CONVEX WITH A THROUGH-HOLE.
///
/// The cup is one closed surface of revolution: outer bottom, rounded outer edge, outer wall,
/// a half-round rim, inner wall, rounded inner edge, inner floor.
///
/// The handle is a separate closed piece: a tube along a circular arc, closed with flat end caps.
/// The arc's centre lies half a wall thickness inside the outer wall, and the arc ends there
/// (at +-90 deg, where it runs straight into the wall), so each cap sits in the middle of the
/// wall: there is no gap between handle and cup, and no part of the handle reaches the cavity.
/// The two closed pieces overlap inside the wall. That is accepted: each piece is watertight and
/// consistently wound, the union is the intended solid, and the space between the handle and the
/// wall is the hole the planner can hook a finger through. To keep the handle's surface inside
/// the wall small, the rings next to the caps are placed where the tube first clears the outer
/// wall; only the two cap rings and the two cap centres lie inside the wall.
pub fn mug() -> Mesh {
    let outer = 0.041; // outer radius of the cup
    let wall = 0.004;
    let inner = outer - wall;
    let height = 0.095;
    let floor = 0.006; // thickness of the bottom
    let edge = 0.004; // fillet radius of the outer bottom edge
    let inner_edge = 0.004; // fillet radius where the inner wall meets the floor
    let rim_z = height - wall / 2.0;
    let profile = Profile::new()
        .line((0.0, 0.0), (outer - edge, 0.0))
        .arc((outer - edge, edge), edge, -FRAC_PI_2, 0.0)
        .line((outer, edge), (outer, rim_z))
        .arc((outer - wall / 2.0, rim_z), wall / 2.0, 0.0, PI)
        .line((inner, rim_z), (inner, floor + inner_edge))
        .arc(
            (inner - inner_edge, floor + inner_edge),
            inner_edge,
            0.0,
            -FRAC_PI_2,
        )
        .line((inner - inner_edge, floor), (0.0, floor));
    let mut mesh = solid_of_revolution(&profile, 0.0035, 96);

    // Handle in the x-z plane on the +x side.
    let centre_x = outer - wall / 2.0; // arc centre, in the middle of the wall
    let centre_z = 0.050;
    let arc_radius = 0.028; // handle spans z in [0.022, 0.078] along its centre line
    let tube = 0.0055; // tube radius
    let around = 24; // vertices per tube cross-section

    // Innermost tube point at arc angle a: x = centre_x + (arc_radius - tube) cos a. It clears
    // the outer wall (x >= outer + 0.5 mm) for |a| <= a_out.
    let a_out = ((outer + 0.0005 - centre_x) / (arc_radius - tube)).acos();
    let along = 48; // bands between the two rings next to the caps
    let cross_section = |a: f64| -> Vec<P3> {
        // Centre line point, its in-plane normal (away from the arc centre) and the y axis.
        let (s, c) = a.sin_cos();
        let centre = [centre_x + arc_radius * c, 0.0, centre_z + arc_radius * s];
        (0..around)
            .map(|k| {
                let psi = TAU * k as f64 / around as f64;
                let (sp, cp) = psi.sin_cos();
                [
                    centre[0] + tube * cp * c,
                    tube * sp,
                    centre[2] + tube * cp * s,
                ]
            })
            .collect()
    };
    let mut rings = vec![Ring::Pole([centre_x, 0.0, centre_z - arc_radius])];
    rings.push(Ring::Loop(cross_section(-FRAC_PI_2)));
    for i in 0..=along {
        let a = -a_out + 2.0 * a_out * i as f64 / along as f64;
        rings.push(Ring::Loop(cross_section(a)));
    }
    rings.push(Ring::Loop(cross_section(FRAC_PI_2)));
    rings.push(Ring::Pole([centre_x, 0.0, centre_z + arc_radius]));
    mesh.append(Mesh::sweep(&rings, false));
    mesh
}

/// Torus: GENUS 1, major radius R = 0.05 m, tube radius r = 0.02 m (R/r = 2.5).
pub fn torus() -> Mesh {
    let (major, minor) = (0.05, 0.02);
    let (n_major, n_minor) = (96, 48);
    let rings: Vec<Ring> = (0..n_major)
        .map(|i| {
            let (s, c) = (TAU * i as f64 / n_major as f64).sin_cos();
            Ring::Loop(
                (0..n_minor)
                    .map(|k| {
                        let (sp, cp) = (TAU * k as f64 / n_minor as f64).sin_cos();
                        let rho = major + minor * cp;
                        [rho * c, rho * s, minor * sp]
                    })
                    .collect(),
            )
        })
        .collect();
    Mesh::sweep(&rings, true)
}

/// Hourglass (a spool): NON-CONVEX, GENUS 0. Two flanges of radius 0.04 m with rounded edges,
/// joined by a smooth waist of radius 0.012 m; 0.12 m tall. The waist is a raised cosine, which
/// meets the flange fillets with a vertical tangent, so the profile is smooth apart from the flat
/// end faces.
pub fn hourglass() -> Mesh {
    let radius = 0.040;
    let waist = 0.012;
    let height = 0.120;
    let fillet = 0.006;
    let (z0, z1) = (fillet, height - fillet); // the waist curve spans these heights
    let profile = Profile::new()
        .line((0.0, 0.0), (radius - fillet, 0.0))
        .arc((radius - fillet, fillet), fillet, -FRAC_PI_2, 0.0)
        .curve(move |t| {
            let r = waist + (radius - waist) * 0.5 * (1.0 + (TAU * t).cos());
            (r, z0 + (z1 - z0) * t)
        })
        .arc((radius - fillet, height - fillet), fillet, 0.0, FRAC_PI_2)
        .line((radius - fillet, height), (0.0, height));
    solid_of_revolution(&profile, 0.003, 96)
}
