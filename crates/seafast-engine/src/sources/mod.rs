//! Where load cases come from (`docs/model.md` §3, `docs/rule-motions.md`): each source turns
//! its inputs into the affine specific-force field of [`crate::field`].
//!
//! - [`instant`]: a rigid-body state at one instant (§3.1);
//! - [`motion_case`]: combination factors on long-term motion statistics (§3.2);
//! - [`rules`]: load cases generated from a standard and a ship's particulars.

pub mod instant;
pub mod motion_case;
pub mod rules;
