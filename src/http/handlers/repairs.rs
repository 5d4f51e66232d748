//! `POST /v1/robots/{robot}/repairs`.

use crate::app::repairs::{RepairRequest, RepairResponse};
use crate::app::{self, App};
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{JsonBody, Path};
use axum::Json;
use axum::extract::State;

/// Other sequences of a sequence's task that stand, safest first (200).
pub async fn repair(
    State(app): State<App>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<RepairRequest>,
) -> ApiResult<Json<RepairResponse>> {
    Ok(Json(app::repairs::repair(&app, &robot, request).await?))
}
