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
//! **Cells in groups.** The cells of a climate are few spectral shapes and main headings
//! scaled by Hs² (§13 step 3), so their moment matrices fall into groups of multiples
//! ([`CellMomentMatrices`]): a cell's m0 and m2 are s_c × its group's, its ν_c is the group's
//! and its k_c the group's over s_c. What does not depend on the response (the cells of
//! p > 0 by group, ln p_c, s_c) is laid out once; per response the moments, ν and k are
//! taken per group, and no cell needs a square root, a division or a logarithm. A plain
//! [`CellMoments`] is a group per cell.
//!
//! **Solve** (§13 step 5), in t = x², where `ln Q(t) = ln Σ π_c e^{−k_c t}` (π_c the
//! normalised weights, p_c ν_c or p_c over their sum) is convex and decreasing. Every term
//! bounds Q from below, so the root t* ≥ `ln(π_c/q)/k_c` for every cell: the largest of these
//! is the lower end of the bracket, and `ln(1/q)/k_L`, L the weighted cell of largest m0, the
//! upper end (§13's bracket with its lower end raised; walking each group by falling s_c
//! finds the largest bound without visiting every cell). A step zeroes the quintic model of
//! `ln Q − ln q` built from the first five cumulants of k_c under the terms (its
//! derivatives); a bisection step guards every iterate inside the bracket. From the lower
//! end the root is met in three evaluations of Q, where Newton's iteration took five. It
//! stops at `|ln Q − ln q| ≤ 10⁻¹²`.
//!
//! A term only falls as t grows, so at a t known to lie below the root a cell whose term is
//! below `10⁻¹²·q/n` (n cells) is dropped: at the root the dropped terms add at most 10⁻¹² of
//! Q, and the shares found from the kept terms are every cell's to 10⁻¹². As `ln(π_c
//! e^{−k_c t}) = ln p_c + ln(π_c/p_c) − k_c t` is known without the exponential, the cells are
//! screened so at the lower end, and once more at Newton's step from the first evaluation
//! below the root (itself below the root, ln Q being convex). This keeps more cells than the
//! 10⁻¹⁰ of L's term §13 allows to drop, since L's term never exceeds q above the lower end.
//! The first evaluation takes only the cells within e⁻⁵ of q at the lower end: their sum is
//! a lower bound of Q, so where it exceeds q the point lies below the root, and the model
//! from it is every cell's to a fraction of a percent; the later evaluations take every kept
//! cell, and under cycle weighting the last one's terms give the contributions.
//!
//! [`LongTermWorkspace`] holds the arrays so that one response after another is solved
//! without allocating. The loops over cells are written without branches, over slices, with
//! sums in [`LANES`] partial sums and the exponential of [`exponential`], so that they
//! vectorise.
//!
//! [`exponential`]: crate::spectral::statistics::exponential

use std::f64::consts::PI;
use std::fmt;
use std::ops::Deref;

use crate::spectral::statistics::exponential::{exp_non_positive as exp, weighted_exp};
use crate::spectral::statistics::moments::CellMomentMatrices;

/// A term e⁻⁴⁰ (4·10⁻¹⁸) below the largest of its kind is negligible in any sum over cells.
const NEGLIGIBLE_EXPONENT: f64 = 40.0;

/// Seconds in a year, Y_s = 365.25·86 400 s.
pub const SECONDS_PER_YEAR: f64 = 365.25 * 86_400.0;
/// A cell with m0 at most this fraction of the largest cell m0 is left out.
pub const NEGLIGIBLE_ZERO_ORDER_MOMENT_FRACTION: f64 = 1.0e-30;
/// The number of contributions reported.
pub const CONTRIBUTION_COUNT: usize = 5;

/// The terms dropped from the solve add at most this fraction of Q at the root (§13 step 5).
const DROPPED_SHARE: f64 = 1.0e-12;
/// The solve stops when |ln Q(x) − ln q| is at most this.
const SOLVE_TOLERANCE: f64 = 1.0e-12;
/// Newton and bisection steps before the bracket's midpoint is taken as the answer.
const MAX_SOLVE_STEPS: usize = 200;
/// Newton steps on the model of one solve step.
const MODEL_STEPS: usize = 8;
/// The first evaluation of a solve takes the cells whose terms at the lower end are within
/// e^{−CORE_GAP} of q (fewer would spoil its model: with e⁻² the solve takes a fourth
/// evaluation).
const CORE_GAP: f64 = 5.0;
/// 1/(2π), in cycles per radian.
const INVERSE_TWO_PI: f64 = 0.5 / PI;
/// Partial sums per reduction: independent accumulators let a sum over cells vectorise.
const LANES: usize = 4;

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

    /// Keeps `candidate` if it is among the five largest so far, in any order of offers:
    /// of equal shares the lower cell goes first.
    fn offer(&mut self, candidate: Contribution) {
        let before = |kept: &Contribution| {
            kept.share > candidate.share
                || (kept.share == candidate.share && kept.cell < candidate.cell)
        };
        if self.len == CONTRIBUTION_COUNT && before(&self.entries[self.len - 1]) {
            return;
        }
        let position = self.entries[..self.len].partition_point(before);
        let last = self.len.min(CONTRIBUTION_COUNT - 1);
        self.entries.copy_within(position..last, position + 1);
        self.entries[position] = candidate;
        self.len = (self.len + 1).min(CONTRIBUTION_COUNT);
    }

    /// The top five of `shares` (of `cells`) over `total`. Five disjoint
    /// parts' largest shares are five shares, so the fifth largest is at least the smallest
    /// of them: a share below it is not offered at all.
    fn of(cells: &[usize], shares: &[f64], total: f64) -> Self {
        let count = shares.len();
        let mut floor = f64::INFINITY;
        if count >= CONTRIBUTION_COUNT {
            for part in 0..CONTRIBUTION_COUNT {
                let range =
                    part * count / CONTRIBUTION_COUNT..(part + 1) * count / CONTRIBUTION_COUNT;
                floor = smaller(
                    shares[range]
                        .iter()
                        .copied()
                        .fold(f64::NEG_INFINITY, larger),
                    floor,
                );
            }
        } else {
            floor = f64::NEG_INFINITY;
        }
        let mut top = Self::EMPTY;
        for (&cell, &share) in cells.iter().zip(shares) {
            if share >= floor {
                top.offer(Contribution { cell, share });
            }
        }
        top.normalise(total);
        top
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

/// A design value with the cells that carry its expected exceedances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignLevel {
    /// x_q, in u.
    pub level: f64,
    /// The top five shares of the expected exceedances of x_q, as
    /// [`LongTermDistribution::at_level`] gives them.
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

/// Reusable arrays of the long-term statistics.
#[derive(Debug, Clone, Default)]
pub struct LongTermWorkspace {
    /// The cells and their groups.
    table: CellTable,
    /// The response's moments and what follows from them, per group.
    groups: Vec<GroupState>,
    /// The solve's cells.
    active: ActiveCells,
}

/// What the long-term statistics need of the cells that does not depend on the response: the
/// cells of p > 0 in groups whose moments they have × a factor s_c (§13: a climate's cells
/// are few spectral shapes and headings scaled by Hs²), group by group, so that a pass over
/// the cells takes each group's values once, and within a group by falling s_c. A cell's
/// decay k_g/s_c then rises along its group, and with the largest ln p of the cells from
/// each place on, a pass can stop where no further cell of the group can matter. Cells of
/// p = 0 carry no time and no cycles; they only take part in the checks of the moments.
#[derive(Debug, Clone, Default)]
struct CellTable {
    /// Group g's cells are at `group_start[g]..group_start[g + 1]`.
    group_start: Vec<usize>,
    /// The cells of p > 0.
    cells: Vec<TableCell>,
    /// Per group: Σ p_c, the smallest and the largest s_c over its cells in the table (0, ∞
    /// and 0 for none), and the largest s_c of all its cells, those of p = 0 included.
    group_probability: Vec<f64>,
    group_smallest_scale: Vec<f64>,
    group_largest_scale: Vec<f64>,
    group_largest_scale_of_all: Vec<f64>,
    /// Every input cell's p, group and s_c, for naming an invalid value.
    all_probability: Vec<f64>,
    all_group: Vec<usize>,
    all_scale: Vec<f64>,
    /// Whether every p is finite and ≥ 0.
    probabilities_valid: bool,
    /// The number of cells of the moments, to match the probabilities'.
    moment_cells: usize,
    /// The order of the cells while the table is built.
    order: Vec<usize>,
}

impl CellTable {
    /// The table of the input cells' `probabilities` in `groups` groups, cell c in group
    /// `group(c)` with factor `scale(c)` > 0, the moments being of `moment_cells` cells.
    fn build(
        &mut self,
        probabilities: &[f64],
        moment_cells: usize,
        groups: usize,
        group: impl Fn(usize) -> usize,
        scale: impl Fn(usize) -> f64,
    ) {
        self.moment_cells = moment_cells;
        self.all_probability.clear();
        self.all_probability.extend_from_slice(probabilities);
        self.all_group.clear();
        self.all_group.extend((0..probabilities.len()).map(&group));
        self.all_scale.clear();
        self.all_scale.extend((0..probabilities.len()).map(&scale));
        self.probabilities_valid = probabilities.iter().all(|&p| p.is_finite() && p >= 0.0);
        // The cells of p > 0 by group, by falling s_c within a group, then in cell order.
        let (all_group, all_scale, order) = (&self.all_group, &self.all_scale, &mut self.order);
        order.clear();
        order.extend((0..probabilities.len()).filter(|&c| probabilities[c] > 0.0));
        order.sort_by(|&a, &b| {
            (all_group[a].cmp(&all_group[b]))
                .then(all_scale[b].total_cmp(&all_scale[a]))
                .then(a.cmp(&b))
        });
        self.group_start.clear();
        self.group_start.resize(groups + 1, 0);
        for &cell in order.iter() {
            self.group_start[all_group[cell] + 1] += 1;
        }
        for group in 0..groups {
            self.group_start[group + 1] += self.group_start[group];
        }
        self.cells.clear();
        self.cells.extend(order.iter().map(|&cell| {
            let (p, scale) = (probabilities[cell], all_scale[cell]);
            TableCell {
                cell,
                probability: p,
                ln_probability: p.ln(),
                onward_ln_probability: p.ln(),
                scale,
                inverse_scale: 1.0 / scale,
            }
        }));
        self.group_probability.clear();
        self.group_smallest_scale.clear();
        self.group_largest_scale.clear();
        for group in 0..groups {
            let range = self.range(group);
            let cells = &mut self.cells[range];
            let mut onward = f64::NEG_INFINITY;
            for cell in cells.iter_mut().rev() {
                onward = larger(cell.ln_probability, onward);
                cell.onward_ln_probability = onward;
            }
            self.group_probability
                .push(cells.iter().map(|cell| cell.probability).sum());
            self.group_smallest_scale
                .push(cells.last().map_or(f64::INFINITY, |cell| cell.scale));
            self.group_largest_scale
                .push(cells.first().map_or(0.0, |cell| cell.scale));
        }
        self.group_largest_scale_of_all.clear();
        self.group_largest_scale_of_all.resize(groups, 0.0);
        for (&group, &scale) in self.all_group.iter().zip(&self.all_scale) {
            self.group_largest_scale_of_all[group] =
                larger(scale, self.group_largest_scale_of_all[group]);
        }
    }

    /// The positions in the table of group g's cells.
    fn range(&self, group: usize) -> std::ops::Range<usize> {
        self.group_start[group]..self.group_start[group + 1]
    }

    /// Group g's cells, by falling s_c.
    fn group_cells(&self, group: usize) -> &[TableCell] {
        &self.cells[self.range(group)]
    }
}

/// One cell of a [`CellTable`].
#[derive(Debug, Clone, Copy)]
struct TableCell {
    /// The cell's position in the input.
    cell: usize,
    /// p_c.
    probability: f64,
    /// ln p_c.
    ln_probability: f64,
    /// The largest ln p of this cell and the ones after it in its group.
    onward_ln_probability: f64,
    /// s_c.
    scale: f64,
    /// 1/s_c.
    inverse_scale: f64,
}

/// One group's share of a response: from its m0_g and m2_g, and the weighting.
#[derive(Debug, Clone, Copy, Default)]
struct GroupState {
    /// m0_g, in u² (a cell's m0 is s_c·m0_g).
    zero_order_moment: f64,
    /// ν_g = √(m2_g/m0_g)/(2π), in Hz: every cell of the group has it.
    frequency: f64,
    /// k_g = 1/(2m0_g), in 1/u² (a cell's k is k_g/s_c).
    decay: f64,
    /// π_c/p_c of its cells: ν_g/Σ p ν (cycles) or 1/Σ p (time).
    weight_per_probability: f64,
    /// Its logarithm.
    ln_weight_per_probability: f64,
}

/// One cell's values for one response.
#[derive(Debug, Clone, Copy)]
struct CellTerm {
    /// The cell's position in the input.
    cell: usize,
    /// Whether it is kept (m0 above 10⁻³⁰ of the largest).
    kept: bool,
    /// π_c (0 when left out).
    weight: f64,
    /// p_c ν_c, in 1/s (0 when left out).
    rate: f64,
    /// k_c, in 1/u².
    decay: f64,
}

/// The cells of a solve after screening and dropping, structure-of-arrays: the first `len`
/// entries of each array are in use. The arrays only grow, so a solve never clears memory.
#[derive(Debug, Clone, Default)]
struct ActiveCells {
    /// π_c.
    weight: Vec<f64>,
    /// ln π_c.
    ln_weight: Vec<f64>,
    /// k_c, in 1/u².
    decay: Vec<f64>,
    /// The cell's position in the input.
    cell: Vec<usize>,
    /// π_c·e^{−k_c t} at the solve's current t.
    term: Vec<f64>,
    len: usize,
    /// π_c, k_c and the term of the core: the cells whose terms at the lower end were within
    /// e^{−CORE_GAP} of q (the first `core_len`).
    core_weight: Vec<f64>,
    core_decay: Vec<f64>,
    core_term: Vec<f64>,
    core_len: usize,
}

impl ActiveCells {
    /// Room for `count` cells, none in use.
    fn clear_for(&mut self, count: usize) {
        if self.weight.len() < count {
            for values in [
                &mut self.weight,
                &mut self.ln_weight,
                &mut self.decay,
                &mut self.term,
                &mut self.core_weight,
                &mut self.core_decay,
                &mut self.core_term,
            ] {
                values.resize(count, 0.0);
            }
            self.cell.resize(count, 0);
        }
        self.len = 0;
        self.core_len = 0;
    }

    /// Keeps the cells for which `keep(ln π_c, k_c)` holds, in order. Each cell is written
    /// to the next free place and only counted when kept, so that the loop has no branch.
    fn retain(&mut self, keep: impl Fn(f64, f64) -> bool) {
        let len = self.len;
        let (weights, ln_weights) = (&mut self.weight[..len], &mut self.ln_weight[..len]);
        let (decays, cells) = (&mut self.decay[..len], &mut self.cell[..len]);
        let mut kept = 0;
        for index in 0..len {
            let (ln_weight, decay) = (ln_weights[index], decays[index]);
            weights[kept] = weights[index];
            ln_weights[kept] = ln_weight;
            decays[kept] = decay;
            cells[kept] = cells[index];
            kept += usize::from(keep(ln_weight, decay));
        }
        self.len = kept;
    }

    /// The terms of every cell at `t`, kept, with their sum S and `Σ k_c·term = −dS/dt`.
    fn evaluate(&mut self, t: f64) -> (f64, f64) {
        let len = self.len;
        evaluate(
            &self.weight[..len],
            &self.decay[..len],
            &mut self.term[..len],
            t,
        )
    }

    /// The same of the core.
    fn evaluate_core(&mut self, t: f64) -> (f64, f64) {
        let len = self.core_len;
        let (weights, decays) = (&self.core_weight[..len], &self.core_decay[..len]);
        evaluate(weights, decays, &mut self.core_term[..len], t)
    }

    fn terms(&self) -> &[f64] {
        &self.term[..self.len]
    }

    fn cells(&self) -> &[usize] {
        &self.cell[..self.len]
    }
}

/// The terms π_c·e^{−k_c t} of cells of `weights` and `decays` at `t`, into `terms`, with their
/// sum S and `Σ k_c·term = −dS/dt`. The exponentials are taken in a loop of their own.
fn evaluate(weights: &[f64], decays: &[f64], terms: &mut [f64], t: f64) -> (f64, f64) {
    for (term, (weight, decay)) in terms.iter_mut().zip(weights.iter().zip(decays)) {
        *term = weighted_exp(*weight, -decay * t);
    }
    sum_and_dot(terms, decays)
}

/// The root t = x² of a solve, and whether the workspace's active terms were taken at it.
#[derive(Debug, Clone, Copy)]
struct SquaredLevel {
    t: f64,
    terms_at_root: bool,
}

impl SquaredLevel {
    const ZERO: Self = Self {
        t: 0.0,
        terms_at_root: false,
    };
}

/// Σ values, in [`LANES`] partial sums.
fn lane_sum(values: &[f64]) -> f64 {
    let (chunks, tail) = values.as_chunks::<LANES>();
    let mut partial = [0.0; LANES];
    for chunk in chunks {
        for (sum, value) in partial.iter_mut().zip(chunk) {
            *sum += value;
        }
    }
    partial.iter().sum::<f64>() + tail.iter().sum::<f64>()
}

/// Σ a_i and Σ a_i·b_i, in [`LANES`] partial sums.
fn sum_and_dot(a: &[f64], b: &[f64]) -> (f64, f64) {
    let ((a_chunks, a_tail), (b_chunks, b_tail)) = (a.as_chunks::<LANES>(), b.as_chunks::<LANES>());
    let (mut sums, mut dots) = ([0.0; LANES], [0.0; LANES]);
    for (a_chunk, b_chunk) in a_chunks.iter().zip(b_chunks) {
        for (((sum, dot), x), y) in sums.iter_mut().zip(&mut dots).zip(a_chunk).zip(b_chunk) {
            *sum += x;
            *dot += x * y;
        }
    }
    let (mut sum, mut dot) = (sums.iter().sum::<f64>(), dots.iter().sum::<f64>());
    for (x, y) in a_tail.iter().zip(b_tail) {
        sum += x;
        dot += x * y;
    }
    (sum, dot)
}

/// The larger of two values, as one `maxsd` (`f64::max` adds a NaN test the values here never
/// need).
fn larger(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// The smaller of two values, as one `minsd`.
fn smaller(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

/// A check of the cells' p, m0, m2, folded into lanes: the largest m0 and the smallest p,
/// and the sum of `v·0` over the values, which is NaN exactly when one is not finite.
#[derive(Debug, Clone, Copy)]
struct Screening {
    largest_moment: f64,
    smallest_probability: f64,
    flags: f64,
}

impl Screening {
    const START: Self = Self {
        largest_moment: 0.0,
        smallest_probability: f64::INFINITY,
        flags: 0.0,
    };

    #[inline(always)]
    fn add(&mut self, p: f64, m0: f64, m2: f64) {
        self.largest_moment = larger(m0, self.largest_moment);
        self.smallest_probability = smaller(p, self.smallest_probability);
        self.flags += p * 0.0 + m0 * 0.0 + m2 * 0.0;
    }

    fn merge(self, other: Self) -> Self {
        Self {
            largest_moment: larger(self.largest_moment, other.largest_moment),
            smallest_probability: smaller(self.smallest_probability, other.smallest_probability),
            flags: self.flags + other.flags,
        }
    }

    /// Whether some value is not finite or some p negative.
    fn finds_invalid(&self) -> bool {
        self.flags.is_nan() || self.smallest_probability < 0.0
    }
}

/// The screening of the cells, in one branch-free pass.
fn screen(
    probabilities: &[f64],
    zero_order_moments: &[f64],
    second_order_moments: &[f64],
) -> Screening {
    let (p_chunks, p_tail) = probabilities.as_chunks::<LANES>();
    let (m0_chunks, m0_tail) = zero_order_moments.as_chunks::<LANES>();
    let (m2_chunks, m2_tail) = second_order_moments.as_chunks::<LANES>();
    let mut lanes = [Screening::START; LANES];
    for ((p, m0), m2) in p_chunks.iter().zip(m0_chunks).zip(m2_chunks) {
        for (lane, ((&p, &m0), &m2)) in lanes.iter_mut().zip(p.iter().zip(m0).zip(m2)) {
            lane.add(p, m0, m2);
        }
    }
    let mut screening = lanes.into_iter().fold(Screening::START, Screening::merge);
    for ((&p, &m0), &m2) in p_tail.iter().zip(m0_tail).zip(m2_tail) {
        screening.add(p, m0, m2);
    }
    screening
}

/// The first invalid value of the cells in cell order (p before m0 before m2 within a cell),
/// given as `cell(c) = (p, m0, m2)`.
fn first_invalid(count: usize, cell: impl Fn(usize) -> (f64, f64, f64)) -> Option<LongTermError> {
    let invalid = |cell, quantity| Some(LongTermError::Cell { cell, quantity });
    for index in 0..count {
        let (p, m0, m2) = cell(index);
        if !(p.is_finite() && p >= 0.0) {
            return invalid(index, CellQuantity::Probability);
        }
        if !m0.is_finite() {
            return invalid(index, CellQuantity::ZeroOrderMoment);
        }
        if !m2.is_finite() {
            return invalid(index, CellQuantity::SecondOrderMoment);
        }
    }
    None
}

impl LongTermWorkspace {
    /// An empty workspace.
    pub fn new() -> Self {
        Self::default()
    }

    /// A workspace for the responses of `cells` with probabilities p_c (same order), for
    /// [`Self::grouped_distribution`]: the groups and factors of
    /// [`CellMomentMatrices`] and what follows from the probabilities are taken once.
    pub(crate) fn for_cells(probabilities: &[f64], cells: &CellMomentMatrices) -> Self {
        let mut workspace = Self::new();
        let (groups, scales) = (cells.groups(), cells.scales());
        // An invalid p, or a count of them that does not match, is kept as it is, for every
        // distribution to refuse.
        workspace.table.build(
            probabilities,
            cells.len(),
            cells.group_count(),
            |cell| groups.get(cell).copied().unwrap_or(0),
            |cell| scales.get(cell).copied().unwrap_or(1.0),
        );
        workspace
    }

    /// The long-term distribution of one response's `cells` under `weighting`, in this
    /// workspace's arrays (reused, not reallocated, once large enough).
    pub fn distribution(
        &mut self,
        cells: CellMoments<'_>,
        weighting: Weighting,
    ) -> Result<LongTermDistribution<'_>, LongTermError> {
        let count = cells.probabilities.len();
        if cells.zero_order_moments.len() != count || cells.second_order_moments.len() != count {
            return Err(LongTermError::CellCount {
                probabilities: count,
                zero_order_moments: cells.zero_order_moments.len(),
                second_order_moments: cells.second_order_moments.len(),
            });
        }
        let screening = screen(
            cells.probabilities,
            cells.zero_order_moments,
            cells.second_order_moments,
        );
        let cell = |c: usize| {
            let moments = (cells.zero_order_moments[c], cells.second_order_moments[c]);
            (cells.probabilities[c], moments.0, moments.1)
        };
        if screening.finds_invalid()
            && let Some(error) = first_invalid(count, cell)
        {
            return Err(error);
        }
        // Every cell is a group of its own.
        self.table
            .build(cells.probabilities, count, count, |cell| cell, |_| 1.0);
        self.groups.clear();
        let moments = cells
            .zero_order_moments
            .iter()
            .zip(cells.second_order_moments);
        self.groups
            .extend(moments.map(|(&m0, &m2)| GroupState::of(m0, m2)));
        let threshold = NEGLIGIBLE_ZERO_ORDER_MOMENT_FRACTION * screening.largest_moment;
        Ok(self.weigh(threshold, weighting))
    }

    /// The long-term distribution of one response whose moments are given per group of the
    /// cells of [`Self::for_cells`] (`zero_order_moments` and `second_order_moments` from
    /// [`CellMomentMatrices::group_moments`]), as [`Self::distribution`] of the cells'
    /// moments gives it to rounding: a cell's up-crossing rate is its group's and its decay
    /// the group's over its factor, so no cell needs a square root or a division.
    pub(crate) fn grouped_distribution(
        &mut self,
        zero_order_moments: &[f64],
        second_order_moments: &[f64],
        weighting: Weighting,
    ) -> Result<LongTermDistribution<'_>, LongTermError> {
        let table = &self.table;
        let groups = table.group_largest_scale_of_all.len();
        let cells = table.all_probability.len();
        if table.moment_cells != cells
            || zero_order_moments.len() != groups
            || second_order_moments.len() != groups
        {
            return Err(LongTermError::CellCount {
                probabilities: cells,
                zero_order_moments: table.moment_cells,
                second_order_moments: table.moment_cells,
            });
        }
        // The largest |m0_c| and |m2_c| of a group are its moments × its largest factor.
        let scales = &table.group_largest_scale_of_all;
        let extremes = (zero_order_moments.iter().zip(second_order_moments)).zip(scales);
        let mut screening = Screening::START;
        for ((&m0, &m2), &scale) in extremes {
            screening.add(1.0, scale * m0, scale * m2);
        }
        if screening.finds_invalid() || !table.probabilities_valid {
            let cell = |c: usize| {
                let (group, scale) = (table.all_group[c], table.all_scale[c]);
                let moments = (zero_order_moments[group], second_order_moments[group]);
                (
                    table.all_probability[c],
                    scale * moments.0,
                    scale * moments.1,
                )
            };
            if let Some(error) = first_invalid(table.all_probability.len(), cell) {
                return Err(error);
            }
        }
        self.groups.clear();
        let moments = zero_order_moments.iter().zip(second_order_moments);
        self.groups
            .extend(moments.map(|(&m0, &m2)| GroupState::of(m0, m2)));
        let threshold = NEGLIGIBLE_ZERO_ORDER_MOMENT_FRACTION * screening.largest_moment;
        Ok(self.weigh(threshold, weighting))
    }

    /// The totals and the weights per group of the cells with m0 above `threshold`.
    fn weigh(&mut self, threshold: f64, weighting: Weighting) -> LongTermDistribution<'_> {
        let table = &self.table;
        // A group whose cells are all kept or all left out is summed as a whole; one
        // between (its factors spanning 10³⁰) is summed cell by cell.
        let whole = (self.groups.iter().enumerate()).all(|(group, state)| {
            let m0 = state.zero_order_moment;
            m0 * table.group_smallest_scale[group] > threshold
                || m0 * table.group_largest_scale[group] <= threshold
        });
        let (mut total_probability, mut total_rate) = (0.0, 0.0);
        if whole {
            for (group, state) in self.groups.iter().enumerate() {
                let m0 = state.zero_order_moment;
                if m0 * table.group_smallest_scale[group] > threshold {
                    total_probability += table.group_probability[group];
                    total_rate += table.group_probability[group] * state.frequency;
                }
            }
        } else {
            for (group, state) in self.groups.iter().enumerate() {
                for cell in table.group_cells(group) {
                    if cell.scale * state.zero_order_moment > threshold {
                        total_probability += cell.probability;
                        total_rate += cell.probability * state.frequency;
                    }
                }
            }
        }
        let total = match weighting {
            Weighting::Cycles => total_rate,
            Weighting::Time => total_probability,
        };
        let scale = if total > 0.0 { 1.0 / total } else { 0.0 };
        for state in &mut self.groups {
            state.weight_per_probability = match weighting {
                Weighting::Cycles => state.frequency * scale,
                Weighting::Time => scale,
            };
            state.ln_weight_per_probability = state.weight_per_probability.ln();
        }
        LongTermDistribution {
            workspace: self,
            weighting,
            threshold,
            total_probability,
            total_rate,
        }
    }
}

impl GroupState {
    /// From m0_g and m2_g (the weight comes later). A group of m0_g ≤ 0 has no kept cell;
    /// it is given no cycles, so that none of its values is NaN.
    fn of(m0: f64, m2: f64) -> Self {
        // Negative m2 is rounding of a zero (its cells then have no cycles).
        let m2 = if m2 > 0.0 { m2 } else { 0.0 };
        let frequency = (m2 / m0).sqrt() * INVERSE_TWO_PI;
        Self {
            zero_order_moment: m0,
            frequency: if m0 > 0.0 { frequency } else { 0.0 },
            decay: 0.5 / m0,
            weight_per_probability: 0.0,
            ln_weight_per_probability: f64::NEG_INFINITY,
        }
    }
}

/// The long-term distribution of one response's cycle amplitudes (levels in the response's
/// unit u).
#[derive(Debug)]
pub struct LongTermDistribution<'w> {
    workspace: &'w mut LongTermWorkspace,
    weighting: Weighting,
    /// 10⁻³⁰ × the largest cell m0: a cell at or below it is left out.
    threshold: f64,
    total_probability: f64,
    total_rate: f64,
}

impl LongTermDistribution<'_> {
    /// Its weighting.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The values of every cell of p > 0, group by group.
    fn cell_terms(&self) -> impl Iterator<Item = CellTerm> + '_ {
        let (table, groups) = (&self.workspace.table, &self.workspace.groups);
        groups.iter().enumerate().flat_map(move |(group, state)| {
            table.group_cells(group).iter().map(move |cell| {
                let kept = cell.scale * state.zero_order_moment > self.threshold;
                let included = if kept { cell.probability } else { 0.0 };
                CellTerm {
                    cell: cell.cell,
                    kept,
                    weight: included * state.weight_per_probability,
                    rate: included * state.frequency,
                    decay: state.decay * cell.inverse_scale,
                }
            })
        })
    }

    /// The number of cells kept (m0 above 10⁻³⁰ of the largest, probability above 0).
    pub fn kept_cell_count(&self) -> usize {
        self.cell_terms().filter(|term| term.kept).count()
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
        let t = level * level;
        let kept = self.cell_terms().filter(|term| term.kept);
        let sum: f64 = kept
            .map(|term| weighted_exp(term.weight, -term.decay * t))
            .sum();
        sum.min(1.0)
    }

    /// n(x) at `level` x (u), the expected up-crossings per year (n(0) at and below 0).
    pub fn upcrossings_per_year(&self, level: f64) -> f64 {
        let t = level.max(0.0).powi(2);
        let kept = self.cell_terms().filter(|term| term.kept);
        let sum: f64 = kept
            .map(|term| weighted_exp(term.rate, -term.decay * t))
            .sum();
        SECONDS_PER_YEAR * sum
    }

    /// The exponent k_c·t above which a kept cell's terms at t = x² are below e⁻⁴⁰ (4·10⁻¹⁸)
    /// of the terms of the cell of smallest k_c, whatever its weight and rate: such cells add
    /// at most 10⁻¹⁴ of any sum over a climate's cells, so [`Self::at_level`] skips them. ∞
    /// when no cell carries weight.
    fn negligible_exponent(&self, t: f64) -> f64 {
        let carrying = |term: &CellTerm| term.weight > 0.0 && term.rate > 0.0;
        let Some(slowest) = (self.cell_terms().filter(carrying))
            .min_by(|a, b| a.decay.total_cmp(&b.decay).then(a.cell.cmp(&b.cell)))
        else {
            return f64::INFINITY;
        };
        let (mut largest_weight, mut largest_rate) = (0.0, 0.0);
        for term in self.cell_terms() {
            largest_weight = larger(term.weight, largest_weight);
            largest_rate = larger(term.rate, largest_rate);
        }
        let ratio = (largest_weight / slowest.weight).max(largest_rate / slowest.rate);
        slowest.decay * t + ratio.ln() + NEGLIGIBLE_EXPONENT
    }

    /// Q(x), n(x) and the top five contributions at `level` x (u), in one pass over the cells.
    pub fn at_level(&self, level: f64) -> LevelStatistics {
        let t = level.max(0.0).powi(2);
        let (mut weighted, mut rated) = (0.0, 0.0);
        let mut contributions = TopContributions::EMPTY;
        let skip_above = self.negligible_exponent(t);
        for term in self.cell_terms() {
            if !term.kept || term.decay * t > skip_above {
                continue;
            }
            let decayed = exp(-term.decay * t);
            weighted += term.weight * decayed;
            let share = term.rate * decayed;
            rated += share;
            contributions.offer(Contribution {
                cell: term.cell,
                share,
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
        let exponent = |term: &CellTerm| term.rate.ln() - term.decay * t;
        let carrying = |term: &CellTerm| term.rate > 0.0;
        let largest = (self.cell_terms().filter(carrying))
            .map(|term| exponent(&term))
            .fold(f64::NEG_INFINITY, f64::max);
        let mut contributions = TopContributions::EMPTY;
        if largest == f64::NEG_INFINITY {
            return contributions;
        }
        let mut total = 0.0;
        for term in self.cell_terms().filter(carrying) {
            let share = (exponent(&term) - largest).exp();
            total += share;
            contributions.offer(Contribution {
                cell: term.cell,
                share,
            });
        }
        contributions.normalise(total);
        contributions
    }

    /// The design value x_q (u) with Q(x_q) = `exceedance_probability` q, q in (0, 1]; 0 when
    /// q = 1 or no cell has weight.
    pub fn design_value(&mut self, exceedance_probability: f64) -> Result<f64, LongTermError> {
        Ok(self.solve(exceedance_probability)?.t.sqrt())
    }

    /// The design value x_q (u) at `exceedance_probability` q, as [`Self::design_value`], with
    /// its contributions, as [`Self::at_level`] gives them at x_q. Under cycle weighting the
    /// shares come from the solve's last terms, without another pass over the cells.
    pub fn design_level(
        &mut self,
        exceedance_probability: f64,
    ) -> Result<DesignLevel, LongTermError> {
        let root = self.solve(exceedance_probability)?;
        let level = root.t.sqrt();
        if root.terms_at_root && self.weighting == Weighting::Cycles {
            // π_c = p_c ν_c / Σ p_c ν_c: the shares of the expected exceedances are the
            // terms' shares of Q.
            let active = &self.workspace.active;
            let total = lane_sum(active.terms());
            if total * self.total_rate >= f64::MIN_POSITIVE * 1e20 {
                return Ok(DesignLevel {
                    level,
                    contributions: TopContributions::of(active.cells(), active.terms(), total),
                });
            }
        }
        Ok(DesignLevel {
            level,
            contributions: self.at_level(level).contributions,
        })
    }

    /// t = x_q² at `exceedance_probability` q (§13 step 5, see the module's notes).
    fn solve(&mut self, exceedance_probability: f64) -> Result<SquaredLevel, LongTermError> {
        let q = exceedance_probability;
        if !(q > 0.0 && q <= 1.0) {
            return Err(LongTermError::ExceedanceProbability { value: q });
        }
        let ln_q = q.ln();
        let workspace = &mut *self.workspace;
        let (table, groups) = (&workspace.table, &workspace.groups);
        let (smallest_decay, lower) = bracket_ends(table, groups, self.threshold, ln_q);
        if smallest_decay == f64::INFINITY || q == 1.0 {
            return Ok(SquaredLevel::ZERO);
        }
        let upper = -ln_q / smallest_decay;
        let lower = smaller(lower, upper);
        // A term below `limit` at a t below the root is dropped: at the root it is smaller
        // still, and n of them add at most DROPPED_SHARE of q.
        let count = table.cells.len();
        let ln_limit = (DROPPED_SHARE / count as f64 * q).ln();
        // At the lower end, ln(π_c e^{−k_c t}) = ln p_c + ln(π_c/p_c) − k_c t: a cell below
        // ln(limit) is dropped without its exponential, and a group is left where the largest
        // ln p from there on, at the decay there, cannot reach it.
        // The cells within e^{−CORE_GAP} of q there are the core, too.
        let ln_core = ln_q - CORE_GAP;
        let active = &mut workspace.active;
        active.clear_for(count);
        let (to_weight, to_decay) = (&mut active.weight[..count], &mut active.decay[..count]);
        let (to_ln_weight, to_cell) = (&mut active.ln_weight[..count], &mut active.cell[..count]);
        let (to_core_weight, to_core_decay) = (
            &mut active.core_weight[..count],
            &mut active.core_decay[..count],
        );
        let (mut kept, mut core) = (0, 0);
        for (group, state) in groups.iter().enumerate() {
            if state.weight_per_probability.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                continue;
            }
            let (reach, decay_lower) = (
                state.ln_weight_per_probability - ln_limit,
                state.decay * lower,
            );
            let (moment, threshold) = (state.zero_order_moment, self.threshold);
            for cell in table.group_cells(group) {
                let at_lower = decay_lower * cell.inverse_scale;
                let carries = cell.scale * moment > threshold;
                if !(carries && cell.onward_ln_probability + reach >= at_lower) {
                    break;
                }
                let weight = cell.probability * state.weight_per_probability;
                let ln_weight = cell.ln_probability + state.ln_weight_per_probability;
                let decay = state.decay * cell.inverse_scale;
                to_weight[kept] = weight;
                to_ln_weight[kept] = ln_weight;
                to_decay[kept] = decay;
                to_cell[kept] = cell.cell;
                kept += usize::from(cell.ln_probability + reach >= at_lower);
                to_core_weight[core] = weight;
                to_core_decay[core] = decay;
                core += usize::from(ln_weight - decay * lower >= ln_core);
            }
        }
        (active.len, active.core_len) = (kept, core);
        Ok(solve_squared_level(active, ln_limit, ln_q, (lower, upper)))
    }

    /// The per-cycle probability q = 1/(T_R·n(0)) of the level reached once in
    /// `return_period_years` T_R (cycles weighting only): 1 when fewer than one cycle is
    /// expected in T_R.
    pub fn return_period_exceedance_probability(
        &self,
        return_period_years: f64,
    ) -> Result<f64, LongTermError> {
        if self.weighting != Weighting::Cycles {
            return Err(LongTermError::ReturnPeriodNeedsCycleWeighting);
        }
        if !(return_period_years.is_finite() && return_period_years > 0.0) {
            return Err(LongTermError::ReturnPeriod {
                value: return_period_years,
            });
        }
        let expected_cycles = return_period_years * self.cycles_per_year();
        Ok(if expected_cycles <= 1.0 {
            1.0
        } else {
            1.0 / expected_cycles
        })
    }

    /// The level x (u) with n(x)·`return_period_years` = 1 (cycles weighting only), and the
    /// per-cycle probability `1/(T_R·n(0))` it corresponds to.
    pub fn return_period_level(
        &mut self,
        return_period_years: f64,
    ) -> Result<ReturnPeriodLevel, LongTermError> {
        let q = self.return_period_exceedance_probability(return_period_years)?;
        Ok(ReturnPeriodLevel {
            level: self.design_value(q)?,
            equivalent_exceedance_probability_per_cycle: q,
        })
    }
}

/// The ends of the bracket of a solve at q from the kept cells of weight: the smallest decay
/// k_L (t* ≤ ln(1/q)/k_L), and the largest lower bound `ln(π_c/q)/k_c` of the root (Q(t) ≥
/// π_c e^{−k_c t} for every cell), or 0. Along a group s_c falls, so the bound of the cells
/// from one on is at most s_c·(their largest ln p + ln(π/p) − ln q).
fn bracket_ends(table: &CellTable, groups: &[GroupState], threshold: f64, ln_q: f64) -> (f64, f64) {
    let (mut smallest_decay, mut lower) = (f64::INFINITY, 0.0);
    for (group, state) in groups.iter().enumerate() {
        let cells = table.group_cells(group);
        let carries = |cell: &TableCell| cell.scale * state.zero_order_moment > threshold;
        let Some(first) = cells.first().filter(|first| carries(first)) else {
            continue;
        };
        if state.weight_per_probability.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            continue;
        }
        smallest_decay = smaller(state.decay * first.inverse_scale, smallest_decay);
        let excess = state.ln_weight_per_probability - ln_q;
        let inverse_decay = state.zero_order_moment + state.zero_order_moment;
        let mut group_lower = lower / inverse_decay;
        for cell in cells {
            if !(carries(cell) && (cell.onward_ln_probability + excess) * cell.scale > group_lower)
            {
                break;
            }
            group_lower = larger((cell.ln_probability + excess) * cell.scale, group_lower);
        }
        lower = larger(group_lower * inverse_decay, lower);
    }
    (smallest_decay, lower)
}

/// t = x² with `ln Σ π_c e^{−k_c t} = ln_q` inside `bracket` over the `active` cells: steps
/// on the quartic model of ln S ([`Cumulants::step`]), bisection whenever a step would leave
/// the bracket. Wherever S > q, t lies below the root and so does Newton's step from it (ln S
/// is convex): that step becomes the lower end, and the cells whose terms there are bound to
/// be below `ln_limit` are dropped.
fn solve_squared_level(
    active: &mut ActiveCells,
    ln_limit: f64,
    ln_q: f64,
    bracket: (f64, f64),
) -> SquaredLevel {
    let (mut below, mut above) = bracket;
    let mut t = below;
    // The first evaluation, at the lower end, takes the core alone: its sum is a lower
    // bound of S, so where it exceeds q the point lies below the root, and its step is
    // that of every cell to 10⁻⁸.
    let mut first = active.core_len < active.len;
    let mut dropped = false;
    for _ in 0..MAX_SOLVE_STEPS {
        let (sum, slope) = if first {
            active.evaluate_core(t)
        } else {
            active.evaluate(t)
        };
        let residual = sum.ln() - ln_q;
        if first && residual.partial_cmp(&SOLVE_TOLERANCE) != Some(std::cmp::Ordering::Greater) {
            // The core alone does not show where the root is: every cell is taken at t.
            first = false;
            continue;
        }
        if residual.abs() <= SOLVE_TOLERANCE {
            return SquaredLevel {
                t,
                terms_at_root: true,
            };
        }
        let cumulants = if first {
            let len = active.core_len;
            Cumulants::of(
                &active.core_decay[..len],
                &active.core_term[..len],
                sum,
                slope / sum,
            )
        } else {
            Cumulants::of(
                &active.decay[..active.len],
                active.terms(),
                sum,
                slope / sum,
            )
        };
        if residual > 0.0 {
            // h(t) = ln S − ln q, h' = −κ1: Newton's step is h/κ1.
            let newton = residual / cumulants.0[0];
            below = larger(t + newton, t);
            if !dropped {
                // Cells are dropped once, at the first point below the root: the most go there.
                let ahead = t + newton;
                active.retain(|ln_weight, decay| ln_weight - decay * ahead >= ln_limit);
                dropped = true;
            }
        } else {
            above = t;
        }
        first = false;
        let next = t + cumulants.step(residual);
        t = if next >= below && next < above {
            next
        } else {
            0.5 * (below + above)
        };
        if above - below <= f64::EPSILON * above {
            break;
        }
    }
    SquaredLevel {
        t,
        terms_at_root: false,
    }
}

/// The first five cumulants κ_j of k_c under the distribution π_c e^{−k_c t}/S at one t:
/// the derivatives of the log of the sum, `ln S(t + d) = ln S(t) − κ1 d + κ2 d²/2 − κ3 d³/6 +
/// κ4 d⁴/24 − κ5 d⁵/120 + …` (in 1/u², 1/u⁴, …).
#[derive(Debug, Clone, Copy)]
struct Cumulants([f64; CUMULANTS]);

/// The order of the model of a solve step.
const CUMULANTS: usize = 5;

impl Cumulants {
    /// From the decays and the terms at t, whose sum is `sum` (> 0) and whose mean decay is
    /// `mean`; the central moments are summed about the mean, which keeps them free of
    /// cancellation.
    fn of(decays: &[f64], terms: &[f64], sum: f64, mean: f64) -> Self {
        let ((decay_chunks, decay_tail), (term_chunks, term_tail)) =
            (decays.as_chunks::<LANES>(), terms.as_chunks::<LANES>());
        // By moment, then by lane: each power is one multiply-add over the lanes.
        let mut central = [[0.0; LANES]; CUMULANTS - 1];
        for (decay_chunk, term_chunk) in decay_chunks.iter().zip(term_chunks) {
            let mut power = [0.0; LANES];
            for ((power, decay), term) in power.iter_mut().zip(decay_chunk).zip(term_chunk) {
                *power = (decay - mean) * (decay - mean) * term;
            }
            for moment in &mut central {
                for ((sum, power), decay) in moment.iter_mut().zip(&mut power).zip(decay_chunk) {
                    *sum += *power;
                    *power *= decay - mean;
                }
            }
        }
        let mut moments = central.map(|lanes| lanes.iter().sum::<f64>());
        for (decay, term) in decay_tail.iter().zip(term_tail) {
            let mut power = (decay - mean) * (decay - mean) * term;
            for moment in &mut moments {
                *moment += power;
                power *= decay - mean;
            }
        }
        let [second, third, fourth, fifth] = moments.map(|moment| moment / sum);
        Self([
            mean,
            second,
            third,
            fourth - 3.0 * second * second,
            fifth - 10.0 * third * second,
        ])
    }

    /// The change d of t that zeroes the quintic model of `ln S(t + d) − ln q` whose value at
    /// d = 0 is `residual`: Newton's iteration on the model, from the Newton step on ln S.
    /// The model is exact to O(d⁶), so from the lower end the root is reached in three
    /// evaluations of S rather than Newton's five.
    fn step(&self, residual: f64) -> f64 {
        let [first, second, third, fourth, fifth] = self.0;
        let (c2, c3, c4, c5) = (second / 2.0, third / 6.0, fourth / 24.0, fifth / 120.0);
        let model = |d: f64| residual - d * (first - d * (c2 - d * (c3 - d * (c4 - d * c5))));
        let slope =
            |d: f64| -first + d * (2.0 * c2 - d * (3.0 * c3 - d * (4.0 * c4 - d * 5.0 * c5)));
        let mut d = residual / first;
        for _ in 0..MODEL_STEPS {
            let gradient = slope(d);
            let next = d - model(d) / gradient;
            if !(gradient < 0.0 && next.is_finite()) {
                break;
            }
            let converged = (next - d).abs() <= f64::EPSILON * d.abs();
            d = next;
            if converged {
                break;
            }
        }
        d
    }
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
