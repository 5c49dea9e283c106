//! The committed OpenAPI document is the generated one.

use axum::http::StatusCode;
use serde_json::{Value, json};

use crate::helpers;

#[test]
fn committed_openapi_document_is_up_to_date() {
    let path = format!("{}/openapi/openapi.json", env!("CARGO_MANIFEST_DIR"));
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    let generated = seafast::api::openapi::document_text();
    assert!(
        committed == generated,
        "openapi/openapi.json differs from the document the code generates; regenerate it with\n\
         \n    cargo run --quiet -- openapi > openapi/openapi.json\n"
    );
}

#[tokio::test]
async fn served_document_is_openapi_3_1_with_the_paper_example() {
    let answer = helpers::get("/openapi.json").await;
    assert_eq!(answer.status, StatusCode::OK);
    assert!(answer.body["openapi"].as_str().unwrap().starts_with("3.1"));
    let examples = &answer.body["paths"]["/v1/analyses"]["post"]["requestBody"]["content"]["application/json"]
        ["examples"];
    assert_eq!(examples["paper"]["value"]["ship"]["length_pp_m"], 386.0);
    assert_eq!(
        examples["secured_transformer"]["value"]["load_cases"][0]["type"],
        "css_annex13"
    );
}

#[test]
fn the_paper_case_is_the_default_example_and_each_answer_is_documented() {
    // Swagger UI preselects the first example of a media type.
    let document = seafast::api::openapi::shared();
    let operation = &document["paths"]["/v1/analyses"]["post"];
    let requests = operation["requestBody"]["content"]["application/json"]["examples"]
        .as_object()
        .unwrap();
    assert_eq!(requests.keys().next().unwrap(), "paper");
    // The answer to each example request is its response example: the paper case has
    // 9 positions × (2 motion cases × 2 extremes + still water) = 45 results.
    let answers = operation["responses"]["200"]["content"]["application/json"]["examples"]
        .as_object()
        .unwrap();
    assert_eq!(
        answers.keys().collect::<Vec<_>>(),
        requests.keys().collect::<Vec<_>>()
    );
    let paper = &answers["paper"]["value"];
    assert_eq!(paper["results"].as_array().unwrap().len(), 45);
    assert_eq!(paper["summary"].as_array().unwrap().len(), 9);
}

#[tokio::test]
async fn every_example_request_is_accepted() {
    for (path, name) in [
        ("/v1/analyses", "paper-21000teu.json"),
        ("/v1/analyses", "css-annex13.json"),
        ("/v1/analyses", "noble-denton.json"),
        ("/v1/analyses", "dnv-rules.json"),
        ("/v1/analyses", "elastic-securing.json"),
        ("/v1/limits", "limits.json"),
        ("/v1/accelerations", "accelerations.json"),
        ("/v1/accelerations", "spectral-accelerations.json"),
        ("/v1/motion-statistics", "motion-statistics.json"),
        ("/v1/motion-statistics", "motion-statistics-table.json"),
    ] {
        let answer = helpers::post_json(path, &helpers::example(name)).await;
        assert_eq!(answer.status, StatusCode::OK, "{name}: {}", answer.body);
    }
}

#[tokio::test]
async fn ship_raos_without_a_spectral_kind_changes_no_answer() {
    // docs/spectral-method.md §1: every existing request gets the same answer as before; until
    // a spectral kind reads them, the RAOs are read for their shape and nothing else.
    for (path, name) in [
        ("/v1/analyses", "paper-21000teu.json"),
        ("/v1/analyses", "css-annex13.json"),
        ("/v1/limits", "limits.json"),
        ("/v1/accelerations", "accelerations.json"),
    ] {
        let request = helpers::example(name);
        let without = helpers::post_json(path, &request).await;
        assert_eq!(without.status, StatusCode::OK, "{name}: {}", without.body);
        for raos in [helpers::closed_form_raos(), helpers::rao_table()] {
            let mut with = request.clone();
            with["ship"]["raos"] = raos;
            let answer = helpers::post_json(path, &with).await;
            assert_eq!(answer.status, StatusCode::OK, "{name}: {}", answer.body);
            assert!(answer.body == without.body, "{name}: the answer changed");
        }
    }
}

/// The document's own schema `name`, as a client's validator reads it (unions as `oneOf`).
fn document_validator(name: &str) -> jsonschema::Validator {
    let schema = json!({
        "$ref": format!("#/components/schemas/{name}"),
        "components": seafast::api::openapi::shared()["components"],
    });
    jsonschema::validator_for(&schema).expect("the document's schemas compile")
}

#[test]
fn the_spectral_unions_are_discriminated_by_their_tags() {
    let schemas = &seafast::api::openapi::shared()["components"]["schemas"];
    let reference = |name: &str| json!(format!("#/components/schemas/{name}"));
    assert_eq!(
        schemas["RaosInput"]["discriminator"],
        json!({"propertyName": "source", "mapping": {
            "table": reference("TableRaos"), "closed_form": reference("ClosedFormRaos")}})
    );
    // Each union's members: one per mapped tag, each an object that requires its tag and
    // allows it one value, and keeps its own fields (an empty variant gets the tag alone).
    for (union, tag, members) in [
        ("RaosInput", "source", &["table", "closed_form"][..]),
        (
            "SpectrumInput",
            "type",
            &["pierson_moskowitz", "jonswap"][..],
        ),
        ("SpreadingInput", "type", &["none", "cos_n", "cos_2s"][..]),
        (
            "LoadCaseInput",
            "type",
            &[
                "motion_case",
                "instant",
                "css_annex13",
                "noble_denton",
                "dnv_rules",
                "spectral",
                "sea_state",
                "regular_wave",
            ][..],
        ),
    ] {
        let schema = &schemas[union];
        assert_eq!(schema["discriminator"]["propertyName"], tag, "{union}");
        let mapping = schema["discriminator"]["mapping"].as_object().unwrap();
        let one_of: Vec<&Value> = schema["oneOf"].as_array().unwrap().iter().collect();
        assert_eq!(mapping.len(), members.len(), "{union}");
        assert_eq!(one_of.len(), members.len(), "{union}");
        for (value, one) in members.iter().zip(one_of) {
            let target = &mapping[*value];
            assert_eq!(one["$ref"], *target, "{union}: {value}");
            let member = &schemas[target.as_str().unwrap().rsplit('/').next().unwrap()];
            assert_eq!(member["type"], "object", "{union}: {value}");
            assert_eq!(member["additionalProperties"], false, "{union}: {value}");
            assert_eq!(
                member["properties"][tag]["enum"],
                json!([value]),
                "{union}: {value}"
            );
            let required = member["required"].as_array().unwrap();
            assert!(required.contains(&json!(tag)), "{union}: {value}");
        }
    }
    assert_eq!(
        schemas["ShipInput"]["properties"]["raos"]["oneOf"],
        json!([{"$ref": reference("RaosInput")}, {"type": "null"}])
    );
    assert!(
        schemas["TableRaos"]["required"]
            .as_array()
            .unwrap()
            .contains(&json!("heading_zero"))
    );
}

#[test]
fn the_spectral_unions_accept_their_members_and_refuse_stray_fields() {
    let spectrum = document_validator("SpectrumInput");
    assert!(spectrum.is_valid(&json!({"type": "pierson_moskowitz"})));
    assert!(
        spectrum.is_valid(&json!({"type": "jonswap", "gamma": "dnv", "normalisation": "exact"}))
    );
    assert!(spectrum.is_valid(&json!({"type": "jonswap", "gamma": 3.3, "normalisation": "dnv"})));
    assert!(!spectrum.is_valid(&json!({"type": "pierson_moskowitz", "gamma": 3})));
    assert!(!spectrum.is_valid(&json!({"type": "jonswap", "gamma": 3.3})));
    assert!(!spectrum.is_valid(&json!({"type": "bretschneider"})));
    assert!(!spectrum.is_valid(&json!({})));
    let spreading = document_validator("SpreadingInput");
    assert!(spreading.is_valid(&json!({"type": "none"})));
    assert!(spreading.is_valid(&json!({"type": "cos_2s", "s": 15})));
    assert!(!spreading.is_valid(&json!({"type": "none", "n": 2})));
    assert!(!spreading.is_valid(&json!({"type": "cos_n"})));
    let raos = document_validator("RaosInput");
    assert!(raos.is_valid(&helpers::closed_form_raos()));
    assert!(raos.is_valid(&helpers::rao_table()));
    let mut without_source = helpers::rao_table();
    without_source.as_object_mut().unwrap().remove("source");
    assert!(!raos.is_valid(&without_source));
    let mut mixed = helpers::closed_form_raos();
    mixed["heading_zero"] = json!("head_seas");
    assert!(!raos.is_valid(&mixed));
    let load_case = document_validator("LoadCaseInput");
    for case in [
        helpers::spectral_case("na"),
        helpers::sea_state_case("storm"),
        helpers::regular_wave_case("swell"),
    ] {
        assert!(load_case.is_valid(&case), "{case}");
    }
}

/// The operationIds that occur more than once in `document`, each once.
fn duplicate_operation_ids(document: &serde_json::Value) -> Vec<String> {
    let mut seen = std::collections::BTreeSet::new();
    let mut duplicates = std::collections::BTreeSet::new();
    let paths = document["paths"].as_object().into_iter().flatten();
    for (_, operations) in paths {
        for (_, operation) in operations.as_object().into_iter().flatten() {
            if let Some(id) = operation["operationId"].as_str()
                && !seen.insert(id.to_owned())
            {
                duplicates.insert(id.to_owned());
            }
        }
    }
    duplicates.into_iter().collect()
}

#[test]
fn the_duplicate_check_finds_a_shared_operation_id() {
    // Two operations named `create`, as the three POST endpoints once were: generators then
    // emit one function for all of them.
    let document = serde_json::json!({"paths": {
        "/a": {"post": {"operationId": "create"}},
        "/b": {"post": {"operationId": "create"}, "get": {"operationId": "getB"}},
    }});
    assert_eq!(duplicate_operation_ids(&document), ["create"]);
}

#[test]
fn every_operation_has_its_own_meaningful_id() {
    let document = seafast::api::openapi::shared();
    assert_eq!(duplicate_operation_ids(document), Vec::<String>::new());
    let id = |path: &str, method: &str| document["paths"][path][method]["operationId"].clone();
    assert_eq!(id("/v1/analyses", "post"), "createAnalysis");
    assert_eq!(id("/v1/accelerations", "post"), "createAccelerations");
    assert_eq!(id("/v1/limits", "post"), "createLimits");
    assert_eq!(id("/v1/rule-sets", "get"), "getRuleSets");
    assert_eq!(id("/healthz", "get"), "getHealth");
}

#[test]
fn every_body_endpoint_documents_every_status_it_can_answer() {
    // 400 not JSON, 408 body too slow, 413 too large, 415 not JSON media type, 422 invalid,
    // 500 a fault, 503 busy or past the deadline, 414 and 431 a request target or header
    // fields over the service's limits (src/api/error.rs maps each ApiError).
    for path in ["/v1/analyses", "/v1/accelerations", "/v1/limits"] {
        let statuses = helpers::documented_statuses("POST", path).unwrap();
        assert_eq!(
            statuses,
            [
                "200", "400", "408", "413", "414", "415", "422", "431", "500", "503"
            ],
            "{path}"
        );
    }
}

#[tokio::test]
async fn every_documented_operation_is_routed() {
    let document = seafast::api::openapi::shared();
    for (path, operations) in document["paths"].as_object().unwrap() {
        for method in operations.as_object().unwrap().keys() {
            let request = axum::http::Request::builder()
                .method(method.to_uppercase().as_str())
                .uri(path)
                .header("content-type", "application/json")
                .body(axum::body::Body::from("{}"))
                .unwrap();
            let answer = helpers::send_to(helpers::app(), request).await;
            assert!(
                answer.status != StatusCode::NOT_FOUND
                    && answer.status != StatusCode::METHOD_NOT_ALLOWED,
                "{method} {path}: {}",
                answer.status
            );
        }
    }
}
