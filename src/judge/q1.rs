//! The Ferrari-Canny epsilon metric Q1 of a contact set.
//!
//! Each contact's friction cone is linearised by `k` edges with unit normal force,
//! `f_e = -n + μ (cos φ_e t₁ + sin φ_e t₂)`, `φ_e = 2π e / k` (`t₁, t₂` a tangent basis of the
//! outward normal `n`); an edge gives the scaled wrench `w_e = (f_e, (x - c) × f_e / L)` (N, both
//! parts; `c` the centre of mass, `L` the torque length, see [`crate::ipcc::wrench::scaled_wrench`]).
//! With the union of all edge wrenches `W`, Q1 is the radius of the largest ball about the origin
//! inside `conv(W)`: the smallest wrench (in this norm) that the grasp cannot resist when the
//! normal forces sum to 1 N. It is 0 when the origin is not inside the hull, and 0 for
//! degenerate sets (fewer than 7 wrenches, or all in a hyperplane): such grasps cannot resist
//! some wrench. The hulls are computed by Qhull (the `qhull` crate), of a subset of `W` grown
//! until its facet nearest the origin is one of `conv(W)`'s (`grown_hull`): some dozens of
//! wrenches of a few hundred, and the same Q1.

use nalgebra::{Matrix6, Point3, Unit, Vector3, Vector6};

use super::contacts::Contact;
use crate::ipcc::wrench::scaled_wrench;

/// Relative size of the smallest principal extent (square root of the covariance eigenvalue
/// ratio) below which a wrench set counts as flat: its hull has no interior in 6-D. Well above
/// the eigen-solver's rounding (about 1e-8 in this ratio for an exactly flat set).
const FLAT_RATIO: f64 = 1e-7;

/// What the joggle's reach is taken to be, relative to the largest wrench (it moves Q1 by
/// about 1e-11 of it): a wrench this far beyond a subset hull's facet is outside it
/// ([`grown_hull`]), and [`upper_bound`]'s users allow this much beyond the bound.
pub const JOGGLE_SLACK: f64 = 1e-9;

/// Q1 below this share of the largest wrench counts as 0: the origin is on the boundary up to
/// the joggle (about 1e-11) and rounding.
const ZERO_RATIO: f64 = 1e-9;

/// An orthonormal tangent basis `(t₁, t₂)` of the unit normal `n` with `t₁ × t₂ = n`.
pub fn tangent_basis(n: &Unit<Vector3<f64>>) -> (Vector3<f64>, Vector3<f64>) {
    // Cross with the axis least aligned with n: the result is never small.
    let axis = n.iamin();
    let t1 = n.cross(&Vector3::ith(axis, 1.0)).normalize();
    let t2 = n.cross(&t1);
    (t1, t2)
}

/// The edge wrenches of every contact (see the module documentation): `edges` per contact, or
/// one (`-n`) per contact when `mu == 0`, where all edges coincide.
pub fn edge_wrenches(
    contacts: &[Contact],
    centre: &Point3<f64>,
    mu: f64,
    edges: usize,
    torque_length: f64,
) -> Vec<Vector6<f64>> {
    let per_contact = if mu == 0.0 { 1 } else { edges };
    let mut wrenches = Vec::with_capacity(contacts.len() * per_contact);
    for contact in contacts {
        let (t1, t2) = tangent_basis(&contact.normal);
        let arm = Point3::from(contact.point - centre);
        for e in 0..per_contact {
            let phi = std::f64::consts::TAU * e as f64 / per_contact as f64;
            let force = -contact.normal.into_inner() + (t1 * phi.cos() + t2 * phi.sin()) * mu;
            wrenches.push(scaled_wrench(&arm, &force, torque_length));
        }
    }
    wrenches
}

/// Qhull failed on a wrench set that is not flat (Qhull's own message inside).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Q1Error {
    #[error("{0}")]
    Options(String),
    #[error("Qhull could not build the 6-D wrench hull: {0}")]
    Hull(String),
}

/// Q1 of a wrench set: the distance from the origin to the boundary of `conv(wrenches)` when
/// the origin is inside, else 0; 0 for degenerate sets. Errors only when Qhull fails on a set
/// that is not flat. Qhull's joggle ([`nearest_facets`]) moves it by about 1e-11 of the
/// wrenches' size.
pub fn epsilon(wrenches: &[Vector6<f64>]) -> Result<f64, Q1Error> {
    epsilon_and_probes(wrenches).map(|(q1, _)| q1)
}

/// [`epsilon`], and the outward unit normals of the (at most [`PROBES`]) facets nearest the
/// origin: the directions in which Q1 is decided, for [`upper_bound`] on nearby grasps.
///
/// The hull of all the wrenches is not built: a 6-D hull of a few hundred wrenches has some
/// hundred thousand facets, nearly all far from the origin, and building it was half of a
/// plan's time (`perf record` of the Barrett mug's plan: 45% in Qhull). Instead the hull of a
/// subset grows until its nearest facet is one of the whole set's ([`grown_hull`]).
pub fn epsilon_and_probes(wrenches: &[Vector6<f64>]) -> Result<(f64, Vec<Vector6<f64>>), Q1Error> {
    if wrenches.len() < 7 || is_flat(wrenches) {
        return Ok((0.0, Vec::new()));
    }
    let facets = grown_hull(wrenches)?;
    let radius = facets.first().map_or(f64::INFINITY, |f| f.distance);
    let probes = facets.into_iter().map(|f| f.normal).collect();
    let largest = wrenches.iter().map(|w| w.norm()).fold(0.0, f64::max);
    let q1 = if radius.is_finite() && radius > ZERO_RATIO * largest {
        radius
    } else {
        0.0
    };
    Ok((q1, probes))
}

/// A facet plane of a hull, `normal · w = distance` (unit outward normal; `distance < 0` when
/// the origin is outside the facet's half-space).
struct Facet {
    distance: f64,
    normal: Vector6<f64>,
}

/// The facets of `conv(W)` nearest the origin, nearest first (at most [`PROBES`]; the first
/// is exact, the others are the subset hull's), from the hull of a growing subset `S ⊆ W`.
///
/// Let `u · w = d` be the plane of `conv(S)`'s facet nearest the origin. If no wrench of `W`
/// lies beyond it (`max_W u · w <= d`), the plane supports `conv(W)` too, and as
/// `conv(S) ⊆ conv(W)` no facet of `conv(W)` is nearer: `d` is `W`'s distance (and when
/// `d < 0`, the plane separates the origin from `W`). Otherwise the wrench farthest beyond
/// each of the nearest facets joins `S` and the hull is built again. `S` starts from the
/// wrenches extreme along the 12 coordinate directions; each round adds a wrench not in `S`,
/// so the loop ends, at worst with `S = W`. On the bundled grasps it ends after a few rounds
/// of some dozens of wrenches.
fn grown_hull(wrenches: &[Vector6<f64>]) -> Result<Vec<Facet>, Q1Error> {
    let largest = wrenches.iter().map(|w| w.norm()).fold(0.0, f64::max);
    let beyond = JOGGLE_SLACK * largest;
    let support = |u: &Vector6<f64>| {
        let values = wrenches.iter().map(|w| u.dot(w)).enumerate();
        values.fold(
            (0, f64::MIN),
            |best, (i, v)| if v > best.1 { (i, v) } else { best },
        )
    };
    let mut in_subset = vec![false; wrenches.len()];
    for axis in 0..12 {
        let u = Vector6::ith(axis / 2, if axis % 2 == 0 { 1.0 } else { -1.0 });
        in_subset[support(&u).0] = true;
    }
    loop {
        let subset: Vec<Vector6<f64>> = (0..wrenches.len())
            .filter(|&i| in_subset[i])
            .map(|i| wrenches[i])
            .collect();
        if subset.len() == wrenches.len() || subset.len() < 7 || is_flat(&subset) {
            return nearest_facets(wrenches);
        }
        let facets = nearest_facets(&subset)?;
        let supports = |f: &Facet| support(&f.normal).1 <= f.distance + beyond;
        if facets.first().is_none_or(supports) {
            return Ok(facets);
        }
        let mut grown = false;
        for facet in &facets {
            let (i, value) = support(&facet.normal);
            if value > facet.distance + beyond && !in_subset[i] {
                in_subset[i] = true;
                grown = true;
            }
        }
        if !grown {
            // Beyond the nearest facet, yet in the subset: rounding; the full hull decides.
            return nearest_facets(wrenches);
        }
    }
}

/// The [`PROBES`] facets of `conv(points)` nearest the origin, nearest first, by Qhull with
/// joggled input (`QJ`): the points are perturbed by about 1e-11 of their extent, so every
/// facet is a simplex and the many nearly coplanar wrenches of a contact patch cannot stop it
/// with a precision error (without it, a Barrett wrap round a cylinder fails with a wide-merge
/// error); Q1 moves by that much at most. The joggle's random seed is Qhull's fixed default,
/// so the result is deterministic.
fn nearest_facets(points: &[Vector6<f64>]) -> Result<Vec<Facet>, Q1Error> {
    let coords: Vec<f64> = points.iter().flat_map(|w| w.iter().copied()).collect();
    let qh = qhull::Qh::builder()
        .qhull_args(["QJ"])
        .map_err(|e| Q1Error::Options(e.to_string()))?
        .compute(true)
        .build_managed(6, coords)
        .map_err(|e| Q1Error::Hull(e.to_string()))?;
    // Qhull's facet planes are `normal · w + offset = 0` with unit outward normals, so the
    // origin is inside a facet's half-space when `offset < 0`, at distance `-offset`. Only the
    // nearest few facets are kept, not sorted from all.
    let mut nearest: Vec<Facet> = Vec::with_capacity(PROBES + 1);
    for facet in qh.facets() {
        let distance = -facet.offset();
        if nearest.len() == PROBES && distance >= nearest[PROBES - 1].distance {
            continue;
        }
        if let Some(normal) = facet.normal().filter(|n| n.len() == 6) {
            let at = nearest.partition_point(|f| f.distance <= distance);
            let normal = Vector6::from_column_slice(normal);
            nearest.insert(at, Facet { distance, normal });
            nearest.truncate(PROBES);
        }
    }
    Ok(nearest)
}

/// How many facet normals [`epsilon_and_probes`] keeps.
pub const PROBES: usize = 16;

/// An upper bound on [`epsilon`] of `wrenches` from unit directions `probes`, cheap (no hull):
/// a ball of radius r about the origin inside `conv(W)` has `r <= max_i u · w_i` for every unit
/// `u`, so Q1 is at most the smallest of these support values (0 when one is negative: the
/// origin is outside). The facet normals of a nearby grasp's hull make it tight; `INFINITY`
/// without probes. The joggle moves Q1 by about 1e-11 of the wrenches' size beyond the exact
/// radius this bounds, which [`screen`](super::screen) allows for.
pub fn upper_bound(wrenches: &[Vector6<f64>], probes: &[Vector6<f64>]) -> f64 {
    if wrenches.len() < 7 || is_flat(wrenches) {
        return 0.0;
    }
    let support = |u: &Vector6<f64>| wrenches.iter().map(|w| u.dot(w)).fold(f64::MIN, f64::max);
    probes
        .iter()
        .map(support)
        .fold(f64::INFINITY, f64::min)
        .max(0.0)
}

/// Q1 of a contact set (see the module documentation).
pub fn q1(
    contacts: &[Contact],
    centre: &Point3<f64>,
    mu: f64,
    edges: usize,
    torque_length: f64,
) -> Result<f64, Q1Error> {
    epsilon(&edge_wrenches(contacts, centre, mu, edges, torque_length))
}

/// Whether the wrenches span less than a 6-D affine subspace: the smallest eigenvalue of their
/// covariance is below `FLAT_RATIO²` times the largest.
fn is_flat(wrenches: &[Vector6<f64>]) -> bool {
    let mean = wrenches.iter().sum::<Vector6<f64>>() / wrenches.len() as f64;
    let covariance: Matrix6<f64> = wrenches
        .iter()
        .map(|w| (w - mean) * (w - mean).transpose())
        .sum();
    let eigenvalues = covariance.symmetric_eigenvalues();
    let largest = eigenvalues.max();
    largest <= 0.0 || eigenvalues.min() <= FLAT_RATIO * FLAT_RATIO * largest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangent_basis_is_orthonormal_and_right_handed() {
        for n in [
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(1.0, -2.0, 0.5),
            Vector3::new(-1e-9, 1.0, 0.0),
        ] {
            let n = Unit::new_normalize(n);
            let (t1, t2) = tangent_basis(&n);
            assert!((t1.norm() - 1.0).abs() < 1e-12 && (t2.norm() - 1.0).abs() < 1e-12);
            assert!(t1.dot(&n).abs() < 1e-12 && t2.dot(&n).abs() < 1e-12);
            assert!((t1.cross(&t2) - n.into_inner()).norm() < 1e-12);
        }
    }

    #[test]
    fn cross_polytope_inradius() {
        // ±r e_i: the facets are Σ ±w_i = r, at distance r / √6 from the origin.
        let r = 2.0;
        let wrenches: Vec<Vector6<f64>> = (0..12)
            .map(|i| Vector6::ith(i / 2, if i % 2 == 0 { r } else { -r }))
            .collect();
        let q = epsilon(&wrenches).unwrap();
        assert!((q - r / 6f64.sqrt()).abs() < 1e-9, "{q}");
    }

    /// Friction-cone edge wrenches of `contacts` random contacts on the unit sphere (inward
    /// normals), scaled by `spread` about a random centre: grasps from sparse to enveloping.
    fn random_grasp(contacts: usize, seed: u64) -> Vec<Vector6<f64>> {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let contacts: Vec<Contact> = (0..contacts)
            .map(|_| {
                let v = Vector3::new(rng.random(), rng.random(), rng.random()) * 2.0
                    - Vector3::repeat(1.0);
                let normal = Unit::new_normalize(v);
                let point = Point3::from(normal.into_inner() * 0.04);
                Contact {
                    link: 0,
                    point,
                    normal,
                }
            })
            .collect();
        let centre = Point3::new(rng.random::<f64>() - 0.5, 0.0, 0.0) * 0.04;
        edge_wrenches(&contacts, &centre, 0.5, 8, 0.04)
    }

    #[test]
    fn grown_hull_finds_the_full_hulls_nearest_facet() {
        // Against the hull of every wrench, to the joggle: grasps with the origin well inside,
        // near the boundary (few contacts) and outside (Q1 0).
        let mut outside = 0;
        for seed in 0..40 {
            let wrenches = random_grasp(3 + seed as usize % 12, seed);
            let full = nearest_facets(&wrenches).unwrap()[0].distance;
            let grown = grown_hull(&wrenches).unwrap()[0].distance;
            let largest = wrenches.iter().map(|w| w.norm()).fold(0.0, f64::max);
            if full < 0.0 {
                outside += 1;
                assert!(grown < 0.0, "seed {seed}: {grown} vs {full}");
            } else {
                assert!(
                    (grown - full).abs() <= 1e-9 * largest,
                    "seed {seed}: {grown} vs {full}"
                );
            }
        }
        assert!(
            (5..35).contains(&outside),
            "{outside} of 40 outside: not a mixed test"
        );
    }

    #[test]
    fn degenerate_sets_give_zero() {
        // Too few points, a flat set (torque part zero), and a set not around the origin.
        assert_eq!(epsilon(&[Vector6::ith(0, 1.0); 5]).unwrap(), 0.0);
        let flat: Vec<Vector6<f64>> = (0..6)
            .map(|i| Vector6::ith(i / 2, if i % 2 == 0 { 1.0 } else { -1.0 }))
            .chain([Vector6::new(0.2, 0.1, 0.3, 0.0, 0.0, 0.0)])
            .collect();
        assert_eq!(epsilon(&flat).unwrap(), 0.0);
        let shifted: Vec<Vector6<f64>> = (0..12)
            .map(|i| {
                Vector6::ith(i / 2, if i % 2 == 0 { 1.0 } else { -1.0 }) + Vector6::ith(0, 1.5)
            })
            .collect();
        assert_eq!(epsilon(&shifted).unwrap(), 0.0);
    }
}
