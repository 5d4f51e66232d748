//! What the handlers share: the error type and its problem+json answers, extractors that
//! reject in that format, the bearer-token check, request ids, logs and metrics, and the
//! route patterns more than one piece of the layer needs.

pub mod auth;
pub mod error;
pub mod extract;
pub mod idempotency;
pub mod limits;
pub mod telemetry;

/// A primitive's route.
pub const PRIMITIVE_ROUTE: &str = "/v1/robots/{robot}/primitives/{primitive}";
/// Served by [`PRIMITIVE_ROUTE`]'s pattern: the router has no suffix matching.
pub const MOTION_ROUTE: &str = "/v1/robots/{robot}/primitives/{primitive}.motion";
/// The last segment of a `.motion` export ends in this (names cannot contain dots).
pub const MOTION_SUFFIX: &str = ".motion";
/// What `<name>.motion` serves, for the Allow header of its 405s.
pub const MOTION_METHODS: &str = "GET,HEAD";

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

/// Whether a request that matched `route` at `path` is for the `.motion` export.
pub fn is_motion_export(route: &str, path: &str) -> bool {
    route == PRIMITIVE_ROUTE && path.ends_with(MOTION_SUFFIX)
}
