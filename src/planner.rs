//! The grasp planner: the NLP of Eq. 9 assembled from the kernel-integral quality, the collision
//! barriers and the kinematics, solved by the line-search SQP of Algorithm 2 with alpha
//! continuation. One [`Iterate`] is reported per accepted step.
//!
//! Internally the quality is normalised, `G_hat = G / (pi alpha A_hand)`: `pi alpha` is the
//! kernel integral over a plane touching a sample, `A_hand` the hand's hull area, so `G_hat` is
//! about "the support-weighted fraction of the hand in contact" and stays of the same size as
//! alpha shrinks. The merit is `phi = w (L_o + L_r) - Q_hat + rho sum_d max(0, Q_hat - G_hat_d)`
//! (Eq. 15) with the barrier weight `w` of the scene.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use nalgebra::{DMatrix, DVector, Isometry3};

use crate::barrier::{hull_vertex_barrier, BarrierValue, LinkPair, ObjectBarrier, SelfCollision};
use crate::kernel::{BruteForce, KernelEvaluator, KernelMoments, SourceLink};
use crate::kinematics::{link_jacobians, Configuration, LinkJacobian, BASE_DOFS};
use crate::mesh::poisson_disk;
use crate::quality;
use crate::scene::{DirectionSet, Scene};
use crate::setup::Setup;
use crate::sqp::{
    damped_bfgs_update, make_positive_definite, merit, merit_slope, update_rho, violation, Step,
    Subproblem,
};
use crate::wrench::{support_table, SupportTable, WrenchDirections};

const STAGE_FAILURE: &str =
    "an accepted configuration was not collision-free after an alpha change (a bug: please report)";

/// How a plan ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// The step or the merit decrease vanished at the last alpha of the continuation.
    Converged,
    MaxIterations,
    /// Stopped by the caller (Ctrl-C) at the end of an iteration.
    Interrupted,
    /// The QP subproblem could not be solved; the message says why.
    Failed(String),
}

impl Status {
    pub fn name(&self) -> &'static str {
        match self {
            Status::Converged => "converged",
            Status::MaxIterations => "max_iterations",
            Status::Interrupted => "interrupted",
            Status::Failed(_) => "failed",
        }
    }
}

/// One accepted SQP iterate, as reported to observers (the viewer).
#[derive(Clone, Debug)]
pub struct Iterate {
    pub iteration: usize,
    /// Kernel width of this iterate's stage, m^2.
    pub alpha: f64,
    pub configuration: Configuration,
    /// World pose of every link.
    pub link_poses: Vec<Isometry3<f64>>,
    /// `Q_inf = min_d G_d` in the paper's units, and the binding direction.
    pub q_inf: f64,
    pub binding_direction: usize,
    pub merit: f64,
    /// Step length factor accepted by the line search.
    pub step: f64,
    pub rho: f64,
    pub barrier_object: f64,
    pub barrier_self: f64,
    /// Smallest distance between an object sample and a link hull, m.
    pub min_distance: f64,
    /// Kernel-integral contact strength `c(x)` of every object sample, m^2.
    pub contact_strength: Vec<f64>,
    /// The separating planes between link pairs.
    pub planes: Vec<LinkPair>,
    /// Notable events of this iteration (line-search trouble, stage changes), for the log.
    pub notes: Vec<String>,
}

impl Iterate {
    /// One line: iteration, Q_inf, merit, step, alpha and the smallest distance.
    pub fn summary(&self) -> String {
        format!(
            "iteration {:>5}: Q_inf {:.4e}, merit {:+.6e}, step {:.3}, alpha {:.2e} m^2, min distance {:.3} mm",
            self.iteration,
            self.q_inf,
            self.merit,
            self.step,
            self.alpha,
            self.min_distance.min(1.0) * 1e3
        )
    }
}

/// The outcome of a plan.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub status: Status,
    pub iterations: usize,
    pub initial: Configuration,
    pub configuration: Configuration,
    /// `Q_inf` at the start and at the end, both with the scene's alpha, paper units.
    pub q_inf_initial: f64,
    pub q_inf_final: f64,
    /// `Q_inf` at the end with the last alpha of the continuation.
    pub q_inf_final_alpha: f64,
    pub alpha_final: f64,
    pub min_distance: f64,
    pub total_time: Duration,
    pub kernel_time: Duration,
}

/// Everything at one configuration that the SQP needs.
struct Evaluation {
    poses: Vec<Isometry3<f64>>,
    jacobians: Vec<LinkJacobian>,
    /// Normalised `G_hat_d`.
    g: Vec<f64>,
    moments: KernelMoments,
    object: BarrierValue,
    self_collision: BarrierValue,
}

impl Evaluation {
    fn barrier(&self, weight: f64) -> f64 {
        weight * (self.object.value + self.self_collision.value)
    }

    fn barrier_gradient(&self, weight: f64) -> Vec<f64> {
        self.object
            .gradient
            .iter()
            .zip(&self.self_collision.gradient)
            .map(|(a, b)| weight * (a + b))
            .collect()
    }
}

/// The assembled problem.
pub struct Planner<'a> {
    setup: &'a Setup,
    support: SupportTable,
    object_barrier: ObjectBarrier,
    self_collision: SelfCollision,
    /// Indices of links with samples, and their area per sample.
    sampled_links: Vec<(usize, f64)>,
    hand_area: f64,
    kernel_time: Duration,
}

impl<'a> Planner<'a> {
    pub fn new(setup: &'a Setup) -> Result<Planner<'a>, String> {
        let scene = &setup.scene;
        let directions = match scene.wrench.directions {
            DirectionSet::Sphere => WrenchDirections::sphere(scene.wrench.count),
            DirectionSet::Force98 => WrenchDirections::force98(),
        };
        let samples = &setup.object_samples;
        let support = support_table(
            &directions,
            &samples.points,
            &samples.normals,
            scene.wrench.friction,
            scene.wrench.torque_length,
        );
        // The barrier gets its own, denser samples (spacing max(d0, r / 2)): between two of
        // them a surface of curvature radius R bulges by about spacing^2 / (2 R), far less than
        // d0 for any part a hand can hold, so the barrier sees the surface the exact check tests.
        let spacing = scene.object_d0().max(scene.sampling.radius / 2.0);
        let barrier_points = poisson_disk(&setup.object.mesh, spacing, scene.seed)
            .map_err(|e| format!("object barrier samples: {e}"))?;
        let object_barrier = ObjectBarrier::new(&barrier_points.points, scene.object_d0(), 1.0);
        let (poses, _) = link_jacobians(&setup.robot, &setup.initial);
        let self_collision = SelfCollision::new(&setup.robot, &poses, scene.barrier.self_d0, 1.0)
            .map_err(|e| {
            format!(
                "scene {}: the initial pose is in self-collision: {e}; change \
                     `robot.joints`",
                scene.path.display()
            )
        })?;
        let sampled_links: Vec<(usize, f64)> = setup
            .hand_samples
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.as_ref().map(|s| (i, s.area_per_sample())))
            .collect();
        let hand_area = setup
            .hand_samples
            .iter()
            .flatten()
            .map(|s| s.surface_area)
            .sum();
        Ok(Planner {
            setup,
            support,
            object_barrier,
            self_collision,
            sampled_links,
            hand_area,
            kernel_time: Duration::ZERO,
        })
    }

    fn scale(&self, alpha: f64) -> f64 {
        std::f64::consts::PI * alpha * self.hand_area
    }

    /// The kernel moments of the hand at `poses`.
    fn moments(&mut self, poses: &[Isometry3<f64>], alpha: f64) -> KernelMoments {
        let clock = Instant::now();
        let world = quality::world_samples(&self.setup.hand_samples, poses);
        let sources: Vec<SourceLink> = self
            .sampled_links
            .iter()
            .map(|&(link, _)| SourceLink {
                link,
                points: world[link].as_deref().unwrap_or(&[]),
            })
            .collect();
        let m = BruteForce::new(&self.setup.object_samples.points, alpha).moments(&sources);
        self.kernel_time += clock.elapsed();
        m
    }

    /// Evaluates everything at `cfg`; `None` when the configuration is not collision-free
    /// (a barrier is infinite or the exact mesh check finds an intersection).
    fn evaluate(&mut self, cfg: &Configuration, alpha: f64) -> Option<Evaluation> {
        let robot = &self.setup.robot;
        let (poses, jacobians) = link_jacobians(robot, cfg);
        let samples = self.object_barrier.evaluate(robot, &poses, &jacobians);
        if samples.infeasible {
            return None;
        }
        let vertices = hull_vertex_barrier(
            &self.setup.object_shape,
            robot,
            &poses,
            &jacobians,
            self.setup.scene.object_d0(),
            1.0,
        );
        if vertices.infeasible {
            return None;
        }
        let object = samples.plus(&vertices);
        let self_collision = self.self_collision.evaluate(robot, &poses, &jacobians);
        if self_collision.infeasible {
            return None;
        }
        let intersects = self
            .setup
            .object_shape
            .hand_clearance(robot, &poses)
            .iter()
            .flatten()
            .any(|c| c.intersects);
        if intersects {
            return None;
        }
        let moments = self.moments(&poses, alpha);
        let weights: Vec<f64> = self.sampled_links.iter().map(|&(_, w)| w).collect();
        let c = moments.kernel_integral(&weights);
        let scale = self.scale(alpha);
        let g = quality::values(
            &self.support,
            self.setup.object_samples.area_per_sample(),
            &c,
        )
        .into_iter()
        .map(|v| v / scale)
        .collect();
        Some(Evaluation {
            poses,
            jacobians,
            g,
            moments,
            object,
            self_collision,
        })
    }

    /// `dG_hat/dtheta` at an evaluation.
    fn g_jacobian(&self, e: &Evaluation, alpha: f64) -> DMatrix<f64> {
        let weights: Vec<f64> = self.sampled_links.iter().map(|&(_, w)| w).collect();
        let q = quality::evaluate(
            &self.support,
            self.setup.object_samples.area_per_sample(),
            &e.moments,
            &weights,
            &e.jacobians,
            alpha,
        );
        q.jacobian / self.scale(alpha)
    }

    /// Bounds of the step: the trust box, narrowed by the joint limits.
    fn step_bounds(&self, cfg: &Configuration) -> (Vec<f64>, Vec<f64>) {
        let s = &self.setup.scene.solver;
        let n = cfg.dimension();
        let mut lower = vec![0.0; n];
        let mut upper = vec![0.0; n];
        for i in 0..n {
            let box_ = match i {
                0..3 => s.max_step_translation,
                3..6 => s.max_step_rotation,
                _ => s.max_step_joint,
            };
            lower[i] = -box_;
            upper[i] = box_;
        }
        for (k, dof) in self.setup.robot.dofs.iter().enumerate() {
            let i = BASE_DOFS + k;
            let q = cfg.q[k];
            lower[i] = lower[i].max(dof.lower - q).min(0.0);
            upper[i] = upper[i].min(dof.upper - q).max(0.0);
        }
        (lower, upper)
    }

    /// The typical step of each variable, which scales the initial Hessian.
    fn step_scales(&self, n: usize) -> DVector<f64> {
        let s = &self.setup.scene.solver;
        DVector::from_fn(n, |i, _| match i {
            0..3 => s.max_step_translation,
            3..6 => s.max_step_rotation,
            _ => s.max_step_joint,
        })
    }

    /// Runs Algorithm 2 from the scene's initial configuration. `stop` is checked at the end of
    /// every iteration; `observer` sees every accepted iterate.
    pub fn run(&mut self, stop: &AtomicBool, observer: &mut dyn FnMut(&Iterate)) -> Outcome {
        let clock = Instant::now();
        let scene: &Scene = &self.setup.scene;
        let solver = scene.solver.clone();
        let kernel = scene.kernel.clone();
        let weight = scene.barrier.weight;
        let mut alpha = kernel.alpha;
        let alpha_min = scene.alpha_min();
        let initial = self.setup.initial.clone();
        let mut cfg = initial.clone();
        let n = cfg.dimension();
        let scales = self.step_scales(n);
        // The initial Hessian: curvature such that a unit-gradient step is about the trust box.
        let fresh_hessian = || DMatrix::from_diagonal(&scales.map(|s| 1e-2 / (s * s)));
        let mut bfgs = fresh_hessian();

        let Some(mut current) = self.evaluate(&cfg, alpha) else {
            return self.outcome(
                Status::Failed("the initial pose is not collision-free".into()),
                0,
                initial.clone(),
                cfg,
                alpha,
                clock,
                0.0,
            );
        };
        let q_inf_initial = min(&current.g).0 * self.scale(alpha);
        let mut q = min(&current.g).0;
        let mut rho = 1.0;
        let mut status = Status::MaxIterations;
        let mut iteration = 0;
        let mut stage_iterations = 0;
        let mut failures = 0;
        let mut g_jac = self.g_jacobian(&current, alpha);
        // Notable events since the last reported iterate; they go out with the next one.
        let mut notes = Vec::new();
        // Set when the continuation moves on to the next alpha (at the top of the loop).
        let mut next_stage = false;
        while iteration < solver.max_iterations {
            if std::mem::take(&mut next_stage) {
                let Some(stage) = self.next_stage(&cfg, alpha, alpha_min, &mut notes, &kernel)
                else {
                    status = Status::Failed(STAGE_FAILURE.into());
                    break;
                };
                (alpha, current, q, g_jac) = stage;
                bfgs = fresh_hessian();
                stage_iterations = 0;
                failures = 0;
            }
            let barrier_gradient = current.barrier_gradient(weight);
            let barrier_hessian =
                (&current.object.hessian + &current.self_collision.hessian) * weight;
            let hessian = make_positive_definite(
                &(&bfgs + barrier_hessian),
                solver.max_hessian_condition,
                1e-12,
            );
            let (lower, upper) = self.step_bounds(&cfg);
            let sub = Subproblem {
                hessian: &hessian,
                barrier_gradient: &barrier_gradient,
                g: &current.g,
                g_jacobian: &g_jac,
                q,
                lower: &lower,
                upper: &upper,
            };
            let step = match sub.solve() {
                Ok(s) => s,
                Err(e) => {
                    status = Status::Failed(e);
                    break;
                }
            };
            let viol = violation(q, &current.g);
            rho = update_rho(rho, &barrier_gradient, &step, viol, solver.merit_gamma);
            let phi = merit(current.barrier(weight), q, &current.g, rho);
            let slope = merit_slope(&barrier_gradient, &step, viol, rho);
            let step_size = step
                .theta
                .iter()
                .zip(scales.iter())
                .map(|(d, s)| (d / s).abs())
                .fold(0.0, f64::max);

            let converged_here = step_size < solver.tolerance || slope > -1e-14 * (1.0 + phi.abs());
            let accepted = if converged_here {
                None
            } else {
                self.line_search(&cfg, &step, q, phi, slope, rho, alpha, weight)
            };
            let Some((t, next_cfg, next)) = accepted else {
                if stop.load(Ordering::Relaxed) {
                    status = Status::Interrupted;
                    break;
                }
                // No descent at this alpha: next stage of the continuation, or done.
                failures += 1;
                if alpha > alpha_min && (converged_here || failures >= 2) {
                    next_stage = true;
                    continue;
                }
                if converged_here || failures >= 2 {
                    status = Status::Converged;
                    break;
                }
                notes.push("line search failed: Hessian reset".into());
                bfgs = fresh_hessian();
                continue;
            };
            failures = 0;
            iteration += 1;
            stage_iterations += 1;

            // BFGS on the quality part of the Lagrangian, -sum_d lambda_d G_hat_d.
            let next_jac = self.g_jacobian(&next, alpha);
            let lagrangian_gradient = |jac: &DMatrix<f64>| {
                -(jac.transpose() * DVector::from_column_slice(&step.multipliers))
            };
            let s = DVector::from_column_slice(&step.theta) * t;
            let y = lagrangian_gradient(&next_jac) - lagrangian_gradient(&g_jac);
            damped_bfgs_update(&mut bfgs, &s, &y);

            cfg = next_cfg;
            current = next;
            g_jac = next_jac;
            q += t * step.slack;
            // Algorithm 2, line 15: re-fit the separating planes, then refresh their barrier.
            self.self_collision
                .update_planes(&self.setup.robot, &current.poses);
            current.self_collision =
                self.self_collision
                    .evaluate(&self.setup.robot, &current.poses, &current.jacobians);

            let (q_hat, binding) = min(&current.g);
            let scale = self.scale(alpha);
            let weights: Vec<f64> = self.sampled_links.iter().map(|&(_, w)| w).collect();
            observer(&Iterate {
                iteration,
                alpha,
                configuration: cfg.clone(),
                link_poses: current.poses.clone(),
                q_inf: q_hat * scale,
                binding_direction: binding,
                merit: merit(current.barrier(weight), q, &current.g, rho),
                step: t,
                rho,
                barrier_object: weight * current.object.value,
                barrier_self: weight * current.self_collision.value,
                min_distance: current.object.min_distance,
                contact_strength: current.moments.kernel_integral(&weights),
                planes: self.self_collision.pairs.clone(),
                notes: std::mem::take(&mut notes),
            });

            if stop.load(Ordering::Relaxed) {
                status = Status::Interrupted;
                break;
            }
            next_stage = alpha > alpha_min && stage_iterations >= kernel.alpha_stage_iterations;
        }
        let min_distance = current.object.min_distance;
        let mut outcome =
            self.outcome(status, iteration, initial, cfg, alpha, clock, q_inf_initial);
        outcome.min_distance = min_distance;
        outcome
    }

    /// Armijo backtracking on the merit; rejects every trial that is not collision-free.
    #[allow(clippy::too_many_arguments)]
    fn line_search(
        &mut self,
        cfg: &Configuration,
        step: &Step,
        q: f64,
        phi: f64,
        slope: f64,
        rho: f64,
        alpha: f64,
        weight: f64,
    ) -> Option<(f64, Configuration, Evaluation)> {
        let solver = self.setup.scene.solver.clone();
        let mut t = 1.0;
        while t > 1e-10 {
            let delta: Vec<f64> = step.theta.iter().map(|d| d * t).collect();
            let trial = cfg.step(&delta);
            if let Some(e) = self.evaluate(&trial, alpha) {
                let phi_t = merit(e.barrier(weight), q + t * step.slack, &e.g, rho);
                if phi_t <= phi + solver.armijo * t * slope {
                    return Some((t, trial, e));
                }
            }
            t *= solver.backtrack;
        }
        None
    }

    /// Shrinks alpha by the continuation factor and re-evaluates at the same configuration.
    fn next_stage(
        &mut self,
        cfg: &Configuration,
        alpha: f64,
        alpha_min: f64,
        notes: &mut Vec<String>,
        kernel: &crate::scene::Kernel,
    ) -> Option<(f64, Evaluation, f64, DMatrix<f64>)> {
        let next = (alpha * kernel.alpha_shrink).max(alpha_min);
        notes.push(format!("alpha {alpha:.3e} -> {next:.3e} m^2"));
        // Feasibility does not depend on alpha, so this fails only on a broken invariant.
        let e = self.evaluate(cfg, next)?;
        let q = min(&e.g).0;
        let jac = self.g_jacobian(&e, next);
        Some((next, e, q, jac))
    }

    #[allow(clippy::too_many_arguments)]
    fn outcome(
        &mut self,
        status: Status,
        iterations: usize,
        initial: Configuration,
        cfg: Configuration,
        alpha: f64,
        clock: Instant,
        q_inf_initial: f64,
    ) -> Outcome {
        let scene_alpha = self.setup.scene.kernel.alpha;
        let at = |me: &mut Self, a: f64| {
            me.evaluate(&cfg, a)
                .map_or(0.0, |e| min(&e.g).0 * me.scale(a))
        };
        let q_inf_final = at(self, scene_alpha);
        let q_inf_final_alpha = at(self, alpha);
        Outcome {
            status,
            iterations,
            initial,
            configuration: cfg,
            q_inf_initial,
            q_inf_final,
            q_inf_final_alpha,
            alpha_final: alpha,
            min_distance: f64::INFINITY,
            total_time: clock.elapsed(),
            kernel_time: self.kernel_time,
        }
    }
}

/// The smallest value and its index.
fn min(values: &[f64]) -> (f64, usize) {
    values.iter().enumerate().fold(
        (f64::INFINITY, 0),
        |best, (i, &v)| if v < best.0 { (v, i) } else { best },
    )
}
