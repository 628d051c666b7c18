//! `grasp-viz new-scene --hand URDF --object MESH --size S`: a complete, commented scene for any
//! hand and object, the hand placed automatically ([`crate::plan::placement`]) and the sampling
//! radius read from the fingers' thickness; checked by loading it before it is written.

use std::fmt::Write as _;
use std::path::{Component, Path, PathBuf};

use super::output::{create_folder, write_output};
use super::overrides::positive_flag;
use super::{exit, Error};
use crate::model::robot::{Fingers, Robot};
use crate::model::scene::Scene;
use crate::plan::setup::Setup;

/// The sampling radius is this share of the fingers' thickness...
const RADIUS_PER_THICKNESS: f64 = 0.25;
/// ... within these bounds, m (the bundled scenes use 5 mm).
const RADIUS_RANGE: (f64, f64) = (0.002, 0.005);

/// Write a scene for a hand (URDF) and an object (mesh), the hand placed automatically.
#[derive(clap::Args, Debug)]
pub struct NewSceneArgs {
    /// The hand's URDF.
    #[arg(long)]
    pub hand: PathBuf,
    /// The object's mesh (STL, OBJ or DAE).
    #[arg(long)]
    pub object: PathBuf,
    /// The object's largest extent after normalisation, m.
    #[arg(long, allow_negative_numbers = true)]
    pub size: f64,
    /// The scene file to write (default: `scenes/<hand>_<object>.toml`).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Writes the scene (after it loads, placed and sampled) and says where.
pub fn run(args: NewSceneArgs) -> Result<u8, Error> {
    let size = positive_flag("--size", args.size, "m")?;
    let robot = Robot::load(&args.hand)?;
    let stem = |p: &Path| {
        p.file_stem()
            .map_or("scene".into(), |s| s.to_string_lossy().into_owned())
    };
    let out = args.out.unwrap_or_else(|| {
        PathBuf::from("scenes").join(format!("{}_{}.toml", stem(&args.hand), stem(&args.object)))
    });
    let setup = write_scene(&robot, &args.hand, &args.object, size, &out, "")?;
    println!(
        "wrote {} (closest link `{}` {:.1} mm from the object); plan it with: grasp-viz {}",
        out.display(),
        setup.robot.links[setup.initial_clearance.1].name,
        setup.initial_clearance.0 * 1e3,
        out.display()
    );
    Ok(exit::SUCCESS)
}

/// Writes the scene of `robot` (read from `hand`) and the mesh `object` scaled to `size` (m)
/// to `out`, the hand placed automatically, `about` (if not empty) its first comment lines;
/// returns the scene as loaded.
pub fn write_scene(
    robot: &Robot,
    hand: &Path,
    object: &Path,
    size: f64,
    out: &Path,
    about: &str,
) -> Result<Setup, Error> {
    let folder = out.parent().unwrap_or(Path::new(".")).to_path_buf();
    // The folder first: the scene's relative paths resolve through it.
    if !folder.as_os_str().is_empty() {
        create_folder(&folder)?;
    }
    let (thickness, radius) = sampling_radius(robot);
    let relative = |p: &Path| relative_to(&folder, p).display().to_string();
    let (urdf, mesh) = (relative(hand), relative(object));
    let text = |placed| {
        let mut text = String::new();
        for line in about.lines() {
            let _ = writeln!(text, "# {line}");
        }
        text + &scene_text(robot, &urdf, &mesh, size, thickness, radius, placed)
    };
    // Load the draft as the planner will (automatic placement), then pin the pose it found.
    let setup = Setup::load(Scene::parse(&text(None), out)?)?;
    let text = text(Some(&setup));
    let setup = Setup::load(Scene::parse(&text, out)?)?;
    write_output(out, &text)?;
    Ok(setup)
}

/// The fingers' thickness (the median over finger links of their hull's smallest box extent,
/// m) and the sampling radius it gives.
fn sampling_radius(robot: &Robot) -> (f64, f64) {
    let fingers = Fingers::of(robot);
    let mut thickness: Vec<f64> = robot
        .links
        .iter()
        .zip(&fingers.of_link)
        .filter(|(_, finger)| finger.is_some())
        .filter_map(|(link, _)| link.hull.as_ref())
        .map(|hull| {
            let (lo, hi) = hull.mesh.aabb();
            (hi - lo).min()
        })
        .collect();
    thickness.sort_by(f64::total_cmp);
    let median = thickness.get(thickness.len() / 2).copied().unwrap_or(0.02);
    let (lo, hi) = RADIUS_RANGE;
    (median, (RADIUS_PER_THICKNESS * median).clamp(lo, hi))
}

/// The scene file: with `placed`, the pose its automatic placement found; without, none (so
/// that reading it places the hand).
fn scene_text(
    robot: &Robot,
    urdf: &str,
    mesh: &str,
    size: f64,
    thickness: f64,
    radius: f64,
    placed: Option<&Setup>,
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# The hand `{}` and the object `{}`, written by `grasp-viz new-scene`.\n\
         # Every field not given has its default (README, \"Scenes\").\nseed = 0\n\n[robot]\n\
         urdf = {urdf:?}",
        robot.name,
        Path::new(mesh)
            .file_name()
            .map_or(mesh.into(), |n| n.to_string_lossy())
    );
    if let Some(setup) = placed {
        let base = &setup.initial.base;
        let t = base.translation.vector;
        let q = base.rotation.coords;
        let _ = writeln!(
            s,
            "# Placed automatically: palm toward the object, the fingers wrapping round its\n\
             # longest axis, the closest link 10 mm away (drop the pose, or write\n\
             # `placement = \"auto\"`, to have it placed again when the scene is read).\n\
             base_translation = [{:.6}, {:.6}, {:.6}]\n\
             base_rotation_xyzw = [{:.9}, {:.9}, {:.9}, {:.9}]",
            t.x, t.y, t.z, q.x, q.y, q.z, q.w
        );
    }
    let _ = write!(
        s,
        "\n[object]\nmesh = {mesh:?}\n# Largest extent after normalisation, m.\nsize = {size}\n\n\
         [sampling]\n# Poisson-disk radius, m: a quarter of the fingers' thickness ({:.1} mm), \
         within 2 to 5 mm.\nradius = {radius:.4}\n",
        thickness * 1e3
    );
    s
}

/// `path` relative to `folder` when both can be made absolute, else `path` as given.
fn relative_to(folder: &Path, path: &Path) -> PathBuf {
    let (Ok(from), Ok(to)) = (std::path::absolute(folder), std::path::absolute(path)) else {
        return path.to_path_buf();
    };
    fn normal(p: &Path) -> Vec<Component<'_>> {
        let mut out = Vec::new();
        for c in p.components() {
            match c {
                Component::ParentDir => {
                    out.pop();
                }
                Component::CurDir => {}
                c => out.push(c),
            }
        }
        out
    }
    let (from, to) = (normal(&from), normal(&to));
    let common = from.iter().zip(&to).take_while(|(a, b)| a == b).count();
    let mut relative = PathBuf::new();
    for _ in common..from.len() {
        relative.push("..");
    }
    for c in &to[common..] {
        relative.push(c.as_os_str());
    }
    relative
}
