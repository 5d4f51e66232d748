//! `/login` and `/logout`: the form that takes the token, and the session cookie.

use crate::http::helpers::auth::Access;
use crate::http::helpers::extract::{Form, Query};
use crate::http::helpers::page::Page;
use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Redirect, Response};
use maud::html;
use serde::Deserialize;

/// Where to go after logging in: a path of this site, or `/`.
fn local_path(next: Option<&str>) -> &str {
    next.filter(|path| path.starts_with('/') && !path.starts_with("//") && !path.contains('\\'))
        .unwrap_or("/")
}

/// The login form's query.
#[derive(Debug, Deserialize)]
pub struct LoginQuery {
    next: Option<String>,
}

fn login_page(access: &Access, next: &str, status: StatusCode, problem: Option<&str>) -> Page {
    let main = html! {
        h1 { "Log in" }
        @if access.needs_token() {
            p { "This service needs its token. It is kept for this browser session only, as a cookie the page's own reads carry." }
            @if let Some(problem) = problem { p.problem { (problem) } }
            form.login method="post" action="/login" {
                input type="hidden" name="next" value=(next);
                label { "Token " input type="password" name="token" autocomplete="current-password" required autofocus; }
                button type="submit" { "Log in" }
            }
        } @else {
            p { "This service needs no token. " a href=(next) { "Go on" } }
        }
    };
    Page::with_status(status, "Log in", false, main)
}

/// `GET /login`: the token field.
pub async fn login_form(State(access): State<Access>, Query(query): Query<LoginQuery>) -> Page {
    login_page(
        &access,
        local_path(query.next.as_deref()),
        StatusCode::OK,
        None,
    )
}

/// The login form's fields.
#[derive(Debug, Deserialize)]
pub struct LoginFields {
    token: String,
    next: Option<String>,
}

/// `POST /login`: the token for a session cookie, then back where the browser was going.
pub async fn login(State(access): State<Access>, Form(fields): Form<LoginFields>) -> Response {
    let next = local_path(fields.next.as_deref());
    if !access.needs_token() {
        return Redirect::to(next).into_response();
    }
    match access.sign_in(&fields.token) {
        Some(cookie) => ([(header::SET_COOKIE, cookie)], Redirect::to(next)).into_response(),
        None => login_page(
            &access,
            next,
            StatusCode::UNAUTHORIZED,
            Some("That is not this service's token."),
        )
        .into_response(),
    }
}

/// `POST /logout`: ends the browser's session.
pub async fn logout() -> Response {
    (
        [(header::SET_COOKIE, Access::sign_out())],
        Redirect::to("/login"),
    )
        .into_response()
}
