//! The direct method (`docs/model.md` §5–§7): a cargo item's loads integrated over its mass
//! distribution in each field, and the motion trends they give.
//!
//! - [`loads`]: forces and moments from the mass moments, the tipping edges' moments;
//! - [`twist`] and [`contact_pressure`]: the twist friction capacity, on the mass points or
//!   from the no-tension pressure over the footprint;
//! - [`trends`]: each trend as demand, capacity and utilisation;
//! - [`analysis`]: every cargo item in every field;
//! - [`summary`]: the governing case of each trend, and the securing checks side by side;
//! - [`verdict`]: pass or fail per cargo item, friction only and secured, and what governs.

pub mod analysis;
pub mod contact_polygon;
pub mod contact_pressure;
pub mod loads;
pub mod summary;
pub mod trends;
pub mod twist;
pub mod verdict;
