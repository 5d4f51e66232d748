//! The application layer: one function per use case (register a robot, import a primitive,
//! predict a batch, queue a fill, evaluate, …) over a storage handle. Use cases validate what
//! the edge could not (names that must exist, rules across fields), own their transactions,
//! run CPU-heavy work off the async executor, and answer with serializable results or an
//! [`error::Error`]. They know nothing of HTTP: the `http` layer extracts, calls one of them and
//! shapes the answer; the command line (`experiment`) calls the same functions.

pub mod advice;
pub mod calibration;
pub mod error;
pub mod evaluations;
pub mod experiment;
pub mod experiments;
pub mod figures;
pub mod idempotency;
pub mod jobs;
pub mod library;
pub mod overview;
pub mod predictions;
pub mod primitives;
pub mod recordings;
pub mod repairs;
pub mod robots;
pub mod searches;
pub mod sequences;
pub mod simulations;
pub mod trials;

use crate::storage::{self, robots::Robot};

use crate::metrics::Metrics;
use crate::storage::Connection;
/// A page of a list, oldest first, as every list use case answers it.
pub use crate::storage::Page;
/// The database pool every use case runs against (either backend).
pub use crate::storage::Pool;
use crate::worker::Workers;
use error::{Error, Result};
use profeasm_core::domain::RecordingKey;
use serde::Deserialize;
use std::sync::Arc;
use tokio::sync::Semaphore;

/// Settings of the use cases themselves (where the service listens is the server's business).
#[derive(Debug, Clone)]
pub struct Config {
    /// How many CPU-heavy computations (prediction batches, file parsing) run at once.
    pub cpu_workers: usize,
    /// The simulator's step and solver settings for every job.
    pub simulation: profeasm_sim::Settings,
    /// How long a claimed job stays this process's without a renewal, and how often it is
    /// renewed (several processes may serve one database file).
    pub job_lease: crate::worker::Lease,
    /// How long a job keeps trying to store an iteration that fails with an error that may
    /// pass (`--storage-retry-seconds`), while its lease holds.
    pub storage_retry: std::time::Duration,
    /// The most iterations one recording key may have: Process (Algorithm 2) reads every
    /// iteration of a key into memory, so this bounds what one key costs a prediction.
    pub max_iterations_per_key: i64,
    /// How long the first answer to a request with an `Idempotency-Key` is kept and
    /// replayed for retries with the same key (`--idempotency-hours`).
    pub idempotency_retention: std::time::Duration,
    /// How many bytes of processed traces and segment tables this process keeps across
    /// requests (`--library-cache-mb`; 0 keeps none).
    pub library_cache_bytes: usize,
}

/// [`Config::idempotency_retention`] by default: 24 hours.
pub const DEFAULT_IDEMPOTENCY_RETENTION: std::time::Duration =
    std::time::Duration::from_secs(24 * 60 * 60);

/// [`Config::max_iterations_per_key`] by default: ten times the paper's m.
pub const DEFAULT_MAX_ITERATIONS_PER_KEY: i64 = 100;

impl Default for Config {
    fn default() -> Self {
        Config {
            cpu_workers: cores(),
            simulation: profeasm_sim::Settings::default(),
            job_lease: crate::worker::Lease::default(),
            storage_retry: crate::worker::DEFAULT_STORAGE_RETRY,
            max_iterations_per_key: DEFAULT_MAX_ITERATIONS_PER_KEY,
            idempotency_retention: DEFAULT_IDEMPOTENCY_RETENTION,
            library_cache_bytes: library::DEFAULT_CAPACITY_BYTES,
        }
    }
}

/// The machine's cores, the default for every pool.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(2, |n| n.get())
}

/// What every use case runs against: the database, the simulation workers to wake, the
/// slots for CPU-heavy work, and the metrics the workers and the HTTP layer record into.
/// Cheap to clone.
#[derive(Clone)]
pub struct App {
    db: Pool,
    workers: Workers,
    cpu: Arc<Semaphore>,
    cpu_workers: u32,
    max_iterations_per_key: i64,
    idempotency_retention: std::time::Duration,
    library: Arc<library::LibraryCache>,
    metrics: Arc<Metrics>,
}

impl App {
    /// The application over an open database; its simulation workers are not started (see
    /// [`Workers::start`]).
    pub fn new(db: Pool, config: Config) -> Self {
        let metrics = Arc::new(Metrics::default());
        App {
            cpu: Arc::new(Semaphore::new(config.cpu_workers.max(1))),
            cpu_workers: u32::try_from(config.cpu_workers.max(1)).unwrap_or(u32::MAX),
            workers: Workers::new(
                db.clone(),
                config.simulation,
                config.job_lease,
                config.storage_retry,
                metrics.clone(),
            ),
            max_iterations_per_key: config.max_iterations_per_key,
            idempotency_retention: config.idempotency_retention,
            library: Arc::new(library::LibraryCache::new(config.library_cache_bytes)),
            metrics,
            db,
        }
    }

    /// The process's metrics.
    pub fn metrics(&self) -> &Arc<Metrics> {
        &self.metrics
    }

    /// The simulation worker pool, to start, drain or shut down.
    pub fn workers(&self) -> &Workers {
        &self.workers
    }

    /// Refuses to add `adding` iterations to a key that has `have` (recorded or queued) when
    /// that passes [`Config::max_iterations_per_key`].
    pub(crate) fn check_room(&self, key: &RecordingKey, have: i64, adding: i64) -> Result<()> {
        let most = self.max_iterations_per_key;
        if have + adding <= most {
            return Ok(());
        }
        let key = match key {
            RecordingKey::Single { primitive } => format!("single {primitive}"),
            RecordingKey::StartSingle { primitive } => format!("start_single {primitive}"),
            RecordingKey::Interpolation { from, to } => format!("interpolation {from} -> {to}"),
        };
        Err(Error::invalid(
            "",
            format!(
                "recording {key} has {have} iterations recorded or queued; {adding} more would pass the {most} a key may have (--max-iterations-per-key)"
            ),
        ))
    }

    /// Whether the service can do its work: the database takes writes, its migrations are
    /// those of this build, and every simulation worker that was started still runs.
    pub async fn readiness(&self) -> Result<Readiness> {
        let database = storage::readiness(&self.db).await?;
        let (workers_alive, workers_started) = self.workers.alive();
        Ok(Readiness {
            ready: database.writable
                && database.migrations_current
                && workers_alive == workers_started,
            database_writable: database.writable,
            migrations_current: database.migrations_current,
            workers_alive,
            workers_started,
        })
    }

    /// What the cache of processed libraries holds and has served.
    pub fn library_cache(&self) -> library::CacheStats {
        self.library.stats()
    }

    /// Whether the database answers.
    pub async fn health(&self) -> Result<()> {
        Ok(storage::ping(&self.db).await?)
    }

    /// Runs CPU-bound work on the blocking pool, at most `cpu_workers` at a time, so the
    /// executor keeps serving requests.
    pub(crate) async fn run_cpu<T: Send + 'static>(
        &self,
        work: impl FnOnce() -> T + Send + 'static,
    ) -> Result<T> {
        self.cpu_slot().await?.run(work).await
    }

    /// Waits for one of the `cpu_workers` slots. A use case that loads data for CPU work takes
    /// its slot first, so at most that many requests hold their loaded data at once, however
    /// many wait.
    pub(crate) async fn cpu_slot(&self) -> Result<CpuSlot> {
        self.cpu_slots(1).await
    }

    /// Waits for `threads` slots at once (at most `cpu_workers`), for work that runs on that
    /// many threads; [`CpuSlot::threads`] says how many were taken.
    pub(crate) async fn cpu_slots(&self, threads: u32) -> Result<CpuSlot> {
        let threads = threads.clamp(1, self.cpu_workers);
        let permit = self
            .cpu
            .clone()
            .acquire_many_owned(threads)
            .await
            .map_err(Error::internal)?;
        Ok(CpuSlot {
            _permit: permit,
            threads,
        })
    }
}

/// What [`App::readiness`] found.
#[derive(Debug, serde::Serialize)]
pub struct Readiness {
    /// Every check below passed.
    pub ready: bool,
    /// The database took a real write in time (`storage::readiness`).
    pub database_writable: bool,
    /// Every migration of this build is applied.
    pub migrations_current: bool,
    /// Simulation workers still running.
    pub workers_alive: usize,
    /// Simulation workers started.
    pub workers_started: usize,
}

/// One of the slots for CPU-heavy work (see [`App::cpu_slot`]).
pub(crate) struct CpuSlot {
    _permit: tokio::sync::OwnedSemaphorePermit,
    threads: u32,
}

impl CpuSlot {
    /// How many threads the work may use.
    pub(crate) fn threads(&self) -> usize {
        self.threads as usize
    }

    /// Runs the work on the blocking pool, keeping the slot until it is done.
    pub(crate) async fn run<T: Send + 'static>(
        self,
        work: impl FnOnce() -> T + Send + 'static,
    ) -> Result<T> {
        // The slot moves into the task: a client that hangs up does not free it while the
        // computation still runs.
        Ok(tokio::task::spawn_blocking(move || {
            let _slot = self;
            work()
        })
        .await?)
    }
}

/// The robot a name names, or [`Error::NotFound`].
pub(crate) async fn find_robot(conn: &mut Connection, name: &str) -> Result<Robot> {
    storage::robots::find(conn, name)
        .await?
        .ok_or_else(|| Error::NotFound(format!("there is no robot named {name:?}")))
}

/// For optional members whose schema does not allow null: absent is `None` (with
/// `#[serde(default)]`), null is refused like any other value of the wrong type.
pub fn present<'de, D, T>(deserializer: D) -> std::result::Result<Option<T>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de>,
{
    T::deserialize(deserializer).map(Some)
}

/// An uploaded file's text; `what` names the file in the error.
pub(crate) fn file_text<'b>(file: &'b [u8], what: &str) -> Result<&'b str> {
    std::str::from_utf8(file).map_err(|e| {
        Error::invalid(
            "",
            format!("the {what} is not UTF-8 (byte {})", e.valid_up_to()),
        )
    })
}
