//! Seafast: direct calculation of the inertial loads and motion trends of heavy cargo on ships.

pub mod engine;
