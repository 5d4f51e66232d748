//! The bearer token that guards `/v1` when one is configured.

use super::error::ApiError;
use crate::http::ServiceConfig;
use axum::extract::{Request, State};
use axum::http::header::AUTHORIZATION;
use axum::middleware::Next;
use axum::response::Response;
use sha2::{Digest, Sha256};
use std::sync::Arc;

/// With a configured token, lets a request through only if it carries it as a bearer token.
pub async fn require_token(
    State(config): State<Arc<ServiceConfig>>,
    request: Request,
    next: Next,
) -> Result<Response, ApiError> {
    if let Some(expected) = &config.token {
        let presented = request
            .headers()
            .get(AUTHORIZATION)
            .and_then(|value| value.to_str().ok())
            .and_then(|value| value.strip_prefix("Bearer "));
        if !presented.is_some_and(|token| same_secret(token, expected)) {
            return Err(ApiError::Unauthorized);
        }
    }
    Ok(next.run(request).await)
}

/// Compares the SHA-256 digests of the two, without an early exit: neither how much of a
/// guess was right nor how long the token is shows in the time it takes.
fn same_secret(presented: &str, expected: &str) -> bool {
    let (a, b) = (Sha256::digest(presented), Sha256::digest(expected));
    a.iter()
        .zip(b.iter())
        .fold(0u8, |acc, (x, y)| acc | (x ^ y))
        == 0
}

#[cfg(test)]
mod tests {
    #[test]
    fn only_the_same_secret_matches() {
        assert!(super::same_secret("secret", "secret"));
        assert!(!super::same_secret("secret", "secreT"));
        assert!(!super::same_secret("secret", "secret2"));
        assert!(!super::same_secret("", "secret"));
    }
}
