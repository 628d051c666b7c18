//! The squeeze of a position-controlled hand: which way each DOF closes, and the torque band
//! its servo presses with when its target is set past the grasp.
//!
//! A hand holds an object with servos, not with whatever forces would balance: a position
//! servo of gain `k_p` whose target is `θ` past the grasp (in the DOF's closing direction)
//! presses with `τ = k_p θ`, clamped to the URDF effort `E`. The object is in equilibrium under
//! that squeeze only if contact forces inside the friction cones can balance torques in the band
//! `[k_p (θ − δ), min(E, k_p (θ + δ))]`, where `δ` is how far a servo may yield (or close) as
//! the contacts settle. When no such forces exist, the squeeze pushes the object out (a pinch
//! of a plate whose contact normals do not oppose inside the cones) even though forces that
//! carry the weight exist: the static test ([`super::hold`] without bands) does not see it;
//! with the bands it does ([`super::hold::HoldProblem::servos`]).
//!
//! The figures are those of the MuJoCo export ([`super::export::mjcf`]), so that the test
//! predicts the simulation: `k_p` = 50 N·m/rad, `θ` = 0.1 rad. The band says nothing of where
//! the squeeze moves the object when no forces balance it; the simulated squeeze
//! ([`super::settle`], the verdict) follows it there.

use nalgebra::{Matrix3xX, Vector3};

use super::contacts::Contact;
use crate::model::kinematics::{link_jacobians, Configuration, BASE_DOFS};
use crate::model::robot::Robot;

/// The servos' position gain, N·m/rad (N/m for a prismatic DOF).
pub const SERVO_KP: f64 = 50.0;
/// How far past the grasp the targets of the closing DOFs are set, rad (m).
pub const SQUEEZE: f64 = 0.1;
/// How far a servo may yield or close as the contacts settle, rad (m): the band's half-width
/// over `k_p`, so that a closing DOF presses with between 2% of its squeeze torque (it must
/// press) and 1.98 times it (or its effort). Calibrated against `tools/hold_in_mujoco.py` on
/// the 150 grasps of the tuning split of the generated families (`grasp-viz families`, seed 0,
/// planned before this test): the test (all six directions or not) agreed with MuJoCo on 127
/// of them at 0.095, 131 at 0.097, 133 at 0.098, 131 at 0.099 and 127 at 0.1 and above (where
/// the band's lower end reaches 0 and nothing need press); the static test agreed on 125.
pub const SERVO_YIELD: f64 = 0.098;

/// A DOF counts as closing when at least this share of its contact-point motion points into
/// the object. Low, so that the squeeze presses every joint whose contacts go into the object
/// on balance, as a position-controlled hand squeezed past its grasp does: at one half, a
/// finger whose contacts also slide along the surface was left unsqueezed, and the test then
/// judged a hand that did not press (on `barrett_hammer` and `shadow_gear` no link touched the
/// object after the squeeze).
const CLOSING_SHARE: f64 = 0.1;

/// Per independent DOF, +1 (or -1) when raising (lowering) it moves the contacts it drives
/// into the object: `c_k = Σ_i ⟨-n_i, ∂x_i/∂q_k⟩` is at least `CLOSING_SHARE` of
/// `Σ_i |∂x_i/∂q_k|`; 0 when the DOF drives no contact or mostly moves it sideways.
pub fn closing_directions(robot: &Robot, cfg: &Configuration, contacts: &[Contact]) -> Vec<f64> {
    closing_from(
        &contact_jacobians(robot, cfg, contacts),
        contacts,
        robot.dofs.len(),
    )
}

/// Each contact point's Jacobian (3 × (6 + DOFs)) at `cfg`.
fn contact_jacobians(
    robot: &Robot,
    cfg: &Configuration,
    contacts: &[Contact],
) -> Vec<Matrix3xX<f64>> {
    let (_, jacobians) = link_jacobians(robot, cfg);
    contacts
        .iter()
        .map(|c| jacobians[c.link].point_jacobian(&c.point))
        .collect()
}

/// [`closing_directions`] from the contacts' point Jacobians.
fn closing_from(jacobians: &[Matrix3xX<f64>], contacts: &[Contact], dofs: usize) -> Vec<f64> {
    let mut inward = vec![0.0; dofs];
    let mut total = vec![0.0; dofs];
    for (c, j) in contacts.iter().zip(jacobians) {
        for k in 0..dofs {
            let v = j.column(BASE_DOFS + k);
            inward[k] -= c.normal.dot(&v);
            total[k] += v.norm();
        }
    }
    inward
        .iter()
        .zip(&total)
        .map(|(&i, &t)| {
            if t > 0.0 && i.abs() >= CLOSING_SHARE * t {
                i.signum()
            } else {
                0.0
            }
        })
        .collect()
}

/// One closing DOF's servo: `low ≤ sign · Σ_i ⟨gains[i], f_i⟩ ≤ high` (N·m or N), the torque it
/// presses with (`f_i` the force the hand puts on the object at contact `i`).
#[derive(Clone, Debug, PartialEq)]
pub struct ServoBand {
    /// The DOF's name.
    pub name: String,
    /// Per contact, column `k` of its point Jacobian (m, or 1 for a prismatic DOF).
    pub gains: Vec<Vector3<f64>>,
    /// The closing direction, ±1.
    pub sign: f64,
    pub low: f64,
    pub high: f64,
}

/// The servo bands of the closing DOFs of `robot` at `cfg` for `contacts` (see the module
/// documentation); a DOF that closes nothing holds its position and gets none.
pub fn servo_bands(robot: &Robot, cfg: &Configuration, contacts: &[Contact]) -> Vec<ServoBand> {
    let jacobians = contact_jacobians(robot, cfg, contacts);
    let closing = closing_from(&jacobians, contacts, robot.dofs.len());
    let mut bands = Vec::new();
    for (k, dof) in robot.dofs.iter().enumerate() {
        let effort = robot.joints[dof.joint].effort;
        // A DOF without effort (0, or not a number) cannot press.
        if closing[k] == 0.0 || effort.is_nan() || effort <= 0.0 {
            continue;
        }
        let press = SERVO_KP * SQUEEZE;
        let high = (SERVO_KP * (SQUEEZE + SERVO_YIELD)).min(effort);
        let low = (SERVO_KP * (SQUEEZE - SERVO_YIELD))
            .min(press.min(effort))
            .max(0.0);
        let gains = jacobians
            .iter()
            .map(|j| j.column(BASE_DOFS + k).into_owned())
            .collect();
        bands.push(ServoBand {
            name: dof.name.clone(),
            gains,
            sign: closing[k],
            low: low.min(high),
            high,
        });
    }
    bands
}
