//! The HTTP layer: routing, authentication, error format, and thin handlers that validate
//! input, call storage and the pure ProFeaSM core, and shape the answer.

mod auth;
pub mod error;
mod evaluations;
mod extract;
mod jobs;
mod meta;
mod plots;
mod predictions;
mod primitives;
mod recordings;
mod robots;
mod simulations;
mod telemetry;
mod trials;

use crate::storage::robots::Robot;
use crate::storage::{self};
use crate::worker::Workers;
use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::handler::Handler;
use axum::http::Method;
use axum::routing::{MethodFilter, on};
use error::{ApiError, ApiResult};
use sqlx::{SqliteConnection, SqlitePool};
use std::sync::Arc;
use tokio::sync::Semaphore;
use tower_http::catch_panic::CatchPanicLayer;

/// Settings of the HTTP service itself (where it listens and stores are the server's business).
#[derive(Debug, Clone)]
pub struct ServiceConfig {
    /// When set, every `/v1` request needs `Authorization: Bearer <token>`.
    pub token: Option<String>,
    /// Larger request bodies are refused with 413.
    pub max_body_bytes: usize,
    /// How many CPU-heavy computations (prediction batches) run at once, off the async executor.
    pub cpu_workers: usize,
    pub simulation: crate::sim::Settings,
}

pub const DEFAULT_MAX_BODY_BYTES: usize = 16 * 1024 * 1024;

impl Default for ServiceConfig {
    fn default() -> Self {
        ServiceConfig {
            token: None,
            max_body_bytes: DEFAULT_MAX_BODY_BYTES,
            cpu_workers: cores(),
            simulation: crate::sim::Settings::default(),
        }
    }
}

pub(crate) fn cores() -> usize {
    std::thread::available_parallelism().map_or(2, |n| n.get())
}

#[derive(Clone)]
pub struct AppState {
    pub db: SqlitePool,
    pub config: Arc<ServiceConfig>,
    pub workers: Workers,
    metrics: Arc<telemetry::Metrics>,
    cpu: Arc<Semaphore>,
}

impl AppState {
    /// The state of a service whose simulation workers the caller starts ([`Workers::start`]).
    pub fn new(db: SqlitePool, config: ServiceConfig) -> Self {
        let cpu = Arc::new(Semaphore::new(config.cpu_workers.max(1)));
        let workers = Workers::new(db.clone(), config.simulation.clone());
        AppState {
            db,
            config: Arc::new(config),
            workers,
            metrics: Arc::default(),
            cpu,
        }
    }

    /// Runs CPU-bound work on the blocking pool, at most `cpu_workers` at a time, so the
    /// executor keeps serving requests.
    pub async fn run_cpu<T: Send + 'static>(
        &self,
        work: impl FnOnce() -> T + Send + 'static,
    ) -> ApiResult<T> {
        let permit = self
            .cpu
            .clone()
            .acquire_owned()
            .await
            .map_err(ApiError::internal)?;
        // The permit moves into the task: a client that hangs up does not free a slot while
        // its computation still runs.
        Ok(tokio::task::spawn_blocking(move || {
            let _permit = permit;
            work()
        })
        .await?)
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
    /// after a parameter, so `{primitive}` also takes `<name>.motion`.
    fn served_by_pattern_above(mut self, method: Method, path: &'static str) -> Self {
        self.table.push((method, path));
        self
    }
}

fn public_routes() -> Routes {
    Routes::new()
        .add(Method::GET, "/healthz", meta::healthz)
        .add(Method::GET, "/openapi.yaml", meta::openapi)
        .add(Method::GET, "/metrics", telemetry::metrics)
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
        .add(M::GET,    primitives::ROUTE, primitives::get)
        .served_by_pattern_above(M::GET, primitives::MOTION_ROUTE)
        .add(M::DELETE, primitives::ROUTE, primitives::delete)
        .add(M::POST,   "/v1/robots/{robot}/recordings", recordings::create)
        .add(M::GET,    "/v1/robots/{robot}/recordings", recordings::list)
        .add(M::GET,    "/v1/robots/{robot}/recordings/{id}", recordings::get)
        .add(M::DELETE, "/v1/robots/{robot}/recordings/{id}", recordings::delete)
        .add(M::GET,    "/v1/robots/{robot}/coverage", recordings::coverage)
        .add(M::POST,   "/v1/robots/{robot}/predictions", predictions::predict)
        .add(M::POST,   "/v1/robots/{robot}/simulations", simulations::create)
        .add(M::GET,    "/v1/robots/{robot}/jobs", jobs::list)
        .add(M::GET,    "/v1/jobs/{id}", jobs::get)
        .add(M::DELETE, "/v1/jobs/{id}", jobs::cancel)
        .add(M::POST,   "/v1/robots/{robot}/trials", trials::create)
        .add(M::GET,    "/v1/robots/{robot}/trials", trials::list)
        .add(M::GET,    "/v1/robots/{robot}/trials/{id}", trials::get)
        .add(M::POST,   "/v1/robots/{robot}/evaluations", evaluations::create)
        .add(M::GET,    "/v1/robots/{robot}/evaluations", evaluations::list)
        .add(M::GET,    "/v1/robots/{robot}/evaluations/{id}", evaluations::get)
        .add(M::GET,    "/v1/robots/{robot}/evaluations/{id}/plot.svg", plots::evaluation)
        .add(M::GET,    "/v1/robots/{robot}/predictions/plot.svg", plots::sequence)
}

/// Every (method, path template) the service routes.
pub fn route_table() -> Vec<(Method, &'static str)> {
    [public_routes().table, api_routes().table].concat()
}

pub fn router(state: AppState) -> Router {
    let api = api_routes()
        .router
        .route_layer(axum::middleware::from_fn_with_state(
            state.clone(),
            auth::require_token,
        ));
    Router::new()
        .merge(public_routes().router)
        .merge(api)
        .fallback(meta::not_found)
        .method_not_allowed_fallback(meta::method_not_allowed)
        .layer(DefaultBodyLimit::max(state.config.max_body_bytes))
        .layer(CatchPanicLayer::custom(meta::panic_response))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            telemetry::observe,
        ))
        .with_state(state)
}

/// The robot a path names, or 404.
async fn find_robot(conn: &mut SqliteConnection, name: &str) -> ApiResult<Robot> {
    storage::robots::find(conn, name)
        .await?
        .ok_or_else(|| ApiError::not_found(format!("there is no robot named {name:?}")))
}
