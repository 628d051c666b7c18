//! What is planned on: the scene file ([`scene`]), the object's mesh and its surface samples
//! ([`mesh`]), the hand from its URDF ([`robot`]), its forward kinematics and Jacobians
//! ([`kinematics`]), and exact collision queries between the two ([`collision`]).

pub mod collision;
pub mod kinematics;
pub mod mesh;
pub mod robot;
pub mod scene;
