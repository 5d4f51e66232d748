//! Predicting a batch (Algorithm 1): resolve or generate the sequences, load the recordings
//! they need, and run the ProFeaSM core off the async executor; or, when recordings are
//! missing and the caller asks for it, queue their simulation instead.

use super::error::{Error, FieldError, Result};
use super::library;
use super::sequences::{
    MAX_SEQUENCES, check_labels, missing_recordings, no_candidates, resolve_sequences,
};
use super::simulations::{self, QueuedJobs};
use super::{App, find_robot, present};
use crate::storage;
use profeasm_core::algorithms::{self, LabelOrder, Params, Trajectories};
use profeasm_core::batch::{Processed, keys_needed_by};
use profeasm_core::domain::{Axis, Name, RecordingKey};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;

/// Trajectories make answers large; this many sequences at most may ask for them.
pub const MAX_SEQUENCES_WITH_TRAJECTORIES: usize = 1_000;
/// The most stitched samples a batch may add up to (each sequence counted whole): about
/// five seconds of one core.
pub const MAX_BATCH_SAMPLES: u64 = 1_000_000_000;
/// The most samples a batch's trajectories may hold, both axes counted.
pub const MAX_TRAJECTORY_SAMPLES: u64 = 5_000_000;
/// Batches of at least this many sequences take two CPU slots and run on two threads.
pub const PARALLEL_BATCH: usize = 1_000;
/// The most threads one batch runs on.
pub const MAX_BATCH_THREADS: u32 = 2;
/// The largest inertialMultiplier a prediction, an evaluation or a figure may use.
pub const MAX_INERTIAL_MULTIPLIER: f64 = 1_000.0;

/// Prediction parameters as given; unset ones take the paper's values.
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
    /// The paper's four parameters.
    #[serde(flatten)]
    pub core: Params,
    /// The body angle, or both, that decides a fall.
    pub axis: Axis,
}

impl ParamsInput {
    /// The paper's parameters, with this inertialMultiplier when one is given.
    pub fn with_inertial_multiplier(inertial_multiplier: Option<f64>) -> Self {
        ParamsInput {
            inertial_multiplier,
            ..ParamsInput::default()
        }
    }

    /// Whether the caller set inertialMultiplier (an evaluation sweeps it instead).
    pub(super) fn names_inertial_multiplier(&self) -> bool {
        self.inertial_multiplier.is_some()
    }

    /// The parameters with defaults filled in, each checked against its range.
    pub(super) fn resolve(&self) -> Result<EffectiveParams> {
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
        Error::check(errors)?;
        Ok(EffectiveParams {
            core,
            axis: self.axis.unwrap_or_default(),
        })
    }
}

/// Sequences to generate from labels instead of listing them.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "an object with labels and order")]
pub struct Generate {
    labels: Vec<String>,
    #[serde(default)]
    order: LabelOrder,
}

/// A batch to predict: listed or generated sequences, parameters, and what to do about
/// missing recordings.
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

impl PredictionRequest {
    /// Predicts the listed sequences with these parameters, refusing when recordings are
    /// missing.
    pub fn listed(sequences: Vec<Vec<Name>>, params: ParamsInput) -> Self {
        PredictionRequest {
            sequences: Some(sequences),
            generate: None,
            params,
            include_trajectories: false,
            missing: MissingPolicy::Fail,
            iterations: None,
        }
    }
}

/// What a batch with missing recordings does.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MissingPolicy {
    /// Refuse, listing every missing recording.
    #[default]
    Fail,
    /// Queue simulations of the missing recordings and answer with their jobs.
    Simulate,
}

/// The prediction of one sequence.
#[derive(Debug, Serialize)]
pub struct PredictionResult {
    /// The sequence predicted.
    pub sequence: Vec<Name>,
    /// Whether it is predicted to fall.
    pub falls: bool,
    /// Largest |angle| of the predicted trajectory, its recorded single_{P1} part included.
    pub peak_abs_angle: f64,
    /// When the predicted part first passes the threshold, from the first sample of single_{P1}.
    pub first_fall_time_s: Option<f64>,
    /// Which axis fell first ("x" or "y"); null when the sequence stands.
    pub fall_axis: Option<Axis>,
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

/// A predicted batch, in the order it was asked.
#[derive(Debug, Serialize)]
pub struct PredictionResponse {
    /// One result per sequence.
    pub results: Vec<PredictionResult>,
    /// The parameters it ran with.
    pub params: EffectiveParams,
}

/// What a prediction request came to.
#[derive(Debug)]
pub enum Prediction {
    /// Every recording was there: the batch's predictions.
    Predicted(PredictionResponse),
    /// Recordings were missing and `missing: simulate` queued their simulations.
    Queued(QueuedJobs),
}

/// Sequences generated from labels over the robot's library.
fn generate(generate: &Generate, labels_of: &[Vec<String>]) -> Result<Vec<Vec<usize>>> {
    check_labels(&generate.labels, labels_of, "/generate/labels")?;
    let sequences =
        algorithms::generate_sequences(&generate.labels, labels_of, generate.order, MAX_SEQUENCES)
            .map_err(|e| Error::invalid("/generate", e.to_string()))?;
    if sequences.is_empty() {
        return Err(no_candidates("/generate"));
    }
    Ok(sequences)
}

/// Predicts a batch for a robot, or queues the simulations of what it lacks.
#[tracing::instrument(skip(app, request))]
pub async fn predict(app: &App, robot: &str, request: PredictionRequest) -> Result<Prediction> {
    let params = request.params.resolve()?;
    match (request.missing, request.iterations) {
        (MissingPolicy::Fail, Some(_)) => {
            return Err(Error::invalid(
                "/iterations",
                "iterations only applies with missing: simulate",
            ));
        }
        (_, Some(iterations)) => {
            simulations::check_iterations(iterations)?;
        }
        _ => {}
    }
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    let sequences = match (&request.sequences, &request.generate) {
        (Some(sequences), None) => resolve_sequences(sequences, &primitives)?,
        (None, Some(spec)) => {
            let labels_of: Vec<Vec<String>> = primitives.iter().map(|p| p.labels.clone()).collect();
            generate(spec, &labels_of)?
        }
        _ => {
            return Err(Error::invalid(
                "/sequences",
                "give either sequences or generate",
            ));
        }
    };
    if request.include_trajectories && sequences.len() > MAX_SEQUENCES_WITH_TRAJECTORIES {
        return Err(Error::invalid(
            "/include_trajectories",
            format!(
                "trajectories are returned for at most {MAX_SEQUENCES_WITH_TRAJECTORIES} sequences a batch"
            ),
        ));
    }

    // The slot before the recordings, so waiting requests hold no samples; and no
    // connection while they wait.
    drop(conn);
    let threads = if sequences.len() >= PARALLEL_BATCH {
        MAX_BATCH_THREADS
    } else {
        1
    };
    let slot = app.cpu_slots(threads).await?;
    let mut conn = app.db.acquire().await?;
    let needed = keys_needed_by(&sequences, primitives.len());
    let loaded = library::load(app, &mut conn, &robot, &primitives, needed, params.axis).await?;
    drop(conn);
    if !loaded.missing().is_empty() {
        return match request.missing {
            MissingPolicy::Fail => Err(missing_recordings(loaded.missing(), &primitives)),
            MissingPolicy::Simulate => {
                let missing: BTreeSet<RecordingKey<i64>> = loaded
                    .missing()
                    .iter()
                    .map(|key| key.map(|&i| primitives[i].id))
                    .collect();
                let iterations = request
                    .iterations
                    .unwrap_or(simulations::DEFAULT_ITERATIONS);
                let jobs = simulations::queue_missing(app, &robot, &missing, iterations).await?;
                Ok(Prediction::Queued(QueuedJobs::new(&robot, jobs, None)))
            }
        };
    }

    let with_trajectories = request.include_trajectories;
    let threads = slot.threads();
    let mut tables = (!with_trajectories).then(|| loaded.tables(params.core));
    let (sequences, predictions) = slot
        .run(move || {
            let library = loaded.process();
            let predicted =
                check_batch_size(&library.processed, &sequences, &params, with_trajectories).map(
                    |()| match tables.as_mut() {
                        Some(tables) => library
                            .processed
                            .predict_outcomes(&sequences, tables, threads),
                        None => library
                            .processed
                            .predict(&sequences, &params.core, true, threads),
                    },
                );
            if let Some(tables) = tables {
                library.keep_tables(tables);
            }
            predicted.map(|predictions| (sequences, predictions))
        })
        .await??;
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
    Ok(Prediction::Predicted(PredictionResponse {
        results,
        params,
    }))
}

/// Refuses batches whose work or answer would be unreasonably large, before predicting.
fn check_batch_size(
    processed: &Processed,
    sequences: &[Vec<usize>],
    params: &EffectiveParams,
    with_trajectories: bool,
) -> Result<()> {
    let axes = if params.axis == Axis::Both { 2 } else { 1 };
    let samples: u64 = sequences
        .iter()
        .map(|s| processed.stitched_length(s))
        .sum::<u64>()
        * axes;
    if samples > MAX_BATCH_SAMPLES {
        return Err(Error::invalid(
            "/sequences",
            format!(
                "the batch would predict {samples} samples, more than the {MAX_BATCH_SAMPLES} a request may; split it"
            ),
        ));
    }
    // predicted and stitched, per axis
    if with_trajectories && samples * 2 > MAX_TRAJECTORY_SAMPLES {
        return Err(Error::invalid(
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
