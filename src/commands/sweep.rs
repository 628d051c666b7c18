//! `grasp-viz sweep`: one scene over a grid of initial kernel widths alpha and sample radii r,
//! run as a batch ([`crate::commands::batch`]), with SVG plots of Q_inf, Q1, iterations and time against
//! alpha (one line per density) and against the relative density `k = 0.01 m / r` (one line
//! per alpha): the tuning of the two parameters as a picture instead of a guess.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::batch::{self, scene_name, Job, RunFlags};
use super::output::OUTPUT_FOLDER;
use super::overrides::{positive_flag, OverrideError};
use super::summary::{Figures, SummaryRow};
use super::{Error, Overrides};
use crate::model::scene::PlanMethod;
use crate::util::atomic_write::write_atomically;

/// The most runs one sweep plans (alpha values times radii).
pub const MAX_SWEEP_RUNS: usize = 1000;

/// The radius of relative density 1 (the paper's `r = 0.01 / k` m).
pub const UNIT_DENSITY_RADIUS: f64 = 0.01;

/// Plan one scene over a grid of initial kernel widths and sample radii: a batch of runs
/// named `<scene>-alpha<A>-r<R>`, the summary, and SVG plots of Q_inf, Q1, iterations and
/// time against alpha and against the relative density.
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
    for path in plot(&rows, &grid, &options.out)? {
        println!("plot: {}", path.display());
    }
    Ok(batch::exit_code(&rows, runs.len()))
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

/// A figure of a run, for plotting.
struct Metric {
    /// The file name part and the axis label.
    key: &'static str,
    label: &'static str,
    value: fn(&Figures) -> Option<f64>,
    log_scale: bool,
}

const METRICS: [Metric; 4] = [
    Metric {
        key: "q_inf",
        label: "Q_inf (scene alpha)",
        value: |f| Some(f.q_inf),
        log_scale: true,
    },
    Metric {
        key: "q1",
        label: "Q1 (Ferrari-Canny)",
        value: |f| f.q1,
        log_scale: false,
    },
    Metric {
        key: "iterations",
        label: "SQP iterations",
        value: |f| Some(f.iterations as f64),
        log_scale: false,
    },
    Metric {
        key: "time",
        label: "time (s)",
        value: |f| Some(f.time_s),
        log_scale: false,
    },
];

/// Draws `sweep_<metric>.svg` into `folder` for each metric; returns the files written.
pub fn plot(rows: &[SummaryRow], grid: &Grid, folder: &Path) -> Result<Vec<PathBuf>, SweepError> {
    let mut written = Vec::new();
    for metric in &METRICS {
        let path = folder.join(format!("sweep_{}.svg", metric.key));
        let mut svg = String::new();
        draw(&mut svg, rows, grid, metric).map_err(|e| SweepError::Plot {
            path: path.clone(),
            message: e.to_string(),
        })?;
        write_atomically(&path, &svg).map_err(|source| SweepError::Write {
            path: path.clone(),
            source,
        })?;
        written.push(path);
    }
    Ok(written)
}

/// The figure of the run at (alpha, radius), if it ran.
fn value_at(rows: &[SummaryRow], metric: &Metric, alpha: f64, radius: f64) -> Option<f64> {
    rows.iter()
        .filter_map(|r| r.figures.as_ref())
        .find(|f| f.alpha_m2 == alpha && f.radius_m == radius)
        .and_then(metric.value)
        .filter(|v| v.is_finite() && (!metric.log_scale || *v > 0.0))
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// Two panels: the metric against alpha (a line per radius) and against the relative density
/// (a line per alpha).
fn draw(svg: &mut String, rows: &[SummaryRow], grid: &Grid, metric: &Metric) -> DrawResult {
    let root = SVGBackend::with_string(svg, (1000, 420)).into_drawing_area();
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(500);
    let density = |r: f64| UNIT_DENSITY_RADIUS / r;
    let by_alpha: Vec<(String, Vec<(f64, f64)>)> = grid
        .radii
        .iter()
        .map(|&r| {
            let points = grid
                .alphas
                .iter()
                .filter_map(|&a| Some((a, value_at(rows, metric, a, r)?)))
                .collect();
            (format!("r = {:.1} mm", r * 1e3), points)
        })
        .collect();
    let by_density: Vec<(String, Vec<(f64, f64)>)> = grid
        .alphas
        .iter()
        .map(|&a| {
            let points = grid
                .radii
                .iter()
                .filter_map(|&r| Some((density(r), value_at(rows, metric, a, r)?)))
                .collect();
            (format!("alpha = {a:.1e} m^2"), points)
        })
        .collect();
    panel(&left, metric, "initial alpha (m^2)", true, &by_alpha)?;
    panel(
        &right,
        metric,
        "relative density k = 0.01 m / r",
        false,
        &by_density,
    )?;
    root.present()?;
    Ok(())
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if lo == hi {
        let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        return (lo - pad, hi + pad);
    }
    (lo, hi)
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    metric: &Metric,
    x_label: &str,
    log_x: bool,
    series: &[(String, Vec<(f64, f64)>)],
) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let xs = series.iter().flat_map(|(_, p)| p.iter().map(|q| q.0));
    let ys = series.iter().flat_map(|(_, p)| p.iter().map(|q| q.1));
    let (x0, x1) = range(xs);
    let (y0, y1) = range(ys);
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(metric.label, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(64);
    // The four combinations of linear and logarithmic axes have different chart types.
    macro_rules! finish {
        ($chart:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_desc(x_label)
                .y_desc(metric.label)
                .draw()?;
            for (i, (name, points)) in series.iter().enumerate() {
                let colour = Palette99::pick(i).to_rgba();
                chart
                    .draw_series(LineSeries::new(
                        points.iter().copied(),
                        colour.stroke_width(2),
                    ))?
                    .label(name.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2))
                    });
                chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, colour.filled())))?;
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()?;
        }};
    }
    match (log_x, metric.log_scale) {
        (true, true) => {
            finish!(builder.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())?)
        }
        (true, false) => finish!(builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1)?),
        (false, true) => finish!(builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale())?),
        (false, false) => finish!(builder.build_cartesian_2d(x0..x1, y0..y1)?),
    }
    Ok(())
}
