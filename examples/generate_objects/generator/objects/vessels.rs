//! Vessels: surfaces of revolution with walls, spouts and handles.

use std::f64::consts::{FRAC_PI_2, PI};

use super::super::mesh::{rotation, Mesh};
use super::super::prism::{prism, rounded_rect};
use super::super::profile::{ring_of_revolution, solid_of_revolution, Profile};
use super::super::tube::{bezier, circle, rounded_rect as rr_section, segment, End, Tube};

/// Wine glass: a THIN STEM (r 3.5 mm) under a DEEP CONCAVITY (the bowl, 2.5 mm wall), on a flat
/// foot; 0.19 m tall, bowl r 0.040. One surface of revolution: foot, stem, outer bowl, a
/// half-round rim, inner bowl down to its floor on the axis.
pub fn wine_glass() -> Mesh {
    let wall = 0.0025;
    let rim = (0.034, 0.190); // outer edge of the rim
    let profile = Profile::new()
        .line((0.0, 0.0), (0.033, 0.0))
        .arc((0.033, 0.0015), 0.0015, -FRAC_PI_2, FRAC_PI_2)
        .cubic([
            (0.033, 0.003),
            (0.006, 0.004),
            (0.0035, 0.006),
            (0.0035, 0.016),
        ])
        .line((0.0035, 0.016), (0.0035, 0.080))
        .cubic([
            (0.0035, 0.080),
            (0.008, 0.083),
            (0.040, 0.084),
            (0.040, 0.140),
        ])
        .cubic([(0.040, 0.140), (0.040, 0.165), (0.035, 0.180), rim])
        .arc((rim.0 - wall / 2.0, rim.1), wall / 2.0, 0.0, PI)
        .cubic([
            (rim.0 - wall, rim.1),
            (0.0325, 0.180),
            (0.0375, 0.165),
            (0.0375, 0.140),
        ])
        .cubic([
            (0.0375, 0.140),
            (0.0375, 0.100),
            (0.018, 0.0925),
            (0.0, 0.0925),
        ]);
    solid_of_revolution(&profile, 0.003, 96)
}

/// Bowl: a WIDE, SHALLOW CONCAVITY with a 4 mm rim; r 0.075, 0.060 tall, on a flat foot
/// (r 0.035) under a 1 cm thick floor.
pub fn bowl() -> Mesh {
    let profile = Profile::new()
        .line((0.0, 0.0), (0.032, 0.0))
        .arc((0.032, 0.003), 0.003, -FRAC_PI_2, 0.0)
        .cubic([
            (0.035, 0.003),
            (0.060, 0.003),
            (0.075, 0.020),
            (0.075, 0.058),
        ])
        .arc((0.073, 0.058), 0.002, 0.0, PI)
        .cubic([
            (0.071, 0.058),
            (0.071, 0.028),
            (0.056, 0.010),
            (0.030, 0.010),
        ])
        .line((0.030, 0.010), (0.0, 0.010));
    solid_of_revolution(&profile, 0.003, 128)
}

/// Pipe: a THROUGH-HOLE as a DEEP CONCAVITY, genus 1. Outer r 0.025, bore r 0.020, 0.12 long,
/// 1.5 mm fillets on the four edges.
pub fn pipe() -> Mesh {
    let (inner, outer, length, f) = (0.020, 0.025, 0.120, 0.0015);
    let profile = Profile::new()
        .line((inner + f, 0.0), (outer - f, 0.0))
        .arc((outer - f, f), f, -FRAC_PI_2, 0.0)
        .line((outer, f), (outer, length - f))
        .arc((outer - f, length - f), f, 0.0, FRAC_PI_2)
        .line((outer - f, length), (inner + f, length))
        .arc((inner + f, length - f), f, FRAC_PI_2, PI)
        .line((inner, length - f), (inner, f))
        .arc((inner + f, f), f, PI, 1.5 * PI);
    ring_of_revolution(&profile, 0.003, 96)
}

/// Kettle (a coffee pot): a body of revolution (r 0.062 at the base, lid and knob on top, 0.163
/// tall) with a TAPERED SPOUT on +x and a D-shaped HANDLE on -x (a 3 x 7 cm hole). The spout and
/// handle are closed tubes whose flat end caps sit inside the body, like the mug's handle.
pub fn kettle() -> Mesh {
    let profile = Profile::new()
        .line((0.0, 0.0), (0.056, 0.0))
        .arc((0.056, 0.006), 0.006, -FRAC_PI_2, 0.0)
        .line((0.062, 0.006), (0.052, 0.125))
        .cubic([
            (0.052, 0.125),
            (0.050, 0.140),
            (0.040, 0.150),
            (0.025, 0.152),
        ])
        .line((0.025, 0.152), (0.009, 0.152))
        .line((0.009, 0.152), (0.009, 0.160))
        .arc((0.006, 0.160), 0.003, 0.0, FRAC_PI_2)
        .line((0.006, 0.163), (0.0, 0.163));
    let mut mesh = solid_of_revolution(&profile, 0.004, 96);
    let spout = bezier([
        [0.052, 0.0, 0.035],
        [0.075, 0.0, 0.045],
        [0.090, 0.0, 0.090],
        [0.105, 0.0, 0.125],
    ]);
    mesh.append(
        Tube {
            centre: &spout,
            section: &|t, psi| circle(0.011 - 0.006 * t, psi),
            normal: [0.0, 1.0, 0.0],
            along: 40,
            around: 24,
        }
        .open(End::Flat, End::Flat),
    );
    let handle = bezier([
        [-0.048, 0.0, 0.118],
        [-0.110, 0.0, 0.125],
        [-0.110, 0.0, 0.030],
        [-0.054, 0.0, 0.028],
    ]);
    mesh.append(
        Tube {
            centre: &handle,
            section: &|_, psi| circle(0.007, psi),
            normal: [0.0, 1.0, 0.0],
            along: 48,
            around: 24,
        }
        .open(End::Flat, End::Flat),
    );
    mesh
}

/// Ladle: a HEMISPHERICAL BOWL (r 0.045, 5 mm wall) with a LONG THIN HANDLE (0.25 m) rising at
/// about 25 degrees. The handle starts as a 10 x 4 mm bar inside the bowl's half-round rim and
/// widens to 20 x 12 mm at its rounded end.
pub fn ladle() -> Mesh {
    let (r, wall) = (0.045, 0.005);
    let profile = Profile::new()
        .arc((0.0, r), r, -FRAC_PI_2, 0.0)
        .arc((r - wall / 2.0, r), wall / 2.0, 0.0, PI)
        .arc((0.0, r), r - wall, 0.0, -FRAC_PI_2);
    let mut mesh = solid_of_revolution(&profile, 0.003, 96);
    let handle = bezier([
        [r - wall / 2.0, 0.0, r],
        [0.080, 0.0, 0.050],
        [0.160, 0.0, 0.090],
        [0.260, 0.0, 0.135],
    ]);
    mesh.append(
        Tube {
            centre: &handle,
            // Half-sizes: 2 -> 6 mm across the bar (z, the normal), 5 -> 10 mm wide (y).
            section: &|t, psi| {
                let grow = (t / 0.3).min(1.0);
                rr_section(0.002 + 0.004 * grow, 0.005 + 0.005 * grow, 0.0018, psi)
            },
            normal: [0.0, 0.0, 1.0],
            along: 64,
            around: 32,
        }
        .open(End::Flat, End::Round(0.006)),
    );
    mesh
}

/// Spray bottle: a body of revolution (r 0.033, a neck r 0.012) under a head block with a
/// nozzle, and a THIN CURVED TRIGGER (5 mm thick) hanging free in front of the neck.
pub fn spray_bottle() -> Mesh {
    let profile = Profile::new()
        .line((0.0, 0.0), (0.029, 0.0))
        .arc((0.029, 0.004), 0.004, -FRAC_PI_2, 0.0)
        .line((0.033, 0.004), (0.033, 0.120))
        .cubic([
            (0.033, 0.120),
            (0.033, 0.137),
            (0.013, 0.138),
            (0.012, 0.147),
        ])
        .line((0.012, 0.147), (0.012, 0.175))
        .line((0.012, 0.175), (0.0, 0.175));
    let mut mesh = solid_of_revolution(&profile, 0.004, 96);
    // The head: a rounded block 0.072 long (x), 0.027 tall, 0.026 wide, built along z and
    // turned so that its axis is y.
    let head = prism(
        &|inset| rounded_rect(0.036 - inset, 0.0135 - inset, 0.006 - inset, 96),
        -0.013,
        0.013,
        0.002,
    );
    mesh.append(head.placed(rotation::x(FRAC_PI_2), [0.014, 0.0, 0.1835]));
    let nozzle = segment([0.046, 0.0, 0.190], [0.058, 0.0, 0.190]);
    mesh.append(
        Tube {
            centre: &nozzle,
            section: &|_, psi| circle(0.004, psi),
            normal: [0.0, 0.0, 1.0],
            along: 4,
            around: 16,
        }
        .open(End::Flat, End::Round(0.0015)),
    );
    let trigger = bezier([
        [0.034, 0.0, 0.176],
        [0.036, 0.0, 0.163],
        [0.042, 0.0, 0.156],
        [0.047, 0.0, 0.150],
    ]);
    mesh.append(
        Tube {
            centre: &trigger,
            section: &|_, psi| rr_section(0.0025, 0.006, 0.0015, psi),
            normal: [1.0, 0.0, 0.0],
            along: 16,
            around: 24,
        }
        .open(End::Flat, End::Round(0.0025)),
    );
    mesh
}
