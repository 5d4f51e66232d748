//! Health, the served contract, and the answers for requests no handler takes.

use super::error::ApiError;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use std::any::Any;

pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

pub async fn healthz(
    axum::extract::State(state): axum::extract::State<super::AppState>,
) -> Result<axum::Json<serde_json::Value>, ApiError> {
    sqlx::query("SELECT 1").execute(&state.db).await?;
    Ok(axum::Json(serde_json::json!({ "status": "ok" })))
}

pub async fn openapi() -> impl IntoResponse {
    ([(header::CONTENT_TYPE, "application/yaml")], OPENAPI_YAML)
}

pub async fn not_found(uri: axum::http::Uri) -> ApiError {
    ApiError::not_found(format!("no route for {}", uri.path()))
}

pub async fn method_not_allowed(
    matched: Option<axum::extract::MatchedPath>,
    method: axum::http::Method,
    uri: axum::http::Uri,
) -> ApiError {
    // `<name>.motion` shares the primitive's route pattern but serves fewer methods.
    if matched.is_some_and(|m| super::primitives::is_motion_export(m.as_str(), uri.path())) {
        return ApiError::MethodNotAllowed {
            allow: super::primitives::MOTION_METHODS,
        };
    }
    ApiError::Client {
        status: StatusCode::METHOD_NOT_ALLOWED,
        detail: format!("{} does not accept {method}", uri.path()),
    }
}

/// A handler that panicked answers a plain 500 like any other internal error.
pub fn panic_response(panic: Box<dyn Any + Send + 'static>) -> Response {
    ApiError::internal(format!(
        "handler panicked: {}",
        crate::panic_message(panic.as_ref())
    ))
    .into_response()
}
