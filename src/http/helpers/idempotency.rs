//! Idempotent retries of POST requests. A POST that carries an `Idempotency-Key` claims the key
//! (a use case of [`crate::app::idempotency`]) before its handler runs: the first answer is
//! stored and replayed, status, content type, `Location` and body, with
//! `Idempotency-Replayed: true`, for a retry with the same key and the same request (method,
//! path, query, content type and body); the same key with another request is 422
//! `urn:profeasm:problem:idempotency-key-reused`, and while the first request is still being
//! handled another one with the key is 409. A 5xx answer, or a request the client abandons, is
//! not stored, so a retry runs again. Keys are global, not scoped per token.

use super::error::{ApiError, PROBLEM_JSON};
use crate::app::App;
use crate::app::idempotency::{self, Claim, StoredAnswer};
use axum::body::{Body, Bytes};
use axum::extract::{FromRequest, Request, State};
use axum::http::{HeaderName, HeaderValue, Method, StatusCode, header};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use sha2::{Digest, Sha256};

/// The request header that names a retryable request.
pub const IDEMPOTENCY_KEY: HeaderName = HeaderName::from_static("idempotency-key");
/// The answer header that marks a replayed answer.
pub const IDEMPOTENCY_REPLAYED: HeaderName = HeaderName::from_static("idempotency-replayed");
/// The longest key, in bytes.
pub const MAX_KEY_BYTES: usize = 255;
/// The problem type of a key reused for another request.
pub const KEY_REUSED: &str = "urn:profeasm:problem:idempotency-key-reused";

/// What the middleware needs: the use cases and the body limit.
#[derive(Clone)]
pub struct Idempotency {
    app: App,
    max_body_bytes: usize,
}

impl Idempotency {
    /// The middleware's state.
    pub fn new(app: App, max_body_bytes: usize) -> Self {
        Idempotency {
            app,
            max_body_bytes,
        }
    }
}

/// Claims, replays or refuses POST requests that carry an `Idempotency-Key`; every other
/// request passes on untouched.
pub async fn replay(
    State(state): State<Idempotency>,
    request: Request,
    next: Next,
) -> Result<Response, ApiError> {
    if request.method() != Method::POST {
        return Ok(next.run(request).await);
    }
    let Some(key) = request.headers().get(&IDEMPOTENCY_KEY) else {
        return Ok(next.run(request).await);
    };
    let key = valid_key(key)?.to_string();
    let (parts, body) = request.into_parts();
    let body = read_body(&parts, body).await?;
    let hash = request_hash(&parts, &body);
    match idempotency::claim(&state.app, &key, &hash).await? {
        Claim::Claimed => {}
        Claim::Replay(answer) => return Ok(replayed(answer)),
        Claim::Reused => return Ok(key_reused()),
        Claim::Pending => {
            return Err(ApiError::Client {
                status: StatusCode::CONFLICT,
                detail: "a request with this Idempotency-Key is still being handled; retry"
                    .to_string(),
            });
        }
    }
    let mut guard = Claimed {
        app: state.app.clone(),
        key: Some(key),
    };
    let response = next.run(Request::from_parts(parts, Body::from(body))).await;
    if response.status().is_server_error() {
        guard.release().await;
        return Ok(response);
    }
    let (parts, body) = response.into_parts();
    let body = match axum::body::to_bytes(body, usize::MAX).await {
        Ok(body) => body,
        Err(error) => {
            guard.release().await;
            return Err(ApiError::internal(error));
        }
    };
    if body.len() > state.max_body_bytes {
        guard.release().await;
    } else {
        let text = |name: HeaderName| {
            parts
                .headers
                .get(name)
                .and_then(|v| v.to_str().ok())
                .map(str::to_string)
        };
        let answer = StoredAnswer {
            status: parts.status.as_u16(),
            content_type: text(header::CONTENT_TYPE),
            location: text(header::LOCATION),
            body: body.to_vec(),
        };
        let key = guard.key.take().expect("claimed");
        if let Err(error) = idempotency::complete(&state.app, &key, &answer).await {
            tracing::warn!(%error, "the answer of an idempotent request was not stored");
            guard.key = Some(key);
            guard.release().await;
        }
    }
    Ok(Response::from_parts(parts, Body::from(body)))
}

/// A claimed key that is released unless its answer was stored, also when the client hangs up
/// and the request's future is dropped.
struct Claimed {
    app: App,
    key: Option<String>,
}

impl Claimed {
    async fn release(&mut self) {
        if let Some(key) = self.key.take()
            && let Err(error) = idempotency::release(&self.app, &key).await
        {
            tracing::warn!(%error, "an idempotency key was not released");
        }
    }
}

impl Drop for Claimed {
    fn drop(&mut self) {
        if let Some(key) = self.key.take()
            && let Ok(runtime) = tokio::runtime::Handle::try_current()
        {
            let app = self.app.clone();
            runtime.spawn(async move {
                if let Err(error) = idempotency::release(&app, &key).await {
                    tracing::warn!(%error, "an idempotency key was not released");
                }
            });
        }
    }
}

/// The key, if it is 1–255 visible ASCII characters.
fn valid_key(value: &HeaderValue) -> Result<&str, ApiError> {
    let bytes = value.as_bytes();
    if bytes.is_empty() || bytes.len() > MAX_KEY_BYTES || !bytes.iter().all(u8::is_ascii_graphic) {
        return Err(ApiError::bad_request(format!(
            "Idempotency-Key must be 1 to {MAX_KEY_BYTES} visible ASCII characters"
        )));
    }
    Ok(value.to_str().expect("visible ASCII"))
}

/// The whole body through the `Bytes` extractor, so the router's body limit applies (413).
async fn read_body(parts: &axum::http::request::Parts, body: Body) -> Result<Bytes, ApiError> {
    let mut request = Request::new(body);
    *request.extensions_mut() = parts.extensions.clone();
    Ok(Bytes::from_request(request, &()).await?)
}

/// SHA-256 of the method, path, query, content type and body, each length-prefixed.
fn request_hash(parts: &axum::http::request::Parts, body: &[u8]) -> Vec<u8> {
    let mut hasher = Sha256::new();
    let content_type = parts
        .headers
        .get(header::CONTENT_TYPE)
        .map_or(&[][..], HeaderValue::as_bytes);
    for field in [
        parts.method.as_str().as_bytes(),
        parts.uri.path().as_bytes(),
        parts.uri.query().unwrap_or("").as_bytes(),
        content_type,
        body,
    ] {
        hasher.update((field.len() as u64).to_le_bytes());
        hasher.update(field);
    }
    hasher.finalize().to_vec()
}

/// A stored answer, marked as replayed.
fn replayed(answer: StoredAnswer) -> Response {
    let status = StatusCode::from_u16(answer.status).unwrap_or(StatusCode::OK);
    let mut response = (status, answer.body).into_response();
    let headers = response.headers_mut();
    headers.remove(header::CONTENT_TYPE);
    for (name, value) in [
        (header::CONTENT_TYPE, answer.content_type),
        (header::LOCATION, answer.location),
    ] {
        if let Some(value) = value.and_then(|v| HeaderValue::from_str(&v).ok()) {
            headers.insert(name, value);
        }
    }
    headers.insert(IDEMPOTENCY_REPLAYED, HeaderValue::from_static("true"));
    response
}

/// 422 `idempotency-key-reused`.
fn key_reused() -> Response {
    let problem = serde_json::json!({
        "type": KEY_REUSED,
        "title": "Unprocessable Entity",
        "status": 422,
        "detail": "this Idempotency-Key was used for a different request (method, path, query, content type or body); use a new key",
    });
    let mut response = (StatusCode::UNPROCESSABLE_ENTITY, axum::Json(problem)).into_response();
    response
        .headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
    response
}
