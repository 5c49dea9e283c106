//! The sea: spectra, spreading, encounter frequency, the frequency grid, the wave climate
//! (§4, §5, §8.1).
