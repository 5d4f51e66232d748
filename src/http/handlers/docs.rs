//! `/docs`: the API reference in the browser. Swagger UI, vendored in `web/vendor/swagger-ui`
//! and compiled into the binary, renders the contract this server serves, so the page works
//! offline and fetches nothing from elsewhere.

use crate::http::helpers::error::{ApiError, ApiResult};
use crate::http::helpers::etag;
use crate::http::helpers::extract::Path;
use axum::http::HeaderMap;
use axum::response::Response;

/// Our page that loads Swagger UI over `/openapi.yaml`.
static PAGE: etag::Fixed = etag::Fixed::new(
    "text/html; charset=utf-8",
    include_bytes!("../../../web/docs.html"),
);

/// The files the page loads, by the name it loads them under.
static ASSETS: [(&str, etag::Fixed); 2] = [
    (
        "swagger-ui-bundle.js",
        etag::Fixed::new(
            "text/javascript; charset=utf-8",
            include_bytes!("../../../web/vendor/swagger-ui/swagger-ui-bundle.js"),
        ),
    ),
    (
        "swagger-ui.css",
        etag::Fixed::new(
            "text/css; charset=utf-8",
            include_bytes!("../../../web/vendor/swagger-ui/swagger-ui.css"),
        ),
    ),
];

/// The reference page.
pub async fn page(headers: HeaderMap) -> Response {
    PAGE.respond(&headers)
}

/// One of the page's files; 404 for any other name.
pub async fn asset(Path(name): Path<String>, headers: HeaderMap) -> ApiResult<Response> {
    let (_, file) = ASSETS
        .iter()
        .find(|(asset, _)| *asset == name)
        .ok_or_else(|| ApiError::not_found(format!("/docs has no file {name}")))?;
    Ok(file.respond(&headers))
}
