//! The direct-calculation engine: pure Rust on `nalgebra` and `std` (its `Cargo.toml` has no
//! other dependency), so it builds for any target, `wasm32-unknown-unknown` included.
//!
//! Data flows one way, and the folders follow the model's sections (`docs/model.md`,
//! `docs/architecture.md`):
//!
//! 1. validated inputs: [`quantities`]; the cargo item in [`cargo`] (its mass distribution,
//!    footprint and plan coverage); its securing devices in [`securing`];
//! 2. load cases ([`load_case`]) from their [`sources`] (an instant, a motion case, a rule) →
//!    the affine specific-force field of [`field`];
//! 3. the direct method in [`direct`]: loads integrated over the mass distribution, the twist
//!    friction where the cargo touches the deck, the motion trends, the analysis and its
//!    summary; the securing checks on those loads in [`securing`];
//! 4. the IMO CSS Code Annex 13 rule method in [`css`]: its accelerations, balances,
//!    assessment and inverse questions;
//! 5. the spectral method in [`spectral`]: RAOs × wave climate → short- and long-term
//!    statistics (`docs/spectral-method.md`).
//!
//! The crate root re-exports the entry points a caller needs first.
//!
//! Every formula and sign follows `docs/model.md` (the project's copy of the calculation model).
//! Frame: ship axes, x forward, y to port, z up; lengths in m, masses in t, forces in kN,
//! moments in kN·m, specific forces in m/s².

pub mod cargo;
pub mod css;
pub mod direct;
pub mod field;
#[cfg(any(test, feature = "fixtures"))]
pub mod fixtures;
pub mod load_case;
pub mod quantities;
pub mod securing;
pub mod sources;
pub mod spectral;

pub use cargo::Cargo;
pub use direct::analysis::{DirectResults, analyse};
pub use direct::loads::CargoLoads;
pub use direct::trends::{Trend, TrendKind, Trends};
pub use field::SpecificForceField;
pub use load_case::{LabelledField, LoadCase, LoadCaseSource, expand};

/// A position in ship axes (x forward, y to port, z up), in m.
pub type ShipPoint = nalgebra::Point3<f64>;
/// A vector in ship axes (x forward, y to port, z up); its unit depends on what it holds.
pub type ShipVector = nalgebra::Vector3<f64>;
/// A 3×3 matrix in ship axes (a field gradient in 1/s², a second-moment tensor in t·m²).
pub type ShipMatrix = nalgebra::Matrix3<f64>;
