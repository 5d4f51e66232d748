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
    /// The database failed in a way that may pass if the request is tried again: it could
    /// not be reached, a lock or statement timed out, a transaction lost a race
    /// ([`crate::storage::is_transient`]). Its cause is logged, never shown.
    #[error(
        "the database is unavailable right now; retry in a few seconds (a POST with an Idempotency-Key is safe to retry)"
    )]
    Unavailable(#[source] Box<dyn std::error::Error + Send + Sync>),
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
    /// Classifies a storage failure, wrapped with the operation that failed
    /// ([`StorageFailure`]): where `?` met it, in which use case.
    #[track_caller]
    fn from(error: sqlx::Error) -> Self {
        let failure = StorageFailure::here(error);
        if crate::storage::is_disk_full(&failure.cause) {
            tracing::error!(error = %failure, "the database's disk is full");
            Self::InsufficientStorage
        } else if crate::storage::is_transient(&failure.cause) {
            Self::Unavailable(Box::new(failure))
        } else {
            Self::Internal(Box::new(failure))
        }
    }
}

/// A storage result whose UNIQUE-constraint failure is the client's conflict (a name that is
/// taken), told by `detail`; any other failure converts as `?` would.
pub(crate) trait OrConflict<T> {
    /// The result, with a unique violation as [`Error::Conflict`].
    fn or_conflict(self, detail: impl FnOnce() -> String) -> Result<T>;
}

impl<T> OrConflict<T> for std::result::Result<T, sqlx::Error> {
    #[track_caller]
    fn or_conflict(self, detail: impl FnOnce() -> String) -> Result<T> {
        match self {
            Ok(value) => Ok(value),
            Err(error) if crate::storage::is_unique_violation(&error) => {
                Err(Error::Conflict(detail()))
            }
            Err(error) => Err(Error::from(error)),
        }
    }
}

/// A storage error with the operation that failed, for the log: the use case's span (each
/// use case is `#[tracing::instrument]`ed, so its module and name) and the source line that
/// met the error, which the conversion of `?` records, so no query needs wrapping by hand.
/// Its text has the database's own (not as a `source`, so it is written once however the
/// error is shown).
#[derive(Debug, thiserror::Error)]
#[error("storage failed in {operation} at {location}: {cause}")]
pub struct StorageFailure {
    /// The use case, as `module::function`, or "no use case" outside of one.
    pub operation: String,
    /// Where the error was met.
    pub location: &'static std::panic::Location<'static>,
    /// What the database said.
    pub cause: sqlx::Error,
}

impl StorageFailure {
    /// The failure, where the callers marked `#[track_caller]` were called from, in the
    /// current span.
    #[track_caller]
    fn here(cause: sqlx::Error) -> Self {
        let operation = tracing::Span::current().metadata().map_or_else(
            || "no use case".to_string(),
            |span| {
                let module = span.module_path().unwrap_or_default();
                let module = module.strip_prefix("profeasm::").unwrap_or(module);
                format!("{module}::{}", span.name())
            },
        );
        StorageFailure {
            operation,
            location: std::panic::Location::caller(),
            cause,
        }
    }
}

impl From<tokio::task::JoinError> for Error {
    fn from(error: tokio::task::JoinError) -> Self {
        Self::internal(error)
    }
}
