//! The independent evaluation of a grasp: contacts on the exact mesh, Ferrari-Canny Q1, the
//! static hold test, the result-file route and the MuJoCo export.

use crate::common;

use std::path::{Path, PathBuf};

use grasp_viz::judge::contacts::Contact;
use grasp_viz::judge::hold::{HoldProblem, TorqueBound};
use grasp_viz::judge::q1::q1;
use grasp_viz::judge::result_file::{evaluate_result_file, GraspFile};
use grasp_viz::judge::squeeze::ServoBand;
use grasp_viz::judge::{evaluate_grasp, Evaluation, EvaluationParams};
use grasp_viz::model::collision::ObjectShape;
use grasp_viz::model::kinematics::{link_poses, Configuration};
use grasp_viz::model::mesh::{self, NormalizedMesh, TriMesh};
use grasp_viz::model::robot::Robot;
use nalgebra::{Isometry3, Point3, Unit, Vector3};

fn contact(point: [f64; 3], normal: [f64; 3]) -> Contact {
    Contact {
        link: 0,
        point: Point3::from(point),
        normal: Unit::new_normalize(Vector3::from(normal)),
    }
}

/// A closed cylinder along x, radius `r`, from `-half` to `half`, `n` sides, outward.
pub(crate) fn cylinder_x(r: f64, half: f64, n: u32) -> TriMesh {
    let mut vertices = Vec::new();
    for i in 0..n {
        let phi = std::f64::consts::TAU * f64::from(i) / f64::from(n);
        for x in [-half, half] {
            vertices.push(Point3::new(x, r * phi.cos(), r * phi.sin()));
        }
    }
    vertices.push(Point3::new(-half, 0.0, 0.0));
    vertices.push(Point3::new(half, 0.0, 0.0));
    let (left, right) = (2 * n, 2 * n + 1);
    let mut triangles = Vec::new();
    for i in 0..n {
        let j = (i + 1) % n;
        let (a, b, c, d) = (2 * i, 2 * i + 1, 2 * j, 2 * j + 1);
        triangles.push([a, c, b]);
        triangles.push([b, c, d]);
        triangles.push([left, c, a]);
        triangles.push([right, b, d]);
    }
    let mesh = TriMesh {
        vertices,
        triangles,
    };
    assert!(mesh.signed_volume() > 0.0, "outward");
    mesh
}

fn barrett() -> Robot {
    Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap()
}

// ---------------------------------------------------------------------------------------------
// Q1

/// Twelve frictionless contacts on the cube [-a, a]³ with torque length L = a/2: on the faces
/// ±x at (±a, 0, ±L), ±y at (±L, ±a, 0), ±z at (0, ±L, ±a).
///
/// By hand: the contact at (a, 0, L) pushes f = -e_x, so τ/L = (a, 0, L) × (-e_x) / L = -e_y:
/// w = (-e_x, -e_y). Its partner on the opposite face, (-a, 0, L), gives exactly -w (the same
/// line of action, pushed from the other side). The x-faces give ±(e_x, e_y) and ±(e_x, -e_y)
/// (lines z = ±L); likewise the y-faces ±(e_y, ±e_z), the z-faces ±(e_z, ±e_x) (force part
/// first). These six vectors v_k are mutually orthogonal (e.g. (e_x, e_y)·(e_x, -e_y) = 1 - 1 = 0,
/// and vectors of different groups share no component), each of length √2. So the twelve
/// wrenches ±v_k form a cross-polytope with vertex radius √2, whose facets Σ ±v_k-coordinates = 1
/// lie at √2 / √6 = 1/√3 from the centre: Q1 = 1/√3.
fn cube_contacts(a: f64) -> Vec<Contact> {
    let l = a / 2.0;
    let mut contacts = Vec::new();
    for s in [1.0, -1.0] {
        for t in [1.0, -1.0] {
            contacts.push(contact([s * a, 0.0, t * l], [s, 0.0, 0.0]));
            contacts.push(contact([t * l, s * a, 0.0], [0.0, s, 0.0]));
            contacts.push(contact([0.0, t * l, s * a], [0.0, 0.0, s]));
        }
    }
    contacts
}

#[test]
fn q1_of_the_symmetric_cube_grasp_is_one_over_sqrt3() {
    let a = 0.1;
    let q = q1(&cube_contacts(a), &Point3::origin(), 0.0, 8, a / 2.0).unwrap();
    assert!((q - 1.0 / 3f64.sqrt()).abs() < 1e-9, "Q1 = {q}");
    // Friction only adds wrenches (-n is the mean of the cone edges), so Q1 cannot shrink.
    let with_friction = q1(&cube_contacts(a), &Point3::origin(), 0.3, 8, a / 2.0).unwrap();
    assert!(with_friction > q + 1e-6, "{with_friction} vs {q}");
}

#[test]
fn q1_is_zero_when_some_wrench_cannot_be_resisted() {
    let a = 0.1;
    // All contacts on the +x face: every force has f_x = -1, nothing pulls towards -x.
    let one_side: Vec<Contact> = [[0.0, 0.0], [0.05, 0.0], [0.0, 0.05], [-0.05, -0.05]]
        .iter()
        .map(|[y, z]| contact([a, *y, *z], [1.0, 0.0, 0.0]))
        .collect();
    assert_eq!(q1(&one_side, &Point3::origin(), 0.5, 8, a).unwrap(), 0.0);
    // Frictionless contacts at the six face centres push through the centre: no torque at all,
    // the wrenches span only force space (a flat set).
    let centres: Vec<Contact> = (0..6)
        .map(|i| {
            let mut n = [0.0; 3];
            n[i / 2] = if i % 2 == 0 { 1.0 } else { -1.0 };
            contact(n.map(|c| c * a), n)
        })
        .collect();
    assert_eq!(q1(&centres, &Point3::origin(), 0.0, 8, a).unwrap(), 0.0);
    // No contacts.
    assert_eq!(q1(&[], &Point3::origin(), 0.5, 8, a).unwrap(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// The hold test on contact sets

fn margins(contacts: &[Contact], bounds: &[TorqueBound], weight: f64, mu: f64) -> [f64; 6] {
    squeezed_margins(contacts, bounds, &[], weight, mu)
}

fn squeezed_margins(
    contacts: &[Contact],
    bounds: &[TorqueBound],
    servos: &[ServoBand],
    weight: f64,
    mu: f64,
) -> [f64; 6] {
    HoldProblem {
        contacts,
        bounds,
        servos,
        centre: Point3::origin(),
        weight,
        friction: mu,
        cap: 1000.0,
    }
    .margins()
    .unwrap()
}

/// Two fingers pinching a point object along x, each a servo pressing along its contact's
/// inward normal in `[low, high]` N: the pinch is in equilibrium only when the two bands share
/// a force, else the squeeze pushes the object out and nothing is carried.
#[test]
fn servo_bands_that_cannot_balance_carry_nothing() {
    let contacts: Vec<Contact> = [1.0, -1.0]
        .map(|side| Contact {
            link: 0,
            point: Point3::new(0.01 * side, 0.0, 0.0),
            normal: Unit::new_normalize(Vector3::new(side, 0.0, 0.0)),
        })
        .into();
    let band = |i: usize, low: f64, high: f64| ServoBand {
        name: format!("finger {i}"),
        // The finger moves its own contact inward and not the other.
        gains: (0..2)
            .map(|j| {
                if i == j {
                    -contacts[j].normal.into_inner()
                } else {
                    Vector3::zeros()
                }
            })
            .collect(),
        sign: 1.0,
        low,
        high,
    };
    let carried = |bands: &[ServoBand]| squeezed_margins(&contacts, &[], bands, 1.0, 0.5);
    // Overlapping bands: the pinch holds by friction, up to μ times the shared force over the
    // weight (2 × 0.5 × 4 N at most, across the pinch axis).
    let holds = carried(&[band(0, 2.0, 4.0), band(1, 3.0, 5.0)]);
    assert!((holds[2] - 4.0).abs() < 1e-4, "{holds:?}");
    // Disjoint bands: one finger always pushes harder; no equilibrium, nothing carried.
    assert_eq!(carried(&[band(0, 5.0, 6.0), band(1, 1.0, 2.0)]), [0.0; 6]);
}

/// Two fingertips at (±a, 0, 0) pressing along x, each with its normal force bounded by F.
fn pinch(a: f64, force: f64) -> (Vec<Contact>, Vec<TorqueBound>) {
    let contacts = vec![
        contact([a, 0.0, 0.0], [1.0, 0.0, 0.0]),
        contact([-a, 0.0, 0.0], [-1.0, 0.0, 0.0]),
    ];
    // Finger k's "torque" is its normal force ⟨-n_k, f_k⟩.
    let bounds = (0..2)
        .map(|k| TorqueBound {
            name: format!("finger{k}"),
            gains: (0..2)
                .map(|i| {
                    if i == k {
                        -contacts[i].normal.into_inner()
                    } else {
                        Vector3::zeros()
                    }
                })
                .collect(),
            limit: force,
        })
        .collect();
    (contacts, bounds)
}

#[test]
fn pinch_margins_match_the_hand_values() {
    // Weight W = 2 N, finger force F = 5 N, μ = 0.4. Along the pinch axis one finger carries
    // the weight with its normal force: s = F / W = 2.5. Across it, both fingers press with F
    // (equal, for balance) and friction carries at most 2 μ F: s = 2 μ F / W = 2.
    let (contacts, bounds) = pinch(0.03, 5.0);
    let m = margins(&contacts, &bounds, 2.0, 0.4);
    let expected = [2.5, 2.5, 2.0, 2.0, 2.0, 2.0];
    for (got, want) in m.iter().zip(expected) {
        assert!((got - want).abs() < 1e-5 * want, "{m:?} vs {expected:?}");
    }
}

#[test]
fn a_frictionless_pinch_does_not_hold_and_a_wrap_does() {
    // Without friction a pinch along x carries nothing across its axis (without force limits
    // it carries any weight along it: the cap).
    let (contacts, _) = pinch(0.03, 5.0);
    let m = margins(&contacts, &[], 2.0, 0.0);
    assert!(m[0] > 999.0 && m[1] > 999.0, "{m:?}");
    assert!(m[2..].iter().all(|&s| s < 1e-6), "{m:?}");

    // Eight contacts round a cylinder (axis x, radius 3 cm) at x = ±4 cm: holds any weight in
    // every direction with friction (along the axis by friction alone)...
    let wrap: Vec<Contact> = (0..16)
        .map(|i| {
            let phi = std::f64::consts::TAU * f64::from(i % 8) / 8.0;
            let x = if i < 8 { -0.04 } else { 0.04 };
            contact(
                [x, 0.03 * phi.cos(), 0.03 * phi.sin()],
                [0.0, phi.cos(), phi.sin()],
            )
        })
        .collect();
    let m = margins(&wrap, &[], 2.0, 0.5);
    assert!(m.iter().all(|&s| s > 999.0), "{m:?}");
    // ...and nothing along the axis without it.
    let m = margins(&wrap, &[], 2.0, 0.0);
    assert!(
        m[0] < 1e-6 && m[1] < 1e-6 && m[2..].iter().all(|&s| s > 999.0),
        "{m:?}"
    );
}

// ---------------------------------------------------------------------------------------------
// A real hand: the Barrett closed round a cylinder

const RADIUS: f64 = 0.035;

/// The test cylinder (radius m, half length m, sides), also tools/validation/cylinder.obj.
pub(crate) const CYLINDER: (f64, f64, u32) = (RADIUS, 0.08, 96);

/// The cylinder (axis x, radius 3.5 cm, 16 cm long) normalised like a scene object (size 0.16).
pub(crate) fn cylinder_object() -> NormalizedMesh {
    let (r, half, n) = CYLINDER;
    mesh::normalize(&cylinder_x(r, half, n), 2.0 * half).unwrap()
}

/// The Barrett below the cylinder (palm normal +z towards the axis; the fingers close in the y-z
/// plane), spread 0: the open hand raised until a link (the knuckles, which rise above the palm)
/// is within 0.5 mm of the mesh, then each finger closed until it is within 0.5 mm (bisection on
/// its flexion). The proximal links touch first; the coupled distal links stay off.
pub(crate) fn barrett_wrap(robot: &Robot, object: &NormalizedMesh) -> Configuration {
    let shape = ObjectShape::new(&object.mesh).unwrap();
    let palm_top = 0.060;
    // Lower the open hand until the palm and the knuckles (which rise above the palm) clear
    // the cylinder by 0.5 mm.
    let open = robot.default_dofs();
    let hand_clear = |drop: f64| {
        let cfg = Configuration {
            base: Isometry3::translation(0.0, 0.0, -(RADIUS + palm_top + drop)),
            q: open.clone(),
        };
        let poses = link_poses(robot, &cfg);
        robot.links.iter().zip(&poses).all(|(link, pose)| {
            let c = shape.clearance(link.hull.as_ref().unwrap(), pose);
            !c.intersects && c.distance > 0.0005
        })
    };
    let (mut lo, mut hi) = (0.0, 0.05);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if hand_clear(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let mut cfg = Configuration {
        base: Isometry3::translation(0.0, 0.0, -(RADIUS + palm_top + hi)),
        q: open,
    };
    for finger in ["flex_1", "flex_2", "flex_3"] {
        let dof = robot.dofs.iter().position(|d| d.name == finger).unwrap();
        let n = finger.chars().last().unwrap();
        let links: Vec<usize> = [format!("proximal_{n}"), format!("distal_{n}")]
            .iter()
            .map(|l| robot.link_index(l).unwrap())
            .collect();
        let clear = |q: f64| {
            let mut c = cfg.clone();
            c.q[dof] = q;
            let poses = link_poses(robot, &c);
            links.iter().all(|&l| {
                let hull = robot.links[l].hull.as_ref().unwrap();
                let c = shape.clearance(hull, &poses[l]);
                !c.intersects && c.distance > 0.0005
            })
        };
        let (mut lo, mut hi) = (0.0, robot.dofs[dof].upper);
        assert!(
            clear(lo) && !clear(hi),
            "{finger} must close onto the cylinder"
        );
        for _ in 0..50 {
            let mid = 0.5 * (lo + hi);
            if clear(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        cfg.q[dof] = lo;
    }
    cfg
}

fn barrett_params() -> EvaluationParams {
    EvaluationParams {
        friction: 0.5,
        torque_length: 0.08,
        ..EvaluationParams::default()
    }
}

#[test]
fn the_barrett_wrapped_round_a_cylinder_holds_it() {
    let robot = barrett();
    let object = cylinder_object();
    let cfg = barrett_wrap(&robot, &object);
    let e = evaluate_grasp(&robot, &object, &cfg, &barrett_params()).unwrap();
    eprintln!("{}", summary(&e));
    for link in [
        "knuckle_1",
        "knuckle_2",
        "proximal_1",
        "proximal_2",
        "proximal_3",
    ] {
        assert!(
            e.links_in_contact.iter().any(|l| l == link),
            "{link}: {e:?}"
        );
    }
    assert!(e.force_closure && e.q1 > 0.0, "{}", summary(&e));
    assert!(e.holds, "{}", summary(&e));
    // It holds by friction only: every normal is radial or on the one end cap it touches.
    assert!(
        !e.form_closure && e.q1_frictionless == 0.0,
        "{}",
        summary(&e)
    );
    // m = ρ V = 500 π r² l (the 96-gon's area is 0.07 % below the circle's).
    let volume = std::f64::consts::PI * RADIUS * RADIUS * 0.16;
    assert!(
        (e.mass_kg / (500.0 * volume) - 1.0).abs() < 2e-3,
        "{}",
        e.mass_kg
    );
    // Every contact is on the surface (radius 3.5 cm, or an end cap) with an outward normal.
    for c in &e.contacts {
        let p = Vector3::from(c.point_m);
        let radial = p.y.hypot(p.z);
        assert!(
            (radial - RADIUS).abs() < 1e-3 || (p.x.abs() - 0.08).abs() < 1e-9,
            "{c:?}"
        );
    }

    // Without friction the cylinder slides out along its axis.
    let frictionless = EvaluationParams {
        friction: 0.0,
        ..barrett_params()
    };
    let e = evaluate_grasp(&robot, &object, &cfg, &frictionless).unwrap();
    eprintln!("frictionless: {}", summary(&e));
    assert!(!e.holds && e.hold[0].weight_multiple < 1e-6 && e.q1 == 0.0);
    assert_eq!(e.q1_frictionless, e.q1);
}

#[test]
fn an_open_hand_beside_the_object_holds_nothing() {
    let robot = barrett();
    let object = cylinder_object();
    let cfg = Configuration {
        base: Isometry3::translation(0.0, 0.0, -0.2),
        q: robot.default_dofs(),
    };
    let e = evaluate_grasp(&robot, &object, &cfg, &barrett_params()).unwrap();
    assert!(e.contacts.is_empty() && e.links_in_contact.is_empty());
    assert_eq!(e.q1, 0.0);
    assert!(!e.force_closure && !e.form_closure && !e.holds);
    assert!(e.hold.iter().all(|h| h.weight_multiple == 0.0 && !h.holds));
}

fn summary(e: &Evaluation) -> String {
    let margins: Vec<String> = e
        .hold
        .iter()
        .map(|h| format!("{} {:.3}", h.gravity, h.weight_multiple))
        .collect();
    format!(
        "Q1 {:.4e}, {} contacts on {:?}, mass {:.3} kg, margins [{}]",
        e.q1,
        e.contacts.len(),
        e.links_in_contact,
        e.mass_kg,
        margins.join(", ")
    )
}

// ---------------------------------------------------------------------------------------------
// Result files

/// The cylinder written as an OBJ file in `dir`, and the object as the planner loads it from
/// there (vertex order is the OBJ reader's).
fn cylinder_file(dir: &Path) -> (PathBuf, NormalizedMesh) {
    let path = dir.join("cylinder.obj");
    let file_mesh = cylinder_x(RADIUS, 0.08, 96);
    let mut obj = String::new();
    for v in &file_mesh.vertices {
        obj += &format!("v {} {} {}\n", v.x, v.y, v.z);
    }
    for t in &file_mesh.triangles {
        obj += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    std::fs::write(&path, obj).unwrap();
    let object = mesh::normalize(&TriMesh::load(&path).unwrap(), 0.16).unwrap();
    (path, object)
}

/// A result file for the Barrett at `cfg` on the object of [`cylinder_file`] in `dir`.
fn write_result(
    dir: &Path,
    object: &NormalizedMesh,
    cfg: &Configuration,
    robot: &Robot,
) -> PathBuf {
    let t = cfg.base.translation.vector;
    let r = cfg.base.rotation.coords;
    let result = serde_json::json!({
        "status": "converged",
        "robot": { "urdf": robot.urdf.display().to_string() },
        "object": {
            "mesh": "cylinder.obj",
            "scale": object.scale,
            "translation_m": [object.translation.x, object.translation.y, object.translation.z],
        },
        "base": { "translation_m": [t.x, t.y, t.z], "rotation_xyzw": [r.x, r.y, r.z, r.w] },
        "joints": grasp_viz::plan::report::joint_values(robot, &cfg.q),
        "parameters": { "torque_length_m": 0.08 },
        "evaluation": { "friction": 0.5, "density_kg_m3": 500.0 },
        "contact": { "tolerance_m": 0.001 },
    });
    let path = dir.join("grasp.result.json");
    std::fs::write(&path, serde_json::to_string_pretty(&result).unwrap()).unwrap();
    path
}

#[test]
fn the_result_file_route_gives_the_same_figures() {
    let robot = barrett();
    let dir = tempfile::tempdir().unwrap();
    let (_, object) = cylinder_file(dir.path());
    let cfg = barrett_wrap(&robot, &object);
    let path = write_result(dir.path(), &object, &cfg, &robot);

    let grasp = GraspFile::load(&path).unwrap();
    assert_eq!(
        grasp.object.mesh, object.mesh,
        "the planning-frame mesh, bit for bit"
    );
    assert_eq!(grasp.configuration, cfg);
    assert_eq!(grasp.default_params(), barrett_params());

    let direct = evaluate_grasp(&robot, &object, &cfg, &barrett_params()).unwrap();
    assert_eq!(evaluate_result_file(&path, None, None).unwrap(), direct);
    let heavier = evaluate_result_file(&path, Some(0.3), Some(1000.0)).unwrap();
    assert_eq!((heavier.friction, heavier.density_kg_m3), (0.3, 1000.0));
    assert!((heavier.mass_kg - 2.0 * direct.mass_kg).abs() < 1e-12);
}

#[test]
fn bad_result_files_name_the_file_and_the_field() {
    let robot = barrett();
    let dir = tempfile::tempdir().unwrap();
    let (_, object) = cylinder_file(dir.path());
    let cfg = barrett_wrap(&robot, &object);
    let path = write_result(dir.path(), &object, &cfg, &robot);
    let original: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();

    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let cases: Vec<(&str, Edit, Vec<&str>)> = vec![
        (
            "missing field",
            Box::new(|v| {
                v["object"].as_object_mut().unwrap().remove("scale");
            }),
            vec!["`object.scale`", "is missing"],
        ),
        (
            "unknown joint",
            Box::new(|v| v["joints"]["thumb"] = 0.1.into()),
            vec!["`joints.thumb`", "no joint `thumb`", "flex_1"],
        ),
        (
            "missing independent joint",
            Box::new(|v| {
                v["joints"].as_object_mut().unwrap().remove("flex_2");
            }),
            vec!["`joints.flex_2`", "is missing"],
        ),
        (
            "mimic joint that disagrees",
            Box::new(|v| v["joints"]["tip_1"] = 0.0.into()),
            vec!["`joints.tip_1`", "mimics `flex_1`"],
        ),
        (
            "missing mesh",
            Box::new(|v| v["object"]["mesh"] = "nowhere/cup.obj".into()),
            vec!["`object.mesh`", "cup.obj"],
        ),
        (
            "bad quaternion",
            Box::new(|v| v["base"]["rotation_xyzw"] = serde_json::json!([0, 0, 1, 1])),
            vec!["`base.rotation_xyzw`", "unit quaternion"],
        ),
        (
            "wrong type",
            Box::new(|v| v["base"]["translation_m"] = serde_json::json!([0, 0])),
            vec!["`base.translation_m`", "array of 3"],
        ),
    ];
    for (what, edit, parts) in cases {
        let mut value = original.clone();
        edit(&mut value);
        std::fs::write(&path, value.to_string()).unwrap();
        let message = match GraspFile::load(&path) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("{what}: accepted"),
        };
        assert!(
            message.contains(&path.display().to_string()),
            "{what}: {message}"
        );
        for part in parts {
            assert!(message.contains(part), "{what}: `{part}` not in: {message}");
        }
    }
    // Mimic joints may be omitted.
    let mut value = original.clone();
    value["joints"].as_object_mut().unwrap().remove("tip_1");
    std::fs::write(&path, value.to_string()).unwrap();
    assert_eq!(GraspFile::load(&path).unwrap().configuration, cfg);
}

// ---------------------------------------------------------------------------------------------
// The URDF's effort limits

#[test]
fn effort_limits_are_read_from_the_urdf() {
    let robot = barrett();
    assert!(robot.joints.iter().all(|j| j.effort
        == if j.mimics.is_some() || robot.dofs.iter().any(|d| d.name == j.name) {
            30.0
        } else {
            f64::INFINITY
        }));
    let dir = tempfile::tempdir().unwrap();
    let urdf = |limit: &str| {
        let path = dir.path().join("hand.urdf");
        std::fs::write(
            &path,
            format!(
                r#"<robot name="r"><link name="a"><collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision></link>
<link name="b"><collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision></link>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/>{limit}</joint></robot>"#
            ),
        )
        .unwrap();
        Robot::load(&path)
    };
    let effort = |limit: &str| urdf(limit).unwrap().joints[0].effort;
    assert_eq!(
        effort(r#"<limit lower="-1" upper="1" effort="2.5" velocity="1"/>"#),
        2.5
    );
    // URDF's effort defaults to 0, which means "not given".
    assert_eq!(
        effort(r#"<limit lower="-1" upper="1" velocity="1"/>"#),
        f64::INFINITY
    );
    assert_eq!(
        effort(r#"<limit lower="-1" upper="1" effort="0" velocity="1"/>"#),
        f64::INFINITY
    );
    let message = urdf(r#"<limit lower="-1" upper="1" effort="-3" velocity="1"/>"#)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("joint `j`") && message.contains("effort"),
        "{message}"
    );
}

/// The verdict ([`grasp_viz::judge::settle`]'s simulated squeeze and load) against MuJoCo's on
/// the grasps of tools/validation: a planned Barrett pinch of a 24 cm disc at its rim (the
/// static test carries 4.5 times the weight or more in every direction; MuJoCo's squeeze
/// pushes the disc 118 mm out of the hand) fails it, as it fails the squeezed test; the wrap
/// round the cylinder (held in 6 of 6) passes it with the object barely moving; the open hand
/// beside the cylinder drops it in every direction.
#[test]
fn the_verdict_fails_a_pinch_that_squeezes_a_plate_out_and_passes_a_wrap() {
    let validation = common::repo().join("tools/validation");
    let evaluate = |name: &str| {
        evaluate_result_file(&validation.join(format!("{name}.result.json")), None, None).unwrap()
    };
    let pinch = evaluate("barrett_disc_pinch");
    assert!(
        pinch.hold.iter().all(|h| h.holds),
        "the static test holds it: {:?}",
        pinch.hold
    );
    let simulated = pinch.simulated.as_ref().unwrap();
    assert!(!pinch.holds, "{simulated:?}");
    assert!(pinch.judgement().directions_held < 6);
    assert!(!pinch.squeezed.iter().all(|h| h.holds));
    // The squeeze alone pushes the disc several millimetres along the hand.
    assert!(simulated.squeeze_shift_m > 0.005, "{simulated:?}");

    let wrap = evaluate("barrett_cylinder_wrap");
    let simulated = wrap.simulated.as_ref().unwrap();
    assert!(
        wrap.holds && wrap.squeezed.iter().all(|h| h.holds),
        "{wrap:?}"
    );
    assert_eq!(wrap.judgement().directions_held, 6);
    assert!(simulated.squeeze_shift_m < 0.002, "{simulated:?}");
    for load in &simulated.loads {
        assert!(load.displacement_m.unwrap() < 0.001, "{load:?}");
    }

    let open = evaluate("barrett_cylinder_open");
    assert_eq!(open.directions_held(), 0, "{:?}", open.simulated);
    assert!(!open.holds);
    // The result file's verdict and the planner's ranking are one rule: the six directions,
    // and form closure or Q1 of at least the floor.
    for e in [&pinch, &wrap, &open] {
        let rule = grasp_viz::judge::firm(e.directions_held(), e.form_closure, e.q1);
        assert_eq!(e.holds, rule, "{e:?}");
        assert_eq!(e.judgement().holds(), rule, "{e:?}");
    }

    // The same grasp simulated again: the same figures, to the bit.
    assert_eq!(evaluate("barrett_cylinder_wrap").simulated, wrap.simulated);
    // The servos can only take away: the squeezed multiple never exceeds the static one.
    for e in [&pinch, &wrap] {
        for (s, h) in e.squeezed.iter().zip(&e.hold) {
            assert!(
                s.weight_multiple <= h.weight_multiple * (1.0 + 1e-6) + 1e-9,
                "{s:?} > {h:?}"
            );
        }
    }
}

/// A full-hand wrap that the squeeze pushes a long way before the hand catches it: the Shadow
/// Hand of dex-urdf round the mug (tools/validation, MuJoCo: moved 16 mm by the squeeze, then
/// held in 6 of 6). The simulated squeeze carries the mug beyond the contact candidates
/// gathered at the start, gathers them again and holds it; before, a squeeze that went beyond
/// them counted as losing the object.
#[test]
fn a_squeeze_that_carries_the_object_beyond_its_first_candidates_can_still_hold() {
    if common::fixture("shadow_hand_dexurdf/shadow_hand_right.urdf").is_none() {
        return;
    }
    let file = common::repo().join("tools/validation/shadow_dexurdf_mug_wrap.result.json");
    let wrap = evaluate_result_file(&file, None, None).unwrap();
    let simulated = wrap.simulated.as_ref().unwrap();
    // The first candidates cover 12 mm of motion: REACH less the 3 mm a candidate may be from
    // its link and take part.
    assert!(
        simulated.squeeze_shift_m > grasp_viz::judge::settle::REACH - 0.003,
        "{simulated:?}"
    );
    assert!(wrap.holds, "{simulated:?}");
    for load in &simulated.loads {
        assert!(load.displacement_m.unwrap() < 0.002, "{load:?}");
    }
}

/// The object's surface is sampled once for every grasp judged on it (the simulation's contact
/// candidates), as a Poisson-disk set at the stated spacing covering the whole surface.
#[test]
fn the_surface_is_sampled_once_at_its_spacing() {
    use grasp_viz::model::mesh::SURFACE_SPACING;
    let object = cylinder_object();
    let first: *const _ = object.surface_samples().unwrap();
    let again: *const _ = object.surface_samples().unwrap();
    assert_eq!(first, again, "sampled twice");
    let samples = object.surface_samples().unwrap();
    let points = &samples.points;
    for (i, p) in points.iter().enumerate() {
        for q in &points[i + 1..] {
            assert!((p - q).norm() >= SURFACE_SPACING * (1.0 - 1e-9));
        }
    }
    // A maximal Poisson-disk set at spacing r covers the surface with about 0.5 to 1.2
    // samples per r² (random close packing of the r/2 discs to a hexagonal one).
    let area = samples.surface_area;
    let per_area = points.len() as f64 * SURFACE_SPACING * SURFACE_SPACING / area;
    assert!((0.3..1.3).contains(&per_area), "{per_area}");
}
