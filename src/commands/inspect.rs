//! `grasp-viz inspect SCENE.toml | HAND.urdf`: the hand and the object as the planner sees them.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use super::overrides::positive_flag;
use super::{exit, load, Error, Overrides};
use crate::model::robot::{AllowReason, Drive, Robot};
use crate::model::scene::DEFAULT_RADIUS;
use crate::plan::closing::flexions;
use crate::plan::placement::{read_hand, thumb};
use crate::plan::setup::Setup;

/// Load a scene (or a bare URDF) and print the robot and the object as the planner sees them.
#[derive(clap::Args, Debug)]
pub struct InspectArgs {
    /// A scene file (`scenes/*.toml`) or a URDF file (`*.urdf`).
    pub path: PathBuf,
    /// Poisson-disk radius in m (overrides the scene's `sampling.radius`).
    #[arg(long)]
    pub radius: Option<f64>,
    /// Random seed of the sampling (overrides the scene's `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
}

/// Loads and samples the scene or URDF and prints what it found.
pub fn run(args: InspectArgs) -> Result<u8, Error> {
    let InspectArgs { path, radius, seed } = args;
    let overrides = Overrides {
        radius,
        seed,
        ..Overrides::default()
    };
    let is_urdf = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("urdf"));
    let report = if is_urdf {
        let radius = match radius {
            Some(r) => positive_flag("--radius", r, "m")?,
            None => DEFAULT_RADIUS,
        };
        inspect_urdf(&path, radius, seed.unwrap_or(0))?
    } else {
        describe_setup(&load(&path, &overrides, 1)?)
    };
    print!("{report}");
    Ok(exit::SUCCESS)
}

/// A bare URDF: the robot loaded and its hulls sampled at `radius` (m).
fn inspect_urdf(path: &Path, radius: f64, seed: u64) -> Result<String, Error> {
    let clock = Instant::now();
    let robot = Robot::load(path)?;
    let load = clock.elapsed();
    let clock = Instant::now();
    let samples = robot.sample_hulls(radius, seed)?;
    let sampling = clock.elapsed();
    let counts: Vec<Option<usize>> = samples
        .iter()
        .map(|s| s.as_ref().map(|s| s.len()))
        .collect();
    Ok(describe_robot(&robot, &counts, radius, load, sampling))
}

/// The scene as the planner sees it: the robot, the object and its samples, the initial pose.
fn describe_setup(setup: &Setup) -> String {
    let counts: Vec<Option<usize>> = setup
        .hand_samples
        .iter()
        .map(|s| s.as_ref().map(|s| s.len()))
        .collect();
    let t = &setup.timing;
    let mut out = describe_robot(
        &setup.robot,
        &counts,
        setup.scene.sampling.radius,
        t.robot_load,
        t.robot_sampling,
    );
    let o = &setup.object;
    let (lo, hi) = o.mesh.aabb();
    let extent = hi - lo;
    let s = &setup.object_samples;
    let _ = writeln!(out, "\nobject {}", setup.scene.object.mesh.display());
    let _ = writeln!(
        out,
        "  {} triangles, {} ({}), scale {:.6} x file units, translation [{:.6}, {:.6}, {:.6}] m",
        o.mesh.triangles.len(),
        if o.closed { "closed" } else { "open" },
        format!("centred at its {:?} centroid", o.centre).to_lowercase(),
        o.scale,
        o.translation.x,
        o.translation.y,
        o.translation.z
    );
    let _ = writeln!(
        out,
        "  extent after normalisation {:.4} x {:.4} x {:.4} m, area {:.5} m^2",
        extent.x,
        extent.y,
        extent.z,
        o.mesh.area()
    );
    let _ = writeln!(
        out,
        "  {} samples at r = {} m ({:.3e} m^2 per sample); load {}, sampling {}",
        s.len(),
        s.radius,
        s.area_per_sample(),
        ms(t.object_load),
        ms(t.object_sampling)
    );
    let base = &setup.initial.base;
    let rpy = base.rotation.euler_angles();
    let _ = writeln!(
        out,
        "\ninitial base translation [{:.4}, {:.4}, {:.4}] m, rpy [{:.4}, {:.4}, {:.4}] rad",
        base.translation.x, base.translation.y, base.translation.z, rpy.0, rpy.1, rpy.2
    );
    let (gap, link) = setup.initial_clearance;
    let _ = writeln!(
        out,
        "  closest link to the object: `{}`, {:.1} mm away",
        setup.robot.links[link].name,
        gap * 1e3
    );
    for (d, v) in setup.robot.dofs.iter().zip(&setup.initial.q) {
        let _ = writeln!(out, "  {} = {v:.4}", d.name);
    }
    out
}

/// The robot's links, joints, couplings and samples, with load and sampling times.
fn describe_robot(
    robot: &Robot,
    sample_counts: &[Option<usize>],
    radius: f64,
    load: Duration,
    sampling: Duration,
) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "robot `{}` ({})", robot.name, robot.urdf.display());
    let _ = writeln!(
        out,
        "  {} links, {} joints; free variables: 6 (floating base) + {} joints",
        robot.links.len(),
        robot.joints.len(),
        robot.dofs.len()
    );
    let _ = writeln!(
        out,
        "  load {}, hull sampling {} at r = {radius} m",
        ms(load),
        ms(sampling)
    );
    let _ = writeln!(out, "free joints (bounds):");
    for d in &robot.dofs {
        let kind = format!("{:?}", robot.joints[d.joint].kind).to_lowercase();
        let _ = writeln!(out, "  {:<24} {kind:<9} [{}, {}]", d.name, d.lower, d.upper);
    }
    let coupled: Vec<_> = robot.joints.iter().filter(|j| j.mimics.is_some()).collect();
    if !coupled.is_empty() {
        let _ = writeln!(out, "mimic couplings:");
        for j in coupled {
            let text = match j.drive {
                Drive::Dof {
                    dof,
                    multiplier,
                    offset,
                } => format!("= {multiplier} * {} + {offset}", robot.dofs[dof].name),
                Drive::Locked { value } => format!("held at {value}"),
            };
            let _ = writeln!(out, "  {:<24} {text}", j.name);
        }
    }
    let _ = writeln!(out, "links (hull vertices, hull volume, samples):");
    let mut total = 0;
    for (link, count) in robot.links.iter().zip(sample_counts) {
        match (&link.hull, count) {
            (Some(h), Some(n)) => {
                total += n;
                let _ = writeln!(
                    out,
                    "  {:<24} {:>5} vertices  {:>10.3e} m^3  {:>6} samples",
                    link.name,
                    h.vertex_count(),
                    h.volume,
                    n
                );
            }
            _ => {
                let _ = writeln!(out, "  {:<24} (no geometry)", link.name);
            }
        }
    }
    let _ = writeln!(out, "  total hand samples: {total}");
    describe_hand(&mut out, robot);
    describe_allowed(&mut out, robot);
    for w in &robot.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    out
}

/// The palm, axes, fingers and closing directions that automatic placement reads from the
/// tree, with the joints at their defaults ([`read_hand`]).
fn describe_hand(out: &mut String, robot: &Robot) {
    let q = robot.default_dofs();
    let hand = match read_hand(robot, &q) {
        Ok(hand) => hand,
        Err(e) => {
            let _ = writeln!(out, "hand: {e}");
            return;
        }
    };
    let vector = |v: &nalgebra::Vector3<f64>| format!("[{:.3}, {:.3}, {:.3}]", v.x, v.y, v.z);
    let f = &hand.frame;
    let _ = writeln!(
        out,
        "hand (as automatic placement reads it, joints at their defaults; the root link's frame):"
    );
    let _ = writeln!(
        out,
        "  palm `{}`; approach axis (palm toward the half-closed fingers) {}, spread axis (the \
         fingers wrap round it) {}, grasp centre {:.1} mm from the palm",
        robot.links[hand.fingers.palm].name,
        vector(&f.approach),
        vector(&f.spread),
        1e3 * (f.grasp_centre - f.palm_centre).norm()
    );
    let _ = writeln!(
        out,
        "  {} fingers, each closing its DOFs toward the far end of their range (+ upper, - lower; \
         `flexion`: turning within 30 deg of the spread axis, which the closing stage may sweep):",
        hand.fingers.names.len()
    );
    let flexion = flexions(robot);
    for (name, dofs) in hand.fingers.names.iter().zip(&hand.closing) {
        let dofs: Vec<String> = dofs
            .iter()
            .map(|&(k, sign)| {
                format!(
                    "{} {}{}",
                    robot.dofs[k].name,
                    if sign > 0.0 { '+' } else { '-' },
                    if flexion[k] { " flexion" } else { "" }
                )
            })
            .collect();
        let _ = writeln!(out, "    {name:<22} {}", dofs.join(", "));
    }
    let _ = match thumb(robot, &hand, &q) {
        Some(t) => writeln!(
            out,
            "  thumb `{}` (its links lie across the grasp centre from the other fingers')",
            hand.fingers.names[t]
        ),
        None => writeln!(out, "  no thumb (no one finger opposes the others)"),
    };
}

/// The pairs of links with hulls that may touch, and why: the adjacent ones as a count, the
/// others by name.
fn describe_allowed(out: &mut String, robot: &Robot) {
    let pairs = robot.disabled_pairs();
    let adjacent = pairs
        .iter()
        .filter(|(_, _, r)| *r == AllowReason::Adjacent)
        .count();
    let _ = writeln!(
        out,
        "link pairs allowed to touch: {} ({adjacent} adjacent{})",
        pairs.len(),
        if pairs.len() > adjacent {
            "; the others:"
        } else {
            ""
        }
    );
    for (a, b, reason) in pairs.iter().filter(|(_, _, r)| *r != AllowReason::Adjacent) {
        let _ = writeln!(out, "  {a} - {b} ({})", reason.name());
    }
}

fn ms(d: Duration) -> String {
    format!("{:.1} ms", d.as_secs_f64() * 1e3)
}
