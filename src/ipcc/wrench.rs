//! Wrench directions `w_o^d` (Eq. 1) and the friction-cone support `g_d(x)` (Eq. 5), the source
//! term of the objective `G_d` (Eq. 6).
//!
//! # Conventions
//!
//! SI units; the object's centre of mass is the origin. A contact force `f` (N) at an object point
//! `x` (m) exerts the wrench `w = (f, x × f)` (N, N·m). Normals are **outward** unit normals
//! `n(x)` (the paper's `n(x)` is inward, `-n` here). A hand pushes into the object, so the
//! friction cone with Coulomb coefficient `μ ≥ 0` is
//!
//! ```text
//! C(x) = { f = λ(-n) + t : t ⊥ n, |t| ≤ μλ, λ ≥ 0 },
//! ```
//!
//! and Eq. 1 and 5 bound the normal force, `0 ≤ λ = ⟨-n, f⟩ ≤ 1`.
//!
//! # The torque length `L`
//!
//! Force and torque have different units, so the unit sphere of directions in Eq. 1 needs a scale:
//! the planner works with the scaled wrench `ŵ = (f, (x × f) / L)`, both parts in N, for a
//! characteristic length `L` (m). A torque of `L·|f|` then weighs as much as a force `|f|`.
//! The scene default is `L` = half the object size: a tangential force at the rim of the object
//! has force and scaled-torque parts of about equal length, so neither dominates `Q_inf`. A smaller
//! `L` weighs torque more; `L` = 1 m is the paper's unscaled wrench.
//!
//! # The support (Eq. 5)
//!
//! For a direction `w_d = (w_f, w_τ)`, `⟨w_d, ŵ(x)⟩ = ⟨w_f, f⟩ + ⟨w_τ, x × f⟩ / L = ⟨a, f⟩` with
//! `a = w_f + (w_τ × x) / L` ([`force_weight`]). Split `a = ⟨a, n⟩n + a_t`; over the cone,
//! `⟨a, f⟩ = λ⟨a, -n⟩ + ⟨a_t, t⟩ ≤ λ(⟨a, -n⟩ + μ|a_t|)`, with equality at `t = μλ a_t / |a_t|`.
//! This is linear in `λ ∈ [0, 1]`, so the maximum is at an end:
//! `g_d(x) = max(0, ⟨a, -n⟩ + μ|a_t|)` ([`support`], [`optimal_force`], [`support_table`]).

use nalgebra::{Point3, Unit, Vector3, Vector6};

use crate::util::rng::SplitMix64;

/// Seed of the starting points of [`WrenchDirections::sphere`].
const SPHERE_SEED: u64 = 0x6772_6173_702d_7669; // "grasp-vi"
/// Relaxation steps of [`WrenchDirections::sphere`].
const RELAXATION_STEPS: usize = 200;
/// Longest first step of the relaxation, as a fraction of a point's nearest-neighbour distance.
const RELAXATION_STEP: f64 = 0.5;

/// A fixed set of unit wrench directions `w_o^d` in scaled wrench space `(f, τ / L)` (Eq. 1).
///
/// Each direction is a unit 6-vector: force part first (rows 0..3), scaled torque part last
/// (rows 3..6).
#[derive(Clone, Debug, PartialEq)]
pub struct WrenchDirections {
    directions: Vec<Vector6<f64>>,
}

impl WrenchDirections {
    /// `count` unit directions spread uniformly over the sphere `S^5` (the paper uses D = 128).
    ///
    /// The set is a constant of the program, independent of any user seed: `count` points from a
    /// fixed-seed generator, then 200 steps of a Riesz-energy relaxation (energy
    /// `Σ 1/|x_i - x_j|^6`). Each step moves every point along the tangential part `t` of its
    /// repulsion `F` by `s |t| / |F|` times its nearest-neighbour distance, with `s` falling
    /// linearly from 0.5 to 0, so steps vanish at equilibrium. Only IEEE arithmetic and square
    /// roots are used, so every run yields the same set, bit for bit.
    ///
    /// For 128 directions the smallest angle between two directions is 46.5° and the covering
    /// radius about 42°, against 10–15° and 53–55° for independent random points. Costs
    /// `O(count²)` per step, about 20 ms for 128.
    pub fn sphere(count: usize) -> Self {
        let mut rng = SplitMix64::new(SPHERE_SEED);
        let mut points: Vec<Vector6<f64>> = (0..count).map(|_| unit_vector(&mut rng)).collect();
        let mut push = vec![Vector6::zeros(); count];
        let mut nearest = vec![f64::INFINITY; count];

        for step in 0..RELAXATION_STEPS {
            push.fill(Vector6::zeros());
            nearest.fill(f64::INFINITY);
            for i in 0..count {
                for j in i + 1..count {
                    let chord = points[i] - points[j];
                    let r2 = chord.norm_squared();
                    let r4 = r2 * r2;
                    // -∇_i |x_i - x_j|^-6 up to the constant factor 6.
                    let repulsion = chord / (r4 * r4);
                    push[i] += repulsion;
                    push[j] -= repulsion;
                    nearest[i] = nearest[i].min(r2);
                    nearest[j] = nearest[j].min(r2);
                }
            }

            let fraction = RELAXATION_STEP * (1.0 - step as f64 / RELAXATION_STEPS as f64);
            for ((p, f), r2) in points.iter_mut().zip(&push).zip(&nearest) {
                let magnitude = f.norm();
                if magnitude > 0.0 {
                    let tangent = f - *p * f.dot(p);
                    *p += tangent * (fraction * r2.sqrt() / magnitude);
                    p.normalize_mut();
                }
            }
        }
        Self { directions: points }
    }

    /// The reference code's 98 force-only directions: the points of the lattice `{-2, …, 2}³` on
    /// the surface of the cube (`5³ - 3³ = 98`, the cube's vertices subdivided twice), normalised,
    /// with zero torque part. The set is symmetric: `-d` is in it for every `d`.
    pub fn force98() -> Self {
        let mut directions = Vec::with_capacity(98);
        for x in -2i32..=2 {
            for y in -2i32..=2 {
                for z in -2i32..=2 {
                    if x.abs().max(y.abs()).max(z.abs()) == 2 {
                        let f = Vector3::new(x, y, z).cast::<f64>().normalize();
                        directions.push(Vector6::new(f.x, f.y, f.z, 0.0, 0.0, 0.0));
                    }
                }
            }
        }
        Self { directions }
    }

    /// Number of directions D.
    pub fn len(&self) -> usize {
        self.directions.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.directions.is_empty()
    }

    /// The directions, as unit 6-vectors `(w_f, w_τ)`.
    pub fn as_slice(&self) -> &[Vector6<f64>] {
        &self.directions
    }

    /// Iterates over the directions.
    pub fn iter(&self) -> std::slice::Iter<'_, Vector6<f64>> {
        self.directions.iter()
    }

    /// Force part `w_f` of direction `d`.
    ///
    /// # Panics
    /// If `d >= self.len()`.
    pub fn force(&self, d: usize) -> Vector3<f64> {
        self.directions[d].fixed_rows::<3>(0).into_owned()
    }

    /// Scaled torque part `w_τ` of direction `d` (it weighs the torque `τ / L`).
    ///
    /// # Panics
    /// If `d >= self.len()`.
    pub fn torque(&self, d: usize) -> Vector3<f64> {
        self.directions[d].fixed_rows::<3>(3).into_owned()
    }
}

/// The scaled wrench `ŵ = (f, (x × f) / L)` of a force `f` (N) at the object point `x` (m), for
/// the torque length `L = torque_length` (m); both parts in N.
pub fn scaled_wrench(
    point: &Point3<f64>,
    force: &Vector3<f64>,
    torque_length: f64,
) -> Vector6<f64> {
    let torque = point.coords.cross(force) / torque_length;
    Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
}

/// The force-space vector `a = w_f + (w_τ × x) / L` of the direction `w_d = (w_f, w_τ)` at the
/// object point `x` (m), such that `⟨w_d, ŵ(x, f)⟩ = ⟨a, f⟩` for every force `f`
/// (see [`scaled_wrench`]; `⟨w_τ, x × f⟩ = ⟨w_τ × x, f⟩`).
pub fn force_weight(
    direction: &Vector6<f64>,
    point: &Point3<f64>,
    torque_length: f64,
) -> Vector3<f64> {
    let force = direction.fixed_rows::<3>(0);
    let torque = direction.fixed_rows::<3>(3);
    force + torque.cross(&point.coords) / torque_length
}

/// The support of the unit friction cone along `a` (Eq. 5): the largest `⟨a, f⟩` over forces
/// `f ∈ C(x)` with normal part `⟨-n, f⟩ ≤ 1`,
///
/// ```text
/// g = max(0, ⟨a, -n⟩ + μ |a - ⟨a, n⟩ n|),
/// ```
///
/// in the units of `a` times N. `outward_normal` is `n`; `mu ≥ 0` is the friction coefficient.
///
/// `g` is not differentiable where the tangential part of `a` vanishes or at the kink of
/// `max(0, ·)`. That is harmless: object samples are fixed, so the planner never differentiates
/// `g` with respect to `x` (Eq. 6 moves only the hand).
pub fn support(a: &Vector3<f64>, outward_normal: &Unit<Vector3<f64>>, mu: f64) -> f64 {
    let normal = a.dot(outward_normal);
    let tangential = a - outward_normal.scale(normal);
    (mu * tangential.norm() - normal).max(0.0)
}

/// The force attaining [`support`]: `-n + μ a_t / |a_t|` (N, unit normal force) when the support
/// is positive, `-n` if moreover `a_t = 0`, and zero when the support is zero.
pub fn optimal_force(
    a: &Vector3<f64>,
    outward_normal: &Unit<Vector3<f64>>,
    mu: f64,
) -> Vector3<f64> {
    let normal = a.dot(outward_normal);
    let tangential = a - outward_normal.scale(normal);
    if mu * tangential.norm() - normal <= 0.0 {
        return Vector3::zeros();
    }
    // Project a second time: when `a` is nearly normal, the first residual is rounding error
    // along `n` rather than a tangent.
    let tangential = tangential - outward_normal.scale(tangential.dot(outward_normal));
    let length = tangential.norm();
    let push = -outward_normal.into_inner();
    if length > 0.0 {
        push + tangential.unscale(length) * mu
    } else {
        push
    }
}

/// The contact forces that resist the wrench direction `direction` best, at the object samples
/// `points` (outward `normals`) with normalised contact strengths `strength` at least
/// `min_strength`: the optimal cone force of Eq. 5 ([`optimal_force`], unit normal force) times
/// the strength. Returns `(point, force)` pairs.
pub fn contact_forces(
    direction: &Vector6<f64>,
    points: &[Point3<f64>],
    normals: &[Unit<Vector3<f64>>],
    strength: &[f64],
    mu: f64,
    torque_length: f64,
    min_strength: f64,
) -> Vec<(Point3<f64>, Vector3<f64>)> {
    points
        .iter()
        .zip(normals)
        .zip(strength)
        .filter(|(_, &s)| s >= min_strength)
        .map(|((x, n), s)| {
            let a = force_weight(direction, x, torque_length);
            (*x, optimal_force(&a, n, mu) * *s)
        })
        .collect()
}

/// The supports `g_d(x)` of every direction at every object sample, `D` rows by `N` columns,
/// stored row-major: row `d` is contiguous.
///
/// Read as a column-major matrix, [`as_slice`](Self::as_slice) is the `N × D` transpose, ready for
/// the dense `(D × N) · (N × k)` products of the objective, e.g. through
/// `nalgebra::DMatrixView::from_slice(table.as_slice(), N, D)`.
#[derive(Clone, Debug, PartialEq)]
pub struct SupportTable {
    directions: usize,
    samples: usize,
    values: Vec<f64>,
}

impl SupportTable {
    /// Number of directions D (rows).
    pub fn direction_count(&self) -> usize {
        self.directions
    }

    /// Number of object samples N (columns).
    pub fn sample_count(&self) -> usize {
        self.samples
    }

    /// `g_d(x)` for all samples `x`, in sample order.
    ///
    /// # Panics
    /// If `d >= self.direction_count()`.
    pub fn row(&self, d: usize) -> &[f64] {
        &self.values[d * self.samples..(d + 1) * self.samples]
    }

    /// `g_d(x)` for direction `d` and sample `x`.
    ///
    /// # Panics
    /// If `d` or `x` is out of range.
    pub fn get(&self, d: usize, x: usize) -> f64 {
        self.row(d)[x]
    }

    /// All values, row-major (`D × N`).
    pub fn as_slice(&self) -> &[f64] {
        &self.values
    }
}

/// Tabulates `g_d(x) = support(a_d(x), n(x), μ)` with `a_d(x) = w_f + (w_τ × x) / L` (Eq. 5), for
/// the object samples `points` (m) with outward unit `normals`, friction coefficient `mu ≥ 0` and
/// torque length `L = torque_length > 0` (m). Takes 5–8 ms for 10k samples and 128 directions.
///
/// # Panics
/// If `points` and `normals` differ in length.
pub fn support_table(
    directions: &WrenchDirections,
    points: &[Point3<f64>],
    normals: &[Unit<Vector3<f64>>],
    mu: f64,
    torque_length: f64,
) -> SupportTable {
    assert_eq!(points.len(), normals.len(), "one normal per object sample");
    let mut values = Vec::with_capacity(directions.len() * points.len());
    for direction in directions.iter() {
        values.extend(
            points
                .iter()
                .zip(normals)
                .map(|(x, n)| support(&force_weight(direction, x, torque_length), n, mu)),
        );
    }
    SupportTable {
        directions: directions.len(),
        samples: points.len(),
        values,
    }
}

/// Uniform on `S^5`: a point uniform in the unit ball (by rejection from the cube), normalised.
fn unit_vector(rng: &mut SplitMix64) -> Vector6<f64> {
    loop {
        let v = Vector6::from_fn(|_, _| rng.symmetric());
        let r2 = v.norm_squared();
        if r2 > 1e-4 && r2 <= 1.0 {
            return v / r2.sqrt();
        }
    }
}
