//! A long-term case: a wave climate met by a ship (`docs/spectral-method.md` §8, §13): its
//! grid, its cells' moment matrices, and the long-term value of any response over them.

use crate::quantities::Gravity;
use crate::spectral::case_grid::{CaseError, CaseGrid};
use crate::spectral::raos::rao::ShipRaos;
use crate::spectral::response::motions::MotionQuantity;
use crate::spectral::sea::climate::WaveClimate;
use crate::spectral::statistics::climate_moments::{Encounter, climate_cells};
use crate::spectral::statistics::long_term::{LongTermError, Weighting};
use crate::spectral::statistics::long_term_response::{
    Exceedance, LongTermResponse, LongTermSolver,
};
use crate::spectral::statistics::moments::CellMomentMatrices;

/// A climate with the ship's RAOs summed into every cell (§13 steps 1–3).
#[derive(Debug, Clone)]
pub struct ClimateCase {
    climate: WaveClimate,
    grid: CaseGrid,
    cells: CellMomentMatrices,
}

impl ClimateCase {
    /// The case of `climate` for a ship with `raos`, at the climate's speed.
    pub fn new(climate: WaveClimate, raos: &ShipRaos, gravity: Gravity) -> Result<Self, CaseError> {
        let grid = CaseGrid::new(climate.shapes(), raos)?;
        let speed_m_s = climate.speed_m_s();
        let encounter = Encounter {
            grid: &grid.grid,
            speed_m_s,
            gravity,
        };
        let lookup = |omega: f64, heading: f64| raos.rao(omega, heading, speed_m_s);
        let cells = climate_cells(&climate, &encounter, &lookup);
        Ok(Self {
            climate,
            grid,
            cells,
        })
    }

    /// The climate.
    pub fn climate(&self) -> &WaveClimate {
        &self.climate
    }

    /// The frequency grid and the table's coverage.
    pub fn grid(&self) -> &CaseGrid {
        &self.grid
    }

    /// A solver of responses at `exceedance` under `weighting`.
    pub fn solver(&self, weighting: Weighting, exceedance: Exceedance) -> LongTermSolver<'_> {
        LongTermSolver::new(
            &self.cells,
            self.climate.cell_probabilities(),
            weighting,
            exceedance,
        )
    }

    /// The twelve long-term motion statistics at the motion reference point (§11), in the
    /// order of [`MotionQuantity::ALL`]: m, rad, m/s², rad/s².
    pub fn motion_statistics(
        &self,
        weighting: Weighting,
        exceedance: Exceedance,
    ) -> Result<Vec<LongTermResponse>, LongTermError> {
        let mut solver = self.solver(weighting, exceedance);
        MotionQuantity::ALL
            .iter()
            .map(|quantity| solver.solve(&quantity.coefficients()))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::paper_ship_raos as paper_ship;
    use crate::spectral::sea::climate::{
        MainHeadingInput, MainHeadings, PeriodParameter, ScatterDiagram, WaveClimateInput,
    };
    use crate::spectral::sea::encounter::encounter_frequency;
    use crate::spectral::sea::spectrum::Spectrum;
    use crate::spectral::sea::spreading::SpreadingFunction;
    use proptest::prelude::*;

    /// A climate of the given (Hs, Tz, occurrences) classes, long-crested, at one main heading.
    fn climate(classes: &[(f64, f64, f64)], heading_deg: f64, height_scale: f64) -> WaveClimate {
        WaveClimate::new(input(classes, heading_deg, height_scale)).unwrap()
    }

    /// The input of [`climate`].
    fn input(classes: &[(f64, f64, f64)], heading_deg: f64, height_scale: f64) -> WaveClimateInput {
        let mut heights: Vec<f64> = classes.iter().map(|class| class.0 * height_scale).collect();
        let mut periods: Vec<f64> = classes.iter().map(|class| class.1).collect();
        heights.sort_by(f64::total_cmp);
        heights.dedup();
        periods.sort_by(f64::total_cmp);
        periods.dedup();
        let mut occurrences = vec![vec![0.0; periods.len()]; heights.len()];
        for &(height, period, count) in classes {
            let row = heights
                .iter()
                .position(|&h| h == height * height_scale)
                .unwrap();
            let column = periods.iter().position(|&t| t == period).unwrap();
            occurrences[row][column] += count;
        }
        WaveClimateInput {
            scatter: ScatterDiagram {
                period_parameter: PeriodParameter::ZeroUpcrossing,
                significant_wave_heights_m: heights,
                periods_s: periods,
                occurrences,
            },
            spectrum: Spectrum::pierson_moskowitz(),
            spreading: SpreadingFunction::none(),
            spreading_step_deg: 30.0,
            main_headings: MainHeadings::Explicit(vec![MainHeadingInput {
                heading_deg,
                probability: 1.0,
            }]),
            speed_knots: 5.0,
        }
    }

    #[test]
    fn one_cell_gives_the_rayleigh_value_of_the_direct_frequency_loop() {
        // One sea state (Hs 6 m, Tz 9 s) in bow seas (150°), long-crested: every statistic is
        // √(2·m0·ln 10⁸) (T14) with m0 from the definition (S21), the frequency loop over the
        // case's own grid: Σ w_ω·|H_Y(ω)|²·S(ω), written out here from the RAOs.
        let case = ClimateCase::new(
            climate(&[(6.0, 9.0, 1.0)], 150.0, 1.0),
            &paper_ship(),
            Gravity::STANDARD,
        )
        .unwrap();
        let statistics = case
            .motion_statistics(Weighting::Cycles, Exceedance::PerCycle(1e-8))
            .unwrap();
        let grid = &case.grid().grid;
        let shape = &case.climate().shapes()[0];
        let speed = case.climate().speed_m_s();
        for (quantity, statistic) in MotionQuantity::ALL.iter().zip(&statistics) {
            let coefficients = quantity.coefficients();
            let m0: f64 = grid
                .frequencies_rad_s()
                .iter()
                .zip(grid.weights_rad_s())
                .map(|(&omega, weight)| {
                    let rao = paper_ship().rao(omega, 150.0, speed);
                    let omega_e = encounter_frequency(omega, 150.0, speed, Gravity::STANDARD);
                    weight
                        * 36.0
                        * shape.density_at_unit_height(omega)
                        * coefficients.rao(&rao, omega_e).norm_sqr()
                })
                .sum();
            let expected = (2.0 * m0 * 1e8_f64.ln()).sqrt();
            approx::assert_relative_eq!(statistic.design_value, expected, max_relative = 1e-6);
        }
        // Bow seas heave and pitch a 386 m ship: its heave amplitude is a metre or more.
        assert!(
            statistics[2].design_value > 1.0,
            "{}",
            statistics[2].design_value
        );
    }

    #[test]
    fn a_mirrored_point_has_the_same_statistics_in_a_symmetric_climate() {
        // §14 T20 for points: the closed form obeys the mirror rule H_j(360° − β) = σ_j·H_j(β)
        // (T13b) and the climate's headings 30° and 330° are equally likely, so a point at
        // y → −y sees f_x and f_z unchanged and f_y mirrored: every long-term value is the
        // same, and so are the shares of its contributions (the cells swap headings).
        let classes = [(3.0, 7.0, 4.0), (6.0, 9.0, 2.0), (9.0, 11.0, 1.0)];
        let climate = WaveClimate::new(WaveClimateInput {
            main_headings: MainHeadings::Explicit(vec![
                MainHeadingInput {
                    heading_deg: 30.0,
                    probability: 0.5,
                },
                MainHeadingInput {
                    heading_deg: 330.0,
                    probability: 0.5,
                },
            ]),
            ..input(&classes, 30.0, 1.0)
        })
        .unwrap();
        let case = ClimateCase::new(climate, &paper_ship(), Gravity::STANDARD).unwrap();
        let mut solver = case.solver(Weighting::Cycles, Exceedance::PerCycle(1e-8));
        let point = crate::ShipVector::new(120.0, -19.5, 35.5);
        let mirrored = crate::ShipVector::new(120.0, 19.5, 35.5);
        let forces = |solver: &mut LongTermSolver<'_>, offset| {
            crate::spectral::response::point::specific_force(offset, Gravity::STANDARD)
                .map(|component| solver.solve(&component).unwrap().design_value)
        };
        let (a, b) = (forces(&mut solver, point), forces(&mut solver, mirrored));
        for (a, b) in a.iter().zip(&b) {
            approx::assert_relative_eq!(a, b, max_relative = 1e-9);
        }
        assert!(a[1] > 0.5, "a transverse design value of {} m/s²", a[1]);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(8))]

        #[test]
        fn long_term_values_scale_with_the_wave_height(
            classes in proptest::collection::vec((1.0..8.0_f64, 5.0..14.0_f64, 0.1..10.0_f64), 1..4),
            heading in (0..12).prop_map(|step| f64::from(step) * 30.0),
            scale in 0.5..2.0_f64,
        ) {
            // The RAOs are linear: every Hs × c scales every cell's m0 by c² and leaves ν,
            // the weights and the shapes alone, so every design value scales by c.
            let base = ClimateCase::new(climate(&classes, heading, 1.0), &paper_ship(), Gravity::STANDARD).unwrap();
            let scaled = ClimateCase::new(climate(&classes, heading, scale), &paper_ship(), Gravity::STANDARD).unwrap();
            let exceedance = Exceedance::PerCycle(1e-8);
            let a = base.motion_statistics(Weighting::Cycles, exceedance).unwrap();
            let b = scaled.motion_statistics(Weighting::Cycles, exceedance).unwrap();
            for (a, b) in a.iter().zip(&b) {
                prop_assert!((b.design_value - scale * a.design_value).abs() <= 1e-6 * b.design_value.max(1e-12),
                    "{} vs {} × {}", b.design_value, scale, a.design_value);
            }
        }
    }
}
