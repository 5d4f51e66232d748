//! Process-level concerns: command line, logging, binding, and graceful shutdown.

use crate::app;
use crate::http::{self, AppState, ServiceConfig};
use crate::storage;
use clap::{Parser, Subcommand, ValueEnum};
use std::net::SocketAddr;
use std::path::PathBuf;
use tokio::net::TcpListener;

#[derive(Debug, Parser)]
#[command(
    name = "profeasm",
    version,
    about = "Fall prediction for new sequences of humanoid motions (ProFeaSM)"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// How log lines are written to stderr: `text` for people, `json` (one object a line,
    /// with the request's span fields such as `request_id`) for log collectors.
    #[arg(long, global = true, env = "PROFEASM_LOG_FORMAT", value_enum, default_value_t = LogFormat::Text)]
    pub log_format: LogFormat,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LogFormat {
    Text,
    Json,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Runs the HTTP service.
    Serve(ServeArgs),
    /// Runs simulation jobs from the database's queue, with no HTTP listener: a worker of a
    /// fleet on one PostgreSQL database (or beside `serve` on one SQLite file). SIGTERM
    /// re-queues its running jobs, which resume after their last stored iteration.
    Worker(WorkerArgs),
    /// Reproduces an experiment of the paper in the simulator (`experiment charades --help`
    /// says what it runs and how long it takes).
    #[command(subcommand)]
    Experiment(Experiment),
    /// Exits 0 when the service at URL answers 200 (for container health checks, which
    /// have no curl in the slim image).
    Healthcheck {
        #[arg(long, default_value = "http://127.0.0.1:8080/healthz")]
        url: String,
    },
}

#[derive(Debug, Subcommand)]
pub enum Experiment {
    /// The charades experiment (Section 4): the 48 sequences of a shipped library in each of
    /// two conditions (examples/charades/), the truth by seeded trials, ProFeaSM for
    /// inertialMultiplier 10..300.
    ///
    /// Conditions, each on a robot of its own (a SQLite database, --db):
    ///   simulation-h25           NAO H25 at 70 % of joint velocity, m = --iterations,
    ///                            examples/charades/library.json
    ///   real-robot-analogue-h21  NAO H21 at 40 %, m = 1, examples/charades/slow-library.json
    ///
    /// Stages of each condition, logged on stderr with done/total:
    ///   singles     each of the 6 primitives alone, --runs seeded runs (not stored)
    ///   recordings  the 36 recordings the sequences need, m iterations each (jobs)
    ///   trials      each of the 48 sequences --runs times: the truth (jobs)
    ///   fidelity    the trials again at the 1 kHz x 8 reference, each sequence's first
    ///               ones until its majority there is decided (--skip-fidelity-check)
    ///   evaluation  the sweep against the trials, with a 4-fold held-out calibration;
    ///               each sequence's p_fall calibrated without its own trials; each
    ///               falling sequence's best repair run 10 times (not stored)
    /// then Fig. 2 and Fig. 3 and report.json into --out, and a table of the findings
    /// on stdout.
    ///
    /// Duration on a 2-core machine, every flag at its default: about 80 min (4852 s,
    /// docs/experiment.md), 95 % of it the fidelity check; with --skip-fidelity-check
    /// about 5 min (285 s, the held-out probabilities and the repairs' runs included). Both grow in proportion to --runs (about 8 min per run with
    /// the check, 30 s without); each of --iterations adds only the H25's 36 short
    /// recordings, a few seconds. --fidelity high runs every job at the reference:
    /// 30-40 times slower, with no check to run.
    #[command(verbatim_doc_comment)]
    Charades {
        /// m, the iterations of every recording in the simulation condition.
        #[arg(long, default_value_t = 10)]
        iterations: u64,
        /// Seeded trials per sequence (and runs of each primitive alone).
        #[arg(long, default_value_t = app::experiment::DEFAULT_RUNS as u64, value_parser = clap::value_parser!(u64).range(1..=1000))]
        runs: u64,
        /// The simulator setting of every job: `default` (100 Hz × 2) or `high` (the 1 kHz × 8
        /// reference, 30–40 times slower).
        #[arg(long, default_value = "default")]
        fidelity: profeasm_sim::Fidelity,
        /// The perturbation of every run: `paper` (gains and friction ±10 %, initial angles,
        /// IMU noise) or `wide` (also the model's uncertainty: gains ±20 %, friction 0.6–1.0,
        /// velocity fraction ±0.05, toe ±5 mm, joint damping ×0.5–2).
        #[arg(long, default_value = "wide")]
        perturbation: profeasm_sim::PerturbationFamily,
        /// Skip re-running the trials at the reference to check the setting's outcomes
        /// (nearly all of the experiment's time).
        #[arg(long)]
        skip_fidelity_check: bool,
        /// How many simulations run at once (default: one per core).
        #[arg(long, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..))]
        cpu_workers: Option<usize>,
        /// Where report.json and the figures go.
        #[arg(long, default_value = "charades-out")]
        out: PathBuf,
        /// Keep the experiment's database (robots, recordings, trials, evaluations) in this
        /// SQLite file, which must not exist yet; by default a temporary file, removed afterwards.
        #[arg(long)]
        db: Option<PathBuf>,
    },
}

/// Runs an experiment through the application layer against a SQLite database, telling its
/// progress on stderr.
pub async fn experiment(which: Experiment) -> Result<(), Box<dyn std::error::Error>> {
    match which {
        Experiment::Charades {
            iterations,
            runs,
            fidelity,
            perturbation,
            skip_fidelity_check,
            cpu_workers,
            out,
            db,
        } => {
            let options = app::experiment::Options {
                iterations,
                runs: runs as usize,
                fidelity,
                perturbation,
                fidelity_check: !skip_fidelity_check,
            };
            // The experiment registers its own robots, so it needs a database of its own.
            let (path, temporary) = match db {
                Some(path) if path.exists() => {
                    return Err(format!(
                        "{} exists; give --db a new file (the experiment registers its own robots)",
                        path.display()
                    )
                    .into());
                }
                Some(path) => (path, false),
                None => (tempfile_path("profeasm-charades"), true),
            };
            let pool = storage::open(&storage::Location::Sqlite(path.clone())).await?;
            let defaults = app::Config::default();
            let config = app::Config {
                simulation: options.settings(),
                cpu_workers: cpu_workers.unwrap_or(defaults.cpu_workers),
                ..defaults
            };
            let app = app::App::new(pool.clone(), config);
            let report = app::experiment::charades(&app, &out, options).await;
            pool.close().await;
            if temporary {
                for suffix in ["", "-wal", "-shm"] {
                    let _ = std::fs::remove_file(format!("{}{suffix}", path.display()));
                }
            }
            let report = report?;
            tracing::info!(out = %out.display(), seconds = report.seconds, "wrote report.json and the figures");
            print!("{}", report.summary());
            Ok(())
        }
    }
}

/// A path in the temporary folder that no other run uses.
fn tempfile_path(prefix: &str) -> PathBuf {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    std::env::temp_dir().join(format!("{prefix}-{}-{nanos}.db", std::process::id()))
}

/// The database and the job leases, as `serve` and `worker` both take them.
#[derive(Debug, clap::Args)]
pub struct DatabaseArgs {
    /// The database: a SQLite file path (or `sqlite://PATH`), created and migrated on start,
    /// or a `postgres://user[:password]@host:port/dbname` URL of an existing database, which
    /// is migrated on start. An existing SQLite file must pass SQLite's quick integrity check;
    /// either must be a profeasm database.
    #[arg(long, env = "PROFEASM_DB", default_value = "./profeasm.db")]
    pub db: storage::Location,
    /// Open an existing SQLite file without reading it whole first (`PRAGMA quick_check`
    /// takes a while on a file of many gigabytes).
    #[arg(long, env = "PROFEASM_SKIP_INTEGRITY_CHECK")]
    pub skip_integrity_check: bool,
    /// How long a job this process runs stays its without a renewal (renewed every third of
    /// it); after a crash its jobs resume in another process once their lease expires.
    #[arg(long, env = "PROFEASM_LEASE_SECONDS", default_value_t = crate::worker::Lease::DEFAULT_SECONDS, value_parser = clap::value_parser!(u64).range(1..))]
    pub lease_seconds: u64,
    /// How long a job keeps trying to store an iteration that fails with an error that may
    /// pass (a full disk, a lost connection, a lock timeout), from the first failure, while
    /// its lease holds; then it fails. Errors that repeat fail it at once.
    #[arg(long, env = "PROFEASM_STORAGE_RETRY_SECONDS", default_value_t = crate::worker::DEFAULT_STORAGE_RETRY.as_secs(), value_parser = clap::value_parser!(u64).range(1..))]
    pub storage_retry_seconds: u64,
    /// How long to keep trying to reach a PostgreSQL server that does not answer at start-up
    /// (0: one attempt of at most 5 s); then the process exits with status 1.
    #[arg(
        long,
        env = "PROFEASM_DB_WAIT_SECONDS",
        value_name = "SECONDS",
        default_value_t = 0
    )]
    pub db_wait: u64,
    /// PostgreSQL: the longest a statement may run, lock waits included (`statement_timeout`);
    /// below --request-timeout-seconds.
    #[arg(long, env = "PROFEASM_DB_STATEMENT_TIMEOUT_SECONDS", default_value_t = storage::SessionLimits::DEFAULT.statement_timeout.as_secs_f64(), value_parser = positive_seconds)]
    pub db_statement_timeout_seconds: f64,
    /// PostgreSQL: the longest a statement waits for a row lock or the write lock
    /// (`lock_timeout`); below --request-timeout-seconds.
    #[arg(long, env = "PROFEASM_DB_LOCK_TIMEOUT_SECONDS", default_value_t = storage::SessionLimits::DEFAULT.lock_timeout.as_secs_f64(), value_parser = positive_seconds)]
    pub db_lock_timeout_seconds: f64,
    /// PostgreSQL: a session that keeps a transaction open without a statement this long is
    /// ended and its locks released (`idle_in_transaction_session_timeout`); below
    /// --lease-seconds (default: a third of it).
    #[arg(long, env = "PROFEASM_DB_IDLE_IN_TRANSACTION_SECONDS", value_parser = positive_seconds)]
    pub db_idle_in_transaction_seconds: Option<f64>,
}

/// A number of seconds above zero, fractions allowed.
fn positive_seconds(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(seconds) if seconds.is_finite() && seconds >= 0.001 => Ok(seconds),
        _ => Err(format!(
            "{text:?} is not a number of seconds of at least 0.001"
        )),
    }
}

/// A command line whose flags contradict each other; the process exits with status 2, as
/// for any other bad command line.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct Usage(String);

impl DatabaseArgs {
    /// Opens, checks and migrates the database.
    async fn open(&self) -> Result<storage::Pool, storage::OpenError> {
        let options = storage::OpenOptions {
            skip_integrity_check: self.skip_integrity_check,
            wait: std::time::Duration::from_secs(self.db_wait),
            sessions: self.sessions(),
        };
        storage::open_with(&self.db, &options).await
    }

    /// The PostgreSQL session limits the flags give.
    fn sessions(&self) -> storage::SessionLimits {
        let seconds = std::time::Duration::from_secs_f64;
        storage::SessionLimits {
            statement_timeout: seconds(self.db_statement_timeout_seconds),
            lock_timeout: seconds(self.db_lock_timeout_seconds),
            idle_in_transaction_timeout: self
                .db_idle_in_transaction_seconds
                .map_or(self.lease().duration / 3, seconds),
        }
    }

    /// Refuses limits that defeat their purpose: an idle transaction must end before its
    /// jobs' lease does, and a statement or lock wait before the request that waits on it
    /// times out (`request_timeout`, for `serve`).
    fn check_limits(&self, request_timeout: Option<std::time::Duration>) -> Result<(), Usage> {
        let sessions = self.sessions();
        if sessions.idle_in_transaction_timeout >= self.lease().duration {
            return Err(Usage(format!(
                "--db-idle-in-transaction-seconds ({} s) must be below --lease-seconds ({} s)",
                sessions.idle_in_transaction_timeout.as_secs_f64(),
                self.lease_seconds
            )));
        }
        if let Some(request_timeout) = request_timeout {
            for (flag, limit) in [
                ("--db-statement-timeout-seconds", sessions.statement_timeout),
                ("--db-lock-timeout-seconds", sessions.lock_timeout),
            ] {
                if limit >= request_timeout {
                    return Err(Usage(format!(
                        "{flag} ({} s) must be below --request-timeout-seconds ({} s)",
                        limit.as_secs_f64(),
                        request_timeout.as_secs_f64()
                    )));
                }
            }
        }
        Ok(())
    }

    fn lease(&self) -> crate::worker::Lease {
        crate::worker::Lease::of(std::time::Duration::from_secs(self.lease_seconds))
    }

    fn storage_retry(&self) -> std::time::Duration {
        std::time::Duration::from_secs(self.storage_retry_seconds)
    }
}

#[derive(Debug, clap::Args)]
pub struct WorkerArgs {
    #[command(flatten)]
    pub database: DatabaseArgs,
    /// How many simulation jobs run at once (default: one per core).
    #[arg(long, env = "PROFEASM_CONCURRENCY", value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..))]
    pub concurrency: Option<usize>,
}

#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    /// Address to listen on; port 0 picks a free port (the bound address is logged).
    #[arg(long, env = "PROFEASM_ADDR", default_value = "127.0.0.1:8080")]
    pub addr: SocketAddr,
    #[command(flatten)]
    pub database: DatabaseArgs,
    /// When set, every /v1 request needs `Authorization: Bearer <token>`. Visible in `ps`:
    /// prefer `--token-file` or the environment.
    #[arg(
        long,
        env = "PROFEASM_TOKEN",
        hide_env_values = true,
        conflicts_with = "token_file"
    )]
    pub token: Option<String>,
    /// A file whose content (a trailing newline aside) is the token, so the secret stays out
    /// of the process list.
    #[arg(long, env = "PROFEASM_TOKEN_FILE")]
    pub token_file: Option<PathBuf>,
    /// Largest accepted request body in bytes (larger ones get 413).
    #[arg(long, env = "PROFEASM_MAX_BODY_BYTES", default_value_t = http::DEFAULT_MAX_BODY_BYTES)]
    pub max_body_bytes: usize,
    /// How many CPU-heavy computations (prediction batches, file parsing, an experiment's
    /// direct simulations) run at once (default: one per core); more wait for a slot.
    #[arg(long, env = "PROFEASM_CPU_WORKERS", value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..))]
    pub cpu_workers: Option<usize>,
    /// How many simulation jobs run at once (default: one per core; 0: an API-only replica,
    /// whose queued jobs `profeasm worker` processes run).
    #[arg(long, env = "PROFEASM_SIMULATION_WORKERS")]
    pub simulation_workers: Option<usize>,
    /// A request head must arrive within this many seconds: on a new connection, and between
    /// requests on a kept-alive one (the idle timeout).
    #[arg(long, env = "PROFEASM_HEADER_TIMEOUT_SECONDS", default_value_t = 10, value_parser = clap::value_parser!(u64).range(1..))]
    pub header_timeout_seconds: u64,
    /// How long a handler may take before the request is answered 503 (its writes roll back).
    #[arg(long, env = "PROFEASM_REQUEST_TIMEOUT_SECONDS", default_value_t = 60, value_parser = clap::value_parser!(u64).range(1..))]
    pub request_timeout_seconds: u64,
    /// Requests with a body over 1 MiB handled at once (default: two per core); more wait, so
    /// memory for uploads stays within this many times --max-body-bytes.
    #[arg(long, env = "PROFEASM_MAX_LARGE_UPLOADS", value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..))]
    pub max_large_uploads: Option<usize>,
    /// Connections served at once; more clients wait to be accepted. Keep it under the
    /// process's open-file limit (`ulimit -n`) with room for the database's files.
    #[arg(long, env = "PROFEASM_MAX_CONNECTIONS", default_value_t = 1000)]
    pub max_connections: usize,
    /// After SIGINT/SIGTERM, how long in-flight requests may take before the service stops anyway.
    #[arg(long, env = "PROFEASM_DRAIN_SECONDS", default_value_t = 30)]
    pub drain_seconds: u64,
    /// How long the answer to a POST with an `Idempotency-Key` is kept for replay.
    #[arg(long, env = "PROFEASM_IDEMPOTENCY_HOURS", default_value_t = 24, value_parser = clap::value_parser!(u64).range(1..=8760))]
    pub idempotency_hours: u64,
    /// The most iterations one recording key may have, uploaded or simulated (beyond: 422
    /// naming the key).
    #[arg(long, env = "PROFEASM_MAX_ITERATIONS_PER_KEY", default_value_t = app::DEFAULT_MAX_ITERATIONS_PER_KEY, value_parser = clap::value_parser!(i64).range(1..))]
    pub max_iterations_per_key: i64,
    /// How many MiB of processed recordings and segment tables predictions keep across
    /// requests, least recently used robots evicted first (0: none).
    #[arg(long, env = "PROFEASM_LIBRARY_CACHE_MB", default_value_t = app::library::DEFAULT_CAPACITY_BYTES >> 20)]
    pub library_cache_mb: usize,
    /// A browser origin (`https://planner.example:8443`) whose pages may call the API; repeat
    /// it, or separate origins with commas, for several; `*` for any. None by default.
    #[arg(long = "cors-origin", env = "PROFEASM_CORS_ORIGINS", value_delimiter = ',', value_parser = cors_origin)]
    pub cors_origins: Vec<axum::http::HeaderValue>,
}

/// An origin as browsers send it, `scheme://host[:port]` without a path, or `*`.
fn cors_origin(text: &str) -> Result<axum::http::HeaderValue, String> {
    let origin = text.trim();
    let valid = origin == "*"
        || origin.split_once("://").is_some_and(|(scheme, rest)| {
            matches!(scheme, "http" | "https") && !rest.is_empty() && !rest.contains('/')
        });
    if !valid {
        return Err(format!(
            "{origin:?} is not an origin: give scheme://host[:port], such as https://planner.example, or *"
        ));
    }
    axum::http::HeaderValue::from_str(origin).map_err(|e| format!("{origin:?}: {e}"))
}

pub fn init_tracing(format: LogFormat) {
    let filter = tracing_subscriber::EnvFilter::try_from_env("PROFEASM_LOG")
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,sqlx=warn"));
    let logs = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr);
    match format {
        LogFormat::Text => logs
            .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
            .init(),
        LogFormat::Json => logs
            .json()
            .flatten_event(true)
            .with_current_span(true)
            .with_span_list(true)
            .init(),
    }
}

/// The bearer token from `--token` or `--token-file`, if either is given. An empty one is an
/// error rather than "no auth": an unset secret in a deploy template must not open the service.
fn configured_token(
    token: Option<String>,
    token_file: Option<&std::path::Path>,
) -> Result<Option<String>, Box<dyn std::error::Error>> {
    let (token, source) = match (token, token_file) {
        (Some(token), _) => (token, "--token (PROFEASM_TOKEN)".to_string()),
        (None, Some(path)) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("cannot read the token file {}: {e}", path.display()))?;
            let token = text.strip_suffix('\n').unwrap_or(&text);
            let token = token.strip_suffix('\r').unwrap_or(token).to_string();
            (token, format!("the token file {}", path.display()))
        }
        (None, None) => return Ok(None),
    };
    if token.trim().is_empty() {
        return Err(format!(
            "{source} is empty; give a token, or neither --token nor --token-file for no authentication"
        )
        .into());
    }
    Ok(Some(token))
}

/// Serves until SIGINT or SIGTERM, then stops accepting, lets in-flight requests finish (for
/// at most `drain_seconds`), and closes the database so the WAL is checkpointed.
pub async fn serve(args: ServeArgs) -> Result<(), Box<dyn std::error::Error>> {
    let request_timeout = std::time::Duration::from_secs(args.request_timeout_seconds);
    args.database.check_limits(Some(request_timeout))?;
    let token = configured_token(args.token, args.token_file.as_deref())?;
    if token.is_none() && !args.addr.ip().is_loopback() {
        tracing::warn!(addr = %args.addr, "listening beyond loopback without a token: anyone who reaches this address can write; set --token-file");
    }
    let db = args.database.open().await?;
    // Before any worker claims a job: a busy port ends the process at once.
    let listener = TcpListener::bind(args.addr)
        .await
        .map_err(|error| format!("cannot listen on {}: {error}", args.addr))?;
    let config = ServiceConfig {
        token,
        max_body_bytes: args.max_body_bytes,
        request_timeout,
        max_large_uploads: args
            .max_large_uploads
            .unwrap_or_else(|| ServiceConfig::default().max_large_uploads),
        cors_origins: args.cors_origins,
        app: app::Config {
            max_iterations_per_key: args.max_iterations_per_key,
            idempotency_retention: std::time::Duration::from_secs(args.idempotency_hours * 3600),
            job_lease: args.database.lease(),
            storage_retry: args.database.storage_retry(),
            library_cache_bytes: args.library_cache_mb.saturating_mul(1 << 20),
            cpu_workers: args.cpu_workers.unwrap_or_else(app::cores),
            ..app::Config::default()
        },
    };
    let state = AppState::new(db.clone(), config);
    let workers = state.app.workers().clone();
    let use_cases = state.app.clone();
    // Experiments whose orchestration died with a stopped process would look running forever.
    app::experiments::recover(&use_cases).await?;
    let worker_count = args.simulation_workers.unwrap_or_else(app::cores);
    let worker_tasks = start_workers(&workers, worker_count, &args.database.db).await?;
    let app = http::router(state);
    let addr = listener.local_addr()?;
    let root = browsable_root(addr);
    tracing::info!(
        %addr,
        db = %args.database.db,
        page = %root,
        docs = %format!("{root}docs"),
        "listening"
    );
    let limits = ConnectionLimits {
        header_timeout: std::time::Duration::from_secs(args.header_timeout_seconds),
        max_connections: args.max_connections,
        drain: std::time::Duration::from_secs(args.drain_seconds),
    };
    serve_connections(listener, app, limits, shutdown_signal()).await;
    // This process's experiments end with it; fail them now rather than when their lease
    // expires.
    if let Err(error) = app::experiments::interrupt(&use_cases).await {
        tracing::warn!(%error, "could not fail this process's experiments");
    }
    stop_workers(&workers, worker_tasks, db).await
}

/// Starts `count` workers and, with any, the wake-ups of the database's job notifications.
async fn start_workers(
    workers: &crate::worker::Workers,
    count: usize,
    location: &storage::Location,
) -> Result<Vec<tokio::task::JoinHandle<()>>, sqlx::Error> {
    let tasks = workers.start(count).await?;
    if count > 0 {
        workers.listen_for_jobs(location);
    }
    Ok(tasks)
}

/// Interrupts the running simulations, which stop at their next check and go back to the
/// queue, waits for the workers, and closes the database (SQLite checkpoints its WAL). Fails
/// when some interrupted jobs could not be handed back.
async fn stop_workers(
    workers: &crate::worker::Workers,
    tasks: Vec<tokio::task::JoinHandle<()>>,
    db: storage::Pool,
) -> Result<(), Box<dyn std::error::Error>> {
    workers.shut_down();
    for task in tasks {
        let _ = task.await;
    }
    db.close().await;
    match workers.unreturned() {
        0 => {
            tracing::info!("stopped");
            Ok(())
        }
        jobs => Err(format!(
            "{jobs} running job(s) could not be handed back to the queue (the database did not answer); they resume in another process once their lease expires"
        )
        .into()),
    }
}

/// Runs simulation jobs until SIGINT or SIGTERM, then interrupts the running ones, which go
/// back to the queue at once (another worker resumes them after their last stored iteration).
pub async fn work(args: WorkerArgs) -> Result<(), Box<dyn std::error::Error>> {
    args.database.check_limits(None)?;
    let db = args.database.open().await?;
    // This process serves no `GET /metrics`: what its workers record is not scraped.
    let workers = crate::worker::Workers::new(
        db.clone(),
        profeasm_sim::Settings::default(),
        args.database.lease(),
        args.database.storage_retry(),
        std::sync::Arc::default(),
    );
    let count = args.concurrency.unwrap_or_else(app::cores);
    let tasks = start_workers(&workers, count, &args.database.db).await?;
    tracing::info!(db = %args.database.db, "working");
    shutdown_signal().await;
    stop_workers(&workers, tasks, db).await
}

/// How the accept loop treats connections.
struct ConnectionLimits {
    /// A request head must arrive within this, on a new connection and between requests on a
    /// kept-alive one (so it is also the idle timeout).
    header_timeout: std::time::Duration,
    /// Connections served at once; further clients wait in the listen backlog, holding no
    /// file descriptor of ours.
    max_connections: usize,
    /// After the stop signal, how long in-flight requests may take.
    drain: std::time::Duration,
}

/// Serves HTTP/1.1 connections until `stop`, then closes idle connections at once and lets
/// in-flight requests finish for at most `limits.drain`.
async fn serve_connections(
    listener: TcpListener,
    app: axum::Router,
    limits: ConnectionLimits,
    stop: impl Future<Output = ()>,
) {
    let slots = std::sync::Arc::new(tokio::sync::Semaphore::new(limits.max_connections.max(1)));
    let graceful = hyper_util::server::graceful::GracefulShutdown::new();
    let mut http = hyper::server::conn::http1::Builder::new();
    // Heads past the service's own limits are answered by it, as problem+json: hyper's buffer
    // and field count, past which it would answer bare, are set far beyond them.
    http.timer(hyper_util::rt::TokioTimer::new())
        .header_read_timeout(limits.header_timeout)
        .max_buf_size(http::helpers::limits::TRANSPORT_HEAD_BYTES)
        .max_headers(http::helpers::limits::TRANSPORT_HEADER_FIELDS);
    tokio::pin!(stop);
    loop {
        // A slot first: at the cap, the next connection is not even accepted.
        let slot = tokio::select! {
            slot = slots.clone().acquire_owned() => slot.expect("the semaphore is never closed"),
            () = &mut stop => break,
        };
        let stream = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok((stream, _)) => stream,
                Err(error) => {
                    // EMFILE and the like: wait a little rather than spin.
                    tracing::warn!(%error, "could not accept a connection");
                    tokio::time::sleep(std::time::Duration::from_millis(100)).await;
                    continue;
                }
            },
            () = &mut stop => break,
        };
        let service = hyper_util::service::TowerToHyperService::new(app.clone());
        let connection =
            graceful.watch(http.serve_connection(hyper_util::rt::TokioIo::new(stream), service));
        tokio::spawn(async move {
            let _slot = slot;
            if let Err(error) = connection.await {
                tracing::debug!(%error, "connection ended");
            }
        });
    }
    drop(listener);
    tokio::select! {
        () = graceful.shutdown() => {}
        () = tokio::time::sleep(limits.drain) => tracing::warn!(
            seconds = limits.drain.as_secs(),
            "in-flight requests did not finish in time; stopping anyway"
        ),
    }
}

async fn shutdown_signal() {
    let interrupt = tokio::signal::ctrl_c();
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut signal) => {
                signal.recv().await;
            }
            Err(error) => {
                tracing::error!(%error, "cannot listen for SIGTERM");
                std::future::pending::<()>().await
            }
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        _ = interrupt => {}
        _ = terminate => {}
    }
    tracing::info!("shutting down: finishing in-flight requests and re-queueing running jobs");
}

/// A plain HTTP/1.1 GET of an `http://host:port/path` URL; Ok when it answers 200.
pub fn healthcheck(url: &str) -> Result<(), Box<dyn std::error::Error>> {
    use std::io::{Read, Write};
    let rest = url
        .strip_prefix("http://")
        .ok_or("the URL must start with http://")?;
    let (authority, path) = rest
        .split_once('/')
        .map_or((rest, "/".to_string()), |(a, p)| (a, format!("/{p}")));
    let addr = std::net::ToSocketAddrs::to_socket_addrs(authority)?
        .next()
        .ok_or("the host does not resolve")?;
    let timeout = std::time::Duration::from_secs(5);
    let mut stream = std::net::TcpStream::connect_timeout(&addr, timeout)?;
    stream.set_read_timeout(Some(timeout))?;
    write!(
        stream,
        "GET {path} HTTP/1.1\r\nHost: {authority}\r\nConnection: close\r\n\r\n"
    )?;
    let mut answer = String::new();
    stream.read_to_string(&mut answer)?;
    let status = answer.split_whitespace().nth(1).unwrap_or("none");
    if status == "200" {
        Ok(())
    } else {
        Err(format!("{url} answered {status}").into())
    }
}

/// The service's root URL as a browser on this machine reaches it: a wildcard address
/// (`0.0.0.0`, `::`) is not one a browser can open, so loopback stands for it.
fn browsable_root(addr: SocketAddr) -> String {
    let ip = match addr.ip() {
        std::net::IpAddr::V4(ip) if ip.is_unspecified() => std::net::Ipv4Addr::LOCALHOST.into(),
        std::net::IpAddr::V6(ip) if ip.is_unspecified() => std::net::Ipv6Addr::LOCALHOST.into(),
        ip => ip,
    };
    format!("http://{}/", SocketAddr::new(ip, addr.port()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_logged_root_is_one_a_browser_opens() {
        for (bound, root) in [
            ("127.0.0.1:8080", "http://127.0.0.1:8080/"),
            ("0.0.0.0:9000", "http://127.0.0.1:9000/"),
            ("[::]:80", "http://[::1]:80/"),
            ("192.168.1.5:8080", "http://192.168.1.5:8080/"),
        ] {
            assert_eq!(browsable_root(bound.parse().unwrap()), root, "{bound}");
        }
    }

    #[test]
    fn cors_origins_are_scheme_host_and_port_or_a_star() {
        for origin in ["https://planner.example", "http://localhost:5173", "*"] {
            assert_eq!(cors_origin(origin).unwrap(), origin);
        }
        for wrong in [
            "planner.example",
            "https://planner.example/app",
            "ftp://x",
            "https://",
        ] {
            assert!(
                cors_origin(wrong).unwrap_err().contains("not an origin"),
                "{wrong}"
            );
        }
    }
}
