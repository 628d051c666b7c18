//! Output files written whole, so an interrupted run never leaves a truncated result.

use std::io::Write as _;
use std::path::Path;

/// Writes `contents` to `path` whole: a uniquely named temporary file in the same folder
/// (so the rename cannot cross file systems), synced, then renamed over `path`. An interrupted
/// run leaves either the old file or the new one, never a truncated one; the temporary file
/// is removed on any error.
pub fn write_atomically(path: &Path, contents: impl AsRef<[u8]>) -> std::io::Result<()> {
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut builder = tempfile::Builder::new();
    builder.prefix(".grasp-viz-").suffix(".tmp");
    // A temporary file is private (0600) by default; the result is an ordinary file, so it
    // gets the mode `File::create` would give it (0666 less the umask).
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    let mut file = builder.tempfile_in(folder)?;
    file.write_all(contents.as_ref())?;
    file.as_file().sync_all()?;
    file.persist(path).map_err(|e| e.error)?;
    Ok(())
}
