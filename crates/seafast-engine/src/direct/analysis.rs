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

/// A calculation that stopped because its caller asked it to, before it finished.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stopped;

/// Evaluates every cargo item in every field; per-point loads only when `include_mass_points`.
/// `stop_requested` is polled before each cargo item in each field (a few µs apart, at most
/// one lift-off integration of the item's mass points): once it answers true, the analysis
/// ends with [`Stopped`]. The engine knows no clock and no connection; the caller decides.
pub fn analyse(
    cargo: &[Cargo],
    fields: &[LabelledField],
    gravity: Gravity,
    include_mass_points: bool,
    stop_requested: &(dyn Fn() -> bool + Sync),
) -> Result<DirectResults, Stopped> {
    let parts = cargo
        .iter()
        .enumerate()
        .map(|(index, item)| {
            analyse_one(
                index,
                item,
                fields,
                gravity,
                include_mass_points,
                stop_requested,
            )
        })
        .collect::<Result<Vec<_>, Stopped>>()?;
    Ok(DirectResults::gather(parts))
}

/// One cargo item (at `cargo_index` in the request) in every field, and its summary; the unit
/// of work a caller may spread over threads. `stop_requested` as in [`analyse`].
pub fn analyse_one(
    cargo_index: usize,
    item: &Cargo,
    fields: &[LabelledField],
    gravity: Gravity,
    include_mass_points: bool,
    stop_requested: &(dyn Fn() -> bool + Sync),
) -> Result<(Vec<CargoResult>, Option<CargoSummary>), Stopped> {
    let results: Vec<CargoResult> = fields
        .iter()
        .enumerate()
        .map(|(field_index, labelled)| {
            if stop_requested() {
                return Err(Stopped);
            }
            let loads = CargoLoads::new(item, &labelled.field);
            let trends = Trends::evaluate(&loads, gravity);
            let securing = item.securing().map(|securing| {
                direct_balances(item, &securing.devices, &loads, securing.safety_factor)
            });
            Ok(CargoResult {
                cargo: cargo_index,
                field: field_index,
                loads,
                trends,
                mass_points: include_mass_points
                    .then(|| mass_point_loads(item, &labelled.field))
                    .flatten(),
                securing,
            })
        })
        .collect::<Result<_, _>>()?;
    let summary = summarise(cargo_index, &results);
    Ok((results, summary))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ShipPoint;
    use crate::cargo::distribution::MassDistribution;
    use crate::fixtures::{block, heel};
    use crate::load_case::expand;
    use crate::quantities::FrictionCoefficient;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn a_stop_request_ends_the_analysis_at_the_next_field() {
        // Two items × three heels: the check is polled before each of the six evaluations.
        // Asked to stop at the fourth poll, the analysis has done three and stops.
        let item = || {
            Cargo::new(
                MassDistribution::continuum(vec![block(10.0, [0.0, 0.0, 1.0], [2.0, 2.0, 2.0])])
                    .unwrap(),
                None,
                FrictionCoefficient::new(0.3).unwrap(),
            )
            .unwrap()
        };
        let cargo = vec![item(), item()];
        let fields = expand(
            &[heel("a", 5.0), heel("b", 10.0), heel("c", 15.0)],
            ShipPoint::origin(),
            Gravity::STANDARD,
        );
        let polls = AtomicUsize::new(0);
        let stop_at_fourth = || polls.fetch_add(1, Ordering::Relaxed) + 1 >= 4;
        assert_eq!(
            analyse(&cargo, &fields, Gravity::STANDARD, false, &stop_at_fourth),
            Err(Stopped)
        );
        assert_eq!(polls.load(Ordering::Relaxed), 4);
        let done = analyse(&cargo, &fields, Gravity::STANDARD, false, &|| false).unwrap();
        assert_eq!(done.results.len(), 6);
    }
}
