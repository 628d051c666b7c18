//! Writes the Shadow Dexterous Hand description in `robots/shadow/`: one simplified convex hull
//! per link shape (`hulls/*.obj`) and the two URDFs that use them.
//!
//! ```text
//! cargo run --release --example generate_shadow_hulls            # fixture beside the clone
//! cargo run --release --example generate_shadow_hulls -- URDF    # the dex-urdf file elsewhere
//! ```
//!
//! The input is the dex-urdf `shadow_hand_right.urdf` (Apache-2.0, Shadow Robot Company; in
//! `../shared/fixtures/robots/shadow_hand_dexurdf/`), read with the crate's own loader: each
//! link's hull is the convex hull of its collision elements (boxes, cylinders and spheres
//! polygonised to 0.1 mm, collision meshes at their URDF scale). That hull (hundreds of
//! vertices for a sphere or a mesh) is simplified by greedy farthest-point insertion: start from
//! a tetrahedron of extreme vertices and add, one at a time, the original hull vertex farthest
//! outside the current hull, until none is more than [`TOLERANCE`] outside or the hull has
//! [`MAX_VERTICES`] vertices. The result lies inside the original hull, and every point of the
//! original is within the reported error of it. Only these hulls are written, never the
//! original meshes.
//!
//! The URDFs are written from the joint table below (hand-kinematics.md section 2.1, with the
//! dex-urdf joint names, effort and velocity limits). Inertials are nominal: the upstream masses
//! (distal masses without dex-urdf's tenfold enlargement) spread uniformly over our hull.
//!
//! Deterministic: fixed tables, no randomness, fixed number formatting; a second run writes the
//! same bytes. Files are written whole (temporary file, then rename).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use grasp_viz::model::robot::Robot;
use grasp_viz::util::atomic_write::write_atomically;
use nalgebra::Point3;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::{ConvexPolyhedron, Shape};

/// Largest vertex count of a simplified hull.
const MAX_VERTICES: usize = 48;
/// Simplification stops once no original hull vertex is farther than this outside (m).
const TOLERANCE: f64 = 2e-4;

/// A link shape: the hull file, the dex-urdf link it is taken from, and its nominal mass (kg).
struct Part {
    file: &'static str,
    fixture_link: &'static str,
    mass: f64,
}

const PARTS: [Part; 10] = [
    part("palm", "palm", 0.3),
    part("knuckle", "ffknuckle", 0.008),
    part("proximal", "ffproximal", 0.030),
    part("middle", "ffmiddle", 0.017),
    // dex-urdf enlarges the distal masses tenfold for PhysX (0.12, 0.16): the real ones.
    part("distal", "ffdistal", 0.012),
    part("lfmetacarpal", "lfmetacarpal", 0.030),
    part("thproximal", "thproximal", 0.040),
    part("thhub", "thhub", 0.005),
    part("thmiddle", "thmiddle", 0.020),
    part("thdistal", "thdistal", 0.016),
];

const fn part(file: &'static str, fixture_link: &'static str, mass: f64) -> Part {
    Part {
        file,
        fixture_link,
        mass,
    }
}

const DEG: f64 = std::f64::consts::PI / 180.0;

/// One URDF joint: `Some(limits)` for revolute joints (lower, upper, effort N m, velocity rad/s).
struct JointRow {
    name: String,
    parent: String,
    child: String,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: [f64; 3],
    limits: Option<[f64; 4]>,
}

fn revolute(name: &str, parent: &str, child: &str, xyz: [f64; 3], axis: [f64; 3]) -> JointRow {
    JointRow {
        name: name.into(),
        parent: parent.into(),
        child: child.into(),
        xyz,
        rpy: [0.0; 3],
        axis,
        limits: None,
    }
}

impl JointRow {
    fn rpy(mut self, rpy: [f64; 3]) -> Self {
        self.rpy = rpy;
        self
    }

    fn limits(mut self, lower_deg: f64, upper_deg: f64, effort: f64, velocity: f64) -> Self {
        self.limits = Some([lower_deg * DEG, upper_deg * DEG, effort, velocity]);
        self
    }
}

/// J4 (spread) to the tip of a finger whose knuckle hangs on `parent` at `xyz`; J4 turns about
/// `j4_axis` (FF, MF: -y; RF, LF: +y). Effort 2 N m and velocity 2 rad/s on every finger joint.
fn finger(f: &str, parent: &str, xyz: [f64; 3], rpy: [f64; 3], j4_axis: f64) -> Vec<JointRow> {
    let (u, l) = (f.to_uppercase(), f.to_lowercase());
    let link = |s: &str| format!("{l}{s}");
    let x = [1.0, 0.0, 0.0];
    vec![
        revolute(
            &format!("{u}J4"),
            parent,
            &link("knuckle"),
            xyz,
            [0.0, j4_axis, 0.0],
        )
        .rpy(rpy)
        .limits(-20.0, 20.0, 2.0, 2.0),
        revolute(
            &format!("{u}J3"),
            &link("knuckle"),
            &link("proximal"),
            [0.0; 3],
            x,
        )
        .limits(-15.0, 90.0, 2.0, 2.0),
        revolute(
            &format!("{u}J2"),
            &link("proximal"),
            &link("middle"),
            [0.0, 0.0, 0.045],
            x,
        )
        .limits(0.0, 90.0, 2.0, 2.0),
        revolute(
            &format!("{u}J1"),
            &link("middle"),
            &link("distal"),
            [0.0, 0.0, 0.025],
            x,
        )
        .limits(0.0, 90.0, 2.0, 2.0),
        fixed(&format!("{u}tip"), &link("distal"), &link("tip"), 0.026),
    ]
}

fn fixed(name: &str, parent: &str, child: &str, z: f64) -> JointRow {
    revolute(name, parent, child, [0.0, 0.0, z], [0.0; 3])
}

/// Every joint, in the order the URDF lists them (which is the order of the DOFs).
fn joint_table() -> Vec<JointRow> {
    let mut rows = finger("ff", "palm", [0.033, 0.0, 0.095], [0.0; 3], -1.0);
    rows.extend(finger("mf", "palm", [0.011, 0.0, 0.099], [0.0; 3], -1.0));
    rows.extend(finger("rf", "palm", [-0.011, 0.0, 0.095], [0.0; 3], 1.0));
    rows.push(
        revolute(
            "LFJ5",
            "palm",
            "lfmetacarpal",
            [-0.033, 0.0, 0.02071],
            [1.0, 0.0, 0.0],
        )
        .rpy([0.0, -0.9599, 0.0])
        .limits(0.0, 45.0, 2.0, 2.0),
    );
    let lf_knuckle = [0.05397275, 0.0, 0.03779463];
    rows.extend(finger(
        "lf",
        "lfmetacarpal",
        lf_knuckle,
        [0.0, 0.9599, 0.0],
        1.0,
    ));
    let (y, x) = ([0.0, 1.0, 0.0], [1.0, 0.0, 0.0]);
    rows.extend([
        revolute(
            "THJ5",
            "palm",
            "thbase",
            [0.034, -0.00858, 0.029],
            [0.0, 0.0, -1.0],
        )
        .rpy([-45.0 * DEG, 0.0, -90.0 * DEG])
        .limits(-60.0, 60.0, 5.0, 4.0),
        revolute("THJ4", "thbase", "thproximal", [0.0; 3], y).limits(0.0, 70.0, 3.0, 4.0),
        revolute("THJ3", "thproximal", "thhub", [0.0, 0.0, 0.038], y).limits(-12.0, 12.0, 2.0, 4.0),
        revolute("THJ2", "thhub", "thmiddle", [0.0; 3], x).limits(-40.0, 40.0, 2.0, 2.0),
        revolute("THJ1", "thmiddle", "thdistal", [0.0, 0.0, 0.032], x)
            .limits(-15.0, 90.0, 1.0, 4.0),
        fixed("THtip", "thdistal", "thtip", 0.0275),
    ]);
    rows
}

/// The hull file a link uses (`None`: a frame without geometry).
fn part_of(link: &str) -> Option<&'static Part> {
    let shape = match link {
        "palm" | "lfmetacarpal" | "thproximal" | "thhub" | "thmiddle" | "thdistal" => link,
        // thbase: two coincident joint axes inside the palm's volume (see README).
        "thbase" => return None,
        _ if link.ends_with("tip") => return None,
        _ => &link[2..],
    };
    PARTS.iter().find(|p| p.file == shape)
}

/// A simplified hull: vertices, outward triangles, and how far (m) the original hull reaches
/// outside it at most.
struct Simplified {
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[u32; 3]>,
    error: f64,
}

/// Greedy farthest-point insertion (module doc) over the vertices `points` of a convex hull.
fn simplify(points: &[Point3<f64>]) -> Simplified {
    let farthest = |from: &dyn Fn(&Point3<f64>) -> f64| {
        (0..points.len())
            .max_by(|&a, &b| {
                from(&points[a])
                    .total_cmp(&from(&points[b]))
                    .then(b.cmp(&a))
            })
            .expect("a hull has vertices")
    };
    // A tetrahedron of extreme vertices: x-most, farthest from it, from their line, from their plane.
    let a = farthest(&|p| p.x);
    let b = farthest(&|p| (p - points[a]).norm());
    let ab = (points[b] - points[a]).normalize();
    let c = farthest(&|p| (p - points[a]).cross(&ab).norm());
    let n = ab.cross(&(points[c] - points[a])).normalize();
    let d = farthest(&|p| (p - points[a]).dot(&n).abs());
    let mut chosen: Vec<Point3<f64>> = [a, b, c, d].iter().map(|&i| points[i]).collect();
    loop {
        let (vertices, triangles) = parry3d_f64::transformation::convex_hull(&chosen);
        let hull = ConvexPolyhedron::from_convex_mesh(vertices.clone(), &triangles)
            .expect("the hull of a tetrahedron or more is a polyhedron");
        let outside = |p: &Point3<f64>| hull.distance_to_local_point(p, true);
        let worst = farthest(&outside);
        let error = outside(&points[worst]);
        if error <= TOLERANCE || vertices.len() >= MAX_VERTICES {
            return Simplified {
                vertices,
                triangles,
                error,
            };
        }
        chosen.push(points[worst]);
    }
}

fn obj_text(s: &Simplified, what: &str) -> String {
    let mut out = format!(
        "# {what}\n# {} vertices, metres, link frame; generated by examples/generate_shadow_hulls.rs\n",
        s.vertices.len()
    );
    for v in &s.vertices {
        let _ = writeln!(out, "v {} {} {}", v.x, v.y, v.z);
    }
    for t in &s.triangles {
        let _ = writeln!(out, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    out
}

/// A part's hull, its figures, and the URDF `<inertial>` of its nominal mass over it.
struct Written {
    part: &'static Part,
    original_vertices: usize,
    original_volume: f64,
    hull: Simplified,
    volume: f64,
    inertial: String,
}

fn inertial(mass: f64, hull: &ConvexPolyhedron, volume: f64) -> String {
    let props = hull.mass_properties(mass / volume);
    let c = props.local_com;
    let i = props.reconstruct_inertia_matrix();
    // Round-off (1e-20 products of inertia, -0 centres) written as 0.
    let length = |v: f64| {
        if v.abs() < 5e-7 {
            "0".to_string()
        } else {
            format!("{v:.6}")
        }
    };
    let moment = |v: f64| {
        if v.abs() < 1e-15 {
            "0".to_string()
        } else {
            format!("{v:.4e}")
        }
    };
    format!(
        "    <inertial>\n      <origin xyz=\"{} {} {}\" rpy=\"0 0 0\"/>\n      \
         <mass value=\"{mass}\"/>\n      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" \
         iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n    </inertial>\n",
        length(c.x),
        length(c.y),
        length(c.z),
        moment(i[(0, 0)]),
        moment(i[(0, 1)]),
        moment(i[(0, 2)]),
        moment(i[(1, 1)]),
        moment(i[(1, 2)]),
        moment(i[(2, 2)])
    )
}

fn write_hulls(fixture: &Robot, out: &Path) -> Result<Vec<Written>, String> {
    let mut written = Vec::new();
    for part in &PARTS {
        let link = fixture
            .link_index(part.fixture_link)
            .and_then(|l| fixture.links[l].hull.as_ref())
            .ok_or_else(|| {
                format!(
                    "the fixture has no link `{}` with geometry",
                    part.fixture_link
                )
            })?;
        let hull = simplify(&link.mesh.vertices);
        let poly = ConvexPolyhedron::from_convex_mesh(hull.vertices.clone(), &hull.triangles)
            .ok_or("a simplified hull is not a polyhedron")?;
        let volume = poly.mass_properties(1.0).mass();
        let what = format!(
            "Shadow Hand E3M5 `{}`: simplified convex hull of the dex-urdf link `{}` (Apache-2.0, \
             Shadow Robot Company Ltd; see LICENSE and README.md)",
            part.file, part.fixture_link
        );
        let path = out.join("hulls").join(format!("{}.obj", part.file));
        write_atomically(&path, obj_text(&hull, &what))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        written.push(Written {
            part,
            original_vertices: link.vertex_count(),
            original_volume: link.volume,
            inertial: inertial(part.mass, &poly, volume),
            hull,
            volume,
        });
    }
    Ok(written)
}

const HEADER: &str = r#"<?xml version="1.0"?>
<!--
  Shadow Dexterous Hand E3M5, right hand, for grasp-viz: palm as the root, no wrist or forearm.
  VARIANT

  Written by examples/generate_shadow_hulls.rs (do not edit by hand; re-run it). Kinematics
  (joint origins, axes, limits) from shared/reference/hand-kinematics.md section 2.1: the same as
  sr_common's sr_hand_E3M5_right.urdf and dex-urdf's shadow_hand_right.urdf (palm frame = rh_palm),
  with dex-urdf's joint names. Effort (N m) and velocity (rad/s) limits as in dex-urdf's file:
  2 on every finger joint and LFJ5; thumb THJ5 5, THJ4 3, THJ3 2, THJ2 2, THJ1 1.

  Geometry: one convex hull per link (hulls/*.obj), simplified from the hull of the collision
  geometry of the dex-urdf description (Apache-2.0, Copyright 2022 Shadow Robot Company Ltd,
  modified by the dex-urdf authors; see LICENSE and README.md). The same hull is the visual.
  thbase and the tip frames have no geometry.

  Inertials are nominal: the upstream masses spread uniformly over our hulls. Not measured data.
  Units: metres, radians, kilograms.
-->
"#;

fn urdf_text(coupled: bool, written: &[Written]) -> String {
    let variant = if coupled {
        "Coupled variant: FFJ1, MFJ1, RFJ1, LFJ1 mimic J2 of their finger (J1 = J2, our own\n  \
         simplification of the tendon coupling J0 = J1 + J2; the thumb is not coupled): 18 DOF."
    } else {
        "Independent variant: 22 finger joints, all independent."
    };
    let name = if coupled {
        "shadow_hand_right_coupled"
    } else {
        "shadow_hand_right"
    };
    let mut out = HEADER.replace("VARIANT", variant);
    let _ = writeln!(out, "<robot name=\"{name}\">");
    out.push_str(
        "  <material name=\"shadow_grey\"><color rgba=\"0.6 0.6 0.62 1.0\"/></material>\n",
    );
    link_text(&mut out, "palm", written);
    for j in joint_table() {
        joint_text(&mut out, &j, coupled);
        link_text(&mut out, &j.child, written);
    }
    out.push_str("</robot>\n");
    out
}

fn link_text(out: &mut String, link: &str, written: &[Written]) {
    let Some(part) = part_of(link) else {
        let inertial = if link == "thbase" {
            // upstream's thbase inertial (a 10 g sphere of r 0.011)
            "    <inertial>\n      <mass value=\"0.010\"/>\n      <inertia ixx=\"1.6e-07\" \
             ixy=\"0\" ixz=\"0\" iyy=\"1.6e-07\" iyz=\"0\" izz=\"1.6e-07\"/>\n    </inertial>\n"
        } else {
            ""
        };
        let _ = write!(out, "  <link name=\"{link}\">\n{inertial}  </link>\n");
        return;
    };
    let w = written
        .iter()
        .find(|w| w.part.file == part.file)
        .expect("every part is written");
    let mesh = format!(
        "<geometry><mesh filename=\"hulls/{}.obj\"/></geometry>",
        part.file
    );
    let _ = write!(
        out,
        "  <link name=\"{link}\">\n{}    <visual>\n      {mesh}\n      \
         <material name=\"shadow_grey\"/>\n    </visual>\n    <collision>\n      {mesh}\n    \
         </collision>\n  </link>\n",
        w.inertial
    );
}

fn joint_text(out: &mut String, j: &JointRow, coupled: bool) {
    let kind = if j.limits.is_some() {
        "revolute"
    } else {
        "fixed"
    };
    let [x, y, z] = j.xyz;
    let [r, p, w] = j.rpy;
    let _ = write!(
        out,
        "  <joint name=\"{}\" type=\"{kind}\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n    \
         <origin xyz=\"{x} {y} {z}\" rpy=\"{r} {p} {w}\"/>\n",
        j.name, j.parent, j.child
    );
    if let Some([lower, upper, effort, velocity]) = j.limits {
        let [ax, ay, az] = j.axis;
        let _ = write!(
            out,
            "    <axis xyz=\"{ax} {ay} {az}\"/>\n    <limit lower=\"{lower}\" upper=\"{upper}\" \
             effort=\"{effort}\" velocity=\"{velocity}\"/>\n"
        );
        let is_coupled_distal = j.name.ends_with("J1") && !j.name.starts_with("TH");
        if coupled && is_coupled_distal {
            let leader = j.name.replace("J1", "J2");
            let _ = writeln!(
                out,
                "    <mimic joint=\"{leader}\" multiplier=\"1\" offset=\"0\"/>"
            );
        }
    }
    out.push_str("  </joint>\n");
}

fn main() -> Result<(), String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let fixture = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            root.join("../shared/fixtures/robots/shadow_hand_dexurdf/shadow_hand_right.urdf")
        });
    let robot = Robot::load(&fixture).map_err(|e| e.to_string())?;
    let out = root.join("robots/shadow");
    let written = write_hulls(&robot, &out)?;
    for (coupled, file) in [
        (false, "shadow_hand_right.urdf"),
        (true, "shadow_hand_right_coupled.urdf"),
    ] {
        let path = out.join(file);
        write_atomically(&path, urdf_text(coupled, &written))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    println!("| hull | from dex-urdf link | vertices (original) | volume m^3 (original) | error mm | mass kg |");
    println!("|---|---|---|---|---|---|");
    for w in &written {
        println!(
            "| {} | {} | {} ({}) | {:.3e} ({:.3e}) | {:.3} | {} |",
            w.part.file,
            w.part.fixture_link,
            w.hull.vertices.len(),
            w.original_vertices,
            w.volume,
            w.original_volume,
            w.hull.error * 1e3,
            w.part.mass
        );
    }
    Ok(())
}
