//! `[barrier]`: the reach and weight of the collision barriers.

use serde::Deserialize;

use super::check::{Check, SceneError};

/// Default reach of the object barrier, m: the contact scale the result calls touching (the
/// reference used r/2 to r, which leaves every link millimetres off the surface).
pub const DEFAULT_OBJECT_D0: f64 = 0.001;
/// Default reach of the self-collision barrier, m.
pub const DEFAULT_SELF_D0: f64 = 0.002;
/// Default weight of the barriers relative to the normalised quality.
pub const DEFAULT_BARRIER_WEIGHT: f64 = 1e-4;

/// The collision barriers (Eq. 7 and the separating planes of Sec. IV-A).
#[derive(Clone, Debug, PartialEq)]
pub struct Barrier {
    /// Reach of the object barrier: it is zero for samples farther than this from a link, m.
    /// `None`: 1 mm (see [`super::Scene::object_d0`]).
    pub object_d0: Option<f64>,
    /// Reach of the self-collision barrier (hull vertices to separating planes), m.
    pub self_d0: f64,
    /// Weight of both barriers relative to the normalised grasp quality.
    pub weight: f64,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct BarrierFile {
    object_d0: Option<f64>,
    self_d0: Option<f64>,
    weight: Option<f64>,
}

impl Check<'_> {
    pub(super) fn barrier(&self, b: BarrierFile) -> Result<Barrier, SceneError> {
        Ok(Barrier {
            object_d0: b
                .object_d0
                .map(|d| self.positive("barrier.object_d0", d, "m"))
                .transpose()?,
            self_d0: self.positive("barrier.self_d0", b.self_d0.unwrap_or(DEFAULT_SELF_D0), "m")?,
            weight: self.positive(
                "barrier.weight",
                b.weight.unwrap_or(DEFAULT_BARRIER_WEIGHT),
                "",
            )?,
        })
    }
}
