//! Everything a run needs, loaded from a scene: the robot with its link hulls and samples, the
//! normalised object with its samples, and the initial configuration.

use std::time::{Duration, Instant};

use crate::collision::ObjectShape;
use crate::kinematics::{link_poses, Configuration};
use crate::mesh::{self, MeshError, NormalizedMesh, SurfaceSamples, TriMesh};
use crate::robot::{Robot, RobotError};
use crate::scene::{Scene, SceneError};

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
    pub initial: Configuration,
    /// The object mesh prepared for the independent collision check.
    pub object_shape: ObjectShape,
    /// The smallest distance (m) between the object mesh and a link hull at the initial pose,
    /// and that link's index.
    pub initial_clearance: (f64, usize),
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
    #[error("scene {scene}: the initial pose is in collision: {links}; move the hand away from the object (`robot.base_translation`) or open it (`robot.joints`)")]
    InitialCollision { scene: String, links: String },
}

impl Setup {
    /// Loads the scene's robot and object and samples both at the scene's radius and seed.
    pub fn load(scene: Scene) -> Result<Setup, SetupError> {
        let mut timing = SetupTiming::default();
        let clock = Instant::now();
        let robot = Robot::load(&scene.robot.urdf)?;
        timing.robot_load = clock.elapsed();

        let initial = initial_configuration(&scene, &robot)?;

        let clock = Instant::now();
        let hand_samples = robot.sample_hulls(scene.sampling.radius, scene.seed)?;
        timing.robot_sampling = clock.elapsed();

        let clock = Instant::now();
        let mesh_path = scene.object.mesh.display().to_string();
        let object = mesh::normalize(&TriMesh::load(&scene.object.mesh)?, scene.object.size)
            .map_err(|e| e.with_origin(&mesh_path))?;
        timing.object_load = clock.elapsed();

        let clock = Instant::now();
        let object_samples = mesh::poisson_disk(&object.mesh, scene.sampling.radius, scene.seed)
            .map_err(|e| e.with_origin(&mesh_path))?;
        timing.object_sampling = clock.elapsed();

        let object_shape = ObjectShape::new(&object.mesh).map_err(|m| {
            SetupError::Object(MeshError::Parse {
                origin: mesh_path.clone(),
                format: "mesh",
                reason: m,
            })
        })?;
        let poses = link_poses(&robot, &initial);
        let clearance = object_shape.hand_clearance(&robot, &poses);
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
        let initial_clearance = clearance
            .iter()
            .enumerate()
            .filter_map(|(i, c)| c.map(|c| (c.distance, i)))
            .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a });

        Ok(Setup {
            scene,
            robot,
            hand_samples,
            object,
            object_samples,
            initial,
            object_shape,
            initial_clearance,
            timing,
        })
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

/// The scene's initial base pose and joint values; joints it does not name start at their
/// default ([`crate::robot::Dof::default_value`]). Names must be independent joints of the
/// robot and values inside their bounds.
pub fn initial_configuration(scene: &Scene, robot: &Robot) -> Result<Configuration, SceneError> {
    let mut q = robot.default_dofs();
    for (name, value) in &scene.robot.joints {
        let field = format!("robot.joints.{name}");
        let Some(joint) = robot.joint_index(name) else {
            let names: Vec<&str> = robot.dofs.iter().map(|d| d.name.as_str()).collect();
            return Err(scene.error(format!(
                "field `{field}`: the robot `{}` has no joint `{name}`; its independent joints \
                 are: {}",
                robot.name,
                names.join(", ")
            )));
        };
        let Some(dof) = robot.dofs.iter().position(|d| d.joint == joint) else {
            let j = &robot.joints[joint];
            let why = match &j.mimics {
                Some(leader) => format!("it mimics `{leader}`: set `{leader}` instead"),
                None => "it does not move (fixed, or its limits leave no range)".to_string(),
            };
            return Err(scene.error(format!(
                "field `{field}`: joint `{name}` is not an independent joint: {why}"
            )));
        };
        let d = &robot.dofs[dof];
        if *value < d.lower || *value > d.upper {
            return Err(scene.error(format!(
                "field `{field}` = {value} is outside the joint's bounds [{}, {}] (rad or m; \
                 mimic joints narrow a joint's own limits)",
                d.lower, d.upper
            )));
        }
        q[dof] = *value;
    }
    Ok(Configuration {
        base: scene.robot.base_pose,
        q,
    })
}
