//! A regular wave met by a ship (`docs/spectral-method.md` §10.3, §12.3): the amplitude and
//! phase of any response, for `POST /v1/accelerations`.
//!
//! A response Y with RAO `H_Y` (S20) oscillates as `Re{a·H_Y·e^{iω_e t}}`: amplitude `a·|H_Y|`
//! and phase `arg H_Y`, its lead over the wave crest passing the motion reference point R.

use std::f64::consts::PI;
use std::fmt;

use nalgebra::Complex;

use crate::quantities::Gravity;
use crate::spectral::raos::rao::{Rao, ShipRaos};
use crate::spectral::sea::encounter::encounter_frequency;
use crate::spectral::statistics::moments::ResponseCoefficients;

/// The steepest regular wave accepted, 2a/λ: steeper waves break.
pub const MAX_STEEPNESS: f64 = 1.0 / 7.0;

/// A regular wave steeper than [`MAX_STEEPNESS`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TooSteep {
    /// Its steepness 2a/λ.
    pub steepness: f64,
}

impl fmt::Display for TooSteep {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            formatter,
            "the wave's steepness 2a/λ is {:.4}, steeper than 1/7 (0.1429): it would break",
            self.steepness
        )
    }
}

impl std::error::Error for TooSteep {}

/// A regular deep-water wave and the ship's speed through it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegularWave {
    amplitude_m: f64,
    frequency_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    gravity: Gravity,
}

impl RegularWave {
    /// A wave of amplitude `amplitude_m` (m) and period `period_s` (s, of the wave, not of
    /// encounter) travelling to `heading_deg`, met at `speed_m_s` (m/s); refused when steeper
    /// than 1/7. Amplitude and period are positive and finite (the API checks their ranges).
    pub fn new(
        amplitude_m: f64,
        period_s: f64,
        heading_deg: f64,
        speed_m_s: f64,
        gravity: Gravity,
    ) -> Result<Self, TooSteep> {
        let wave = Self {
            amplitude_m,
            frequency_rad_s: 2.0 * PI / period_s,
            heading_deg,
            speed_m_s,
            gravity,
        };
        let steepness = wave.steepness();
        if steepness > MAX_STEEPNESS {
            return Err(TooSteep { steepness });
        }
        Ok(wave)
    }

    /// a, in m.
    pub fn amplitude_m(&self) -> f64 {
        self.amplitude_m
    }

    /// The wave period 2π/ω, in s.
    pub fn period_s(&self) -> f64 {
        2.0 * PI / self.frequency_rad_s
    }

    /// β, the direction the wave travels to, in degrees.
    pub fn heading_deg(&self) -> f64 {
        self.heading_deg
    }

    /// ω, in rad/s.
    pub fn frequency_rad_s(&self) -> f64 {
        self.frequency_rad_s
    }

    /// λ = 2πg/ω², in m.
    pub fn wavelength_m(&self) -> f64 {
        2.0 * PI * self.gravity.get() / (self.frequency_rad_s * self.frequency_rad_s)
    }

    /// 2a/λ.
    pub fn steepness(&self) -> f64 {
        2.0 * self.amplitude_m / self.wavelength_m()
    }

    /// ω_e (S16), signed, in rad/s.
    pub fn encounter_frequency_rad_s(&self) -> f64 {
        encounter_frequency(
            self.frequency_rad_s,
            self.heading_deg,
            self.speed_m_s,
            self.gravity,
        )
    }

    /// 2π/|ω_e|, in s; `None` when the ship rides the wave (|ω_e| within rounding of 0:
    /// below 10⁻¹² ω).
    pub fn encounter_period_s(&self) -> Option<f64> {
        let encounter = self.encounter_frequency_rad_s().abs();
        (encounter > 1e-12 * self.frequency_rad_s).then(|| 2.0 * PI / encounter)
    }

    /// The ship's RAOs at this wave.
    pub fn raos(&self, raos: &ShipRaos) -> Rao {
        raos.rao(self.frequency_rad_s, self.heading_deg, self.speed_m_s)
    }

    /// The complex amplitude `a·H_Y` of `response` given the ship's RAOs `raos` at this wave:
    /// its modulus is the amplitude (the response's unit), its argument the lead over the crest
    /// at R.
    pub fn response(&self, raos: &Rao, response: &ResponseCoefficients) -> Complex<f64> {
        response.rao(raos, self.encounter_frequency_rad_s()) * self.amplitude_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipVector;
    use crate::spectral::raos::rao::Dof;
    use crate::spectral::response::point::specific_force;

    #[test]
    fn a_rolling_ship_feels_gravity_and_the_lever_half_a_cycle_from_the_roll() {
        // §14 T18's field: a = 1 m, pure roll H4 = 0.1 rad/m, T = 4π s (ω = 0.5), U = 0, a point
        // 10 m above R: f_y = −a·(g + ω²·ρ_z)·H4 = −(9.81 + 2.5)·0.1 = −1.231 m/s², amplitude
        // 1.231 and phase 180° (the roll leads the crest by 0°); f_x = f_z = 0 on the centre
        // line. The wave is 2π·9.81/0.25 = 246.55 m long, steepness 2/246.55 = 0.008112.
        let wave = RegularWave::new(1.0, 4.0 * PI, 90.0, 0.0, Gravity::STANDARD).unwrap();
        approx::assert_relative_eq!(wave.wavelength_m(), 246.5522, max_relative = 1e-6);
        approx::assert_relative_eq!(wave.steepness(), 0.0081118, max_relative = 1e-4);
        approx::assert_relative_eq!(
            wave.encounter_period_s().unwrap(),
            4.0 * PI,
            max_relative = 1e-12
        );
        let mut raos = Rao::ZERO;
        raos[Dof::Roll] = Complex::new(0.1, 0.0);
        let [x, y, z] = specific_force(ShipVector::new(0.0, 0.0, 10.0), Gravity::STANDARD)
            .map(|component| wave.response(&raos, &component));
        approx::assert_abs_diff_eq!(y.norm(), 1.231, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(y.arg().to_degrees().abs(), 180.0, epsilon = 1e-9);
        assert_eq!([x.norm(), z.norm()], [0.0, 0.0]);
    }

    #[test]
    fn a_breaking_wave_is_refused_and_a_ship_riding_a_wave_has_no_encounter_period() {
        // T = 5 s: λ = 9.81·25/(2π) = 39.03 m; a = 3 m gives 2a/λ = 0.1537 > 1/7.
        let steep = RegularWave::new(3.0, 5.0, 0.0, 0.0, Gravity::STANDARD).unwrap_err();
        approx::assert_relative_eq!(steep.steepness, 6.0 / 39.0319, max_relative = 1e-4);
        // Following seas at the wave's phase speed c = g/ω: ω_e = ω − ω²·(g/ω)/g = 0.
        let omega = 2.0 * PI / 10.0;
        let riding = RegularWave::new(1.0, 10.0, 0.0, 9.81 / omega, Gravity::STANDARD).unwrap();
        assert_eq!(riding.encounter_period_s(), None);
    }
}
