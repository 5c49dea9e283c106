//! Bodies in and out: the request-body extractor (content type and size checked, bytes kept
//! for the blocking pool) and the JSON answer, written on the blocking pool.

use axum::body::Bytes;
use axum::extract::{FromRequest, Request};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::AppState;
use super::error::ApiError;

/// The raw body of a request declared as JSON (`application/json` or `application/*+json`).
pub struct JsonBody(pub Bytes);

fn is_json(content_type: &str) -> bool {
    let essence = content_type
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    essence == "application/json"
        || (essence.starts_with("application/") && essence.ends_with("+json"))
}

impl FromRequest<AppState> for JsonBody {
    type Rejection = ApiError;

    async fn from_request(request: Request, state: &AppState) -> Result<Self, Self::Rejection> {
        let content_type = request.headers().get(header::CONTENT_TYPE).map(|value| {
            value
                .to_str()
                .unwrap_or("an unreadable content type")
                .to_owned()
        });
        match content_type {
            Some(content_type) if is_json(&content_type) => {}
            Some(content_type) => return Err(ApiError::UnsupportedMediaType(content_type)),
            None => {
                return Err(ApiError::UnsupportedMediaType(
                    "a body without a content type".to_owned(),
                ));
            }
        }
        let limit = state.config.body_limit_bytes;
        Bytes::from_request(request, state)
            .await
            .map(JsonBody)
            .map_err(|rejection| {
                if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE {
                    ApiError::PayloadTooLarge(limit)
                } else {
                    ApiError::UnreadableBody(rejection.body_text())
                }
            })
    }
}

/// A JSON answer already written to bytes.
///
/// Calculations write their answer where they run, on the blocking pool and inside the
/// calculation's place in the gate: writing a large answer costs more than computing it, and
/// this keeps that cost bounded, inside the time limit and off the threads that serve I/O.
pub struct JsonResponse(Bytes);

impl JsonResponse {
    /// Writes `value` as JSON.
    pub fn of<T: Serialize>(value: &T) -> Result<Self, ApiError> {
        serde_json::to_vec(value)
            .map(|bytes| Self(bytes.into()))
            .map_err(|error| {
                tracing::error!(%error, "could not write a response");
                ApiError::Internal
            })
    }
}

impl IntoResponse for JsonResponse {
    fn into_response(self) -> Response {
        (
            [(
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            )],
            self.0,
        )
            .into_response()
    }
}

#[cfg(test)]
mod tests {
    use super::is_json;

    #[test]
    fn json_media_types_with_and_without_parameters() {
        assert!(is_json("application/json"));
        assert!(is_json("Application/JSON; charset=utf-8"));
        assert!(is_json("application/problem+json"));
        assert!(!is_json("text/plain"));
        assert!(!is_json("application/x-www-form-urlencoded"));
    }
}
