//! `POST /v1/analyses`: every cargo item in every load case, with trends and a summary.

use axum::extract::State;
use rayon::prelude::*;

use seafast_engine::css::assessment::CssResult;

use seafast_engine::css::assessment;
use seafast_engine::direct::analysis::{self, CargoResult, DirectResults};
use seafast_engine::direct::summary;

use seafast_engine::direct::loads::MassPointLoad;
use seafast_engine::direct::trends::{Trend, TrendKind};
use seafast_engine::load_case::LabelledField;
use seafast_engine::securing::balance::{Balance, Check};

use super::AppState;
use super::body::{AnswerEncoding, JsonBody, JsonResponse};
use super::error::{ApiError, BodyProblems};
use super::parse::parse;
use super::validate::{self, RequestCaps};
use super::wire::{
    AnalysisRequest, AnalysisResponse, BreakdownOutput, CargoResultOutput, CargoSummaryOutput,
    CheckComparisonOutput, CssAnnex13Output, CssFactorsOutput, DeviceContributionOutput,
    FieldDescriptionOutput, FieldOutput, GoverningCheckOutput, GoverningOutput, Horizontal,
    MassPointOutput, SecuringCheckOutput, SecuringChecksOutput, SecuringOutput, SourceOutput,
    TrendDirection, TrendOutput, TrendTable, TrendUnit,
};

/// The batch size from which cargo items are analysed in parallel.
const PARALLEL_FROM_CARGO_ITEMS: usize = 256;

/// An answered analysis request.
pub struct Analysed {
    /// The answer.
    pub response: AnalysisResponse,
    /// Cargo item × load-case results computed for it, also those a summary-only answer does
    /// not list.
    pub evaluations: usize,
}

/// Runs an analysis request from its JSON bytes: the whole path shared by the HTTP handler and
/// `seafast analyze`.
pub fn run(body: &[u8], limits: &RequestCaps) -> Result<Analysed, ApiError> {
    let request: AnalysisRequest = parse(body)?;
    let valid = validate::analysis(&request, limits)?;
    let fields = valid.motions.fields();
    // Cargo items are independent: a large batch is spread over the cores (inside the blocking
    // task); a small one stays on its thread, where handing work to the pool would cost more
    // than it saves when many requests arrive at once.
    let (gravity, include_mass_points) = (valid.motions.gravity, valid.include_mass_points);
    let outcome = if valid.cargo.len() >= PARALLEL_FROM_CARGO_ITEMS {
        DirectResults::gather(
            valid
                .cargo
                .par_iter()
                .enumerate()
                .map(|(index, item)| {
                    analysis::analyse_one(index, item, &fields, gravity, include_mass_points)
                })
                .collect::<Vec<_>>(),
        )
    } else {
        analysis::analyse(&valid.cargo, &fields, gravity, include_mass_points)
    };
    let css = assessment::assess_css(
        &valid.cargo,
        &valid.motions.load_cases,
        valid.motions.gravity,
    );
    let evaluations = outcome.results.len() + css.len();
    Ok(Analysed {
        response: respond(&valid, &fields, outcome, css),
        evaluations,
    })
}

/// Analyse cargo items in load cases.
#[utoipa::path(
    post,
    path = "/v1/analyses",
    tag = "analysis",
    request_body(content = AnalysisRequest, description = "Ship, cargo items and load cases"),
    responses(
        (status = 200, description = "Forces, moments and trends per cargo × load case, and the governing case per trend", body = AnalysisResponse),
        BodyProblems,
    )
)]
pub async fn create(
    State(state): State<AppState>,
    encoding: AnswerEncoding,
    body: JsonBody,
) -> Result<JsonResponse, ApiError> {
    let metrics = state.metrics.clone();
    state
        .calculate(encoding, body, move |body, limits| {
            let analysed = run(body, limits)?;
            metrics.evaluated(analysed.evaluations);
            Ok(analysed.response)
        })
        .await
}

fn respond(
    valid: &validate::ValidAnalysis,
    fields: &[LabelledField],
    outcome: DirectResults,
    css: Vec<CssResult>,
) -> AnalysisResponse {
    let motions = &valid.motions;
    let summary = valid
        .cargo_ids
        .iter()
        .enumerate()
        .map(|(cargo, cargo_id)| {
            // Every list is cargo-major: each item's part is found by bisection, so the
            // summary stays linear in the number of cargo items.
            let direct =
                summary::of_cargo(&outcome.summary, cargo, |summary| summary.cargo).first();
            let checks = summary::securing_summary(
                summary::of_cargo(&outcome.results, cargo, |result| result.cargo),
                summary::of_cargo(&css, cargo, |result| result.cargo),
            );
            CargoSummaryOutput {
                cargo_id: cargo_id.clone(),
                any_occurs: direct.is_some_and(|summary| summary.any_occurs)
                    || checks.iter().any(|check| {
                        [check.css, check.direct]
                            .iter()
                            .flatten()
                            .any(|(_, trend)| trend.occurs())
                    }),
                governing: direct.map(|summary| {
                    TrendTable::from_fn(|kind| {
                        let governing = summary.governing(kind);
                        GoverningOutput {
                            label: fields[governing.field].label.clone(),
                            utilization: governing.trend.utilization(),
                            occurs: governing.trend.occurs(),
                        }
                    })
                }),
                securing: (!checks.is_empty()).then(|| {
                    let mut table = SecuringChecksOutput::default();
                    for check in &checks {
                        let governing = |label: String, trend: &Trend| GoverningCheckOutput {
                            label,
                            utilization: trend.utilization(),
                            occurs: trend.occurs(),
                        };
                        *table.slot(check.check) = Some(CheckComparisonOutput {
                            css: check.css.map(|(load_case, trend)| {
                                governing(motions.load_cases[load_case].id.clone(), &trend)
                            }),
                            direct: check.direct.map(|(field, trend)| {
                                governing(fields[field].label.clone(), &trend)
                            }),
                        });
                    }
                    table
                }),
            }
        })
        .collect();
    let device_ids = |cargo: usize| &valid.device_ids[cargo];
    let mut direct_results = outcome.results.into_iter().peekable();
    let mut css_results = css.into_iter().peekable();
    let mut results = Vec::new();
    let listed = if valid.full_results {
        valid.cargo_ids.len()
    } else {
        0
    };
    for (cargo, cargo_id) in valid.cargo_ids.iter().enumerate().take(listed) {
        let moments = valid.cargo[cargo].moments();
        let base = |load_case_id: &str, extreme: Option<u8>, label: &str| CargoResultOutput {
            cargo_id: cargo_id.clone(),
            load_case_id: load_case_id.to_owned(),
            extreme,
            label: label.to_owned(),
            mass_t: moments.mass,
            center_of_gravity_m: moments.center_of_gravity.into(),
            specific_force_at_cog_m_s2: None,
            force_kn: None,
            moment_about_cog_knm: None,
            normal_force_kn: None,
            friction_capacity_kn: None,
            twist_moment_knm: None,
            twist_friction_capacity_knm: None,
            twist_friction_basis: None,
            trends: None,
            mass_points: None,
            css_annex13: None,
            securing: None,
        };
        for (case_index, case) in motions.load_cases.iter().enumerate() {
            while let Some(result) = direct_results.next_if(|result| {
                result.cargo == cargo && fields[result.field].load_case == case_index
            }) {
                let field = &fields[result.field];
                let safety_factor = valid.cargo[cargo]
                    .securing()
                    .map(|securing| securing.safety_factor);
                results.push(CargoResultOutput {
                    securing: result.securing.as_ref().zip(safety_factor).map(
                        |(balances, safety_factor)| {
                            Box::new(SecuringOutput {
                                safety_factor,
                                checks: checks_output(balances, device_ids(cargo)),
                            })
                        },
                    ),
                    ..with_direct(
                        &result,
                        base(
                            &case.id,
                            field.extreme.map(|extreme| extreme.number()),
                            &field.label,
                        ),
                    )
                });
            }
            if let Some(result) = css_results
                .next_if(|result| result.cargo == cargo && result.load_case == case_index)
            {
                results.push(CargoResultOutput {
                    css_annex13: Some(Box::new(css_output(&result, device_ids(cargo)))),
                    ..base(&case.id, None, &case.id)
                });
            }
        }
    }
    AnalysisResponse {
        load_cases: fields
            .iter()
            .map(|field| describe(field, motions))
            .collect(),
        results,
        summary,
    }
}

/// What a field is and where it comes from.
fn describe(labelled: &LabelledField, motions: &validate::LoadCaseSet) -> FieldDescriptionOutput {
    let field = &labelled.field;
    let (standard, provenance) = match labelled.provenance {
        Some(source) => (source.standard, source.provenance),
        None => match labelled.extreme {
            Some(_) => (
                "motion case (Han et al. 2024)",
                "combination factors given in the request on the ship's motion statistics",
            ),
            None => ("instant", "rigid-body state given in the request"),
        },
    };
    let gradient = field.gradient();
    FieldDescriptionOutput {
        label: labelled.label.clone(),
        load_case_id: motions.load_case_id(labelled).to_owned(),
        source: SourceOutput {
            standard: standard.to_owned(),
            provenance: provenance.to_owned(),
        },
        parameters: labelled
            .parameters
            .iter()
            .map(|(name, value)| ((*name).to_owned(), *value))
            .collect(),
        field: FieldOutput {
            reference_m: field.reference().into(),
            f0_m_s2: field.offset().into(),
            gradient_per_s2: [0, 1, 2].map(|row| [0, 1, 2].map(|column| gradient[(row, column)])),
        },
    }
}

/// `output` with the direct method's loads and trends of `result`.
fn with_direct(result: &CargoResult, output: CargoResultOutput) -> CargoResultOutput {
    let loads = &result.loads;
    CargoResultOutput {
        specific_force_at_cog_m_s2: Some(loads.specific_force_at_cog.into()),
        force_kn: Some(loads.force.into()),
        moment_about_cog_knm: Some(loads.moment_about_cog.into()),
        normal_force_kn: Some(loads.normal_force),
        friction_capacity_kn: Some(loads.friction_capacity),
        twist_moment_knm: Some(loads.twist_moment),
        twist_friction_capacity_knm: Some(loads.twist_friction_capacity),
        twist_friction_basis: Some(loads.twist_friction_basis.into()),
        trends: Some(TrendTable::from_fn(|kind| {
            trend_output(kind, result.trends.get(kind))
        })),
        mass_points: result
            .mass_points
            .as_ref()
            .map(|points| points.iter().map(mass_point_output).collect()),
        ..output
    }
}

fn css_output(result: &CssResult, device_ids: &[String]) -> CssAnnex13Output {
    let css = &result.accelerations;
    CssAnnex13Output {
        position_fraction: css.position_fraction,
        outside_table: css.outside_table,
        basic_accelerations_m_s2: css.basic.into(),
        factors: CssFactorsOutput {
            length_speed: css.length_speed_factor,
            b_over_gm: css.b_over_gm_factor,
            weather: css.weather_factor,
        },
        accelerations_m_s2: css.accelerations.into(),
        wind_kn: Horizontal {
            x: css.wind.0,
            y: css.wind.1,
        },
        sloshing_kn: Horizontal {
            x: css.sloshing.0,
            y: css.sloshing.1,
        },
        external_forces_kn: css.external_forces.into(),
        checks: checks_output(&result.balances, device_ids),
    }
}

fn checks_output(
    balances: &[Balance],
    device_ids: &[String],
) -> SecuringChecksOutput<SecuringCheckOutput> {
    let mut table = SecuringChecksOutput::default();
    for balance in balances {
        let trend = balance.trend();
        *table.slot(balance.check) = Some(SecuringCheckOutput {
            occurs: trend.occurs(),
            demand: trend.demand,
            capacity: trend.capacity,
            utilization: trend.utilization(),
            unit: match balance.check {
                Check::TipPort | Check::TipStarboard | Check::TipForward | Check::TipAft => {
                    TrendUnit::KilonewtonMetre
                }
                _ => TrendUnit::Kilonewton,
            },
            breakdown: BreakdownOutput {
                friction: balance.friction,
                weight: balance.weight,
                devices: balance
                    .devices
                    .iter()
                    .map(|device| DeviceContributionOutput {
                        id: device_ids[device.device].clone(),
                        cs_kn: device.calculated_strength,
                        efficiency: device.efficiency,
                        lever_m: device.lever,
                        contribution: device.contribution,
                    })
                    .collect(),
                capacity_factor: balance.capacity_factor,
            },
        });
    }
    table
}

fn trend_output(kind: TrendKind, trend: &Trend) -> TrendOutput {
    TrendOutput {
        occurs: trend.occurs(),
        direction: trend.direction.map(TrendDirection::from),
        demand: trend.demand,
        capacity: trend.capacity,
        utilization: trend.utilization(),
        unit: kind.unit().into(),
    }
}

fn mass_point_output(point: &MassPointLoad) -> MassPointOutput {
    MassPointOutput {
        position_m: point.position.into(),
        mass_t: point.mass,
        specific_force_m_s2: point.specific_force.into(),
        force_kn: point.force.into(),
    }
}
