//! The analysis of a request: every cargo item in every load case, and the governing case
//! of each trend per cargo item.

use super::ShipPoint;
use super::cargo::Cargo;
use super::field::SpecificForceField;
use super::instant::RigidBodyState;
use super::loads::{CargoLoads, MassPointLoad, mass_point_loads};
use super::motion_case::{CombinationFactors, Extreme, MotionStatistics};
use super::quantities::Gravity;
use super::trends::{Trend, TrendKind, Trends};

/// Where a load case's field comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum LoadCaseSource {
    /// An instantaneous rigid-body state: one field.
    Instant(RigidBodyState),
    /// Combination factors on the ship's motion statistics: two fields, one per extreme.
    MotionCase {
        /// The combination factors.
        factors: CombinationFactors,
        /// The ship's long-term motion statistics they apply to.
        statistics: MotionStatistics,
    },
}

/// A load case as requested.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadCase {
    /// The caller's id, unique within the request.
    pub id: String,
    /// Its source.
    pub source: LoadCaseSource,
}

/// One field to evaluate, with the labels that identify it in results.
#[derive(Debug, Clone, PartialEq)]
pub struct LabelledField {
    /// Index of the load case it comes from.
    pub load_case: usize,
    /// The motion case extreme, or `None` for an instant.
    pub extreme: Option<Extreme>,
    /// `<id>` for an instant, `<id>_1` / `<id>_2` for a motion case's extremes.
    pub label: String,
    /// The field itself.
    pub field: SpecificForceField,
}

/// Expands load cases into the fields they produce, in request order, about the motion
/// reference point.
pub fn expand(
    load_cases: &[LoadCase],
    reference: ShipPoint,
    gravity: Gravity,
) -> Vec<LabelledField> {
    load_cases
        .iter()
        .enumerate()
        .flat_map(|(index, case)| match &case.source {
            LoadCaseSource::Instant(state) => vec![LabelledField {
                load_case: index,
                extreme: None,
                label: case.id.clone(),
                field: state.field(reference, gravity),
            }],
            LoadCaseSource::MotionCase {
                factors,
                statistics,
            } => Extreme::BOTH
                .iter()
                .map(|&extreme| LabelledField {
                    load_case: index,
                    extreme: Some(extreme),
                    label: format!("{}_{}", case.id, extreme.number()),
                    field: factors.field(statistics, extreme, reference, gravity),
                })
                .collect(),
        })
        .collect()
}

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
}

/// The most severe result of one trend for one cargo item.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Governing {
    /// Index of the field in the expanded list.
    pub field: usize,
    /// Its trend.
    pub trend: Trend,
}

/// The governing results of one cargo item.
#[derive(Debug, Clone, PartialEq)]
pub struct CargoSummary {
    /// Index of the cargo item.
    pub cargo: usize,
    /// Whether any trend occurs in any field.
    pub any_occurs: bool,
    /// The governing result of each trend kind, indexed in [`TrendKind::ALL`] order.
    pub governing: [Governing; TrendKind::ALL.len()],
}

impl CargoSummary {
    /// The governing result of one trend kind.
    pub fn governing(&self, kind: TrendKind) -> &Governing {
        &self.governing[kind as usize]
    }
}

/// Every result and the per-cargo summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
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
) -> Analysis {
    let mut results = Vec::with_capacity(cargo.len() * fields.len());
    let mut summary = Vec::with_capacity(cargo.len());
    for (cargo_index, item) in cargo.iter().enumerate() {
        let first = results.len();
        for (field_index, labelled) in fields.iter().enumerate() {
            let loads = CargoLoads::new(item, &labelled.field);
            let trends = Trends::evaluate(&loads, gravity);
            results.push(CargoResult {
                cargo: cargo_index,
                field: field_index,
                loads,
                trends,
                mass_points: include_mass_points
                    .then(|| mass_point_loads(item, &labelled.field))
                    .flatten(),
            });
        }
        summary.extend(summarise(cargo_index, &results[first..]));
    }
    Analysis { results, summary }
}

/// The governing field of each trend among one cargo item's results (the first wins a tie);
/// `None` without results.
fn summarise(cargo: usize, results: &[CargoResult]) -> Option<CargoSummary> {
    let (first, rest) = results.split_first()?;
    let mut governing = TrendKind::ALL.map(|kind| Governing {
        field: first.field,
        trend: *first.trends.get(kind),
    });
    for result in rest {
        for (kind, best) in TrendKind::ALL.iter().zip(governing.iter_mut()) {
            let candidate = result.trends.get(*kind);
            if candidate.more_severe_than(&best.trend) {
                *best = Governing {
                    field: result.field,
                    trend: *candidate,
                };
            }
        }
    }
    Some(CargoSummary {
        cargo,
        any_occurs: results.iter().any(|result| result.trends.any_occurs()),
        governing,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::distribution::MassDistribution;
    use crate::engine::distribution::tests::block;
    use crate::engine::quantities::{FrictionCoefficient, TiltAngle};

    fn heel(id: &str, degrees: f64) -> LoadCase {
        LoadCase {
            id: id.to_owned(),
            source: LoadCaseSource::Instant(RigidBodyState {
                roll: TiltAngle::from_degrees(degrees).unwrap(),
                ..RigidBodyState::default()
            }),
        }
    }

    #[test]
    fn motion_cases_expand_to_two_labelled_extremes() {
        let cases = vec![
            heel("still", 0.0),
            LoadCase {
                id: "MC1".to_owned(),
                source: LoadCaseSource::MotionCase {
                    factors: CombinationFactors::default(),
                    statistics: MotionStatistics::default(),
                },
            },
        ];
        let fields = expand(&cases, ShipPoint::origin(), Gravity::STANDARD);
        let labels: Vec<&str> = fields.iter().map(|field| field.label.as_str()).collect();
        assert_eq!(labels, ["still", "MC1_1", "MC1_2"]);
        assert_eq!(fields[2].extreme, Some(Extreme::Second));
        assert_eq!(fields[2].load_case, 1);
    }

    #[test]
    fn summary_picks_the_most_severe_case_per_trend() {
        // Heels of 5°, 25° and 10° on μ = 0.3: the transverse slide governs at 25°
        // (utilisation tan 25°/0.3 = 1.554), and occurs.
        let cargo = vec![
            Cargo::new(
                MassDistribution::continuum(vec![block(10.0, [0.0, 0.0, 1.0], [4.0, 4.0, 2.0])])
                    .unwrap(),
                None,
                FrictionCoefficient::new(0.3).unwrap(),
            )
            .unwrap(),
        ];
        let cases = vec![heel("a", 5.0), heel("b", 25.0), heel("c", 10.0)];
        let fields = expand(&cases, ShipPoint::origin(), Gravity::STANDARD);
        let analysis = analyse(&cargo, &fields, Gravity::STANDARD, false);
        assert_eq!(analysis.results.len(), 3);
        let summary = &analysis.summary[0];
        assert!(summary.any_occurs);
        let governing = summary.governing(TrendKind::SlideTransverse);
        assert_eq!(governing.field, 1);
        assert!(
            (governing.trend.utilization().unwrap() - 25f64.to_radians().tan() / 0.3).abs() < 1e-12
        );
        // Nothing lifts: every lift utilisation is 1 − cos φ, largest at 25° as well.
        assert_eq!(summary.governing(TrendKind::Lift).field, 1);
    }
}
