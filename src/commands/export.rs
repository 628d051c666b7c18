//! `grasp-viz export mjcf RESULT.json OUT.xml`: a grasp as a scene for a physics simulator.

use std::path::PathBuf;

use super::{exit, Error};
use crate::judge::export::mjcf::export_mjcf_from_result;

/// The export formats.
#[derive(clap::Subcommand, Debug)]
pub enum Export {
    /// A MuJoCo scene: the hand welded at the planned base pose with position actuators at the
    /// planned joints, the object as a free body with its mesh and mass.
    Mjcf {
        /// A result file (`*.result.json`).
        result: PathBuf,
        /// The MJCF file to write; the meshes go beside it.
        out: PathBuf,
        /// Friction coefficient (default: the file's `evaluation.friction`, else 0.5).
        #[arg(long, allow_negative_numbers = true)]
        friction: Option<f64>,
        /// Object density in kg/m^3 (default: the file's `evaluation.density_kg_m3`, else 500).
        #[arg(long, allow_negative_numbers = true)]
        density: Option<f64>,
    },
}

/// Writes the export and says what it wrote.
pub fn run(export: Export) -> Result<u8, Error> {
    let Export::Mjcf {
        result,
        out,
        friction,
        density,
    } = export;
    let export = export_mjcf_from_result(&result, &out, friction, density)?;
    println!(
        "wrote {} ({} mesh files; the object collides as {} convex tiles, at most {:.3} mm \
         outside its mesh, {} triangles uncovered)",
        export.xml.display(),
        export.meshes.len(),
        export.object_parts,
        export.object_max_outside * 1e3,
        export.object_uncovered
    );
    Ok(exit::SUCCESS)
}
