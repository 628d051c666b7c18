//! Reading STL, OBJ and COLLADA files into a [`TriMesh`].

use std::{fs, io, panic, path::Path};

use mesh_loader::{Loader, Mesh, Scene};
use nalgebra::Point3;

use super::{collada, MeshError, TriMesh};

impl TriMesh {
    /// Loads an STL (binary or ASCII), OBJ or COLLADA (`.dae`) file, chosen by the file extension in
    /// any letter case, and [`validate`](Self::validate)s it.
    ///
    /// Coordinates are taken as the file means them. For COLLADA this applies the node transforms
    /// of the visual scene (each `<instance_geometry>` is one copy), `<unit meter>` and
    /// `<up_axis>`, converted to Z up as ROS tools do: `Y_UP` maps `(x, y, z)` to `(x, -z, y)` and
    /// `X_UP` maps it to `(-z, y, x)`; a mirroring node transform flips the winding so that
    /// orientation is kept. All sub-meshes of a file are concatenated. OBJ polygons are
    /// triangulated as fans; OBJ materials are not read. Errors name `path`.
    pub fn load(path: &Path) -> Result<Self, MeshError> {
        let origin = path.display().to_string();
        let format = Format::of(path).ok_or_else(|| MeshError::UnsupportedFormat {
            origin: origin.clone(),
            extension: path
                .extension()
                .map(|e| e.to_string_lossy().into_owned())
                .unwrap_or_default(),
        })?;
        let bytes = fs::read(path).map_err(|error| MeshError::Io {
            origin: origin.clone(),
            error,
        })?;
        let parse_error = |reason: String| MeshError::Parse {
            origin: origin.clone(),
            format: format.name(),
            reason,
        };
        let mesh = if format == Format::Collada {
            let text = std::str::from_utf8(&bytes)
                .map_err(|e| parse_error(format!("not UTF-8 text ({e})")))?;
            collada::load(text.trim_start_matches('\u{feff}'), path, &origin)?
        } else if format == Format::Obj {
            load_obj(&bytes, &origin).map_err(parse_error)?
        } else {
            let scene = parse(format, &bytes, path).map_err(parse_error)?;
            let mut mesh = Self {
                vertices: Vec::new(),
                triangles: Vec::new(),
            };
            for sub in &scene.meshes {
                append(&mut mesh, sub, &origin)?;
            }
            mesh
        };
        mesh.validate(&origin)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Format {
    Stl,
    Obj,
    Collada,
}

impl Format {
    fn of(path: &Path) -> Option<Self> {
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

/// Reads the positions and faces of an OBJ file with tobj: polygons become fans, every group
/// and object is kept, texture and normal indices are ignored (real files mix faces with and
/// without them, which mesh-loader rejects), materials are not read.
fn load_obj(bytes: &[u8], origin: &str) -> Result<TriMesh, String> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _materials) = tobj::load_obj_buf(&mut io::Cursor::new(bytes), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| e.to_string())?;
    let mut mesh = TriMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    for model in &models {
        let m = &model.mesh;
        let offset = u32::try_from(mesh.vertices.len())
            .map_err(|_| too_many_vertices(origin).to_string())?;
        let count = m.positions.len() / 3;
        if let Some(&bad) = m.indices.iter().find(|&&i| i as usize >= count) {
            return Err(format!(
                "face index {} in object `{}` refers past its {count} vertices",
                bad + 1,
                model.name
            ));
        }
        mesh.vertices.extend(
            m.positions
                .chunks_exact(3)
                .map(|p| Point3::new(p[0], p[1], p[2])),
        );
        mesh.triangles.extend(
            m.indices
                .chunks_exact(3)
                .map(|t| [offset + t[0], offset + t[1], offset + t[2]]),
        );
    }
    Ok(mesh)
}

/// Parses STL or COLLADA `bytes` with mesh-loader. Its COLLADA reader can panic on malformed
/// input, so a panic is turned into an error (the panic message is still printed by the panic
/// hook).
pub(super) fn parse(format: Format, bytes: &[u8], path: &Path) -> Result<Scene, String> {
    let loader = Loader::default();
    let result = panic::catch_unwind(|| {
        if format == Format::Collada {
            loader.load_collada_from_slice(bytes, path)
        } else {
            loader.load_stl_from_slice(bytes, path)
        }
    });
    match result {
        Ok(scene) => scene.map_err(|e| e.to_string()),
        Err(_) => Err("the parser (mesh-loader) panicked on malformed content".to_owned()),
    }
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

fn too_many_vertices(origin: &str) -> MeshError {
    MeshError::Parse {
        origin: origin.to_owned(),
        format: "mesh",
        reason: "more vertices than 32-bit indices can address".to_owned(),
    }
}
