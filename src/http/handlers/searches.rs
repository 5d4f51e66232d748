//! `POST /v1/robots/{robot}/searches`.

use crate::app::searches::{SearchRequest, SearchResponse};
use crate::app::{self, App};
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{JsonBody, Path};
use axum::Json;
use axum::extract::State;

/// The safest sequences of a task (200).
pub async fn search(
    State(app): State<App>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<SearchRequest>,
) -> ApiResult<Json<SearchResponse>> {
    Ok(Json(app::searches::search(&app, &robot, request).await?))
}
