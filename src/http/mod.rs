//! The HTTP layer: routing, and thin handlers (one module per resource under [`handlers`])
//! that extract the request, call one use case of [`crate::app`], and shape its answer. What
//! handlers share lives in [`helpers`]; handlers never import each other.

pub mod handlers;
pub mod helpers;

use crate::app::{self, App, Pool};
use crate::metrics::Metrics;
use axum::Router;
use axum::extract::{DefaultBodyLimit, FromRef};
use axum::handler::Handler;
use axum::http::{HeaderValue, Method, header};
use axum::routing::{MethodFilter, on};
use handlers::{
    docs, evaluations, experiments, figures, jobs, meta, predictions, primitives, recordings,
    repairs, robots, searches, simulations, trials, web,
};
use helpers::telemetry::RequestIds;
use helpers::{auth, limits, telemetry};
use std::sync::Arc;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::compression::CompressionLayer;
use tower_http::cors::{AllowOrigin, CorsLayer};
use tower_http::decompression::RequestDecompressionLayer;

/// Settings of the HTTP service and of the use cases behind it.
#[derive(Debug, Clone)]
pub struct ServiceConfig {
    /// When set, every `/v1` request needs `Authorization: Bearer <token>`.
    pub token: Option<String>,
    /// Larger request bodies are refused with 413.
    pub max_body_bytes: usize,
    /// A handler that takes longer is answered 503; its open transaction rolls back.
    pub request_timeout: std::time::Duration,
    /// Requests with a body over 1 MiB handled at once (more wait), so concurrent uploads
    /// hold at most this many bodies of up to `max_body_bytes`.
    pub max_large_uploads: usize,
    /// Browser origins allowed to call the API (CORS); none by default, `*` for any.
    pub cors_origins: Vec<HeaderValue>,
    /// The use cases' own settings.
    pub app: app::Config,
}

/// How long a handler may take by default.
pub const DEFAULT_REQUEST_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(60);

/// The largest request body by default: 16 MiB.
pub const DEFAULT_MAX_BODY_BYTES: usize = 16 * 1024 * 1024;

impl Default for ServiceConfig {
    fn default() -> Self {
        ServiceConfig {
            token: None,
            max_body_bytes: DEFAULT_MAX_BODY_BYTES,
            request_timeout: DEFAULT_REQUEST_TIMEOUT,
            max_large_uploads: 2 * app::cores(),
            cors_origins: Vec::new(),
            app: app::Config::default(),
        }
    }
}

/// What the router shares with every handler; handlers extract the part they need
/// ([`App`]; the auth middleware takes the configuration, the telemetry the request ids and
/// the metrics).
#[derive(Clone)]
pub struct AppState {
    /// The use cases.
    pub app: App,
    config: Arc<ServiceConfig>,
    request_ids: Arc<RequestIds>,
    large_uploads: Arc<tokio::sync::Semaphore>,
}

impl AppState {
    /// The state of a service whose simulation workers the caller starts
    /// ([`crate::worker::Workers::start`] through [`App::workers`]).
    pub fn new(db: Pool, config: ServiceConfig) -> Self {
        AppState {
            app: App::new(db, config.app.clone()),
            large_uploads: Arc::new(tokio::sync::Semaphore::new(config.max_large_uploads.max(1))),
            config: Arc::new(config),
            request_ids: Arc::default(),
        }
    }
}

impl FromRef<AppState> for App {
    fn from_ref(state: &AppState) -> Self {
        state.app.clone()
    }
}

impl FromRef<AppState> for limits::RequestTimeout {
    fn from_ref(state: &AppState) -> Self {
        limits::RequestTimeout(state.config.request_timeout)
    }
}

impl FromRef<AppState> for auth::Access {
    fn from_ref(state: &AppState) -> Self {
        auth::Access::new(state.config.clone())
    }
}

impl FromRef<AppState> for Arc<RequestIds> {
    fn from_ref(state: &AppState) -> Self {
        state.request_ids.clone()
    }
}

impl FromRef<AppState> for Arc<Metrics> {
    fn from_ref(state: &AppState) -> Self {
        state.app.metrics().clone()
    }
}

/// A router that also keeps the list of what it routes, so the contract test can compare
/// the OpenAPI document with the routes actually served.
struct Routes {
    router: Router<AppState>,
    table: Vec<(Method, &'static str)>,
}

impl Routes {
    fn new() -> Self {
        Routes {
            router: Router::new(),
            table: Vec::new(),
        }
    }

    fn add<H, T>(mut self, method: Method, path: &'static str, handler: H) -> Self
    where
        H: Handler<T, AppState>,
        T: 'static,
    {
        let filter = MethodFilter::try_from(method.clone()).expect("a standard method");
        self.router = self.router.route(path, on(filter, handler));
        self.table.push((method, path));
        self
    }

    /// Lists a path that another route's pattern serves: the router cannot match a suffix
    /// after a parameter, so `{primitive}` also takes `<name>.motion`, and `{id}` `<id>.mcap`.
    fn served_by_pattern_above(mut self, method: Method, path: &'static str) -> Self {
        self.table.push((method, path));
        self
    }
}

fn public_routes() -> Routes {
    Routes::new()
        .add(Method::GET, "/login", web::login_form)
        .add(Method::POST, "/login", web::login)
        .add(Method::POST, "/logout", web::logout)
        .add(Method::GET, "/healthz", meta::healthz)
        .add(Method::GET, "/readyz", meta::readyz)
        .add(Method::GET, "/openapi.yaml", meta::openapi)
        .add(Method::GET, "/docs", docs::page)
        .add(Method::GET, "/docs/{asset}", docs::asset)
        .add(Method::GET, "/metrics", meta::metrics)
}

/// The web page's pages, which send a browser without the token to `/login`.
fn page_routes() -> Routes {
    Routes::new()
        .add(Method::GET, "/", web::robots)
        .add(Method::GET, "/robots/{robot}", web::robot)
        .add(Method::GET, "/robots/{robot}/sequence", web::sequence)
        .add(Method::GET, "/robots/{robot}/search", web::search)
}

#[rustfmt::skip] // one route a line reads as the table it is
fn api_routes() -> Routes {
    use Method as M;
    Routes::new()
        .add(M::POST,   "/v1/robots", robots::create)
        .add(M::GET,    "/v1/robots", robots::list)
        .add(M::GET,    "/v1/robots/{robot}", robots::get)
        .add(M::DELETE, "/v1/robots/{robot}", robots::delete)
        .add(M::POST,   "/v1/robots/{robot}/primitives", primitives::create)
        .add(M::GET,    "/v1/robots/{robot}/primitives", primitives::list)
        .add(M::GET,    helpers::PRIMITIVE_ROUTE, primitives::get)
        .served_by_pattern_above(M::GET, helpers::MOTION_ROUTE)
        .add(M::DELETE, helpers::PRIMITIVE_ROUTE, primitives::delete)
        .add(M::POST,   "/v1/robots/{robot}/recordings", recordings::create)
        .add(M::GET,    "/v1/robots/{robot}/recordings", recordings::list)
        .add(M::GET,    "/v1/robots/{robot}/recordings/{id}", recordings::get)
        .add(M::DELETE, "/v1/robots/{robot}/recordings/{id}", recordings::delete)
        .add(M::GET,    "/v1/robots/{robot}/coverage", recordings::coverage)
        .add(M::POST,   "/v1/robots/{robot}/predictions", predictions::predict)
        .add(M::POST,   "/v1/robots/{robot}/searches", searches::search)
        .add(M::POST,   "/v1/robots/{robot}/repairs", repairs::repair)
        .add(M::POST,   "/v1/robots/{robot}/simulations", simulations::create)
        .add(M::GET,    "/v1/robots/{robot}/jobs", jobs::list)
        .add(M::GET,    "/v1/robots/{robot}/jobs/events", jobs::events)
        .add(M::GET,    "/v1/jobs/{id}", jobs::get)
        .add(M::DELETE, "/v1/jobs/{id}", jobs::cancel)
        .add(M::POST,   "/v1/robots/{robot}/trials", trials::create)
        .add(M::GET,    "/v1/robots/{robot}/trials", trials::list)
        .add(M::GET,    helpers::TRIAL_ROUTE, trials::get)
        .served_by_pattern_above(M::GET, helpers::TRIAL_BAG_ROUTE)
        .add(M::POST,   "/v1/robots/{robot}/evaluations", evaluations::create)
        .add(M::GET,    "/v1/robots/{robot}/evaluations", evaluations::list)
        .add(M::GET,    "/v1/robots/{robot}/evaluations/{id}", evaluations::get)
        .add(M::GET,    "/v1/robots/{robot}/evaluations/{id}/plot.svg", figures::evaluation)
        .add(M::GET,    "/v1/robots/{robot}/predictions/plot.svg", figures::sequence)
        .add(M::POST,   "/v1/robots/{robot}/experiments", experiments::create)
        .add(M::GET,    "/v1/robots/{robot}/experiments", experiments::list)
        .add(M::GET,    "/v1/robots/{robot}/experiments/{id}", experiments::get)
        .add(M::DELETE, "/v1/robots/{robot}/experiments/{id}", experiments::cancel)
}

/// Every (method, path template) the service routes.
pub fn route_table() -> Vec<(Method, &'static str)> {
    [
        public_routes().table,
        page_routes().table,
        api_routes().table,
    ]
    .concat()
}

/// What browsers on `origins` may do (preflight answered before authentication); `None`
/// when no origin is allowed.
fn cors(origins: &[HeaderValue]) -> Option<CorsLayer> {
    let allowed = match origins {
        [] => return None,
        _ if origins.iter().any(|o| o == "*") => AllowOrigin::any(),
        _ => AllowOrigin::list(origins.iter().cloned()),
    };
    Some(
        CorsLayer::new()
            .allow_origin(allowed)
            .allow_methods([Method::GET, Method::HEAD, Method::POST, Method::DELETE])
            .allow_headers([
                header::AUTHORIZATION,
                header::CONTENT_TYPE,
                header::CONTENT_ENCODING,
                header::IF_NONE_MATCH,
                helpers::idempotency::IDEMPOTENCY_KEY,
                telemetry::REQUEST_ID,
            ])
            .expose_headers([
                header::LOCATION,
                header::ETAG,
                header::CONTENT_DISPOSITION,
                helpers::idempotency::IDEMPOTENCY_REPLAYED,
                telemetry::REQUEST_ID,
            ])
            .max_age(std::time::Duration::from_secs(600)),
    )
}

/// The service's routes, with authentication, body limits, gzip request bodies, compressed
/// answers, CORS when configured, panics as 500s, and telemetry.
pub fn router(state: AppState) -> Router {
    let cors = cors(&state.config.cors_origins);
    let api = api_routes()
        .router
        .route_layer(axum::middleware::from_fn_with_state(
            helpers::idempotency::Idempotency::new(state.app.clone(), state.config.max_body_bytes),
            helpers::idempotency::replay,
        ))
        .route_layer(axum::middleware::from_fn_with_state(
            auth::Access::from_ref(&state),
            auth::require_token,
        ));
    let pages = page_routes()
        .router
        .route_layer(axum::middleware::from_fn_with_state(
            auth::Access::from_ref(&state),
            auth::require_session,
        ));
    Router::new()
        .merge(public_routes().router)
        .merge(pages)
        .merge(api)
        .fallback(meta::not_found)
        .method_not_allowed_fallback(meta::method_not_allowed)
        .layer(axum::middleware::from_fn_with_state(
            state.config.request_timeout,
            limits::time_out,
        ))
        // The limit applies to the body as handlers read it, decompressed: a gzip bomb is 413.
        .layer(DefaultBodyLimit::max(state.config.max_body_bytes))
        .layer(axum::middleware::from_fn_with_state(
            state.config.max_body_bytes,
            limits::name_the_body_limit,
        ))
        .layer(RequestDecompressionLayer::new())
        .layer(axum::middleware::from_fn(limits::check_content_encoding))
        .layer(axum::middleware::from_fn_with_state(
            state.large_uploads.clone(),
            limits::bound_large_bodies,
        ))
        .layer(CompressionLayer::new())
        .layer(CatchPanicLayer::custom(meta::panic_response))
        .layer(axum::middleware::from_fn(limits::check_head))
        .layer(tower::util::option_layer(cors))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            telemetry::observe,
        ))
        .with_state(state)
}
