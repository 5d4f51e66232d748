//! Predicting a batch (Algorithm 1): resolve or generate the sequences, load the recordings
//! they need, and run the ProFeaSM core off the async executor; or, when recordings are
//! missing and the caller asks for it, queue their simulation instead.

use super::calibration::{Tried, assess, first_unsafe_segment};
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
use profeasm_core::risk::Assessment;
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::sync::Arc;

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
#[derive(Debug, Default, Clone, Deserialize)]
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
    /// The keys each result has; every key when absent.
    #[serde(default, deserialize_with = "present")]
    fields: Option<Vec<String>>,
}

impl PredictionRequest {
    /// A name in `fields` that no result has, as a sentence listing the valid ones: a
    /// malformed request (the handler's 400).
    pub fn unknown_field(&self) -> Option<String> {
        let unknown = self
            .fields
            .iter()
            .flatten()
            .find(|name| ResultField::named(name).is_none())?;
        let valid: Vec<&str> = ResultField::ALL.iter().map(|&(_, name)| name).collect();
        Some(format!(
            "fields: no result has a key {unknown:?}; the keys are {}",
            valid.join(", ")
        ))
    }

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
            fields: None,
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

/// A key of a prediction result, as `fields` names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ResultField {
    /// [`PredictionResult::sequence`]
    Sequence,
    /// [`PredictionResult::falls`]
    Falls,
    /// [`PredictionResult::peak_abs_angle`]
    PeakAbsAngle,
    /// [`PredictionResult::first_fall_time_s`]
    FirstFallTimeS,
    /// [`PredictionResult::fall_axis`]
    FallAxis,
    /// [`Risk::p_fall`]
    PFall,
    /// [`Risk::calibrated`]
    Calibrated,
    /// [`Risk::fall_time_interval_s`]
    FallTimeIntervalS,
    /// [`PredictionResult::margin_rad`]
    MarginRad,
    /// [`PredictionResult::first_unsafe_segment`]
    FirstUnsafeSegment,
    /// [`Risk::unsure`]
    Unsure,
    /// The trajectories, with `include_trajectories`.
    Predicted,
    /// The stitched trajectory, with `include_trajectories`.
    Stitched,
    /// Angle X's predicted trajectory, with `include_trajectories` and axis "both".
    PredictedX,
    /// Angle X's stitched trajectory, with `include_trajectories` and axis "both".
    StitchedX,
}

impl ResultField {
    /// Every key with its name, in the order a result lists them.
    const ALL: [(ResultField, &'static str); 15] = [
        (ResultField::Sequence, "sequence"),
        (ResultField::Falls, "falls"),
        (ResultField::PeakAbsAngle, "peak_abs_angle"),
        (ResultField::FirstFallTimeS, "first_fall_time_s"),
        (ResultField::FallAxis, "fall_axis"),
        (ResultField::PFall, "p_fall"),
        (ResultField::Calibrated, "calibrated"),
        (ResultField::FallTimeIntervalS, "fall_time_interval_s"),
        (ResultField::MarginRad, "margin_rad"),
        (ResultField::FirstUnsafeSegment, "first_unsafe_segment"),
        (ResultField::Unsure, "unsure"),
        (ResultField::Predicted, "predicted"),
        (ResultField::Stitched, "stitched"),
        (ResultField::PredictedX, "predicted_x"),
        (ResultField::StitchedX, "stitched_x"),
    ];

    fn named(name: &str) -> Option<Self> {
        Self::ALL
            .iter()
            .find(|(_, n)| *n == name)
            .map(|&(field, _)| field)
    }

    fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(f, _)| *f == self)
            .map(|&(_, name)| name)
            .expect("every key is named")
    }

    fn is_trajectory(self) -> bool {
        matches!(
            self,
            ResultField::Predicted
                | ResultField::Stitched
                | ResultField::PredictedX
                | ResultField::StitchedX
        )
    }

    /// Whether it needs the ensemble's lanes beyond lane 0.
    fn needs_ensemble(self) -> bool {
        matches!(
            self,
            ResultField::PFall
                | ResultField::Calibrated
                | ResultField::FallTimeIntervalS
                | ResultField::Unsure
        )
    }
}

/// The segment in which a prediction first passes the threshold.
#[derive(Debug, Clone, Serialize)]
pub struct UnsafeSegment {
    /// Its position among the stitched trajectory's parts: 0 is single P1, then per later
    /// primitive its interpolation (odd) and its start_single part (even).
    pub index: usize,
    /// The primitive, or `from-to` for an interpolation.
    pub name: String,
}

/// What the ensemble adds to a result (docs/calibration.md).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Risk {
    /// The probability that the sequence falls.
    pub p_fall: f64,
    /// Whether `p_fall` was calibrated on the robot's trials.
    pub calibrated: bool,
    /// `[earliest, latest]` seconds from the start at which the lanes that fall first pass
    /// the threshold; null when none does.
    pub fall_time_interval_s: Option<[f64; 2]>,
    /// Whether the answer should not be trusted as a bit.
    pub unsure: bool,
}

/// The prediction of one sequence; serialized with the keys `fields` asked for.
#[derive(Debug)]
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
    /// The threshold minus `peak_abs_angle`: positive is room to spare.
    pub margin_rad: f64,
    /// Where the prediction first passes the threshold; null exactly when it stands.
    pub first_unsafe_segment: Option<UnsafeSegment>,
    /// The ensemble's answer, when a field asked needs it.
    pub risk: Option<Risk>,
    predicted: Option<Vec<f64>>,
    stitched: Option<Vec<f64>>,
    /// With axis "both", `predicted`/`stitched` hold angle Y and these angle X.
    predicted_x: Option<Vec<f64>>,
    stitched_x: Option<Vec<f64>>,
    fields: Arc<[ResultField]>,
}

impl Serialize for PredictionResult {
    fn serialize<S: serde::Serializer>(
        &self,
        serializer: S,
    ) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(None)?;
        let risk = self.risk.as_ref();
        for &field in self.fields.iter() {
            let name = field.name();
            match field {
                ResultField::Sequence => map.serialize_entry(name, &self.sequence)?,
                ResultField::Falls => map.serialize_entry(name, &self.falls)?,
                ResultField::PeakAbsAngle => map.serialize_entry(name, &self.peak_abs_angle)?,
                ResultField::FirstFallTimeS => {
                    map.serialize_entry(name, &self.first_fall_time_s)?
                }
                ResultField::FallAxis => map.serialize_entry(name, &self.fall_axis)?,
                ResultField::PFall => map.serialize_entry(name, &risk.map(|r| r.p_fall))?,
                ResultField::Calibrated => {
                    map.serialize_entry(name, &risk.map(|r| r.calibrated))?
                }
                ResultField::FallTimeIntervalS => {
                    map.serialize_entry(name, &risk.and_then(|r| r.fall_time_interval_s))?;
                }
                ResultField::MarginRad => map.serialize_entry(name, &self.margin_rad)?,
                ResultField::FirstUnsafeSegment => {
                    map.serialize_entry(name, &self.first_unsafe_segment)?;
                }
                ResultField::Unsure => map.serialize_entry(name, &risk.map(|r| r.unsure))?,
                ResultField::Predicted => map.serialize_entry(name, &self.predicted)?,
                ResultField::Stitched => map.serialize_entry(name, &self.stitched)?,
                ResultField::PredictedX => map.serialize_entry(name, &self.predicted_x)?,
                ResultField::StitchedX => map.serialize_entry(name, &self.stitched_x)?,
            }
        }
        map.end()
    }
}

/// The keys each result shows: those asked for (checked), or every key the request produces.
fn shown_fields(
    asked: Option<&[String]>,
    with_trajectories: bool,
    axis: Axis,
) -> Result<Arc<[ResultField]>> {
    let produced = |field: ResultField| match field {
        ResultField::PredictedX | ResultField::StitchedX => with_trajectories && axis == Axis::Both,
        field if field.is_trajectory() => with_trajectories,
        _ => true,
    };
    let Some(asked) = asked else {
        return Ok(ResultField::ALL
            .into_iter()
            .map(|(field, _)| field)
            .filter(|&f| produced(f))
            .collect());
    };
    let mut errors = Vec::new();
    let mut shown: Vec<ResultField> = Vec::new();
    for (i, name) in asked.iter().enumerate() {
        // The handler refused unknown names already (`PredictionRequest::unknown_field`).
        let Some(field) = ResultField::named(name) else {
            continue;
        };
        if !produced(field) {
            errors.push(FieldError {
                pointer: format!("/fields/{i}"),
                detail: "a trajectory is returned only with include_trajectories (angle X's with axis both)".into(),
            });
        } else if !shown.contains(&field) {
            shown.push(field);
        }
    }
    if shown.is_empty() && errors.is_empty() {
        errors.push(FieldError {
            pointer: "/fields".into(),
            detail: "name at least one field".into(),
        });
    }
    Error::check(errors)?;
    Ok(shown.into())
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

    let fields = shown_fields(
        request.fields.as_deref(),
        request.include_trajectories,
        params.axis,
    )?;
    let with_ensemble = fields.iter().any(|f| f.needs_ensemble());
    let tried = if with_ensemble {
        Tried::load(&mut conn, robot.id, &primitives).await?
    } else {
        Tried::default()
    };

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
    let mut keys = needed.clone();
    keys.extend(tried.keys(primitives.len()));
    let loaded = library::load(app, &mut conn, &robot, &primitives, keys, params.axis).await?;
    drop(conn);
    // The tried sequences calibrate with what is recorded; the batch needs all its keys.
    let tried = tried.recorded(loaded.missing());
    let missing: Vec<RecordingKey<usize>> = loaded
        .missing()
        .iter()
        .filter(|key| needed.contains(key))
        .copied()
        .collect();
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
                let jobs = simulations::queue_missing(app, &robot, &missing, iterations).await?;
                Ok(Prediction::Queued(QueuedJobs::new(&robot, jobs, None)))
            }
        };
    }

    let with_trajectories = request.include_trajectories;
    let threads = slot.threads();
    let names: Vec<String> = primitives.iter().map(|p| p.name.to_string()).collect();
    let (sequences, predictions, assessments, segments) = slot
        .run(move || {
            let library = loaded.process();
            let ensemble = library.ensemble(with_ensemble);
            let lanes = ensemble.lanes.len() as u64;
            check_batch_size(
                &library.processed,
                &sequences,
                &params,
                with_trajectories,
                lanes,
            )?;
            let mut tables = library.tables(params.core, ensemble.lanes.len());
            let name = |i: usize| names[i].clone();
            let calibration = tried.calibration(&ensemble, &params.core, &mut tables, &name);
            let predictions = ensemble.predict(
                &sequences,
                &params.core,
                with_trajectories,
                &mut tables,
                threads,
            );
            library.keep_tables(tables);
            let segments: Vec<Option<(usize, String)>> = sequences
                .iter()
                .zip(&predictions)
                .map(|(sequence, prediction)| {
                    first_unsafe_segment(&library.processed, sequence, prediction, &name)
                })
                .collect();
            let assessments: Vec<Assessment> = sequences
                .iter()
                .zip(&predictions)
                .zip(&segments)
                .map(|((sequence, prediction), segment)| {
                    assess(
                        sequence,
                        prediction,
                        segment.clone(),
                        &params.core,
                        calibration.as_ref(),
                    )
                })
                .collect();
            Ok::<_, Error>((sequences, predictions, assessments, segments))
        })
        .await??;
    let rate = robot.sample_rate_hz;
    let results = sequences
        .iter()
        .zip(predictions)
        .zip(assessments.into_iter().zip(segments))
        .map(|((sequence, prediction), (assessment, segment))| {
            let p = prediction.primary;
            let (predicted, stitched) = p.trajectories.map(json_safe_trajectories).unzip();
            let (predicted_x, stitched_x) = p.trajectories_x.map(json_safe_trajectories).unzip();
            let seconds = |index: usize| index as f64 / rate;
            PredictionResult {
                sequence: sequence
                    .iter()
                    .map(|&i| primitives[i].name.clone())
                    .collect(),
                falls: p.first_fall.is_some(),
                peak_abs_angle: json_safe(p.peak_abs_angle),
                first_fall_time_s: p.first_fall.map(|(index, _)| seconds(index)),
                fall_axis: p.first_fall.map(|(_, axis)| axis),
                margin_rad: json_safe(assessment.margin_rad),
                first_unsafe_segment: segment.map(|(index, name)| UnsafeSegment { index, name }),
                risk: with_ensemble.then(|| Risk {
                    p_fall: assessment.p_fall,
                    calibrated: assessment.calibrated,
                    fall_time_interval_s: assessment
                        .fall_indices
                        .map(|(first, last)| [seconds(first), seconds(last)]),
                    unsure: assessment.unsure,
                }),
                predicted,
                stitched,
                predicted_x,
                stitched_x,
                fields: fields.clone(),
            }
        })
        .collect();
    Ok(Prediction::Predicted(PredictionResponse {
        results,
        params,
    }))
}

/// Refuses batches whose work or answer would be unreasonably large, before predicting: the
/// work counts every lane of the ensemble, the answer lane 0's trajectories.
fn check_batch_size(
    processed: &Processed,
    sequences: &[Vec<usize>],
    params: &EffectiveParams,
    with_trajectories: bool,
    lanes: u64,
) -> Result<()> {
    let axes = if params.axis == Axis::Both { 2 } else { 1 };
    let samples: u64 = sequences
        .iter()
        .map(|s| processed.stitched_length(s))
        .sum::<u64>()
        * axes;
    if samples * lanes > MAX_BATCH_SAMPLES {
        let ensemble = if lanes > 1 {
            format!(
                " on each of the ensemble's {lanes} lanes; split it, or ask for fields without p_fall, calibrated, fall_time_interval_s and unsure, which predict one lane"
            )
        } else {
            "; split it".to_string()
        };
        return Err(Error::invalid(
            "/sequences",
            format!(
                "the batch would predict {samples} samples{ensemble}: more than the {MAX_BATCH_SAMPLES} a request may"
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
