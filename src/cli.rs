//! The command line: parsing and printing only; the work is done by [`crate::pipeline`].

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use clap::{Parser, Subcommand};

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::batch::{self, BatchOptions, Job, SceneRun, Shard};
use crate::bench;
use crate::export::mjcf::export_mjcf_from_result;
use crate::kernel::Method;
use crate::metrics::result_file::evaluate_result_file;
use crate::metrics::Evaluation;
use crate::pipeline::{self, exit, Error, Overrides};
use crate::planner::Iterate;
use crate::report::{write_atomically, PlanReport};
use crate::robot::{Drive, Robot};
use crate::scene::{PlanMethod, Scene, DEFAULT_RADIUS};
use crate::setup::Setup;
use crate::summary::{self, SummaryRow};
use crate::sweep::{self, Grid};
use crate::viz;

/// The terminal progress line: rewritten in place on a terminal, one line per 10 iterations
/// otherwise (logs).
fn progress_line() -> impl FnMut(&Iterate) {
    let tty = std::io::stderr().is_terminal();
    move |it: &Iterate| {
        let line = it.summary();
        if tty {
            eprint!("\r{line}");
        } else if it.iteration.is_multiple_of(10) {
            eprintln!("{line}");
        }
        for note in &it.notes {
            if tty {
                eprintln!();
            }
            eprintln!("  {note}");
        }
    }
}

#[derive(Parser, Debug)]
#[command(
    name = "grasp-viz",
    version,
    about = "Power-grasp planner (IPCC) and visual debugger",
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// `grasp-viz SCENE`: plan the scene and watch it in the Rerun viewer.
    #[command(flatten)]
    pub watch: WatchArgs,
}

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
    #[arg(long, num_args = 0..=1, default_missing_value = rerun::DEFAULT_CONNECT_URL, value_name = "URL")]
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

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Plan a grasp for a scene and write the result file (JSON).
    Plan {
        /// The scene file.
        scene: PathBuf,
        /// Where to write the result (default: `results/<scene name>.result.json`).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        overrides: Overrides,
    },
    /// Judge a grasp by what keeps the object in the hand: contacts on the exact mesh, the
    /// Ferrari-Canny Q1 and the static hold test under gravity along six directions, for any
    /// result file (the planner's, or one written by hand with a base pose and joint values).
    Evaluate {
        /// A result file (`*.result.json`).
        result: PathBuf,
        /// Friction coefficient of the contacts (default: the file's `evaluation.friction`, else 0.5).
        #[arg(long, allow_negative_numbers = true)]
        friction: Option<f64>,
        /// Object density in kg/m^3 (default: the file's `evaluation.density_kg_m3`, else 500).
        #[arg(long, allow_negative_numbers = true)]
        density: Option<f64>,
        /// Write the evaluation as JSON here instead of printing a summary.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Export a grasp for a physics simulator.
    #[command(subcommand)]
    Export(Export),
    /// Plan many scenes, several at once, into one folder: a result file per scene and
    /// `summary.csv` and `summary.md`. A failing scene is reported and the rest go on; scenes
    /// whose result is already there are skipped (resume) unless `--force`.
    Batch {
        /// The scene files (their names, the file stems, must differ).
        #[arg(required = true)]
        scenes: Vec<PathBuf>,
        /// The output folder (created if needed).
        #[arg(long, default_value = "results/batch")]
        out: PathBuf,
        #[command(flatten)]
        runs: RunFlags,
        /// Run only the K-th of N slices of the scene list (0 <= K < N): `--shard 0/4`; with
        /// `env/N`, K is read from SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
        /// Plan every scene with each of these planners, comma-separated
        /// (`--methods ipcc,closeness,anneal`): runs named `<scene>.<method>`. With one, the
        /// same as `--method`.
        #[arg(
            long,
            value_delimiter = ',',
            value_name = "M,..",
            conflicts_with = "method"
        )]
        methods: Vec<PlanMethod>,
        #[command(flatten)]
        overrides: Overrides,
    },
    /// Plan one scene over a grid of initial kernel widths and sample radii: a batch of runs
    /// named `<scene>-alpha<A>-r<R>`, the summary, and SVG plots of Q_inf, Q1, iterations and
    /// time against alpha and against the relative density.
    Sweep {
        /// The scene file.
        scene: PathBuf,
        /// Initial kernel widths in m^2, comma-separated: `--alpha 1e-3,5e-4,2.5e-4`.
        #[arg(
            long,
            value_delimiter = ',',
            required = true,
            allow_negative_numbers = true
        )]
        alpha: Vec<f64>,
        /// Poisson-disk radii in m, comma-separated: `--radius 0.01,0.005`.
        #[arg(
            long,
            value_delimiter = ',',
            required = true,
            allow_negative_numbers = true
        )]
        radius: Vec<f64>,
        /// The output folder (created if needed; default `results/sweep-<scene>`).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        runs: RunFlags,
        /// SQP iteration limit (overrides `solver.max_iterations`).
        #[arg(long = "max-iters")]
        max_iterations: Option<usize>,
        /// Random seed (overrides `seed`).
        #[arg(long)]
        seed: Option<u64>,
        /// The planner: ipcc, closeness or anneal (overrides `method`).
        #[arg(long, value_name = "NAME")]
        method: Option<PlanMethod>,
        /// States of the refinement after each plan, 0 for none (overrides `refine.states`).
        #[arg(long = "refine-states", value_name = "N")]
        refine_states: Option<usize>,
        /// Plan from every approach of the search and keep the best grasp (sets
        /// `search.exhaustive`).
        #[arg(long = "search-all")]
        search_all: bool,
    },
    /// Merge the results in one or more folders (e.g. a batch's shards) into one summary.
    Summarize {
        /// Folders with `*.result.json` files.
        #[arg(required = true)]
        folders: Vec<PathBuf>,
        /// Write `summary.csv` and `summary.md` into this folder (default: print the table).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Benchmarks of the kernel methods at relative densities k (r = 0.01 / k m).
    #[command(subcommand)]
    Bench(Bench),
    /// Load a scene (or a bare URDF) and print the robot and the object as the planner sees them.
    Inspect {
        /// A scene file (`scenes/*.toml`) or a URDF file (`*.urdf`).
        path: PathBuf,
        /// Poisson-disk radius in m (overrides the scene's `sampling.radius`).
        #[arg(long)]
        radius: Option<f64>,
        /// Random seed of the sampling (overrides the scene's `seed`).
        #[arg(long)]
        seed: Option<u64>,
    },
}

/// How the runs of `batch` and `sweep` go.
#[derive(clap::Args, Debug)]
pub struct RunFlags {
    /// Runs at once (default: the number of cores).
    #[arg(long)]
    jobs: Option<usize>,
    /// Record every run to `<run>.rrd` in the output folder: recordings of one application, so
    /// one viewer lists the runs side by side (`rerun DIR/*.rrd`).
    #[arg(long)]
    save_rrd: bool,
    /// Plan runs whose result is already there.
    #[arg(long)]
    force: bool,
}

impl RunFlags {
    fn options(self, out: PathBuf) -> BatchOptions {
        BatchOptions {
            out,
            jobs: self
                .jobs
                .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
            save_rrd: self.save_rrd,
            force: self.force,
        }
    }
}

/// Set by Ctrl-C: the planner stops at the end of the current iteration.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// The benchmarks ([`crate::bench`]); each prints a table and can write it as CSV.
#[derive(Subcommand, Debug)]
pub enum Bench {
    /// One full evaluation (moments, G_d and its Jacobian) per method at the scene's initial
    /// pose and alpha, against brute force measured in the same run.
    Kernel {
        /// The scene file.
        scene: PathBuf,
        #[command(flatten)]
        options: BenchOptions,
    },
    /// A plan per density and method: mean SQP iteration time and final Q_inf.
    Plan {
        /// The scene file.
        scene: PathBuf,
        /// SQP iteration limit of each plan.
        #[arg(long = "max-iters", default_value_t = 40)]
        max_iterations: usize,
        #[command(flatten)]
        options: BenchOptions,
    },
}

/// What both benchmarks take.
#[derive(clap::Args, Debug)]
pub struct BenchOptions {
    /// Write the rows as CSV here (written whole).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Relative densities k, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "1,2,3,4,5,6,7,8")]
    pub densities: Vec<u32>,
    /// Kernel methods, comma-separated (brute force is the reference either way).
    #[arg(long, value_delimiter = ',', default_value = "brute,auto,grid,fgt,hybrid", value_parser = pipeline::parse_method)]
    pub methods: Vec<Method>,
}

/// The export formats.
#[derive(Subcommand, Debug)]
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

/// Runs a command and returns the exit code ([`exit`]); the error is a message for the user.
pub fn run(cli: Cli) -> Result<u8, Error> {
    let Some(command) = cli.command else {
        return watch(cli.watch);
    };
    match command {
        Command::Plan {
            scene,
            out,
            overrides,
        } => {
            let (setup, out) = load_for_planning(&scene, out, &overrides)?;
            let report = pipeline::plan_on_the_pool(&setup, &INTERRUPTED, &mut progress_line())?;
            finish_plan(&setup, &report, &out)
        }
        Command::Evaluate {
            result,
            friction,
            density,
            out,
        } => {
            let evaluation = evaluate_result_file(&result, friction, density)?;
            match out {
                Some(path) => {
                    let json = serde_json::to_string_pretty(&evaluation)
                        .expect("the evaluation has only serialisable fields");
                    write_atomically(&path, &json)
                        .map_err(|source| Error::Output { path, source })?;
                }
                None => print!("{}", describe_evaluation(&evaluation)),
            }
            Ok(exit::SUCCESS)
        }
        Command::Export(Export::Mjcf {
            result,
            out,
            friction,
            density,
        }) => {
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
        Command::Batch {
            scenes,
            out,
            runs,
            shard,
            methods,
            overrides,
        } => {
            let options = runs.options(out);
            let scenes = match shard {
                Some(text) => Shard::parse(&text, |v| std::env::var(v).ok())?.select(&scenes),
                None => scenes,
            };
            let jobs = batch::jobs(&scenes, &overrides, &methods);
            let rows = run_batch(&jobs, &options)?;
            Ok(batch_exit_code(&rows, jobs.len()))
        }
        Command::Sweep {
            scene,
            alpha,
            radius,
            out,
            runs: flags,
            max_iterations,
            seed,
            method,
            refine_states,
            search_all,
        } => {
            let grid = Grid::new(&alpha, &radius)?;
            let base = Overrides {
                max_iterations,
                seed,
                method,
                refine_states,
                search_all,
                ..Overrides::default()
            };
            let runs = grid.jobs(&scene, &base);
            let out = out.unwrap_or_else(|| {
                Path::new(pipeline::OUTPUT_FOLDER)
                    .join(format!("sweep-{}", batch::scene_name(&scene)))
            });
            let options = flags.options(out);
            let rows = run_batch(&runs, &options)?;
            for path in sweep::plot(&rows, &grid, &options.out)? {
                println!("plot: {}", path.display());
            }
            Ok(batch_exit_code(&rows, runs.len()))
        }
        Command::Summarize { folders, out } => {
            let rows = summary::summarize(&folders)?;
            match out {
                Some(folder) => write_summary(&folder, &rows)?,
                None => print!("{}", summary::to_markdown(&rows)),
            }
            Ok(exit::SUCCESS)
        }
        Command::Bench(bench) => run_bench(bench),
        Command::Inspect { path, radius, seed } => {
            let overrides = Overrides {
                radius,
                seed,
                ..Overrides::default()
            };
            let is_urdf = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("urdf"));
            let report = if is_urdf {
                let radius = match radius {
                    Some(r) => pipeline::positive_flag("--radius", r, "m")?,
                    None => DEFAULT_RADIUS,
                };
                inspect_urdf(&path, radius, seed.unwrap_or(0))?
            } else {
                describe_setup(&pipeline::load(&path, &overrides)?)
            };
            print!("{report}");
            Ok(exit::SUCCESS)
        }
    }
}

/// Runs a benchmark, prints its table and writes its CSV.
fn run_bench(bench: Bench) -> Result<u8, Error> {
    let (scene, options) = match &bench {
        Bench::Kernel { scene, options } | Bench::Plan { scene, options, .. } => (scene, options),
    };
    let scene = Scene::load(scene)?;
    let (table, csv) = match &bench {
        Bench::Kernel { .. } => {
            let rows = bench::kernel_bench(&scene, &options.densities, &options.methods)
                .map_err(Box::new)?;
            (bench::to_table(&rows), bench::to_csv(&rows))
        }
        Bench::Plan { max_iterations, .. } => {
            let rows = bench::plan_bench(
                &scene,
                &options.densities,
                &options.methods,
                *max_iterations,
            )
            .map_err(Box::new)?;
            (bench::plan_table(&rows), bench::plan_csv(&rows))
        }
    };
    print!("{table}");
    if let Some(path) = &options.csv {
        write_atomically(path, &csv).map_err(|source| Error::Output {
            path: path.clone(),
            source,
        })?;
    }
    Ok(exit::SUCCESS)
}

/// Loads a scene with the command-line overrides, checks that the result can be written,
/// and installs the Ctrl-C handler.
fn load_for_planning(
    scene: &Path,
    out: Option<PathBuf>,
    overrides: &Overrides,
) -> Result<(Setup, PathBuf), Error> {
    let setup = pipeline::load(scene, overrides)?;
    let out = match out {
        Some(path) => path,
        None => pipeline::default_output(&setup.scene.name, ".result.json")?,
    };
    pipeline::check_writable(&out)?;
    // A handler that cannot be installed (a second run in one process) leaves the default.
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
    Ok((setup, out))
}

/// Writes the result file, prints the one-line summary and returns the exit code of the status.
fn finish_plan(setup: &Setup, report: &PlanReport, out: &Path) -> Result<u8, Error> {
    pipeline::write_report(report, out)?;
    eprintln!();
    println!(
        "{}: {} after {} iterations, Q_inf {:.4e} -> {:.4e}; result in {}",
        setup.scene.name,
        report.status,
        report.iterations,
        report.q_inf.initial,
        report.q_inf.final_,
        out.display()
    );
    if let Some(why) = &report.failure {
        eprintln!("the plan failed: {why}");
    }
    Ok(match report.status.as_str() {
        "failed" => exit::PLAN_FAILED,
        "interrupted" => exit::INTERRUPTED,
        _ => exit::SUCCESS,
    })
}

/// Runs the jobs of `batch` or `sweep` with a progress bar, writes `summary.csv` and
/// `summary.md` of their rows into the output folder and prints the table.
fn run_batch(jobs: &[Job], options: &BatchOptions) -> Result<Vec<SummaryRow>, Error> {
    std::fs::create_dir_all(&options.out).map_err(|source| Error::Output {
        path: options.out.clone(),
        source,
    })?;
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
    let bar = indicatif::ProgressBar::new(jobs.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    let running = std::sync::Mutex::new(Vec::<String>::new());
    let show_running =
        |list: &Vec<String>| bar.set_message(format!("running: {}", list.join(", ")));
    let on_start = |job: &Job| {
        let mut list = running.lock().expect("no panic while held");
        list.push(job.name.clone());
        show_running(&list);
    };
    let on_done = |job: &Job, run: &SceneRun| {
        let mut list = running.lock().expect("no panic while held");
        list.retain(|n| *n != job.name);
        show_running(&list);
        let line = describe_scene_run(run);
        if bar.is_hidden() {
            eprintln!("{line}");
        } else {
            bar.println(line);
        }
        bar.inc(1);
    };
    let runs = batch::run(jobs, options, &INTERRUPTED, &on_start, &on_done)?;
    bar.finish_and_clear();
    let rows: Vec<SummaryRow> = runs.iter().map(|r| r.row().clone()).collect();
    write_summary(&options.out, &rows)?;
    print!("{}", summary::to_markdown(&rows));
    println!(
        "results and summary.csv, summary.md in {}",
        options.out.display()
    );
    Ok(rows)
}

/// The exit code of a batch of `expected` jobs that gave `rows`.
fn batch_exit_code(rows: &[SummaryRow], expected: usize) -> u8 {
    if INTERRUPTED.load(Ordering::Relaxed) {
        exit::INTERRUPTED
    } else if rows.len() == expected && rows.iter().all(SummaryRow::succeeded) {
        exit::SUCCESS
    } else {
        exit::PLAN_FAILED
    }
}

/// One line per finished scene of a batch.
fn describe_scene_run(run: &SceneRun) -> String {
    let row = run.row();
    let what = match run {
        SceneRun::Planned(_) => "planned",
        SceneRun::Skipped(_) => "skipped (result already there; --force plans it again)",
        SceneRun::Failed(_) => "FAILED",
    };
    match (&row.figures, &row.error) {
        (_, Some(error)) => format!("{}: {what}: {error}", row.scene),
        (Some(f), None) => format!(
            "{}: {what}, {} after {} iterations, {:.1} s, holds in {} of 6 directions",
            row.scene,
            row.status,
            f.iterations,
            f.time_s,
            f.hold_directions.map_or("?".into(), |n| n.to_string())
        ),
        (None, None) => format!("{}: {what}", row.scene),
    }
}

/// Writes `summary.csv` and `summary.md` of `rows` into `folder`, each whole.
fn write_summary(folder: &Path, rows: &[SummaryRow]) -> Result<(), Error> {
    std::fs::create_dir_all(folder).map_err(|source| Error::Output {
        path: folder.to_path_buf(),
        source,
    })?;
    for (name, text) in [
        ("summary.csv", summary::to_csv(rows)),
        ("summary.md", summary::to_markdown(rows)),
    ] {
        let path = folder.join(name);
        write_atomically(&path, &text).map_err(|source| Error::Output { path, source })?;
    }
    Ok(())
}

/// `grasp-viz SCENE`: the plan with the viewer (see [`crate::viz`]).
fn watch(args: WatchArgs) -> Result<u8, Error> {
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
        sinks = viz::Sinks::default_for(pipeline::default_output(&setup.scene.name, ".rrd")?);
    }
    let (streams, warnings) = viz::recording(&setup.scene.name, &sinks);
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    if streams.is_empty() {
        eprintln!("warning: no viewer or recording: planning without one");
        let report = pipeline::plan_on_the_pool(&setup, &INTERRUPTED, &mut progress_line())?;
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

fn inspect_urdf(path: &Path, radius: f64, seed: u64) -> Result<String, Error> {
    let clock = Instant::now();
    let robot = Robot::load(path)?;
    let load = clock.elapsed();
    let clock = Instant::now();
    let samples = robot.sample_hulls(radius, seed)?;
    let sampling = clock.elapsed();
    let counts: Vec<Option<usize>> = samples
        .iter()
        .map(|s| s.as_ref().map(|s| s.len()))
        .collect();
    Ok(describe_robot(&robot, &counts, radius, load, sampling))
}

fn describe_setup(setup: &Setup) -> String {
    let counts: Vec<Option<usize>> = setup
        .hand_samples
        .iter()
        .map(|s| s.as_ref().map(|s| s.len()))
        .collect();
    let t = &setup.timing;
    let mut out = describe_robot(
        &setup.robot,
        &counts,
        setup.scene.sampling.radius,
        t.robot_load,
        t.robot_sampling,
    );
    let o = &setup.object;
    let (lo, hi) = o.mesh.aabb();
    let extent = hi - lo;
    let s = &setup.object_samples;
    let _ = writeln!(out, "\nobject {}", setup.scene.object.mesh.display());
    let _ = writeln!(
        out,
        "  {} triangles, {} ({}), scale {:.6} x file units, translation [{:.6}, {:.6}, {:.6}] m",
        o.mesh.triangles.len(),
        if o.closed { "closed" } else { "open" },
        format!("centred at its {:?} centroid", o.centre).to_lowercase(),
        o.scale,
        o.translation.x,
        o.translation.y,
        o.translation.z
    );
    let _ = writeln!(
        out,
        "  extent after normalisation {:.4} x {:.4} x {:.4} m, area {:.5} m^2",
        extent.x,
        extent.y,
        extent.z,
        o.mesh.area()
    );
    let _ = writeln!(
        out,
        "  {} samples at r = {} m ({:.3e} m^2 per sample); load {}, sampling {}",
        s.len(),
        s.radius,
        s.area_per_sample(),
        ms(t.object_load),
        ms(t.object_sampling)
    );
    let base = &setup.initial.base;
    let rpy = base.rotation.euler_angles();
    let _ = writeln!(
        out,
        "\ninitial base translation [{:.4}, {:.4}, {:.4}] m, rpy [{:.4}, {:.4}, {:.4}] rad",
        base.translation.x, base.translation.y, base.translation.z, rpy.0, rpy.1, rpy.2
    );
    let (gap, link) = setup.initial_clearance;
    let _ = writeln!(
        out,
        "  closest link to the object: `{}`, {:.1} mm away",
        setup.robot.links[link].name,
        gap * 1e3
    );
    for (d, v) in setup.robot.dofs.iter().zip(&setup.initial.q) {
        let _ = writeln!(out, "  {} = {v:.4}", d.name);
    }
    out
}

fn describe_robot(
    robot: &Robot,
    sample_counts: &[Option<usize>],
    radius: f64,
    load: Duration,
    sampling: Duration,
) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "robot `{}` ({})", robot.name, robot.urdf.display());
    let _ = writeln!(
        out,
        "  {} links, {} joints; free variables: 6 (floating base) + {} joints",
        robot.links.len(),
        robot.joints.len(),
        robot.dofs.len()
    );
    let _ = writeln!(
        out,
        "  load {}, hull sampling {} at r = {radius} m",
        ms(load),
        ms(sampling)
    );
    let _ = writeln!(out, "free joints (bounds):");
    for d in &robot.dofs {
        let kind = format!("{:?}", robot.joints[d.joint].kind).to_lowercase();
        let _ = writeln!(out, "  {:<24} {kind:<9} [{}, {}]", d.name, d.lower, d.upper);
    }
    let coupled: Vec<_> = robot.joints.iter().filter(|j| j.mimics.is_some()).collect();
    if !coupled.is_empty() {
        let _ = writeln!(out, "mimic couplings:");
        for j in coupled {
            let text = match j.drive {
                Drive::Dof {
                    dof,
                    multiplier,
                    offset,
                } => format!("= {multiplier} * {} + {offset}", robot.dofs[dof].name),
                Drive::Locked { value } => format!("held at {value}"),
            };
            let _ = writeln!(out, "  {:<24} {text}", j.name);
        }
    }
    let _ = writeln!(out, "links (hull vertices, hull volume, samples):");
    let mut total = 0;
    for (link, count) in robot.links.iter().zip(sample_counts) {
        match (&link.hull, count) {
            (Some(h), Some(n)) => {
                total += n;
                let _ = writeln!(
                    out,
                    "  {:<24} {:>5} vertices  {:>10.3e} m^3  {:>6} samples",
                    link.name,
                    h.vertex_count(),
                    h.volume,
                    n
                );
            }
            _ => {
                let _ = writeln!(out, "  {:<24} (no geometry)", link.name);
            }
        }
    }
    let _ = writeln!(out, "  total hand samples: {total}");
    for w in &robot.warnings {
        let _ = writeln!(out, "warning: {w}");
    }
    out
}

/// The evaluation as a few lines of text.
fn describe_evaluation(e: &Evaluation) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "links in contact: {} ({} contacts)",
        if e.links_in_contact.is_empty() {
            "none".to_string()
        } else {
            e.links_in_contact.join(", ")
        },
        e.contacts.len()
    );
    let _ = writeln!(
        out,
        "fingers touching: {} of {}{}",
        e.fingers_in_contact.len(),
        e.fingers,
        if e.fingers_in_contact.is_empty() {
            String::new()
        } else {
            format!(" ({})", e.fingers_in_contact.join(", "))
        }
    );
    let _ = writeln!(
        out,
        "Q1 {:.4e} (force closure: {}), friction {}, mass {:.3} kg",
        e.q1, e.force_closure, e.friction, e.mass_kg
    );
    let _ = writeln!(
        out,
        "Q1 without friction {:.4e} (form closure: {})",
        e.q1_frictionless, e.form_closure
    );
    for h in &e.hold {
        let _ = writeln!(
            out,
            "  gravity {}: holds {:.2}x its weight{}",
            h.gravity,
            h.weight_multiple,
            if h.holds { "" } else { "  (FAILS)" }
        );
    }
    let _ = writeln!(out, "holds in all six directions: {}", e.holds);
    out
}

fn ms(d: Duration) -> String {
    format!("{:.1} ms", d.as_secs_f64() * 1e3)
}
