//! Directional spreading and its discretisation on the heading step
//! (`docs/spectral-method.md` §4.2, §4.3).
//!
//! ```text
//! S(ω, β) = S(ω)·D(β − β̄),  ∫D = 1
//! cos_n  (S13): D(θ) = Γ(1 + n/2)/(√π·Γ(½ + n/2))·cosⁿθ,        |θ| ≤ 90°
//! cos_2s (S14): D(θ) = Γ(s + 1)/(2√π·Γ(s + ½))·cos^{2s}(θ/2),   |θ| ≤ 180°
//! offsets θ_j = jΔ (|θ_j| ≤ 90°, or −180° < θ_j ≤ 180°),  w_j = D(θ_j)/Σ_l D(θ_l)   (S15)
//! ```
//!
//! The weights renormalise the discrete sum, not the integral, so m0 is kept exactly; the
//! Gamma-function constants cancel in them and are not computed. Offsets where D is exactly 0
//! (θ = ±90° for cos_n, 180° for cos_2s) are left out.
//!
//! The calculation's absolute headings are the multiples of Δ in [0°, 360°), numbered
//! 0, 1, …, 360°/Δ − 1; a main heading of index k spreads onto the indices k + j (mod 360°/Δ).

use std::fmt;

/// Smallest accepted cos_n exponent n.
pub const MIN_COS_N_EXPONENT: f64 = 1.0;
/// Largest accepted cos_n exponent n.
pub const MAX_COS_N_EXPONENT: f64 = 50.0;
/// Smallest accepted cos_2s exponent s.
pub const MIN_COS_2S_EXPONENT: f64 = 1.0;
/// Largest accepted cos_2s exponent s.
pub const MAX_COS_2S_EXPONENT: f64 = 100.0;
/// Smallest accepted spreading step Δ, in degrees.
pub const MIN_SPREADING_STEP_DEG: f64 = 1.0;
/// Largest accepted spreading step Δ, in degrees.
pub const MAX_SPREADING_STEP_DEG: f64 = 30.0;

/// How close a multiple of Δ must come to an angle to be that angle, in degrees: far below
/// any step and far above the rounding of a product of two short decimals.
pub(crate) const ANGLE_TOLERANCE_DEG: f64 = 1.0e-9;

/// A validated spreading function (§4.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpreadingFunction(Kind);

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    None,
    CosN(f64),
    Cos2s(f64),
}

impl SpreadingFunction {
    /// Long-crested seas: all energy at the main heading.
    pub const fn none() -> Self {
        SpreadingFunction(Kind::None)
    }

    /// `cos²θ` on the half circle: cos_n with n = 2, the "cos²" of IACS and Lloyd's Register.
    pub const fn cos_squared() -> Self {
        SpreadingFunction(Kind::CosN(2.0))
    }

    /// `cosⁿθ` on the half circle (S13), n in [1, 50] (need not be an integer).
    pub fn cos_n(n: f64) -> Result<Self, SpreadingError> {
        check_exponent(n, MIN_COS_N_EXPONENT, MAX_COS_N_EXPONENT).map(|n| Self(Kind::CosN(n)))
    }

    /// `cos^{2s}(θ/2)` on the full circle (S14), s in [1, 100] (need not be an integer).
    pub fn cos_2s(s: f64) -> Result<Self, SpreadingError> {
        check_exponent(s, MIN_COS_2S_EXPONENT, MAX_COS_2S_EXPONENT).map(|s| Self(Kind::Cos2s(s)))
    }

    /// Its name on the wire (`none`, `cos_n`, `cos_2s`).
    pub const fn name(&self) -> &'static str {
        match self.0 {
            Kind::None => "none",
            Kind::CosN(_) => "cos_n",
            Kind::Cos2s(_) => "cos_2s",
        }
    }

    /// n of cos_n or s of cos_2s; `None` for long-crested seas.
    pub fn exponent(&self) -> Option<f64> {
        match self.0 {
            Kind::None => None,
            Kind::CosN(exponent) | Kind::Cos2s(exponent) => Some(exponent),
        }
    }

    /// D(θ) without its normalising constant, for an offset in degrees within the support;
    /// long-crested: 1 at θ = 0.
    fn relative_density(&self, offset_deg: f64) -> f64 {
        match self.0 {
            Kind::None => 1.0,
            Kind::CosN(n) => offset_deg.to_radians().cos().max(0.0).powf(n),
            Kind::Cos2s(s) => (offset_deg.to_radians() / 2.0).cos().max(0.0).powf(2.0 * s),
        }
    }

    /// The largest |j| of the offsets jΔ where D is positive.
    fn largest_offset_step(&self, step_deg: f64) -> i32 {
        let half_width_deg = match self.0 {
            Kind::None => return 0,
            Kind::CosN(_) => 90.0,
            Kind::Cos2s(_) => 180.0,
        };
        // Both steps and half-widths are at most a few hundred, so the cast is exact.
        let steps = ((half_width_deg + ANGLE_TOLERANCE_DEG) / step_deg).floor() as i32;
        // D vanishes at the edge itself (cos 90° = 0).
        if (steps as f64 * step_deg - half_width_deg).abs() <= ANGLE_TOLERANCE_DEG {
            steps - 1
        } else {
            steps
        }
    }
}

fn check_exponent(value: f64, minimum: f64, maximum: f64) -> Result<f64, SpreadingError> {
    if value.is_finite() && (minimum..=maximum).contains(&value) {
        Ok(value)
    } else {
        Err(SpreadingError::Exponent {
            value,
            minimum,
            maximum,
        })
    }
}

/// Why a spreading was rejected, naming the input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpreadingError {
    /// `n` of cos_n or `s` of cos_2s is not a finite number within its range.
    Exponent {
        /// The value given.
        value: f64,
        /// The smallest accepted value.
        minimum: f64,
        /// The largest accepted value.
        maximum: f64,
    },
    /// `spreading_step_deg` is not a finite number in [1, 30] dividing 360.
    Step {
        /// The value given, in degrees.
        value: f64,
    },
}

impl fmt::Display for SpreadingError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            SpreadingError::Exponent {
                value,
                minimum,
                maximum,
            } => write!(
                formatter,
                "the spreading exponent must be a number between {minimum} and {maximum} \
                 (got {value})"
            ),
            SpreadingError::Step { value } => write!(
                formatter,
                "the spreading step must be between {MIN_SPREADING_STEP_DEG} and \
                 {MAX_SPREADING_STEP_DEG} degrees and divide 360 (got {value})"
            ),
        }
    }
}

impl std::error::Error for SpreadingError {}

/// The number of headings 360°/Δ of a valid step Δ (degrees), else `None`.
fn heading_count(step_deg: f64) -> Option<usize> {
    if !(step_deg.is_finite()
        && (MIN_SPREADING_STEP_DEG..=MAX_SPREADING_STEP_DEG).contains(&step_deg))
    {
        return None;
    }
    let count = (360.0 / step_deg).round();
    ((count * step_deg - 360.0).abs() <= ANGLE_TOLERANCE_DEG).then_some(count as usize)
}

/// A spreading function discretised on the heading step Δ (S15): the offsets jΔ with their
/// renormalised weights.
#[derive(Debug, Clone, PartialEq)]
pub struct Spreading {
    function: SpreadingFunction,
    step_deg: f64,
    heading_count: usize,
    offset_steps: Vec<i32>,
    weights: Vec<f64>,
}

impl Spreading {
    /// `function` on the step `step_deg` (degrees, 1 … 30, dividing 360).
    pub fn new(function: SpreadingFunction, step_deg: f64) -> Result<Self, SpreadingError> {
        let heading_count =
            heading_count(step_deg).ok_or(SpreadingError::Step { value: step_deg })?;
        let largest = function.largest_offset_step(step_deg);
        let offset_steps: Vec<i32> = (-largest..=largest).collect();
        let densities: Vec<f64> = offset_steps
            .iter()
            .map(|&j| function.relative_density(j as f64 * step_deg))
            .collect();
        // The offset 0 has density 1, so the sum is at least 1.
        let total: f64 = densities.iter().sum();
        Ok(Self {
            function,
            step_deg,
            heading_count,
            offset_steps,
            weights: densities.iter().map(|density| density / total).collect(),
        })
    }

    /// The spreading function.
    pub fn function(&self) -> SpreadingFunction {
        self.function
    }

    /// Δ, in degrees.
    pub fn step_deg(&self) -> f64 {
        self.step_deg
    }

    /// The number of absolute headings, 360°/Δ.
    pub fn heading_count(&self) -> usize {
        self.heading_count
    }

    /// The absolute heading of `index` (0 … 360°/Δ − 1), in degrees.
    pub fn heading_deg(&self, index: usize) -> f64 {
        index as f64 * self.step_deg
    }

    /// The offsets θ_j as multiples j of Δ, ascending and symmetric about 0.
    pub fn offset_steps(&self) -> &[i32] {
        &self.offset_steps
    }

    /// The weights w_j of the offsets, in their order; they sum to 1.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The absolute heading indices and weights of the spread sea around the main heading
    /// of index `main_heading_index`.
    pub fn spread(&self, main_heading_index: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let count = self.heading_count as i64;
        self.offset_steps
            .iter()
            .zip(&self.weights)
            .map(move |(&offset, &weight)| {
                let index = (main_heading_index as i64 + offset as i64).rem_euclid(count);
                (index as usize, weight)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{assert_abs_diff_eq, assert_relative_eq};
    use std::f64::consts::PI;

    /// Γ(z) for z > 0 by the Lanczos approximation (g = 7, nine coefficients; relative error
    /// about 10⁻¹⁵), here only to check the normalising constants of (S13) and (S14).
    fn gamma(z: f64) -> f64 {
        const COEFFICIENTS: [f64; 9] = [
            0.999_999_999_999_809_9,
            676.520_368_121_885_1,
            -1_259.139_216_722_402_8,
            771.323_428_777_653_1,
            -176.615_029_162_140_6,
            12.507_343_278_686_905,
            -0.138_571_095_265_720_12,
            9.984_369_578_019_572e-6,
            1.505_632_735_149_311_6e-7,
        ];
        if z < 0.5 {
            return PI / ((PI * z).sin() * gamma(1.0 - z));
        }
        let z = z - 1.0;
        let t = z + 7.5;
        let series = COEFFICIENTS[1..]
            .iter()
            .enumerate()
            .fold(COEFFICIENTS[0], |sum, (i, c)| {
                sum + c / (z + i as f64 + 1.0)
            });
        (2.0 * PI).sqrt() * t.powf(z + 0.5) * (-t).exp() * series
    }

    fn cos_n_constant(n: f64) -> f64 {
        gamma(1.0 + n / 2.0) / (PI.sqrt() * gamma(0.5 + n / 2.0))
    }

    fn cos_2s_constant(s: f64) -> f64 {
        gamma(s + 1.0) / (2.0 * PI.sqrt() * gamma(s + 0.5))
    }

    /// ∫ constant·D(θ) dθ over [−half, half] degrees, θ in radians, by Simpson (20 000 intervals).
    fn integral(function: SpreadingFunction, constant: f64, half_width_deg: f64) -> f64 {
        let intervals = 20_000;
        let step = 2.0 * half_width_deg / intervals as f64;
        let sum: f64 = (0..=intervals)
            .map(|i| {
                let weight = match i {
                    0 => 1.0,
                    i if i == intervals => 1.0,
                    i if i % 2 == 1 => 4.0,
                    _ => 2.0,
                };
                weight * function.relative_density(-half_width_deg + i as f64 * step)
            })
            .sum();
        constant * sum * step.to_radians() / 3.0
    }

    #[test]
    fn the_lanczos_gamma_is_right_at_half_integers() {
        // Γ(½) = √π, Γ(3/2) = √π/2, Γ(5) = 24: so the constants below test the spreading.
        assert_relative_eq!(gamma(0.5), PI.sqrt(), max_relative = 1e-13);
        assert_relative_eq!(gamma(1.5), PI.sqrt() / 2.0, max_relative = 1e-13);
        assert_relative_eq!(gamma(5.0), 24.0, max_relative = 1e-13);
    }

    #[test]
    fn t4_normalising_constants_and_unit_integrals() {
        // T4: cos_n n = 2 → 2/π = 0.636620, n = 4 → 8/(3π) = 0.848826; cos_2s s = 1 → 1/π.
        assert_abs_diff_eq!(cos_n_constant(4.0), 0.848826, epsilon = 1e-6);
        assert_relative_eq!(cos_n_constant(2.0), 2.0 / PI, max_relative = 1e-13);
        assert_relative_eq!(cos_2s_constant(1.0), 1.0 / PI, max_relative = 1e-13);
        // Each ∫D = 1 (10⁻⁶), over the half circle (cos_n) or the full circle (cos_2s).
        for n in [1.0, 2.0, 3.5, 4.0, 10.0, 50.0] {
            let function = SpreadingFunction::cos_n(n).unwrap();
            assert_abs_diff_eq!(
                integral(function, cos_n_constant(n), 90.0),
                1.0,
                epsilon = 1e-6
            );
        }
        for s in [1.0, 2.5, 15.0, 100.0] {
            let function = SpreadingFunction::cos_2s(s).unwrap();
            assert_abs_diff_eq!(
                integral(function, cos_2s_constant(s), 180.0),
                1.0,
                epsilon = 1e-6
            );
        }
    }

    #[test]
    fn t4_discrete_cos_squared_at_ten_degrees() {
        // T4: Σ_{j=−9}^{9} cos²(10j°) = 1 + 2·4 + 0 = 9 (cos² + sin² pairs 10°/80° … 40°/50°),
        // so Σw = 1 and the weight at offset 0 is 1/9; ±90° carry no weight and are left out.
        let spreading = Spreading::new(SpreadingFunction::cos_n(2.0).unwrap(), 10.0).unwrap();
        assert_eq!(spreading.offset_steps(), (-8..=8).collect::<Vec<_>>());
        assert_abs_diff_eq!(
            spreading.weights().iter().sum::<f64>(),
            1.0,
            epsilon = 1e-15
        );
        assert_abs_diff_eq!(spreading.weights()[8], 1.0 / 9.0, epsilon = 1e-15);
        // cos²(10°)/9 at ±10°, symmetric.
        assert_abs_diff_eq!(
            spreading.weights()[9],
            10f64.to_radians().cos().powi(2) / 9.0,
            epsilon = 1e-15
        );
        assert_eq!(spreading.weights()[7], spreading.weights()[9]);
        assert_eq!(spreading.heading_count(), 36);
    }

    #[test]
    fn cos_2s_spans_the_full_circle_without_its_zero_at_180() {
        // Δ = 30°: offsets −150 … 150 (180° has cos(90°) = 0); Δ = 24°: 360/24 = 15 headings,
        // 180/24 = 7.5 → offsets −168 … 168, all fifteen headings once.
        let function = SpreadingFunction::cos_2s(1.0).unwrap();
        let spreading = Spreading::new(function, 30.0).unwrap();
        assert_eq!(spreading.offset_steps(), (-5..=5).collect::<Vec<_>>());
        let spreading = Spreading::new(function, 24.0).unwrap();
        assert_eq!(spreading.offset_steps(), (-7..=7).collect::<Vec<_>>());
        let mut indices: Vec<usize> = spreading.spread(0).map(|(index, _)| index).collect();
        indices.sort_unstable();
        assert_eq!(indices, (0..15).collect::<Vec<_>>());
        // cos_2s with s = 1 is not cos_n with n = 2: weight ∝ cos²(θ/2) = (1 + cos θ)/2.
        let half = Spreading::new(SpreadingFunction::cos_n(2.0).unwrap(), 30.0).unwrap();
        assert_ne!(
            half.weights().len(),
            Spreading::new(function, 30.0).unwrap().weights().len()
        );
    }

    #[test]
    fn long_crested_seas_have_one_offset_and_spread_wraps_around() {
        let none = Spreading::new(SpreadingFunction::none(), 15.0).unwrap();
        assert_eq!(none.offset_steps(), [0]);
        assert_eq!(none.weights(), [1.0]);
        let spreading = Spreading::new(SpreadingFunction::cos_n(2.0).unwrap(), 10.0).unwrap();
        let spread: Vec<(usize, f64)> = spreading.spread(1).collect();
        // Main heading 10°: offsets −80° … 80° → 290° (index 29) … 90° (index 9).
        assert_eq!(spread.first().unwrap().0, 29);
        assert_eq!(spread.last().unwrap().0, 9);
        assert_abs_diff_eq!(spreading.heading_deg(29), 290.0);
    }

    #[test]
    fn steps_and_exponents_out_of_range_are_refused() {
        let function = SpreadingFunction::cos_n(2.0).unwrap();
        for step in [0.5, 7.0, 31.0, 45.0, f64::NAN, -10.0] {
            assert!(
                matches!(
                    Spreading::new(function, step),
                    Err(SpreadingError::Step { .. })
                ),
                "step {step}"
            );
        }
        for step in [1.0, 7.5, 22.5, 30.0] {
            assert!(Spreading::new(function, step).is_ok(), "step {step}");
        }
        assert!(SpreadingFunction::cos_n(0.5).is_err());
        assert!(SpreadingFunction::cos_n(51.0).is_err());
        assert!(SpreadingFunction::cos_2s(100.0).is_ok());
        assert!(SpreadingFunction::cos_2s(f64::INFINITY).is_err());
    }
}
