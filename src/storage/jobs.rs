//! The simulation job queue: the `jobs` table. Jobs are claimed with one atomic UPDATE and
//! never held in a transaction while they run: claim, simulate, store each iteration in a
//! short transaction.
//!
//! Statuses are bound from [`JobStatus`], never quoted in the SQL.

use super::Page;
use profeasm_core::domain::{JobKind, JobStatus, Name};
use sqlx::SqliteConnection;
use sqlx::types::Json;

/// A stored job.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct Job {
    /// The row id, which addresses the job.
    pub id: i64,
    /// The robot whose primitives the job executes.
    pub robot_id: i64,
    /// What the job executes.
    #[sqlx(try_from = "String")]
    pub kind: JobKind,
    /// `[P]` for single/start_single, `[from, to]` for interpolation, the sequence for sequence.
    #[sqlx(json)]
    pub primitives: Vec<Name>,
    /// How many iterations the job records.
    pub iterations: i64,
    /// How many of them are stored.
    pub completed: i64,
    /// The seed of the first iteration's simulation.
    pub seed: i64,
    /// Where the job is in its life.
    #[sqlx(try_from = "String")]
    pub status: JobStatus,
    /// Why a failed job failed.
    pub error: Option<String>,
    /// When the job was queued (RFC 3339, UTC, as the other times).
    pub created_at: String,
    /// When the job was first claimed (a requeued job keeps it).
    pub started_at: Option<String>,
    /// When the job ended.
    pub finished_at: Option<String>,
}

/// What a new job is given; it starts queued.
pub struct NewJob {
    /// As [`Job::kind`].
    pub kind: JobKind,
    /// As [`Job::primitives`].
    pub primitives: Vec<Name>,
    /// As [`Job::iterations`].
    pub iterations: i64,
    /// As [`Job::seed`].
    pub seed: i64,
}

/// The columns a [`Job`] is read from.
macro_rules! columns {
    () => {
        "id, robot_id, kind, primitives, iterations, completed, seed, status, error, created_at, started_at, finished_at"
    };
}

/// The current time as the schema's timestamps spell it.
macro_rules! now {
    () => {
        "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')"
    };
}

/// The statuses of a job that has not ended, bound to `status IN (?, ?)`.
const UNFINISHED: [JobStatus; 2] = [JobStatus::Queued, JobStatus::Running];

/// Queues a new job for the robot.
pub async fn insert(
    conn: &mut SqliteConnection,
    robot_id: i64,
    job: &NewJob,
) -> Result<Job, sqlx::Error> {
    sqlx::query_as(concat!(
        "INSERT INTO jobs (robot_id, kind, primitives, iterations, seed, status)
         VALUES (?, ?, ?, ?, ?, ?) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(job.kind.as_str())
    .bind(Json(&job.primitives))
    .bind(job.iterations)
    .bind(job.seed)
    .bind(JobStatus::Queued.as_str())
    .fetch_one(conn)
    .await
}

/// The job with this id, of any robot.
pub async fn get(conn: &mut SqliteConnection, id: i64) -> Result<Option<Job>, sqlx::Error> {
    sqlx::query_as(concat!("SELECT ", columns!(), " FROM jobs WHERE id = ?"))
        .bind(id)
        .fetch_optional(conn)
        .await
}

/// A page of the robot's jobs in creation (id) order.
pub async fn list(
    conn: &mut SqliteConnection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Job>, sqlx::Error> {
    super::robot_page(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM jobs WHERE robot_id = ? AND id > ? ORDER BY id LIMIT ?"
        ),
        robot_id,
        after,
        limit,
        |j: &Job| j.id,
    )
    .await
}

/// The jobs of a robot that are still to run or running: what a fill must not queue again.
pub async fn pending(conn: &mut SqliteConnection, robot_id: i64) -> Result<Vec<Job>, sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM jobs WHERE robot_id = ? AND status IN (?, ?) ORDER BY id"
    ))
    .bind(robot_id)
    .bind(UNFINISHED[0].as_str())
    .bind(UNFINISHED[1].as_str())
    .fetch_all(conn)
    .await
}

/// How many jobs there are in each status that has any, by the status's spelling.
pub async fn count_by_status(
    conn: &mut SqliteConnection,
) -> Result<Vec<(String, i64)>, sqlx::Error> {
    sqlx::query_as("SELECT status, COUNT(*) FROM jobs GROUP BY status ORDER BY status")
        .fetch_all(conn)
        .await
}

/// Takes the oldest queued job and marks it running, atomically.
pub async fn claim_next(conn: &mut SqliteConnection) -> Result<Option<Job>, sqlx::Error> {
    sqlx::query_as(concat!(
        "UPDATE jobs SET status = ?1, started_at = coalesce(started_at, ",
        now!(),
        ")
         WHERE id = (SELECT id FROM jobs WHERE status = ?2 ORDER BY id LIMIT 1)
         RETURNING ",
        columns!()
    ))
    .bind(JobStatus::Running.as_str())
    .bind(JobStatus::Queued.as_str())
    .fetch_optional(conn)
    .await
}

/// Counts one more finished iteration of a running job; false when the job is no longer
/// running (it was cancelled), in which case the caller rolls back what it stored.
pub async fn count_iteration(conn: &mut SqliteConnection, id: i64) -> Result<bool, sqlx::Error> {
    let done = sqlx::query("UPDATE jobs SET completed = completed + 1 WHERE id = ? AND status = ?")
        .bind(id)
        .bind(JobStatus::Running.as_str())
        .execute(conn)
        .await?;
    Ok(done.rows_affected() == 1)
}

/// Ends a running job as succeeded or failed (a cancelled job stays cancelled).
pub async fn finish(
    conn: &mut SqliteConnection,
    id: i64,
    status: JobStatus,
    error: Option<&str>,
) -> Result<(), sqlx::Error> {
    sqlx::query(concat!(
        "UPDATE jobs SET status = ?, error = ?, finished_at = ",
        now!(),
        " WHERE id = ? AND status = ?"
    ))
    .bind(status.as_str())
    .bind(error)
    .bind(id)
    .bind(JobStatus::Running.as_str())
    .execute(conn)
    .await?;
    Ok(())
}

/// Cancels a job that has not ended and returns it as it is afterwards; None when the job is
/// unknown or had ended already.
pub async fn cancel(conn: &mut SqliteConnection, id: i64) -> Result<Option<Job>, sqlx::Error> {
    sqlx::query_as(concat!(
        "UPDATE jobs SET status = ?, finished_at = ",
        now!(),
        " WHERE id = ? AND status IN (?, ?) RETURNING ",
        columns!()
    ))
    .bind(JobStatus::Cancelled.as_str())
    .bind(id)
    .bind(UNFINISHED[0].as_str())
    .bind(UNFINISHED[1].as_str())
    .fetch_optional(conn)
    .await
}

/// Puts back in the queue the jobs a previous process left running when it stopped or crashed;
/// their finished iterations are kept, so they resume where they were.
pub async fn requeue_interrupted(conn: &mut SqliteConnection) -> Result<u64, sqlx::Error> {
    let done = sqlx::query("UPDATE jobs SET status = ? WHERE status = ?")
        .bind(JobStatus::Queued.as_str())
        .bind(JobStatus::Running.as_str())
        .execute(conn)
        .await?;
    Ok(done.rows_affected())
}

/// Puts one interrupted job back in the queue (this process is shutting down).
pub async fn requeue_interrupted_job(
    conn: &mut SqliteConnection,
    id: i64,
) -> Result<(), sqlx::Error> {
    sqlx::query("UPDATE jobs SET status = ? WHERE id = ? AND status = ?")
        .bind(JobStatus::Queued.as_str())
        .bind(id)
        .bind(JobStatus::Running.as_str())
        .execute(conn)
        .await?;
    Ok(())
}
