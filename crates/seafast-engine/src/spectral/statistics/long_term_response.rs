//! The long-term value of one response over a climate's cells (`docs/spectral-method.md` §8,
//! §13 steps 4–5): its per-cell moments from the moment matrices (S28), then its design value
//! at a per-cycle probability or a return period, with the cells that contribute most.

use crate::spectral::statistics::long_term::{
    Contribution, LongTermError, LongTermWorkspace, Weighting,
};
use crate::spectral::statistics::moments::{CellMomentMatrices, ResponseCoefficients};

/// What a long-term value is asked at (§8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Exceedance {
    /// The per-cycle exceedance probability q of the design value (10⁻⁸ in the rules).
    PerCycle(f64),
    /// A return period T_R, in years: the level expected to be exceeded once in T_R (cycle
    /// weighting only).
    ReturnPeriodYears(f64),
}

/// The long-term statistics of one response, in the response's unit u.
#[derive(Debug, Clone, PartialEq)]
pub struct LongTermResponse {
    /// The design value x_q, in u.
    pub design_value: f64,
    /// q: as asked, or `1/(T_R·n(0))` for a return period.
    pub exceedance_probability_per_cycle: f64,
    /// n(0), the response's expected cycles per year.
    pub cycles_per_year: f64,
    /// Σ p_c / Σ p_c ν_c, in s; `None` without any cycle.
    pub mean_zero_upcrossing_period_s: Option<f64>,
    /// The five largest shares of the expected exceedances of the design value, largest first.
    pub contributions: Vec<Contribution>,
}

/// Solves one response after another against the same cells without allocating per response.
#[derive(Debug)]
pub struct LongTermSolver<'a> {
    cells: &'a CellMomentMatrices,
    weighting: Weighting,
    exceedance: Exceedance,
    /// m0 and m2 of the response being solved, per group of cells.
    zero_order_moments: Vec<f64>,
    second_order_moments: Vec<f64>,
    workspace: LongTermWorkspace,
}

impl<'a> LongTermSolver<'a> {
    /// A solver over `cells` with their probabilities p_c (same order), at `exceedance`.
    pub fn new(
        cells: &'a CellMomentMatrices,
        probabilities: &'a [f64],
        weighting: Weighting,
        exceedance: Exceedance,
    ) -> Self {
        Self {
            cells,
            weighting,
            exceedance,
            zero_order_moments: vec![0.0; cells.group_count()],
            second_order_moments: vec![0.0; cells.group_count()],
            workspace: LongTermWorkspace::for_cells(probabilities, cells),
        }
    }

    /// The long-term statistics of `response`.
    pub fn solve(
        &mut self,
        response: &ResponseCoefficients,
    ) -> Result<LongTermResponse, LongTermError> {
        self.cells.group_moments(
            response,
            &mut self.zero_order_moments,
            &mut self.second_order_moments,
        );
        let mut distribution = self.workspace.grouped_distribution(
            &self.zero_order_moments,
            &self.second_order_moments,
            self.weighting,
        )?;
        let probability = match self.exceedance {
            Exceedance::PerCycle(q) => q,
            Exceedance::ReturnPeriodYears(years) => {
                distribution.return_period_exceedance_probability(years)?
            }
        };
        let design = distribution.design_level(probability)?;
        Ok(LongTermResponse {
            design_value: design.level,
            exceedance_probability_per_cycle: probability,
            cycles_per_year: distribution.cycles_per_year(),
            mean_zero_upcrossing_period_s: distribution.mean_zero_upcrossing_period_s(),
            contributions: design.contributions.to_vec(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::raos::rao::{Dof, Rao};
    use crate::spectral::statistics::moments::{HeadingProducts, MomentMatrices};
    use nalgebra::Complex;

    #[test]
    fn one_cell_gives_the_rayleigh_design_value() {
        // §14 T14: one cell of m0 = 2 (a heave RAO of 1 on one node with w·S = 2):
        // x_q(10⁻⁸) = √(2·2·ln 10⁸) = 8.583864, and the one cell carries every exceedance.
        let mut raos = Rao::ZERO;
        raos[Dof::Heave] = Complex::new(1.0, 0.0);
        let mut cell = MomentMatrices::default();
        cell.add_scaled(&HeadingProducts::new(&[raos], &[0.6]).moments(&[2.0]), 1.0);
        let cells = CellMomentMatrices::new(&[cell]);
        let heave = ResponseCoefficients {
            direct: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            inertial: [0.0; 6],
        };
        let mut solver = LongTermSolver::new(
            &cells,
            &[1.0],
            Weighting::Cycles,
            Exceedance::PerCycle(1e-8),
        );
        let answer = solver.solve(&heave).unwrap();
        approx::assert_abs_diff_eq!(answer.design_value, 8.583864, epsilon = 1e-6);
        assert_eq!(answer.contributions.len(), 1);
        approx::assert_abs_diff_eq!(answer.contributions[0].share, 1.0, epsilon = 1e-12);
        // ν = ω_e/(2π) for one frequency: √(m2/m0) = 0.6, so the mean period is 2π/0.6.
        let period = answer.mean_zero_upcrossing_period_s.unwrap();
        approx::assert_abs_diff_eq!(period, 2.0 * std::f64::consts::PI / 0.6, epsilon = 1e-12);
    }
}
