//! The contact set of a grasp, measured on the exact object mesh.
//!
//! A link touches the object where the object surface comes within `tolerance` (m) of the link's
//! convex hull. The rule that turns those surface patches into a small set of point contacts:
//!
//! 1. **Near triangles.** Every object triangle whose bounding box overlaps the hull's world box
//!    (grown by `tolerance`) is split by longest-edge bisection into pieces no longer than
//!    `4 × sample_spacing`; a piece is kept when parry's contact query finds it within
//!    `tolerance` of the hull (or penetrating it).
//! 2. **Dense samples.** The kept pieces are Poisson-disk sampled at `sample_spacing` (m, default
//!    2 mm: every point of the patch lies within 2 mm of a sample), and a sample is kept when its
//!    distance to the solid hull is at most `tolerance`. The closest object point to the hull is
//!    always added, so a link within `tolerance` has at least one contact even when its patch is
//!    smaller than the sample spacing (a rounded fingertip grazing a face). A sample whose face
//!    turns more than 60° away from the direction to the link is left out (the link lies past
//!    an edge of that face; the closest point then pushes along the direction to the link).
//! 3. **Patch cells.** The samples of a link are binned into cubic cells of side `cell_size` (m,
//!    default 5 mm, world frame); within a cell, samples whose outward normals differ by at most
//!    `max_normal_angle` (rad, default 30°) form one group, so a patch folding over an edge keeps
//!    both faces. Each group becomes one contact: the sample nearest to the group's mean, with the
//!    mesh normal of the triangle it lies on.
//! 4. **Size bound.** When the whole set has more than `max_contacts` contacts (default 48), the
//!    cells grow by a factor 1.5 and step 3 is repeated: Q1's 6-D hull costs about 1 s for 48
//!    contacts of 8 cone edges, and grows steeply with more (a palm flat on a face would give a
//!    few hundred 5 mm cells).
//!
//! Each contact thus stands for about `cell_size²` of touching surface (the cell size used is
//! reported). The set is deterministic: the sampling seed is fixed per link, cells are visited
//! in key order.

use std::collections::BTreeMap;

use nalgebra::{Isometry3, Point3, Unit, Vector3};
use parry3d_f64::query;
use parry3d_f64::shape::Triangle;

use crate::model::mesh::{poisson_disk, MeshError, TriMesh};
use crate::model::robot::{ConvexHull, Robot, PLANE_ROUNDING};

/// One point contact between a link and the object.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// Index into `robot.links` of the touching link.
    pub link: usize,
    /// The contact point on the object surface, planning frame (m).
    pub point: Point3<f64>,
    /// The object's outward unit normal there (the hand pushes along `-normal`).
    pub normal: Unit<Vector3<f64>>,
}

/// How patches of touching surface become point contacts (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactRule {
    /// Object-surface points within this distance of a hull touch it, m.
    pub tolerance: f64,
    /// Poisson-disk radius of the surface samples near each hull, m.
    pub sample_spacing: f64,
    /// Side of the cubic cells that merge samples into one contact, m.
    pub cell_size: f64,
    /// Samples of one cell whose normals differ by more than this are separate contacts, rad.
    pub max_normal_angle: f64,
    /// The cells grow until the set has at most this many contacts (≥ 1).
    pub max_contacts: usize,
}

/// The contacts of a grasp and the cell size that made them.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactSet {
    /// In link order.
    pub contacts: Vec<Contact>,
    /// The side of the patch cells used, m (`cell_size`, or larger to respect `max_contacts`).
    pub cell_size: f64,
}

impl ContactRule {
    /// The default rule (2 mm samples, 5 mm cells, 30°, at most 48 contacts) at the given
    /// tolerance (m).
    pub fn with_tolerance(tolerance: f64) -> ContactRule {
        ContactRule {
            tolerance,
            sample_spacing: 0.002,
            cell_size: 0.005,
            max_normal_angle: 30f64.to_radians(),
            max_contacts: 48,
        }
    }
}

impl Default for ContactRule {
    /// [`ContactRule::with_tolerance`] at 1 mm (the scene's default `solver.contact_tolerance`).
    fn default() -> Self {
        ContactRule::with_tolerance(0.001)
    }
}

/// A contact rule that cannot be used, or a hull patch that cannot be sampled.
#[derive(Debug, thiserror::Error)]
pub enum ContactError {
    #[error("contact rule: {name} = {value} must be finite and > 0")]
    Length { name: &'static str, value: f64 },
    #[error("contact rule: tolerance = {0} m must be finite and >= 0")]
    Tolerance(f64),
    #[error("contact rule: max_contacts must be at least 1")]
    NoContacts,
    #[error("{0}")]
    Sampling(#[from] MeshError),
}

/// The contacts of every link of `robot` at the link `poses` (indexed like `robot.links`) with
/// the outward-oriented `object` mesh (planning frame), in link order.
///
/// Errors only when the rule's lengths are not finite and > 0 (the tolerance may be 0) or
/// `max_contacts` is 0.
pub fn contact_set(
    robot: &Robot,
    poses: &[Isometry3<f64>],
    object: &TriMesh,
    rule: &ContactRule,
) -> Result<ContactSet, ContactError> {
    let positive = |name: &'static str, value: f64| {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(ContactError::Length { name, value })
        }
    };
    positive("sample_spacing", rule.sample_spacing)?;
    positive("cell_size", rule.cell_size)?;
    if !(rule.tolerance.is_finite() && rule.tolerance >= 0.0) {
        return Err(ContactError::Tolerance(rule.tolerance));
    }
    if rule.max_contacts == 0 {
        return Err(ContactError::NoContacts);
    }
    let mut touching = Vec::new();
    for (index, (link, pose)) in robot.links.iter().zip(poses).enumerate() {
        if let Some(hull) = &link.hull {
            let samples = touching_samples(hull, pose, object, rule, index as u64)?;
            if !samples.is_empty() {
                touching.push((index, samples));
            }
        }
    }
    // Cells beyond a few times the extent of all samples merge nothing more (each link keeps
    // one contact per normal group): stop growing there.
    let all: Vec<Point3<f64>> = touching
        .iter()
        .flat_map(|(_, s)| s.iter().map(|x| x.0))
        .collect();
    let (lo, hi) = bounds(&all);
    let largest = 4.0 * (hi - lo).norm();
    let mut cell_size = rule.cell_size;
    loop {
        let contacts: Vec<Contact> = touching
            .iter()
            .flat_map(|(index, samples)| merge_into_cells(*index, samples, rule, cell_size))
            .collect();
        if contacts.len() <= rule.max_contacts
            || cell_size.partial_cmp(&largest) != Some(std::cmp::Ordering::Less)
        {
            return Ok(ContactSet {
                contacts,
                cell_size,
            });
        }
        cell_size *= 1.5;
    }
}

/// A touching surface point with its outward normal.
type Sample = (Point3<f64>, Unit<Vector3<f64>>);

/// Steps 1 and 2: the object-surface samples within `tolerance` of the hull at `pose`, the
/// closest object point first.
fn touching_samples(
    hull: &ConvexHull,
    pose: &Isometry3<f64>,
    object: &TriMesh,
    rule: &ContactRule,
    seed: u64,
) -> Result<Vec<Sample>, ContactError> {
    let world: Vec<Point3<f64>> = hull.mesh.vertices.iter().map(|v| pose * v).collect();
    let (lo, hi) = bounds(&world);
    let grow = Vector3::repeat(rule.tolerance);
    let (lo, hi) = (lo - grow, hi + grow);
    let split_length = 4.0 * rule.sample_spacing;

    let mut pieces: Vec<[Point3<f64>; 3]> = Vec::new();
    let mut closest: Option<(f64, Sample)> = None;
    // The triangles are taken last first, each split depth first before the next: the order
    // the pieces (and so the samples) come in. Only those (and pieces) whose box meets the
    // hull's are taken (collecting all of them, per link and evaluation, was a third of the
    // contact set's time), and of those only the ones that no face plane of the hull puts
    // beyond the tolerance: no piece of such a triangle can touch (the pieces lie in its convex
    // hull), so it is neither split nor handed to GJK. Most triangles in a link's box are
    // beside the link.
    let inverse = pose.inverse();
    let beyond = rule.tolerance + PLANE_ROUNDING;
    let meets = |tri: &[Point3<f64>; 3]| {
        let (tlo, thi) = bounds(tri);
        let boxes_meet = !(tlo.iter().zip(hi.iter()).any(|(a, b)| a > b)
            || thi.iter().zip(lo.iter()).any(|(a, b)| a < b));
        boxes_meet && !hull.separated_by(&tri.map(|v| inverse * v), beyond)
    };
    let mut next = (0..object.triangles.len())
        .rev()
        .filter_map(|i| object.triangle(i))
        .filter(meets);
    let mut stack: Vec<[Point3<f64>; 3]> = Vec::new();
    while let Some(tri) = stack.pop().or_else(|| next.next()) {
        if longest_edge(&tri) > split_length {
            stack.extend(bisect(tri).into_iter().filter(meets));
            continue;
        }
        let [a, b, c] = tri;
        let Some(normal) = Unit::try_new((b - a).cross(&(c - a)), 0.0) else {
            continue;
        };
        let shape = Triangle::new(a, b, c);
        // `query::contact`'s own path for two support maps, with the hull's climbing support.
        let (identity, support) = (Isometry3::identity(), hull.support());
        let found = query::details::contact_support_map_support_map(
            &identity.inv_mul(pose),
            &shape,
            &support,
            rule.tolerance,
        )
        .map(|mut contact| {
            contact.transform_by_mut(&identity, pose);
            contact
        });
        if let Some(contact) = found {
            if closest.as_ref().is_none_or(|(d, _)| contact.dist < *d) {
                closest = Some((contact.dist, (contact.point1, normal)));
            }
            pieces.push(tri);
        }
    }
    let Some((_, nearest)) = closest else {
        return Ok(Vec::new());
    };
    let patch = TriMesh {
        vertices: pieces.iter().flatten().copied().collect(),
        triangles: (0..pieces.len() as u32)
            .map(|i| [3 * i, 3 * i + 1, 3 * i + 2])
            .collect(),
    };
    let dense = poisson_disk(&patch, rule.sample_spacing, seed)?;
    let touch = |(p, n): Sample| touch(hull, pose, &inverse, p, n, rule.tolerance);
    // The closest point always touches: along the direction to the link if its face turns away.
    let mut samples = vec![match touch(nearest) {
        Touch::Facing => nearest,
        Touch::TurnedAway(to_link) => (nearest.0, to_link),
        Touch::Apart => nearest,
    }];
    samples.extend(
        dense
            .points
            .into_iter()
            .zip(dense.normals)
            .filter(|&sample| touch(sample) == Touch::Facing),
    );
    Ok(samples)
}

/// How an object-surface sample relates to a link's hull (step 2b).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Touch {
    /// Further than the tolerance.
    Apart,
    /// Within it, its face toward the link (or inside the hull).
    Facing,
    /// Within it, but its face turns more than 60° away from the direction to the link (given):
    /// the link lies past an edge of the face. A finger on the top of a plate's rim pushes along
    /// the top face's normal, not the side face's, as a simulator's contact of the two solids
    /// does; such samples are left out.
    TurnedAway(Unit<Vector3<f64>>),
}

pub(super) fn touch(
    hull: &ConvexHull,
    pose: &Isometry3<f64>,
    inverse: &Isometry3<f64>,
    p: Point3<f64>,
    n: Unit<Vector3<f64>>,
    tolerance: f64,
) -> Touch {
    let projection = hull.project_local_point(&(inverse * p), true);
    if projection.is_inside {
        return Touch::Facing;
    }
    let towards = pose * projection.point - p;
    if towards.norm() > tolerance {
        return Touch::Apart;
    }
    // Within a nanometre of the hull there is no direction: the face's normal stands.
    match Unit::try_new(towards, 1e-9) {
        Some(to_link) if to_link.dot(&n) < FACING_COS => Touch::TurnedAway(to_link),
        _ => Touch::Facing,
    }
}

/// Cosine of the largest angle between a sample's face normal and the direction to the link
/// for the sample to touch the link (60°, [`Touch`]).
const FACING_COS: f64 = 0.5;

/// Step 3: one contact per cell and normal group.
fn merge_into_cells(
    link: usize,
    samples: &[Sample],
    rule: &ContactRule,
    cell_size: f64,
) -> Vec<Contact> {
    let cos_max = rule.max_normal_angle.cos();
    // Per cell, groups of sample indices, each led by its first sample's normal.
    let mut cells: BTreeMap<[i64; 3], Vec<Vec<usize>>> = BTreeMap::new();
    for (i, (p, n)) in samples.iter().enumerate() {
        let key = [p.x, p.y, p.z].map(|c| (c / cell_size).floor() as i64);
        let groups = cells.entry(key).or_default();
        match groups
            .iter_mut()
            .find(|g| samples[g[0]].1.dot(n) >= cos_max)
        {
            Some(group) => group.push(i),
            None => groups.push(vec![i]),
        }
    }
    cells
        .into_values()
        .flatten()
        .map(|group| {
            let mean = group
                .iter()
                .map(|&i| samples[i].0.coords)
                .sum::<Vector3<f64>>()
                / group.len() as f64;
            let representative = group
                .iter()
                .copied()
                .min_by(|&a, &b| {
                    let da = (samples[a].0.coords - mean).norm_squared();
                    let db = (samples[b].0.coords - mean).norm_squared();
                    da.total_cmp(&db)
                })
                .expect("a group has a member");
            let (point, normal) = samples[representative];
            Contact {
                link,
                point,
                normal,
            }
        })
        .collect()
}

pub(super) fn bounds(points: &[Point3<f64>]) -> (Point3<f64>, Point3<f64>) {
    points.iter().fold(
        (
            Point3::from(Vector3::repeat(f64::INFINITY)),
            Point3::from(Vector3::repeat(f64::NEG_INFINITY)),
        ),
        |(lo, hi), p| (lo.inf(p), hi.sup(p)),
    )
}

fn longest_edge([a, b, c]: &[Point3<f64>; 3]) -> f64 {
    (b - a).norm().max((c - b).norm()).max((a - c).norm())
}

/// Splits a triangle at the midpoint of its longest edge; both halves keep its orientation.
fn bisect(tri: [Point3<f64>; 3]) -> [[Point3<f64>; 3]; 2] {
    let edge = |k: usize| (tri[(k + 1) % 3] - tri[k]).norm_squared();
    let k = (0..3)
        .max_by(|&i, &j| edge(i).total_cmp(&edge(j)))
        .unwrap_or(0);
    // Rotate so the longest edge is (p, q); rotations keep the winding.
    let (p, q, r) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
    let m = nalgebra::center(&p, &q);
    [[p, m, r], [m, q, r]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_keeps_orientation_and_area() {
        let tri = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(3.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
        ];
        let normal = |[a, b, c]: &[Point3<f64>; 3]| (b - a).cross(&(c - a));
        let whole = normal(&tri);
        let halves = bisect(tri);
        let sum: Vector3<f64> = halves.iter().map(normal).sum();
        assert!(
            (sum - whole).norm() < 1e-12,
            "areas add up, same orientation"
        );
        for h in &halves {
            assert!(normal(h).dot(&whole) > 0.0);
            assert!(longest_edge(h) < longest_edge(&tri));
        }
    }

    /// A box's corners, for a hull and for an object.
    fn cube(lo: [f64; 3], hi: [f64; 3]) -> Vec<Point3<f64>> {
        (0..8)
            .map(|i| {
                let pick = |axis: usize| {
                    if i >> axis & 1 == 0 {
                        lo[axis]
                    } else {
                        hi[axis]
                    }
                };
                Point3::new(pick(0), pick(1), pick(2))
            })
            .collect()
    }

    /// A link 0.5 mm above a box's top face and overhanging its edge at x = 0.02 touches the top
    /// face only: the side face's points below the edge are within the tolerance but turned away.
    #[test]
    fn a_link_over_an_edge_touches_the_face_it_faces() {
        let object = ConvexHull::from_points(&cube([-0.02, -0.02, -0.02], [0.02, 0.02, 0.02]))
            .unwrap()
            .mesh;
        let link =
            ConvexHull::from_points(&cube([0.01, -0.01, 0.0205], [0.03, 0.01, 0.03])).unwrap();
        let rule = ContactRule::with_tolerance(0.001);
        let samples = touching_samples(&link, &Isometry3::identity(), &object, &rule, 7).unwrap();
        assert!(samples.len() > 10, "{}", samples.len());
        for (p, n) in &samples {
            assert!(n.z > 0.999, "{p:?} has the normal {n:?}");
        }
        // Without the rule the side face would touch: its points near the edge are within 1 mm.
        let side = Point3::new(0.02, 0.0, 0.0198);
        let projection = link.project_local_point(&side, true);
        assert!((projection.point - side).norm() < 0.001);
    }

    #[test]
    fn a_cell_splits_samples_by_normal() {
        // Four samples in one 5 mm cell: two on a top face, two on a side face (90° apart).
        let up = Vector3::z_axis();
        let side = Vector3::x_axis();
        let samples = vec![
            (Point3::new(0.001, 0.001, 0.004), up),
            (Point3::new(0.003, 0.001, 0.004), up),
            (Point3::new(0.004, 0.002, 0.001), side),
            (Point3::new(0.004, 0.002, 0.003), side),
        ];
        let contacts = merge_into_cells(3, &samples, &ContactRule::default(), 0.005);
        assert_eq!(contacts.len(), 2);
        assert_eq!(contacts[0].normal, up);
        assert_eq!(contacts[1].normal, side);
        assert!(contacts.iter().all(|c| c.link == 3));
        // Samples in another cell make another contact.
        let far = vec![samples[0], (Point3::new(0.011, 0.001, 0.004), up)];
        assert_eq!(
            merge_into_cells(0, &far, &ContactRule::default(), 0.005).len(),
            2
        );
        // Cells of 2 cm hold both.
        assert_eq!(
            merge_into_cells(0, &far, &ContactRule::default(), 0.02).len(),
            1
        );
    }
}
