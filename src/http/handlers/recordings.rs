//! A robot's `/recordings`, as JSON, CSV logs or ROS 2 bags, and its `/coverage`.

use crate::app::recordings::{
    Coverage, JsonUpload, LogFormat, RecordingFilter, RecordingView, Samples, SummaryView, Target,
};
use crate::app::{self, App};
use crate::http::helpers::created;
use crate::http::helpers::error::ApiResult;
use crate::http::helpers::extract::{
    PageBody, PageQuery, Path, Query, RawBody, Upload, json_or_file,
};
use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode, Uri};
use axum::response::IntoResponse;
use profeasm_core::domain::RecordingKind;
use serde::Deserialize;

/// The logs a recording can be read from, by the media type they are sent as.
const LOG_FILES: [(&str, LogFormat); 2] = [
    ("text/csv", LogFormat::Csv),
    ("application/x-mcap", LogFormat::RosBag),
];

/// Stores one iteration of a recording, from a JSON body or a log (CSV, ROS 2 bag) with the
/// target in the query string: 201 with its location.
pub async fn create(
    State(app): State<App>,
    Path(robot): Path<String>,
    uri: Uri,
    headers: HeaderMap,
    RawBody(body): RawBody,
) -> ApiResult<impl IntoResponse> {
    let (target, samples) =
        match json_or_file::<JsonUpload, Target, _>(&uri, &headers, body, &LOG_FILES)? {
            Upload::Json(upload) => upload.into_parts(),
            Upload::File {
                format,
                query,
                body,
            } => (query, Samples::Log { format, body }),
        };
    let stored = app::recordings::upload(&app, &robot, target, samples).await?;
    let location = format!("/v1/robots/{robot}/recordings/{}", stored.summary.id);
    Ok(created(location, stored))
}

/// The filters and page of a recording list.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListQuery {
    kind: Option<RecordingKind>,
    primitive: Option<String>,
    from: Option<String>,
    to: Option<String>,
    limit: Option<u32>,
    cursor: Option<String>,
}

/// A page of a robot's recordings, filtered.
pub async fn list(
    State(app): State<App>,
    Path(robot): Path<String>,
    Query(query): Query<ListQuery>,
) -> ApiResult<Json<PageBody<SummaryView>>> {
    let (after, limit) = PageQuery {
        limit: query.limit,
        cursor: query.cursor,
    }
    .resolve()?;
    let filter = RecordingFilter {
        kind: query.kind,
        primitive: query.primitive,
        from: query.from,
        to: query.to,
    };
    Ok(Json(
        app::recordings::list(&app, &robot, &filter, after, limit)
            .await?
            .into(),
    ))
}

/// One recording with its samples.
pub async fn get(
    State(app): State<App>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<Json<RecordingView>> {
    Ok(Json(app::recordings::get(&app, &robot, id).await?))
}

/// Deletes one recording: 204.
pub async fn delete(
    State(app): State<App>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<StatusCode> {
    app::recordings::delete(&app, &robot, id).await?;
    Ok(StatusCode::NO_CONTENT)
}

/// Iteration counts per recording key, over every primitive and ordered pair of distinct
/// primitives.
pub async fn coverage(
    State(app): State<App>,
    Path(robot): Path<String>,
) -> ApiResult<Json<Coverage>> {
    Ok(Json(app::recordings::coverage(&app, &robot).await?))
}
