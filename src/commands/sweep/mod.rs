//! `grasp-viz sweep`: one scene over a grid of initial kernel widths alpha and sample radii r,
//! run as a batch ([`crate::commands::batch`]), with SVG and PNG plots ([`plot()`]) of Q_inf, Q1,
//! iterations and time against alpha (one line per density) and against the relative density
//! `k = 0.01 m / r` (one line per alpha): the tuning of the two parameters as a picture instead
//! of a guess.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::style::{register_font, FontStyle};

use super::batch::{self, scene_name, Job, RunFlags};
use super::output::OUTPUT_FOLDER;
use super::overrides::{positive_flag, OverrideError};
use super::summary::SummaryRow;
use super::{Error, Overrides};
use crate::model::scene::PlanMethod;
use crate::util::atomic_write::write_atomically;
use crate::viz;
use plot::{render_png, render_svg, Figure, METRICS};

mod plot;
pub use plot::PLOT_SIZE;

/// The most runs one sweep plans (alpha values times radii).
pub const MAX_SWEEP_RUNS: usize = 1000;

/// The radius of relative density 1 (the paper's `r = 0.01 / k` m).
pub const UNIT_DENSITY_RADIUS: f64 = 0.01;

/// Plan one scene over a grid of initial kernel widths and sample radii: a batch of runs
/// named `<scene>-alpha<A>-r<R>`, the summary, and SVG and PNG plots of Q_inf, Q1,
/// iterations and time against alpha and against the relative density.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// The scene file.
    pub scene: PathBuf,
    /// Initial kernel widths in m^2, comma-separated: `--alpha 1e-3,5e-4,2.5e-4`.
    #[arg(
        long,
        value_delimiter = ',',
        required = true,
        allow_negative_numbers = true
    )]
    pub alpha: Vec<f64>,
    /// Poisson-disk radii in m, comma-separated: `--radius 0.01,0.005`.
    #[arg(
        long,
        value_delimiter = ',',
        required = true,
        allow_negative_numbers = true
    )]
    pub radius: Vec<f64>,
    /// The output folder (created if needed; default `results/sweep-<scene>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub runs: RunFlags,
    /// SQP iteration limit (overrides `solver.max_iterations`).
    #[arg(long = "max-iters")]
    pub max_iterations: Option<usize>,
    /// Random seed (overrides `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// The planner: ipcc, closeness or anneal (overrides `method`).
    #[arg(long, value_name = "NAME")]
    pub method: Option<PlanMethod>,
    /// States of the refinement after each plan, 0 for none (overrides `refine.states`).
    #[arg(long = "refine-states", value_name = "N")]
    pub refine_states: Option<usize>,
    /// Plan from every approach of the search and keep the best grasp (sets
    /// `search.exhaustive`).
    #[arg(long = "search-all")]
    pub search_all: bool,
    /// The memory the sweep's plans at once may take together, GiB (default 8).
    #[arg(
        long = "memory-budget",
        value_name = "GIB",
        allow_negative_numbers = true
    )]
    pub memory_budget: Option<f64>,
}

/// Plans the grid of runs as a batch, writes the summary and the plots.
pub fn run(args: SweepArgs) -> Result<u8, Error> {
    let grid = Grid::new(&args.alpha, &args.radius)?;
    let base = Overrides {
        max_iterations: args.max_iterations,
        seed: args.seed,
        method: args.method,
        refine_states: args.refine_states,
        search_all: args.search_all,
        memory_budget: args.memory_budget,
        ..Overrides::default()
    };
    base.check()?;
    let runs = grid.jobs(&args.scene, &base);
    let out = args.out.unwrap_or_else(|| {
        Path::new(OUTPUT_FOLDER).join(format!("sweep-{}", scene_name(&args.scene)))
    });
    let options = args.runs.options(out)?;
    let rows = batch::run_with_progress(&runs, &options)?;
    let plots = plot(&rows, &grid, &options.out)?;
    for path in &plots.files {
        println!("plot: {}", path.display());
    }
    if let Some(warning) = &plots.warning {
        eprintln!("warning: {warning}");
    }
    if options.save_rrd {
        let path = options.out.join("sweep.rrd");
        record_figures(&path, &scene_name(&args.scene), &plots, &options.out)?;
        println!("the figures in the viewer: rerun {}", path.display());
    }
    Ok(batch::exit_code(&rows, runs.len()))
}

/// The sweep's PNG figures and its summary table as the recording `path`, beside the runs'.
fn record_figures(path: &Path, scene: &str, plots: &Plots, folder: &Path) -> Result<(), Error> {
    let read = |file: &Path| {
        std::fs::read(file).map_err(|source| SweepError::Read {
            path: file.to_path_buf(),
            source,
        })
    };
    let figures = plots
        .files
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "png"))
        .map(|f| {
            Ok(viz::Figure {
                name: f
                    .file_stem()
                    .map_or_else(String::new, |s| s.to_string_lossy().into_owned()),
                png: read(f)?,
            })
        })
        .collect::<Result<Vec<_>, SweepError>>()?;
    let table = String::from_utf8_lossy(&read(&folder.join("summary.md"))?).into_owned();
    viz::save_figures(path, &format!("sweep {scene}"), &figures, &table)
        .map_err(SweepError::Figures)?;
    Ok(())
}

/// The grid of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Initial kernel widths, m^2.
    pub alphas: Vec<f64>,
    /// Poisson-disk radii, m.
    pub radii: Vec<f64>,
}

#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    #[error(transparent)]
    Value(#[from] OverrideError),
    #[error("--alpha and --radius need at least one value each")]
    Empty,
    #[error(
        "--alpha and --radius give {runs} runs: give at most {MAX_SWEEP_RUNS} (each is a plan)"
    )]
    TooManyRuns { runs: usize },
    #[error("cannot draw {}: {message}", path.display())]
    Plot { path: PathBuf, message: String },
    #[error("cannot read {}: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Figures(viz::FiguresError),
    #[error("cannot write {}: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}

impl Grid {
    /// The grid of the given values, each checked finite and positive.
    pub fn new(alphas: &[f64], radii: &[f64]) -> Result<Grid, SweepError> {
        if alphas.is_empty() || radii.is_empty() {
            return Err(SweepError::Empty);
        }
        let runs = alphas.len().saturating_mul(radii.len());
        if runs > MAX_SWEEP_RUNS {
            return Err(SweepError::TooManyRuns { runs });
        }
        let alphas = alphas
            .iter()
            .map(|&a| positive_flag("--alpha", a, "m^2"))
            .collect::<Result<_, _>>()?;
        let radii = radii
            .iter()
            .map(|&r| positive_flag("--radius", r, "m"))
            .collect::<Result<_, _>>()?;
        Ok(Grid { alphas, radii })
    }

    /// One job per (alpha, radius), named `<scene>-alpha<a>-r<r>`, on top of `base`.
    pub fn jobs(&self, scene: &Path, base: &Overrides) -> Vec<Job> {
        let stem = scene_name(scene);
        let mut jobs = Vec::new();
        for &radius in &self.radii {
            for &alpha in &self.alphas {
                jobs.push(Job {
                    scene: scene.to_path_buf(),
                    name: format!("{stem}-alpha{alpha:e}-r{radius:e}"),
                    overrides: Overrides {
                        alpha: Some(alpha),
                        radius: Some(radius),
                        ..base.clone()
                    },
                });
            }
        }
        jobs
    }
}

/// Fonts for the PNG's text, the first readable one taken (plotters ships none, and its bitmap
/// backend draws the glyphs itself): DejaVu Sans where Debian, Ubuntu, Arch and Fedora put it,
/// Liberation Sans, then Arial on macOS and Windows.
pub const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/liberation-sans/LiberationSans-Regular.ttf",
    "/System/Library/Fonts/Supplemental/Arial.ttf",
    "/Library/Fonts/Arial.ttf",
    r"C:\Windows\Fonts\arial.ttf",
];

/// What [`plot()`] wrote.
#[derive(Debug)]
pub struct Plots {
    /// Each metric's SVG, and the PNG beside it when there was a font to draw its text.
    pub files: Vec<PathBuf>,
    /// Why the PNGs were skipped, for the caller to show.
    pub warning: Option<String>,
}

/// Draws `sweep_<metric>.svg` and `sweep_<metric>.png` into `folder` for each metric; returns
/// the files written. Without a font (none of [`FONT_PATHS`]) the PNGs are skipped, with a
/// warning saying so, and the SVGs are written all the same (their viewer brings the font).
pub fn plot(rows: &[SummaryRow], grid: &Grid, folder: &Path) -> Result<Plots, SweepError> {
    let font = sans_serif();
    let mut files = Vec::new();
    for metric in &METRICS {
        let figure = Figure::new(rows, grid, metric);
        let svg_path = folder.join(format!("sweep_{}.svg", metric.key));
        let svg = render_svg(&figure).map_err(plot_error(&svg_path))?;
        write_atomically(&svg_path, &svg).map_err(write_error(&svg_path))?;
        files.push(svg_path);
        if font.is_some() {
            let png_path = folder.join(format!("sweep_{}.png", metric.key));
            let png = render_png(&figure).map_err(plot_error(&png_path))?;
            write_atomically(&png_path, &png).map_err(write_error(&png_path))?;
            files.push(png_path);
        }
    }
    let warning = font.is_none().then(|| {
        format!(
            "no font for the PNG plots' text (looked for {}): wrote the SVGs only \
             (on Debian or Ubuntu, `apt-get install fonts-dejavu-core` gives one)",
            FONT_PATHS.join(", ")
        )
    });
    Ok(Plots { files, warning })
}

fn plot_error(path: &Path) -> impl FnOnce(Box<dyn std::error::Error>) -> SweepError + '_ {
    move |e| SweepError::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

fn write_error(path: &Path) -> impl FnOnce(std::io::Error) -> SweepError + '_ {
    move |source| SweepError::Write {
        path: path.to_path_buf(),
        source,
    }
}

/// The font registered as plotters' sans-serif, or `None` when none of [`FONT_PATHS`] is one.
/// Looked for once per process: plotters keeps a registered font for good (it wants the
/// bytes `'static`, so they are leaked, once).
fn sans_serif() -> Option<&'static Path> {
    static FONT: OnceLock<Option<PathBuf>> = OnceLock::new();
    FONT.get_or_init(|| {
        FONT_PATHS
            .iter()
            .map(Path::new)
            .find(|path| {
                std::fs::read(path).is_ok_and(|bytes| {
                    let bytes = Box::leak(bytes.into_boxed_slice());
                    register_font("sans-serif", FontStyle::Normal, bytes).is_ok()
                })
            })
            .map(Path::to_path_buf)
    })
    .as_deref()
}
