//! `[object]` and `[sampling]`: the object's mesh and size, and the Poisson-disk radius of
//! both surfaces.

use std::path::PathBuf;

use serde::Deserialize;

use super::check::{Check, SceneError};

/// Poisson-disk radius r, m ("relative density 2" of the reference runs).
pub const DEFAULT_RADIUS: f64 = 0.005;

#[derive(Clone, Debug, PartialEq)]
pub struct ObjectSpec {
    pub mesh: PathBuf,
    /// Largest bounding-box extent after normalisation, m.
    pub size: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sampling {
    /// Poisson-disk radius r for object and hand surfaces, m.
    pub radius: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ObjectFile {
    mesh: PathBuf,
    size: f64,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct SamplingFile {
    radius: Option<f64>,
}

impl Check<'_> {
    pub(super) fn object(&self, object: ObjectFile) -> Result<ObjectSpec, SceneError> {
        Ok(ObjectSpec {
            mesh: self.existing_file("object.mesh", &object.mesh)?,
            size: self.positive("object.size", object.size, "m")?,
        })
    }

    pub(super) fn sampling(
        &self,
        file: SamplingFile,
        object: &ObjectSpec,
    ) -> Result<Sampling, SceneError> {
        let radius = self.positive(
            "sampling.radius",
            file.radius.unwrap_or(DEFAULT_RADIUS),
            "m",
        )?;
        if radius > object.size {
            return Err(self.fail(
                "sampling.radius",
                format!(
                    "= {radius} m is larger than `object.size` = {} m: the object would get a \
                     single sample; use a radius well below the size, e.g. {}",
                    object.size,
                    DEFAULT_RADIUS.min(object.size / 20.0)
                ),
            ));
        }
        Ok(Sampling { radius })
    }
}
