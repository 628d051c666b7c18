//! Independent evaluation of a grasp, measured against the exact object mesh and link hulls
//! (not the planner's samples, kernels or barriers):
//!
//! - [`GraspMetrics`]: distances, penetration, self-collision, links in contact;
//! - [`evaluate_grasp`]: does the grasp hold the object? The contact set on the mesh
//!   ([`contacts`]), the Ferrari-Canny epsilon metric Q1 ([`q1`]) and the static hold test under
//!   gravity along the six axis directions with exact friction cones and the URDF's effort
//!   limits ([`hold`]), the same with the servos' squeeze ([`squeeze`]), and form closure:
//!   whether the contacts hold the object without friction. The verdict is the squeeze and the
//!   load simulated ([`settle`]), as the physics check does them, with a floor on Q1 for a grasp
//!   held by friction alone ([`firm`]). "A grasp is worth what it holds."
//! - [`result_file`]: the same from a result file, written by the planner or by hand;
//! - [`Judgement`]: how a judge ranks grasps (directions held, form closure, envelopment,
//!   weight margin, Q1), the order the planner keeps its grasps by;
//! - [`export`]: the grasp as a MuJoCo scene, for a physics simulation to judge.

mod clearance;
pub mod contacts;
pub mod export;
pub mod families;
pub mod hold;
mod judgement;
pub mod mass;
pub mod q1;
pub mod result_file;
pub mod screen;
pub mod settle;
pub mod squeeze;

pub use clearance::GraspMetrics;

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use crate::model::kinematics::{link_poses, Configuration};
use crate::model::mesh::NormalizedMesh;
use crate::model::robot::{Fingers, Robot};
use crate::model::scene::Scene;
use contacts::{contact_set, Contact, ContactError, ContactRule};
use hold::{gravity_directions, torque_bounds, HoldError, HoldProblem, GRAVITY};
pub use judgement::{
    firm, Judgement, AMPLE_MULTIPLE, BELOW_THE_FLOOR, ENOUGH_Q1, FIRM_Q1, MULTIPLE_TIE,
};
use mass::ObjectMass;
use q1::Q1Error;
use settle::{SettleError, Simulated, Simulation};
use squeeze::servo_bands;

/// The parameters of an evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvaluationParams {
    /// Coulomb friction coefficient μ (≥ 0) of every contact.
    pub friction: f64,
    /// Density of the object, kg/m³ (> 0); its mass is density × volume.
    pub density: f64,
    /// Object-surface points within this distance of a link hull touch it, m (≥ 0).
    pub contact_tolerance: f64,
    /// The length L that makes torque comparable with force in Q1, m (> 0).
    pub torque_length: f64,
    /// Edges k of the linearised friction cones of Q1 (≥ 3).
    pub cone_edges: usize,
    /// The largest weight multiple the hold test reports (> 0; a force-closure grasp without
    /// effort limits carries any weight).
    pub hold_cap: f64,
}

impl Default for EvaluationParams {
    /// μ 0.5, 500 kg/m³, 1 mm, L 0.15 m (half the Barrett scenes' object size), 8 edges, cap 1000.
    fn default() -> Self {
        EvaluationParams {
            friction: 0.5,
            density: 500.0,
            contact_tolerance: 0.001,
            torque_length: 0.15,
            cone_edges: 8,
            hold_cap: 1000.0,
        }
    }
}

impl EvaluationParams {
    /// The scene's evaluation friction and density (`evaluation.friction`,
    /// `evaluation.density`), torque length (`wrench.torque_length`) and contact tolerance
    /// (`solver.contact_tolerance`), the defaults otherwise.
    pub fn from_scene(scene: &Scene) -> EvaluationParams {
        EvaluationParams {
            friction: scene.evaluation.friction,
            density: scene.evaluation.density,
            torque_length: scene.wrench.torque_length,
            contact_tolerance: scene.solver.contact_tolerance,
            ..EvaluationParams::default()
        }
    }

    fn validate(&self) -> Result<(), EvaluationError> {
        let check = |name: &'static str, value: f64, ok: bool, allowed: &'static str| {
            if ok && value.is_finite() {
                Ok(())
            } else {
                Err(EvaluationError::Parameter {
                    name,
                    value,
                    allowed,
                })
            }
        };
        check(
            "friction",
            self.friction,
            self.friction >= 0.0,
            "a number >= 0",
        )?;
        check("density", self.density, self.density > 0.0, "kg/m^3, > 0")?;
        check(
            "contact_tolerance",
            self.contact_tolerance,
            self.contact_tolerance >= 0.0,
            "m, >= 0",
        )?;
        check(
            "torque_length",
            self.torque_length,
            self.torque_length > 0.0,
            "m, > 0",
        )?;
        check(
            "cone_edges",
            self.cone_edges as f64,
            self.cone_edges >= 3,
            "an integer >= 3",
        )?;
        check("hold_cap", self.hold_cap, self.hold_cap > 0.0, "> 0")
    }
}

/// Why a grasp could not be evaluated.
#[derive(Debug, thiserror::Error)]
pub enum EvaluationError {
    #[error("evaluation parameter `{name}` = {value} is not allowed: {allowed}")]
    Parameter {
        name: &'static str,
        value: f64,
        allowed: &'static str,
    },
    #[error("the object mesh encloses no volume: its mass cannot be computed")]
    NoVolume,
    #[error("contact set: {0}")]
    Contacts(#[from] ContactError),
    #[error("Q1: {0}")]
    Q1(#[from] Q1Error),
    #[error("{0}")]
    Hold(#[from] HoldError),
    #[error("{0}")]
    Settle(#[from] SettleError),
}

/// One contact of the evaluation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactPoint {
    pub link: String,
    /// On the object surface, planning frame, m.
    pub point_m: [f64; 3],
    /// The object's outward unit normal.
    pub normal: [f64; 3],
}

/// The hold test's answer for one gravity direction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HoldMargin {
    /// `+x`, `-x`, `+y`, `-y`, `+z` or `-z` (object frame).
    pub gravity: String,
    /// The largest multiple of the weight the grasp carries (capped at `hold_cap`).
    pub weight_multiple: f64,
    /// `weight_multiple >= 1`.
    pub holds: bool,
}

/// Does the grasp hold the object? (Serialisable; the result file's `evaluation` section.)
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// The contact set on the exact mesh ([`contacts`]), in link order.
    pub contacts: Vec<ContactPoint>,
    /// Links with at least one contact, in link order.
    pub links_in_contact: Vec<String>,
    /// Fingers with a link in contact ([`crate::model::robot::Fingers`]: each named by its first link
    /// below the palm), and how many fingers the hand has.
    pub fingers_in_contact: Vec<String>,
    pub fingers: usize,
    /// The side of the patch cells that merged touching surface into contacts, m
    /// ([`contacts`]: 5 mm, larger when the set would exceed 48 contacts).
    pub contact_cell_m: f64,
    /// The Ferrari-Canny epsilon metric ([`q1`]), N in the scaled wrench norm.
    pub q1: f64,
    /// `q1 > 0`: the contacts resist every wrench.
    pub force_closure: bool,
    /// Q1 without friction (μ = 0: one wrench per contact, along its normal).
    pub q1_frictionless: f64,
    /// `q1_frictionless > 0` (first-order form closure): the contact normals alone resist every
    /// wrench, so the object cannot move at all, not even infinitesimally, without pushing into
    /// the hand. Such a grasp does not rely on friction or on forces that happen to balance; it
    /// cages the object, which keeps it in the hand while the fingers squeeze and their forces
    /// build up unevenly (in MuJoCo, 14 of the 17 form-closed grasps of the bundled scenes held
    /// in all six directions, 1 of the 3 that hold only by friction did; README, *Benchmark*).
    pub form_closure: bool,
    /// The static hold test per gravity direction ([`hold`]): forces inside the cones and the
    /// effort limits, whatever the servos press with.
    pub hold: Vec<HoldMargin>,
    /// The hold test with the servos' squeeze ([`squeeze`]): each closing DOF presses in its
    /// servo's band, as in the MuJoCo check. Empty in result files older than the test.
    #[serde(default)]
    pub squeezed: Vec<HoldMargin>,
    /// The squeeze and the load simulated ([`settle`]), as the MuJoCo check does them: what
    /// the verdict reads. None in result files older than it.
    #[serde(default)]
    pub simulated: Option<Simulated>,
    /// The verdict ([`firm`]): the simulated grasp holds the object in all six directions, and
    /// it is in form closure or its Q1 is at least [`FIRM_Q1`] (in older result files, the
    /// simulation's six directions alone, or the squeezed hold test's).
    pub holds: bool,
    pub mass_kg: f64,
    pub volume_m3: f64,
    /// Whether the volume is that of the convex hull (the mesh is open).
    pub volume_from_hull: bool,
    pub centre_of_mass_m: [f64; 3],
    pub friction: f64,
    pub density_kg_m3: f64,
    pub contact_tolerance_m: f64,
    pub torque_length_m: f64,
    pub cone_edges: usize,
    pub hold_cap: f64,
    /// The outward normals of the wrench hull's facets nearest the origin, where Q1 is decided:
    /// [`screen::evaluate_against`] bounds a nearby grasp's Q1 by them. Not in the file.
    #[serde(skip)]
    pub q1_probes: Vec<Vector6<f64>>,
}

impl Evaluation {
    /// The margins the verdict reads: the squeezed hold test's (the static one's in a result
    /// file older than it).
    pub fn verdict_margins(&self) -> &[HoldMargin] {
        if self.squeezed.is_empty() {
            &self.hold
        } else {
            &self.squeezed
        }
    }

    /// Per gravity direction (in the order of [`hold`](Self::hold)), whether the grasp holds
    /// against it: in the simulation, or by the [verdict's margins](Self::verdict_margins) in a
    /// result file older than it.
    pub fn held(&self) -> Vec<bool> {
        match &self.simulated {
            Some(s) => s.loads.iter().map(|l| l.holds).collect(),
            None => self.verdict_margins().iter().map(|h| h.holds).collect(),
        }
    }

    /// The gravity directions the grasp holds against ([`held`](Self::held)).
    pub fn directions_held(&self) -> usize {
        self.held().into_iter().filter(|&h| h).count()
    }

    /// How the planner ranks this grasp among its stage ends, approaches and refined states:
    /// by the directions it holds against and the [verdict's margins](Self::verdict_margins).
    pub fn judgement(&self) -> Judgement {
        Judgement::of(
            self.directions_held(),
            self.verdict_margins(),
            self.form_closure,
            self.fingers_in_contact.len(),
            self.fingers,
            self.hold_cap,
            self.q1,
        )
    }
}

/// Evaluates the grasp of `robot` at `cfg` on `object` (the normalised mesh, planning frame):
/// contacts, Q1 about the centre of mass and the hold test with the object's mass
/// `density × volume`.
pub fn evaluate_grasp(
    robot: &Robot,
    object: &NormalizedMesh,
    cfg: &Configuration,
    params: &EvaluationParams,
) -> Result<Evaluation, EvaluationError> {
    let verdict = Verdict::of(robot, object, cfg, params)?;
    let simulated = verdict
        .simulation(robot, object, cfg, params)?
        .run(&cfg.q)?;
    let q1 = q1::epsilon_and_probes(&verdict.touching.wrenches(params))?;
    verdict.evaluation(robot, params, simulated, q1)
}

/// Whether the grasp at `cfg` wraps the hand round the object ([`Judgement::envelops`]), from
/// its contact set alone: what the judgement of its evaluation says of it when the evaluation
/// succeeds (one that fails envelops nothing), for a fraction of the evaluation's cost. The
/// multi-start search ranks its scouts by envelopment first ([`crate::plan::scout`]).
pub fn envelops(
    robot: &Robot,
    object: &NormalizedMesh,
    cfg: &Configuration,
    params: &EvaluationParams,
) -> bool {
    Touching::of(robot, object, cfg, params)
        .is_ok_and(|touching| touching.judgement(params, 0, &[], 0.0).envelops())
}

/// What the contact set alone shows of a grasp: its contacts, form closure and the fingers
/// touching (the first part of a [`Verdict`]). [`screen::evaluate_against`] stops here when the
/// grasp cannot rank above a bar even with the largest weight multiples, whatever its hold
/// test would say.
struct Touching {
    mass: ObjectMass,
    contacts: Vec<Contact>,
    cell_size: f64,
    q1_frictionless: f64,
    fingers_in_contact: Vec<String>,
    fingers: usize,
}

impl Touching {
    fn of(
        robot: &Robot,
        object: &NormalizedMesh,
        cfg: &Configuration,
        params: &EvaluationParams,
    ) -> Result<Touching, EvaluationError> {
        params.validate()?;
        let mass = ObjectMass::of(object).ok_or(EvaluationError::NoVolume)?;
        let poses = link_poses(robot, cfg);
        let rule = ContactRule::with_tolerance(params.contact_tolerance);
        let set =
            contact_set(robot, &poses, &object.mesh, &rule).map_err(EvaluationError::Contacts)?;
        let contacts = set.contacts;
        let q1_frictionless = q1::q1(
            &contacts,
            &mass.centre,
            0.0,
            params.cone_edges,
            params.torque_length,
        )
        .map_err(EvaluationError::Q1)?;
        let fingers = Fingers::of(robot);
        Ok(Touching {
            fingers_in_contact: fingers.touching(contacts.iter().map(|c| c.link)),
            fingers: fingers.names.len(),
            mass,
            contacts,
            cell_size: set.cell_size,
            q1_frictionless,
        })
    }

    /// The judgement of the grasp if it holds against `directions_held` gravity directions
    /// with the hold margins `hold` (none: the largest multiple, the cap) and has Q1 `q1`.
    fn judgement(
        &self,
        params: &EvaluationParams,
        directions_held: usize,
        hold: &[HoldMargin],
        q1: f64,
    ) -> Judgement {
        Judgement::of(
            directions_held,
            hold,
            self.q1_frictionless > 0.0,
            self.fingers_in_contact.len(),
            self.fingers,
            params.hold_cap,
            q1,
        )
    }

    /// The contacts' friction-cone edge wrenches, whose hull Q1 is measured on.
    fn wrenches(&self, params: &EvaluationParams) -> Vec<Vector6<f64>> {
        q1::edge_wrenches(
            &self.contacts,
            &self.mass.centre,
            params.friction,
            params.cone_edges,
            params.torque_length,
        )
    }

    /// The verdict: the squeezed hold test added.
    fn squeezed(
        self,
        robot: &Robot,
        cfg: &Configuration,
        params: &EvaluationParams,
    ) -> Result<Verdict, EvaluationError> {
        let bounds = torque_bounds(robot, cfg, &self.contacts);
        let servos = servo_bands(robot, cfg, &self.contacts);
        let squeezed = Verdict::hold_problem(&self.mass, &self.contacts, &bounds, params, &servos)
            .margins()
            .map_err(EvaluationError::Hold)?;
        Ok(Verdict {
            touching: self,
            bounds,
            squeezed: hold_margins(squeezed),
        })
    }
}

/// The part of an evaluation that its [`Judgement`] reads before Q1: the contact set, form
/// closure and the squeezed hold test, and [the simulation](Verdict::simulation) (the verdict).
/// [`screen::evaluate_against`] stops here when the grasp cannot rank above a bar whatever its
/// Q1, and before the simulation when it cannot even if it held in all six directions.
struct Verdict {
    touching: Touching,
    bounds: Vec<hold::TorqueBound>,
    squeezed: Vec<HoldMargin>,
}

impl Verdict {
    fn of(
        robot: &Robot,
        object: &NormalizedMesh,
        cfg: &Configuration,
        params: &EvaluationParams,
    ) -> Result<Verdict, EvaluationError> {
        Touching::of(robot, object, cfg, params)?.squeezed(robot, cfg, params)
    }

    /// The simulation ([`settle`]) of the grasp, to be run from `cfg.q`.
    fn simulation<'a>(
        &self,
        robot: &'a Robot,
        object: &'a NormalizedMesh,
        cfg: &Configuration,
        params: &EvaluationParams,
    ) -> Result<Simulation<'a>, EvaluationError> {
        let touching = &self.touching;
        Ok(Simulation::new(
            robot,
            object,
            cfg,
            &touching.mass,
            params.density * touching.mass.volume,
            params.friction,
            &touching.contacts,
        )?)
    }

    /// The hold test of the object's weight on `contacts`, with the servos' bands `servos`
    /// (none: the static test).
    fn hold_problem<'a>(
        mass: &ObjectMass,
        contacts: &'a [Contact],
        bounds: &'a [hold::TorqueBound],
        params: &EvaluationParams,
        servos: &'a [squeeze::ServoBand],
    ) -> HoldProblem<'a> {
        HoldProblem {
            contacts,
            bounds,
            servos,
            centre: mass.centre,
            weight: params.density * mass.volume * GRAVITY,
            friction: params.friction,
            cap: params.hold_cap,
        }
    }

    /// The judgement of the grasp if it holds against `directions_held` gravity directions and
    /// has Q1 `q1`.
    fn judgement(&self, params: &EvaluationParams, directions_held: usize, q1: f64) -> Judgement {
        self.touching
            .judgement(params, directions_held, &self.squeezed, q1)
    }

    /// The whole evaluation, with the simulation's outcome, Q1 and the nearest facet normals of
    /// the wrench hull (`q1::epsilon_and_probes` of [`Verdict::wrenches`]) and the static hold
    /// test added.
    fn evaluation(
        self,
        robot: &Robot,
        params: &EvaluationParams,
        simulated: Simulated,
        (q1, probes): (f64, Vec<Vector6<f64>>),
    ) -> Result<Evaluation, EvaluationError> {
        let Verdict {
            touching,
            bounds,
            squeezed,
        } = self;
        let hold = Verdict::hold_problem(&touching.mass, &touching.contacts, &bounds, params, &[])
            .margins()
            .map_err(EvaluationError::Hold)?;
        let contacts = &touching.contacts;
        let form_closure = touching.q1_frictionless > 0.0;
        Ok(Evaluation {
            contacts: contacts.iter().map(|c| contact_point(robot, c)).collect(),
            links_in_contact: links_in_contact(robot, contacts),
            fingers_in_contact: touching.fingers_in_contact,
            fingers: touching.fingers,
            contact_cell_m: touching.cell_size,
            q1,
            force_closure: q1 > 0.0,
            q1_frictionless: touching.q1_frictionless,
            form_closure,
            holds: firm(simulated.directions_held(), form_closure, q1),
            hold: hold_margins(hold),
            squeezed,
            simulated: Some(simulated),
            mass_kg: params.density * touching.mass.volume,
            volume_m3: touching.mass.volume,
            volume_from_hull: touching.mass.from_hull,
            centre_of_mass_m: touching.mass.centre.coords.into(),
            friction: params.friction,
            density_kg_m3: params.density,
            contact_tolerance_m: params.contact_tolerance,
            torque_length_m: params.torque_length,
            cone_edges: params.cone_edges,
            hold_cap: params.hold_cap,
            q1_probes: probes,
        })
    }
}

fn hold_margins(margins: [f64; 6]) -> Vec<HoldMargin> {
    gravity_directions()
        .iter()
        .zip(margins)
        .map(|((name, _), s)| HoldMargin {
            gravity: name.to_string(),
            weight_multiple: s,
            holds: s >= 1.0,
        })
        .collect()
}

fn contact_point(robot: &Robot, c: &Contact) -> ContactPoint {
    ContactPoint {
        link: robot.links[c.link].name.clone(),
        point_m: c.point.coords.into(),
        normal: c.normal.into_inner().into(),
    }
}

fn links_in_contact(robot: &Robot, contacts: &[Contact]) -> Vec<String> {
    let mut touching = vec![false; robot.links.len()];
    for c in contacts {
        touching[c.link] = true;
    }
    robot
        .links
        .iter()
        .zip(touching)
        .filter(|(_, t)| *t)
        .map(|(l, _)| l.name.clone())
        .collect()
}
