//! The trust box: the largest step per iteration of each kind of free variable, which keeps the
//! linearisation of Eq. 16 honest, intersected with the joint limits.

use nalgebra::DVector;

use crate::model::kinematics::{Configuration, BASE_DOFS};

/// Largest step per iteration of the base translation (m), of the base rotation (rad) and of
/// each joint (rad or m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrustBox {
    pub translation: f64,
    pub rotation: f64,
    pub joint: f64,
}

impl TrustBox {
    /// The box's half-width for free variable `i` of `theta = (t, omega, q)`.
    fn half_width(&self, i: usize) -> f64 {
        match i {
            0..3 => self.translation,
            3..6 => self.rotation,
            _ => self.joint,
        }
    }

    /// The typical step of each of `dimension` free variables (the box's half-widths), which
    /// also scales the initial Hessian and the step-size test.
    pub fn scales(&self, dimension: usize) -> DVector<f64> {
        DVector::from_fn(dimension, |i, _| self.half_width(i))
    }

    /// Bounds `lower <= step <= upper` of the step at `cfg`: the box, narrowed so that every
    /// joint stays within `joint_limits` (one `(lower, upper)` pair per joint variable, rad or m).
    /// The bounds never exclude a zero step, even when a joint sits outside its limits.
    pub fn bounds(&self, cfg: &Configuration, joint_limits: &[(f64, f64)]) -> (Vec<f64>, Vec<f64>) {
        let n = cfg.dimension();
        let mut lower: Vec<f64> = (0..n).map(|i| -self.half_width(i)).collect();
        let mut upper: Vec<f64> = (0..n).map(|i| self.half_width(i)).collect();
        for (k, &(lo, hi)) in joint_limits.iter().enumerate() {
            let i = BASE_DOFS + k;
            let q = cfg.q[k];
            lower[i] = lower[i].max(lo - q).min(0.0);
            upper[i] = upper[i].min(hi - q).max(0.0);
        }
        (lower, upper)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Isometry3;

    const BOX: TrustBox = TrustBox {
        translation: 0.01,
        rotation: 0.1,
        joint: 0.2,
    };

    fn cfg(q: Vec<f64>) -> Configuration {
        Configuration {
            base: Isometry3::identity(),
            q,
        }
    }

    #[test]
    fn the_box_has_one_width_per_kind_of_variable() {
        let s = BOX.scales(8);
        assert_eq!(s.as_slice(), &[0.01, 0.01, 0.01, 0.1, 0.1, 0.1, 0.2, 0.2]);
    }

    #[test]
    fn joint_limits_narrow_the_box() {
        // Joint 0 is 0.05 below its upper limit, joint 1 0.05 above its lower limit.
        let (lower, upper) = BOX.bounds(&cfg(vec![0.95, 0.05]), &[(0.0, 1.0), (0.0, 1.0)]);
        assert!((upper[6] - 0.05).abs() < 1e-15 && lower[6] == -0.2);
        assert!((lower[7] + 0.05).abs() < 1e-15 && upper[7] == 0.2);
        assert_eq!(&lower[..6], &[-0.01, -0.01, -0.01, -0.1, -0.1, -0.1]);
    }

    #[test]
    fn a_joint_outside_its_limits_may_stay_where_it_is() {
        let (lower, upper) = BOX.bounds(&cfg(vec![1.5]), &[(0.0, 1.0)]);
        // It may move back inside, by the box at most, and never has to move.
        assert_eq!((lower[6], upper[6]), (-0.2, 0.0));
    }
}
