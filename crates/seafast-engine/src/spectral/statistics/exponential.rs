//! The exponential of the long-term sums (`docs/spectral-method.md` §13 step 5), written so
//! that a loop over cells vectorises: no branch and no call.
//!
//! A long-term solve takes thousands of `π_c·e^{−k_c·t}` per response; the platform's `exp`
//! is a call per value, so a loop around it runs one value at a time. This one is the
//! table-driven reduction of Tang (ACM TOMS 15, 1989), as in most libraries' `exp`:
//!
//! ```text
//! n = round(64·x/ln 2) = 64·m + j (0 ≤ j < 64),   r = x − n·ln 2/64 ∈ [−ln 2/128, ln 2/128]
//! e^x = 2^m · 2^{j/64} · e^r,   e^r = 1 + r + r²/2 + … + r⁶/720   (remainder below 3·10⁻²⁰)
//! ```
//!
//! with ln 2/64 in two parts (n times the first is exact), round-to-nearest by adding and
//! subtracting 1.5·2⁵² (whose last bits then hold n), and the 64 values 2^{j/64} correctly
//! rounded in a table. Only x ≤ 0 is needed (every term decays), so 2^m is built as
//! 2^{m+64}·2⁻⁶⁴, whose first factor is normal down to the smallest subnormal result: those
//! are rounded once, and below −745.13 the result is 0. Relative error within 1 ulp of the
//! exact value, so within 2 ulp of the platform's (the tests compare it with `f64::exp`).

/// 1.5·2⁵²: adding it rounds any |y| < 2⁵¹ to an integer, held in the sum's low bits.
const ROUNDING_SHIFT: f64 = 6_755_399_441_055_744.0;
/// The bits of [`ROUNDING_SHIFT`]: the sum's bits less these are n.
const ROUNDING_SHIFT_BITS: i64 = 0x4338_0000_0000_0000;
/// Table steps per octave.
const STEPS: f64 = 64.0;
/// The high part of ln 2/64, with 26 significant bits so that n·high is exact for |n| < 2²⁷.
const LN_2_STEP_HIGH: f64 = 0.6931471803691238 / STEPS;
/// ln 2/64 − [`LN_2_STEP_HIGH`].
const LN_2_STEP_LOW: f64 = 1.9082149292705877e-10 / STEPS;
/// Below this e^x rounds to 0 (it is under half the smallest subnormal, e^−745.13).
const LOWEST: f64 = -746.0;
/// The biased exponent of 1.0.
const EXPONENT_BIAS: i64 = 1023;
/// Where the exponent field of an f64 starts.
const MANTISSA_BITS: u32 = 52;
/// 2^m is built as 2^{m+OFFSET}·2^{−OFFSET}: m ≥ −1077 then gives a normal first factor.
const OFFSET: i64 = 64;
/// 2⁻⁶⁴.
const INVERSE_OFFSET_POWER: f64 = 1.0 / 18_446_744_073_709_551_616.0;

/// 2^{j/64} for j = 0 … 63, each the double nearest the exact value.
const POWERS: [f64; 64] = [
    1.0,
    1.0108892860517005,
    1.0218971486541166,
    1.0330248790212284,
    1.0442737824274138,
    1.0556451783605572,
    1.0671404006768237,
    1.0787607977571199,
    1.0905077326652577,
    1.102382583307841,
    1.1143867425958924,
    1.1265216186082418,
    1.1387886347566916,
    1.1511892299529827,
    1.1637248587775775,
    1.1763969916502812,
    1.189207115002721,
    1.202156731452703,
    1.215247359980469,
    1.22848053610687,
    1.241857812073484,
    1.255380757024691,
    1.2690509571917332,
    1.2828700160787783,
    1.2968395546510096,
    1.3109612115247644,
    1.3252366431597413,
    1.339667524053303,
    1.3542555469368927,
    1.3690024229745905,
    1.383909881963832,
    1.3989796725383112,
    std::f64::consts::SQRT_2,
    1.42961333839197,
    1.4451808069770467,
    1.460917794180647,
    1.4768261459394993,
    1.4929077282912648,
    1.5091644275934228,
    1.5255981507445384,
    1.5422108254079407,
    1.559004400237837,
    1.5759808451078865,
    1.593142151342267,
    1.6104903319492543,
    1.6280274218573478,
    1.645755478153965,
    1.6636765803267364,
    1.681792830507429,
    1.7001063537185235,
    1.718619298122478,
    1.7373338352737062,
    1.7562521603732995,
    1.7753764925265212,
    1.7947090750031072,
    1.8142521755003989,
    1.8340080864093424,
    1.8539791250833855,
    1.8741676341103,
    1.8945759815869656,
    1.9152065613971474,
    1.9360617934922943,
    1.9571441241754002,
    1.978456026387951,
];

/// `weight·e^x` for x ≤ 0 (a positive x is taken as 0) and |weight| < 2⁹⁵⁹ (10²⁸⁸): 0 when
/// the product is below half the smallest subnormal, NaN for NaN; within 1.5 ulp of the
/// exact product when that is normal. The weight meets 2^{m+64} while e^r is approximated,
/// so that a sum of weighted terms takes no longer than one of e^x alone.
#[inline(always)]
pub fn weighted_exp(weight: f64, x: f64) -> f64 {
    // Comparisons rather than `clamp`, which would branch on NaN (kept here: NaN < a is false).
    let x = if x < LOWEST { LOWEST } else { x };
    let x = if x > 0.0 { 0.0 } else { x };
    let shifted = x * (STEPS * std::f64::consts::LOG2_E) + ROUNDING_SHIFT;
    let n = shifted - ROUNDING_SHIFT;
    let steps = (shifted.to_bits() as i64).wrapping_sub(ROUNDING_SHIFT_BITS);
    let (octave, step) = (steps >> 6, (steps & 63) as usize);
    // weight·2^{m+64}, exact while normal (m + 64 ≤ 64).
    let power = f64::from_bits(((octave + OFFSET + EXPONENT_BIAS) as u64) << MANTISSA_BITS);
    let factor = POWERS[step] * (power * weight);
    let r = (x - n * LN_2_STEP_HIGH) - n * LN_2_STEP_LOW;
    // e^r − 1 by Estrin's scheme, whose steps run side by side.
    let square = r * r;
    let low = 0.5 + r * (1.0 / 6.0);
    let high = (1.0 / 24.0 + r * (1.0 / 120.0)) + square * (1.0 / 720.0);
    let excess = r + square * (low + square * high);
    (factor + factor * excess) * INVERSE_OFFSET_POWER
}

/// e^x for x ≤ 0 (a positive x is taken as 0, giving 1): 0 below −745.2, NaN for NaN;
/// within 1 ulp of the exact value, subnormal results rounded once.
#[inline(always)]
pub fn exp_non_positive(x: f64) -> f64 {
    weighted_exp(1.0, x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The distance in units in the last place between two positive finite values (their
    /// bit patterns are ordered as the values are).
    fn ulps(a: f64, b: f64) -> u64 {
        a.to_bits().abs_diff(b.to_bits())
    }

    #[test]
    fn the_table_holds_the_powers_of_two() {
        // 2^{0/64} = 1 and 2^{32/64} = √2 exactly as rounded; each entry within 1 ulp of
        // std's exp2 (its own error below 1 ulp).
        assert_eq!(POWERS[0], 1.0);
        assert_eq!(POWERS[32], std::f64::consts::SQRT_2);
        for (j, &power) in POWERS.iter().enumerate() {
            assert!(ulps(power, (j as f64 / STEPS).exp2()) <= 1, "2^({j}/64)");
        }
    }

    #[test]
    fn it_is_within_two_ulp_of_std_over_the_normal_range() {
        // 200 001 points evenly over [−708, 0] (every normal result), plus the small
        // arguments near 0 where r = x and the approximation alone decides.
        let count = 200_000;
        let points = (0..=count)
            .map(|i| -708.0 * f64::from(i) / f64::from(count))
            .chain((0..=2000).map(|i| -f64::from(i) * 1e-4))
            .chain([
                -0.0,
                -1e-300,
                -f64::MIN_POSITIVE,
                -0.5 * std::f64::consts::LN_2,
            ]);
        for x in points {
            let (fast, reference) = (exp_non_positive(x), x.exp());
            assert!(
                ulps(fast, reference) <= 2,
                "exp({x}) = {fast}, std gives {reference}"
            );
        }
        assert_eq!(exp_non_positive(0.0), 1.0);
        // e⁻¹ = 0.36787944117144233 (to 17 digits).
        assert!(ulps(exp_non_positive(-1.0), 0.367_879_441_171_442_33) <= 1);
    }

    #[test]
    fn subnormal_results_underflow_gradually_then_to_zero() {
        // Below −708.4 the results are subnormal: within 2 of the smallest subnormal
        // (4.9·10⁻³²⁴) of std's; below −745.14 (half the smallest) they are 0.
        let smallest = f64::from_bits(1);
        for i in 0..=4000 {
            let x = -708.4 - 36.7 * f64::from(i) / 4000.0;
            let (fast, reference) = (exp_non_positive(x), x.exp());
            assert!(
                (fast - reference).abs() <= 2.0 * smallest,
                "exp({x}) = {fast:e}, std gives {reference:e}"
            );
        }
        assert!(exp_non_positive(-745.0) > 0.0);
        for x in [-745.2, -746.0, -1e4, -1e300, f64::NEG_INFINITY] {
            assert_eq!(exp_non_positive(x), 0.0, "exp({x})");
        }
    }

    #[test]
    fn a_weighted_exponential_is_within_three_ulp_of_the_product_with_std() {
        // w·e^x (within 1.5 ulp of the exact product) against w·std's e^x (two roundings,
        // itself up to about 1 ulp off): weights over 350 decades, arguments over the
        // normal range.
        for i in 0..=20_000 {
            let x = -700.0 * f64::from(i) / 20_000.0;
            for weight in [1.0, 0.3, 7.5e-9, 2.0e-150, 3.0e200] {
                let (fast, reference) = (weighted_exp(weight, x), weight * x.exp());
                if reference.is_normal() {
                    assert!(
                        ulps(fast, reference) <= 3,
                        "{weight}·exp({x}) = {fast:e}, std gives {reference:e}"
                    );
                }
            }
        }
        // 10⁻¹⁵⁰·e⁻⁷⁰⁰ ≈ 10⁻⁴⁵⁴ is far below the smallest subnormal (4.9·10⁻³²⁴).
        assert_eq!(weighted_exp(1e-150, -700.0), 0.0);
    }

    #[test]
    fn positive_arguments_give_one_and_nan_stays_nan() {
        for x in [1e-300, 0.5, 709.0, f64::INFINITY] {
            assert_eq!(exp_non_positive(x), 1.0, "exp({x})");
        }
        assert!(exp_non_positive(f64::NAN).is_nan());
    }
}
