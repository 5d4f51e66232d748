//! What the handlers share: the error type and its problem+json answers, extractors that
//! reject in that format, the bearer-token check and sessions, request ids, logs and metrics,
//! ETags, the web page's layout, and the route patterns more than one piece of the layer needs.

pub mod auth;
pub mod error;
pub mod etag;
pub mod extract;
pub mod idempotency;
pub mod limits;
pub mod page;
pub mod telemetry;

/// A primitive's route.
pub const PRIMITIVE_ROUTE: &str = "/v1/robots/{robot}/primitives/{primitive}";
/// Served by [`PRIMITIVE_ROUTE`]'s pattern: the router has no suffix matching.
pub const MOTION_ROUTE: &str = "/v1/robots/{robot}/primitives/{primitive}.motion";
/// The last segment of a `.motion` export ends in this (names cannot contain dots).
pub const MOTION_SUFFIX: &str = ".motion";
/// What `<name>.motion` serves, for the Allow header of its 405s.
pub const MOTION_METHODS: &str = "GET,HEAD";
/// A trial's route.
pub const TRIAL_ROUTE: &str = "/v1/robots/{robot}/trials/{id}";
/// Served by [`TRIAL_ROUTE`]'s pattern: a trial's body angles as a ROS 2 bag.
pub const TRIAL_BAG_ROUTE: &str = "/v1/robots/{robot}/trials/{id}.mcap";
/// The last segment of a trial's bag ends in this.
pub const BAG_SUFFIX: &str = ".mcap";

/// The file exports that another route's pattern serves: (that route, the suffix of the
/// export's last segment, the export's own route).
const SUFFIX_EXPORTS: [(&str, &str, &str); 2] = [
    (PRIMITIVE_ROUTE, MOTION_SUFFIX, MOTION_ROUTE),
    (TRIAL_ROUTE, BAG_SUFFIX, TRIAL_BAG_ROUTE),
];

/// A resource just made: 201 with its `Location` and the resource as JSON.
pub fn created<T: serde::Serialize>(
    location: String,
    resource: T,
) -> (
    axum::http::StatusCode,
    [(axum::http::HeaderName, String); 1],
    axum::Json<T>,
) {
    (
        axum::http::StatusCode::CREATED,
        [(axum::http::header::LOCATION, location)],
        axum::Json(resource),
    )
}

/// A file to download: its media type, and `Content-Disposition` naming it.
pub fn attachment(
    media_type: &'static str,
    file_name: &str,
    file: impl axum::response::IntoResponse,
) -> axum::response::Response {
    use axum::http::header;
    use axum::response::IntoResponse;
    (
        [
            (header::CONTENT_TYPE, media_type.to_owned()),
            (
                header::CONTENT_DISPOSITION,
                format!("attachment; filename=\"{file_name}\""),
            ),
        ],
        file,
    )
        .into_response()
}

/// The export route of a request that matched `route` at `path`, if it is for an export.
pub fn export_route(route: &str, path: &str) -> Option<&'static str> {
    SUFFIX_EXPORTS
        .iter()
        .find(|(pattern, suffix, _)| *pattern == route && path.ends_with(suffix))
        .map(|&(_, _, export)| export)
}

/// A sequence written as comma-separated primitive names, as figure URLs and the web page's
/// form take it (spaces around names are ignored).
pub fn parse_sequence(text: &str) -> error::ApiResult<Vec<profeasm_core::domain::Name>> {
    text.split(',')
        .map(|n| profeasm_core::domain::Name::try_from(n.trim().to_string()))
        .collect::<Result<_, _>>()
        .map_err(|e| error::ApiError::bad_request(format!("sequence: {e}")))
}
