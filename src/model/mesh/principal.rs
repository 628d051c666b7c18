//! The principal axes of an object: the eigenvectors of its surface samples' covariance,
//! ordered by the object's extent along each, shortest first.
//!
//! A hand meets an object along its shape's axes (a plate face-on or edge-on, a bar across
//! its length); a scanned or exported mesh rarely has those axes along its file's, so they are
//! taken from the surface itself. The samples are Poisson-disk (area-uniform), so the
//! covariance is the surface's second moment about its centroid. Extents, not variances, order
//! the axes: what a hand can span is the object's width along an axis.

use nalgebra::{Matrix3, Point3, SymmetricEigen, Unit, Vector3};

/// Three orthonormal axes (planning frame) and the points' extent along each (m), shortest
/// first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrincipalAxes {
    pub axes: [Unit<Vector3<f64>>; 3],
    pub extents: [f64; 3],
}

impl PrincipalAxes {
    /// The principal axes of `points`, or `None` for fewer than four points. Each axis is
    /// signed so that its largest component is positive (a fixed choice, so that the same
    /// object gives the same axes); where eigenvalues tie (a sphere, a cube), any orthonormal
    /// axes of the tied space are principal, and the decomposition's are taken.
    pub fn of(points: &[Point3<f64>]) -> Option<PrincipalAxes> {
        if points.len() < 4 {
            return None;
        }
        let n = points.len() as f64;
        let centroid = points.iter().map(|p| p.coords).sum::<Vector3<f64>>() / n;
        let covariance = points.iter().fold(Matrix3::zeros(), |c, p| {
            let d = p.coords - centroid;
            c + d * d.transpose()
        }) / n;
        let eigen = SymmetricEigen::new(covariance);
        let axes: Vec<Unit<Vector3<f64>>> = (0..3)
            .map(|i| {
                let v = eigen.eigenvectors.column(i).into_owned();
                let largest = v.iamax();
                Unit::new_normalize(if v[largest] < 0.0 { -v } else { v })
            })
            .collect();
        let extent = |a: &Unit<Vector3<f64>>| {
            let (lo, hi) = points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                    let s = a.dot(&p.coords);
                    (l.min(s), h.max(s))
                });
            hi - lo
        };
        let mut order: Vec<(f64, Unit<Vector3<f64>>)> =
            axes.iter().map(|a| (extent(a), *a)).collect();
        // A stable sort: tied extents keep the decomposition's order.
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        Some(PrincipalAxes {
            axes: [order[0].1, order[1].1, order[2].1],
            extents: [order[0].0, order[1].0, order[2].0],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::UnitQuaternion;

    /// The corners and a grid on the faces of a box of half-extents `h`, turned by `turn`.
    fn box_points(h: Vector3<f64>, turn: &UnitQuaternion<f64>) -> Vec<Point3<f64>> {
        let mut points = Vec::new();
        let steps = 6;
        for i in 0..=steps {
            for j in 0..=steps {
                let (u, v) = (
                    2.0 * i as f64 / steps as f64 - 1.0,
                    2.0 * j as f64 / steps as f64 - 1.0,
                );
                for s in [-1.0, 1.0] {
                    for p in [
                        Vector3::new(s, u, v),
                        Vector3::new(u, s, v),
                        Vector3::new(u, v, s),
                    ] {
                        points.push(Point3::from(turn * p.component_mul(&h)));
                    }
                }
            }
        }
        points
    }

    #[test]
    fn a_turned_box_gives_its_edges_as_axes_shortest_first() {
        let turn = UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1);
        let h = Vector3::new(0.05, 0.005, 0.02);
        let axes = PrincipalAxes::of(&box_points(h, &turn)).unwrap();
        let expected = [Vector3::y(), Vector3::z(), Vector3::x()];
        for (k, e) in expected.iter().enumerate() {
            let along = (turn * e).dot(&axes.axes[k]).abs();
            assert!(along > 1.0 - 1e-9, "axis {k}: |cos| = {along}");
        }
        let widths = [0.01, 0.04, 0.1];
        for (k, w) in widths.iter().enumerate() {
            assert!(
                (axes.extents[k] - w).abs() < 1e-9,
                "extent {k}: {}",
                axes.extents[k]
            );
        }
        // Orthonormal.
        for i in 0..3 {
            for j in 0..i {
                assert!(axes.axes[i].dot(&axes.axes[j]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn too_few_points_have_no_axes() {
        assert_eq!(PrincipalAxes::of(&[Point3::origin(); 3]), None);
    }
}
