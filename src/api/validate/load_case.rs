//! Load cases: each variant validated by its own function, against what the ship gives.

use std::collections::HashMap;

use seafast_engine::css::balances::CssOptions;
use seafast_engine::load_case::{
    CssCase, LoadCase, LoadCaseSource, RuleCase, extreme_label, generated_label,
};
use seafast_engine::quantities::{
    self, AngularAcceleration, AngularVelocity, CombinationFactor, LinearAcceleration, TiltAngle,
};
use seafast_engine::sources::instant::RigidBodyState;
use seafast_engine::sources::motion_case::{
    CombinationFactors, Extreme, LongitudinalFactors, MAX_GRAVITY_ANGLE_DEG, TransverseFactors,
    VerticalFactors, gravity_angle_deg,
};
use seafast_engine::sources::rules::{dnv, noble_denton};

use crate::api::error::{Errors, Pointer};
use crate::api::wire::{
    CssCaseInput, CssMethodInput, DnvRulesInput, InstantInput, LoadCaseInput, MotionCaseInput,
    NobleDentonInput,
};

use super::ship::{ShipContext, Statistics};
use super::spectral::is_spectral_kind;
use super::{coordinates, non_empty, unique_ids, vector};

/// The endpoints that take load cases: each answers the spectral kinds its own way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Endpoint {
    /// `POST /v1/analyses`, and `POST /v1/limits`, whose assessment is read as a one-case
    /// analysis (a `css_annex13` case by its wire type, so never a spectral kind): the
    /// spectral kinds are refused (docs/spectral-method.md part 2).
    Analyses,
    /// `POST /v1/accelerations`: the spectral kinds give statistics, not fields, and are
    /// validated apart ([`super::spectral`]).
    Accelerations,
}

/// The load cases of a request to `endpoint` that give fields, each valid, with unique ids
/// and result labels (ids and labels over every case). On `POST /v1/accelerations` the
/// spectral kinds are left out: they have no field, and are validated by
/// [`super::spectral::spectral_cases`].
pub(super) fn load_cases(
    errors: &mut Errors,
    pointer: &Pointer,
    cases: &[LoadCaseInput],
    context: &ShipContext,
    endpoint: Endpoint,
) -> Option<Vec<LoadCase>> {
    non_empty(errors, pointer, cases);
    unique_ids(errors, pointer, cases.iter().map(LoadCaseInput::id));
    unique_labels(errors, pointer, cases);
    let converted: Vec<Option<LoadCase>> = cases
        .iter()
        .enumerate()
        .filter(|(_, case)| endpoint == Endpoint::Analyses || !is_spectral_kind(case))
        .map(|(index, case)| load_case(errors, &pointer.index(index), case, context))
        .collect();
    converted.into_iter().collect()
}

/// Result labels (`<id>`, `<id>_1`, `<id>_2`) must identify one result each.
fn unique_labels(errors: &mut Errors, pointer: &Pointer, cases: &[LoadCaseInput]) {
    let mut labels: HashMap<String, usize> = HashMap::new();
    for (index, case) in cases.iter().enumerate() {
        let own: Vec<String> = match case {
            LoadCaseInput::MotionCase(_) => Extreme::BOTH
                .iter()
                .map(|&extreme| extreme_label(case.id(), extreme))
                .collect(),
            LoadCaseInput::Instant(_) | LoadCaseInput::CssAnnex13(_) => vec![case.id().to_owned()],
            LoadCaseInput::NobleDenton(_) | LoadCaseInput::DnvRules(_) => generated_names(case)
                .iter()
                .map(|name| generated_label(case.id(), name))
                .collect(),
            // No result of their own on any endpoint yet (their instants come with
            // docs/spectral-method.md part 2); their ids are unique all the same.
            LoadCaseInput::Spectral(_)
            | LoadCaseInput::SeaState(_)
            | LoadCaseInput::RegularWave(_) => Vec::new(),
        };
        for label in own {
            match labels.get(&label) {
                Some(&first) if first != index && cases[first].id() != case.id() => errors.push(
                    &pointer.index(index).key("id"),
                    format!(
                        "its result label `{label}` is also a label of {}",
                        pointer.index(first).render()
                    ),
                ),
                _ => {
                    labels.entry(label).or_insert(index);
                }
            }
        }
    }
}

/// The names of the cases a generator load case asks for (unknown DNV names are kept, to be
/// reported by the validation of the case).
pub(super) fn generated_names(case: &LoadCaseInput) -> Vec<String> {
    match case {
        LoadCaseInput::NobleDenton(_) => noble_denton::CASE_NAMES
            .iter()
            .map(|name| (*name).to_owned())
            .collect(),
        LoadCaseInput::DnvRules(dnv_case) => dnv_case_names(dnv_case),
        _ => Vec::new(),
    }
}

/// The names of the cases a `dnv_rules` case asks for: its list, or all of them.
fn dnv_case_names(dnv_case: &DnvRulesInput) -> Vec<String> {
    match &dnv_case.cases {
        Some(names) => names.clone(),
        None => dnv::DnvCase::ALL.iter().map(|case| case.name()).collect(),
    }
}

fn load_case(
    errors: &mut Errors,
    pointer: &Pointer,
    case: &LoadCaseInput,
    context: &ShipContext,
) -> Option<LoadCase> {
    let source = match case {
        LoadCaseInput::NobleDenton(nd) => noble_denton_source(errors, pointer, nd, context),
        LoadCaseInput::DnvRules(dnv_case) => dnv_source(errors, pointer, dnv_case, context),
        LoadCaseInput::CssAnnex13(css) => css_source(errors, pointer, css, context),
        LoadCaseInput::Instant(instant) => instant_source(errors, pointer, instant),
        LoadCaseInput::MotionCase(motion_case) => {
            motion_case_source(errors, pointer, motion_case, &context.statistics)
        }
        LoadCaseInput::Spectral(_) | LoadCaseInput::SeaState(_) | LoadCaseInput::RegularWave(_) => {
            spectral_kind(errors, pointer)
        }
    }?;
    Some(LoadCase {
        id: case.id().to_owned(),
        source,
    })
}

/// A `spectral`, `sea_state` or `regular_wave` case on `POST /v1/analyses`: refused at its
/// `type`, in this one place, until the spectral calculation answers it there
/// (docs/spectral-method.md §12.3, part 2).
fn spectral_kind(errors: &mut Errors, pointer: &Pointer) -> Option<LoadCaseSource> {
    errors.reject(
        &pointer.key("type"),
        "spectral, sea_state and regular_wave cases are answered by POST /v1/accelerations \
         and POST /v1/motion-statistics",
    )
}

/// A `noble_denton` case: the vessel class's criteria with the case's overrides, about its
/// rotation centre (default the ship's motion reference point).
fn noble_denton_source(
    errors: &mut Errors,
    pointer: &Pointer,
    nd: &NobleDentonInput,
    context: &ShipContext,
) -> Option<LoadCaseSource> {
    let defaults = noble_denton::Criteria::of_class(nd.vessel_class.into());
    let criteria = noble_denton::Criteria::new(
        nd.roll_deg.unwrap_or(defaults.roll_deg()),
        nd.pitch_deg.unwrap_or(defaults.pitch_deg()),
        nd.roll_period_s.unwrap_or(defaults.roll_period_s()),
        nd.pitch_period_s.unwrap_or(defaults.pitch_period_s()),
        nd.heave_g.unwrap_or(defaults.heave_g()),
    )
    .map_err(|problems| {
        for (field, problem) in problems {
            errors.push(&pointer.key(criteria_key(field)), problem.message());
        }
    })
    .ok();
    let rotation_center = match &nd.rotation_center_m {
        Some(center) => coordinates(errors, &pointer.key("rotation_center_m"), center),
        None => context.motion_reference,
    };
    Some(LoadCaseSource::Rule(RuleCase::NobleDenton {
        criteria: criteria?,
        rotation_center: rotation_center?,
        heave: nd.heave_direction.into(),
    }))
}

/// A `dnv_rules` case: its case names (known, each once), service restriction and scenario
/// factor, on the DNV particulars of the ship.
fn dnv_source(
    errors: &mut Errors,
    pointer: &Pointer,
    dnv_case: &DnvRulesInput,
    context: &ShipContext,
) -> Option<LoadCaseSource> {
    let names_pointer = pointer.key("cases");
    let mut cases = Vec::new();
    let mut valid = true;
    for (index, name) in dnv_case_names(dnv_case).iter().enumerate() {
        match dnv::DnvCase::from_name(name) {
            Some(found) if cases.contains(&found) => {
                valid = false;
                errors.push(
                    &names_pointer.index(index),
                    format!("`{name}` is asked for twice"),
                );
            }
            Some(found) => cases.push(found),
            None => {
                valid = false;
                errors.push(
                    &names_pointer.index(index),
                    format!(
                        "unknown case `{name}`; expected one of {}",
                        dnv::DnvCase::ALL.map(dnv::DnvCase::name).join(", ")
                    ),
                );
            }
        }
    }
    if dnv_case.cases.as_ref().is_some_and(Vec::is_empty) {
        valid = false;
        errors.push(
            &names_pointer,
            "must not be empty (leave it out for all 22 cases)",
        );
    }
    let scenario_factor = errors.check(
        &pointer.key("scenario_factor"),
        quantities::positive(dnv_case.scenario_factor, 0.01, 2.0),
    );
    // The particulars' errors are reported at /ship by dnv_particulars.
    let (ship, frame) = context.dnv?;
    valid.then_some(())?;
    Some(LoadCaseSource::Rule(RuleCase::Dnv {
        ship,
        restriction: dnv_case.service_restriction.into(),
        scenario_factor: scenario_factor?,
        cases,
        frame,
    }))
}

/// A `css_annex13` case: its options, on the CSS particulars of the ship.
fn css_source(
    errors: &mut Errors,
    pointer: &Pointer,
    css: &CssCaseInput,
    context: &ShipContext,
) -> Option<LoadCaseSource> {
    let vertical_factor = errors.check(
        &pointer.key("vertical_factor"),
        quantities::non_negative(css.vertical_factor, 1.0),
    );
    if css.short_voyage && css.method == CssMethodInput::BalanceOfForces {
        errors.push(
            &pointer.key("short_voyage"),
            "applies to the alternative method only (Appendix 4's factor 1.15)",
        );
    }
    let significant_wave_height = css
        .significant_wave_height_m
        .map(|height| {
            errors.check(
                &pointer.key("significant_wave_height_m"),
                quantities::positive(height, 0.01, 30.0),
            )
        })
        .map_or(Some(None), |height| height.map(Some));
    // The particulars' errors are reported at /ship by css_particulars.
    let (ship, aft_perpendicular_x) = context.css?;
    Some(LoadCaseSource::CssAnnex13(CssCase {
        ship,
        aft_perpendicular_x,
        options: CssOptions {
            method: css.method.into(),
            vertical_factor: vertical_factor?,
            short_voyage: css.short_voyage,
        },
        significant_wave_height: significant_wave_height?,
        rounding: css.rounding.into(),
    }))
}

/// An `instant` case: a rigid-body state; it needs nothing of the ship.
fn instant_source(
    errors: &mut Errors,
    pointer: &Pointer,
    instant: &InstantInput,
) -> Option<LoadCaseSource> {
    let roll = errors.check(
        &pointer.key("roll_deg"),
        TiltAngle::from_degrees(instant.roll_deg),
    );
    let pitch = errors.check(
        &pointer.key("pitch_deg"),
        TiltAngle::from_degrees(instant.pitch_deg),
    );
    let acceleration = pointer.key("acceleration");
    let given = &instant.acceleration;
    let linear_acceleration = vector(
        errors,
        &acceleration,
        [
            ("surge_m_s2", given.surge_m_s2),
            ("sway_m_s2", given.sway_m_s2),
            ("heave_m_s2", given.heave_m_s2),
        ],
        |value| LinearAcceleration::new(value).map(LinearAcceleration::get),
    );
    let angular_acceleration = vector(
        errors,
        &acceleration,
        [
            ("roll_rad_s2", given.roll_rad_s2),
            ("pitch_rad_s2", given.pitch_rad_s2),
            ("yaw_rad_s2", given.yaw_rad_s2),
        ],
        |value| AngularAcceleration::new(value).map(AngularAcceleration::get),
    );
    let rates = &instant.angular_velocity;
    let angular_velocity = vector(
        errors,
        &pointer.key("angular_velocity"),
        [
            ("roll_rad_s", rates.roll_rad_s),
            ("pitch_rad_s", rates.pitch_rad_s),
            ("yaw_rad_s", rates.yaw_rad_s),
        ],
        |value| AngularVelocity::new(value).map(AngularVelocity::get),
    );
    Some(LoadCaseSource::Instant(RigidBodyState {
        roll: roll?,
        pitch: pitch?,
        linear_acceleration: linear_acceleration?,
        angular_acceleration: angular_acceleration?,
        angular_velocity: angular_velocity?,
    }))
}

/// A `motion_case`: its combination factors on the ship's motion statistics, with the gravity
/// angles they give kept within ±90°.
fn motion_case_source(
    errors: &mut Errors,
    pointer: &Pointer,
    motion_case: &MotionCaseInput,
    statistics: &Statistics,
) -> Option<LoadCaseSource> {
    let factors = pointer.key("factors");
    let f = &motion_case.factors;
    let mut factor = |axis: &str, name: &str, value: f64| {
        errors.check(&factors.key(axis).key(name), CombinationFactor::new(value))
    };
    let longitudinal = (
        factor("x", "surge", f.x.surge),
        factor("x", "pitch", f.x.pitch),
        factor("x", "yaw", f.x.yaw),
        factor("x", "gravity", f.x.gravity),
    );
    let transverse = (
        factor("y", "sway", f.y.sway),
        factor("y", "roll", f.y.roll),
        factor("y", "yaw", f.y.yaw),
        factor("y", "gravity", f.y.gravity),
    );
    let vertical = (
        factor("z", "heave", f.z.heave),
        factor("z", "roll", f.z.roll),
        factor("z", "pitch", f.z.pitch),
    );
    let statistics = match statistics {
        Statistics::Valid(statistics) => Some(statistics.clone()),
        Statistics::Invalid => None,
        Statistics::Absent => errors.reject(
            pointer,
            "a motion case needs ship.motion_statistics, which the request does not give",
        ),
    };
    if let Some(statistics) = &statistics {
        for (axis, factor, amplitude) in [
            ("x", longitudinal.3, statistics.pitch_amplitude),
            ("y", transverse.3, statistics.roll_amplitude),
        ] {
            let Some(factor) = factor else { continue };
            if let Err(angle) = gravity_angle_deg(factor, amplitude) {
                errors.push(
                    &factors.key(axis).key("gravity"),
                    format!(
                        "gives a gravity angle of {angle:.1}°; it must stay within ±{MAX_GRAVITY_ANGLE_DEG}°"
                    ),
                );
            }
        }
    }
    Some(LoadCaseSource::MotionCase {
        factors: CombinationFactors {
            longitudinal: LongitudinalFactors {
                surge: longitudinal.0?,
                pitch: longitudinal.1?,
                yaw: longitudinal.2?,
                gravity: longitudinal.3?,
            },
            transverse: TransverseFactors {
                sway: transverse.0?,
                roll: transverse.1?,
                yaw: transverse.2?,
                gravity: transverse.3?,
            },
            vertical: VerticalFactors {
                heave: vertical.0?,
                roll: vertical.1?,
                pitch: vertical.2?,
            },
        },
        statistics: statistics?,
    })
}

/// The JSON key of an override of the Noble Denton criteria.
fn criteria_key(field: noble_denton::CriteriaField) -> &'static str {
    match field {
        noble_denton::CriteriaField::RollDeg => "roll_deg",
        noble_denton::CriteriaField::PitchDeg => "pitch_deg",
        noble_denton::CriteriaField::RollPeriodS => "roll_period_s",
        noble_denton::CriteriaField::PitchPeriodS => "pitch_period_s",
        noble_denton::CriteriaField::HeaveG => "heave_g",
    }
}

#[cfg(test)]
mod tests {
    use serde_json::{Value, json};

    use seafast_engine::css::accelerations::Rounding;
    use seafast_engine::css::balances::CssMethod;
    use seafast_engine::{ShipPoint, ShipVector};

    use super::super::ship;
    use super::super::testing::{error, run, spectral_kinds, wire};
    use super::*;
    use crate::api::wire::ShipInput;

    /// The load cases of a request to `endpoint` validated against the ship, as the request
    /// gives them.
    fn validate_on(
        endpoint: Endpoint,
        ship_json: Value,
        cases: Value,
    ) -> (Option<Vec<LoadCase>>, Vec<(String, String)>) {
        let ship_input: ShipInput = wire(ship_json);
        let cases: Vec<LoadCaseInput> = wire(cases);
        run(|errors| {
            let root = Pointer::root();
            let context = ship::context(errors, &root.key("ship"), &ship_input, &cases);
            load_cases(errors, &root.key("load_cases"), &cases, &context, endpoint)
        })
    }

    /// The load cases of an analysis validated against the ship.
    fn validate(ship_json: Value, cases: Value) -> (Option<Vec<LoadCase>>, Vec<(String, String)>) {
        validate_on(Endpoint::Analyses, ship_json, cases)
    }

    /// The only load case's source, for a request that must pass.
    fn source(ship_json: Value, case: Value) -> LoadCaseSource {
        let (cases, errors) = validate(ship_json, json!([case]));
        assert_eq!(errors, []);
        cases.expect("valid load cases").remove(0).source
    }

    fn with_statistics(pitch_deg: f64) -> Value {
        json!({"motion_statistics": {
            "amplitudes": {"roll_deg": 20.0, "pitch_deg": pitch_deg},
            "accelerations": {"surge_m_s2": 1.0, "sway_m_s2": 1.0, "heave_m_s2": 1.0,
                "roll_rad_s2": 0.1, "pitch_rad_s2": 0.1, "yaw_rad_s2": 0.0}}})
    }

    /// Every particular the CSS and DNV cases need.
    fn particulars() -> Value {
        json!({"length_pp_m": 100.0, "breadth_m": 20.0, "depth_m": 10.0, "draught_m": 6.0,
            "block_coefficient": 0.7, "speed_knots": 12.0, "gm_m": 2.0,
            "aft_perpendicular_x_m": 0.0})
    }

    #[test]
    fn an_instant_gives_its_rigid_body_state() {
        let case = json!({"type": "instant", "id": "heel", "roll_deg": 10.0,
            "acceleration": {"surge_m_s2": 1.0, "yaw_rad_s2": 0.5}});
        let LoadCaseSource::Instant(state) = source(json!({}), case) else {
            panic!("an instant gives a rigid-body state");
        };
        assert_eq!(state.roll.radians(), 10.0_f64.to_radians());
        assert_eq!(state.linear_acceleration, ShipVector::new(1.0, 0.0, 0.0));
        assert_eq!(state.angular_acceleration, ShipVector::new(0.0, 0.0, 0.5));
    }

    #[test]
    fn an_instant_rejects_a_right_angle_and_a_fast_spin() {
        let (cases, errors) = validate(
            json!({}),
            json!([{"type": "instant", "id": "i", "roll_deg": 90.0,
                "angular_velocity": {"roll_rad_s": 20.0}}]),
        );
        assert!(cases.is_none());
        assert_eq!(
            errors,
            [
                error(
                    "/load_cases/0/roll_deg",
                    "must be greater than -90 and less than 90 (degrees)"
                ),
                error(
                    "/load_cases/0/angular_velocity/roll_rad_s",
                    "must be between -10 and 10"
                ),
            ]
        );
    }

    #[test]
    fn a_motion_case_needs_the_ship_statistics() {
        let (cases, errors) = validate(json!({}), json!([{"type": "motion_case", "id": "m"}]));
        assert!(cases.is_none());
        assert_eq!(
            errors,
            [error(
                "/load_cases/0",
                "a motion case needs ship.motion_statistics, which the request does not give"
            )]
        );
    }

    #[test]
    fn a_motion_case_keeps_gravity_within_a_right_angle() {
        // θe = C_xG·Θ: 10 × 10° = 100° would turn the weight upward; 8 × 10° = 80° does not.
        let case = |gravity: f64| json!([{"type": "motion_case", "id": "m", "factors": {"x": {"gravity": gravity}}}]);
        // The factors themselves are valid, so the case is built; the recorded error alone
        // rejects the request.
        let (_, errors) = validate(with_statistics(10.0), case(10.0));
        assert_eq!(
            errors,
            [error(
                "/load_cases/0/factors/x/gravity",
                "gives a gravity angle of 100.0°; it must stay within ±90°"
            )]
        );
        let (cases, errors) = validate(with_statistics(10.0), case(8.0));
        assert_eq!(errors, []);
        let Some(LoadCaseSource::MotionCase { factors, .. }) =
            cases.map(|mut cases| cases.remove(0).source)
        else {
            panic!("a motion case gives its factors");
        };
        assert_eq!(factors.longitudinal.gravity.get(), 8.0);
        // A factor beyond the sanity limit is reported as such, with no angle to add.
        let (_, errors) = validate(with_statistics(10.0), case(11.0));
        assert_eq!(
            errors,
            [error(
                "/load_cases/0/factors/x/gravity",
                "must be between -10 and 10"
            )]
        );
    }

    #[test]
    fn noble_denton_overrides_the_class_defaults() {
        let case = json!({"type": "noble_denton", "id": "nd",
            "vessel_class": "small_cargo_barge", "roll_deg": 22.0});
        let LoadCaseSource::Rule(RuleCase::NobleDenton {
            criteria,
            rotation_center,
            heave,
        }) = source(json!({}), case)
        else {
            panic!("a noble_denton case gives its criteria");
        };
        // A small cargo barge: roll 25° (overridden to 22°), pitch 15°; about the motion
        // reference point, the origin by default; heave along the earth vertical.
        assert_eq!(criteria.roll_deg(), 22.0);
        assert_eq!(criteria.pitch_deg(), 15.0);
        assert_eq!(rotation_center, ShipPoint::origin());
        assert_eq!(heave, noble_denton::HeaveDirection::EarthVertical);
    }

    #[test]
    fn a_rejected_noble_denton_override_is_named_by_its_json_key() {
        // Each of the five overrides out of its range: the engine names the criteria
        // field, the API the key the client sent.
        let (cases, errors) = validate(
            json!({}),
            json!([{"type": "noble_denton", "id": "nd", "vessel_class": "small_vessel",
                "roll_deg": 95.0, "pitch_deg": -1.0, "roll_period_s": -1.0,
                "pitch_period_s": -1.0, "heave_g": 2.0}]),
        );
        assert!(cases.is_none());
        let keys: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
        assert_eq!(
            keys,
            [
                "/load_cases/0/roll_deg",
                "/load_cases/0/pitch_deg",
                "/load_cases/0/roll_period_s",
                "/load_cases/0/pitch_period_s",
                "/load_cases/0/heave_g",
            ]
        );
    }

    #[test]
    fn dnv_case_names_are_known_and_asked_for_once() {
        let (cases, errors) = validate(
            particulars(),
            json!([{"type": "dnv_rules", "id": "d", "cases": ["HSM-1", "HSM-1", "XYZ"],
                "scenario_factor": 3.0}]),
        );
        assert!(cases.is_none());
        assert_eq!(errors.len(), 3);
        assert_eq!(
            errors[0],
            error("/load_cases/0/cases/1", "`HSM-1` is asked for twice")
        );
        assert_eq!(errors[1].0, "/load_cases/0/cases/2");
        assert!(
            errors[1]
                .1
                .starts_with("unknown case `XYZ`; expected one of HSM-1, ")
        );
        assert_eq!(
            errors[2],
            error("/load_cases/0/scenario_factor", "must be at most 2")
        );
        let (_, errors) = validate(
            particulars(),
            json!([{"type": "dnv_rules", "id": "d", "cases": []}]),
        );
        assert_eq!(
            errors,
            [error(
                "/load_cases/0/cases",
                "must not be empty (leave it out for all 22 cases)"
            )]
        );
    }

    #[test]
    fn a_dnv_case_gives_the_cases_asked_for() {
        let case = json!({"type": "dnv_rules", "id": "d", "cases": ["BSR-1P", "HSM-2"],
            "service_restriction": "R2"});
        let LoadCaseSource::Rule(RuleCase::Dnv {
            cases,
            restriction,
            scenario_factor,
            ..
        }) = source(particulars(), case)
        else {
            panic!("a dnv_rules case gives its cases");
        };
        let names: Vec<String> = cases.iter().map(|case| case.name()).collect();
        assert_eq!(names, ["BSR-1P", "HSM-2"]);
        assert_eq!(restriction, dnv::ServiceRestriction::R2);
        assert_eq!(scenario_factor, 1.0);
    }

    #[test]
    fn a_css_case_checks_its_options() {
        let (cases, errors) = validate(
            particulars(),
            json!([{"type": "css_annex13", "id": "c", "short_voyage": true,
                "vertical_factor": 1.5, "significant_wave_height_m": 0.0}]),
        );
        assert!(cases.is_none());
        assert_eq!(
            errors,
            [
                error("/load_cases/0/vertical_factor", "must be between 0 and 1"),
                error(
                    "/load_cases/0/short_voyage",
                    "applies to the alternative method only (Appendix 4's factor 1.15)"
                ),
                error(
                    "/load_cases/0/significant_wave_height_m",
                    "must be greater than 0"
                ),
            ]
        );
        let case = json!({"type": "css_annex13", "id": "c", "method": "alternative",
            "short_voyage": true, "significant_wave_height_m": 4.0});
        let LoadCaseSource::CssAnnex13(css) = source(particulars(), case) else {
            panic!("a css_annex13 case gives its assessment");
        };
        assert_eq!(css.options.method, CssMethod::Alternative);
        assert!(css.options.short_voyage);
        assert_eq!(css.options.vertical_factor, 1.0);
        assert_eq!(css.significant_wave_height, Some(4.0));
        assert_eq!(css.rounding, Rounding::Table);
        assert_eq!(css.aft_perpendicular_x, 0.0);
    }

    #[test]
    fn result_labels_identify_one_result_each() {
        // A motion case `a` gives `a_1` and `a_2`: an instant may not be called `a_1`.
        let (_, errors) = validate(
            with_statistics(5.0),
            json!([{"type": "motion_case", "id": "a"}, {"type": "instant", "id": "a_1"}]),
        );
        assert_eq!(
            errors,
            [error(
                "/load_cases/1/id",
                "its result label `a_1` is also a label of /load_cases/0"
            )]
        );
        // A repeated id is reported once, as a duplicate id.
        let (_, errors) = validate(
            json!({}),
            json!([{"type": "instant", "id": "a"}, {"type": "instant", "id": "a"}]),
        );
        assert_eq!(
            errors,
            [error(
                "/load_cases/1/id",
                "duplicates the id of /load_cases/0/id"
            )]
        );
    }

    #[test]
    fn the_spectral_kinds_are_refused_on_analyses_and_give_no_field_on_accelerations() {
        let closed_form = json!({"length_pp_m": 120.0, "breadth_m": 22.0, "draught_m": 7.0,
            "block_coefficient": 0.7, "gm_m": 1.5,
            "raos": {"source": "closed_form", "roll_damping_ratio": 0.1}});
        let analyses = "spectral, sea_state and regular_wave cases are answered by \
            POST /v1/accelerations and POST /v1/motion-statistics";
        let (cases, errors) =
            validate_on(Endpoint::Analyses, closed_form.clone(), spectral_kinds());
        assert!(cases.is_none());
        assert_eq!(
            errors,
            [
                error("/load_cases/0/type", analyses),
                error("/load_cases/1/type", analyses),
                error("/load_cases/2/type", analyses),
            ]
        );
        // On accelerations they are validated apart: beside an instant, only the instant
        // gives a load case, and its index among the fields is its own.
        let mut with_instant = spectral_kinds();
        with_instant
            .as_array_mut()
            .unwrap()
            .insert(1, json!({"type": "instant", "id": "still"}));
        let (cases, errors) = validate_on(Endpoint::Accelerations, closed_form, with_instant);
        assert_eq!(errors, []);
        let cases = cases.expect("the instant");
        assert_eq!(cases.len(), 1);
        assert_eq!(cases[0].id, "still");
    }

    #[test]
    fn a_spectral_kind_keeps_the_other_cases_checked_and_its_id_unique() {
        // Beside a refused spectral case, an instant's own error and a repeated id are still
        // reported, each once.
        let (_, errors) = validate(
            json!({}),
            json!([{"type": "instant", "id": "swell", "roll_deg": 95.0},
                   {"id": "swell", "type": "regular_wave", "amplitude_m": 2.0,
                    "period_s": 12.0, "heading_deg": 90.0, "speed_knots": 5.0}]),
        );
        let pointers: Vec<&str> = errors.iter().map(|(pointer, _)| pointer.as_str()).collect();
        assert_eq!(
            pointers,
            [
                "/load_cases/1/id",
                "/load_cases/0/roll_deg",
                "/load_cases/1/type"
            ]
        );
    }
}
