//! Writes the test objects in `objects/` (see `objects/README.md` for the list).
//!
//! ```text
//! cargo run --example generate_objects            # writes into <crate>/objects/
//! cargo run --example generate_objects -- DIR     # writes into DIR instead
//! ```
//!
//! The generator itself is the `generator` module; this file only picks the folder and prints
//! what was written.

mod generator;

use std::io;
use std::path::{Path, PathBuf};

fn main() -> io::Result<()> {
    let dir = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("objects"));
    for s in generator::write_all(&dir)? {
        println!(
            "{}: {} triangles, {} vertices, enclosed volume {:.4e} m^3, extent {:.4} x {:.4} x {:.4} m",
            dir.join(s.file).display(),
            s.triangles,
            s.vertices,
            s.volume,
            s.extent[0],
            s.extent[1],
            s.extent[2]
        );
    }
    Ok(())
}
