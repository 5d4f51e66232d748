//! Experiments run through the API: the `experiments` table (options, where the run is, its
//! report) and `experiment_jobs`, the simulation jobs each queued.
//!
//! An unfinished experiment is leased to the process orchestrating it, as a running job is
//! ([`super::leases`]): `owner`, `lease_token` and `lease_expires_at` (unix milliseconds, the
//! database's clock), which its heartbeat keeps extending. Every write of the orchestration
//! applies only while the row still names its [`Claim`] and has not ended, so a cancelled experiment stays
//! cancelled and a deleted one stays gone. An experiment whose lease expired lost its
//! orchestration with its process and is failed ([`fail_abandoned`]): nothing resumes it.
//!
//! Statuses are [`JobStatus`]'s spellings, bound, never quoted in the SQL.

use super::leases::{Claim, millis};
use super::{Connection, JsonText, Page, json_text};
use profeasm_core::domain::JobStatus;
use std::time::Duration;

/// A stored experiment.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct Experiment {
    /// The row id, which addresses the experiment.
    pub id: i64,
    /// The robot whose library it runs on.
    pub robot_id: i64,
    /// The options as resolved when it was created.
    #[sqlx(try_from = "JsonText")]
    pub options: serde_json::Value,
    /// Where it is in its life (queued, running, succeeded, failed, cancelled).
    #[sqlx(try_from = "String")]
    pub status: JobStatus,
    /// The stage it is at (or ended at); None before it started.
    pub stage: Option<String>,
    /// Units of the stage done.
    pub done: i64,
    /// Units of the stage in all.
    pub total: i64,
    /// The report, once it succeeded.
    #[sqlx(try_from = "JsonText")]
    pub report: Option<serde_json::Value>,
    /// Why it failed.
    pub error: Option<String>,
    /// The instance id of the process orchestrating it, while it is unfinished.
    pub owner: Option<String>,
    /// Until when (unix ms) the owner holds it unless it renews the lease.
    pub lease_expires_at: Option<i64>,
    /// Which claim of the row holds it (see [`Experiment::claim`]).
    pub lease_token: i64,
    /// When it was created (RFC 3339, UTC, as the other times).
    pub created_at: String,
    /// When its orchestration started.
    pub started_at: Option<String>,
    /// When it ended.
    pub finished_at: Option<String>,
}

/// The columns an [`Experiment`] is read from.
macro_rules! columns {
    () => {
        "id, robot_id, options, status, stage, done, total, report, error, owner, lease_expires_at, lease_token, created_at, started_at, finished_at"
    };
}

/// The statuses of an experiment that has not ended.
const UNFINISHED: [JobStatus; 2] = [JobStatus::Queued, JobStatus::Running];

/// Stores a new experiment of the robot, queued and leased to `owner` for `lease`; fails with
/// a unique violation while the robot has an unfinished one.
pub async fn insert(
    conn: &mut Connection,
    robot_id: i64,
    options: &serde_json::Value,
    owner: &str,
    lease: Duration,
) -> Result<Experiment, sqlx::Error> {
    let sql = sql!(
        "INSERT INTO experiments (robot_id, options, status, owner, lease_token, lease_expires_at)
         VALUES ($1, $2, $3, $4, 1, " NOW_MS " + $5) RETURNING " [columns!()]
    );
    sqlx::query_as(sql.of(conn))
        .bind(robot_id)
        .bind(json_text(options))
        .bind(JobStatus::Queued.as_str())
        .bind(owner)
        .bind(millis(lease))
        .fetch_one(conn)
        .await
}

/// The experiment with this id, of any robot.
pub async fn get(conn: &mut Connection, id: i64) -> Result<Option<Experiment>, sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM experiments WHERE id = $1"
    ))
    .bind(id)
    .fetch_optional(conn)
    .await
}

/// The robot's experiment with this id.
pub async fn find(
    conn: &mut Connection,
    robot_id: i64,
    id: i64,
) -> Result<Option<Experiment>, sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM experiments WHERE robot_id = $1 AND id = $2"
    ))
    .bind(robot_id)
    .bind(id)
    .fetch_optional(conn)
    .await
}

/// A page of the robot's experiments in creation (id) order.
pub async fn list(
    conn: &mut Connection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Experiment>, sqlx::Error> {
    super::robot_page(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM experiments WHERE robot_id = $1 AND id > $2 ORDER BY id LIMIT $3"
        ),
        robot_id,
        after,
        limit,
        |e: &Experiment| e.id,
    )
    .await
}

/// The robot's `limit` latest experiments, newest first.
pub async fn latest(
    conn: &mut Connection,
    robot_id: i64,
    limit: u32,
) -> Result<Vec<Experiment>, sqlx::Error> {
    super::robot_latest(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM experiments WHERE robot_id = $1 ORDER BY id DESC LIMIT $2"
        ),
        robot_id,
        limit,
    )
    .await
}

/// Marks a queued experiment `claim` holds running; false when it is no longer queued or no
/// longer the claim's (cancelled, or deleted with its robot).
pub async fn start(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
    lease: Duration,
) -> Result<bool, sqlx::Error> {
    let sql = sql!(
        "UPDATE experiments SET status = $1, started_at = " NOW ", lease_expires_at = " NOW_MS
        " + $2 WHERE id = $3 AND owner = $4 AND lease_token = $6 AND status = $5"
    );
    let done = sqlx::query(sql.of(conn))
        .bind(JobStatus::Running.as_str())
        .bind(millis(lease))
        .bind(id)
        .bind(&claim.owner)
        .bind(JobStatus::Queued.as_str())
        .bind(claim.token)
        .execute(conn)
        .await?;
    Ok(done.rows_affected() == 1)
}

/// Records where a running experiment `claim` holds is, renewing its lease; false when it is
/// no longer running or no longer the claim's.
pub async fn progress(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
    (stage, done, total): (&str, i64, i64),
    lease: Duration,
) -> Result<bool, sqlx::Error> {
    let sql = sql!(
        "UPDATE experiments SET stage = $1, done = $2, total = $3, lease_expires_at = " NOW_MS
        " + $4 WHERE id = $5 AND owner = $6 AND lease_token = $8 AND status = $7"
    );
    let updated = sqlx::query(sql.of(conn))
        .bind(stage)
        .bind(done)
        .bind(total)
        .bind(millis(lease))
        .bind(id)
        .bind(&claim.owner)
        .bind(JobStatus::Running.as_str())
        .bind(claim.token)
        .execute(conn)
        .await?;
    Ok(updated.rows_affected() == 1)
}

/// Extends the lease of an unfinished experiment `claim` holds; false when it ended or is no
/// longer the claim's.
pub async fn renew(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
    lease: Duration,
) -> Result<bool, sqlx::Error> {
    let sql = sql!(
        "UPDATE experiments SET lease_expires_at = " NOW_MS " + $1
         WHERE id = $2 AND owner = $3 AND lease_token = $6 AND status IN ($4, $5)"
    );
    let done = sqlx::query(sql.of(conn))
        .bind(millis(lease))
        .bind(id)
        .bind(&claim.owner)
        .bind(UNFINISHED[0].as_str())
        .bind(UNFINISHED[1].as_str())
        .bind(claim.token)
        .execute(conn)
        .await?;
    Ok(done.rows_affected() == 1)
}

/// Ends an unfinished experiment `claim` holds as succeeded (with its report) or failed (with
/// why) and releases its lease; false (nothing changes) when it ended already or is no longer
/// the claim's.
pub async fn finish(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
    status: JobStatus,
    report: Option<&serde_json::Value>,
    error: Option<&str>,
) -> Result<bool, sqlx::Error> {
    let sql = sql!(
        "UPDATE experiments SET status = $1, report = $2, error = $3, owner = NULL,
                lease_expires_at = NULL, finished_at = " NOW "
         WHERE id = $4 AND owner = $5 AND lease_token = $8 AND status IN ($6, $7)"
    );
    let done = sqlx::query(sql.of(conn))
        .bind(status.as_str())
        .bind(report.map(json_text))
        .bind(error)
        .bind(id)
        .bind(&claim.owner)
        .bind(UNFINISHED[0].as_str())
        .bind(UNFINISHED[1].as_str())
        .bind(claim.token)
        .execute(conn)
        .await?;
    Ok(done.rows_affected() == 1)
}

/// Cancels an experiment that has not ended and returns it as it is afterwards; None when it
/// had ended already.
pub async fn cancel(conn: &mut Connection, id: i64) -> Result<Option<Experiment>, sqlx::Error> {
    let sql = sql!(
        "UPDATE experiments SET status = $1, owner = NULL, lease_expires_at = NULL,
                finished_at = " NOW " WHERE id = $2 AND status IN ($3, $4) RETURNING " [columns!()]
    );
    sqlx::query_as(sql.of(conn))
        .bind(JobStatus::Cancelled.as_str())
        .bind(id)
        .bind(UNFINISHED[0].as_str())
        .bind(UNFINISHED[1].as_str())
        .fetch_optional(conn)
        .await
}

/// Fails, with `error`, every unfinished experiment whose lease has expired (its process
/// stopped or crashed), or, with `owner`, every unfinished one of that owner whatever its
/// lease (the owner is shutting down). Returns their ids.
pub async fn fail_abandoned(
    conn: &mut Connection,
    owner: Option<&str>,
    error: &str,
) -> Result<Vec<i64>, sqlx::Error> {
    let sql = sql!(
        "UPDATE experiments SET status = $1, error = $2, owner = NULL, lease_expires_at = NULL,
                finished_at = " NOW "
         WHERE status IN ($3, $4) AND (owner = $5 OR ($5 IS NULL AND
               (owner IS NULL OR lease_expires_at IS NULL OR lease_expires_at <= " NOW_MS ")))
         RETURNING id"
    );
    sqlx::query_scalar(sql.of(conn))
        .bind(JobStatus::Failed.as_str())
        .bind(error)
        .bind(UNFINISHED[0].as_str())
        .bind(UNFINISHED[1].as_str())
        .bind(owner)
        .fetch_all(conn)
        .await
}

impl Experiment {
    /// The claim its orchestrating process holds on it as it was read: None once it ended.
    pub fn claim(&self) -> Option<Claim> {
        self.owner.clone().map(|owner| Claim {
            owner,
            token: self.lease_token,
        })
    }
}

/// Links jobs an experiment queued to it.
pub async fn link_jobs(
    conn: &mut Connection,
    experiment_id: i64,
    job_ids: &[i64],
) -> Result<(), sqlx::Error> {
    for job_id in job_ids {
        sqlx::query("INSERT INTO experiment_jobs (experiment_id, job_id) VALUES ($1, $2)")
            .bind(experiment_id)
            .bind(job_id)
            .execute(&mut *conn)
            .await?;
    }
    Ok(())
}

/// The ids of the jobs an experiment queued that are still queued or running.
pub async fn unfinished_jobs(
    conn: &mut Connection,
    experiment_id: i64,
) -> Result<Vec<i64>, sqlx::Error> {
    sqlx::query_scalar(
        "SELECT j.id FROM experiment_jobs e JOIN jobs j ON j.id = e.job_id
          WHERE e.experiment_id = $1 AND j.status IN ($2, $3) ORDER BY j.id",
    )
    .bind(experiment_id)
    .bind(UNFINISHED[0].as_str())
    .bind(UNFINISHED[1].as_str())
    .fetch_all(conn)
    .await
}
