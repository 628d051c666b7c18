//! The squeeze and the load simulated: a quasi-static model of the physics check
//! (`tools/hold_in_mujoco.py`), so that the verdict sees what the static tests cannot — the
//! hand's own squeeze pushing the object out, and the object sliding to where it is caught.
//!
//! The state is the object's pose (a free body) and the hand's DOFs `q` (the base is held by
//! the arm). Each step moves both by the minimiser `x = (δt, δr, δq)` of the quasi-dynamic
//! contact model of Pang et al. (*Global planning for contact-rich manipulation via local
//! smoothing of quasi-dynamic contact models*, 2023), a convex cone program:
//!
//! ```text
//! min ½ m/h² |δt|² + ½ δrᵀ (I/h²) δr − m g dᵀ δt            (object: inertia over one step, the load)
//!   + Σ_k ½ k_p (q_k + δq_k − q̂_k)²                         (the hand's position servos)
//! s.t. (φ_i + ν_iᵀ u_i(x), μ T_iᵀ u_i(x)) ∈ second-order cone   (every contact candidate i)
//!      joint limits, and a trust box on each step
//! ```
//!
//! with `u_i = δt + δr × (w_i − c) − J_i δq` the motion of the object's point `w_i` relative to
//! the link's, `φ_i` its gap to the link's hull, `ν_i` the direction the hull pushes it and
//! `T_i` two tangents: Anitescu's relaxation of Coulomb friction, whose dual variables are the
//! contact forces inside the friction cones. The servo targets `q̂` are those of the check:
//! the planned joints, moved [`SQUEEZE`] past the grasp in each closing DOF, with gain
//! [`SERVO_KP`] and the torque clamped to the URDF effort.
//!
//! The test, as the check does it: squeeze without load until the hand and object stop; then
//! from there, for each of the six axis directions, load the object with its weight and step
//! until it stops or has moved more than [`HOLD_THRESHOLD`] (the grasp drops it). Contacts are
//! candidate points on the exact object mesh near each link ([`REACH`]), gathered at the start
//! and again whenever the squeeze has carried the object [`REGATHER`] from where they were
//! gathered: a squeeze may push the object a long way before the hand catches it (a full-hand
//! wrap of the mug by the Shadow Hand's own URDF: 16 mm in MuJoCo, and then it held in all six
//! directions). A squeeze after which no link touches the object has lost it.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT,
    SolverStatus, SupportedConeT,
};
use nalgebra::{
    Isometry3, Matrix3, Matrix3xX, Point3, Translation3, Unit, UnitQuaternion, Vector3,
};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicUsize, Ordering};

use super::contacts::{bounds, touch, Contact, Touch};
use super::hold::{gravity_directions, GRAVITY};
use super::mass::ObjectMass;
use super::q1::tangent_basis;
use super::squeeze::{closing_directions, SERVO_KP, SQUEEZE};
use crate::model::kinematics::{link_jacobians, link_poses, Configuration, BASE_DOFS};
use crate::model::mesh::{MeshError, NormalizedMesh, SurfaceSamples};
use crate::model::robot::{Robot, PLANE_ROUNDING};

/// How far the object may move under its weight from where the squeeze left it and still be
/// held, m (the check's threshold).
pub const HOLD_THRESHOLD: f64 = 0.01;
/// Object points within this distance of a link when the candidates are gathered are contact
/// candidates, m.
pub const REACH: f64 = 0.015;
/// A candidate takes part in a step when its gap is at most this, m (more than a step moves).
const ACTIVE_GAP: f64 = 0.003;
/// The squeeze gathers the candidates again when the object's centre has moved this far from
/// where they were gathered, m: the margin a point of the object may travel before a contact
/// could arise where no candidate is. Not less: gathering at half of it (6 mm) changed 3 of the
/// 60 validation plans, and two that had held in MuJoCo in all six directions dropped
/// (`shadow_box_01` 6 -> 0, `shadow_rim_04` 6 -> 1); squeezes that move the object less are
/// simulated as when the test was calibrated.
const REGATHER: f64 = REACH - ACTIVE_GAP;
/// The quasi-dynamic time step h, s: an unsupported object falls `g h²` (1 mm) per step.
const STEP: f64 = 0.01;
/// The trust box of one step: object translation (m) and rotation (rad), joint motion (rad
/// or m).
const MOVE_LIMIT: f64 = 0.001;
const TURN_LIMIT: f64 = 0.02;
const JOINT_LIMIT: f64 = 0.01;
/// Steps of the squeeze, and of each load, at most.
const SQUEEZE_STEPS: usize = 60;
const LOAD_STEPS: usize = 40;
/// The object has stopped when a step moves it less than this share of a free fall's step
/// (`g h²`) and no joint by more than [`STOPPED_JOINTS`] (rad or m).
const STOPPED: f64 = 0.01;
const STOPPED_JOINTS: f64 = 1e-4;

/// What the simulated squeeze and load did to a grasp (the result file's
/// `evaluation.simulated`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Simulated {
    /// How far the squeeze moved the object's centre, m.
    pub squeeze_shift_m: f64,
    /// Per gravity direction, from where the squeeze left the object.
    pub loads: Vec<SimulatedLoad>,
}

/// The object under its weight along one direction, in the simulation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimulatedLoad {
    /// `+x`, `-x`, `+y`, `-y`, `+z` or `-z` (object frame).
    pub gravity: String,
    /// How far the load moved the object's centre, m (none when no link touched the object
    /// after the squeeze: it had lost it).
    pub displacement_m: Option<f64>,
    /// The object came to rest less than [`HOLD_THRESHOLD`] from where the squeeze left it.
    pub holds: bool,
}

impl Simulated {
    /// The directions the grasp holds against.
    pub fn directions_held(&self) -> usize {
        self.loads.iter().filter(|l| l.holds).count()
    }
}

/// Why the simulation could not run.
#[derive(Debug, thiserror::Error)]
pub enum SettleError {
    #[error("contact candidates: {0}")]
    Sampling(#[from] MeshError),
    #[error("the simulated squeeze: Clarabel {0}")]
    Solver(String),
}

/// One contact candidate: a point of the object surface (object frame) near link `link`.
struct Candidate {
    link: usize,
    point: Point3<f64>,
    normal: Unit<Vector3<f64>>,
}

/// The contact candidates of a stretch of the simulation.
struct Candidates {
    points: Vec<Candidate>,
    /// The largest distance of a candidate from the object's centre, m: turns a step's rotation
    /// into the motion of the object's farthest touched point.
    arm: f64,
}

impl Candidates {
    fn new(points: Vec<Candidate>, centre: &Point3<f64>) -> Candidates {
        let arm = points
            .iter()
            .map(|c| (c.point - centre).norm())
            .fold(0.0, f64::max);
        Candidates { points, arm }
    }
}

/// The simulation of one grasp; see the module documentation.
pub struct Simulation<'a> {
    robot: &'a Robot,
    /// The object's surface samples, from which the candidates are gathered.
    surface: &'a SurfaceSamples,
    /// The candidates at the start: the samples near the links and the evaluation's contacts.
    start: Candidates,
    /// The object's mass (kg), centre (object frame) and inertia (kg·m², object frame).
    mass: f64,
    centre: Point3<f64>,
    inertia: Matrix3<f64>,
    friction: f64,
    /// The servo targets and the base.
    target: Vec<f64>,
    base: Isometry3<f64>,
}

/// The loads that dropped the object so far, shared by the loads running side by side, and
/// how many may drop before the judge's question is answered against the grasp.
struct Drops {
    count: AtomicUsize,
    allowed: usize,
}

impl Drops {
    /// More loads dropped the object than allowed: the rest need not finish.
    fn settled(&self) -> bool {
        self.count.load(Ordering::Relaxed) > self.allowed
    }
}

/// The state of a simulation: the object's pose (planning frame) and the hand's DOFs.
#[derive(Clone)]
struct State {
    object: Isometry3<f64>,
    q: Vec<f64>,
}

impl<'a> Simulation<'a> {
    /// The simulation of the grasp of `robot` at `cfg` on `object` (the normalised mesh,
    /// planning frame) of `mass` (kg) and mass model `model`, with friction `friction`;
    /// `contacts` is the evaluation's contact set, which decides the closing directions as the
    /// check's export does.
    pub fn new(
        robot: &'a Robot,
        object: &'a NormalizedMesh,
        cfg: &Configuration,
        model: &ObjectMass,
        mass: f64,
        friction: f64,
        contacts: &[Contact],
    ) -> Result<Simulation<'a>, SettleError> {
        let surface = object.surface_samples()?;
        let mut candidates = candidates(robot, cfg, surface);
        // Where the links touch, exactly: the samples may fall beside an edge or a fingertip.
        candidates.extend(contacts.iter().map(|c| Candidate {
            link: c.link,
            point: c.point,
            normal: c.normal,
        }));
        let closing = closing_directions(robot, cfg, contacts);
        let target = robot
            .dofs
            .iter()
            .zip(&cfg.q)
            .zip(&closing)
            .map(|((dof, &q), &sign)| {
                // A servo whose effort is below its squeeze torque presses with the effort: the
                // same torque at contact as a target nearer the grasp.
                let effort = robot.joints[dof.joint].effort;
                let reach = if effort.is_finite() && effort > 0.0 {
                    SQUEEZE.min(effort / SERVO_KP)
                } else {
                    SQUEEZE
                };
                (q + sign * reach).clamp(dof.lower, dof.upper)
            })
            .collect();
        let rotation = model.principal_frame.to_rotation_matrix();
        let principal = Matrix3::from_diagonal(&model.principal_inertia) * (mass / model.volume);
        Ok(Simulation {
            robot,
            surface,
            start: Candidates::new(candidates, &model.centre),
            mass,
            centre: model.centre,
            inertia: rotation * principal * rotation.transpose(),
            friction,
            target,
            base: cfg.base,
        })
    }

    /// The squeeze, then each load from where it left the object.
    pub fn run(&self, start: &[f64]) -> Result<Simulated, SettleError> {
        // With none needed no load is cut short: the simulation is whole.
        let whole = self.run_needing(start, 0)?;
        Ok(whole.unwrap_or_else(|| unreachable!("a load stops early only below a need")))
    }

    /// [`run`](Self::run), for a judge that only asks whether the grasp holds in at least
    /// `needed` of the six directions: `None` once that is settled against it (more than
    /// `6 - needed` loads dropped the object), the loads still running stopped where they are.
    /// A grasp that holds in fewer directions than a bar ranks below it whatever else its
    /// evaluation says ([`crate::judge::Judgement::better_than`]), so the refinement's screen
    /// needs no more; a failed load takes [`LOAD_STEPS`]-long walks toward
    /// [`HOLD_THRESHOLD`], a held one mostly a step or two.
    pub fn run_needing(
        &self,
        start: &[f64],
        needed: usize,
    ) -> Result<Option<Simulated>, SettleError> {
        let mut state = State {
            object: Isometry3::identity(),
            q: start.to_vec(),
        };
        let zero = Vector3::zeros();
        let mut gathered = None;
        let mut gathered_at = self.centre;
        for _ in 0..SQUEEZE_STEPS {
            let candidates = gathered.as_ref().unwrap_or(&self.start);
            if self.step(&mut state, &zero, candidates)?.at_rest() {
                break;
            }
            let centre = state.object * self.centre;
            if (centre - gathered_at).norm() > REGATHER {
                gathered = Some(self.gather(&state));
                gathered_at = centre;
            }
        }
        let candidates = gathered.as_ref().unwrap_or(&self.start);
        let shift = (state.object * self.centre - self.centre).norm();
        let directions = gravity_directions();
        // A squeeze after which no link touches the object has lost it: a load would only
        // watch it fall.
        let poses = link_poses(self.robot, &self.hand(&state));
        let loads = if self.active(&state, candidates, &poses).is_empty() {
            directions
                .iter()
                .map(|(name, _)| {
                    Some(SimulatedLoad {
                        gravity: name.to_string(),
                        displacement_m: None,
                        holds: false,
                    })
                })
                .collect()
        } else {
            let drops = Drops {
                count: AtomicUsize::new(0),
                allowed: directions.len().saturating_sub(needed),
            };
            directions
                .par_iter()
                .map(|(name, d)| self.load(&state, candidates, name, d, &drops))
                .collect::<Result<Vec<Option<SimulatedLoad>>, SettleError>>()?
        };
        // A load cut short (`None`) was stopped because too many others had dropped.
        Ok(loads
            .into_iter()
            .collect::<Option<Vec<_>>>()
            .map(|loads| Simulated {
                squeeze_shift_m: shift,
                loads,
            }))
    }

    /// The object's weight along `d` (named `name`), from the squeezed `state`; `None` when
    /// `drops` says the outcome is settled before this load is.
    fn load(
        &self,
        state: &State,
        candidates: &Candidates,
        name: &str,
        d: &Unit<Vector3<f64>>,
        drops: &Drops,
    ) -> Result<Option<SimulatedLoad>, SettleError> {
        let mut loaded = state.clone();
        let gravity = d.into_inner() * GRAVITY;
        let start = state.object * self.centre;
        let mut displacement = 0.0;
        let mut at_rest = false;
        for _ in 0..LOAD_STEPS {
            if drops.settled() {
                return Ok(None);
            }
            let motion = self.step(&mut loaded, &gravity, candidates)?;
            displacement = (loaded.object * self.centre - start).norm();
            at_rest = motion.at_rest();
            if at_rest || displacement > HOLD_THRESHOLD {
                break;
            }
        }
        let holds = at_rest && displacement < HOLD_THRESHOLD;
        if !holds {
            drops.count.fetch_add(1, Ordering::Relaxed);
        }
        Ok(Some(SimulatedLoad {
            gravity: name.to_string(),
            displacement_m: Some(displacement),
            holds,
        }))
    }

    /// One step under gravity `gravity` (m/s², planning frame) on `candidates`: the state moved
    /// by the cone program's minimiser; returns how far it moved.
    fn step(
        &self,
        state: &mut State,
        gravity: &Vector3<f64>,
        candidates: &Candidates,
    ) -> Result<Motion, SettleError> {
        let mut program = Program::default();
        self.limits(&mut program, state);
        self.contacts(&mut program, state, candidates);
        self.objective(&mut program, state, gravity);
        let x = program.solve(6 + self.robot.dofs.len())?;
        Ok(self.apply(state, &x, candidates.arm))
    }

    /// The candidates at `state`: the surface samples near the links, seen from the object
    /// (whose frame the candidates are in).
    fn gather(&self, state: &State) -> Candidates {
        let cfg = Configuration {
            base: state.object.inverse() * self.base,
            q: state.q.clone(),
        };
        Candidates::new(candidates(self.robot, &cfg, self.surface), &self.centre)
    }

    /// The trust box and the joint limits: `x ≤ upper` and `-x ≤ -lower`.
    fn limits(&self, program: &mut Program, state: &State) {
        for col in 0..3 {
            program.bound(col, -MOVE_LIMIT, MOVE_LIMIT);
            program.bound(3 + col, -TURN_LIMIT, TURN_LIMIT);
        }
        for (k, dof) in self.robot.dofs.iter().enumerate() {
            let q = state.q[k];
            let lo = (dof.lower - q).clamp(-JOINT_LIMIT, 0.0);
            let hi = (dof.upper - q).clamp(0.0, JOINT_LIMIT);
            program.bound(6 + k, lo, hi);
        }
        program.cones.push(NonnegativeConeT(program.b.len()));
    }

    /// The hand's configuration at `state`.
    fn hand(&self, state: &State) -> Configuration {
        Configuration {
            base: self.base,
            q: state.q.clone(),
        }
    }

    /// The candidates within [`ACTIVE_GAP`] of their links at `state`, where the links are at
    /// `poses`.
    fn active(
        &self,
        state: &State,
        candidates: &Candidates,
        poses: &[Isometry3<f64>],
    ) -> Vec<Active> {
        let mut active = Vec::new();
        for c in &candidates.points {
            let Some(hull) = &self.robot.links[c.link].hull else {
                continue;
            };
            let w = state.object * c.point;
            let pose = &poses[c.link];
            let local = pose.inverse_transform_point(&w);
            // Most candidates are beyond the active gap at a step; a face plane shows it for
            // the cost of a few dot products, before the hull projection (GJK).
            if hull.separated_by(&[local], ACTIVE_GAP + PLANE_ROUNDING) {
                continue;
            }
            let projection = hull.project_local_point(&local, false);
            let offset = local - projection.point;
            // A candidate inside the hull (the hull's corner passed between candidates) touches
            // it: with no gap below zero, standing still is always feasible, so every step's
            // program has a solution.
            let gap = if projection.is_inside {
                0.0
            } else {
                offset.norm()
            };
            if gap > ACTIVE_GAP {
                continue;
            }
            // The direction the hull pushes the object's point: out of the hull's nearest face.
            let push = match Unit::try_new(pose.rotation * offset, 1e-9) {
                Some(out) if projection.is_inside => -out,
                Some(out) => out,
                None => -(state.object.rotation * c.normal),
            };
            active.push(Active {
                link: c.link,
                point: w,
                gap,
                push,
            });
        }
        active
    }

    /// One friction cone per candidate within [`ACTIVE_GAP`] of its link.
    fn contacts(&self, program: &mut Program, state: &State, candidates: &Candidates) {
        let (poses, jacobians) = link_jacobians(self.robot, &self.hand(state));
        let centre = state.object * self.centre;
        for Active {
            link,
            point: w,
            gap,
            push,
        } in self.active(state, candidates, &poses)
        {
            let (t1, t2) = tangent_basis(&push);
            let motion = RelativeMotion {
                arm: w - centre,
                jacobian: jacobians[link].point_jacobian(&w),
            };
            program.row(&motion, &push, gap);
            program.row(&motion, &(t1 * self.friction), 0.0);
            program.row(&motion, &(t2 * self.friction), 0.0);
            program.cones.push(SecondOrderConeT(3));
        }
    }

    /// The objective `½ xᵀ P x + cᵀ x` (P upper triangular): the object's inertia over a step
    /// and its weight, the servos' springs.
    fn objective(&self, program: &mut Program, state: &State, gravity: &Vector3<f64>) {
        let n = self.robot.dofs.len();
        program.c = vec![0.0; 6 + n];
        let h2 = STEP * STEP;
        for i in 0..3 {
            program.p.push(i, i, self.mass / h2);
            program.c[i] = -self.mass * gravity[i];
        }
        let rotation = state.object.rotation.to_rotation_matrix();
        let inertia = rotation * self.inertia * rotation.transpose();
        // At least the inertia of a 1 mm radius of gyration, so that P stays definite.
        let floor = self.mass * 1e-6;
        for i in 0..3 {
            for j in i..3 {
                let diagonal = if i == j { floor } else { 0.0 };
                program
                    .p
                    .push(3 + i, 3 + j, (inertia[(i, j)] + diagonal) / h2);
            }
        }
        for k in 0..n {
            program.p.push(6 + k, 6 + k, SERVO_KP);
            program.c[6 + k] = SERVO_KP * (state.q[k] - self.target[k]);
        }
    }

    /// Moves `state` by the step `x`; `arm` is the candidates' farthest distance from the
    /// object's centre.
    fn apply(&self, state: &mut State, x: &[f64], arm: f64) -> Motion {
        let centre = state.object * self.centre;
        let dt = Vector3::new(x[0], x[1], x[2]);
        let dr = Vector3::new(x[3], x[4], x[5]);
        let turn = UnitQuaternion::from_scaled_axis(dr);
        state.object = Translation3::from(centre.coords + dt)
            * turn
            * Translation3::from(-centre.coords)
            * state.object;
        let mut largest = 0.0_f64;
        for (k, dof) in self.robot.dofs.iter().enumerate() {
            let q = (state.q[k] + x[6 + k]).clamp(dof.lower, dof.upper);
            largest = largest.max((q - state.q[k]).abs());
            state.q[k] = q;
        }
        Motion {
            object: dt.norm() + dr.norm() * arm,
            joints: largest,
        }
    }
}

/// A candidate within [`ACTIVE_GAP`] of its link: the point (planning frame), its gap (m) and
/// the direction the link's hull pushes it.
struct Active {
    link: usize,
    point: Point3<f64>,
    gap: f64,
    push: Unit<Vector3<f64>>,
}

/// How a contact point's relative motion `u = δt + δr × arm − J δq` depends on the step.
struct RelativeMotion {
    /// The point from the object's centre, m.
    arm: Vector3<f64>,
    /// The hand's point Jacobian there (3 × (6 + DOFs); the base columns unused).
    jacobian: Matrix3xX<f64>,
}

/// One step's cone program in Clarabel's form `min ½ xᵀPx + cᵀx  s.t.  A x + s = b, s ∈ K`.
#[derive(Default)]
struct Program {
    p: Triplets,
    c: Vec<f64>,
    a: Triplets,
    b: Vec<f64>,
    cones: Vec<SupportedConeT<f64>>,
}

impl Program {
    /// `lo ≤ x_col ≤ hi` as two rows of the nonnegative cone.
    fn bound(&mut self, col: usize, lo: f64, hi: f64) {
        self.a.push(self.b.len(), col, 1.0);
        self.b.push(hi);
        self.a.push(self.b.len(), col, -1.0);
        self.b.push(-lo);
    }

    /// The row `s = rhs + eᵀ u(x)` of a cone.
    fn row(&mut self, motion: &RelativeMotion, e: &Vector3<f64>, rhs: f64) {
        let r = self.b.len();
        for i in 0..3 {
            self.a.push(r, i, -e[i]);
        }
        // e · (δr × arm) = δr · (arm × e)
        let turn = motion.arm.cross(e);
        for i in 0..3 {
            self.a.push(r, 3 + i, -turn[i]);
        }
        for k in BASE_DOFS..motion.jacobian.ncols() {
            self.a
                .push(r, 6 + k - BASE_DOFS, e.dot(&motion.jacobian.column(k)));
        }
        self.b.push(rhs);
    }

    fn solve(self, vars: usize) -> Result<Vec<f64>, SettleError> {
        // Tolerances of 1e-6 (Clarabel's default 1e-8): a third of the cost, and as good a
        // prediction on the tuning split (141 of 150 agree with MuJoCo, 140 at 1e-8). No
        // iterative refinement of the KKT solves: at these tolerances the interior point takes
        // the same number of iterations without it (12.2 on the default scene's 324 steps),
        // each step costs 28% less (5.8 -> 4.2 ms), and the verdicts of the 216 calibration
        // grasps are the same (203 agree with MuJoCo either way).
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .tol_gap_abs(1e-6)
            .tol_gap_rel(1e-6)
            .tol_feas(1e-6)
            .iterative_refinement_enable(false)
            .build()
            .map_err(|e| SettleError::Solver(format!("settings: {e:?}")))?;
        let p = self.p.matrix(vars, vars);
        let a = self.a.matrix(self.b.len(), vars);
        let mut solver = DefaultSolver::new(&p, &self.c, &a, &self.b, &self.cones, settings)
            .map_err(|e| SettleError::Solver(format!("setup: {e:?}")))?;
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(solver.solution.x.clone()),
            other => Err(SettleError::Solver(format!("stopped: {other:?}"))),
        }
    }
}

/// How far one step moved the object's farthest touched point (m) and the hand's joints (the
/// largest DOF motion, rad or m).
struct Motion {
    object: f64,
    joints: f64,
}

impl Motion {
    /// Whether the step moved nothing more than [`STOPPED`] allows.
    fn at_rest(&self) -> bool {
        self.object < STOPPED * GRAVITY * STEP * STEP && self.joints < STOPPED_JOINTS
    }
}

/// The contact candidates of the grasp at `cfg`: per link, the surface samples within
/// [`REACH`] of its hull whose face turns toward it (less than 60° from the direction to the
/// link, or inside the hull), the rule of [`super::contacts`], so that the far face of a thin
/// object is no candidate.
fn candidates(robot: &Robot, cfg: &Configuration, surface: &SurfaceSamples) -> Vec<Candidate> {
    let poses = link_poses(robot, cfg);
    let mut found = Vec::new();
    for (link, (l, pose)) in robot.links.iter().zip(&poses).enumerate() {
        let Some(hull) = &l.hull else {
            continue;
        };
        let world: Vec<Point3<f64>> = hull.mesh.vertices.iter().map(|v| pose * v).collect();
        let (lo, hi) = bounds(&world);
        let grow = Vector3::repeat(REACH);
        let (lo, hi) = (lo - grow, hi + grow);
        let inverse = pose.inverse();
        for (p, n) in surface.points.iter().zip(&surface.normals) {
            if (0..3).any(|i| p[i] < lo[i] || p[i] > hi[i]) {
                continue;
            }
            if touch(hull, pose, &inverse, *p, *n, REACH) == Touch::Facing {
                found.push(Candidate {
                    link,
                    point: *p,
                    normal: *n,
                });
            }
        }
    }
    found
}

#[derive(Default)]
struct Triplets {
    rows: Vec<usize>,
    cols: Vec<usize>,
    values: Vec<f64>,
}

impl Triplets {
    fn push(&mut self, row: usize, col: usize, value: f64) {
        if value != 0.0 {
            self.rows.push(row);
            self.cols.push(col);
            self.values.push(value);
        }
    }

    fn matrix(&self, rows: usize, cols: usize) -> CscMatrix<f64> {
        CscMatrix::new_from_triplets(
            rows,
            cols,
            self.rows.clone(),
            self.cols.clone(),
            self.values.clone(),
        )
    }
}
