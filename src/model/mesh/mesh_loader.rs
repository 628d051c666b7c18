//! The bridge to the mesh-loader crate: which formats there are, and its STL and COLLADA
//! readers turned into [`TriMesh`] data with errors that name the file.

use std::{panic, path::Path, sync::Once};

use mesh_loader::{Loader, Mesh, Scene};
use nalgebra::Point3;

use super::{MeshError, TriMesh};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Format {
    Stl,
    Obj,
    Collada,
}

impl Format {
    pub(super) fn of(path: &Path) -> Option<Self> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        match extension.as_str() {
            "stl" => Some(Self::Stl),
            "obj" => Some(Self::Obj),
            "dae" => Some(Self::Collada),
            _ => None,
        }
    }

    pub(super) fn name(self) -> &'static str {
        match self {
            Self::Stl => "STL",
            Self::Obj => "OBJ",
            Self::Collada => "COLLADA",
        }
    }
}

/// Parses STL or COLLADA `bytes` with mesh-loader; errors name `origin`. Its COLLADA reader can
/// panic on malformed input, so a panic is turned into an error, and the panic hook is kept
/// quiet about it (see [`quiet_panics`]).
pub(super) fn parse(
    format: Format,
    bytes: &[u8],
    path: &Path,
    origin: &str,
) -> Result<Scene, MeshError> {
    let loader = Loader::default();
    let result = quiet_panics(|| {
        if format == Format::Collada {
            loader.load_collada_from_slice(bytes, path)
        } else {
            loader.load_stl_from_slice(bytes, path)
        }
    });
    let reason = match result {
        Some(Ok(scene)) => return Ok(scene),
        Some(Err(e)) => e.to_string(),
        None => "the parser (mesh-loader) gave up on malformed content".to_owned(),
    };
    Err(MeshError::Parse {
        origin: origin.to_owned(),
        format: format.name(),
        reason,
    })
}

thread_local! {
    /// Set while this thread runs code whose panics are caught and reported as errors.
    static QUIET: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f`, turning a panic into `None` without the panic message on stderr: the process's
/// panic hook is wrapped once so that it stays silent on a thread inside this function and
/// behaves as before everywhere else.
fn quiet_panics<T>(f: impl FnOnce() -> T) -> Option<T> {
    static WRAP_HOOK: Once = Once::new();
    WRAP_HOOK.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            if !QUIET.with(|q| q.get()) {
                previous(info);
            }
        }));
    });
    QUIET.with(|q| q.set(true));
    let result = panic::catch_unwind(panic::AssertUnwindSafe(f));
    QUIET.with(|q| q.set(false));
    result.ok()
}

/// Appends the sub-mesh `sub` to `mesh`, its indices offset by the vertices already there.
pub(super) fn append(mesh: &mut TriMesh, sub: &Mesh, origin: &str) -> Result<(), MeshError> {
    let offset = mesh.vertices.len();
    let Ok(offset_u32) = u32::try_from(offset) else {
        return Err(too_many_vertices(origin));
    };
    if u32::try_from(offset + sub.vertices.len()).is_err() {
        return Err(too_many_vertices(origin));
    }
    for face in &sub.faces {
        if let Some(&index) = face.iter().find(|&&i| i as usize >= sub.vertices.len()) {
            return Err(MeshError::IndexOutOfRange {
                origin: origin.to_owned(),
                triangle: mesh.triangles.len(),
                index,
                vertex_count: sub.vertices.len(),
            });
        }
        // Cannot overflow: both the offset and the vertex count of the result fit in u32.
        mesh.triangles.push(face.map(|i| offset_u32 + i));
    }
    mesh.vertices.extend(
        sub.vertices
            .iter()
            .map(|v| Point3::new(v[0].into(), v[1].into(), v[2].into())),
    );
    Ok(())
}

pub(super) fn too_many_vertices(origin: &str) -> MeshError {
    MeshError::Parse {
        origin: origin.to_owned(),
        format: "mesh",
        reason: "more vertices than 32-bit indices can address".to_owned(),
    }
}
