//! Jobs: reading a simulation job's progress (or waiting for it to change), listing a
//! robot's, and cancelling one.

use super::error::{Error, Result};
use super::{App, find_robot};
use crate::storage::jobs::{Job, StorageWait};
use crate::storage::robots::Robot;
use crate::storage::{self, Connection, Page};
use profeasm_core::domain::{JobKind, JobStatus, Name};
use serde::Serialize;
use std::collections::{HashMap, HashSet};

/// A job as clients see it.
#[derive(Debug, Serialize)]
pub struct JobView {
    /// Its id.
    pub id: i64,
    /// The robot it simulates.
    pub robot: Name,
    /// What it records, or `sequence` for trials.
    pub kind: JobKind,
    /// `[P]` for single/start_single, `[from, to]` for interpolation, the sequence for sequence.
    pub primitives: Vec<Name>,
    /// How many iterations it runs.
    pub iterations: i64,
    /// How many are stored.
    pub completed: i64,
    /// completed / iterations.
    pub progress: f64,
    /// Where it is in its life.
    pub status: JobStatus,
    /// Why it failed, or why its last store attempt failed.
    pub error: Option<String>,
    /// Failed store attempts, each followed by a retry.
    pub attempts: i64,
    /// While a running job's store keeps failing with an error that may pass: the last
    /// error and when it is tried next.
    pub waiting_for_storage: Option<StorageWait>,
    /// The simulator's seed of its first iteration.
    pub seed: i64,
    /// When it was queued.
    pub created_at: String,
    /// When a worker first took it.
    pub started_at: Option<String>,
    /// When it ended.
    pub finished_at: Option<String>,
}

impl JobView {
    /// The view of a job of the robot named `robot`.
    pub fn new(job: Job, robot: &Name) -> Self {
        JobView {
            id: job.id,
            robot: robot.clone(),
            kind: job.kind,
            primitives: job.primitives,
            progress: job.completed as f64 / job.iterations as f64,
            iterations: job.iterations,
            completed: job.completed,
            status: job.status,
            error: job.error,
            attempts: job.attempts,
            waiting_for_storage: job.storage_wait,
            seed: job.seed,
            created_at: job.created_at,
            started_at: job.started_at,
            finished_at: job.finished_at,
        }
    }
}

/// The job as the database has it, with the storage wait this process's workers know of when
/// the database could not take it (it is failing, after all).
fn with_local_wait(app: &App, mut job: Job) -> Job {
    if job.status == JobStatus::Running
        && job.storage_wait.is_none()
        && let Some((attempts, wait)) = app.workers.storage_wait(job.id)
    {
        job.storage_wait = Some(wait);
        job.attempts = job.attempts.max(attempts);
    }
    job
}

async fn view(app: &App, conn: &mut Connection, job: Job) -> Result<JobView> {
    let job = with_local_wait(app, job);
    let robot = storage::robots::get(conn, job.robot_id)
        .await?
        .ok_or_else(|| Error::internal(format!("job {} has no robot", job.id)))?;
    Ok(JobView::new(job, &robot.name))
}

async fn find_job(conn: &mut Connection, id: i64) -> Result<Job> {
    storage::jobs::get(conn, id)
        .await?
        .ok_or_else(|| Error::NotFound(format!("there is no job {id}")))
}

/// One job.
#[tracing::instrument(skip(app))]
pub async fn get(app: &App, id: i64) -> Result<JobView> {
    let mut conn = app.db.acquire().await?;
    let job = find_job(&mut conn, id).await?;
    view(app, &mut conn, job).await
}

/// How often a waiting request reads its job again: a job changes in whichever process of the
/// fleet runs it, so its row is where the change shows.
const WAIT_POLL: std::time::Duration = std::time::Duration::from_millis(200);

/// What a client following a job sees change: where it is in its life, how far it got, and
/// its failed store attempts.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Progress {
    status: JobStatus,
    completed: i64,
    attempts: i64,
    error: Option<String>,
    storage_wait: Option<StorageWait>,
}

impl From<&Job> for Progress {
    fn from(job: &Job) -> Self {
        Progress {
            status: job.status,
            completed: job.completed,
            attempts: job.attempts,
            error: job.error.clone(),
            storage_wait: job.storage_wait.clone(),
        }
    }
}

/// The job as soon as it differs from how it was when asked (status, progress, a failed
/// attempt), or as it is once `wait` has passed; at once when it has ended.
#[tracing::instrument(skip(app))]
pub async fn wait(app: &App, id: i64, wait: std::time::Duration) -> Result<JobView> {
    let deadline = tokio::time::Instant::now() + wait;
    let mut conn = app.db.acquire().await?;
    let asked = with_local_wait(app, find_job(&mut conn, id).await?);
    drop(conn);
    let asked_progress = Progress::from(&asked);
    let mut job = asked;
    while !job.status.is_final()
        && Progress::from(&job) == asked_progress
        && tokio::time::Instant::now() < deadline
    {
        tokio::time::sleep_until((tokio::time::Instant::now() + WAIT_POLL).min(deadline)).await;
        job = with_local_wait(app, find_job(&mut *app.db.acquire().await?, id).await?);
    }
    view(app, &mut *app.db.acquire().await?, job).await
}

/// How often a robot's job stream looks for changes.
const WATCH_POLL: std::time::Duration = std::time::Duration::from_millis(500);
/// How long one stream lasts; clients reconnect (browsers' `EventSource` does by itself), so
/// no connection outlives a deploy by more than this.
pub const WATCH_FOR: std::time::Duration = std::time::Duration::from_secs(15 * 60);

/// Follows a robot's jobs: [`JobWatch::changes`] gives its unfinished jobs first, then every
/// job that is queued, changes or ends, each time it does.
pub struct JobWatch {
    app: App,
    robot: Robot,
    /// Jobs above this id are new to the watch.
    seen_up_to: i64,
    /// How the jobs not yet ended looked when last given.
    open: HashMap<i64, Progress>,
    first: bool,
    ends_at: tokio::time::Instant,
}

/// A watch of the robot's jobs from now on.
#[tracing::instrument(skip(app))]
pub async fn watch(app: &App, robot: &str) -> Result<JobWatch> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let seen_up_to = storage::jobs::last_id(&mut conn, robot.id).await?;
    Ok(JobWatch {
        app: app.clone(),
        robot,
        seen_up_to,
        open: HashMap::new(),
        first: true,
        ends_at: tokio::time::Instant::now() + WATCH_FOR,
    })
}

impl JobWatch {
    /// The next jobs that changed, waiting until some have; `None` once the watch is over
    /// (after [`WATCH_FOR`], or when the robot is deleted).
    pub async fn changes(&mut self) -> Option<Result<Vec<JobView>>> {
        loop {
            if tokio::time::Instant::now() >= self.ends_at {
                return None;
            }
            if !std::mem::take(&mut self.first) {
                tokio::time::sleep(WATCH_POLL).await;
            }
            match self.changed().await {
                Ok(changed) if changed.is_empty() => continue,
                Ok(changed) => return Some(Ok(changed)),
                Err(Error::NotFound(_)) => return None,
                Err(error) => return Some(Err(error)),
            }
        }
    }

    /// The jobs that differ from how they were last given: unfinished ones, new ones, and
    /// those that ended since.
    async fn changed(&mut self) -> Result<Vec<JobView>> {
        let mut conn = self.app.db.acquire().await?;
        // A deleted robot ends the watch (ids are never reused).
        if storage::robots::get(&mut conn, self.robot.id)
            .await?
            .is_none()
        {
            return Err(Error::NotFound(format!(
                "robot {} was deleted",
                self.robot.name
            )));
        }
        let mut jobs = storage::jobs::pending(&mut conn, self.robot.id).await?;
        let mut after = Some(self.seen_up_to);
        while let Some(from) = after {
            let page = storage::jobs::list(&mut conn, self.robot.id, from, 1000).await?;
            self.seen_up_to = page.items.last().map_or(self.seen_up_to, |j| j.id);
            after = page.next_after;
            jobs.extend(page.items);
        }
        let listed: HashSet<i64> = jobs.iter().map(|j| j.id).collect();
        let gone: Vec<i64> = self
            .open
            .keys()
            .copied()
            .filter(|id| !listed.contains(id))
            .collect();
        for id in gone {
            match storage::jobs::get(&mut conn, id).await? {
                Some(job) => jobs.push(job),
                None => {
                    self.open.remove(&id);
                }
            }
        }
        jobs.sort_by_key(|j| j.id);
        jobs.dedup_by_key(|j| j.id);
        let mut changed = Vec::new();
        for job in jobs {
            let job = with_local_wait(&self.app, job);
            let now = Progress::from(&job);
            if self.open.get(&job.id) == Some(&now) {
                continue;
            }
            if job.status.is_final() {
                self.open.remove(&job.id);
            } else {
                self.open.insert(job.id, now);
            }
            changed.push(JobView::new(job, &self.robot.name));
        }
        Ok(changed)
    }
}

/// How far a set of jobs got, over all of them: a fill's overall progress.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JobsProgress {
    /// How many jobs.
    pub jobs: i64,
    /// Iterations stored, summed over the jobs.
    pub completed: i64,
    /// Iterations asked for, summed over the jobs.
    pub iterations: i64,
    /// completed / iterations; 1 when there is nothing to do.
    pub fraction: f64,
}

impl JobsProgress {
    /// The progress of `jobs` jobs with these sums.
    pub fn new(jobs: i64, completed: i64, iterations: i64) -> Self {
        JobsProgress {
            jobs,
            completed,
            iterations,
            fraction: if iterations == 0 {
                1.0
            } else {
                completed as f64 / iterations as f64
            },
        }
    }

    /// The progress of these jobs.
    pub fn of(jobs: &[JobView]) -> Self {
        JobsProgress::new(
            jobs.len() as i64,
            jobs.iter().map(|j| j.completed).sum(),
            jobs.iter().map(|j| j.iterations).sum(),
        )
    }
}

/// Which of a robot's jobs a list shows; every filter given must match.
#[derive(Debug, Default)]
pub struct JobFilter {
    /// Only jobs in this status.
    pub status: Option<JobStatus>,
    /// Only jobs with this id or a later one (a fill's first job).
    pub first: Option<i64>,
    /// Only jobs with this id or an earlier one (a fill's last job).
    pub last: Option<i64>,
}

/// A page of a robot's jobs and the progress of every job the filter matches.
pub struct JobList {
    /// The page, oldest first.
    pub page: Page<JobView>,
    /// Over every job the filter matches, not only this page's.
    pub progress: JobsProgress,
}

/// A page of a robot's jobs that match the filter, oldest first, with their overall progress.
#[tracing::instrument(skip(app))]
pub async fn list(
    app: &App,
    robot: &str,
    filter: &JobFilter,
    after: i64,
    limit: u32,
) -> Result<JobList> {
    let filter = storage::jobs::Filter {
        status: filter.status.map(JobStatus::as_str),
        first: filter.first,
        last: filter.last,
    };
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let page = storage::jobs::list_filtered(&mut conn, robot.id, filter, after, limit).await?;
    let (jobs, completed, iterations) = storage::jobs::totals(&mut conn, robot.id, filter).await?;
    Ok(JobList {
        page: page.map(|job| JobView::new(with_local_wait(app, job), &robot.name)),
        progress: JobsProgress::new(jobs, completed, iterations),
    })
}

/// Cancels a queued or running job; a running simulation stops at its next check and the
/// iteration it was on is not stored. Cancelling a cancelled job is a no-op.
#[tracing::instrument(skip(app))]
pub async fn cancel(app: &App, id: i64) -> Result<JobView> {
    let mut tx = storage::begin_write(&app.db).await?;
    let before = find_job(&mut tx, id).await?;
    if matches!(before.status, JobStatus::Succeeded | JobStatus::Failed) {
        return Err(Error::Conflict(format!(
            "job {id} has {} already",
            before.status
        )));
    }
    // Nothing changes for a job that was cancelled already.
    let job = storage::jobs::cancel(&mut tx, id).await?.unwrap_or(before);
    let view = view(app, &mut tx, job).await?;
    tx.commit().await?;
    app.workers.cancel(id);
    Ok(view)
}

/// The simulation jobs of every robot, as operators watch them.
#[derive(Debug)]
pub struct Overview {
    /// How many jobs are in each status, every status listed (the queued ones are the queue's
    /// depth).
    pub by_status: Vec<(JobStatus, i64)>,
    /// How long ago the oldest queued job was created; None when none is queued.
    pub oldest_queued_age_s: Option<f64>,
}

/// The jobs by status and the age of the queue's oldest.
#[tracing::instrument(skip(app))]
pub async fn overview(app: &App) -> Result<Overview> {
    let mut conn = app.db.acquire().await?;
    let counted = storage::jobs::count_by_status(&mut conn).await?;
    let by_status = JobStatus::ALL
        .iter()
        .map(|&status| {
            let count = counted.iter().find(|(s, _)| s == status.as_str());
            (status, count.map_or(0, |&(_, n)| n))
        })
        .collect();
    Ok(Overview {
        by_status,
        oldest_queued_age_s: storage::jobs::oldest_queued_age_s(&mut conn).await?,
    })
}
