//! Jobs: reading a simulation job's progress, listing a robot's, and cancelling one.

use super::error::{Error, Result};
use super::{App, find_robot};
use crate::storage::{self, Connection, Page, jobs::Job};
use profeasm_core::domain::{JobKind, JobStatus, Name};
use serde::Serialize;

/// A job as clients see it.
#[derive(Debug, Serialize)]
pub struct JobView {
    /// Its id.
    pub id: i64,
    robot: Name,
    kind: JobKind,
    /// `[P]` for single/start_single, `[from, to]` for interpolation, the sequence for sequence.
    primitives: Vec<Name>,
    iterations: i64,
    completed: i64,
    /// completed / iterations.
    progress: f64,
    /// Where it is in its life.
    pub status: JobStatus,
    /// Why it failed, or why its last store attempt failed.
    pub error: Option<String>,
    /// Failed store attempts, each followed by a retry.
    attempts: i64,
    seed: i64,
    created_at: String,
    started_at: Option<String>,
    finished_at: Option<String>,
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
            seed: job.seed,
            created_at: job.created_at,
            started_at: job.started_at,
            finished_at: job.finished_at,
        }
    }
}

async fn view(conn: &mut Connection, job: Job) -> Result<JobView> {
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
    view(&mut conn, job).await
}

/// A page of a robot's jobs, oldest first.
#[tracing::instrument(skip(app))]
pub async fn list(app: &App, robot: &str, after: i64, limit: u32) -> Result<Page<JobView>> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let page = storage::jobs::list(&mut conn, robot.id, after, limit).await?;
    Ok(page.map(|job| JobView::new(job, &robot.name)))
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
    let view = view(&mut tx, job).await?;
    tx.commit().await?;
    app.workers.cancel(id);
    Ok(view)
}

/// How many jobs are in each status, over every robot.
#[tracing::instrument(skip(app))]
pub async fn count_by_status(app: &App) -> Result<Vec<(String, i64)>> {
    let mut conn = app.db.acquire().await?;
    Ok(storage::jobs::count_by_status(&mut conn).await?)
}
