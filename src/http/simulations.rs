//! Simulation requests: queue jobs that fill missing recordings or run whole sequences.

use super::error::{ApiError, ApiResult, FieldError};
use super::extract::{JsonBody, Path, present};
use super::jobs::JobView;
use super::{AppState, find_robot};
use crate::domain::{JobKind, Name, RecordingKey};
use crate::sim;
use crate::storage::jobs::NewJob;
use crate::storage::primitives::Primitive;
use crate::storage::robots::Robot;
use crate::storage::{self};
use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use serde::{Deserialize, Serialize};
use sqlx::SqliteConnection;
use std::collections::{BTreeSet, HashMap};

pub const MAX_ITERATIONS: i64 = 100;
/// The paper's m for simulation (Section 4.1).
pub const DEFAULT_ITERATIONS: i64 = 10;

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Fill {
    Missing,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a simulation request object")]
pub struct SimulationRequest {
    #[serde(default, deserialize_with = "present")]
    fill: Option<Fill>,
    #[serde(default, deserialize_with = "present")]
    kind: Option<JobKind>,
    #[serde(default, deserialize_with = "present")]
    primitive: Option<Name>,
    #[serde(default, deserialize_with = "present")]
    from: Option<Name>,
    #[serde(default, deserialize_with = "present")]
    to: Option<Name>,
    #[serde(default, deserialize_with = "present")]
    sequence: Option<Vec<Name>>,
    #[serde(default, deserialize_with = "present")]
    iterations: Option<i64>,
    /// Seeds the per-iteration perturbations; the same seed gives the same recordings.
    #[serde(default, deserialize_with = "present")]
    seed: Option<i64>,
}

#[derive(Debug, Serialize)]
pub struct QueuedJobs {
    pub jobs: Vec<JobView>,
}

/// Checks an iterations count of a request.
pub(super) fn check_iterations(iterations: i64) -> ApiResult<i64> {
    if (1..=MAX_ITERATIONS).contains(&iterations) {
        Ok(iterations)
    } else {
        Err(ApiError::invalid(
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
    crate::worker::iteration_seed(nanos as i64, 0)
}

/// The robot's model must be one the simulator knows.
fn check_model(robot: &Robot) -> ApiResult<()> {
    if sim::supports(robot.model) {
        Ok(())
    } else {
        Err(ApiError::invalid(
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
) -> ApiResult<()> {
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
    if errors.is_empty() {
        Ok(())
    } else {
        Err(ApiError::Invalid(errors))
    }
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

/// Iterations that queued or running jobs will still record, per key.
async fn pending_iterations(
    conn: &mut SqliteConnection,
    robot: &Robot,
    primitives: &[Primitive],
) -> ApiResult<HashMap<RecordingKey<i64>, i64>> {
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
    conn: &mut SqliteConnection,
    robot: &Robot,
    primitives: &[Primitive],
    iterations: i64,
    seed: u64,
    wanted: impl Fn(&RecordingKey<i64>) -> bool,
) -> ApiResult<Vec<JobView>> {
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
            seed: crate::worker::iteration_seed(seed as i64, n as i64) as i64,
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
    state: &AppState,
    robot: &Robot,
    missing: &BTreeSet<RecordingKey<i64>>,
    iterations: i64,
) -> ApiResult<Vec<JobView>> {
    // `iterations` was checked with the prediction request.
    let mut tx = storage::begin_write(&state.db).await?;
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
    state.workers.wake();
    Ok(jobs)
}

pub async fn create(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<SimulationRequest>,
) -> ApiResult<(StatusCode, Json<QueuedJobs>)> {
    let seed = match request.seed {
        Some(seed) if seed < 0 => {
            return Err(ApiError::invalid("/seed", "must be a non-negative integer"));
        }
        Some(seed) => seed as u64,
        None => fresh_seed(),
    };
    let iterations = request.iterations.unwrap_or(match request.kind {
        Some(JobKind::Sequence) => 1,
        _ => DEFAULT_ITERATIONS,
    });
    check_iterations(iterations)?;
    let mut tx = storage::begin_write(&state.db).await?;
    let robot = find_robot(&mut tx, &robot).await?;
    let primitives = storage::primitives::all(&mut tx, robot.id).await?;
    let jobs = match (&request.fill, request.kind) {
        (Some(Fill::Missing), None) => {
            check_no_target(&request)?;
            check_model(&robot)?;
            queue_fill(&mut tx, &robot, &primitives, iterations, seed, |_| true).await?
        }
        (None, Some(kind)) => {
            let names = job_primitives(&request, kind)?;
            check_simulatable(&robot, &primitives, &names)?;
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
            return Err(ApiError::invalid(
                "",
                "give either fill: \"missing\" or a kind",
            ));
        }
    };
    tx.commit().await?;
    state.workers.wake();
    Ok((StatusCode::ACCEPTED, Json(QueuedJobs { jobs })))
}

fn check_no_target(request: &SimulationRequest) -> ApiResult<()> {
    let given: Vec<&str> = [
        ("primitive", request.primitive.is_some()),
        ("from", request.from.is_some()),
        ("to", request.to.is_some()),
        ("sequence", request.sequence.is_some()),
    ]
    .into_iter()
    .filter_map(|(field, set)| set.then_some(field))
    .collect();
    if given.is_empty() {
        Ok(())
    } else {
        Err(ApiError::invalid(
            format!("/{}", given[0]),
            "a fill chooses its own keys; name no primitives",
        ))
    }
}

/// The primitives a job of this kind executes, each with the pointer of the field naming it,
/// checking that exactly the fields of its kind are given.
fn job_primitives(request: &SimulationRequest, kind: JobKind) -> ApiResult<Vec<(String, &Name)>> {
    let fields = [
        ("primitive", request.primitive.is_some()),
        ("from", request.from.is_some()),
        ("to", request.to.is_some()),
        ("sequence", request.sequence.is_some()),
    ];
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
        super::predictions::check_sequence(sequence, "/sequence", &mut errors);
    }
    if errors.is_empty() {
        Ok(names)
    } else {
        Err(ApiError::Invalid(errors))
    }
}
