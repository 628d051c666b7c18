//! Poisson-disk sampling of mesh surfaces: separation, coverage, orientation, determinism and
//! the area per sample.

use super::*;

fn assert_poisson(mesh: &TriMesh, samples: &SurfaceSamples, r: f64) {
    assert!(min_distance(&samples.points) >= r);
    let worst = random_surface_points(mesh, 2000, 99)
        .iter()
        .map(|q| {
            samples
                .points
                .iter()
                .map(|p| (p - q).norm())
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    println!(
        "largest distance of a surface point to a sample: {:.3} r",
        worst / r
    );
    // Maximal sampling: within r (the brief asks for 2r), up to the dropped tiny gaps.
    assert!(worst <= 2.0 * r && worst <= r * (1.0 + 1e-6));
    let expected = samples.surface_area / (EXPECTED_AREA_PER_SAMPLE_FACTOR * r * r);
    let count = samples.len() as f64;
    println!("{count} samples, expected {expected:.0}");
    assert!((count / expected - 1.0).abs() <= 0.15);
    assert_close(samples.area_per_sample(), samples.surface_area / count, 0.0);
    for (p, n) in samples.points.iter().zip(&samples.normals) {
        assert_close(n.norm(), 1.0, 1e-12);
        assert!(n.dot(&p.coords) > 0.0, "normal {n:?} at {p} points inward");
    }
}

#[test]
fn poisson_disk_on_a_box_is_separated_covering_and_outward() {
    let cube = cube(0.1);
    let r = 0.003;
    let samples = poisson_disk(&cube, r, 7).unwrap();
    assert_close(samples.surface_area, 0.06, 1e-15);
    assert_eq!(samples.radius, r);
    assert_poisson(&cube, &samples, r);
}

#[test]
fn poisson_disk_on_a_sphere_is_separated_covering_and_outward() {
    let sphere = uv_sphere(0.05, 48, 96);
    assert!(sphere.signed_volume() > 0.0);
    let r = 0.004;
    let samples = poisson_disk(&sphere, r, 1).unwrap();
    assert_close(samples.surface_area, sphere.area(), 1e-15);
    assert_poisson(&sphere, &samples, r);
}

#[test]
fn poisson_disk_is_deterministic_per_seed() {
    let sphere = uv_sphere(0.05, 16, 32);
    let a = poisson_disk(&sphere, 0.005, 42).unwrap();
    let b = poisson_disk(&sphere, 0.005, 42).unwrap();
    let bits = |s: &SurfaceSamples| -> Vec<u64> {
        s.points
            .iter()
            .zip(&s.normals)
            .flat_map(|(p, n)| {
                p.iter()
                    .chain(n.iter())
                    .map(|c| c.to_bits())
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    assert_eq!(bits(&a), bits(&b));
    let c = poisson_disk(&sphere, 0.005, 43).unwrap();
    assert_ne!(a.points, c.points);
}

#[test]
fn poisson_disk_gives_a_tiny_surface_one_sample() {
    let tiny = TriMesh::from_parts(
        vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1e-4, 0.0, 0.0),
            Point3::new(0.0, 1e-4, 0.0),
        ],
        vec![[0, 1, 2]],
        "tiny",
    )
    .unwrap();
    let samples = poisson_disk(&tiny, 0.01, 0).unwrap();
    assert_eq!(samples.len(), 1);
    assert!(!samples.is_empty());
    assert_eq!(samples.normals[0].into_inner(), Vector3::z());
}

#[test]
fn surface_samples_transform_rigidly() {
    let samples = poisson_disk(&cube(0.1), 0.01, 3).unwrap();
    let iso = Isometry3::from_parts(
        Translation3::new(0.5, -1.0, 2.0),
        UnitQuaternion::from_euler_angles(0.4, 0.1, -1.2),
    );
    let moved = samples.transformed(&iso);
    assert_eq!((moved.len(), moved.radius), (samples.len(), samples.radius));
    for k in 0..samples.len() {
        assert_points_close(&moved.points[k], &(iso * samples.points[k]), 0.0);
        let n = iso.rotation * samples.normals[k].into_inner();
        assert_close((moved.normals[k].into_inner() - n).norm(), 0.0, 1e-15);
    }
}

/// Measures the area per sample over r² in the interior of a large flat square (the border
/// region of width 0.1 m is excluded, so that boundary effects do not count).
#[test]
fn expected_area_per_sample_factor_matches_a_large_square() {
    let square = TriMesh {
        vertices: box_corners(Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 0.0))[..4].to_vec(),
        triangles: vec![[0, 1, 3], [0, 3, 2]],
    };
    let r = 0.005;
    let (mut inside, seeds) = (0, 4u32);
    for seed in 0..u64::from(seeds) {
        let samples = poisson_disk(&square, r, seed).unwrap();
        inside += samples
            .points
            .iter()
            .filter(|p| (0.1..0.9).contains(&p.x) && (0.1..0.9).contains(&p.y))
            .count();
    }
    let factor = 0.64 * f64::from(seeds) / (inside as f64 * r * r);
    println!(
        "measured area per sample / r^2 = {factor:.4} \
         (EXPECTED_AREA_PER_SAMPLE_FACTOR = {EXPECTED_AREA_PER_SAMPLE_FACTOR})"
    );
    assert!((factor / EXPECTED_AREA_PER_SAMPLE_FACTOR - 1.0).abs() < 0.03);
}
