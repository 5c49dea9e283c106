//! How much of the sea's energy falls outside an RAO table's frequency band
//! (`docs/spectral-method.md` §2.3 step 7), and the grid of a case (§4.4), which both depend
//! on the sea states used and on the table.

use std::fmt;

use crate::spectral::raos::conventions::OutsideRange;
use crate::spectral::raos::rao::ShipRaos;
use crate::spectral::sea::grid::{FrequencyGrid, GridError};
use crate::spectral::sea::spectrum::SpectralShape;

/// Above this fraction of a sea state's m0 outside the table band, `outside_range: reject`
/// refuses the case and any other policy warns (`energy_outside_table`).
pub const MAX_ENERGY_OUTSIDE_TABLE: f64 = 1.0e-3;

/// Why a case cannot be computed with these RAOs and sea states.
#[derive(Debug, Clone, PartialEq)]
pub enum CaseError {
    /// The frequency grid cannot hold the sea states (§4.4).
    Grid(GridError),
    /// `outside_range: reject` and a sea state puts more than 0.1 % of its m0 outside the
    /// table band.
    OutsideTable {
        /// The largest fraction of a sea state's m0 outside the band.
        fraction: f64,
    },
}

impl fmt::Display for CaseError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CaseError::Grid(error) => error.fmt(formatter),
            CaseError::OutsideTable { fraction } => write!(
                formatter,
                "a sea state puts {:.3} % of its energy outside the RAO table's frequencies \
                 (at most 0.1 % with outside_range reject): add frequencies to the table or \
                 choose zero or raft",
                fraction * 100.0
            ),
        }
    }
}

impl std::error::Error for CaseError {}

/// The grid of a case and how the table covers it.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseGrid {
    /// The frequency grid, with every table frequency inside it among its nodes.
    pub grid: FrequencyGrid,
    /// The largest fraction of a sea state's m0 outside the table band; `None` for RAOs
    /// without a band (the closed form).
    pub energy_outside_table: Option<f64>,
}

impl CaseGrid {
    /// The grid for the sea states of `shapes` met with `raos`, refusing what
    /// `outside_range: reject` refuses.
    pub fn new(shapes: &[SpectralShape], raos: &ShipRaos) -> Result<Self, CaseError> {
        let (table_frequencies, policy) = match raos {
            ShipRaos::Table(table) => (table.frequencies_rad_s(), Some(table.outside_range())),
            ShipRaos::ClosedForm(_) => (&[][..], None),
        };
        let grid = FrequencyGrid::new(shapes, table_frequencies).map_err(CaseError::Grid)?;
        let energy_outside_table = raos.table_band().map(|band| {
            shapes
                .iter()
                .map(|shape| shape.energy_fraction_outside(band.lowest_rad_s, band.highest_rad_s))
                .fold(0.0, f64::max)
        });
        if let (Some(OutsideRange::Reject), Some(fraction)) = (policy, energy_outside_table)
            && fraction > MAX_ENERGY_OUTSIDE_TABLE
        {
            return Err(CaseError::OutsideTable { fraction });
        }
        Ok(Self {
            grid,
            energy_outside_table,
        })
    }
}
