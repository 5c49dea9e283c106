//! `GET /v1/rule-sets`: the load-case generators this service has, their parameters with
//! defaults, their case names and their provenance.

use axum::Json;

use seafast_engine::sources::rules::{Provenance, dnv, noble_denton};

use super::error::ServiceProblems;
use super::wire::{RuleParameterOutput, RuleSetOutput, RuleSetsResponse};

fn parameter(name: &str, default: Option<&str>, description: &str) -> RuleParameterOutput {
    RuleParameterOutput {
        name: name.to_owned(),
        required: default.is_none(),
        default: default.map(str::to_owned),
        description: description.to_owned(),
    }
}

fn rule_set(
    type_name: &str,
    source: Provenance,
    parameters: Vec<RuleParameterOutput>,
    cases: Vec<String>,
) -> RuleSetOutput {
    RuleSetOutput {
        type_name: type_name.to_owned(),
        standard: source.standard.to_owned(),
        provenance: source.provenance.to_owned(),
        label_format: "<id>:<case>".to_owned(),
        parameters,
        cases,
    }
}

/// The JSON name of a Noble Denton vessel class, as `VesselClassInput` reads it.
fn class_name(class: noble_denton::VesselClass) -> &'static str {
    match class {
        noble_denton::VesselClass::SmallCargoBarge => "small_cargo_barge",
        noble_denton::VesselClass::LargeCargoBarge => "large_cargo_barge",
        noble_denton::VesselClass::SmallVessel => "small_vessel",
        noble_denton::VesselClass::LargeVessel => "large_vessel",
    }
}

/// The generators, described from the engine's own tables.
pub fn rule_sets() -> RuleSetsResponse {
    let classes = noble_denton::VesselClass::ALL
        .iter()
        .map(|class| {
            let criteria = noble_denton::Criteria::of_class(*class);
            format!(
                "{}: roll {}°, pitch {}°",
                class_name(*class),
                criteria.roll_deg(),
                criteria.pitch_deg()
            )
        })
        .collect::<Vec<_>>()
        .join("; ");
    let restrictions = dnv::ServiceRestriction::ALL
        .iter()
        .map(|restriction| format!("{} {}", restriction.name(), restriction.factor()))
        .collect::<Vec<_>>()
        .join(", ");
    let noble_denton_set = rule_set(
        "noble_denton",
        noble_denton::PROVENANCE,
        vec![
            parameter(
                "vessel_class",
                None,
                &format!("the class whose defaults apply ({classes})"),
            ),
            parameter(
                "rotation_center_m",
                Some("ship.motion_reference_m"),
                "centre of roll and pitch, m",
            ),
            parameter(
                "heave_direction",
                Some("earth_vertical"),
                "earth_vertical or ship_z",
            ),
            parameter(
                "roll_deg",
                Some("the class's"),
                "roll single amplitude, degrees",
            ),
            parameter(
                "pitch_deg",
                Some("the class's"),
                "pitch single amplitude, degrees",
            ),
            parameter("roll_period_s", Some("10"), "roll full-cycle period, s"),
            parameter("pitch_period_s", Some("10"), "pitch full-cycle period, s"),
            parameter("heave_g", Some("0.2"), "heave as a fraction of g"),
        ],
        noble_denton::CASE_NAMES
            .iter()
            .map(|name| (*name).to_owned())
            .collect(),
    );
    let dnv_set = rule_set(
        "dnv_rules",
        dnv::PROVENANCE,
        vec![
            parameter("cases", Some("all 22"), "the cases to generate"),
            parameter(
                "service_restriction",
                Some("R0"),
                &format!("f_r: {restrictions}"),
            ),
            parameter(
                "scenario_factor",
                Some("1.0"),
                "load scenario factor f_ps (1.0: extreme sea loads)",
            ),
            parameter(
                "ship.rule_length_m",
                Some("ship.length_pp_m"),
                "rule length L, m",
            ),
            parameter("ship.breadth_m", None, "moulded breadth B, m"),
            parameter("ship.depth_m", None, "moulded depth D, m"),
            parameter("ship.block_coefficient", None, "C_B, 0.3–1.0"),
            parameter(
                "ship.draught_m",
                None,
                "draught of the loading condition T_LC, m",
            ),
            parameter(
                "ship.scantling_draught_m",
                Some("ship.draught_m"),
                "T_SC, m",
            ),
            parameter(
                "ship.roll_radius_of_gyration_m",
                Some(&format!("{} × breadth", dnv::ROLL_RADIUS_PER_BREADTH)),
                "k_r, m",
            ),
            parameter(
                "ship.gm_m",
                Some(&format!(
                    "{} × breadth, at least {} × breadth",
                    dnv::GM_PER_BREADTH,
                    dnv::MIN_GM_PER_BREADTH
                )),
                "metacentric height, m",
            ),
            parameter(
                "ship.bilge_keels",
                Some("true"),
                "f_BK 1.0 with, 1.2 without",
            ),
            parameter(
                "ship.aft_perpendicular_x_m",
                None,
                "x of the aft end of L in the request's frame, m",
            ),
            parameter(
                "ship.baseline_z_m",
                Some("0"),
                "z of the baseline in the request's frame, m",
            ),
            parameter(
                "ship.centerline_y_m",
                Some("0"),
                "y of the centre line in the request's frame, m",
            ),
        ],
        dnv::DnvCase::ALL
            .iter()
            .map(|case| case.name().to_owned())
            .collect(),
    );
    RuleSetsResponse {
        rule_sets: vec![noble_denton_set, dnv_set],
    }
}

/// The load-case generators.
#[utoipa::path(
    get,
    path = "/v1/rule-sets",
    operation_id = "getRuleSets",
    tag = "analysis",
    responses(
        (status = 200, description = "The generators, their parameters, cases and provenance", body = RuleSetsResponse),
        ServiceProblems,
    )
)]
pub async fn list() -> Json<RuleSetsResponse> {
    Json(rule_sets())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::api::wire::VesselClassInput;

    #[test]
    fn class_names_are_the_names_requests_use() {
        // Each wire variant, converted to the engine's class, is listed by the name serde
        // reads it from.
        for input in [
            VesselClassInput::SmallCargoBarge,
            VesselClassInput::LargeCargoBarge,
            VesselClassInput::SmallVessel,
            VesselClassInput::LargeVessel,
        ] {
            let class: noble_denton::VesselClass = input.into();
            assert_eq!(serde_json::to_value(input).unwrap(), class_name(class));
        }
    }
}
