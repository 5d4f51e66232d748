//! Validators for what clients fetch again and again (the contract, the figures): a weak
//! `ETag` from the body's digest, and 304 Not Modified when `If-None-Match` names it. Weak,
//! because response compression changes the bytes but not what they mean.

use axum::body::Bytes;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use sha2::{Digest, Sha256};
use std::fmt::Write;
use std::sync::OnceLock;

/// `body` as `media_type` with its ETag, or 304 without a body when the client holds it.
pub fn tagged(request: &HeaderMap, media_type: &'static str, body: impl Into<Bytes>) -> Response {
    let body = body.into();
    let tag = tag_of(&body);
    answer(request, media_type, &tag, body)
}

/// A body compiled into the binary, whose ETag is worked out on first use only (the Swagger
/// UI bundle is 1.7 MB).
pub struct Fixed {
    media_type: &'static str,
    body: &'static [u8],
    tag: OnceLock<String>,
}

impl Fixed {
    /// `body`, served as `media_type`.
    pub const fn new(media_type: &'static str, body: &'static [u8]) -> Self {
        Fixed {
            media_type,
            body,
            tag: OnceLock::new(),
        }
    }

    /// As [`tagged`] answers it.
    pub fn respond(&self, request: &HeaderMap) -> Response {
        let tag = self.tag.get_or_init(|| tag_of(self.body));
        answer(request, self.media_type, tag, Bytes::from_static(self.body))
    }
}

/// The weak ETag of `body`: the first 16 bytes of its SHA-256, in hex.
fn tag_of(body: &[u8]) -> String {
    let digest = Sha256::digest(body);
    let mut tag = String::from("W/\"");
    for byte in &digest[..16] {
        write!(tag, "{byte:02x}").expect("writing to a String");
    }
    tag.push('"');
    tag
}

/// `body` with its ETag `tag`, or 304 when the request holds that tag.
fn answer(request: &HeaderMap, media_type: &'static str, tag: &str, body: Bytes) -> Response {
    let etag = HeaderValue::from_str(tag).expect("hex digits are a header value");
    if held(request, tag) {
        return (StatusCode::NOT_MODIFIED, [(header::ETAG, etag)]).into_response();
    }
    (
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(media_type)),
            (header::ETAG, etag),
        ],
        body,
    )
        .into_response()
}

/// Whether `If-None-Match` is `*` or lists `tag`, compared weakly (RFC 9110 §13.1.2).
fn held(request: &HeaderMap, tag: &str) -> bool {
    let opaque = |t: &str| {
        let t = t.trim();
        t.strip_prefix("W/").unwrap_or(t).to_owned()
    };
    let ours = opaque(tag);
    request
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|value| value.to_str().ok())
        .flat_map(|value| value.split(','))
        .any(|listed| listed.trim() == "*" || opaque(listed) == ours)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn asking(if_none_match: &str) -> HeaderMap {
        let mut headers = HeaderMap::new();
        headers.insert(header::IF_NONE_MATCH, if_none_match.parse().unwrap());
        headers
    }

    #[test]
    fn the_tag_a_client_holds_gets_304_and_any_other_the_body() {
        let first = tagged(&HeaderMap::new(), "image/svg+xml", "<svg/>");
        assert_eq!(first.status(), StatusCode::OK);
        let tag = first.headers()[header::ETAG].to_str().unwrap().to_owned();
        assert!(tag.starts_with("W/\"") && tag.len() == 3 + 32 + 1, "{tag}");
        let strong = tag.trim_start_matches("W/");
        for held in [tag.as_str(), strong, &format!("\"other\", {tag}"), "*"] {
            let again = tagged(&asking(held), "image/svg+xml", "<svg/>");
            assert_eq!(again.status(), StatusCode::NOT_MODIFIED, "{held}");
            assert_eq!(again.headers()[header::ETAG], tag.as_str());
        }
        let changed = tagged(&asking(&tag), "image/svg+xml", "<svg></svg>");
        assert_eq!(changed.status(), StatusCode::OK);
        assert_ne!(changed.headers()[header::ETAG], tag.as_str());
    }
}
