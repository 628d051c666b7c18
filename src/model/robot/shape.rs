//! The geometry elements of a URDF link, resolved (mesh paths absolute, scale applied on use),
//! and the point sets whose convex hull is the link.

use std::f64::consts::PI;
use std::path::PathBuf;

use nalgebra::{Isometry3, Point3, Vector3};

use crate::model::mesh::{MeshError, TriMesh};

/// Largest distance (m) between a curved primitive and the polygonal approximation of it that
/// goes into the hull: 0.1 mm, well below any sample radius in use. The polygons are
/// enlarged to keep the primitive's area (circles) and volume (cylinders, about so for
/// spheres), so a hull neither shrinks nor grows the part on average.
pub const PRIMITIVE_TOLERANCE: f64 = 1e-4;

/// One `<collision>` or `<visual>` element: a shape placed in the link frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// The shape's frame in the link frame (URDF `<origin>`).
    pub origin: Isometry3<f64>,
    pub shape: Shape,
}

/// A URDF shape. Cylinders and capsules lie along the z axis of their frame, centred on it.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Box {
        size: Vector3<f64>,
    },
    Cylinder {
        radius: f64,
        length: f64,
    },
    Capsule {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// A mesh file (absolute path) with the URDF's per-axis `scale`.
    Mesh {
        path: PathBuf,
        scale: Vector3<f64>,
    },
}

impl Geometry {
    /// Points in the link frame whose convex hull is this element's hull. Curved primitives are
    /// polygonised to within [`PRIMITIVE_TOLERANCE`]; meshes contribute all their vertices.
    pub fn hull_points(&self) -> Result<Vec<Point3<f64>>, MeshError> {
        let local = match &self.shape {
            Shape::Box { size } => {
                let h = size / 2.0;
                let mut pts = Vec::with_capacity(8);
                for &sx in &[-1.0, 1.0] {
                    for &sy in &[-1.0, 1.0] {
                        for &sz in &[-1.0, 1.0] {
                            pts.push(Point3::new(sx * h.x, sy * h.y, sz * h.z));
                        }
                    }
                }
                pts
            }
            Shape::Cylinder { radius, length } => {
                let n = segments(*radius);
                let r = radius * area_preserving_factor(n);
                let mut pts = circle(r, -length / 2.0, n);
                pts.extend(circle(r, length / 2.0, n));
                pts
            }
            Shape::Sphere { radius } => sphere(*radius, Point3::origin()),
            Shape::Capsule { radius, length } => {
                let mut pts = sphere(*radius, Point3::new(0.0, 0.0, -length / 2.0));
                pts.extend(sphere(*radius, Point3::new(0.0, 0.0, length / 2.0)));
                pts
            }
            Shape::Mesh { path, scale } => {
                return Ok(self.mesh_in_link_frame(path, scale)?.vertices);
            }
        };
        Ok(local.into_iter().map(|p| self.origin * p).collect())
    }

    /// The mesh of a [`Shape::Mesh`] element, scaled and placed in the link frame.
    pub fn mesh_in_link_frame(
        &self,
        path: &std::path::Path,
        scale: &Vector3<f64>,
    ) -> Result<TriMesh, MeshError> {
        Ok(TriMesh::load(path)?.scaled(scale).transformed(&self.origin))
    }
}

/// Number of polygon sides so that the chord of a circle of `radius` stays within
/// [`PRIMITIVE_TOLERANCE`] of the arc: sagitta `r (1 - cos(pi / n)) <= tol`.
fn segments(radius: f64) -> usize {
    if radius <= PRIMITIVE_TOLERANCE {
        return 8;
    }
    let n = PI / (1.0 - PRIMITIVE_TOLERANCE / radius).acos();
    (n.ceil() as usize).clamp(8, 128)
}

/// The factor by which a regular n-gon's circumradius exceeds the radius of the circle of the
/// same area: `pi r^2 = (n / 2) R^2 sin(2 pi / n)`.
fn area_preserving_factor(n: usize) -> f64 {
    let n = n as f64;
    (2.0 * PI / (n * (2.0 * PI / n).sin())).sqrt()
}

fn circle(radius: f64, z: f64, n: usize) -> Vec<Point3<f64>> {
    (0..n)
        .map(|i| {
            let a = 2.0 * PI * i as f64 / n as f64;
            Point3::new(radius * a.cos(), radius * a.sin(), z)
        })
        .collect()
}

/// A latitude-longitude sphere polygonised to [`PRIMITIVE_TOLERANCE`], poles included; the
/// meridian polygon (2 * rings sides) and every ring (n sides) are area-preserving.
fn sphere(radius: f64, centre: Point3<f64>) -> Vec<Point3<f64>> {
    let n = segments(radius);
    let rings = n.div_ceil(2);
    let r = radius * area_preserving_factor(2 * rings);
    let mut pts = vec![
        centre + Vector3::new(0.0, 0.0, r),
        centre - Vector3::new(0.0, 0.0, r),
    ];
    for k in 1..rings {
        let polar = PI * k as f64 / rings as f64;
        let (s, c) = polar.sin_cos();
        pts.extend(
            circle(r * s * area_preserving_factor(n), r * c, n)
                .into_iter()
                .map(|p| centre + p.coords),
        );
    }
    pts
}
