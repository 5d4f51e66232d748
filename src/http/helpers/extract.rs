//! Extractors that reject in the API's problem+json format instead of axum's plain text.

use super::error::{ApiError, ApiResult};
use axum::extract::{FromRequest, FromRequestParts};
use axum::http::{HeaderMap, StatusCode, Uri, header};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// A JSON body: 415 without a JSON media type, then as [`parse_json`].
pub struct JsonBody<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequest<S> for JsonBody<T> {
    type Rejection = ApiError;

    async fn from_request(
        request: axum::extract::Request,
        state: &S,
    ) -> Result<Self, Self::Rejection> {
        if !media_type(request.headers()).is_some_and(|m| is_json(&m)) {
            return Err(ApiError::unsupported_media_type(
                "send the body as application/json",
            ));
        }
        let RawBody(body) = RawBody::from_request(request, state).await?;
        parse_json(&body).map(JsonBody)
    }
}

/// Deserializes a JSON body: 400 if it is not JSON at all, else 422 naming where a value does
/// not fit. (serde_json reports some misfits, such as `null` for an enum, as syntax errors, so
/// well-formedness is checked on its own.)
pub fn parse_json<T: DeserializeOwned>(body: &[u8]) -> ApiResult<T> {
    if let Err(error) = serde_json::from_slice::<serde::de::IgnoredAny>(body) {
        return Err(ApiError::bad_request(format!(
            "the body is not valid JSON: {error}"
        )));
    }
    serde_path_to_error::deserialize(&mut serde_json::Deserializer::from_slice(body)).map_err(
        |error| {
            let path = error.path().to_string();
            let at = if path == "." {
                String::new()
            } else {
                format!(" at {path}")
            };
            ApiError::Client {
                status: StatusCode::UNPROCESSABLE_ENTITY,
                detail: format!("the body does not fit the schema{at}: {}", error.inner()),
            }
        },
    )
}

/// Query parameters, rejected as problem+json.
#[derive(FromRequestParts)]
#[from_request(via(axum::extract::Query), rejection(ApiError))]
pub struct Query<T>(pub T);

/// An `application/x-www-form-urlencoded` body (the web page's login), rejected as
/// problem+json.
#[derive(FromRequest)]
#[from_request(via(axum::Form), rejection(ApiError))]
pub struct Form<T>(pub T);

/// Path parameters, rejected as problem+json.
#[derive(FromRequestParts)]
#[from_request(via(axum::extract::Path), rejection(ApiError))]
pub struct Path<T>(pub T);

/// A list's page size when the client names none.
pub const DEFAULT_PAGE_LIMIT: u32 = 100;
/// The largest page a client may ask for.
pub const MAX_PAGE_LIMIT: u32 = 1000;

/// `?limit=N&cursor=C` of every list endpoint.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PageQuery {
    /// Rows a page, [`DEFAULT_PAGE_LIMIT`] when absent.
    pub limit: Option<u32>,
    /// Where the previous page ended.
    pub cursor: Option<String>,
}

impl PageQuery {
    /// The id to list after and the page size. Cursors are opaque to clients; they hold the
    /// last id of the previous page.
    pub fn resolve(&self) -> ApiResult<(i64, u32)> {
        let limit = self.limit.unwrap_or(DEFAULT_PAGE_LIMIT);
        if !(1..=MAX_PAGE_LIMIT).contains(&limit) {
            return Err(ApiError::bad_request(format!(
                "limit must be between 1 and {MAX_PAGE_LIMIT}, not {limit}"
            )));
        }
        let after = match &self.cursor {
            None => 0,
            Some(cursor) => cursor
                .parse::<i64>()
                .ok()
                .filter(|id| *id >= 0)
                .ok_or_else(|| {
                    ApiError::bad_request(format!(
                        "cursor {cursor:?} is not one this server issued"
                    ))
                })?,
        };
        Ok((after, limit))
    }
}

/// The body of every list response.
#[derive(Debug, Serialize)]
pub struct PageBody<T> {
    /// The page's rows, oldest first.
    pub items: Vec<T>,
    /// The cursor of the next page; null on the last.
    pub next_cursor: Option<String>,
}

impl<T> From<crate::app::Page<T>> for PageBody<T> {
    fn from(page: crate::app::Page<T>) -> Self {
        PageBody {
            items: page.items,
            next_cursor: page.next_after.map(|id| id.to_string()),
        }
    }
}

/// The raw request body, limited like every body.
pub struct RawBody(pub axum::body::Bytes);

impl<S: Send + Sync> FromRequest<S> for RawBody {
    type Rejection = ApiError;

    async fn from_request(
        request: axum::extract::Request,
        state: &S,
    ) -> Result<Self, Self::Rejection> {
        Ok(RawBody(
            axum::body::Bytes::from_request(request, state).await?,
        ))
    }
}

/// The body's media type, lower-cased and without parameters.
pub fn media_type(headers: &HeaderMap) -> Option<String> {
    let value = headers.get(header::CONTENT_TYPE)?.to_str().ok()?;
    Some(
        value
            .split(';')
            .next()
            .unwrap_or("")
            .trim()
            .to_ascii_lowercase(),
    )
}

/// `application/json` or any `application/*+json`.
pub fn is_json(media_type: &str) -> bool {
    media_type == "application/json"
        || (media_type.starts_with("application/") && media_type.ends_with("+json"))
}

/// The query parameters of a file upload, which play the part of a JSON body's members, so
/// their mistakes are 422s like the body's.
pub fn upload_query<T: DeserializeOwned>(uri: &Uri) -> ApiResult<T> {
    let axum::extract::Query(fields) =
        axum::extract::Query::<T>::try_from_uri(uri).map_err(|rejection| ApiError::Client {
            status: StatusCode::UNPROCESSABLE_ENTITY,
            detail: rejection.body_text(),
        })?;
    Ok(fields)
}

/// Refuses query parameters on a request whose JSON body carries everything: they would
/// otherwise be silently ignored (they only serve file uploads).
pub fn no_query_with_json(uri: &Uri) -> ApiResult<()> {
    match uri.query() {
        Some(query) if !query.is_empty() => Err(ApiError::bad_request(format!(
            "query parameters ({query}) are only for file uploads; a JSON body carries its fields itself"
        ))),
        _ => Ok(()),
    }
}

/// A body that is either the resource as JSON or a file whose descriptors (a name and
/// labels, a recording's target) ride in the query string.
pub enum Upload<J, Q, F> {
    /// The resource as JSON; no query parameters.
    Json(J),
    /// A file of one of the endpoint's media types.
    File {
        /// The format its media type stands for.
        format: F,
        /// The query parameters that describe it.
        query: Q,
        /// The file.
        body: axum::body::Bytes,
    },
}

/// Reads an upload that is JSON or a file of one of `file_types` (media type, and the format
/// it stands for); any other media type is 415, naming what the endpoint takes.
pub fn json_or_file<J: DeserializeOwned, Q: DeserializeOwned, F: Copy>(
    uri: &Uri,
    headers: &HeaderMap,
    body: axum::body::Bytes,
    file_types: &[(&str, F)],
) -> ApiResult<Upload<J, Q, F>> {
    let media_type = media_type(headers);
    let file_format = media_type.as_deref().and_then(|given| {
        file_types
            .iter()
            .find(|(name, _)| *name == given)
            .map(|&(_, format)| format)
    });
    match (media_type, file_format) {
        (Some(json), _) if is_json(&json) => {
            no_query_with_json(uri)?;
            Ok(Upload::Json(parse_json(&body)?))
        }
        (_, Some(format)) => Ok(Upload::File {
            query: upload_query(uri)?,
            format,
            body,
        }),
        (other, None) => {
            let names: Vec<&str> = file_types.iter().map(|(name, _)| *name).collect();
            let accepted = match names.as_slice() {
                [only] => format!("application/json or {only}"),
                _ => format!("one of application/json, {}", names.join(", ")),
            };
            Err(ApiError::unsupported_media_type(format!(
                "send {accepted}, not {}",
                other.as_deref().unwrap_or("a body without Content-Type")
            )))
        }
    }
}
