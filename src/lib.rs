//! Seafast: direct calculation of the inertial loads and motion trends of heavy cargo on ships.
//!
//! [`engine`] is the pure calculation (nalgebra and std only); [`api`] the HTTP service, its
//! wire types and errors; [`cli`] the command line.

pub mod api;
pub mod cli;
pub mod engine;
