//! A robot's `/evaluations`.

use crate::app::evaluations::{EvaluationRequest, EvaluationView};
use crate::app::{self, App};
use crate::http::helpers::created;
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{JsonBody, PageBody, PageQuery, Path, Query};
use axum::Json;
use axum::extract::State;
use axum::response::IntoResponse;

/// Evaluates ProFeaSM against the robot's trials: 201 with the stored report.
pub async fn create(
    State(app): State<App>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<EvaluationRequest>,
) -> ApiResult<impl IntoResponse> {
    let evaluation = app::evaluations::evaluate(&app, &robot, request).await?;
    let location = format!("/v1/robots/{robot}/evaluations/{}", evaluation.id);
    Ok(created(location, evaluation))
}

/// One evaluation.
pub async fn get(
    State(app): State<App>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<Json<EvaluationView>> {
    Ok(Json(app::evaluations::get(&app, &robot, id).await?))
}

/// A page of a robot's evaluations.
pub async fn list(
    State(app): State<App>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<EvaluationView>>> {
    let (after, limit) = page.resolve()?;
    Ok(Json(
        app::evaluations::list(&app, &robot, after, limit)
            .await?
            .into(),
    ))
}
