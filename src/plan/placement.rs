//! Automatic placement of any hand: its palm toward the object, the fingers' wrap around the
//! object's longest axis, the closest link a gap away. No per-hand numbers: the palm, the
//! fingers and the way they close are read from the kinematic tree.
//!
//! In the hand's base frame, with the joints at their scene values (open), the palm is the link
//! the fingers branch from ([`Fingers`]) and `c_p` its hull's centroid; the fingers are flexed
//! halfway to the far end of each joint's range from its default value (URDF hands open at their
//! default, 0, and close toward the other limit), and `c_g`, the mean of the finger links' hull
//! centroids there (the joints above the palm, a wrist or an arm, stay as they are), is where a
//! half-closed hand wraps: the **grasp centre**. The approach axis is
//! `d = (c_g - c_p) / |c_g - c_p|`, the fingers' extension `e` the direction from `c_p` to their
//! first links, made perpendicular to `d`, and the spread axis `s = d x e` the axis the fingers
//! wrap around.
//!
//! The object's axes are its normalised mesh's box axes: the hand approaches along the shortest
//! (`a`, from its negative side), its spread axis along the longest (`l`), so the rotation takes
//! `(d, s, d x s)` to `(a, l, a x l)`. The hand starts with its grasp centre on the line through
//! the object's centre along `-a`, and slides along it until its closest link is `gap` from the
//! object ([`crate::plan::approach::place`], the same slide the multi-start search's approaches
//! use).

use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};

use crate::model::collision::ObjectShape;
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::mesh::NormalizedMesh;
use crate::model::robot::{Fingers, Robot};
use crate::plan::approach;

/// The gap between the hand's closest link and the object that an automatic placement leaves,
/// m: the bundled scenes' 10 mm.
pub const AUTO_GAP: f64 = 0.01;

/// A hand that cannot be placed automatically; the message says why and what to give instead.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlacementError {
    #[error(
        "robot `{0}` has no finger (no moving joint below a palm): it cannot be placed \
         automatically; give `robot.base_translation` and `robot.base_rotation_xyzw`"
    )]
    NoFinger(String),
    #[error(
        "robot `{0}`: the fingers of the half-closed hand are where the palm is, so the palm's \
         facing is unknown; give `robot.base_translation` and `robot.base_rotation_xyzw`"
    )]
    NoFacing(String),
    #[error(
        "robot `{0}`: no slide along the approach clears the object by the gap; give \
         `robot.base_translation` and `robot.base_rotation_xyzw`"
    )]
    NoClearance(String),
}

/// What placement reads from the hand (in its base frame, m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandFrame {
    /// The palm's hull centroid and the grasp centre of the half-closed hand.
    pub palm_centre: Point3<f64>,
    pub grasp_centre: Point3<f64>,
    /// The approach axis (palm toward the grasp centre) and the spread axis.
    pub approach: Unit<Vector3<f64>>,
    pub spread: Unit<Vector3<f64>>,
}

/// The centroid of link `l`'s hull vertices at `pose`, if it has a hull.
/// The centroid of link `l`'s hull vertices at `pose` (m); `None` for a link without a hull.
pub fn hull_centroid(robot: &Robot, l: usize, pose: &Isometry3<f64>) -> Option<Vector3<f64>> {
    let hull = robot.links[l].hull.as_ref()?;
    let sum: Vector3<f64> = hull.mesh.vertices.iter().map(|v| v.coords).sum();
    Some((pose * Point3::from(sum / hull.mesh.vertices.len() as f64)).coords)
}

fn mean(points: &[Vector3<f64>]) -> Option<Vector3<f64>> {
    (!points.is_empty()).then(|| points.iter().sum::<Vector3<f64>>() / points.len() as f64)
}

/// The finger DOFs of `robot` moved from `q` halfway to the far end of their range (the way
/// URDF hands close, see the module docs); the others as they are.
fn half_closed(robot: &Robot, fingers: &Fingers, q: &[f64]) -> Vec<f64> {
    flexed(robot, fingers, q, 0.5)
}

/// The finger DOFs of `robot` moved from `q` the fraction `t` of the way to the far end of
/// their range (0 open, 1 closed); the others as they are.
pub fn flexed(robot: &Robot, fingers: &Fingers, q: &[f64], t: f64) -> Vec<f64> {
    robot
        .dofs
        .iter()
        .zip(q)
        .enumerate()
        .map(|(k, (d, &v))| match closing_sign(robot, fingers, k, v) {
            Some(_) => v + t * (d.far_limit(v) - v),
            None => v,
        })
        .collect()
}

/// The way DOF `k` closes the hand from `v`: +1 toward its upper limit, -1 toward its lower
/// (the far end of its range); `None` for a DOF above the palm or without finite limits. Only
/// the fingers flex: a joint above the palm (a wrist, an arm) would carry the palm and the
/// fingers together and turn the approach axis (on the Shadow Hand's own URDF, with its two
/// wrist joints, the hand then met the object with its fingertips).
fn closing_sign(robot: &Robot, fingers: &Fingers, k: usize, v: f64) -> Option<f64> {
    let d = &robot.dofs[k];
    let far = d.far_limit(v);
    let finger = fingers.of_link[robot.joints[d.joint].child].is_some();
    (far.is_finite() && finger).then(|| if far >= v { 1.0 } else { -1.0 })
}

/// How a hand closes, as placement reads it ([`read_hand`]).
#[derive(Clone, Debug, PartialEq)]
pub struct HandReading {
    pub frame: HandFrame,
    pub fingers: Fingers,
    /// Per finger (in [`Fingers`] order), its DOFs and the way each closes (+1 toward the upper
    /// limit, -1 toward the lower).
    pub closing: Vec<Vec<(usize, f64)>>,
}

/// How far the thumb's opposition must stand below the next finger's (a difference of cosines)
/// for it to be named: a gripper whose two fingers oppose each other alike has no thumb.
const THUMB_MARGIN: f64 = 0.2;

/// The thumb of the hand read as `hand` at the joint values `q` (open), in [`Fingers`] order,
/// for `grasp-viz inspect`: the finger that opposes the others across the grasp. Seen from the
/// grasp centre, across the approach axis, the mean of a finger's link origins lies in a
/// direction `u_f`; the thumb is the finger whose `u_f` points most against the sum of the
/// others', with a cosine below 0 and [`THUMB_MARGIN`] below the next finger's. Measured on the
/// six hands of the bundle and the fixtures at their defaults: the Barrett's and the BH282's
/// fixed finger -1.00 (the next -0.56), the Shadow's thumb -0.18 and -0.20 (the little
/// finger +0.35, +0.37), the Allegro's -0.46 (+0.26), the Inspire's -0.49 (+0.44). Two rules
/// tried before named the wrong finger or none: the finger leaving the palm farthest from the
/// others (the Shadow's little finger, whose metacarpal sits low), and the finger closing most
/// against the others (the Shadow's and the Inspire's thumbs lie beside the palm when open and
/// close across it). Nothing plans by it: every finger closes by its own DOFs.
pub fn thumb(robot: &Robot, hand: &HandReading, q: &[f64]) -> Option<usize> {
    let (fingers, frame) = (&hand.fingers, &hand.frame);
    let poses = link_poses(
        robot,
        &Configuration {
            base: Isometry3::identity(),
            q: q.to_vec(),
        },
    );
    let d = frame.approach.into_inner();
    let directions: Vec<Vector3<f64>> = (0..fingers.names.len())
        .map(|f| {
            let origins: Vec<Vector3<f64>> = (0..robot.links.len())
                .filter(|&l| fingers.of_link[l] == Some(f))
                .map(|l| poses[l].translation.vector)
                .collect();
            let r = frame.grasp_centre.coords - mean(&origins).unwrap_or(frame.grasp_centre.coords);
            (r - d * d.dot(&r)).try_normalize(1e-9).unwrap_or_default()
        })
        .collect();
    let total: Vector3<f64> = directions.iter().sum();
    let mut opposition: Vec<(f64, usize)> = directions
        .iter()
        .enumerate()
        .map(|(f, u)| {
            let others = (total - u).try_normalize(1e-9).unwrap_or_default();
            (u.dot(&others), f)
        })
        .collect();
    opposition.sort_by(|a, b| a.0.total_cmp(&b.0));
    match opposition.as_slice() {
        [(lowest, f), (next, _), ..] if *lowest < 0.0 && next - lowest > THUMB_MARGIN => Some(*f),
        _ => None,
    }
}

/// The palm, the axes, the fingers and the way each closes of `robot` at the joint values `q`
/// (open), for `grasp-viz inspect` and the closing stage's flexions
/// ([`crate::plan::closing::flexions`]).
pub fn read_hand(robot: &Robot, q: &[f64]) -> Result<HandReading, PlacementError> {
    let frame = hand_frame(robot, q)?;
    let fingers = Fingers::of(robot);
    let mut closing = vec![Vec::new(); fingers.names.len()];
    for (k, d) in robot.dofs.iter().enumerate() {
        if let (Some(f), Some(sign)) = (
            fingers.of_link[robot.joints[d.joint].child],
            closing_sign(robot, &fingers, k, q[k]),
        ) {
            closing[f].push((k, sign));
        }
    }
    Ok(HandReading {
        frame,
        fingers,
        closing,
    })
}

/// The hand's palm, grasp centre and axes at the joint values `q` (see the module docs).
pub fn hand_frame(robot: &Robot, q: &[f64]) -> Result<HandFrame, PlacementError> {
    let fingers = Fingers::of(robot);
    let finger_links: Vec<usize> = (0..robot.links.len())
        .filter(|&l| fingers.of_link[l].is_some() && robot.links[l].hull.is_some())
        .collect();
    if fingers.names.is_empty() || finger_links.is_empty() {
        return Err(PlacementError::NoFinger(robot.name.clone()));
    }
    let at = |q: Vec<f64>| {
        link_poses(
            robot,
            &Configuration {
                base: Isometry3::identity(),
                q,
            },
        )
    };
    let open = at(q.to_vec());
    let half = at(half_closed(robot, &fingers, q));
    let palm = hull_centroid(robot, fingers.palm, &open[fingers.palm])
        .unwrap_or(open[fingers.palm].translation.vector);
    let centroids = |poses: &[Isometry3<f64>], links: &[usize]| {
        let points: Vec<Vector3<f64>> = links
            .iter()
            .filter_map(|&l| hull_centroid(robot, l, &poses[l]))
            .collect();
        mean(&points)
    };
    let grasp = centroids(&half, &finger_links).expect("finger links have hulls");
    let approach = Unit::try_new(grasp - palm, 1e-6)
        .ok_or_else(|| PlacementError::NoFacing(robot.name.clone()))?;
    // The fingers' first links: those whose parent is not in the same finger.
    let first: Vec<usize> = finger_links
        .iter()
        .copied()
        .filter(|&l| {
            let parent = robot.links[l].parent_joint.map(|j| robot.joints[j].parent);
            parent.is_none_or(|p| fingers.of_link[p] != fingers.of_link[l])
        })
        .collect();
    let reach = centroids(&open, &first).unwrap_or(grasp) - palm;
    let extension = reach - approach.into_inner() * approach.dot(&reach);
    let extension =
        Unit::try_new(extension, 1e-9).unwrap_or_else(|| approach::side_axis(&approach));
    let spread = Unit::new_normalize(approach.cross(&extension));
    Ok(HandFrame {
        palm_centre: Point3::from(palm),
        grasp_centre: Point3::from(grasp),
        approach,
        spread,
    })
}

/// The hand of `robot` with joint values `q` placed at `gap` from `object` (planning frame),
/// palm toward it (see the module docs).
pub fn place_automatically(
    robot: &Robot,
    q: &[f64],
    mesh: &NormalizedMesh,
    object: &ObjectShape,
    object_size: f64,
    gap: f64,
) -> Result<Configuration, PlacementError> {
    let hand = hand_frame(robot, q)?;
    let (lo, hi) = mesh.mesh.aabb();
    let extent = hi - lo;
    let order = |pick_max: bool| {
        (0..3)
            .reduce(|a, b| {
                let better = if pick_max {
                    extent[b] > extent[a]
                } else {
                    extent[b] < extent[a]
                };
                if better {
                    b
                } else {
                    a
                }
            })
            .unwrap_or(0)
    };
    let (short, long) = (order(false), order(true));
    let a = Vector3::ith(short, 1.0);
    // With a cube every axis ties: take the next one for the spread.
    let l = Vector3::ith(if long == short { (short + 1) % 3 } else { long }, 1.0);
    place_facing(robot, &hand, q, &a, &l, object, object_size, gap)
        .ok_or_else(|| PlacementError::NoClearance(robot.name.clone()))
}

/// The hand of `robot` (read as `hand`) with joint values `q`, its approach axis turned to the
/// unit vector `a` (it comes from `-a`, palm toward `+a`) and its spread axis to the unit
/// vector `l` (perpendicular to `a`), slid along `a` through the object's centre until its
/// closest link is `gap` from `object`; `None` when no slide clears it
/// ([`approach::place`]).
#[allow(clippy::too_many_arguments)]
pub fn place_facing(
    robot: &Robot,
    hand: &HandFrame,
    q: &[f64],
    a: &Vector3<f64>,
    l: &Vector3<f64>,
    object: &ObjectShape,
    object_size: f64,
    gap: f64,
) -> Option<Configuration> {
    let d = hand.approach.into_inner();
    let s = hand.spread.into_inner();
    let from = Matrix3::from_columns(&[d, s, d.cross(&s)]);
    let to = Matrix3::from_columns(&[*a, *l, a.cross(l)]);
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        to * from.transpose(),
    ));
    // The grasp centre on the line through the object's centre along -a, well clear.
    let hand_size = (hand.grasp_centre - hand.palm_centre).norm();
    let start = -a * (2.0 * object_size + 4.0 * hand_size);
    let base = Isometry3::from_parts(
        Translation3::from(start - rotation * hand.grasp_centre.coords),
        rotation,
    );
    let cfg = Configuration {
        base,
        q: q.to_vec(),
    };
    approach::place(robot, object, &cfg, &start, gap, object_size)
}
