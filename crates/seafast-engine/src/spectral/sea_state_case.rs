//! A short-term case: one sea state met by a ship for a duration (`docs/spectral-method.md`
//! §7): its grid, its one spread cell, and the short-term statistics of any response.

use crate::quantities::Gravity;
use crate::spectral::case_grid::{CaseError, CaseGrid};
use crate::spectral::raos::rao::ShipRaos;
use crate::spectral::sea::spectrum::SeaState;
use crate::spectral::sea::spreading::Spreading;
use crate::spectral::statistics::climate_moments::{Encounter, sea_state_cell};
use crate::spectral::statistics::moments::{CellMomentMatrices, ResponseCoefficients};
use crate::spectral::statistics::short_term::{ShortTermError, ShortTermStatistics};

/// Where a sea state comes from and how long it lasts.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaStateExposure {
    /// The sea state.
    pub sea_state: SeaState,
    /// The main heading β̄ the waves travel to, in degrees (any value).
    pub heading_deg: f64,
    /// The spreading around it.
    pub spreading: Spreading,
    /// The ship's speed U, in m/s.
    pub speed_m_s: f64,
    /// How long it lasts, in s.
    pub duration_s: f64,
}

/// A sea state with the ship's RAOs summed into its cell.
#[derive(Debug, Clone)]
pub struct SeaStateCase {
    exposure: SeaStateExposure,
    grid: CaseGrid,
    cell: CellMomentMatrices,
}

impl SeaStateCase {
    /// The case of `exposure` for a ship with `raos`.
    pub fn new(
        exposure: SeaStateExposure,
        raos: &ShipRaos,
        gravity: Gravity,
    ) -> Result<Self, CaseError> {
        let grid = CaseGrid::new(std::slice::from_ref(exposure.sea_state.shape()), raos)?;
        let encounter = Encounter {
            grid: &grid.grid,
            speed_m_s: exposure.speed_m_s,
            gravity,
        };
        let lookup = |omega: f64, heading: f64| raos.rao(omega, heading, exposure.speed_m_s);
        let cell = sea_state_cell(
            &exposure.sea_state,
            exposure.heading_deg,
            &exposure.spreading,
            &encounter,
            &lookup,
        );
        Ok(Self {
            exposure,
            grid,
            cell,
        })
    }

    /// The sea state, heading, spreading, speed and duration.
    pub fn exposure(&self) -> &SeaStateExposure {
        &self.exposure
    }

    /// The frequency grid and the table's coverage.
    pub fn grid(&self) -> &CaseGrid {
        &self.grid
    }

    /// The short-term statistics of `response` over the duration.
    pub fn statistics(
        &self,
        response: &ResponseCoefficients,
    ) -> Result<ShortTermStatistics, ShortTermError> {
        let (mut m0, mut m2) = ([0.0], [0.0]);
        self.cell.spectral_moments(response, &mut m0, &mut m2);
        ShortTermStatistics::new(m0[0], m2[0], self.exposure.duration_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectral::raos::rao::Dof;
    use crate::spectral::raos::table::CanonicalTable;
    use crate::spectral::response::motions::MotionQuantity;
    use crate::spectral::sea::spectrum::{Spectrum, WavePeriod};
    use crate::spectral::sea::spreading::SpreadingFunction;

    #[test]
    fn a_raft_heaves_with_the_sea_state() {
        // A raft table (heave 1 at every frequency and heading) under a PM sea of Hs 4 m, Tz 8 s
        // for 3 h, at rest: heave is the wave elevation, so m0 = 16/16 = 1 m² (to the grid's
        // 0.1 %) and the significant amplitude 2 m. Its Tz is not quite the sea's 8 s: the
        // grid stops where 0.05 % of m0 is left (§4.4, x_h = −ln 0.9995 in x = b/ω⁴), but the
        // m2 integrand decays only as ω⁻³, so with S of (S11) the part of m2 above ω_hi is
        // (2/√π)·√x_h = 0.025236 of it, and Tz = 8/√(1 − 0.025236) = 8.1029 s (the m0 lost and
        // the rounding of the grid's ends move it by under 0.1 %).
        let frequencies: Vec<f64> = (1..=40).map(|step| f64::from(step) * 0.1).collect();
        let headings: Vec<f64> = (0..12).map(|step| f64::from(step) * 30.0).collect();
        let table = crate::spectral::raos::fixtures::raft_table(
            crate::spectral::raos::conventions::TableConventions::canonical(
                crate::spectral::raos::conventions::OutsideRange::Raft,
                Default::default(),
            ),
            &frequencies,
            &headings,
            0.0,
            Gravity::STANDARD,
        );
        let raos = ShipRaos::Table(
            CanonicalTable::new(&table, crate::ShipPoint::origin(), 0.0, Gravity::STANDARD)
                .unwrap(),
        );
        let sea_state = SeaState::new(
            &Spectrum::pierson_moskowitz(),
            4.0,
            WavePeriod::ZeroUpcrossing(8.0),
        )
        .unwrap();
        let exposure = SeaStateExposure {
            sea_state,
            heading_deg: 200.0,
            spreading: Spreading::new(SpreadingFunction::cos_squared(), 10.0).unwrap(),
            speed_m_s: 0.0,
            duration_s: 3.0 * 3600.0,
        };
        let case = SeaStateCase::new(exposure, &raos, Gravity::STANDARD).unwrap();
        let heave = case
            .statistics(&MotionQuantity::Displacement(Dof::Heave).coefficients())
            .unwrap();
        approx::assert_relative_eq!(heave.standard_deviation(), 1.0, max_relative = 1e-3);
        approx::assert_relative_eq!(heave.significant_amplitude(), 2.0, max_relative = 1e-3);
        approx::assert_relative_eq!(
            heave.zero_upcrossing_period_s().unwrap(),
            8.1029,
            max_relative = 1e-3
        );
    }
}
