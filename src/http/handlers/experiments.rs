//! A robot's `/experiments`: the charades protocol on its own library, in the background.

use crate::app::experiments::{ExperimentRequest, ExperimentView};
use crate::app::{self, App};
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{JsonBody, PageBody, PageQuery, Path, Query};
use axum::Json;
use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::IntoResponse;

/// Checks and stores the experiment and starts it: 202 with it and its `Location`.
pub async fn create(
    State(app): State<App>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<ExperimentRequest>,
) -> ApiResult<impl IntoResponse> {
    let experiment = app::experiments::start(&app, &robot, request).await?;
    let location = format!("/v1/robots/{robot}/experiments/{}", experiment.id);
    Ok((
        StatusCode::ACCEPTED,
        [(header::LOCATION, location)],
        Json(experiment),
    ))
}

/// One experiment, with its progress, and its report once it succeeded.
pub async fn get(
    State(app): State<App>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<Json<ExperimentView>> {
    Ok(Json(app::experiments::get(&app, &robot, id).await?))
}

/// A page of the robot's experiments.
pub async fn list(
    State(app): State<App>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<ExperimentView>>> {
    let (after, limit) = page.resolve()?;
    Ok(Json(
        app::experiments::list(&app, &robot, after, limit)
            .await?
            .into(),
    ))
}

/// Cancels an experiment that has not ended, and its unfinished jobs.
pub async fn cancel(
    State(app): State<App>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<Json<ExperimentView>> {
    Ok(Json(app::experiments::cancel(&app, &robot, id).await?))
}
