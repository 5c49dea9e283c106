//! Health, documentation, layers, and one test over a real port.

use axum::Router;
use axum::body::Body;
use axum::http::{HeaderValue, Request, StatusCode, header};
use axum::routing::get;
use http_body_util::BodyExt;
use seafast::api::{ApiConfig, CorsOrigins, router, with_layers};
use std::io::Read;
use tokio::io::{AsyncReadExt, AsyncWriteExt};

use crate::helpers::{self, app, paper_example, send_to};

#[tokio::test]
async fn health_reports_status_and_version() {
    let answer = helpers::get("/healthz").await;
    assert_eq!(answer.status, StatusCode::OK);
    assert_eq!(answer.body["status"], "ok");
    assert_eq!(answer.body["version"], env!("CARGO_PKG_VERSION"));
}

#[tokio::test]
async fn health_reports_the_places_the_gate_really_has() {
    // `--max-in-flight 0` runs one calculation at a time; /healthz said 0.
    let config = ApiConfig {
        max_in_flight: 0,
        ..ApiConfig::default()
    };
    let health = Request::get("/healthz").body(Body::empty()).unwrap();
    let answer = send_to(router(&config), health).await;
    assert_eq!(answer.body["limits"]["max_in_flight"], 1);
}

#[tokio::test]
async fn swagger_ui_is_served_from_the_binary() {
    let response = send_to(
        helpers::app(),
        Request::get("/docs/").body(Body::empty()).unwrap(),
    )
    .await;
    assert_eq!(response.status, StatusCode::OK);
    assert!(
        response.content_type.starts_with("text/html"),
        "{}",
        response.content_type
    );
}

#[tokio::test]
async fn a_panicking_handler_becomes_a_bare_500_problem_and_the_service_goes_on() {
    async fn bug() -> &'static str {
        panic!("a bug")
    }
    let app = with_layers(
        Router::new()
            .route("/bug", get(bug))
            .route("/fine", get(|| async { "ok" })),
        &ApiConfig::default(),
    );
    let answer = send_to(
        app.clone(),
        Request::get("/bug").body(Body::empty()).unwrap(),
    )
    .await;
    assert_eq!(answer.status, StatusCode::INTERNAL_SERVER_ERROR);
    assert_eq!(answer.content_type, "application/problem+json");
    assert_eq!(answer.body["title"], "Internal server error");
    assert!(!answer.body.to_string().contains("a bug"));
    let after = send_to(app, Request::get("/fine").body(Body::empty()).unwrap()).await;
    assert_eq!(after.status, StatusCode::OK);
}

/// The raw answer of the paper example with `accept_encoding`: its headers and body bytes.
async fn paper_answer(accept_encoding: &'static str) -> (axum::http::HeaderMap, Vec<u8>) {
    let request = Request::post("/v1/analyses")
        .header(header::CONTENT_TYPE, "application/json")
        .header(header::ACCEPT_ENCODING, accept_encoding)
        .body(Body::from(serde_json::to_vec(&paper_example()).unwrap()))
        .unwrap();
    let response = tower::ServiceExt::oneshot(helpers::app(), request)
        .await
        .unwrap();
    assert_eq!(response.status(), StatusCode::OK);
    let headers = response.headers().clone();
    let body = response.into_body().collect().await.unwrap().to_bytes();
    (headers, body.to_vec())
}

#[tokio::test]
async fn a_client_refusing_identity_still_gets_its_answer() {
    // `identity;q=0` with no coding we offer used to turn the computed answer into a 406 (the
    // compression layer rewrote the status and kept the body). It is answered uncompressed,
    // and gzip is still used where the client names it.
    let (headers, body) = paper_answer("identity;q=0").await;
    assert!(headers.get(header::CONTENT_ENCODING).is_none());
    let answer: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(answer["results"].as_array().unwrap().len(), 45);
    let (headers, _) = paper_answer("identity;q=0, gzip").await;
    assert_eq!(headers[header::CONTENT_ENCODING], "gzip");
    let health = Request::get("/healthz")
        .header(header::ACCEPT_ENCODING, "*;q=0")
        .body(Body::empty())
        .unwrap();
    assert_eq!(send_to(app(), health).await.status, StatusCode::OK);
}

#[tokio::test]
async fn responses_are_gzipped_when_the_client_accepts_it() {
    let (plain_headers, plain) = paper_answer("identity").await;
    assert!(plain_headers.get(header::CONTENT_ENCODING).is_none());
    let (headers, gzipped) = paper_answer("br;q=0.9, gzip;q=0.5").await;
    assert_eq!(headers.get(header::CONTENT_ENCODING).unwrap(), "gzip");
    assert_eq!(headers.get(header::VARY).unwrap(), "accept-encoding");
    assert!(
        gzipped.len() < plain.len() / 4,
        "{} of {} bytes",
        gzipped.len(),
        plain.len()
    );
    // Gzipped once (on the blocking pool, not again by the compression layer): one gunzip
    // gives the plain answer.
    let mut unzipped = Vec::new();
    flate2::read::GzDecoder::new(&gzipped[..])
        .read_to_end(&mut unzipped)
        .unwrap();
    assert_eq!(unzipped, plain);
    let (refused_headers, _) = paper_answer("gzip;q=0").await;
    assert!(refused_headers.get(header::CONTENT_ENCODING).is_none());
}

/// A browser's CORS preflight for a POST from `origin`.
fn preflight(origin: &'static str) -> Request<Body> {
    Request::builder()
        .method("OPTIONS")
        .uri("/v1/analyses")
        .header(header::ORIGIN, origin)
        .header(header::ACCESS_CONTROL_REQUEST_METHOD, "POST")
        .header(
            header::ACCESS_CONTROL_REQUEST_HEADERS,
            "content-type,x-request-id",
        )
        .body(Body::empty())
        .unwrap()
}

#[tokio::test]
async fn cors_allows_only_the_configured_origins() {
    let config = ApiConfig {
        cors_origins: CorsOrigins::List(vec![HeaderValue::from_static("http://planner.example")]),
        ..ApiConfig::default()
    };
    let allowed = send_to(router(&config), preflight("http://planner.example")).await;
    assert_eq!(allowed.status, StatusCode::OK);
    let header_of = |name| allowed.headers.get(name).unwrap().to_str().unwrap();
    assert_eq!(
        header_of(header::ACCESS_CONTROL_ALLOW_ORIGIN),
        "http://planner.example"
    );
    assert!(header_of(header::ACCESS_CONTROL_ALLOW_HEADERS).contains("x-request-id"));
    // An actual call exposes the request id to the page's script.
    let call = Request::get("/healthz")
        .header(header::ORIGIN, "http://planner.example")
        .body(Body::empty())
        .unwrap();
    let answer = send_to(router(&config), call).await;
    assert_eq!(
        answer.headers[header::ACCESS_CONTROL_EXPOSE_HEADERS],
        "x-request-id"
    );
    // Another origin is told why, and how to allow it.
    let other = send_to(router(&config), preflight("http://elsewhere.example")).await;
    assert_eq!(other.status, StatusCode::FORBIDDEN);
    assert!(
        other
            .headers
            .get(header::ACCESS_CONTROL_ALLOW_ORIGIN)
            .is_none()
    );
    assert_eq!(other.body["type"], "urn:seafast:problem:origin-not-allowed");
    assert!(
        other.body["detail"]
            .as_str()
            .unwrap()
            .contains("--cors-allowed-origins http://elsewhere.example"),
        "{}",
        other.body
    );
}

#[tokio::test]
async fn without_cors_a_preflight_is_told_how_to_allow_its_origin() {
    // The default server allows no origin: a page on localhost:3000 gets a 403 that names the
    // option, not a 405.
    let answer = send_to(app(), preflight("http://localhost:3000")).await;
    assert_eq!(answer.status, StatusCode::FORBIDDEN);
    assert_eq!(answer.content_type, "application/problem+json");
    assert!(
        answer.body["detail"]
            .as_str()
            .unwrap()
            .contains("--cors-allowed-origins http://localhost:3000")
    );
}

#[tokio::test]
async fn the_root_sends_a_person_to_the_documentation() {
    let answer = helpers::get("/").await;
    assert_eq!(answer.status, StatusCode::TEMPORARY_REDIRECT);
    assert_eq!(answer.headers[header::LOCATION], "/docs/");
}

#[tokio::test]
async fn serves_the_paper_example_over_a_real_port() {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let address = listener.local_addr().unwrap();
    let server =
        tokio::spawn(async move { axum::serve(listener, router(&ApiConfig::default())).await });
    let body = serde_json::to_vec(&paper_example()).unwrap();
    let mut stream = tokio::net::TcpStream::connect(address).await.unwrap();
    let head = format!(
        "POST /v1/analyses HTTP/1.1\r\nHost: {address}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    stream.write_all(head.as_bytes()).await.unwrap();
    stream.write_all(&body).await.unwrap();
    let mut response = Vec::new();
    stream.read_to_end(&mut response).await.unwrap();
    let text = String::from_utf8_lossy(&response);
    assert!(
        text.starts_with("HTTP/1.1 200 OK"),
        "{}",
        &text[..text.len().min(200)]
    );
    assert!(text.contains("\"label\":\"head-sea-vertical_1\""));
    server.abort();
}
