//! The moment matrices of every cell of a wave climate, and of one sea state
//! (`docs/spectral-method.md` §13 steps 1–3).
//!
//! 1. The RAOs on the grid, once per absolute heading;
//! 2. `P_n[b, σ]` (S27) per absolute heading b and spectral shape σ, at Hs = 1 m;
//! 3. `P_n[c] = Hs_s²·Σ_j w_j·P_n[β_k + θ_j, σ(s)]` per cell c = (sea state s, main heading k),
//!    kept as the (k, σ) sum and the factor Hs_s².
//!
//! Everything here depends only on the RAOs, the grid, the climate, the speed and g, not on
//! the responses asked for, so one pass serves every response of a request.

use crate::quantities::Gravity;
use crate::spectral::raos::rao::Rao;
use crate::spectral::sea::climate::WaveClimate;
use crate::spectral::sea::encounter::encounter_frequency;
use crate::spectral::sea::grid::FrequencyGrid;
use crate::spectral::sea::spectrum::{SeaState, SpectralShape};
use crate::spectral::sea::spreading::Spreading;
use crate::spectral::statistics::moments::{CellMomentMatrices, HeadingProducts, MomentMatrices};

/// The canonical RAOs at the motion reference point for a wave frequency (rad/s) and a
/// heading (deg, the direction the waves travel to), at the speed of the case.
pub type RaoLookup<'a> = &'a dyn Fn(f64, f64) -> Rao;

/// The sea around the ship: the grid the moments are summed on, the ship's speed (m/s) and
/// gravity.
#[derive(Debug, Clone, Copy)]
pub struct Encounter<'a> {
    /// The frequency grid (§4.4).
    pub grid: &'a FrequencyGrid,
    /// The ship's speed U, in m/s.
    pub speed_m_s: f64,
    /// Gravity g.
    pub gravity: Gravity,
}

impl Encounter<'_> {
    /// The RAO products of one absolute heading on the grid (§13 step 1).
    fn products(&self, raos: RaoLookup<'_>, heading_deg: f64) -> HeadingProducts {
        let frequencies = self.grid.frequencies_rad_s();
        let at_nodes: Vec<Rao> = frequencies
            .iter()
            .map(|&omega| raos(omega, heading_deg))
            .collect();
        let encounter: Vec<f64> = frequencies
            .iter()
            .map(|&omega| encounter_frequency(omega, heading_deg, self.speed_m_s, self.gravity))
            .collect();
        HeadingProducts::new(&at_nodes, &encounter)
    }

    /// The trapezoid weight × the density at Hs = 1 m of a sea state's shape at every node.
    fn weighted_density(&self, shape: &SpectralShape) -> Vec<f64> {
        self.grid
            .unit_height_densities(shape)
            .iter()
            .zip(self.grid.weights_rad_s())
            .map(|(density, weight)| density * weight)
            .collect()
    }
}

/// The moment matrices of every cell of `climate`, in the climate's cell order (S27, §13
/// steps 1–3), with `raos` evaluated at the climate's speed.
pub fn climate_cells(
    climate: &WaveClimate,
    encounter: &Encounter<'_>,
    raos: RaoLookup<'_>,
) -> CellMomentMatrices {
    let spreading = climate.spreading();
    let densities: Vec<Vec<f64>> = climate
        .shapes()
        .iter()
        .map(|shape| encounter.weighted_density(shape))
        .collect();
    // Heading by heading, each heading's matrices go straight into the spread sums of the
    // main headings that spread onto it, so memory stays at main headings × shapes (at most
    // the cells) whatever the spreading; a heading no main heading reaches is never evaluated.
    let mut reached_by: Vec<Vec<(usize, f64)>> = vec![Vec::new(); spreading.heading_count()];
    for (main_index, main) in climate.main_headings().iter().enumerate() {
        for (heading, weight) in spreading.spread(main.absolute_heading_index) {
            reached_by[heading].push((main_index, weight));
        }
    }
    let mut spread_per_main =
        vec![vec![MomentMatrices::default(); densities.len()]; climate.main_headings().len()];
    for (heading, mains) in reached_by.iter().enumerate() {
        if mains.is_empty() {
            continue;
        }
        let products = encounter.products(raos, spreading.heading_deg(heading));
        for (shape, density) in densities.iter().enumerate() {
            let moments = products.moments(density);
            for &(main, weight) in mains {
                spread_per_main[main][shape].add_scaled(&moments, weight);
            }
        }
    }
    // A cell is its (main heading, shape)'s spread sea scaled by Hs² (§13 step 3): the
    // groups of multiples the long-term solve works on.
    let shapes = densities.len();
    let (groups, scales) = climate
        .cells()
        .iter()
        .map(|cell| {
            let height = cell.significant_wave_height_m;
            (
                cell.main_heading * shapes + cell.shape_index,
                height * height,
            )
        })
        .unzip();
    let group_matrices: Vec<MomentMatrices> = spread_per_main.into_iter().flatten().collect();
    CellMomentMatrices::grouped(&group_matrices, groups, scales)
}

/// The moment matrices of one sea state around the main heading `heading_deg` (any value),
/// spread by `spreading` with offsets taken from `heading_deg` directly (§4.3).
pub fn sea_state_cell(
    sea_state: &SeaState,
    heading_deg: f64,
    spreading: &Spreading,
    encounter: &Encounter<'_>,
    raos: RaoLookup<'_>,
) -> CellMomentMatrices {
    let density = encounter.weighted_density(sea_state.shape());
    let mut matrices = MomentMatrices::default();
    let height = sea_state.significant_wave_height_m();
    for (&offset, &weight) in spreading.offset_steps().iter().zip(spreading.weights()) {
        let heading = (heading_deg + f64::from(offset) * spreading.step_deg()).rem_euclid(360.0);
        let products = encounter.products(raos, heading);
        matrices.add_scaled(&products.moments(&density), weight * height * height);
    }
    CellMomentMatrices::new(&[matrices])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::raos::rao::Dof;
    use crate::spectral::sea::iacs;
    use crate::spectral::sea::spectrum::{Spectrum, WavePeriod};
    use crate::spectral::sea::spreading::SpreadingFunction;
    use crate::spectral::statistics::moments::ResponseCoefficients;
    use nalgebra::Complex;

    /// A ship that heaves with the waves and does nothing else: H3 = 1 at every frequency.
    fn heaving(_omega: f64, _heading: f64) -> Rao {
        let mut raos = Rao::ZERO;
        raos[Dof::Heave] = Complex::new(1.0, 0.0);
        raos
    }

    fn heave() -> ResponseCoefficients {
        ResponseCoefficients {
            direct: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            inertial: [0.0; 6],
        }
    }

    fn gravity() -> Gravity {
        Gravity::new(9.81).unwrap()
    }

    fn moments_of(
        cells: &CellMomentMatrices,
        response: &ResponseCoefficients,
    ) -> (Vec<f64>, Vec<f64>) {
        let (mut m0, mut m2) = (vec![0.0; cells.len()], vec![0.0; cells.len()]);
        cells.spectral_moments(response, &mut m0, &mut m2);
        (m0, m2)
    }

    #[test]
    fn a_heaving_raft_has_the_sea_state_variance_in_every_cell_at_any_speed() {
        // With H3 = 1 the heave spectrum is the wave spectrum at every heading, so each cell's
        // heave m0 is its sea state's Hs²/16 (S11) less what the grid leaves outside (at most
        // 0.1 %, §4.4), whatever the spreading and the speed (T12: m0 is integrated over wave
        // frequency). Its m2 does depend on the speed: in head seas ω_e > ω.
        let mut results = Vec::new();
        for speed_knots in [0.0, 20.0] {
            let climate = WaveClimate::new(crate::spectral::sea::climate::WaveClimateInput {
                speed_knots,
                ..iacs::preset()
            })
            .unwrap();
            let grid = FrequencyGrid::new(climate.shapes(), &[]).unwrap();
            let encounter = Encounter {
                grid: &grid,
                speed_m_s: climate.speed_m_s(),
                gravity: gravity(),
            };
            let cells = climate_cells(&climate, &encounter, &heaving);
            assert_eq!(cells.len(), 2364);
            let (m0, m2) = moments_of(&cells, &heave());
            for (cell, m0) in climate.cells().iter().zip(&m0) {
                let expected = cell.significant_wave_height_m.powi(2) / 16.0;
                assert!((m0 / expected - 1.0).abs() <= 1e-3, "{m0} vs {expected}");
            }
            results.push((m0, m2));
        }
        let (still, moving) = (&results[0], &results[1]);
        for (a, b) in still.0.iter().zip(&moving.0) {
            assert!((a - b).abs() <= 1e-12 * a, "m0 {a} at 0 kn, {b} at 20 kn");
        }
        // At speed ω_e ≠ ω at every heading but the beam: the second moments must change.
        assert!(
            still
                .1
                .iter()
                .zip(&moving.1)
                .any(|(a, b)| (a - b).abs() > 1e-3 * a)
        );
    }

    #[test]
    fn one_sea_state_spreads_without_changing_the_heave_variance() {
        // Hs 4 m, Tz 8 s, PM, cos² at 10°: the weights sum to 1 (S15), so heave m0 is
        // 16/16 = 1 m² to the grid's 0.1 %, as in the long-crested sea.
        let sea_state = SeaState::new(
            &Spectrum::pierson_moskowitz(),
            4.0,
            WavePeriod::ZeroUpcrossing(8.0),
        )
        .unwrap();
        let grid = FrequencyGrid::new(std::slice::from_ref(sea_state.shape()), &[]).unwrap();
        let encounter = Encounter {
            grid: &grid,
            speed_m_s: 5.0,
            gravity: gravity(),
        };
        for spreading in [SpreadingFunction::none(), SpreadingFunction::cos_squared()] {
            let spreading = Spreading::new(spreading, 10.0).unwrap();
            let cell = sea_state_cell(&sea_state, 135.0, &spreading, &encounter, &heaving);
            let (m0, _) = moments_of(&cell, &heave());
            assert!((m0[0] - 1.0).abs() <= 1e-3, "{}", m0[0]);
        }
    }
}
