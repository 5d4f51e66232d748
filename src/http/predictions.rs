//! Batch prediction: resolves the sequences, loads and processes the recordings they need,
//! and runs the ProFeaSM core off the async executor.

use super::error::{ApiError, ApiResult, FieldError};
use super::extract::{JsonBody, Path, present};
use super::simulations::{self, QueuedJobs};
use super::{AppState, find_robot};
use crate::domain::{Name, RecordingKey};
use crate::prediction::{self, Axis, Iterations, needed_keys};
use crate::profeasm::{self, LabelOrder, Params, Trajectories};
use crate::storage::{self, primitives::Primitive};
use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeSet, HashMap};

pub const MAX_SEQUENCES: usize = 100_000;
pub const MAX_SEQUENCE_LENGTH: usize = 1_000;
/// Trajectories make answers large; this many sequences at most may ask for them.
pub const MAX_SEQUENCES_WITH_TRAJECTORIES: usize = 1_000;
/// The most stitched samples a batch may add up to (each sequence counted whole): about
/// five seconds of one core.
pub const MAX_BATCH_SAMPLES: u64 = 1_000_000_000;
/// The most samples a batch's trajectories may hold, both axes counted.
pub const MAX_TRAJECTORY_SAMPLES: u64 = 5_000_000;
pub const MAX_INERTIAL_MULTIPLIER: f64 = 1_000.0;

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, expecting = "an object of prediction parameters")]
pub struct ParamsInput {
    #[serde(default, deserialize_with = "present")]
    inertial_multiplier: Option<f64>,
    #[serde(default, deserialize_with = "present")]
    fallen_threshold: Option<f64>,
    #[serde(default, deserialize_with = "present")]
    acc_threshold: Option<f64>,
    #[serde(default, deserialize_with = "present")]
    step_multiplier_dec: Option<f64>,
    #[serde(default, deserialize_with = "present")]
    axis: Option<Axis>,
}

/// The parameters a prediction ran with, defaults filled in (paper, Section 4.1).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct EffectiveParams {
    #[serde(flatten)]
    pub(super) core: Params,
    pub(super) axis: Axis,
}

impl ParamsInput {
    pub(super) fn names_inertial_multiplier(&self) -> bool {
        self.inertial_multiplier.is_some()
    }

    pub(super) fn resolve(&self) -> ApiResult<EffectiveParams> {
        let d = Params::default();
        let core = Params {
            inertial_multiplier: self.inertial_multiplier.unwrap_or(d.inertial_multiplier),
            fallen_threshold: self.fallen_threshold.unwrap_or(d.fallen_threshold),
            acc_threshold: self.acc_threshold.unwrap_or(d.acc_threshold),
            step_multiplier_dec: self.step_multiplier_dec.unwrap_or(d.step_multiplier_dec),
        };
        let finite_at_least_0 = |x: f64| x >= 0.0 && x.is_finite();
        let checks = [
            (
                "inertial_multiplier",
                core.inertial_multiplier,
                (0.0..=MAX_INERTIAL_MULTIPLIER).contains(&core.inertial_multiplier),
                "between 0 and 1000",
            ),
            (
                "fallen_threshold",
                core.fallen_threshold,
                core.fallen_threshold > 0.0 && core.fallen_threshold.is_finite(),
                "a finite number above 0",
            ),
            (
                "acc_threshold",
                core.acc_threshold,
                finite_at_least_0(core.acc_threshold),
                "a finite number of at least 0",
            ),
            (
                "step_multiplier_dec",
                core.step_multiplier_dec,
                finite_at_least_0(core.step_multiplier_dec),
                "a finite number of at least 0",
            ),
        ];
        let errors: Vec<FieldError> = checks
            .into_iter()
            .filter(|(_, _, ok, _)| !ok)
            .map(|(field, value, _, rule)| FieldError {
                pointer: format!("/params/{field}"),
                detail: format!("{value} is not {rule}"),
            })
            .collect();
        if errors.is_empty() {
            Ok(EffectiveParams {
                core,
                axis: self.axis.unwrap_or_default(),
            })
        } else {
            Err(ApiError::Invalid(errors))
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "an object with labels and order")]
pub struct Generate {
    labels: Vec<String>,
    #[serde(default)]
    order: LabelOrder,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a prediction request object")]
pub struct PredictionRequest {
    #[serde(default, deserialize_with = "present")]
    sequences: Option<Vec<Vec<Name>>>,
    #[serde(default, deserialize_with = "present")]
    generate: Option<Generate>,
    #[serde(default)]
    params: ParamsInput,
    #[serde(default)]
    include_trajectories: bool,
    /// What to do when recordings are missing.
    #[serde(default)]
    missing: MissingPolicy,
    /// With `missing: simulate`, how many iterations each missing key is filled up to.
    #[serde(default, deserialize_with = "present")]
    iterations: Option<i64>,
}

#[derive(Debug, Default, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MissingPolicy {
    /// Refuse with 422, listing every missing recording.
    #[default]
    Fail,
    /// Queue simulations of the missing recordings and answer 202 with their jobs.
    Simulate,
}

#[derive(Debug, Serialize)]
pub struct PredictionResult {
    sequence: Vec<Name>,
    falls: bool,
    /// Largest |angle| of the predicted trajectory, its recorded single_{P1} part included.
    peak_abs_angle: f64,
    /// When the predicted part first passes the threshold, from the first sample of single_{P1}.
    first_fall_time_s: Option<f64>,
    /// Which axis fell first ("x" or "y"); null when the sequence stands.
    fall_axis: Option<Axis>,
    #[serde(skip_serializing_if = "Option::is_none")]
    predicted: Option<Vec<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    stitched: Option<Vec<f64>>,
    /// With axis "both", `predicted`/`stitched` hold angle Y and these angle X.
    #[serde(skip_serializing_if = "Option::is_none")]
    predicted_x: Option<Vec<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    stitched_x: Option<Vec<f64>>,
}

#[derive(Debug, Serialize)]
pub struct PredictionResponse {
    results: Vec<PredictionResult>,
    params: EffectiveParams,
}

/// The shape every sequence must have, wherever it is given: 1 to [`MAX_SEQUENCE_LENGTH`]
/// primitives, none following itself (the paper interpolates only between different ones).
pub(super) fn check_sequence(sequence: &[Name], pointer: &str, errors: &mut Vec<FieldError>) {
    if sequence.is_empty() || sequence.len() > MAX_SEQUENCE_LENGTH {
        errors.push(FieldError {
            pointer: pointer.into(),
            detail: format!("a sequence has 1 to {MAX_SEQUENCE_LENGTH} primitives"),
        });
    }
    for (j, pair) in sequence.windows(2).enumerate() {
        if pair[0] == pair[1] {
            errors.push(FieldError {
                pointer: format!("{pointer}/{}", j + 1),
                detail: format!(
                    "{} follows itself; ProFeaSM interpolates only between different primitives",
                    pair[1]
                ),
            });
        }
    }
}

pub(super) fn resolve_sequences(
    request_sequences: &[Vec<Name>],
    primitives: &[Primitive],
) -> ApiResult<Vec<Vec<usize>>> {
    let index_of: HashMap<&Name, usize> = primitives
        .iter()
        .enumerate()
        .map(|(i, p)| (&p.name, i))
        .collect();
    let mut errors = Vec::new();
    if request_sequences.is_empty() {
        errors.push(FieldError {
            pointer: "/sequences".into(),
            detail: "give at least one sequence".into(),
        });
    }
    if request_sequences.len() > MAX_SEQUENCES {
        errors.push(FieldError {
            pointer: "/sequences".into(),
            detail: format!("at most {MAX_SEQUENCES} sequences a batch"),
        });
    }
    let mut resolved = Vec::with_capacity(request_sequences.len());
    for (i, sequence) in request_sequences.iter().enumerate() {
        let pointer = format!("/sequences/{i}");
        check_sequence(sequence, &pointer, &mut errors);
        let mut indices = Vec::with_capacity(sequence.len());
        for (j, name) in sequence.iter().enumerate() {
            match index_of.get(name) {
                Some(&index) => indices.push(index),
                None => errors.push(FieldError {
                    pointer: format!("{pointer}/{j}"),
                    detail: format!("no primitive named {name}"),
                }),
            }
        }
        resolved.push(indices);
    }
    if errors.is_empty() {
        Ok(resolved)
    } else {
        Err(ApiError::Invalid(errors))
    }
}

fn generate(generate: &Generate, labels_of: &[Vec<String>]) -> ApiResult<Vec<Vec<usize>>> {
    let mut errors = Vec::new();
    if generate.labels.is_empty() {
        errors.push(FieldError {
            pointer: "/generate/labels".into(),
            detail: "give at least one label".into(),
        });
    }
    for (i, label) in generate.labels.iter().enumerate() {
        if generate.labels[..i].contains(label) {
            errors.push(FieldError {
                pointer: format!("/generate/labels/{i}"),
                detail: format!("label {label:?} is given twice"),
            });
        } else if !labels_of.iter().any(|labels| labels.contains(label)) {
            errors.push(FieldError {
                pointer: format!("/generate/labels/{i}"),
                detail: format!("no primitive is labelled {label:?}"),
            });
        }
    }
    if !errors.is_empty() {
        return Err(ApiError::Invalid(errors));
    }
    let sequences =
        profeasm::generate_sequences(&generate.labels, labels_of, generate.order, MAX_SEQUENCES)
            .map_err(|e| ApiError::invalid("/generate", e.to_string()))?;
    if sequences.is_empty() {
        return Err(ApiError::invalid(
            "/generate",
            "no sequence satisfies the labels without two primitives sharing a label side by side",
        ));
    }
    Ok(sequences)
}

pub async fn predict(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<PredictionRequest>,
) -> ApiResult<Response> {
    let params = request.params.resolve()?;
    match (request.missing, request.iterations) {
        (MissingPolicy::Fail, Some(_)) => {
            return Err(ApiError::invalid(
                "/iterations",
                "iterations only applies with missing: simulate",
            ));
        }
        (_, Some(iterations)) => {
            simulations::check_iterations(iterations)?;
        }
        _ => {}
    }
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    let sequences = match (&request.sequences, &request.generate) {
        (Some(sequences), None) => resolve_sequences(sequences, &primitives)?,
        (None, Some(spec)) => {
            let labels_of: Vec<Vec<String>> = primitives.iter().map(|p| p.labels.clone()).collect();
            generate(spec, &labels_of)?
        }
        _ => {
            return Err(ApiError::invalid(
                "/sequences",
                "give either sequences or generate",
            ));
        }
    };
    if request.include_trajectories && sequences.len() > MAX_SEQUENCES_WITH_TRAJECTORIES {
        return Err(ApiError::invalid(
            "/include_trajectories",
            format!(
                "trajectories are returned for at most {MAX_SEQUENCES_WITH_TRAJECTORIES} sequences a batch"
            ),
        ));
    }

    let (iterations, missing) =
        load_iterations(&mut conn, robot.id, &primitives, &sequences).await?;
    drop(conn);
    if !missing.is_empty() {
        return match request.missing {
            MissingPolicy::Fail => Err(missing_recordings(&missing, &primitives)),
            MissingPolicy::Simulate => {
                let missing: BTreeSet<RecordingKey<i64>> = missing
                    .iter()
                    .map(|key| key.map(|&i| primitives[i].id))
                    .collect();
                let iterations = request
                    .iterations
                    .unwrap_or(simulations::DEFAULT_ITERATIONS);
                let jobs = simulations::queue_missing(&state, &robot, &missing, iterations).await?;
                Ok((StatusCode::ACCEPTED, Json(QueuedJobs { jobs })).into_response())
            }
        };
    }

    check_batch_size(
        &iterations,
        &sequences,
        &params,
        request.include_trajectories,
    )?;

    let with_trajectories = request.include_trajectories;
    let (sequences, predictions) = state
        .run_cpu(move || {
            let predictions = prediction::predict(
                &iterations,
                &sequences,
                &params.core,
                params.axis,
                with_trajectories,
            );
            (sequences, predictions)
        })
        .await?;
    state.metrics.count_predictions(sequences.len());
    let results = sequences
        .iter()
        .zip(predictions)
        .map(|(sequence, p)| {
            let (predicted, stitched) = p.trajectories.map(json_safe_trajectories).unzip();
            let (predicted_x, stitched_x) = p.trajectories_x.map(json_safe_trajectories).unzip();
            PredictionResult {
                sequence: sequence
                    .iter()
                    .map(|&i| primitives[i].name.clone())
                    .collect(),
                falls: p.first_fall.is_some(),
                peak_abs_angle: json_safe(p.peak_abs_angle),
                first_fall_time_s: p
                    .first_fall
                    .map(|(index, _)| index as f64 / robot.sample_rate_hz),
                fall_axis: p.first_fall.map(|(_, axis)| axis),
                predicted,
                stitched,
                predicted_x,
                stitched_x,
            }
        })
        .collect();
    Ok(Json(PredictionResponse { results, params }).into_response())
}

/// The problem of a batch that lacks recordings, naming every missing key.
pub(super) fn missing_recordings(
    missing: &[RecordingKey<usize>],
    primitives: &[Primitive],
) -> ApiError {
    ApiError::MissingRecordings(
        missing
            .iter()
            .map(|key| key.map(|&i| primitives[i].name.clone()))
            .collect(),
    )
}

/// Every iteration of every recording the sequences need (primitives by index into
/// `primitives`), and the needed keys that have none.
/// [`load_iterations`] for callers that cannot use a batch with missing recordings: 422
/// listing all of them.
pub(super) async fn load_complete(
    conn: &mut sqlx::SqliteConnection,
    robot_id: i64,
    primitives: &[Primitive],
    sequences: &[Vec<usize>],
) -> ApiResult<Iterations> {
    let (iterations, missing) = load_iterations(conn, robot_id, primitives, sequences).await?;
    if missing.is_empty() {
        Ok(iterations)
    } else {
        Err(missing_recordings(&missing, primitives))
    }
}

pub(super) async fn load_iterations(
    conn: &mut sqlx::SqliteConnection,
    robot_id: i64,
    primitives: &[Primitive],
    sequences: &[Vec<usize>],
) -> ApiResult<(Iterations, Vec<RecordingKey<usize>>)> {
    let needed: BTreeSet<RecordingKey<usize>> =
        sequences.iter().flat_map(|s| needed_keys(s)).collect();
    let index_of_id: HashMap<i64, usize> = primitives
        .iter()
        .enumerate()
        .map(|(i, p)| (p.id, i))
        .collect();
    let needed_ids: Vec<RecordingKey<i64>> = needed
        .iter()
        .map(|key| key.map(|&i| primitives[i].id))
        .collect();
    let mut iterations = Iterations::default();
    for trace in storage::recordings::traces(conn, robot_id, &needed_ids).await? {
        iterations.push(
            trace.key.map(|id| index_of_id[id]),
            trace.angle_x,
            trace.angle_y,
        );
    }
    let missing = needed
        .into_iter()
        .filter(|key| !iterations.contains(key))
        .collect();
    Ok((iterations, missing))
}

/// Refuses batches whose work or answer would be unreasonably large, before doing any of it.
fn check_batch_size(
    iterations: &Iterations,
    sequences: &[Vec<usize>],
    params: &EffectiveParams,
    with_trajectories: bool,
) -> ApiResult<()> {
    let axes = if params.axis == Axis::Both { 2 } else { 1 };
    let samples: u64 = sequences
        .iter()
        .map(|s| iterations.stitched_length_bound(s))
        .sum::<u64>()
        * axes;
    if samples > MAX_BATCH_SAMPLES {
        return Err(ApiError::invalid(
            "/sequences",
            format!(
                "the batch would predict {samples} samples, more than the {MAX_BATCH_SAMPLES} a request may; split it"
            ),
        ));
    }
    // predicted and stitched, per axis
    if with_trajectories && samples * 2 > MAX_TRAJECTORY_SAMPLES {
        return Err(ApiError::invalid(
            "/include_trajectories",
            format!(
                "the trajectories would hold {} samples, more than the {MAX_TRAJECTORY_SAMPLES} an answer may; ask for fewer sequences",
                samples * 2
            ),
        ));
    }
    Ok(())
}

/// JSON has no infinity: an overflowed prediction (it falls) saturates at the largest double.
fn json_safe(angle: f64) -> f64 {
    angle.clamp(f64::MIN, f64::MAX)
}

fn json_safe_trajectories(t: Trajectories) -> (Vec<f64>, Vec<f64>) {
    (t.predicted.into_iter().map(json_safe).collect(), t.stitched)
}
