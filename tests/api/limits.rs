//! `POST /v1/limits`: the inverse questions of a CSS Annex 13 assessment.

use axum::http::StatusCode;
use serde_json::{Value, json};

use crate::helpers::{Case, assert_all_rejected, example, post_json};

/// `count` copies per side of the example's added chain, as explicit devices: on each side
/// `count` chains pulling toward it, alternately forward (the template's way) and aft.
fn explicit_chains(count: usize) -> Vec<Value> {
    let mut chains = Vec::new();
    for index in 0..count {
        let longitudinal = if index % 2 == 0 { "forward" } else { "aft" };
        for transverse in ["port", "starboard"] {
            chains.push(json!({
                "id": format!("chain-{index}-{transverse}"),
                "breaking_strength_kn": 160.0, "kind": "chains",
                "angles": {"vertical_deg": 35.0, "horizontal_deg": 20.0,
                           "pulls_toward": {"transverse": transverse, "longitudinal": longitudinal},
                           "tipping_lever_m": 1.2}}));
        }
    }
    chains
}

/// The checks that occur when the example's cargo carries `count` explicit chains per side,
/// through `/v1/analyses` with the example's assessment.
async fn failing_with_chains(request: &Value, count: usize) -> Vec<String> {
    let mut case = request["assessment"].clone();
    case["type"] = json!("css_annex13");
    let mut analysis =
        json!({"ship": request["ship"], "cargo": request["cargo"], "load_cases": [case]});
    analysis["cargo"][0]["securing"]["devices"]
        .as_array_mut()
        .unwrap()
        .extend(explicit_chains(count));
    let answer = post_json("/v1/analyses", &analysis).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    answer.body["results"][0]["css_annex13"]["checks"]
        .as_object()
        .unwrap()
        .iter()
        .filter(|(_, check)| check["fails"] == true)
        .map(|(name, _)| name.clone())
        .collect()
}

#[tokio::test]
async fn devices_per_side_is_the_number_of_chains_each_side_needs() {
    let request = example("limits.json");
    let answer = post_json("/v1/limits", &request).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let result = &answer.body["results"][0];
    // 60 t, W = 588.6 kN, alternative method (CS = MSL/1.35), μ = 0.3, Hs 9 m:
    // k_Lv = 0.81, B/GM 13.3 → 1.00, f_R = 1 − 4²/240 = 0.9333 → 0.93.
    // Rule of thumb, per side: the present lashings give 2 × 100 kN (wire rope 0.8·125; the
    // port ones at α = 12.6°), each chain 0.5·160 = 80 kN: 200 + 80·n ≥ 588.6 ⇒ n ≥ 4.86: 5
    // chains per side (4 give 520 < 588.6).
    // The other balances pass with the present devices alone, so with 5 chains too:
    // F_y = 60·6.5·0.81·0.93 + wind 8 + sloshing 8 = 309.79 kN. slide_port: μ·W = 176.58 plus
    // the starboard wires 2·74.074·(0.15 + cos 30°·cos 26.57° = 0.924563) = 136.97 ⇒ 313.55;
    // slide_starboard: 176.58 plus the port lashings 2·74.074·(0.3·0.5 + 2)/√5.25 = 139.01 ⇒
    // 315.59; tip: F_y·a = 309.79·0.75 = 232.34 ≤ b·W = 1·588.6 kN·m.
    // F_x = 60·2.9·0.81·0.93 + 4 + 4 = 139.07 kN; F_z = 60·7.6·0.81·0.93 = 343.51 kN:
    // friction 0.3·(588.6 − 343.51) = 73.53 kN; slide_forward, the aft-pulling port lashing
    // 74.074·(0.3·0.5 + 1)/√5.25 = 37.18 and wire 74.074·(0.15 + cos 30°·sin 26.57° =
    // 0.537365) = 39.80 ⇒ 150.51 ≥ 139.07 (slide_aft the same by symmetry).
    assert_eq!(result["devices_per_side"], 5);
    assert_eq!(
        result["fails_in_calm_water"], true,
        "without the chains the rule of thumb fails"
    );
    assert_eq!(result["governing_check"], "rule_of_thumb_port");
    // Fitted as explicit devices: 5 chains per side pass every balance; 4 fail exactly the rule
    // of thumb, on both sides.
    assert_eq!(failing_with_chains(&request, 5).await, Vec::<String>::new());
    assert_eq!(
        failing_with_chains(&request, 4).await,
        ["rule_of_thumb_port", "rule_of_thumb_starboard"]
    );
}

#[tokio::test]
async fn an_arrangement_that_holds_in_any_sea_has_no_wave_height_limit() {
    // The 20 t transformer of the css example, without a wave reduction (f_R = 1): the
    // cross-check below shows through /v1/analyses that no balance fails, so no limit applies.
    let mut request = example("limits.json");
    for part in request["cargo"][0]["geometry"]["parts"]
        .as_array_mut()
        .unwrap()
    {
        part["mass_t"] = json!(10.0);
    }
    let answer = post_json("/v1/limits", &request).await;
    let result = &answer.body["results"][0];
    assert_eq!(result["passes_in_any_sea"], true);
    assert_eq!(result["max_significant_wave_height_m"], Value::Null);
    assert_eq!(result["devices_per_side"], 0);
    let mut assessment = request["assessment"].clone();
    assessment["type"] = json!("css_annex13");
    assessment["significant_wave_height_m"] = Value::Null;
    let analysis =
        json!({"ship": request["ship"], "cargo": request["cargo"], "load_cases": [assessment]});
    let answer = post_json("/v1/analyses", &analysis).await;
    let checks = answer.body["results"][0]["css_annex13"]["checks"]
        .as_object()
        .unwrap();
    assert!(
        checks.values().all(|check| check["fails"] == false),
        "{checks:?}"
    );
}

#[tokio::test]
async fn limits_errors_point_into_the_request() {
    let mut request = example("limits.json");
    request["assessment"]["vertical_factor"] = json!(2.0);
    request["added_device"]
        .as_object_mut()
        .unwrap()
        .remove("angles");
    request["added_device"]["cargo_point_m"] = json!({"x": 0, "y": 0, "z": 1});
    request["added_device"]["deck_point_m"] = json!({"x": 0, "y": 1, "z": 0});
    let case = Case {
        name: "vertical factor 2 and an added device by its points",
        body: request,
        pointers: &["/added_device/angles", "/assessment/vertical_factor"],
    };
    assert_all_rejected("/v1/limits", &[case]).await;
}

#[tokio::test]
async fn the_assessment_is_a_css_case_so_no_spectral_kind_is_read() {
    // docs/spectral-method.md §12.3: `/v1/limits` refuses the spectral kinds. Its assessment
    // is a css_annex13 case without `type`, so a kind named there is a field it does not have.
    let mut request = example("limits.json");
    request["assessment"]["type"] = json!("sea_state");
    let case = Case {
        name: "an assessment typed as a sea state",
        body: request,
        pointers: &["/assessment/type"],
    };
    assert_all_rejected("/v1/limits", &[case]).await;
}
