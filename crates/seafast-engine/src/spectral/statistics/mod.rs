//! Statistics of a linear response: moments (§13), short term (§7), long term (§8).

pub mod climate_moments;
pub(crate) mod exponential;
pub mod long_term;
pub mod long_term_response;
pub mod moments;
pub mod short_term;
