//! Experiments: the charades protocol ([`experiment::run_on_robot`]) run on a robot's own
//! library in the background, as `POST /v1/robots/{robot}/experiments` asks; reading one (its
//! stage and progress, its report once it succeeded), listing a robot's, and cancelling one.
//!
//! The request is checked and the experiment stored (queued) before the answer; the
//! orchestration then runs as a task of the process that took the request, which queues the
//! simulation jobs (the worker pool of any process on the database runs them), waits for
//! them, and runs the CPU-heavy stages through `App::run_cpu`. It holds a lease on the row,
//! renewed by a heartbeat and by every progress update. A process that stops takes its
//! orchestrations with it: at its graceful shutdown they are failed at once, and after a
//! crash, once their lease expires, by the next process that starts or reads them. They are
//! not resumed (a new POST runs the protocol again; the recordings already made count). A
//! failed or cancelled experiment cancels the jobs it queued that have not ended. Deleting the
//! robot deletes its experiments (and their jobs), and the orchestration stops at its next
//! progress update or heartbeat.

use super::error::{Error, FieldError, OrConflict, Result};
use super::experiment::{self, JobRunner, KeyframedPrimitives, Protocol, Stage};
use super::simulations::{MAX_ITERATIONS, check_model, fresh_seed};
use super::{App, Page, find_robot, present};
use crate::storage::experiments::Experiment;
use crate::storage::leases::Claim;
use crate::storage::robots::Robot;
use crate::storage::{self, Connection};
use crate::worker::LeaseLost;
use profeasm_core::domain::{JobStatus, Name};
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, Ordering};

/// The most sequences an experiment may have.
pub const MAX_SEQUENCES: i64 = experiment::MAX_CHARADES_SEQUENCES as i64;
/// [`ExperimentRequest::max_sequences`] by default.
pub const DEFAULT_MAX_SEQUENCES: i64 = 100;
/// Seeds are below this (every run's seed is derived from the experiment's in 64 bits).
pub const SEED_LIMIT: i64 = 1 << 23;

/// What the error of an experiment that failed on the server says; the cause is logged.
const FAILED_ON_SERVER: &str = "the experiment failed on the server; the cause is in its log";

/// An experiment to run.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, expecting = "an experiment request object")]
pub struct ExperimentRequest {
    /// The labels each sequence expresses, one primitive each, in any order; the robot's
    /// distinct labels when absent.
    #[serde(default, deserialize_with = "present")]
    pub labels: Option<Vec<String>>,
    /// m: iterations of each recording key the sequences need (10 when absent).
    #[serde(default, deserialize_with = "present")]
    pub iterations: Option<i64>,
    /// Seeded trials per sequence, and runs per primitive alone (10 when absent).
    #[serde(default, deserialize_with = "present")]
    pub runs: Option<i64>,
    /// Re-run the trials at the reference setting (false when absent: it is slow).
    #[serde(default, deserialize_with = "present")]
    pub fidelity_check: Option<bool>,
    /// The most sequences the labels may generate (100 when absent).
    #[serde(default, deserialize_with = "present")]
    pub max_sequences: Option<i64>,
    /// Every run's seed derives from it (a fresh one when absent).
    #[serde(default, deserialize_with = "present")]
    pub seed: Option<i64>,
}

/// How far an experiment's stage is.
#[derive(Debug, Serialize)]
pub struct StageProgress {
    /// Units done.
    pub done: i64,
    /// Units in all (0 before the stage knows).
    pub total: i64,
}

/// An experiment as clients see it.
#[derive(Debug, Serialize)]
pub struct ExperimentView {
    /// Its id, in the robot's experiments.
    pub id: i64,
    robot: Name,
    /// Where it is in its life.
    pub status: JobStatus,
    /// The stage it is at, or ended at; null before it started.
    pub stage: Option<String>,
    /// How far that stage is.
    pub progress: StageProgress,
    /// The options as resolved.
    options: serde_json::Value,
    /// Why it failed.
    pub error: Option<String>,
    /// What it found, once it succeeded.
    pub report: Option<serde_json::Value>,
    /// When it was posted.
    pub created_at: String,
    started_at: Option<String>,
    finished_at: Option<String>,
}

impl ExperimentView {
    fn new(e: Experiment, robot: &Name) -> Self {
        ExperimentView {
            id: e.id,
            robot: robot.clone(),
            status: e.status,
            stage: e.stage,
            progress: StageProgress {
                done: e.done,
                total: e.total,
            },
            options: e.options,
            error: e.error,
            report: e.report,
            created_at: e.created_at,
            started_at: e.started_at,
            finished_at: e.finished_at,
        }
    }
}

/// A figure of a report: a link to the plot endpoint that draws it.
#[derive(Debug, Serialize)]
struct FigureLink {
    /// `falls` or `stands` (Fig. 2 of such a sequence), or `precision_recall` (Fig. 3).
    kind: &'static str,
    /// The figure's path.
    href: String,
    /// The sequence a Fig. 2 shows.
    #[serde(skip_serializing_if = "Option::is_none")]
    sequence: Option<Vec<Name>>,
    /// Whether it fell.
    #[serde(skip_serializing_if = "Option::is_none")]
    fell: Option<bool>,
}

/// The report an experiment stores: what the protocol found, and its figures as links.
#[derive(Debug, Serialize)]
struct Report {
    #[serde(flatten)]
    findings: experiment::Findings,
    figures: Vec<FigureLink>,
    /// Wall time of the orchestration.
    seconds: f64,
}

impl Report {
    fn new(robot: &str, findings: experiment::Findings, seconds: f64) -> Self {
        let mut figures: Vec<FigureLink> =
            experiment::fig2_sequences(&findings.evaluation, ["", ""])
                .into_iter()
                .map(|(kind, truth)| FigureLink {
                    kind,
                    href: format!(
                        "/v1/robots/{robot}/predictions/plot.svg?sequence={}",
                        truth
                            .sequence
                            .iter()
                            .map(Name::as_str)
                            .collect::<Vec<_>>()
                            .join(",")
                    ),
                    sequence: Some(truth.sequence.clone()),
                    fell: Some(truth.fell),
                })
                .collect();
        figures.push(FigureLink {
            kind: "precision_recall",
            href: format!(
                "/v1/robots/{robot}/evaluations/{}/plot.svg",
                findings.evaluation_id
            ),
            sequence: None,
            fell: None,
        });
        Report {
            findings,
            figures,
            seconds,
        }
    }
}

/// Checks a request's own fields and resolves its defaults, but the labels (which need the
/// library).
fn resolve(app: &App, request: &ExperimentRequest) -> Result<(i64, i64, i64, i64)> {
    let mut errors = Vec::new();
    let mut check = |field: &str, value: i64, range: std::ops::RangeInclusive<i64>, why: &str| {
        if !range.contains(&value) {
            errors.push(FieldError {
                pointer: format!("/{field}"),
                detail: format!("must be between {} and {}{why}", range.start(), range.end()),
            });
        }
        value
    };
    let most = MAX_ITERATIONS.min(app.max_iterations_per_key);
    let iterations = check(
        "iterations",
        request.iterations.unwrap_or(10),
        1..=most,
        " (at most the iterations a recording key may have)",
    );
    let runs = check("runs", request.runs.unwrap_or(10), 1..=MAX_ITERATIONS, "");
    let max_sequences = check(
        "max_sequences",
        request.max_sequences.unwrap_or(DEFAULT_MAX_SEQUENCES),
        1..=MAX_SEQUENCES,
        "",
    );
    let seed = match request.seed {
        Some(seed) => check("seed", seed, 0..=SEED_LIMIT - 1, ""),
        None => (fresh_seed() % SEED_LIMIT as u64) as i64,
    };
    Error::check(errors)?;
    Ok((iterations, runs, max_sequences, seed))
}

/// Checks the request against the robot's library, stores the experiment queued, and starts
/// its orchestration in the background.
#[tracing::instrument(skip(app, request))]
pub async fn start(app: &App, robot: &str, request: ExperimentRequest) -> Result<ExperimentView> {
    let (iterations, runs, max_sequences, seed) = resolve(app, &request)?;
    let library = KeyframedPrimitives::load(app, robot).await?;
    check_model(library.robot())?;
    let labels = match request.labels {
        Some(labels) => labels,
        None => library.distinct_labels(),
    };
    if library.distinct_labels().is_empty() {
        return Err(Error::invalid(
            "",
            format!(
                "robot {} has no labelled primitives with keyframes to simulate",
                library.robot().name
            ),
        ));
    }
    let sequences = library.sequences(&labels, max_sequences as usize)?;
    tracing::info!(sequences = sequences.len(), "experiment checked");
    let protocol = Protocol {
        labels,
        max_sequences: max_sequences as usize,
        iterations: iterations as u64,
        runs: runs as usize,
        fidelity_check: request.fidelity_check.unwrap_or(false),
        seed,
    };
    fail_abandoned(app).await?;
    let workers = app.workers();
    let options = serde_json::to_value(&protocol).map_err(Error::internal)?;
    let mut tx = storage::begin_write(&app.db).await?;
    let robot = find_robot(&mut tx, robot).await?;
    let stored = storage::experiments::insert(
        &mut tx,
        robot.id,
        &options,
        workers.owner(),
        workers.lease().duration,
    )
    .await
    .or_conflict(|| {
        format!(
            "robot {} has an experiment that has not ended; wait for it or cancel it",
            robot.name
        )
    })?;
    tx.commit().await?;
    let claim = stored
        .claim()
        .ok_or_else(|| Error::internal("a new experiment has an owner"))?;
    let view = ExperimentView::new(stored, &robot.name);
    tokio::spawn(orchestrate(
        app.clone(),
        view.id,
        claim,
        robot.name.to_string(),
        protocol,
    ));
    Ok(view)
}

/// Reports a running experiment's progress into its row; refuses (and remembers it) once the
/// row is no longer this orchestration's.
struct RowProgress {
    app: App,
    id: i64,
    claim: Claim,
    stopped: AtomicBool,
}

impl RowProgress {
    fn stop(&self) -> Error {
        self.stopped.store(true, Ordering::Relaxed);
        Error::Conflict(format!("experiment {} is no longer running", self.id))
    }
}

impl experiment::Progress for RowProgress {
    async fn update(&self, stage: Stage, done: u64, total: u64) -> Result<()> {
        let workers = self.app.workers();
        let mut conn = self.app.db.acquire().await?;
        let at = (stage.as_str(), done as i64, total as i64);
        let lease = workers.lease().duration;
        if storage::experiments::progress(&mut conn, self.id, &self.claim, at, lease).await? {
            Ok(())
        } else {
            Err(self.stop())
        }
    }

    async fn queued(&self, jobs: &[i64]) -> Result<()> {
        let workers = self.app.workers();
        let mut tx = storage::begin_write(&self.app.db).await?;
        let lease = workers.lease().duration;
        if storage::experiments::renew(&mut tx, self.id, &self.claim, lease).await? {
            storage::experiments::link_jobs(&mut tx, self.id, jobs).await?;
            tx.commit().await?;
            return Ok(());
        }
        // Cancelled (or deleted) since the jobs were queued: nobody else will cancel them.
        let cancelled = cancel_jobs(&mut tx, jobs).await?;
        tx.commit().await?;
        cancelled.into_iter().for_each(|job| workers.cancel(job));
        Err(self.stop())
    }
}

/// Runs an experiment stored queued: its protocol while its lease holds, then its end.
#[tracing::instrument(skip(app, claim, protocol))]
async fn orchestrate(app: App, id: i64, claim: Claim, robot: String, protocol: Protocol) {
    let started = std::time::Instant::now();
    let workers = app.workers().clone();
    let lease = workers.lease();
    match async {
        let mut conn = app.db.acquire().await?;
        storage::experiments::start(&mut conn, id, &claim, lease.duration).await
    }
    .await
    {
        Ok(true) => {}
        Ok(false) => return, // cancelled or deleted before it started
        Err(error) => {
            tracing::error!(%error, "could not start the experiment");
            return;
        }
    }
    let progress = std::sync::Arc::new(RowProgress {
        app: app.clone(),
        id,
        claim: claim.clone(),
        stopped: AtomicBool::new(false),
    });
    let run = {
        let (app, robot, progress) = (app.clone(), robot.clone(), progress.clone());
        tokio::spawn(async move {
            experiment::run_on_robot(&app, &robot, &protocol, JobRunner::Pool, &*progress).await
        })
    };
    let abort = run.abort_handle();
    let outcome = tokio::select! {
        outcome = run => outcome,
        () = hold_lease(&app, id, &claim) => {
            abort.abort();
            tracing::info!("the experiment is no longer running here; its orchestration stopped");
            return;
        }
    };
    let (status, report, error) = match outcome {
        Ok(Ok(findings)) => {
            let report = Report::new(&robot, findings, started.elapsed().as_secs_f64());
            match serde_json::to_value(&report) {
                Ok(report) => (JobStatus::Succeeded, Some(report), None),
                Err(error) => {
                    tracing::error!(%error, "the report did not serialize");
                    (JobStatus::Failed, None, Some(FAILED_ON_SERVER.to_string()))
                }
            }
        }
        Ok(Err(_)) if progress.stopped.load(Ordering::Relaxed) => return,
        Ok(Err(Error::Internal(cause) | Error::Unavailable(cause))) => {
            tracing::error!(error = %cause, "the experiment failed");
            (JobStatus::Failed, None, Some(FAILED_ON_SERVER.to_string()))
        }
        Ok(Err(error)) => (JobStatus::Failed, None, Some(error.to_string())),
        Err(join) => {
            tracing::error!(error = %join, "the experiment's orchestration panicked");
            (JobStatus::Failed, None, Some(FAILED_ON_SERVER.to_string()))
        }
    };
    let finished = async {
        let mut tx = storage::begin_write(&app.db).await?;
        let ended = storage::experiments::finish(
            &mut tx,
            id,
            &claim,
            status,
            report.as_ref(),
            error.as_deref(),
        )
        .await?;
        let cancelled = if ended && status == JobStatus::Failed {
            let jobs = storage::experiments::unfinished_jobs(&mut tx, id).await?;
            cancel_jobs(&mut tx, &jobs).await?
        } else {
            Vec::new()
        };
        tx.commit().await?;
        Ok::<_, Error>(cancelled)
    }
    .await;
    match finished {
        Ok(cancelled) => {
            cancelled.into_iter().for_each(|job| workers.cancel(job));
            tracing::info!(status = %status, error = error.as_deref(), "experiment ended");
        }
        Err(error) => tracing::error!(%error, "could not store the experiment's end"),
    }
}

/// Renews the experiment's lease every heartbeat while `claim` holds it and it is unfinished;
/// returns once it is not (cancelled, deleted) or once renewals failed for a whole lease.
async fn hold_lease(app: &App, id: i64, claim: &Claim) {
    let lease = app.workers().lease();
    let renew = || {
        let (db, claim) = (app.db.clone(), claim.clone());
        async move {
            let mut conn = db.acquire().await?;
            storage::experiments::renew(&mut conn, id, &claim, lease.duration).await
        }
    };
    if let LeaseLost::Unrenewable(error) = lease.hold(renew).await {
        tracing::warn!(%error, "could not renew the experiment's lease before it expired");
    }
}

/// Cancels those of the jobs that have not ended; their ids.
async fn cancel_jobs(conn: &mut Connection, jobs: &[i64]) -> Result<Vec<i64>> {
    let mut cancelled = Vec::new();
    for &job in jobs {
        if storage::jobs::cancel(conn, job).await?.is_some() {
            cancelled.push(job);
        }
    }
    Ok(cancelled)
}

/// Fails the experiments whose orchestration died with its process (their lease expired), or
/// with `owner`, this process's (it is shutting down), and cancels their unfinished jobs.
async fn fail_orphans(app: &App, owner: Option<&str>, why: &str) -> Result<Vec<i64>> {
    let mut tx = storage::begin_write(&app.db).await?;
    let failed = storage::experiments::fail_abandoned(&mut tx, owner, why).await?;
    let mut cancelled = Vec::new();
    for &id in &failed {
        let jobs = storage::experiments::unfinished_jobs(&mut tx, id).await?;
        cancelled.extend(cancel_jobs(&mut tx, &jobs).await?);
    }
    tx.commit().await?;
    cancelled
        .into_iter()
        .for_each(|job| app.workers.cancel(job));
    if !failed.is_empty() {
        tracing::warn!(experiments = ?failed, why, "failed experiments whose orchestration stopped");
    }
    Ok(failed)
}

/// [`fail_orphans`] of a process that died.
async fn fail_abandoned(app: &App) -> Result<Vec<i64>> {
    fail_orphans(
        app,
        None,
        "the process running the experiment stopped (its lease expired); it is not resumed, post it again",
    )
    .await
}

/// At start-up: fails the experiments left unfinished by a process that stopped (whose
/// lease expired; those of live processes are left alone). Returns their ids.
pub async fn recover(app: &App) -> Result<Vec<i64>> {
    fail_abandoned(app).await
}

/// At shutdown: fails this process's unfinished experiments, whose orchestration ends with
/// it, and cancels their jobs.
pub async fn interrupt(app: &App) -> Result<Vec<i64>> {
    let owner = app.workers.owner().to_string();
    fail_orphans(
        app,
        Some(&owner),
        "the server shut down while the experiment ran; it is not resumed, post it again",
    )
    .await
}

/// Whether, among experiments just read, one is unfinished and the experiments whose
/// orchestration died were failed: then what was read is stale and is read again, so no read
/// shows a dead experiment running.
async fn failed_dead_among(app: &App, read: &[Experiment]) -> Result<bool> {
    Ok(read.iter().any(|e| !e.status.is_final()) && !fail_abandoned(app).await?.is_empty())
}

/// The robot's experiment with this id, having failed it if its orchestration died.
async fn find_experiment(app: &App, robot: &str, id: i64) -> Result<ExperimentView> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let mut found = storage::experiments::find(&mut conn, robot.id, id).await?;
    drop(conn);
    if failed_dead_among(app, found.as_slice()).await? {
        found = storage::experiments::find(&mut *app.db.acquire().await?, robot.id, id).await?;
    }
    let experiment = found
        .ok_or_else(|| Error::NotFound(format!("robot {} has no experiment {id}", robot.name)))?;
    Ok(ExperimentView::new(experiment, &robot.name))
}

/// One experiment.
#[tracing::instrument(skip(app))]
pub async fn get(app: &App, robot: &str, id: i64) -> Result<ExperimentView> {
    find_experiment(app, robot, id).await
}

/// A page of the robot's experiments, oldest first.
#[tracing::instrument(skip(app))]
pub async fn list(app: &App, robot: &str, after: i64, limit: u32) -> Result<Page<ExperimentView>> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let mut page = storage::experiments::list(&mut conn, robot.id, after, limit).await?;
    drop(conn);
    if failed_dead_among(app, &page.items).await? {
        let mut conn = app.db.acquire().await?;
        page = storage::experiments::list(&mut conn, robot.id, after, limit).await?;
    }
    Ok(page.map(|e| ExperimentView::new(e, &robot.name)))
}

/// The robot's `limit` latest experiments, newest first, those whose orchestration died
/// failed.
pub(super) async fn latest(app: &App, robot: &Robot, limit: u32) -> Result<Vec<ExperimentView>> {
    let mut latest =
        storage::experiments::latest(&mut *app.db.acquire().await?, robot.id, limit).await?;
    if failed_dead_among(app, &latest).await? {
        latest =
            storage::experiments::latest(&mut *app.db.acquire().await?, robot.id, limit).await?;
    }
    Ok(latest
        .into_iter()
        .map(|e| ExperimentView::new(e, &robot.name))
        .collect())
}

/// Cancels a queued or running experiment and the jobs it queued that have not ended; its
/// orchestration stops at its next progress update or heartbeat. Cancelling a cancelled
/// experiment is a no-op.
#[tracing::instrument(skip(app))]
pub async fn cancel(app: &App, robot: &str, id: i64) -> Result<ExperimentView> {
    let mut tx = storage::begin_write(&app.db).await?;
    let robot = find_robot(&mut tx, robot).await?;
    let before = storage::experiments::find(&mut tx, robot.id, id)
        .await?
        .ok_or_else(|| Error::NotFound(format!("robot {} has no experiment {id}", robot.name)))?;
    if matches!(before.status, JobStatus::Succeeded | JobStatus::Failed) {
        return Err(Error::Conflict(format!(
            "experiment {id} has {} already",
            before.status
        )));
    }
    let experiment = storage::experiments::cancel(&mut tx, id)
        .await?
        .unwrap_or(before);
    let jobs = storage::experiments::unfinished_jobs(&mut tx, id).await?;
    let cancelled = cancel_jobs(&mut tx, &jobs).await?;
    tx.commit().await?;
    cancelled
        .into_iter()
        .for_each(|job| app.workers.cancel(job));
    Ok(ExperimentView::new(experiment, &robot.name))
}
