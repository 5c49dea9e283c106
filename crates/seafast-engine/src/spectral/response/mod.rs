//! The RAOs of responses built from the ship's six: a point's specific force (§6) and the
//! ship's motions (§11).

pub mod motions;
pub mod point;
