//! Limits on a request's head, body and time, answered as problem+json. hyper refuses heads past
//! its own buffer with bare 414 and 431 answers; these lower limits come first, and hyper's are
//! set far beyond them ([`TRANSPORT_HEAD_BYTES`], [`TRANSPORT_HEADER_FIELDS`]), so a client that
//! overdoes it learns why in the API's format.

use super::error::ApiError;
use axum::extract::{Request, State};
use axum::http::StatusCode;
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

/// The longest path and query a request may have, in bytes.
pub const MAX_URI_BYTES: usize = 8 * 1024;
/// The most header fields a request may have.
pub const MAX_HEADER_FIELDS: usize = 64;
/// The most bytes a request's header fields may hold, names and values.
pub const MAX_HEADER_BYTES: usize = 32 * 1024;

/// The request head hyper buffers (its `max_buf_size`): a head past it is refused by hyper
/// with a bare 431 and the connection closed. Anything shorter reaches [`check_head`]. Each
/// connection's buffer grows to this only while such a head arrives.
pub const TRANSPORT_HEAD_BYTES: usize = 1024 * 1024;
/// The header fields hyper parses (its `max_headers`; past it, a bare 431). The most a
/// `HeaderMap` holds, which hyper fills without checking (past it, hyper panics and the
/// connection drops without an answer): 3/4 of its 32,768 slots. The price: hyper allocates
/// room for that many fields (1.5 MB, never touched) for every head it parses, instead of 100
/// on its stack, which costs about 12–23 µs a request on the 2-core machine (two `mmap`s).
pub const TRANSPORT_HEADER_FIELDS: usize = 24 * 1024;

/// Answers 414 or 431 for a request head past the limits; passes every other request on.
pub async fn check_head(request: Request, next: Next) -> Result<Response, ApiError> {
    let uri_bytes = request
        .uri()
        .path_and_query()
        .map_or(0, |p| p.as_str().len());
    if uri_bytes > MAX_URI_BYTES {
        return Err(ApiError::Client {
            status: StatusCode::URI_TOO_LONG,
            detail: format!(
                "the path and query are {uri_bytes} bytes, more than the {MAX_URI_BYTES} this server reads"
            ),
        });
    }
    let headers = request.headers();
    let header_bytes: usize = headers
        .iter()
        .map(|(name, value)| name.as_str().len() + value.len())
        .sum();
    if headers.len() > MAX_HEADER_FIELDS || header_bytes > MAX_HEADER_BYTES {
        return Err(ApiError::Client {
            status: StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
            detail: format!(
                "the request has {} header fields of {header_bytes} bytes; this server reads at most {MAX_HEADER_FIELDS} fields of {MAX_HEADER_BYTES} bytes",
                headers.len()
            ),
        });
    }
    Ok(next.run(request).await)
}

/// Refuses a request body in an encoding other than gzip (which the router decompresses) with
/// 415 in our format, before the decompression layer would answer it bare.
pub async fn check_content_encoding(request: Request, next: Next) -> Result<Response, ApiError> {
    let encodings: Vec<String> = request
        .headers()
        .get_all(axum::http::header::CONTENT_ENCODING)
        .iter()
        .flat_map(|value| value.to_str().unwrap_or("?").split(','))
        .map(|encoding| encoding.trim().to_ascii_lowercase())
        .filter(|encoding| encoding != "identity")
        .collect();
    match encodings.as_slice() {
        [] => Ok(next.run(request).await),
        [gzip] if gzip == "gzip" || gzip == "x-gzip" => Ok(next.run(request).await),
        _ => Err(ApiError::unsupported_media_type(format!(
            "Content-Encoding {} is not accepted: send the body as it is, or gzip it",
            encodings.join(", ")
        ))),
    }
}

/// Says the body limit, in bytes, in every 413: the extractors that refuse a body past it
/// (axum's `DefaultBodyLimit`, set to `limit` around the routes) know only that it was too
/// large, and every 413 of the service is theirs.
pub async fn name_the_body_limit(
    State(limit): State<usize>,
    request: Request,
    next: Next,
) -> Response {
    let response = next.run(request).await;
    if response.status() != StatusCode::PAYLOAD_TOO_LARGE {
        return response;
    }
    ApiError::Client {
        status: StatusCode::PAYLOAD_TOO_LARGE,
        detail: format!(
            "the request body is larger than the {limit} bytes this server accepts, counted decompressed (--max-body-bytes, PROFEASM_MAX_BODY_BYTES)"
        ),
    }
    .into_response()
}

/// A body declared longer than this (or of undeclared length) is large: it waits for one of
/// the [`bound_large_bodies`] slots.
pub const LARGE_BODY_BYTES: u64 = 1024 * 1024;

/// Lets at most as many requests with a large body in at once as `slots` has permits, for
/// their whole life (the body is buffered and parsed while it runs), so concurrent uploads
/// cost at most that many times the body limit, however many clients send at once.
pub async fn bound_large_bodies(
    State(slots): State<std::sync::Arc<tokio::sync::Semaphore>>,
    request: Request,
    next: Next,
) -> Result<Response, ApiError> {
    let declared = request
        .headers()
        .get(axum::http::header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    let chunked = request
        .headers()
        .get(axum::http::header::TRANSFER_ENCODING)
        .is_some();
    if !(chunked || declared.is_some_and(|n| n > LARGE_BODY_BYTES)) {
        return Ok(next.run(request).await);
    }
    let _slot = slots.acquire_owned().await.map_err(ApiError::internal)?;
    Ok(next.run(request).await)
}

/// How long a handler may take ([`time_out`]), for handlers that wait on purpose.
#[derive(Debug, Clone, Copy)]
pub struct RequestTimeout(pub std::time::Duration);

/// Answers 503 when the handler takes longer than `timeout`. Dropping the handler drops its
/// open transaction, which rolls back, so nothing is half-written; a write it had committed,
/// or one statement already handed to SQLite, stays, so clients retry with an
/// `Idempotency-Key`.
pub async fn time_out(
    State(timeout): State<std::time::Duration>,
    request: Request,
    next: Next,
) -> Result<Response, ApiError> {
    tokio::time::timeout(timeout, next.run(request))
        .await
        .map_err(|_| ApiError::Client {
            status: StatusCode::SERVICE_UNAVAILABLE,
            detail: format!(
                "the request took longer than the {} s this server allows (--request-timeout-seconds); retry it, or split the work",
                timeout.as_secs_f64()
            ),
        })
}
