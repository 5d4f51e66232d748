//! `/v1/jobs/{id}`, a robot's `/jobs`, and their changes as server-sent events.

use crate::app::{
    self, App,
    jobs::{JobFilter, JobView, JobsProgress},
};
use crate::http::helpers::error::{ApiError, ApiResult};
use crate::http::helpers::extract::{PageBody, PageQuery, Path, Query};
use crate::http::helpers::limits::RequestTimeout;
use axum::Json;
use axum::extract::State;
use axum::response::sse::{Event, KeepAlive, Sse};
use futures_util::Stream;
use profeasm_core::domain::JobStatus;
use serde::{Deserialize, Serialize};
use std::convert::Infallible;
use std::time::Duration;

/// The longest `?wait=` a client may ask for, in seconds.
const MAX_WAIT_S: f64 = 60.0;

/// `?wait=SECONDS` of a job's GET.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaitQuery {
    wait: Option<f64>,
}

/// One job with its progress; with `?wait=`, once it changes or the wait is over (a
/// long-poll, so clients need not poll).
pub async fn get(
    State(app): State<App>,
    State(RequestTimeout(timeout)): State<RequestTimeout>,
    Path(id): Path<i64>,
    Query(query): Query<WaitQuery>,
) -> ApiResult<Json<JobView>> {
    let Some(wait) = query.wait else {
        return Ok(Json(app::jobs::get(&app, id).await?));
    };
    if !(0.0..=MAX_WAIT_S).contains(&wait) {
        return Err(ApiError::bad_request(format!(
            "wait must be 0 to {MAX_WAIT_S} seconds"
        )));
    }
    // Answered before the request timeout would answer 503 instead.
    let wait = Duration::from_secs_f64(wait).min(timeout.saturating_sub(Duration::from_secs(1)));
    Ok(Json(app::jobs::wait(&app, id, wait).await?))
}

/// The filters and page of a job list.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListQuery {
    status: Option<JobStatus>,
    first_job: Option<i64>,
    last_job: Option<i64>,
    limit: Option<u32>,
    cursor: Option<String>,
}

/// A page of jobs, with the progress of every job the filters match.
#[derive(Debug, Serialize)]
pub struct JobPage {
    #[serde(flatten)]
    page: PageBody<JobView>,
    progress: JobsProgress,
}

/// A page of a robot's jobs, filtered, with their overall progress.
pub async fn list(
    State(app): State<App>,
    Path(robot): Path<String>,
    Query(query): Query<ListQuery>,
) -> ApiResult<Json<JobPage>> {
    let (after, limit) = PageQuery {
        limit: query.limit,
        cursor: query.cursor,
    }
    .resolve()?;
    let filter = JobFilter {
        status: query.status,
        first: query.first_job,
        last: query.last_job,
    };
    let list = app::jobs::list(&app, &robot, &filter, after, limit).await?;
    Ok(Json(JobPage {
        page: list.page.into(),
        progress: list.progress,
    }))
}

/// The robot's jobs as they change, as server-sent events: first every unfinished job, then
/// each job whenever it is queued, progresses or ends (`event: job`, the job as JSON). A
/// failure to read them ends the stream with `event: error`.
pub async fn events(
    State(app): State<App>,
    Path(robot): Path<String>,
) -> ApiResult<Sse<impl Stream<Item = Result<Event, Infallible>>>> {
    let watch = app::jobs::watch(&app, &robot).await?;
    let events = futures_util::stream::unfold(Some(watch), |watch| async move {
        let mut watch = watch?;
        let events: Vec<Event> = match watch.changes().await? {
            Ok(jobs) => jobs.iter().map(job_event).collect(),
            Err(error) => {
                tracing::error!(error = %error, "the job stream failed");
                let event = Event::default()
                    .event("error")
                    .data("reading the jobs failed; reconnect");
                return Some((vec![Ok(event)], None));
            }
        };
        Some((events.into_iter().map(Ok).collect(), Some(watch)))
    });
    let events = futures_util::StreamExt::flat_map(events, futures_util::stream::iter);
    Ok(Sse::new(events).keep_alive(KeepAlive::default()))
}

/// One job as an event.
fn job_event(job: &JobView) -> Event {
    Event::default()
        .event("job")
        .id(job.id.to_string())
        .json_data(job)
        .expect("a job serialises")
}

/// Cancels a queued or running job.
pub async fn cancel(State(app): State<App>, Path(id): Path<i64>) -> ApiResult<Json<JobView>> {
    Ok(Json(app::jobs::cancel(&app, id).await?))
}
