//! The application's one error type: what a use case can answer besides its result. The HTTP
//! layer maps each variant to a status and a problem document; the command line prints it.

use profeasm_core::domain::RecordingKey;
use serde::Serialize;

/// One rule an input broke, addressed by a JSON Pointer (RFC 6901) into the input as the
/// client sent it; a file upload's query parameters count as its top-level members, and ""
/// is the whole input.
#[derive(Debug, Serialize, Clone, PartialEq)]
pub struct FieldError {
    /// Where in the input.
    pub pointer: String,
    /// What is wrong there, as a sentence.
    pub detail: String,
}

/// Why a use case did not do what it was asked.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// What the input names does not exist (a robot, a primitive, a job, …).
    #[error("{0}")]
    NotFound(String),
    /// The request contradicts what is stored (a name taken, a job finished, a limit reached).
    #[error("{0}")]
    Conflict(String),
    /// Input that parsed but breaks the rules, field by field.
    #[error("{}", describe_fields(.0))]
    Invalid(Vec<FieldError>),
    /// A file holds several motions, and the request chose none or not one of them: every
    /// one is described in `candidates`, for a query parameter (named in `detail`) to pick.
    #[error("{detail}")]
    Choose {
        /// What is wrong, as a sentence.
        detail: String,
        /// Every motion of the file, as the format describes them.
        candidates: serde_json::Value,
    },
    /// A batch needs recordings the robot does not have, all of them listed.
    #[error("{} recordings are missing", .0.len())]
    MissingRecordings(Vec<RecordingKey>),
    /// The disk under the database is full: nothing was written, reads still work.
    #[error(
        "the server's disk is full, so nothing was stored; reads still work. Free space on the database's volume (or delete recordings, trials or robots), then retry"
    )]
    InsufficientStorage,
    /// Anything else: a database or thread-pool failure, a bug. Its cause is logged, never shown.
    #[error("internal error: {0}")]
    Internal(#[source] Box<dyn std::error::Error + Send + Sync>),
}

/// What every use case returns.
pub type Result<T> = std::result::Result<T, Error>;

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

impl Error {
    /// One invalid field.
    pub fn invalid(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Self::Invalid(vec![FieldError {
            pointer: pointer.into(),
            detail: detail.into(),
        }])
    }

    /// Every error collected while checking an input, or `Ok` when there is none.
    pub fn check(errors: Vec<FieldError>) -> Result<()> {
        if errors.is_empty() {
            Ok(())
        } else {
            Err(Self::Invalid(errors))
        }
    }

    /// Wraps a failure that is not the client's.
    pub fn internal(error: impl Into<Box<dyn std::error::Error + Send + Sync>>) -> Self {
        Self::Internal(error.into())
    }
}

impl From<sqlx::Error> for Error {
    fn from(error: sqlx::Error) -> Self {
        if crate::storage::is_disk_full(&error) {
            tracing::error!(%error, "the database's disk is full");
            Self::InsufficientStorage
        } else {
            Self::internal(error)
        }
    }
}

impl From<tokio::task::JoinError> for Error {
    fn from(error: tokio::task::JoinError) -> Self {
        Self::internal(error)
    }
}
