//! The shapes of the generated objects and their meshes: solids of revolution and prisms
//! ([`crate::model::mesh::shapes`]) of checked dimensions.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use nalgebra::{Point2, Point3, Vector3};

use crate::model::mesh::shapes::{extrude, revolve, Profile};
use crate::model::mesh::{MeshError, TriMesh};

/// Steps round the axis of a solid of revolution, and along a profile's arc.
const SEGMENTS: usize = 64;
const ARC_STEPS: usize = 16;

/// One object's shape and dimensions (m, rad): what a generated object is, before its mesh.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A solid cylinder `diameter` across and `length` along its axis (discs, coins, rods).
    Cylinder {
        diameter: f64,
        length: f64,
    },
    /// A box of the three sides.
    Cuboid {
        sides: [f64; 3],
    },
    /// A short tube (a wheel rim): `diameter` outside, `width` along the axis, `wall` thick.
    Tube {
        diameter: f64,
        width: f64,
        wall: f64,
    },
    /// A torus (or, with `sweep < 2π`, an arc of one with flat ends: a handle) of centre-line
    /// diameter `diameter` and a round section `wire` across.
    Torus {
        diameter: f64,
        wire: f64,
        sweep: f64,
    },
    Sphere {
        diameter: f64,
    },
    /// A cone frustum `base` across at the bottom, `top` (0 for a cone) at the top.
    Frustum {
        base: f64,
        top: f64,
        height: f64,
    },
    /// An L, T or U outline of bars `bar` wide in a `width` × `height` box, `thickness` thick.
    Bracket {
        letter: char,
        width: f64,
        height: f64,
        bar: f64,
        thickness: f64,
    },
    /// An open cup (a frustum shell: `diameter` at the rim, `height`, `wall` thick).
    Cup {
        diameter: f64,
        height: f64,
        wall: f64,
    },
    /// An open bowl (a hemispherical shell `diameter` across, `wall` thick).
    Bowl {
        diameter: f64,
        wall: f64,
    },
    /// An ellipsoid of the three `axes` (diameters) with smooth bumps of relative heights
    /// `bumps` (each `(direction, height)`, heights within ±0.5).
    Blob {
        axes: [f64; 3],
        bumps: Vec<(Vector3<f64>, f64)>,
    },
}

/// A generated shape whose dimensions cannot make a solid: which shape, which field, why.
#[derive(Debug, thiserror::Error)]
pub enum ShapeError {
    #[error("{shape}: `{field}` = {value} m: {why}")]
    Degenerate {
        shape: &'static str,
        field: &'static str,
        value: f64,
        why: &'static str,
    },
    #[error(transparent)]
    Mesh(#[from] MeshError),
}

impl Shape {
    /// The shape's closed, outward mesh (m), its centre near the origin; `name` names it in errors.
    pub fn mesh(&self, name: &str) -> Result<TriMesh, ShapeError> {
        let p = Point2::new;
        let mesh = match *self {
            Shape::Cylinder { diameter, length } => {
                let r = positive("cylinder", "diameter", diameter)? / 2.0;
                let h = positive("cylinder", "length", length)? / 2.0;
                revolve(
                    &[p(0.0, -h), p(r, -h), p(r, h), p(0.0, h)],
                    SEGMENTS,
                    TAU,
                    name,
                )?
            }
            Shape::Cuboid { sides } => {
                let [a, b] = [sides[0] / 2.0, sides[1] / 2.0];
                positive("box", "sides[0]", sides[0])?;
                positive("box", "sides[1]", sides[1])?;
                let c = positive("box", "sides[2]", sides[2])?;
                extrude(&[p(-a, -b), p(a, -b), p(a, b), p(-a, b)], c, name)?
            }
            Shape::Tube {
                diameter,
                width,
                wall,
            } => {
                let r = positive("rim", "diameter", diameter)? / 2.0;
                let w = positive("rim", "width", width)? / 2.0;
                below(
                    "rim",
                    "wall",
                    positive("rim", "wall", wall)?,
                    r,
                    "must be below the radius",
                )?;
                let i = r - wall;
                revolve(&[p(i, -w), p(r, -w), p(r, w), p(i, w)], SEGMENTS, TAU, name)?
            }
            Shape::Torus {
                diameter,
                wire,
                sweep,
            } => torus(diameter, wire, sweep, name)?,
            Shape::Sphere { diameter } => {
                let r = positive("sphere", "diameter", diameter)? / 2.0;
                revolve(
                    &circle(0.0, 0.0, r, -FRAC_PI_2, PI, 2 * ARC_STEPS, true),
                    SEGMENTS,
                    TAU,
                    name,
                )?
            }
            Shape::Frustum { base, top, height } => {
                let (b, t) = (positive("frustum", "base", base)? / 2.0, top.max(0.0) / 2.0);
                let h = positive("frustum", "height", height)? / 2.0;
                revolve(
                    &[p(0.0, -h), p(b, -h), p(t, h), p(0.0, h)],
                    SEGMENTS,
                    TAU,
                    name,
                )?
            }
            Shape::Bracket {
                letter,
                width,
                height,
                bar,
                thickness,
            } => {
                let w = positive("bracket", "width", width)?;
                let h = positive("bracket", "height", height)?;
                let t = positive("bracket", "thickness", thickness)?;
                below(
                    "bracket",
                    "bar",
                    positive("bracket", "bar", bar)?,
                    w.min(h) / 2.0,
                    "must be below half the width and height",
                )?;
                extrude(&bracket_outline(letter, w, h, bar), t, name)?
            }
            Shape::Cup {
                diameter,
                height,
                wall,
            } => cup(diameter, height, wall, name)?,
            Shape::Bowl { diameter, wall } => bowl(diameter, wall, name)?,
            Shape::Blob { axes, ref bumps } => blob(axes, bumps, name)?,
        };
        Ok(mesh)
    }

    /// One line of dimensions, mm, for the scene's comment and the families table.
    pub fn describe(&self) -> String {
        let mm = |v: f64| format!("{:.1}", v * 1e3);
        match self {
            Shape::Cylinder { diameter, length } => format!(
                "cylinder {} across, {} long (mm)",
                mm(*diameter),
                mm(*length)
            ),
            Shape::Cuboid { sides } => format!(
                "box {} x {} x {} mm",
                mm(sides[0]),
                mm(sides[1]),
                mm(sides[2])
            ),
            Shape::Tube {
                diameter,
                width,
                wall,
            } => format!(
                "rim {} across, {} wide, wall {} (mm)",
                mm(*diameter),
                mm(*width),
                mm(*wall)
            ),
            Shape::Torus {
                diameter,
                wire,
                sweep,
            } => format!(
                "torus {} across, wire {} (mm), {:.0} deg",
                mm(*diameter),
                mm(*wire),
                sweep.to_degrees()
            ),
            Shape::Sphere { diameter } => format!("sphere {} mm across", mm(*diameter)),
            Shape::Frustum { base, top, height } => format!(
                "frustum {} to {} across, {} high (mm)",
                mm(*base),
                mm(*top),
                mm(*height)
            ),
            Shape::Bracket {
                letter,
                width,
                height,
                bar,
                thickness,
            } => format!(
                "{letter} bracket {} x {}, bar {}, {} thick (mm)",
                mm(*width),
                mm(*height),
                mm(*bar),
                mm(*thickness)
            ),
            Shape::Cup {
                diameter,
                height,
                wall,
            } => format!(
                "cup {} across, {} high, wall {} (mm)",
                mm(*diameter),
                mm(*height),
                mm(*wall)
            ),
            Shape::Bowl { diameter, wall } => {
                format!("bowl {} across, wall {} (mm)", mm(*diameter), mm(*wall))
            }
            Shape::Blob { axes, bumps } => format!(
                "blob {} x {} x {} mm, {} bumps",
                mm(axes[0]),
                mm(axes[1]),
                mm(axes[2]),
                bumps.len()
            ),
        }
    }
}

/// `value` if it is finite and > 0, else the error naming the shape and field.
fn positive(shape: &'static str, field: &'static str, value: f64) -> Result<f64, ShapeError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ShapeError::Degenerate {
            shape,
            field,
            value,
            why: "must be finite and > 0",
        })
    }
}

/// Ok when `value < limit`, else the error naming the shape and field and `why`.
fn below(
    shape: &'static str,
    field: &'static str,
    value: f64,
    limit: f64,
    why: &'static str,
) -> Result<(), ShapeError> {
    if value < limit {
        Ok(())
    } else {
        Err(ShapeError::Degenerate {
            shape,
            field,
            value,
            why,
        })
    }
}

/// A torus, or an arc of one with flat ends (`sweep < 2π`).
fn torus(diameter: f64, wire: f64, sweep: f64, name: &str) -> Result<TriMesh, ShapeError> {
    let major = positive("torus", "diameter", diameter)? / 2.0;
    let minor = positive("torus", "wire", wire)? / 2.0;
    below(
        "torus",
        "wire",
        wire,
        diameter,
        "must be below the diameter (or the torus crosses its axis)",
    )?;
    below(
        "torus",
        "sweep",
        positive("torus", "sweep", sweep)?,
        TAU + 1e-9,
        "must be at most 2π",
    )?;
    let section = circle(major, 0.0, minor, 0.0, TAU, 2 * ARC_STEPS, false);
    let steps = ((SEGMENTS as f64 * sweep / TAU).ceil() as usize).max(4);
    revolve(&section, steps, sweep, name).map_err(ShapeError::from)
}

/// An open cup: a frustum shell, its bottom 80% as wide as its rim.
fn cup(diameter: f64, height: f64, wall: f64, name: &str) -> Result<TriMesh, ShapeError> {
    let p = Point2::new;
    let r = positive("cup", "diameter", diameter)? / 2.0;
    let h = positive("cup", "height", height)?;
    below(
        "cup",
        "wall",
        positive("cup", "wall", wall)?,
        r.min(h) / 4.0,
        "must be below a quarter of the radius and height",
    )?;
    // The bottom 80% as wide as the rim; the wall and floor `wall` thick.
    let rb = 0.8 * r;
    let profile = [
        p(0.0, 0.0),
        p(rb, 0.0),
        p(r, h),
        p(r - wall, h),
        p(rb - wall, wall),
        p(0.0, wall),
    ];
    revolve(&profile, SEGMENTS, TAU, name).map_err(ShapeError::from)
}

/// An open hemispherical bowl.
fn bowl(diameter: f64, wall: f64, name: &str) -> Result<TriMesh, ShapeError> {
    let r = positive("bowl", "diameter", diameter)? / 2.0;
    below(
        "bowl",
        "wall",
        positive("bowl", "wall", wall)?,
        r / 4.0,
        "must be below a quarter of the radius",
    )?;
    let mut profile = circle(0.0, 0.0, r, -FRAC_PI_2, FRAC_PI_2, ARC_STEPS, true);
    let inner = circle(0.0, 0.0, r - wall, -FRAC_PI_2, FRAC_PI_2, ARC_STEPS, true);
    profile.extend(inner.into_iter().rev());
    revolve(&profile, SEGMENTS, TAU, name).map_err(ShapeError::from)
}

/// A bumpy ellipsoid: star-shaped, so it cannot fold over itself.
fn blob(axes: [f64; 3], bumps: &[(Vector3<f64>, f64)], name: &str) -> Result<TriMesh, ShapeError> {
    for (i, field) in ["axes[0]", "axes[1]", "axes[2]"].into_iter().enumerate() {
        positive("blob", field, axes[i])?;
    }
    for &(_, height) in bumps {
        below(
            "blob",
            "bump height",
            height.abs(),
            0.5,
            "must be within ±0.5 (or the surface folds)",
        )?;
    }
    let ball = revolve(
        &circle(0.0, 0.0, 1.0, -FRAC_PI_2, PI, 2 * ARC_STEPS, true),
        SEGMENTS,
        TAU,
        name,
    )?;
    let vertices = ball
        .vertices
        .iter()
        .map(|v| {
            // A star-shaped surface: the unit sphere's radius raised by Gaussian bumps.
            let dir = v.coords;
            let lift: f64 = bumps
                .iter()
                .map(|(c, height)| height * (-(1.0 - dir.dot(c)) / 0.15).exp())
                .sum();
            let r = (1.0 + lift).max(0.5);
            Point3::new(
                r * dir.x * axes[0] / 2.0,
                r * dir.y * axes[1] / 2.0,
                r * dir.z * axes[2] / 2.0,
            )
        })
        .collect();
    TriMesh::from_parts(vertices, ball.triangles, name).map_err(ShapeError::from)
}

/// Points of the arc of the circle at `(cr, cz)` of radius `r` from angle `from` over `span`
/// rad, `steps` steps; `end` includes the last point (an open arc) rather than leaving it to
/// the first (a closed circle). Points at `r < 0` (rounding) are put on the axis.
fn circle(cr: f64, cz: f64, r: f64, from: f64, span: f64, steps: usize, end: bool) -> Profile {
    let last = if end { steps + 1 } else { steps };
    (0..last)
        .map(|i| {
            let t = from + span * i as f64 / steps as f64;
            let x = cr + r * t.cos();
            Point2::new(
                if x.abs() < 1e-12 { 0.0 } else { x.max(0.0) },
                cz + r * t.sin(),
            )
        })
        .collect()
}

/// The outline of an L, T or U (any other letter: U) of bars `bar` wide in a `w` × `h` box,
/// centred.
fn bracket_outline(letter: char, w: f64, h: f64, bar: f64) -> Vec<Point2<f64>> {
    let points: Vec<(f64, f64)> = match letter {
        'L' => vec![
            (0.0, 0.0),
            (w, 0.0),
            (w, bar),
            (bar, bar),
            (bar, h),
            (0.0, h),
        ],
        'T' => {
            let (a, b) = ((w - bar) / 2.0, (w + bar) / 2.0);
            vec![
                (a, 0.0),
                (b, 0.0),
                (b, h - bar),
                (w, h - bar),
                (w, h),
                (0.0, h),
                (0.0, h - bar),
                (a, h - bar),
            ]
        }
        _ => vec![
            (0.0, 0.0),
            (w, 0.0),
            (w, h),
            (w - bar, h),
            (w - bar, bar),
            (bar, bar),
            (bar, h),
            (0.0, h),
        ],
    };
    points
        .into_iter()
        .map(|(x, y)| Point2::new(x - w / 2.0, y - h / 2.0))
        .collect()
}
