//! The kernel benchmark (`grasp-viz bench kernel`): every kernel method against brute force,
//! measured side by side in one run, at several sample densities of one scene.
//!
//! For each relative density `k` the scene is loaded and sampled at `r = 0.01 / k` m; at the
//! scene's initial configuration and kernel width (`kernel.alpha`), every method makes one
//! full evaluation: the kernel moments and [`quality::evaluate`] (`G_d` and its Jacobian for
//! all directions). Times are the best of several repetitions after a warm-up.
//!
//! The plan benchmark (`grasp-viz bench plan`, [`plan_bench`]) plans the scene with every
//! method at every density: the paper's Figures 3 and 4. The grasp benchmark (`grasp-viz bench
//! grasp`, [`grasp_bench`]) plans whole grasps and splits each one's time by phase.

mod grasp;
mod plan;

pub use grasp::{grasp_bench, grasp_csv, grasp_table, Against, GraspBenchRow};
pub use plan::{plan_bench, plan_csv, plan_table, PlanBenchRow, PLAN_BRUTE_MAX_PAIRS};

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use nalgebra::{DMatrix, Point3};

use crate::ipcc::kernel::{self, cutoff_radius, KernelEvaluator, SourceLink};
use crate::ipcc::quality::{self, Quality};
use crate::model::kinematics::{link_jacobians, LinkJacobian};
use crate::model::scene::KernelMethod;
use crate::model::scene::Scene;
use crate::plan::pipeline::PlanError;
use crate::plan::setup::{Setup, SetupError};

use super::output::write_output;
use super::{exit, Error};
use clap::Subcommand;
use std::path::PathBuf;

/// Brute force runs only up to this many pairs (`N M`): beyond it one evaluation would take
/// many minutes. Its rows are then marked skipped, and the other methods have no speedup or
/// error (nothing is extrapolated).
pub const BRUTE_MAX_PAIRS: f64 = 1.2e10;

/// Repetitions stop after this much time per method (at least one after the warm-up)...
const TIME_BUDGET: Duration = Duration::from_secs(5);
/// ... or after this many.
const MAX_REPETITIONS: usize = 7;

/// One line of the benchmark: a method at a density.
#[derive(Clone, Debug, PartialEq)]
pub struct KernelBenchRow {
    /// Relative density `k` (`r = 0.01 / k` m).
    pub density: u32,
    pub radius_m: f64,
    pub object_samples: usize,
    pub hand_samples: usize,
    /// The evaluator's name (`auto` reports its pick, e.g. `auto:grid`).
    pub method: String,
    /// One full evaluation (moments + quality), best of the repetitions; `None`: skipped.
    pub seconds: Option<f64>,
    /// Brute force's time over this one, both measured in this run.
    pub speedup: Option<f64>,
    /// Largest error against brute force, relative to the size of what it is an error of:
    /// `max_d |dG_d| / max_d |G_d|`, and for the Jacobian the same per group of columns with
    /// one unit (the base translation, m; the rotation and joint columns, rad).
    pub max_rel_error: Option<f64>,
    /// Pairs closer than the cut-off radius per second of the moments per worker thread (for
    /// brute force every pair counts: it computes them all).
    pub pairs_per_s_core: Option<f64>,
}

/// Why the benchmark could not run.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    #[error("benchmark at density {density}: {source}")]
    Setup {
        density: u32,
        #[source]
        source: SetupError,
    },
    #[error("benchmark: density {0} is not in 1..=64")]
    Density(u32),
    #[error("bench grasp --against {}: {} on {}: {message}", binary.display(), binary.display(), scene.display())]
    Against {
        binary: PathBuf,
        scene: PathBuf,
        message: String,
    },
    #[error("plan benchmark at density {density} with kernel {method}: {source}")]
    Plan {
        density: u32,
        method: KernelMethod,
        #[source]
        source: Box<PlanError>,
    },
}

/// The benchmarks; each prints a table and can write it as CSV.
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
    /// Whole grasps, one at a time, as `plan` makes them: each one's time split by phase
    /// (sampling, search, SQP, stage ends, closing, selection, refinement, evaluation, rest),
    /// its iterations, approaches and verdict; medians per hand.
    Grasp {
        /// The scene files.
        #[arg(required = true)]
        scenes: Vec<PathBuf>,
        /// Write the rows as CSV here (written whole).
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Another grasp-viz binary (the build before a change): it plans every scene too,
        /// alternating with this one, and the table sets the two side by side.
        #[arg(long, value_name = "BINARY")]
        against: Option<PathBuf>,
        #[command(flatten)]
        overrides: super::Overrides,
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
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "brute,auto,grid,fgt,hybrid"
    )]
    pub methods: Vec<KernelMethod>,
}

/// Runs a benchmark, prints its table and writes its CSV.
pub fn run(bench: Bench) -> Result<u8, Error> {
    let (table, csv, path) = match bench {
        Bench::Kernel { scene, options } => {
            let scene = Scene::load(&scene)?;
            let rows =
                kernel_bench(&scene, &options.densities, &options.methods).map_err(Box::new)?;
            (to_table(&rows), to_csv(&rows), options.csv)
        }
        Bench::Plan {
            scene,
            max_iterations,
            options,
        } => {
            let scene = Scene::load(&scene)?;
            let rows = plan_bench(&scene, &options.densities, &options.methods, max_iterations)
                .map_err(Box::new)?;
            (plan_table(&rows), plan_csv(&rows), options.csv)
        }
        Bench::Grasp {
            scenes,
            csv,
            against,
            overrides,
        } => {
            overrides.check()?;
            let rows = grasp_bench(&scenes, &overrides, against.as_deref())?;
            (grasp_table(&rows), grasp_csv(&rows), csv)
        }
    };
    print!("{table}");
    if let Some(path) = &path {
        write_output(path, &csv)?;
    }
    Ok(exit::SUCCESS)
}

/// `scene` loaded and sampled at the relative density `density` (`r = 0.01 / density` m).
fn load_at_density(scene: &Scene, density: u32) -> Result<Setup, BenchError> {
    if !(1..=64).contains(&density) {
        return Err(BenchError::Density(density));
    }
    let mut scene = scene.clone();
    scene.sampling.radius = 0.01 / density as f64;
    Setup::load(scene).map_err(|source| BenchError::Setup { density, source })
}

/// Everything one density needs: the samples (with their support table) and the hand at
/// the initial configuration.
struct Fixture {
    setup: Setup,
    world: Vec<Option<Vec<Point3<f64>>>>,
    jacobians: Vec<LinkJacobian>,
    alpha: f64,
    tolerance: f64,
}

impl Fixture {
    fn load(scene: &Scene, density: u32) -> Result<Fixture, BenchError> {
        let setup = load_at_density(scene, density)?;
        let (poses, jacobians) = link_jacobians(&setup.robot, &setup.initial);
        let world = quality::world_samples(&setup.hand_samples, &poses);
        let (alpha, tolerance) = (setup.scene.kernel.alpha, setup.scene.kernel.tolerance);
        Ok(Fixture {
            setup,
            world,
            jacobians,
            alpha,
            tolerance,
        })
    }

    fn sources(&self) -> (Vec<SourceLink<'_>>, Vec<f64>) {
        self.world
            .iter()
            .enumerate()
            .filter_map(|(link, points)| {
                let samples = self.setup.hand_samples[link].as_ref()?;
                let points = points.as_deref()?;
                Some((SourceLink { link, points }, samples.area_per_sample()))
            })
            .unzip()
    }

    /// One full evaluation: (quality, time of the moments, total time).
    fn evaluate(&self, evaluator: &mut dyn KernelEvaluator) -> (Quality, Duration, Duration) {
        let (sources, weights) = self.sources();
        let clock = Instant::now();
        let moments = evaluator.moments(&sources);
        let kernel_time = clock.elapsed();
        let q = quality::evaluate(
            &self.setup.support,
            self.setup.object_samples.area_per_sample(),
            &moments,
            &weights,
            &self.jacobians,
            self.alpha,
        );
        (q, kernel_time, clock.elapsed())
    }

    /// Best times (moments, total) of the repetitions after a warm-up, and the last result; an
    /// evaluation slower than [`TIME_BUDGET`] is measured once.
    fn measure(&self, evaluator: &mut dyn KernelEvaluator) -> (Quality, Duration, Duration) {
        let (mut q, mut best_kernel, mut best) = self.evaluate(evaluator);
        if best < TIME_BUDGET {
            (best_kernel, best) = (Duration::MAX, Duration::MAX);
            let start = Instant::now();
            for _ in 0..MAX_REPETITIONS {
                let (next, kernel_time, total) = self.evaluate(evaluator);
                (q, best_kernel, best) = (next, best_kernel.min(kernel_time), best.min(total));
                if start.elapsed() >= TIME_BUDGET {
                    break;
                }
            }
        }
        (q, best_kernel, best)
    }

    fn pairs(&self) -> f64 {
        let hand: usize = self.world.iter().flatten().map(Vec::len).sum();
        self.setup.object_samples.len() as f64 * hand as f64
    }
}

/// Runs the benchmark on `scene` at the relative `densities` for `methods`; brute force is
/// always measured (it is the reference) unless it would exceed [`BRUTE_MAX_PAIRS`].
pub fn kernel_bench(
    scene: &Scene,
    densities: &[u32],
    methods: &[KernelMethod],
) -> Result<Vec<KernelBenchRow>, BenchError> {
    let threads = rayon::current_num_threads() as f64;
    let mut rows = Vec::new();
    for &density in densities {
        let fx = Fixture::load(scene, density)?;
        let row = |method: String| KernelBenchRow {
            density,
            radius_m: fx.setup.scene.sampling.radius,
            object_samples: fx.setup.object_samples.len(),
            hand_samples: fx.setup.hand_sample_count(),
            method,
            seconds: None,
            speedup: None,
            max_rel_error: None,
            pairs_per_s_core: None,
        };
        let targets = &fx.setup.object_samples.points;
        let reference = if fx.pairs() <= BRUTE_MAX_PAIRS {
            let mut brute = kernel::build(KernelMethod::Brute, targets, fx.alpha, fx.tolerance);
            let (q, kernel_time, total) = fx.measure(brute.as_mut());
            rows.push(KernelBenchRow {
                seconds: Some(total.as_secs_f64()),
                speedup: Some(1.0),
                max_rel_error: Some(0.0),
                pairs_per_s_core: Some(fx.pairs() / kernel_time.as_secs_f64() / threads),
                ..row("brute".to_string())
            });
            Some((q, total))
        } else {
            rows.push(row("brute (skipped)".to_string()));
            None
        };
        let (sources, _) = fx.sources();
        let useful = useful_pairs(targets, &sources, cutoff_radius(fx.alpha, fx.tolerance));
        for &method in methods.iter().filter(|&&m| m != KernelMethod::Brute) {
            let mut evaluator = kernel::build(method, targets, fx.alpha, fx.tolerance);
            let (q, kernel_time, total) = fx.measure(evaluator.as_mut());
            rows.push(KernelBenchRow {
                seconds: Some(total.as_secs_f64()),
                speedup: reference
                    .as_ref()
                    .map(|(_, t)| t.as_secs_f64() / total.as_secs_f64()),
                max_rel_error: reference.as_ref().map(|(r, _)| relative_error(&q, r)),
                pairs_per_s_core: Some(useful / kernel_time.as_secs_f64() / threads),
                ..row(evaluator.name().to_string())
            });
        }
    }
    Ok(rows)
}

/// The error of `q` against `reference` as defined for [`KernelBenchRow::max_rel_error`].
pub fn relative_error(q: &Quality, reference: &Quality) -> f64 {
    let max_abs = |v: &mut dyn Iterator<Item = f64>| v.fold(0.0f64, |m, x| m.max(x.abs()));
    let ratio = |err: f64, size: f64| if err == 0.0 { 0.0 } else { err / size };
    let g = ratio(
        max_abs(&mut q.g.iter().zip(&reference.g).map(|(a, b)| a - b)),
        max_abs(&mut reference.g.iter().copied()),
    );
    let columns = |j: &DMatrix<f64>, range: std::ops::Range<usize>| {
        j.columns(range.start, range.len()).into_owned()
    };
    let n = reference.jacobian.ncols();
    [0..3.min(n), 3.min(n)..n]
        .into_iter()
        .map(|range| {
            let reference = columns(&reference.jacobian, range.clone());
            let diff = columns(&q.jacobian, range) - &reference;
            ratio(diff.amax(), reference.amax())
        })
        .fold(g, f64::max)
}

/// The number of (object sample, hand sample) pairs closer than `reach` (m), counted exactly
/// through cells of side `reach`.
fn useful_pairs(targets: &[Point3<f64>], sources: &[SourceLink<'_>], reach: f64) -> f64 {
    use std::collections::HashMap;
    let key = |p: &Point3<f64>| (p / reach).map(|c| c.floor() as i64);
    let mut cells: HashMap<_, Vec<Point3<f64>>> = HashMap::new();
    for p in targets {
        cells.entry(key(p)).or_default().push(*p);
    }
    let mut count = 0u64;
    for y in sources.iter().flat_map(|s| s.points) {
        let c = key(y);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let near = c + nalgebra::Vector3::new(dx, dy, dz);
                    if let Some(points) = cells.get(&near) {
                        count += points
                            .iter()
                            .filter(|x| (*x - y).norm_squared() < reach * reach)
                            .count() as u64;
                    }
                }
            }
        }
    }
    count as f64
}

/// The rows as CSV with the header
/// `density,radius_m,object_samples,hand_samples,method,seconds,speedup,max_rel_error,pairs_per_s_core`
/// (empty fields where a figure was not measured).
pub fn to_csv(rows: &[KernelBenchRow]) -> String {
    let mut csv = String::from(
        "density,radius_m,object_samples,hand_samples,method,seconds,speedup,max_rel_error,\
         pairs_per_s_core\n",
    );
    let field = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:e}"));
    for r in rows {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{}",
            r.density,
            r.radius_m,
            r.object_samples,
            r.hand_samples,
            r.method,
            field(r.seconds),
            field(r.speedup),
            field(r.max_rel_error),
            field(r.pairs_per_s_core)
        );
    }
    csv
}

/// The rows as an aligned text table.
pub fn to_table(rows: &[KernelBenchRow]) -> String {
    let mut out = format!(
        "{:>7} {:>8} {:>8} {:>7} {:<16} {:>10} {:>9} {:>9} {:>12}\n",
        "density",
        "r (m)",
        "object",
        "hand",
        "method",
        "time (s)",
        "speedup",
        "rel err",
        "pairs/s/core"
    );
    let cell = |v: Option<f64>, f: &dyn Fn(f64) -> String| v.map_or("-".to_string(), f);
    for r in rows {
        let _ = writeln!(
            out,
            "{:>7} {:>8.5} {:>8} {:>7} {:<16} {:>10} {:>9} {:>9} {:>12}",
            r.density,
            r.radius_m,
            r.object_samples,
            r.hand_samples,
            r.method,
            cell(r.seconds, &|v| format!("{v:.4}")),
            cell(r.speedup, &|v| format!("{v:.1}")),
            cell(r.max_rel_error, &|v| format!("{v:.1e}")),
            cell(r.pairs_per_s_core, &|v| format!("{v:.3e}")),
        );
    }
    out
}
