//! The simulation worker pool: claims queued jobs from SQLite, runs each iteration's
//! simulation on the blocking pool, and stores every finished iteration in a short
//! transaction together with the job's progress, so a crash or restart loses no finished
//! work and repeats none.

use crate::storage::jobs::Job;
use crate::storage::recordings::NewRecording;
use crate::storage::robots::Robot;
use crate::storage::{self, trials};
use profeasm_core::domain::{JobKind, JobStatus, Keyframe, Name, RecordingKey, Source};
use profeasm_sim::{Execution, RobotSetup, Settings, SimError, Trace, iteration_seed};
use sqlx::SqlitePool;
use std::collections::HashMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tokio::sync::Notify;
use tracing::Instrument;

/// How long an idle worker sleeps before looking at the queue again without being woken
/// (covers jobs queued by another process on the same database).
const IDLE_POLL: Duration = Duration::from_secs(2);

/// Handle to the pool, shared with the application layer (to wake workers and cancel jobs).
#[derive(Clone)]
pub struct Workers {
    inner: Arc<Inner>,
}

struct Inner {
    db: SqlitePool,
    settings: Settings,
    wake: Notify,
    shutting_down: AtomicBool,
    /// Cancellation flags of the jobs running in this process.
    running: Mutex<HashMap<i64, Arc<AtomicBool>>>,
}

/// What one claimed job came to.
#[derive(Debug, PartialEq, Eq)]
pub enum Ran {
    Job(i64),
    QueueEmpty,
}

impl Workers {
    pub fn new(db: SqlitePool, settings: Settings) -> Self {
        Workers {
            inner: Arc::new(Inner {
                db,
                settings,
                wake: Notify::new(),
                shutting_down: AtomicBool::new(false),
                running: Mutex::new(HashMap::new()),
            }),
        }
    }

    /// Re-queues what a previous process left running, then starts `count` workers.
    pub async fn start(
        &self,
        count: usize,
    ) -> Result<Vec<tokio::task::JoinHandle<()>>, sqlx::Error> {
        let requeued =
            storage::jobs::requeue_interrupted(&mut *self.inner.db.acquire().await?).await?;
        if requeued > 0 {
            tracing::info!(
                requeued,
                "re-queued jobs left running by an earlier process"
            );
        }
        Ok((0..count)
            .map(|_| {
                let workers = self.clone();
                tokio::spawn(async move { workers.work().await })
            })
            .collect())
    }

    /// The simulator settings every job runs with.
    pub fn settings(&self) -> &Settings {
        &self.inner.settings
    }

    /// Tells idle workers that jobs were queued.
    pub fn wake(&self) {
        self.inner.wake.notify_waiters();
    }

    /// Stops a job running in this process at its next check (the caller has marked it
    /// cancelled in the database).
    pub fn cancel(&self, job_id: i64) {
        if let Some(flag) = self
            .inner
            .running
            .lock()
            .expect("not poisoned")
            .get(&job_id)
        {
            flag.store(true, Ordering::Relaxed);
        }
    }

    /// Stops claiming jobs and interrupts the running ones, which go back to the queue.
    pub fn shut_down(&self) {
        self.inner.shutting_down.store(true, Ordering::Relaxed);
        for flag in self.inner.running.lock().expect("not poisoned").values() {
            flag.store(true, Ordering::Relaxed);
        }
        self.inner.wake.notify_waiters();
    }

    async fn work(&self) {
        while !self.inner.shutting_down.load(Ordering::Relaxed) {
            let woken = self.inner.wake.notified();
            match self.run_next().await {
                Ok(Ran::Job(_)) => continue,
                Ok(Ran::QueueEmpty) => {}
                Err(error) => tracing::error!(%error, "the job queue failed; retrying"),
            }
            let _ = tokio::time::timeout(IDLE_POLL, woken).await;
        }
    }

    /// Claims the oldest queued job and runs it to its end (or until cancelled).
    pub async fn run_next(&self) -> Result<Ran, sqlx::Error> {
        let Some(job) = storage::jobs::claim_next(&mut *self.inner.db.acquire().await?).await?
        else {
            return Ok(Ran::QueueEmpty);
        };
        let id = job.id;
        // Every log line of the run carries the job.
        let span = tracing::info_span!(
            "job",
            job = id,
            kind = %job.kind,
            robot = tracing::field::Empty
        );
        let flag = Arc::new(AtomicBool::new(false));
        self.inner
            .running
            .lock()
            .expect("not poisoned")
            .insert(id, flag.clone());
        let outcome = self.run(job, &flag).instrument(span.clone()).await;
        self.inner.running.lock().expect("not poisoned").remove(&id);
        let mut conn = self.inner.db.acquire().await?;
        match outcome {
            Ok(()) => storage::jobs::finish(&mut conn, id, JobStatus::Succeeded, None).await?,
            Err(Stop::Interrupted) if self.inner.shutting_down.load(Ordering::Relaxed) => {
                storage::jobs::requeue_interrupted_job(&mut conn, id).await?
            }
            Err(Stop::Interrupted) => {} // cancelled: the canceller has set the status
            Err(Stop::Failed(error)) => {
                span.in_scope(|| tracing::warn!(%error, "job failed"));
                storage::jobs::finish(&mut conn, id, JobStatus::Failed, Some(&error)).await?
            }
            Err(Stop::Database(error)) => {
                storage::jobs::finish(
                    &mut conn,
                    id,
                    JobStatus::Failed,
                    Some("the job could not store its results"),
                )
                .await?;
                return Err(error);
            }
        }
        Ok(Ran::Job(id))
    }

    async fn run(&self, job: Job, flag: &Arc<AtomicBool>) -> Result<(), Stop> {
        let (robot, primitives) = self.load(&job).await?;
        tracing::Span::current().record("robot", robot.name.as_str());
        // Shared with every iteration's blocking task, not copied into each.
        let setup = Arc::new(RobotSetup {
            model: robot.model,
            initial_pose: robot.initial_pose.clone().unwrap_or_default(),
            velocity_fraction: robot.velocity_fraction,
            sample_rate_hz: robot.sample_rate_hz,
            profile: robot.interpolation,
        });
        let (ids, keyframes): (Vec<i64>, Vec<Vec<Keyframe>>) = primitives.into_iter().unzip();
        let keyframes = Arc::new(keyframes);
        for iteration in job.completed..job.iterations {
            if flag.load(Ordering::Relaxed) {
                return Err(Stop::Interrupted);
            }
            let seed = iteration_seed(job.seed, iteration);
            let trace = self
                .simulate(job.kind, &setup, &keyframes, seed, flag)
                .await?;
            self.store(&job, &robot, &ids, seed, &trace).await?;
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

    /// One simulation on the blocking pool; a panic fails the job, not the worker.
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
                    hold_s: 1.0,
                },
            };
            profeasm_sim::simulate(&setup, &execution, seed, &inner.settings, &|| {
                flag.load(Ordering::Relaxed)
            })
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

    /// Stores one iteration and counts it, in one transaction; nothing is stored if the job
    /// was cancelled meanwhile.
    async fn store(
        &self,
        job: &Job,
        robot: &Robot,
        ids: &[i64],
        seed: u64,
        trace: &Trace,
    ) -> Result<(), Stop> {
        let mut tx = storage::begin_write(&self.inner.db).await?;
        let seed = Some(seed as i64);
        match job.kind.recording_kind() {
            Some(kind) => {
                let key = RecordingKey::of(kind, ids)
                    .expect("a job names as many primitives as its kind needs");
                let recording = NewRecording {
                    key,
                    sample_rate_hz: robot.sample_rate_hz,
                    angle_x: &trace.angle_x,
                    angle_y: &trace.angle_y,
                    source: Source::Simulated,
                    seed,
                };
                storage::recordings::insert(&mut tx, robot.id, &recording).await?;
            }
            None => {
                let sequence: &[Name] = &job.primitives;
                let trial = trials::NewTrial {
                    sequence,
                    fell: trace.fell,
                    fall_time_s: trace.fall_time_s,
                    source: Source::Simulated,
                    seed,
                    job_id: Some(job.id),
                    angles: Some(trials::NewAngles {
                        sample_rate_hz: trace.sample_rate_hz,
                        angle_x: &trace.angle_x,
                        angle_y: &trace.angle_y,
                    }),
                };
                trials::insert(&mut tx, robot.id, &trial).await?;
            }
        }
        if !storage::jobs::count_iteration(&mut tx, job.id).await? {
            return Err(Stop::Interrupted); // dropping the transaction rolls the insert back
        }
        tx.commit().await?;
        Ok(())
    }
}

/// Why a job stopped before its last iteration.
enum Stop {
    /// Cancelled, or interrupted by shutdown.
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
