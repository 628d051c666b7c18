//! Everything a run needs, prepared once from a scene: the robot with its link hulls and
//! samples, the normalised object with its samples (for the objective and, denser, for the
//! barrier), the wrench directions and their support table, the initial configuration, and the
//! planner's parameters. The planner reads only what is prepared here.

use std::time::{Duration, Instant};

use nalgebra::Point3;

use crate::ipcc::barrier::SelfCollision;
use crate::ipcc::continuation::Schedule;
use crate::ipcc::problem::BarrierSettings;
use crate::ipcc::sqp::{SqpSettings, TrustBox};
use crate::ipcc::wrench::{support_table, SupportTable, WrenchDirections};
use crate::judge::GraspMetrics;
use crate::model::collision::ObjectShape;
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::mesh::{
    self, expected_samples, MeshError, NormalizedMesh, SurfaceSamples, TriMesh,
};
use crate::model::robot::allowed::{self, AllowReason};
use crate::model::robot::pairs::{meeting_pairs, MEETING_MARGIN};
use crate::model::robot::{Robot, RobotError};
use crate::model::scene::{DirectionSet, KernelMethod, Placement, Scene, SceneError};
use crate::plan::closing::ClosingSettings;
use crate::plan::memory::{MemoryBudget, MemoryError, SampleCounts};
use crate::plan::placement::{place_automatically, PlacementError, AUTO_GAP};
use crate::plan::planner::{PlanParams, Stall};

/// A scene with its files loaded and its surfaces sampled.
pub struct Setup {
    pub scene: Scene,
    pub robot: Robot,
    /// Per link (indexed like `robot.links`), the hull's Poisson-disk samples in the link frame.
    pub hand_samples: Vec<Option<SurfaceSamples>>,
    /// The object mesh in the planning frame (centred, scaled to `object.size`, outward).
    pub object: NormalizedMesh,
    /// Poisson-disk samples of the object surface in the planning frame.
    pub object_samples: SurfaceSamples,
    /// The object barrier's own, denser samples (spacing `max(d0, r / 2)`), planning frame.
    pub barrier_points: Vec<Point3<f64>>,
    /// The wrench directions `w_o^d` (Eq. 1).
    pub directions: WrenchDirections,
    /// `g_d(x)` of every direction at every object sample (Eq. 5).
    pub support: SupportTable,
    pub initial: Configuration,
    /// The planner's parameters, from the scene.
    pub params: PlanParams,
    /// The object mesh prepared for the independent collision check.
    pub object_shape: ObjectShape,
    /// The smallest distance (m) between the object mesh and a link hull at the initial pose,
    /// and that link's index.
    pub initial_clearance: (f64, usize),
    /// The link pairs that can come within [`MEETING_MARGIN`] of each other over the joints'
    /// ranges ([`meeting_pairs`]): the pairs the closings' exact checks test (scouts, closing
    /// stage, refinement, annealing). A branch and bound over the joint ranges, so found once
    /// per scene rather than by each of them.
    pub meeting_pairs: Vec<(usize, usize)>,
    /// The pairs that get a separating plane: those that can meet within
    /// [`SelfCollision::reach`] of the self-collision barrier's `d0`.
    pub plane_pairs: Vec<(usize, usize)>,
    pub timing: SetupTiming,
}

/// Wall-clock time of each loading step.
#[derive(Clone, Copy, Debug, Default)]
pub struct SetupTiming {
    pub robot_load: Duration,
    pub robot_sampling: Duration,
    pub object_load: Duration,
    pub object_sampling: Duration,
}

#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error(transparent)]
    Robot(#[from] RobotError),
    #[error("object mesh (scene field `object.mesh`): {0}")]
    Object(#[from] MeshError),
    #[error(
        "scene {scene}: `kernel.method = \"brute\"` sums every pair: about {pairs:.2e} per \
         evaluation ({object:.0} object samples x {hand:.0} hand samples), hours per iteration; \
         use `kernel.method = \"auto\"` or raise `sampling.radius`"
    )]
    BrutePairs {
        scene: String,
        pairs: f64,
        object: f64,
        hand: f64,
    },
    #[error("scene {scene}: {source}")]
    Placement {
        scene: String,
        #[source]
        source: PlacementError,
    },
    #[error("scene {scene}: {source}")]
    Memory {
        scene: String,
        #[source]
        source: MemoryError,
    },
    #[error("scene {scene}: the initial pose is in collision: {links}; move the hand away from the object (`robot.base_translation`) or open it (`robot.joints`)")]
    InitialCollision { scene: String, links: String },
}

impl Setup {
    /// Loads the scene's robot and object and samples both at the scene's radius and seed,
    /// within the default memory budget.
    pub fn load(scene: Scene) -> Result<Setup, SetupError> {
        Setup::load_within(scene, MemoryBudget::default())
    }

    /// [`Setup::load`] within `budget`: the files and the samples, support table and kernel
    /// moments they will make are estimated before they are read or allocated.
    pub fn load_within(scene: Scene, budget: MemoryBudget) -> Result<Setup, SetupError> {
        let over = |source| SetupError::Memory {
            scene: scene.path.display().to_string(),
            source,
        };
        budget
            .check_file(&scene.robot.urdf, "robot.urdf")
            .and_then(|()| budget.check_file(&scene.object.mesh, "object.mesh"))
            .map_err(over)?;
        let mut timing = SetupTiming::default();
        let clock = Instant::now();
        let mut robot = Robot::load(&scene.robot.urdf)?;
        allow_scene_pairs(&scene, &mut robot)?;
        timing.robot_load = clock.elapsed();

        let mut initial = initial_configuration(&scene, &robot)?;

        // The hand's samples, the object's and the link pairs that can meet depend on nothing
        // of each other, so they are made side by side; each is deterministic on its own, so
        // the setup is the same whatever the interleaving. A failure of the hand's sampling is
        // reported before the object's, as when they ran one after the other.
        let ((hand_samples, object), [meeting, plane_pairs]) = rayon::join(
            || {
                rayon::join(
                    || {
                        let clock = Instant::now();
                        let samples = robot.sample_hulls(scene.sampling.radius, scene.seed);
                        (samples, clock.elapsed())
                    },
                    || load_object(&scene, &robot, budget),
                )
            },
            || link_pairs(&scene, &robot),
        );
        let (hand_samples, robot_sampling) = hand_samples;
        let hand_samples = hand_samples?;
        let SampledObject {
            object,
            shape: object_shape,
            samples: object_samples,
            barrier_points,
            load: object_load,
            sampling: object_sampling,
        } = object?;
        timing.robot_sampling = robot_sampling;
        timing.object_load = object_load;
        timing.object_sampling = object_sampling;
        let directions = match scene.wrench.directions {
            DirectionSet::Sphere => WrenchDirections::sphere(scene.wrench.count),
            DirectionSet::Force98 => WrenchDirections::force98(),
        };
        let support = support_table(
            &directions,
            &object_samples.points,
            &object_samples.normals,
            scene.wrench.friction,
            scene.wrench.torque_length,
        );
        if scene.robot.placement == Placement::Auto {
            let size = scene.object.size;
            initial =
                place_automatically(&robot, &initial.q, &object, &object_shape, size, AUTO_GAP)
                    .map_err(|source| SetupError::Placement {
                        scene: scene.path.display().to_string(),
                        source,
                    })?;
        }
        let initial_clearance = initial_clearance(&scene, &robot, &object_shape, &initial)?;
        Ok(Setup {
            params: plan_params(&scene),
            scene,
            robot,
            hand_samples,
            object,
            object_samples,
            barrier_points,
            directions,
            support,
            initial,
            object_shape,
            initial_clearance,
            meeting_pairs: meeting,
            plane_pairs,
            timing,
        })
    }

    /// The collision and contact figures of the grasp at `cfg` ([`GraspMetrics::measure`]
    /// against this scene's object and samples); links within `tolerance` (m) touch.
    pub fn grasp_metrics(&self, cfg: &Configuration, tolerance: f64) -> GraspMetrics {
        GraspMetrics::measure(
            &self.robot,
            &self.object_shape,
            &self.object_samples.points,
            cfg,
            tolerance,
        )
    }

    /// Total number of hand samples over all links.
    pub fn hand_sample_count(&self) -> usize {
        self.hand_samples
            .iter()
            .flatten()
            .map(SurfaceSamples::len)
            .sum()
    }
}

/// The link pairs that can meet within [`MEETING_MARGIN`] (the closings' exact checks) and
/// within the self-collision barrier's reach (the separating planes).
fn link_pairs(scene: &Scene, robot: &Robot) -> [Vec<(usize, usize)>; 2] {
    let meeting = meeting_pairs(robot, MEETING_MARGIN);
    let reach = SelfCollision::reach(scene.barrier.self_d0);
    let plane_pairs = if reach == MEETING_MARGIN {
        meeting.clone()
    } else {
        meeting_pairs(robot, reach)
    };
    [meeting, plane_pairs]
}

/// The object mesh in the planning frame, its shape for the exact checks and its two sample
/// sets, with the time the loading and the sampling took.
struct SampledObject {
    object: NormalizedMesh,
    shape: ObjectShape,
    samples: SurfaceSamples,
    barrier_points: Vec<Point3<f64>>,
    load: Duration,
    sampling: Duration,
}

/// Loads and normalizes the scene's object, checks the samples the plan will make against
/// `budget` (before any is allocated), then samples the object at the scene's radius and, more
/// densely, for the barrier (the two side by side), and builds its shape.
fn load_object(
    scene: &Scene,
    robot: &Robot,
    budget: MemoryBudget,
) -> Result<SampledObject, SetupError> {
    let clock = Instant::now();
    let mesh_path = scene.object.mesh.display().to_string();
    let object = mesh::normalize(&TriMesh::load(&scene.object.mesh)?, scene.object.size)
        .map_err(|e| e.with_origin(&mesh_path))?;
    let load = clock.elapsed();
    check_sample_budgets(scene, robot, &object, budget)?;

    let clock = Instant::now();
    // The barrier's samples are denser: between two of them a surface of curvature radius R
    // bulges by about spacing^2 / (2 R), far less than d0 for any part a hand can hold, so the
    // barrier sees the surface the exact check tests.
    let spacing = barrier_spacing(scene);
    let (samples, barrier) = rayon::join(
        || mesh::poisson_disk(&object.mesh, scene.sampling.radius, scene.seed),
        || mesh::poisson_disk(&object.mesh, spacing, scene.seed),
    );
    let samples = samples.map_err(|e| e.with_origin(&mesh_path))?;
    let barrier_points = barrier
        .map_err(|e| e.with_origin(format!("{mesh_path} (barrier samples)")))?
        .points;
    let sampling = clock.elapsed();
    let shape = ObjectShape::new(&object.mesh)
        .map_err(|e| SetupError::Object(e.with_origin(&mesh_path)))?;
    Ok(SampledObject {
        object,
        shape,
        samples,
        barrier_points,
        load,
        sampling,
    })
}

/// The smallest distance between the object mesh and a link hull at the initial pose, and that
/// link; an error naming every link that already penetrates the object.
fn initial_clearance(
    scene: &Scene,
    robot: &Robot,
    object: &ObjectShape,
    initial: &Configuration,
) -> Result<(f64, usize), SetupError> {
    let clearance = object.hand_clearance(robot, &link_poses(robot, initial));
    let colliding: Vec<String> = robot
        .links
        .iter()
        .zip(&clearance)
        .filter_map(|(link, c)| {
            c.filter(|c| c.intersects).map(|c| {
                format!(
                    "link `{}` penetrates the object by {:.1} mm",
                    link.name,
                    c.penetration * 1e3
                )
            })
        })
        .collect();
    if !colliding.is_empty() {
        return Err(SetupError::InitialCollision {
            scene: scene.path.display().to_string(),
            links: colliding.join(", "),
        });
    }
    Ok(clearance
        .iter()
        .enumerate()
        .filter_map(|(i, c)| c.map(|c| (c.distance, i)))
        .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a }))
}

/// The planner's parameters from the scene's fields.
pub fn plan_params(scene: &Scene) -> PlanParams {
    let s = &scene.solver;
    PlanParams {
        continuation: Schedule {
            alpha: scene.kernel.alpha,
            alpha_min: scene.alpha_min(),
            shrink: scene.kernel.alpha_shrink,
            stage_iterations: scene.kernel.alpha_stage_iterations,
        },
        barrier: BarrierSettings {
            object_d0: scene.object_d0(),
            self_d0: scene.barrier.self_d0,
            weight: scene.barrier.weight,
        },
        sqp: SqpSettings {
            armijo: s.armijo,
            backtrack: s.backtrack,
            merit_gamma: s.merit_gamma,
            tolerance: s.tolerance,
            max_hessian_condition: s.max_hessian_condition,
            trust: TrustBox {
                translation: s.max_step_translation,
                rotation: s.max_step_rotation,
                joint: s.max_step_joint,
            },
        },
        max_iterations: s.max_iterations,
        friction: scene.wrench.friction,
        torque_length: scene.wrench.torque_length,
        stall: (s.stall_window > 0).then_some(Stall {
            window: s.stall_window,
            tolerance: s.stall_tolerance,
        }),
        closing: scene
            .closing
            .enabled
            .then(|| ClosingSettings::of(&scene.closing)),
        stop_early: scene.closing.stop_early,
    }
}

/// Adds the scene's allowed-collision pairs to the robot's: those of `robot.srdf` and of
/// `robot.allow_collision`, whose link names must be the URDF's.
fn allow_scene_pairs(scene: &Scene, robot: &mut Robot) -> Result<(), SetupError> {
    if let Some(srdf) = &scene.robot.srdf {
        for (p, q) in allowed::read_srdf(robot, srdf)? {
            robot.allow(p, q, AllowReason::Srdf);
        }
    }
    for (i, [a, b]) in scene.robot.allow_collision.iter().enumerate() {
        let field = format!("robot.allow_collision[{i}]");
        let index = |name: &str| {
            robot.link_index(name).ok_or_else(|| {
                let names: Vec<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
                scene.field_error(
                    field.as_str(),
                    format!(
                        "names `{name}`, which is no link of the URDF; its links are: {}",
                        names.join(", ")
                    ),
                )
            })
        };
        let (p, q) = (index(a)?, index(b)?);
        if p == q {
            return Err(scene
                .field_error(
                    field,
                    format!("names `{a}` twice: give two different links"),
                )
                .into());
        }
        robot.allow(p, q, AllowReason::Scene);
    }
    Ok(())
}

/// The most pairs brute force may sum per evaluation: at the 1.4e8 pairs per second it reaches
/// here, a minute an iteration.
pub const BRUTE_MAX_PAIRS: f64 = 1e10;

/// The spacing of the object barrier's samples, m: `max(d0, r / 2)`.
fn barrier_spacing(scene: &Scene) -> f64 {
    scene.object_d0().max(scene.sampling.radius / 2.0)
}

/// Checks the samples, support table and kernel moments the scene will make against
/// `budget`, and the pairs brute force would sum against [`BRUTE_MAX_PAIRS`], from the
/// expected sample counts, before any is allocated.
fn check_sample_budgets(
    scene: &Scene,
    robot: &Robot,
    object: &NormalizedMesh,
    budget: MemoryBudget,
) -> Result<(), SetupError> {
    let r = scene.sampling.radius;
    let area = object.mesh.area();
    let hulls: Vec<f64> = robot
        .links
        .iter()
        .filter_map(|l| l.hull.as_ref().map(|h| h.mesh.area()))
        .collect();
    let counts = SampleCounts {
        object: expected_samples(area, r),
        barrier: expected_samples(area, barrier_spacing(scene)),
        hand: hulls.iter().map(|&a| expected_samples(a, r)).sum(),
        links: hulls.len(),
    };
    let directions = scene.wrench.count;
    let (samples, support, moments) = counts.bytes(directions);
    let what = format!(
        "sampling the object at r = {r} m (about {:.3e} samples, {:.3e} for the barrier) and \
         the hand ({:.3e}), with a support table of {directions} directions and the kernel \
         moments of {} links",
        counts.object, counts.barrier, counts.hand, counts.links
    );
    let mut fix = format!(
        "raise `sampling.radius` (now {r} m) or lower `object.size` (now {} m)",
        scene.object.size
    );
    if support >= samples.max(moments) {
        fix = format!("lower `wrench.count` (now {directions}), {fix}");
    }
    budget
        .check(samples + support + moments, &what, &fix)
        .map_err(|source| SetupError::Memory {
            scene: scene.path.display().to_string(),
            source,
        })?;
    let pairs = counts.object * counts.hand;
    if scene.kernel.method == KernelMethod::Brute && pairs > BRUTE_MAX_PAIRS {
        return Err(SetupError::BrutePairs {
            scene: scene.path.display().to_string(),
            pairs,
            object: counts.object,
            hand: counts.hand,
        });
    }
    Ok(())
}

/// The scene's initial base pose and joint values; joints it does not name start at their
/// default ([`crate::model::robot::Dof::default_value`]). Names must be independent joints of the
/// robot and values inside their bounds.
pub fn initial_configuration(scene: &Scene, robot: &Robot) -> Result<Configuration, SceneError> {
    let mut q = robot.default_dofs();
    for (name, value) in &scene.robot.joints {
        let field = format!("robot.joints.{name}");
        let Some(joint) = robot.joint_index(name) else {
            let names: Vec<&str> = robot.dofs.iter().map(|d| d.name.as_str()).collect();
            return Err(scene.field_error(
                field,
                format!(
                    "names no joint of the robot `{}`: it has no joint `{name}`; its independent \
                     joints are: {}",
                    robot.name,
                    names.join(", ")
                ),
            ));
        };
        let Some(dof) = robot.dofs.iter().position(|d| d.joint == joint) else {
            let j = &robot.joints[joint];
            let why = match &j.mimics {
                Some(leader) => format!("it mimics `{leader}`: set `{leader}` instead"),
                None => "it does not move (fixed, or its limits leave no range)".to_string(),
            };
            return Err(scene.field_error(
                field,
                format!("names joint `{name}`, which is not an independent joint: {why}"),
            ));
        };
        let d = &robot.dofs[dof];
        if *value < d.lower || *value > d.upper {
            return Err(scene.field_error(
                field,
                format!(
                    "= {value} is outside the joint's bounds [{}, {}] (rad or m; mimic joints \
                     narrow a joint's own limits)",
                    d.lower, d.upper
                ),
            ));
        }
        q[dof] = *value;
    }
    Ok(Configuration {
        base: scene.robot.base_pose,
        q,
    })
}
