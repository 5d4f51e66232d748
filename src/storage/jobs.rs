//! The simulation job queue: the `jobs` table. Jobs are claimed with one atomic UPDATE and
//! never held in a transaction while they run: claim, simulate, store each iteration in a
//! short transaction.
//!
//! Several processes, and several runners of one process, may serve one database, so a claimed
//! job is leased ([`super::leases`]): it records its owner (the claiming process's instance
//! id), the claim's token and when the lease expires (unix milliseconds, the database's clock),
//! which the claim's heartbeat keeps extending ([`renew`]). Only a job whose lease has expired
//! goes back to the queue ([`requeue_expired`]), and every write a runner makes for a running
//! job (counting an iteration, finishing, re-queueing) applies only while the row still names
//! its [`Claim`]. Claims and stores are ordered by SQLite's write lock, or on PostgreSQL by the
//! job row's lock (each of those writes is one UPDATE of the row, and a claim passes over rows
//! being claimed with `FOR UPDATE SKIP LOCKED`), so a job re-queued after its lease expired
//! resumes exactly after the last iteration its old claim stored, and the old claim can store
//! no more, whichever process or runner holds it.
//!
//! Statuses are bound from [`JobStatus`], never quoted in the SQL.

use super::leases::{Claim, millis};
use super::{Connection, JsonText, Page, json_text};
use profeasm_core::domain::{JobKind, JobStatus, Name};
use serde::{Deserialize, Serialize};
use sqlx::Any;
use sqlx::any::AnyArguments;
use sqlx::query::Query;
use std::time::Duration;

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
    #[sqlx(try_from = "JsonText")]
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
    /// The instance id of the process running the job; None unless it is running (and for a
    /// job a process from before leases claimed).
    pub owner: Option<String>,
    /// Until when (unix milliseconds) the owner holds the job unless it renews the lease.
    pub lease_expires_at: Option<i64>,
    /// Attempts to store an iteration that failed, each tried again.
    pub attempts: i64,
    /// Which claim of the job holds it (see [`Job::claim`]).
    pub lease_token: i64,
    /// While the running job's store keeps failing with an error that passes: why, and when it
    /// is tried next.
    #[sqlx(try_from = "JsonText")]
    pub storage_wait: Option<StorageWait>,
}

impl Job {
    /// The claim a runner holds on the job as it was read: None unless it has an owner.
    pub fn claim(&self) -> Option<Claim> {
        self.owner.clone().map(|owner| Claim {
            owner,
            token: self.lease_token,
        })
    }
}

/// A running job whose store failed with an error that may pass (a full disk, a lost
/// connection, a lock that timed out); its runner keeps the iteration and tries again.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct StorageWait {
    /// When the first of the failures in a row happened (RFC 3339, UTC).
    pub since: String,
    /// The last failure, as the database reported it.
    pub last_error: String,
    /// When the store is tried next (RFC 3339, UTC).
    pub next_attempt_at: String,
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
        "id, robot_id, kind, primitives, iterations, completed, seed, status, error, created_at, started_at, finished_at, owner, lease_expires_at, attempts, lease_token, storage_wait"
    };
}

/// The statuses of a job that has not ended, bound to `status IN ($a, $b)`.
const UNFINISHED: [JobStatus; 2] = [JobStatus::Queued, JobStatus::Running];

/// Queues a new job for the robot.
pub async fn insert(
    conn: &mut Connection,
    robot_id: i64,
    job: &NewJob,
) -> Result<Job, sqlx::Error> {
    sqlx::query_as(concat!(
        "INSERT INTO jobs (robot_id, kind, primitives, iterations, seed, status)
         VALUES ($1, $2, $3, $4, $5, $6) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(job.kind.as_str())
    .bind(json_text(&job.primitives))
    .bind(job.iterations)
    .bind(job.seed)
    .bind(JobStatus::Queued.as_str())
    .fetch_one(conn)
    .await
}

/// The job with this id, of any robot.
pub async fn get(conn: &mut Connection, id: i64) -> Result<Option<Job>, sqlx::Error> {
    sqlx::query_as(concat!("SELECT ", columns!(), " FROM jobs WHERE id = $1"))
        .bind(id)
        .fetch_optional(conn)
        .await
}

/// A page of the robot's jobs in creation (id) order.
pub async fn list(
    conn: &mut Connection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Job>, sqlx::Error> {
    super::robot_page(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM jobs WHERE robot_id = $1 AND id > $2 ORDER BY id LIMIT $3"
        ),
        robot_id,
        after,
        limit,
        |j: &Job| j.id,
    )
    .await
}

/// Which of a robot's jobs a filtered list shows; every filter given must match.
#[derive(Debug, Clone, Copy, Default)]
pub struct Filter<'a> {
    /// Only jobs in this status.
    pub status: Option<&'a str>,
    /// Only jobs with this id or a later one.
    pub first: Option<i64>,
    /// Only jobs with this id or an earlier one.
    pub last: Option<i64>,
}

/// The filter's condition on `jobs`, its parameters from `$2` on.
macro_rules! filtered {
    () => {
        "robot_id = $1 AND ($2 IS NULL OR status = $2)
         AND ($3 IS NULL OR id >= $3) AND ($4 IS NULL OR id <= $4)"
    };
}

/// A page of the robot's jobs that match the filter, in creation (id) order.
pub async fn list_filtered(
    conn: &mut Connection,
    robot_id: i64,
    filter: Filter<'_>,
    after: i64,
    limit: u32,
) -> Result<Page<Job>, sqlx::Error> {
    let query = sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM jobs WHERE ",
        filtered!(),
        " AND id > $5 ORDER BY id LIMIT $6"
    ))
    .bind(robot_id)
    .bind(filter.status)
    .bind(filter.first)
    .bind(filter.last)
    .bind(after);
    super::fetch_page(conn, query, limit, |j: &Job| j.id).await
}

/// How many jobs match the filter, and their iterations stored and asked for in all.
pub async fn totals(
    conn: &mut Connection,
    robot_id: i64,
    filter: Filter<'_>,
) -> Result<(i64, i64, i64), sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT count(*), CAST(coalesce(sum(completed), 0) AS BIGINT),
                CAST(coalesce(sum(iterations), 0) AS BIGINT)
         FROM jobs WHERE ",
        filtered!()
    ))
    .bind(robot_id)
    .bind(filter.status)
    .bind(filter.first)
    .bind(filter.last)
    .fetch_one(conn)
    .await
}

/// The robot's `limit` latest jobs, newest first.
pub async fn latest(
    conn: &mut Connection,
    robot_id: i64,
    limit: u32,
) -> Result<Vec<Job>, sqlx::Error> {
    super::robot_latest(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM jobs WHERE robot_id = $1 ORDER BY id DESC LIMIT $2"
        ),
        robot_id,
        limit,
    )
    .await
}

/// The highest id among the robot's jobs, 0 when it has none.
pub async fn last_id(conn: &mut Connection, robot_id: i64) -> Result<i64, sqlx::Error> {
    sqlx::query_scalar("SELECT COALESCE(MAX(id), 0) FROM jobs WHERE robot_id = $1")
        .bind(robot_id)
        .fetch_one(conn)
        .await
}

/// The jobs of a robot that are still to run or running: what a fill must not queue again.
pub async fn pending(conn: &mut Connection, robot_id: i64) -> Result<Vec<Job>, sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM jobs WHERE robot_id = $1 AND status IN ($2, $3) ORDER BY id"
    ))
    .bind(robot_id)
    .bind(UNFINISHED[0].as_str())
    .bind(UNFINISHED[1].as_str())
    .fetch_all(conn)
    .await
}

/// How many jobs there are in each status that has any, by the status's spelling.
pub async fn count_by_status(conn: &mut Connection) -> Result<Vec<(String, i64)>, sqlx::Error> {
    sqlx::query_as("SELECT status, COUNT(*) FROM jobs GROUP BY status ORDER BY status")
        .fetch_all(conn)
        .await
}

/// Seconds since a schema timestamp column (RFC 3339, UTC) on the database's clock.
macro_rules! seconds_since {
    (sqlite $column:literal) => {
        concat!("(julianday('now') - julianday(", $column, ")) * 86400.0")
    };
    (postgres $column:literal) => {
        concat!(
            "CAST(extract(epoch FROM clock_timestamp() - CAST(",
            $column,
            " AS timestamptz)) AS DOUBLE PRECISION)"
        )
    };
}

/// How long ago the oldest queued job (retries waiting for their time included) was created;
/// None when none is queued.
pub async fn oldest_queued_age_s(conn: &mut Connection) -> Result<Option<f64>, sqlx::Error> {
    let sql = sql!(
        "SELECT " {seconds_since!("created_at")} " FROM jobs WHERE status = $1 ORDER BY id LIMIT 1"
    );
    sqlx::query_scalar(sql.of(conn))
        .bind(JobStatus::Queued.as_str())
        .fetch_optional(conn)
        .await
}

/// Takes the oldest queued job and marks it running, owned by `owner` for `lease` from now,
/// atomically.
pub async fn claim(
    conn: &mut Connection,
    owner: &str,
    lease: Duration,
) -> Result<Option<Job>, sqlx::Error> {
    claim_as(conn, Some(owner), Some(millis(lease))).await
}

/// Takes the oldest queued job and marks it running with no owner and no lease, as a process
/// from before job leases did: nothing can be stored for such a job, and the next start-up
/// re-queues it ([`requeue_interrupted`]). Workers claim with [`claim`]; this is for tools
/// and tests that leave a job as such a process would.
pub async fn claim_next(conn: &mut Connection) -> Result<Option<Job>, sqlx::Error> {
    claim_as(conn, None, None).await
}

async fn claim_as(
    conn: &mut Connection,
    owner: Option<&str>,
    lease_ms: Option<i64>,
) -> Result<Option<Job>, sqlx::Error> {
    let sql = sql!(
        "UPDATE jobs SET status = $1, owner = $3, lease_expires_at = " NOW_MS " + $4,
                lease_token = lease_token + 1, storage_wait = NULL,
                started_at = coalesce(started_at, " NOW ")
         WHERE id = (SELECT id FROM jobs WHERE status = $2 AND (retry_at IS NULL OR retry_at <= "
        NOW_MS ") ORDER BY id LIMIT 1" SKIP_LOCKED ")
         RETURNING " [columns!()]
    );
    sqlx::query_as(sql.of(conn))
        .bind(JobStatus::Running.as_str())
        .bind(JobStatus::Queued.as_str())
        .bind(owner)
        .bind(lease_ms)
        .fetch_optional(conn)
        .await
}

/// The condition every write of a claim adds: the job still runs under that claim. Its
/// parameters are the job's id, then the claim's owner and token, then `running`.
macro_rules! held {
    ($id:literal, $owner:literal, $token:literal, $running:literal) => {
        concat!(
            " WHERE id = $",
            $id,
            " AND owner = $",
            $owner,
            " AND lease_token = $",
            $token,
            " AND status = $",
            $running
        )
    };
}

/// Runs an UPDATE of a job whose last parameters are [`held!`]'s, binding them; whether it
/// changed the job (which then still ran under `claim`).
async fn update_held<'q>(
    conn: &mut Connection,
    query: Query<'q, Any, AnyArguments>,
    id: i64,
    claim: &'q Claim,
) -> Result<bool, sqlx::Error> {
    let done = query
        .bind(id)
        .bind(&claim.owner)
        .bind(claim.token)
        .bind(JobStatus::Running.as_str())
        .execute(conn)
        .await?;
    Ok(done.rows_affected() == 1)
}

/// Extends the lease of a job `claim` runs to `lease` from now; false when the job no longer
/// runs under that claim (cancelled, or re-queued after its lease expired and perhaps claimed
/// again), in which case the claim's runner must stop it.
pub async fn renew(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
    lease: Duration,
) -> Result<bool, sqlx::Error> {
    let sql = sql!("UPDATE jobs SET lease_expires_at = " NOW_MS " + $1" [held!(2, 3, 4, 5)]);
    let query = sqlx::query(sql.of(conn)).bind(millis(lease));
    update_held(conn, query, id, claim).await
}

/// Says, for a job `claim` runs, that storing its iteration failed with an error that may
/// pass and when it is tried next, with `attempts` failed attempts in all; false when the job
/// no longer runs under that claim.
pub async fn wait_for_storage(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
    wait: &StorageWait,
    attempts: i64,
) -> Result<bool, sqlx::Error> {
    let query = sqlx::query(concat!(
        "UPDATE jobs SET storage_wait = $1, attempts = $2",
        held!(3, 4, 5, 6)
    ))
    .bind(json_text(wait))
    .bind(attempts);
    update_held(conn, query, id, claim).await
}

/// Counts one more finished iteration of a job `claim` runs, with `attempts` failed store
/// attempts in all, and ends any wait for storage; false when the job no longer runs under
/// that claim (it was cancelled, or re-queued after its lease expired), in which case the
/// caller rolls back what it stored in the same transaction.
///
/// An expired lease that nobody has taken over still counts as held: claims and stores are
/// ordered by SQLite's write lock or the job row's lock, and re-queueing clears the owner, so
/// whoever claims the job next resumes after the iterations counted here.
pub async fn count_iteration(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
    attempts: i64,
) -> Result<bool, sqlx::Error> {
    let query = sqlx::query(concat!(
        "UPDATE jobs SET completed = completed + 1, attempts = $1, storage_wait = NULL",
        held!(2, 3, 4, 5)
    ))
    .bind(attempts);
    update_held(conn, query, id, claim).await
}

/// Ends a job `claim` runs as succeeded or failed and releases its lease; false (and nothing
/// changes) when the job no longer runs under that claim (a cancelled job stays cancelled, a
/// job another claim took over stays its).
pub async fn finish(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
    status: JobStatus,
    error: Option<&str>,
) -> Result<bool, sqlx::Error> {
    let sql = sql!(
        "UPDATE jobs SET status = $1, error = $2, owner = NULL, lease_expires_at = NULL,
                storage_wait = NULL, finished_at = " NOW [held!(3, 4, 5, 6)]
    );
    let query = sqlx::query(sql.of(conn)).bind(status.as_str()).bind(error);
    update_held(conn, query, id, claim).await
}

/// Cancels a job that has not ended and returns it as it is afterwards; None when the job is
/// unknown or had ended already.
pub async fn cancel(conn: &mut Connection, id: i64) -> Result<Option<Job>, sqlx::Error> {
    let sql = sql!(
        "UPDATE jobs SET status = $1, owner = NULL, lease_expires_at = NULL, storage_wait = NULL,
                finished_at = " NOW
        " WHERE id = $2 AND status IN ($3, $4) RETURNING " [columns!()]
    );
    sqlx::query_as(sql.of(conn))
        .bind(JobStatus::Cancelled.as_str())
        .bind(id)
        .bind(UNFINISHED[0].as_str())
        .bind(UNFINISHED[1].as_str())
        .fetch_optional(conn)
        .await
}

/// At start-up, puts back in the queue the running jobs whose lease has expired (their process
/// stopped or crashed) and those with no owner (left running by a process from before job
/// leases); jobs whose lease still holds are another live process's and stay its. Finished
/// iterations are kept, so the jobs resume where they were. Returns their ids.
pub async fn requeue_interrupted(conn: &mut Connection) -> Result<Vec<i64>, sqlx::Error> {
    let sql = sql!(
        "UPDATE jobs SET status = $1, owner = NULL, lease_expires_at = NULL, storage_wait = NULL
         WHERE status = $2 AND (owner IS NULL OR lease_expires_at IS NULL OR lease_expires_at <= "
        NOW_MS ") RETURNING id"
    );
    sqlx::query_scalar(sql.of(conn))
        .bind(JobStatus::Queued.as_str())
        .bind(JobStatus::Running.as_str())
        .fetch_all(conn)
        .await
}

/// Puts back in the queue the running jobs whose lease has expired: their claim stopped
/// renewing it (its process crashed, was killed or paused, or cannot reach the database).
/// Returns their ids.
pub async fn requeue_expired(conn: &mut Connection) -> Result<Vec<i64>, sqlx::Error> {
    let sql = sql!(
        "UPDATE jobs SET status = $1, owner = NULL, lease_expires_at = NULL, storage_wait = NULL
         WHERE status = $2 AND lease_expires_at <= " NOW_MS " RETURNING id"
    );
    sqlx::query_scalar(sql.of(conn))
        .bind(JobStatus::Queued.as_str())
        .bind(JobStatus::Running.as_str())
        .fetch_all(conn)
        .await
}

/// Puts a job `claim` runs back in the queue at once and releases its lease (its process is
/// shutting down); false (nothing changes) when the job no longer runs under that claim.
pub async fn requeue_interrupted_job(
    conn: &mut Connection,
    id: i64,
    claim: &Claim,
) -> Result<bool, sqlx::Error> {
    let query = sqlx::query(concat!(
        "UPDATE jobs SET status = $1, owner = NULL, lease_expires_at = NULL, storage_wait = NULL",
        held!(2, 3, 4, 5)
    ))
    .bind(JobStatus::Queued.as_str());
    update_held(conn, query, id, claim).await
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::storage::robots::{self, NewRobot};
    use profeasm_core::domain::{InterpolationProfile, Model};

    /// A migrated in-memory database with one robot and `count` queued single jobs.
    async fn queue(count: usize) -> Connection {
        let mut conn = crate::storage::in_memory().await;
        let name = Name::try_from("nao".to_string()).unwrap();
        let robot = robots::insert(
            &mut conn,
            &NewRobot {
                name: &name,
                model: Model::NaoH25,
                sample_rate_hz: 100.0,
                initial_pose: None,
                velocity_fraction: 0.7,
                interpolation: InterpolationProfile::Linear,
            },
        )
        .await
        .unwrap();
        for seed in 0..count {
            let job = NewJob {
                kind: JobKind::Single,
                primitives: vec![Name::try_from("A".to_string()).unwrap()],
                iterations: 3,
                seed: seed as i64,
            };
            insert(&mut conn, robot.id, &job).await.unwrap();
        }
        conn
    }

    const LONG: Duration = Duration::from_secs(60);

    /// A claim of `owner` on the job with another token than its own.
    fn stranger(job: &Job, owner: &str) -> Claim {
        Claim {
            owner: owner.to_string(),
            token: job.lease_token,
        }
    }

    #[tokio::test]
    async fn only_the_claim_counts_renews_finishes_or_requeues_its_job() {
        let mut conn = queue(2).await;
        let job = claim(&mut conn, "a", LONG).await.unwrap().unwrap();
        let a = job.claim().unwrap();
        assert_eq!(a.owner, "a");
        assert!(job.lease_expires_at.is_some());
        let b = stranger(&job, "b");
        assert!(count_iteration(&mut conn, job.id, &a, 0).await.unwrap());
        assert!(!count_iteration(&mut conn, job.id, &b, 0).await.unwrap());
        assert!(renew(&mut conn, job.id, &a, LONG).await.unwrap());
        assert!(!renew(&mut conn, job.id, &b, LONG).await.unwrap());
        assert!(
            !finish(&mut conn, job.id, &b, JobStatus::Failed, None)
                .await
                .unwrap()
        );
        assert!(
            !requeue_interrupted_job(&mut conn, job.id, &b)
                .await
                .unwrap()
        );
        assert_eq!(
            get(&mut conn, job.id).await.unwrap().unwrap().status,
            JobStatus::Running
        );

        // A lease that holds is another live process's: neither start-up nor a worker takes it.
        assert!(requeue_expired(&mut conn).await.unwrap().is_empty());
        assert!(requeue_interrupted(&mut conn).await.unwrap().is_empty());
        let other = claim(&mut conn, "b", LONG).await.unwrap().unwrap();
        assert_ne!(other.id, job.id, "a running job is not claimed again");
        assert!(claim(&mut conn, "b", LONG).await.unwrap().is_none());

        assert!(
            finish(&mut conn, job.id, &a, JobStatus::Succeeded, None)
                .await
                .unwrap()
        );
        let done = get(&mut conn, job.id).await.unwrap().unwrap();
        assert_eq!((done.status, done.completed), (JobStatus::Succeeded, 1));
        assert_eq!((done.owner, done.lease_expires_at), (None, None));
        assert!(!renew(&mut conn, job.id, &a, LONG).await.unwrap());
    }

    #[tokio::test]
    async fn an_expired_lease_goes_back_to_the_queue_and_its_old_claim_stores_nothing() {
        let mut conn = queue(1).await;
        let job = claim(&mut conn, "a", Duration::from_millis(30))
            .await
            .unwrap()
            .unwrap();
        let first = job.claim().unwrap();
        assert!(count_iteration(&mut conn, job.id, &first, 0).await.unwrap());
        tokio::time::sleep(Duration::from_millis(60)).await;
        // Expired but not taken over: still the claim's.
        assert!(count_iteration(&mut conn, job.id, &first, 0).await.unwrap());
        assert_eq!(requeue_expired(&mut conn).await.unwrap(), [job.id]);
        // Claimed again by the same process (a sibling runner, while the first was paused).
        let resumed = claim(&mut conn, "a", LONG).await.unwrap().unwrap();
        let second = resumed.claim().unwrap();
        assert_eq!(
            (resumed.id, resumed.completed),
            (job.id, 2),
            "resumes after the last stored iteration"
        );
        assert_eq!(
            resumed.started_at, job.started_at,
            "a re-queued job keeps its start"
        );
        assert_eq!(second.owner, first.owner);
        assert_ne!(second.token, first.token, "each claim has its own token");
        assert!(!count_iteration(&mut conn, job.id, &first, 0).await.unwrap());
        assert!(!renew(&mut conn, job.id, &first, LONG).await.unwrap());
        let wait = StorageWait {
            since: "2026-01-01T00:00:00.000Z".into(),
            last_error: "disk full".into(),
            next_attempt_at: "2026-01-01T00:00:01.000Z".into(),
        };
        assert!(
            !wait_for_storage(&mut conn, job.id, &first, &wait, 1)
                .await
                .unwrap()
        );
        assert!(
            !finish(&mut conn, job.id, &first, JobStatus::Succeeded, None)
                .await
                .unwrap()
        );
        assert!(
            !requeue_interrupted_job(&mut conn, job.id, &first)
                .await
                .unwrap()
        );
        assert!(
            wait_for_storage(&mut conn, job.id, &second, &wait, 1)
                .await
                .unwrap()
        );
        let waiting = get(&mut conn, job.id).await.unwrap().unwrap();
        assert_eq!((waiting.storage_wait, waiting.attempts), (Some(wait), 1));
        assert!(
            count_iteration(&mut conn, job.id, &second, 1)
                .await
                .unwrap()
        );
        let counted = get(&mut conn, job.id).await.unwrap().unwrap();
        assert_eq!((counted.storage_wait, counted.completed), (None, 3));
        assert!(requeue_expired(&mut conn).await.unwrap().is_empty());
    }

    #[tokio::test]
    async fn start_up_requeues_expired_and_unowned_jobs_and_cancelling_releases_the_lease() {
        let mut conn = queue(3).await;
        let unowned = claim_next(&mut conn).await.unwrap().unwrap();
        assert_eq!(
            (unowned.owner.clone(), unowned.lease_expires_at),
            (None, None)
        );
        assert!(unowned.claim().is_none());
        assert!(
            !count_iteration(&mut conn, unowned.id, &stranger(&unowned, "a"), 0)
                .await
                .unwrap()
        );
        let expired = claim(&mut conn, "a", Duration::from_millis(1))
            .await
            .unwrap()
            .unwrap();
        let live = claim(&mut conn, "b", LONG).await.unwrap().unwrap();
        tokio::time::sleep(Duration::from_millis(10)).await;
        let mut requeued = requeue_interrupted(&mut conn).await.unwrap();
        requeued.sort();
        assert_eq!(requeued, [unowned.id, expired.id]);
        assert_eq!(
            get(&mut conn, live.id)
                .await
                .unwrap()
                .unwrap()
                .owner
                .as_deref(),
            Some("b")
        );
        let cancelled = cancel(&mut conn, live.id).await.unwrap().unwrap();
        assert_eq!(cancelled.status, JobStatus::Cancelled);
        assert_eq!((cancelled.owner, cancelled.lease_expires_at), (None, None));
        let b = live.claim().unwrap();
        assert!(!renew(&mut conn, live.id, &b, LONG).await.unwrap());
        assert!(!count_iteration(&mut conn, live.id, &b, 0).await.unwrap());
    }
}
