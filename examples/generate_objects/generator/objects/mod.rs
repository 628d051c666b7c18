//! The objects, grouped by how they are built.

pub mod classic;
pub mod shapes;
pub mod tools;
pub mod vessels;
