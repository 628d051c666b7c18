//! What every section's validation shares: the error of a scene, and the checks of one value
//! that name the field and what is allowed.

use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};

/// A scene that could not be read; the message names the file, the field and the fix.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("scene {}: cannot read the file: {source}", path.display())]
    Read {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// Not TOML, an unknown key, a wrong type or a missing field (toml's own message gives the
    /// line, the column and the key).
    #[error("scene {}: {message}\n(see the README's scene reference for every field)", path.display())]
    Syntax { path: PathBuf, message: String },
    /// A field with a value that cannot be used.
    #[error("scene {}: field `{field}` {message}", path.display())]
    Field {
        path: PathBuf,
        field: String,
        message: String,
    },
}

/// The validation of each section: every bad value becomes an error naming the field and what
/// is allowed. Each section's file adds its own check to it.
pub(super) struct Check<'a> {
    pub(super) path: &'a Path,
    /// Relative paths start here.
    pub(super) folder: &'a Path,
}

impl Check<'_> {
    pub(super) fn fail(&self, field: impl Into<String>, message: String) -> SceneError {
        SceneError::Field {
            path: self.path.to_path_buf(),
            field: field.into(),
            message,
        }
    }

    pub(super) fn finite(&self, field: &str, v: f64, unit: &str) -> Result<f64, SceneError> {
        if v.is_finite() {
            Ok(v)
        } else {
            let why = format!(
                "= {v} is not a finite number: give a finite value{}",
                unit_suffix(unit)
            );
            Err(self.fail(field, why))
        }
    }

    pub(super) fn positive(&self, field: &str, v: f64, unit: &str) -> Result<f64, SceneError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            let why = format!("= {v} must be a finite number > 0{}", unit_suffix(unit));
            Err(self.fail(field, why))
        }
    }

    /// `value` if it lies in `range`, else an error that gives the range and `why` it is bounded.
    pub(super) fn count(
        &self,
        field: &str,
        value: usize,
        range: RangeInclusive<usize>,
        why: &str,
    ) -> Result<usize, SceneError> {
        if range.contains(&value) {
            Ok(value)
        } else {
            let (lo, hi) = (range.start(), range.end());
            let why = format!("= {value}: give a whole number from {lo} to {hi} ({why})");
            Err(self.fail(field, why))
        }
    }

    pub(super) fn open_unit(&self, field: &str, v: f64) -> Result<f64, SceneError> {
        if v.is_finite() && v > 0.0 && v < 1.0 {
            Ok(v)
        } else {
            Err(self.fail(field, format!("= {v} must lie strictly between 0 and 1")))
        }
    }

    pub(super) fn existing_file(&self, field: &str, p: &Path) -> Result<PathBuf, SceneError> {
        let full = self.folder.join(p);
        if full.is_file() {
            Ok(std::path::absolute(&full).unwrap_or(full))
        } else {
            Err(self.fail(
                field,
                format!(
                    "= \"{}\": no such file (looked for {}; relative paths start at the scene \
                     file's folder)",
                    p.display(),
                    full.display()
                ),
            ))
        }
    }
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" (in {unit})")
    }
}
