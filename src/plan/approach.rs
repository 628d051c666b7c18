//! The initial poses of a multi-start search: the scene's approach, the same hand pose
//! carried rigidly round the object to approach it from other sides, and the hand placed along
//! the object's principal axes.
//!
//! The SQP is a local method (the paper leaves a global search to future work, Sec. VII): from
//! one initial pose it finds the grasp that pose leads to, and on some objects that grasp slides
//! off a thin or curved part and holds nothing. A user would turn the hand and try again; the
//! planner does the same. Rotation `k` of [`approaches`] turns the scene's initial pose about
//! the object's centre (the planning frame's origin, where [`crate::model::mesh::normalize`]
//! puts the centroid) by the `k`-th rotation of the list below, then slides the hand along the
//! line from the object's centre through the hand's centre until its closest link is as far
//! from the object as in the scene's own pose. [`along_axes`] places the hand by the object's
//! shape instead: palm toward it along each principal axis, the fingers wrapping round another
//! ([`placement::place_facing`]), slid in to the same gap. The joints keep the scene's values.
//! Which of them the search plans, and in which order, the scouts decide
//! ([`crate::plan::scout`]).

use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::judge::Judgement;
use crate::model::collision::ObjectShape;
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::mesh::PrincipalAxes;
use crate::model::robot::Robot;
use crate::model::scene::MAX_APPROACHES;
use crate::plan::outcome::Outcome;
use crate::plan::placement;
use crate::plan::scout::Scout;

/// One approach: which rotation made it, and the initial configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Approach {
    /// How the pose was made, for the log and the result file (`"the scene's pose"`,
    /// `"rolled 90 deg about the approach axis"`, ...).
    pub label: String,
    pub initial: Configuration,
    /// The grasp closed at this pose before it was planned, and its judgement
    /// ([`crate::plan::scout`]); `None` for the scene's pose, which is planned first unscouted.
    pub scout: Option<Scout>,
}

/// The rotation axes of the approaches, relative to the scene's approach.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Axis {
    /// The approach axis `a`: from the object's centre to the hand's centre.
    Approach,
    /// The planning frame's axis (x, y or z: the object file's axes) least aligned with `a`,
    /// made perpendicular to it.
    Side,
    /// `a x side`.
    Third,
}

/// The rotations of the approaches in the order they are tried: the scene's pose, the hand
/// rolled a quarter turn about its approach axis (fingers wrapping the other way round the
/// object), the opposite side, the other quarter roll, the half roll, then the four sides in
/// between.
const ROTATIONS: [(&str, Axis, f64); MAX_APPROACHES] = [
    ("the scene's pose", Axis::Approach, 0.0),
    (
        "rolled 90 deg about the approach axis",
        Axis::Approach,
        90.0,
    ),
    ("from the opposite side", Axis::Side, 180.0),
    (
        "rolled -90 deg about the approach axis",
        Axis::Approach,
        -90.0,
    ),
    (
        "rolled 180 deg about the approach axis",
        Axis::Approach,
        180.0,
    ),
    ("turned 90 deg about the side axis", Axis::Side, 90.0),
    ("turned -90 deg about the side axis", Axis::Side, -90.0),
    ("turned 90 deg about the third axis", Axis::Third, 90.0),
    ("turned -90 deg about the third axis", Axis::Third, -90.0),
];

/// The first `count` approaches (at most [`MAX_APPROACHES`]) from the scene's `initial` pose,
/// which must be collision-free. An approach whose hand cannot be placed clear of the object
/// along its line (it would have to go further than ten object sizes) is left out.
pub fn approaches(
    robot: &Robot,
    object: &ObjectShape,
    object_size: f64,
    initial: &Configuration,
    count: usize,
) -> Vec<Approach> {
    let gap = clearance(robot, object, initial);
    let centre = hand_centre(robot, initial);
    let Some(a) = Unit::try_new(centre.coords, 1e-9) else {
        // The hand's centre is at the object's: no approach axis; only the scene's pose.
        return vec![Approach::scene(initial)];
    };
    let side = side_axis(&a);
    let third = Unit::new_normalize(a.cross(&side));
    ROTATIONS
        .iter()
        .take(count)
        .filter_map(|&(label, axis, degrees)| {
            if degrees == 0.0 {
                return Some(Approach::scene(initial));
            }
            let axis = match axis {
                Axis::Approach => a,
                Axis::Side => side,
                Axis::Third => third,
            };
            let turn = UnitQuaternion::from_axis_angle(&axis, degrees.to_radians());
            let turned = Configuration {
                base: Isometry3::from_parts(Translation3::identity(), turn) * initial.base,
                q: initial.q.clone(),
            };
            place(
                robot,
                object,
                &turned,
                &(turn * centre.coords),
                gap,
                object_size,
            )
            .map(|initial| Approach {
                label: label.to_string(),
                initial,
                scout: None,
            })
        })
        .collect()
}

impl Approach {
    /// The scene's own pose, the search's first approach.
    pub fn scene(initial: &Configuration) -> Approach {
        Approach {
            label: ROTATIONS[0].0.to_string(),
            initial: initial.clone(),
            scout: None,
        }
    }
}

/// The names of the principal axes, shortest first.
const AXIS_NAMES: [&str; 3] = ["shortest", "middle", "longest"];

/// The hand, with the scene's joint values, placed along the object's principal `axes` (the
/// shape's own axes, [`PrincipalAxes`]): its approach axis along each axis, from either side,
/// its spread axis (the one the fingers wrap round, [`placement`]) along each of the two
/// others, either way: 24 poses, each slid in until its closest link is as far from the object
/// as in the scene's `initial` pose. A plate is met face-on (the fingers round its rim) and
/// edge-on (the fingers across its thickness), a bar across its length and from its end.
/// None for a hand that automatic placement cannot read ([`placement::hand_frame`]); a pose
/// that no slide clears is left out.
pub fn along_axes(
    robot: &Robot,
    object: &ObjectShape,
    object_size: f64,
    axes: &PrincipalAxes,
    initial: &Configuration,
) -> Vec<Approach> {
    let Ok(hand) = placement::hand_frame(robot, &initial.q) else {
        return Vec::new();
    };
    let gap = clearance(robot, object, initial);
    let mut poses = Vec::new();
    for (i, a) in axes.axes.iter().enumerate() {
        for (side, a) in [("negative", a.into_inner()), ("positive", -a.into_inner())] {
            for (j, l) in axes.axes.iter().enumerate().filter(|&(j, _)| j != i) {
                for (turn, l) in [("", l.into_inner()), (", turned over", -l.into_inner())] {
                    let placed = placement::place_facing(
                        robot,
                        &hand,
                        &initial.q,
                        &a,
                        &l,
                        object,
                        object_size,
                        gap,
                    );
                    poses.extend(placed.map(|initial| Approach {
                        label: format!(
                            "along the {} axis from its {side} side, fingers round the {} \
                             axis{turn}",
                            AXIS_NAMES[i], AXIS_NAMES[j]
                        ),
                        initial,
                        scout: None,
                    }));
                }
            }
        }
    }
    poses
}

/// The mean of the link hulls' vertex centroids at `cfg` (planning frame), m.
pub fn hand_centre(robot: &Robot, cfg: &Configuration) -> Point3<f64> {
    let poses = link_poses(robot, cfg);
    let centroids: Vec<Vector3<f64>> = robot
        .links
        .iter()
        .zip(&poses)
        .filter_map(|(link, pose)| {
            let hull = link.hull.as_ref()?;
            let sum: Vector3<f64> = hull.mesh.vertices.iter().map(|v| v.coords).sum();
            Some((pose * Point3::from(sum / hull.mesh.vertices.len() as f64)).coords)
        })
        .collect();
    Point3::from(centroids.iter().sum::<Vector3<f64>>() / centroids.len().max(1) as f64)
}

/// The planning-frame axis least aligned with `a`, made perpendicular to it.
pub fn side_axis(a: &Unit<Vector3<f64>>) -> Unit<Vector3<f64>> {
    let least = (0..3)
        .min_by(|&i, &j| a[i].abs().total_cmp(&a[j].abs()))
        .unwrap_or(0);
    let e = Vector3::ith(least, 1.0);
    Unit::new_normalize(e - a.into_inner() * a.dot(&e))
}

/// The smallest distance between a link hull and the object at `cfg`, m; 0 when some link
/// intersects it.
pub fn clearance(robot: &Robot, object: &ObjectShape, cfg: &Configuration) -> f64 {
    object
        .hand_clearance(robot, &link_poses(robot, cfg))
        .iter()
        .flatten()
        .map(|c| if c.intersects { 0.0 } else { c.distance })
        .fold(f64::INFINITY, f64::min)
}

/// `cfg`, whose hand centre is at `centre`, slid along the line from the object's centre through
/// it until its clearance is `gap` to within 2% (a bisection on the slide between a clearance
/// below `gap` and one at least `gap`; the result is always at least `gap` away), or `None` when
/// no slide outward of up to ten object sizes clears the object.
pub fn place(
    robot: &Robot,
    object: &ObjectShape,
    cfg: &Configuration,
    centre: &Vector3<f64>,
    gap: f64,
    object_size: f64,
) -> Option<Configuration> {
    let slid = |t: f64| Configuration {
        base: Translation3::from(centre.normalize() * t) * cfg.base,
        q: cfg.q.clone(),
    };
    // Whether every link is at least `gap` away: the bounded query, which neither finishes a
    // far link's search nor measures the depth of a link inside the object.
    let clear_at = |t: f64| !object.hand_within(robot, &link_poses(robot, &slid(t)), gap);
    // Bracket the slide: `near` too close (or in collision), `far` at least `gap` away. Inward
    // the hand moves in tenths of the object's size and never past the object's centre, so it
    // cannot jump through the object.
    let step = 0.1 * object_size;
    let (mut near, mut far) = (0.0, 0.0);
    if clear_at(0.0) {
        let deepest = -centre.norm();
        loop {
            near = (far - step).max(deepest);
            if !clear_at(near) {
                break;
            }
            if near <= deepest {
                return Some(slid(near));
            }
            far = near;
        }
    } else {
        far = step;
        while !clear_at(far) {
            near = far;
            far += step;
            if far > 10.0 * object_size {
                return None;
            }
        }
    }
    while far - near > 0.02 * gap {
        let mid = 0.5 * (near + far);
        if clear_at(mid) {
            far = mid;
        } else {
            near = mid;
        }
    }
    Some(slid(far))
}

/// One approach planned: where it started, how long it ran, how well its grasp holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Attempt {
    pub label: String,
    pub initial: Configuration,
    /// Its scout's judgement ([`Approach::scout`]).
    pub scout: Option<Judgement>,
    /// Whether the grasp kept from it is its scout's, which ranked above its plan's.
    pub kept_scout: bool,
    /// Accepted SQP iterations of this approach's plan.
    pub iterations: usize,
    /// The grasp kept from it, and its judgement.
    pub grasp: Configuration,
    pub judgement: Judgement,
    /// The viewer's timeline (`Iterate::iteration`) when its plan ended.
    pub reported: usize,
}

impl Attempt {
    /// `approach` planned to `outcome`, whose kept grasp (its scout's when `kept_scout`) was
    /// judged `judgement`, its plan ending at the viewer's iteration `reported`.
    pub fn of(
        approach: &Approach,
        outcome: &Outcome,
        judgement: Judgement,
        kept_scout: bool,
        reported: usize,
    ) -> Attempt {
        Attempt {
            label: approach.label.clone(),
            initial: approach.initial.clone(),
            scout: approach.scout.as_ref().map(|s| s.judgement),
            kept_scout,
            iterations: outcome.iterations,
            grasp: outcome.configuration.clone(),
            judgement,
            reported,
        }
    }
}
