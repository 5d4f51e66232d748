//! Evaluations: ProFeaSM run over a robot's trials for several inertial multipliers, with
//! precision and recall per multiplier (the paper's Fig. 3), the multiplier to use for a
//! target recall, and the stitch-only baseline. The report is typed once and serves the API
//! and the experiment alike.

use super::error::{Error, FieldError, Result};
use super::library;
use super::predictions::{MAX_INERTIAL_MULTIPLIER, ParamsInput};
use super::sequences::resolve_sequences;
use super::{App, find_robot, present};
use crate::storage::Connection;
use crate::storage::{self, Page};
use profeasm_core::batch::keys_needed_by;
use profeasm_core::domain::{Axis, Name, Source};
use profeasm_core::scoring::{
    Confusion, PAPER_MULTIPLIERS, Point, Scores, held_out, knife_edge, majority_fell, points,
    pooled, predictions, recommend,
};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The most multipliers one evaluation may sweep.
pub const MAX_MULTIPLIERS: usize = 100;

/// Which trials are the truth.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TrialSource {
    /// Only the simulator's.
    Simulated,
    /// Only those reported from a robot.
    Uploaded,
    /// Both.
    #[default]
    Any,
}

/// An evaluation to run.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, expecting = "an evaluation request object")]
pub struct EvaluationRequest {
    /// The sweep; the paper's 10, 20, …, 100 when absent.
    #[serde(default, deserialize_with = "present")]
    pub inertial_multipliers: Option<Vec<f64>>,
    /// The parameters held fixed (the defaults when absent).
    #[serde(default)]
    pub params: ParamsInput,
    /// Which trials are the truth.
    #[serde(default)]
    pub source: TrialSource,
    /// The recall the recommended multiplier must reach (1 when absent).
    #[serde(default, deserialize_with = "present")]
    pub target_recall: Option<f64>,
    /// Also calibrate on held-out sequences: choose the multiplier on all folds but one and
    /// score it on that one, for each of this many stratified folds (2 up to the number of
    /// sequences; absent: no held-out calibration).
    #[serde(default, deserialize_with = "present")]
    pub holdout_folds: Option<usize>,
    /// Only the trials these simulation jobs stored count (an experiment's own); not part of
    /// the API's request.
    #[serde(skip)]
    pub of_jobs: Option<std::collections::BTreeSet<i64>>,
}

/// What happened to one sequence over its trials.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SequenceTruth {
    /// The sequence.
    pub sequence: Vec<Name>,
    /// Its trials.
    pub runs: usize,
    /// How many of them fell.
    pub runs_fell: usize,
    /// More than half of the runs fell.
    pub fell: bool,
    /// runs_fell / runs.
    #[serde(default)]
    pub fall_fraction: f64,
    /// The fall fraction is between 0.2 and 0.8 (both included): the outcome is uncertain.
    #[serde(default)]
    pub knife_edge: bool,
}

impl SequenceTruth {
    fn new(sequence: Vec<Name>, runs: usize, runs_fell: usize) -> Self {
        SequenceTruth {
            sequence,
            runs,
            runs_fell,
            fell: majority_fell(runs, runs_fell),
            fall_fraction: runs_fell as f64 / runs.max(1) as f64,
            knife_edge: knife_edge(runs, runs_fell),
        }
    }
}

/// One fold of a held-out calibration.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HeldOutFold {
    /// The fold's sequences, scored with a multiplier chosen without them.
    pub sequences: Vec<Vec<Name>>,
    /// The multiplier the other folds chose.
    pub chosen_inertial_multiplier: f64,
    /// Whether it reached the target recall on them (if none did, the highest recall's).
    pub reached_target_recall: bool,
    /// Its predictions on this fold.
    #[serde(flatten)]
    pub scores: Scores,
}

/// Calibration on held-out sequences: every sequence scored by a multiplier chosen on the
/// other folds.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HeldOut {
    /// The folds, in order (sequences dealt to them by outcome, falling ones first).
    pub folds: Vec<HeldOutFold>,
    /// The folds' counts added up: every sequence predicted once, by a multiplier it did
    /// not help choose.
    pub scores: Scores,
    /// The same over the sequences that are not knife-edge.
    pub robust_scores: Scores,
}

/// The parameters an evaluation held fixed while it swept inertialMultiplier.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct SweepParams {
    /// fallenThresh (rad).
    pub fallen_threshold: f64,
    /// accThres.
    pub acc_threshold: f64,
    /// stepMultiplierDec.
    pub step_multiplier_dec: f64,
    /// The body angle, or both, that decides a fall.
    pub axis: Axis,
}

/// An evaluation's findings, stored whole.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EvaluationReport {
    /// The robot evaluated.
    pub robot: Name,
    /// Which trials were the truth.
    pub source: TrialSource,
    /// What stayed fixed.
    pub params: SweepParams,
    /// The recall the recommendation had to reach.
    pub target_recall: f64,
    /// The truth per distinct sequence, in the order of their names.
    pub sequences: Vec<SequenceTruth>,
    /// The knife-edge sequences (fall fraction 0.2–0.8), in the same order.
    #[serde(default)]
    pub knife_edge_sequences: Vec<Vec<Name>>,
    /// Precision and recall per multiplier, in the order swept.
    pub points: Vec<Point>,
    /// The same over the sequences that are not knife-edge (absent from evaluations stored
    /// before it was reported).
    #[serde(default)]
    pub robust_points: Vec<Point>,
    /// The multiplier with the best precision at the target recall, if any reaches it.
    pub recommended_inertial_multiplier: Option<f64>,
    /// Multiplier 0: the stitched trajectory alone.
    pub stitch_only: Scores,
    /// The held-out calibration, when asked for.
    #[serde(default)]
    pub holdout: Option<HeldOut>,
}

impl EvaluationReport {
    /// Fills what a report stored before these fields existed can derive from its runs.
    fn with_derived_fields(mut self) -> Self {
        for truth in &mut self.sequences {
            *truth = SequenceTruth::new(
                std::mem::take(&mut truth.sequence),
                truth.runs,
                truth.runs_fell,
            );
        }
        self.knife_edge_sequences = self
            .sequences
            .iter()
            .filter(|s| s.knife_edge)
            .map(|s| s.sequence.clone())
            .collect();
        self
    }
}

/// A stored evaluation.
#[derive(Debug, Serialize)]
pub struct EvaluationView {
    /// Its id, in the robot's evaluations.
    pub id: i64,
    /// When it was stored.
    pub created_at: String,
    /// What it found.
    #[serde(flatten)]
    pub report: EvaluationReport,
}

impl TryFrom<storage::evaluations::Evaluation> for EvaluationView {
    type Error = Error;

    fn try_from(e: storage::evaluations::Evaluation) -> Result<Self> {
        Ok(EvaluationView {
            id: e.id,
            created_at: e.created_at,
            report: serde_json::from_value::<EvaluationReport>(e.report)
                .map_err(Error::internal)?
                .with_derived_fields(),
        })
    }
}

/// Checks a request's own fields (the stored data is checked later).
fn check(request: &EvaluationRequest, multipliers: &[f64], target_recall: f64) -> Result<()> {
    let mut errors = Vec::new();
    if multipliers.is_empty() || multipliers.len() > MAX_MULTIPLIERS {
        errors.push(FieldError {
            pointer: "/inertial_multipliers".into(),
            detail: format!("give 1 to {MAX_MULTIPLIERS} multipliers"),
        });
    }
    for (i, m) in multipliers.iter().enumerate() {
        if !(0.0..=MAX_INERTIAL_MULTIPLIER).contains(m) {
            errors.push(FieldError {
                pointer: format!("/inertial_multipliers/{i}"),
                detail: format!("{m} is not between 0 and {MAX_INERTIAL_MULTIPLIER}"),
            });
        }
    }
    if request.params.names_inertial_multiplier() {
        errors.push(FieldError {
            pointer: "/params/inertial_multiplier".into(),
            detail: "an evaluation sweeps inertial_multipliers; give them there".into(),
        });
    }
    if !(target_recall > 0.0 && target_recall <= 1.0) {
        errors.push(FieldError {
            pointer: "/target_recall".into(),
            detail: "must be above 0 and at most 1".into(),
        });
    }
    if request.holdout_folds.is_some_and(|k| k < 2) {
        errors.push(FieldError {
            pointer: "/holdout_folds".into(),
            detail: "must be at least 2".into(),
        });
    }
    Error::check(errors)
}

/// Evaluates ProFeaSM against the robot's trials and stores the report.
#[tracing::instrument(skip(app, request))]
pub async fn evaluate(
    app: &App,
    robot: &str,
    request: EvaluationRequest,
) -> Result<EvaluationView> {
    let multipliers = request
        .inertial_multipliers
        .clone()
        .unwrap_or_else(|| PAPER_MULTIPLIERS.to_vec());
    let target_recall = request.target_recall.unwrap_or(1.0);
    check(&request, &multipliers, target_recall)?;
    let params = request.params.resolve()?;

    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    // The truth per distinct sequence: the majority of its trials of the chosen source.
    let mut runs: BTreeMap<Vec<Name>, (usize, usize)> = BTreeMap::new();
    for trial in storage::trials::all(&mut conn, robot.id).await? {
        let wanted = match request.source {
            TrialSource::Any => true,
            TrialSource::Simulated => trial.source == Source::Simulated,
            TrialSource::Uploaded => trial.source == Source::Uploaded,
        } && request
            .of_jobs
            .as_ref()
            .is_none_or(|jobs| trial.job_id.is_some_and(|j| jobs.contains(&j)));
        if wanted {
            let entry = runs.entry(trial.sequence).or_default();
            entry.0 += 1;
            entry.1 += usize::from(trial.fell);
        }
    }
    if runs.is_empty() {
        return Err(Error::invalid(
            "/source",
            format!(
                "robot {} has no trials of source {:?} to evaluate against",
                robot.name, request.source
            ),
        ));
    }
    if let Some(k) = request.holdout_folds.filter(|&k| k > runs.len()) {
        return Err(Error::invalid(
            "/holdout_folds",
            format!(
                "{k} folds for {} sequences: give at most one fold per sequence",
                runs.len()
            ),
        ));
    }
    let named: Vec<Vec<Name>> = runs.keys().cloned().collect();
    let sequences = resolve_sequences(&named, &primitives)?;
    // The slot before the recordings, so waiting requests hold no samples; and no
    // connection while they wait.
    drop(conn);
    let slot = app.cpu_slot().await?;
    let mut conn = app.db.acquire().await?;
    let needed = keys_needed_by(&sequences, primitives.len());
    let loaded = library::load(app, &mut conn, &robot, &primitives, needed, params.axis)
        .await?
        .complete(&primitives)?;
    drop(conn);
    let truths: Vec<SequenceTruth> = runs
        .into_iter()
        .map(|(sequence, (n, fell))| SequenceTruth::new(sequence, n, fell))
        .collect();
    let actual: Vec<bool> = truths.iter().map(|t| t.fell).collect();
    let robust: Vec<usize> = (0..truths.len())
        .filter(|&s| !truths[s].knife_edge)
        .collect();

    let axis = params.axis;
    let base = params.core;
    let swept = multipliers.clone();
    let (predicted, stitch_only) = slot
        .run(move || {
            let processed = loaded.process().processed;
            (
                predictions(&processed, &sequences, &base, &swept),
                predictions(&processed, &sequences, &base, &[0.0]),
            )
        })
        .await?;
    let all: Vec<usize> = (0..truths.len()).collect();
    let swept_points = points(&multipliers, &predicted, &actual, &all);
    let holdout = request.holdout_folds.map(|k| {
        let folds = held_out(&multipliers, &predicted, &actual, k, target_recall);
        let kept: Vec<bool> = truths.iter().map(|t| !t.knife_edge).collect();
        let (every, robust) = pooled(&folds, &multipliers, &predicted, &actual, &kept);
        let folds = folds
            .into_iter()
            .map(|fold| HeldOutFold {
                sequences: fold
                    .test
                    .iter()
                    .map(|&s| truths[s].sequence.clone())
                    .collect(),
                chosen_inertial_multiplier: fold.chosen,
                reached_target_recall: fold.reached_target,
                scores: fold.counts.into(),
            })
            .collect();
        HeldOut {
            folds,
            scores: every.into(),
            robust_scores: robust.into(),
        }
    });

    let report = EvaluationReport {
        robot: robot.name.clone(),
        source: request.source,
        params: SweepParams {
            fallen_threshold: base.fallen_threshold,
            acc_threshold: base.acc_threshold,
            step_multiplier_dec: base.step_multiplier_dec,
            axis,
        },
        target_recall,
        knife_edge_sequences: truths
            .iter()
            .filter(|t| t.knife_edge)
            .map(|t| t.sequence.clone())
            .collect(),
        points: swept_points.iter().map(Point::of).collect(),
        robust_points: points(&multipliers, &predicted, &actual, &robust)
            .iter()
            .map(Point::of)
            .collect(),
        recommended_inertial_multiplier: recommend(&swept_points, target_recall),
        stitch_only: Confusion::over(&stitch_only[0], &actual, &all).into(),
        sequences: truths,
        holdout,
    };
    let stored_report = serde_json::to_value(&report).map_err(Error::internal)?;
    let mut tx = storage::begin_write(&app.db).await?;
    let stored = storage::evaluations::insert(&mut tx, robot.id, &stored_report).await?;
    tx.commit().await?;
    stored.try_into()
}

/// The evaluation a robot and an id address, or [`Error::NotFound`].
pub(super) async fn find_evaluation(
    conn: &mut Connection,
    robot: &str,
    id: i64,
) -> Result<EvaluationView> {
    let robot = find_robot(conn, robot).await?;
    storage::evaluations::find(conn, robot.id, id)
        .await?
        .ok_or_else(|| Error::NotFound(format!("robot {} has no evaluation {id}", robot.name)))?
        .try_into()
}

/// One evaluation.
#[tracing::instrument(skip(app))]
pub async fn get(app: &App, robot: &str, id: i64) -> Result<EvaluationView> {
    let mut conn = app.db.acquire().await?;
    find_evaluation(&mut conn, robot, id).await
}

/// A page of a robot's evaluations, oldest first.
#[tracing::instrument(skip(app))]
pub async fn list(app: &App, robot: &str, after: i64, limit: u32) -> Result<Page<EvaluationView>> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let page = storage::evaluations::list(&mut conn, robot.id, after, limit).await?;
    page.try_map(EvaluationView::try_from)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A report as the service stored it before reports were typed (`json!`, keys sorted).
    const STORED_BEFORE_TYPING: &str = r#"{
        "params": {"acc_threshold": 0.005, "axis": "y", "fallen_threshold": 1.0, "step_multiplier_dec": 0.001},
        "points": [
            {"fn": 1, "fp": 0, "inertial_multiplier": 10.0, "precision": null, "recall": 0.0, "tn": 1, "tp": 0},
            {"fn": 0, "fp": 1, "inertial_multiplier": 90.0, "precision": 0.5, "recall": 1.0, "tn": 0, "tp": 1}
        ],
        "recommended_inertial_multiplier": 90.0,
        "robot": "nao",
        "sequences": [
            {"fell": true, "runs": 3, "runs_fell": 2, "sequence": ["A", "B"]},
            {"fell": false, "runs": 1, "runs_fell": 0, "sequence": ["B", "A"]}
        ],
        "source": "any",
        "stitch_only": {"fn": 1, "fp": 0, "precision": null, "recall": 0.0, "tn": 1, "tp": 0},
        "target_recall": 1.0
    }"#;

    #[test]
    fn reports_stored_before_typing_read_and_answer_the_same_plus_what_they_imply() {
        let stored: serde_json::Value = serde_json::from_str(STORED_BEFORE_TYPING).unwrap();
        let report = serde_json::from_value::<EvaluationReport>(stored.clone())
            .unwrap()
            .with_derived_fields();
        assert_eq!(report.recommended_inertial_multiplier, Some(90.0));
        assert_eq!(report.points[1].scores.counts.fp, 1);
        let mut answered = serde_json::to_value(&report).unwrap();
        // What the old report's runs imply: A,B fell in 2 of 3 (knife-edge), B,A in 0 of 1.
        let sequences = &answered["sequences"];
        assert_eq!(sequences[0]["fall_fraction"], 2.0 / 3.0);
        assert_eq!(sequences[0]["knife_edge"], true);
        assert_eq!(
            (
                sequences[1]["fall_fraction"].clone(),
                sequences[1]["knife_edge"].clone()
            ),
            (0.0.into(), false.into())
        );
        assert_eq!(
            answered["knife_edge_sequences"],
            serde_json::json!([["A", "B"]])
        );
        // What they cannot imply is empty or null; everything stored answers as it was.
        assert_eq!(answered["robust_points"], serde_json::json!([]));
        assert!(answered["holdout"].is_null());
        let object = answered.as_object_mut().unwrap();
        for key in ["knife_edge_sequences", "robust_points", "holdout"] {
            object.remove(key);
        }
        for truth in object["sequences"].as_array_mut().unwrap() {
            let truth = truth.as_object_mut().unwrap();
            truth.remove("fall_fraction");
            truth.remove("knife_edge");
        }
        assert_eq!(answered, stored);
    }
}
