//! The memory a plan will take, estimated before it is allocated, against a budget.
//!
//! What grows with the scene's values: the mesh files as loaded (vertices, triangles and
//! parry's bounding-volume tree: about [`BYTES_PER_FILE_BYTE`] times the file), the surface
//! samples (`area / (1.436 r^2)` each, [`crate::model::mesh::expected_samples`]), the support table of
//! `g_d(x)` (8 bytes per direction and object sample) and the kernel moments (one
//! [`MomentEntry`] of 64 bytes per object sample and link at most, when every link is near
//! every sample). The estimate is an upper bound of those terms; the rest of a plan (the QP,
//! kinematics, the viewer's copies) is small beside them.

use std::path::Path;

use crate::ipcc::kernel::MomentEntry;

/// The default budget of one plan, GiB: a third of this 24 GiB machine, so that two plans at
/// once (a batch on two cores) and the rest of the system fit beside each other.
pub const DEFAULT_MEMORY_BUDGET_GIB: f64 = 8.0;

/// Bytes of memory per byte of a mesh or URDF file, about: a binary STL holds a triangle in
/// 50 bytes, which load as 3 vertices and an index triple (84 bytes) and, for the object, a
/// node of parry's tree and its copy for queries (about 150 bytes more); text formats are
/// larger on disk than in memory.
pub const BYTES_PER_FILE_BYTE: f64 = 6.0;

/// Bytes per surface sample: its point and normal (six `f64`), with room for the sampler's grid.
const BYTES_PER_SAMPLE: f64 = 96.0;

const GIB: f64 = (1u64 << 30) as f64;

/// The memory one plan may take, bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MemoryBudget {
    bytes: f64,
}

impl Default for MemoryBudget {
    fn default() -> Self {
        MemoryBudget::gib(DEFAULT_MEMORY_BUDGET_GIB)
    }
}

/// A plan that would take more than its budget; the message says how much, for what, and which
/// value to change.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error(
    "{what} would take about {need:.2} GiB, over the memory budget of {budget:.2} GiB: {fix}, \
     or raise the budget (`--memory-budget GIB`)",
    need = self.need / GIB,
    budget = self.budget / GIB
)]
pub struct MemoryError {
    pub what: String,
    /// Bytes the estimate gives, and the budget's.
    pub need: f64,
    pub budget: f64,
    pub fix: String,
}

impl MemoryBudget {
    /// A budget of `gib` GiB (finite and > 0; the command line checks its flag).
    pub fn gib(gib: f64) -> MemoryBudget {
        MemoryBudget { bytes: gib * GIB }
    }

    /// An equal share of the budget for each of `plans` plans at once (at least one).
    pub fn share(self, plans: usize) -> MemoryBudget {
        MemoryBudget {
            bytes: self.bytes / plans.max(1) as f64,
        }
    }

    /// The budget in GiB.
    pub fn in_gib(self) -> f64 {
        self.bytes / GIB
    }

    /// `Ok` when `need` bytes fit, else the error naming `what` and its `fix`.
    pub fn check(&self, need: f64, what: &str, fix: &str) -> Result<(), MemoryError> {
        if need <= self.bytes {
            Ok(())
        } else {
            Err(MemoryError {
                what: what.to_string(),
                need,
                budget: self.bytes,
                fix: fix.to_string(),
            })
        }
    }

    /// Checks that the file at `path` fits once loaded ([`BYTES_PER_FILE_BYTE`]); a file that
    /// cannot be read is left to its loader, which names the error.
    pub fn check_file(&self, path: &Path, field: &str) -> Result<(), MemoryError> {
        let Ok(meta) = std::fs::metadata(path) else {
            return Ok(());
        };
        let need = meta.len() as f64 * BYTES_PER_FILE_BYTE;
        self.check(
            need,
            &format!(
                "loading {} ({:.1} MB, `{field}`)",
                path.display(),
                meta.len() as f64 / 1e6
            ),
            "simplify the mesh (fewer triangles)",
        )
    }
}

/// The sample counts a scene will have, expected from its surfaces' areas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SampleCounts {
    pub object: f64,
    /// The object barrier's denser samples.
    pub barrier: f64,
    /// All links' hull samples together, and the links with a hull.
    pub hand: f64,
    pub links: usize,
}

impl SampleCounts {
    /// The bytes of the samples, the support table of `directions` directions and the kernel
    /// moments, at most (see the module docs).
    pub fn bytes(&self, directions: usize) -> (f64, f64, f64) {
        let samples = BYTES_PER_SAMPLE * (self.object + self.barrier + self.hand);
        let support = 8.0 * directions as f64 * self.object;
        let moments = std::mem::size_of::<MomentEntry>() as f64 * self.object * self.links as f64;
        (samples, support, moments)
    }
}
