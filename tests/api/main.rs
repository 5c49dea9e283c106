//! Integration tests of the HTTP API: the router built by the same function as in `main`,
//! driven with `tower::ServiceExt::oneshot`; one test talks to a real port.

mod helpers;

mod accelerations;
mod analyses;
mod css;
mod elastic;
mod errors;
mod limits;
mod meta;
mod observability;
mod openapi;
mod rules;
mod shedding;
mod spectral_validation;
