//! The application layer: one function per use case (register a robot, import a primitive,
//! predict a batch, queue a fill, evaluate, …) over a storage handle. Use cases validate what
//! the edge could not (names that must exist, rules across fields), own their transactions,
//! run CPU-heavy work off the async executor, and answer with serializable results or an
//! [`error::Error`]. They know nothing of HTTP: the `http` layer extracts, calls one of them and
//! shapes the answer; the command line (`experiment`) calls the same functions.

pub mod error;
pub mod evaluations;
pub mod experiment;
pub mod figures;
pub mod jobs;
pub mod predictions;
pub mod primitives;
pub mod recordings;
pub mod robots;
pub mod sequences;
pub mod simulations;
pub mod trials;

use crate::storage::{self, robots::Robot};

/// A page of a list, oldest first, as every list use case answers it.
pub use crate::storage::Page;
use crate::worker::Workers;
use error::{Error, Result};
use serde::Deserialize;
use sqlx::{SqliteConnection, SqlitePool};
use std::sync::Arc;
use tokio::sync::Semaphore;

/// Settings of the use cases themselves (where the service listens is the server's business).
#[derive(Debug, Clone)]
pub struct Config {
    /// How many CPU-heavy computations (prediction batches, file parsing) run at once.
    pub cpu_workers: usize,
    /// The simulator's step and solver settings for every job.
    pub simulation: profeasm_sim::Settings,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            cpu_workers: cores(),
            simulation: profeasm_sim::Settings::default(),
        }
    }
}

/// The machine's cores, the default for every pool.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(2, |n| n.get())
}

/// What every use case runs against: the database, the simulation workers to wake, and the
/// slots for CPU-heavy work. Cheap to clone.
#[derive(Clone)]
pub struct App {
    db: SqlitePool,
    workers: Workers,
    cpu: Arc<Semaphore>,
}

impl App {
    /// The application over an open database; its simulation workers are not started (see
    /// [`Workers::start`]).
    pub fn new(db: SqlitePool, config: Config) -> Self {
        App {
            cpu: Arc::new(Semaphore::new(config.cpu_workers.max(1))),
            workers: Workers::new(db.clone(), config.simulation),
            db,
        }
    }

    /// The simulation worker pool, to start, drain or shut down.
    pub fn workers(&self) -> &Workers {
        &self.workers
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
        let permit = self
            .cpu
            .clone()
            .acquire_owned()
            .await
            .map_err(Error::internal)?;
        // The permit moves into the task: a client that hangs up does not free a slot while
        // its computation still runs.
        Ok(tokio::task::spawn_blocking(move || {
            let _permit = permit;
            work()
        })
        .await?)
    }
}

/// The robot a name names, or [`Error::NotFound`].
pub(crate) async fn find_robot(conn: &mut SqliteConnection, name: &str) -> Result<Robot> {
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
