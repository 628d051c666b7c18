//! The triangle mesh, the ring sweep every surface is built from, rigid placement, and the
//! closed-manifold check every object passes before it is written.

use std::collections::BTreeMap;

/// A point or vector in metres.
pub type P3 = [f64; 3];

pub fn add(a: P3, b: P3) -> P3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn scale(a: P3, s: f64) -> P3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

pub fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn normalized(a: P3) -> P3 {
    scale(a, 1.0 / dot(a, a).sqrt())
}

/// A triangle mesh with shared vertices.
#[derive(Default)]
pub struct Mesh {
    pub vertices: Vec<P3>,
    pub triangles: Vec<[u32; 3]>,
}

/// One cross-section of a swept surface.
pub enum Ring {
    /// A single vertex: closes the surface with a triangle fan.
    Pole(P3),
    /// A closed loop. All loops of one surface have the same length, and vertex k of one loop is
    /// joined to vertex k of the next.
    Loop(Vec<P3>),
}

impl Mesh {
    /// The closed surface through `rings` (in order; `closed` joins the last ring to the first),
    /// wound outward.
    pub fn sweep(rings: &[Ring], closed: bool) -> Mesh {
        let mut mesh = Mesh::default();
        mesh.add_sweep(rings, closed);
        mesh.orient_outward();
        mesh
    }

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

    /// Adds `other` as a further closed piece (pieces may overlap, like the mug's handle and
    /// wall).
    pub fn append(&mut self, other: Mesh) {
        let offset = self.vertices.len() as u32;
        self.vertices.extend(other.vertices);
        self.triangles
            .extend(other.triangles.into_iter().map(|t| t.map(|i| i + offset)));
    }

    /// The mesh moved by `rotation` (rows of a proper rotation matrix, so the winding stays
    /// outward) and then `translation`.
    pub fn placed(mut self, rotation: [P3; 3], translation: P3) -> Mesh {
        for v in &mut self.vertices {
            let p = *v;
            *v = add(rotation.map(|row| dot(row, p)), translation);
        }
        self
    }

    /// The mesh moved by `translation`.
    pub fn translated(self, translation: P3) -> Mesh {
        self.placed(rotation::z(0.0), translation)
    }

    /// The axis-aligned bounding box (lowest and highest corner).
    pub fn bounds(&self) -> (P3, P3) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in &self.vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        (lo, hi)
    }

    /// Enclosed volume (m³), positive when the triangles face outward.
    pub fn volume(&self) -> f64 {
        signed_volume(&self.vertices, &self.triangles)
    }

    /// Panics unless the mesh is closed and manifold with consistent winding: every directed
    /// edge is used by exactly one triangle and its reverse by exactly one other, no triangle
    /// repeats a vertex, and the enclosed volume is positive. The generator checks every object
    /// before writing it, so a construction mistake never reaches `objects/`.
    pub fn assert_closed_manifold(&self, name: &str) {
        let mut directed: BTreeMap<(u32, u32), u32> = BTreeMap::new();
        for t in &self.triangles {
            assert!(
                t[0] != t[1] && t[1] != t[2] && t[2] != t[0],
                "{name}: degenerate triangle {t:?}"
            );
            for k in 0..3 {
                *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        for (&(a, b), &n) in &directed {
            assert!(
                n == 1,
                "{name}: edge {a}-{b} used {n} times in one direction"
            );
            assert!(
                directed.get(&(b, a)) == Some(&1),
                "{name}: edge {a}-{b} has no opposite twin (a hole or a fold)"
            );
        }
        assert!(self.volume() > 0.0, "{name}: not wound outward");
    }
}

/// Signed volume enclosed by a closed triangle set (divergence theorem; positive when the
/// triangles face outward).
pub fn signed_volume(vertices: &[P3], triangles: &[[u32; 3]]) -> f64 {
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

/// Rotation matrices (rows), for [`Mesh::placed`].
pub mod rotation {
    use super::P3;

    /// Rotation by `a` radians about the x axis.
    pub fn x(a: f64) -> [P3; 3] {
        let (s, c) = a.sin_cos();
        [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
    }

    /// Rotation by `a` radians about the y axis.
    pub fn y(a: f64) -> [P3; 3] {
        let (s, c) = a.sin_cos();
        [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
    }

    /// Rotation by `a` radians about the z axis.
    pub fn z(a: f64) -> [P3; 3] {
        let (s, c) = a.sin_cos();
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    }
}
