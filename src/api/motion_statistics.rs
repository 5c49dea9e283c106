//! `POST /v1/motion-statistics`: the ship's twelve long-term motion statistics from its RAOs
//! and a wave climate (`docs/spectral-method.md` §11), in exactly the shape of
//! `ship.motion_statistics`, so that a `motion_case` request can use them unchanged.

use axum::extract::State;

use seafast_engine::spectral::climate_case::ClimateCase;

use super::body::{AnswerEncoding, JsonBody, JsonResponse};
use super::error::{ApiError, BodyProblems};
use super::parse::{explain_underflow, parse};
use super::spectral;
use super::validate;
use super::wire::{MotionStatisticsRequest, MotionStatisticsResponse, SourceOutput};
use super::{AppState, Calculation};

/// Runs a motion-statistics request from its JSON bytes.
pub fn run(
    body: &[u8],
    calculation: &Calculation<'_>,
) -> Result<MotionStatisticsResponse, ApiError> {
    let request: MotionStatisticsRequest = parse(body)?;
    let valid = validate::motion_statistics(&request, calculation.limits)
        .map_err(|error| explain_underflow(body, error))?;
    calculation.reserve_answer(valid.answer_bytes)?;
    let case = ClimateCase::new(
        valid.climate.climate.clone(),
        &valid.raos.raos,
        valid.gravity,
    )
    .map_err(|error| spectral::case_refused("/wave_climate", &error))?;
    let mut warnings = valid.raos.warnings.clone();
    let mut ship_raos = valid.raos.echo.clone();
    spectral::cover(&mut ship_raos, &valid.raos.raos, case.grid(), &mut warnings);
    let (motion_statistics, details) = spectral::motion_statistics(&case, &valid.exceedance)?;
    spectral::large_roll(motion_statistics.amplitudes.roll_deg, &mut warnings);
    Ok(MotionStatisticsResponse {
        motion_statistics,
        details,
        reference_m: valid.reference.into(),
        spectral_case: spectral::long_term_case(
            None,
            &valid.climate,
            &valid.exceedance,
            case.grid(),
        ),
        source: SourceOutput {
            standard:
                "Spectral direct method (docs/spectral-method.md §11): RAOs × wave spectra × \
                       scatter diagram, long-term Rayleigh mixture"
                    .to_owned(),
            provenance: ship_raos.provenance.clone(),
        },
        ship_raos,
        warnings,
    })
}

/// The ship's twelve long-term motion statistics from its RAOs and a wave climate.
#[utoipa::path(
    post,
    path = "/v1/motion-statistics",
    operation_id = "createMotionStatistics",
    tag = "analysis",
    request_body(content = MotionStatisticsRequest, description = "Ship with RAOs, wave climate and exceedance level"),
    responses(
        (status = 200, description = "The twelve long-term motion statistics in the shape of ship.motion_statistics, with periods, contributions and the resolved case", body = MotionStatisticsResponse),
        BodyProblems,
    )
)]
pub async fn create(
    State(state): State<AppState>,
    encoding: AnswerEncoding,
    body: JsonBody,
) -> Result<JsonResponse, ApiError> {
    // One climate against the ship: tens of milliseconds, bounded by the caps.
    state.calculate(encoding, body, run).await
}
