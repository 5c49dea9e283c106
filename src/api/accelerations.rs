//! `POST /v1/accelerations`: the specific force, and its gravity part, at given points; and,
//! for the spectral kinds, the statistics of its dynamic part (`docs/spectral-method.md` §6,
//! §12.3).

use axum::extract::State;

use seafast_engine::ShipPoint;
use seafast_engine::quantities::Gravity;
use seafast_engine::spectral::climate_case::ClimateCase;
use seafast_engine::spectral::response::point::specific_force;
use seafast_engine::spectral::sea_state_case::SeaStateCase;
use seafast_engine::spectral::statistics::moments::ResponseCoefficients;

use super::body::{AnswerEncoding, JsonBody, JsonResponse};
use super::error::{ApiError, BodyProblems};
use super::parse::{explain_underflow, parse};
use super::spectral;
use super::validate;
use super::validate::spectral::{SpectralCase, ValidRaos};
use super::wire::{
    AccelerationRequest, AccelerationResponse, FieldPointOutput, RegularWaveOutput,
    RegularWaveResponseOutput, SpectralCaseOutput, SpectralComponentOutput, SpectralKindOutput,
    SpectralPointOutput, SpectralSpecificForceOutput, SpectralWarningOutput,
};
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
    let mut response = AccelerationResponse {
        results,
        spectral: Vec::new(),
        spectral_cases: Vec::new(),
        ship_raos: None,
        warnings: Vec::new(),
    };
    if let Some(raos) = &valid.raos {
        let spectral = Spectral {
            raos,
            points: &valid.points,
            reference: valid.motions.motion_reference,
            gravity: valid.motions.gravity,
            stop_requested: calculation.stop_requested,
        };
        spectral.answer(&valid.spectral, &mut response)?;
    }
    Ok(response)
}

/// The spectral-kind cases of one request against its points.
struct Spectral<'a> {
    raos: &'a ValidRaos,
    points: &'a [(String, ShipPoint)],
    reference: ShipPoint,
    gravity: Gravity,
    stop_requested: &'a (dyn Fn() -> bool + Sync),
}

impl Spectral<'_> {
    /// Fills the spectral parts of `response`: per case, the statistics at every point, then
    /// point-major rows.
    fn answer(
        &self,
        cases: &[(usize, SpectralCase)],
        response: &mut AccelerationResponse,
    ) -> Result<(), ApiError> {
        let mut warnings: Vec<SpectralWarningOutput> = self.raos.warnings.clone();
        let mut echo = self.raos.echo.clone();
        let mut per_case = Vec::with_capacity(cases.len());
        for (index, case) in cases {
            let pointer = format!("/load_cases/{index}");
            let (output, rows) = self.case(&pointer, case, &mut echo, &mut warnings)?;
            response.spectral_cases.push(output);
            per_case.push(rows.into_iter());
        }
        for (point_id, _) in self.points {
            for (case, rows) in response.spectral_cases.iter().zip(&mut per_case) {
                let specific_force = rows.next().ok_or(ApiError::Internal)?;
                response.spectral.push(SpectralPointOutput {
                    point_id: point_id.clone(),
                    load_case_id: case.load_case_id.clone().unwrap_or_default(),
                    kind: case.kind,
                    specific_force,
                });
            }
        }
        response.ship_raos = Some(echo);
        response.warnings = warnings;
        Ok(())
    }

    /// One case (at `pointer` among the request's load cases): its resolved echo and the
    /// statistics at every point.
    fn case(
        &self,
        pointer: &str,
        case: &SpectralCase,
        echo: &mut super::wire::ShipRaosOutput,
        warnings: &mut Vec<SpectralWarningOutput>,
    ) -> Result<(SpectralCaseOutput, Vec<SpectralSpecificForceOutput>), ApiError> {
        let raos = &self.raos.raos;
        match case {
            SpectralCase::LongTerm {
                id,
                climate,
                exceedance,
                motion_statistics,
            } => {
                let long_term = ClimateCase::new(climate.climate.clone(), raos, self.gravity)
                    .map_err(|error| spectral::case_refused(pointer, &error))?;
                spectral::cover(echo, raos, long_term.grid(), warnings);
                let mut output = spectral::long_term_case(
                    Some(id.clone()),
                    climate,
                    exceedance,
                    long_term.grid(),
                );
                if *motion_statistics {
                    let (statistics, details) =
                        spectral::motion_statistics(&long_term, exceedance)?;
                    spectral::large_roll(statistics.amplitudes.roll_deg, warnings);
                    output.motion_statistics = Some(statistics);
                    output.motion_statistics_details = Some(details);
                }
                let mut solver = long_term.solver(exceedance.weighting, exceedance.exceedance);
                let rows = self.each_component(|component| {
                    let statistic = solver.solve(component).map_err(spectral::internal)?;
                    Ok(SpectralComponentOutput {
                        long_term: Some(spectral::long_term(
                            &statistic,
                            long_term.climate(),
                            exceedance,
                        )),
                        short_term: None,
                        regular_wave: None,
                    })
                })?;
                Ok((output, rows))
            }
            SpectralCase::SeaState {
                id,
                exposure,
                speed_knots,
                echo: sea_state,
            } => {
                let short_term = SeaStateCase::new(exposure.clone(), raos, self.gravity)
                    .map_err(|error| spectral::case_refused(pointer, &error))?;
                spectral::cover(echo, raos, short_term.grid(), warnings);
                let rows = self.each_component(|component| {
                    let statistic = short_term
                        .statistics(component)
                        .map_err(|_| ApiError::Internal)?;
                    Ok(SpectralComponentOutput {
                        long_term: None,
                        short_term: Some(spectral::short_term(&statistic, sea_state.duration_h)),
                        regular_wave: None,
                    })
                })?;
                let output = SpectralCaseOutput {
                    load_case_id: Some(id.clone()),
                    kind: SpectralKindOutput::SeaState,
                    speed_knots: *speed_knots,
                    speed_origin: super::wire::SpeedOriginOutput::Request,
                    climate: None,
                    frequency_grid: Some(spectral::frequency_grid(short_term.grid())),
                    exceedance: None,
                    sea_state: Some(spectral::discretised(sea_state, &short_term)),
                    regular_wave: None,
                    motion_statistics: None,
                    motion_statistics_details: None,
                };
                Ok((output, rows))
            }
            SpectralCase::RegularWave {
                id,
                wave,
                speed_knots,
            } => {
                let at_wave = wave.raos(raos);
                let rows = self.each_component(|component| {
                    let value = wave.response(&at_wave, component);
                    Ok(SpectralComponentOutput {
                        long_term: None,
                        short_term: None,
                        regular_wave: Some(RegularWaveResponseOutput {
                            amplitude_m_s2: value.norm(),
                            phase_deg: value.arg().to_degrees(),
                        }),
                    })
                })?;
                let output = SpectralCaseOutput {
                    load_case_id: Some(id.clone()),
                    kind: SpectralKindOutput::RegularWave,
                    speed_knots: *speed_knots,
                    speed_origin: super::wire::SpeedOriginOutput::Request,
                    climate: None,
                    frequency_grid: None,
                    exceedance: None,
                    sea_state: None,
                    regular_wave: Some(RegularWaveOutput {
                        amplitude_m: wave.amplitude_m(),
                        period_s: wave.period_s(),
                        heading_deg: wave.heading_deg(),
                        wave_frequency_rad_s: wave.frequency_rad_s(),
                        wavelength_m: wave.wavelength_m(),
                        steepness: wave.steepness(),
                        encounter_frequency_rad_s: wave.encounter_frequency_rad_s(),
                        encounter_period_s: wave.encounter_period_s(),
                    }),
                    motion_statistics: None,
                    motion_statistics_details: None,
                };
                Ok((output, rows))
            }
        }
    }

    /// `statistics` of the dynamic specific force's components f_x, f_y, f_z (S18) at every
    /// point, stopping when the calculation is told to.
    fn each_component(
        &self,
        mut statistics: impl FnMut(&ResponseCoefficients) -> Result<SpectralComponentOutput, ApiError>,
    ) -> Result<Vec<SpectralSpecificForceOutput>, ApiError> {
        let mut rows = Vec::with_capacity(self.points.len());
        for (_, point) in self.points {
            if (self.stop_requested)() {
                return Err(ApiError::Stopped);
            }
            let [x, y, z] = specific_force(point - self.reference, self.gravity);
            rows.push(SpectralSpecificForceOutput {
                x: statistics(&x)?,
                y: statistics(&y)?,
                z: statistics(&z)?,
            });
        }
        Ok(rows)
    }
}

/// Specific force at points of the ship.
#[utoipa::path(
    post,
    path = "/v1/accelerations",
    operation_id = "createAccelerations",
    tag = "analysis",
    request_body(content = AccelerationRequest, description = "Ship, points and load cases"),
    responses(
        (status = 200, description = "Specific force and its gravity part per point × load case, and the statistics of its dynamic part per point × spectral-kind case", body = AccelerationResponse),
        BodyProblems,
    )
)]
pub async fn create(
    State(state): State<AppState>,
    encoding: AnswerEncoding,
    body: JsonBody,
) -> Result<JsonResponse, ApiError> {
    // Points × fields, bounded by the caps to milliseconds; spectral cases check for a stop
    // between points.
    state.calculate(encoding, body, run).await
}
