//! COLLADA scene assembly.
//!
//! mesh-loader reads the geometries, but applies `<unit>` before the node transforms (so node
//! translations are not scaled), composes nested nodes child-first, keeps one instance per
//! geometry and ignores `<up_axis>`. So it is given the document without its visual scenes, which
//! yields every geometry in its own coordinates, and the scene graph is walked here.

use std::{collections::HashMap, path::Path};

use mesh_loader::Mesh;
use nalgebra::{Matrix3, Matrix4, Rotation3, Unit, Vector3};
use roxmltree::{Document, Node};

use super::mesh_loader::{append, parse, Format};
use super::{MeshError, TriMesh};

/// Nesting depth of `<instance_node>` references beyond which a document counts as cyclic.
const MAX_DEPTH: usize = 64;

/// What is wrong with a COLLADA document's scene graph.
#[derive(Debug, thiserror::Error)]
enum ColladaError {
    #[error("the root element is not <COLLADA>")]
    NotCollada,
    #[error("nodes nested deeper than {MAX_DEPTH} (cyclic <instance_node>?)")]
    TooDeep,
    #[error("<{element}> without url")]
    NoUrl { element: String },
    #[error("<{element}> refers to a missing {url:?}")]
    Missing { element: &'static str, url: String },
    #[error("<rotate> has a zero axis")]
    ZeroAxis,
    #[error("node transform <{transform}> is not supported")]
    Unsupported { transform: String },
    #[error("{element} value {value:?}: {reason}")]
    Number {
        element: &'static str,
        value: String,
        reason: String,
    },
    #[error("<{element}> has {found} numbers instead of {expected}")]
    Count {
        element: String,
        found: usize,
        expected: usize,
    },
    #[error("unknown <up_axis> {0:?} (expected X_UP, Y_UP or Z_UP)")]
    UpAxis(String),
}

/// The triangles of the COLLADA document `text` in metres, Z up: every instanced geometry mapped
/// by `U · R · M_1 · … · M_n` (the node transforms from the root down, `R` the `<unit meter>`
/// scale, `U` the `<up_axis>` rotation). A document without a visual scene yields all its
/// geometries untransformed (but in metres, Z up).
pub(super) fn load(text: &str, path: &Path, origin: &str) -> Result<TriMesh, MeshError> {
    let error = |reason: String| MeshError::Parse {
        origin: origin.to_owned(),
        format: Format::Collada.name(),
        reason,
    };
    let document = Document::parse(text).map_err(|e| error(e.to_string()))?;
    let error = |e: ColladaError| error(e.to_string());
    let root = document.root_element();
    if !root.has_tag_name("COLLADA") {
        return Err(error(ColladaError::NotCollada));
    }
    let asset = child(root, "asset");
    let unit = match asset.and_then(|a| child(a, "unit")?.attribute("meter")) {
        Some(meter) => meter.trim().parse::<f64>().map_err(|e| {
            error(ColladaError::Number {
                element: "unit meter",
                value: meter.to_owned(),
                reason: e.to_string(),
            })
        })?,
        None => 1.0,
    };
    let up = up_axis(asset).map_err(error)?;

    // The geometries alone, in their own coordinates.
    let mut geometry_text = text.to_owned();
    let mut scene_ranges: Vec<_> = root
        .children()
        .filter(|n| n.has_tag_name("library_visual_scenes") || n.has_tag_name("scene"))
        .map(|n| n.range())
        .collect();
    scene_ranges.sort_by_key(|r| std::cmp::Reverse(r.start));
    for range in scene_ranges {
        geometry_text.replace_range(range, "");
    }
    let scene = parse(Format::Collada, geometry_text.as_bytes(), path, origin)?;
    let geometries: HashMap<&str, &Mesh> = scene.meshes.iter().map(|m| (&*m.name, m)).collect();

    let mut instances = Vec::new();
    match visual_scene(&document) {
        Some(scene) => {
            walk(scene, Matrix4::identity(), 0, &document, &mut instances).map_err(error)?
        }
        None => instances.extend(scene.meshes.iter().map(|m| (&*m.name, Matrix4::identity()))),
    }
    let world = up.to_z_up() * Matrix4::new_scaling(unit);
    let mut mesh = TriMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    for (id, transform) in instances {
        let geometry = geometries.get(id).ok_or_else(|| {
            error(ColladaError::Missing {
                element: "instance_geometry",
                url: id.to_owned(),
            })
        })?;
        let (first_vertex, first_triangle) = (mesh.vertices.len(), mesh.triangles.len());
        append(&mut mesh, geometry, origin)?;
        let transform = world * transform;
        for p in &mut mesh.vertices[first_vertex..] {
            *p = transform.transform_point(p);
        }
        if transform.fixed_view::<3, 3>(0, 0).determinant() < 0.0 {
            mesh.triangles[first_triangle..]
                .iter_mut()
                .for_each(|t| t.swap(1, 2));
        }
    }
    Ok(mesh)
}

/// The first child element of `node` named `name`.
fn child<'a, 'input>(node: Node<'a, 'input>, name: &str) -> Option<Node<'a, 'input>> {
    node.children().find(|n| n.has_tag_name(name))
}

/// The element whose `id` is `url` without its leading `#`.
fn by_url<'a, 'input>(document: &'a Document<'input>, url: &str) -> Option<Node<'a, 'input>> {
    let id = url.strip_prefix('#')?;
    document
        .descendants()
        .find(|n| n.attribute("id") == Some(id))
}

/// The visual scene `<scene><instance_visual_scene>` names, else the first one.
fn visual_scene<'a, 'input>(document: &'a Document<'input>) -> Option<Node<'a, 'input>> {
    let root = document.root_element();
    child(root, "scene")
        .and_then(|s| child(s, "instance_visual_scene")?.attribute("url"))
        .and_then(|url| by_url(document, url))
        .or_else(|| child(child(root, "library_visual_scenes")?, "visual_scene"))
}

/// Collects `(geometry id, transform)` for every `<instance_geometry>` under `node`, whose
/// parent transform is `parent`.
fn walk<'a>(
    node: Node<'a, '_>,
    parent: Matrix4<f64>,
    depth: usize,
    document: &'a Document<'_>,
    instances: &mut Vec<(&'a str, Matrix4<f64>)>,
) -> Result<(), ColladaError> {
    if depth > MAX_DEPTH {
        return Err(ColladaError::TooDeep);
    }
    let transform = parent * local_transform(node)?;
    for element in node.children().filter(Node::is_element) {
        let url = || {
            element.attribute("url").ok_or_else(|| ColladaError::NoUrl {
                element: element.tag_name().name().to_owned(),
            })
        };
        match element.tag_name().name() {
            "node" => walk(element, transform, depth + 1, document, instances)?,
            "instance_node" => {
                let url = url()?;
                let target = by_url(document, url).ok_or_else(|| ColladaError::Missing {
                    element: "instance_node",
                    url: url.to_owned(),
                })?;
                walk(target, transform, depth + 1, document, instances)?;
            }
            "instance_geometry" => {
                let url = url()?;
                instances.push((url.strip_prefix('#').unwrap_or(url), transform));
            }
            _ => {}
        }
    }
    Ok(())
}

/// The product `T_1 · … · T_k` of a node's transform elements in document order (COLLADA
/// post-multiplies them); angles of `<rotate>` are in degrees.
fn local_transform(node: Node<'_, '_>) -> Result<Matrix4<f64>, ColladaError> {
    let mut transform = Matrix4::identity();
    for element in node.children().filter(Node::is_element) {
        let factor = match element.tag_name().name() {
            // COLLADA writes matrices row by row.
            "matrix" => Matrix4::from_row_slice(&numbers::<16>(element)?),
            "translate" => Matrix4::new_translation(&numbers::<3>(element)?.into()),
            "rotate" => {
                let [x, y, z, degrees] = numbers(element)?;
                let axis =
                    Unit::try_new(Vector3::new(x, y, z), 0.0).ok_or(ColladaError::ZeroAxis)?;
                Rotation3::from_axis_angle(&axis, degrees.to_radians()).to_homogeneous()
            }
            "scale" => Matrix4::new_nonuniform_scaling(&numbers::<3>(element)?.into()),
            name @ ("lookat" | "skew") => {
                return Err(ColladaError::Unsupported {
                    transform: name.to_owned(),
                })
            }
            _ => continue,
        };
        transform *= factor;
    }
    Ok(transform)
}

/// The `N` numbers of an element's text.
fn numbers<const N: usize>(element: Node<'_, '_>) -> Result<[f64; N], ColladaError> {
    let name = element.tag_name().name();
    let values = element
        .text()
        .unwrap_or_default()
        .split_whitespace()
        .map(|v| {
            v.parse()
                .map_err(|e: std::num::ParseFloatError| ColladaError::Number {
                    element: "node transform",
                    value: format!("<{name}> {v}"),
                    reason: e.to_string(),
                })
        })
        .collect::<Result<Vec<f64>, ColladaError>>()?;
    values
        .try_into()
        .map_err(|v: Vec<f64>| ColladaError::Count {
            element: name.to_owned(),
            found: v.len(),
            expected: N,
        })
}

/// The `<up_axis>` of a COLLADA document.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum UpAxis {
    X,
    Y,
    Z,
}

/// Reads `<asset><up_axis>`. A document without it is taken as Z up, as mesh-loader takes it
/// (COLLADA's nominal default would be `Y_UP`).
fn up_axis(asset: Option<Node<'_, '_>>) -> Result<UpAxis, ColladaError> {
    let text = asset
        .and_then(|a| child(a, "up_axis"))
        .and_then(|n| n.text())
        .map(str::trim);
    match text {
        None | Some("Z_UP") => Ok(UpAxis::Z),
        Some("Y_UP") => Ok(UpAxis::Y),
        Some("X_UP") => Ok(UpAxis::X),
        Some(other) => Err(ColladaError::UpAxis(other.to_owned())),
    }
}

impl UpAxis {
    /// The rotation to Z-up coordinates, as ROS tools do it: `Y_UP` maps `(x, y, z)` to
    /// `(x, -z, y)` and `X_UP` maps it to `(-z, y, x)`.
    fn to_z_up(self) -> Matrix4<f64> {
        let rotation = match self {
            Self::X => Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0),
            Self::Y => Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0),
            Self::Z => Matrix3::identity(),
        };
        rotation.to_homogeneous()
    }
}
