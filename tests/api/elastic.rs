//! Elastic securing through the API (docs/elastic-securing.md): the request fields, the
//! `elastic` blocks of the answer, and the refusals. The solver itself is pinned by the
//! engine's test vectors; these check that the service carries them through in wire units.

use axum::http::StatusCode;
use serde_json::{Value, json};

use crate::helpers::*;

/// Box B of §9.1 (100 t, 4 × 3 × 4 m centred at (0, 0, 2)) on the four supports C
/// (k_n 1 000, k_t 100 kN/mm) at friction `mu`, with `devices`, in one instant of sway
/// `sway_m_s2`: F = (0, −100·sway, −981) kN, M = 0.
fn box_b(mu: f64, devices: Value, sway_m_s2: f64) -> Value {
    let support = |id: &str, x: f64, y: f64| {
        json!({"id": id, "point_m": {"x": x, "y": y, "z": 0.0},
               "normal_stiffness_kn_per_mm": 1000.0, "tangential_stiffness_kn_per_mm": 100.0})
    };
    json!({
        "ship": {},
        "cargo": [{
            "id": "box-b",
            "friction_coefficient": mu,
            "geometry": {"type": "box", "mass_t": 100.0, "center_m": {"x": 0.0, "y": 0.0, "z": 2.0},
                         "length_m": 4.0, "breadth_m": 3.0, "height_m": 4.0},
            "securing": {"model": "elastic", "devices": devices,
                         "supports": [support("SFP", 2.0, 1.5), support("SFS", 2.0, -1.5),
                                      support("SAP", -2.0, 1.5), support("SAS", -2.0, -1.5)]}
        }],
        "load_cases": [{"id": "pull", "type": "instant",
                        "acceleration": {"sway_m_s2": sway_m_s2}}]
    })
}

/// TV4's chain (13 mm preset, MSL 100 kN) and web lashing (4 % at MSL 50 kN), both from
/// (0, −1.5, 2) to (0, −4.5, 2).
fn chain_and_web() -> Value {
    let line = json!({"cargo_point_m": {"x": 0.0, "y": -1.5, "z": 2.0},
                      "deck_point_m": {"x": 0.0, "y": -4.5, "z": 2.0}});
    let mut chain = json!({"id": "chain", "msl_kn": 100.0, "preset": "chain_13mm_grade_8"});
    let mut web = json!({"id": "web", "msl_kn": 50.0, "elongation_at_msl_percent": 4.0});
    for device in [&mut chain, &mut web] {
        device
            .as_object_mut()
            .unwrap()
            .extend(line.as_object().unwrap().clone());
    }
    json!([chain, web])
}

#[tokio::test]
async fn a_chain_beside_a_web_lashing_takes_92_percent_of_the_pull() {
    // TV4: F = (0, 100, −981) kN with μ = 0 (sway −1 m/s² on 100 t). The two devices share one
    // elongation u, so T_i = 100·k_i/Σk with k_chain = 14 468/3 000 = 4.822667 kN/mm and
    // k_web = 50/(0.04·3 000) = 0.416667 kN/mm: T_chain = 92.0473 kN, T_web = 7.9527 kN,
    // u = 100/5.239333 = 19.0864 mm. The chain is at 0.920473 of its MSL and
    // 0.920473·1.5 = 1.380710 of its CS: the summary says it carries more than the Annex 13
    // balance credits it with.
    let answer = post_json("/v1/analyses", &box_b(0.0, chain_and_web(), -1.0)).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let elastic = &answer.body["results"][0]["elastic"];
    assert_eq!(elastic["status"], "held");
    let solution = &elastic["solutions"][0];
    assert_eq!(solution["name"], "direct");
    let (chain, web) = (&solution["devices"][0], &solution["devices"][1]);
    close(&chain["tension_kn"], 92.0473, 1e-4);
    close(&web["tension_kn"], 7.9527, 1e-4);
    close(&chain["stiffness_kn_per_mm"], 4.822667, 1e-6);
    close(&chain["elongation_mm"], 19.0864, 1e-4);
    close(&chain["utilization_cs"], 1.380710, 1e-6);
    close(&chain["displacement_to_msl_mm"], 20.7354, 1e-4);
    let devices = &answer.body["summary"][0]["elastic"]["devices"];
    assert_eq!(devices[0]["exceeds_cs"], true);
    assert_eq!(devices[1]["exceeds_cs"], false);
}

#[tokio::test]
async fn a_rigid_item_has_no_elastic_block_and_refuses_elastic_fields() {
    // Without `model` nothing changes: no `elastic` key anywhere.
    let mut request = box_b(0.3, json!([]), 0.0);
    let securing = &mut request["cargo"][0]["securing"];
    securing.as_object_mut().unwrap().remove("model");
    securing.as_object_mut().unwrap().remove("supports");
    let answer = post_json("/v1/analyses", &request).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    assert!(answer.body["results"][0].get("elastic").is_none());
    assert!(answer.body["summary"][0].get("elastic").is_none());
    // An elastic-only field on a rigid item is refused at that field.
    request["cargo"][0]["securing"]["bed"] = json!({});
    let answer = post_json("/v1/analyses", &request).await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(answer.body["errors"][0]["pointer"], "/cargo/0/securing/bed");
    assert_eq!(
        answer.body["errors"][0]["message"],
        "is used only with securing.model \"elastic\""
    );
}

#[tokio::test]
async fn odd_but_valid_arrangements_get_a_status_not_an_error() {
    // A frictionless deck with no device under a sideways pull slides (TV10(a)); a lone
    // pretensioned lashing on a frictionless deck is not even held at rest; a cargo whose
    // ship drops at 1.2 g (heave −11.772 m/s²: F = (0, 0, +0.2W), TV10(d)) lifts off. Each is
    // a 200 with its status.
    let lone = json!([{"id": "lone", "msl_kn": 100.0, "stiffness_kn_per_mm": 5.0,
        "pretension_kn": 20.0, "cargo_point_m": {"x": 0.0, "y": -1.5, "z": 2.0},
        "deck_point_m": {"x": 0.0, "y": -4.5, "z": 0.0}}]);
    for (request, status) in [
        (box_b(0.0, json!([]), -0.5), "not_held"),
        (box_b(0.0, lone, 0.0), "not_held_at_rest"),
    ] {
        let answer = post_json("/v1/analyses", &request).await;
        assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
        assert_eq!(answer.body["results"][0]["elastic"]["status"], status);
    }
    let mut lifting = box_b(0.3, json!([]), 0.0);
    lifting["load_cases"][0]["acceleration"] = json!({"heave_m_s2": -11.772});
    let answer = post_json("/v1/analyses", &lifting).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let solution = &answer.body["results"][0]["elastic"]["solutions"][0];
    assert_eq!(solution["escape"]["mode"], "lift");
}

#[tokio::test]
async fn limits_refuse_an_elastic_item() {
    let mut request = example("limits.json");
    request["cargo"][0]["securing"]["model"] = json!("elastic");
    let answer = post_json("/v1/limits", &request).await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    let pointers = answer.pointers();
    assert!(
        pointers.contains(&"/cargo/0/securing/model".to_owned()),
        "{pointers:?}"
    );
}

#[test]
fn the_answer_is_the_same_at_any_thread_count() {
    // V9: 300 copies of TV4, past the 256 items from which an analysis spreads its items over
    // the cores, answered in a pool of one thread and in one of four: the same bytes.
    use seafast::api::validate::RequestCaps;
    use seafast::api::{Calculation, analyses};
    let mut request = box_b(0.0, chain_and_web(), -1.0);
    let item = request["cargo"][0].clone();
    request["cargo"] = copies(&item, 300);
    let body = serde_json::to_vec(&request).unwrap();
    let caps = RequestCaps::default();
    let answer = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                let analysed = analyses::run(&body, &Calculation::standalone(&caps)).unwrap();
                serde_json::to_vec(&analysed.response).unwrap()
            })
    };
    let one = answer(1);
    assert!(one.len() > 1_000_000, "{}", one.len());
    assert_eq!(one, answer(4));
}

#[tokio::test]
async fn mixed_stiffness_and_typical_values_are_flagged_in_the_arrangement() {
    // TV4's warnings: among the devices resisting a move to port (w_y ≤ −0.5), the chain is
    // 4.822667/0.416667 = 11.5744 times as stiff as the web lashing (more than 3); the chain's
    // stiffness is a preset, a typical value.
    let answer = post_json("/v1/analyses", &box_b(0.0, chain_and_web(), -1.0)).await;
    let warnings = answer.body["summary"][0]["elastic"]["arrangement"]["warnings"]
        .as_array()
        .unwrap()
        .clone();
    let mixed = warnings
        .iter()
        .find(|warning| warning["code"] == "mixed_stiffness")
        .expect("a mixed_stiffness warning");
    assert_eq!(mixed["direction"], "port");
    close(&mixed["value"], 11.5744, 1e-4);
    assert_eq!(mixed["ids"], json!(["chain", "web"]));
    let typical = warnings
        .iter()
        .find(|warning| warning["code"] == "typical_stiffness")
        .expect("a typical_stiffness warning");
    assert_eq!(typical["ids"], json!(["chain"]));
}

#[tokio::test]
async fn a_frictionless_deck_is_held_with_its_free_directions_named() {
    // TV10(f) over HTTP: box B on four supports with μ = 0, no devices, weight only
    // (F = (0, 0, −981) kN). The supports carry 981/4 = 245.25 kN each and nothing resists
    // x, y or a turn about z: held, with those three axes unrestrained and the solution's
    // warning saying so.
    let answer = post_json("/v1/analyses", &box_b(0.0, json!([]), 0.0)).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let solution = &answer.body["results"][0]["elastic"]["solutions"][0];
    assert_eq!(solution["status"], "held");
    for support in solution["supports"].as_array().unwrap() {
        close(&support["normal_force_kn"], 245.25, 1e-6);
    }
    assert_eq!(
        solution["diagnostics"]["unrestrained"],
        json!(["translation_x", "translation_y", "rotation_z"])
    );
    let codes: Vec<&Value> = solution["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|warning| &warning["code"])
        .collect();
    assert_eq!(codes, [&json!("unrestrained_direction")]);
}

#[tokio::test]
async fn a_pretension_above_half_the_msl_is_flagged() {
    // §6.5: T0 > 0.5·MSL. The chain of TV4 (MSL 100 kN) set up with 60 kN gives
    // value 60/100 = 0.6; friction μ = 0.3 holds its pull at rest (0.3·981 = 294.3 kN > 60 kN).
    let mut devices = chain_and_web();
    devices[0]["pretension_kn"] = json!(60.0);
    let answer = post_json("/v1/analyses", &box_b(0.3, devices, 0.0)).await;
    assert_eq!(answer.status, StatusCode::OK, "{}", answer.body);
    let warnings = &answer.body["summary"][0]["elastic"]["arrangement"]["warnings"];
    let high = warnings
        .as_array()
        .unwrap()
        .iter()
        .find(|warning| warning["code"] == "high_pretension")
        .expect("a high_pretension warning");
    assert_eq!(high["ids"], json!(["chain"]));
    close(&high["value"], 0.6, 1e-12);
    assert_eq!(
        answer.body["results"][0]["elastic"]["rest"]["status"],
        "held"
    );
}
