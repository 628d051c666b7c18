//! The SQP pieces: the QP subproblem against a hand-solved case, the eigenvalue clamp, the
//! damped BFGS update and the merit-weight rule of Eq. 17.

use grasp_viz::ipcc::sqp::{
    damped_bfgs_update, make_positive_definite, merit, merit_slope, update_rho, violation,
    Subproblem,
};
use nalgebra::{DMatrix, DVector};

#[test]
fn qp_subproblem_matches_the_hand_solution() {
    // One variable, two constraints Q + dQ <= g_d + j_d dtheta with g = (1, 1), j = (1, -1):
    // max_dtheta min(1 + dtheta, 1 - dtheta) - 1/2 h dtheta^2 is at dtheta = 0, dQ = 1 - Q.
    let h = DMatrix::from_element(1, 1, 2.0);
    let jac = DMatrix::from_row_slice(2, 1, &[1.0, -1.0]);
    let sub = Subproblem {
        hessian: &h,
        barrier_gradient: &[0.0],
        g: &[1.0, 1.0],
        g_jacobian: &jac,
        q: 0.5,
        lower: &[-10.0],
        upper: &[10.0],
    };
    let step = sub.solve().unwrap();
    assert!(step.theta[0].abs() < 1e-7, "{step:?}");
    assert!((step.slack - 0.5).abs() < 1e-7, "{step:?}");
    let total: f64 = step.multipliers.iter().sum();
    assert!((total - 1.0).abs() < 1e-6, "multipliers sum to 1: {step:?}");

    // A steep barrier gradient pushes dtheta up until the trust box stops it.
    let sub = Subproblem {
        hessian: &h,
        barrier_gradient: &[-100.0],
        g: &[1.0, 1.0],
        g_jacobian: &jac,
        q: 0.5,
        lower: &[-0.1],
        upper: &[0.1],
    };
    let step = sub.solve().unwrap();
    assert!(
        (step.theta[0] - 0.1).abs() < 1e-6,
        "the trust box binds: {step:?}"
    );
}

#[test]
fn eigenvalue_clamp_bounds_the_condition_number() {
    let h = DMatrix::from_row_slice(3, 3, &[4.0, 1.0, 0.0, 1.0, -2.0, 0.0, 0.0, 0.0, 1e-9]);
    let pd = make_positive_definite(&h, 1e3, 1e-12);
    let eig = pd.clone().symmetric_eigen().eigenvalues;
    let (lo, hi) = (eig.min(), eig.max());
    assert!(lo > 0.0 && hi / lo <= 1e3 * (1.0 + 1e-9), "{eig}");
    assert!((pd.clone() - pd.transpose()).amax() < 1e-12);
}

#[test]
fn damped_bfgs_stays_positive_definite() {
    let mut b = DMatrix::identity(2, 2);
    // s^T y < 0: the undamped update would lose positive definiteness.
    damped_bfgs_update(
        &mut b,
        &DVector::from_vec(vec![1.0, 0.0]),
        &DVector::from_vec(vec![-1.0, 0.5]),
    );
    assert!(b.clone().symmetric_eigen().eigenvalues.min() > 0.0, "{b}");
    // A consistent pair is reproduced: B s = y afterwards (secant condition).
    let mut b = DMatrix::identity(2, 2);
    let (s, y) = (
        DVector::from_vec(vec![1.0, 2.0]),
        DVector::from_vec(vec![3.0, 1.0]),
    );
    damped_bfgs_update(&mut b, &s, &y);
    assert!((&b * &s - &y).amax() < 1e-12);
}

#[test]
fn rho_makes_the_merit_slope_negative() {
    let g = [0.2, 0.3];
    let q = 0.5; // violates both constraints
    let grad = [1.0];
    let step = grasp_viz::ipcc::sqp::Step {
        theta: vec![0.4],
        slack: -0.1,
        multipliers: vec![0.5, 0.5],
    };
    let viol = violation(q, &g);
    assert!((viol - 0.5).abs() < 1e-15);
    let rho = update_rho(0.1, &grad, &step, viol, 0.1);
    // Eq. 17: rho >= (0.4 + 0.1) / (0.9 * 0.5).
    assert!(rho >= 0.5 / 0.45 - 1e-12);
    assert!(merit_slope(&grad, &step, viol, rho) < 0.0);
    assert!((merit(2.0, q, &g, 1.0) - (2.0 - 0.5 + 0.5)).abs() < 1e-15);
}

/// A random subproblem of the SQP's shape: `n` variables, `d_count` constraints whose values
/// spread over `[0, spread)`, a positive-definite Hessian and a trust box of half-width `box_`.
fn random_subproblem(
    rng: &mut rand_chacha::ChaCha8Rng,
    n: usize,
    d_count: usize,
    spread: f64,
    box_: f64,
) -> (DMatrix<f64>, Vec<f64>, Vec<f64>, DMatrix<f64>) {
    use rand::Rng;
    let m = DMatrix::from_fn(n, n, |_, _| rng.random_range(-1.0..1.0));
    let h = &m * m.transpose() + DMatrix::identity(n, n) * 0.1;
    let gradient = (0..n).map(|_| rng.random_range(-1.0..1.0) / box_).collect();
    let g = (0..d_count)
        .map(|_| rng.random_range(0.0..spread))
        .collect();
    let jac = DMatrix::from_fn(d_count, n, |_, _| rng.random_range(-1.0..1.0));
    (h, gradient, g, jac)
}

/// The two solutions agree to the interior-point solver's accuracy: the step and the slack to
/// 1e-6, the multipliers to 1e-4 (they are less well determined where constraints nearly
/// coincide).
fn assert_same_step(
    fast: &grasp_viz::ipcc::sqp::Step,
    all: &grasp_viz::ipcc::sqp::Step,
    case: &str,
) {
    let largest_difference = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let theta = largest_difference(&fast.theta, &all.theta);
    let multipliers = largest_difference(&fast.multipliers, &all.multipliers);
    assert!(
        theta < 1e-6 && (fast.slack - all.slack).abs() < 1e-6 && multipliers < 1e-4,
        "{case}: step differs by {theta:e}, slack {:e}, multipliers {multipliers:e}",
        (fast.slack - all.slack).abs()
    );
}

#[test]
fn the_working_set_qp_is_the_whole_qp() {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(16);
    // Tight and wide spreads of G_d, small and large trust boxes: with a wide box and a
    // tight spread the binding constraints are not those of the smallest G_d, and the
    // working set has to grow.
    for (spread, box_) in [
        (0.01, 0.01),
        (0.01, 1.0),
        (1.0, 0.01),
        (1.0, 1.0),
        (0.1, 10.0),
    ] {
        for trial in 0..10 {
            let (h, gradient, g, jac) = random_subproblem(&mut rng, 10, 128, spread, box_);
            let (lower, upper) = (vec![-box_; 10], vec![box_; 10]);
            let sub = Subproblem {
                hessian: &h,
                barrier_gradient: &gradient,
                g: &g,
                g_jacobian: &jac,
                q: g.iter().copied().fold(f64::INFINITY, f64::min),
                lower: &lower,
                upper: &upper,
            };
            let case = format!("spread {spread}, box {box_}, trial {trial}");
            assert_same_step(&sub.solve().unwrap(), &sub.solve_all().unwrap(), &case);
        }
    }
}

#[test]
fn a_binding_constraint_outside_the_first_working_set_joins_it() {
    // 40 constraints with G_d = 1 + d and no slope but the last, which falls steeply along
    // the barrier's descent: 40 - 100 t meets the first (1) at t = 0.39, well inside the box,
    // and the barrier's pull (50 t) is weaker than the slack's loss beyond it (100 t). The
    // first working set (the 16 smallest G_d) misses the last constraint.
    let d_count = 40;
    let h = DMatrix::from_element(1, 1, 1.0);
    let g: Vec<f64> = (0..d_count).map(|d| 1.0 + d as f64).collect();
    let mut jac = DMatrix::zeros(d_count, 1);
    jac[(d_count - 1, 0)] = -100.0;
    let sub = Subproblem {
        hessian: &h,
        barrier_gradient: &[-50.0],
        g: &g,
        g_jacobian: &jac,
        q: 1.0,
        lower: &[-1.0],
        upper: &[1.0],
    };
    let (fast, all) = (sub.solve().unwrap(), sub.solve_all().unwrap());
    assert_same_step(&fast, &all, "steep last constraint");
    assert!((fast.theta[0] - 0.39).abs() < 1e-6, "{fast:?}");
    assert!(fast.slack.abs() < 1e-6, "{fast:?}");
    assert!(fast.multipliers[d_count - 1] > 0.1, "{fast:?}");
}
