//! The MuJoCo export of a result file (`grasp-viz export mjcf`), checked on the file it writes:
//! tools/validation's hand-built wrap round a cylinder. The simulation itself
//! (tools/hold_in_mujoco.py) needs MuJoCo, which CI does not have.

use crate::common;
use crate::evaluation::{barrett_wrap, cylinder_object, cylinder_x, CYLINDER};

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use grasp_viz::judge::export::mjcf::{export_mjcf_from_result, MjcfExport};
use grasp_viz::judge::export::tiles::TileParams;
use grasp_viz::judge::result_file::GraspFile;
use grasp_viz::model::mesh::TriMesh;
use grasp_viz::model::robot::{Drive, Robot};
use nalgebra::{Point3, Vector3};

fn validation(file: &str) -> PathBuf {
    common::repo().join("tools/validation").join(file)
}

fn numbers(text: &str) -> Vec<f64> {
    text.split_whitespace()
        .map(|v| v.parse().unwrap_or_else(|e| panic!("`{v}`: {e}")))
        .collect()
}

/// The outside distance of `p` (m, file frame) from the closed 96-sided prism of
/// `tools/validation/cylinder.obj`, by its planes: the sides (vertices at angles `2πi/n`, so
/// side `i` has its outward normal at `(2i + 1)π/n` and lies at `r cos(π/n)` from the axis) and
/// the two caps. 0 or less inside.
fn prism_outside(p: &Point3<f64>) -> f64 {
    let (r, half, n) = CYLINDER;
    let apothem = r * (std::f64::consts::PI / f64::from(n)).cos();
    let sides = (0..n).map(|i| {
        let phi = std::f64::consts::PI * f64::from(2 * i + 1) / f64::from(n);
        p.y * phi.cos() + p.z * phi.sin() - apothem
    });
    sides.fold(p.x.abs() - half, f64::max)
}

/// The MJCF of tools/validation's wrap, its export summary and its folder. It is exported once
/// (into the tests' scratch folder in target/) for the tests that read it: the convex tiling of
/// the cylinder is most of the export's time.
fn exported_wrap() -> &'static (String, MjcfExport, PathBuf) {
    static WRAP: OnceLock<(String, MjcfExport, PathBuf)> = OnceLock::new();
    WRAP.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("mjcf_wrap");
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("wrap.xml");
        let result = validation("barrett_cylinder_wrap.result.json");
        let written = export_mjcf_from_result(&result, &out, None, None).unwrap();
        (std::fs::read_to_string(&out).unwrap(), written, dir)
    })
}

/// The moving joints with an actuator of their own: every joint that drives a DOF and mimics
/// nothing.
fn actuated_joints(robot: &Robot) -> BTreeSet<String> {
    robot
        .joints
        .iter()
        .filter(|j| j.mimics.is_none() && matches!(j.drive, Drive::Dof { .. }))
        .map(|j| j.name.clone())
        .collect()
}

#[test]
fn the_exported_wrap_has_a_body_per_link_an_actuator_per_dof_and_the_object_mass() {
    let result = validation("barrett_cylinder_wrap.result.json");
    let grasp = GraspFile::load(&result).unwrap();
    let (text, written, _) = exported_wrap();
    let doc = roxmltree::Document::parse(text).unwrap();
    let elements = |tag: &'static str| doc.descendants().filter(move |n| n.has_tag_name(tag));

    let bodies: BTreeSet<&str> = elements("body")
        .filter_map(|b| b.attribute("name"))
        .collect();
    let mut expected: BTreeSet<&str> = grasp.robot.links.iter().map(|l| l.name.as_str()).collect();
    expected.insert("object");
    assert_eq!(bodies, expected, "one body per link, and the object");
    assert_eq!(elements("body").count(), grasp.robot.links.len() + 1);

    let actuated: BTreeSet<String> = elements("position")
        .map(|a| a.attribute("joint").unwrap().to_owned())
        .collect();
    assert_eq!(actuated, actuated_joints(&grasp.robot));
    assert_eq!(elements("position").count(), grasp.robot.dofs.len());
    for actuator in elements("position") {
        // The Barrett's URDF effort, 30 N·m, bounds every actuator.
        assert_eq!(actuator.attribute("forcerange"), Some("-30 30"));
    }
    let mimics = grasp.robot.joints.iter().filter(|j| j.mimics.is_some());
    assert_eq!(
        elements("equality")
            .flat_map(|e| e.children())
            .filter(|n| n.is_element())
            .count(),
        mimics.count()
    );

    // The mass is density × volume, the volume that of the 96-sided prism:
    // n/2 r² sin(2π/n) × 2 half.
    let (r, half, n) = CYLINDER;
    let n = f64::from(n);
    let volume = n / 2.0 * r * r * (std::f64::consts::TAU / n).sin() * 2.0 * half;
    let object = elements("body")
        .find(|b| b.attribute("name") == Some("object"))
        .unwrap();
    assert!(object.children().any(|c| c.has_tag_name("freejoint")));
    let inertial = object
        .children()
        .find(|c| c.has_tag_name("inertial"))
        .unwrap();
    let mass: f64 = inertial.attribute("mass").unwrap().parse().unwrap();
    assert!(
        (mass - 500.0 * volume).abs() <= 1e-9 * mass,
        "mass {mass} kg, expected {} kg",
        500.0 * volume
    );
    assert_eq!(written.closing, vec![0.0, 1.0, 1.0, 1.0]);
}

/// The hand as a tree of bodies with the link hulls as meshes, the root welded, the object free.
#[test]
fn the_exported_wrap_has_the_hand_tree_and_a_free_object() {
    let (text, written, dir) = exported_wrap();
    let robot = &GraspFile::load(&validation("barrett_cylinder_wrap.result.json"))
        .unwrap()
        .robot;
    // The three flexions close (raising them pushes the fingers into the cylinder); the spread
    // does not.
    assert_eq!(written.closing, vec![0.0, 1.0, 1.0, 1.0]);
    assert!(written.object_parts >= 1);
    let doc = roxmltree::Document::parse(text).unwrap();
    let named = |tag: &str, name: &str| {
        doc.descendants()
            .find(|n| n.has_tag_name(tag) && n.attribute("name") == Some(name))
    };
    let mesh_file = |mesh: &str| {
        let asset = named("mesh", mesh).unwrap_or_else(|| panic!("mesh asset {mesh}"));
        dir.join(asset.attribute("file").unwrap())
    };
    let bodies = doc.descendants().filter(|n| n.has_tag_name("body")).count();
    assert_eq!(
        bodies,
        robot.links.len() + 1,
        "one body per link and the object"
    );
    for link in &robot.links {
        let body = named("body", &link.name).unwrap_or_else(|| panic!("body {}", link.name));
        let geom = body
            .children()
            .find(|n| n.has_tag_name("geom"))
            .unwrap_or_else(|| panic!("{} has no geom", link.name));
        let file = mesh_file(geom.attribute("mesh").unwrap());
        let loaded = TriMesh::load(&file).unwrap();
        let hull = &link.hull.as_ref().unwrap().mesh;
        assert_eq!(
            loaded.vertices.len(),
            hull.vertices.len(),
            "{}",
            file.display()
        );
        // Moving joints are in the body of their child link, with their axis.
        if let Some(j) = link.parent_joint {
            let joint = &robot.joints[j];
            let element = body.children().find(|n| n.has_tag_name("joint"));
            assert_eq!(
                element.is_some(),
                joint.kind != grasp_viz::model::robot::JointKind::Fixed,
                "{}",
                joint.name
            );
        }
    }
    let palm = named("body", "palm").unwrap();
    assert!(palm.parent().unwrap().has_tag_name("worldbody"));
    assert!(
        palm.children().all(|n| !n.has_tag_name("joint")),
        "the root is welded"
    );

    let body = named("body", "object").unwrap();
    assert!(body.children().any(|n| n.has_tag_name("freejoint")));
    let parts = body
        .children()
        .filter(|n| n.has_tag_name("geom") && n.attribute("contype").is_none())
        .count();
    assert_eq!(parts, written.object_parts);
    for m in &written.meshes {
        assert!(m.is_file(), "{}", m.display());
    }

    let mimics = robot.joints.iter().filter(|j| j.mimics.is_some()).count();
    let equalities = doc
        .descendants()
        .filter(|n| n.has_tag_name("joint") && n.attribute("joint1").is_some());
    assert_eq!(equalities.count(), mimics);
    let actuators = doc
        .descendants()
        .filter(|n| n.has_tag_name("position"))
        .count();
    assert_eq!(actuators, robot.dofs.len());
    let key = named("key", "grasp").unwrap();
    let qpos = key.attribute("qpos").unwrap().split_whitespace().count();
    let moving = robot
        .joints
        .iter()
        .filter(|j| j.kind != grasp_viz::model::robot::JointKind::Fixed)
        .count();
    assert_eq!(qpos, moving + 7);
}

#[test]
fn every_tile_of_the_exported_cylinder_lies_inside_it_within_the_tolerance() {
    let result = validation("barrett_cylinder_wrap.result.json");
    let grasp = GraspFile::load(&result).unwrap();
    let (text, written, _) = exported_wrap();
    let doc = roxmltree::Document::parse(text).unwrap();
    let tolerance = TileParams::default().tolerance;
    assert!(written.object_parts > 0);
    assert_eq!(written.object_uncovered, 0, "every triangle has a tile");
    assert!(written.object_max_outside <= tolerance);

    let object = doc
        .descendants()
        .find(|b| b.has_tag_name("body") && b.attribute("name") == Some("object"))
        .unwrap();
    let colliding: Vec<&str> = object
        .children()
        .filter(|g| g.has_tag_name("geom") && g.attribute("contype").is_none())
        .map(|g| g.attribute("mesh").unwrap())
        .collect();
    assert_eq!(colliding.len(), written.object_parts);
    let (scale, shift) = (grasp.object.scale, grasp.object.translation);
    let mut deepest_outside = f64::NEG_INFINITY;
    for name in colliding {
        let asset = doc
            .descendants()
            .find(|m| m.has_tag_name("mesh") && m.attribute("name") == Some(name))
            .unwrap_or_else(|| panic!("mesh asset {name}"));
        let coords = numbers(asset.attribute("vertex").expect("inline vertices"));
        let faces = numbers(asset.attribute("face").expect("inline faces"));
        let tile = TriMesh {
            vertices: coords
                .chunks(3)
                .map(|c| Point3::new(c[0], c[1], c[2]))
                .collect(),
            triangles: faces
                .chunks(3)
                .map(|f| [f[0] as u32, f[1] as u32, f[2] as u32])
                .collect(),
        };
        assert!(tile.vertices.len() >= 4, "{name}");
        assert!(
            tile.signed_volume() > 0.0,
            "{name} is a solid wound outward"
        );
        for v in &tile.vertices {
            // Back to the file frame of cylinder.obj (`planning = scale × file + shift`).
            let p = Point3::from((v.coords - shift) / scale);
            let outside = prism_outside(&p) * scale;
            deepest_outside = deepest_outside.max(outside);
            assert!(
                outside <= tolerance,
                "{name}: vertex {v} is {:.4} mm outside the cylinder (tolerance {} mm)",
                outside * 1e3,
                tolerance * 1e3
            );
        }
    }
    // The tiles reach the surface: their outer vertices are the mesh's (to the 10 nm written).
    assert!(deepest_outside.abs() < 1e-7, "{deepest_outside}");
}

/// The files of tools/validation are the construction of tests/suite/evaluation.rs: the
/// cylinder `cylinder_x` and the wrap `barrett_wrap` (rewrite them with
/// `cargo test --release -- --ignored write_the_validation_grasps` after changing either).
#[test]
fn the_validation_files_are_the_cylinder_and_wrap_of_the_evaluation_tests() {
    let (r, half, n) = CYLINDER;
    let file = TriMesh::load(&validation("cylinder.obj")).unwrap();
    let built = cylinder_x(r, half, n);
    // The loader numbers vertices by first use, so compare the triangles' corners.
    assert_eq!(file.triangles.len(), built.triangles.len());
    for (s, t) in file.triangles.iter().zip(&built.triangles) {
        for (&i, &j) in s.iter().zip(t) {
            let (a, b) = (file.vertices[i as usize], built.vertices[j as usize]);
            assert!((a - b).norm() < 1e-15, "{a} vs {b}");
        }
    }
    let grasp = GraspFile::load(&validation("barrett_cylinder_wrap.result.json")).unwrap();
    let wrap = barrett_wrap(&grasp.robot, &cylinder_object());
    let base = grasp.configuration.base.translation.vector - wrap.base.translation.vector;
    assert!(base.norm() < 1e-12, "{base}");
    for (a, b) in grasp.configuration.q.iter().zip(&wrap.q) {
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
}

/// Writes tools/validation's cylinder and its two hand-built result files: the wrap
/// (`barrett_wrap`) and the open hand 0.2 m below the axis, palm towards it.
#[test]
#[ignore = "rewrites tools/validation; run by hand after changing the construction"]
fn write_the_validation_grasps() {
    let (r, half, n) = CYLINDER;
    let mesh = cylinder_x(r, half, n);
    let mut obj = format!(
        "# A closed cylinder along x, radius {r} m, {} m long, {n} sides \
         (tests/suite/evaluation.rs: cylinder_x).\n",
        2.0 * half
    );
    for v in &mesh.vertices {
        obj += &format!("v {} {} {}\n", v.x, v.y, v.z);
    }
    for t in &mesh.triangles {
        obj += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    grasp_viz::util::atomic_write::write_atomically(&validation("cylinder.obj"), &obj).unwrap();
    let robot = Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap();
    let object = cylinder_object();
    let wrap = barrett_wrap(&robot, &object);
    let open = grasp_viz::model::kinematics::Configuration {
        base: nalgebra::Isometry3::translation(0.0, 0.0, -0.2),
        q: robot.default_dofs(),
    };
    for (name, cfg) in [("wrap", wrap), ("open", open)] {
        let t: Vector3<f64> = cfg.base.translation.vector;
        let q = cfg.base.rotation.coords;
        let result = serde_json::json!({
            "status": "hand-built",
            "robot": { "urdf": "../../robots/barrett/barrett.urdf" },
            "object": {
                "mesh": "cylinder.obj",
                "scale": object.scale,
                "translation_m": [object.translation.x, object.translation.y, object.translation.z],
            },
            "base": { "translation_m": [t.x, t.y, t.z], "rotation_xyzw": [q.x, q.y, q.z, q.w] },
            "joints": grasp_viz::plan::report::joint_values(&robot, &cfg.q),
            "parameters": { "torque_length_m": 0.08 },
            "evaluation": { "friction": 0.5, "density_kg_m3": 500.0 },
            "contact": { "tolerance_m": 0.001 },
        });
        let path = validation(&format!("barrett_cylinder_{name}.result.json"));
        let text = serde_json::to_string_pretty(&result).unwrap() + "\n";
        grasp_viz::util::atomic_write::write_atomically(&path, &text).unwrap();
    }
}

/// A hand rooted at a link called `world` (as many URDFs are, the Shadow Hand's own among
/// them) and with a link called `object`: MuJoCo's world body and the object's body have those
/// names, so the links' bodies are renamed, each to a name no other body has. The scene goes
/// into a folder the export makes.
#[test]
fn links_named_as_the_scene_s_own_bodies_get_bodies_of_their_own() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("mjcf_names");
    std::fs::create_dir_all(&dir).unwrap();
    let block = |name: &str| {
        format!(
            "<link name=\"{name}\"><collision><geometry><box size=\"0.02 0.02 0.02\"/></geometry>\
             </collision></link>"
        )
    };
    let hinge = |name: &str, parent: &str, child: &str| {
        format!(
            "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/>\
             <child link=\"{child}\"/><origin xyz=\"0 0 0.03\"/><axis xyz=\"1 0 0\"/>\
             <limit lower=\"0\" upper=\"1.5\" effort=\"1\" velocity=\"1\"/></joint>"
        )
    };
    let urdf = format!(
        "<robot name=\"named\"><link name=\"world\"/>{}{}{}\
         <joint name=\"mount\" type=\"fixed\"><parent link=\"world\"/><child link=\"palm\"/></joint>\
         {}{}</robot>",
        block("palm"),
        block("hand_world"),
        block("object"),
        hinge("j1", "palm", "hand_world"),
        hinge("j2", "hand_world", "object"),
    );
    let path = dir.join("named.urdf");
    std::fs::write(&path, urdf).unwrap();
    let robot = Robot::load(&path).unwrap();
    let object = grasp_viz::model::mesh::normalize(
        &common::box_mesh(
            Point3::new(-0.02, -0.02, -0.02),
            Point3::new(0.02, 0.02, 0.02),
        ),
        0.04,
    )
    .unwrap();
    let cfg = grasp_viz::model::kinematics::Configuration {
        base: nalgebra::Isometry3::translation(0.0, 0.0, 0.2),
        q: vec![0.0; robot.dofs.len()],
    };
    // Into a folder that does not exist yet: the export makes it.
    let _ = std::fs::remove_dir_all(dir.join("scene"));
    let out = dir.join("scene/named.xml");
    grasp_viz::judge::export::mjcf::export_mjcf(
        &robot,
        &object,
        &cfg,
        &grasp_viz::judge::export::mjcf::MjcfOptions::new(0.05, 0.5),
        &out,
    )
    .unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let bodies: Vec<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("body"))
        .filter_map(|b| b.attribute("name"))
        .collect();
    let unique: BTreeSet<&str> = bodies.iter().copied().collect();
    assert_eq!(
        unique.len(),
        bodies.len(),
        "repeated body names: {bodies:?}"
    );
    assert_eq!(
        unique,
        [
            "hand_hand_world",
            "palm",
            "hand_world",
            "hand_object",
            "object"
        ]
        .into_iter()
        .collect(),
    );
    // The object is still the free body called `object`, and the excluded pairs name bodies.
    let object = doc
        .descendants()
        .find(|n| n.has_tag_name("body") && n.attribute("name") == Some("object"))
        .unwrap();
    assert!(object.children().any(|c| c.has_tag_name("freejoint")));
    for exclude in doc.descendants().filter(|n| n.has_tag_name("exclude")) {
        for end in ["body1", "body2"] {
            assert!(unique.contains(exclude.attribute(end).unwrap()));
        }
    }
}
