//! Long-term statistics of a linear response over the cells of a wave climate
//! (`docs/spectral-method.md` §8, §13 step 5).
//!
//! A cell c has probability p_c and response moments m0_c, m2_c; its up-crossing rate is
//! `ν_c = √(m2_c/m0_c)/(2π)`. With `k_c = 1/(2m0_c)`:
//!
//! ```text
//! cycles (default):  Q(x) = Σ p_c ν_c e^{−k_c x²} / Σ p_c ν_c                          (S22)
//! time:              Q(x) = Σ p_c e^{−k_c x²} / Σ p_c
//! n(x) = Y_s·Σ p_c ν_c e^{−k_c x²},  Y_s = 365.25·86 400 s                               (S23)
//! design value x_q: Q(x_q) = q;   return period T_R: n(x)·T_R = 1, i.e. Q_cycles(x) = 1/(T_R·n(0))
//! cycles_per_year = n(0),  mean zero up-crossing period = Σ p_c / Σ p_c ν_c
//! share_c(x) = p_c ν_c e^{−k_c x²} / Σ (…)                  (of the expected exceedances)
//! ```
//!
//! Cells with `m0_c ≤ 10⁻³⁰·max m0` carry no response cycles and are left out of every sum.
//!
//! **Solve** (§13 step 5): with π_c the normalised weights (p_c ν_c or p_c over their sum) and
//! L the cell of largest m0, `Q(x) ≤ e^{−x²/(2m0_L)}` and `Q(x) ≥ π_L e^{−x²/(2m0_L)}`, so x_q
//! lies in `[√(2m0_L ln(π_L/q)), √(2m0_L ln(1/q))]` (the lower end 0 when π_L ≤ q). After one
//! evaluation at the lower end, cells whose term is below 10⁻¹⁰ of L's are dropped: their
//! ratio to L's term only falls as x grows (k_c ≥ k_L). The Newton iteration on
//! `ln Q − ln q` runs in `t = x²`, where `ln Σ π_c e^{−k_c t}` is convex and decreasing, so
//! Newton from the lower end climbs to the root without overshooting; a bisection step
//! guards every iterate inside the bracket. It stops at `|ln Q(x) − ln q| ≤ 10⁻⁹`; the drop
//! fraction is 10⁻¹⁰, or 10⁻⁷/n for n > 1 000 cells, so the dropped terms add at most 10⁻⁷ of
//! Q and `|Q(x_q)/q − 1| ≤ 10⁻⁶` holds with margin. L is taken among the cells of non-zero
//! weight (a cell without cycles has no weight under cycle weighting), which only tightens
//! the bracket.
//!
//! [`LongTermWorkspace`] holds the per-cell arrays so that one response after another is
//! solved without allocating.

use std::f64::consts::PI;
use std::fmt;
use std::ops::Deref;

/// A term e⁻⁴⁰ (4·10⁻¹⁸) below the largest of its kind is negligible in any sum over cells.
const NEGLIGIBLE_EXPONENT: f64 = 40.0;

/// Seconds in a year, Y_s = 365.25·86 400 s.
pub const SECONDS_PER_YEAR: f64 = 365.25 * 86_400.0;
/// A cell with m0 at most this fraction of the largest cell m0 is left out.
pub const NEGLIGIBLE_ZERO_ORDER_MOMENT_FRACTION: f64 = 1.0e-30;
/// The number of contributions reported.
pub const CONTRIBUTION_COUNT: usize = 5;

/// Cells whose term at the lower bracket end is below this fraction of the largest-m0 cell's
/// term are dropped from the solve (§13 step 5).
const DROP_FRACTION: f64 = 1.0e-10;
/// The dropped terms may add at most this fraction of Q.
const DROPPED_SHARE: f64 = 1.0e-7;
/// The solve stops when |ln Q(x) − ln q| is at most this.
const SOLVE_TOLERANCE: f64 = 1.0e-9;
/// Newton and bisection steps before the bracket's midpoint is taken as the answer.
const MAX_SOLVE_STEPS: usize = 200;

/// How cycles in different cells are weighted in Q (§8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Weighting {
    /// By the number of response cycles, p_c ν_c (the default).
    #[default]
    Cycles,
    /// By the time in each cell, p_c.
    Time,
}

impl Weighting {
    /// Its name on the wire (`cycles`, `time`).
    pub const fn name(self) -> &'static str {
        match self {
            Weighting::Cycles => "cycles",
            Weighting::Time => "time",
        }
    }
}

/// One response's cells, structure-of-arrays: three slices of equal length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellMoments<'a> {
    /// p_c, each finite and ≥ 0 (they need not sum to 1: Q is normalised, n(x) is not).
    pub probabilities: &'a [f64],
    /// m0_c, in u² (u the response's unit), each finite.
    pub zero_order_moments: &'a [f64],
    /// m2_c over encounter frequency, in u²/s², each finite.
    pub second_order_moments: &'a [f64],
}

/// Which per-cell input a rejection is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CellQuantity {
    /// p_c.
    Probability,
    /// m0_c.
    ZeroOrderMoment,
    /// m2_c.
    SecondOrderMoment,
}

impl fmt::Display for CellQuantity {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(match self {
            CellQuantity::Probability => "probability",
            CellQuantity::ZeroOrderMoment => "m0",
            CellQuantity::SecondOrderMoment => "m2",
        })
    }
}

/// Why a long-term quantity could not be formed, naming the input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LongTermError {
    /// The three slices differ in length.
    CellCount {
        /// The number of probabilities.
        probabilities: usize,
        /// The number of m0 values.
        zero_order_moments: usize,
        /// The number of m2 values.
        second_order_moments: usize,
    },
    /// A cell's value is not finite, or a probability is negative.
    Cell {
        /// The cell's position.
        cell: usize,
        /// Which value.
        quantity: CellQuantity,
    },
    /// The exceedance probability per cycle is not in (0, 1].
    ExceedanceProbability {
        /// The value given.
        value: f64,
    },
    /// The return period is not a finite number of years greater than 0.
    ReturnPeriod {
        /// The value given, in years.
        value: f64,
    },
    /// A return period was asked of a time-weighted distribution (§8: cycles only).
    ReturnPeriodNeedsCycleWeighting,
}

impl fmt::Display for LongTermError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            LongTermError::CellCount {
                probabilities,
                zero_order_moments,
                second_order_moments,
            } => write!(
                formatter,
                "the cells have {probabilities} probabilities, {zero_order_moments} m0 and \
                 {second_order_moments} m2 values; they must be as many"
            ),
            LongTermError::Cell { cell, quantity } => match quantity {
                CellQuantity::Probability => write!(
                    formatter,
                    "the probability of cell {cell} must be a finite number greater than or \
                     equal to 0"
                ),
                _ => write!(
                    formatter,
                    "the {quantity} of cell {cell} must be a finite number"
                ),
            },
            LongTermError::ExceedanceProbability { value } => write!(
                formatter,
                "the exceedance probability per cycle must be greater than 0 and at most 1 \
                 (got {value})"
            ),
            LongTermError::ReturnPeriod { value } => write!(
                formatter,
                "the return period must be a finite number of years greater than 0 (got {value})"
            ),
            LongTermError::ReturnPeriodNeedsCycleWeighting => {
                formatter.write_str("a return period needs weighting by cycles, not by time")
            }
        }
    }
}

impl std::error::Error for LongTermError {}

/// The share of the expected exceedances one cell carries at a level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contribution {
    /// The cell's position in the [`CellMoments`] slices.
    pub cell: usize,
    /// Its share, in [0, 1].
    pub share: f64,
}

/// The largest contributions at a level, largest first (equal shares: lower cell first); up
/// to five.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TopContributions {
    entries: [Contribution; CONTRIBUTION_COUNT],
    len: usize,
}

impl Deref for TopContributions {
    type Target = [Contribution];

    fn deref(&self) -> &[Contribution] {
        &self.entries[..self.len]
    }
}

impl TopContributions {
    const EMPTY: Self = Self {
        entries: [Contribution {
            cell: 0,
            share: 0.0,
        }; CONTRIBUTION_COUNT],
        len: 0,
    };

    /// Keeps `candidate` if it is among the five largest so far; candidates come in cell
    /// order, so an equal one never displaces an earlier cell.
    fn offer(&mut self, candidate: Contribution) {
        if self.len == CONTRIBUTION_COUNT && candidate.share <= self.entries[self.len - 1].share {
            return;
        }
        let position =
            self.entries[..self.len].partition_point(|kept| kept.share >= candidate.share);
        let last = self.len.min(CONTRIBUTION_COUNT - 1);
        self.entries.copy_within(position..last, position + 1);
        self.entries[position] = candidate;
        self.len = (self.len + 1).min(CONTRIBUTION_COUNT);
    }

    fn normalise(&mut self, total: f64) {
        for entry in &mut self.entries[..self.len] {
            entry.share /= total;
        }
    }
}

/// Q, n and the contributions at one level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelStatistics {
    /// Q(x) by the distribution's weighting.
    pub exceedance_probability_per_cycle: f64,
    /// n(x), the expected up-crossings of x per year.
    pub upcrossings_per_year: f64,
    /// The top five shares of the expected exceedances.
    pub contributions: TopContributions,
}

/// The level reached once in a return period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReturnPeriodLevel {
    /// x with n(x)·T_R = 1, in u (0 when fewer than one cycle is expected in T_R).
    pub level: f64,
    /// The per-cycle probability it corresponds to, `q = 1/(T_R·n(0))` (at most 1).
    pub equivalent_exceedance_probability_per_cycle: f64,
}

/// Reusable per-cell arrays of the long-term solve.
#[derive(Debug, Clone, Default)]
pub struct LongTermWorkspace {
    /// The kept cells' positions in the input.
    cell: Vec<usize>,
    /// p_c.
    probability: Vec<f64>,
    /// p_c ν_c, in 1/s.
    rate: Vec<f64>,
    /// π_c, the normalised weight of the weighting.
    weight: Vec<f64>,
    /// k_c = 1/(2m0_c), in 1/u².
    decay: Vec<f64>,
    /// The solve's cells after dropping: π_c and k_c.
    active_weight: Vec<f64>,
    active_decay: Vec<f64>,
    /// The active cells' terms π_c·e^{−k_c t} at the solve's current t.
    terms: Vec<f64>,
}

impl LongTermWorkspace {
    /// The exponent k_c·t above which a kept cell's terms at t = x² are below e⁻⁴⁰ (4·10⁻¹⁸)
    /// of the terms of the cell of smallest k_c, whatever its weight and rate: such cells add
    /// at most 10⁻¹⁴ of any sum over a climate's cells, so [`LongTermDistribution::at_level`]
    /// skips their exponentials. ∞ when no cell carries weight.
    fn negligible_exponent(&self, t: f64) -> f64 {
        let Some(slowest) = (0..self.cell.len())
            .filter(|&i| self.weight[i] > 0.0 && self.rate[i] > 0.0)
            .min_by(|&a, &b| self.decay[a].total_cmp(&self.decay[b]))
        else {
            return f64::INFINITY;
        };
        let largest = |values: &[f64]| values.iter().copied().fold(0.0, f64::max);
        let ratio = (largest(&self.weight) / self.weight[slowest])
            .max(largest(&self.rate) / self.rate[slowest]);
        self.decay[slowest] * t + ratio.ln() + NEGLIGIBLE_EXPONENT
    }

    /// An empty workspace.
    pub fn new() -> Self {
        Self::default()
    }

    /// The long-term distribution of one response's `cells` under `weighting`, in this
    /// workspace's arrays (reused, not reallocated, once large enough).
    pub fn distribution(
        &mut self,
        cells: CellMoments<'_>,
        weighting: Weighting,
    ) -> Result<LongTermDistribution<'_>, LongTermError> {
        let CellMoments {
            probabilities,
            zero_order_moments,
            second_order_moments,
        } = cells;
        let count = probabilities.len();
        if zero_order_moments.len() != count || second_order_moments.len() != count {
            return Err(LongTermError::CellCount {
                probabilities: count,
                zero_order_moments: zero_order_moments.len(),
                second_order_moments: second_order_moments.len(),
            });
        }
        let mut largest_moment: f64 = 0.0;
        for cell in 0..count {
            let invalid = |quantity| Err(LongTermError::Cell { cell, quantity });
            if !(probabilities[cell].is_finite() && probabilities[cell] >= 0.0) {
                return invalid(CellQuantity::Probability);
            }
            if !zero_order_moments[cell].is_finite() {
                return invalid(CellQuantity::ZeroOrderMoment);
            }
            if !second_order_moments[cell].is_finite() {
                return invalid(CellQuantity::SecondOrderMoment);
            }
            largest_moment = largest_moment.max(zero_order_moments[cell]);
        }
        for buffer in [
            &mut self.probability,
            &mut self.rate,
            &mut self.weight,
            &mut self.decay,
        ] {
            buffer.clear();
        }
        self.cell.clear();
        let threshold = NEGLIGIBLE_ZERO_ORDER_MOMENT_FRACTION * largest_moment;
        let (mut total_probability, mut total_rate) = (0.0, 0.0);
        for cell in 0..count {
            let (p, m0) = (probabilities[cell], zero_order_moments[cell]);
            // Negative m2 is rounding of a zero (its cell then has no cycles).
            let m2 = second_order_moments[cell].max(0.0);
            if p <= 0.0 || m0 <= threshold {
                continue;
            }
            let rate = p * (m2 / m0).sqrt() / (2.0 * PI);
            self.cell.push(cell);
            self.probability.push(p);
            self.rate.push(rate);
            self.decay.push(0.5 / m0);
            total_probability += p;
            total_rate += rate;
        }
        let (source, total) = match weighting {
            Weighting::Cycles => (&self.rate, total_rate),
            Weighting::Time => (&self.probability, total_probability),
        };
        let scale = if total > 0.0 { 1.0 / total } else { 0.0 };
        self.weight.extend(source.iter().map(|value| value * scale));
        Ok(LongTermDistribution {
            workspace: self,
            weighting,
            total_probability,
            total_rate,
        })
    }
}

/// The long-term distribution of one response's cycle amplitudes (levels in the response's
/// unit u).
#[derive(Debug)]
pub struct LongTermDistribution<'w> {
    workspace: &'w mut LongTermWorkspace,
    weighting: Weighting,
    total_probability: f64,
    total_rate: f64,
}

impl LongTermDistribution<'_> {
    /// Its weighting.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The number of cells kept (m0 above 10⁻³⁰ of the largest, probability above 0).
    pub fn kept_cell_count(&self) -> usize {
        self.workspace.cell.len()
    }

    /// n(0) = Y_s·Σ p_c ν_c, the response's cycles per year.
    pub fn cycles_per_year(&self) -> f64 {
        SECONDS_PER_YEAR * self.total_rate
    }

    /// Σ p_c / Σ p_c ν_c, in s; `None` without cycles.
    pub fn mean_zero_upcrossing_period_s(&self) -> Option<f64> {
        (self.total_rate > 0.0).then(|| self.total_probability / self.total_rate)
    }

    /// Q(x) at `level` x (u) by the weighting: 1 at and below 0; 0 above 0 when no cell has
    /// weight.
    pub fn exceedance_probability(&self, level: f64) -> f64 {
        if level.is_nan() || level <= 0.0 {
            return 1.0;
        }
        decayed_sum(&self.workspace.weight, &self.workspace.decay, level * level).min(1.0)
    }

    /// n(x) at `level` x (u), the expected up-crossings per year (n(0) at and below 0).
    pub fn upcrossings_per_year(&self, level: f64) -> f64 {
        let t = level.max(0.0).powi(2);
        SECONDS_PER_YEAR * decayed_sum(&self.workspace.rate, &self.workspace.decay, t)
    }

    /// Q(x), n(x) and the top five contributions at `level` x (u), in one pass over the cells.
    pub fn at_level(&self, level: f64) -> LevelStatistics {
        let t = level.max(0.0).powi(2);
        let workspace = &*self.workspace;
        let (mut weighted, mut rated) = (0.0, 0.0);
        let mut contributions = TopContributions::EMPTY;
        let skip_above = workspace.negligible_exponent(t);
        for i in 0..workspace.cell.len() {
            if workspace.decay[i] * t > skip_above {
                continue;
            }
            let decay = (-workspace.decay[i] * t).exp();
            weighted += workspace.weight[i] * decay;
            let term = workspace.rate[i] * decay;
            rated += term;
            contributions.offer(Contribution {
                cell: workspace.cell[i],
                share: term,
            });
        }
        // Far out every term can underflow; the shares are then found relative to the
        // largest exponent instead.
        if rated < f64::MIN_POSITIVE * 1e20 {
            contributions = self.contributions_in_logs(t);
        } else {
            contributions.normalise(rated);
        }
        LevelStatistics {
            exceedance_probability_per_cycle: if level > 0.0 { weighted.min(1.0) } else { 1.0 },
            upcrossings_per_year: SECONDS_PER_YEAR * rated,
            contributions,
        }
    }

    /// The shares at t = x² from `ln(p_c ν_c) − k_c t`, shifted by their maximum.
    fn contributions_in_logs(&self, t: f64) -> TopContributions {
        let workspace = &*self.workspace;
        let exponent = |i: usize| workspace.rate[i].ln() - workspace.decay[i] * t;
        let largest = (0..workspace.cell.len())
            .filter(|&i| workspace.rate[i] > 0.0)
            .map(exponent)
            .fold(f64::NEG_INFINITY, f64::max);
        let mut contributions = TopContributions::EMPTY;
        if largest == f64::NEG_INFINITY {
            return contributions;
        }
        let mut total = 0.0;
        for i in (0..workspace.cell.len()).filter(|&i| workspace.rate[i] > 0.0) {
            let term = (exponent(i) - largest).exp();
            total += term;
            contributions.offer(Contribution {
                cell: workspace.cell[i],
                share: term,
            });
        }
        contributions.normalise(total);
        contributions
    }

    /// The design value x_q (u) with Q(x_q) = `exceedance_probability` q, q in (0, 1]; 0 when
    /// q = 1 or no cell has weight.
    pub fn design_value(&mut self, exceedance_probability: f64) -> Result<f64, LongTermError> {
        let q = exceedance_probability;
        if !(q > 0.0 && q <= 1.0) {
            return Err(LongTermError::ExceedanceProbability { value: q });
        }
        let workspace = &mut *self.workspace;
        // L: the weighted cell of largest m0 (smallest k), the heavier of equals.
        let Some(largest) = (0..workspace.cell.len())
            .filter(|&i| workspace.weight[i] > 0.0)
            .min_by(|&a, &b| {
                workspace.decay[a]
                    .total_cmp(&workspace.decay[b])
                    .then(workspace.weight[b].total_cmp(&workspace.weight[a]))
            })
        else {
            return Ok(0.0);
        };
        if q == 1.0 {
            return Ok(0.0);
        }
        let (weight_l, decay_l) = (workspace.weight[largest], workspace.decay[largest]);
        let upper = (1.0 / q).ln() / decay_l;
        let lower = if weight_l > q {
            (weight_l / q).ln() / decay_l
        } else {
            0.0
        };
        // Cells whose term falls below `fraction` of L's are dropped wherever t is known to lie
        // below the root (their ratio to L's term only falls as t grows); the fraction also
        // bounds the dropped sum for very many cells.
        let fraction = DROP_FRACTION.min(DROPPED_SHARE / workspace.cell.len() as f64);
        // Every weight is at most the largest, so a cell with k_c·t above
        // ln(largest weight/(fraction·L's term)) is dropped at the lower end without its
        // exponential: most cells of a climate are screened out so.
        let largest_weight = workspace.weight.iter().copied().fold(0.0, f64::max);
        let screen = (largest_weight / (fraction * weight_l)).ln() + decay_l * lower;
        workspace.active_weight.clear();
        workspace.active_decay.clear();
        for i in 0..workspace.cell.len() {
            let (weight, decay) = (workspace.weight[i], workspace.decay[i]);
            if weight > 0.0 && decay * lower <= screen {
                workspace.active_weight.push(weight);
                workspace.active_decay.push(decay);
            }
        }
        let slowest = Term {
            weight: weight_l,
            decay: decay_l,
        };
        Ok(solve_squared_level(workspace, slowest, fraction, q.ln(), (lower, upper)).sqrt())
    }

    /// The level x (u) with n(x)·`return_period_years` = 1 (cycles weighting only), and the
    /// per-cycle probability `1/(T_R·n(0))` it corresponds to.
    pub fn return_period_level(
        &mut self,
        return_period_years: f64,
    ) -> Result<ReturnPeriodLevel, LongTermError> {
        if self.weighting != Weighting::Cycles {
            return Err(LongTermError::ReturnPeriodNeedsCycleWeighting);
        }
        if !(return_period_years.is_finite() && return_period_years > 0.0) {
            return Err(LongTermError::ReturnPeriod {
                value: return_period_years,
            });
        }
        let expected_cycles = return_period_years * self.cycles_per_year();
        if expected_cycles <= 1.0 {
            return Ok(ReturnPeriodLevel {
                level: 0.0,
                equivalent_exceedance_probability_per_cycle: 1.0,
            });
        }
        let q = 1.0 / expected_cycles;
        Ok(ReturnPeriodLevel {
            level: self.design_value(q)?,
            equivalent_exceedance_probability_per_cycle: q,
        })
    }
}

/// `Σ_c factor_c·e^{−k_c t}` at t = x².
fn decayed_sum(factors: &[f64], decays: &[f64], t: f64) -> f64 {
    factors
        .iter()
        .zip(decays)
        .map(|(factor, decay)| factor * (-decay * t).exp())
        .sum()
}

/// One cell's normalised weight π_c and decay k_c (1/u²).
#[derive(Debug, Clone, Copy)]
struct Term {
    weight: f64,
    decay: f64,
}

/// t = x² with `ln Σ π_c e^{−k_c t} = ln_q` inside `bracket` over the workspace's active
/// cells: Newton from the lower end, bisection whenever a step would leave the bracket. At
/// every t found below the root, the cells whose term is below `fraction` of the `slowest`
/// cell's (L's) are dropped from the active arrays: their share only falls further.
fn solve_squared_level(
    workspace: &mut LongTermWorkspace,
    slowest: Term,
    fraction: f64,
    ln_q: f64,
    bracket: (f64, f64),
) -> f64 {
    let (mut below, mut above) = bracket;
    let mut t = below;
    for _ in 0..MAX_SOLVE_STEPS {
        let (mut sum, mut slope) = (0.0, 0.0);
        workspace.terms.clear();
        for (weight, decay) in workspace.active_weight.iter().zip(&workspace.active_decay) {
            let term = weight * (-decay * t).exp();
            workspace.terms.push(term);
            sum += term;
            slope += decay * term;
        }
        let residual = sum.ln() - ln_q;
        if residual.abs() <= SOLVE_TOLERANCE {
            return t;
        }
        if residual > 0.0 {
            below = t;
            let limit = fraction * slowest.weight * (-slowest.decay * t).exp();
            let mut kept = 0;
            for index in 0..workspace.terms.len() {
                if workspace.terms[index] >= limit {
                    workspace.active_weight[kept] = workspace.active_weight[index];
                    workspace.active_decay[kept] = workspace.active_decay[index];
                    kept += 1;
                }
            }
            workspace.active_weight.truncate(kept);
            workspace.active_decay.truncate(kept);
        } else {
            above = t;
        }
        // h(t) = ln S − ln q, h' = −slope/S: the Newton step is t + h·S/slope.
        let newton = t + residual * sum / slope;
        t = if slope > 0.0 && newton > below && newton < above {
            newton
        } else {
            0.5 * (below + above)
        };
        if above - below <= f64::EPSILON * above {
            return t;
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{assert_abs_diff_eq, assert_relative_eq};
    use proptest::prelude::*;

    fn cells<'a>(p: &'a [f64], m0: &'a [f64], m2: &'a [f64]) -> CellMoments<'a> {
        CellMoments {
            probabilities: p,
            zero_order_moments: m0,
            second_order_moments: m2,
        }
    }

    /// Q of (S22) written out directly, for the checks.
    fn direct_q(p: &[f64], m0: &[f64], m2: &[f64], weighting: Weighting, x: f64) -> f64 {
        let weight = |c: usize| match weighting {
            Weighting::Cycles => p[c] * (m2[c] / m0[c]).sqrt(),
            Weighting::Time => p[c],
        };
        let total: f64 = (0..p.len()).map(weight).sum();
        (0..p.len())
            .map(|c| weight(c) * (-x * x / (2.0 * m0[c])).exp())
            .sum::<f64>()
            / total
    }

    #[test]
    fn t14_one_cell_gives_the_rayleigh_level() {
        // T14: one cell, m0 = 2: x_q(10⁻⁸) = √(2·2·ln 10⁸) = 8.583864 for any m2 and
        // either weighting; |Q(x_q)/q − 1| ≤ 10⁻⁶.
        let mut workspace = LongTermWorkspace::new();
        for m2 in [0.01, 1.0, 37.0] {
            for weighting in [Weighting::Cycles, Weighting::Time] {
                let mut distribution = workspace
                    .distribution(cells(&[1.0], &[2.0], &[m2]), weighting)
                    .unwrap();
                let x = distribution.design_value(1e-8).unwrap();
                assert_abs_diff_eq!(x, 8.583864, epsilon = 1e-6);
                assert_relative_eq!(
                    distribution.exceedance_probability(x),
                    1e-8,
                    max_relative = 1e-6
                );
            }
        }
        // Scaling Hs by c scales m0 by c² and x_q by c; a smaller q gives a larger x_q.
        let mut distribution = workspace
            .distribution(cells(&[1.0], &[2.0 * 9.0], &[1.0]), Weighting::Cycles)
            .unwrap();
        assert_abs_diff_eq!(
            distribution.design_value(1e-8).unwrap(),
            3.0 * 8.583864,
            epsilon = 3e-6
        );
        assert!(
            distribution.design_value(1e-9).unwrap() > distribution.design_value(1e-8).unwrap()
        );
    }

    #[test]
    fn two_cells_agree_with_a_bisection_of_the_formula() {
        // p = (0.7, 0.3), m0 = (1, 4), m2 = (0.5, 0.8): Q of (S22) bisected on [0, 100] to
        // 10⁻¹² gives x_q for q = 10⁻⁶ under each weighting.
        let (p, m0, m2) = ([0.7, 0.3], [1.0, 4.0], [0.5, 0.8]);
        let mut workspace = LongTermWorkspace::new();
        for weighting in [Weighting::Cycles, Weighting::Time] {
            let (mut low, mut high) = (0.0_f64, 100.0_f64);
            while high - low > 1e-12 {
                let mid = 0.5 * (low + high);
                if direct_q(&p, &m0, &m2, weighting, mid) > 1e-6 {
                    low = mid;
                } else {
                    high = mid;
                }
            }
            let mut distribution = workspace
                .distribution(cells(&p, &m0, &m2), weighting)
                .unwrap();
            let x = distribution.design_value(1e-6).unwrap();
            assert_relative_eq!(x, low, max_relative = 1e-8);
            assert_relative_eq!(
                distribution.exceedance_probability(x),
                direct_q(&p, &m0, &m2, weighting, x),
                max_relative = 1e-13
            );
        }
    }

    #[test]
    fn rates_periods_and_return_periods() {
        // One cell p = 1, m0 = 1, m2 = (2π/8)²: ν = 1/8 Hz, mean period 8 s,
        // n(0) = Y_s/8 = 3 944 700 per year; over T_R = 20 years the level reached once has
        // q = 1/(20·n(0)) and x = √(2 ln(1/q)).
        let m2 = (2.0 * PI / 8.0_f64).powi(2);
        let mut workspace = LongTermWorkspace::new();
        let mut distribution = workspace
            .distribution(cells(&[1.0], &[1.0], &[m2]), Weighting::Cycles)
            .unwrap();
        assert_relative_eq!(
            distribution.cycles_per_year(),
            3_944_700.0,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            distribution.mean_zero_upcrossing_period_s().unwrap(),
            8.0,
            max_relative = 1e-12
        );
        let answer = distribution.return_period_level(20.0).unwrap();
        let q = 1.0 / (20.0 * 3_944_700.0);
        assert_relative_eq!(
            answer.equivalent_exceedance_probability_per_cycle,
            q,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            answer.level,
            (2.0 * (1.0 / q).ln()).sqrt(),
            max_relative = 1e-7
        );
        assert_relative_eq!(
            distribution.upcrossings_per_year(answer.level) * 20.0,
            1.0,
            max_relative = 1e-6
        );
        // Fewer than one cycle in the period: level 0.
        let tiny = distribution.return_period_level(1e-9).unwrap();
        assert_eq!(
            (tiny.level, tiny.equivalent_exceedance_probability_per_cycle),
            (0.0, 1.0)
        );
        let mut timed = workspace
            .distribution(cells(&[1.0], &[1.0], &[m2]), Weighting::Time)
            .unwrap();
        assert_eq!(
            timed.return_period_level(20.0),
            Err(LongTermError::ReturnPeriodNeedsCycleWeighting)
        );
    }

    #[test]
    fn contributions_are_the_largest_shares_in_order() {
        // Equal m0 = 1, m2 = 1 (equal ν): shares ∝ p at any level. p = (1, 4, 2, 4, 3, 1, 5)/20:
        // order 6 (5), 1 (4), 3 (4; tie, later cell), 4 (3), 2 (2).
        let p = [1.0, 4.0, 2.0, 4.0, 3.0, 1.0, 5.0].map(|value| value / 20.0);
        let (m0, m2) = ([1.0; 7], [1.0; 7]);
        let mut workspace = LongTermWorkspace::new();
        let distribution = workspace
            .distribution(cells(&p, &m0, &m2), Weighting::Cycles)
            .unwrap();
        let at = distribution.at_level(2.0);
        let order: Vec<usize> = at.contributions.iter().map(|entry| entry.cell).collect();
        assert_eq!(order, [6, 1, 3, 4, 2]);
        assert_relative_eq!(at.contributions[0].share, 0.25, max_relative = 1e-14);
        assert_relative_eq!(
            at.exceedance_probability_per_cycle,
            (-2.0_f64).exp(),
            max_relative = 1e-14
        );
        assert_relative_eq!(
            at.upcrossings_per_year,
            distribution.upcrossings_per_year(2.0),
            max_relative = 1e-14
        );
        // Far out (every term underflows) the largest-m0 cell takes everything.
        let m0 = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 2.0];
        let distribution = workspace
            .distribution(cells(&p, &m0, &m2), Weighting::Cycles)
            .unwrap();
        let far = distribution.at_level(100.0);
        assert_eq!(far.exceedance_probability_per_cycle, 0.0);
        assert_eq!(far.contributions[0].cell, 6);
        assert_relative_eq!(far.contributions[0].share, 1.0, max_relative = 1e-12);
    }

    #[test]
    fn negligible_and_empty_cells_are_left_out() {
        // m0 = 10⁻⁴⁰ ≤ 10⁻³⁰·1 and p = 0 drop out of every sum, the mean period included.
        let mut workspace = LongTermWorkspace::new();
        let m2 = (2.0 * PI / 8.0_f64).powi(2);
        let distribution = workspace
            .distribution(
                cells(&[0.5, 0.5, 0.0], &[1.0, 1e-40, 3.0], &[m2, 1e-38, 1.0]),
                Weighting::Cycles,
            )
            .unwrap();
        assert_eq!(distribution.kept_cell_count(), 1);
        assert_relative_eq!(
            distribution.mean_zero_upcrossing_period_s().unwrap(),
            8.0,
            max_relative = 1e-12
        );
        // A response that is zero everywhere: no cycles, x_q = 0, Q = 0 above 0.
        let mut zero = workspace
            .distribution(
                cells(&[0.5, 0.5], &[0.0, -1e-25], &[0.0, 0.0]),
                Weighting::Cycles,
            )
            .unwrap();
        assert_eq!(zero.design_value(1e-8), Ok(0.0));
        assert_eq!(zero.exceedance_probability(1.0), 0.0);
        assert_eq!(zero.mean_zero_upcrossing_period_s(), None);
        assert!(zero.at_level(1.0).contributions.is_empty());
    }

    #[test]
    fn bad_inputs_are_refused() {
        let mut workspace = LongTermWorkspace::new();
        assert!(matches!(
            workspace.distribution(cells(&[1.0], &[1.0, 2.0], &[1.0]), Weighting::Cycles),
            Err(LongTermError::CellCount { .. })
        ));
        assert!(matches!(
            workspace.distribution(cells(&[-0.1], &[1.0], &[1.0]), Weighting::Cycles),
            Err(LongTermError::Cell {
                cell: 0,
                quantity: CellQuantity::Probability
            })
        ));
        assert!(matches!(
            workspace.distribution(
                cells(&[0.1, 0.2], &[1.0, f64::NAN], &[1.0, 1.0]),
                Weighting::Time
            ),
            Err(LongTermError::Cell {
                cell: 1,
                quantity: CellQuantity::ZeroOrderMoment
            })
        ));
        let mut distribution = workspace
            .distribution(cells(&[1.0], &[1.0], &[1.0]), Weighting::Cycles)
            .unwrap();
        for q in [0.0, -1.0, 1.5, f64::NAN] {
            assert!(distribution.design_value(q).is_err(), "q = {q}");
        }
        assert_eq!(distribution.design_value(1.0), Ok(0.0));
        assert!(distribution.return_period_level(f64::INFINITY).is_err());
    }

    /// Up to 12 cells with p, m0, m2 spread over decades.
    fn random_cells() -> impl Strategy<Value = Vec<(f64, f64, f64)>> {
        prop::collection::vec((0.001f64..1.0, -3.0f64..2.0, -3.0f64..1.0), 1..12).prop_map(
            |cells| {
                cells
                    .into_iter()
                    .map(|(p, m0, m2)| (p, 10f64.powf(m0), 10f64.powf(m2)))
                    .collect()
            },
        )
    }

    fn unzip(cells: &[(f64, f64, f64)]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        (
            cells.iter().map(|c| c.0).collect(),
            cells.iter().map(|c| c.1).collect(),
            cells.iter().map(|c| c.2).collect(),
        )
    }

    proptest! {
        #[test]
        fn the_design_value_meets_q_and_scales_with_the_height(
            cells_in in random_cells(),
            log_q in -12.0f64..-1.0,
            scale in 0.1f64..10.0,
            time in any::<bool>(),
        ) {
            let weighting = if time { Weighting::Time } else { Weighting::Cycles };
            let q = 10f64.powf(log_q);
            let (p, m0, m2) = unzip(&cells_in);
            let mut workspace = LongTermWorkspace::new();
            let mut distribution = workspace.distribution(cells(&p, &m0, &m2), weighting).unwrap();
            let x = distribution.design_value(q).unwrap();
            // Q(x_q) = q to 10⁻⁶, by the formula itself.
            prop_assert!((direct_q(&p, &m0, &m2, weighting, x) / q - 1.0).abs() <= 1e-6);
            // Monotone in q: a ten times smaller q gives a larger level.
            prop_assert!(distribution.design_value(q / 10.0).unwrap() > x);
            // Linear in Hs: every m0 and m2 × c² (ν unchanged) → x_q × c.
            let scaled_m0: Vec<f64> = m0.iter().map(|m| m * scale * scale).collect();
            let scaled_m2: Vec<f64> = m2.iter().map(|m| m * scale * scale).collect();
            let mut scaled = workspace.distribution(cells(&p, &scaled_m0, &scaled_m2), weighting).unwrap();
            let scaled_x = scaled.design_value(q).unwrap();
            prop_assert!((scaled_x / (scale * x) - 1.0).abs() <= 1e-6);
        }
    }
}
