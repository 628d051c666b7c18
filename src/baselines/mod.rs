//! The planners the paper compares IPCC with, over the same setup, closing, refinement and
//! judge: [`closeness`] (the SQP on a closeness energy) and [`anneal`] (simulated annealing
//! over the posture space); and the choice between them and IPCC by the scene's `method`
//! ([`driver`]).

pub mod anneal;
pub mod closeness;

use crate::model::scene::PlanMethod;
use crate::plan::control::Control;
use crate::plan::observer::Observer;
use crate::plan::pipeline::{self, Driver, Ipcc, PlanError};
use crate::plan::report::PlanReport;
use crate::plan::setup::Setup;

/// The planner a scene's `method` names: the paper's, or one of its comparison's.
pub fn driver(method: PlanMethod) -> &'static dyn Driver {
    match method {
        PlanMethod::Ipcc => &Ipcc,
        PlanMethod::Closeness => &closeness::ClosenessSqp,
        PlanMethod::Anneal => &anneal::Annealing,
    }
}

/// [`pipeline::plan`] with the planner the scene names.
pub fn plan(
    setup: &Setup,
    control: &Control,
    observer: &mut dyn Observer,
) -> Result<PlanReport, PlanError> {
    pipeline::plan(setup, driver(setup.scene.method), control, observer)
}

/// [`pipeline::plan_on_the_pool`] with the planner the scene names.
pub fn plan_on_the_pool(
    setup: &Setup,
    control: &Control,
    observer: &mut (dyn Observer + Send),
) -> Result<PlanReport, PlanError> {
    pipeline::plan_on_the_pool(setup, driver(setup.scene.method), control, observer)
}
