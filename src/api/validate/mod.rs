//! Validating constructors: wire types in, engine types out, every error collected with the
//! JSON pointer of its field ("parse, don't validate": the engine never sees a bad value).
//!
//! The entry points, one per request, are here with the helpers every part shares; the parts
//! are [`caps`] (the work a request asks for, counted before any is done), [`ship`],
//! [`load_case`] (one function per variant), [`spectral`] (the ship's RAOs, wave climates and
//! the spectral kinds of load case), [`cargo`] and [`securing`].

mod caps;
mod cargo;
mod elastic;
mod load_case;
mod securing;
mod ship;
pub mod spectral;

use std::collections::HashMap;

use seafast_engine::cargo::Cargo;
use seafast_engine::css::limits::DeviceTemplate;
use seafast_engine::load_case::{LabelledField, LoadCase, expand};
use seafast_engine::quantities::{Coordinate, Gravity, InvalidQuantity};
use seafast_engine::{ShipPoint, ShipVector};

pub use caps::{CONTINUUM_PART_WORK, DEVICE_WORK, RequestCaps};
pub use elastic::ElasticSecuring;
pub use spectral::{SpectralCase, ValidClimate, ValidExceedance, ValidRaos};

use super::error::{ApiError, Errors, Pointer};
use super::wire::{
    AccelerationRequest, AnalysisOptions, AnalysisRequest, Coordinates, LimitsRequest,
    LoadCaseInput, MotionStatisticsRequest, ResultsDetail, SecuringModelInput, ShipInput,
};
use caps::{within_answer_cap, within_evaluation_cap};
use cargo::CargoNeeds;
use load_case::Endpoint;

/// Longest accepted id, in characters.
const MAX_ID_CHARS: usize = 256;

/// The validated load cases of a request, with what they need from the ship and options.
#[derive(Debug)]
pub struct LoadCaseSet {
    /// The ship's motion reference point, in m.
    pub motion_reference: ShipPoint,
    /// Load cases, in request order.
    pub load_cases: Vec<LoadCase>,
    /// Gravity.
    pub gravity: Gravity,
}

impl LoadCaseSet {
    /// The fields the load cases produce, labelled, in request order.
    pub fn fields(&self) -> Vec<LabelledField> {
        expand(&self.load_cases, self.motion_reference, self.gravity)
    }

    /// The id of the load case a field comes from.
    pub fn load_case_id(&self, field: &LabelledField) -> &str {
        &self.load_cases[field.load_case].id
    }
}

/// A validated analysis request.
#[derive(Debug)]
pub struct ValidAnalysis {
    /// Cargo ids, in request order.
    pub cargo_ids: Vec<String>,
    /// Cargo items, in request order.
    pub cargo: Vec<Cargo>,
    /// The ids of each cargo item's securing devices, in request order.
    pub device_ids: Vec<Vec<String>>,
    /// Load cases and what they need.
    pub motions: LoadCaseSet,
    /// Whether to return per-point loads.
    pub include_mass_points: bool,
    /// Whether to return every result (else only the summary).
    pub full_results: bool,
    /// At most this many bytes make the answer, counted from the request.
    pub answer_bytes: u64,
    /// Each cargo item's elastic arrangement, for those with `securing.model` `elastic`.
    pub elastic: Vec<Option<ElasticSecuring>>,
}

/// A validated acceleration request.
#[derive(Debug)]
pub struct Accelerations {
    /// Point ids and positions, in request order.
    pub points: Vec<(String, ShipPoint)>,
    /// The load cases that give fields (every case but the spectral kinds), and what they
    /// need.
    pub motions: LoadCaseSet,
    /// The ship's RAOs when the request has a spectral kind (which requires them); `None`
    /// otherwise, `ship.raos` or not.
    pub raos: Option<ValidRaos>,
    /// The request's spectral-kind cases (`spectral`, `sea_state`, `regular_wave`), in request
    /// order, each with its index among the request's load cases.
    pub spectral: Vec<(usize, SpectralCase)>,
    /// At most this many bytes make the answer, counted from the request.
    pub answer_bytes: u64,
}

/// A validated `POST /v1/motion-statistics` request.
#[derive(Debug)]
pub struct ValidMotionStatistics {
    /// The ship's RAOs.
    pub raos: ValidRaos,
    /// The wave climate (`/wave_climate`).
    pub climate: ValidClimate,
    /// The exceedance level.
    pub exceedance: ValidExceedance,
    /// Gravity.
    pub gravity: Gravity,
    /// R, the ship's motion reference point the statistics refer to, in m.
    pub reference: ShipPoint,
    /// At most this many bytes make the answer, counted from the request (the canonical
    /// table, when echoed, is most of it).
    pub answer_bytes: u64,
}

/// Validates an analysis request against `limits`.
pub fn analysis(
    request: &AnalysisRequest,
    limits: &RequestCaps,
) -> Result<ValidAnalysis, ApiError> {
    let mut errors = Errors::default();
    let root = Pointer::root();
    let motions = motions(
        &mut errors,
        &request.ship,
        &request.load_cases,
        request.options.gravity_m_s2,
        Endpoint::Analyses,
    );
    let include_mass_points = request.options.include_mass_points;
    let safety_factor = securing::safety_factor(
        &mut errors,
        &root.key("options").key("safety_factor"),
        request.options.safety_factor,
    );
    let needs = CargoNeeds {
        include_mass_points,
        stowage: request
            .load_cases
            .iter()
            .any(|case| matches!(case, LoadCaseInput::CssAnnex13(_))),
        safety_factor,
    };

    let cargo_pointer = root.key("cargo");
    non_empty(&mut errors, &cargo_pointer, &request.cargo);
    unique_ids(
        &mut errors,
        &cargo_pointer,
        request.cargo.iter().map(|item| item.id.as_str()),
    );
    let answer_bytes = caps::analysis_answer_bound(&mut errors, request, limits);
    let cargo: Vec<Option<Cargo>> = if answer_bytes.is_some() {
        request
            .cargo
            .iter()
            .enumerate()
            .map(|(index, item)| {
                cargo::cargo_item(&mut errors, &cargo_pointer.index(index), item, &needs)
            })
            .collect()
    } else {
        vec![None]
    };
    if needs.stowage {
        cargo::css_positions(&mut errors, &cargo_pointer, request, &cargo);
    }
    let elastic = elastic_arrangements(&mut errors, request, &cargo, motions.as_ref());

    let valid = (|| {
        Some(ValidAnalysis {
            cargo_ids: request.cargo.iter().map(|item| item.id.clone()).collect(),
            device_ids: request
                .cargo
                .iter()
                .map(|item| {
                    item.securing
                        .iter()
                        .flat_map(|securing| &securing.devices)
                        .map(|device| device.id.clone())
                        .collect()
                })
                .collect(),
            cargo: cargo.into_iter().collect::<Option<Vec<_>>>()?,
            motions: motions?,
            include_mass_points,
            full_results: request.options.results == ResultsDetail::Full,
            answer_bytes: answer_bytes?,
            elastic,
        })
    })();
    errors.finish(valid)
}

/// The elastic arrangement of each cargo item whose securing has `model` `elastic` (None for
/// the others, and for any whose item or ship was rejected); the elastic-only fields of a
/// rigid item are refused.
fn elastic_arrangements(
    errors: &mut Errors,
    request: &AnalysisRequest,
    cargo: &[Option<Cargo>],
    motions: Option<&LoadCaseSet>,
) -> Vec<Option<ElasticSecuring>> {
    let root = Pointer::root();
    let cargo_pointer = root.key("cargo");
    request
        .cargo
        .iter()
        .enumerate()
        .map(|(index, item)| {
            let securing = item.securing.as_ref()?;
            let item_pointer = cargo_pointer.index(index);
            let pointer = item_pointer.key("securing");
            if securing.model == SecuringModelInput::Rigid {
                elastic::no_elastic_fields(errors, &pointer, securing);
                return None;
            }
            let validated = cargo.get(index)?.as_ref()?;
            elastic::elastic_securing(
                errors,
                &pointer,
                securing,
                validated,
                motions?.gravity,
                &request.options,
            )
        })
        .collect()
}

/// The message at `/ship/raos` when a spectral kind needs it.
const RAOS_REQUIRED: &str = "is required by spectral, sea_state and regular_wave load cases";

/// Validates an acceleration request against `limits`.
pub fn accelerations(
    request: &AccelerationRequest,
    limits: &RequestCaps,
) -> Result<Accelerations, ApiError> {
    let mut errors = Errors::default();
    let root = Pointer::root();
    let motions = motions(
        &mut errors,
        &request.ship,
        &request.load_cases,
        request.options.gravity_m_s2,
        Endpoint::Accelerations,
    );
    let points_pointer = root.key("points");
    non_empty(&mut errors, &points_pointer, &request.points);
    unique_ids(
        &mut errors,
        &points_pointer,
        request.points.iter().map(|point| point.id.as_str()),
    );
    let points: Vec<Option<(String, ShipPoint)>> = request
        .points
        .iter()
        .enumerate()
        .map(|(index, point)| {
            let position = coordinates(
                &mut errors,
                &points_pointer.index(index).key("position_m"),
                &point.position_m,
            );
            position.map(|position| (point.id.clone(), position))
        })
        .collect();
    let load_cases_pointer = root.key("load_cases");
    let spectral_cases = caps::spectral_case_count(&request.load_cases);
    let answer_bytes = caps::acceleration_answer_bytes(
        request.points.len(),
        &request.load_cases,
        request.ship.raos.as_ref(),
        request.options.echo_canonical_raos,
    );
    // Each spectral-kind case is one more evaluation per point.
    let per_point = (
        caps::field_count(&request.load_cases).saturating_add(spectral_cases),
        if spectral_cases == 0 {
            caps::RESULTS_EACH
        } else {
            "results each (fields and spectral cases of the load cases)"
        },
    );
    let point_responses = (request.points.len() as u64).saturating_mul(caps::POINT_RESPONSES);
    let responses_noun = format!(
        "{} points × {} specific-force components",
        request.points.len(),
        caps::POINT_RESPONSES
    );
    let within_caps = within_evaluation_cap(
        &mut errors,
        (request.points.len(), "points"),
        per_point,
        limits,
    ) && caps::within_spectral_cell_cap(
        &mut errors,
        &load_cases_pointer,
        caps::long_term_cells(&request.load_cases),
        (point_responses, &responses_noun),
        limits,
    ) && within_answer_cap(&mut errors, answer_bytes, limits)
        && request
            .load_cases
            .iter()
            .enumerate()
            .all(|(index, case)| match case {
                LoadCaseInput::Spectral(case) => caps::within_climate_size(
                    &mut errors,
                    &load_cases_pointer.index(index).key("wave_climate"),
                    &case.wave_climate,
                ),
                _ => true,
            });
    // Its error is recorded with the load cases'.
    let gravity = Gravity::new(request.options.gravity_m_s2).ok();
    // Without a spectral kind the RAOs are read for their shape only, so that such a request
    // keeps its answer (docs/spectral-method.md §1).
    let raos = match (&request.ship.raos, gravity) {
        _ if spectral_cases == 0 => None,
        (None, _) => errors.reject(&root.key("ship").key("raos"), RAOS_REQUIRED),
        (Some(_), Some(gravity)) => spectral::ship_raos(
            &mut errors,
            &request.ship,
            gravity,
            request.options.echo_canonical_raos,
        ),
        (Some(_), None) => None,
    };
    // The climates are built only within the caps: they are the work the caps bound.
    let spectral = within_caps
        .then(|| {
            spectral::spectral_cases(
                &mut errors,
                &load_cases_pointer,
                &request.load_cases,
                spectral::table_speed_knots(&request.ship),
                gravity,
            )
        })
        .flatten();
    let valid = (|| {
        Some(Accelerations {
            points: points.into_iter().collect::<Option<Vec<_>>>()?,
            motions: motions?,
            raos,
            spectral: spectral?,
            answer_bytes: within_caps.then_some(answer_bytes)?,
        })
    })();
    errors.finish(valid)
}

/// Validates the body of `POST /v1/motion-statistics` against `limits`: the ship with its
/// RAOs, the climate (within the cap on cell responses, counted before it is built) and the
/// exceedance level.
pub fn motion_statistics(
    request: &MotionStatisticsRequest,
    limits: &RequestCaps,
) -> Result<ValidMotionStatistics, ApiError> {
    let mut errors = Errors::default();
    let root = Pointer::root();
    let ship_pointer = root.key("ship");
    let context = ship::context(&mut errors, &ship_pointer, &request.ship, &[]);
    let gravity = errors.check(
        &root.key("options").key("gravity_m_s2"),
        Gravity::new(request.options.gravity_m_s2),
    );
    if request.ship.raos.is_none() {
        errors.push(
            &ship_pointer.key("raos"),
            "is required by POST /v1/motion-statistics",
        );
    }
    let raos = gravity.and_then(|gravity| {
        spectral::ship_raos(
            &mut errors,
            &request.ship,
            gravity,
            request.options.echo_canonical_raos,
        )
    });
    let climate_pointer = root.key("wave_climate");
    let answer_bytes = caps::motion_statistics_answer_bytes(request);
    let within_caps =
        caps::within_climate_size(&mut errors, &climate_pointer, &request.wave_climate)
            && caps::within_spectral_cell_cap(
                &mut errors,
                &climate_pointer,
                caps::climate_cells(&request.wave_climate),
                (
                    caps::MOTION_STATISTICS_RESPONSES,
                    "the twelve motion statistics",
                ),
                limits,
            )
            && if request.options.echo_canonical_raos {
                caps::within_answer_cap_at(
                    &mut errors,
                    &root.key("options").key("echo_canonical_raos"),
                    (answer_bytes, "mostly the canonical RAO table echoed"),
                    "leave echo_canonical_raos out, or send a table with fewer points",
                    limits,
                )
            } else {
                caps::within_answer_cap_at(
                    &mut errors,
                    &ship_pointer.key("raos"),
                    (answer_bytes, "mostly the checks of each RAO heading"),
                    "send a table with fewer headings",
                    limits,
                )
            };
    let climate = within_caps
        .then(|| {
            spectral::wave_climate(
                &mut errors,
                &climate_pointer,
                &request.wave_climate,
                spectral::table_speed_knots(&request.ship),
            )
        })
        .flatten();
    let exceedance = spectral::exceedance(
        &mut errors,
        &root,
        request.exceedance_probability_per_cycle,
        request.return_period_years,
        request.weighting,
    );
    let valid = (|| {
        Some(ValidMotionStatistics {
            raos: raos?,
            climate: climate?,
            exceedance: exceedance?,
            gravity: gravity?,
            reference: context.motion_reference?,
            answer_bytes,
        })
    })();
    errors.finish(valid)
}

/// A validated `POST /v1/limits` request.
#[derive(Debug)]
pub struct LimitsQuestion {
    /// The cargo items and the assessment as a one-case analysis.
    pub analysis: ValidAnalysis,
    /// The device to add, if any.
    pub added_device: Option<DeviceTemplate>,
    /// Most added devices per side to try.
    pub max_devices_per_side: u32,
}

/// Most added devices per side a limits request may ask to try.
const MAX_DEVICES_PER_SIDE: u32 = 500;

/// Validates a limits request: the assessment is checked as the only load case of an analysis
/// (its errors point at `/assessment`), the added device as a device given by angles.
pub fn limits(request: &LimitsRequest, limits: &RequestCaps) -> Result<LimitsQuestion, ApiError> {
    let as_analysis = AnalysisRequest {
        ship: request.ship.clone(),
        cargo: request.cargo.clone(),
        load_cases: vec![LoadCaseInput::CssAnnex13(request.assessment.clone())],
        options: AnalysisOptions {
            gravity_m_s2: request.options.gravity_m_s2,
            ..AnalysisOptions::default()
        },
    };
    let mut errors = Errors::default();
    let root = Pointer::root();
    let analysis = match analysis(&as_analysis, limits) {
        Ok(valid) => Some(valid),
        Err(ApiError::InvalidRequest(found)) => {
            for error in found {
                let pointer = match error.pointer.strip_prefix("/load_cases/0") {
                    Some(rest) => format!("/assessment{rest}"),
                    None => error.pointer,
                };
                errors.push_raw(pointer, error.message);
            }
            None
        }
        Err(other) => return Err(other),
    };
    // The limits are the rigid CSS balances' inverse questions: an elastic arrangement has no
    // such inverse (docs/elastic-securing.md §1.2).
    for (index, item) in request.cargo.iter().enumerate() {
        if item
            .securing
            .as_ref()
            .is_some_and(|securing| securing.model == SecuringModelInput::Elastic)
        {
            errors.push(
                &root.key("cargo").index(index).key("securing").key("model"),
                "is not supported by /v1/limits",
            );
        }
    }
    let max_devices_per_side = request.options.max_devices_per_side;
    if max_devices_per_side > MAX_DEVICES_PER_SIDE {
        errors.push(
            &root.key("options").key("max_devices_per_side"),
            format!("must be at most {MAX_DEVICES_PER_SIDE}"),
        );
    }
    let added_pointer = root.key("added_device");
    if let Some(device) = &request.added_device
        && device.angles.is_none()
    {
        errors.push(
            &added_pointer.key("angles"),
            "is required: an added device is given by its angles",
        );
    }
    let added_device = match (&request.added_device, &analysis) {
        (Some(device), Some(valid)) => {
            within_evaluation_cap(
                &mut errors,
                (request.cargo.len(), "cargo items"),
                (u64::from(max_devices_per_side), "devices per side to try"),
                limits,
            );
            securing::device_template(&mut errors, &added_pointer, device, valid)
        }
        _ => None,
    };
    let question = match (analysis, &request.added_device, added_device) {
        (Some(analysis), None, _) => Some((analysis, None)),
        (Some(analysis), Some(_), Some(template)) => Some((analysis, Some(template))),
        _ => None,
    };
    errors.finish(question.map(|(analysis, added_device)| LimitsQuestion {
        analysis,
        added_device,
        max_devices_per_side,
    }))
}

/// The ship, load cases and gravity of a request to `endpoint`, validated together (motion
/// cases need the ship's statistics).
fn motions(
    errors: &mut Errors,
    ship_input: &ShipInput,
    cases: &[LoadCaseInput],
    gravity_m_s2: f64,
    endpoint: Endpoint,
) -> Option<LoadCaseSet> {
    let root = Pointer::root();
    let context = ship::context(errors, &root.key("ship"), ship_input, cases);
    let load_cases =
        load_case::load_cases(errors, &root.key("load_cases"), cases, &context, endpoint);
    let gravity = errors.check(
        &root.key("options").key("gravity_m_s2"),
        Gravity::new(gravity_m_s2),
    );
    Some(LoadCaseSet {
        motion_reference: context.motion_reference?,
        load_cases: load_cases?,
        gravity: gravity?,
    })
}

pub(super) fn non_empty<T>(errors: &mut Errors, pointer: &Pointer, items: &[T]) {
    if items.is_empty() {
        errors.push(pointer, "must not be empty");
    }
}

pub(super) fn unique_ids<'a>(
    errors: &mut Errors,
    pointer: &Pointer,
    ids: impl Iterator<Item = &'a str>,
) {
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (index, id) in ids.enumerate() {
        let item_pointer = pointer.index(index);
        let id_pointer = item_pointer.key("id");
        if id.trim().is_empty() {
            errors.push(&id_pointer, "must not be empty");
        } else if id.chars().count() > MAX_ID_CHARS {
            errors.push(
                &id_pointer,
                format!("must be at most {MAX_ID_CHARS} characters"),
            );
        } else if let Some(&first) = seen.get(id) {
            errors.push(
                &id_pointer,
                format!(
                    "duplicates the id of {}",
                    pointer.index(first).key("id").render()
                ),
            );
        } else {
            seen.insert(id, index);
        }
    }
}

pub(super) fn coordinates(
    errors: &mut Errors,
    pointer: &Pointer,
    value: &Coordinates,
) -> Option<ShipPoint> {
    vector(
        errors,
        pointer,
        [("x", value.x), ("y", value.y), ("z", value.z)],
        |component| Coordinate::new(component).map(Coordinate::get),
    )
    .map(ShipPoint::from)
}

/// Three components of `object`, each validated by `parse`, as one vector.
pub(super) fn vector(
    errors: &mut Errors,
    object: &Pointer,
    components: [(&str, f64); 3],
    parse: impl Fn(f64) -> Result<f64, InvalidQuantity>,
) -> Option<ShipVector> {
    let [x, y, z] = components.map(|(name, value)| errors.check(&object.key(name), parse(value)));
    Some(ShipVector::new(x?, y?, z?))
}

/// What the unit tests of the validating constructors share.
#[cfg(test)]
mod testing {
    use serde::de::DeserializeOwned;

    use super::{ApiError, Errors};

    /// Runs `validate` on an empty collector: its value, and each error it recorded as
    /// (pointer, message), in order.
    pub(super) fn run<T>(validate: impl FnOnce(&mut Errors) -> T) -> (T, Vec<(String, String)>) {
        let mut errors = Errors::default();
        let value = validate(&mut errors);
        let recorded = match errors.finish(None::<()>) {
            Err(ApiError::InvalidRequest(found)) => found
                .into_iter()
                .map(|error| (error.pointer, error.message))
                .collect(),
            _ => Vec::new(),
        };
        (value, recorded)
    }

    /// A wire value read from JSON, as a request would give it.
    pub(super) fn wire<T: DeserializeOwned>(json: serde_json::Value) -> T {
        serde_json::from_value(json).expect("a well-formed wire value")
    }

    /// One error as the tests write it.
    pub(super) fn error(pointer: &str, message: &str) -> (String, String) {
        (pointer.to_owned(), message.to_owned())
    }

    /// The RAO table of `tests/fixtures/rao-table.json`: a starboard half of 3 headings × 5
    /// frequencies, amplitude and phase, at 5 kn; placeholder values (every amplitude 1, every
    /// phase 0), so it fails the long-wave check.
    pub(super) fn rao_table() -> serde_json::Value {
        serde_json::from_str(include_str!("../../../tests/fixtures/rao-table.json"))
            .expect("the fixture is JSON")
    }

    /// One case of each spectral kind (`spectral`, `sea_state`, `regular_wave`), as
    /// docs/spectral-method.md §12.2 writes them.
    pub(super) fn spectral_kinds() -> serde_json::Value {
        serde_json::json!([
            {"id": "na", "type": "spectral",
                "wave_climate": {"preset": "iacs_rec34_north_atlantic"}},
            {"id": "storm", "type": "sea_state", "significant_wave_height_m": 8.0,
                "zero_upcrossing_period_s": 10.5, "spectrum": {"type": "pierson_moskowitz"},
                "heading_deg": 150.0, "speed_knots": 5.0},
            {"id": "swell", "type": "regular_wave", "amplitude_m": 2.0, "period_s": 12.0,
                "heading_deg": 90.0, "speed_knots": 5.0},
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::testing::{error, run};
    use super::*;

    #[test]
    fn ids_must_be_present_short_and_unique() {
        let long = "x".repeat(MAX_ID_CHARS + 1);
        let ids = ["a", " ", long.as_str(), "a", "b"];
        let (_, errors) = run(|errors| {
            unique_ids(errors, &Pointer::root().key("cargo"), ids.into_iter());
        });
        assert_eq!(
            errors,
            [
                error("/cargo/1/id", "must not be empty"),
                error("/cargo/2/id", "must be at most 256 characters"),
                error("/cargo/3/id", "duplicates the id of /cargo/0/id"),
            ]
        );
    }

    #[test]
    fn a_list_must_not_be_empty() {
        let (_, errors) = run(|errors| non_empty::<u8>(errors, &Pointer::root().key("cargo"), &[]));
        assert_eq!(errors, [error("/cargo", "must not be empty")]);
        let (_, errors) = run(|errors| non_empty(errors, &Pointer::root().key("cargo"), &[1]));
        assert!(errors.is_empty());
    }

    /// A motion-statistics body with the closed form and `climate`.
    fn motion_statistics_body(climate: serde_json::Value) -> MotionStatisticsRequest {
        super::testing::wire(serde_json::json!({
            "ship": {"length_pp_m": 100.0, "breadth_m": 20.0, "draught_m": 6.0,
                "block_coefficient": 0.7, "gm_m": 2.0,
                "motion_reference_m": {"x": 50.0, "y": 0.0, "z": 6.0},
                "raos": {"source": "closed_form", "roll_damping_ratio": 0.1}},
            "wave_climate": climate}))
    }

    /// The field errors of a refused request, as (pointer, message).
    fn refused<T: std::fmt::Debug>(result: Result<T, ApiError>) -> Vec<(String, String)> {
        match result {
            Err(ApiError::InvalidRequest(found)) => found
                .into_iter()
                .map(|error| (error.pointer, error.message))
                .collect(),
            other => panic!("not refused: {other:?}"),
        }
    }

    #[test]
    fn motion_statistics_need_raos_and_give_the_climate_and_level() {
        let preset = serde_json::json!({"preset": "iacs_rec34_north_atlantic"});
        let valid = motion_statistics(
            &motion_statistics_body(preset.clone()),
            &RequestCaps::default(),
        )
        .expect("a valid body");
        assert_eq!(valid.reference, ShipPoint::new(50.0, 0.0, 6.0));
        assert_eq!(valid.climate.echo.cell_count, 2_364);
        assert_eq!(
            valid.exceedance.echo.exceedance_probability_per_cycle,
            Some(1e-8)
        );
        assert_eq!(valid.gravity, Gravity::STANDARD);
        let mut body = motion_statistics_body(preset);
        body.ship.raos = None;
        body.return_period_years = Some(20.0);
        body.weighting = crate::api::wire::WeightingInput::Time;
        assert_eq!(
            refused(motion_statistics(&body, &RequestCaps::default())),
            [
                error("/ship/raos", "is required by POST /v1/motion-statistics"),
                error(
                    "/return_period_years",
                    "needs weighting cycles: a return period counts response cycles (give \
                     exceedance_probability_per_cycle with weighting time)"
                ),
            ]
        );
    }

    #[test]
    fn motion_statistics_are_capped_before_the_climate_is_built() {
        // 2 364 cells × 12 statistics = 28 368 cell responses; the water depth, a problem of
        // the climate, is not looked at when the cap refuses it.
        let body = motion_statistics_body(serde_json::json!({
            "preset": "iacs_rec34_north_atlantic", "water_depth_m": 30.0}));
        let caps = RequestCaps {
            max_spectral_cell_responses: 28_367,
            ..RequestCaps::default()
        };
        assert_eq!(
            refused(motion_statistics(&body, &caps)),
            [error(
                "/wave_climate",
                "2364 cells (sea states × main headings) × 12 responses (the twelve motion \
                 statistics) = 28368 cell responses; at most 28367 are allowed"
            )]
        );
        let caps = RequestCaps {
            max_answer_bytes: 1_000,
            ..RequestCaps::default()
        };
        // 32 000 B of statistics, 12 main headings × 100 B and the closed form's 8 000 B.
        let errors = refused(motion_statistics(&body, &caps));
        assert_eq!(errors[0].0, "/ship/raos");
        assert!(
            errors[0]
                .1
                .starts_with("the answer would be up to 41200 bytes"),
            "{}",
            errors[0].1
        );
    }

    #[test]
    fn coordinates_are_checked_component_by_component() {
        let root = Pointer::root();
        let pointer = root.key("center_m");
        // 10 km is the sanity limit of a coordinate.
        let far = Coordinates {
            x: 1.0,
            y: -2.0e4,
            z: 3.0e4,
        };
        let (point, errors) = run(|errors| coordinates(errors, &pointer, &far));
        assert_eq!(point, None);
        assert_eq!(
            errors,
            [
                error("/center_m/y", "must be between -10000 and 10000"),
                error("/center_m/z", "must be between -10000 and 10000"),
            ]
        );
        let near = Coordinates {
            x: 1.0,
            y: -2.0,
            z: 3.0,
        };
        let (point, errors) = run(|errors| coordinates(errors, &pointer, &near));
        assert_eq!(point, Some(ShipPoint::new(1.0, -2.0, 3.0)));
        assert!(errors.is_empty());
    }
}
