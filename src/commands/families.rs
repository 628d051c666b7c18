//! `grasp-viz families --out DIR --hand URDF...`: the generated object families
//! ([`crate::judge::families`]) written as a benchmark: `DIR/objects/<name>.obj`, a scene per
//! hand and object in `DIR/<split>/<hand>_<name>.toml` (the hand open, palm toward the object,
//! its closest link 10 mm away: [`super::new_scene::write_scene`]) and `DIR/families.csv`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::new_scene::write_scene;
use super::output::{create_folder, write_output};
use super::{exit, Error};
use crate::judge::families::{generate, hand_span, Split, FAMILIES};
use crate::model::mesh::shapes::to_obj;
use crate::model::robot::Robot;

/// Generate the object families and a scene for each hand and object.
#[derive(clap::Args, Debug)]
pub struct FamiliesArgs {
    /// The folder to write (created; files in it are replaced).
    #[arg(long)]
    pub out: PathBuf,
    /// A hand's URDF (repeat for several hands).
    #[arg(long, required = true)]
    pub hand: Vec<PathBuf>,
    /// Variants per family (sizes drawn stratified over the family's range).
    #[arg(long, default_value_t = 7)]
    pub per_family: usize,
    /// The generator's seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

/// Writes the meshes, the scenes and `families.csv`; says how to plan them.
pub fn run(args: FamiliesArgs) -> Result<u8, Error> {
    let objects_folder = args.out.join("objects");
    create_folder(&objects_folder)?;
    let mut table = String::from("hand,scene,object,family,variant,split,size_m,shape\n");
    for hand in &args.hand {
        let robot = Robot::load(hand)?;
        let span = hand_span(&robot);
        let stem = hand
            .file_stem()
            .map_or("hand".into(), |s| s.to_string_lossy().into_owned());
        for object in generate(args.per_family, args.seed, span) {
            let mesh = object.shape.mesh(&object.name)?;
            let (lo, hi) = mesh.aabb();
            let size = (hi - lo).max();
            let about = format!(
                "A generated object of the family `{}` (grasp-viz families, seed {}, {} split):\n{}",
                object.family,
                args.seed,
                object.split.name(),
                object.shape.describe()
            );
            // The "span" family depends on the hand: its meshes carry the hand's name.
            let file = if object.family == "span" {
                format!("{}_{stem}.obj", object.name)
            } else {
                format!("{}.obj", object.name)
            };
            let obj = objects_folder.join(&file);
            write_output(&obj, &to_obj(&mesh, &about))?;
            let scene = scene_path(&args.out, object.split, &stem, &object.name);
            write_scene(&robot, hand, &obj, size, &scene, &about)?;
            let _ = writeln!(
                table,
                "{stem},{},{file},{},{},{},{size:.4},{}",
                scene.display(),
                object.family,
                object.variant,
                object.split.name(),
                object.shape.describe()
            );
        }
        eprintln!(
            "{stem}: span {:.0} mm, {} scenes",
            span * 1e3,
            args.per_family * FAMILIES.len()
        );
    }
    let csv = args.out.join("families.csv");
    write_output(&csv, &table)?;
    println!(
        "wrote {} and the scenes; plan a split with: grasp-viz batch {}/tuning/*.toml --out {}/results",
        csv.display(),
        args.out.display(),
        args.out.display()
    );
    Ok(exit::SUCCESS)
}

fn scene_path(out: &Path, split: Split, hand: &str, name: &str) -> PathBuf {
    out.join(split.name()).join(format!("{hand}_{name}.toml"))
}
