//! `POST /v1/accelerations`: the specific force, and its gravity part, at given points.

use axum::extract::State;

use super::body::{AnswerEncoding, JsonBody, JsonResponse};
use super::error::{ApiError, BodyProblems};
use super::parse::{explain_underflow, parse};
use super::validate;
use super::wire::{AccelerationRequest, AccelerationResponse, FieldPointOutput};
use super::{AppState, Calculation};

/// Runs an acceleration request from its JSON bytes.
pub fn run(body: &[u8], calculation: &Calculation<'_>) -> Result<AccelerationResponse, ApiError> {
    let request: AccelerationRequest = parse(body)?;
    let valid = validate::accelerations(&request, calculation.limits)
        .map_err(|error| explain_underflow(body, error))?;
    calculation.reserve_answer(valid.answer_bytes)?;
    let fields = valid.motions.fields();
    let results = valid
        .points
        .iter()
        .flat_map(|(id, position)| {
            fields.iter().map(|labelled| FieldPointOutput {
                point_id: id.clone(),
                load_case_id: valid.motions.load_case_id(labelled).to_owned(),
                extreme: labelled.extreme.map(|extreme| extreme.number()),
                label: labelled.label.clone(),
                specific_force_m_s2: labelled.field.at(position).into(),
                gravity_m_s2: labelled.field.gravity().into(),
            })
        })
        .collect();
    Ok(AccelerationResponse {
        results,
        spectral: Vec::new(),
        spectral_cases: Vec::new(),
        ship_raos: None,
        warnings: Vec::new(),
    })
}

/// Specific force at points of the ship.
#[utoipa::path(
    post,
    path = "/v1/accelerations",
    operation_id = "createAccelerations",
    tag = "analysis",
    request_body(content = AccelerationRequest, description = "Ship, points and load cases"),
    responses(
        (status = 200, description = "Specific force and its gravity part per point × load case", body = AccelerationResponse),
        BodyProblems,
    )
)]
pub async fn create(
    State(state): State<AppState>,
    encoding: AnswerEncoding,
    body: JsonBody,
) -> Result<JsonResponse, ApiError> {
    // Points × fields, bounded by the caps to milliseconds: nothing to stop.
    state.calculate(encoding, body, run).await
}
