//! Where results go, and writing them whole.

use std::path::{Path, PathBuf};

use super::Error;
use crate::plan::report::PlanReport;
use crate::util::atomic_write::write_atomically;

/// The folder, relative to the working directory, that results and recordings go to when no
/// path is given (`.gitignore`d in the repository, so runs leave the checkout clean).
pub const OUTPUT_FOLDER: &str = "results";

/// The default output file `results/<scene name><suffix>`; creates the folder.
pub fn default_output(scene_name: &str, suffix: &str) -> Result<PathBuf, Error> {
    let folder = PathBuf::from(OUTPUT_FOLDER);
    create_folder(&folder)?;
    Ok(folder.join(format!("{scene_name}{suffix}")))
}

/// Checks before planning that a file can be written at `path` (its folder exists and takes a
/// new file), so a long run does not fail at its end.
pub fn check_writable(path: &Path) -> Result<(), Error> {
    write_atomically(&probe_path(path), "").map_err(|source| Error::Output {
        path: path.to_path_buf(),
        source,
    })?;
    let _ = std::fs::remove_file(probe_path(path));
    Ok(())
}

fn probe_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.probe-{}", std::process::id()))
}

/// Writes the result file whole.
pub fn write_report(report: &PlanReport, path: &Path) -> Result<(), Error> {
    write_output(path, &report.to_json())
}

/// Writes `contents` to `path` whole ([`write_atomically`]); a failure names the file.
pub fn write_output(path: &Path, contents: &str) -> Result<(), Error> {
    write_atomically(path, contents).map_err(|source| Error::Output {
        path: path.to_path_buf(),
        source,
    })
}

/// Creates `folder` and its parents; a failure names the folder.
pub fn create_folder(folder: &Path) -> Result<(), Error> {
    std::fs::create_dir_all(folder).map_err(|source| Error::Output {
        path: folder.to_path_buf(),
        source,
    })
}
