//! A robot's `/trials`.

use crate::app::trials::{ReportTrial, TrialView, TrialWithAngles};
use crate::app::{self, App};
use crate::http::helpers::error::{ApiError, ApiResult};
use crate::http::helpers::extract::{JsonBody, PageBody, PageQuery, Path, Query};
use crate::http::helpers::{BAG_SUFFIX, attachment, created};
use axum::Json;
use axum::extract::State;
use axum::response::{IntoResponse, Response};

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

/// One trial with its body angles, as JSON; `<id>.mcap` gives them as a ROS 2 bag.
pub async fn get(
    State(app): State<App>,
    Path((robot, id)): Path<(String, String)>,
) -> ApiResult<Response> {
    let (number, bag) = match id.strip_suffix(BAG_SUFFIX) {
        Some(number) => (number, true),
        None => (id.as_str(), false),
    };
    let id: i64 = number.parse().map_err(|_| {
        ApiError::bad_request(format!("trial id {id:?} is not an integer (or <id>.mcap)"))
    })?;
    if !bag {
        let trial: TrialWithAngles = app::trials::get(&app, &robot, id).await?;
        return Ok(Json(trial).into_response());
    }
    let file = app::trials::export_bag(&app, &robot, id).await?;
    Ok(attachment(
        "application/x-mcap",
        &file.file_name,
        file.bytes,
    ))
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
