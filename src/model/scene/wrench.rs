//! `[wrench]`: friction and the sampled wrench directions of Q_inf.

use serde::Deserialize;

use super::check::{Check, SceneError};
use super::object::ObjectSpec;

/// Coulomb friction coefficient mu of the reference runs.
pub const DEFAULT_FRICTION: f64 = 0.1;
/// Number of wrench directions D of the paper.
pub const DEFAULT_DIRECTION_COUNT: usize = 128;
/// The fewest directions of `wrench.directions = "sphere"`.
pub const MIN_DIRECTION_COUNT: usize = 12;
/// The most: 32 times the paper's, and a support table of 4096 x N object samples.
pub const MAX_DIRECTION_COUNT: usize = 4096;

/// Which unit wrench directions w_o^d sample the sphere of Eq. 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DirectionSet {
    /// `count` directions spread uniformly over the unit sphere of 6-D wrench space (the paper).
    Sphere,
    /// The reference code's 98 force-only directions (cube vertices subdivided twice, normalised).
    Force98,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Wrench {
    /// Coulomb friction coefficient mu (dimensionless).
    pub friction: f64,
    pub directions: DirectionSet,
    /// Number of directions for [`DirectionSet::Sphere`].
    pub count: usize,
    /// Characteristic length that makes torque commensurable with force, m: a wrench is
    /// `(f, tau / torque_length)`. Defaults to half the object size.
    pub torque_length: f64,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct WrenchFile {
    friction: Option<f64>,
    directions: Option<DirectionSet>,
    count: Option<usize>,
    torque_length: Option<f64>,
}

impl Check<'_> {
    pub(super) fn wrench(&self, w: WrenchFile, object: &ObjectSpec) -> Result<Wrench, SceneError> {
        let friction = self.finite(
            "wrench.friction",
            w.friction.unwrap_or(DEFAULT_FRICTION),
            "",
        )?;
        if friction < 0.0 {
            return Err(self.fail(
                "wrench.friction",
                format!(
                    "= {friction} is negative: the friction coefficient mu must be >= 0 (0 = \
                     frictionless, 0.1 = the paper's default)"
                ),
            ));
        }
        let directions = w.directions.unwrap_or(DirectionSet::Sphere);
        let count = w.count.unwrap_or(DEFAULT_DIRECTION_COUNT);
        if directions == DirectionSet::Force98 && w.count.is_some_and(|c| c != 98) {
            return Err(self.fail(
                "wrench.count",
                format!(
                    "= {count} does not fit `wrench.directions = \"force98\"`, which has exactly \
                     98 directions: drop `count`, or use `directions = \"sphere\"`"
                ),
            ));
        }
        if directions == DirectionSet::Sphere && count < MIN_DIRECTION_COUNT {
            return Err(self.fail(
                "wrench.count",
                format!(
                    "= {count} is too small: Q_inf needs directions all over the 6-D wrench \
                     sphere; use at least {MIN_DIRECTION_COUNT} (the paper uses 128)"
                ),
            ));
        }
        self.count(
            "wrench.count",
            count,
            MIN_DIRECTION_COUNT..=MAX_DIRECTION_COUNT,
            "each direction is a constraint of the SQP and a row of the support table",
        )?;
        Ok(Wrench {
            friction,
            directions,
            count: if directions == DirectionSet::Force98 {
                98
            } else {
                count
            },
            torque_length: self.positive(
                "wrench.torque_length",
                w.torque_length.unwrap_or(object.size / 2.0),
                "m",
            )?,
        })
    }
}
