//! The HTTP API: one function builds the whole router, with its layers, for `main` and for
//! the tests alike.
//!
//! Routes: `POST /v1/analyses`, `POST /v1/accelerations`, `POST /v1/limits`,
//! `POST /v1/motion-statistics`, `GET /v1/rule-sets`, `GET /healthz`, `GET /openapi.json`, `GET /metrics`, `GET /docs`
//! (Swagger UI, served from the binary). Every rejection is an RFC 9457 problem document (see
//! [`error`]).
//!
//! A request goes [`parse`] → [`validate`] → the engine → the handler's answer (for analyses,
//! `analyses::respond`) → [`body`]; its JSON shapes are in [`wire`].

pub mod accelerations;
pub mod analyses;
pub mod body;
pub mod budget;
pub mod error;
pub mod gate;
pub mod limits;
pub mod meta;
pub mod metrics;
pub mod motion_statistics;
pub mod openapi;
pub mod parse;
pub mod rule_sets;
pub mod shape;
pub mod spectral;
pub mod validate;
pub mod wire;

use std::cell::RefCell;
use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderName, HeaderValue, Method, StatusCode, header};
use axum::response::{IntoResponse, Redirect, Response};
use serde::Serialize;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::compression::CompressionLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::decompression::RequestDecompressionLayer;
use tower_http::limit::RequestBodyLimitLayer;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::trace::{DefaultOnResponse, TraceLayer};
use tracing::Level;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;
use utoipa_swagger_ui::SwaggerUi;

use body::{AnswerEncoding, JsonBody, JsonResponse};
use budget::{ByteBudget, Reservation};
use error::{ApiError, PROBLEM_JSON};
use validate::RequestCaps;

/// Which browser origins may call the API.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum CorsOrigins {
    /// No cross-origin calls (no CORS headers).
    #[default]
    None,
    /// Any origin (`*`).
    Any,
    /// These origins only.
    List(Vec<HeaderValue>),
}

/// Everything the router is configured with.
#[derive(Debug, Clone)]
pub struct ApiConfig {
    /// Largest accepted request body, in bytes.
    pub body_limit_bytes: usize,
    /// Caps on the work of one request.
    pub limits: RequestCaps,
    /// Browser origins allowed to call the API.
    pub cors_origins: CorsOrigins,
    /// Most calculations running at once.
    pub max_in_flight: usize,
    /// Most requests waiting for a calculation place; past it, 503.
    pub max_queue: usize,
    /// Time limit of one request, body reading included; past it, 503 (or 408 while reading).
    pub request_timeout: Duration,
    /// Most bytes of answers held at once, from before their calculation runs until their
    /// client has read them; at least `limits.max_answer_bytes`.
    pub max_held_answer_bytes: u64,
    /// Most bytes of request bodies held at once beyond the first
    /// [`body::UNBUDGETED_BODY_BYTES`] of each, from their arrival to the end of their
    /// calculation; at least `body_limit_bytes`.
    pub max_held_body_bytes: u64,
}

impl ApiConfig {
    /// Twice the machine's cores: calculations are CPU-bound, the blocking pool is larger.
    pub fn default_max_in_flight() -> usize {
        2 * std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    }
}

impl Default for ApiConfig {
    fn default() -> Self {
        Self {
            body_limit_bytes: 16 * 1024 * 1024,
            limits: RequestCaps::default(),
            cors_origins: CorsOrigins::None,
            max_in_flight: Self::default_max_in_flight(),
            max_queue: 64,
            request_timeout: Duration::from_secs(10),
            max_held_answer_bytes: 128 * 1024 * 1024,
            max_held_body_bytes: 64 * 1024 * 1024,
        }
    }
}

/// What handlers share: the configuration and the admission gate.
#[derive(Debug, Clone)]
pub struct AppState {
    /// The configuration.
    pub config: Arc<ApiConfig>,
    /// Admission to the calculation pool.
    pub gate: Arc<gate::Gate>,
    /// The service's metrics.
    pub metrics: Arc<metrics::Metrics>,
    /// Bytes of answers held, from before their calculation to their client's last read.
    pub answers: Arc<ByteBudget>,
    /// Bytes of request bodies held, from their arrival to the end of their calculation.
    pub bodies: Arc<ByteBudget>,
}

impl AppState {
    /// The state of a service configured by `config`.
    pub fn new(config: &ApiConfig) -> Self {
        Self {
            config: Arc::new(config.clone()),
            gate: Arc::new(gate::Gate::new(
                config.max_in_flight,
                config.max_queue,
                config.request_timeout,
            )),
            metrics: Arc::new(metrics::Metrics::new()),
            // Each budget takes at least one request at its largest, or that request would
            // wait for ever.
            answers: Arc::new(ByteBudget::new(
                config
                    .max_held_answer_bytes
                    .max(config.limits.max_answer_bytes),
            )),
            bodies: Arc::new(ByteBudget::new(
                config
                    .max_held_body_bytes
                    .max(config.body_limit_bytes as u64),
            )),
        }
    }

    /// Runs `run` on a request body through the gate (see [`gate::Gate::run`]) with the
    /// service's limits and answer budget, and writes its answer there too, in `encoding`;
    /// counts sheds.
    pub async fn calculate<T: Serialize>(
        &self,
        encoding: AnswerEncoding,
        body: JsonBody,
        run: impl FnOnce(&[u8], &Calculation<'_>) -> Result<T, ApiError> + Send + 'static,
    ) -> Result<JsonResponse, ApiError> {
        let limits = self.config.limits;
        let metrics = self.metrics.clone();
        let answers = self.answers.clone();
        let result = self
            .gate
            .run(move |running| {
                let reservation = RefCell::new(answers.empty());
                let calculation = Calculation {
                    limits: &limits,
                    stop_requested: running.stop_requested,
                    answer_room: Some(AnswerRoom {
                        budget: &answers,
                        reservation: &reservation,
                        running,
                    }),
                };
                let answer = run(body.bytes(), &calculation);
                if matches!(answer, Err(ApiError::Stopped)) {
                    metrics.stopped();
                }
                // The body is done with: its bytes and their share of the budget go.
                drop(body);
                answer.and_then(|answer| {
                    JsonResponse::of(&answer, encoding, Some(reservation.into_inner()))
                })
            })
            .await;
        if matches!(result, Err(ApiError::Overloaded)) {
            self.metrics.shed();
        }
        result
    }
}

/// What a request's calculation is given: the caps on its work, its stop check, and its room
/// in the answer budget.
pub struct Calculation<'a> {
    /// The caps on the request's work.
    pub limits: &'a RequestCaps,
    /// Turns true when the calculation should stop: its client left, its time ran out, or the
    /// server is shutting down.
    pub stop_requested: &'a (dyn Fn() -> bool + Sync),
    answer_room: Option<AnswerRoom<'a>>,
}

/// Where a calculation reserves the bytes of its answer.
struct AnswerRoom<'a> {
    budget: &'a ByteBudget,
    reservation: &'a RefCell<Reservation>,
    running: &'a gate::Running<'a>,
}

impl<'a> Calculation<'a> {
    /// A calculation that runs to its end with no budget: the command line's, which has no
    /// client to leave and no other request to share memory with.
    pub fn standalone(limits: &'a RequestCaps) -> Self {
        fn never() -> bool {
            false
        }
        Self {
            limits,
            stop_requested: &never,
            answer_room: None,
        }
    }

    /// Reserves room for an answer of up to `bytes` (the bound counted from the request)
    /// before the work that makes it, waiting while the answers held for their clients fill
    /// the budget: 503 `memory-busy` if no room frees before the request's time runs out.
    pub fn reserve_answer(&self, bytes: u64) -> Result<(), ApiError> {
        let Some(room) = &self.answer_room else {
            return Ok(());
        };
        room.budget
            .grow_blocking(&mut room.reservation.borrow_mut(), bytes, room.running)
    }
}

/// Every documented route, each written once: `routes!` reads its method and path from the
/// handler's `#[utoipa::path]`, so the router and the OpenAPI document cannot disagree.
pub(crate) fn documented_routes() -> OpenApiRouter<AppState> {
    OpenApiRouter::with_openapi(openapi::base())
        .routes(routes!(analyses::create))
        .routes(routes!(accelerations::create))
        .routes(routes!(limits::create))
        .routes(routes!(motion_statistics::create))
        .routes(routes!(rule_sets::list))
        .routes(routes!(meta::health))
        .routes(routes!(meta::openapi_document))
        .routes(routes!(metrics::scrape))
}

/// The whole service: its routes wrapped in [`with_layers`].
pub fn router(config: &ApiConfig) -> Router {
    router_with(AppState::new(config))
}

/// The whole service on a state its caller keeps, e.g. to stop the calculations at shutdown.
pub fn router_with(state: AppState) -> Router {
    let config = state.config.clone();
    let (api, _) = documented_routes().split_for_parts();
    let recorded = state.clone();
    let api = api
        .with_state(state)
        // The UI reads the document from our own route, so it is served once, as documented.
        .merge(SwaggerUi::new("/docs").config(utoipa_swagger_ui::Config::from("/openapi.json")))
        // A person who opens the server's address finds the documentation.
        .route(
            "/",
            axum::routing::get(|| async { Redirect::temporary("/docs/") }),
        )
        .fallback(|| async { ApiError::NotFound });
    // Outermost: every answer is counted with the status its client received.
    with_layers(api, &config).layer(axum::middleware::from_fn_with_state(
        recorded,
        metrics::record,
    ))
}

/// Wraps routes in the service's layers, from the inside out: the body limit and body time
/// limit, problem documents for bare errors, panic recovery (a 500 problem without details),
/// the request id in problem documents, CORS (so that every answer carries its headers), gzip,
/// and the request id with request tracing outermost.
pub fn with_layers(api: Router, config: &ApiConfig) -> Router {
    let body_limit = config.body_limit_bytes;
    let request_timeout = config.request_timeout;
    let api = api
        // One limit for every body: tower-http's, which answers 413 before reading an
        // oversized Content-Length; axum's own default of 2 MiB is lifted.
        .layer(DefaultBodyLimit::disable())
        .layer(RequestBodyLimitLayer::new(body_limit))
        // Outside the limit, so that the limit counts the decoded bytes (a gzip bomb stops at
        // the limit); a coding other than gzip is a 415.
        .layer(RequestDecompressionLayer::new().gzip(true))
        .layer(axum::middleware::from_fn(move |request, next| {
            discard_oversized_body(body_limit, request_timeout, request, next)
        }))
        .layer(axum::middleware::map_response(
            move |response: Response| async move { problem_for_bare_error(response, body_limit) },
        ))
        .layer(CatchPanicLayer::custom(
            |_panic: Box<dyn std::any::Any + Send>| ApiError::Internal.into_response(),
        ))
        .layer(axum::middleware::map_request(refuse_oversized_heads))
        .layer(axum::middleware::from_fn(error::request_id_in_problems));
    let api = match cors_layer(&config.cors_origins) {
        Some(cors) => api.layer(cors),
        None => api,
    };
    // Outside the CORS layer, so that it sees every preflight first.
    // Shared, not copied: the list is read by every request.
    let origins = Arc::new(config.cors_origins.clone());
    let api = api.layer(axum::middleware::from_fn(move |request, next| {
        refuse_unknown_origins(origins.clone(), request, next)
    }));
    api.layer(CompressionLayer::new().gzip(true))
        // Before the compression layer sees it, so that it never turns an answer into a 406.
        .layer(axum::middleware::map_request(
            body::identity_stays_acceptable,
        ))
        .layer(PropagateRequestIdLayer::x_request_id())
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(|request: &axum::http::Request<axum::body::Body>| {
                    let request_id = request
                        .headers()
                        .get(REQUEST_ID)
                        .and_then(|value| value.to_str().ok())
                        .unwrap_or_default();
                    tracing::info_span!(
                        "request",
                        method = %request.method(),
                        uri = %request.uri(),
                        request_id,
                    )
                })
                .on_response(DefaultOnResponse::new().level(Level::INFO)),
        )
        // Outermost, so that the id exists for tracing and every inner layer.
        .layer(SetRequestIdLayer::x_request_id(MakeRequestUuid))
        // Before it, so that an id a log line or a problem cannot carry is replaced.
        .layer(axum::middleware::map_request(drop_unusable_request_id))
}

/// The largest declared body that is read and discarded before its 413, in bytes.
const MAX_DISCARDED_BODY_BYTES: u64 = 64 * 1024 * 1024;

/// Answers a body declared larger than the limit with a 413 only after reading it (up to 64 MiB,
/// within the request timeout). A client that writes its whole body before it reads (Python's
/// urllib, most simple clients) otherwise meets a closed connection mid-write and never sees
/// the 413, only a broken pipe. Larger bodies are refused at once, as before.
async fn discard_oversized_body(
    limit: usize,
    request_timeout: Duration,
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    match body::declared_length(request.headers()) {
        Some(length) if length > limit as u64 && length <= MAX_DISCARDED_BODY_BYTES => {
            let mut body = request.into_body();
            let drained = tokio::time::timeout(request_timeout, async {
                use http_body_util::BodyExt as _;
                // Frame by frame, each dropped as read: nothing of the body is kept.
                while let Some(Ok(_frame)) = body.frame().await {}
            })
            .await;
            let mut response = StatusCode::PAYLOAD_TOO_LARGE.into_response();
            if drained.is_err() {
                // Too slow to wait for: the connection goes, the client may not hear.
                response
                    .headers_mut()
                    .insert(header::CONNECTION, HeaderValue::from_static("close"));
            }
            response
        }
        _ => next.run(request).await,
    }
}

/// The longest request target answered, in bytes; longer ones get a 414 problem.
pub const MAX_TARGET_BYTES: usize = 8 * 1024;

/// The most bytes of header fields answered (names and values, with 4 bytes of separators
/// each); more get a 431 problem. Below the connection's own buffer
/// ([`crate::server::MAX_CONNECTION_BUFFER_BYTES`]), past which hyper answers 431 with an
/// empty body before any of this runs.
pub const MAX_HEAD_BYTES: usize = 32 * 1024;

/// Refuses a request whose target or header fields are longer than the service answers, with
/// a problem: hyper's own 414 and 431, at its much higher limits, have empty bodies.
async fn refuse_oversized_heads(
    request: axum::extract::Request,
) -> Result<axum::extract::Request, ApiError> {
    let target = request
        .uri()
        .path_and_query()
        .map_or(0, |target| target.as_str().len());
    if target > MAX_TARGET_BYTES {
        return Err(ApiError::UriTooLong(MAX_TARGET_BYTES));
    }
    let head: usize = request
        .headers()
        .iter()
        .map(|(name, value)| name.as_str().len() + value.len() + 4)
        .sum();
    if head > MAX_HEAD_BYTES {
        return Err(ApiError::HeadersTooLarge(MAX_HEAD_BYTES));
    }
    Ok(request)
}

/// The longest request id kept, in bytes.
const MAX_REQUEST_ID_BYTES: usize = 128;

/// Removes a client's `x-request-id` unless it is 1 to 128 visible ASCII characters, so that a
/// new one is generated: an empty id identifies nothing, a UTF-8 one (`café`) cannot be written
/// into problems and logs as text, and a 64 kB one makes 130 kB log lines. The rejected id is
/// logged, cut to the kept length.
async fn drop_unusable_request_id(mut request: axum::extract::Request) -> axum::extract::Request {
    let Some(id) = request.headers().get(REQUEST_ID) else {
        return request;
    };
    let bytes = id.as_bytes();
    let usable = (1..=MAX_REQUEST_ID_BYTES).contains(&bytes.len())
        && bytes.iter().all(|byte| byte.is_ascii_graphic());
    if !usable {
        let shown = String::from_utf8_lossy(&bytes[..bytes.len().min(MAX_REQUEST_ID_BYTES)])
            .escape_debug()
            .to_string();
        tracing::warn!(
            rejected = %shown,
            length = bytes.len(),
            "x-request-id is not 1 to 128 visible ASCII characters: a new one is generated"
        );
        request.headers_mut().remove(REQUEST_ID);
    }
    request
}

/// The request-id header, generated when a client sends none and echoed in every response.
pub const REQUEST_ID: &str = "x-request-id";

/// A browser's preflight (OPTIONS with `Origin` and `Access-Control-Request-Method`) from an
/// origin that is not allowed gets a 403 problem that says how to allow it, instead of a bare
/// 405 (CORS off) or a 200 without CORS headers that the browser reports as a network error.
async fn refuse_unknown_origins(
    origins: Arc<CorsOrigins>,
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let headers = request.headers();
    let is_preflight = request.method() == Method::OPTIONS
        && headers.contains_key(header::ACCESS_CONTROL_REQUEST_METHOD);
    let origin = headers.get(header::ORIGIN).cloned();
    match origin {
        Some(origin) if is_preflight && !origins.allows(&origin) => {
            ApiError::OriginNotAllowed(String::from_utf8_lossy(origin.as_bytes()).into_owned())
                .into_response()
        }
        _ => next.run(request).await,
    }
}

impl CorsOrigins {
    /// Whether a browser page from `origin` may call the API.
    fn allows(&self, origin: &HeaderValue) -> bool {
        match self {
            CorsOrigins::None => false,
            CorsOrigins::Any => true,
            CorsOrigins::List(origins) => origins.contains(origin),
        }
    }
}

fn cors_layer(origins: &CorsOrigins) -> Option<CorsLayer> {
    let allow = match origins {
        CorsOrigins::None => return None,
        CorsOrigins::Any => AllowOrigin::any(),
        CorsOrigins::List(origins) => AllowOrigin::list(origins.iter().cloned()),
    };
    Some(
        CorsLayer::new()
            .allow_origin(allow)
            .allow_methods([Method::GET, Method::POST])
            // A client may send its own request id and read the one it gets back.
            .allow_headers([header::CONTENT_TYPE, HeaderName::from_static(REQUEST_ID)])
            .expose_headers([HeaderName::from_static(REQUEST_ID)])
            .max_age(Duration::from_secs(3600)),
    )
}

/// Errors that layers or the router produce themselves (413 from the body limit, 405 from a
/// route) come with a plain or empty body; they get the same problem document as the rest.
fn problem_for_bare_error(response: Response, body_limit: usize) -> Response {
    let is_problem = response
        .headers()
        .get(header::CONTENT_TYPE)
        .is_some_and(|value| value.as_bytes().starts_with(PROBLEM_JSON.as_bytes()));
    if is_problem {
        return response;
    }
    let error = match response.status() {
        StatusCode::PAYLOAD_TOO_LARGE => ApiError::PayloadTooLarge(body_limit),
        StatusCode::METHOD_NOT_ALLOWED => ApiError::MethodNotAllowed,
        StatusCode::NOT_FOUND => ApiError::NotFound,
        StatusCode::REQUEST_TIMEOUT => ApiError::BodyTimedOut,
        // Only the decompression layer answers 415 bare: our own 415s are problems already.
        StatusCode::UNSUPPORTED_MEDIA_TYPE => ApiError::UnsupportedContentEncoding,
        _ => return response,
    };
    let allow = response.headers().get(header::ALLOW).cloned();
    let mut problem = error.into_response();
    if let Some(allow) = allow {
        problem.headers_mut().insert(header::ALLOW, allow);
    }
    problem
}
