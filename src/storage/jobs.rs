//! The simulation job queue. Jobs are claimed with one atomic UPDATE and never held in a
//! transaction while they run: claim, simulate, store each iteration in a short transaction.

use super::{Page, enum_column, json_column};
use profeasm_core::domain::{JobKind, JobStatus, Name};
use sqlx::sqlite::SqliteRow;
use sqlx::{Row, SqliteConnection};

#[derive(Debug, Clone)]
pub struct Job {
    pub id: i64,
    pub robot_id: i64,
    pub kind: JobKind,
    /// `[P]` for single/start_single, `[from, to]` for interpolation, the sequence for sequence.
    pub primitives: Vec<Name>,
    pub iterations: i64,
    pub completed: i64,
    pub seed: i64,
    pub status: JobStatus,
    pub error: Option<String>,
    pub created_at: String,
    pub started_at: Option<String>,
    pub finished_at: Option<String>,
}

pub struct NewJob {
    pub kind: JobKind,
    pub primitives: Vec<Name>,
    pub iterations: i64,
    pub seed: i64,
}

macro_rules! columns {
    () => {
        "id, robot_id, kind, primitives, iterations, completed, seed, status, error, created_at, started_at, finished_at"
    };
}

fn from_row(row: &SqliteRow) -> Result<Job, sqlx::Error> {
    Ok(Job {
        id: row.try_get("id")?,
        robot_id: row.try_get("robot_id")?,
        kind: enum_column(row, "kind", JobKind::parse)?,
        primitives: json_column(row, "primitives")?,
        iterations: row.try_get("iterations")?,
        completed: row.try_get("completed")?,
        seed: row.try_get("seed")?,
        status: enum_column(row, "status", JobStatus::parse)?,
        error: row.try_get("error")?,
        created_at: row.try_get("created_at")?,
        started_at: row.try_get("started_at")?,
        finished_at: row.try_get("finished_at")?,
    })
}

pub async fn insert(
    conn: &mut SqliteConnection,
    robot_id: i64,
    job: &NewJob,
) -> Result<Job, sqlx::Error> {
    let row = sqlx::query(concat!(
        "INSERT INTO jobs (robot_id, kind, primitives, iterations, seed) VALUES (?, ?, ?, ?, ?) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(job.kind.as_str())
    .bind(serde_json::to_string(&job.primitives).expect("names serialize"))
    .bind(job.iterations)
    .bind(job.seed)
    .fetch_one(conn)
    .await?;
    from_row(&row)
}

pub async fn get(conn: &mut SqliteConnection, id: i64) -> Result<Option<Job>, sqlx::Error> {
    let row = sqlx::query(concat!("SELECT ", columns!(), " FROM jobs WHERE id = ?"))
        .bind(id)
        .fetch_optional(conn)
        .await?;
    row.as_ref().map(from_row).transpose()
}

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
        from_row,
        |j| j.id,
    )
    .await
}

/// The jobs of a robot that are still to run or running: what a fill must not queue again.
pub async fn pending(conn: &mut SqliteConnection, robot_id: i64) -> Result<Vec<Job>, sqlx::Error> {
    let rows = sqlx::query(concat!(
        "SELECT ",
        columns!(),
        " FROM jobs WHERE robot_id = ? AND status IN ('queued', 'running') ORDER BY id"
    ))
    .bind(robot_id)
    .fetch_all(conn)
    .await?;
    rows.iter().map(from_row).collect()
}

/// How many jobs there are in each status that has any.
pub async fn count_by_status(
    conn: &mut SqliteConnection,
) -> Result<Vec<(String, i64)>, sqlx::Error> {
    sqlx::query_as("SELECT status, COUNT(*) FROM jobs GROUP BY status ORDER BY status")
        .fetch_all(conn)
        .await
}

/// Takes the oldest queued job and marks it running, atomically.
pub async fn claim_next(conn: &mut SqliteConnection) -> Result<Option<Job>, sqlx::Error> {
    let row = sqlx::query(concat!(
        "UPDATE jobs SET status = 'running', started_at = coalesce(started_at, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
         WHERE id = (SELECT id FROM jobs WHERE status = 'queued' ORDER BY id LIMIT 1)
         RETURNING ",
        columns!()
    ))
    .fetch_optional(conn)
    .await?;
    row.as_ref().map(from_row).transpose()
}

/// Counts one more finished iteration of a running job; false when the job is no longer
/// running (it was cancelled), in which case the caller rolls back what it stored.
pub async fn count_iteration(conn: &mut SqliteConnection, id: i64) -> Result<bool, sqlx::Error> {
    let done = sqlx::query(
        "UPDATE jobs SET completed = completed + 1 WHERE id = ? AND status = 'running'",
    )
    .bind(id)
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
    sqlx::query(
        "UPDATE jobs SET status = ?, error = ?, finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE id = ? AND status = 'running'",
    )
    .bind(status.as_str())
    .bind(error)
    .bind(id)
    .execute(conn)
    .await?;
    Ok(())
}

/// Cancels a job that has not ended and returns it as it is afterwards; None when the job is
/// unknown or had ended already.
pub async fn cancel(conn: &mut SqliteConnection, id: i64) -> Result<Option<Job>, sqlx::Error> {
    let row = sqlx::query(concat!(
        "UPDATE jobs SET status = 'cancelled', finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE id = ? AND status IN ('queued', 'running') RETURNING ",
        columns!()
    ))
    .bind(id)
    .fetch_optional(conn)
    .await?;
    row.as_ref().map(from_row).transpose()
}

/// Puts back in the queue the jobs a previous process left running when it stopped or crashed;
/// their finished iterations are kept, so they resume where they were.
pub async fn requeue_interrupted(conn: &mut SqliteConnection) -> Result<u64, sqlx::Error> {
    let done = sqlx::query("UPDATE jobs SET status = 'queued' WHERE status = 'running'")
        .execute(conn)
        .await?;
    Ok(done.rows_affected())
}

/// Puts one interrupted job back in the queue (this process is shutting down).
pub async fn requeue_interrupted_job(
    conn: &mut SqliteConnection,
    id: i64,
) -> Result<(), sqlx::Error> {
    sqlx::query("UPDATE jobs SET status = 'queued' WHERE id = ? AND status = 'running'")
        .bind(id)
        .execute(conn)
        .await?;
    Ok(())
}
