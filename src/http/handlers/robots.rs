//! `/v1/robots` and `/v1/robots/{robot}`.

use crate::app::{self, App, robots::RegisterRobot, robots::RobotView};
use crate::http::helpers::created;
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{JsonBody, PageBody, PageQuery, Path, Query};
use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::IntoResponse;

/// Registers a robot: 201 with its location.
pub async fn create(
    State(app): State<App>,
    JsonBody(new): JsonBody<RegisterRobot>,
) -> ApiResult<impl IntoResponse> {
    let robot = app::robots::register(&app, new).await?;
    let location = format!("/v1/robots/{}", robot.name);
    Ok(created(location, robot))
}

/// A page of robots.
pub async fn list(
    State(app): State<App>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<RobotView>>> {
    let (after, limit) = page.resolve()?;
    Ok(Json(app::robots::list(&app, after, limit).await?.into()))
}

/// One robot.
pub async fn get(State(app): State<App>, Path(name): Path<String>) -> ApiResult<Json<RobotView>> {
    Ok(Json(app::robots::get(&app, &name).await?))
}

/// Deletes the robot with everything recorded for it: 204.
pub async fn delete(State(app): State<App>, Path(name): Path<String>) -> ApiResult<StatusCode> {
    app::robots::delete(&app, &name).await?;
    Ok(StatusCode::NO_CONTENT)
}
