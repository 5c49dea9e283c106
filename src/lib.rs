//! Seafast: direct calculation of the inertial loads and motion trends of heavy cargo on ships.
//!
//! The calculation is the `seafast_engine` crate (nalgebra and std only); [`api`] is the HTTP
//! service, its wire types and errors; [`cli`] the command line.

pub mod api;
pub mod cli;
pub mod server;
