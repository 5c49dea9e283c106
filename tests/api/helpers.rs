//! Shared helpers: build the router, send a request, read the JSON answer.

use axum::Router;
use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use seafast::api::{ApiConfig, router};
use serde_json::Value;
use tower::ServiceExt;

/// The paper example of `openapi/examples/`.
pub fn paper_example() -> Value {
    example("paper-21000teu.json")
}

/// A request from `openapi/examples/`.
pub fn example(name: &str) -> Value {
    let path = format!("{}/openapi/examples/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"));
    serde_json::from_str(&text).unwrap()
}

/// The router with the default configuration.
pub fn app() -> Router {
    router(&ApiConfig::default())
}

/// A response: status, content type and JSON body (Null when the body is not JSON).
pub struct Answer {
    pub status: StatusCode,
    pub content_type: String,
    pub headers: axum::http::HeaderMap,
    pub body: Value,
}

impl Answer {
    /// The pointers of a problem document's field errors.
    pub fn pointers(&self) -> Vec<String> {
        self.body["errors"]
            .as_array()
            .map(|errors| {
                errors
                    .iter()
                    .map(|error| error["pointer"].as_str().unwrap_or_default().to_owned())
                    .collect()
            })
            .unwrap_or_default()
    }
}

/// The statuses the OpenAPI document lists for the operation at `method` and `path`; `None`
/// when the document has no such operation (an unknown route, `/docs`).
pub fn documented_statuses(method: &str, path: &str) -> Option<Vec<String>> {
    let pointer = format!(
        "/paths/{}/{}/responses",
        path.replace('~', "~0").replace('/', "~1"),
        method.to_ascii_lowercase()
    );
    let responses = seafast::api::openapi::shared()
        .pointer(&pointer)?
        .as_object()?;
    Some(responses.keys().cloned().collect())
}

/// Sends `request` through `app`. Every answer of a documented operation must have a status
/// the document lists for it, so any test that provokes an undocumented status fails here.
pub async fn send_to(app: Router, request: Request<Body>) -> Answer {
    let method = request.method().to_string();
    let path = request.uri().path().to_owned();
    let response = app.oneshot(request).await.unwrap();
    let status = response.status();
    if let Some(documented) = documented_statuses(&method, &path) {
        assert!(
            documented.contains(&status.as_str().to_owned()),
            "{method} {path} answered {status}, which its OpenAPI operation does not list \
             (it lists {documented:?})"
        );
    }
    let headers = response.headers().clone();
    let content_type = headers
        .get(header::CONTENT_TYPE)
        .map(|value| value.to_str().unwrap().to_owned())
        .unwrap_or_default();
    let bytes = response.into_body().collect().await.unwrap().to_bytes();
    let body = serde_json::from_slice(&bytes).unwrap_or(Value::Null);
    Answer {
        status,
        content_type,
        headers,
        body,
    }
}

/// POSTs raw bytes with a content type.
pub async fn post_raw(path: &str, content_type: Option<&str>, body: impl Into<Body>) -> Answer {
    let mut request = Request::post(path);
    if let Some(content_type) = content_type {
        request = request.header(header::CONTENT_TYPE, content_type);
    }
    send_to(app(), request.body(body.into()).unwrap()).await
}

/// POSTs a JSON value.
pub async fn post_json(path: &str, body: &Value) -> Answer {
    post_raw(
        path,
        Some("application/json"),
        serde_json::to_vec(body).unwrap(),
    )
    .await
}

/// GETs a path.
pub async fn get(path: &str) -> Answer {
    send_to(app(), Request::get(path).body(Body::empty()).unwrap()).await
}

/// `count` copies of a cargo `item`, with the ids `item-0`, `item-1`, …
pub fn copies(item: &Value, count: usize) -> Value {
    (0..count)
        .map(|index| {
            let mut copy = item.clone();
            copy["id"] = serde_json::json!(format!("item-{index}"));
            copy
        })
        .collect()
}

/// A minimal valid analysis request: one 10 t box of 2 × 2 × 2 m resting on the deck at the
/// origin, μ = 0.3, with the given load cases.
pub fn one_box(load_cases: Value) -> Value {
    serde_json::json!({
        "ship": {},
        "cargo": [{
            "id": "crate",
            "friction_coefficient": 0.3,
            "geometry": {"type": "box", "mass_t": 10.0, "center_m": {"x": 0.0, "y": 0.0, "z": 1.0},
                         "length_m": 2.0, "breadth_m": 2.0, "height_m": 2.0}
        }],
        "load_cases": load_cases
    })
}

/// The CSS Annex 13 example (L = 134 m, aft perpendicular at x = 0) reduced to its case `css`
/// and one unlashed 20 t box of 4 × 2 × 2 m on deck with its centre of gravity at `x`, so that
/// x/L = x/134.
pub fn css_box(x: f64) -> Value {
    let mut body = example("css-annex13.json");
    body["load_cases"] = serde_json::json!([body["load_cases"][0].clone()]);
    let cargo = &mut body["cargo"][0];
    cargo.as_object_mut().unwrap().remove("securing");
    cargo["geometry"] = serde_json::json!({"type": "box", "mass_t": 20.0,
        "center_m": {"x": x, "y": 0.0, "z": 11.0}, "length_m": 4.0, "breadth_m": 2.0,
        "height_m": 2.0});
    body
}

/// Closed-form RAOs (docs/spectral-method.md §3) for a ship with the particulars they need.
pub fn closed_form_raos() -> Value {
    serde_json::json!({"source": "closed_form", "roll_damping_ratio": 0.1})
}

/// The RAO table of `tests/fixtures/rao-table.json`, shaped like the example of
/// docs/spectral-method.md §12.1: a from-angle table (0 = head seas, 90 = from starboard) of
/// the starboard half, 3 headings × 5 frequencies, amplitude and phase. Its values are
/// placeholders for reading the table, not a ship's.
pub fn rao_table() -> Value {
    let path = format!(
        "{}/tests/fixtures/rao-table.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"));
    serde_json::from_str(&text).unwrap()
}

/// A `spectral` load case in the North Atlantic preset (docs/spectral-method.md §12.2).
pub fn spectral_case(id: &str) -> Value {
    serde_json::json!({"id": id, "type": "spectral",
        "wave_climate": {"preset": "iacs_rec34_north_atlantic"}})
}

/// A `sea_state` load case: a 3-hour storm of Hs 8 m, Tz 10.5 s, from the bow quarter.
pub fn sea_state_case(id: &str) -> Value {
    serde_json::json!({"id": id, "type": "sea_state", "significant_wave_height_m": 8.0,
        "zero_upcrossing_period_s": 10.5, "spectrum": {"type": "pierson_moskowitz"},
        "heading_deg": 150.0, "spreading": {"type": "cos_n", "n": 2}, "duration_h": 3,
        "speed_knots": 5.0})
}

/// A `regular_wave` load case: a beam swell of 2 m amplitude and 12 s period.
pub fn regular_wave_case(id: &str) -> Value {
    serde_json::json!({"id": id, "type": "regular_wave", "amplitude_m": 2.0, "period_s": 12.0,
        "heading_deg": 90.0, "speed_knots": 5.0})
}

/// Asserts that a JSON number is within `tolerance` of `expected`.
pub fn close(actual: &Value, expected: f64, tolerance: f64) {
    let actual = actual
        .as_f64()
        .unwrap_or_else(|| panic!("not a number: {actual}"));
    assert!(
        (actual - expected).abs() <= tolerance,
        "{actual} vs {expected}"
    );
}

/// The media type of problem documents.
pub const PROBLEM_JSON: &str = "application/problem+json";

/// One invalid request and the pointers its problem document must name.
pub struct Case {
    pub name: &'static str,
    pub body: Value,
    pub pointers: &'static [&'static str],
}

/// What is wrong with the answer to `case` at `path`, if anything: it must be a 422 problem
/// document whose errors point at exactly `case.pointers` (compared as sets: the contract does
/// not order them).
pub async fn misanswered(path: &str, case: &Case) -> Option<String> {
    let answer = post_json(path, &case.body).await;
    let mut expected: Vec<&str> = case.pointers.to_vec();
    expected.sort_unstable();
    let mut actual = answer.pointers();
    actual.sort_unstable();
    let mut wrong = Vec::new();
    if answer.status != StatusCode::UNPROCESSABLE_ENTITY {
        wrong.push(format!("status {} (expected 422)", answer.status));
    }
    if answer.content_type != PROBLEM_JSON {
        wrong.push(format!("content type `{}`", answer.content_type));
    }
    if answer.body["status"] != serde_json::json!(422) {
        wrong.push(format!("problem status {}", answer.body["status"]));
    }
    if actual != expected {
        let messages: Vec<String> = answer.body["errors"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|error| format!("{} {}", error["pointer"], error["message"]))
            .collect();
        wrong.push(format!(
            "pointers {actual:?} (expected {expected:?}); errors: [{}]",
            messages.join("; ")
        ));
    }
    (!wrong.is_empty()).then(|| format!("{path} `{}`: {}", case.name, wrong.join(", ")))
}

/// Every one of `cases` at `path` is answered as [`misanswered`] requires.
pub async fn assert_all_rejected(path: &str, cases: &[Case]) {
    let mut failures = Vec::new();
    for case in cases {
        failures.extend(misanswered(path, case).await);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// `body` with the member or element at `pointer` set to `value` (a member is added if absent).
pub fn set(mut body: Value, pointer: &str, value: Value) -> Value {
    let (parent, last) = pointer
        .rsplit_once('/')
        .unwrap_or_else(|| panic!("`{pointer}` is not a pointer"));
    match body.pointer_mut(parent) {
        Some(Value::Object(members)) => {
            members.insert(last.to_owned(), value);
        }
        Some(Value::Array(items)) => {
            let index: usize = last.parse().unwrap();
            items[index] = value;
        }
        _ => panic!("no object or array at `{parent}`"),
    }
    body
}

/// `body` without the member at `pointer`.
pub fn remove(mut body: Value, pointer: &str) -> Value {
    let (parent, last) = pointer
        .rsplit_once('/')
        .unwrap_or_else(|| panic!("`{pointer}` is not a pointer"));
    let removed = body
        .pointer_mut(parent)
        .and_then(Value::as_object_mut)
        .and_then(|members| members.remove(last));
    assert!(removed.is_some(), "no member at `{pointer}`");
    body
}
