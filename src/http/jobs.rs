use super::error::{ApiError, ApiResult};
use super::extract::{PageBody, PageQuery, Path, Query};
use super::{AppState, find_robot};
use crate::domain::{JobKind, JobStatus, Name};
use crate::storage::{self, jobs::Job};
use axum::Json;
use axum::extract::State;
use serde::Serialize;

#[derive(Debug, Serialize)]
pub struct JobView {
    id: i64,
    robot: Name,
    kind: JobKind,
    /// `[P]` for single/start_single, `[from, to]` for interpolation, the sequence for sequence.
    primitives: Vec<Name>,
    iterations: i64,
    completed: i64,
    /// completed / iterations.
    progress: f64,
    status: JobStatus,
    error: Option<String>,
    seed: i64,
    created_at: String,
    started_at: Option<String>,
    finished_at: Option<String>,
}

impl JobView {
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
            seed: job.seed,
            created_at: job.created_at,
            started_at: job.started_at,
            finished_at: job.finished_at,
        }
    }
}

async fn view(conn: &mut sqlx::SqliteConnection, job: Job) -> ApiResult<JobView> {
    let robot = storage::robots::get(conn, job.robot_id)
        .await?
        .ok_or_else(|| ApiError::internal(format!("job {} has no robot", job.id)))?;
    Ok(JobView::new(job, &robot.name))
}

async fn find_job(conn: &mut sqlx::SqliteConnection, id: i64) -> ApiResult<Job> {
    storage::jobs::get(conn, id)
        .await?
        .ok_or_else(|| ApiError::not_found(format!("there is no job {id}")))
}

pub async fn get(State(state): State<AppState>, Path(id): Path<i64>) -> ApiResult<Json<JobView>> {
    let mut conn = state.db.acquire().await?;
    let job = find_job(&mut conn, id).await?;
    Ok(Json(view(&mut conn, job).await?))
}

pub async fn list(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<JobView>>> {
    let (after, limit) = page.resolve()?;
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let page = storage::jobs::list(&mut conn, robot.id, after, limit).await?;
    Ok(Json(PageBody::from_page(page, |job| {
        JobView::new(job, &robot.name)
    })))
}

/// Cancels a queued or running job; a running simulation stops at its next check and the
/// iteration it was on is not stored. Cancelling a cancelled job is a no-op.
pub async fn cancel(
    State(state): State<AppState>,
    Path(id): Path<i64>,
) -> ApiResult<Json<JobView>> {
    let mut tx = storage::begin_write(&state.db).await?;
    let before = find_job(&mut tx, id).await?;
    if matches!(before.status, JobStatus::Succeeded | JobStatus::Failed) {
        return Err(ApiError::conflict(format!(
            "job {id} has {} already",
            before.status
        )));
    }
    // Nothing changes for a job that was cancelled already.
    let job = storage::jobs::cancel(&mut tx, id).await?.unwrap_or(before);
    let view = view(&mut tx, job).await?;
    tx.commit().await?;
    state.workers.cancel(id);
    Ok(Json(view))
}
