//! Request ids and Prometheus metrics.

use axum::body::Body;
use axum::http::{Request, StatusCode};
use http_body_util::BodyExt;
use tower::ServiceExt;

use crate::helpers::{app, paper_example, send_to};

#[tokio::test]
async fn request_ids_are_generated_echoed_and_quoted_in_problems() {
    let generated = send_to(app(), Request::get("/healthz").body(Body::empty()).unwrap()).await;
    let id = generated
        .headers
        .get("x-request-id")
        .unwrap()
        .to_str()
        .unwrap();
    // A UUID: 36 characters with 4 hyphens.
    assert_eq!((id.len(), id.matches('-').count()), (36, 4));
    let given = Request::post("/v1/analyses")
        .header("x-request-id", "planner-42")
        .header("content-type", "application/json")
        .body(Body::from("{\"ship\": {}}"))
        .unwrap();
    let answer = send_to(app(), given).await;
    assert_eq!(answer.status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(answer.headers.get("x-request-id").unwrap(), "planner-42");
    assert_eq!(answer.body["request_id"], "planner-42");
    assert_eq!(
        answer.body["status"], 422,
        "the rest of the problem is intact"
    );
}

#[tokio::test]
async fn unusable_request_ids_are_replaced_by_generated_ones() {
    // Empty, UTF-8 (`café` is 5 bytes with é as 0xC3 0xA9), a space, and 129 visible ASCII
    // characters: each is replaced by a UUID, which the problem quotes too. 128 are kept.
    let long = "x".repeat(129);
    let kept = "y".repeat(128);
    for (id, replaced) in [
        (&b""[..], true),
        ("café".as_bytes(), true),
        (&b"two words"[..], true),
        (long.as_bytes(), true),
        (kept.as_bytes(), false),
    ] {
        let request = Request::post("/v1/analyses")
            .header(
                "x-request-id",
                axum::http::HeaderValue::from_bytes(id).unwrap(),
            )
            .header("content-type", "application/json")
            .body(Body::from("{\"ship\": {}}"))
            .unwrap();
        let answer = send_to(app(), request).await;
        let echoed = answer.headers["x-request-id"].to_str().unwrap().to_owned();
        assert_eq!(answer.body["request_id"], echoed.as_str());
        if replaced {
            assert_eq!(
                (echoed.len(), echoed.matches('-').count()),
                (36, 4),
                "{id:?}"
            );
        } else {
            assert_eq!(echoed.as_bytes(), id);
        }
    }
}

#[tokio::test]
async fn metrics_count_requests_durations_and_evaluations() {
    let service = app();
    let mut summary_only = paper_example();
    summary_only["options"]["results"] = serde_json::json!("summary");
    for body in [paper_example(), summary_only] {
        let analysis = Request::post("/v1/analyses")
            .header("content-type", "application/json")
            .body(Body::from(serde_json::to_vec(&body).unwrap()))
            .unwrap();
        assert_eq!(
            send_to(service.clone(), analysis).await.status,
            StatusCode::OK
        );
    }
    let text = metrics_text(service).await;
    assert!(
        text.contains("seafast_http_requests_total{route=\"/v1/analyses\",status=\"200\"} 2"),
        "{text}"
    );
    assert!(
        text.contains("seafast_http_request_duration_seconds_count{route=\"/v1/analyses\"} 2"),
        "{text}"
    );
    // The paper example, twice: 9 cargo items × 5 fields = 45 evaluations each, also when
    // only the summary is answered.
    assert!(text.contains("seafast_evaluations_total 90"), "{text}");
    assert!(text.contains("seafast_calculations_in_flight 0"), "{text}");
    assert!(text.contains("seafast_requests_shed_total 0"), "{text}");
}

#[tokio::test]
async fn an_analysis_past_its_time_limit_stops_and_is_counted() {
    // 200 000 mass points (100 × 100 × 20 on the paper's item) in 200 instants: many seconds
    // of work in a test build, against a 100 ms limit. The 503 comes at the limit; the engine
    // sees the stop before its next field and the metric counts it (waited for up to 10 s: a
    // loaded test machine builds the points slowly).
    let config = seafast::api::ApiConfig {
        request_timeout: std::time::Duration::from_millis(100),
        ..seafast::api::ApiConfig::default()
    };
    let service = seafast::api::router(&config);
    let mut request = paper_example();
    request["cargo"] = serde_json::json!([request["cargo"][0].clone()]);
    request["cargo"][0]["grid"] = serde_json::json!({"nx": 100, "ny": 100, "nz": 20});
    request["load_cases"] = (0..200)
        .map(|index| serde_json::json!({"type": "instant", "id": format!("i{index}"), "roll_deg": index % 60}))
        .collect();
    let analysis = Request::post("/v1/analyses")
        .header("content-type", "application/json")
        .body(Body::from(serde_json::to_vec(&request).unwrap()))
        .unwrap();
    let answer = send_to(service.clone(), analysis).await;
    assert_eq!(
        answer.status,
        StatusCode::SERVICE_UNAVAILABLE,
        "{}",
        answer.body
    );
    let mut text = String::new();
    for _ in 0..200 {
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
        text = metrics_text(service.clone()).await;
        if text.contains("seafast_calculations_stopped_total 1") {
            break;
        }
    }
    assert!(
        text.contains("seafast_calculations_stopped_total 1"),
        "{text}"
    );
    assert!(text.contains("seafast_calculations_in_flight 0"), "{text}");
}

/// The text of `/metrics`.
async fn metrics_text(service: axum::Router) -> String {
    let response = service
        .oneshot(Request::get("/metrics").body(Body::empty()).unwrap())
        .await
        .unwrap();
    String::from_utf8(
        response
            .into_body()
            .collect()
            .await
            .unwrap()
            .to_bytes()
            .to_vec(),
    )
    .unwrap()
}

#[tokio::test]
async fn every_answer_is_counted_with_the_status_its_client_got() {
    // A 404, an oversized body refused from its Content-Length before any route runs, and the
    // Swagger UI: none of them was counted when the metrics sat on the matched routes only.
    let service = app();
    let requests = [
        Request::get("/no-such-path").body(Body::empty()).unwrap(),
        Request::post("/v1/analyses")
            .header("content-type", "application/json")
            .header("content-length", (64 * 1024 * 1024).to_string())
            .body(Body::empty())
            .unwrap(),
        Request::get("/docs/").body(Body::empty()).unwrap(),
    ];
    let mut statuses = Vec::new();
    for request in requests {
        statuses.push(send_to(service.clone(), request).await.status.as_u16());
    }
    assert_eq!(statuses, [404, 413, 200]);
    let text = metrics_text(service).await;
    for line in [
        "seafast_http_requests_total{route=\"unmatched\",status=\"404\"} 1",
        "seafast_http_requests_total{route=\"/v1/analyses\",status=\"413\"} 1",
        "seafast_http_requests_total{route=\"/docs\",status=\"200\"} 1",
    ] {
        assert!(text.contains(line), "{line} missing from\n{text}");
    }
}
