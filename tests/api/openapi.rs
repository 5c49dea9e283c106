//! The committed OpenAPI document is the generated one.

use axum::http::StatusCode;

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
        examples["css_annex13"]["value"]["load_cases"][0]["type"],
        "css_annex13"
    );
}

#[tokio::test]
async fn every_example_request_is_accepted() {
    for (path, name) in [
        ("/v1/analyses", "paper-21000teu.json"),
        ("/v1/analyses", "css-annex13.json"),
        ("/v1/analyses", "noble-denton.json"),
        ("/v1/analyses", "dnv-rules.json"),
        ("/v1/limits", "limits.json"),
        ("/v1/accelerations", "accelerations.json"),
    ] {
        let answer = helpers::post_json(path, &helpers::example(name)).await;
        assert_eq!(answer.status, StatusCode::OK, "{name}: {}", answer.body);
    }
}
