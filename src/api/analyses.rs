//! `POST /v1/analyses`: every cargo item in every load case, with trends and a summary.

use axum::Json;
use axum::extract::State;

use crate::engine::analysis::{self, Analysis, LabelledField};
use crate::engine::loads::MassPointLoad;
use crate::engine::trends::{Direction, Trend, TrendKind, TrendUnit as EngineUnit};

use super::body::JsonBody;
use super::error::{ApiError, BodyProblems};
use super::parse::parse;
use super::validate::{self, Limits};
use super::wire::{
    AnalysisRequest, AnalysisResponse, CargoResultOutput, CargoSummaryOutput, GoverningOutput,
    MassPointOutput, TrendDirection, TrendOutput, TrendTable, TrendUnit,
};
use super::{AppState, on_blocking_pool};

/// Runs an analysis request from its JSON bytes: the whole path shared by the HTTP handler and
/// `seafast analyze`.
pub fn run(body: &[u8], limits: &Limits) -> Result<AnalysisResponse, ApiError> {
    let request: AnalysisRequest = parse(body)?;
    let valid = validate::analysis(&request, limits)?;
    let fields = valid.motions.fields();
    let outcome = analysis::analyse(
        &valid.cargo,
        &fields,
        valid.motions.gravity,
        valid.include_mass_points,
    );
    Ok(respond(&valid, &fields, outcome))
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
    body: JsonBody,
) -> Result<Json<AnalysisResponse>, ApiError> {
    let limits = state.limits;
    on_blocking_pool(move || run(&body.0, &limits))
        .await
        .map(Json)
}

fn respond(
    valid: &validate::Analysis,
    fields: &[LabelledField],
    outcome: Analysis,
) -> AnalysisResponse {
    let summary = outcome
        .summary
        .iter()
        .map(|summary| CargoSummaryOutput {
            cargo_id: valid.cargo_ids[summary.cargo].clone(),
            any_occurs: summary.any_occurs,
            governing: TrendTable::from_fn(|kind| {
                let governing = summary.governing(kind);
                GoverningOutput {
                    label: fields[governing.field].label.clone(),
                    utilization: governing.trend.utilization(),
                    occurs: governing.trend.occurs(),
                }
            }),
        })
        .collect();
    let results = outcome
        .results
        .into_iter()
        .map(|result| {
            let field = &fields[result.field];
            let loads = &result.loads;
            CargoResultOutput {
                cargo_id: valid.cargo_ids[result.cargo].clone(),
                load_case_id: valid.motions.load_case_id(field).to_owned(),
                extreme: field.extreme.map(|extreme| extreme.number()),
                label: field.label.clone(),
                mass_t: loads.mass,
                center_of_gravity_m: loads.center_of_gravity.into(),
                specific_force_at_cog_m_s2: loads.specific_force_at_cog.into(),
                force_kn: loads.force.into(),
                moment_about_cog_knm: loads.moment_about_cog.into(),
                normal_force_kn: loads.normal_force,
                friction_capacity_kn: loads.friction_capacity,
                twist_moment_knm: loads.twist_moment,
                twist_friction_capacity_knm: loads.twist_friction_capacity,
                trends: TrendTable::from_fn(|kind| trend_output(kind, result.trends.get(kind))),
                mass_points: result
                    .mass_points
                    .map(|points| points.iter().map(mass_point_output).collect()),
            }
        })
        .collect();
    AnalysisResponse { results, summary }
}

fn trend_output(kind: TrendKind, trend: &Trend) -> TrendOutput {
    TrendOutput {
        occurs: trend.occurs(),
        direction: trend.direction.map(|direction| match direction {
            Direction::Forward => TrendDirection::Forward,
            Direction::Aft => TrendDirection::Aft,
            Direction::Port => TrendDirection::Port,
            Direction::Starboard => TrendDirection::Starboard,
            Direction::Counterclockwise => TrendDirection::Counterclockwise,
            Direction::Clockwise => TrendDirection::Clockwise,
        }),
        demand: trend.demand,
        capacity: trend.capacity,
        utilization: trend.utilization(),
        unit: match kind.unit() {
            EngineUnit::Kilonewton => TrendUnit::Kilonewton,
            EngineUnit::KilonewtonMetre => TrendUnit::KilonewtonMetre,
        },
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
