//! Short-term statistics of a zero-mean Gaussian response in one sea state, from its spectral
//! moments m0 and m2 over encounter frequency and a duration (`docs/spectral-method.md` §7):
//!
//! ```text
//! standard deviation √m0,   significant amplitude 2√m0,   Tz = 2π√(m0/m2)   (encounter time)
//! exceedance per cycle at x:  exp(−x²/(2m0))                   (Rayleigh amplitudes)
//! cycles N = D/Tz,  most probable maximum √(2m0·ln N),
//! expected maximum √m0·(√(2 ln N) + γ_E/√(2 ln N))             (both absent when N ≤ 1)
//! probability that x is exceeded at least once in D:  1 − exp(−N·exp(−x²/(2m0)))
//! ```
//!
//! γ_E is the Euler–Mascheroni constant 0.5772156649… (the §7 table prints 0.5772; its test
//! vector T15 needs the full constant). The maxima assume independent Rayleigh cycles
//! (Poisson up-crossings): for narrow-band responses they are somewhat conservative (§15).

use std::f64::consts::PI;
use std::fmt;

/// The Euler–Mascheroni constant γ_E.
pub const EULER_MASCHERONI: f64 = 0.577_215_664_901_532_9;

/// Why short-term statistics could not be formed, naming the input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShortTermError {
    /// m0 is not finite.
    ZeroOrderMoment {
        /// The value given.
        value: f64,
    },
    /// m2 is not finite.
    SecondOrderMoment {
        /// The value given.
        value: f64,
    },
    /// The duration is not a finite number greater than 0.
    Duration {
        /// The value given, in s.
        value: f64,
    },
}

impl fmt::Display for ShortTermError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ShortTermError::ZeroOrderMoment { value } => {
                write!(
                    formatter,
                    "the response's m0 must be a finite number (got {value})"
                )
            }
            ShortTermError::SecondOrderMoment { value } => {
                write!(
                    formatter,
                    "the response's m2 must be a finite number (got {value})"
                )
            }
            ShortTermError::Duration { value } => write!(
                formatter,
                "the duration must be a finite number of seconds greater than 0 (got {value})"
            ),
        }
    }
}

impl std::error::Error for ShortTermError {}

/// The short-term statistics of one response in one sea state over one duration; levels and
/// amplitudes are in the response's unit (written u below).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShortTermStatistics {
    zero_order_moment: f64,
    second_order_moment: f64,
    cycles: f64,
}

impl ShortTermStatistics {
    /// From the response's `zero_order_moment` m0 (u²), `second_order_moment` m2 (u²/s², in
    /// encounter frequency) and `duration_s` D (s). A negative moment, which only rounding of
    /// a zero can produce, counts as 0; a response without variance or without m2 has no
    /// cycles.
    pub fn new(
        zero_order_moment: f64,
        second_order_moment: f64,
        duration_s: f64,
    ) -> Result<Self, ShortTermError> {
        if !zero_order_moment.is_finite() {
            return Err(ShortTermError::ZeroOrderMoment {
                value: zero_order_moment,
            });
        }
        if !second_order_moment.is_finite() {
            return Err(ShortTermError::SecondOrderMoment {
                value: second_order_moment,
            });
        }
        if !(duration_s.is_finite() && duration_s > 0.0) {
            return Err(ShortTermError::Duration { value: duration_s });
        }
        let (m0, m2) = (zero_order_moment.max(0.0), second_order_moment.max(0.0));
        // N = D/Tz = D·√(m2/m0)/(2π), 0 when either moment is.
        let cycles = if m0 > 0.0 && m2 > 0.0 {
            duration_s * (m2 / m0).sqrt() / (2.0 * PI)
        } else {
            0.0
        };
        Ok(Self {
            zero_order_moment: m0,
            second_order_moment: m2,
            cycles,
        })
    }

    /// m0, in u².
    pub fn zero_order_moment(&self) -> f64 {
        self.zero_order_moment
    }

    /// m2, in u²/s².
    pub fn second_order_moment(&self) -> f64 {
        self.second_order_moment
    }

    /// √m0, in u.
    pub fn standard_deviation(&self) -> f64 {
        self.zero_order_moment.sqrt()
    }

    /// 2√m0, in u (the significant double amplitude 4√m0 is not reported).
    pub fn significant_amplitude(&self) -> f64 {
        2.0 * self.zero_order_moment.sqrt()
    }

    /// Tz = 2π√(m0/m2) in encounter time, in s; `None` when m0 or m2 is 0.
    pub fn zero_upcrossing_period_s(&self) -> Option<f64> {
        (self.zero_order_moment > 0.0 && self.second_order_moment > 0.0)
            .then(|| 2.0 * PI * (self.zero_order_moment / self.second_order_moment).sqrt())
    }

    /// N = D/Tz, the expected number of cycles in the duration (0 without cycles).
    pub fn cycles_in_duration(&self) -> f64 {
        self.cycles
    }

    /// √(2m0·ln N), in u: the mode of the maximum, P(max ≤ it) = e⁻¹; `None` when N ≤ 1.
    pub fn most_probable_maximum(&self) -> Option<f64> {
        (self.cycles > 1.0).then(|| (2.0 * self.zero_order_moment * self.cycles.ln()).sqrt())
    }

    /// √m0·(√(2 ln N) + γ_E/√(2 ln N)), in u; `None` when N ≤ 1.
    pub fn expected_maximum(&self) -> Option<f64> {
        (self.cycles > 1.0).then(|| {
            let root = (2.0 * self.cycles.ln()).sqrt();
            self.zero_order_moment.sqrt() * (root + EULER_MASCHERONI / root)
        })
    }

    /// exp(−x²/(2m0)) at `level` x (u): the probability that a cycle's amplitude exceeds it;
    /// 1 at and below 0 (amplitudes are not negative).
    pub fn exceedance_probability_per_cycle(&self, level: f64) -> f64 {
        if level.is_nan() || level <= 0.0 {
            return 1.0;
        }
        (-level * level / (2.0 * self.zero_order_moment)).exp()
    }

    /// 1 − exp(−N·exp(−x²/(2m0))) at `level` x (u): the probability that it is exceeded at
    /// least once in the duration.
    pub fn probability_exceeded_in_duration(&self, level: f64) -> f64 {
        -(-self.cycles * self.exceedance_probability_per_cycle(level)).exp_m1()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{assert_abs_diff_eq, assert_relative_eq};

    #[test]
    fn t15_three_hours_of_a_ten_second_response() {
        // T15: m0 = 1, Tz = 10 s → m2 = (2π/10)², 3 h: N = 10 800/10 = 1 080,
        // MPM = √(2 ln 1080) = 3.737570, expected maximum = 3.737570 + γ_E/3.737570 = 3.892006,
        // P(max ≤ MPM) = exp(−N·e^{−ln N}) = e⁻¹ = 0.367879.
        let m2 = (2.0 * PI / 10.0_f64).powi(2);
        let stats = ShortTermStatistics::new(1.0, m2, 3.0 * 3600.0).unwrap();
        assert_relative_eq!(stats.cycles_in_duration(), 1080.0, max_relative = 1e-12);
        assert_relative_eq!(
            stats.zero_upcrossing_period_s().unwrap(),
            10.0,
            max_relative = 1e-12
        );
        let mpm = stats.most_probable_maximum().unwrap();
        assert_abs_diff_eq!(mpm, 3.737570, epsilon = 1e-6);
        assert_abs_diff_eq!(stats.expected_maximum().unwrap(), 3.892006, epsilon = 1e-6);
        assert_abs_diff_eq!(
            1.0 - stats.probability_exceeded_in_duration(mpm),
            0.367879,
            epsilon = 1e-6
        );
        assert_relative_eq!(
            stats.exceedance_probability_per_cycle(mpm),
            1.0 / 1080.0,
            max_relative = 1e-12
        );
        assert_eq!(stats.standard_deviation(), 1.0);
        assert_eq!(stats.significant_amplitude(), 2.0);
    }

    #[test]
    fn scaling_the_response_scales_levels_and_keeps_probabilities() {
        // Y → cY: m0, m2 × c²; Tz and N unchanged, maxima × c, exceedance of c·x unchanged.
        let (m0, m2, c) = (0.3, 0.12, 2.5);
        let base = ShortTermStatistics::new(m0, m2, 7200.0).unwrap();
        let scaled = ShortTermStatistics::new(c * c * m0, c * c * m2, 7200.0).unwrap();
        assert_relative_eq!(
            scaled.cycles_in_duration(),
            base.cycles_in_duration(),
            max_relative = 1e-14
        );
        assert_relative_eq!(
            scaled.most_probable_maximum().unwrap(),
            c * base.most_probable_maximum().unwrap(),
            max_relative = 1e-14
        );
        assert_relative_eq!(
            scaled.exceedance_probability_per_cycle(c * 0.9),
            base.exceedance_probability_per_cycle(0.9),
            max_relative = 1e-14
        );
    }

    #[test]
    fn without_cycles_the_maxima_are_absent() {
        // Tz = 10 s over 10 s: N = 1 → no maxima (ln N = 0); a zero response has no Tz,
        // no cycles and is never exceeded.
        let m2 = (2.0 * PI / 10.0_f64).powi(2);
        let one = ShortTermStatistics::new(1.0, m2, 10.0).unwrap();
        assert_relative_eq!(one.cycles_in_duration(), 1.0, max_relative = 1e-12);
        assert_eq!(
            (one.most_probable_maximum(), one.expected_maximum()),
            (None, None)
        );
        let zero = ShortTermStatistics::new(-1e-20, 0.0, 3600.0).unwrap();
        assert_eq!(zero.zero_order_moment(), 0.0);
        assert_eq!(zero.zero_upcrossing_period_s(), None);
        assert_eq!(zero.cycles_in_duration(), 0.0);
        assert_eq!(zero.exceedance_probability_per_cycle(0.5), 0.0);
        assert_eq!(zero.probability_exceeded_in_duration(0.5), 0.0);
        assert_eq!(one.exceedance_probability_per_cycle(-1.0), 1.0);
    }

    #[test]
    fn non_finite_inputs_are_refused() {
        assert!(matches!(
            ShortTermStatistics::new(f64::NAN, 1.0, 1.0),
            Err(ShortTermError::ZeroOrderMoment { .. })
        ));
        assert!(matches!(
            ShortTermStatistics::new(1.0, f64::INFINITY, 1.0),
            Err(ShortTermError::SecondOrderMoment { .. })
        ));
        assert_eq!(
            ShortTermStatistics::new(1.0, 1.0, 0.0),
            Err(ShortTermError::Duration { value: 0.0 })
        );
    }
}
