//! The bearer token that guards `/v1` and the web page when one is configured. Programs send
//! it as `Authorization: Bearer`; the web page's login form trades it for a session cookie,
//! which stands for it in the browser's safe requests (GET, HEAD) only: the page and what it
//! loads (figures, the job stream) read, and nothing a cookie comes with can change data.

use super::error::ApiError;
use crate::http::ServiceConfig;
use axum::extract::{Request, State};
use axum::http::header::{AUTHORIZATION, COOKIE};
use axum::http::{HeaderMap, HeaderValue, Method};
use axum::middleware::Next;
use axum::response::{IntoResponse, Redirect, Response};
use sha2::{Digest, Sha256};
use std::fmt::Write;
use std::sync::Arc;

/// The cookie the login form sets.
const SESSION_COOKIE: &str = "profeasm_session";

/// The configured token, if any, as the web page's handlers see it.
#[derive(Clone)]
pub struct Access(Arc<ServiceConfig>);

impl Access {
    /// What guards a service with this configuration.
    pub fn new(config: Arc<ServiceConfig>) -> Self {
        Access(config)
    }

    /// Whether a token is needed at all.
    pub fn needs_token(&self) -> bool {
        self.0.token.is_some()
    }

    /// Whether the request carries the token: as a bearer token, or for GET and HEAD as the
    /// session cookie.
    fn admits(&self, method: &Method, headers: &HeaderMap) -> bool {
        let Some(expected) = &self.0.token else {
            return true;
        };
        let bearer = headers
            .get(AUTHORIZATION)
            .and_then(|value| value.to_str().ok())
            .and_then(|value| value.strip_prefix("Bearer "));
        if bearer.is_some_and(|token| same_secret(token, expected)) {
            return true;
        }
        let safe = method == Method::GET || method == Method::HEAD;
        safe && session_cookie(headers).is_some_and(|digest| digest == session_value(expected))
    }

    /// The `Set-Cookie` of a session for `token`, or `None` when it is not the token.
    pub fn sign_in(&self, token: &str) -> Option<HeaderValue> {
        let expected = self.0.token.as_deref()?;
        same_secret(token, expected).then(|| {
            cookie(&format!(
                "{SESSION_COOKIE}={}; Path=/; HttpOnly; SameSite=Strict",
                session_value(expected)
            ))
        })
    }

    /// The `Set-Cookie` that ends the browser's session.
    pub fn sign_out() -> HeaderValue {
        cookie(&format!(
            "{SESSION_COOKIE}=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0"
        ))
    }
}

fn cookie(text: &str) -> HeaderValue {
    HeaderValue::from_str(text).expect("a cookie of ASCII letters, digits and punctuation")
}

/// The session cookie's value for a token: its SHA-256 in hex, so the browser never holds the
/// token itself and any token fits a cookie's characters.
fn session_value(token: &str) -> String {
    Sha256::digest(token)
        .iter()
        .fold(String::with_capacity(64), |mut hex, byte| {
            write!(hex, "{byte:02x}").expect("writing to a String");
            hex
        })
}

/// The session cookie's value among the request's cookies.
fn session_cookie(headers: &HeaderMap) -> Option<&str> {
    headers
        .get_all(COOKIE)
        .iter()
        .filter_map(|value| value.to_str().ok())
        .flat_map(|value| value.split(';'))
        .find_map(|pair| pair.trim().strip_prefix(SESSION_COOKIE)?.strip_prefix('='))
}

/// With a configured token, lets a request through only if it carries it.
pub async fn require_token(
    State(access): State<Access>,
    request: Request,
    next: Next,
) -> Result<Response, ApiError> {
    if !access.admits(request.method(), request.headers()) {
        return Err(ApiError::Unauthorized);
    }
    Ok(next.run(request).await)
}

/// As [`require_token`] for the web page's own pages: without the token, the browser is sent
/// to the login form, which brings it back here.
pub async fn require_session(
    State(access): State<Access>,
    request: Request,
    next: Next,
) -> Response {
    if access.admits(request.method(), request.headers()) {
        return next.run(request).await;
    }
    let back = request.uri().path_and_query().map_or("/", |p| p.as_str());
    let query = url::form_urlencoded::Serializer::new(String::new())
        .append_pair("next", back)
        .finish();
    Redirect::to(&format!("/login?{query}")).into_response()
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
    use super::*;

    #[test]
    fn only_the_same_secret_matches() {
        assert!(same_secret("secret", "secret"));
        assert!(!same_secret("secret", "secreT"));
        assert!(!same_secret("secret", "secret2"));
        assert!(!same_secret("", "secret"));
    }

    #[test]
    fn the_session_cookie_is_found_among_others() {
        let mut headers = HeaderMap::new();
        headers.append(COOKIE, HeaderValue::from_static("a=1; profeasm_sessionx=2"));
        headers.append(
            COOKIE,
            HeaderValue::from_static("b=3;  profeasm_session=abc ; c=4"),
        );
        assert_eq!(session_cookie(&headers), Some("abc"));
        assert_eq!(session_cookie(&HeaderMap::new()), None);
    }
}
