//! Checks, and on request computes, a scene's initial hand pose: how far the closest link is
//! from the object mesh and whether the pose is free of object and self-collision.
//!
//! ```text
//! cargo run --release --example place_hand -- scenes/*.toml scenes/paper/*.toml
//! cargo run --release --example place_hand -- --gap 0.01 --along 0,0,1 scenes/barrett_mug.toml
//! ```
//!
//! Without `--gap` it reports each scene as it is; with `--along` alone it also prints the angle
//! between the approach direction and the way from the root link's centre (the palm) to the nearest
//! object point (small when the palm faces the object). With `--gap G --along X,Y,Z` it slides the
//! hand's base along the direction `(X, Y, Z)` of the base frame (the approach direction: the
//! Barrett palm normal is `0,0,1`, the Shadow palm front `0,-1,0`), keeping its orientation and
//! joints, until the closest link is `G` m from the object, and prints the `base_translation`
//! to put into the scene (rounded to 0.1 mm, and reported as rounded). The bundled scenes were
//! placed this way at 10 mm; the test suite checks that each starts 5 to 25 mm away.
//!
//! Distances are between the exact object mesh (normalised as the planner does) and the link
//! hulls, the same figures as the planner's own initial check and result file.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Parser;
use grasp_viz::model::collision::ObjectShape;
use grasp_viz::model::kinematics::{link_poses, Configuration};
use grasp_viz::model::mesh::{self, TriMesh};
use grasp_viz::model::robot::Robot;
use grasp_viz::model::scene::Scene;
use grasp_viz::plan::setup::{initial_configuration, Setup};
use nalgebra::{Unit, Vector3};

#[derive(Parser)]
#[command(about = "Report a scene's initial clearance, or place the hand at a given gap")]
struct Args {
    /// Scene files.
    #[arg(required = true)]
    scenes: Vec<PathBuf>,
    /// Target distance (m) between the closest link and the object.
    #[arg(long, requires = "along")]
    gap: Option<f64>,
    /// Approach direction in the hand's base frame, `X,Y,Z` (moving along it nears the object).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    along: Option<Vec<f64>>,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let mut ok = true;
    for path in &args.scenes {
        if let Err(e) = report(path, &args) {
            eprintln!("{}: {e}", path.display());
            ok = false;
        }
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// Places the hand if asked, then loads the scene as the planner does and prints its figures.
fn report(path: &Path, args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let mut scene = Scene::load(path)?;
    let along = match &args.along {
        Some(a) if a.len() != 3 => return Err("--along takes three numbers: X,Y,Z".into()),
        Some(a) => Some(
            Unit::try_new(Vector3::new(a[0], a[1], a[2]), 1e-12)
                .ok_or("--along must not be the zero vector")?,
        ),
        None => None,
    };
    if let (Some(gap), Some(along)) = (args.gap, &along) {
        let t = place(&scene, gap, along)?.map(|x| (x * 1e4).round() / 1e4);
        scene.robot.base_pose.translation.vector = t;
        println!(
            "{}: base_translation = [{:.4}, {:.4}, {:.4}]",
            scene.name, t.x, t.y, t.z
        );
    }
    let tolerance = scene.solver.contact_tolerance;
    let setup = Setup::load(scene)?;
    let metrics = setup.grasp_metrics(&setup.initial, tolerance);
    let (distance, link) = setup.initial_clearance;
    let (lo, hi) = setup.object.mesh.aabb();
    let e = hi - lo;
    println!(
        "{}: object {:.3} x {:.3} x {:.3} m, closest link `{}` at {:.1} mm, penetration {:.1} mm, \
         self-collision {}, {} object samples",
        setup.scene.name,
        e.x,
        e.y,
        e.z,
        setup.robot.links[link].name,
        distance * 1e3,
        metrics.max_penetration * 1e3,
        if metrics.self_collision { "YES" } else { "no" },
        setup.object_samples.len()
    );
    if let Some(along) = along {
        // Whether the palm faces the object: the approach direction against the way from the
        // root link's centre (the middle of its hull's bounding box) to the nearest object point.
        let centre = match &setup.robot.links[0].hull {
            Some(hull) => {
                let (lo, hi) = hull.mesh.aabb();
                nalgebra::center(&lo, &hi)
            }
            None => nalgebra::Point3::origin(),
        };
        let origin = setup.initial.base * centre;
        let to_object = setup.object_shape.project(&origin).point - origin;
        let approach = setup.initial.base.rotation * along.into_inner();
        println!(
            "{}: approach direction {:.0} deg from the way to the nearest object point",
            setup.scene.name,
            approach.angle(&to_object).to_degrees()
        );
    }
    Ok(())
}

/// The base translation that puts the closest link `gap` m from the object, moving the base
/// along `along` (base frame) from the scene's pose: a 2 mm march to bracket the gap, then
/// bisection. The distance is 0 while any link overlaps the object.
fn place(
    scene: &Scene,
    gap: f64,
    along: &Unit<Vector3<f64>>,
) -> Result<Vector3<f64>, Box<dyn std::error::Error>> {
    let robot = Robot::load(&scene.robot.urdf)?;
    let object = mesh::normalize(&TriMesh::load(&scene.object.mesh)?, scene.object.size)?;
    let shape = ObjectShape::new(&object.mesh)?;
    let start = initial_configuration(scene, &robot)?;
    let direction = start.base.rotation * along.into_inner();
    let at = |s: f64| start.base.translation.vector + direction * s;
    let distance = |s: f64| closest_distance(&robot, &shape, &start, at(s));
    // Bracket: `near` is at or inside the gap, `far` beyond it.
    const STEP: f64 = 0.002;
    let (mut near, mut far) = if distance(0.0) > gap {
        let mut s = 0.0;
        while distance(s + STEP) > gap {
            s += STEP;
            if s > 1.0 {
                return Err("the hand does not reach the object along --along".into());
            }
        }
        (s + STEP, s)
    } else {
        let mut s = 0.0;
        while distance(s - STEP) <= gap {
            s -= STEP;
            if s < -1.0 {
                return Err("the hand does not clear the object along -(--along)".into());
            }
        }
        (s, s - STEP)
    };
    for _ in 0..50 {
        let mid = 0.5 * (near + far);
        if distance(mid) > gap {
            far = mid;
        } else {
            near = mid;
        }
    }
    Ok(at(far))
}

/// The smallest distance (m) between the object and a link hull with the base at `translation`;
/// 0 when a hull overlaps the object.
fn closest_distance(
    robot: &Robot,
    shape: &ObjectShape,
    start: &Configuration,
    translation: Vector3<f64>,
) -> f64 {
    let mut cfg = start.clone();
    cfg.base.translation.vector = translation;
    shape
        .hand_clearance(robot, &link_poses(robot, &cfg))
        .iter()
        .flatten()
        .map(|c| if c.intersects { 0.0 } else { c.distance })
        .fold(f64::INFINITY, f64::min)
}
