//! Closed-form RAOs from main particulars (docs/spectral-method.md §3): an estimate for
//! preliminary planning, not a seakeeping calculation. Heave and pitch of a box-like hull
//! after Jensen, Mansour & Olsen (2004) as complex transfer functions, a one-degree-of-freedom
//! roll excited by the wave slope, long-wave surge, sway and yaw averaged over length and
//! breadth. The ship is centred at R (amidships, on the centre line), phase origin R.
//!
//! ```text
//! c = cos β, s_β = sin β, k = ω²/g, ω_e = ω − kUc, α = ω_e/ω, σ_α = sign α, ā = max(|α|, 10⁻⁶)
//! B_e = C_B·B, u = kLc/2, u_B = kB·s_β/2, sinc u = sin u/u, P(u) = (sin u − u cos u)/u²
//! A   = 2·sin(k·B_e·ā²/2)·exp(−k·T·ā²)
//! exc = e^{−kT}·[(1 − kT) + i·σ_α·A²/(k·B_e·ā³)]                                   (S3)
//! dyn = (1 − 2kT·ā²) + i·σ_α·A²/(k·B_e·ā²)                                         (S4)
//! H3  = exc·sinc(u)/dyn                                                            (S5)
//! H5  = exc·i·(6/L)·P(u)/dyn                                                       (S6)
//! H4  = −i·k·s_β·e^{−kT/2}·sinc(u)·sinc(u_B)·ω_n²/(ω_n² − ω_e² + 2iζω_nω_e)         (S7)
//! H1  = −i·c·e^{−kT/2}·sinc(u)                                                     (S8)
//! H2  = −i·s_β·e^{−kT/2}·sinc(u)·sinc(u_B)                                         (S9)
//! H6  = −s_β·(6/L)·P(u)·e^{−kT/2}·sinc(u_B)                                        (S10)
//! T_n = roll_period_s, or 2.3·π·k_r/√(g·GM) with k_r = 0.39·B by default
//! ```
//!
//! The set tends to the raft RAO (S2) as ω → 0 and obeys the mirror rule exactly.

use std::f64::consts::{PI, TAU};
use std::fmt;

use nalgebra::Complex;

use crate::quantities::{FieldErrors, Gravity, InvalidQuantity, positive};
use crate::spectral::raos::rao::Rao;
use crate::spectral::sea::encounter::{heading_cos_sin, wave_number};

/// The shortest accepted ship length between perpendiculars, in m.
pub const MIN_LENGTH_M: f64 = 20.0;
/// The longest accepted ship length between perpendiculars, in m.
pub const MAX_LENGTH_M: f64 = 500.0;
/// The smallest accepted block coefficient.
pub const MIN_BLOCK_COEFFICIENT: f64 = 0.3;
/// The largest accepted block coefficient.
pub const MAX_BLOCK_COEFFICIENT: f64 = 1.0;
/// The shortest accepted natural roll period, in s.
pub const MIN_ROLL_PERIOD_S: f64 = 3.0;
/// The longest accepted natural roll period, in s.
pub const MAX_ROLL_PERIOD_S: f64 = 60.0;
/// The smallest accepted roll damping ratio.
pub const MIN_ROLL_DAMPING_RATIO: f64 = 0.02;
/// The largest accepted roll damping ratio.
pub const MAX_ROLL_DAMPING_RATIO: f64 = 0.5;
/// The default roll radius of gyration per unit breadth, k_r = 0.39·B.
pub const DEFAULT_ROLL_RADIUS_PER_BREADTH: f64 = 0.39;
/// Sanity limit of a breadth, draught, GM or radius of gyration, in m.
const MAX_SECTION_DIMENSION_M: f64 = 200.0;
/// The floor of |α| that keeps the damping terms finite at zero encounter frequency.
const MIN_FREQUENCY_RATIO: f64 = 1.0e-6;
/// Below this |u| the series of P(u) replaces the formula, which cancels catastrophically.
const SERIES_LIMIT: f64 = 0.1;

/// Where the natural roll period comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RollPeriodInput {
    /// Given (`ship.raos.roll_period_s`), in s.
    Given {
        /// T_n, in s (3 … 60).
        roll_period_s: f64,
    },
    /// From stability, `T_n = 2.3·π·k_r/√(g·GM)` (the DNV generator's formula, added roll
    /// inertia included).
    FromStability {
        /// GM (`ship.gm_m`), in m (> 0).
        gm_m: f64,
        /// k_r (`ship.roll_radius_of_gyration_m`), in m; `None`: 0.39·B.
        roll_radius_of_gyration_m: Option<f64>,
    },
}

/// The inputs of the closed form, as given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedFormParticulars {
    /// L, in m (20 … 500).
    pub length_pp_m: f64,
    /// B, in m.
    pub breadth_m: f64,
    /// T, in m (less than B).
    pub draught_m: f64,
    /// C_B (0.3 … 1.0).
    pub block_coefficient: f64,
    /// The natural roll period or what it follows from.
    pub roll_period: RollPeriodInput,
    /// ζ, the roll damping ratio (0.02 … 0.5), required: it governs beam-sea roll.
    pub roll_damping_ratio: f64,
}

/// An input of the closed form a rejection is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ClosedFormField {
    /// `ship.length_pp_m`.
    LengthPp,
    /// `ship.breadth_m`.
    Breadth,
    /// `ship.draught_m` (also where T ≥ B is reported).
    Draught,
    /// `ship.block_coefficient`.
    BlockCoefficient,
    /// `ship.raos.roll_period_s`.
    RollPeriod,
    /// `ship.gm_m` (also where a roll period outside 3 … 60 s computed from it is reported).
    Gm,
    /// `ship.roll_radius_of_gyration_m`.
    RollRadiusOfGyration,
    /// `ship.raos.roll_damping_ratio`.
    RollDampingRatio,
}

impl fmt::Display for ClosedFormField {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(match self {
            ClosedFormField::LengthPp => "length between perpendiculars",
            ClosedFormField::Breadth => "breadth",
            ClosedFormField::Draught => "draught",
            ClosedFormField::BlockCoefficient => "block coefficient",
            ClosedFormField::RollPeriod => "roll period",
            ClosedFormField::Gm => "GM",
            ClosedFormField::RollRadiusOfGyration => "roll radius of gyration",
            ClosedFormField::RollDampingRatio => "roll damping ratio",
        })
    }
}

/// Where the natural roll period used came from (`ship_raos`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RollPeriodOrigin {
    /// Given as `roll_period_s`.
    Given,
    /// Computed from GM and the roll radius of gyration given.
    FromGmAndRadius,
    /// Computed from GM and the default radius 0.39·B.
    FromGmAndDefaultRadius,
}

/// The closed-form RAOs of a validated set of particulars, to be evaluated at any speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedFormRaos {
    length_m: f64,
    breadth_m: f64,
    draught_m: f64,
    block_coefficient: f64,
    roll_period_s: f64,
    roll_period_origin: RollPeriodOrigin,
    roll_damping_ratio: f64,
    gravity: Gravity,
}

impl ClosedFormRaos {
    /// The closed form of `particulars` under `gravity`, every input checked together: L in
    /// 20 … 500 m, B, T positive with T < B, C_B in 0.3 … 1.0, T_n in 3 … 60 s (given or
    /// computed), GM and k_r positive, ζ in 0.02 … 0.5.
    pub fn new(
        particulars: &ClosedFormParticulars,
        gravity: Gravity,
    ) -> Result<Self, FieldErrors<ClosedFormField>> {
        let mut errors = FieldErrors::default();
        let length = errors.check(
            ClosedFormField::LengthPp,
            positive(particulars.length_pp_m, MIN_LENGTH_M, MAX_LENGTH_M),
        );
        let breadth = errors.check(ClosedFormField::Breadth, dimension(particulars.breadth_m));
        let draught = errors.check(ClosedFormField::Draught, dimension(particulars.draught_m));
        if let (Some(breadth), Some(draught)) = (breadth, draught)
            && draught >= breadth
        {
            errors.push(
                ClosedFormField::Draught,
                InvalidQuantity::new(format!("must be less than the breadth ({breadth} m)")),
            );
        }
        let block_coefficient = errors.check(
            ClosedFormField::BlockCoefficient,
            positive(
                particulars.block_coefficient,
                MIN_BLOCK_COEFFICIENT,
                MAX_BLOCK_COEFFICIENT,
            ),
        );
        let roll_period = roll_period(&mut errors, particulars.roll_period, breadth, gravity);
        let roll_damping_ratio = errors.check(
            ClosedFormField::RollDampingRatio,
            positive(
                particulars.roll_damping_ratio,
                MIN_ROLL_DAMPING_RATIO,
                MAX_ROLL_DAMPING_RATIO,
            ),
        );
        match (
            length,
            breadth,
            draught,
            block_coefficient,
            roll_period,
            roll_damping_ratio,
        ) {
            (
                Some(length_m),
                Some(breadth_m),
                Some(draught_m),
                Some(block_coefficient),
                Some((roll_period_s, roll_period_origin)),
                Some(roll_damping_ratio),
            ) => errors.or_value(|| Self {
                length_m,
                breadth_m,
                draught_m,
                block_coefficient,
                roll_period_s,
                roll_period_origin,
                roll_damping_ratio,
                gravity,
            }),
            _ => Err(errors),
        }
    }

    /// The natural roll period T_n used, in s.
    pub fn roll_period_s(&self) -> f64 {
        self.roll_period_s
    }

    /// Where T_n came from.
    pub fn roll_period_origin(&self) -> RollPeriodOrigin {
        self.roll_period_origin
    }

    /// The canonical RAO at R of a wave of frequency `omega_rad_s` (rad/s) travelling to
    /// `heading_deg` (deg), the ship at `speed_m_s` (m/s), by (S3)–(S10).
    pub fn rao(&self, omega_rad_s: f64, heading_deg: f64, speed_m_s: f64) -> Rao {
        let g = self.gravity.get();
        let k = wave_number(omega_rad_s, self.gravity);
        let (cos, sin) = heading_cos_sin(heading_deg);
        // α = ω_e/ω written without the division, so that ω = 0 gives its limit 1.
        let ratio = 1.0 - omega_rad_s * speed_m_s * cos / g;
        let encounter = omega_rad_s * ratio;
        let sign = if ratio >= 0.0 { 1.0 } else { -1.0 };
        let bounded_ratio = ratio.abs().max(MIN_FREQUENCY_RATIO);
        let draught = self.draught_m;
        let effective_breadth = self.block_coefficient * self.breadth_m;
        // With x = k·B_e·ā²/2, A² = 4·sin²x·e^{−2kTā²} and k·B_e·ā² = 2x, so A²/(k·B_e·ā²) =
        // 2·sin x·sinc x·e^{−2kTā²}: finite at k = 0, where A²/(k·B_e·ā²) is 0/0.
        let x = k * effective_breadth * bounded_ratio * bounded_ratio / 2.0;
        let decay = (-k * draught * bounded_ratio * bounded_ratio).exp();
        let damping = 2.0 * x.sin() * sinc(x) * decay * decay;
        let excitation =
            (-k * draught).exp() * Complex::new(1.0 - k * draught, sign * damping / bounded_ratio);
        let dynamic = Complex::new(
            1.0 - 2.0 * k * draught * bounded_ratio * bounded_ratio,
            sign * damping,
        );
        let u = k * self.length_m * cos / 2.0;
        let u_breadth = k * self.breadth_m * sin / 2.0;
        let along_length = sinc(u);
        let across_breadth = sinc(u_breadth);
        let pitch_lever = 6.0 / self.length_m * moment_shape(u);
        let half_draught_decay = (-k * draught / 2.0).exp();
        let natural = TAU / self.roll_period_s;
        let roll_response = natural * natural
            / Complex::new(
                natural * natural - encounter * encounter,
                2.0 * self.roll_damping_ratio * natural * encounter,
            );
        let i = Complex::i();
        Rao::new([
            -i * (cos * half_draught_decay * along_length),
            -i * (sin * half_draught_decay * along_length * across_breadth),
            excitation * along_length / dynamic,
            -i * (k * sin * half_draught_decay * along_length * across_breadth) * roll_response,
            excitation * i * pitch_lever / dynamic,
            Complex::new(
                -sin * pitch_lever * half_draught_decay * across_breadth,
                0.0,
            ),
        ])
    }
}

/// A breadth, draught, GM or radius of gyration: positive, within the sanity limit.
fn dimension(value_m: f64) -> Result<f64, InvalidQuantity> {
    positive(value_m, f64::MIN_POSITIVE, MAX_SECTION_DIMENSION_M)
}

/// T_n in 3 … 60 s, given or from GM and k_r, with its origin.
fn roll_period(
    errors: &mut FieldErrors<ClosedFormField>,
    input: RollPeriodInput,
    breadth_m: Option<f64>,
    gravity: Gravity,
) -> Option<(f64, RollPeriodOrigin)> {
    let in_range = |period: f64| positive(period, MIN_ROLL_PERIOD_S, MAX_ROLL_PERIOD_S);
    match input {
        RollPeriodInput::Given { roll_period_s } => errors
            .check(ClosedFormField::RollPeriod, in_range(roll_period_s))
            .map(|period| (period, RollPeriodOrigin::Given)),
        RollPeriodInput::FromStability {
            gm_m,
            roll_radius_of_gyration_m,
        } => {
            let gm = errors.check(ClosedFormField::Gm, dimension(gm_m));
            let (radius, origin) = match roll_radius_of_gyration_m {
                Some(radius) => (
                    errors.check(ClosedFormField::RollRadiusOfGyration, dimension(radius)),
                    RollPeriodOrigin::FromGmAndRadius,
                ),
                None => (
                    breadth_m.map(|breadth| DEFAULT_ROLL_RADIUS_PER_BREADTH * breadth),
                    RollPeriodOrigin::FromGmAndDefaultRadius,
                ),
            };
            let period = 2.3 * PI * radius? / (gravity.get() * gm?).sqrt();
            let computed = in_range(period).map_err(|problem| {
                InvalidQuantity::new(format!(
                    "gives a natural roll period of {period} s, which {}",
                    problem.message()
                ))
            });
            errors
                .check(ClosedFormField::Gm, computed)
                .map(|period| (period, origin))
        }
    }
}

/// sin u/u, 1 at 0.
fn sinc(u: f64) -> f64 {
    if u == 0.0 { 1.0 } else { u.sin() / u }
}

/// P(u) = (sin u − u cos u)/u², by its series u/3 − u³/30 + u⁵/840 − u⁷/45360 near 0.
fn moment_shape(u: f64) -> f64 {
    if u.abs() < SERIES_LIMIT {
        let u2 = u * u;
        u * (1.0 / 3.0 - u2 * (1.0 / 30.0 - u2 * (1.0 / 840.0 - u2 / 45360.0)))
    } else {
        (u.sin() - u * u.cos()) / (u * u)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::raos::rao::{Dof, raft};
    use approx::assert_abs_diff_eq;
    use proptest::prelude::*;

    fn particulars(roll_period: RollPeriodInput) -> ClosedFormParticulars {
        ClosedFormParticulars {
            length_pp_m: 100.0,
            breadth_m: 20.0,
            draught_m: 6.0,
            block_coefficient: 0.7,
            roll_period,
            roll_damping_ratio: 0.1,
        }
    }

    fn t13_ship() -> ClosedFormRaos {
        ClosedFormRaos::new(
            &particulars(RollPeriodInput::Given {
                roll_period_s: 12.0,
            }),
            Gravity::STANDARD,
        )
        .unwrap()
    }

    fn from_stability(
        gm_m: f64,
        roll_radius_of_gyration_m: Option<f64>,
    ) -> Result<ClosedFormRaos, FieldErrors<ClosedFormField>> {
        let roll_period = RollPeriodInput::FromStability {
            gm_m,
            roll_radius_of_gyration_m,
        };
        ClosedFormRaos::new(&particulars(roll_period), Gravity::STANDARD)
    }

    fn fields(errors: &FieldErrors<ClosedFormField>) -> Vec<ClosedFormField> {
        errors.iter().map(|(field, _)| *field).collect()
    }

    #[test]
    fn the_closed_form_test_vector_t13() {
        // T13: L 100, B 20, T 6, C_B 0.7, T_n 12 s, ζ 0.1, U 5 m/s, β 150°, ω 0.6, to one
        // unit of the last digit given (ω_e = 0.758904 is checked with the encounter
        // frequency itself).
        let rao = t13_ship().rao(0.6, 150.0, 5.0);
        let expected = [
            (Dof::Surge, 0.0, 0.488104, 1e-6),
            (Dof::Sway, 0.0, -0.280228, 1e-6),
            (Dof::Heave, 0.746270, -0.451041, 1e-6),
            (Dof::Roll, -0.00230069, 0.00873641, 1e-8),
            (Dof::Pitch, -0.0175244, -0.0289950, 1e-7),
            (Dof::Yaw, 0.0108878, 0.0, 1e-7),
        ];
        for (dof, re, im, digit) in expected {
            assert_abs_diff_eq!(rao[dof].re, re, epsilon = digit);
            assert_abs_diff_eq!(rao[dof].im, im, epsilon = digit);
        }
    }

    #[test]
    fn zero_frequency_is_the_raft_exactly() {
        // At ω = 0 the damping terms are 0/0 in (S3)–(S4) as written; their limit is 0, and
        // the whole set is the raft (S2) with k = 0: (−i cos β, −i sin β, 1, 0, 0, 0).
        let rao = t13_ship().rao(0.0, 150.0, 5.0);
        assert_eq!(rao, raft(0.0, 150.0, Gravity::STANDARD));
    }

    #[test]
    fn the_roll_period_follows_from_gm_and_the_radius_of_gyration() {
        // T_n = 2.3·π·k_r/√(g·GM): B = 20 → k_r = 0.39·20 = 7.8 m; GM = 1 m:
        // 2.3·π·7.8/√9.81 = 56.36017/3.132092 = 17.99442 s. k_r = 6 m: ×6/7.8 = 13.84186 s.
        let default_radius = from_stability(1.0, None).unwrap();
        assert_abs_diff_eq!(default_radius.roll_period_s(), 17.99442, epsilon = 1e-5);
        assert_eq!(
            default_radius.roll_period_origin(),
            RollPeriodOrigin::FromGmAndDefaultRadius
        );
        let given_radius = from_stability(1.0, Some(6.0)).unwrap();
        assert_abs_diff_eq!(given_radius.roll_period_s(), 13.84186, epsilon = 1e-5);
        assert_eq!(t13_ship().roll_period_origin(), RollPeriodOrigin::Given);
        // GM = 40 m gives 17.99442/√40 = 2.845 s, below 3 s: refused at GM.
        let errors = from_stability(40.0, None).unwrap_err();
        assert_eq!(fields(&errors), [ClosedFormField::Gm]);
        assert!(
            errors[0]
                .1
                .message()
                .starts_with("gives a natural roll period of 2.84")
        );
    }

    #[test]
    fn every_out_of_range_particular_is_reported() {
        // L 10 m (< 20), T = B, C_B 1.2, T_n 2 s, ζ 0.01: five errors, in input order.
        let errors = ClosedFormRaos::new(
            &ClosedFormParticulars {
                length_pp_m: 10.0,
                breadth_m: 20.0,
                draught_m: 20.0,
                block_coefficient: 1.2,
                roll_period: RollPeriodInput::Given { roll_period_s: 2.0 },
                roll_damping_ratio: 0.01,
            },
            Gravity::STANDARD,
        )
        .unwrap_err();
        assert_eq!(
            fields(&errors),
            [
                ClosedFormField::LengthPp,
                ClosedFormField::Draught,
                ClosedFormField::BlockCoefficient,
                ClosedFormField::RollPeriod,
                ClosedFormField::RollDampingRatio,
            ]
        );
        assert_eq!(
            errors[1].1.message(),
            "must be less than the breadth (20 m)"
        );
        // Non-finite and negative inputs, including a negative radius of gyration.
        let errors = ClosedFormRaos::new(
            &ClosedFormParticulars {
                length_pp_m: f64::NAN,
                breadth_m: -1.0,
                draught_m: f64::INFINITY,
                block_coefficient: 0.7,
                roll_period: RollPeriodInput::FromStability {
                    gm_m: 0.0,
                    roll_radius_of_gyration_m: Some(-2.0),
                },
                roll_damping_ratio: 0.5,
            },
            Gravity::STANDARD,
        )
        .unwrap_err();
        assert_eq!(
            fields(&errors),
            [
                ClosedFormField::LengthPp,
                ClosedFormField::Breadth,
                ClosedFormField::Draught,
                ClosedFormField::Gm,
                ClosedFormField::RollRadiusOfGyration,
            ]
        );
        // The range ends themselves are accepted.
        let ends = ClosedFormParticulars {
            length_pp_m: 500.0,
            block_coefficient: 0.3,
            roll_period: RollPeriodInput::Given {
                roll_period_s: 60.0,
            },
            roll_damping_ratio: 0.02,
            ..particulars(RollPeriodInput::Given { roll_period_s: 3.0 })
        };
        assert!(ClosedFormRaos::new(&ends, Gravity::STANDARD).is_ok());
    }

    #[test]
    fn the_moment_shape_series_meets_the_formula() {
        // P(u) → u/3: at u = 0.1 the series and the formula agree to rounding of the formula
        // (its cancellation costs ~3 digits there), and P(0.5) = (sin 0.5 − 0.5 cos 0.5)/0.25
        // = (0.4794255 − 0.4387913)/0.25 = 0.1625370.
        let formula = |u: f64| (u.sin() - u * u.cos()) / (u * u);
        assert_abs_diff_eq!(moment_shape(0.0999999), formula(0.0999999), epsilon = 1e-13);
        assert_abs_diff_eq!(moment_shape(0.5), 0.1625370, epsilon = 1e-7);
        assert_eq!(moment_shape(0.0), 0.0);
        assert_abs_diff_eq!(moment_shape(1e-8), 1e-8 / 3.0, epsilon = 1e-22);
    }

    fn arbitrary_ship() -> impl Strategy<Value = ClosedFormRaos> {
        (
            20.0..500.0f64,
            5.0..80.0f64,
            0.05..0.95f64,
            0.3..1.0f64,
            3.0..60.0f64,
            0.02..0.5f64,
        )
            .prop_map(|(length, breadth, draught_ratio, block, period, damping)| {
                ClosedFormRaos::new(
                    &ClosedFormParticulars {
                        length_pp_m: length,
                        breadth_m: breadth,
                        draught_m: draught_ratio * breadth,
                        block_coefficient: block,
                        roll_period: RollPeriodInput::Given {
                            roll_period_s: period,
                        },
                        roll_damping_ratio: damping,
                    },
                    Gravity::STANDARD,
                )
                .unwrap()
            })
    }

    proptest! {
        #[test]
        fn long_waves_give_the_raft(
            ship in arbitrary_ship(),
            heading in 0.0..360.0f64,
            speed in 0.0..20.0f64,
        ) {
            // T13b: ω = 10⁻³, within 2·10⁻⁴ of (S2) in every component.
            let rao = ship.rao(1e-3, heading, speed);
            let expected = raft(1e-3, heading, Gravity::STANDARD);
            for dof in Dof::ALL {
                prop_assert!((rao[dof] - expected[dof]).norm() <= 2e-4, "{:?}", dof);
            }
        }

        #[test]
        fn the_closed_form_obeys_the_mirror_rule(
            ship in arbitrary_ship(),
            omega in 0.05..3.0f64,
            heading in 0.0..360.0f64,
            speed in 0.0..15.0f64,
        ) {
            // T13b: H_j(360° − β) = σ_j·H_j(β); 360° − β is rounded in floating point, so
            // to 10⁻¹⁰ relative.
            let rao = ship.rao(omega, heading, speed);
            let mirrored = ship.rao(omega, 360.0 - heading, speed).mirrored();
            for dof in Dof::ALL {
                let error = (rao[dof] - mirrored[dof]).norm();
                prop_assert!(error <= 1e-10 * rao[dof].norm().max(1e-3), "{:?}: {} vs {}", dof, rao[dof], mirrored[dof]);
            }
        }
    }
}
