//! Grasps written for other tools: [`mjcf`] for the MuJoCo simulator, with the object's collision
//! geometry as convex [`tiles`] of its surface.

pub mod mjcf;
pub mod tiles;
