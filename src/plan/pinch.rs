//! Pinches: approaches that put the object between the thumb's tip and the other fingers' tips.
//!
//! The other approaches ([`crate::plan::approach`]) bring the palm toward the object and let
//! the fingers close round it. An object thinner than the fingers are long (a coin, a flat box,
//! a wire ring) then lies against the palm, where fingertips that sweep an arc do not reach it:
//! on the generated families the Allegro's coins were pressed by two fingers side by side, the
//! thumb never on them. A pinch pre-shapes the hand instead: the finger DOFs are flexed
//! ([`placement::flexed`]) until the gap between the thumb tip's hull and the other tips' hulls
//! is the object's extent along one principal axis plus twice [`MARGIN`]; the hand is turned
//! so that the line from the thumb's tip to the others' runs along that axis, midway between
//! the object's two extremes along it, and slid back toward its palm until it clears the
//! object by the scene's gap. The scout ([`crate::plan::scout`]) then closes the fingers onto
//! the object's faces, and the search plans the pinch if its scout ranks among the best.
//!
//! The thumb is [`placement::thumb`]'s (a hand without one, such as a two-finger gripper, has
//! no pinches: its default approaches already are), a finger's tip its link farthest down its
//! chain.

use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};

use crate::model::collision::ObjectShape;
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::mesh::PrincipalAxes;
use crate::model::robot::{Fingers, Robot};
use crate::plan::approach::{self, Approach};
use crate::plan::placement;

/// The room a pinch leaves between a tip and the object on either side before it closes, m
/// (both sides together: twice this). On the Allegro's tuning subset of the generated families
/// 3 mm held as many grasps in MuJoCo (25 of 30) and 8 mm fewer (23).
pub const MARGIN: f64 = 0.005;

/// The flexions tried, as fractions of the way from the open hand to the closed one (a grid
/// of this many steps, then [`BISECTIONS`] halvings of the step where the opening gets too
/// narrow for the object).
const FLEXIONS: usize = 20;
const BISECTIONS: usize = 8;

/// The names of the principal axes, shortest first.
const AXIS_NAMES: [&str; 3] = ["shortest", "middle", "longest"];

/// The pinch approaches of `robot` to `object` (planning frame) of size `object_size`, whose
/// surface samples are `samples`, from the scene's `initial` pose: for each principal axis
/// whose extent fits between the thumb's tip and the others', the pinch across it from either
/// side (the thumb on the axis's negative or positive side), the fingers pointing along the
/// longest of the two other axes, either way: up to 12 poses, each with the finger joints
/// pre-shaped. `links_meet` says whether two links of the hand meet with the links at the
/// given poses (hand base frame); a shape in which they do is not used.
pub fn pinches(
    robot: &Robot,
    object: &ObjectShape,
    object_size: f64,
    samples: &[Point3<f64>],
    axes: &PrincipalAxes,
    initial: &Configuration,
    links_meet: impl Fn(&[Isometry3<f64>]) -> bool,
) -> Vec<Approach> {
    let Ok(hand) = placement::read_hand(robot, &initial.q) else {
        return Vec::new();
    };
    let Some(thumb) = placement::thumb(robot, &hand, &initial.q) else {
        return Vec::new();
    };
    let tips = fingertips(robot, &hand.fingers);
    let shape = |t: f64| {
        let q = placement::flexed(robot, &hand.fingers, &initial.q, t);
        Shape::of(robot, &hand.fingers, &tips, thumb, q).filter(|s| !links_meet(&s.poses))
    };
    let shapes: Vec<(f64, Shape)> = (0..=FLEXIONS)
        .map(|i| i as f64 / FLEXIONS as f64)
        .filter_map(|t| shape(t).map(|s| (t, s)))
        .collect();
    let gap = approach::clearance(robot, object, initial);
    let mut poses = Vec::new();
    for (i, a) in axes.axes.iter().enumerate() {
        let needed = axes.extents[i] + 2.0 * MARGIN;
        // The most closed shape that still fits the object (its tips meet the faces soonest),
        // between the grid's last that fits and the next, by bisection.
        let Some(k) = shapes.iter().rposition(|(_, s)| s.opening >= needed) else {
            continue;
        };
        let (mut fits, mut fails) = (shapes[k].0, (shapes[k].0 + 1.0 / FLEXIONS as f64).min(1.0));
        for _ in 0..BISECTIONS {
            let mid = 0.5 * (fits + fails);
            match shape(mid) {
                Some(s) if s.opening >= needed => fits = mid,
                _ => fails = mid,
            }
        }
        let Some(shape) = shape(fits) else {
            continue;
        };
        let along = (0..3).filter(|&j| j != i).max().unwrap_or(2);
        let l = axes.axes[along].into_inner();
        // The middle of the object's extent along the axis, whichever side the thumb is on.
        let (lo, hi) = samples
            .iter()
            .map(|s| a.dot(&s.coords))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
                (lo.min(s), hi.max(s))
            });
        let middle = a.into_inner() * (0.5 * (lo + hi));
        for (side, p) in [("negative", a.into_inner()), ("positive", -a.into_inner())] {
            for (turn, e) in [("", l), (", reversed", -l)] {
                poses.extend(
                    shape
                        .placed(robot, object, object_size, &p, &e, &middle, gap)
                        .map(|initial| Approach {
                            label: format!(
                                "a pinch across the {} axis, the thumb on its {side} side, \
                                 fingers along the {} axis{turn}",
                                AXIS_NAMES[i], AXIS_NAMES[along]
                            ),
                            initial,
                            scout: None,
                        }),
                );
            }
        }
    }
    poses
}

/// Each finger's tip: the link of that finger with a hull farthest down its chain (most joints
/// from the palm); `None` for a finger without a hull.
fn fingertips(robot: &Robot, fingers: &Fingers) -> Vec<Option<usize>> {
    let depth = |mut l: usize| {
        let mut d = 0;
        while let Some(j) = robot.links[l].parent_joint {
            l = robot.joints[j].parent;
            d += 1;
        }
        d
    };
    (0..fingers.names.len())
        .map(|f| {
            (0..robot.links.len())
                .filter(|&l| fingers.of_link[l] == Some(f) && robot.links[l].hull.is_some())
                .max_by_key(|&l| depth(l))
        })
        .collect()
}

/// The hand pre-shaped at joint values `q` (hand base frame): where the pinch is and how wide.
struct Shape {
    q: Vec<f64>,
    /// The links' poses at `q`, hand base frame.
    poses: Vec<Isometry3<f64>>,
    /// The pinch's centre, m: across the pinch, the midpoint between the thumb tip's centroid
    /// and the other tips' centroids' mean; along it, midway between the faces that will meet
    /// the object.
    centre: Point3<f64>,
    /// From the thumb's tip toward the others'.
    pinch: Unit<Vector3<f64>>,
    /// The palm's hull centroid, m.
    palm: Point3<f64>,
    /// The gap between the thumb tip's hull and the other tips' hulls along `pinch`, m.
    opening: f64,
}

impl Shape {
    fn of(
        robot: &Robot,
        fingers: &Fingers,
        tips: &[Option<usize>],
        thumb: usize,
        q: Vec<f64>,
    ) -> Option<Shape> {
        let poses = link_poses(
            robot,
            &Configuration {
                base: Isometry3::identity(),
                q: q.clone(),
            },
        );
        let vertices = |l: usize| -> Vec<Point3<f64>> {
            robot.links[l].hull.as_ref().map_or(Vec::new(), |h| {
                h.mesh.vertices.iter().map(|v| poses[l] * v).collect()
            })
        };
        // A tip's centroid from its vertices at their poses (not `placement::hull_centroid`,
        // which averages before it transforms: the pinches were measured with this one, and a
        // difference of an ulp moves the scouts' outcomes).
        let centroid = |l: usize| {
            let v = vertices(l);
            (!v.is_empty())
                .then(|| v.iter().map(|p| p.coords).sum::<Vector3<f64>>() / v.len() as f64)
        };
        let t = tips[thumb]?;
        let others: Vec<usize> = (0..tips.len())
            .filter(|&f| f != thumb)
            .filter_map(|f| tips[f])
            .collect();
        if others.is_empty() {
            return None;
        }
        let from = centroid(t)?;
        let to = others
            .iter()
            .map(|&l| centroid(l))
            .sum::<Option<Vector3<f64>>>()?
            / others.len() as f64;
        let pinch = Unit::try_new(to - from, 1e-6)?;
        // The thumb tip's face toward the others, and the nearest of theirs toward it.
        let thumb_face = vertices(t)
            .iter()
            .map(|v| pinch.dot(&v.coords))
            .fold(f64::NEG_INFINITY, f64::max);
        let finger_face = others
            .iter()
            .flat_map(|&l| vertices(l))
            .map(|v| pinch.dot(&v.coords))
            .fold(f64::INFINITY, f64::min);
        let palm = placement::hull_centroid(robot, fingers.palm, &poses[fingers.palm])
            .unwrap_or(poses[fingers.palm].translation.vector);
        // Across the pinch, the tips' midpoint; along it, midway between the faces.
        let mid = 0.5 * (from + to);
        let centre =
            mid + pinch.into_inner() * (0.5 * (thumb_face + finger_face) - pinch.dot(&mid));
        Some(Shape {
            q,
            poses,
            centre: Point3::from(centre),
            pinch,
            palm: Point3::from(palm),
            opening: finger_face - thumb_face,
        })
    }

    /// The hand in this shape turned so that its pinch runs along `p` and its fingers point
    /// along `e` (perpendicular to `p`), the pinch's centre at `middle` (the middle of the
    /// object's extent along `p`), then slid toward its palm until every link is `gap` from
    /// `object`; `None` when no slide clears it.
    #[allow(clippy::too_many_arguments)]
    fn placed(
        &self,
        robot: &Robot,
        object: &ObjectShape,
        object_size: f64,
        p: &Vector3<f64>,
        e: &Vector3<f64>,
        middle: &Vector3<f64>,
        gap: f64,
    ) -> Option<Configuration> {
        let d = self.pinch.into_inner();
        let reach = self.centre - self.palm;
        let out = Unit::try_new(reach - d * d.dot(&reach), 1e-6)
            .unwrap_or_else(|| approach::side_axis(&self.pinch))
            .into_inner();
        let from = Matrix3::from_columns(&[d, out, d.cross(&out)]);
        let to = Matrix3::from_columns(&[*p, *e, p.cross(e)]);
        let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
            to * from.transpose(),
        ));
        let base = Isometry3::from_parts(
            Translation3::from(middle - rotation * self.centre.coords),
            rotation,
        );
        let cfg = Configuration {
            base,
            q: self.q.clone(),
        };
        approach::place(robot, object, &cfg, &-e, gap, object_size)
    }
}
