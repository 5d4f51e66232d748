//! `/v1/jobs/{id}` and a robot's `/jobs`.

use crate::app::{self, App, jobs::JobView};
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{PageBody, PageQuery, Path, Query};
use axum::Json;
use axum::extract::State;

/// One job with its progress.
pub async fn get(State(app): State<App>, Path(id): Path<i64>) -> ApiResult<Json<JobView>> {
    Ok(Json(app::jobs::get(&app, id).await?))
}

/// A page of a robot's jobs.
pub async fn list(
    State(app): State<App>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<JobView>>> {
    let (after, limit) = page.resolve()?;
    Ok(Json(
        app::jobs::list(&app, &robot, after, limit).await?.into(),
    ))
}

/// Cancels a queued or running job.
pub async fn cancel(State(app): State<App>, Path(id): Path<i64>) -> ApiResult<Json<JobView>> {
    Ok(Json(app::jobs::cancel(&app, id).await?))
}
