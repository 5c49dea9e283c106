//! The HTTP API: one function builds the whole router, with its layers, for `main` and for
//! the tests alike.
//!
//! Routes: `POST /v1/analyses`, `POST /v1/accelerations`, `GET /healthz`, `GET /openapi.json`,
//! `GET /docs` (Swagger UI, served from the binary). Every rejection is an RFC 9457 problem
//! document (see [`error`]).

pub mod accelerations;
pub mod analyses;
pub mod body;
pub mod error;
pub mod limits;
pub mod meta;
pub mod openapi;
pub mod parse;
pub mod rule_sets;
pub mod validate;
pub mod wire;

use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderValue, Method, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::compression::CompressionLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::limit::RequestBodyLimitLayer;
use tower_http::trace::{DefaultMakeSpan, DefaultOnResponse, TraceLayer};
use tracing::Level;
use utoipa_swagger_ui::SwaggerUi;

use error::{ApiError, PROBLEM_JSON};
use validate::Limits;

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
    pub limits: Limits,
    /// Browser origins allowed to call the API.
    pub cors_origins: CorsOrigins,
}

impl Default for ApiConfig {
    fn default() -> Self {
        Self {
            body_limit_bytes: 16 * 1024 * 1024,
            limits: Limits::default(),
            cors_origins: CorsOrigins::None,
        }
    }
}

/// What handlers share: the configuration.
pub type AppState = Arc<ApiConfig>;

/// The whole service: its routes wrapped in [`with_layers`].
pub fn router(config: &ApiConfig) -> Router {
    let state: AppState = Arc::new(config.clone());
    let api = Router::new()
        .route("/v1/analyses", post(analyses::create))
        .route("/v1/accelerations", post(accelerations::create))
        .route("/v1/limits", post(limits::create))
        .route("/v1/rule-sets", get(rule_sets::list))
        .route("/healthz", get(meta::health))
        .route("/openapi.json", get(meta::openapi_document))
        .with_state(state)
        // The UI reads the document from our own route, so it is served once, as documented.
        .merge(SwaggerUi::new("/docs").config(utoipa_swagger_ui::Config::from("/openapi.json")))
        .fallback(|| async { ApiError::NotFound });
    with_layers(api, config)
}

/// Wraps routes in the service's layers, from the inside out: the body limit, gzip, problem
/// documents for bare errors, panic recovery (a 500 problem without details), CORS (outside
/// all of them, so that every answer carries its headers) and request tracing.
pub fn with_layers(api: Router, config: &ApiConfig) -> Router {
    let body_limit = config.body_limit_bytes;
    let api = api
        // One limit for every body: tower-http's, which answers 413 before reading an
        // oversized Content-Length; axum's own default of 2 MiB is lifted.
        .layer(DefaultBodyLimit::disable())
        .layer(RequestBodyLimitLayer::new(body_limit))
        .layer(CompressionLayer::new().gzip(true))
        .layer(axum::middleware::map_response(
            move |response: Response| async move { problem_for_bare_error(response, body_limit) },
        ))
        .layer(CatchPanicLayer::custom(
            |_panic: Box<dyn std::any::Any + Send>| ApiError::Internal.into_response(),
        ));
    let api = match cors_layer(&config.cors_origins) {
        Some(cors) => api.layer(cors),
        None => api,
    };
    api.layer(
        TraceLayer::new_for_http()
            .make_span_with(DefaultMakeSpan::new().level(Level::INFO))
            .on_response(DefaultOnResponse::new().level(Level::INFO)),
    )
}

/// Runs `work` on tokio's blocking pool, so calculations never hold up the async workers; a
/// panic in it becomes a 500 without details.
pub async fn on_blocking_pool<T: Send + 'static>(
    work: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(work)
        .await
        .unwrap_or_else(|error| {
            tracing::error!(%error, "calculation task failed");
            Err(ApiError::Internal)
        })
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
            .allow_headers([header::CONTENT_TYPE])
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
        _ => return response,
    };
    let allow = response.headers().get(header::ALLOW).cloned();
    let mut problem = error.into_response();
    if let Some(allow) = allow {
        problem.headers_mut().insert(header::ALLOW, allow);
    }
    problem
}
