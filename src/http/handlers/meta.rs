//! Health, the served contract, metrics, and the answers for requests no handler takes.

use crate::app::{self, App};
use crate::http::helpers::error::{ApiError, ApiResult};
use crate::http::helpers::telemetry;
use crate::http::helpers::{MOTION_METHODS, MOTION_ROUTE, etag, export_route};
use axum::Json;
use axum::extract::{MatchedPath, State};
use axum::http::{HeaderMap, Method, StatusCode, Uri, header};
use axum::response::{IntoResponse, Response};
use std::any::Any;

/// The contract clients are generated from, served as it is in the repository.
pub const OPENAPI_YAML: &str = include_str!("../../../openapi.yaml");

/// 200 while the database answers.
pub async fn healthz(State(app): State<App>) -> ApiResult<Json<serde_json::Value>> {
    app.health().await?;
    Ok(Json(serde_json::json!({ "status": "ok" })))
}

/// 200 when the service can do its work, 503 with what failed otherwise (for load balancers
/// and orchestrators; `/healthz` only says the process and its database answer).
pub async fn readyz(State(app): State<App>) -> ApiResult<impl IntoResponse> {
    let readiness = app.readiness().await?;
    let status = if readiness.ready {
        StatusCode::OK
    } else {
        StatusCode::SERVICE_UNAVAILABLE
    };
    Ok((status, Json(readiness)))
}

/// The contract as served, its ETag worked out once.
static OPENAPI: etag::Fixed = etag::Fixed::new("application/yaml", OPENAPI_YAML.as_bytes());

/// `openapi.yaml`, with its ETag.
pub async fn openapi(headers: HeaderMap) -> Response {
    OPENAPI.respond(&headers)
}

/// The OpenMetrics text of the requests, predictions, simulations, the job queue and the
/// library cache.
pub async fn metrics(State(app): State<App>) -> ApiResult<impl IntoResponse> {
    let jobs = app::jobs::overview(&app).await?;
    Ok((
        [(header::CONTENT_TYPE, telemetry::METRICS_CONTENT_TYPE)],
        telemetry::render(app.metrics(), &jobs, app.library_cache()),
    ))
}

/// 404 for a path no route serves.
pub async fn not_found(uri: Uri) -> ApiError {
    ApiError::not_found(format!("no route for {}", uri.path()))
}

/// 405 for a method the path does not serve.
pub async fn method_not_allowed(
    matched: Option<MatchedPath>,
    method: Method,
    uri: Uri,
) -> ApiError {
    // `<name>.motion` shares the primitive's route pattern but serves fewer methods.
    if matched.is_some_and(|m| export_route(m.as_str(), uri.path()) == Some(MOTION_ROUTE)) {
        return ApiError::MethodNotAllowed {
            allow: MOTION_METHODS,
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
