//! Tubes: a cross-section swept along a centre curve with rotation-minimising frames.
//!
//! The frames come from the double-reflection method (Wang, Jüttler, Zheng and Liu, "Computation
//! of rotation minimizing frames", ACM TOG 2008): each frame is the previous one reflected twice,
//! so the section does not twist about the curve. On a closed curve the frame that comes back
//! differs from the first by a rotation about the tangent (the curve's holonomy); that angle is
//! spread evenly along the curve so the last ring meets the first without a seam.

use std::f64::consts::{FRAC_PI_2, TAU};

use super::mesh::{add, cross, dot, normalized, scale, sub, Mesh, Ring, P3};

/// How an open tube ends.
#[derive(Clone, Copy)]
pub enum End {
    /// A flat cap: a fan to the centre point.
    Flat,
    /// A rounded cap reaching this far (m) beyond the end along the tangent: the section
    /// shrinks like a quarter ellipse to a pole.
    Round(f64),
}

/// A tube along `centre(t)`, t in [0, 1].
pub struct Tube<'a> {
    /// The centre curve, m.
    pub centre: &'a dyn Fn(f64) -> P3,
    /// Offset of section point `psi` (radians, [0, 2 pi)) at `t` along the frame's normal and
    /// binormal, m. It must be star-shaped about the centre (caps are fans).
    pub section: &'a dyn Fn(f64, f64) -> [f64; 2],
    /// A direction the first frame's normal is taken from (projected off the tangent).
    pub normal: P3,
    /// Rings along the curve (bands; the ring count is this + 1 on an open curve).
    pub along: usize,
    /// Vertices per ring.
    pub around: usize,
}

impl Tube<'_> {
    /// A closed tube along a closed curve (`centre(1) == centre(0)`): a solid ring, genus 1.
    pub fn closed(&self) -> Mesh {
        let frames = self.frames(true);
        let rings: Vec<Ring> = frames[..self.along]
            .iter()
            .map(|f| Ring::Loop(self.ring(f, 1.0)))
            .collect();
        Mesh::sweep(&rings, true)
    }

    /// A tube along an open curve with the given ends.
    pub fn open(&self, start: End, end: End) -> Mesh {
        let frames = self.frames(false);
        let mut rings = cap(self, &frames[0], start, -1.0);
        rings.reverse();
        rings.extend(frames.iter().map(|f| Ring::Loop(self.ring(f, 1.0))));
        rings.extend(cap(self, &frames[self.along], end, 1.0));
        Mesh::sweep(&rings, false)
    }

    /// The ring of frame `f` with the section scaled by `shrink`.
    fn ring(&self, f: &Frame, shrink: f64) -> Vec<P3> {
        (0..self.around)
            .map(|k| {
                let psi = TAU * k as f64 / self.around as f64;
                let [u, v] = (self.section)(f.t, psi);
                add(
                    f.origin,
                    add(scale(f.normal, u * shrink), scale(f.binormal, v * shrink)),
                )
            })
            .collect()
    }

    /// Rotation-minimising frames at t = i / along, i = 0..=along.
    fn frames(&self, closed: bool) -> Vec<Frame> {
        let n = self.along;
        let point = |i: usize| (self.centre)(i as f64 / n as f64);
        let tangent = |i: usize| {
            let (t, h) = (i as f64 / n as f64, 1e-5);
            let (a, b) = if closed {
                (t - h, t + h)
            } else {
                ((t - h).max(0.0), (t + h).min(1.0))
            };
            normalized(sub((self.centre)(b), (self.centre)(a)))
        };
        let t0 = tangent(0);
        let mut r = normalized(sub(self.normal, scale(t0, dot(self.normal, t0))));
        let mut frames = vec![(point(0), t0, r)];
        for i in 1..=n {
            let (x0, t0, _) = frames[i - 1];
            let (x1, t1) = (point(i), tangent(i));
            let v1 = sub(x1, x0);
            let c1 = dot(v1, v1);
            let r_l = sub(r, scale(v1, 2.0 / c1 * dot(v1, r)));
            let t_l = sub(t0, scale(v1, 2.0 / c1 * dot(v1, t0)));
            let v2 = sub(t1, t_l);
            let c2 = dot(v2, v2);
            r = if c2 > 1e-24 {
                sub(r_l, scale(v2, 2.0 / c2 * dot(v2, r_l)))
            } else {
                r_l
            };
            frames.push((x1, t1, r));
        }
        // On a closed curve, undo the holonomy gradually: the angle of the returning normal in
        // the first frame's (normal, binormal) plane.
        let twist = if closed {
            let (_, t0, r0) = frames[0];
            let s0 = cross(t0, r0);
            let rn = frames[n].2;
            dot(rn, s0).atan2(dot(rn, r0))
        } else {
            0.0
        };
        frames
            .iter()
            .enumerate()
            .map(|(i, &(origin, tangent, r))| {
                let a = -twist * i as f64 / n as f64;
                let s = cross(tangent, r);
                let normal = add(scale(r, a.cos()), scale(s, a.sin()));
                Frame {
                    t: i as f64 / n as f64,
                    origin,
                    tangent,
                    normal,
                    binormal: cross(tangent, normal),
                }
            })
            .collect()
    }
}

/// A point of the centre curve with its orthonormal frame.
#[derive(Clone, Copy)]
struct Frame {
    t: f64,
    origin: P3,
    tangent: P3,
    normal: P3,
    binormal: P3,
}

/// The rings beyond an end frame `f` (`direction` +1 past the end, -1 before the start), from
/// the end outward, ending with the pole.
fn cap(tube: &Tube, f: &Frame, end: End, direction: f64) -> Vec<Ring> {
    match end {
        End::Flat => vec![Ring::Pole(f.origin)],
        End::Round(depth) => {
            const STEPS: usize = 6;
            let mut rings: Vec<Ring> = (1..STEPS)
                .map(|j| {
                    let a = FRAC_PI_2 * j as f64 / STEPS as f64;
                    let shifted = Frame {
                        origin: add(f.origin, scale(f.tangent, direction * depth * a.sin())),
                        ..*f
                    };
                    Ring::Loop(tube.ring(&shifted, a.cos()))
                })
                .collect();
            rings.push(Ring::Pole(add(
                f.origin,
                scale(f.tangent, direction * depth),
            )));
            rings
        }
    }
}

/// A cubic Bézier curve through `p[0]` and `p[3]` with control points `p[1]`, `p[2]`.
pub fn bezier(p: [P3; 4]) -> impl Fn(f64) -> P3 {
    move |t| {
        let s = 1.0 - t;
        let w = [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t];
        (0..4).fold([0.0; 3], |acc, i| add(acc, scale(p[i], w[i])))
    }
}

/// The straight segment from `a` to `b`.
pub fn segment(a: P3, b: P3) -> impl Fn(f64) -> P3 {
    move |t| add(a, scale(sub(b, a), t))
}

/// A circular section of radius `r`.
pub fn circle(r: f64, psi: f64) -> [f64; 2] {
    [r * psi.cos(), r * psi.sin()]
}

/// An elliptical section with semi-axes `a` (normal) and `b` (binormal).
pub fn ellipse(a: f64, b: f64, psi: f64) -> [f64; 2] {
    [a * psi.cos(), b * psi.sin()]
}

/// A rounded-rectangle section with half-sizes `a` (normal) and `b` (binormal) and corner
/// radius `c`; `psi / 2 pi` is the fraction of the perimeter from (a, 0), counter-clockwise.
pub fn rounded_rect(a: f64, b: f64, c: f64, psi: f64) -> [f64; 2] {
    super::prism::rounded_rect_at(a, b, c, psi / TAU)
}
