//! Simulation requests: queue jobs that fill missing recordings or run whole sequences, and
//! the fill planning that predictions share.

use super::error::{Error, FieldError, Result};
use super::jobs::{JobView, JobsProgress};
use super::sequences::check_sequence;
use super::{App, find_robot, present};
use crate::storage;
use crate::storage::Connection;
use crate::storage::jobs::NewJob;
use crate::storage::primitives::Primitive;
use crate::storage::robots::Robot;
use profeasm_core::domain::{JobKind, Name, RecordingKey};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeSet, HashMap};

/// The most iterations one request may ask for.
pub const MAX_ITERATIONS: i64 = 100;
/// The paper's m for simulation (Section 4.1).
pub const DEFAULT_ITERATIONS: i64 = 10;

impl SimulationRequest {
    /// Each field that names what a job executes, and whether it is given.
    fn target_fields(&self) -> [(&'static str, bool); 4] {
        [
            ("primitive", self.primitive.is_some()),
            ("from", self.from.is_some()),
            ("to", self.to.is_some()),
            ("sequence", self.sequence.is_some()),
        ]
    }
}

/// Which recordings a fill simulates.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Fill {
    /// Every key of the library with fewer iterations than asked.
    Missing,
}

/// What to simulate: a fill of every missing recording, or one job of a kind with the
/// primitives that kind names.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a simulation request object")]
pub struct SimulationRequest {
    /// `missing`: every recording the library lacks.
    #[serde(default, deserialize_with = "present")]
    pub fill: Option<Fill>,
    /// One job of this kind.
    #[serde(default, deserialize_with = "present")]
    pub kind: Option<JobKind>,
    /// The primitive of a single or start_single job.
    #[serde(default, deserialize_with = "present")]
    pub primitive: Option<Name>,
    /// The first primitive of an interpolation job.
    #[serde(default, deserialize_with = "present")]
    pub from: Option<Name>,
    /// The second primitive of an interpolation job.
    #[serde(default, deserialize_with = "present")]
    pub to: Option<Name>,
    /// The primitives of a sequence job.
    #[serde(default, deserialize_with = "present")]
    pub sequence: Option<Vec<Name>>,
    /// Iterations per job (a fill: per key, counting what is recorded or queued).
    #[serde(default, deserialize_with = "present")]
    pub iterations: Option<i64>,
    /// Seeds the per-iteration perturbations; the same seed gives the same recordings.
    #[serde(default, deserialize_with = "present")]
    pub seed: Option<i64>,
}

/// The jobs a request queued.
#[derive(Debug, Serialize)]
pub struct QueuedJobs {
    /// In the order they run.
    pub jobs: Vec<JobView>,
    /// Their overall progress as queued (nothing stored yet).
    pub progress: JobsProgress,
    /// The list of exactly these jobs, whose `progress` is their overall progress as they
    /// run; null when nothing was queued.
    pub jobs_url: Option<String>,
    /// Why nothing was queued: a fill that found nothing missing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detail: Option<String>,
}

impl QueuedJobs {
    /// These jobs of `robot`, just queued; `detail` says why there are none, if so.
    pub(super) fn new(robot: &Robot, jobs: Vec<JobView>, detail: Option<String>) -> Self {
        // A request's jobs are inserted in one write transaction, so their ids are a range of
        // the robot's.
        let jobs_url = jobs.first().zip(jobs.last()).map(|(first, last)| {
            format!(
                "/v1/robots/{}/jobs?first_job={}&last_job={}",
                robot.name, first.id, last.id
            )
        });
        QueuedJobs {
            progress: JobsProgress::of(&jobs),
            jobs,
            jobs_url,
            detail,
        }
    }
}

/// Checks an iterations count of a request.
pub(super) fn check_iterations(iterations: i64) -> Result<i64> {
    if (1..=MAX_ITERATIONS).contains(&iterations) {
        Ok(iterations)
    } else {
        Err(Error::invalid(
            "/iterations",
            format!("must be between 1 and {MAX_ITERATIONS}"),
        ))
    }
}

/// A seed for requests that do not give one.
pub fn fresh_seed() -> u64 {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64);
    profeasm_sim::iteration_seed(nanos as i64, 0)
}

/// The robot's model must be one the simulator knows.
pub(super) fn check_model(robot: &Robot) -> Result<()> {
    if profeasm_sim::supports(robot.model) {
        Ok(())
    } else {
        Err(Error::invalid(
            "",
            format!(
                "robot {} is a {} robot, which the simulator has no model of (it knows nao-h25 and nao-h21)",
                robot.name, robot.model
            ),
        ))
    }
}

/// The primitives a simulation executes (with the pointer that named each) must exist and
/// have keyframes, on a robot whose model the simulator knows.
fn check_simulatable(
    robot: &Robot,
    primitives: &[Primitive],
    names: &[(String, &Name)],
) -> Result<()> {
    check_model(robot)?;
    let mut errors = Vec::new();
    for (pointer, name) in names {
        match primitives.iter().find(|p| &p.name == *name) {
            None => errors.push(FieldError {
                pointer: pointer.clone(),
                detail: format!("robot {} has no primitive named {name}", robot.name),
            }),
            Some(p) if p.keyframes.is_none() => errors.push(FieldError {
                pointer: pointer.clone(),
                detail: format!("primitive {name} has no keyframes, so it cannot be simulated"),
            }),
            Some(_) => {}
        }
    }
    Error::check(errors)
}

/// How many more iterations each key needs to reach `iterations`, counting what is recorded
/// and what queued or running jobs will record. Keys of primitives without keyframes are left
/// out: they cannot be simulated.
pub(super) fn plan_fill(
    primitives: &[Primitive],
    recorded: &HashMap<RecordingKey<i64>, i64>,
    pending: &HashMap<RecordingKey<i64>, i64>,
    iterations: i64,
    wanted: impl Fn(&RecordingKey<i64>) -> bool,
) -> Vec<(RecordingKey<i64>, i64)> {
    let simulatable: Vec<i64> = primitives
        .iter()
        .filter(|p| p.keyframes.is_some())
        .map(|p| p.id)
        .collect();
    let mut keys = Vec::new();
    for &p in &simulatable {
        keys.push(RecordingKey::Single { primitive: p });
        keys.push(RecordingKey::StartSingle { primitive: p });
    }
    for &from in &simulatable {
        for &to in simulatable.iter().filter(|&&to| to != from) {
            keys.push(RecordingKey::Interpolation { from, to });
        }
    }
    keys.into_iter()
        .filter(|key| wanted(key))
        .filter_map(|key| {
            let have =
                recorded.get(&key).copied().unwrap_or(0) + pending.get(&key).copied().unwrap_or(0);
            (have < iterations).then_some((key, iterations - have))
        })
        .collect()
}

/// A fill tops every key up to `iterations`, which must not pass the cap on a key.
fn check_fill_target(app: &App, iterations: i64) -> Result<()> {
    if iterations > app.max_iterations_per_key {
        return Err(Error::invalid(
            "/iterations",
            format!(
                "{iterations} is more than the {} iterations a recording key may have (--max-iterations-per-key)",
                app.max_iterations_per_key
            ),
        ));
    }
    Ok(())
}

/// Iterations of one key that are recorded or that queued or running jobs will record.
async fn recorded_or_queued(
    conn: &mut Connection,
    robot: &Robot,
    primitives: &[Primitive],
    key: &RecordingKey,
) -> Result<i64> {
    let id_of: HashMap<&Name, i64> = primitives.iter().map(|p| (&p.name, p.id)).collect();
    let ids = key.map(|name| id_of[name]);
    let recorded = storage::recordings::counts(conn, robot.id)
        .await?
        .into_iter()
        .find_map(|(stored, n)| (stored == ids).then_some(n))
        .unwrap_or(0);
    let pending = pending_iterations(conn, robot, primitives).await?;
    Ok(recorded + pending.get(&ids).copied().unwrap_or(0))
}

/// Iterations that queued or running jobs will still record, per key.
async fn pending_iterations(
    conn: &mut Connection,
    robot: &Robot,
    primitives: &[Primitive],
) -> Result<HashMap<RecordingKey<i64>, i64>> {
    let id_of: HashMap<&Name, i64> = primitives.iter().map(|p| (&p.name, p.id)).collect();
    let mut pending = HashMap::new();
    for job in storage::jobs::pending(conn, robot.id).await? {
        let ids: Option<Vec<i64>> = job
            .primitives
            .iter()
            .map(|n| id_of.get(n).copied())
            .collect();
        let (Some(kind), Some(ids)) = (job.kind.recording_kind(), ids) else {
            continue;
        };
        let key =
            RecordingKey::of(kind, &ids).expect("a job names as many primitives as its kind needs");
        *pending.entry(key).or_insert(0) += job.iterations - job.completed;
    }
    Ok(pending)
}

/// Queues one job per key of the plan, in the caller's transaction.
pub(super) async fn queue_fill(
    conn: &mut Connection,
    robot: &Robot,
    primitives: &[Primitive],
    iterations: i64,
    seed: u64,
    wanted: impl Fn(&RecordingKey<i64>) -> bool,
) -> Result<Vec<JobView>> {
    let recorded: HashMap<RecordingKey<i64>, i64> = storage::recordings::counts(conn, robot.id)
        .await?
        .into_iter()
        .collect();
    let pending = pending_iterations(conn, robot, primitives).await?;
    let name_of: HashMap<i64, &Name> = primitives.iter().map(|p| (p.id, &p.name)).collect();
    let mut jobs = Vec::new();
    for (n, (key, needed)) in plan_fill(primitives, &recorded, &pending, iterations, wanted)
        .into_iter()
        .enumerate()
    {
        let job = NewJob {
            kind: key.kind().into(),
            primitives: key
                .primitives()
                .into_iter()
                .map(|id| name_of[id].clone())
                .collect(),
            iterations: needed,
            seed: profeasm_sim::iteration_seed(seed as i64, n as i64) as i64,
        };
        jobs.push(storage::jobs::insert(conn, robot.id, &job).await?);
    }
    Ok(jobs
        .into_iter()
        .map(|job| JobView::new(job, &robot.name))
        .collect())
}

/// Queues simulations of the given missing keys (for a prediction asked to simulate what it
/// lacks): every primitive involved must be simulatable.
pub(super) async fn queue_missing(
    app: &App,
    robot: &Robot,
    missing: &BTreeSet<RecordingKey<i64>>,
    iterations: i64,
) -> Result<Vec<JobView>> {
    // `iterations` was checked with the prediction request.
    check_fill_target(app, iterations)?;
    let mut tx = storage::begin_write(&app.db).await?;
    let primitives = storage::primitives::all(&mut tx, robot.id).await?;
    let involved: BTreeSet<i64> = missing
        .iter()
        .flat_map(RecordingKey::primitives)
        .copied()
        .collect();
    let names: Vec<(String, &Name)> = primitives
        .iter()
        .filter(|p| involved.contains(&p.id))
        .map(|p| (String::new(), &p.name))
        .collect();
    check_simulatable(robot, &primitives, &names)?;
    let jobs = queue_fill(
        &mut tx,
        robot,
        &primitives,
        iterations,
        fresh_seed(),
        |key| missing.contains(key),
    )
    .await?;
    tx.commit().await?;
    app.workers.wake();
    Ok(jobs)
}

/// Queues a fill of every missing recording, or one job of the kind asked for.
#[tracing::instrument(skip(app, request))]
pub async fn simulate(app: &App, robot: &str, request: SimulationRequest) -> Result<QueuedJobs> {
    let seed = match request.seed {
        Some(seed) if seed < 0 => {
            return Err(Error::invalid("/seed", "must be a non-negative integer"));
        }
        Some(seed) => seed as u64,
        None => fresh_seed(),
    };
    let iterations = request.iterations.unwrap_or(match request.kind {
        Some(JobKind::Sequence) => 1,
        _ => DEFAULT_ITERATIONS,
    });
    check_iterations(iterations)?;
    let mut tx = storage::begin_write(&app.db).await?;
    let robot = find_robot(&mut tx, robot).await?;
    let primitives = storage::primitives::all(&mut tx, robot.id).await?;
    let mut detail = None;
    let jobs = match (&request.fill, request.kind) {
        (Some(Fill::Missing), None) => {
            check_no_target(&request)?;
            check_model(&robot)?;
            check_fill_target(app, iterations)?;
            let jobs = queue_fill(&mut tx, &robot, &primitives, iterations, seed, |_| true).await?;
            if jobs.is_empty() {
                detail = Some(nothing_to_fill(&robot, &primitives, iterations));
            }
            jobs
        }
        (None, Some(kind)) => {
            let names = job_primitives(&request, kind)?;
            check_simulatable(&robot, &primitives, &names)?;
            if let Some(recording) = kind.recording_kind() {
                let named: Vec<Name> = names.iter().map(|(_, n)| (*n).clone()).collect();
                let key = RecordingKey::of(recording, &named)
                    .expect("job_primitives gives as many primitives as the kind needs");
                let have = recorded_or_queued(&mut tx, &robot, &primitives, &key).await?;
                app.check_room(&key, have, iterations)?;
            }
            let job = NewJob {
                kind,
                primitives: names.iter().map(|(_, n)| (*n).clone()).collect(),
                iterations,
                seed: seed as i64,
            };
            vec![JobView::new(
                storage::jobs::insert(&mut tx, robot.id, &job).await?,
                &robot.name,
            )]
        }
        _ => {
            return Err(Error::invalid(
                "",
                "give either fill: \"missing\" or a kind",
            ));
        }
    };
    tx.commit().await?;
    app.workers.wake();
    Ok(QueuedJobs::new(&robot, jobs, detail))
}

/// Why a fill queued nothing: every key it could simulate has its iterations.
fn nothing_to_fill(robot: &Robot, primitives: &[Primitive], iterations: i64) -> String {
    let without: Vec<&str> = primitives
        .iter()
        .filter(|p| p.keyframes.is_none())
        .map(|p| p.name.as_str())
        .collect();
    let mut detail = if primitives.len() == without.len() {
        format!(
            "nothing to fill: robot {} has no primitive with keyframes to simulate",
            robot.name
        )
    } else {
        format!(
            "nothing to fill: every recording of robot {}'s primitives with keyframes has {iterations} iterations recorded or queued",
            robot.name
        )
    };
    if !without.is_empty() && without.len() < primitives.len() {
        detail.push_str(&format!(
            "; {} without keyframes cannot be simulated",
            without.join(", ")
        ));
    }
    detail
}

fn check_no_target(request: &SimulationRequest) -> Result<()> {
    let given: Vec<&str> = request
        .target_fields()
        .into_iter()
        .filter_map(|(field, set)| set.then_some(field))
        .collect();
    if given.is_empty() {
        Ok(())
    } else {
        Err(Error::invalid(
            format!("/{}", given[0]),
            "a fill chooses its own keys; name no primitives",
        ))
    }
}

/// The primitives a job of this kind executes, each with the pointer of the field naming it,
/// checking that exactly the fields of its kind are given.
fn job_primitives(request: &SimulationRequest, kind: JobKind) -> Result<Vec<(String, &Name)>> {
    let fields = request.target_fields();
    fn named<'a>(field: &str, name: &'a Option<Name>) -> Vec<(String, &'a Name)> {
        name.iter().map(|n| (format!("/{field}"), n)).collect()
    }
    let (needed, names): (&[&str], Vec<(String, &Name)>) = match kind {
        JobKind::Single | JobKind::StartSingle => {
            (&["primitive"], named("primitive", &request.primitive))
        }
        JobKind::Interpolation => (
            &["from", "to"],
            [named("from", &request.from), named("to", &request.to)].concat(),
        ),
        JobKind::Sequence => (
            &["sequence"],
            request
                .sequence
                .iter()
                .flatten()
                .enumerate()
                .map(|(i, n)| (format!("/sequence/{i}"), n))
                .collect(),
        ),
    };
    let mut errors = Vec::new();
    for (field, set) in fields {
        let wanted = needed.contains(&field);
        if wanted && !set {
            errors.push(FieldError {
                pointer: format!("/{field}"),
                detail: format!("a {kind} simulation needs {field}"),
            });
        } else if !wanted && set {
            errors.push(FieldError {
                pointer: format!("/{field}"),
                detail: format!("a {kind} simulation does not take {field}"),
            });
        }
    }
    if kind == JobKind::Interpolation && request.from.is_some() && request.from == request.to {
        errors.push(FieldError {
            pointer: "/to".into(),
            detail: "an interpolation is between two different primitives".into(),
        });
    }
    if let Some(sequence) = &request.sequence {
        check_sequence(sequence, "/sequence", &mut errors);
    }
    Error::check(errors)?;
    Ok(names)
}
