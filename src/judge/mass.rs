//! The mass model of a uniform-density object.

use nalgebra::{Point3, UnitQuaternion, Vector3};
use parry3d_f64::mass_properties::MassProperties;

use crate::model::mesh::NormalizedMesh;

/// Volume, centre of mass and inertia of the object as a uniform solid.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectMass {
    /// Enclosed volume, m³: of the mesh when it is closed, of its convex hull otherwise (an open
    /// mesh encloses nothing; its hull is the solid a hand would feel).
    pub volume: f64,
    /// Whether `volume` is the convex hull's (the mesh is open).
    pub from_hull: bool,
    /// Centre of mass, m (planning frame; the origin for a mesh normalised by volume).
    pub centre: Point3<f64>,
    /// Principal moments of inertia per unit density, m⁵ (multiply by kg/m³ for kg·m²).
    pub principal_inertia: Vector3<f64>,
    /// Orientation of the principal axes in the planning frame.
    pub principal_frame: UnitQuaternion<f64>,
}

impl ObjectMass {
    /// The mass model of `object` (parry's mass properties of a closed triangle mesh, by the
    /// divergence theorem); `None` when the solid has no volume.
    pub fn of(object: &NormalizedMesh) -> Option<ObjectMass> {
        let mesh = &object.mesh;
        let (vertices, triangles) = if object.closed {
            (mesh.vertices.clone(), mesh.triangles.clone())
        } else {
            parry3d_f64::transformation::convex_hull(&mesh.vertices)
        };
        let properties = MassProperties::from_trimesh(1.0, &vertices, &triangles);
        let volume = properties.mass();
        if !(volume.is_finite() && volume > 0.0) {
            return None;
        }
        Some(ObjectMass {
            volume,
            from_hull: !object.closed,
            centre: properties.local_com,
            principal_inertia: properties.principal_inertia(),
            principal_frame: properties.principal_inertia_local_frame,
        })
    }
}
