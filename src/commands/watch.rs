//! `grasp-viz SCENE`: the plan streamed to the Rerun viewer or recorded, then the result file.

use std::path::PathBuf;

use super::output::default_output;
use super::plan::{finish_plan, load_for_planning, progress_line};
use super::{Error, Overrides, INTERRUPTED};
use crate::baselines;
use crate::viz;

/// The default command: plan with the viewer.
#[derive(clap::Args, Debug)]
pub struct WatchArgs {
    /// The scene file.
    #[arg(required = true)]
    pub scene: Option<PathBuf>,
    /// Start a viewer (`rerun` on PATH) and stream to it.
    #[arg(long)]
    pub spawn: bool,
    /// Stream to a running viewer (default address rerun+http://127.0.0.1:9876/proxy).
    #[arg(long, num_args = 0..=1, default_missing_value = viz::DEFAULT_CONNECT_URL, value_name = "URL")]
    pub connect: Option<String>,
    /// Record to an .rrd file.
    #[arg(long, value_name = "FILE.rrd")]
    pub save: Option<PathBuf>,
    /// Where to write the result (default: `results/<scene name>.result.json`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
}

/// `grasp-viz SCENE`: the plan with the viewer (see [`crate::viz`]).
pub fn run(args: WatchArgs) -> Result<u8, Error> {
    let scene = args
        .scene
        .expect("clap requires the scene when no subcommand is given");
    let (setup, out) = load_for_planning(&scene, args.out, &args.overrides)?;
    let mut sinks = viz::Sinks {
        spawn: args.spawn,
        connect: args.connect,
        save: args.save,
    };
    if sinks.is_empty() {
        sinks = viz::Sinks::default_for(default_output(&setup.scene.name, ".rrd")?);
    }
    let (streams, warnings) = viz::recording(&setup.scene.name, &sinks);
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    if streams.is_empty() {
        eprintln!("warning: no viewer or recording: planning without one");
        let report = baselines::plan_on_the_pool(&setup, &INTERRUPTED, &mut progress_line())?;
        return finish_plan(&setup, &report, &out);
    }
    let mut progress = progress_line();
    let (report, warnings) = viz::plan_with_recording(
        &setup,
        streams,
        &INTERRUPTED,
        &mut progress,
        sinks.save.as_deref(),
    );
    for w in warnings {
        eprintln!("warning: {w}");
    }
    let report = report?;
    let code = finish_plan(&setup, &report, &out)?;
    if let Some(path) = &sinks.save {
        println!(
            "recording in {}; open it with: rerun {}",
            path.display(),
            path.display()
        );
    }
    Ok(code)
}
