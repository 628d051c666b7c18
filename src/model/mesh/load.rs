//! Reading STL, OBJ and COLLADA files into a [`TriMesh`].

use std::{fs, io, path::Path};

use nalgebra::Point3;

use super::mesh_loader::{append, parse, too_many_vertices, Format};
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
        let mesh = if format == Format::Collada {
            let text = std::str::from_utf8(&bytes).map_err(|e| MeshError::Parse {
                origin: origin.clone(),
                format: format.name(),
                reason: format!("not UTF-8 text ({e})"),
            })?;
            collada::load(text.trim_start_matches('\u{feff}'), path, &origin)?
        } else if format == Format::Obj {
            load_obj(&bytes, &origin)?
        } else {
            let scene = parse(format, &bytes, path, &origin)?;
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

/// Reads the positions and faces of an OBJ file with tobj: polygons become fans, every group
/// and object is kept, texture and normal indices are ignored (real files mix faces with and
/// without them, which mesh-loader rejects), materials are not read.
fn load_obj(bytes: &[u8], origin: &str) -> Result<TriMesh, MeshError> {
    let error = |reason: String| MeshError::Parse {
        origin: origin.to_owned(),
        format: Format::Obj.name(),
        reason,
    };
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _materials) = tobj::load_obj_buf(&mut io::Cursor::new(bytes), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| error(e.to_string()))?;
    let mut mesh = TriMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    for model in &models {
        let m = &model.mesh;
        let offset = u32::try_from(mesh.vertices.len()).map_err(|_| too_many_vertices(origin))?;
        let count = m.positions.len() / 3;
        if let Some(&bad) = m.indices.iter().find(|&&i| i as usize >= count) {
            return Err(error(format!(
                "face index {} in object `{}` refers past its {count} vertices",
                bad + 1,
                model.name
            )));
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
