//! The kernel-integral objective G_d (Eq. 6) and its Jacobian against central differences,
//! and the kernel moments against their definition.

use crate::common;

use grasp_viz::ipcc::kernel::{BruteForce, KernelEvaluator, SourceLink};
use grasp_viz::ipcc::quality::{evaluate, world_samples, Quality};
use grasp_viz::ipcc::wrench::{support_table, SupportTable, WrenchDirections};
use grasp_viz::model::kinematics::{link_jacobians, link_poses, Configuration};
use grasp_viz::model::mesh::SurfaceSamples;
use grasp_viz::model::robot::Robot;
use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

/// Points on a sphere of radius `r` (Fibonacci lattice) with outward normals.
fn sphere_samples(r: f64, n: usize) -> (Vec<Point3<f64>>, Vec<Unit<Vector3<f64>>>) {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let s = (1.0 - z * z).sqrt();
            let a = golden * i as f64;
            let dir = Vector3::new(s * a.cos(), s * a.sin(), z);
            (Point3::from(dir * r), Unit::new_normalize(dir))
        })
        .unzip()
}

struct Fixture {
    robot: Robot,
    hand: Vec<Option<SurfaceSamples>>,
    object: Vec<Point3<f64>>,
    support: SupportTable,
    alpha: f64,
}

impl Fixture {
    fn new() -> Fixture {
        let robot = Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap();
        let hand = robot.sample_hulls(0.01, 3).unwrap();
        let (object, normals) = sphere_samples(0.08, 600);
        let support = support_table(&WrenchDirections::sphere(24), &object, &normals, 0.3, 0.1);
        Fixture {
            robot,
            hand,
            object,
            support,
            alpha: 1e-3,
        }
    }

    fn quality(&self, cfg: &Configuration) -> Quality {
        let (poses, jacobians) = link_jacobians(&self.robot, cfg);
        let world = world_samples(&self.hand, &poses);
        let (sources, weights): (Vec<SourceLink>, Vec<f64>) = world
            .iter()
            .enumerate()
            .filter_map(|(link, pts)| {
                pts.as_ref().map(|p| {
                    let w = self.hand[link].as_ref().unwrap().area_per_sample();
                    (SourceLink { link, points: p }, w)
                })
            })
            .unzip();
        let moments = BruteForce::new(&self.object, self.alpha).moments(&sources);
        evaluate(
            &self.support,
            2e-4,
            &moments,
            &weights,
            &jacobians,
            self.alpha,
        )
    }
}

#[test]
fn moments_match_their_definition() {
    let fx = Fixture::new();
    let cfg = Configuration {
        base: Isometry3::translation(0.0, 0.0, -0.12),
        q: fx.robot.default_dofs(),
    };
    let poses = link_poses(&fx.robot, &cfg);
    let world = world_samples(&fx.hand, &poses);
    let palm = world[0].as_ref().unwrap();
    let moments = BruteForce::new(&fx.object, fx.alpha).moments(&[SourceLink {
        link: 0,
        points: palm,
    }]);
    for x in [0, 17, 599] {
        let p = fx.object[x];
        let (mut a, mut u) = (0.0, Vector3::zeros());
        for y in palm {
            let k = (-(p - y).norm_squared() / fx.alpha).exp();
            a += k;
            u += (p - y) * k;
        }
        let row = moments.get(x, 0);
        assert!((row[0] - a).abs() <= 1e-12 * a.max(1.0));
        assert!((Vector3::new(row[1], row[2], row[3]) - u).amax() <= 1e-12);
        assert!((Vector3::new(row[4], row[5], row[6]) - p.coords.cross(&u)).amax() <= 1e-12);
    }
}

#[test]
fn objective_gradient_matches_finite_differences() {
    let fx = Fixture::new();
    let mut rng = common::TestRng::new(11);
    for _ in 0..3 {
        let cfg = Configuration {
            base: Isometry3::from_parts(
                Translation3::new(rng.range(-0.02, 0.02), rng.range(-0.02, 0.02), -0.13),
                UnitQuaternion::from_scaled_axis(Vector3::new(
                    rng.range(-0.3, 0.3),
                    rng.range(-0.3, 0.3),
                    rng.range(-0.3, 0.3),
                )),
            ),
            q: fx
                .robot
                .dofs
                .iter()
                .map(|d| rng.range(d.lower, d.upper.min(1.5)))
                .collect(),
        };
        let q = fx.quality(&cfg);
        let scale = q.jacobian.amax();
        assert!(scale > 0.0, "the hand must be within the kernel's reach");
        let h = 1e-6;
        for k in 0..cfg.dimension() {
            let mut delta = vec![0.0; cfg.dimension()];
            delta[k] = h;
            let plus = fx.quality(&cfg.step(&delta)).g;
            delta[k] = -h;
            let minus = fx.quality(&cfg.step(&delta)).g;
            for d in 0..plus.len() {
                let fd = (plus[d] - minus[d]) / (2.0 * h);
                let err = (fd - q.jacobian[(d, k)]).abs();
                assert!(
                    err <= 1e-6 * scale,
                    "dG_{d}/dtheta_{k}: analytic {} vs fd {fd} (scale {scale})",
                    q.jacobian[(d, k)]
                );
            }
        }
    }
}
