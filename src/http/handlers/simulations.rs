//! `POST /v1/robots/{robot}/simulations`.

use crate::app::{self, App, simulations::QueuedJobs, simulations::SimulationRequest};
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{JsonBody, Path};
use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;

/// Queues simulation jobs: 202 with them, or 200 when there was nothing to queue (a fill
/// with nothing missing), saying so.
pub async fn create(
    State(app): State<App>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<SimulationRequest>,
) -> ApiResult<(StatusCode, Json<QueuedJobs>)> {
    let queued = app::simulations::simulate(&app, &robot, request).await?;
    let status = if queued.jobs.is_empty() {
        StatusCode::OK
    } else {
        StatusCode::ACCEPTED
    };
    Ok((status, Json(queued)))
}
