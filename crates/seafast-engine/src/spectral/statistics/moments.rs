//! Spectral moments in the moment-matrix form (`docs/spectral-method.md` §13, (S27)–(S28)).
//!
//! Every response Y the service reports is real-linear in the ship's six RAOs with
//! frequency-dependent weights (S20): `H_Y = Σ_j (a_j + ω_e²·b_j)·H_j`. Its moments
//!
//! ```text
//! m_n = Σ_ω w_ω·|ω_e|ⁿ·|H_Y|²·S(ω)                                                   (S21)
//! ```
//!
//! therefore follow from four 6 × 6 matrices per absolute heading and spectral shape,
//! `P_n = Σ_ω w_ω·|ω_e|ⁿ·Re{H Hᴴ}·S(ω)` for n = 0, 2, 4, 6 (S27), by quadratic forms (S28):
//! `m0 = aᵀP0a + 2aᵀP2b + bᵀP4b`, `m2 = aᵀP2a + 2aᵀP4b + bᵀP6b`. The frequency loop runs
//! once per heading and shape instead of once per response and cell, which is what makes
//! thousands of responses against the 2 364 cells of the IACS climate affordable.

use nalgebra::Complex;

use crate::spectral::raos::rao::Rao;

/// Entries of a symmetric 6 × 6 matrix: its upper triangle.
const PACKED: usize = 21;

/// The moment orders n = 0, 2, 4, 6 of (S27), by their index 0 … 3.
const ORDERS: usize = 4;

/// The (i, j), i ≤ j, of each packed entry, row by row.
const PAIRS: [(usize, usize); PACKED] = {
    let mut pairs = [(0, 0); PACKED];
    let (mut i, mut entry) = (0, 0);
    while i < 6 {
        let mut j = i;
        while j < 6 {
            pairs[entry] = (i, j);
            entry += 1;
            j += 1;
        }
        i += 1;
    }
    pairs
};

/// The four moment matrices `P0, P2, P4, P6` (S27) of one heading and spectral shape, or of
/// one cell, packed; units: (m² or rad²) per m² of wave amplitude × m²·s/rad of spectrum ×
/// (rad/s)ⁿ, i.e. what makes `m_n` of a response in its own unit squared × (rad/s)ⁿ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MomentMatrices {
    packed: [[f64; PACKED]; ORDERS],
}

impl Default for MomentMatrices {
    fn default() -> Self {
        Self {
            packed: [[0.0; PACKED]; ORDERS],
        }
    }
}

impl MomentMatrices {
    /// Adds `scale × other`: the spreading sum and the Hs² scaling of §13 step 3.
    pub fn add_scaled(&mut self, other: &Self, scale: f64) {
        for (mine, theirs) in self.packed.iter_mut().zip(&other.packed) {
            for (entry, add) in mine.iter_mut().zip(theirs) {
                *entry += scale * add;
            }
        }
    }
}

/// The products `Re{H_i·H_j*}` and the squared encounter frequency at every node of the
/// frequency grid, for one absolute heading: the part of (S27) shared by every spectral shape.
#[derive(Debug, Clone, PartialEq)]
pub struct HeadingProducts {
    squared_encounter: Vec<f64>,
    products: Vec<[f64; PACKED]>,
}

impl HeadingProducts {
    /// From the RAOs and the encounter frequencies ω_e (rad/s, signed or not) at each node.
    pub fn new(raos: &[Rao], encounter_frequencies: &[f64]) -> Self {
        let products = raos
            .iter()
            .map(|rao| {
                let values = rao.values();
                PAIRS.map(|(i, j)| (values[i] * values[j].conj()).re)
            })
            .collect();
        Self {
            squared_encounter: encounter_frequencies.iter().map(|w| w * w).collect(),
            products,
        }
    }

    /// `P_n` of this heading (S27) for one spectral shape given as `weighted_density[k]` =
    /// the trapezoid weight × the spectral density at node k (m²·s/rad × rad/s = m²).
    pub fn moments(&self, weighted_density: &[f64]) -> MomentMatrices {
        let mut moments = MomentMatrices::default();
        let nodes = self.products.iter().zip(&self.squared_encounter);
        for ((products, &squared), &weight) in nodes.zip(weighted_density) {
            let mut power = weight;
            for order in &mut moments.packed {
                for (entry, product) in order.iter_mut().zip(products) {
                    *entry += power * product;
                }
                power *= squared;
            }
        }
        moments
    }
}

/// The coefficients of a response in the ship's six RAOs (S20): `H_Y = Σ_j (a_j + ω_e²·b_j)·H_j`,
/// `a` from gravity (m/s² per rad for roll and pitch), `b` from the accelerations (the
/// response's unit per m, or per rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponseCoefficients {
    /// `a`: the frequency-independent part.
    pub direct: [f64; 6],
    /// `b`: the part multiplied by ω_e².
    pub inertial: [f64; 6],
}

/// One column `P_{2·order}[entry]` of the cells with its coefficients in `m0` and in `m2`
/// (S28): each column is read once for both moments.
#[derive(Debug, Clone, Copy, Default)]
struct ColumnTerm {
    column: usize,
    in_zero_order: f64,
    in_second_order: f64,
}

/// The columns of a response's quadratic forms, at most one per column of the cells.
#[derive(Debug, Clone, Copy)]
struct ColumnTerms {
    terms: [ColumnTerm; ORDERS * PACKED],
    len: usize,
}

impl ResponseCoefficients {
    /// The response's RAO (S20) from the six at a node with encounter frequency
    /// `encounter_frequency` (rad/s): in the response's unit per m of wave amplitude.
    pub fn rao(&self, raos: &Rao, encounter_frequency: f64) -> Complex<f64> {
        let squared = encounter_frequency * encounter_frequency;
        (0..6)
            .map(|j| raos.values()[j] * (self.direct[j] + squared * self.inertial[j]))
            .sum()
    }

    /// The non-zero terms of `m0` and `m2` by column: the symmetric products `a⊗a`,
    /// `a⊗b + b⊗a`, `b⊗b` against `P0, P2, P4` for m0 and `P2, P4, P6` for m2, off-diagonal
    /// entries counted twice.
    fn column_terms(&self) -> ColumnTerms {
        let (a, b) = (&self.direct, &self.inertial);
        let mut coefficients = [[0.0; 2]; ORDERS * PACKED];
        for (entry, &(i, j)) in PAIRS.iter().enumerate() {
            let twice = if i == j { 1.0 } else { 2.0 };
            let parts = [a[i] * a[j], a[i] * b[j] + b[i] * a[j], b[i] * b[j]];
            for (power, part) in parts.into_iter().enumerate() {
                coefficients[power * PACKED + entry][0] += twice * part;
                coefficients[(power + 1) * PACKED + entry][1] += twice * part;
            }
        }
        let mut terms = ColumnTerms {
            terms: [ColumnTerm::default(); ORDERS * PACKED],
            len: 0,
        };
        for (column, [in_zero_order, in_second_order]) in coefficients.into_iter().enumerate() {
            if in_zero_order != 0.0 || in_second_order != 0.0 {
                terms.terms[terms.len] = ColumnTerm {
                    column,
                    in_zero_order,
                    in_second_order,
                };
                terms.len += 1;
            }
        }
        terms
    }
}

/// The moment matrices of every cell of a climate (§13 steps 3–4), stored once per group of
/// cells whose matrices are the same up to a positive factor. A climate's cells are few
/// spectral shapes and main headings scaled by Hs² (S27: `P_n[c] = Hs_s²·Σ_j w_j·P_n[β_k + θ_j,
/// σ(s)]`), so the 2 364 cells of the IACS climate are a few hundred groups: one response's
/// moments are quadratic forms per group, each cell's the group's × its factor, and its
/// up-crossing rate the group's. The groups' matrices are stored by entry (structure of
/// arrays), so that the quadratic forms are a few long multiply-adds.
#[derive(Debug, Clone, PartialEq)]
pub struct CellMomentMatrices {
    /// Entry `entry` of `P_{2·order}` for every group, at `order * PACKED + entry`.
    columns: Vec<Vec<f64>>,
    /// Each cell's group, in cell order: groups are numbered as they first appear.
    groups: Vec<usize>,
    /// Each cell's factor s_c > 0 on its group's matrices (Hs² for a climate's cells).
    scales: Vec<f64>,
}

impl CellMomentMatrices {
    /// Cells each with matrices of its own, in cell order.
    pub fn new(cells: &[MomentMatrices]) -> Self {
        let count = cells.len();
        Self::grouped(cells, (0..count).collect(), vec![1.0; count])
    }

    /// Cells that are multiples of a few groups' matrices: cell c's are
    /// `scales[c] × group_matrices[groups[c]]`, with every `groups[c]` below
    /// `group_matrices.len()` and every scale positive. The groups are renumbered in the order
    /// their first cell appears; a group no cell uses is left out.
    pub(crate) fn grouped(
        group_matrices: &[MomentMatrices],
        groups: Vec<usize>,
        scales: Vec<f64>,
    ) -> Self {
        let mut number = vec![None; group_matrices.len()];
        let mut order = Vec::new();
        let groups = groups
            .into_iter()
            .map(|group| {
                *number[group].get_or_insert_with(|| {
                    order.push(group);
                    order.len() - 1
                })
            })
            .collect();
        let columns = (0..ORDERS * PACKED)
            .map(|column| {
                let (power, entry) = (column / PACKED, column % PACKED);
                order
                    .iter()
                    .map(|&group| group_matrices[group].packed[power][entry])
                    .collect()
            })
            .collect();
        Self {
            columns,
            groups,
            scales,
        }
    }

    /// The number of cells.
    pub fn len(&self) -> usize {
        self.groups.len()
    }

    /// Whether there is no cell.
    pub fn is_empty(&self) -> bool {
        self.groups.is_empty()
    }

    /// The number of groups of cells whose matrices are multiples of each other.
    pub fn group_count(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// Each cell's group (below [`Self::group_count`]), in cell order.
    pub fn groups(&self) -> &[usize] {
        &self.groups
    }

    /// Each cell's factor s_c > 0 on its group's matrices: its moments are s_c × the group's.
    pub fn scales(&self) -> &[f64] {
        &self.scales
    }

    /// `m0` and `m2` of `response` for every group (S28), written into `m0` and `m2` (each of
    /// length [`Self::group_count`]): in the response's unit squared, and × (rad/s)². Each
    /// column of the groups is read once for both moments.
    pub fn group_moments(&self, response: &ResponseCoefficients, m0: &mut [f64], m2: &mut [f64]) {
        let terms = response.column_terms();
        m0.fill(0.0);
        m2.fill(0.0);
        for term in &terms.terms[..terms.len] {
            let column = &self.columns[term.column];
            let (zero, second) = (term.in_zero_order, term.in_second_order);
            for ((value0, value2), entry) in m0.iter_mut().zip(m2.iter_mut()).zip(column) {
                *value0 += zero * entry;
                *value2 += second * entry;
            }
        }
    }

    /// `m0` and `m2` of `response` in every cell (S28), written into `m0` and `m2` (each of
    /// length [`Self::len`]): in the response's unit squared, and × (rad/s)².
    pub fn spectral_moments(
        &self,
        response: &ResponseCoefficients,
        m0: &mut [f64],
        m2: &mut [f64],
    ) {
        let groups = self.group_count();
        let (mut group_m0, mut group_m2) = (vec![0.0; groups], vec![0.0; groups]);
        self.group_moments(response, &mut group_m0, &mut group_m2);
        let per_cell = self.groups.iter().zip(&self.scales);
        for ((value0, value2), (&group, &scale)) in m0.iter_mut().zip(m2.iter_mut()).zip(per_cell) {
            (*value0, *value2) = (scale * group_m0[group], scale * group_m2[group]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::raos::rao::Dof;
    use proptest::prelude::*;

    /// The definition (S21) for one heading: the direct loop over frequencies.
    fn direct_moment(
        response: &ResponseCoefficients,
        raos: &[Rao],
        encounter: &[f64],
        weighted_density: &[f64],
        order: i32,
    ) -> f64 {
        raos.iter()
            .zip(encounter)
            .zip(weighted_density)
            .map(|((rao, &omega_e), &weight)| {
                weight * omega_e.abs().powi(order) * response.rao(rao, omega_e).norm_sqr()
            })
            .sum()
    }

    fn complex() -> impl Strategy<Value = Complex<f64>> {
        (-2.0..2.0_f64, -2.0..2.0_f64).prop_map(|(re, im)| Complex::new(re, im))
    }

    fn six<T: std::fmt::Debug + Clone>(
        strategy: impl Strategy<Value = T>,
    ) -> impl Strategy<Value = [T; 6]> {
        proptest::array::uniform6(strategy)
    }

    #[test]
    fn the_packed_pairs_are_the_upper_triangle_row_by_row() {
        // 6 + 5 + 4 + 3 + 2 + 1 = 21 entries: (0,0) … (0,5), (1,1) …, (5,5) last.
        assert_eq!(PAIRS[0], (0, 0));
        assert_eq!(PAIRS[5], (0, 5));
        assert_eq!(PAIRS[6], (1, 1));
        assert_eq!(PAIRS[20], (5, 5));
    }

    #[test]
    fn one_heave_rao_of_one_gives_the_spectrum_moments() {
        // H3 = 1 at every node, Y = heave (a = e3): m0 = Σ w S, and the heave acceleration
        // (b = e3) has m0 = Σ w S ω_e⁴ and m2 = Σ w S ω_e⁶. Two nodes at ω_e = 0.5 and 1.0
        // with w·S = 2 and 3: m0 = 5; acceleration m0 = 2·0.0625 + 3 = 3.125, m2 = 2·0.015625 + 3
        // = 3.03125.
        let mut rao = Rao::ZERO;
        rao[Dof::Heave] = Complex::new(1.0, 0.0);
        let products = HeadingProducts::new(&[rao, rao], &[0.5, 1.0]);
        let cells = CellMomentMatrices::new(&[products.moments(&[2.0, 3.0])]);
        let (mut m0, mut m2) = ([0.0], [0.0]);
        let heave = ResponseCoefficients {
            direct: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            inertial: [0.0; 6],
        };
        cells.spectral_moments(&heave, &mut m0, &mut m2);
        assert_eq!(m0[0], 5.0);
        // m2 of the displacement: 2·0.25 + 3·1 = 3.5.
        assert_eq!(m2[0], 3.5);
        let acceleration = ResponseCoefficients {
            direct: [0.0; 6],
            inertial: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        };
        cells.spectral_moments(&acceleration, &mut m0, &mut m2);
        assert_eq!(m0[0], 3.125);
        assert_eq!(m2[0], 3.03125);
    }

    #[test]
    fn grouped_cells_have_their_groups_moments_times_their_factors() {
        // Two groups A (heave 1 at ω_e 0.5, w·S 2) and B (the same at ω_e 1.0); cells B×4,
        // A×1, B×9: as cells of their own, heave m0 is 4·2, 1·2, 9·2 = 8, 2, 18 and m2 is
        // 4·2·1, 1·2·0.25, 9·2·1 = 8, 0.5, 18. B appears first, so it is renumbered group 0.
        let mut rao = Rao::ZERO;
        rao[Dof::Heave] = Complex::new(1.0, 0.0);
        let group = |omega_e: f64| HeadingProducts::new(&[rao], &[omega_e]).moments(&[2.0]);
        let grouped = CellMomentMatrices::grouped(
            &[group(0.5), group(1.0)],
            vec![1, 0, 1],
            vec![4.0, 1.0, 9.0],
        );
        assert_eq!(grouped.groups(), [0, 1, 0]);
        let heave = ResponseCoefficients {
            direct: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            inertial: [0.0; 6],
        };
        let (mut m0, mut m2) = ([0.0; 3], [0.0; 3]);
        grouped.spectral_moments(&heave, &mut m0, &mut m2);
        assert_eq!(m0, [8.0, 2.0, 18.0]);
        assert_eq!(m2, [8.0, 0.5, 18.0]);
    }

    proptest! {
        #[test]
        fn the_moment_matrix_form_equals_the_direct_loop(
            raos in proptest::collection::vec(six(complex()).prop_map(Rao::new), 1..12),
            direct in six(-10.0..10.0_f64),
            inertial in six(-10.0..10.0_f64),
            encounter_seed in proptest::collection::vec(-2.0..2.0_f64, 12),
            weight_seed in proptest::collection::vec(0.0..1.0_f64, 12),
            spread in (0.0..1.0_f64, 0.0..1.0_f64),
        ) {
            // Two headings (the same RAOs at different ω_e and weights) spread into one cell
            // with weights spread.0 and spread.1: the cell's m0 and m2 equal the weighted
            // direct loops (S21) to rounding.
            let nodes = raos.len();
            let (encounter, weights) = (&encounter_seed[..nodes], &weight_seed[..nodes]);
            let reversed: Vec<f64> = encounter.iter().rev().copied().collect();
            let response = ResponseCoefficients { direct, inertial };
            let mut cell = MomentMatrices::default();
            cell.add_scaled(&HeadingProducts::new(&raos, encounter).moments(weights), spread.0);
            cell.add_scaled(&HeadingProducts::new(&raos, &reversed).moments(weights), spread.1);
            let cells = CellMomentMatrices::new(&[cell]);
            let (mut m0, mut m2) = ([0.0], [0.0]);
            cells.spectral_moments(&response, &mut m0, &mut m2);
            for (order, value) in [(0, m0[0]), (2, m2[0])] {
                let expected = spread.0 * direct_moment(&response, &raos, encounter, weights, order)
                    + spread.1 * direct_moment(&response, &raos, &reversed, weights, order);
                prop_assert!((value - expected).abs() <= 1e-10 * expected.abs().max(1e-300),
                    "m{order}: {value} vs the direct loop's {expected}");
            }
        }
    }
}
