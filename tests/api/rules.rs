//! Rule motion generators through the API: Noble Denton 0030/ND and DNV-RU-SHIP Pt.3 Ch.4.

use axum::http::StatusCode;
use serde_json::{Value, json};

use crate::helpers::{Case, assert_all_rejected, close, example, get, post_json};

fn dnv_ship() -> Value {
    example("dnv-rules.json")["ship"].clone()
}

#[tokio::test]
async fn dnv_test_vector_through_the_api() {
    // DNV test vector [C] (docs/rule-motions.md §4): at (113.6, 0, 0) HSA-1 gives
    // a = (0.1338, 0, 4.6747), so f = (−0.1338, 0, −14.4847) m/s² (f_x by hand −0.1338249; the
    // vector is printed to 4 decimals).
    let request = json!({
        "ship": dnv_ship(),
        "points": [{"id": "p", "position_m": {"x": 113.6, "y": 0.0, "z": 0.0}}],
        "load_cases": [{"id": "dnv", "type": "dnv_rules", "cases": ["HSA-1"]}]
    });
    let answer = post_json("/v1/accelerations", &request).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let result = &answer.body["results"][0];
    assert_eq!(result["label"], "dnv:HSA-1");
    assert_eq!(result["extreme"], Value::Null);
    close(&result["specific_force_m_s2"]["x"], -0.1338249, 1e-6);
    close(&result["specific_force_m_s2"]["y"], 0.0, 1e-12);
    close(&result["specific_force_m_s2"]["z"], -14.4847, 14.4847e-4);
}

#[tokio::test]
async fn noble_denton_test_vector_through_the_api() {
    // Noble Denton test vector [S] (docs/rule-motions.md §4), small cargo barge, at the rotation centre, f/g:
    // pitch+ heave+ (0.3106, 0, −1.1591); roll+ heave− (0, −0.3381, −0.7250).
    let request = json!({
        "ship": {},
        "points": [{"id": "centre", "position_m": {"x": 10.0, "y": 0.0, "z": 3.0}}],
        "load_cases": [{"id": "nd", "type": "noble_denton", "vessel_class": "small_cargo_barge",
                        "rotation_center_m": {"x": 10.0, "y": 0.0, "z": 3.0}}]
    });
    let answer = post_json("/v1/accelerations", &request).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let results = answer.body["results"].as_array().unwrap();
    let labels: Vec<&str> = results
        .iter()
        .map(|result| result["label"].as_str().unwrap())
        .collect();
    assert_eq!(
        labels,
        [
            "nd:roll+heave+",
            "nd:roll+heave-",
            "nd:roll-heave+",
            "nd:roll-heave-",
            "nd:pitch+heave+",
            "nd:pitch+heave-",
            "nd:pitch-heave+",
            "nd:pitch-heave-"
        ]
    );
    let g = 9.81;
    let pitch = &results[4]["specific_force_m_s2"];
    close(&pitch["x"], 0.3106 * g, 5e-5 * g);
    close(&pitch["z"], -1.1591 * g, 5e-5 * g);
    let roll = &results[1]["specific_force_m_s2"];
    close(&roll["y"], -0.3381 * g, 5e-5 * g);
    close(&roll["z"], -0.7250 * g, 5e-5 * g);
}

#[tokio::test]
async fn dnv_parameters_echo_the_speed_and_length_factors_and_the_ship_values_used() {
    // The test vector ship (L 170.4 ≥ 150 m) with service restriction R2 (f_r = 0.8) and
    // f_ps = 0.5: f_p = 0.5·0.8 = 0.4; v = 5 kn, c = 1, s_h = s_p = 1 (L ≥ 150);
    // f_T = 8.7/8.7 = 1; k_r as given, 10.57 m; GM not given: 0.07·30.2 = 2.114 m, above the
    // floor 0.05·30.2 = 1.51 m.
    let mut request = example("dnv-rules.json");
    request["load_cases"][0]["service_restriction"] = json!("R2");
    request["load_cases"][0]["scenario_factor"] = json!(0.5);
    let answer = post_json("/v1/analyses", &request).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let parameters = &answer.body["load_cases"][0]["parameters"];
    for (name, expected) in [
        ("probability_factor", 0.4),
        ("speed_knots", 5.0),
        ("c", 1.0),
        ("heave_speed_factor", 1.0),
        ("pitch_speed_factor", 1.0),
        ("draught_factor", 1.0),
        ("roll_radius_of_gyration_m", 10.57),
        ("gm_m", 2.114),
    ] {
        close(&parameters[name], expected, 1e-12);
    }
}

#[tokio::test]
async fn every_field_is_described_and_evaluates_to_the_results() {
    let answer = post_json("/v1/analyses", &example("dnv-rules.json")).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let described = answer.body["load_cases"].as_array().unwrap();
    assert_eq!(described.len(), 4);
    let first = &described[0];
    assert_eq!(first["source"]["standard"], "DNV-RU-SHIP Pt.3 Ch.4");
    // The DNV test vector's a0 (docs/rule-motions.md §4): 0.431603.
    close(&first["parameters"]["a0"], 0.431603, 0.431603e-4);
    // f(G) = f0 + J·(G − R) from the description equals the result's specific force at the CoG.
    let field = &first["field"];
    let component = |value: &Value, axis: &str| value[axis].as_f64().unwrap();
    let cog = [113.6, 0.0, 32.0];
    let reference = ["x", "y", "z"].map(|axis| component(&field["reference_m"], axis));
    for (row, axis) in ["x", "y", "z"].iter().enumerate() {
        let gradient = field["gradient_per_s2"][row].as_array().unwrap();
        let expected = component(&field["f0_m_s2"], axis)
            + (0..3)
                .map(|column| {
                    gradient[column].as_f64().unwrap() * (cog[column] - reference[column])
                })
                .sum::<f64>();
        close(
            &answer.body["results"][0]["specific_force_at_cog_m_s2"][*axis],
            expected,
            1e-9,
        );
    }
    // Instants are described too.
    let mut request = example("dnv-rules.json");
    request["load_cases"]
        .as_array_mut()
        .unwrap()
        .push(json!({"id": "still", "type": "instant"}));
    let answer = post_json("/v1/analyses", &request).await;
    assert_eq!(
        answer.body["load_cases"][4]["source"]["standard"],
        "instant"
    );
}

#[tokio::test]
async fn rule_sets_list_both_generators() {
    let answer = get("/v1/rule-sets").await;
    assert_eq!(answer.status, StatusCode::OK);
    let sets = answer.body["rule_sets"].as_array().unwrap();
    assert_eq!(sets[0]["type"], "noble_denton");
    assert_eq!(sets[0]["cases"].as_array().unwrap().len(), 8);
    assert_eq!(sets[1]["type"], "dnv_rules");
    assert_eq!(sets[1]["cases"].as_array().unwrap().len(), 22);
    assert!(sets[1]["provenance"].as_str().unwrap().contains("[I]"));
}

#[tokio::test]
async fn bad_particulars_and_names_are_422_at_their_fields() {
    let dnv_case = json!({"id": "dnv", "type": "dnv_rules"});
    let with = |ship: Value, case: Value| {
        json!({
            "ship": ship,
            "points": [{"id": "p", "position_m": {"x": 0.0, "y": 0.0, "z": 0.0}}],
            "load_cases": [case]
        })
    };
    let mut ship = dnv_ship();
    ship["block_coefficient"] = json!(1.1);
    ship["gm_m"] = json!(-1.0);
    let mut missing = dnv_ship();
    for name in ["depth_m", "aft_perpendicular_x_m"] {
        missing.as_object_mut().unwrap().remove(name);
    }
    let cases = [
        // C_B outside 0.3–1.0; GM ≤ 0.
        Case {
            name: "C_B and GM",
            body: with(ship, dnv_case.clone()),
            pointers: &["/ship/block_coefficient", "/ship/gm_m"],
        },
        Case {
            name: "missing particulars",
            body: with(missing, dnv_case.clone()),
            pointers: &["/ship/aft_perpendicular_x_m", "/ship/depth_m"],
        },
        Case {
            name: "unknown case name",
            body: with(
                dnv_ship(),
                json!({"id": "dnv", "type": "dnv_rules", "cases": ["HSA-1", "HSX-1"]}),
            ),
            pointers: &["/load_cases/0/cases/1"],
        },
        Case {
            name: "unknown vessel class",
            body: with(
                json!({}),
                json!({"id": "nd", "type": "noble_denton", "vessel_class": "dinghy"}),
            ),
            pointers: &["/load_cases/0/vessel_class"],
        },
        Case {
            name: "roll period of 0 s",
            body: with(
                json!({}),
                json!({"id": "nd", "type": "noble_denton", "vessel_class": "small_vessel", "roll_period_s": 0.0}),
            ),
            pointers: &["/load_cases/0/roll_period_s"],
        },
        Case {
            name: "scenario factor 0",
            body: with(
                dnv_ship(),
                json!({"id": "dnv", "type": "dnv_rules", "scenario_factor": 0.0}),
            ),
            pointers: &["/load_cases/0/scenario_factor"],
        },
    ];
    assert_all_rejected("/v1/accelerations", &cases).await;
}
