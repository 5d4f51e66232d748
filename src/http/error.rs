//! The one error type of the API. Every failure, extractor rejections included, leaves as an
//! RFC 9457 `application/problem+json` document; a 500 says nothing about its cause, which goes
//! to the log instead.

use crate::domain::RecordingKey;
use axum::extract::rejection::{BytesRejection, JsonRejection, PathRejection, QueryRejection};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

pub const PROBLEM_JSON: &str = "application/problem+json";

#[derive(Debug, Serialize, Clone, PartialEq)]
pub struct FieldError {
    /// JSON Pointer (RFC 6901) into the request; a CSV upload's query parameters count as its
    /// top-level members, and "" is the whole body.
    pub pointer: String,
    pub detail: String,
}

#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// A client error described by its status and a sentence.
    #[error("{detail}")]
    Client { status: StatusCode, detail: String },
    /// Input that parsed but breaks the rules, field by field (422).
    #[error("{}", describe_fields(.0))]
    Invalid(Vec<FieldError>),
    /// Predictions need recordings the robot does not have (422), all of them listed.
    #[error("{} recordings are missing", .0.len())]
    MissingRecordings(Vec<RecordingKey>),
    #[error("a valid bearer token is required")]
    Unauthorized,
    /// A path that serves fewer methods than its route pattern (405 with our own Allow).
    #[error("this path serves only {allow}")]
    MethodNotAllowed { allow: &'static str },
    #[error("internal error: {0}")]
    Internal(#[source] Box<dyn std::error::Error + Send + Sync>),
}

pub type ApiResult<T> = Result<T, ApiError>;

fn describe_fields(errors: &[FieldError]) -> String {
    let shown: Vec<String> = errors
        .iter()
        .take(5)
        .map(|e| {
            if e.pointer.is_empty() {
                e.detail.clone()
            } else {
                format!("{}: {}", e.pointer, e.detail)
            }
        })
        .collect();
    let more = errors.len().saturating_sub(shown.len());
    let mut text = shown.join("; ");
    if more > 0 {
        text.push_str(&format!("; and {more} more (see errors)"));
    }
    text
}

impl ApiError {
    pub fn bad_request(detail: impl Into<String>) -> Self {
        Self::Client {
            status: StatusCode::BAD_REQUEST,
            detail: detail.into(),
        }
    }
    pub fn not_found(detail: impl Into<String>) -> Self {
        Self::Client {
            status: StatusCode::NOT_FOUND,
            detail: detail.into(),
        }
    }
    pub fn conflict(detail: impl Into<String>) -> Self {
        Self::Client {
            status: StatusCode::CONFLICT,
            detail: detail.into(),
        }
    }
    pub fn unsupported_media_type(detail: impl Into<String>) -> Self {
        Self::Client {
            status: StatusCode::UNSUPPORTED_MEDIA_TYPE,
            detail: detail.into(),
        }
    }
    /// One invalid field.
    pub fn invalid(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Self::Invalid(vec![FieldError {
            pointer: pointer.into(),
            detail: detail.into(),
        }])
    }
    pub fn internal(error: impl Into<Box<dyn std::error::Error + Send + Sync>>) -> Self {
        Self::Internal(error.into())
    }

    pub fn status(&self) -> StatusCode {
        match self {
            Self::Client { status, .. } => *status,
            Self::Invalid(_) | Self::MissingRecordings(_) => StatusCode::UNPROCESSABLE_ENTITY,
            Self::Unauthorized => StatusCode::UNAUTHORIZED,
            Self::MethodNotAllowed { .. } => StatusCode::METHOD_NOT_ALLOWED,
            Self::Internal(_) => StatusCode::INTERNAL_SERVER_ERROR,
        }
    }
}

/// The problem document; `errors` and `missing` are extension members.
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
}

/// A problem type per status, refined where clients need to tell cases apart.
fn problem_type(error: &ApiError, status: StatusCode) -> String {
    let slug = match error {
        ApiError::Invalid(_) => "invalid-input".to_string(),
        ApiError::MissingRecordings(_) => "missing-recordings".to_string(),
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
        let detail = match &self {
            Self::Internal(source) => {
                tracing::error!(error = %error_chain(source.as_ref()), "request failed");
                "the server failed to answer; the cause is in its log".to_string()
            }
            other => other.to_string(),
        };
        let problem = Problem {
            type_: problem_type(&self, status),
            title: status.canonical_reason().unwrap_or("Error"),
            status: status.as_u16(),
            detail,
            errors: match &self {
                Self::Invalid(errors) => Some(errors),
                _ => None,
            },
            missing: match &self {
                Self::MissingRecordings(missing) => Some(missing),
                _ => None,
            },
        };
        let mut response = (status, axum::Json(problem)).into_response();
        response
            .headers_mut()
            .insert(header::CONTENT_TYPE, HeaderValue::from_static(PROBLEM_JSON));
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

impl From<sqlx::Error> for ApiError {
    fn from(error: sqlx::Error) -> Self {
        Self::internal(error)
    }
}

impl From<tokio::task::JoinError> for ApiError {
    fn from(error: tokio::task::JoinError) -> Self {
        Self::internal(error)
    }
}

/// Turns an axum extractor rejection into our format, keeping its status and its message.
fn rejected(status: StatusCode, body_text: String) -> ApiError {
    let detail = if status == StatusCode::PAYLOAD_TOO_LARGE {
        "the request body is larger than the server accepts (see PROFEASM_MAX_BODY_BYTES)"
            .to_string()
    } else {
        body_text
    };
    ApiError::Client { status, detail }
}

macro_rules! from_rejection {
    ($($rejection:ty),+) => {
        $(impl From<$rejection> for ApiError {
            fn from(rejection: $rejection) -> Self {
                rejected(rejection.status(), rejection.body_text())
            }
        })+
    };
}

from_rejection!(JsonRejection, QueryRejection, PathRejection, BytesRejection);
