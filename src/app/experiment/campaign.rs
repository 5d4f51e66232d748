//! Stages 1–3 of the protocol, the simulations: each primitive alone (run here, not
//! stored), then the recordings' and the trials' jobs, waited for while they run.

use super::{JobRunner, KeyframedPrimitives, Progress, Protocol, SingleRuns, Stage};
use crate::app::App;
use crate::app::error::{Error, Result};
use crate::app::simulations::{self, SimulationRequest};
use crate::storage;
use crate::worker::Ran;
use futures_util::{StreamExt, TryStreamExt};
use profeasm_core::batch::keys_needed_by;
use profeasm_core::domain::{JobKind, JobStatus, Name, RecordingKey};
use profeasm_sim::{Execution, iteration_seed};
use std::collections::HashMap;
use std::sync::Arc;

/// How often a stage waiting for its jobs reads their progress.
const JOBS_POLL: std::time::Duration = std::time::Duration::from_millis(250);

/// The seed of a series of runs (a job's seed, its runs the job's iterations): fixed per
/// protocol seed, kind of run and subject, so the same command gives the same numbers.
pub(super) fn series_seed(seed: i64, what: i64, subject: usize) -> i64 {
    (seed << 40) ^ (what << 32) ^ subject as i64
}

/// Stage 1: each primitive alone, `runs` seeded runs: the library's premise. These runs are
/// a check, not data ProFeaSM uses, so they are simulated here and not stored.
pub(super) async fn check_singles(
    app: &App,
    library: &KeyframedPrimitives,
    protocol: &Protocol,
    progress: &impl Progress,
) -> Result<(Vec<SingleRuns>, bool)> {
    let (runs, seed) = (protocol.runs, protocol.seed);
    let keyframes = library.keyframes.clone();
    let n = keyframes.len();
    let total = (n * runs) as u64;
    progress.update(Stage::Singles, 0, total).await?;
    let settings = app.workers().settings().clone();
    let setup = library.setup.clone();
    let outcomes = on_cpu_slots(app, n * runs, move |i| {
        let (p, run) = (i / runs, i % runs);
        let seed = iteration_seed(series_seed(seed, 0, p), run as i64);
        let execution = Execution::Single(&keyframes[p]);
        profeasm_sim::simulate(&setup, &execution, seed, &settings, &|| false).map(|t| t.fell)
    })
    .await?;
    progress.update(Stage::Singles, total, total).await?;
    let singles: Vec<SingleRuns> = library
        .names
        .iter()
        .zip(outcomes.chunks(runs))
        .map(|(name, outcomes)| SingleRuns {
            primitive: name.clone(),
            runs_fell: outcomes.iter().filter(|r| matches!(r, Ok(true))).count(),
            runs,
        })
        .collect();
    let stable = singles.iter().all(|s| s.runs_fell == 0) && outcomes.iter().all(|r| r.is_ok());
    tracing::info!(stable, "singles checked");
    Ok((singles, stable))
}

/// Runs `count` tasks, `task(i)` the i-th, each in a CPU slot of its own, so that at most
/// `cpu_workers` (`--cpu-workers`) run at once, and answers their results in order. Only that
/// many wait for a slot at a time: a request that needs one waits behind at most one task per
/// slot, not behind the whole batch.
pub(super) async fn on_cpu_slots<T: Send + 'static>(
    app: &App,
    count: usize,
    task: impl Fn(usize) -> T + Send + Sync + 'static,
) -> Result<Vec<T>> {
    let task = Arc::new(task);
    futures_util::stream::iter(0..count)
        .map(|i| {
            let task = task.clone();
            app.run_cpu(move || task(i))
        })
        .buffered(app.cpu_workers as usize)
        .try_collect()
        .await
}

/// Stage 2: the recordings ProFeaSM needs, each key the sequences use topped up to m
/// iterations, as one simulation job per key that has fewer; the jobs' ids.
pub(super) async fn record(
    app: &App,
    library: &KeyframedPrimitives,
    sequences: &[Vec<usize>],
    protocol: &Protocol,
) -> Result<Vec<i64>> {
    let keys = keys_needed_by(sequences, library.names.len());
    let recorded: HashMap<RecordingKey<Name>, i64> = {
        let mut conn = app.db.acquire().await?;
        let primitives = storage::primitives::all(&mut conn, library.robot.id).await?;
        let name_of: HashMap<i64, &Name> = primitives.iter().map(|p| (p.id, &p.name)).collect();
        storage::recordings::counts(&mut conn, library.robot.id)
            .await?
            .into_iter()
            .map(|(key, n)| (key.map(|id| name_of[id].clone()), n))
            .collect()
    };
    let mut jobs = Vec::new();
    for (k, key) in keys.iter().enumerate() {
        let key = key.map(|&p| library.names[p].clone());
        let have = recorded.get(&key).copied().unwrap_or(0);
        let missing = protocol.iterations as i64 - have;
        if missing <= 0 {
            continue;
        }
        let mut request = SimulationRequest {
            kind: Some(key.kind().into()),
            iterations: Some(missing),
            seed: Some(series_seed(protocol.seed, 1, k)),
            ..SimulationRequest::default()
        };
        match key {
            RecordingKey::Single { primitive } | RecordingKey::StartSingle { primitive } => {
                request.primitive = Some(primitive);
            }
            RecordingKey::Interpolation { from, to } => {
                request.from = Some(from);
                request.to = Some(to);
            }
        }
        let queued = simulations::simulate(app, library.robot.name.as_str(), request).await?;
        jobs.extend(queued.jobs.iter().map(|job| job.id));
    }
    Ok(jobs)
}

/// Stage 3: the truth, every sequence executed `runs` times as one sequence job; the jobs'
/// ids, one per sequence in order.
pub(super) async fn run_trials(
    app: &App,
    library: &KeyframedPrimitives,
    sequences: &[Vec<usize>],
    protocol: &Protocol,
) -> Result<Vec<i64>> {
    let mut jobs = Vec::new();
    for (s, sequence) in sequences.iter().enumerate() {
        let request = SimulationRequest {
            kind: Some(JobKind::Sequence),
            sequence: Some(library.sequence_names(sequence)),
            iterations: Some(protocol.runs as i64),
            seed: Some(series_seed(protocol.seed, 2, s)),
            ..SimulationRequest::default()
        };
        let queued = simulations::simulate(app, library.robot.name.as_str(), request).await?;
        jobs.extend(queued.jobs.iter().map(|job| job.id));
    }
    Ok(jobs)
}

/// Waits until every one of `jobs` has ended, reporting their stored iterations as the
/// stage's progress, and checks that each succeeded. With [`JobRunner::Here`] it runs the
/// queue dry itself meanwhile, one worker per CPU slot (`cpu_workers`).
pub(super) async fn wait_for_jobs(
    app: &App,
    jobs: &[i64],
    stage: Stage,
    runner: JobRunner,
    progress: &impl Progress,
) -> Result<()> {
    progress.queued(jobs).await?;
    let mut drains = tokio::task::JoinSet::new();
    if runner == JobRunner::Here {
        for _ in 0..app.cpu_workers {
            let workers = app.workers().clone();
            drains.spawn(async move {
                while let Ran::Job(_) = workers.run_next().await? {}
                Ok::<_, sqlx::Error>(())
            });
        }
    }
    let ended = loop {
        let mut conn = app.db.acquire().await?;
        let mut rows = Vec::with_capacity(jobs.len());
        for &id in jobs {
            rows.push((id, storage::jobs::get(&mut conn, id).await?));
        }
        drop(conn);
        let (done, total) = rows
            .iter()
            .flat_map(|(_, job)| job)
            .fold((0, 0), |(d, t), j| {
                (d + j.completed as u64, t + j.iterations as u64)
            });
        progress.update(stage, done, total).await?;
        let drained = runner == JobRunner::Here && drains.is_empty();
        if drained
            || rows
                .iter()
                .all(|(_, j)| j.as_ref().is_none_or(|j| j.status.is_final()))
        {
            break rows;
        }
        tokio::select! {
            Some(drain) = drains.join_next(), if !drains.is_empty() => drain??,
            () = tokio::time::sleep(JOBS_POLL) => {}
        }
    };
    for (id, job) in ended {
        let Some(job) = job else {
            return Err(Error::Conflict(format!(
                "{}: job {id} was deleted",
                stage.as_str()
            )));
        };
        if job.status != JobStatus::Succeeded {
            return Err(Error::Conflict(format!(
                "{}: job {id} ended {}: {}",
                stage.as_str(),
                job.status,
                job.error.as_deref().unwrap_or("no error recorded")
            )));
        }
    }
    tracing::info!(stage = stage.as_str(), jobs = jobs.len(), "jobs done");
    Ok(())
}

/// Each sequence's trials that the trial jobs (one per sequence, in order) stored, as
/// (seed, fell), in the order they were made.
pub(super) async fn stored_trials(
    app: &App,
    library: &KeyframedPrimitives,
    trials: &[i64],
) -> Result<Vec<Vec<(u64, bool)>>> {
    let position: HashMap<i64, usize> = trials.iter().enumerate().map(|(s, &j)| (j, s)).collect();
    let mut stored: Vec<Vec<(u64, bool)>> = vec![Vec::new(); trials.len()];
    let mut conn = app.db.acquire().await?;
    for trial in storage::trials::all(&mut conn, library.robot.id).await? {
        let Some(&s) = trial.job_id.and_then(|j| position.get(&j)) else {
            continue;
        };
        let seed = trial
            .seed
            .ok_or_else(|| Error::internal("a simulated trial without a seed"))?;
        stored[s].push((seed as u64, trial.fell));
    }
    Ok(stored)
}
