//! From a scene to a chosen grasp: everything prepared once ([`setup`]) within a memory
//! budget ([`memory`]), the approaches of the
//! multi-start search ([`approach`], [`pinch`]) and their ranking ([`scout`]), the driver of the SQP through the continuation
//! ([`planner`]) and what a plan produced ([`outcome`]), the closing of the fingers
//! ([`closing`]), which stage's grasp to keep ([`selection`]), the local search after the plan ([`refine`]), the whole run
//! ([`pipeline`]), what watches it ([`observer`]) and the result file it writes ([`report`]).

pub mod approach;
pub mod closing;
pub mod control;
pub mod iterate;
pub mod memory;
pub mod observer;
pub mod outcome;
pub mod pinch;
pub mod pipeline;
pub mod placement;
pub mod planner;
pub mod refine;
pub mod report;
pub mod scout;
pub mod selection;
pub mod setup;
