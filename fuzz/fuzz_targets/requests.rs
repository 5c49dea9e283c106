//! Fuzz target: any bytes through request parsing, validation and the engine, for every
//! endpoint that takes a body. Nothing may panic; every failure must be an `ApiError`.

#![no_main]

use libfuzzer_sys::fuzz_target;
use seafast::api::validate::RequestCaps;
use seafast::api::{Calculation, accelerations, analyses, limits, motion_statistics};

/// Caps small enough that one input stays fast, large enough to reach every code path.
const LIMITS: RequestCaps = RequestCaps {
    max_mass_points: 20_000,
    max_mass_point_rows: 20_000,
    max_evaluations: 2_000,
    max_work_units: 5_000_000,
    max_answer_bytes: 8 * 1024 * 1024,
    max_spectral_cell_responses: 2_000_000,
};

fuzz_target!(|body: &[u8]| {
    // Elastic and spectral requests come in through the corpus too: openapi/examples/ seeds
    // it, with elastic-securing.json, motion-statistics*.json and spectral-accelerations.json
    // among them.
    let calculation = Calculation::standalone(&LIMITS);
    let _ = analyses::run(body, &calculation);
    let _ = accelerations::run(body, &calculation);
    let _ = limits::run(body, &calculation);
    let _ = motion_statistics::run(body, &calculation);
});
