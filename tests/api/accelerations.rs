//! `POST /v1/accelerations`.

use axum::http::StatusCode;
use serde_json::Value;

use crate::helpers::{close, example, post_json};

#[tokio::test]
async fn specific_force_and_gravity_part_at_points() {
    let answer = post_json("/v1/accelerations", &example("accelerations.json")).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let results = answer.body["results"].as_array().unwrap();
    // 2 points × (motion case × 2 extremes + 1 instant) = 6.
    assert_eq!(results.len(), 6);
    let bow = &results[0];
    assert_eq!(
        (bow["point_id"].as_str(), bow["label"].as_str()),
        (Some("bow-starboard-deck"), Some("beam-sea-roll_1"))
    );
    // At (128, −19.5, 35.5), factors y: roll 1, gravity 1; z: heave 0.3, roll 1; Φ = 27.502°:
    // f_y = −1·0.05·35.5 + 9.81·sin Φ = −1.775 + 4.530058 = 2.755058
    // f_z = 0.3·3.33 + 1·0.05·(−19.5) − 9.81·cos Φ = 0.999 − 0.975 − 8.701418 = −8.677418
    close(&bow["specific_force_m_s2"]["y"], 2.755058, 1e-6);
    close(&bow["specific_force_m_s2"]["z"], -8.677418, 1e-6);
    close(&bow["gravity_m_s2"]["y"], 4.530058, 1e-6);
    // Heel 20° (instant, no motion): f = g_ship = (0, −9.81·sin 20°, −9.81·cos 20°).
    let heel = &results[2];
    assert_eq!(heel["label"], "heel-20");
    assert_eq!(heel["extreme"], Value::Null);
    close(&heel["specific_force_m_s2"]["y"], -3.355218, 1e-6);
    close(&heel["specific_force_m_s2"]["z"], -9.218385, 1e-6);
    close(&heel["gravity_m_s2"]["z"], -9.218385, 1e-6);
}
