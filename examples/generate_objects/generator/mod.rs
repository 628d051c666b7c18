//! The generator of the test objects in `objects/`, used by `main.rs` and by the test that
//! checks it writes the same bytes on every run (`tests/suite/objects.rs`).
//!
//! Every object is a closed, manifold triangle mesh, wound counter-clockwise seen from outside,
//! in metres, at a real-world size (the planner rescales each object anyway). Some are one
//! closed surface; others are several closed pieces that overlap where they join, like the
//! mug's handle and wall. [`write_all`] checks each one ([`Mesh::assert_closed_manifold`])
//! before it writes it.
//!
//! The output is deterministic: fixed resolutions, no randomness and no hash-map order, and
//! fixed number formatting, so a second run writes the same bytes. Each file is written to
//! `<name>.tmp` and then renamed, so a reader never sees a half-written file.
//!
//! Only std is used. Every surface is built from "rings" ([`mesh::Ring`]): closed loops of
//! vertices, with the same count in each, joined to the next ring by a band of quads, or single
//! points (poles) joined by a triangle fan. The rings come from profiles of revolution
//! ([`profile`]), sections swept along curves ([`tube`]) or extruded outlines ([`prism`]).

pub mod mesh;
mod objects;
mod output;
mod prism;
mod profile;
mod tube;

use std::io;
use std::path::Path;

use mesh::{Mesh, P3};
use objects::{classic, shapes, tools, vessels};

/// One object file: its name (the extension picks the format), the header text and the
/// function that builds it.
struct Object {
    file: &'static str,
    header: &'static str,
    build: fn() -> Mesh,
}

/// What was written, for the printed table.
pub struct Summary {
    pub file: &'static str,
    pub triangles: usize,
    pub vertices: usize,
    /// Enclosed volume, m³ (the sum over the pieces, so overlaps count twice).
    pub volume: f64,
    /// Bounding-box extent, m.
    pub extent: P3,
}

const OBJECTS: &[Object] = &[
    Object {
        file: "bottle.stl",
        header: "grasp-viz bottle: convex, 0.07 x 0.07 x 0.20 m, metres",
        build: classic::bottle,
    },
    Object {
        file: "mug.obj",
        header: "grasp-viz mug: non-convex with a through-hole (the handle).\n\
                 Two closed pieces: the cup (a surface of revolution with wall thickness) and the handle\n\
                 (a capped tube whose ends are embedded half a wall thickness into the cup wall; the\n\
                 pieces overlap there, inside the wall).",
        build: classic::mug,
    },
    Object {
        file: "torus.obj",
        header: "grasp-viz torus: genus 1, R = 0.05 m, r = 0.02 m (R/r = 2.5).",
        build: classic::torus,
    },
    Object {
        file: "hourglass.obj",
        header: "grasp-viz hourglass (spool): non-convex, genus 0; flanges r = 0.04 m, waist r = 0.012 m,\n\
                 0.12 m tall.",
        build: classic::hourglass,
    },
    Object {
        file: "wine_glass.obj",
        header: "grasp-viz wine glass: a thin stem (r 3.5 mm) under a deep bowl with a 2.5 mm wall; 0.19 m tall.",
        build: vessels::wine_glass,
    },
    Object {
        file: "bowl.obj",
        header: "grasp-viz bowl: a wide shallow concavity, r 0.075 m, 0.060 m tall, 4 mm rim.",
        build: vessels::bowl,
    },
    Object {
        file: "pipe.obj",
        header: "grasp-viz pipe: a through-hole (genus 1), outer r 0.025 m, bore r 0.020 m, 0.12 m long.",
        build: vessels::pipe,
    },
    Object {
        file: "kettle.obj",
        header: "grasp-viz kettle: a body of revolution with a tapered spout and a D-shaped handle\n\
                 (three closed pieces; the spout and handle end inside the body).",
        build: vessels::kettle,
    },
    Object {
        file: "ladle.obj",
        header: "grasp-viz ladle: a hemispherical bowl (r 0.045 m, 5 mm wall) and a long thin handle\n\
                 (two closed pieces; the handle starts inside the bowl's rim).",
        build: vessels::ladle,
    },
    Object {
        file: "spray_bottle.obj",
        header: "grasp-viz spray bottle: a body of revolution, a head block with a nozzle and a thin\n\
                 curved trigger (four closed pieces).",
        build: vessels::spray_bottle,
    },
    Object {
        file: "hammer.obj",
        header: "grasp-viz hammer: long and T-shaped, 0.30 m; an elliptical handle inside a head of\n\
                 revolution (two closed pieces).",
        build: tools::hammer,
    },
    Object {
        file: "wrench.obj",
        header: "grasp-viz combination spanner: long and flat with a ring end (genus 1) and an open jaw\n\
                 (three closed pieces).",
        build: tools::wrench,
    },
    Object {
        file: "scissors.obj",
        header: "grasp-viz scissors (closed): genus 2 (two ring handles), flat, a pointed blade and a\n\
                 pivot screw (six closed pieces).",
        build: tools::scissors,
    },
    Object {
        file: "drill.obj",
        header: "grasp-viz cordless drill: an L shape; barrel with a thin bit, slanted grip, trigger and\n\
                 battery (four closed pieces).",
        build: tools::drill,
    },
    Object {
        file: "book.obj",
        header: "grasp-viz book: flat and convex, 0.150 x 0.105 x 0.025 m.",
        build: shapes::book,
    },
    Object {
        file: "banana.obj",
        header: "grasp-viz banana: a long curved tube with a stem, ridges and a rounded tip; 0.19 m.",
        build: shapes::banana,
    },
    Object {
        file: "star.obj",
        header: "grasp-viz star: a five-pointed star prism with sharp tips, r 0.045 m, 0.030 m thick.",
        build: shapes::star_prism,
    },
    Object {
        file: "gear.obj",
        header: "grasp-viz gear: 18 small teeth and a bore (genus 1), tip r 0.040 m, 0.014 m thick.",
        build: shapes::gear_wheel,
    },
    Object {
        file: "trefoil.obj",
        header: "grasp-viz trefoil knot: a knotted tube (genus 1), tube r 6.5 mm.",
        build: shapes::trefoil,
    },
    Object {
        file: "duck.obj",
        header: "grasp-viz rubber duck: a smooth blob, one closed surface (the union of four ellipsoids).",
        build: shapes::duck,
    },
];

/// Builds, checks and writes every object into `dir`, in a fixed order.
pub fn write_all(dir: &Path) -> io::Result<Vec<Summary>> {
    std::fs::create_dir_all(dir)?;
    OBJECTS
        .iter()
        .map(|object| {
            let mesh = (object.build)();
            mesh.assert_closed_manifold(object.file);
            let bytes = if object.file.ends_with(".stl") {
                output::stl_bytes(&mesh, object.header)
            } else {
                output::obj_text(&mesh, object.header).into_bytes()
            };
            output::write_atomically(dir, object.file, &bytes)?;
            let (lo, hi) = mesh.bounds();
            Ok(Summary {
                file: object.file,
                triangles: mesh.triangles.len(),
                vertices: mesh.vertices.len(),
                volume: mesh.volume(),
                extent: [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]],
            })
        })
        .collect()
}
