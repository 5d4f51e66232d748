//! A robot's `/trials`.

use crate::app::trials::{ReportTrial, TrialView, TrialWithAngles};
use crate::app::{self, App};
use crate::http::helpers::created;
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{JsonBody, PageBody, PageQuery, Path, Query};
use axum::Json;
use axum::extract::State;
use axum::response::IntoResponse;

/// A page of a robot's trials.
pub async fn list(
    State(app): State<App>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<TrialView>>> {
    let (after, limit) = page.resolve()?;
    Ok(Json(
        app::trials::list(&app, &robot, after, limit).await?.into(),
    ))
}

/// One trial with its body angles.
pub async fn get(
    State(app): State<App>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<Json<TrialWithAngles>> {
    Ok(Json(app::trials::get(&app, &robot, id).await?))
}

/// Records a trial executed on a robot: 201 with its location.
pub async fn create(
    State(app): State<App>,
    Path(robot): Path<String>,
    JsonBody(body): JsonBody<ReportTrial>,
) -> ApiResult<impl IntoResponse> {
    let trial = app::trials::report(&app, &robot, body).await?;
    let location = format!("/v1/robots/{robot}/trials/{}", trial.id);
    Ok(created(location, trial))
}
