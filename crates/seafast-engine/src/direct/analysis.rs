//! The direct analysis: every cargo item in every labelled field, with its loads, trends,
//! securing checks and summary.

use crate::cargo::Cargo;
use crate::direct::loads::{CargoLoads, MassPointLoad, mass_point_loads};
use crate::direct::summary::{CargoSummary, summarise};
use crate::direct::trends::Trends;
use crate::load_case::LabelledField;
use crate::quantities::Gravity;
use crate::securing::balance::Balance;
use crate::securing::direct::direct_balances;

/// The evaluation of one cargo item in one field.
#[derive(Debug, Clone, PartialEq)]
pub struct CargoResult {
    /// Index of the cargo item.
    pub cargo: usize,
    /// Index of the field in the expanded list.
    pub field: usize,
    /// Its loads.
    pub loads: CargoLoads,
    /// Its trends.
    pub trends: Trends,
    /// Per-point loads, when asked for and the cargo has mass points.
    pub mass_points: Option<Vec<MassPointLoad>>,
    /// The securing checks on these loads, when the cargo has devices.
    pub securing: Option<Vec<Balance>>,
}

/// Every result and the per-cargo summary.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectResults {
    /// One result per cargo × field, cargo-major.
    pub results: Vec<CargoResult>,
    /// One summary per cargo item (none when there are no fields).
    pub summary: Vec<CargoSummary>,
}

/// Evaluates every cargo item in every field; per-point loads only when `include_mass_points`.
pub fn analyse(
    cargo: &[Cargo],
    fields: &[LabelledField],
    gravity: Gravity,
    include_mass_points: bool,
) -> DirectResults {
    DirectResults::gather(
        cargo
            .iter()
            .enumerate()
            .map(|(index, item)| analyse_one(index, item, fields, gravity, include_mass_points)),
    )
}

/// One cargo item (at `cargo_index` in the request) in every field, and its summary; the unit
/// of work a caller may spread over threads.
pub fn analyse_one(
    cargo_index: usize,
    item: &Cargo,
    fields: &[LabelledField],
    gravity: Gravity,
    include_mass_points: bool,
) -> (Vec<CargoResult>, Option<CargoSummary>) {
    let results: Vec<CargoResult> = fields
        .iter()
        .enumerate()
        .map(|(field_index, labelled)| {
            let loads = CargoLoads::new(item, &labelled.field);
            let trends = Trends::evaluate(&loads, gravity);
            let securing = item.securing().map(|securing| {
                direct_balances(item, &securing.devices, &loads, securing.safety_factor)
            });
            CargoResult {
                cargo: cargo_index,
                field: field_index,
                loads,
                trends,
                mass_points: include_mass_points
                    .then(|| mass_point_loads(item, &labelled.field))
                    .flatten(),
                securing,
            }
        })
        .collect();
    let summary = summarise(cargo_index, &results);
    (results, summary)
}

impl DirectResults {
    /// Puts per-cargo analyses, in cargo order, together.
    pub fn gather(
        parts: impl IntoIterator<Item = (Vec<CargoResult>, Option<CargoSummary>)>,
    ) -> Self {
        let mut analysis = DirectResults {
            results: Vec::new(),
            summary: Vec::new(),
        };
        for (results, summary) in parts {
            analysis.results.extend(results);
            analysis.summary.extend(summary);
        }
        analysis
    }
}
