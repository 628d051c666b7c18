//! Tests of `grasp_viz::ipcc::wrench`: the closed-form friction-cone support against brute force, the
//! support table, and the direction sets.

use std::f64::consts::PI;

use grasp_viz::ipcc::wrench::{
    force_weight, optimal_force, scaled_wrench, support, support_table, WrenchDirections,
};
use nalgebra::{Point3, Unit, Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const FRICTIONS: [f64; 4] = [0.0, 0.1, 0.5, 1.0];

/// Standard normal by Box-Muller.
fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
}

fn random_vector3(rng: &mut ChaCha8Rng) -> Vector3<f64> {
    Vector3::from_fn(|_, _| gaussian(rng))
}

fn random_unit3(rng: &mut ChaCha8Rng) -> Unit<Vector3<f64>> {
    Unit::new_normalize(random_vector3(rng))
}

fn random_unit6(rng: &mut ChaCha8Rng) -> Vector6<f64> {
    Vector6::from_fn(|_, _| gaussian(rng)).normalize()
}

/// Two unit vectors completing `n` to an orthonormal basis.
fn tangent_basis(n: &Unit<Vector3<f64>>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if n.x.abs() < 0.6 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = n.cross(&helper).normalize();
    (u, n.cross(&u))
}

/// `max ⟨a, f⟩` over a grid of the unit friction cone: 50 normal forces λ in [0, 1] times 2000
/// tangent angles at the rim `|t| = μλ` and at half of it, plus the axis `t = 0`.
fn brute_support(a: &Vector3<f64>, n: &Unit<Vector3<f64>>, mu: f64) -> f64 {
    let (u, v) = tangent_basis(n);
    let mut best = f64::NEG_INFINITY;
    for k in 0..50 {
        let lambda = k as f64 / 49.0;
        let axis = -n.into_inner() * lambda;
        best = best.max(a.dot(&axis));
        for j in 0..2000 {
            let phi = 2.0 * PI * j as f64 / 2000.0;
            let rim = (u * phi.cos() + v * phi.sin()) * (mu * lambda);
            best = best.max(a.dot(&(axis + rim)));
            best = best.max(a.dot(&(axis + rim * 0.5)));
        }
    }
    best
}

/// Random and degenerate force weights `a`: along `±n`, tangential, zero, and Gaussian at scales
/// from 1e-3 to 1e3.
fn test_cases(rng: &mut ChaCha8Rng, count: usize) -> Vec<(Vector3<f64>, Unit<Vector3<f64>>)> {
    let mut cases = Vec::new();
    for i in 0..count {
        let n = random_unit3(rng);
        let scale = 10f64.powf(rng.random_range(-3.0..3.0));
        let a = match i % 10 {
            0 => n.into_inner() * scale,
            1 => -n.into_inner() * scale,
            2 => tangent_basis(&n).0 * scale,
            3 => Vector3::zeros(),
            _ => random_vector3(rng) * scale,
        };
        cases.push((a, n));
    }
    cases
}

#[test]
fn support_matches_brute_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for mu in FRICTIONS {
        for (a, n) in test_cases(&mut rng, 60) {
            let closed = support(&a, &n, mu);
            let brute = brute_support(&a, &n, mu);
            assert!(closed >= 0.0);
            assert!(
                brute <= closed + 1e-12 * (1.0 + a.norm()),
                "brute force {brute} beats closed form {closed} (a = {a:?}, mu = {mu})"
            );
            assert!(
                closed - brute <= 1e-4 * a.norm() * (1.0 + mu),
                "closed form {closed} far above brute force {brute} (a = {a:?}, mu = {mu})"
            );
        }
    }
}

#[test]
fn optimal_force_lies_in_the_cone_and_attains_the_support() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for mu in FRICTIONS {
        for (a, n) in test_cases(&mut rng, 500) {
            let f = optimal_force(&a, &n, mu);
            let lambda = -f.dot(&n);
            let tangential = (f + n.into_inner() * lambda).norm();
            assert!(
                (0.0..=1.0 + 1e-12).contains(&lambda),
                "normal force {lambda}"
            );
            assert!(tangential <= mu * lambda + 1e-12, "outside the cone: {f:?}");
            let g = support(&a, &n, mu);
            assert!(
                (a.dot(&f) - g).abs() <= 1e-12 * a.norm().max(1.0),
                "<a, f*> = {} but support = {g}; a {a:?} n {n:?} mu {mu} f {f:?}",
                a.dot(&f)
            );
            // Zero exactly when nothing can be gained; otherwise the full unit normal force.
            if g == 0.0 {
                assert_eq!(f, Vector3::zeros());
            } else {
                assert!((lambda - 1.0).abs() <= 1e-12);
            }
        }
    }
}

#[test]
fn support_is_zero_without_friction_when_pulling() {
    let n = Unit::new_normalize(Vector3::new(0.0, 0.0, 1.0));
    // Along the outward normal a hand can only pull, which it cannot.
    assert_eq!(support(&Vector3::new(0.0, 0.0, 2.0), &n, 0.5), 0.0);
    // Inward: the full unit normal force, friction adds nothing.
    assert_eq!(support(&Vector3::new(0.0, 0.0, -2.0), &n, 0.5), 2.0);
    assert_eq!(
        optimal_force(&Vector3::new(0.0, 0.0, -2.0), &n, 0.5),
        Vector3::new(0.0, 0.0, -1.0)
    );
    // Purely tangential: friction only.
    assert!((support(&Vector3::new(3.0, 4.0, 0.0), &n, 0.1) - 0.5).abs() < 1e-15);
    assert_eq!(support(&Vector3::new(3.0, 4.0, 0.0), &n, 0.0), 0.0);
}

#[test]
fn force_weight_is_the_adjoint_of_the_scaled_wrench() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for _ in 0..200 {
        let w = random_unit6(&mut rng);
        let x = Point3::from(random_vector3(&mut rng) * 0.1);
        let f = random_vector3(&mut rng);
        let length = rng.random_range(0.05..1.0);
        let lhs = w.dot(&scaled_wrench(&x, &f, length));
        let rhs = force_weight(&w, &x, length).dot(&f);
        assert!((lhs - rhs).abs() <= 1e-12 * (1.0 + lhs.abs()));
    }
}

#[test]
fn support_table_matches_support_with_torque() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let directions = WrenchDirections::sphere(128);
    let points: Vec<Point3<f64>> = (0..300)
        .map(|_| Point3::from(Vector3::from_fn(|_, _| rng.random_range(-0.15..0.15))))
        .collect();
    let normals: Vec<_> = (0..points.len()).map(|_| random_unit3(&mut rng)).collect();
    let (mu, length) = (0.5, 0.15);
    let table = support_table(&directions, &points, &normals, mu, length);

    assert_eq!(table.direction_count(), 128);
    assert_eq!(table.sample_count(), 300);
    assert_eq!(table.as_slice().len(), 128 * 300);
    let mut positive = 0;
    for (d, w) in directions.iter().enumerate() {
        assert_eq!(table.row(d), &table.as_slice()[d * 300..(d + 1) * 300]);
        for (i, (x, n)) in points.iter().zip(&normals).enumerate() {
            let g = table.get(d, i);
            // The objective <w_d, ŵ(x, f)> of Eq. 5, evaluated on the wrench itself.
            let objective = |f: &Vector3<f64>| w.dot(&scaled_wrench(x, f, length));
            let best = optimal_force(&force_weight(w, x, length), n, mu);
            assert!((objective(&best) - g).abs() <= 1e-12, "d {d}, x {i}");
            // No other force of the cone does better.
            let (u, v) = tangent_basis(n);
            for _ in 0..20 {
                let lambda: f64 = rng.random();
                let phi = rng.random_range(0.0..2.0 * PI);
                let radius = mu * lambda * rng.random::<f64>().sqrt();
                let f = -n.into_inner() * lambda + (u * phi.cos() + v * phi.sin()) * radius;
                assert!(objective(&f) <= g + 1e-12);
            }
            positive += usize::from(g > 0.0);
        }
    }
    // Most directions can be resisted somewhere, not everywhere.
    assert!(
        positive > 128 * 300 / 4 && positive < 128 * 300,
        "{positive}"
    );
}

#[test]
fn support_table_of_no_samples_is_empty() {
    let table = support_table(&WrenchDirections::force98(), &[], &[], 0.1, 0.15);
    assert_eq!(table.direction_count(), 98);
    assert_eq!(table.sample_count(), 0);
    assert!(table.row(97).is_empty());
}

/// The smallest angle between two of the vectors, degrees.
fn min_angle(directions: &[Vector6<f64>]) -> f64 {
    let mut largest_cos = -1.0f64;
    for (i, a) in directions.iter().enumerate() {
        for b in &directions[i + 1..] {
            largest_cos = largest_cos.max(a.dot(b));
        }
    }
    largest_cos.min(1.0).acos().to_degrees()
}

/// Covering radius estimate, degrees: the largest angle from a random probe to its nearest vector.
fn covering_radius(directions: &[Vector6<f64>], probes: usize, seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut worst_cos = 1.0f64;
    for _ in 0..probes {
        let p = random_unit6(&mut rng);
        let nearest = directions
            .iter()
            .map(|d| d.dot(&p))
            .fold(f64::NEG_INFINITY, f64::max);
        worst_cos = worst_cos.min(nearest);
    }
    worst_cos.max(-1.0).acos().to_degrees()
}

fn random_directions(count: usize, seed: u64) -> Vec<Vector6<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count).map(|_| random_unit6(&mut rng)).collect()
}

#[test]
fn sphere_128_is_spread_and_deterministic() {
    let set = WrenchDirections::sphere(128);
    assert_eq!(set.len(), 128);
    assert!(!set.is_empty());
    for d in set.iter() {
        assert!((d.norm() - 1.0).abs() < 1e-12);
    }
    for (d, w) in set.iter().enumerate() {
        assert_eq!(w.fixed_rows::<3>(0), set.force(d));
        assert_eq!(w.fixed_rows::<3>(3), set.torque(d));
    }

    let again = WrenchDirections::sphere(128);
    let bits = |s: &WrenchDirections| -> Vec<u64> {
        s.iter()
            .flat_map(|d| d.iter().map(|c| c.to_bits()))
            .collect()
    };
    assert_eq!(bits(&set), bits(&again));

    // Measured: 46.45° (128 random unit vectors: 10–15°).
    let angle = min_angle(set.as_slice());
    assert!(angle > 44.0, "minimum pairwise angle {angle}°");
    let random = min_angle(&random_directions(128, 5));
    assert!(angle > 2.0 * random, "{angle}° vs random {random}°");
    // No wrench is far from its nearest direction: the spread set covers the sphere better
    // than random sets of the same size (estimated from 20 000 random probes).
    let covering = covering_radius(set.as_slice(), 20_000, 7);
    let random_covering = covering_radius(&random_directions(128, 5), 20_000, 7);
    assert!(
        covering < random_covering,
        "covering radius {covering}° vs random {random_covering}°"
    );

    let mean = set.iter().sum::<Vector6<f64>>() / 128.0;
    assert!(mean.norm() < 0.01, "mean direction {mean:?}");
}

#[test]
fn sphere_small_counts() {
    assert!(WrenchDirections::sphere(0).is_empty());
    let one = WrenchDirections::sphere(1);
    assert_eq!(one.len(), 1);
    assert!((one.as_slice()[0].norm() - 1.0).abs() < 1e-12);
    let two = WrenchDirections::sphere(2);
    assert!((two.as_slice()[0] + two.as_slice()[1]).norm() < 1e-6);
}

#[test]
fn force98_is_the_reference_set() {
    let set = WrenchDirections::force98();
    assert_eq!(set.len(), 98);
    for (d, w) in set.iter().enumerate() {
        assert!((w.norm() - 1.0).abs() < 1e-15);
        assert_eq!(set.torque(d), Vector3::zeros());
        let opposite = set.iter().filter(|v| (*v + w).norm() < 1e-12).count();
        assert_eq!(opposite, 1, "-d missing for d = {w:?}");
    }
    // Distinct: the closest pair is two lattice neighbours on a face corner, about 13°.
    assert!(min_angle(set.as_slice()) > 10.0);
    // The 8 cube corners (±1, ±1, ±1)/√3 are there.
    let corner = Vector3::repeat(1.0 / 3f64.sqrt());
    assert!(set
        .iter()
        .any(|w| (w.fixed_rows::<3>(0) - corner).norm() < 1e-15));
}
