//! Grasps written for other tools: [`mjcf`] for the MuJoCo simulator.

pub mod mjcf;
