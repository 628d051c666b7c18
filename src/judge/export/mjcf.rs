//! A grasp as a MuJoCo MJCF scene, to check in simulation that it holds
//! (`tools/hold_in_mujoco.py`).
//!
//! The scene, in the planning frame (the object frame, SI units, radians):
//!
//! - the hand as a body tree, one body per link (named as the link, unless MuJoCo's scene has a
//!   body of that name already: `world`, `object`), each with its convex hull as a mesh geom (MuJoCo
//!   collides meshes by their convex hulls, so this is exactly the planner's link geometry); the
//!   root body has no joint, so it is welded to the world at the planned base pose; every moving
//!   joint is a hinge or slide with its axis and limits, every mimic joint is tied to its DOF by
//!   an `<equality><joint>` constraint (`q = offset + multiplier q_dof`), and every independent
//!   DOF has a position actuator (force range = its URDF effort). Hand bodies have gravity
//!   compensation: only the object feels gravity. Links collide with each other as in the
//!   planner: adjacent links (parent and child, or joined through links without geometry) are
//!   excluded.
//! - the object as a free body with the given mass (inertia of the uniform solid), colliding by
//!   convex tiles that follow its exact surface from inside ([`super::tiles`]: hulls of small
//!   surface patches extruded inward, none more than `tolerance` outside the surface, so a
//!   grasp that touches the mesh starts without overlap), written inline as mesh vertices and
//!   faces, with the whole mesh as a visual-only geom;
//! - a keyframe `grasp` with the planned joint values (qpos) and actuator targets (ctrl), and the
//!   custom numeric `grasp_closing`: per actuator +1 or -1 when raising its target closes the hand
//!   on the object (the contacts it drives move into the object), 0 otherwise.
//!
//! Every file (the XML and one OBJ per link hull and for the object's visual mesh beside it,
//! named `<stem>.<mesh>.obj`) is written whole with [`write_atomically`], the XML last, so a
//! scene on disk always finds its meshes.
//!
//! ## Simulation parameters, and why
//!
//! The physics is plain: the object feels gravity and the contact forces, nothing else (no weld,
//! no equality on it, no added force). The values are [`MjcfOptions::new`]'s defaults:
//!
//! - time step 1 ms, `implicitfast` integrator (stable with the stiff servos below);
//! - contacts: Coulomb friction `friction` on every geom, `condim` 3 (sliding friction only: no
//!   torsional or rolling friction, which the static hold test does not count either),
//!   elliptic cones with `impratio` 10 (MuJoCo's advice for grasping: the friction constraints
//!   are made harder than the normal ones, so a static load creeps less), `solref` 0.004 1 (a
//!   4 ms contact time constant, twice MuJoCo's stability bound of two time steps, critically
//!   damped) and `solimp` 0.95 0.99 0.001 (impedance from 0.95 to 0.99 over 1 mm of
//!   penetration: stiff contacts that overlap by a fraction of a millimetre under the squeeze),
//!   `multiccd` for several contact points between two convex shapes that touch flat;
//! - actuators: position servos with `kp` 50 N·m/rad (a 0.1 rad squeeze past the contact
//!   commands 5 N·m), their force clamped to the URDF `effort` of the joint (`forcerange`; the
//!   bundled Barrett's 30 N·m is nominal, see robots/barrett/README.md), joint damping 2
//!   N·m·s/rad and armature 0.05 kg·m² (servo damping ratio `2 / (2 sqrt(50 · 0.05))` = 0.63,
//!   time constant `sqrt(0.05 / 50)` = 32 ms, at least 30 steps);
//! - the hand's bodies have gravity compensation: the URDF's inertials are placeholders, so the
//!   links get the inertia of their hulls at [`LINK_DENSITY`], and their weight, which a real
//!   arm's controller would carry, would only load the finger servos of a base that is fixed.

use std::collections::HashSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Point3};
use parry3d_f64::mass_properties::MassProperties;

use super::tiles::{surface_tiles, TileError, TileParams, Tiling};
use crate::judge::contacts::{contact_set, ContactError, ContactRule};
use crate::judge::hold::GRAVITY;
use crate::judge::mass::ObjectMass;
use crate::judge::result_file::{GraspFile, ResultFileError};
use crate::judge::squeeze::{closing_directions, SERVO_KP};
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::mesh::{NormalizedMesh, TriMesh};
use crate::model::robot::pairs::collision_pairs;
use crate::model::robot::{Drive, JointKind, Robot};
use crate::util::atomic_write::write_atomically;

/// Density given to the link hulls for their (nominal) inertia, kg/m³; the hand is gravity
/// compensated and position controlled, so it only sets the servo dynamics.
const LINK_DENSITY: f64 = 1000.0;

/// What the exported scene needs besides the grasp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MjcfOptions {
    /// Object mass, kg (> 0).
    pub mass: f64,
    /// Coulomb friction coefficient of every geom (MuJoCo takes the larger of a pair's).
    pub friction: f64,
    /// Contact tolerance for the closing directions, m.
    pub contact_tolerance: f64,
    /// Position gain of the actuators, N·m/rad (or N/m).
    pub kp: f64,
    /// Joint damping, N·m·s/rad, and armature, kg·m² (servo stability).
    pub damping: f64,
    pub armature: f64,
    /// How the object's surface is cut into convex tiles.
    pub tiles: TileParams,
}

impl MjcfOptions {
    /// The options for an object of `mass` (kg) with friction `friction`: 1 mm contact
    /// tolerance, kp 50 N·m/rad (5 N·m for a 0.1 rad squeeze), damping 2, armature 0.05, the
    /// default tiles (see the module documentation for why).
    pub fn new(mass: f64, friction: f64) -> MjcfOptions {
        MjcfOptions {
            mass,
            friction,
            contact_tolerance: 0.001,
            kp: SERVO_KP,
            damping: 2.0,
            armature: 0.05,
            tiles: TileParams::default(),
        }
    }
}

/// What was written.
#[derive(Clone, Debug, PartialEq)]
pub struct MjcfExport {
    /// The MJCF file.
    pub xml: PathBuf,
    /// The mesh files beside it.
    pub meshes: Vec<PathBuf>,
    /// Number of convex parts (tiles) of the object.
    pub object_parts: usize,
    /// The largest measured distance of a tile point outside the object surface, m.
    pub object_max_outside: f64,
    /// Object triangles that got no tile (see [`super::tiles::Tiling::uncovered`]).
    pub object_uncovered: usize,
    /// Per independent DOF, the closing direction (+1, -1 or 0) written as `grasp_closing`.
    pub closing: Vec<f64>,
}

#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error("MJCF export: cannot write {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("MJCF export: {0}")]
    Invalid(String),
    #[error("MJCF export: {0}")]
    Contacts(#[from] ContactError),
    #[error("MJCF export: {0}")]
    Tiles(#[from] TileError),
    #[error(transparent)]
    ResultFile(#[from] Box<ResultFileError>),
}

/// Writes the MJCF scene of the grasp of `robot` at `cfg` on `object` (planning frame) to
/// `out` (see the module documentation).
pub fn export_mjcf(
    robot: &Robot,
    object: &NormalizedMesh,
    cfg: &Configuration,
    options: &MjcfOptions,
    out: &Path,
) -> Result<MjcfExport, ExportError> {
    if !(options.mass.is_finite() && options.mass > 0.0) {
        return Err(ExportError::Invalid(format!(
            "the object mass {} kg must be finite and > 0",
            options.mass
        )));
    }
    let mass = ObjectMass::of(object)
        .ok_or_else(|| ExportError::Invalid("the object mesh encloses no volume".into()))?;
    let poses = link_poses(robot, cfg);
    let contacts = contact_set(
        robot,
        &poses,
        &object.mesh,
        &ContactRule::with_tolerance(options.contact_tolerance),
    )?
    .contacts;
    let closing = closing_directions(robot, cfg, &contacts);
    let tiling = surface_tiles(&object.mesh, &options.tiles)?;

    // The meshes first, the scene that names them last: a scene on disk is always complete.
    let mut files = MeshFiles::beside(out);
    std::fs::create_dir_all(&files.folder).map_err(|source| ExportError::Io {
        path: files.folder.clone(),
        source,
    })?;
    let assets = assets(robot, object, &tiling, &mut files)?;
    let scene = Scene {
        robot,
        cfg,
        options,
        bodies: body_names(robot),
    };
    let text = scene.document(&assets, &mass, tiling.tiles.len(), &closing);
    write_file(out, &text)?;
    Ok(MjcfExport {
        xml: out.to_path_buf(),
        meshes: files.written,
        object_parts: tiling.tiles.len(),
        object_max_outside: tiling.max_outside,
        object_uncovered: tiling.uncovered,
        closing,
    })
}

/// The mesh files of a scene, named `<stem>.<tag>.obj` beside it.
struct MeshFiles {
    stem: String,
    folder: PathBuf,
    written: Vec<PathBuf>,
}

impl MeshFiles {
    fn beside(scene: &Path) -> MeshFiles {
        MeshFiles {
            stem: scene
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "grasp".into()),
            folder: scene.parent().unwrap_or(Path::new("")).to_path_buf(),
            written: Vec::new(),
        }
    }

    /// Writes `mesh` as `<stem>.<tag>.obj`; returns the file name (relative to the scene).
    fn write(&mut self, tag: &str, mesh: &TriMesh) -> Result<String, ExportError> {
        let file = format!("{}.{tag}.obj", self.stem);
        let path = self.folder.join(&file);
        write_file(&path, &obj_text(mesh))?;
        self.written.push(path);
        Ok(file)
    }
}

/// The `<asset>` content: a mesh file per link hull, the object's tiles inline, and the
/// object's visual mesh file.
fn assets(
    robot: &Robot,
    object: &NormalizedMesh,
    tiling: &Tiling,
    files: &mut MeshFiles,
) -> Result<String, ExportError> {
    let mut assets = String::new();
    for (i, link) in robot.links.iter().enumerate() {
        if let Some(hull) = &link.hull {
            // The index keeps file names distinct when names differ only in unsafe characters.
            let file = files.write(&format!("link{i}_{}", file_safe(&link.name)), &hull.mesh)?;
            let _ = writeln!(
                assets,
                r#"    <mesh name="{}" file="{}"/>"#,
                xml(&format!("hull_{}", link.name)),
                xml(&file)
            );
        }
    }
    for (i, tile) in tiling.tiles.iter().enumerate() {
        let _ = writeln!(
            assets,
            r#"    <mesh name="object_part{i}" vertex="{}" face="{}"/>"#,
            inline_vertices(tile),
            inline_faces(tile)
        );
    }
    let file = files.write("object", &object.mesh)?;
    let _ = writeln!(
        assets,
        r#"    <mesh name="object_visual" file="{}"/>"#,
        xml(&file)
    );
    Ok(assets)
}

/// `grasp-viz export mjcf RESULT.json OUT.xml`: the grasp of a result file with the mass
/// `density × volume` (default density 500 kg/m³) and the file's friction unless given.
pub fn export_mjcf_from_result(
    result: &Path,
    out: &Path,
    friction: Option<f64>,
    density: Option<f64>,
) -> Result<MjcfExport, ExportError> {
    let grasp = GraspFile::load(result).map_err(Box::new)?;
    let params = grasp.default_params();
    let mass = ObjectMass::of(&grasp.object)
        .ok_or_else(|| ExportError::Invalid("the object mesh encloses no volume".into()))?;
    let mut options = MjcfOptions::new(
        density.unwrap_or(params.density) * mass.volume,
        friction.unwrap_or(params.friction),
    );
    options.contact_tolerance = params.contact_tolerance;
    export_mjcf(
        &grasp.robot,
        &grasp.object,
        &grasp.configuration,
        &options,
        out,
    )
}

struct Scene<'a> {
    robot: &'a Robot,
    cfg: &'a Configuration,
    options: &'a MjcfOptions,
    /// Per link, its body's name ([`body_names`]).
    bodies: Vec<String>,
}

/// The body names MuJoCo's scene already uses: its world body's and the object's.
const TAKEN_BODY_NAMES: [&str; 2] = ["world", "object"];

/// Per link of `robot`, the name of its body: the link's own, or, for a link named as a body
/// MuJoCo's scene has already ([`TAKEN_BODY_NAMES`]; many URDFs root the hand at a link called
/// `world`), the link's name behind as many `hand_` as make it unique.
fn body_names(robot: &Robot) -> Vec<String> {
    let mut taken: HashSet<String> = TAKEN_BODY_NAMES.iter().map(|n| n.to_string()).collect();
    let own: HashSet<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
    robot
        .links
        .iter()
        .map(|link| {
            let mut name = link.name.clone();
            if TAKEN_BODY_NAMES.contains(&name.as_str()) {
                while taken.contains(&name) || own.contains(name.as_str()) {
                    name.insert_str(0, "hand_");
                }
            }
            taken.insert(name.clone());
            name
        })
        .collect()
}

impl Scene<'_> {
    fn document(&self, assets: &str, mass: &ObjectMass, parts: usize, closing: &[f64]) -> String {
        let o = self.options;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "<mujoco model=\"{}\">\n  <compiler angle=\"radian\" autolimits=\"true\" \
             inertiafromgeom=\"false\"/>\n  <option timestep=\"0.001\" gravity=\"0 0 -{GRAVITY}\" \
             integrator=\"implicitfast\" cone=\"elliptic\" impratio=\"10\">\n    \
             <flag multiccd=\"enable\"/>\n  </option>\n  <default>\n    \
             <geom friction=\"{} 0.005 0.0001\" condim=\"3\" solref=\"0.004 1\" \
             solimp=\"0.95 0.99 0.001\"/>\n    <joint damping=\"{}\" armature=\"{}\"/>\n  \
             </default>\n  <asset>\n{assets}  </asset>\n  <worldbody>",
            xml(&format!("grasp-viz: {}", self.robot.name)),
            o.friction,
            o.damping,
            o.armature
        );
        let mut qpos = Vec::new();
        self.body(&mut s, 0, 2, &mut qpos);
        self.object(&mut s, mass, parts);
        s.push_str("  </worldbody>\n");
        self.exclusions(&mut s);
        self.couplings(&mut s);
        qpos.extend([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
        let _ = writeln!(
            s,
            "  <keyframe>\n    <key name=\"grasp\" qpos=\"{}\" ctrl=\"{}\"/>\n  </keyframe>",
            numbers(&qpos),
            numbers(&self.cfg.q)
        );
        if !closing.is_empty() {
            let _ = writeln!(
                s,
                "  <custom>\n    <numeric name=\"grasp_closing\" data=\"{}\"/>\n  </custom>",
                numbers(closing)
            );
        }
        s.push_str("</mujoco>\n");
        s
    }

    /// Writes link `l` and its subtree; the joint values go to `qpos` in MuJoCo's order (bodies
    /// depth first as written).
    fn body(&self, s: &mut String, l: usize, depth: usize, qpos: &mut Vec<f64>) {
        let robot = self.robot;
        let link = &robot.links[l];
        let pad = "  ".repeat(depth);
        let (frame, joint) = match link.parent_joint {
            None => (self.cfg.base, None),
            Some(j) => {
                let joint = &robot.joints[j];
                match (joint.kind, joint.drive) {
                    (JointKind::Fixed, _) => (joint.origin, None),
                    (_, Drive::Locked { value }) => (joint.transform(value), None),
                    _ => (joint.origin, Some(joint)),
                }
            }
        };
        let _ = writeln!(
            s,
            "{pad}<body name=\"{}\" {} gravcomp=\"1\">",
            xml(&self.bodies[l]),
            placement(&frame)
        );
        if let Some(joint) = joint {
            let kind = if joint.kind == JointKind::Prismatic {
                "slide"
            } else {
                "hinge"
            };
            let range = if joint.lower.is_finite() && joint.upper.is_finite() {
                format!(" range=\"{} {}\"", joint.lower, joint.upper)
            } else {
                String::new()
            };
            let _ = writeln!(
                s,
                "{pad}  <joint name=\"{}\" type=\"{kind}\" axis=\"{}\"{range}/>",
                xml(&joint.name),
                numbers(joint.axis.as_slice())
            );
            qpos.push(joint.value(&self.cfg.q));
        }
        match &link.hull {
            Some(hull) => {
                let props = MassProperties::from_trimesh(
                    LINK_DENSITY,
                    &hull.mesh.vertices,
                    &hull.mesh.triangles,
                );
                let _ = writeln!(
                    s,
                    "{pad}  {}\n{pad}  <geom name=\"{}\" type=\"mesh\" mesh=\"{}\"/>",
                    inertial(&props.local_com, props.mass(), &props),
                    xml(&link.name),
                    xml(&format!("hull_{}", link.name))
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "{pad}  <inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-8 1e-8 1e-8\"/>"
                );
            }
        }
        for joint in robot.joints.iter().filter(|j| j.parent == l) {
            self.body(s, joint.child, depth + 1, qpos);
        }
        let _ = writeln!(s, "{pad}</body>");
    }

    fn object(&self, s: &mut String, mass: &ObjectMass, parts: usize) {
        let m = self.options.mass;
        let inertia = mass.principal_inertia * (m / mass.volume);
        let q = mass.principal_frame.quaternion();
        let _ = writeln!(
            s,
            "    <body name=\"object\" pos=\"0 0 0\">\n      <freejoint name=\"object\"/>\n      \
             <inertial pos=\"{}\" quat=\"{} {} {} {}\" mass=\"{m}\" diaginertia=\"{}\"/>",
            numbers(mass.centre.coords.as_slice()),
            q.w,
            q.i,
            q.j,
            q.k,
            numbers(inertia.as_slice())
        );
        for i in 0..parts {
            let _ = writeln!(
                s,
                "      <geom name=\"object_part{i}\" type=\"mesh\" mesh=\"object_part{i}\"/>"
            );
        }
        let _ = writeln!(
            s,
            "      <geom name=\"object_visual\" type=\"mesh\" mesh=\"object_visual\" \
             contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n    </body>"
        );
    }

    /// The planner's self-collision model: only the pairs it keeps apart collide
    /// ([`collision_pairs`]: non-adjacent, and not allowed to touch). MuJoCo filters parent-child pairs itself, but not when the
    /// parent is welded to the world, as the root is here.
    fn exclusions(&self, s: &mut String) {
        let robot = self.robot;
        let colliding = collision_pairs(robot);
        let mut pairs = String::new();
        for p in 0..robot.links.len() {
            for q in p + 1..robot.links.len() {
                let both = robot.links[p].hull.is_some() && robot.links[q].hull.is_some();
                if both && !colliding.contains(&(p, q)) {
                    let _ = writeln!(
                        pairs,
                        "    <exclude body1=\"{}\" body2=\"{}\"/>",
                        xml(&self.bodies[p]),
                        xml(&self.bodies[q])
                    );
                }
            }
        }
        if !pairs.is_empty() {
            let _ = write!(s, "  <contact>\n{pairs}  </contact>\n");
        }
    }

    /// The mimic couplings as equality constraints and the actuators.
    fn couplings(&self, s: &mut String) {
        let robot = self.robot;
        let mut equality = String::new();
        for joint in &robot.joints {
            if let (
                Some(_),
                Drive::Dof {
                    dof,
                    multiplier,
                    offset,
                },
            ) = (&joint.mimics, joint.drive)
            {
                let _ = writeln!(
                    equality,
                    "    <joint joint1=\"{}\" joint2=\"{}\" polycoef=\"{offset} {multiplier} 0 0 0\"/>",
                    xml(&joint.name),
                    xml(&robot.dofs[dof].name)
                );
            }
        }
        if !equality.is_empty() {
            let _ = write!(s, "  <equality>\n{equality}  </equality>\n");
        }
        if robot.dofs.is_empty() {
            return;
        }
        s.push_str("  <actuator>\n");
        for dof in &robot.dofs {
            let mut limits = String::new();
            if dof.lower.is_finite() && dof.upper.is_finite() {
                let _ = write!(limits, " ctrlrange=\"{} {}\"", dof.lower, dof.upper);
            }
            let effort = robot.joints[dof.joint].effort;
            if effort.is_finite() {
                let _ = write!(limits, " forcerange=\"{} {effort}\"", -effort);
            }
            let _ = writeln!(
                s,
                "    <position name=\"{}\" joint=\"{}\" kp=\"{}\"{limits}/>",
                xml(&dof.name),
                xml(&dof.name),
                self.options.kp
            );
        }
        s.push_str("  </actuator>\n");
    }
}

fn inertial(com: &Point3<f64>, mass: f64, props: &MassProperties) -> String {
    let q = props.principal_inertia_local_frame.quaternion();
    format!(
        "<inertial pos=\"{}\" quat=\"{} {} {} {}\" mass=\"{mass}\" diaginertia=\"{}\"/>",
        numbers(com.coords.as_slice()),
        q.w,
        q.i,
        q.j,
        q.k,
        numbers(props.principal_inertia().as_slice())
    )
}

/// `pos="x y z" quat="w x y z"` of a pose.
fn placement(pose: &Isometry3<f64>) -> String {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion();
    format!(
        "pos=\"{} {} {}\" quat=\"{} {} {} {}\"",
        t.x, t.y, t.z, q.w, q.i, q.j, q.k
    )
}

fn numbers(values: &[f64]) -> String {
    values
        .iter()
        .map(f64::to_string)
        .collect::<Vec<_>>()
        .join(" ")
}

/// A mesh as Wavefront OBJ text (1-based indices, counter-clockwise seen from outside).
fn obj_text(mesh: &TriMesh) -> String {
    let mut s = String::new();
    for v in &mesh.vertices {
        let _ = writeln!(s, "v {} {} {}", v.x, v.y, v.z);
    }
    for t in &mesh.triangles {
        let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    s
}

/// A tile's vertices as MJCF inline `vertex` data, to 10 nm (MuJoCo stores them as `f32`,
/// 15 nm at 0.15 m).
fn inline_vertices(mesh: &TriMesh) -> String {
    let mut s = String::new();
    for v in &mesh.vertices {
        let _ = write!(s, "{:.8} {:.8} {:.8} ", v.x, v.y, v.z);
    }
    s.pop();
    s
}

/// A tile's triangles as MJCF inline `face` data (0-based, counter-clockwise from outside).
fn inline_faces(mesh: &TriMesh) -> String {
    let mut s = String::new();
    for t in &mesh.triangles {
        let _ = write!(s, "{} {} {} ", t[0], t[1], t[2]);
    }
    s.pop();
    s
}

/// XML attribute text.
fn xml(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A name usable in a file name: letters, digits, `-`, `_`; anything else becomes `_`.
fn file_safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

fn write_file(path: &Path, text: &str) -> Result<(), ExportError> {
    write_atomically(path, text).map_err(|source| ExportError::Io {
        path: path.to_path_buf(),
        source,
    })
}
