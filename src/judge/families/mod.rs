//! Generated object families: the benchmark of objects no planner setting was tuned on.
//!
//! Fifteen families of closed meshes (discs, plates, rims, rings, handles, coins, boxes,
//! cylinders, spheres, cones and frusta, tori, L/T/U brackets, cups and bowls, blobs, and
//! objects near the hand's span), each with `n` variants whose sizes are drawn stratified over
//! the family's range (variant `k` from the `k`-th of `n` equal slices, so a family spans its
//! range whatever `n`) and whose other proportions are drawn uniformly, all from
//! [`SplitMix64`] seeded by the seed and the family. The same seed gives the same objects, bit
//! for bit.
//!
//! **The split** is fixed by the variant's index alone: variant `k` is in the validation split
//! when `k % 3 == 1` (2 of 7, 3 of 10: about 30% of each family), in the tuning split otherwise.
//! Tune on the tuning split only; report both.

use std::f64::consts::{PI, TAU};
use std::fmt;

use nalgebra::{Point3, Vector3};

use crate::model::kinematics::{link_poses, Configuration};
use crate::model::robot::{Fingers, Robot};
use crate::util::rng::{derive_seed, SplitMix64};

mod shape;
pub use shape::{Shape, ShapeError};

/// Which half of the benchmark an object is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    /// May be used to choose the planner's settings.
    Tuning,
    /// Only reported.
    Validation,
}

impl Split {
    /// The split of variant `k` of any family.
    pub fn of_variant(k: usize) -> Split {
        if k % 3 == 1 {
            Split::Validation
        } else {
            Split::Tuning
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Split::Tuning => "tuning",
            Split::Validation => "validation",
        }
    }
}

/// The families, in the order their seeds are derived.
pub const FAMILIES: [&str; 15] = [
    "disc", "plate", "rim", "ring", "handle", "coin", "box", "cylinder", "sphere", "frustum",
    "torus", "bracket", "vessel", "blob", "span",
];

/// A generated object: its name (`<family>_<kk>`), family, variant, split and shape.
#[derive(Clone, Debug, PartialEq)]
pub struct Generated {
    pub name: String,
    pub family: &'static str,
    pub variant: usize,
    pub split: Split,
    pub shape: Shape,
}

/// The `n` variants of every family, `span` the hand's span (m, see [`hand_span`]) for the
/// family `span`.
pub fn generate(n: usize, seed: u64, span: f64) -> Vec<Generated> {
    let mut out = Vec::new();
    for (f, &family) in FAMILIES.iter().enumerate() {
        let mut rng = SplitMix64::new(derive_seed(seed, f as u64));
        for k in 0..n {
            // The stratified draw of the family's main size, then its other proportions.
            let s = (k as f64 + rng.uniform()) / n as f64;
            let shape = shape_of(family, k, s, &mut rng, span);
            out.push(Generated {
                name: format!("{family}_{k:02}"),
                family,
                variant: k,
                split: Split::of_variant(k),
                shape,
            });
        }
    }
    out
}

fn lerp(lo: f64, hi: f64, t: f64) -> f64 {
    lo + (hi - lo) * t
}

/// Variant `k` of `family`, its main size at `s` of the family's range.
fn shape_of(family: &str, k: usize, s: f64, rng: &mut SplitMix64, span: f64) -> Shape {
    let mut u = || rng.uniform();
    match family {
        "disc" => {
            let diameter = lerp(0.04, 0.25, s);
            let length = lerp(0.003, 0.04_f64.min(diameter / 3.0), u());
            Shape::Cylinder { diameter, length }
        }
        "plate" => {
            let long = lerp(0.04, 0.25, s);
            let wide = long * lerp(0.4, 1.0, u());
            Shape::Cuboid {
                sides: [long, wide, lerp(0.003, 0.04_f64.min(wide / 3.0), u())],
            }
        }
        "rim" => Shape::Tube {
            diameter: lerp(0.08, 0.25, s),
            width: lerp(0.015, 0.06, u()),
            wall: lerp(0.004, 0.012, u()),
        },
        "ring" => Shape::Torus {
            diameter: lerp(0.04, 0.15, s),
            wire: lerp(0.004, 0.015, u()),
            sweep: TAU,
        },
        "handle" => Shape::Torus {
            diameter: lerp(0.05, 0.15, s),
            wire: lerp(0.006, 0.015, u()),
            sweep: lerp(PI, 1.5 * PI, u()),
        },
        "coin" => Shape::Cylinder {
            diameter: lerp(0.02, 0.06, s),
            length: lerp(0.0015, 0.013, u()),
        },
        "box" => {
            // From 1:1:1 to 10:3:1.
            let long = lerp(0.04, 0.25, s);
            let wide = long * lerp(0.3, 1.0, u());
            let thin = long * lerp(0.1, wide / long, u());
            Shape::Cuboid {
                sides: [long, wide, thin],
            }
        }
        "cylinder" => {
            let diameter = lerp(0.015, 0.12, s);
            Shape::Cylinder {
                diameter,
                length: lerp(0.5 * diameter, 0.30, u()),
            }
        }
        "sphere" => Shape::Sphere {
            diameter: lerp(0.03, 0.14, s),
        },
        "frustum" => {
            let base = lerp(0.03, 0.12, s);
            let top = if k.is_multiple_of(2) {
                0.0
            } else {
                base * lerp(0.2, 0.8, u())
            };
            Shape::Frustum {
                base,
                top,
                height: lerp(0.04, 0.2, u()),
            }
        }
        "torus" => {
            let diameter = lerp(0.06, 0.16, s);
            Shape::Torus {
                diameter,
                wire: diameter * lerp(0.25, 0.7, u()),
                sweep: TAU,
            }
        }
        "bracket" => {
            let width = lerp(0.06, 0.2, s);
            Shape::Bracket {
                letter: ['L', 'T', 'U'][k % 3],
                width,
                height: width * lerp(0.6, 1.2, u()),
                bar: lerp(0.015, 0.04, u()),
                thickness: lerp(0.01, 0.04, u()),
            }
        }
        "vessel" if k.is_multiple_of(2) => Shape::Cup {
            diameter: lerp(0.05, 0.12, s),
            height: lerp(0.06, 0.15, u()),
            wall: lerp(0.002, 0.006, u()),
        },
        "vessel" => Shape::Bowl {
            diameter: lerp(0.08, 0.2, s),
            wall: lerp(0.003, 0.008, u()),
        },
        "blob" => blob(lerp(0.04, 0.14, s), &mut u),
        _ => near_span(k, s, span, &mut u),
    }
}

/// Variant `k` of the family "span": as long as the hand's span (0.8 to 1.1 times it, at
/// `s`), to be wrapped across: a box (even `k`) or a cylinder.
fn near_span(k: usize, s: f64, span: f64, u: &mut impl FnMut() -> f64) -> Shape {
    if k.is_multiple_of(2) {
        let long = span * lerp(0.8, 1.1, s);
        let wide = span * lerp(0.3, 0.5, u());
        Shape::Cuboid {
            sides: [long, wide, wide * lerp(0.5, 1.0, u())],
        }
    } else {
        Shape::Cylinder {
            diameter: span * lerp(0.3, 0.5, u()),
            length: span * lerp(0.8, 1.1, s),
        }
    }
}

/// A blob `d` across (its other axes 0.6 to 1 times that) with six bumps in uniform random
/// directions, heights −0.25 to 0.35 of the radius.
fn blob(d: f64, u: &mut impl FnMut() -> f64) -> Shape {
    let axes = [d, d * lerp(0.6, 1.0, u()), d * lerp(0.6, 1.0, u())];
    let bumps = (0..6)
        .map(|_| {
            let z = 2.0 * u() - 1.0;
            let phi = TAU * u();
            let r = (1.0 - z * z).sqrt();
            let dir = Vector3::new(r * phi.cos(), r * phi.sin(), z);
            (dir, lerp(-0.25, 0.35, u()))
        })
        .collect();
    Shape::Blob { axes, bumps }
}

impl fmt::Display for Generated {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} ({}, {})",
            self.name,
            self.shape.describe(),
            self.split.name()
        )
    }
}

/// The hand's span: the largest distance between two points of the hulls of different fingers
/// with every joint at its default value, m (the Barrett's open fingers, the Shadow's thumb to
/// its little finger). 0 for a hand with fewer than two fingers.
pub fn hand_span(robot: &Robot) -> f64 {
    let fingers = Fingers::of(robot);
    let poses = link_poses(
        robot,
        &Configuration {
            base: Default::default(),
            q: robot.default_dofs(),
        },
    );
    let points: Vec<(usize, Point3<f64>)> = robot
        .links
        .iter()
        .enumerate()
        .filter_map(|(i, link)| Some((fingers.of_link[i]?, link.hull.as_ref()?, poses[i])))
        .flat_map(|(finger, hull, pose)| hull.mesh.vertices.iter().map(move |v| (finger, pose * v)))
        .collect();
    let mut span: f64 = 0.0;
    for (i, (fa, a)) in points.iter().enumerate() {
        for (fb, b) in &points[i + 1..] {
            if fa != fb {
                span = span.max((a - b).norm());
            }
        }
    }
    span
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_objects_and_another_seed_others() {
        let a = generate(4, 7, 0.2);
        assert_eq!(a, generate(4, 7, 0.2));
        assert_ne!(a, generate(4, 8, 0.2));
        assert_eq!(a.len(), 4 * FAMILIES.len());
    }

    #[test]
    fn about_thirty_percent_of_every_family_is_validation() {
        let objects = generate(10, 0, 0.2);
        for family in FAMILIES {
            let of: Vec<_> = objects.iter().filter(|o| o.family == family).collect();
            let validation = of.iter().filter(|o| o.split == Split::Validation).count();
            assert_eq!((of.len(), validation), (10, 3), "{family}");
        }
        let names: Vec<_> = objects
            .iter()
            .filter(|o| o.split == Split::Validation)
            .map(|o| &o.name[o.name.len() - 2..])
            .take(3)
            .collect();
        assert_eq!(names, ["01", "04", "07"]);
    }

    #[test]
    fn every_generated_object_is_a_closed_solid_of_its_volume() {
        for object in generate(3, 0, 0.2) {
            let mesh = object.shape.mesh(&object.name).unwrap();
            let volume = mesh.signed_volume();
            let (lo, hi) = mesh.aabb();
            let bound = (hi - lo).x * (hi - lo).y * (hi - lo).z;
            assert!(
                volume > 0.0 && volume <= bound * 1.0001,
                "{object}: {volume} of {bound}"
            );
            let mut edges = std::collections::HashMap::new();
            for t in &mesh.triangles {
                for e in 0..3 {
                    *edges.entry((t[e], t[(e + 1) % 3])).or_insert(0) += 1;
                }
            }
            assert!(
                edges
                    .iter()
                    .all(|(&(a, b), &c)| c == 1 && edges.get(&(b, a)) == Some(&1)),
                "{object} is not closed"
            );
        }
    }

    #[test]
    fn the_brackets_have_the_volume_of_their_bars() {
        let (w, h, bar, t) = (0.1, 0.08, 0.02, 0.03);
        for (letter, area) in [
            ('L', w * bar + (h - bar) * bar),
            ('T', w * bar + (h - bar) * bar),
            ('U', w * bar + 2.0 * (h - bar) * bar),
        ] {
            let shape = Shape::Bracket {
                letter,
                width: w,
                height: h,
                bar,
                thickness: t,
            };
            let volume = shape.mesh("bracket").unwrap().signed_volume();
            assert!(
                (volume - area * t).abs() < 1e-12,
                "{letter}: {volume} for {}",
                area * t
            );
        }
    }

    #[test]
    fn a_degenerate_shape_is_a_named_error() {
        let flat = Shape::Cylinder {
            diameter: 0.1,
            length: 0.0,
        };
        let message = flat.mesh("disc_00").unwrap_err().to_string();
        assert!(message.contains("cylinder: `length` = 0 m"), "{message}");
        let crossing = Shape::Torus {
            diameter: 0.05,
            wire: 0.06,
            sweep: TAU,
        };
        let message = crossing.mesh("ring_00").unwrap_err().to_string();
        assert!(
            message.contains("`wire`") && message.contains("crosses its axis"),
            "{message}"
        );
    }
}
