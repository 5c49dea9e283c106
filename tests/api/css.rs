//! The CSS Annex 13 load case and securing checks through the API.

use axum::http::StatusCode;
use serde_json::{Value, json};

use crate::helpers::{Case, assert_all_rejected, close, css_box, example, post_json};

fn css_example() -> Value {
    example("css-annex13.json")
}

#[tokio::test]
async fn css_result_prints_the_codes_numbers_line_by_line() {
    let answer = post_json("/v1/analyses", &css_example()).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    // One result per cargo per CSS case, then the instant: 3 results.
    let results = answer.body["results"].as_array().unwrap();
    assert_eq!(results.len(), 3);
    let css = &results[0];
    assert_eq!(css["label"], "css");
    assert_eq!(css["extreme"], Value::Null);
    assert!(
        css.get("force_kn").is_none(),
        "CSS results carry no direct loads"
    );
    let block = &css["css_annex13"];
    // CoG x = 107.2 m from the aft perpendicular, L = 134 m: x/L = 0.8 (deck low: basic
    // a_y 6.5, a_x 2.9, a_z 7.6). Table 3 at 134 m, 14.5 kn: 0.81 (TDC Code). B/GM = 20/1.5
    // = 13.3 ≥ 13: 1.00. Hs 5.5 m: f_R = 1 − 7.5²/240 = 0.765625 → 0.77.
    close(&block["position_fraction"], 0.8, 1e-12);
    close(&block["basic_accelerations_m_s2"]["y"], 6.5, 1e-12);
    close(&block["factors"]["length_speed"], 0.81, 1e-12);
    close(&block["factors"]["b_over_gm"], 1.0, 1e-12);
    close(&block["factors"]["weather"], 0.77, 1e-12);
    // a_y = 6.5·0.81·1.00·0.77 = 4.054 m/s²; F_y = 20·4.054 + wind (L·H = 4·2) + sloshing
    // (4·min(2, 2)) = 81.081 + 8 + 8 = 97.081 kN.
    close(&block["accelerations_m_s2"]["y"], 4.054_05, 1e-5);
    close(&block["external_forces_kn"]["y"], 97.081, 1e-3);
    // Slide to port, held by the two starboard wires: MSL = 0.8·125 = 100 kN, CS = 66.667 kN,
    // f = 0.3·sin 30° + cos 30° = 1.016025 ⇒ 2·67.735 = 135.470 kN, plus μ·m·g = 58.86 kN.
    let slide = &block["checks"]["slide_port"];
    close(&slide["breakdown"]["friction"], 58.86, 1e-9);
    let devices = slide["breakdown"]["devices"].as_array().unwrap();
    let ids: Vec<&str> = devices
        .iter()
        .map(|device| device["id"].as_str().unwrap())
        .collect();
    assert_eq!(ids, ["stbd-fwd", "stbd-aft"]);
    close(&devices[0]["cs_kn"], 66.6667, 1e-4);
    close(&devices[0]["efficiency"], 1.016_025, 1e-6);
    close(
        &slide["capacity"],
        58.86 + 2.0 * 66.666_667 * 1.016_025,
        1e-3,
    );
    assert_eq!(slide["unit"], "kN");
    assert_eq!(block["checks"]["tip_port"]["unit"], "kN·m");
}

#[tokio::test]
async fn direct_results_carry_a_securing_block_and_the_summary_compares_methods() {
    let answer = post_json("/v1/analyses", &css_example()).await;
    let heel = &answer.body["results"][2];
    assert_eq!(heel["label"], "heel-25");
    let securing = &heel["securing"];
    close(&securing["safety_factor"], 1.5, 0.0);
    // Heel 25° to starboard: F_y = −196.2·sin 25° = −82.918 kN, so slide_starboard's demand
    // is +82.918 and slide_port's is −82.918.
    close(
        &securing["checks"]["slide_starboard"]["demand"],
        82.918,
        1e-3,
    );
    close(&securing["checks"]["slide_port"]["demand"], -82.918, 1e-3);
    // The CSS side governs by the alternative case (no wave reduction, f_R = 1):
    // F_y = 20·6.5·0.81 + 16 = 121.3 kN against 58.86 + 2·(100/1.35)·(0.3·sin 30° +
    // cos 30°·cos 26.57°) = 58.86 + 2·74.074·0.924597 = 195.835 kN: 0.6194. The balance of
    // forces case gives 97.081 / (58.86 + 2·66.667·1.016025) = 0.4996.
    let summary = &answer.body["summary"][0]["securing"]["slide_port"];
    assert_eq!(summary["css"]["label"], "css-alternative");
    close(&summary["css"]["utilization"], 0.6194, 1e-4);
    assert_eq!(summary["direct"]["label"], "heel-25");
}

#[tokio::test]
async fn a_level_device_by_its_points_is_accepted_with_table_6_at_zero_degrees() {
    // port-fwd from (108.5, 1, 10.5) to a bulkhead point level with it, (109.5, 3, 10.5):
    // d = (1, 2, 0), α = 0, β = atan(1/2) = 26.57° ≤ 45°: by the balance of forces it holds
    // the starboard slide with f = μ·sin 0 + cos 0 = 1 and CS = 100/1.5 = 66.667 kN.
    let mut request = css_example();
    request["cargo"][0]["securing"]["devices"][0]["deck_point_m"]["z"] = json!(10.5);
    let answer = post_json("/v1/analyses", &request).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let slide = &answer.body["results"][0]["css_annex13"]["checks"]["slide_starboard"];
    let level = &slide["breakdown"]["devices"][0];
    assert_eq!(level["id"], "port-fwd");
    close(&level["efficiency"], 1.0, 1e-12);
    close(&level["contribution"], 66.6667, 1e-4);
}

#[tokio::test]
async fn css_cases_need_their_particulars_with_pointers() {
    let mut request = css_example();
    let ship = request["ship"].as_object_mut().unwrap();
    for name in [
        "gm_m",
        "length_pp_m",
        "speed_knots",
        "aft_perpendicular_x_m",
        "breadth_m",
    ] {
        ship.remove(name);
    }
    request["cargo"][0]
        .as_object_mut()
        .unwrap()
        .remove("stowage_level");
    let case = Case {
        name: "no particulars, no stowage level",
        body: request,
        pointers: &[
            "/cargo/0/stowage_level",
            "/ship/aft_perpendicular_x_m",
            "/ship/breadth_m",
            "/ship/gm_m",
            "/ship/length_pp_m",
            "/ship/speed_knots",
        ],
    };
    assert_all_rejected("/v1/analyses", &[case]).await;
}

#[tokio::test]
async fn positions_between_the_tables_ends_and_the_ships_ends_are_flagged_not_rejected() {
    // L = 134 m, aft perpendicular at 0: x/L = x/134. 127.3 m → 0.95 and 140.03 m → 1.045
    // (within 1.05) use the 0.9 column; −6.03 m → −0.045 (within −0.05) uses the 0.1 column.
    // On deck low, a_y,basic is 6.7 at 0.9L and 6.5 at 0.1L. 67 m → 0.5 is inside the table and
    // not flagged (a_y,basic 6.1 at 0.5L).
    for (x, fraction, basic_y, outside) in [
        (127.3, 0.95, 6.7, true),
        (140.03, 1.045, 6.7, true),
        (-6.03, -0.045, 6.5, true),
        (67.0, 0.5, 6.1, false),
    ] {
        let answer = post_json("/v1/analyses", &css_box(x)).await;
        assert_eq!(answer.status, StatusCode::OK, "x = {x}: {}", answer.body);
        let block = &answer.body["results"][0]["css_annex13"];
        close(&block["position_fraction"], fraction, 1e-12);
        assert_eq!(block["outside_table"], outside, "x = {x}");
        close(&block["basic_accelerations_m_s2"]["y"], basic_y, 1e-12);
    }
    // Just past the bounds, 1.055 and −0.055, the answer is a 422 at the box's x.
    for x in [141.37, -7.37] {
        let answer = post_json("/v1/analyses", &css_box(x)).await;
        assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY, "x = {x}");
        assert_eq!(answer.pointers(), ["/cargo/0/geometry/center_m/x"]);
        let message = answer.body["errors"][0]["message"].as_str().unwrap();
        assert!(message.contains("beyond the ship"), "{message}");
    }
}

/// A change to a valid request.
type Edit = Box<dyn Fn(&mut Value)>;

#[tokio::test]
async fn out_of_table_particulars_and_bad_devices_are_422_at_their_fields() {
    let cases: Vec<(&str, Edit, &[&str])> = vec![
        // B/GM = 20/3 = 6.67 < 7, the lower limit of Table 4.
        (
            "B/GM below the table",
            Box::new(|r| r["ship"]["gm_m"] = json!(3.0)),
            &["/ship/gm_m"],
        ),
        (
            "ship longer than 300 m",
            Box::new(|r| r["ship"]["length_pp_m"] = json!(301.0)),
            &["/ship/length_pp_m"],
        ),
        (
            "ship shorter than 50 m",
            Box::new(|r| r["ship"]["length_pp_m"] = json!(49.0)),
            &["/ship/length_pp_m"],
        ),
        (
            "zero-length device",
            Box::new(|r| {
                r["cargo"][0]["securing"]["devices"][0]["deck_point_m"] =
                    r["cargo"][0]["securing"]["devices"][0]["cargo_point_m"].clone()
            }),
            &["/cargo/0/securing/devices/0/deck_point_m"],
        ),
        (
            "deck point above the cargo point",
            Box::new(|r| {
                r["cargo"][0]["securing"]["devices"][1]["deck_point_m"]["z"] = json!(12.0)
            }),
            &["/cargo/0/securing/devices/1/deck_point_m"],
        ),
        (
            "both msl and breaking strength",
            Box::new(|r| r["cargo"][0]["securing"]["devices"][2]["msl_kn"] = json!(90.0)),
            &["/cargo/0/securing/devices/2/msl_kn"],
        ),
        (
            "horizontal angle of 95°",
            Box::new(|r| {
                r["cargo"][0]["securing"]["devices"][3]["angles"]["horizontal_deg"] = json!(95.0)
            }),
            &["/cargo/0/securing/devices/3/angles/horizontal_deg"],
        ),
        (
            "duplicate device ids",
            Box::new(|r| r["cargo"][0]["securing"]["devices"][1]["id"] = json!("port-fwd")),
            &["/cargo/0/securing/devices/1/id"],
        ),
        (
            "vertical factor above 1",
            Box::new(|r| r["load_cases"][0]["vertical_factor"] = json!(1.2)),
            &["/load_cases/0/vertical_factor"],
        ),
        (
            "safety factor below 1",
            Box::new(|r| r["options"]["safety_factor"] = json!(0.9)),
            &["/options/safety_factor"],
        ),
        (
            "short voyage with the balance of forces",
            Box::new(|r| r["load_cases"][0]["short_voyage"] = json!(true)),
            &["/load_cases/0/short_voyage"],
        ),
        (
            // 201 devices: one more than the cap per cargo item.
            "too many devices",
            Box::new(|r| {
                let device = r["cargo"][0]["securing"]["devices"][0].clone();
                r["cargo"][0]["securing"]["devices"] = (0..201)
                    .map(|index| {
                        let mut copy = device.clone();
                        copy["id"] = json!(format!("d{index}"));
                        copy
                    })
                    .collect();
            }),
            &["/cargo/0/securing/devices"],
        ),
        (
            // A points geometry has no extent: on deck its wind areas must be given.
            "points on deck without exposed areas",
            Box::new(|r| {
                r["cargo"][0]["geometry"] = json!({"type": "points", "points": [
                    {"mass_t": 20.0, "position_m": {"x": 107.2, "y": 0.0, "z": 11.0}}]});
                r["cargo"][0]["footprint"] = json!({"center_m": {"x": 107.2, "y": 0.0, "z": 10.0},
                                                     "length_m": 4.0, "breadth_m": 2.0});
            }),
            &["/cargo/0/exposed_areas_m2"],
        ),
        (
            "unknown device kind",
            Box::new(|r| r["cargo"][0]["securing"]["devices"][2]["kind"] = json!("rope")),
            &["/cargo/0/securing/devices/2/kind"],
        ),
    ];
    let cases: Vec<Case> = cases
        .into_iter()
        .map(|(name, edit, pointers)| {
            let mut body = css_example();
            edit(&mut body);
            Case {
                name,
                body,
                pointers,
            }
        })
        .collect();
    assert_all_rejected("/v1/analyses", &cases).await;
}

#[tokio::test]
async fn a_cargo_on_two_skids_is_held_by_its_full_breadth_in_the_css_tipping_check() {
    // The CSS Annex 13 tipping balance weighs the weight's lever from the footprint edge:
    // two 5 t skids 10 × 0.5 × 0.5 m at y = ±2 under a 190 t box 10 × 4.5 × 4 m stand on
    // a 10 × 4.5 m footprint, so the lever is 2.25 m and the capacity with no devices is
    // 200·9.81·2.25 = 4414.5 kN·m about either side edge (the first skid alone gave
    // −1962·1.75 = −3433.5 kN·m to starboard).
    let mut body = css_box(67.0);
    let part = |mass: f64, y: f64, z: f64, breadth: f64, height: f64| {
        json!({"mass_t": mass, "center_m": {"x": 67.0, "y": y, "z": z},
               "length_m": 10.0, "breadth_m": breadth, "height_m": height})
    };
    body["cargo"][0]["geometry"] = json!({"type": "composite", "parts": [
        part(5.0, 2.0, 10.25, 0.5, 0.5),
        part(5.0, -2.0, 10.25, 0.5, 0.5),
        part(190.0, 0.0, 12.5, 4.5, 4.0),
    ]});
    let answer = post_json("/v1/analyses", &body).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let checks = &answer.body["results"][0]["css_annex13"]["checks"];
    for edge in ["tip_port", "tip_starboard"] {
        close(&checks[edge]["capacity"], 4414.5, 1e-9);
    }
}
