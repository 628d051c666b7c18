//! What the viewer shows, as plain data built from a [`Setup`] and the planner's iterates: no
//! rerun types here (those are in [`super::logger`]).

use nalgebra::{Point3, Vector3};

use crate::ipcc::barrier::LinkPair;
use crate::model::mesh::TriMesh;
use crate::model::robot::Shape;
use crate::plan::setup::Setup;

/// A link as displayed: its hull and its visual meshes, in the link frame.
#[derive(Clone)]
pub struct LinkData {
    pub name: String,
    pub hull: Option<TriMesh>,
    /// The URDF's visual mesh files, loaded and placed in the link frame (primitives are shown
    /// by the hull). Files that cannot be read are left out with a warning.
    pub visual: Vec<TriMesh>,
}

/// The static part of a run: everything logged once.
#[derive(Clone)]
pub struct SceneData {
    pub name: String,
    pub object_mesh: TriMesh,
    pub object_points: Vec<Point3<f64>>,
    pub links: Vec<LinkData>,
    pub warnings: Vec<String>,
}

impl SceneData {
    pub fn new(setup: &Setup) -> SceneData {
        // Visual meshes that cannot be loaded (a format we do not read, as the `.glb` of many
        // dex-urdf hands) are skipped with one warning: the hulls, which plan, are shown.
        let mut skipped: Vec<(String, String)> = Vec::new();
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
                                skipped.push((link.name.clone(), e.to_string()));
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
        let warnings = match skipped.first() {
            None => Vec::new(),
            Some((first, why)) => vec![format!(
                "{} visual meshes not shown (their links' hulls are): of {}; the first, of `{first}`: \
                 {why}",
                skipped.len(),
                skipped
                    .iter()
                    .map(|(l, _)| format!("`{l}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )],
        };
        SceneData {
            name: setup.scene.name.clone(),
            object_mesh: setup.object.mesh.clone(),
            object_points: setup.object_samples.points.clone(),
            links,
            warnings,
        }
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
