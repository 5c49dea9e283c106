//! The IMO CSS Code Annex 13 rule method (`docs/css-annex13.md`): the accelerations of its
//! tables, and the inverse questions asked of its assessment.
//!
//! - [`accelerations`]: Table 1's basic accelerations and their corrections, and the external
//!   forces on a cargo item;
//! - [`assessment`]: each cargo item in each CSS load case;
//! - [`balances`]: the assessment of a securing arrangement by its balances;
//! - [`limits`]: the largest significant wave height that passes, and the devices a heavier
//!   item needs.

pub mod accelerations;
pub mod assessment;
pub mod balances;
pub mod limits;
