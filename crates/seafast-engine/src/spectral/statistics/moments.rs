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

/// One term `coefficient × P_order[entry]` of a quadratic form (S28).
#[derive(Debug, Clone, Copy)]
struct Term {
    order: usize,
    entry: usize,
    coefficient: f64,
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

    /// The non-zero terms of `m0` (`shift` 0) or `m2` (`shift` 1) in packed entries: the
    /// symmetric products `a⊗a`, `a⊗b + b⊗a`, `b⊗b` against `P_{2·shift}`, `P_{2·shift+2}`,
    /// `P_{2·shift+4}`, off-diagonal entries counted twice.
    fn terms(&self, shift: usize) -> Vec<Term> {
        let (a, b) = (&self.direct, &self.inertial);
        let mut terms = Vec::new();
        for (entry, &(i, j)) in PAIRS.iter().enumerate() {
            let twice = if i == j { 1.0 } else { 2.0 };
            let parts = [a[i] * a[j], a[i] * b[j] + b[i] * a[j], b[i] * b[j]];
            for (power, part) in parts.into_iter().enumerate() {
                let coefficient = twice * part;
                if coefficient != 0.0 {
                    terms.push(Term {
                        order: shift + power,
                        entry,
                        coefficient,
                    });
                }
            }
        }
        terms
    }
}

/// The moment matrices of every cell of a climate, stored by entry (structure of arrays) so
/// that one response's moments over all cells are a few long multiply-adds (§13 step 4).
#[derive(Debug, Clone, PartialEq)]
pub struct CellMomentMatrices {
    cells: usize,
    /// Entry `entry` of `P_{2·order}` for every cell, at `order * PACKED + entry`.
    columns: Vec<Vec<f64>>,
}

impl CellMomentMatrices {
    /// From each cell's matrices, in cell order.
    pub fn new(cells: &[MomentMatrices]) -> Self {
        let columns = (0..ORDERS * PACKED)
            .map(|column| {
                let (order, entry) = (column / PACKED, column % PACKED);
                cells.iter().map(|cell| cell.packed[order][entry]).collect()
            })
            .collect();
        Self {
            cells: cells.len(),
            columns,
        }
    }

    /// The number of cells.
    pub fn len(&self) -> usize {
        self.cells
    }

    /// Whether there is no cell.
    pub fn is_empty(&self) -> bool {
        self.cells == 0
    }

    /// `m0` and `m2` of `response` in every cell (S28), written into `m0` and `m2` (each of
    /// length [`Self::len`]): in the response's unit squared, and × (rad/s)².
    pub fn spectral_moments(
        &self,
        response: &ResponseCoefficients,
        m0: &mut [f64],
        m2: &mut [f64],
    ) {
        for (shift, out) in [(0, m0), (1, m2)] {
            out.fill(0.0);
            for term in response.terms(shift) {
                let column = &self.columns[term.order * PACKED + term.entry];
                for (value, entry) in out.iter_mut().zip(column) {
                    *value += term.coefficient * entry;
                }
            }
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
