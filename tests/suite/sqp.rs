//! The SQP pieces: the QP subproblem against a hand-solved case, the eigenvalue clamp, the
//! damped BFGS update and the merit-weight rule of Eq. 17.

use grasp_viz::sqp::{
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
    let step = grasp_viz::sqp::Step {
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
