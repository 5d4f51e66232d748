//! A robot's `/primitives`, as JSON or keyframe files, and their `.motion` export.

use crate::app::primitives::{ImportQuery, MotionFormat, NewPrimitive, PrimitiveView};
use crate::app::{self, App};
use crate::http::helpers::error::{ApiError, ApiResult};
use crate::http::helpers::extract::{
    PageBody, PageQuery, Path, Query, RawBody, is_json, media_type, no_query_with_json, parse_json,
    upload_query,
};
use crate::http::helpers::{MOTION_METHODS, MOTION_SUFFIX};
use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode, Uri, header};
use axum::response::{IntoResponse, Response};

/// Creates a primitive from a JSON body, or imports one from a keyframe file whose format the
/// media type names (name and labels then come from the query string): 201 with its location.
pub async fn create(
    State(app): State<App>,
    Path(robot): Path<String>,
    uri: Uri,
    headers: HeaderMap,
    RawBody(body): RawBody,
) -> ApiResult<impl IntoResponse> {
    let media = media_type(&headers);
    let primitive = match (
        media.as_deref(),
        media.as_deref().and_then(MotionFormat::of),
    ) {
        (Some(json), _) if is_json(json) => {
            no_query_with_json(&uri)?;
            let new: NewPrimitive = parse_json(&body)?;
            app::primitives::create(&app, &robot, new).await?
        }
        (_, Some(format)) => {
            let query: ImportQuery = upload_query(&uri)?;
            app::primitives::import(&app, &robot, query, format, body).await?
        }
        (other, None) => {
            let accepted: Vec<&str> = std::iter::once("application/json")
                .chain(MotionFormat::MEDIA_TYPES.iter().map(|(name, _)| *name))
                .collect();
            return Err(ApiError::unsupported_media_type(format!(
                "send one of {}, not {}",
                accepted.join(", "),
                other.unwrap_or("a body without Content-Type")
            )));
        }
    };
    let location = format!("/v1/robots/{robot}/primitives/{}", primitive.name);
    Ok((
        StatusCode::CREATED,
        [(header::LOCATION, location)],
        Json(primitive),
    ))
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
    Ok((
        [
            (header::CONTENT_TYPE, "text/x-webots-motion".to_owned()),
            (
                header::CONTENT_DISPOSITION,
                format!("attachment; filename=\"{}\"", file.file_name),
            ),
        ],
        file.text,
    )
        .into_response())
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
