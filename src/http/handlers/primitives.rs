//! A robot's `/primitives`, as JSON or keyframe files, and their `.motion` export.

use crate::app::primitives::{ImportQuery, MotionFormat, NewPrimitive, PrimitiveView};
use crate::app::{self, App};
use crate::http::helpers::error::{ApiError, ApiResult};
use crate::http::helpers::extract::{
    PageBody, PageQuery, Path, Query, RawBody, Upload, json_or_file,
};
use crate::http::helpers::{MOTION_METHODS, MOTION_SUFFIX, attachment, created};
use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode, Uri};
use axum::response::{IntoResponse, Response};

/// The keyframe files a primitive can be imported from, by the media type they are sent as.
const MOTION_FILES: [(&str, MotionFormat); 3] = [
    ("text/x-webots-motion", MotionFormat::WebotsMotion),
    ("text/x-choregraphe-python", MotionFormat::ChoregraphePython),
    (
        "application/x-choregraphe-xar",
        MotionFormat::ChoregrapheXar,
    ),
];

/// Creates a primitive from a JSON body, or imports one from a keyframe file whose format the
/// media type names (name and labels then come from the query string): 201 with its location.
pub async fn create(
    State(app): State<App>,
    Path(robot): Path<String>,
    uri: Uri,
    headers: HeaderMap,
    RawBody(body): RawBody,
) -> ApiResult<impl IntoResponse> {
    let primitive =
        match json_or_file::<NewPrimitive, ImportQuery, _>(&uri, &headers, body, &MOTION_FILES)? {
            Upload::Json(new) => app::primitives::create(&app, &robot, new).await?,
            Upload::File {
                format,
                query,
                body,
            } => app::primitives::import(&app, &robot, query, format, body).await?,
        };
    let location = format!("/v1/robots/{robot}/primitives/{}", primitive.name);
    Ok(created(location, primitive))
}

/// A page of a robot's primitives.
pub async fn list(
    State(app): State<App>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<PrimitiveView>>> {
    let (after, limit) = page.resolve()?;
    Ok(Json(
        app::primitives::list(&app, &robot, after, limit)
            .await?
            .into(),
    ))
}

/// A primitive as JSON, or as a Webots `.motion` file when the last segment is
/// `<name>.motion` (names cannot contain dots, and the router has no suffix matching).
pub async fn get(
    State(app): State<App>,
    Path((robot, name)): Path<(String, String)>,
) -> ApiResult<Response> {
    let Some(name) = name.strip_suffix(MOTION_SUFFIX) else {
        return Ok(Json(app::primitives::get(&app, &robot, &name).await?).into_response());
    };
    let file = app::primitives::export_motion(&app, &robot, name).await?;
    Ok(attachment(
        "text/x-webots-motion",
        &file.file_name,
        file.text,
    ))
}

/// Deletes the primitive and every recording that involves it: 204.
pub async fn delete(
    State(app): State<App>,
    Path((robot, name)): Path<(String, String)>,
) -> ApiResult<StatusCode> {
    if name.ends_with(MOTION_SUFFIX) {
        return Err(ApiError::MethodNotAllowed {
            allow: MOTION_METHODS,
        });
    }
    app::primitives::delete(&app, &robot, &name).await?;
    Ok(StatusCode::NO_CONTENT)
}
