//! Every fast kernel method against brute force: the moments per (object sample, link) and the
//! quality G_d with its Jacobian, on random and real scenes, for kernel widths from 1e-5 to
//! 1e-2 m^2, with samples on cell boundaries and with a link out of reach.
//!
//! The bound checked is the contract of `grasp_viz::ipcc::kernel`: for every sample and link with
//! `M` hand samples, `|da| <= tol M` and `|du| <= tol M sqrt(alpha)`, plus `1e-12 M` (resp.
//! `1e-12 M sqrt(alpha)`) for floating-point rounding. For the quality it becomes
//! `|dG_d| <= tol A_o sum_x g_d(x) sum_l A_l M_l` and, with `w = v + omega x x` the velocity
//! of the object sample carried by the link's twist for variable `k`,
//! `|dJ_dk| <= tol (2 A_o / alpha) sqrt(alpha) sum_l A_l M_l sum_x g_d(x) |w_lk(x)|`.

use crate::common;

use std::path::Path;

use grasp_viz::baselines;
use grasp_viz::ipcc::kernel::{build, BruteForce, KernelEvaluator, KernelMoments, SourceLink};
use grasp_viz::ipcc::quality::{evaluate, world_samples};
use grasp_viz::ipcc::wrench::{support_table, SupportTable, WrenchDirections};
use grasp_viz::model::kinematics::{link_jacobians, Configuration, LinkJacobian};
use grasp_viz::model::scene::Scene;
use grasp_viz::model::scene::{KernelMethod, DEFAULT_TOLERANCE};
use grasp_viz::plan::control::Control;
use grasp_viz::plan::observer::Silent;
use grasp_viz::plan::setup::Setup;
use nalgebra::{Isometry3, Point3, Unit, Vector3};

/// The fast methods under test.
const FAST: [KernelMethod; 4] = [
    KernelMethod::Auto,
    KernelMethod::Grid,
    KernelMethod::Fgt,
    KernelMethod::Hybrid,
];

/// Kernel widths from 1e-5 to 1e-2 m^2.
const ALPHAS: [f64; 4] = [1e-5, 1e-4, 1e-3, 1e-2];

/// Floating-point slack relative to the mass (sums of up to thousands of terms).
const ROUNDING: f64 = 1e-12;

/// Checks the moment bounds of `fast` against `exact` for sources `sizes` (samples per link).
fn check_moments(
    fast: &KernelMoments,
    exact: &KernelMoments,
    sizes: &[usize],
    alpha: f64,
    tol: f64,
    what: &str,
) {
    assert_eq!(fast.links, exact.links);
    assert_eq!(fast.target_count(), exact.target_count());
    for x in 0..exact.target_count() {
        for (block, &m) in sizes.iter().enumerate() {
            let (f, e) = (fast.get(x, block), exact.get(x, block));
            let mass = m as f64;
            let da = (f[0] - e[0]).abs();
            assert!(
                da <= (tol + ROUNDING) * mass,
                "{what}: a of sample {x}, link {block}: {} vs exact {}, error {da:e} above \
                 tol {tol:e} x mass {mass}",
                f[0],
                e[0]
            );
            let du = Vector3::new(f[1] - e[1], f[2] - e[2], f[3] - e[3]).norm();
            assert!(
                du <= (tol + ROUNDING) * mass * alpha.sqrt(),
                "{what}: u of sample {x}, link {block}: error {du:e} m above tol {tol:e} x \
                 mass {mass} x sqrt(alpha) {}",
                alpha.sqrt()
            );
        }
    }
}

/// A test problem: object samples with normals, the support table and hand links with their
/// area per sample and pose derivatives.
struct Problem {
    targets: Vec<Point3<f64>>,
    support: SupportTable,
    object_weight: f64,
    links: Vec<Vec<Point3<f64>>>,
    link_weights: Vec<f64>,
    jacobians: Vec<LinkJacobian>,
}

impl Problem {
    fn sources(&self) -> Vec<SourceLink<'_>> {
        self.links
            .iter()
            .enumerate()
            .map(|(link, points)| SourceLink { link, points })
            .collect()
    }

    fn sizes(&self) -> Vec<usize> {
        self.links.iter().map(Vec::len).collect()
    }

    /// Checks `method` against brute force at `alpha` and `tol`: moments and quality.
    fn check(&self, method: KernelMethod, alpha: f64, tol: f64, what: &str) {
        let what = format!("{what}, {method}, alpha {alpha:e}, tol {tol:e}");
        let sources = self.sources();
        let exact = BruteForce::new(&self.targets, alpha).moments(&sources);
        let mut evaluator = build(method, &self.targets, alpha, tol);
        let fast = evaluator.moments(&sources);
        check_moments(&fast, &exact, &self.sizes(), alpha, tol, &what);
        self.check_quality(&fast, &exact, alpha, tol, &what);
    }

    fn check_quality(
        &self,
        fast: &KernelMoments,
        exact: &KernelMoments,
        alpha: f64,
        tol: f64,
        what: &str,
    ) {
        let quality = |m| {
            evaluate(
                &self.support,
                self.object_weight,
                m,
                &self.link_weights,
                &self.jacobians,
                alpha,
            )
        };
        let (qf, qe) = (quality(fast), quality(exact));
        let slack = tol + ROUNDING;
        for d in 0..self.support.direction_count() {
            let g_sum: f64 = self.support.row(d).iter().sum();
            let mass: f64 = self
                .sizes()
                .iter()
                .zip(&self.link_weights)
                .map(|(&m, w)| w * m as f64)
                .sum::<f64>()
                * self.object_weight
                * g_sum;
            let dg = (qf.g[d] - qe.g[d]).abs();
            assert!(
                dg <= slack * mass,
                "{what}: G_{d} = {} vs exact {}: error {dg:e} above tol {tol:e} x mass {mass:e}",
                qf.g[d],
                qe.g[d]
            );
            for k in 0..qe.jacobian.ncols() {
                let bound = self.jacobian_bound(d, k, alpha) * slack;
                let dj = (qf.jacobian[(d, k)] - qe.jacobian[(d, k)]).abs();
                assert!(
                    dj <= bound,
                    "{what}: dG_{d}/dtheta_{k} = {} vs exact {}: error {dj:e} above the bound \
                     {bound:e} for tol {tol:e}",
                    qf.jacobian[(d, k)],
                    qe.jacobian[(d, k)]
                );
            }
        }
    }

    /// `(2 A_o / alpha) sqrt(alpha) sum_l A_l M_l sum_x g_d(x) |v_lk + omega_lk x x|`.
    fn jacobian_bound(&self, d: usize, k: usize, alpha: f64) -> f64 {
        let g = self.support.row(d);
        (0..self.links.len())
            .map(|l| {
                let (v, w) = (
                    self.jacobians[l].linear.column(k).into_owned(),
                    self.jacobians[l].angular.column(k).into_owned(),
                );
                let carried: f64 = self
                    .targets
                    .iter()
                    .zip(g)
                    .map(|(x, g)| g * (v + w.cross(&x.coords)).norm())
                    .sum();
                self.link_weights[l] * self.links[l].len() as f64 * carried
            })
            .sum::<f64>()
            * 2.0
            * self.object_weight
            / alpha.sqrt()
    }
}

/// Points on a sphere of radius `r` about `c` (Fibonacci lattice) with outward normals.
fn sphere(c: Point3<f64>, r: f64, n: usize) -> (Vec<Point3<f64>>, Vec<Unit<Vector3<f64>>>) {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let s = (1.0 - z * z).sqrt();
            let a = golden * i as f64;
            let dir = Vector3::new(s * a.cos(), s * a.sin(), z);
            (c + dir * r, Unit::new_normalize(dir))
        })
        .unzip()
}

/// A random rigid-motion derivative per link (3 variables), for the Jacobian checks.
fn random_jacobians(rng: &mut common::TestRng, links: usize) -> Vec<LinkJacobian> {
    (0..links)
        .map(|_| LinkJacobian {
            linear: nalgebra::Matrix3xX::from_fn(3, |_, _| rng.range(-1.0, 1.0)),
            angular: nalgebra::Matrix3xX::from_fn(3, |_, _| rng.range(-3.0, 3.0)),
        })
        .collect()
}

/// An object sphere of radius 5 cm (1500 samples, 2.3 mm apart) and three links: a patch
/// hugging the surface (0.5 to 3 mm off it), a blob a centimetre away, and a shell of random
/// points.
fn random_problem(seed: u64) -> Problem {
    let mut rng = common::TestRng::new(seed);
    let centre = Point3::new(rng.range(-0.01, 0.01), 0.02, rng.range(-0.01, 0.01));
    let (targets, normals) = sphere(centre, 0.05, 1500);
    let support = support_table(&WrenchDirections::sphere(16), &targets, &normals, 0.1, 0.15);
    let patch: Vec<Point3<f64>> = (0..300)
        .map(|_| {
            let dir = Vector3::new(
                rng.range(0.6, 1.0),
                rng.range(-0.4, 0.4),
                rng.range(-0.4, 0.4),
            );
            centre + dir.normalize() * (0.05 + rng.range(0.0005, 0.003))
        })
        .collect();
    let blob: Vec<Point3<f64>> = (0..200)
        .map(|_| {
            centre
                + Vector3::new(
                    rng.range(-0.02, 0.02),
                    0.06 + rng.range(0.0, 0.02),
                    rng.range(-0.02, 0.02),
                )
        })
        .collect();
    let shell: Vec<Point3<f64>> = (0..150)
        .map(|_| {
            let dir = Vector3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            );
            centre + dir.normalize() * rng.range(0.05, 0.2)
        })
        .collect();
    let links = vec![patch, blob, shell];
    let jacobians = random_jacobians(&mut rng, links.len());
    Problem {
        targets,
        support,
        object_weight: 2e-5,
        link_weights: vec![3e-5, 2e-5, 1e-5],
        links,
        jacobians,
    }
}

#[test]
#[ignore = "slow tier: `cargo test --release -- --ignored` (CI runs it)"]
fn fast_methods_match_brute_force_on_random_scenes() {
    for seed in [1, 2] {
        let problem = random_problem(seed);
        for method in FAST {
            for alpha in ALPHAS {
                for tol in [DEFAULT_TOLERANCE, 1e-9] {
                    problem.check(method, alpha, tol, &format!("random scene {seed}"));
                }
            }
        }
    }
}

/// The mug scene at `radius` with the hand at its initial pose moved by `shift` (m) along
/// the palm normal (world +y), as a test problem over the sampled links.
fn mug_problem(radius: f64, shift: f64) -> Problem {
    let path = common::repo().join("scenes/barrett_mug.toml");
    let mut scene = Scene::load(Path::new(&path)).unwrap();
    scene.sampling.radius = radius;
    let setup = Setup::load(scene).unwrap();
    let mut cfg: Configuration = setup.initial.clone();
    cfg.base = Isometry3::translation(0.0, shift, 0.0) * cfg.base;
    let (poses, jacobians) = link_jacobians(&setup.robot, &cfg);
    let world = world_samples(&setup.hand_samples, &poses);
    let samples = &setup.object_samples;
    let sampled: Vec<usize> = (0..world.len()).filter(|&l| world[l].is_some()).collect();
    Problem {
        targets: samples.points.clone(),
        support: support_table(
            &WrenchDirections::sphere(24),
            &samples.points,
            &samples.normals,
            0.1,
            0.15,
        ),
        object_weight: samples.area_per_sample(),
        links: sampled.iter().map(|&l| world[l].clone().unwrap()).collect(),
        link_weights: sampled
            .iter()
            .map(|&l| setup.hand_samples[l].as_ref().unwrap().area_per_sample())
            .collect(),
        jacobians: sampled.iter().map(|&l| jacobians[l].clone()).collect(),
    }
}

#[test]
fn fast_methods_match_brute_force_on_the_mug() {
    // Initial pose (about 2 cm from the mug) and 1.5 cm closer.
    for shift in [0.0, 0.015] {
        let problem = mug_problem(0.015, shift);
        for method in FAST {
            for alpha in ALPHAS {
                problem.check(
                    method,
                    alpha,
                    DEFAULT_TOLERANCE,
                    &format!("mug, shift {shift} m"),
                );
            }
        }
    }
}

/// Object samples on the planes `k s` of a lattice of spacing `side` (faces, edges and
/// corners of cells of that side), hand samples on the same planes one layer up, and hand
/// samples exactly at the cut-off distance `reach` from object samples.
fn boundary_problem(side: f64, reach: f64) -> Problem {
    let lattice = |n: i32, offset: f64| -> Vec<Point3<f64>> {
        let mut points = Vec::new();
        for i in -n..=n {
            for j in -n..=n {
                for k in 0..=1 {
                    let z = k as f64 * side + offset;
                    points.push(Point3::new(i as f64 * side, j as f64 * side, z));
                }
            }
        }
        points
    };
    let targets = lattice(4, 0.0);
    let mut rng = common::TestRng::new(5);
    let (_, normals) = sphere(Point3::origin(), 1.0, targets.len());
    let support = support_table(&WrenchDirections::sphere(12), &targets, &normals, 0.1, 0.15);
    let at_reach = targets
        .iter()
        .map(|p| p + Vector3::new(reach, 0.0, 0.0))
        .collect();
    let links = vec![lattice(3, side), at_reach];
    Problem {
        jacobians: random_jacobians(&mut rng, links.len()),
        targets,
        support,
        object_weight: 1e-5,
        link_weights: vec![1e-5, 1e-5],
        links,
    }
}

#[test]
fn samples_on_cell_boundaries() {
    let alpha = 1e-4;
    let reach = grasp_viz::ipcc::kernel::cutoff_radius(alpha, DEFAULT_TOLERANCE);
    for method in FAST {
        // The cell side may depend on the samples: guess, read the cells used, and retry
        // until the samples lie on the boundaries of the cells the evaluator used.
        let mut side = reach;
        for attempt in 0.. {
            let problem = boundary_problem(side, reach);
            let mut evaluator = build(method, &problem.targets, alpha, DEFAULT_TOLERANCE);
            evaluator.moments(&problem.sources());
            let cells = evaluator.structure().cells;
            let used = 2.0 * cells[0].half_extent.x;
            if (used - side).abs() <= 1e-12 * side {
                for c in cells.iter() {
                    let k = c.centre.coords / side - Vector3::repeat(0.5);
                    assert!(
                        (k - k.map(f64::round)).amax() < 1e-9,
                        "{method}: cells off the lattice"
                    );
                }
                problem.check(
                    method,
                    alpha,
                    DEFAULT_TOLERANCE,
                    "samples on cell boundaries",
                );
                break;
            }
            assert!(attempt < 3, "{method}: the cell side does not settle");
            side = used;
        }
    }
}

#[test]
fn a_link_out_of_reach_has_no_moments() {
    let mut problem = random_problem(3);
    // Move the shell 1 m away: beyond the cut-off for every alpha up to 1e-2 (R = 0.39 m).
    for p in &mut problem.links[2] {
        *p += Vector3::new(1.0, 0.0, 0.0);
    }
    for method in FAST {
        for alpha in ALPHAS {
            let moments = build(method, &problem.targets, alpha, DEFAULT_TOLERANCE)
                .moments(&problem.sources());
            assert!(
                moments.entries().iter().all(|e| e.block != 2),
                "{method}, alpha {alpha:e}: the far link has entries (all must be exactly zero)"
            );
            problem.check(method, alpha, DEFAULT_TOLERANCE, "far link");
        }
    }
}

#[test]
fn results_do_not_depend_on_the_number_of_threads() {
    let problem = random_problem(4);
    for method in FAST {
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let moments = build(method, &problem.targets, 1e-3, DEFAULT_TOLERANCE)
                    .moments(&problem.sources());
                let q = evaluate(
                    &problem.support,
                    problem.object_weight,
                    &moments,
                    &problem.link_weights,
                    &problem.jacobians,
                    1e-3,
                );
                (moments, q.g, q.jacobian)
            })
        };
        assert!(
            run(1) == run(3),
            "{method}: results differ between 1 and 3 threads"
        );
    }
}

#[test]
fn structure_changes_only_with_the_cells() {
    let problem = random_problem(6);
    for method in FAST {
        let mut evaluator = build(method, &problem.targets, 1e-3, DEFAULT_TOLERANCE);
        let sources = problem.sources();
        evaluator.moments(&sources);
        let first = evaluator.structure();
        assert!(!first.cells.is_empty(), "{method}: no cells used");
        evaluator.moments(&sources);
        assert_eq!(
            evaluator.structure().generation,
            first.generation,
            "{method}: same cells"
        );
        let far: Vec<Point3<f64>> = problem.links[2]
            .iter()
            .map(|p| p + Vector3::x() * 5.0)
            .collect();
        evaluator.moments(&[SourceLink {
            link: 2,
            points: &far,
        }]);
        let none = evaluator.structure();
        assert!(
            none.generation != first.generation && none.cells.is_empty(),
            "{method}"
        );
        evaluator.prepare(1e-4);
        evaluator.moments(&sources);
        let finer = evaluator.structure();
        assert!(
            finer.generation != none.generation,
            "{method}: new alpha, new cells"
        );
        let side = |s: &grasp_viz::ipcc::kernel::Structure| s.cells[0].half_extent.x;
        assert!(
            side(&finer) < side(&first),
            "{method}: cells shrink with alpha"
        );
    }
}

/// A short plan of the default scene with the fast method ends at a Q_inf within 1% of brute
/// force's, and the result file names the method of every alpha stage.
#[test]
fn a_short_plan_with_auto_matches_brute_force() {
    let plan = |method: KernelMethod| {
        let mut scene = Scene::load(&common::repo().join("scenes/barrett_mug.toml")).unwrap();
        scene.sampling.radius = 0.01;
        scene.solver.max_iterations = 12;
        scene.kernel.alpha_stage_iterations = 6;
        scene.kernel.method = method;
        let setup = Setup::load(scene).unwrap();
        baselines::plan(&setup, &Control::new(), &mut Silent).unwrap()
    };
    let (brute, auto) = (plan(KernelMethod::Brute), plan(KernelMethod::Auto));
    let (q_brute, q_auto) = (brute.q_inf.final_, auto.q_inf.final_);
    assert!(
        (q_auto - q_brute).abs() <= 0.01 * q_brute.abs(),
        "final Q_inf: auto {q_auto:e}, brute force {q_brute:e}"
    );
    assert_eq!(auto.kernel.method, "auto");
    assert!(auto.kernel.stages.len() >= 2, "two alpha stages");
    for stage in &auto.kernel.stages {
        assert!(
            ["auto:grid", "auto:hybrid"].contains(&stage.method.as_str()),
            "stage at alpha {:e}: {}",
            stage.alpha_m2,
            stage.method
        );
    }
    assert!(brute.kernel.stages.iter().all(|s| s.method == "brute"));
}
