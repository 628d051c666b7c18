//! What the viewer shows, as plain data built from a [`Setup`] and the planner's iterates: no
//! rerun types here (those are in [`super::logger`]).

use nalgebra::{Point3, Unit, Vector3};

use crate::barrier::LinkPair;
use crate::mesh::TriMesh;
use crate::robot::Shape;
use crate::scene::DirectionSet;
use crate::setup::Setup;
use crate::wrench::{force_weight, optimal_force, WrenchDirections};

/// A link as displayed: its hull and its visual meshes, in the link frame.
pub struct LinkData {
    pub name: String,
    pub hull: Option<TriMesh>,
    /// The URDF's visual mesh files, loaded and placed in the link frame (primitives are shown
    /// by the hull). Files that cannot be read are left out with a warning.
    pub visual: Vec<TriMesh>,
}

/// The static part of a run: everything logged once.
pub struct SceneData {
    pub name: String,
    pub object_mesh: TriMesh,
    pub object_points: Vec<Point3<f64>>,
    pub object_normals: Vec<Unit<Vector3<f64>>>,
    pub links: Vec<LinkData>,
    pub directions: WrenchDirections,
    pub friction: f64,
    pub torque_length: f64,
    pub warnings: Vec<String>,
}

impl SceneData {
    pub fn new(setup: &Setup) -> SceneData {
        let mut warnings = Vec::new();
        let links = setup
            .robot
            .links
            .iter()
            .map(|link| {
                let visual = link
                    .visual
                    .iter()
                    .filter_map(|g| match &g.shape {
                        Shape::Mesh { path, scale } => match g.mesh_in_link_frame(path, scale) {
                            Ok(m) => Some(m),
                            Err(e) => {
                                warnings.push(format!("visual mesh of `{}`: {e}", link.name));
                                None
                            }
                        },
                        _ => None,
                    })
                    .collect();
                LinkData {
                    name: link.name.clone(),
                    hull: link.hull.as_ref().map(|h| h.mesh.clone()),
                    visual,
                }
            })
            .collect();
        let scene = &setup.scene;
        SceneData {
            name: scene.name.clone(),
            object_mesh: setup.object.mesh.clone(),
            object_points: setup.object_samples.points.clone(),
            object_normals: setup.object_samples.normals.clone(),
            links,
            directions: match scene.wrench.directions {
                DirectionSet::Sphere => WrenchDirections::sphere(scene.wrench.count),
                DirectionSet::Force98 => WrenchDirections::force98(),
            },
            friction: scene.wrench.friction,
            torque_length: scene.wrench.torque_length,
            warnings,
        }
    }

    /// The boxes (centre, half size) of side `2 sqrt(alpha)` on a grid anchored at the origin
    /// that hold at least one object sample: the clustering of the fast Gauss transform.
    pub fn fgt_boxes(&self, alpha: f64) -> Vec<(Point3<f64>, f64)> {
        let side = 2.0 * alpha.sqrt();
        let mut cells: Vec<[i64; 3]> = self
            .object_points
            .iter()
            .map(|p| p.coords.map(|c| (c / side).floor() as i64).into())
            .collect();
        cells.sort_unstable();
        cells.dedup();
        cells
            .into_iter()
            .map(|c| {
                let centre = Point3::new(
                    (c[0] as f64 + 0.5) * side,
                    (c[1] as f64 + 0.5) * side,
                    (c[2] as f64 + 0.5) * side,
                );
                (centre, side / 2.0)
            })
            .collect()
    }

    /// Contact forces for wrench direction `d`: `f(x) = f*_d(x) s(x)` with the optimal
    /// cone force `f*_d` (Eq. 5) and the normalised contact strength `s = c / (pi alpha)` in
    /// [0, ~1]; samples with `s` below `threshold` are left out. Returns (origin, force).
    pub fn contact_forces(
        &self,
        d: usize,
        strength: &[f64],
        alpha: f64,
        threshold: f64,
    ) -> Vec<(Point3<f64>, Vector3<f64>)> {
        let Some(direction) = self.directions.as_slice().get(d) else {
            return Vec::new();
        };
        let norm = std::f64::consts::PI * alpha;
        self.object_points
            .iter()
            .zip(&self.object_normals)
            .zip(strength)
            .filter_map(|((x, n), c)| {
                let s = c / norm;
                (s >= threshold).then(|| {
                    let a = force_weight(direction, x, self.torque_length);
                    (*x, optimal_force(&a, n, self.friction) * s)
                })
            })
            .collect()
    }
}

/// A separating plane drawn as a square quad: centred on the plane at the projection of the
/// midpoint of the two link origins, `half` (m) from centre to edge. Returns the 4 corners.
pub fn plane_quad(
    pair: &LinkPair,
    p: &Point3<f64>,
    q: &Point3<f64>,
    half: f64,
) -> [Point3<f64>; 4] {
    let n = pair.normal.into_inner();
    let mid = nalgebra::center(p, q);
    let centre = mid - n * (n.dot(&mid.coords) + pair.offset);
    let helper = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = n.cross(&helper).normalize() * half;
    let v = n.cross(&u);
    [
        centre + u + v,
        centre - u + v,
        centre - u - v,
        centre + u - v,
    ]
}
