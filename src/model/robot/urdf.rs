//! URDF -> [`Robot`]: the tree, joints with their limits, mimic chains, mesh paths, hulls.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use super::{
    allowed, AllowReason, ConvexHull, Dof, Drive, Geometry, HullError, Joint, JointKind, Link,
    Robot, RobotError, Shape,
};

/// The most links a URDF may have.
pub const MAX_LINKS: usize = 1000;

pub(super) fn load(path: &Path) -> Result<Robot, RobotError> {
    let path = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let err = |message: String| RobotError::Urdf {
        path: path.clone(),
        message,
    };
    if !path.is_file() {
        return Err(err("no such file".into()));
    }
    let text = std::fs::read_to_string(&path).map_err(|e| err(format!("cannot read: {e}")))?;
    let urdf = urdf_rs::read_from_string(&text)
        .map_err(|e| err(format!("not a valid URDF document: {e}")))?;
    if urdf.links.len() > MAX_LINKS {
        return Err(err(format!(
            "{} links: at most {MAX_LINKS} are supported (a hand has tens); every link gets a \
             hull, samples and barrier terms",
            urdf.links.len()
        )));
    }
    let folder = path.parent().unwrap_or(Path::new(".")).to_path_buf();

    let (link_order, parent_joint_of) = topological_order(&urdf, &err)?;
    let link_index: HashMap<&str, usize> = link_order
        .iter()
        .enumerate()
        .map(|(i, &l)| (urdf.links[l].name.as_str(), i))
        .collect();

    let mut warnings = Vec::new();
    // Joints in the order of their child links.
    let mut joints = Vec::new();
    for &l in &link_order {
        let Some(j) = parent_joint_of[l] else {
            continue;
        };
        joints.push(convert_joint(
            &urdf.joints[j],
            &link_index,
            &mut warnings,
            &err,
        )?);
    }
    let joint_of_child: HashMap<usize, usize> = joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.child, i))
        .collect();
    let dofs = resolve_drives(&urdf, &mut joints, &err)?;

    let mut links = Vec::with_capacity(link_order.len());
    for (i, &l) in link_order.iter().enumerate() {
        let mut link = convert_link(&urdf.links[l], &folder, &path, &err)?;
        link.parent_joint = joint_of_child.get(&i).copied();
        links.push(link);
    }

    let mut robot = Robot {
        name: urdf.name.clone(),
        urdf: path.clone(),
        links,
        joints,
        dofs,
        warnings,
        allowed: Vec::new(),
    };
    robot.allowed = allowed::derive(&robot);
    // A hand whose every pair overlaps has its geometry misplaced (a rigid robot, with nothing
    // to keep apart, may overlap as it likes).
    let checked = super::pairs::non_adjacent_pairs(&robot).len();
    if !robot.dofs.is_empty() && checked >= 2 && robot.allowed.len() == checked {
        return Err(err(format!(
            "every one of the {checked} pairs of non-adjacent links intersects (at the default \
             pose or in nearly every pose): the collision geometry is probably misplaced; check \
             the links' <origin> and mesh `scale` (the hulls must not all overlap)"
        )));
    }
    // An SRDF beside the URDF (same name) is the robot's own word on which pairs may touch.
    let srdf = path.with_extension("srdf");
    if srdf.is_file() {
        for (p, q) in allowed::read_srdf(&robot, &srdf)? {
            robot.allow(p, q, AllowReason::Srdf);
        }
    }
    Ok(robot)
}

/// A URDF link with its geometry and hull (its parent joint is set by the caller).
fn convert_link(
    link: &urdf_rs::Link,
    folder: &Path,
    path: &Path,
    err: &impl Fn(String) -> RobotError,
) -> Result<Link, RobotError> {
    let located = |what: &str| format!("link `{}` {what}", link.name);
    let visual = link
        .visual
        .iter()
        .map(|v| convert_geometry(&v.origin, &v.geometry, folder, &located("visual"), err))
        .collect::<Result<Vec<_>, _>>()?;
    let collision = if link.collision.is_empty() {
        visual.clone()
    } else {
        link.collision
            .iter()
            .map(|c| convert_geometry(&c.origin, &c.geometry, folder, &located("collision"), err))
            .collect::<Result<Vec<_>, _>>()?
    };
    let hull = build_hull(&collision).map_err(|e| match e {
        HullFailure::Mesh(source) => RobotError::Mesh {
            path: path.to_path_buf(),
            link: link.name.clone(),
            source,
        },
        HullFailure::Degenerate(m) => err(format!("link `{}`: {m}", link.name)),
    })?;
    Ok(Link {
        name: link.name.clone(),
        parent_joint: None,
        collision,
        visual,
        hull,
    })
}

/// Orders the links root first, parents before children. Returns the order (indices into
/// `urdf.links`) and, per URDF link, the index of its parent joint.
fn topological_order(
    urdf: &urdf_rs::Robot,
    err: &impl Fn(String) -> RobotError,
) -> Result<(Vec<usize>, Vec<Option<usize>>), RobotError> {
    if urdf.links.is_empty() {
        return Err(err("it has no <link>".into()));
    }
    let mut by_name = HashMap::new();
    for (i, l) in urdf.links.iter().enumerate() {
        if by_name.insert(l.name.as_str(), i).is_some() {
            return Err(err(format!(
                "two links are named `{}`: link names must be unique",
                l.name
            )));
        }
    }
    let find = |name: &str, joint: &str, role: &str| {
        by_name.get(name).copied().ok_or_else(|| {
            err(format!(
                "joint `{joint}` names {role} link `{name}`, which is not defined"
            ))
        })
    };
    let mut parent_joint = vec![None; urdf.links.len()];
    let mut children = vec![Vec::new(); urdf.links.len()];
    let mut joint_names = HashMap::new();
    for (j, joint) in urdf.joints.iter().enumerate() {
        if joint_names.insert(joint.name.as_str(), j).is_some() {
            return Err(err(format!(
                "two joints are named `{}`: joint names must be unique",
                joint.name
            )));
        }
        let p = find(&joint.parent.link, &joint.name, "parent")?;
        let c = find(&joint.child.link, &joint.name, "child")?;
        if let Some(other) = parent_joint[c].replace(j) {
            let other: &urdf_rs::Joint = &urdf.joints[other];
            return Err(err(format!(
                "link `{}` is the child of two joints (`{}` and `{}`): a URDF must be a tree",
                joint.child.link, other.name, joint.name
            )));
        }
        children[p].push(c);
    }
    let roots: Vec<usize> = (0..urdf.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    let root = match roots.as_slice() {
        [r] => *r,
        [] => return Err(err("its joints form a cycle: no link is the root".into())),
        many => {
            let names: Vec<&str> = many.iter().map(|&l| urdf.links[l].name.as_str()).collect();
            return Err(err(format!(
                "it has {} root links ({}): every link but one must be the child of a joint",
                many.len(),
                names.join(", ")
            )));
        }
    };
    let mut order = vec![root];
    let mut next = 0;
    while next < order.len() {
        order.extend(children[order[next]].iter().copied());
        next += 1;
    }
    if order.len() != urdf.links.len() {
        return Err(err(
            "some links are not connected to the root (their joints form a cycle)".into(),
        ));
    }
    Ok((order, parent_joint))
}

fn convert_joint(
    j: &urdf_rs::Joint,
    link_index: &HashMap<&str, usize>,
    warnings: &mut Vec<String>,
    err: &impl Fn(String) -> RobotError,
) -> Result<Joint, RobotError> {
    let at = |what: &str| format!("joint `{}`: {what}", j.name);
    let origin = pose(&j.origin).ok_or_else(|| err(at("<origin> is not finite")))?;
    let kind = match j.joint_type {
        urdf_rs::JointType::Fixed => JointKind::Fixed,
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Revolute,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        ref other => {
            return Err(err(at(&format!(
                "type `{other:?}` is not supported (supported: revolute, continuous, \
                 prismatic, fixed); model it as a chain of those"
            ))))
        }
    };
    let axis = Vector3::from(j.axis.xyz.0);
    let axis = if kind == JointKind::Fixed {
        Vector3::x_axis()
    } else {
        Unit::try_new(axis, 1e-9)
            .filter(|a| a.iter().all(|v| v.is_finite()))
            .ok_or_else(|| {
                err(at(&format!(
                    "<axis xyz> = {:?} is not a usable direction: give a non-zero vector",
                    j.axis.xyz.0
                )))
            })?
    };
    let (mut lower, mut upper) = match j.joint_type {
        urdf_rs::JointType::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
        urdf_rs::JointType::Fixed => (0.0, 0.0),
        _ => (j.limit.lower, j.limit.upper),
    };
    if lower.is_nan() || upper.is_nan() || lower > upper {
        return Err(err(at(&format!(
            "<limit lower=\"{lower}\" upper=\"{upper}\">: lower must not exceed upper"
        ))));
    }
    // URDF's `effort` defaults to 0 when absent, which can only mean "not given".
    let effort = match (kind, j.limit.effort) {
        (JointKind::Fixed, _) => f64::INFINITY,
        (_, 0.0) => f64::INFINITY,
        (_, e) if e > 0.0 => e,
        (_, e) => {
            return Err(err(at(&format!(
                "<limit effort=\"{e}\">: the effort limit must be > 0 (N·m or N), or 0 for none"
            ))))
        }
    };
    let mut drive = Drive::Dof {
        dof: usize::MAX, // assigned in `resolve_drives`
        multiplier: 1.0,
        offset: 0.0,
    };
    if kind == JointKind::Fixed {
        drive = Drive::Locked { value: 0.0 };
    } else if lower == upper && j.mimic.is_none() {
        warnings.push(format!(
            "joint `{}` has no range (lower = upper = {lower}; a missing <limit> reads as 0): \
             it is held at {lower}",
            j.name
        ));
        drive = Drive::Locked { value: lower };
    }
    if kind == JointKind::Fixed {
        lower = 0.0;
        upper = 0.0;
    }
    Ok(Joint {
        name: j.name.clone(),
        kind,
        parent: link_index[j.parent.link.as_str()],
        child: link_index[j.child.link.as_str()],
        origin,
        axis,
        lower,
        upper,
        effort,
        drive,
        mimics: j.mimic.as_ref().map(|m| m.joint.clone()),
    })
}

/// Makes every free, non-mimic joint a [`Dof`] and writes each mimic joint as an affine
/// function of the DOF at the end of its chain; the DOF's bounds are narrowed so that every
/// joint driven by it stays inside its own limits.
fn resolve_drives(
    urdf: &urdf_rs::Robot,
    joints: &mut [Joint],
    err: &impl Fn(String) -> RobotError,
) -> Result<Vec<Dof>, RobotError> {
    let index: HashMap<String, usize> = joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.clone(), i))
        .collect();
    let mimic_of: HashMap<&str, &urdf_rs::Mimic> = urdf
        .joints
        .iter()
        .filter_map(|j| j.mimic.as_ref().map(|m| (j.name.as_str(), m)))
        .collect();

    // DOFs in the URDF's joint order, which is the order a user reads them in.
    let file_order: HashMap<&str, usize> = urdf
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.as_str(), i))
        .collect();
    let mut by_file_order: Vec<usize> = (0..joints.len()).collect();
    by_file_order.sort_by_key(|&i| file_order[joints[i].name.as_str()]);
    let mut dofs = Vec::new();
    for i in by_file_order {
        let j = &mut joints[i];
        if matches!(j.drive, Drive::Dof { .. }) && j.mimics.is_none() {
            j.drive = Drive::Dof {
                dof: dofs.len(),
                multiplier: 1.0,
                offset: 0.0,
            };
            dofs.push(Dof {
                name: j.name.clone(),
                joint: i,
                lower: j.lower,
                upper: j.upper,
            });
        }
    }

    for i in 0..joints.len() {
        if joints[i].mimics.is_none() || joints[i].kind == JointKind::Fixed {
            continue;
        }
        let (leader, multiplier, offset) = mimic_chain(i, joints, &mimic_of, &index, err)?;
        joints[i].drive = match joints[leader].drive {
            Drive::Locked { value } => Drive::Locked {
                value: multiplier * value + offset,
            },
            Drive::Dof { dof, .. } => Drive::Dof {
                dof,
                multiplier,
                offset,
            },
        };
        narrow_bounds(&joints[i], &mut dofs, err)?;
    }
    Ok(dofs)
}

/// Follows the mimic chain from joint `i` to the first joint that mimics nothing: returns that
/// leader and `(multiplier, offset)` with `value(i) = multiplier * value(leader) + offset`.
fn mimic_chain(
    i: usize,
    joints: &[Joint],
    mimic_of: &HashMap<&str, &urdf_rs::Mimic>,
    index: &HashMap<String, usize>,
    err: &impl Fn(String) -> RobotError,
) -> Result<(usize, f64, f64), RobotError> {
    let (mut multiplier, mut offset) = (1.0, 0.0);
    let mut current = i;
    let mut seen = vec![i];
    while let Some(m) = mimic_of.get(joints[current].name.as_str()) {
        let leader = *index.get(&m.joint).ok_or_else(|| {
            err(format!(
                "joint `{}` mimics joint `{}`, which does not exist",
                joints[current].name, m.joint
            ))
        })?;
        let (a, b) = (m.multiplier.unwrap_or(1.0), m.offset.unwrap_or(0.0));
        if !a.is_finite() || !b.is_finite() {
            return Err(err(format!(
                "joint `{}`: <mimic multiplier=\"{a}\" offset=\"{b}\"> must be finite",
                joints[current].name
            )));
        }
        // value(current) = a * value(leader) + b
        offset += multiplier * b;
        multiplier *= a;
        if seen.contains(&leader) {
            return Err(err(format!(
                "joint `{}`: its <mimic> chain loops back on itself",
                joints[i].name
            )));
        }
        seen.push(leader);
        current = leader;
    }
    Ok((current, multiplier, offset))
}

/// Keeps a mimic joint inside its own limits by narrowing the bounds of the DOF it follows.
fn narrow_bounds(
    joint: &Joint,
    dofs: &mut [Dof],
    err: &impl Fn(String) -> RobotError,
) -> Result<(), RobotError> {
    let Drive::Dof {
        dof,
        multiplier,
        offset,
    } = joint.drive
    else {
        return Ok(());
    };
    let (lo, hi) = (joint.lower, joint.upper);
    let has_range = lo < hi; // false for NaN limits too
    if multiplier == 0.0 || !has_range {
        return Ok(());
    }
    let (a, b) = ((lo - offset) / multiplier, (hi - offset) / multiplier);
    let d = &mut dofs[dof];
    d.lower = d.lower.max(a.min(b));
    d.upper = d.upper.min(a.max(b));
    if d.lower > d.upper + 1e-12 {
        return Err(err(format!(
            "joint `{}` mimics `{}` with limits that no value of `{}` satisfies together with \
             its own: check the <limit> and <mimic> elements",
            joint.name, d.name, d.name
        )));
    }
    d.upper = d.upper.max(d.lower);
    Ok(())
}

fn pose(p: &urdf_rs::Pose) -> Option<Isometry3<f64>> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, ya] = p.rpy.0;
    if ![x, y, z, r, pi, ya].iter().all(|v| v.is_finite()) {
        return None;
    }
    // URDF: RPY = Rz(yaw) Ry(pitch) Rx(roll), which is nalgebra's from_euler_angles.
    Some(Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, pi, ya),
    ))
}

fn convert_geometry(
    origin: &urdf_rs::Pose,
    geometry: &urdf_rs::Geometry,
    folder: &Path,
    located: &str,
    err: &impl Fn(String) -> RobotError,
) -> Result<Geometry, RobotError> {
    let origin = pose(origin).ok_or_else(|| err(format!("{located}: <origin> is not finite")))?;
    let positive = |what: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(err(format!(
                "{located}: {what} = {v} must be a finite number > 0 (m)"
            )))
        }
    };
    let shape = match geometry {
        urdf_rs::Geometry::Box { size } => Shape::Box {
            size: Vector3::new(
                positive("box size x", size.0[0])?,
                positive("box size y", size.0[1])?,
                positive("box size z", size.0[2])?,
            ),
        },
        urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
            radius: positive("cylinder radius", *radius)?,
            length: positive("cylinder length", *length)?,
        },
        urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule {
            radius: positive("capsule radius", *radius)?,
            length: positive("capsule length", *length)?,
        },
        urdf_rs::Geometry::Sphere { radius } => Shape::Sphere {
            radius: positive("sphere radius", *radius)?,
        },
        urdf_rs::Geometry::Mesh { filename, scale } => {
            let scale = scale.as_ref().map_or([1.0; 3], |s| s.0);
            if !scale.iter().all(|v| v.is_finite() && *v != 0.0) {
                return Err(err(format!(
                    "{located}: mesh `{filename}` has scale {scale:?}: every component must be \
                     finite and non-zero"
                )));
            }
            Shape::Mesh {
                path: resolve_mesh_path(filename, folder)
                    .map_err(|m| err(format!("{located}: mesh `{filename}`: {m}")))?,
                scale: Vector3::from(scale),
            }
        }
    };
    Ok(Geometry { origin, shape })
}

/// Resolves a URDF mesh reference: `package://NAME/rest`, `file://` URIs, absolute paths, and
/// paths relative to the URDF's folder. A package NAME is searched in the URDF's folder and its
/// parents, then in the folders of `ROS_PACKAGE_PATH` (colon-separated, as ROS reads it): a
/// folder called NAME there (or the folder itself), else a folder whose `package.xml` declares
/// NAME (ROS packages need not be named like their folder).
pub(super) fn resolve_mesh_path(filename: &str, folder: &Path) -> Result<PathBuf, MeshPathError> {
    if let Some(rest) = filename.strip_prefix("package://") {
        let (package, inner) = rest.split_once('/').ok_or(MeshPathError::BadPackageUri)?;
        let ros_roots: Vec<PathBuf> = std::env::var_os("ROS_PACKAGE_PATH")
            .map(|paths| std::env::split_paths(&paths).collect())
            .unwrap_or_default();
        let roots = || {
            folder
                .ancestors()
                .map(Path::to_path_buf)
                .chain(ros_roots.iter().cloned())
        };
        let by_name = roots().flat_map(|dir| {
            [dir.join(package), dir.to_path_buf()]
                .into_iter()
                .filter(|d| d.file_name().is_some_and(|n| n == package))
        });
        let by_manifest = roots().flat_map(|dir| {
            let children = std::fs::read_dir(&dir).into_iter().flatten().flatten();
            std::iter::once(dir.clone())
                .chain(children.map(|e| e.path()))
                .filter(|d| declares_package(d, package))
        });
        let mut searched = Vec::new();
        for root in by_name.chain(by_manifest) {
            let full = root.join(inner);
            if full.is_file() {
                return Ok(full);
            }
            searched.push(full.display().to_string());
        }
        return Err(MeshPathError::PackageNotFound {
            package: package.to_owned(),
            tried: if searched.is_empty() {
                "no folder of that name or with that package.xml".to_string()
            } else {
                searched.join(", ")
            },
        });
    }
    let plain = filename.strip_prefix("file://").unwrap_or(filename);
    let full = folder.join(plain);
    if full.is_file() {
        Ok(full)
    } else {
        Err(MeshPathError::NoSuchFile(full))
    }
}

/// Why a URDF mesh reference does not lead to a file.
#[derive(Debug, thiserror::Error)]
pub(super) enum MeshPathError {
    #[error("a package:// reference must be package://NAME/path/to/mesh")]
    BadPackageUri,
    #[error(
        "package `{package}` with this file was not found in the URDF's folder, its parents or \
         ROS_PACKAGE_PATH (tried: {tried}); put the package folder `{package}` beside or above \
         the URDF, add its parent folder to ROS_PACKAGE_PATH, or use a path relative to the URDF"
    )]
    PackageNotFound { package: String, tried: String },
    #[error("no such file {} (relative paths start at the URDF's folder)", .0.display())]
    NoSuchFile(PathBuf),
}

/// Whether `dir/package.xml` declares `<name>package</name>`.
fn declares_package(dir: &Path, package: &str) -> bool {
    std::fs::read_to_string(dir.join("package.xml"))
        .is_ok_and(|xml| xml.contains(&format!("<name>{package}</name>")))
}

enum HullFailure {
    Mesh(crate::model::mesh::MeshError),
    Degenerate(HullError),
}

fn build_hull(geometry: &[Geometry]) -> Result<Option<ConvexHull>, HullFailure> {
    if geometry.is_empty() {
        return Ok(None);
    }
    let mut points = Vec::new();
    for g in geometry {
        points.extend(g.hull_points().map_err(HullFailure::Mesh)?);
    }
    ConvexHull::from_points(&points)
        .map(Some)
        .map_err(HullFailure::Degenerate)
}
