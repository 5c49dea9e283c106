//! The direct-calculation engine: pure Rust on `nalgebra` and `std`.
//!
//! Data flows one way: validated inputs ([`quantities`], [`distribution`], [`footprint`],
//! the load-case sources [`instant`] and [`motion_case`]) → the affine specific-force field
//! ([`field`]) → loads integrated over the mass distribution ([`loads`], [`twist`]) → motion
//! trends ([`trends`]) → the per-cargo analysis ([`analysis`]).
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

/// A position in ship axes (x forward, y to port, z up), in m.
pub type ShipPoint = nalgebra::Point3<f64>;
/// A vector in ship axes (x forward, y to port, z up); its unit depends on what it holds.
pub type ShipVector = nalgebra::Vector3<f64>;
/// A 3×3 matrix in ship axes (a field gradient in 1/s², a second-moment tensor in t·m²).
pub type ShipMatrix = nalgebra::Matrix3<f64>;
