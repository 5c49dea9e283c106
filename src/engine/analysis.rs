//! The analysis of a request: every cargo item in every load case, and the governing case
//! of each trend per cargo item.

use super::ShipPoint;
use super::balances::{Balance, Check, CssOptions, css_balances, direct_balances};
use super::cargo::Cargo;
use super::css_accelerations::{CssAccelerations, CssShip, Rounding, css_accelerations};
use super::field::SpecificForceField;
use super::instant::RigidBodyState;
use super::loads::{CargoLoads, MassPointLoad, mass_point_loads};
use super::motion_case::{CombinationFactors, Extreme, MotionStatistics};
use super::quantities::Gravity;
use super::securing::Device;
use super::trends::{Trend, TrendKind, Trends};

/// A CSS Annex 13 assessment: the ship's particulars and the assessment's options.
#[derive(Debug, Clone, PartialEq)]
pub struct CssCase {
    /// The ship's particulars.
    pub ship: CssShip,
    /// x of the aft perpendicular, in m.
    pub aft_perpendicular_x: f64,
    /// Method, vertical factor, voyage length.
    pub options: CssOptions,
    /// The planned significant wave height, in m; `None`: f_R = 1.
    pub significant_wave_height: Option<f64>,
    /// Table or exact factors.
    pub rounding: Rounding,
}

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
    /// The CSS Annex 13 rule method: no field, one assessment per cargo item.
    CssAnnex13(CssCase),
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
            LoadCaseSource::CssAnnex13(_) => Vec::new(),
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
    /// The securing checks on these loads, when the cargo has devices.
    pub securing: Option<Vec<Balance>>,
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
            let securing = item.securing().map(|securing| {
                direct_balances(item, &securing.devices, &loads, securing.safety_factor)
            });
            results.push(CargoResult {
                cargo: cargo_index,
                field: field_index,
                loads,
                trends,
                mass_points: include_mass_points
                    .then(|| mass_point_loads(item, &labelled.field))
                    .flatten(),
                securing,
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

/// The CSS Annex 13 assessment of one cargo item in one CSS load case.
#[derive(Debug, Clone, PartialEq)]
pub struct CssResult {
    /// Index of the cargo item.
    pub cargo: usize,
    /// Index of the load case.
    pub load_case: usize,
    /// The Code's accelerations and forces, line by line.
    pub accelerations: CssAccelerations,
    /// Its balances.
    pub balances: Vec<Balance>,
}

/// Assesses every stowed cargo item in every CSS Annex 13 load case, cargo-major.
pub fn assess_css(cargo: &[Cargo], load_cases: &[LoadCase], gravity: Gravity) -> Vec<CssResult> {
    let mut results = Vec::new();
    for (cargo_index, item) in cargo.iter().enumerate() {
        for (case_index, case) in load_cases.iter().enumerate() {
            let LoadCaseSource::CssAnnex13(css) = &case.source else {
                continue;
            };
            let devices = item
                .securing()
                .map_or(&[][..], |securing| &securing.devices);
            if let Some((accelerations, balances)) = assess_one(item, devices, css, gravity) {
                results.push(CssResult {
                    cargo: cargo_index,
                    load_case: case_index,
                    accelerations,
                    balances,
                });
            }
        }
    }
    results
}

/// The CSS Annex 13 assessment of one cargo item with `devices`; `None` when it has no
/// stowage level.
pub fn assess_one(
    item: &Cargo,
    devices: &[Device],
    css: &CssCase,
    gravity: Gravity,
) -> Option<(CssAccelerations, Vec<Balance>)> {
    let stowage = item.stowage()?;
    let moments = item.moments();
    let position_fraction =
        (moments.center_of_gravity.x - css.aft_perpendicular_x) / css.ship.length_pp();
    let accelerations = css_accelerations(
        &css.ship,
        stowage.level,
        position_fraction,
        moments.mass,
        &stowage.exposed_areas,
        css.significant_wave_height,
        css.rounding,
    );
    let balances = css_balances(item, devices, &accelerations, &css.options, gravity);
    Some((accelerations, balances))
}

/// The governing result of one securing check by each method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckSummary {
    /// The check.
    pub check: Check,
    /// The load case of the governing CSS result and its trend, if a CSS case checks it.
    pub css: Option<(usize, Trend)>,
    /// The field of the governing direct result and its trend, if a direct result checks it.
    pub direct: Option<(usize, Trend)>,
}

/// The most severe of `(index, balance)` pairs for each check, in order of first appearance.
fn governing_balances<'a>(
    balances: impl Iterator<Item = (usize, &'a Balance)>,
) -> Vec<(Check, usize, Trend)> {
    let mut governing: Vec<(Check, usize, Trend)> = Vec::new();
    for (index, balance) in balances {
        let trend = balance.trend();
        match governing
            .iter_mut()
            .find(|(check, ..)| *check == balance.check)
        {
            Some(best) if trend.more_severe_than(&best.2) => *best = (balance.check, index, trend),
            Some(_) => {}
            None => governing.push((balance.check, index, trend)),
        }
    }
    governing
}

/// The part of a cargo-major list that belongs to one cargo item.
pub fn of_cargo<T>(items: &[T], cargo: usize, cargo_of: impl Fn(&T) -> usize) -> &[T] {
    let start = items.partition_point(|item| cargo_of(item) < cargo);
    let end = items.partition_point(|item| cargo_of(item) <= cargo);
    &items[start..end]
}

/// The securing checks of one cargo item by the CSS method and by the direct method, side by
/// side, from that item's direct and CSS results; empty when neither applies.
pub fn securing_summary(direct: &[CargoResult], css: &[CssResult]) -> Vec<CheckSummary> {
    let by_css = governing_balances(css.iter().flat_map(|result| {
        result
            .balances
            .iter()
            .map(move |balance| (result.load_case, balance))
    }));
    let by_direct = governing_balances(direct.iter().flat_map(|result| {
        result
            .securing
            .iter()
            .flatten()
            .map(move |balance| (result.field, balance))
    }));
    let mut checks: Vec<Check> = by_css
        .iter()
        .chain(&by_direct)
        .map(|(check, ..)| *check)
        .collect();
    checks.sort_by_key(|check| *check as usize);
    checks.dedup();
    checks
        .into_iter()
        .map(|check| {
            let find = |list: &[(Check, usize, Trend)]| {
                list.iter()
                    .find(|(candidate, ..)| *candidate == check)
                    .map(|(_, index, trend)| (*index, *trend))
            };
            CheckSummary {
                check,
                css: find(&by_css),
                direct: find(&by_direct),
            }
        })
        .collect()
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
