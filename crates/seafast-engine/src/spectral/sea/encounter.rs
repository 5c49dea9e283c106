//! Deep-water waves as a ship moving at speed U meets them (`docs/spectral-method.md` §2.1,
//! §5): the wave number, the heading's direction cosines and the encounter frequency:
//!
//! ```text
//! ω_e(ω, β) = ω − ω²·U·cos β / g                                                  (S16)
//! ```
//!
//! Signed: in following and quartering seas (cos β > 0) it rises to `g/(4U cos β)` at
//! `ω = g/(2U cos β)`, is 0 at `ω = g/(U cos β)` and negative beyond (the ship overtakes the
//! waves). Every moment is integrated over wave frequency with `|ω_e|ⁿ` weights, so the
//! encounter spectrum (singular at the fold) is never formed and no roots are sought.

use crate::quantities::Gravity;

/// Metres per second in one knot (1 852 m per hour).
pub const METRES_PER_SECOND_PER_KNOT: f64 = 1852.0 / 3600.0;

/// A speed in knots as m/s.
pub fn knots_to_metres_per_second(speed_knots: f64) -> f64 {
    speed_knots * METRES_PER_SECOND_PER_KNOT
}

/// The deep-water wave number `k = ω²/g`, in rad/m.
pub fn wave_number(omega_rad_s: f64, gravity: Gravity) -> f64 {
    omega_rad_s * omega_rad_s / gravity.get()
}

/// The encounter frequency `ω_e = ω − k·U·cos β` (S16), in rad/s, of a wave of frequency
/// `omega_rad_s` travelling to `heading_deg` seen from a ship at `speed_m_s` (m/s).
pub fn encounter_frequency(
    omega_rad_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    gravity: Gravity,
) -> f64 {
    let (cos, _) = heading_cos_sin(heading_deg);
    omega_rad_s - wave_number(omega_rad_s, gravity) * speed_m_s * cos
}

/// `(cos β, sin β)` of a heading in degrees, exact at the multiples of 90° (so that the raft
/// surge of beam seas is 0, not 6·10⁻¹⁷) and odd in sin between β and 360° − β (the angle is
/// reduced to (−180°, 180°] first), which the mirror rule relies on.
pub fn heading_cos_sin(heading_deg: f64) -> (f64, f64) {
    let mut reduced = heading_deg.rem_euclid(360.0);
    if reduced >= 360.0 {
        reduced = 0.0;
    }
    match reduced {
        0.0 => (1.0, 0.0),
        90.0 => (0.0, 1.0),
        180.0 => (-1.0, 0.0),
        270.0 => (0.0, -1.0),
        _ => {
            let signed = if reduced > 180.0 {
                reduced - 360.0
            } else {
                reduced
            };
            let (sin, cos) = signed.to_radians().sin_cos();
            (cos, sin)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::sea::spectrum::{SeaState, Spectrum, WavePeriod};
    use approx::{assert_abs_diff_eq, assert_relative_eq};

    const G: Gravity = Gravity::STANDARD;

    #[test]
    fn t12_head_seas_raise_the_frequency() {
        // T12: U = 10 m/s, head seas, ω = 0.5: ω_e = 0.5 + 0.25·10/9.81 = 0.754842.
        assert_abs_diff_eq!(
            encounter_frequency(0.5, 180.0, 10.0, G),
            0.754842,
            epsilon = 1e-6
        );
        // At rest, the encounter frequency is the wave frequency.
        assert_eq!(encounter_frequency(0.7, 180.0, 0.0, G), 0.7);
        // Beam seas: cos 90° ≈ 6·10⁻¹⁷, so ω_e = ω to rounding.
        assert_relative_eq!(
            encounter_frequency(0.7, 90.0, 10.0, G),
            0.7,
            max_relative = 1e-15
        );
    }

    #[test]
    fn t12_following_seas_fold_and_change_sign() {
        // T12: following, U = 10: the maximum g/(4U) = 0.24525 at ω = g/(2U) = 0.4905,
        // zero at g/U = 0.981, negative beyond.
        let following = |omega: f64| encounter_frequency(omega, 0.0, 10.0, G);
        assert_abs_diff_eq!(following(0.4905), 0.24525, epsilon = 1e-12);
        assert!(following(0.4905 - 1e-3) < 0.24525 && following(0.4905 + 1e-3) < 0.24525);
        assert_abs_diff_eq!(following(0.981), 0.0, epsilon = 1e-15);
        assert!(following(1.2) < 0.0);
        // |ω_e| = g/(8U) = 0.122625 at three wave frequencies: 0.143664, 0.837336 (ω_e > 0,
        // roots of ω − ω²/0.981 = 0.122625) and 1.091237 (ω_e < 0).
        for omega in [0.143664, 0.837336, 1.091237] {
            assert_abs_diff_eq!(following(omega).abs(), 0.122625, epsilon = 5e-6);
        }
        assert!(following(1.091237) < 0.0);
    }

    #[test]
    fn t12_a_flat_unit_rao_gives_m0_independent_of_speed() {
        // T12: with H = 1 the zeroth moment Σ w·|ω_e|⁰·|H|²·S(ω) over wave frequency does not
        // see ω_e, whatever U: PM Hs 4, Tz 8 on a trapezoid grid of step 10⁻³ on [0.1, 5]
        // gives Hs²/16 = 1 m² less the band's tails, the same at 0, 10 and 20 m/s.
        let sea = SeaState::new(
            &Spectrum::pierson_moskowitz(),
            4.0,
            WavePeriod::ZeroUpcrossing(8.0),
        )
        .unwrap();
        let m0_at = |speed: f64| -> f64 {
            (0..=4900)
                .map(|i| {
                    let omega = 0.1 + i as f64 * 1e-3;
                    let weight = if i == 0 || i == 4900 { 0.5e-3 } else { 1e-3 };
                    let encounter = encounter_frequency(omega, 30.0, speed, G);
                    weight * encounter.abs().powi(0) * sea.density(omega)
                })
                .sum()
        };
        let at_rest = m0_at(0.0);
        let band = 1.0 - sea.shape().energy_fraction_outside(0.1, 5.0);
        assert_relative_eq!(at_rest, band, max_relative = 1e-6);
        assert_eq!(m0_at(10.0), at_rest);
        assert_eq!(m0_at(20.0), at_rest);
    }

    #[test]
    fn knots_convert_to_metres_per_second() {
        // 5 kn = 5·1852/3600 = 2.572222 m/s.
        assert_abs_diff_eq!(knots_to_metres_per_second(5.0), 2.572222, epsilon = 1e-6);
    }

    #[test]
    fn headings_give_exact_cosines_at_the_cardinal_points() {
        assert_eq!(heading_cos_sin(90.0), (0.0, 1.0));
        assert_eq!(heading_cos_sin(-90.0), (0.0, -1.0));
        assert_eq!(heading_cos_sin(540.0), (-1.0, 0.0));
        assert_eq!(heading_cos_sin(360.0), (1.0, 0.0));
        let (cos, sin) = heading_cos_sin(330.0);
        assert_abs_diff_eq!(cos, 3f64.sqrt() / 2.0, epsilon = 1e-15);
        assert_abs_diff_eq!(sin, -0.5, epsilon = 1e-15);
        let (cos, sin) = heading_cos_sin(f64::NAN);
        assert!(cos.is_nan() && sin.is_nan());
    }

    #[test]
    fn t13_bow_quartering_encounter() {
        // T13: β = 150°, ω = 0.6, U = 5 m/s: ω_e = 0.6 + 0.36·5·cos 30°/9.81 = 0.758904.
        assert_abs_diff_eq!(
            encounter_frequency(0.6, 150.0, 5.0, G),
            0.758904,
            epsilon = 5e-7
        );
    }
}
