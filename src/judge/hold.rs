//! The static hold test: can the contacts carry the object's weight, with forces inside the
//! exact friction cones and joint torques inside the effort limits?
//!
//! For gravity along a unit direction `d` (object frame) and weight `W = m g` (N), the largest
//! weight multiple `s` solves the second-order cone program
//!
//! ```text
//! max s  over the contact forces f_i = a_i (-n_i) + b_i1 t_i1 + b_i2 t_i2   (N)
//! s.t.   Σ f_i + s W d = 0,   Σ (x_i - c) × f_i = 0        (the weight acts at the centre c)
//!        |(b_i1, b_i2)| ≤ μ a_i                             (Coulomb cone, not linearised)
//!        |Σ_i ⟨g_ki, f_i⟩| ≤ E_k                            (every torque bound k)
//!        s ≤ cap
//! ```
//!
//! solved with Clarabel. With servo bands ([`super::squeeze`]) each closing DOF `k` must
//! also press as its servo does, `low_k ≤ σ_k Σ_i ⟨g_ki, f_i⟩ ≤ high_k`; a program with no
//! feasible forces (the squeeze pushes the object out) carries nothing, `s = 0`. A torque bound is the torque `τ_k = Σ_i ⟨g_ki, f_i⟩` (N·m or N) that an
//! actuator or joint must exert to press with the forces `f_i` (the hand pushes `f_i` on the
//! object, the object pushes back, so `τ = Σ J_iᵀ f_i`), bounded by the URDF effort `E_k`
//! ([`torque_bounds`]). The grasp holds when `s ≥ 1` for all six axis directions. The hand's
//! own weight is not counted, and its base is held by the arm: contacts on the root link, or on
//! links fixed to it, need no torque.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT,
    SolverStatus, SupportedConeT, ZeroConeT,
};
use nalgebra::{Point3, Unit, Vector3};

use super::contacts::Contact;
use super::q1::tangent_basis;
use super::squeeze::ServoBand;
use crate::model::kinematics::{link_jacobians, Configuration, BASE_DOFS};
use crate::model::robot::{Dof, Drive, Robot};

/// Gravitational acceleration, m/s².
pub const GRAVITY: f64 = 9.81;

/// The six gravity directions of the test, with their names: `+x, -x, +y, -y, +z, -z`.
pub fn gravity_directions() -> [(&'static str, Unit<Vector3<f64>>); 6] {
    let axis = |i: usize, sign: f64| Unit::new_unchecked(Vector3::ith(i, sign));
    [
        ("+x", axis(0, 1.0)),
        ("-x", axis(0, -1.0)),
        ("+y", axis(1, 1.0)),
        ("-y", axis(1, -1.0)),
        ("+z", axis(2, 1.0)),
        ("-z", axis(2, -1.0)),
    ]
}

/// One bound `|Σ_i ⟨gains[i], f_i⟩| ≤ limit` on a torque (N·m) or force (N) of the hand.
#[derive(Clone, Debug, PartialEq)]
pub struct TorqueBound {
    /// What is bounded (a joint or DOF name).
    pub name: String,
    /// Per contact, the gain of its force on the torque (m for a revolute joint, 1 for a
    /// prismatic one): a column of the contact point's Jacobian.
    pub gains: Vec<Vector3<f64>>,
    /// The effort limit, N·m or N (finite, > 0).
    pub limit: f64,
}

/// The torque bounds of `robot` at `cfg` for `contacts`, from the URDF effort limits:
///
/// - every independent DOF `k`: its actuator exerts `τ_k = Σ_j m_j τ_j` over the joints `j` it
///   drives (itself with `m = 1` and its mimic joints with their multipliers), bounded by the
///   effort of its own URDF joint; the gains are column `k` of the contact-point Jacobians
///   ([`link_jacobians`], which sums the driven joints with their multipliers);
/// - every mimic joint `j`: its own torque `τ_j = Σ_i ⟨∂x_i/∂q_j, f_i⟩`, bounded by its own effort.
///
/// Joints without an effort limit, and bounds that no contact loads, are left out. Joints that
/// are locked (movable, but without range) count as rigid.
pub fn torque_bounds(robot: &Robot, cfg: &Configuration, contacts: &[Contact]) -> Vec<TorqueBound> {
    let (_, jacobians) = link_jacobians(robot, cfg);
    let mut bounds = Vec::new();
    for (k, dof) in robot.dofs.iter().enumerate() {
        let gains = contacts
            .iter()
            .map(|c| {
                let j = jacobians[c.link].point_jacobian(&c.point);
                j.column(BASE_DOFS + k).into_owned()
            })
            .collect();
        push_bound(
            &mut bounds,
            &dof.name,
            gains,
            robot.joints[dof.joint].effort,
        );
    }
    let (joint_robot, joint_cfg) = joint_level(robot, cfg);
    let (_, jacobians) = link_jacobians(&joint_robot, &joint_cfg);
    for (column, dof) in joint_robot.dofs.iter().enumerate() {
        let joint = &robot.joints[dof.joint];
        if joint.mimics.is_none() {
            continue;
        }
        let gains = contacts
            .iter()
            .map(|c| {
                let j = jacobians[c.link].point_jacobian(&c.point);
                j.column(BASE_DOFS + column).into_owned()
            })
            .collect();
        push_bound(&mut bounds, &joint.name, gains, joint.effort);
    }
    bounds
}

fn push_bound(bounds: &mut Vec<TorqueBound>, name: &str, gains: Vec<Vector3<f64>>, limit: f64) {
    if limit.is_finite() && gains.iter().any(|g| g.norm() > 0.0) {
        bounds.push(TorqueBound {
            name: name.to_string(),
            gains,
            limit,
        });
    }
}

/// The same hand with every moving joint its own variable (mimic couplings cut), and the
/// configuration with the joints' current values: its Jacobian columns are the per-joint
/// `∂x/∂q_j`. Variable `i` of the result is joint `result.dofs[i].joint`.
fn joint_level(robot: &Robot, cfg: &Configuration) -> (Robot, Configuration) {
    let mut free = robot.clone();
    free.dofs.clear();
    let mut q = Vec::new();
    for (index, joint) in free.joints.iter_mut().enumerate() {
        if matches!(joint.drive, Drive::Dof { .. }) {
            q.push(joint.value(&cfg.q));
            joint.drive = Drive::Dof {
                dof: free.dofs.len(),
                multiplier: 1.0,
                offset: 0.0,
            };
            free.dofs.push(Dof {
                name: joint.name.clone(),
                joint: index,
                lower: joint.lower,
                upper: joint.upper,
            });
        }
    }
    let cfg = Configuration { base: cfg.base, q };
    (free, cfg)
}

/// The data of the hold test that does not depend on the gravity direction.
#[derive(Clone, Debug)]
pub struct HoldProblem<'a> {
    pub contacts: &'a [Contact],
    pub bounds: &'a [TorqueBound],
    /// The bands the closing DOFs' servos press in (empty for the static test).
    pub servos: &'a [ServoBand],
    /// Centre of mass of the object, m (planning frame).
    pub centre: Point3<f64>,
    /// The object's weight `m g`, N (> 0).
    pub weight: f64,
    /// Coulomb friction coefficient μ ≥ 0.
    pub friction: f64,
    /// The largest weight multiple reported (the program is unbounded for a force-closure grasp
    /// without torque limits).
    pub cap: f64,
}

/// Clarabel could not solve a hold test's cone program (its own words inside).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum HoldError {
    #[error("hold test settings: {0}")]
    Settings(String),
    #[error("hold test: the cone program cannot be set up: {0}")]
    Setup(String),
    #[error("hold test: Clarabel stopped with {0}")]
    Stopped(String),
}

impl HoldProblem<'_> {
    /// The largest multiple `s ∈ [0, cap]` of the weight that the contacts carry with gravity
    /// along `direction` (see the module documentation). Errors when Clarabel fails.
    pub fn weight_multiple(&self, direction: &Unit<Vector3<f64>>) -> Result<f64, HoldError> {
        if self.contacts.is_empty() {
            return Ok(0.0);
        }
        let program = Program::build(self, direction);
        program.solve()
    }

    /// [`weight_multiple`](Self::weight_multiple) for each of [`gravity_directions`]. With
    /// servo bands, all zero when the squeeze alone has no equilibrium (it pushes the object
    /// out before any load): the forces that balance the servos' torques form a convex set in
    /// `(f, s)`, so an equilibrium at `s = 0` and one at the largest `s ≥ 1` mean one at the
    /// weight itself, `s = 1`; without the first, a large `s` may balance a lopsided squeeze
    /// that the real weight does not.
    pub fn margins(&self) -> Result<[f64; 6], HoldError> {
        if !self.servos.is_empty()
            && !self.contacts.is_empty()
            && Program::build(self, &Vector3::zeros()).solve()? == 0.0
        {
            return Ok([0.0; 6]);
        }
        let mut margins = [0.0; 6];
        for (m, (_, d)) in margins.iter_mut().zip(gravity_directions()) {
            *m = self.weight_multiple(&d)?;
        }
        Ok(margins)
    }
}

/// The cone program in Clarabel's form `min cᵀx  s.t.  A x + z = b, z ∈ K`, with forces in
/// units of the weight. Variables: per contact `(a, b1, b2)` (or `a` alone when μ = 0), then `s`.
struct Program {
    rows: usize,
    vars: usize,
    triplets: (Vec<usize>, Vec<usize>, Vec<f64>),
    b: Vec<f64>,
    cones: Vec<SupportedConeT<f64>>,
    cap: f64,
}

impl Program {
    /// The program for gravity along `direction` (a unit vector; zero for no load, when the
    /// optimum is `cap` if the squeeze balances and 0 if not).
    fn build(problem: &HoldProblem, direction: &Vector3<f64>) -> Program {
        let per = if problem.friction == 0.0 { 1 } else { 3 };
        let n = problem.contacts.len();
        let s = per * n;
        let mut p = Program {
            rows: 0,
            vars: s + 1,
            triplets: (Vec::new(), Vec::new(), Vec::new()),
            b: Vec::new(),
            cones: Vec::new(),
            cap: problem.cap,
        };
        // Force of each contact variable: f = Σ_v basis[v] x_v.
        let bases: Vec<[Vector3<f64>; 3]> = problem
            .contacts
            .iter()
            .map(|c| {
                let (t1, t2) = tangent_basis(&c.normal);
                [-c.normal.into_inner(), t1, t2]
            })
            .collect();
        let arm_scale = problem
            .contacts
            .iter()
            .map(|c| (c.point - problem.centre).norm())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        // Equilibrium: Σ f_i + s d = 0 (3 rows), Σ (x_i - c) × f_i / R = 0 (3 rows).
        for axis in 0..6 {
            for (i, (contact, basis)) in problem.contacts.iter().zip(&bases).enumerate() {
                let arm = (contact.point - problem.centre) / arm_scale;
                for (v, f) in basis.iter().take(per).enumerate() {
                    let value = if axis < 3 {
                        f[axis]
                    } else {
                        arm.cross(f)[axis - 3]
                    };
                    p.entry(p.rows, per * i + v, value);
                }
            }
            if axis < 3 {
                p.entry(p.rows, s, direction[axis]);
            }
            p.b.push(0.0);
            p.rows += 1;
        }
        p.cones.push(ZeroConeT(6));

        // Linear inequalities: torque bounds (two rows each), s ≤ cap, a_i ≥ 0 when μ = 0.
        let start = p.rows;
        for bound in problem.bounds {
            let scale = problem.weight / bound.limit;
            for sign in [1.0, -1.0] {
                for (i, (g, basis)) in bound.gains.iter().zip(&bases).enumerate() {
                    for (v, f) in basis.iter().take(per).enumerate() {
                        p.entry(p.rows, per * i + v, sign * scale * g.dot(f));
                    }
                }
                p.b.push(1.0);
                p.rows += 1;
            }
        }
        for servo in problem.servos {
            // σ W Σ⟨g, x⟩ ≤ high and -σ W Σ⟨g, x⟩ ≤ -low, both over `high`.
            let scale = servo.sign * problem.weight / servo.high;
            for (sign, limit) in [(1.0, 1.0), (-1.0, -servo.low / servo.high)] {
                for (i, (g, basis)) in servo.gains.iter().zip(&bases).enumerate() {
                    for (v, f) in basis.iter().take(per).enumerate() {
                        p.entry(p.rows, per * i + v, sign * scale * g.dot(f));
                    }
                }
                p.b.push(limit);
                p.rows += 1;
            }
        }
        p.entry(p.rows, s, 1.0);
        p.b.push(problem.cap);
        p.rows += 1;
        if per == 1 {
            for i in 0..n {
                p.entry(p.rows, i, -1.0);
                p.b.push(0.0);
                p.rows += 1;
            }
        }
        p.cones.push(NonnegativeConeT(p.rows - start));

        // Friction cones: (μ a, b1, b2) in the second-order cone.
        if per == 3 {
            for i in 0..n {
                p.entry(p.rows, 3 * i, -problem.friction);
                p.entry(p.rows + 1, 3 * i + 1, -1.0);
                p.entry(p.rows + 2, 3 * i + 2, -1.0);
                p.b.extend([0.0; 3]);
                p.rows += 3;
                p.cones.push(SecondOrderConeT(3));
            }
        }
        p
    }

    fn entry(&mut self, row: usize, col: usize, value: f64) {
        if value != 0.0 {
            self.triplets.0.push(row);
            self.triplets.1.push(col);
            self.triplets.2.push(value);
        }
    }

    fn solve(self) -> Result<f64, HoldError> {
        let (i, j, v) = self.triplets;
        let a = CscMatrix::new_from_triplets(self.rows, self.vars, i, j, v);
        let p = CscMatrix::zeros((self.vars, self.vars));
        let mut c = vec![0.0; self.vars];
        c[self.vars - 1] = -1.0;
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .build()
            .map_err(|e| HoldError::Settings(format!("{e:?}")))?;
        let mut solver = DefaultSolver::new(&p, &c, &a, &self.b, &self.cones, settings)
            .map_err(|e| HoldError::Setup(format!("{e:?}")))?;
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                Ok(solver.solution.x[self.vars - 1].clamp(0.0, self.cap))
            }
            // No forces balance the servos' squeeze (only possible with servo bands).
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Ok(0.0),
            other => Err(HoldError::Stopped(format!("{other:?}"))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::kinematics::link_poses;
    use nalgebra::Isometry3;

    fn barrett() -> Robot {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/barrett/barrett.urdf");
        Robot::load(&path).unwrap()
    }

    fn configuration() -> Configuration {
        Configuration {
            base: Isometry3::new(
                Vector3::new(0.01, -0.02, 0.03),
                Vector3::new(0.3, -0.2, 0.1),
            ),
            q: vec![0.4, 0.9, 1.1, 0.7],
        }
    }

    #[test]
    fn per_joint_columns_add_up_to_the_dof_columns() {
        let robot = barrett();
        let cfg = configuration();
        let (free, free_cfg) = joint_level(&robot, &cfg);
        assert_eq!(free.dofs.len(), 8, "4 DOF, spread_2 and 3 mimic tips");
        let (poses, dof_jacobians) = link_jacobians(&robot, &cfg);
        let (free_poses, joint_jacobians) = link_jacobians(&free, &free_cfg);
        for (l, (a, b)) in poses.iter().zip(&free_poses).enumerate() {
            assert!(
                (a.to_homogeneous() - b.to_homogeneous()).norm() < 1e-12,
                "link {l}"
            );
            let p = a * Point3::new(0.01, 0.02, -0.01);
            let by_dof = dof_jacobians[l].point_jacobian(&p);
            let by_joint = joint_jacobians[l].point_jacobian(&p);
            // Column k is Σ_j m_j ∂p/∂q_j over the joints j that DOF k drives.
            for k in 0..robot.dofs.len() {
                let mut sum = Vector3::zeros();
                for (column, d) in free.dofs.iter().enumerate() {
                    if let Drive::Dof {
                        dof, multiplier, ..
                    } = robot.joints[d.joint].drive
                    {
                        if dof == k {
                            sum += by_joint.column(BASE_DOFS + column) * multiplier;
                        }
                    }
                }
                let diff = (by_dof.column(BASE_DOFS + k) - sum).norm();
                assert!(diff < 1e-12, "link {l}, DOF {k}: {diff}");
            }
        }
        assert_eq!(link_poses(&free, &free_cfg).len(), robot.links.len());
    }

    #[test]
    fn torque_bounds_cover_the_loaded_actuators_and_mimic_joints() {
        let robot = barrett();
        let cfg = configuration();
        let poses = link_poses(&robot, &cfg);
        let on = |link: &str| {
            let l = robot.link_index(link).unwrap();
            Contact {
                link: l,
                point: poses[l] * Point3::new(-0.02, 0.01, 0.0),
                normal: Vector3::x_axis(),
            }
        };
        // A palm contact loads nothing: the arm holds the base.
        assert!(torque_bounds(&robot, &cfg, &[on("palm"), on("knuckle_3")]).is_empty());
        // A distal contact of finger 1 loads flex_1 and tip_1, and spread_1 (its knuckle turns).
        let bounds = torque_bounds(&robot, &cfg, &[on("distal_1")]);
        let names: Vec<&str> = bounds.iter().map(|b| b.name.as_str()).collect();
        assert_eq!(names, ["spread_1", "flex_1", "tip_1"]);
        assert!(bounds.iter().all(|b| b.limit == 30.0));
        // A proximal contact does not load the tip joint.
        let bounds = torque_bounds(&robot, &cfg, &[on("proximal_3")]);
        let names: Vec<&str> = bounds.iter().map(|b| b.name.as_str()).collect();
        assert_eq!(names, ["flex_3"]);
    }
}
