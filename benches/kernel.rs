//! `cargo bench --bench kernel -- [SCENE] [--densities 1,2,..] [--methods brute,grid,..]
//! [--alpha A] [--csv FILE]`: the kernel benchmark of `grasp_viz::commands::bench` (the same as
//! `grasp-viz bench kernel`), printed as a table.

use std::path::PathBuf;
use std::process::ExitCode;

use grasp_viz::commands::bench::{kernel_bench, to_csv, to_table};
use grasp_viz::model::scene::KernelMethod;
use grasp_viz::model::scene::Scene;

fn parse_list<T: std::str::FromStr>(text: &str) -> Result<Vec<T>, String>
where
    T::Err: std::fmt::Display,
{
    text.split(',')
        .map(|s| s.trim().parse::<T>().map_err(|e| format!("`{s}`: {e}")))
        .collect()
}

fn run() -> Result<(), String> {
    let mut scene_path = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/barrett_mug.toml"
    ));
    let mut densities: Vec<u32> = (1..=8).collect();
    let mut methods: Vec<KernelMethod> = KernelMethod::ALL.to_vec();
    let (mut alpha, mut csv) = (None, None);
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--bench" => {}
            "--densities" => densities = parse_list(&value()?)?,
            "--methods" => methods = parse_list(&value()?)?,
            "--alpha" => alpha = Some(value()?.parse::<f64>().map_err(|e| e.to_string())?),
            "--csv" => csv = Some(PathBuf::from(value()?)),
            other if !other.starts_with("--") => scene_path = PathBuf::from(other),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    let mut scene = Scene::load(&scene_path).map_err(|e| e.to_string())?;
    if let Some(alpha) = alpha {
        scene.kernel.alpha = alpha;
    }
    println!(
        "scene {}, alpha {:e} m^2, {} worker threads",
        scene_path.display(),
        scene.kernel.alpha,
        rayon::current_num_threads()
    );
    let rows = kernel_bench(&scene, &densities, &methods).map_err(|e| e.to_string())?;
    print!("{}", to_table(&rows));
    if let Some(path) = csv {
        grasp_viz::util::atomic_write::write_atomically(&path, to_csv(&rows))
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
