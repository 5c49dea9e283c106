//! `POST /v1/limits`: the inverse questions of a CSS Annex 13 assessment.

use axum::http::StatusCode;
use serde_json::{Value, json};

use crate::helpers::{Case, assert_all_rejected, example, post_json};

/// `count` copies per side of the example's added chain, as explicit devices: mirrored to
/// port and starboard and, since it pulls lengthwise, to forward and aft.
fn explicit_chains(count: usize) -> Vec<Value> {
    let mut chains = Vec::new();
    for index in 0..count {
        for transverse in ["port", "starboard"] {
            for longitudinal in ["forward", "aft"] {
                chains.push(json!({
                    "id": format!("chain-{index}-{transverse}-{longitudinal}"),
                    "breaking_strength_kn": 160.0, "kind": "chains",
                    "angles": {"vertical_deg": 35.0, "horizontal_deg": 20.0,
                               "pulls_toward": {"transverse": transverse, "longitudinal": longitudinal},
                               "tipping_lever_m": 1.2}}));
            }
        }
    }
    chains
}

#[tokio::test]
async fn devices_per_side_is_the_smallest_count_that_passes_every_balance() {
    let request = example("limits.json");
    let answer = post_json("/v1/limits", &request).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let result = &answer.body["results"][0];
    // 60 t: the rule of thumb asks m·g = 588.6 kN of MSL per side. The present lashings give
    // 2 × 100 kN per side (wire rope 0.8·125; the port ones at α = 12.6°), each chain
    // 0.5·160 = 80 kN, two per side per count (forward and aft): 200 + 160·n ≥ 588.6 ⇒ n ≥ 2.43.
    assert_eq!(result["devices_per_side"], 3);
    assert_eq!(
        result["fails_in_calm_water"], true,
        "without the chains the rule of thumb fails"
    );
    assert_eq!(result["governing_check"], "rule_of_thumb_port");
    // Cross-check through /v1/analyses: with 3 chains per side nothing fails, with 2 the rule
    // of thumb does.
    for (count, passes) in [(3, true), (2, false)] {
        let mut analysis = json!({
            "ship": request["ship"], "cargo": request["cargo"],
            "load_cases": [json!({"type": "css_annex13"}).as_object().unwrap().clone().into_iter()
                .chain(request["assessment"].as_object().unwrap().clone()).collect::<serde_json::Map<_, _>>()]
        });
        let devices = analysis["cargo"][0]["securing"]["devices"]
            .as_array_mut()
            .unwrap();
        devices.extend(explicit_chains(count));
        let answer = post_json("/v1/analyses", &analysis).await;
        assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
        let checks = answer.body["results"][0]["css_annex13"]["checks"]
            .as_object()
            .unwrap();
        let failing: Vec<&String> = checks
            .iter()
            .filter(|(_, check)| check["occurs"] == true)
            .map(|(name, _)| name)
            .collect();
        assert_eq!(failing.is_empty(), passes, "{count} per side: {failing:?}");
    }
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
        checks.values().all(|check| check["occurs"] == false),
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
