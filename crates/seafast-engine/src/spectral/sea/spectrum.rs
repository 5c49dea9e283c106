//! One-sided wave spectra in wave frequency ω, in m²·s/rad (`docs/spectral-method.md` §4.1).
//!
//! ```text
//! Pierson–Moskowitz (S11): S(ω) = Hs²/(4π)·ω_z⁴·ω⁻⁵·exp(−ω_z⁴/(π ω⁴)),   ω_z = 2π/Tz
//!   the same in Tp:        S(ω) = 5/16·Hs²·ω_p⁴·ω⁻⁵·exp(−1.25(ω/ω_p)⁻⁴), Tp = (1.25π)^{1/4}·Tz
//! JONSWAP (S12):           S(ω) = A·S_PM(ω; Tp)·γ^{exp(−(ω − ω_p)²/(2σ²ω_p²))},
//!                          σ = 0.07 (ω ≤ ω_p), 0.09 (ω > ω_p)
//!   γ "dnv": 5 if Tp/√Hs ≤ 3.6, exp(5.75 − 1.15·Tp/√Hs) if below 5, else 1 (DNV-RP-C205)
//!   A: `dnv` 1 − 0.287·ln γ, or `exact` such that m0 = Hs²/16
//! ```
//!
//! A spectrum is Hs² times a [`SpectralShape`], the spectrum at Hs = 1 m: every sea state
//! sharing a period and γ shares one shape (§13).
//!
//! The JONSWAP integrals (the exact A, the exact Tz/Tp ratio, the energy bounds of §4.4) are
//! computed in `x = ω_p/ω`, where `S dω = A·5/16·Hs²·x³·e^{−1.25x⁴}·γ^r dx` and
//! `ω²·S dω = A·5/16·Hs²·ω_p²·x·e^{−1.25x⁴}·γ^r dx`: both integrands are smooth and vanish
//! beyond x ≈ 3, so composite Simpson on a fixed private grid (split at the peak, where σ
//! changes) reaches about 10⁻¹⁰, independently of the calculation grid.

use std::f64::consts::PI;
use std::fmt;

/// Smallest accepted significant wave height, in m (a sanity limit; classes are positive).
pub const MIN_SIGNIFICANT_WAVE_HEIGHT_M: f64 = 1.0e-3;
/// Largest accepted significant wave height, in m (a sanity limit, beyond any recorded sea).
pub const MAX_SIGNIFICANT_WAVE_HEIGHT_M: f64 = 100.0;
/// Shortest accepted wave period (Tz or Tp), in s (a sanity limit; the grid check of §4.4
/// refuses far longer ones already).
pub const MIN_WAVE_PERIOD_S: f64 = 0.1;
/// Longest accepted wave period (Tz or Tp), in s (a sanity limit).
pub const MAX_WAVE_PERIOD_S: f64 = 1000.0;
/// Smallest accepted JONSWAP peak enhancement factor γ (1 is Pierson–Moskowitz).
pub const MIN_PEAK_ENHANCEMENT: f64 = 1.0;
/// Largest accepted JONSWAP peak enhancement factor γ.
pub const MAX_PEAK_ENHANCEMENT: f64 = 10.0;

/// `Tp/Tz` of the Pierson–Moskowitz spectrum, `(1.25π)^{1/4}` = 1.407716 (§4.1).
pub fn pierson_moskowitz_peak_to_zero_upcrossing_ratio() -> f64 {
    (1.25 * PI).powf(0.25)
}

/// The fraction of m0 that may lie below ω_lo and, separately, above ω_hi (§4.4 step 1).
const ENERGY_TAIL_FRACTION: f64 = 5.0e-4;
/// Step of the private integration grid in `x = ω_p/ω`.
const SHAPE_STEP: f64 = 1.0e-3;
/// Simpson intervals of the private grid on [0, 1] (below the peak in x, above it in ω).
const SHAPE_INTERVALS_TO_PEAK: usize = 1000;
/// Simpson intervals of the private grid on [1, 3.2]: `e^{−1.25·3.2⁴}` ≈ 10⁻⁵⁷, so the
/// spectrum below `ω_p/3.2` does not count.
const SHAPE_INTERVALS_FROM_PEAK: usize = 2200;
/// The end of the private grid in x.
const SHAPE_END: f64 = 3.2;

/// A sea state's period, in s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WavePeriod {
    /// The zero up-crossing period Tz, in s.
    ZeroUpcrossing(f64),
    /// The spectral peak period Tp, in s.
    Peak(f64),
}

impl WavePeriod {
    /// The period, in s, whichever it is.
    pub fn seconds(self) -> f64 {
        match self {
            WavePeriod::ZeroUpcrossing(seconds) | WavePeriod::Peak(seconds) => seconds,
        }
    }
}

/// The JONSWAP peak enhancement factor γ as given: a number, or the DNV rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JonswapGamma {
    /// A fixed γ, dimensionless (1 … 10).
    Value(f64),
    /// `"dnv"`: γ from Tp/√Hs by the rule of DNV-RP-C205 (needs peak periods).
    Dnv,
}

/// How the JONSWAP factor A is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JonswapNormalisation {
    /// `A = 1 − 0.287·ln γ` (DNV-RP-C205; m0 differs from Hs²/16 by up to about 2 %).
    Dnv,
    /// A such that m0 = Hs²/16 exactly (to 10⁻⁶).
    Exact,
}

impl JonswapNormalisation {
    /// Its name on the wire.
    pub const fn name(self) -> &'static str {
        match self {
            JonswapNormalisation::Dnv => "dnv",
            JonswapNormalisation::Exact => "exact",
        }
    }
}

/// A validated spectrum choice (§4.1): Pierson–Moskowitz, or JONSWAP with its γ and
/// normalisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spectrum(Family);

#[derive(Debug, Clone, Copy, PartialEq)]
enum Family {
    PiersonMoskowitz,
    Jonswap {
        gamma: JonswapGamma,
        normalisation: JonswapNormalisation,
    },
}

impl Spectrum {
    /// The Pierson–Moskowitz spectrum (S11).
    pub const fn pierson_moskowitz() -> Self {
        Spectrum(Family::PiersonMoskowitz)
    }

    /// The JONSWAP spectrum (S12); a fixed γ must lie in [1, 10].
    pub fn jonswap(
        gamma: JonswapGamma,
        normalisation: JonswapNormalisation,
    ) -> Result<Self, SpectrumError> {
        if let JonswapGamma::Value(value) = gamma
            && !(value.is_finite()
                && (MIN_PEAK_ENHANCEMENT..=MAX_PEAK_ENHANCEMENT).contains(&value))
        {
            return Err(SpectrumError::PeakEnhancement { value });
        }
        Ok(Spectrum(Family::Jonswap {
            gamma,
            normalisation,
        }))
    }

    /// Its name on the wire (`pierson_moskowitz`, `jonswap`).
    pub const fn name(&self) -> &'static str {
        match self.0 {
            Family::PiersonMoskowitz => "pierson_moskowitz",
            Family::Jonswap { .. } => "jonswap",
        }
    }

    /// γ as given; `None` for Pierson–Moskowitz.
    pub fn gamma(&self) -> Option<JonswapGamma> {
        match self.0 {
            Family::PiersonMoskowitz => None,
            Family::Jonswap { gamma, .. } => Some(gamma),
        }
    }

    /// The normalisation; `None` for Pierson–Moskowitz.
    pub fn normalisation(&self) -> Option<JonswapNormalisation> {
        match self.0 {
            Family::PiersonMoskowitz => None,
            Family::Jonswap { normalisation, .. } => Some(normalisation),
        }
    }

    /// Whether sea states of one period but different heights can have different shapes
    /// (γ `"dnv"` depends on Hs).
    pub fn shape_depends_on_height(&self) -> bool {
        matches!(
            self.0,
            Family::Jonswap {
                gamma: JonswapGamma::Dnv,
                ..
            }
        )
    }
}

/// γ of the DNV rule for a peak period (s) and significant wave height (m), DNV-RP-C205.
pub fn dnv_peak_enhancement(peak_period_s: f64, significant_wave_height_m: f64) -> f64 {
    let ratio = peak_period_s / significant_wave_height_m.sqrt();
    if ratio <= 3.6 {
        5.0
    } else if ratio < 5.0 {
        (5.75 - 1.15 * ratio).exp()
    } else {
        1.0
    }
}

/// Why a spectrum or sea state was rejected, naming the input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpectrumError {
    /// `gamma` is not a finite number in [1, 10].
    PeakEnhancement {
        /// The value given.
        value: f64,
    },
    /// `gamma: "dnv"` with a zero up-crossing period: the rule needs Tp.
    DnvGammaNeedsPeakPeriod,
    /// The significant wave height is not finite or outside the sanity limits.
    SignificantWaveHeight {
        /// The value given, in m.
        value: f64,
    },
    /// The period is not finite or outside the sanity limits.
    Period {
        /// The value given, in s.
        value: f64,
    },
}

impl fmt::Display for SpectrumError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            SpectrumError::PeakEnhancement { value } => write!(
                formatter,
                "gamma must be a number between {MIN_PEAK_ENHANCEMENT} and \
                 {MAX_PEAK_ENHANCEMENT} or \"dnv\" (got {value})"
            ),
            SpectrumError::DnvGammaNeedsPeakPeriod => formatter.write_str(
                "gamma \"dnv\" needs peak periods (Tp); zero up-crossing periods were given",
            ),
            SpectrumError::SignificantWaveHeight { value } => write!(
                formatter,
                "significant wave height must be a number between \
                 {MIN_SIGNIFICANT_WAVE_HEIGHT_M} and {MAX_SIGNIFICANT_WAVE_HEIGHT_M} m \
                 (got {value})"
            ),
            SpectrumError::Period { value } => write!(
                formatter,
                "wave period must be a number between {MIN_WAVE_PERIOD_S} and \
                 {MAX_WAVE_PERIOD_S} s (got {value})"
            ),
        }
    }
}

impl std::error::Error for SpectrumError {}

/// Checks a significant wave height against the sanity limits, in m.
pub(crate) fn check_significant_wave_height(value: f64) -> Result<f64, SpectrumError> {
    if value.is_finite()
        && (MIN_SIGNIFICANT_WAVE_HEIGHT_M..=MAX_SIGNIFICANT_WAVE_HEIGHT_M).contains(&value)
    {
        Ok(value)
    } else {
        Err(SpectrumError::SignificantWaveHeight { value })
    }
}

/// Checks a wave period against the sanity limits, in s.
pub(crate) fn check_period(value: f64) -> Result<f64, SpectrumError> {
    if value.is_finite() && (MIN_WAVE_PERIOD_S..=MAX_WAVE_PERIOD_S).contains(&value) {
        Ok(value)
    } else {
        Err(SpectrumError::Period { value })
    }
}

/// The frequencies below and above which a spectrum holds at most 0.05 % of its m0 each
/// (§4.4 step 1), in rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyBounds {
    /// ω_lo, in rad/s.
    pub lower_rad_s: f64,
    /// ω_hi, in rad/s.
    pub upper_rad_s: f64,
}

/// A spectrum at Hs = 1 m: the spectrum of a sea state of height Hs is Hs² times this (§13).
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralShape {
    family: ShapeFamily,
    /// ω_p, in rad/s.
    peak_frequency: f64,
    /// γ used (1 for Pierson–Moskowitz).
    gamma: f64,
    /// A (1 for Pierson–Moskowitz).
    normalisation_factor: f64,
    /// m0 at Hs = 1, in m² per m² of Hs².
    zero_order_moment: f64,
    /// m2 at Hs = 1, in m²/s² per m² of Hs².
    second_order_moment: f64,
    bounds: EnergyBounds,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum ShapeFamily {
    /// `b = ω_z⁴/π`, in rad⁴/s⁴: the closed forms of (S11) are in b.
    PiersonMoskowitz { b: f64 },
    /// `∫ x³·e^{−1.25x⁴}·γ^r dx` over the private grid: m0 = A·5/16·this.
    Jonswap { energy_integral: f64 },
}

impl SpectralShape {
    /// The shape of `spectrum` for a sea state of `period` and `significant_wave_height_m`
    /// (m; it matters only to γ `"dnv"`).
    ///
    /// A Pierson–Moskowitz Tp becomes Tz by `Tp = (1.25π)^{1/4}·Tz`; a JONSWAP Tz with a
    /// fixed γ becomes Tp by the exact `Tz/Tp` of that γ, from the shape's m0 and m2; γ
    /// `"dnv"` with a Tz is refused.
    pub fn new(
        spectrum: &Spectrum,
        period: WavePeriod,
        significant_wave_height_m: f64,
    ) -> Result<Self, SpectrumError> {
        let height = check_significant_wave_height(significant_wave_height_m)?;
        let seconds = check_period(period.seconds())?;
        match spectrum.0 {
            Family::PiersonMoskowitz => Ok(Self::pierson_moskowitz(match period {
                WavePeriod::ZeroUpcrossing(_) => seconds,
                WavePeriod::Peak(_) => seconds / pierson_moskowitz_peak_to_zero_upcrossing_ratio(),
            })),
            Family::Jonswap {
                gamma,
                normalisation,
            } => {
                let gamma = match (gamma, period) {
                    (JonswapGamma::Value(value), _) => value,
                    (JonswapGamma::Dnv, WavePeriod::Peak(_)) => {
                        dnv_peak_enhancement(seconds, height)
                    }
                    (JonswapGamma::Dnv, WavePeriod::ZeroUpcrossing(_)) => {
                        return Err(SpectrumError::DnvGammaNeedsPeakPeriod);
                    }
                };
                Ok(Self::jonswap(gamma, normalisation, period))
            }
        }
    }

    fn pierson_moskowitz(zero_upcrossing_period_s: f64) -> Self {
        let zero_upcrossing_frequency = 2.0 * PI / zero_upcrossing_period_s;
        let b = zero_upcrossing_frequency.powi(4) / PI;
        // Below ω the spectrum holds e^{−b/ω⁴} of m0, so each bound is a closed form (§4.4).
        let bounds = EnergyBounds {
            lower_rad_s: (b / (1.0 / ENERGY_TAIL_FRACTION).ln()).powf(0.25),
            upper_rad_s: (b / -(1.0 - ENERGY_TAIL_FRACTION).ln()).powf(0.25),
        };
        Self {
            family: ShapeFamily::PiersonMoskowitz { b },
            peak_frequency: zero_upcrossing_frequency
                / pierson_moskowitz_peak_to_zero_upcrossing_ratio(),
            gamma: 1.0,
            normalisation_factor: 1.0,
            zero_order_moment: 1.0 / 16.0,
            second_order_moment: zero_upcrossing_frequency.powi(2) / 16.0,
            bounds,
        }
    }

    fn jonswap(gamma: f64, normalisation: JonswapNormalisation, period: WavePeriod) -> Self {
        let integrals = ShapeIntegrals::new(gamma);
        // Tz/Tp = ω_p·√(m0/m2) with ω_p = 1 in x: the ratio is the shape's, whatever Tp.
        let zero_upcrossing_to_peak = (integrals.energy / integrals.second_moment).sqrt();
        let peak_period = match period {
            WavePeriod::Peak(seconds) => seconds,
            WavePeriod::ZeroUpcrossing(seconds) => seconds / zero_upcrossing_to_peak,
        };
        let peak_frequency = 2.0 * PI / peak_period;
        let normalisation_factor = match normalisation {
            JonswapNormalisation::Dnv => 1.0 - 0.287 * gamma.ln(),
            JonswapNormalisation::Exact => 1.0 / (5.0 * integrals.energy),
        };
        let scale = normalisation_factor * 5.0 / 16.0;
        Self {
            family: ShapeFamily::Jonswap {
                energy_integral: integrals.energy,
            },
            peak_frequency,
            gamma,
            normalisation_factor,
            zero_order_moment: scale * integrals.energy,
            second_order_moment: scale * peak_frequency.powi(2) * integrals.second_moment,
            bounds: EnergyBounds {
                lower_rad_s: peak_frequency / integrals.lower_bound_x,
                upper_rad_s: peak_frequency / integrals.upper_bound_x,
            },
        }
    }

    /// The spectral density at Hs = 1 m and wave frequency `omega_rad_s`, in m²·s/rad per m²
    /// of Hs²; 0 at and below ω = 0.
    pub fn density_at_unit_height(&self, omega_rad_s: f64) -> f64 {
        if omega_rad_s.is_nan() || omega_rad_s <= 0.0 {
            return 0.0;
        }
        let x = self.peak_frequency / omega_rad_s;
        let core = shape_core(x, self.gamma);
        // Far below the peak x⁵ overflows where the exponential has long vanished.
        if core == 0.0 {
            return 0.0;
        }
        self.normalisation_factor * 5.0 / 16.0 / self.peak_frequency * x.powi(5) * core
    }

    /// m0 at Hs = 1 m, in m² per m² of Hs² (1/16 except for the `dnv` JONSWAP normalisation).
    pub fn zero_order_moment_at_unit_height(&self) -> f64 {
        self.zero_order_moment
    }

    /// m2 at Hs = 1 m, in m²/s² per m² of Hs².
    pub fn second_order_moment_at_unit_height(&self) -> f64 {
        self.second_order_moment
    }

    /// The zero up-crossing period `Tz = 2π√(m0/m2)` of the continuous spectrum, in s.
    pub fn zero_upcrossing_period_s(&self) -> f64 {
        2.0 * PI * (self.zero_order_moment / self.second_order_moment).sqrt()
    }

    /// The peak period Tp = 2π/ω_p, in s.
    pub fn peak_period_s(&self) -> f64 {
        2.0 * PI / self.peak_frequency
    }

    /// γ used, dimensionless (1 for Pierson–Moskowitz; the rule's value for `"dnv"`).
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The factor A, dimensionless (1 for Pierson–Moskowitz).
    pub fn normalisation_factor(&self) -> f64 {
        self.normalisation_factor
    }

    /// ω_lo and ω_hi of §4.4 step 1, in rad/s.
    pub fn energy_bounds(&self) -> EnergyBounds {
        self.bounds
    }

    /// The fraction of m0 below `lower_rad_s` plus the fraction above `upper_rad_s`
    /// (rad/s), in [0, 1]: 1 when the band is empty.
    pub fn energy_fraction_outside(&self, lower_rad_s: f64, upper_rad_s: f64) -> f64 {
        if lower_rad_s.is_nan() || upper_rad_s.is_nan() || upper_rad_s <= lower_rad_s {
            return 1.0;
        }
        let (below, above) = match self.family {
            ShapeFamily::PiersonMoskowitz { b } => {
                // Below ω: e^{−b/ω⁴}; above: 1 − e^{−b/ω⁴} (expm1 keeps its digits).
                let below = if lower_rad_s <= 0.0 {
                    0.0
                } else {
                    (-b / lower_rad_s.powi(4)).exp()
                };
                let above = if upper_rad_s <= 0.0 {
                    1.0
                } else {
                    -(-b / upper_rad_s.powi(4)).exp_m1()
                };
                (below, above)
            }
            ShapeFamily::Jonswap { energy_integral } => {
                let energy = |from: f64, to: f64| {
                    simpson_in_x(|x| x.powi(3) * shape_core(x, self.gamma), from, to)
                        / energy_integral
                };
                // In x = ω_p/ω, "below ω" is "above x".
                let below = if lower_rad_s <= 0.0 {
                    0.0
                } else {
                    energy(
                        (self.peak_frequency / lower_rad_s).min(SHAPE_END),
                        SHAPE_END,
                    )
                };
                let above = if upper_rad_s <= 0.0 {
                    1.0
                } else {
                    energy(0.0, (self.peak_frequency / upper_rad_s).min(SHAPE_END))
                };
                (below, above)
            }
        };
        (below + above).clamp(0.0, 1.0)
    }

    /// The spectral moment `m_n = ∫ ωⁿ S dω` at Hs = 1 for n = 0 … 3 by the private grid
    /// (m_n diverges for n ≥ 4), in m²/sⁿ per m² of Hs².
    #[cfg(test)]
    fn numerical_moment(&self, order: i32) -> f64 {
        self.normalisation_factor * 5.0 / 16.0
            * self.peak_frequency.powi(order)
            * simpson_in_x(
                |x| x.powi(3 - order) * shape_core(x, self.gamma),
                0.0,
                SHAPE_END,
            )
    }
}

/// `e^{−1.25x⁴}·γ^{r(x)}` with `r = exp(−(1/x − 1)²/(2σ²))`, x = ω_p/ω: the spectrum in x
/// without its power of x and its constants (γ = 1: Pierson–Moskowitz).
fn shape_core(x: f64, gamma: f64) -> f64 {
    let exponent = 1.25 * x.powi(4);
    // e^{−700} is far below any meaningful density.
    if exponent.is_nan() || exponent > 700.0 {
        return 0.0;
    }
    let decay = (-exponent).exp();
    if gamma == 1.0 || x <= 0.0 {
        return decay;
    }
    // σ = 0.07 at and below the peak frequency, ω ≤ ω_p ⇔ x ≥ 1.
    let sigma = if x >= 1.0 { 0.07 } else { 0.09 };
    let offset = 1.0 / x - 1.0;
    let peak = (-offset * offset / (2.0 * sigma * sigma)).exp();
    decay * (peak * gamma.ln()).exp()
}

/// Composite Simpson of `integrand` over [from, to] ⊂ [0, 3.2] on about the private step,
/// split at x = 1 where the shape's σ changes (there it is smooth only once).
fn simpson_in_x(integrand: impl Fn(f64) -> f64, from: f64, to: f64) -> f64 {
    let piece = |a: f64, b: f64| {
        if b <= a {
            return 0.0;
        }
        let intervals = (((b - a) / SHAPE_STEP).ceil() as usize)
            .max(1)
            .next_multiple_of(2);
        let step = (b - a) / intervals as f64;
        let inner: f64 = (1..intervals)
            .map(|i| {
                let weight = if i % 2 == 1 { 4.0 } else { 2.0 };
                weight * integrand(a + i as f64 * step)
            })
            .sum();
        (integrand(a) + inner + integrand(b)) * step / 3.0
    };
    if from < 1.0 && 1.0 < to {
        piece(from, 1.0) + piece(1.0, to)
    } else {
        piece(from, to)
    }
}

/// The JONSWAP shape's integrals over the private grid in x, for one γ.
struct ShapeIntegrals {
    /// `∫ x³·e^{−1.25x⁴}·γ^r dx` (m0 = A·5/16·this at Hs = 1).
    energy: f64,
    /// `∫ x·e^{−1.25x⁴}·γ^r dx` (m2 = A·5/16·ω_p²·this).
    second_moment: f64,
    /// x of ω_lo: 0.05 % of the energy lies beyond it (at smaller ω).
    lower_bound_x: f64,
    /// x of ω_hi: 0.05 % of the energy lies before it (at larger ω).
    upper_bound_x: f64,
}

impl ShapeIntegrals {
    fn new(gamma: f64) -> Self {
        let intervals = SHAPE_INTERVALS_TO_PEAK + SHAPE_INTERVALS_FROM_PEAK;
        // Nodes as integer multiples of the step, so x = 1 is a node exactly.
        let core: Vec<f64> = (0..=intervals)
            .map(|i| shape_core(i as f64 * SHAPE_STEP, gamma))
            .collect();
        let x = |i: usize| i as f64 * SHAPE_STEP;
        // Simpson panel by panel (two intervals each; both pieces have an even count), so
        // the running energy at every even node locates the bounds.
        let mut cumulative = Vec::with_capacity(intervals / 2 + 1);
        cumulative.push(0.0);
        let (mut energy, mut second_moment) = (0.0, 0.0);
        for panel in 0..intervals / 2 {
            let i = 2 * panel;
            let simpson =
                |f: &dyn Fn(usize) -> f64| (f(i) + 4.0 * f(i + 1) + f(i + 2)) * SHAPE_STEP / 3.0;
            energy += simpson(&|j| x(j).powi(3) * core[j]);
            second_moment += simpson(&|j| x(j) * core[j]);
            cumulative.push(energy);
        }
        let crossing = |target: f64| {
            let panel = cumulative
                .partition_point(|&value| value < target)
                .clamp(1, cumulative.len() - 1);
            let (before, after) = (cumulative[panel - 1], cumulative[panel]);
            let fraction = if after > before {
                (target - before) / (after - before)
            } else {
                0.0
            };
            (2.0 * (panel - 1) as f64 + 2.0 * fraction) * SHAPE_STEP
        };
        Self {
            energy,
            second_moment,
            lower_bound_x: crossing((1.0 - ENERGY_TAIL_FRACTION) * energy),
            upper_bound_x: crossing(ENERGY_TAIL_FRACTION * energy),
        }
    }
}

/// A sea state: its significant wave height and spectral shape (§4.1).
#[derive(Debug, Clone, PartialEq)]
pub struct SeaState {
    significant_wave_height_m: f64,
    shape: SpectralShape,
}

impl SeaState {
    /// The sea state of `significant_wave_height_m` (m) and `period` under `spectrum`
    /// (conversions and refusals as [`SpectralShape::new`]).
    pub fn new(
        spectrum: &Spectrum,
        significant_wave_height_m: f64,
        period: WavePeriod,
    ) -> Result<Self, SpectrumError> {
        let shape = SpectralShape::new(spectrum, period, significant_wave_height_m)?;
        Ok(Self {
            significant_wave_height_m,
            shape,
        })
    }

    /// Hs, in m.
    pub fn significant_wave_height_m(&self) -> f64 {
        self.significant_wave_height_m
    }

    /// Its spectrum at Hs = 1 m.
    pub fn shape(&self) -> &SpectralShape {
        &self.shape
    }

    /// The spectral density at wave frequency `omega_rad_s`, in m²·s/rad.
    pub fn density(&self, omega_rad_s: f64) -> f64 {
        self.significant_wave_height_m.powi(2) * self.shape.density_at_unit_height(omega_rad_s)
    }

    /// m0 of the continuous spectrum, in m².
    pub fn zero_order_moment(&self) -> f64 {
        self.significant_wave_height_m.powi(2) * self.shape.zero_order_moment_at_unit_height()
    }

    /// m2 of the continuous spectrum, in m²/s².
    pub fn second_order_moment(&self) -> f64 {
        self.significant_wave_height_m.powi(2) * self.shape.second_order_moment_at_unit_height()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{assert_abs_diff_eq, assert_relative_eq};

    fn pm() -> Spectrum {
        Spectrum::pierson_moskowitz()
    }

    fn jonswap(gamma: f64, normalisation: JonswapNormalisation) -> Spectrum {
        Spectrum::jonswap(JonswapGamma::Value(gamma), normalisation).unwrap()
    }

    /// ∫ S dω and ∫ ω² S dω by the trapezoid rule in ω on [0.02, 40] with step 2·10⁻⁴, plus
    /// the tails above 40 where `S ≈ C·ω⁻⁵` with `C = A·5/16·Hs²·ω_p⁴` (γ^r = 1 there):
    /// ∫ C ω⁻⁵ = C/(4·40⁴), ∫ ω² C ω⁻⁵ = C/(2·40²). Independent of the private grid in x.
    fn fine_grid_moments(sea_state: &SeaState) -> (f64, f64) {
        let (start, end, step): (f64, f64, f64) = (0.02, 40.0, 2.0e-4);
        let count = ((end - start) / step).round() as usize;
        let (mut m0, mut m2) = (0.0, 0.0);
        for i in 0..=count {
            let omega = start + i as f64 * step;
            let weight = if i == 0 || i == count {
                step / 2.0
            } else {
                step
            };
            let density = sea_state.density(omega);
            m0 += weight * density;
            m2 += weight * omega * omega * density;
        }
        let shape = sea_state.shape();
        let tail_constant = shape.normalisation_factor() * 5.0 / 16.0
            * sea_state.significant_wave_height_m().powi(2)
            * (2.0 * PI / shape.peak_period_s()).powi(4);
        (
            m0 + tail_constant / (4.0 * end.powi(4)),
            m2 + tail_constant / (2.0 * end * end),
        )
    }

    #[test]
    fn t1_pierson_moskowitz_moments_on_a_fine_grid() {
        // T1: Hs 7.5, Tz 9.5: m0 = 7.5²/16 = 3.515625, m2 = m0·(2π/9.5)² = 1.537854.
        let sea = SeaState::new(&pm(), 7.5, WavePeriod::ZeroUpcrossing(9.5)).unwrap();
        let (m0, m2) = fine_grid_moments(&sea);
        assert_abs_diff_eq!(m0, 3.515625, epsilon = 1e-6);
        assert_abs_diff_eq!(m2, 1.537854, epsilon = 1e-6);
        assert_relative_eq!(2.0 * PI * (m0 / m2).sqrt(), 9.5, max_relative = 1e-6);
        assert_relative_eq!(sea.zero_order_moment(), 3.515625, max_relative = 1e-12);
        assert_abs_diff_eq!(sea.second_order_moment(), 1.537854, epsilon = 1e-6);
        assert_relative_eq!(
            sea.shape().zero_upcrossing_period_s(),
            9.5,
            max_relative = 1e-12
        );
    }

    #[test]
    fn t1b_band_energy_of_a_short_pierson_moskowitz_sea() {
        // T1b: Hs 1, Tz 3.5: b = ω_z⁴/π = 3.305959; the band [0.05, 6] holds
        // e^{−b/6⁴} − e^{−b/0.05⁴} = 0.997452 of m0.
        let shape = SpectralShape::new(&pm(), WavePeriod::ZeroUpcrossing(3.5), 1.0).unwrap();
        let ShapeFamily::PiersonMoskowitz { b } = shape.family else {
            panic!("a Pierson–Moskowitz shape");
        };
        assert_abs_diff_eq!(b, 3.305959, epsilon = 1e-6);
        assert_abs_diff_eq!(
            1.0 - shape.energy_fraction_outside(0.05, 6.0),
            0.997452,
            epsilon = 1e-6
        );
        // The same band by the trapezoid rule on the density itself (step 10⁻⁴).
        let count = 59_500;
        let band: f64 = (0..=count)
            .map(|i| {
                let weight = if i == 0 || i == count { 0.5e-4 } else { 1e-4 };
                weight * shape.density_at_unit_height(0.05 + i as f64 * 1e-4)
            })
            .sum();
        assert_abs_diff_eq!(band * 16.0, 0.997452, epsilon = 1e-6);
    }

    #[test]
    fn t1c_closed_form_energy_bounds() {
        // T1c: Tz 3.5 s → ω_hi = (b/(−ln 0.9995))^{1/4} = 9.0168; Tz 18.5 s →
        // ω_lo = (b/ln 2000)^{1/4} = 0.15364.
        let short = SpectralShape::new(&pm(), WavePeriod::ZeroUpcrossing(3.5), 1.0).unwrap();
        assert_abs_diff_eq!(short.energy_bounds().upper_rad_s, 9.0168, epsilon = 1e-4);
        let long = SpectralShape::new(&pm(), WavePeriod::ZeroUpcrossing(18.5), 1.0).unwrap();
        assert_abs_diff_eq!(long.energy_bounds().lower_rad_s, 0.15364, epsilon = 1e-5);
        // Each bound leaves exactly 0.05 % outside.
        let bounds = long.energy_bounds();
        assert_relative_eq!(
            long.energy_fraction_outside(bounds.lower_rad_s, f64::INFINITY),
            5e-4,
            max_relative = 1e-9
        );
        assert_relative_eq!(
            long.energy_fraction_outside(0.0, bounds.upper_rad_s),
            5e-4,
            max_relative = 1e-9
        );
    }

    #[test]
    fn t2_pierson_moskowitz_period_ratios() {
        // T2: Tz/Tp = [√1.25·Γ(½)]^{−½} = 0.710371, Tp/Tz = (1.25π)^{1/4} = 1.407716,
        // T1/Tp = [1.25^{¼}Γ(¾)]⁻¹ = 0.771771, T1/Tz = 1.086435 (T1 = 2π·m0/m1).
        assert_abs_diff_eq!(
            pierson_moskowitz_peak_to_zero_upcrossing_ratio(),
            1.407716,
            epsilon = 1e-6
        );
        let shape = SpectralShape::new(&pm(), WavePeriod::Peak(10.0), 1.0).unwrap();
        assert_abs_diff_eq!(
            shape.zero_upcrossing_period_s() / 10.0,
            0.710371,
            epsilon = 1e-6
        );
        assert_relative_eq!(shape.peak_period_s(), 10.0, max_relative = 1e-12);
        let mean_period = 2.0 * PI * shape.numerical_moment(0) / shape.numerical_moment(1);
        assert_abs_diff_eq!(mean_period / 10.0, 0.771771, epsilon = 1e-6);
        assert_abs_diff_eq!(
            mean_period / shape.zero_upcrossing_period_s(),
            1.086435,
            epsilon = 1e-6
        );
        // The Bretschneider/DNV form in Tp is the same spectrum: 5/16·ω_p⁴ω⁻⁵e^{−1.25(ω/ω_p)⁻⁴}.
        let peak = 2.0 * PI / 10.0;
        for omega in [0.3_f64, 0.628, 1.0, 2.5] {
            let bretschneider =
                5.0 / 16.0 * peak.powi(4) / omega.powi(5) * (-1.25 * (peak / omega).powi(4)).exp();
            assert_relative_eq!(
                shape.density_at_unit_height(omega),
                bretschneider,
                max_relative = 1e-12
            );
        }
    }

    #[test]
    fn t3_dnv_gamma_rule() {
        // T3: Hs 2.5, Tp 7: Tp/√Hs = 4.427189, γ = exp(5.75 − 1.15·4.427189) = 1.932342.
        assert_abs_diff_eq!(dnv_peak_enhancement(7.0, 2.5), 1.932342, epsilon = 1e-6);
        let spectrum = Spectrum::jonswap(JonswapGamma::Dnv, JonswapNormalisation::Exact).unwrap();
        let shape = SpectralShape::new(&spectrum, WavePeriod::Peak(7.0), 2.5).unwrap();
        assert_abs_diff_eq!(shape.gamma(), 1.932342, epsilon = 1e-6);
        // Ends of the rule: ratio ≤ 3.6 → 5, ≥ 5 → 1.
        assert_eq!(dnv_peak_enhancement(3.6, 1.0), 5.0);
        assert_eq!(dnv_peak_enhancement(5.0, 1.0), 1.0);
        assert_eq!(
            SpectralShape::new(&spectrum, WavePeriod::ZeroUpcrossing(7.0), 2.5),
            Err(SpectrumError::DnvGammaNeedsPeakPeriod)
        );
    }

    #[test]
    fn t3b_dnv_normalisation_misses_m0_by_the_published_ratios() {
        // T3b: m0/(Hs²/16) = 1.0000, 0.9978, 1.0024, 1.0000, 0.9825 (±10⁻⁴); exact gives 1.
        for (gamma, ratio) in [
            (1.0, 1.0),
            (2.0, 0.9978),
            (3.3, 1.0024),
            (5.0, 1.0),
            (7.0, 0.9825),
        ] {
            let sea = |normalisation| {
                SeaState::new(&jonswap(gamma, normalisation), 3.0, WavePeriod::Peak(9.0)).unwrap()
            };
            let dnv = sea(JonswapNormalisation::Dnv);
            let (m0, _) = fine_grid_moments(&dnv);
            assert_abs_diff_eq!(m0 / (9.0 / 16.0), ratio, epsilon = 1e-4);
            assert_relative_eq!(dnv.zero_order_moment(), m0, max_relative = 1e-6);
            let (m0, _) = fine_grid_moments(&sea(JonswapNormalisation::Exact));
            assert_relative_eq!(m0, 9.0 / 16.0, max_relative = 1e-6);
        }
    }

    #[test]
    fn t3c_exact_period_ratio_is_near_the_dnv_fit() {
        // T3c: the exact Tz/Tp lies within 0.2 % of 0.6673 + 0.05037γ − 0.006230γ² +
        // 0.0003341γ³ for γ = 1 … 7; γ = 3.3: 0.7774 (fit 0.7777). γ = 1: 0.710371 (T2).
        let fit = |g: f64| 0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g.powi(3);
        for gamma in [1.0, 2.0, 3.0, 3.3, 4.0, 5.0, 6.0, 7.0] {
            let shape = SpectralShape::new(
                &jonswap(gamma, JonswapNormalisation::Exact),
                WavePeriod::Peak(10.0),
                1.0,
            )
            .unwrap();
            let ratio = shape.zero_upcrossing_period_s() / 10.0;
            assert_relative_eq!(ratio, fit(gamma), max_relative = 2e-3);
        }
        let ratio = |gamma: f64| {
            SpectralShape::new(
                &jonswap(gamma, JonswapNormalisation::Dnv),
                WavePeriod::Peak(10.0),
                1.0,
            )
            .unwrap()
            .zero_upcrossing_period_s()
                / 10.0
        };
        assert_abs_diff_eq!(ratio(3.3), 0.7774, epsilon = 1e-4);
        assert_abs_diff_eq!(ratio(1.0), 0.710371, epsilon = 1e-6);
    }

    #[test]
    fn a_zero_upcrossing_period_with_fixed_gamma_is_kept_exactly() {
        // Tz given → Tp = Tz/(Tz/Tp): the shape's own Tz = 2π√(m0/m2) must return the input,
        // and the fine-grid moments of the density agree.
        let spectrum = jonswap(3.3, JonswapNormalisation::Exact);
        let sea = SeaState::new(&spectrum, 4.0, WavePeriod::ZeroUpcrossing(8.0)).unwrap();
        assert_relative_eq!(
            sea.shape().zero_upcrossing_period_s(),
            8.0,
            max_relative = 1e-12
        );
        let (m0, m2) = fine_grid_moments(&sea);
        assert_relative_eq!(2.0 * PI * (m0 / m2).sqrt(), 8.0, max_relative = 1e-6);
        assert_abs_diff_eq!(sea.shape().peak_period_s(), 8.0 / 0.7774, epsilon = 2e-3);
    }

    #[test]
    fn jonswap_energy_bounds_leave_five_ten_thousandths_each_side() {
        // §4.4 step 1: at most 0.05 % below ω_lo and above ω_hi; the bounds are found by
        // interpolation on the private grid, so each tail is 5·10⁻⁴ up to a small relative error.
        for gamma in [1.0, 3.3, 10.0] {
            let shape = SpectralShape::new(
                &jonswap(gamma, JonswapNormalisation::Dnv),
                WavePeriod::Peak(12.0),
                1.0,
            )
            .unwrap();
            let bounds = shape.energy_bounds();
            let below = shape.energy_fraction_outside(bounds.lower_rad_s, f64::INFINITY);
            let above = shape.energy_fraction_outside(0.0, bounds.upper_rad_s);
            assert!(below <= 5e-4 && below > 4.99e-4, "γ {gamma}: below {below}");
            assert!(above <= 5e-4 && above > 4.99e-4, "γ {gamma}: above {above}");
        }
        // γ = 1 is Pierson–Moskowitz: its closed-form bounds.
        let jonswap_one = SpectralShape::new(
            &jonswap(1.0, JonswapNormalisation::Dnv),
            WavePeriod::Peak(12.0),
            1.0,
        )
        .unwrap();
        let pierson = SpectralShape::new(&pm(), WavePeriod::Peak(12.0), 1.0).unwrap();
        assert_relative_eq!(
            jonswap_one.energy_bounds().lower_rad_s,
            pierson.energy_bounds().lower_rad_s,
            max_relative = 1e-4
        );
        assert_relative_eq!(
            jonswap_one.energy_bounds().upper_rad_s,
            pierson.energy_bounds().upper_rad_s,
            max_relative = 1e-4
        );
    }

    #[test]
    fn inputs_out_of_range_are_refused_and_odd_frequencies_give_zero() {
        assert_eq!(
            Spectrum::jonswap(JonswapGamma::Value(0.5), JonswapNormalisation::Dnv),
            Err(SpectrumError::PeakEnhancement { value: 0.5 })
        );
        assert!(
            Spectrum::jonswap(JonswapGamma::Value(f64::NAN), JonswapNormalisation::Dnv).is_err()
        );
        assert!(SeaState::new(&pm(), 0.0, WavePeriod::ZeroUpcrossing(8.0)).is_err());
        assert!(SeaState::new(&pm(), f64::INFINITY, WavePeriod::ZeroUpcrossing(8.0)).is_err());
        assert!(SeaState::new(&pm(), 2.0, WavePeriod::Peak(f64::NAN)).is_err());
        let sea = SeaState::new(&pm(), 2.0, WavePeriod::Peak(8.0)).unwrap();
        for omega in [
            f64::NAN,
            -1.0,
            0.0,
            1e-300,
            f64::MIN_POSITIVE,
            f64::INFINITY,
        ] {
            assert_eq!(sea.density(omega), 0.0, "ω = {omega}");
        }
        assert_eq!(sea.shape().energy_fraction_outside(1.0, 1.0), 1.0);
    }
}
