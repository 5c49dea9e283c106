//! Property test of the contract: generated valid requests never give a 5xx, and every 200
//! answer of `POST /v1/analyses` validates against the OpenAPI document's response schema.

use axum::body::Body;
use axum::http::{Request, header};
use http_body_util::BodyExt;
use proptest::prelude::*;
use seafast::api::{ApiConfig, openapi, router};
use serde_json::{Value, json};
use tower::ServiceExt;

fn arb_box() -> impl Strategy<Value = Value> {
    (
        1.0..500.0f64,
        (-150.0..150.0f64, -25.0..25.0f64, 0.0..40.0f64),
        (0.5..50.0f64, 0.5..20.0f64, 0.5..10.0f64),
    )
        .prop_map(|(mass, (x, y, z), (length, breadth, height))| {
            json!({"type": "box", "mass_t": mass, "center_m": {"x": x, "y": y, "z": z},
                   "length_m": length, "breadth_m": breadth, "height_m": height})
        })
}

fn arb_load_case() -> impl Strategy<Value = Value> {
    prop_oneof![
        (-40.0..40.0f64, -10.0..10.0f64, prop::array::uniform3(-5.0..5.0f64), prop::array::uniform3(-0.2..0.2f64))
            .prop_map(|(roll, pitch, linear, angular)| json!({
                "type": "instant", "roll_deg": roll, "pitch_deg": pitch,
                "acceleration": {"surge_m_s2": linear[0], "sway_m_s2": linear[1], "heave_m_s2": linear[2],
                                 "roll_rad_s2": angular[0], "pitch_rad_s2": angular[1], "yaw_rad_s2": angular[2]}})),
        prop::array::uniform4(-1.0..1.0f64).prop_map(|[a, b, c, d]| json!({
            "type": "motion_case",
            "factors": {"x": {"surge": a, "pitch": -1.0, "gravity": b}, "y": {"roll": c, "gravity": d},
                        "z": {"heave": a, "roll": c, "pitch": -1.0}}})),
    ]
}

fn arb_request() -> impl Strategy<Value = Value> {
    (
        prop::collection::vec((arb_box(), 0.0..1.2f64, prop::option::of((1u32..5, 1u32..4, 1u32..3))), 1..4),
        prop::collection::vec(arb_load_case(), 1..4),
        prop::bool::ANY,
    )
        .prop_map(|(cargo, cases, mass_points)| {
            let with_grid = mass_points && cargo.iter().all(|(_, _, grid)| grid.is_some());
            let cargo: Vec<Value> = cargo
                .into_iter()
                .enumerate()
                .map(|(index, (geometry, mu, grid))| {
                    let mut item = json!({"id": format!("c{index}"), "friction_coefficient": mu, "geometry": geometry});
                    if let Some((nx, ny, nz)) = grid {
                        item["grid"] = json!({"nx": nx, "ny": ny, "nz": nz});
                    }
                    item
                })
                .collect();
            let load_cases: Vec<Value> = cases
                .into_iter()
                .enumerate()
                .map(|(index, mut case)| {
                    case["id"] = json!(format!("case-{index}"));
                    case
                })
                .collect();
            json!({
                "ship": {"motion_statistics": {
                    "amplitudes": {"roll_deg": 27.5, "pitch_deg": 6.9},
                    "accelerations": {"surge_m_s2": 0.59, "sway_m_s2": 1.65, "heave_m_s2": 3.33,
                                      "roll_rad_s2": 0.05, "pitch_rad_s2": 0.03, "yaw_rad_s2": 0.01}}},
                "cargo": cargo,
                "load_cases": load_cases,
                "options": {"include_mass_points": with_grid}
            })
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn valid_requests_give_answers_that_match_the_schema(request in arb_request()) {
        let document = openapi::document();
        let schema = json!({
            "$ref": "#/components/schemas/AnalysisResponse",
            "components": document["components"],
        });
        let validator = jsonschema::validator_for(&schema).expect("the document's schemas compile");
        let runtime = tokio::runtime::Builder::new_current_thread().enable_all().build().unwrap();
        let (status, body) = runtime.block_on(async {
            let response = router(&ApiConfig::default())
                .oneshot(
                    Request::post("/v1/analyses")
                        .header(header::CONTENT_TYPE, "application/json")
                        .body(Body::from(serde_json::to_vec(&request).unwrap()))
                        .unwrap(),
                )
                .await
                .unwrap();
            let status = response.status();
            let bytes = response.into_body().collect().await.unwrap().to_bytes();
            (status, serde_json::from_slice::<Value>(&bytes).unwrap())
        });
        prop_assert!(!status.is_server_error(), "{status}: {body}");
        prop_assert_eq!(status.as_u16(), 200, "{}", body);
        // The check can fail: the same answer with a result's mass as text is rejected.
        let mut broken = body.clone();
        broken["results"][0]["mass_t"] = json!("heavy");
        prop_assert!(!validator.is_valid(&broken));
        let problems: Vec<String> = validator.iter_errors(&body).map(|error| format!("{error} at {}", error.instance_path)).collect();
        prop_assert!(problems.is_empty(), "{:?}", &problems[..problems.len().min(5)]);
    }
}
