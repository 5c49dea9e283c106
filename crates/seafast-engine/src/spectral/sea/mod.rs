//! The sea: spectra, spreading, encounter frequency, the frequency grid, the wave climate
//! (`docs/spectral-method.md` §4, §5, §8.1).
//!
//! 1. [`spectrum`]: Pierson–Moskowitz and JONSWAP (S11, S12), a sea state as Hs² times a
//!    spectral shape at Hs = 1, and each shape's energy bounds;
//! 2. [`spreading`]: cos_n and cos_2s spreading discretised on the heading step (S13–S15);
//! 3. [`encounter`]: the encounter frequency (S16);
//! 4. [`grid`]: the calculation's frequency grid and trapezoid weights, chosen from the sea
//!    states and the table frequencies (§4.4);
//! 5. [`climate`]: a wave climate — scatter classes, spectrum, spreading, main headings, speed —
//!    resolved into cells and distinct spectral shapes (§8, §12.2), with the IACS Rec. 34
//!    North Atlantic preset in [`iacs`] (§8.1).

pub mod climate;
pub mod encounter;
pub mod grid;
pub mod iacs;
pub mod spectrum;
pub mod spreading;
