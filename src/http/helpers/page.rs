//! What every page of the web page shares: the layout (its style and script are compiled in,
//! so nothing is fetched from elsewhere) and errors shown as a page rather than as
//! problem+json.

use super::error::ApiError;
use crate::app::error::Error;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use maud::{DOCTYPE, Markup, PreEscaped, html};
use profeasm_core::domain::RecordingKey;

const STYLE: &str = include_str!("../../../web/page.css");
const SCRIPT: &str = include_str!("../../../web/page.js");

/// A page, as every handler of the web page answers it.
pub type PageResult = Result<Page, PageError>;

/// A rendered page and its status.
pub struct Page {
    status: StatusCode,
    html: Markup,
}

impl Page {
    /// `main` under the site's header, titled `title`; with `sign_out` the header offers to
    /// end the browser's session.
    pub fn new(title: &str, sign_out: bool, main: Markup) -> Self {
        Page::with_status(StatusCode::OK, title, sign_out, main)
    }

    /// As [`Page::new`], answered with `status`.
    pub fn with_status(status: StatusCode, title: &str, sign_out: bool, main: Markup) -> Self {
        let html = html! {
            (DOCTYPE)
            html lang="en" {
                head {
                    meta charset="utf-8";
                    meta name="viewport" content="width=device-width, initial-scale=1";
                    title { (title) " · ProFeaSM" }
                    style { (PreEscaped(STYLE)) }
                }
                body {
                    header {
                        a.brand href="/" { "ProFeaSM" }
                        span.tagline { "fall prediction for new sequences of motions" }
                        nav {
                            a href="/" { "Robots" }
                            a href="/docs" { "API reference" }
                            @if sign_out {
                                form method="post" action="/logout" {
                                    button type="submit" { "Log out" }
                                }
                            }
                        }
                    }
                    main { (main) }
                    script { (PreEscaped(SCRIPT)) }
                }
            }
        };
        Page { status, html }
    }
}

impl IntoResponse for Page {
    fn into_response(self) -> Response {
        (
            self.status,
            [(header::CONTENT_TYPE, "text/html; charset=utf-8")],
            self.html.into_string(),
        )
            .into_response()
    }
}

/// A request the page could not answer, shown as a page with the API's status and words.
pub struct PageError(ApiError);

impl<E: Into<ApiError>> From<E> for PageError {
    fn from(error: E) -> Self {
        PageError(error.into())
    }
}

impl IntoResponse for PageError {
    fn into_response(self) -> Response {
        let status = self.0.status();
        let title = status.canonical_reason().unwrap_or("Error");
        let main = html! {
            h1 { (status.as_u16()) " " (title) }
            (explain(&self.0))
            p { a href="/" { "Back to the robots" } }
        };
        Page::with_status(status, title, false, main).into_response()
    }
}

/// What went wrong, in the API's words (a server failure's cause goes to the log only), with
/// the fields or recordings it names.
pub fn explain(error: &ApiError) -> Markup {
    html! {
        @match error {
            ApiError::App(Error::Invalid(errors)) => ul.problem {
                @for e in errors { li { (e.detail) } }
            },
            ApiError::App(Error::MissingRecordings(missing)) => {
                p.problem { (error.public_detail()) }
                ul.problem { @for key in missing { li { (recording_name(key)) } } }
            },
            _ => p.problem { (error.public_detail()) },
        }
    }
}

/// A recording key as the paper writes it: `single_P`, `startSingle_P`, `interpolation_{P,Q}`.
pub fn recording_name(key: &RecordingKey) -> String {
    match key {
        RecordingKey::Single { primitive } => format!("single_{primitive}"),
        RecordingKey::StartSingle { primitive } => format!("startSingle_{primitive}"),
        RecordingKey::Interpolation { from, to } => format!("interpolation_{{{from},{to}}}"),
    }
}
