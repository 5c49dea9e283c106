//! The spectral direct method (`docs/spectral-method.md`): the ship's response amplitude
//! operators (RAOs) × wave spectra × a wave climate → short-term and long-term statistics of
//! anything linear in the specific-force field.
//!
//! 1. [`raos`]: six complex RAOs at the motion reference point in the canonical conventions
//!    (§2), from a supplier's table with every convention declared, or the closed form (§3);
//! 2. [`sea`]: spectra, spreading, encounter frequency, the frequency grid and the wave
//!    climate (§4, §5, §8.1);
//! 3. [`response`]: the RAO of a point's specific force and of the ship's motions (§6, §11);
//! 4. [`statistics`]: spectral moments in the moment-matrix form (§13), short-term (§7) and
//!    long-term (§8) statistics;
//! 5. the cases that put them together: [`case_grid`] (the grid and the table's coverage),
//!    [`climate_case`] (long term), [`sea_state_case`] (short term), [`regular_wave`] (one
//!    wave).

pub mod case_grid;
pub mod climate_case;
pub mod raos;
pub mod regular_wave;
pub mod response;
pub mod sea;
pub mod sea_state_case;
pub mod statistics;
