//! The simulation worker pool: claims queued jobs from the database, runs each iteration's
//! simulation on the blocking pool, and stores every finished iteration in a short
//! transaction together with the job's progress, so a crash or restart loses no finished
//! work and repeats none.
//!
//! Several processes may serve one database (a SQLite file, or a fleet's PostgreSQL). Each pool
//! has an instance id, and each claim of a job is leased to it under a token of its own
//! ([`Lease`], [`Claim`]): a heartbeat task per running job extends the lease, and a job whose
//! lease expired (its process died, hung or was paused) goes back to the queue for any runner
//! to resume, a sibling runner of the same process included. A store counts its iteration only
//! while the job still runs under the claim, in the same transaction as the insert; a
//! heartbeat that finds the claim superseded stops its simulation.
//!
//! A store that fails with an error that may pass (a full disk, a lost connection, a lock or
//! statement timeout) is tried again, with the iteration kept in memory, after a backoff that
//! doubles up to a minute, for as long as the lease is held and at most the storage-retry
//! ceiling; the job shows it meanwhile ([`StorageWait`]). Only an error that repeats, or the
//! ceiling, fails the job.

use crate::metrics::Metrics;
use crate::storage;
use crate::storage::jobs::{Job, StorageWait};
use crate::storage::leases::Claim;
use crate::storage::robots::Robot;
use profeasm_core::domain::{JobKind, JobStatus, Keyframe};
use profeasm_sim::{Execution, RobotSetup, Settings, SimError, Trace, iteration_seed};

/// How long a sequence job holds the last pose after the last keyframe (s): a fall the
/// sequence sets off may come after it ends.
pub const SEQUENCE_HOLD_S: f64 = 1.0;
use std::collections::HashMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, SystemTime};
use tokio::sync::{Notify, oneshot};
use tracing::Instrument;

/// How long an idle worker first sleeps before looking at the queue again unaided; each empty
/// look doubles it, up to [`IDLE_POLL`] (or [`IDLE_POLL_LISTENING`]). A wake-up (a job queued
/// through this process, or a notification from the database) ends the sleep at once.
const IDLE_POLL_FIRST: Duration = Duration::from_millis(250);

/// The longest idle sleep without notifications: jobs queued by another process on the same
/// SQLite file, a job whose retry time came, or a lease that expired are found within it.
const IDLE_POLL: Duration = Duration::from_secs(2);

/// The longest idle sleep while the database's notifications arrive (PostgreSQL's LISTEN):
/// they announce every queued job, so polling only finds retries and expired leases.
const IDLE_POLL_LISTENING: Duration = Duration::from_secs(10);

/// The PostgreSQL channel a trigger notifies whenever a job becomes claimable
/// (`migrations/postgres`).
const JOBS_CHANNEL: &str = "profeasm_jobs";

mod lease;
mod store;

pub use lease::{Lease, LeaseLost};
pub use store::DEFAULT_STORAGE_RETRY;
use store::Iteration;

/// Handle to the pool, shared with the application layer (to wake workers and cancel jobs).
#[derive(Clone)]
pub struct Workers {
    inner: Arc<Inner>,
}

struct Inner {
    db: storage::Pool,
    settings: Settings,
    /// The instance id this pool's jobs are owned by.
    owner: String,
    lease: Lease,
    /// How long a store that keeps failing with errors that may pass is tried.
    storage_retry: Duration,
    wake: Notify,
    /// Whether the database's job notifications reach this pool now.
    listening: AtomicBool,
    shutting_down: AtomicBool,
    /// Cancellation flags of the jobs running in this process, by job id and claim token (a
    /// runner paused past its lease may still hold an old claim of a job a sibling runs).
    running: Mutex<HashMap<(i64, i64), Arc<AtomicBool>>>,
    /// The jobs of this process waiting for storage, by job id, with their claim's token and
    /// failed attempts: the database may not take the wait either, and this process's API
    /// still shows it.
    waiting: Mutex<HashMap<i64, (i64, i64, StorageWait)>>,
    /// Jobs interrupted by the shutdown that could not be handed back to the queue.
    unreturned: AtomicUsize,
    /// Workers started, and those still running (for readiness).
    started: AtomicUsize,
    alive: Arc<AtomicUsize>,
    /// Where iterations' real-time factors and jobs' durations are recorded.
    metrics: Arc<Metrics>,
}

/// What one claimed job came to.
#[derive(Debug, PartialEq, Eq)]
pub enum Ran {
    Job(i64),
    QueueEmpty,
}

/// A job this pool claimed, with the claim it runs under, not yet run ([`Workers::run_claimed`]).
#[derive(Debug)]
pub struct ClaimedJob {
    job: Job,
    claim: Claim,
}

impl ClaimedJob {
    /// The job as claimed.
    pub fn job(&self) -> &Job {
        &self.job
    }
}

/// A new instance id: `<host>-<pid>-<start time in unix ms, hex>-<n>`, where n counts the
/// pools of the process (0 in `serve` and `worker`, which have one): unique across the
/// machines of a fleet (containers on many hosts may all be pid 1).
fn instance_id() -> String {
    static POOLS: AtomicU64 = AtomicU64::new(0);
    let started = SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis());
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .or_else(|| std::env::var("HOSTNAME").ok())
        .map(|h| h.trim().to_string())
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "host".to_string());
    format!(
        "{host}-{}-{started:x}-{}",
        std::process::id(),
        POOLS.fetch_add(1, Ordering::Relaxed)
    )
}

impl Workers {
    /// A pool over the database that leases the jobs it claims for `lease`, tries a failing
    /// store for at most `storage_retry`, and records into `metrics`; its workers are not
    /// started (see [`Workers::start`]), but [`Workers::run_next`] runs one job.
    pub fn new(
        db: storage::Pool,
        settings: Settings,
        lease: Lease,
        storage_retry: Duration,
        metrics: Arc<Metrics>,
    ) -> Self {
        Workers {
            inner: Arc::new(Inner {
                db,
                settings,
                owner: instance_id(),
                lease,
                storage_retry,
                wake: Notify::new(),
                listening: AtomicBool::new(false),
                shutting_down: AtomicBool::new(false),
                running: Mutex::new(HashMap::new()),
                waiting: Mutex::new(HashMap::new()),
                unreturned: AtomicUsize::new(0),
                started: AtomicUsize::new(0),
                alive: Arc::new(AtomicUsize::new(0)),
                metrics,
            }),
        }
    }

    /// How many workers still run, and how many were started.
    pub fn alive(&self) -> (usize, usize) {
        (
            self.inner.alive.load(Ordering::Relaxed),
            self.inner.started.load(Ordering::Relaxed),
        )
    }

    /// Re-queues the jobs a stopped process left running (those whose lease expired, and
    /// those a process from before leases left), then starts `count` workers.
    pub async fn start(
        &self,
        count: usize,
    ) -> Result<Vec<tokio::task::JoinHandle<()>>, sqlx::Error> {
        let requeued =
            storage::jobs::requeue_interrupted(&mut *self.inner.db.acquire().await?).await?;
        if !requeued.is_empty() {
            tracing::info!(
                jobs = ?requeued,
                "re-queued jobs left running by a process that stopped"
            );
        }
        tracing::info!(
            instance = %self.inner.owner,
            workers = count,
            lease_ms = self.inner.lease.duration.as_millis() as u64,
            heartbeat_ms = self.inner.lease.heartbeat.as_millis() as u64,
            "simulation workers started"
        );
        self.inner.started.fetch_add(count, Ordering::Relaxed);
        Ok((0..count)
            .map(|_| {
                let workers = self.clone();
                let alive = Alive::enter(self.inner.alive.clone());
                tokio::spawn(async move {
                    let _alive = alive;
                    workers.work().await
                })
            })
            .collect())
    }

    /// The simulator settings every job runs with.
    pub fn settings(&self) -> &Settings {
        &self.inner.settings
    }

    /// The instance id of this pool's process, which owns what it leases.
    pub fn owner(&self) -> &str {
        &self.inner.owner
    }

    /// How long what this pool claims stays its without a renewal, and how often it renews.
    pub fn lease(&self) -> Lease {
        self.inner.lease
    }

    /// Tells idle workers that jobs were queued.
    pub fn wake(&self) {
        self.inner.wake.notify_waiters();
    }

    /// Stops a job running in this process at its next check (the caller has marked it
    /// cancelled in the database).
    pub fn cancel(&self, job_id: i64) {
        let running = self.inner.running.lock().expect("not poisoned");
        for (_, flag) in running.iter().filter(|((id, _), _)| *id == job_id) {
            flag.store(true, Ordering::Relaxed);
        }
    }

    /// Why the store of a job running in this process is being tried again, if it is, with
    /// the job's failed store attempts.
    pub fn storage_wait(&self, job_id: i64) -> Option<(i64, StorageWait)> {
        let waiting = self.inner.waiting.lock().expect("not poisoned");
        waiting
            .get(&job_id)
            .map(|(_, attempts, wait)| (*attempts, wait.clone()))
    }

    /// How many jobs the shutdown interrupted but could not hand back to the queue (the
    /// database did not answer): they resume elsewhere once their lease expires.
    pub fn unreturned(&self) -> usize {
        self.inner.unreturned.load(Ordering::Relaxed)
    }

    /// Stops claiming jobs and interrupts the running ones, which go back to the queue.
    pub fn shut_down(&self) {
        self.inner.shutting_down.store(true, Ordering::Relaxed);
        for flag in self.inner.running.lock().expect("not poisoned").values() {
            flag.store(true, Ordering::Relaxed);
        }
        self.inner.wake.notify_waiters();
    }

    /// On PostgreSQL, keeps a connection that LISTENs for queued jobs and wakes idle workers
    /// at each notification, reconnecting (with backoff) when it drops; idle workers poll
    /// meanwhile. Nothing on SQLite, which has no notifications.
    pub fn listen_for_jobs(&self, location: &storage::Location) {
        let storage::Location::Postgres(url) = location else {
            return;
        };
        let (url, inner) = (url.clone(), self.inner.clone());
        tokio::spawn(async move {
            let mut backoff = IDLE_POLL_FIRST;
            while !inner.shutting_down.load(Ordering::Relaxed) {
                match listen(&inner, &url).await {
                    Ok(()) => return,
                    Err(error) => {
                        tracing::warn!(%error, retry_in_ms = backoff.as_millis() as u64, "lost the job notifications; polling until they are back");
                    }
                }
                inner.listening.store(false, Ordering::Relaxed);
                tokio::time::sleep(backoff).await;
                backoff = (backoff * 2).min(IDLE_POLL_LISTENING);
            }
        });
    }

    async fn work(&self) {
        let mut idle = IDLE_POLL_FIRST;
        while !self.inner.shutting_down.load(Ordering::Relaxed) {
            let woken = self.inner.wake.notified();
            match self.run_next().await {
                Ok(Ran::Job(_)) => {
                    idle = IDLE_POLL_FIRST;
                    continue;
                }
                Ok(Ran::QueueEmpty) => {}
                Err(error) => tracing::error!(%error, "the job queue failed; retrying"),
            }
            let longest = if self.inner.listening.load(Ordering::Relaxed) {
                IDLE_POLL_LISTENING
            } else {
                IDLE_POLL
            };
            idle = idle.min(longest);
            if tokio::time::timeout(idle, woken).await.is_ok() {
                idle = IDLE_POLL_FIRST;
            } else {
                idle = (idle * 2).min(longest);
            }
        }
    }

    /// Re-queues the jobs whose lease expired, claims the oldest queued job and runs it to its
    /// end (or until cancelled, or until its lease passes to another claim).
    pub async fn run_next(&self) -> Result<Ran, sqlx::Error> {
        match self.claim_next().await? {
            Some(claimed) => self.run_claimed(claimed).await,
            None => Ok(Ran::QueueEmpty),
        }
    }

    /// Re-queues the jobs whose lease expired and claims the oldest queued job, under a claim
    /// of its own, without running it: [`Workers::run_next`] in two steps, so that a test can
    /// pause a runner between them.
    pub async fn claim_next(&self) -> Result<Option<ClaimedJob>, sqlx::Error> {
        let mut conn = self.inner.db.acquire().await?;
        let expired = storage::jobs::requeue_expired(&mut conn).await?;
        if !expired.is_empty() {
            tracing::warn!(
                jobs = ?expired,
                "re-queued jobs whose lease expired (their process stopped renewing it)"
            );
        }
        let job =
            storage::jobs::claim(&mut conn, &self.inner.owner, self.inner.lease.duration).await?;
        Ok(job.map(|job| {
            let claim = job
                .claim()
                .expect("a job claimed with an owner has a claim");
            ClaimedJob { job, claim }
        }))
    }

    /// Runs a job claimed with [`Workers::claim_next`] to its end, or until cancelled, or
    /// until its claim is superseded (then nothing more is stored).
    pub async fn run_claimed(&self, claimed: ClaimedJob) -> Result<Ran, sqlx::Error> {
        let ClaimedJob { job, claim } = claimed;
        let claimed_at = Instant::now();
        let (id, kind) = (job.id, job.kind);
        // Every log line of the run carries the job.
        let span = tracing::info_span!(
            "job",
            job = id,
            kind = %job.kind,
            robot = tracing::field::Empty
        );
        span.in_scope(|| {
            tracing::info!(
                instance = %claim.owner,
                claim = claim.token,
                completed = job.completed,
                iterations = job.iterations,
                "claimed the job"
            )
        });
        let flag = Arc::new(AtomicBool::new(false));
        let running_key = (id, claim.token);
        self.inner
            .running
            .lock()
            .expect("not poisoned")
            .insert(running_key, flag.clone());
        // Dropping `beating` (here, or with this future) ends the heartbeat.
        let (beating, stopped) = oneshot::channel::<()>();
        let heartbeat = tokio::spawn(
            heartbeat(self.inner.clone(), id, claim.clone(), flag.clone(), stopped)
                .instrument(span.clone()),
        );
        let outcome = self.run(job, &claim, &flag).instrument(span.clone()).await;
        drop(beating);
        let _ = heartbeat.await;
        self.inner
            .running
            .lock()
            .expect("not poisoned")
            .remove(&running_key);
        self.stop_waiting(id, &claim);
        let ended = self
            .end(id, &claim, outcome)
            .instrument(span.clone())
            .await?;
        if let Some(status) = ended {
            self.inner
                .metrics
                .observe_job(kind, status, claimed_at.elapsed());
        }
        Ok(Ran::Job(id))
    }

    /// Records how a run ended, under its claim: what the job ended as (for its duration), or
    /// None when it goes on (back in the queue, or under another claim).
    async fn end(
        &self,
        id: i64,
        claim: &Claim,
        outcome: Result<(), Stop>,
    ) -> Result<Option<JobStatus>, sqlx::Error> {
        let shutting_down = self.inner.shutting_down.load(Ordering::Relaxed);
        if matches!(outcome, Err(Stop::Interrupted)) && shutting_down {
            let handed_back = async {
                let mut conn = self.inner.db.acquire().await?;
                storage::jobs::requeue_interrupted_job(&mut conn, id, claim).await
            }
            .await;
            if let Err(error) = handed_back {
                self.inner.unreturned.fetch_add(1, Ordering::Relaxed);
                tracing::error!(%error, "could not hand the job back to the queue; it resumes elsewhere once its lease expires");
            }
            return Ok(None);
        }
        let mut conn = self.inner.db.acquire().await?;
        let (status, error) = match outcome {
            Ok(()) => (JobStatus::Succeeded, None),
            // Cancelled (the canceller has set the status), or the claim was superseded and
            // another one runs the job.
            Err(Stop::Interrupted) => {
                let now = storage::jobs::get(&mut conn, id).await?;
                let cancelled = now.is_some_and(|job| job.status == JobStatus::Cancelled);
                return Ok(cancelled.then_some(JobStatus::Cancelled));
            }
            // Reading what the job needs failed in a way that may pass: the claim is left to
            // expire, and the job resumes, here or elsewhere, after the lease.
            Err(Stop::Database(error)) if storage::is_transient(&error) => {
                tracing::warn!(%error, "could not read what the job needs; it resumes once its lease expires");
                return Ok(None);
            }
            Err(Stop::Database(error)) => {
                let error = format!("reading what the job needs failed: {error}");
                tracing::warn!(%error, "job failed");
                (JobStatus::Failed, Some(error))
            }
            Err(Stop::Failed(error)) => {
                tracing::warn!(%error, "job failed");
                (JobStatus::Failed, Some(error))
            }
        };
        let released =
            storage::jobs::finish(&mut conn, id, claim, status, error.as_deref()).await?;
        if !released {
            tracing::warn!("the job no longer ran under this claim; left as it is");
        }
        Ok(released.then_some(status))
    }

    async fn run(&self, job: Job, claim: &Claim, flag: &Arc<AtomicBool>) -> Result<(), Stop> {
        let (robot, primitives) = self.load(&job).await?;
        tracing::Span::current().record("robot", robot.name.as_str());
        // Shared with every iteration's blocking task, not copied into each.
        let setup = Arc::new(setup_of(&robot));
        let (ids, keyframes): (Vec<i64>, Vec<Vec<Keyframe>>) = primitives.into_iter().unzip();
        let keyframes = Arc::new(keyframes);
        let mut attempts = job.attempts;
        for iteration in job.completed..job.iterations {
            if flag.load(Ordering::Relaxed) {
                return Err(Stop::Interrupted);
            }
            let seed = iteration_seed(job.seed, iteration);
            let trace = self
                .simulate(job.kind, &setup, &keyframes, seed, flag)
                .await?;
            let iteration = Iteration {
                job: &job,
                claim,
                robot: &robot,
                ids: &ids,
                seed,
                trace: &trace,
            };
            self.store_retrying(&iteration, flag, &mut attempts).await?;
        }
        Ok(())
    }

    /// The job's robot and its primitives' (row id, keyframes), in the job's order.
    async fn load(&self, job: &Job) -> Result<(Robot, Vec<(i64, Vec<Keyframe>)>), Stop> {
        let mut conn = self.inner.db.acquire().await?;
        let robot = storage::robots::get(&mut conn, job.robot_id)
            .await?
            .ok_or_else(|| Stop::Failed("the robot was deleted".into()))?;
        let mut primitives = Vec::with_capacity(job.primitives.len());
        for name in &job.primitives {
            let primitive = storage::primitives::find(&mut conn, robot.id, name.as_str())
                .await?
                .ok_or_else(|| Stop::Failed(format!("primitive {name} was deleted")))?;
            let keyframes = primitive
                .keyframes
                .ok_or_else(|| Stop::Failed(format!("primitive {name} has no keyframes")))?;
            primitives.push((primitive.id, keyframes));
        }
        Ok((robot, primitives))
    }

    /// One simulation on the blocking pool, timed there (not while it waits for a thread) for
    /// its real-time factor; a panic fails the job, not the worker.
    async fn simulate(
        &self,
        kind: JobKind,
        setup: &Arc<RobotSetup>,
        keyframes: &Arc<Vec<Vec<Keyframe>>>,
        seed: u64,
        flag: &Arc<AtomicBool>,
    ) -> Result<Trace, Stop> {
        let (setup, keyframes, flag, inner) = (
            setup.clone(),
            keyframes.clone(),
            flag.clone(),
            self.inner.clone(),
        );
        let run = move || {
            let k = |i: usize| keyframes[i].as_slice();
            let execution = match kind {
                JobKind::Single => Execution::Single(k(0)),
                JobKind::StartSingle => Execution::StartSingle(k(0)),
                JobKind::Interpolation => Execution::Interpolation {
                    from: k(0),
                    to: k(1),
                },
                JobKind::Sequence => Execution::Sequence {
                    primitives: (0..keyframes.len()).map(k).collect(),
                    hold_s: SEQUENCE_HOLD_S,
                },
            };
            let started = Instant::now();
            let simulated =
                profeasm_sim::simulate(&setup, &execution, seed, &inner.settings, &|| {
                    flag.load(Ordering::Relaxed)
                });
            if let Ok(trace) = &simulated {
                inner
                    .metrics
                    .observe_iteration(trace.simulated_s, started.elapsed());
            }
            simulated
        };
        match tokio::task::spawn_blocking(move || catch_unwind(AssertUnwindSafe(run))).await {
            Ok(Ok(Ok(trace))) => Ok(trace),
            Ok(Ok(Err(SimError::Cancelled))) => Err(Stop::Interrupted),
            Ok(Ok(Err(error))) => Err(Stop::Failed(format!("the simulation failed: {error}"))),
            Ok(Err(panic)) => Err(Stop::Failed(format!(
                "the simulation panicked: {}",
                crate::panic_message(panic.as_ref())
            ))),
            Err(join) => Err(Stop::Failed(format!(
                "the simulation did not finish: {join}"
            ))),
        }
    }
}

/// The robot as the simulator executes it: its model, initial pose, velocity fraction,
/// sample rate and interpolation profile as registered.
pub fn setup_of(robot: &Robot) -> RobotSetup {
    RobotSetup {
        model: robot.model,
        initial_pose: robot.initial_pose.clone().unwrap_or_default(),
        velocity_fraction: robot.velocity_fraction,
        sample_rate_hz: robot.sample_rate_hz,
        profile: robot.interpolation,
    }
}

/// Listens on [`JOBS_CHANNEL`] and wakes the pool's idle workers at each notification until
/// the pool shuts down (Ok) or the connection fails (Err).
async fn listen(inner: &Inner, url: &str) -> Result<(), sqlx::Error> {
    let mut listener = sqlx::postgres::PgListener::connect(url).await?;
    listener.listen(JOBS_CHANNEL).await?;
    inner.listening.store(true, Ordering::Relaxed);
    tracing::info!(channel = JOBS_CHANNEL, "listening for queued jobs");
    // Jobs queued while not listening: look now.
    inner.wake.notify_waiters();
    loop {
        let notification = tokio::select! {
            notification = listener.recv() => notification?,
            () = tokio::time::sleep(IDLE_POLL) => {
                if inner.shutting_down.load(Ordering::Relaxed) {
                    return Ok(());
                }
                continue;
            }
        };
        tracing::debug!(job = notification.payload(), "a job was queued");
        inner.wake.notify_waiters();
    }
}

/// Holds the lease of a job this pool runs under `claim` until `stop` resolves (its sender is
/// dropped). When the claim turns out to be superseded (the job was cancelled, or re-queued
/// after the lease expired), or renewals have failed for a whole lease, it raises the job's
/// flag so the simulation stops.
async fn heartbeat(
    inner: Arc<Inner>,
    id: i64,
    claim: Claim,
    flag: Arc<AtomicBool>,
    stop: oneshot::Receiver<()>,
) {
    let lease = inner.lease;
    let renew = || {
        let (db, claim) = (inner.db.clone(), claim.clone());
        async move {
            let mut conn = db.acquire().await?;
            storage::jobs::renew(&mut conn, id, &claim, lease.duration).await
        }
    };
    let lost = tokio::select! {
        _ = stop => return,
        lost = lease.hold(renew) => lost,
    };
    flag.store(true, Ordering::Relaxed);
    match lost {
        LeaseLost::Superseded => {
            let now = match inner.db.acquire().await {
                Ok(mut conn) => storage::jobs::get(&mut conn, id).await.ok().flatten(),
                Err(_) => None,
            };
            match now {
                Some(job) if job.status == JobStatus::Cancelled => {
                    tracing::info!("the job was cancelled; stopping its simulation")
                }
                now => tracing::warn!(
                    status = now.as_ref().map(|job| job.status.as_str()),
                    owner = now.as_ref().and_then(|job| job.owner.as_deref()),
                    claim = claim.token,
                    "the job's lease was lost (it expired and the job was re-queued); stopping its simulation without storing"
                ),
            }
        }
        LeaseLost::Unrenewable(error) => {
            tracing::warn!(%error, "could not renew the job's lease before it expired; stopping its simulation")
        }
    }
}

/// Why a job stopped before its last iteration.
enum Stop {
    /// Cancelled, interrupted by shutdown, or no longer this pool's (its lease was lost).
    Interrupted,
    Failed(String),
    Database(sqlx::Error),
}

impl From<sqlx::Error> for Stop {
    fn from(error: sqlx::Error) -> Self {
        if error
            .as_database_error()
            .is_some_and(|e| e.is_foreign_key_violation())
        {
            // The robot or a primitive was deleted while the job ran.
            Stop::Failed("its robot or a primitive was deleted while it ran".into())
        } else {
            Stop::Database(error)
        }
    }
}

/// Counts a worker as running from its start until its task ends, however it ends (a panic
/// included).
struct Alive(Arc<AtomicUsize>);

impl Alive {
    fn enter(count: Arc<AtomicUsize>) -> Self {
        count.fetch_add(1, Ordering::Relaxed);
        Alive(count)
    }
}

impl Drop for Alive {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::Relaxed);
    }
}
