//! The test harness: a fresh database per app, typed request helpers, and a check of every
//! response against the OpenAPI contract.

use axum::Router;
use axum::body::Body;
use axum::http::{Method, Request, StatusCode, header};
use profeasm::http::{AppState, ServiceConfig, router};
use profeasm::storage::Location;
use profeasm::worker::{Ran, Workers};
use profeasm_test_support::postgres::{create_database, drop_database, on_own_thread};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::sync::LazyLock;
use std::sync::atomic::{AtomicUsize, Ordering};
use tower::ServiceExt;

pub struct Spec {
    pub document: Value,
}

pub static SPEC: LazyLock<Spec> = LazyLock::new(|| {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml"))
        .expect("openapi.yaml");
    let document: Value = serde_norway::from_str(&text).expect("openapi.yaml parses");
    Spec { document }
});

impl Spec {
    /// The spec's path template that a concrete path matches: `{x}` matches one segment and
    /// `{x}.ext` one that ends in `.ext`; the most literal template wins.
    pub fn template_for(&self, path: &str) -> Option<&str> {
        let segments: Vec<&str> = path.split('/').collect();
        let matches = |part: &str, segment: &str| match part.strip_prefix('{') {
            Some(rest) => {
                let suffix = &rest[rest.find('}').expect("a closed parameter") + 1..];
                segment.len() > suffix.len() && segment.ends_with(suffix)
            }
            None => part == segment,
        };
        let literal_chars = |template: &str| {
            template
                .split('/')
                .map(|p| p.rsplit('}').next().unwrap_or("").len())
                .sum::<usize>()
        };
        self.document["paths"]
            .as_object()?
            .keys()
            .map(String::as_str)
            .filter(|template| {
                let parts: Vec<&str> = template.split('/').collect();
                parts.len() == segments.len()
                    && parts.iter().zip(&segments).all(|(p, s)| matches(p, s))
            })
            .max_by_key(|template| literal_chars(template))
    }

    /// Checks a response against the operation's documented responses: the status must be
    /// documented, the media type must match, and a JSON body must validate against its schema.
    pub fn check(&self, method: &Method, path: &str, response: &TestResponse) {
        assert!(
            response.headers.contains_key("x-request-id"),
            "{method} {path}: every response carries X-Request-Id"
        );
        let operation = self
            .template_for(path)
            .map(|template| {
                (
                    template,
                    &self.document["paths"][template][method.as_str().to_ascii_lowercase()],
                )
            })
            .filter(|(_, operation)| operation.is_object());
        let Some((template, operation)) = operation else {
            // No operation: the router's fallbacks answer, and only with a problem.
            assert!(
                matches!(response.status.as_u16(), 404 | 405),
                "{method} {path} is undocumented but answered {}",
                response.status
            );
            assert_eq!(
                response.content_type().as_deref(),
                Some("application/problem+json")
            );
            self.validate(
                &json!({"$ref": "#/components/schemas/Problem"}),
                &response.json(),
                &format!("{method} {path}"),
            );
            return;
        };
        let status = response.status.as_str().to_string();
        let mut documented = &operation["responses"][&status];
        if documented.is_null() {
            documented = &operation["responses"]["default"];
        }
        assert!(
            !documented.is_null(),
            "{method} {template} answered {status}, which openapi.yaml does not document"
        );
        let documented = self.resolve(documented);
        let Some(content) = documented["content"].as_object() else {
            assert!(
                response.body.is_empty(),
                "{method} {template} {status} documents no body but sent one"
            );
            return;
        };
        let media_type = response
            .content_type()
            .unwrap_or_else(|| panic!("{method} {template} {status} has no Content-Type"));
        let schema = &content.get(&media_type).unwrap_or_else(|| {
            panic!("{method} {template} {status}: {media_type} is not documented")
        })["schema"];
        if media_type.ends_with("json") {
            self.validate(
                schema,
                &response.json(),
                &format!("{method} {template} {status}"),
            );
        }
    }

    fn resolve<'a>(&'a self, value: &'a Value) -> &'a Value {
        match value["$ref"].as_str() {
            Some(reference) => {
                let pointer = reference.strip_prefix('#').expect("local reference");
                self.resolve(
                    self.document
                        .pointer(pointer)
                        .unwrap_or_else(|| panic!("{reference} resolves")),
                )
            }
            None => value,
        }
    }

    /// Validates an instance against a schema of the document (its `$ref`s resolve within it).
    pub fn validate(&self, schema: &Value, instance: &Value, what: &str) {
        let mut root = json!({
            "$schema": "https://json-schema.org/draft/2020-12/schema",
            "allOf": [schema],
        });
        root["components"] = self.document["components"].clone();
        let validator = jsonschema::validator_for(&root)
            .unwrap_or_else(|e| panic!("schema for {what} compiles: {e}"));
        let errors: Vec<String> = validator
            .iter_errors(instance)
            .map(|e| format!("{} at {}", e, e.instance_path()))
            .collect();
        assert!(
            errors.is_empty(),
            "{what}: the body breaks the contract:\n{}\nbody: {instance:#}",
            errors.join("\n")
        );
    }
}

pub struct TestResponse {
    pub status: StatusCode,
    pub headers: axum::http::HeaderMap,
    pub body: Vec<u8>,
}

impl TestResponse {
    pub fn json(&self) -> Value {
        serde_json::from_slice(&self.body).unwrap_or_else(|e| {
            panic!(
                "body is JSON ({e}): {}",
                String::from_utf8_lossy(&self.body)
            )
        })
    }
    pub fn content_type(&self) -> Option<String> {
        let value = self.headers.get(header::CONTENT_TYPE)?.to_str().ok()?;
        Some(value.split(';').next()?.trim().to_string())
    }
    pub fn text(&self) -> String {
        String::from_utf8_lossy(&self.body).into_owned()
    }
    /// Asserts the status and returns the JSON body.
    #[track_caller]
    pub fn expect(&self, status: u16) -> Value {
        assert_eq!(
            self.status.as_u16(),
            status,
            "unexpected status; body: {}",
            self.text()
        );
        match self.content_type() {
            Some(media_type) if media_type.ends_with("json") => self.json(),
            _ => Value::Null,
        }
    }
    /// Asserts a problem+json answer with this status and returns it.
    #[track_caller]
    pub fn problem(&self, status: u16) -> Value {
        let problem = self.expect(status);
        assert_eq!(
            self.content_type().as_deref(),
            Some("application/problem+json")
        );
        assert_eq!(problem["status"], status);
        assert!(
            problem["detail"].as_str().is_some_and(|d| !d.is_empty()),
            "{problem}"
        );
        problem
    }
}

static NEXT_DB: AtomicUsize = AtomicUsize::new(0);

/// The environment variable with the URL of a PostgreSQL server the tests may create
/// databases on (a superuser's, e.g. `postgres://postgres@127.0.0.1:5433/postgres`);
/// `.ci/run` starts a throwaway cluster and sets it.
pub const POSTGRES_ENV: &str = "PROFEASM_TEST_POSTGRES";

/// The environment variable that runs the suite on PostgreSQL (`postgres`) rather than on
/// SQLite (unset or `sqlite`).
pub const BACKEND_ENV: &str = "PROFEASM_TEST_BACKEND";

/// The PostgreSQL server URL of [`POSTGRES_ENV`]; None (after saying why on stderr, for the
/// test to skip) when it is unset, unless `PROFEASM_REQUIRE_POSTGRES=1`, as in CI, which turns
/// its absence into a failure.
pub fn postgres_server(test: &str) -> Option<String> {
    match std::env::var(POSTGRES_ENV) {
        Ok(url) if !url.is_empty() => Some(url),
        _ if std::env::var("PROFEASM_REQUIRE_POSTGRES").as_deref() == Ok("1") => {
            panic!(
                "{test} needs PostgreSQL: set {POSTGRES_ENV} to a server URL (.ci/run starts one)"
            )
        }
        _ => {
            eprintln!(
                "SKIPPED {test}: it needs PostgreSQL and {POSTGRES_ENV} is not set (.ci/run starts a cluster and sets it)"
            );
            None
        }
    }
}

/// Whether this run tests the PostgreSQL backend ([`BACKEND_ENV`]).
pub fn on_postgres() -> bool {
    match std::env::var(BACKEND_ENV).as_deref() {
        Ok("postgres") => true,
        Ok("sqlite") | Err(_) => false,
        Ok(other) => panic!("{BACKEND_ENV}={other}: give sqlite or postgres"),
    }
}

/// Skips (returns true, after saying so) a test of what only a SQLite file has (its file
/// name, damage, the disk under it) when the run tests PostgreSQL.
pub fn sqlite_only(test: &str) -> bool {
    if on_postgres() {
        eprintln!("SKIPPED {test} on PostgreSQL: it tests a SQLite file");
    }
    on_postgres()
}

/// A database of one test, removed when dropped: a file in the temporary folder, or a new
/// database on the server of [`POSTGRES_ENV`].
pub struct TestDb {
    pub location: Location,
}

impl TestDb {
    /// A new database on the backend this run tests.
    pub async fn new(tag: &str) -> Self {
        if on_postgres() {
            let server = postgres_server(tag).expect("a PostgreSQL run needs a server");
            Self::postgres(&server, tag).await
        } else {
            Self::sqlite(tag)
        }
    }

    /// [`TestDb::new`] for a test that is not async (it starts processes and waits on them).
    pub fn blocking(tag: &str) -> Self {
        let tag = tag.to_string();
        on_own_thread(async move { TestDb::new(&tag).await })
    }

    /// [`TestDb::postgres`] for a test that is not async.
    pub fn postgres_blocking(server: &str, tag: &str) -> Self {
        let (server, tag) = (server.to_string(), tag.to_string());
        on_own_thread(async move { TestDb::postgres(&server, &tag).await })
    }

    /// A new SQLite file, whatever the run tests.
    pub fn sqlite(tag: &str) -> Self {
        TestDb {
            location: Location::Sqlite(temp_db_path(tag)),
        }
    }

    /// A new, empty database on the PostgreSQL server at `server`.
    pub async fn postgres(server: &str, tag: &str) -> Self {
        let name = format!(
            "t_{}_{}_{}",
            tag.replace(|c: char| !c.is_ascii_alphanumeric(), "_"),
            std::process::id(),
            NEXT_DB.fetch_add(1, Ordering::Relaxed)
        );
        TestDb {
            location: Location::Postgres(create_database(server, &name).await),
        }
    }
}

impl Drop for TestDb {
    fn drop(&mut self) {
        match &self.location {
            Location::Sqlite(path) => remove_db(path),
            Location::Postgres(url) => drop_database(url),
        }
    }
}

impl AsRef<std::ffi::OsStr> for TestDb {
    /// The database as `--db` takes it.
    fn as_ref(&self) -> &std::ffi::OsStr {
        match &self.location {
            Location::Sqlite(path) => path.as_os_str(),
            Location::Postgres(url) => url.as_ref(),
        }
    }
}

pub fn temp_db_path(tag: &str) -> PathBuf {
    let n = NEXT_DB.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join("profeasm-tests");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{tag}-{}-{n}.db", std::process::id()));
    remove_db(&path);
    path
}

pub fn remove_db(path: &Path) {
    for suffix in ["", "-wal", "-shm"] {
        let _ = std::fs::remove_file(format!("{}{suffix}", path.display()));
    }
}

pub struct TestApp {
    router: Router,
    pub workers: Workers,
    /// Where the app's data is.
    pub location: Location,
    /// The database the app made for itself, removed with it unless a test keeps it.
    own_db: Option<TestDb>,
}

impl TestApp {
    pub async fn new() -> Self {
        Self::with_config(ServiceConfig::default()).await
    }

    /// An app with no background simulation workers: tests run queued jobs with
    /// [`TestApp::drain_jobs`], so what runs when is up to them.
    pub async fn with_config(config: ServiceConfig) -> Self {
        let db = TestDb::new("app").await;
        let mut app = Self::open(&db.location, config).await;
        app.own_db = Some(db);
        app
    }

    /// An app on an existing database, which it leaves in place when dropped.
    pub async fn open(location: &Location, config: ServiceConfig) -> Self {
        let db = profeasm::storage::open(location)
            .await
            .expect("database opens");
        Self::on_pool(db, location, config)
    }

    /// An app on a pool the test opened itself (with its own limits), on `location`.
    pub fn on_pool(
        db: profeasm::storage::Pool,
        location: &Location,
        config: ServiceConfig,
    ) -> Self {
        // No workers are started: tests drain the job queue themselves.
        let state = AppState::new(db, config);
        TestApp {
            workers: state.app.workers().clone(),
            router: router(state),
            location: location.clone(),
            own_db: None,
        }
    }

    /// The app's own database, no longer removed with the app, for a test that reopens it.
    pub fn keep_database(mut self) -> TestDb {
        self.own_db.take().expect("the app made its database")
    }

    /// A pool on the app's database, for a test that looks under the API.
    pub async fn pool(&self) -> profeasm::storage::Pool {
        profeasm::storage::open(&self.location)
            .await
            .expect("database opens")
    }

    /// Runs queued jobs until none is left; returns how many ran.
    pub async fn drain_jobs(&self) -> usize {
        let mut ran = 0;
        while let Ran::Job(_) = self.workers.run_next().await.expect("the queue works") {
            ran += 1;
        }
        ran
    }

    /// Sends a request and checks the answer against the contract.
    pub async fn send(&self, request: Request<Body>) -> TestResponse {
        let method = request.method().clone();
        let path = request.uri().path().to_string();
        let response = self.send_unchecked(request).await;
        SPEC.check(&method, &path, &response);
        response
    }

    /// A GET whose body streams: its head, and the body to read as it comes.
    pub async fn open_stream(&self, uri: &str) -> axum::http::Response<Body> {
        let request = Request::get(uri).body(Body::empty()).unwrap();
        self.router
            .clone()
            .oneshot(request)
            .await
            .expect("the router answers")
    }

    /// A request whose answer is not held to the contract: CORS preflights and compressed
    /// bodies belong to HTTP, not to the API's operations.
    pub async fn send_unchecked(&self, request: Request<Body>) -> TestResponse {
        let response = self
            .router
            .clone()
            .oneshot(request)
            .await
            .expect("the router answers");
        let (parts, body) = response.into_parts();
        let body = axum::body::to_bytes(body, usize::MAX)
            .await
            .expect("body")
            .to_vec();
        TestResponse {
            status: parts.status,
            headers: parts.headers,
            body,
        }
    }

    pub async fn call(&self, method: Method, uri: &str, body: Option<Value>) -> TestResponse {
        let builder = Request::builder().method(method).uri(uri);
        let request = match body {
            Some(body) => builder
                .header(header::CONTENT_TYPE, "application/json")
                .body(Body::from(body.to_string())),
            None => builder.body(Body::empty()),
        };
        self.send(request.unwrap()).await
    }

    pub async fn get(&self, uri: &str) -> TestResponse {
        self.call(Method::GET, uri, None).await
    }
    pub async fn post(&self, uri: &str, body: Value) -> TestResponse {
        self.call(Method::POST, uri, Some(body)).await
    }
    pub async fn delete(&self, uri: &str) -> TestResponse {
        self.call(Method::DELETE, uri, None).await
    }
    /// A POST with a raw body and content type.
    pub async fn post_raw(
        &self,
        uri: &str,
        content_type: Option<&str>,
        body: impl Into<Body>,
    ) -> TestResponse {
        let mut builder = Request::builder().method(Method::POST).uri(uri);
        if let Some(content_type) = content_type {
            builder = builder.header(header::CONTENT_TYPE, content_type);
        }
        self.send(builder.body(body.into()).unwrap()).await
    }

    pub async fn create_robot(&self, name: &str) {
        self.create_robot_of(name, "nao-h25").await;
    }

    /// A robot of `model` recording at 100 Hz.
    pub async fn create_robot_of(&self, name: &str, model: &str) {
        self.post(
            "/v1/robots",
            json!({"name": name, "model": model, "sample_rate_hz": 100}),
        )
        .await
        .expect(201);
    }

    /// Uploads a CSV recording (the key in `query`) and returns it as stored, samples included.
    pub async fn record_csv(&self, robot: &str, query: &str, csv: impl Into<Body>) -> Value {
        self.record_file(robot, query, "text/csv", csv).await
    }
    /// Uploads a recording file (the target in `query`) and reads the stored recording back.
    pub async fn record_file(
        &self,
        robot: &str,
        query: &str,
        content_type: &str,
        file: impl Into<Body>,
    ) -> Value {
        let created = self
            .post_raw(
                &format!("/v1/robots/{robot}/recordings?{query}"),
                Some(content_type),
                file,
            )
            .await
            .expect(201);
        self.get(&format!("/v1/robots/{robot}/recordings/{}", created["id"]))
            .await
            .expect(200)
    }

    pub async fn create_primitive(&self, robot: &str, name: &str, labels: &[&str]) {
        self.post(
            &format!("/v1/robots/{robot}/primitives"),
            json!({"name": name, "labels": labels}),
        )
        .await
        .expect(201);
    }

    /// A robot with primitives A (label x), B and C (label y) and only the recordings of A
    /// then B: a task of x then y lacks [`missing_a_to_c`].
    pub async fn create_library_without_c(&self, robot: &str) {
        self.create_robot(robot).await;
        for (name, label) in [("A", "x"), ("B", "y"), ("C", "y")] {
            self.create_primitive(robot, name, &[label]).await;
        }
        let trace = [0.0, 0.01, 0.02];
        for key in [
            json!({"kind": "single", "primitive": "A"}),
            json!({"kind": "interpolation", "from": "A", "to": "B"}),
            json!({"kind": "start_single", "primitive": "B"}),
        ] {
            self.record(robot, key, &trace, &trace).await;
        }
    }

    /// Uploads one iteration of a recording (same samples on both axes unless `angle_x` given).
    pub async fn record(&self, robot: &str, key: Value, angle_x: &[f64], angle_y: &[f64]) -> Value {
        let mut body = key;
        body["angle_x"] = json!(angle_x);
        body["angle_y"] = json!(angle_y);
        self.post(&format!("/v1/robots/{robot}/recordings"), body)
            .await
            .expect(201)
    }
}

/// A small deterministic generator for test data (64-bit LCG, top bits).
pub struct Lcg(pub u64);

/// What [`TestApp::create_library_without_c`] lacks for a task of x then y, sorted.
pub fn missing_a_to_c() -> [Value; 2] {
    [
        json!({"kind": "interpolation", "from": "A", "to": "C"}),
        json!({"kind": "start_single", "primitive": "C"}),
    ]
}

impl Lcg {
    /// A random walk of `samples` angles from near 0, its step scale one of `scales` at
    /// random: calm or jerky, so that some sequences over such traces fall and the others
    /// spread their peaks.
    pub fn walk(&mut self, samples: usize, scales: [f64; 3]) -> Vec<f64> {
        let scale = scales[(self.next_f64() * 3.0) as usize % 3];
        let mut angle = 0.2 * (self.next_f64() - 0.5);
        (0..samples)
            .map(|_| {
                angle += scale * (self.next_f64() - 0.5);
                angle
            })
            .collect()
    }

    pub fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}
