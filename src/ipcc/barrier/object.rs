//! The object barrier `L_o` (Eq. 7) with local support: object samples against link hulls.

use nalgebra::{Isometry3, Point3, Vector3};

use super::{Accumulator, BarrierValue, HullFaces};
use crate::model::kinematics::LinkJacobian;
use crate::model::robot::{max_displacement, Robot};

/// `L_o(theta) = weight * sum_x sum_l b(d_l(x, theta))`: `d_l` is the Euclidean distance (m)
/// from the object sample `x` (fixed, world frame) to the solid convex hull of link `l`, `b` the
/// clamped log barrier [`super::barrier`] with support `d0`. `+inf` as soon as a sample touches
/// or lies inside a hull.
///
/// Gradient: `dd/dtheta_k = -n . (v_k + w_k x p)` with `p` the closest hull point (moving with
/// the link) and `n = (x - p) / |x - p|`.
///
/// Broad phase: the samples sit in a uniform grid built once; per link a neighbour list holds
/// the samples that can come within `d0` while the link moves less than [`NEIGHBOUR_SKIN`];
/// of those only the ones within `radius + d0` of the hull's bounding-sphere centre and inside
/// the link-frame box of the hull grown by `d0` are projected.
#[derive(Clone, Debug)]
pub struct ObjectBarrier {
    /// Support (m): samples at least `d0` from a hull cost nothing.
    pub d0: f64,
    /// Scale of the barrier (dimensionless).
    pub weight: f64,
    /// The samples, sorted by grid cell.
    points: Vec<Point3<f64>>,
    /// Every link's hull prepared for distance queries (`None` without a hull), built once.
    hulls: Vec<Option<HullFaces>>,
    /// Grid origin (m), cell side (m) and cells per axis.
    origin: Point3<f64>,
    cell: f64,
    dims: [usize; 3],
    /// `points[starts[c]..starts[c + 1]]` lie in cell `c = (i * dims[1] + j) * dims[2] + k`.
    starts: Vec<usize>,
    /// Skip the broad phase (every sample against every hull), for tests.
    #[doc(hidden)]
    pub brute_force: bool,
}

impl ObjectBarrier {
    /// The barrier between the links of `robot` and the object samples `object_points` (world
    /// frame, m) with support `d0` (m, > 0) and scale `weight`.
    pub fn new(
        robot: &Robot,
        object_points: &[Point3<f64>],
        d0: f64,
        weight: f64,
    ) -> ObjectBarrier {
        assert!(
            d0 > 0.0,
            "the barrier support d0 must be positive, got {d0}"
        );
        let (mut lo, mut hi) = (Point3::origin(), Point3::origin());
        if let Some(first) = object_points.first() {
            lo = *first;
            hi = *first;
            for p in object_points {
                lo = lo.inf(p);
                hi = hi.sup(p);
            }
        }
        let extent = (hi - lo).max();
        // About one cell per sample over the bounding box, never smaller than d0.
        let n = object_points.len().max(1) as f64;
        let cell = (extent / n.cbrt()).max(d0);
        let dims = [0, 1, 2].map(|a| (((hi[a] - lo[a]) / cell).floor() as usize + 1).max(1));
        let mut barrier = ObjectBarrier {
            d0,
            weight,
            points: Vec::new(),
            hulls: robot
                .links
                .iter()
                .map(|l| l.hull.as_ref().map(HullFaces::new))
                .collect(),
            origin: lo,
            cell,
            dims,
            starts: Vec::new(),
            brute_force: false,
        };
        let mut keyed: Vec<(usize, Point3<f64>)> = object_points
            .iter()
            .map(|p| (barrier.cell_index(barrier.coords(p)), *p))
            .collect();
        keyed.sort_by_key(|(c, _)| *c);
        let cells = dims[0] * dims[1] * dims[2];
        let mut starts = vec![0; cells + 1];
        for (c, _) in &keyed {
            starts[c + 1] += 1;
        }
        for c in 0..cells {
            starts[c + 1] += starts[c];
        }
        barrier.points = keyed.into_iter().map(|(_, p)| p).collect();
        barrier.starts = starts;
        barrier
    }

    fn coords(&self, p: &Point3<f64>) -> [usize; 3] {
        [0, 1, 2].map(|a| {
            let c = ((p[a] - self.origin[a]) / self.cell).floor();
            (c.max(0.0) as usize).min(self.dims[a] - 1)
        })
    }

    fn cell_index(&self, [i, j, k]: [usize; 3]) -> usize {
        (i * self.dims[1] + j) * self.dims[2] + k
    }

    /// Calls `f` on the index of every sample in the grid cells overlapping the box
    /// `centre +- reach`, in ascending order (the samples are sorted by cell).
    fn for_near(&self, centre: &Point3<f64>, reach: f64, mut f: impl FnMut(usize)) {
        let r = Vector3::repeat(reach);
        let lo = centre - r;
        let hi = centre + r;
        for a in 0..3 {
            if hi[a] < self.origin[a] || lo[a] > self.origin[a] + self.dims[a] as f64 * self.cell {
                return;
            }
        }
        let [i0, j0, k0] = self.coords(&lo);
        let [i1, j1, k1] = self.coords(&hi);
        for i in i0..=i1 {
            for j in j0..=j1 {
                let row = self.cell_index([i, j, 0]);
                (self.starts[row + k0]..self.starts[row + k1 + 1]).for_each(&mut f);
            }
        }
    }

    /// The neighbour list of a hull at `pose`: the samples not proved farther than
    /// `d0 + NEIGHBOUR_SKIN` from it by its bounding sphere, its box or a face plane.
    fn neighbours(&self, faces: &HullFaces, pose: &Isometry3<f64>) -> NeighbourList {
        let reach = self.d0 + NEIGHBOUR_SKIN;
        let centre = pose * faces.centre;
        let sphere = faces.radius + reach;
        let grow = Vector3::repeat(reach);
        let (lo, hi) = (faces.lo - grow, faces.hi + grow);
        let mut samples = Vec::new();
        self.for_near(&centre, sphere, |i| {
            let x = &self.points[i];
            if (x - centre).norm_squared() > sphere * sphere {
                return;
            }
            let local = pose.inverse_transform_point(x);
            let outside_box = (0..3).any(|a| local[a] < lo[a] || local[a] > hi[a]);
            let beyond_a_plane = || {
                faces
                    .planes
                    .iter()
                    .any(|(n, offset)| n.dot(&local.coords) - offset >= reach)
            };
            if !outside_box && !beyond_a_plane() {
                samples.push(i as u32);
            }
        });
        NeighbourList {
            pose: *pose,
            samples,
        }
    }

    /// `L_o` at the link poses `poses` with their Jacobians `jacobians` (both from
    /// [`crate::model::kinematics::link_jacobians`] for the robot given to [`new`](Self::new)).
    ///
    /// `lists` carries every link's neighbour list from one evaluation of this barrier to the
    /// next (a fresh [`NeighbourLists::default`] works too): a list is remade only when its link
    /// has moved [`NEIGHBOUR_SKIN`] from where it was made. The value is the same to the bit
    /// either way: a sample left out of a list was at least `d0 + NEIGHBOUR_SKIN` from the
    /// hull, so it is still beyond the support, and the listed samples are visited in the
    /// grid's order.
    pub fn evaluate(
        &self,
        poses: &[Isometry3<f64>],
        jacobians: &[LinkJacobian],
        lists: &mut NeighbourLists,
    ) -> BarrierValue {
        assert_eq!(poses.len(), self.hulls.len(), "one pose per link");
        assert_eq!(jacobians.len(), self.hulls.len(), "one Jacobian per link");
        let dimension = jacobians.first().map_or(0, |j| j.linear.ncols());
        let mut acc = Accumulator::new(self.hulls.len(), self.weight);
        let d0 = self.d0;
        lists.lists.resize(self.hulls.len(), None);
        for ((l, faces), list) in self.hulls.iter().enumerate().zip(&mut lists.lists) {
            let Some(faces) = faces else { continue };
            let pose = &poses[l];
            let centre = pose * faces.centre;
            let reach = faces.radius + d0;
            let grow = Vector3::repeat(d0);
            let (lo, hi) = (faces.lo - grow, faces.hi + grow);
            let mut visit = |x: &Point3<f64>| {
                if !self.brute_force && (x - centre).norm_squared() > reach * reach {
                    return;
                }
                let local = pose.inverse_transform_point(x);
                if !self.brute_force && (0..3).any(|a| local[a] < lo[a] || local[a] > hi[a]) {
                    return;
                }
                match faces.distance(&local, d0) {
                    None => acc.add_infeasible(),
                    Some((d, _)) if d >= d0 => {}
                    Some((d, p)) => {
                        let p = pose * p;
                        let n = (x - p) / d;
                        acc.add(l, d, d0, -n, -p.coords.cross(&n));
                    }
                }
            };
            if self.brute_force {
                self.points.iter().for_each(visit);
                continue;
            }
            let current = match list.take() {
                Some(near)
                    if max_displacement(&faces.vertices, &near.pose, pose)
                        <= NEIGHBOUR_SKIN - SKIN_ROUNDING =>
                {
                    near
                }
                _ => self.neighbours(faces, pose),
            };
            for &i in &current.samples {
                visit(&self.points[i as usize]);
            }
            *list = Some(current);
        }
        acc.finish(jacobians, dimension)
    }
}

/// How far (m) a link may move from where its neighbour list was made before the list is made
/// again. The list holds the samples within `d0` plus this of the hull, so while the hull moves
/// less, no other sample can come within `d0`. 2 mm: several SQP steps of a link near the
/// object (its line-search trials move it 0.3 mm at the median on the default scene), against
/// lists of about twice the samples within the support.
pub const NEIGHBOUR_SKIN: f64 = 2e-3;

/// A list is remade when its link has moved to within this of the skin, m: the displacement
/// and the bounds are rounded.
const SKIN_ROUNDING: f64 = 1e-9;

/// Per link, the object samples that can come within the barrier's support while the link
/// stays within [`NEIGHBOUR_SKIN`] of the pose its list was made at (a Verlet list).
#[derive(Clone, Debug, Default)]
pub struct NeighbourLists {
    lists: Vec<Option<NeighbourList>>,
}

#[derive(Clone, Debug)]
struct NeighbourList {
    /// The link pose the list was made at.
    pose: Isometry3<f64>,
    /// Indices of the barrier's samples, ascending (the order the grid visits them).
    samples: Vec<u32>,
}
