//! The one error type of the API. Every failure, the use cases' [`app::error::Error`] and
//! extractor rejections included, leaves as an RFC 9457 `application/problem+json` document; a
//! 500 says nothing about its cause, which goes to the log instead.

use crate::app::{self, error::FieldError};
use axum::extract::rejection::{
    BytesRejection, FormRejection, JsonRejection, PathRejection, QueryRejection,
};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use profeasm_core::domain::RecordingKey;
use serde::Serialize;

/// The media type of every error answer.
pub const PROBLEM_JSON: &str = "application/problem+json";

/// The `Retry-After` of a 503: long enough for a lock wait or a reconnection to end, short
/// enough that a client's retry is not held up needlessly.
pub const RETRY_AFTER_SECONDS: &str = "5";

/// Why a request failed, as the HTTP layer answers it.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// A client error described by its status and a sentence.
    #[error("{detail}")]
    Client { status: StatusCode, detail: String },
    /// What a use case refused or failed with.
    #[error(transparent)]
    App(#[from] app::error::Error),
    /// No or a wrong bearer token (401).
    #[error("a valid bearer token is required")]
    Unauthorized,
    /// A path that serves fewer methods than its route pattern (405 with our own Allow).
    #[error("this path serves only {allow}")]
    MethodNotAllowed {
        /// The methods it does serve, for the Allow header.
        allow: &'static str,
    },
}

/// What every handler returns.
pub type ApiResult<T> = Result<T, ApiError>;

impl ApiError {
    /// A malformed request (400).
    pub fn bad_request(detail: impl Into<String>) -> Self {
        Self::Client {
            status: StatusCode::BAD_REQUEST,
            detail: detail.into(),
        }
    }
    /// No such resource (404).
    pub fn not_found(detail: impl Into<String>) -> Self {
        Self::Client {
            status: StatusCode::NOT_FOUND,
            detail: detail.into(),
        }
    }
    /// A body this endpoint does not read (415).
    pub fn unsupported_media_type(detail: impl Into<String>) -> Self {
        Self::Client {
            status: StatusCode::UNSUPPORTED_MEDIA_TYPE,
            detail: detail.into(),
        }
    }
    /// A failure that is not the client's (500).
    pub fn internal(error: impl Into<Box<dyn std::error::Error + Send + Sync>>) -> Self {
        Self::App(app::error::Error::internal(error))
    }

    /// What the client is told: the error's sentence, except that a server failure's cause
    /// goes to the log (logged here) and the client reads only that there was one.
    pub fn public_detail(&self) -> String {
        match self {
            Self::App(app::error::Error::Internal(source)) => {
                tracing::error!(error = %error_chain(source.as_ref()), "request failed");
                "the server failed to answer; the cause is in its log".to_string()
            }
            Self::App(error @ app::error::Error::Unavailable(source)) => {
                tracing::warn!(error = %error_chain(source.as_ref()), "request failed: the database is unavailable");
                error.to_string()
            }
            other => other.to_string(),
        }
    }

    /// The status it answers with.
    pub fn status(&self) -> StatusCode {
        use app::error::Error as E;
        match self {
            Self::Client { status, .. } => *status,
            Self::App(E::NotFound(_)) => StatusCode::NOT_FOUND,
            Self::App(E::Conflict(_)) => StatusCode::CONFLICT,
            Self::App(E::Invalid(_) | E::MissingRecordings(_) | E::Choose { .. }) => {
                StatusCode::UNPROCESSABLE_ENTITY
            }
            Self::App(E::Internal(_)) => StatusCode::INTERNAL_SERVER_ERROR,
            Self::App(E::Unavailable(_)) => StatusCode::SERVICE_UNAVAILABLE,
            Self::App(E::InsufficientStorage) => StatusCode::INSUFFICIENT_STORAGE,
            Self::Unauthorized => StatusCode::UNAUTHORIZED,
            Self::MethodNotAllowed { .. } => StatusCode::METHOD_NOT_ALLOWED,
        }
    }
}

/// The problem document; `errors`, `missing` and `candidates` are extension members.
#[derive(Serialize)]
struct Problem<'a> {
    #[serde(rename = "type")]
    type_: String,
    title: &'a str,
    status: u16,
    detail: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    errors: Option<&'a [FieldError]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    missing: Option<&'a [RecordingKey]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    candidates: Option<&'a serde_json::Value>,
}

/// A problem type per status, refined where clients need to tell cases apart.
fn problem_type(error: &ApiError, status: StatusCode) -> String {
    let slug = match error {
        ApiError::App(app::error::Error::Invalid(_)) => "invalid-input".to_string(),
        ApiError::App(app::error::Error::MissingRecordings(_)) => "missing-recordings".to_string(),
        ApiError::App(app::error::Error::Choose { .. }) => "several-motions".to_string(),
        _ => status
            .canonical_reason()
            .unwrap_or("error")
            .to_ascii_lowercase()
            .replace(' ', "-"),
    };
    format!("urn:profeasm:problem:{slug}")
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let status = self.status();
        let detail = self.public_detail();
        let problem = Problem {
            type_: problem_type(&self, status),
            title: status.canonical_reason().unwrap_or("Error"),
            status: status.as_u16(),
            detail,
            errors: match &self {
                Self::App(app::error::Error::Invalid(errors)) => Some(errors),
                _ => None,
            },
            missing: match &self {
                Self::App(app::error::Error::MissingRecordings(missing)) => Some(missing),
                _ => None,
            },
            candidates: match &self {
                Self::App(app::error::Error::Choose { candidates, .. }) => Some(candidates),
                _ => None,
            },
        };
        let mut response = (status, axum::Json(problem)).into_response();
        response
            .headers_mut()
            .insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
        // Every 503 (the database unavailable, a request timed out) passes if retried.
        if status == StatusCode::SERVICE_UNAVAILABLE {
            response.headers_mut().insert(
                header::RETRY_AFTER,
                HeaderValue::from_static(RETRY_AFTER_SECONDS),
            );
        }
        if status == StatusCode::UNAUTHORIZED {
            response
                .headers_mut()
                .insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
        }
        // The router adds its own Allow only where the response has none.
        if let Self::MethodNotAllowed { allow } = self {
            response
                .headers_mut()
                .insert(header::ALLOW, HeaderValue::from_static(allow));
        }
        response
    }
}

fn error_chain(error: &(dyn std::error::Error + 'static)) -> String {
    let mut text = error.to_string();
    let mut source = error.source();
    while let Some(cause) = source {
        text.push_str(": ");
        text.push_str(&cause.to_string());
        source = cause.source();
    }
    text
}

/// Turns an axum extractor rejection into our format, keeping its status and its message (a
/// 413's is completed with the limit by `limits::name_the_body_limit`).
macro_rules! from_rejection {
    ($($rejection:ty),+) => {
        $(impl From<$rejection> for ApiError {
            fn from(rejection: $rejection) -> Self {
                ApiError::Client {
                    status: rejection.status(),
                    detail: rejection.body_text(),
                }
            }
        })+
    };
}

from_rejection!(
    JsonRejection,
    QueryRejection,
    PathRejection,
    BytesRejection,
    FormRejection
);
