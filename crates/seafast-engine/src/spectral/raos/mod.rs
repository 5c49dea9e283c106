//! Response amplitude operators of the ship at its motion reference point (§2, §3).
//!
//! Every RAO the rest of the engine sees is canonical (docs/spectral-method.md §2.1): six
//! complex values (surge, sway, heave, roll, pitch, yaw) of the motion reference point R per
//! unit wave amplitude, translations in m/m and rotations in rad/m, x forward, y to port, z up,
//! heading β the direction the waves travel to counter-clockwise from +x, time dependence
//! `e^{+iω_e t}` with phases leading the crest at R. It comes from one of two sources, asked
//! through [`ShipRaos`]:
//!
//! 1. [`table`]: a supplier's table with every convention of [`conventions`] declared,
//!    converted in the order of §2.3 (its problems in [`table_error`]), then
//!    [`interpolation`] between and outside its points and the [`checks`] of §2.4 (long
//!    wave, mirror);
//! 2. [`closed_form`]: the estimate of §3 from main particulars, evaluated at any speed.
//!
//! [`rao`] holds the RAO itself, its degrees of freedom and the raft RAO (S2), the exact
//! long-wave limit both sources must meet.

pub mod checks;
pub mod closed_form;
pub mod conventions;
#[cfg(any(test, feature = "fixtures"))]
pub mod fixtures;
pub mod interpolation;
pub mod rao;
pub mod table;
pub mod table_error;

pub use checks::CrossCheckReport;
pub use closed_form::{ClosedFormParticulars, ClosedFormRaos};
pub use conventions::TableConventions;
pub use interpolation::FrequencyBand;
pub use rao::{Dof, Rao, ShipRaos, raft};
pub use table::{CanonicalTable, SupplierTable, TableError};
