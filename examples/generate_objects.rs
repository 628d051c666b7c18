//! Writes the test objects in `objects/`: `bottle.stl`, `mug.obj`, `torus.obj`, `hourglass.obj`.
//!
//! ```text
//! cargo run --example generate_objects            # writes into <crate>/objects/
//! cargo run --example generate_objects -- DIR     # writes into DIR instead
//! ```
//!
//! Every object is a closed, manifold triangle mesh, wound counter-clockwise seen from outside,
//! in metres, at a real-world size (the planner rescales each object anyway). They cover the cases
//! the planner must handle: convex (bottle), non-convex with a through-hole (mug), genus 1 (torus)
//! and non-convex genus 0 (hourglass).
//!
//! The output is deterministic: fixed resolutions, no randomness and no hash-map order, and fixed
//! number formatting, so a second run writes the same bytes. Each file is written to `<name>.tmp`
//! and then renamed, so a reader never sees a half-written file.
//!
//! Only std is used. Every mesh is built from "rings": closed loops of vertices, with the same
//! count in each, joined to the next ring by a band of quads. A ring can also be a single point
//! (a pole, joined by a triangle fan), which closes a surface of revolution on its axis or caps a
//! tube. A sequence of rings can be open (from pole to pole) or closed (a torus).

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt::Write as _;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

type P3 = [f64; 3];

/// A triangle mesh with shared vertices.
#[derive(Default)]
struct Mesh {
    vertices: Vec<P3>,
    triangles: Vec<[u32; 3]>,
}

/// One cross-section of a swept surface.
enum Ring {
    /// A single vertex: closes the surface with a triangle fan.
    Pole(P3),
    /// A closed loop. All loops of one surface have the same length, and vertex k of one loop is
    /// joined to vertex k of the next.
    Loop(Vec<P3>),
}

impl Mesh {
    /// Appends the surface through `rings` (in order; `closed` joins the last ring to the first).
    ///
    /// The bands are wound consistently: every edge inside the surface is used once in each
    /// direction. Whether the triangles then face outward depends on the order of the rings and
    /// of the loop vertices, so each closed piece is oriented afterwards by
    /// [`Mesh::orient_outward`], which is simpler and safer than reasoning about each sweep.
    fn add_sweep(&mut self, rings: &[Ring], closed: bool) {
        // First vertex index of every ring.
        let mut first = Vec::with_capacity(rings.len());
        let mut loop_len = None;
        for ring in rings {
            first.push(self.vertices.len() as u32);
            match ring {
                Ring::Pole(p) => self.vertices.push(*p),
                Ring::Loop(points) => {
                    assert!(
                        *loop_len.get_or_insert(points.len()) == points.len(),
                        "all loops of a sweep must have the same length"
                    );
                    self.vertices.extend_from_slice(points);
                }
            }
        }
        let m = loop_len.expect("a sweep needs at least one loop") as u32;
        let bands = if closed { rings.len() } else { rings.len() - 1 };
        for i in 0..bands {
            let j = (i + 1) % rings.len();
            let (a0, b0) = (first[i], first[j]);
            for k in 0..m {
                let k1 = (k + 1) % m;
                match (&rings[i], &rings[j]) {
                    (Ring::Loop(_), Ring::Loop(_)) => {
                        // Quad (a_k, a_k1, b_k1, b_k), split along the diagonal a_k -> b_k1.
                        self.triangles.push([a0 + k, a0 + k1, b0 + k1]);
                        self.triangles.push([a0 + k, b0 + k1, b0 + k]);
                    }
                    (Ring::Pole(_), Ring::Loop(_)) => self.triangles.push([a0, b0 + k1, b0 + k]),
                    (Ring::Loop(_), Ring::Pole(_)) => self.triangles.push([a0 + k, a0 + k1, b0]),
                    (Ring::Pole(_), Ring::Pole(_)) => panic!("two poles in a row"),
                }
            }
        }
    }

    /// Flips every triangle if the (closed, consistently wound) mesh encloses a negative signed
    /// volume, so that it ends up wound counter-clockwise seen from outside.
    fn orient_outward(&mut self) {
        if signed_volume(&self.vertices, &self.triangles) < 0.0 {
            for t in &mut self.triangles {
                t.swap(1, 2);
            }
        }
    }

    fn append(&mut self, other: Mesh) {
        let offset = self.vertices.len() as u32;
        self.vertices.extend(other.vertices);
        self.triangles
            .extend(other.triangles.into_iter().map(|t| t.map(|i| i + offset)));
    }
}

/// Signed volume enclosed by a closed triangle set (divergence theorem; positive when the
/// triangles face outward).
fn signed_volume(vertices: &[P3], triangles: &[[u32; 3]]) -> f64 {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0
        })
        .sum()
}

// ---------------------------------------------------------------------------------------------
// Profiles of surfaces of revolution

/// A planar curve in (r, z), the half-profile of a surface of revolution about the z axis.
/// `pieces` are evaluated at parameter values in [0, 1]; consecutive pieces share their end
/// points. Splitting the curve into pieces keeps its corners (chamfers, rims) as vertices.
/// One piece of a profile: a map from [0, 1] to (r, z).
type Curve = Box<dyn Fn(f64) -> (f64, f64)>;

struct Profile {
    /// Each piece with the least number of segments it is sampled with (arcs need a few even
    /// when short, or a 4 mm rim would become a flat step).
    pieces: Vec<(Curve, usize)>,
}

impl Profile {
    fn new() -> Self {
        Self { pieces: Vec::new() }
    }

    fn line(mut self, a: (f64, f64), b: (f64, f64)) -> Self {
        let f = move |t: f64| (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
        self.pieces.push((Box::new(f), 1));
        self
    }

    /// Circular arc about `c` from angle `a0` to `a1` (radians, measured from +r toward +z).
    fn arc(mut self, c: (f64, f64), radius: f64, a0: f64, a1: f64) -> Self {
        let f = move |t: f64| {
            let a = a0 + (a1 - a0) * t;
            (c.0 + radius * a.cos(), c.1 + radius * a.sin())
        };
        self.pieces.push((Box::new(f), 6));
        self
    }

    fn curve(mut self, f: impl Fn(f64) -> (f64, f64) + 'static) -> Self {
        self.pieces.push((Box::new(f), 8));
        self
    }

    /// Samples the profile with points about `step` apart along the curve, keeping every
    /// piece's end points.
    fn sample(&self, step: f64) -> Vec<(f64, f64)> {
        const FINE: usize = 512;
        let mut out: Vec<(f64, f64)> = Vec::new();
        for (piece, min_segments) in &self.pieces {
            // Cumulative arc length along a fine polyline, to place points evenly along the curve.
            let mut cumulative = vec![0.0];
            let mut prev = piece(0.0);
            for i in 1..=FINE {
                let p = piece(i as f64 / FINE as f64);
                let last = cumulative[i - 1];
                cumulative.push(last + (p.0 - prev.0).hypot(p.1 - prev.1));
                prev = p;
            }
            let length = cumulative[FINE];
            let n = ((length / step).round() as usize).max(*min_segments);
            // The first point of a piece is the last point of the previous one.
            let start = if out.is_empty() { 0 } else { 1 };
            for i in start..=n {
                let t = if i == n {
                    1.0
                } else {
                    let target = length * i as f64 / n as f64;
                    let j = cumulative.partition_point(|&s| s < target).clamp(1, FINE);
                    let (s0, s1) = (cumulative[j - 1], cumulative[j]);
                    let frac = if s1 > s0 {
                        (target - s0) / (s1 - s0)
                    } else {
                        0.0
                    };
                    ((j - 1) as f64 + frac) / FINE as f64
                };
                out.push(piece(t));
            }
        }
        out
    }
}

/// The rings of the surface obtained by revolving `profile` about the z axis with `segments`
/// vertices per turn. Profile points on the axis (r = 0) become poles.
fn revolve(profile: &[(f64, f64)], segments: usize) -> Vec<Ring> {
    profile
        .iter()
        .map(|&(r, z)| {
            if r.abs() < 1e-12 {
                Ring::Pole([0.0, 0.0, z])
            } else {
                Ring::Loop(
                    (0..segments)
                        .map(|k| {
                            let phi = TAU * k as f64 / segments as f64;
                            [r * phi.cos(), r * phi.sin(), z]
                        })
                        .collect(),
                )
            }
        })
        .collect()
}

/// A closed surface of revolution; `profile` must start and end on the axis and must not cross
/// itself.
fn solid_of_revolution(profile: &Profile, step: f64, segments: usize) -> Mesh {
    let points = profile.sample(step);
    assert!(points.first().unwrap().0 == 0.0 && points.last().unwrap().0 == 0.0);
    let mut mesh = Mesh::default();
    mesh.add_sweep(&revolve(&points, segments), false);
    mesh.orient_outward();
    mesh
}

// ---------------------------------------------------------------------------------------------
// Objects

/// Bottle: CONVEX. A cylinder with a flat bottom chamfered at its edge and a rounded shoulder
/// (a quarter ellipse) that runs straight into a flat top. There is deliberately no neck: a neck
/// would put a concave corner (a waist) into the profile. The profile is a convex curve, and
/// revolving it gives planar trapezoid quads, so the mesh is a convex polyhedron.
fn bottle() -> Mesh {
    let radius = 0.035; // 70 mm diameter
    let height = 0.200;
    let chamfer = 0.003;
    let shoulder_start = 0.140; // the wall is straight up to here
    let top_radius = 0.012; // flat top disc
    let profile = Profile::new()
        .line((0.0, 0.0), (radius - chamfer, 0.0))
        .line((radius - chamfer, 0.0), (radius, chamfer))
        .line((radius, chamfer), (radius, shoulder_start))
        .curve(move |t| {
            let a = FRAC_PI_2 * t;
            (
                top_radius + (radius - top_radius) * a.cos(),
                shoulder_start + (height - shoulder_start) * a.sin(),
            )
        })
        .line((top_radius, height), (0.0, height));
    solid_of_revolution(&profile, 0.004, 96)
}

/// Mug: NON-CONVEX WITH A THROUGH-HOLE.
///
/// The cup is one closed surface of revolution: outer bottom, rounded outer edge, outer wall,
/// a half-round rim, inner wall, rounded inner edge, inner floor.
///
/// The handle is a separate closed piece: a tube along a circular arc, closed with flat end caps.
/// The arc's centre lies half a wall thickness inside the outer wall, and the arc ends there
/// (at +-90 deg, where it runs straight into the wall), so each cap sits in the middle of the
/// wall: there is no gap between handle and cup, and no part of the handle reaches the cavity.
/// The two closed pieces overlap inside the wall. That is accepted: each piece is watertight and
/// consistently wound, the union is the intended solid, and the space between the handle and the
/// wall is the hole the planner can hook a finger through. To keep the handle's surface inside
/// the wall small, the rings next to the caps are placed where the tube first clears the outer
/// wall; only the two cap rings and the two cap centres lie inside the wall.
fn mug() -> Mesh {
    let outer = 0.041; // outer radius of the cup
    let wall = 0.004;
    let inner = outer - wall;
    let height = 0.095;
    let floor = 0.006; // thickness of the bottom
    let edge = 0.004; // fillet radius of the outer bottom edge
    let inner_edge = 0.004; // fillet radius where the inner wall meets the floor
    let rim_z = height - wall / 2.0;
    let profile = Profile::new()
        .line((0.0, 0.0), (outer - edge, 0.0))
        .arc((outer - edge, edge), edge, -FRAC_PI_2, 0.0)
        .line((outer, edge), (outer, rim_z))
        .arc((outer - wall / 2.0, rim_z), wall / 2.0, 0.0, PI)
        .line((inner, rim_z), (inner, floor + inner_edge))
        .arc(
            (inner - inner_edge, floor + inner_edge),
            inner_edge,
            0.0,
            -FRAC_PI_2,
        )
        .line((inner - inner_edge, floor), (0.0, floor));
    let mut mesh = solid_of_revolution(&profile, 0.0035, 96);

    // Handle in the x-z plane on the +x side.
    let centre_x = outer - wall / 2.0; // arc centre, in the middle of the wall
    let centre_z = 0.050;
    let arc_radius = 0.028; // handle spans z in [0.022, 0.078] along its centre line
    let tube = 0.0055; // tube radius
    let around = 24; // vertices per tube cross-section

    // Innermost tube point at arc angle a: x = centre_x + (arc_radius - tube) cos a. It clears
    // the outer wall (x >= outer + 0.5 mm) for |a| <= a_out.
    let a_out = ((outer + 0.0005 - centre_x) / (arc_radius - tube)).acos();
    let along = 48; // bands between the two rings next to the caps
    let cross_section = |a: f64| -> Vec<P3> {
        // Centre line point, its in-plane normal (away from the arc centre) and the y axis.
        let (s, c) = a.sin_cos();
        let centre = [centre_x + arc_radius * c, 0.0, centre_z + arc_radius * s];
        (0..around)
            .map(|k| {
                let psi = TAU * k as f64 / around as f64;
                let (sp, cp) = psi.sin_cos();
                [
                    centre[0] + tube * cp * c,
                    tube * sp,
                    centre[2] + tube * cp * s,
                ]
            })
            .collect()
    };
    let mut rings = vec![Ring::Pole([centre_x, 0.0, centre_z - arc_radius])];
    rings.push(Ring::Loop(cross_section(-FRAC_PI_2)));
    for i in 0..=along {
        let a = -a_out + 2.0 * a_out * i as f64 / along as f64;
        rings.push(Ring::Loop(cross_section(a)));
    }
    rings.push(Ring::Loop(cross_section(FRAC_PI_2)));
    rings.push(Ring::Pole([centre_x, 0.0, centre_z + arc_radius]));
    let mut handle = Mesh::default();
    handle.add_sweep(&rings, false);
    handle.orient_outward();
    mesh.append(handle);
    mesh
}

/// Torus: GENUS 1, major radius R = 0.05 m, tube radius r = 0.02 m (R/r = 2.5).
fn torus() -> Mesh {
    let (major, minor) = (0.05, 0.02);
    let (n_major, n_minor) = (96, 48);
    let rings: Vec<Ring> = (0..n_major)
        .map(|i| {
            let (s, c) = (TAU * i as f64 / n_major as f64).sin_cos();
            Ring::Loop(
                (0..n_minor)
                    .map(|k| {
                        let (sp, cp) = (TAU * k as f64 / n_minor as f64).sin_cos();
                        let rho = major + minor * cp;
                        [rho * c, rho * s, minor * sp]
                    })
                    .collect(),
            )
        })
        .collect();
    let mut mesh = Mesh::default();
    mesh.add_sweep(&rings, true);
    mesh.orient_outward();
    mesh
}

/// Hourglass (a spool): NON-CONVEX, GENUS 0. Two flanges of radius 0.04 m with rounded edges,
/// joined by a smooth waist of radius 0.012 m; 0.12 m tall. The waist is a raised cosine, which
/// meets the flange fillets with a vertical tangent, so the profile is smooth apart from the flat
/// end faces.
fn hourglass() -> Mesh {
    let radius = 0.040;
    let waist = 0.012;
    let height = 0.120;
    let fillet = 0.006;
    let (z0, z1) = (fillet, height - fillet); // the waist curve spans these heights
    let profile = Profile::new()
        .line((0.0, 0.0), (radius - fillet, 0.0))
        .arc((radius - fillet, fillet), fillet, -FRAC_PI_2, 0.0)
        .curve(move |t| {
            let r = waist + (radius - waist) * 0.5 * (1.0 + (TAU * t).cos());
            (r, z0 + (z1 - z0) * t)
        })
        .arc((radius - fillet, height - fillet), fillet, 0.0, FRAC_PI_2)
        .line((radius - fillet, height), (0.0, height));
    solid_of_revolution(&profile, 0.003, 96)
}

// ---------------------------------------------------------------------------------------------
// Output

/// A coordinate with 7 decimals (0.1 um, far below any sample radius); tiny values print as 0
/// so that no "-0.0000000" appears.
fn coord(x: f64) -> String {
    let x = if x.abs() < 5e-8 { 0.0 } else { x };
    format!("{x:.7}")
}

fn obj_text(mesh: &Mesh, description: &str) -> String {
    let mut s = String::new();
    for line in description.lines() {
        writeln!(s, "# {line}").unwrap();
    }
    writeln!(
        s,
        "# {} vertices, {} triangles; metres; counter-clockwise seen from outside.",
        mesh.vertices.len(),
        mesh.triangles.len()
    )
    .unwrap();
    writeln!(
        s,
        "# Generated by `cargo run --example generate_objects`; do not edit."
    )
    .unwrap();
    for v in &mesh.vertices {
        writeln!(s, "v {} {} {}", coord(v[0]), coord(v[1]), coord(v[2])).unwrap();
    }
    for t in &mesh.triangles {
        writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1).unwrap();
    }
    s
}

fn stl_bytes(mesh: &Mesh, header: &str) -> Vec<u8> {
    let mut out = Vec::with_capacity(84 + 50 * mesh.triangles.len());
    let mut h = [b' '; 80];
    let text = header.as_bytes();
    // A binary STL header must not start with "solid", or readers may take it for ASCII.
    assert!(!header.starts_with("solid") && text.len() <= 80);
    h[..text.len()].copy_from_slice(text);
    out.extend_from_slice(&h);
    out.extend_from_slice(&(mesh.triangles.len() as u32).to_le_bytes());
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        for x in n.iter().map(|x| x / len).chain(a).chain(b).chain(c) {
            out.extend_from_slice(&(x as f32).to_le_bytes());
        }
        out.extend_from_slice(&0u16.to_le_bytes());
    }
    out
}

/// Writes `bytes` to `dir/name` through `dir/name.tmp` and a rename.
fn write_atomically(dir: &Path, name: &str, bytes: &[u8]) -> io::Result<()> {
    let tmp = dir.join(format!("{name}.tmp"));
    fs::write(&tmp, bytes)?;
    fs::rename(&tmp, dir.join(name))
}

fn main() -> io::Result<()> {
    let dir = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("objects"));
    fs::create_dir_all(&dir)?;

    let report = |name: &str, mesh: &Mesh| {
        println!(
            "{}: {} triangles, {} vertices, enclosed volume {:.4e} m^3",
            dir.join(name).display(),
            mesh.triangles.len(),
            mesh.vertices.len(),
            signed_volume(&mesh.vertices, &mesh.triangles)
        );
    };

    let m = bottle();
    write_atomically(
        &dir,
        "bottle.stl",
        &stl_bytes(&m, "grasp-viz bottle: convex, 0.07 x 0.07 x 0.20 m, metres"),
    )?;
    report("bottle.stl", &m);

    let m = mug();
    let text = obj_text(
        &m,
        "grasp-viz mug: non-convex with a through-hole (the handle).\n\
         Two closed pieces: the cup (a surface of revolution with wall thickness) and the handle\n\
         (a capped tube whose ends are embedded half a wall thickness into the cup wall; the\n\
         pieces overlap there, inside the wall).",
    );
    write_atomically(&dir, "mug.obj", text.as_bytes())?;
    report("mug.obj", &m);

    let m = torus();
    let text = obj_text(
        &m,
        "grasp-viz torus: genus 1, R = 0.05 m, r = 0.02 m (R/r = 2.5).",
    );
    write_atomically(&dir, "torus.obj", text.as_bytes())?;
    report("torus.obj", &m);

    let m = hourglass();
    let text = obj_text(
        &m,
        "grasp-viz hourglass (spool): non-convex, genus 0; flanges r = 0.04 m, waist r = 0.012 m,\n\
         0.12 m tall.",
    );
    write_atomically(&dir, "hourglass.obj", text.as_bytes())?;
    report("hourglass.obj", &m);
    Ok(())
}
