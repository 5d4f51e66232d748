//! Stage 5: the sweep evaluated against the run's own trials, as `POST …/evaluations` does.

use super::KeyframedPrimitives;
use crate::app::App;
use crate::app::error::Result;
use crate::app::evaluations::{self, EvaluationReport, EvaluationRequest};
use profeasm_core::domain::Name;

/// The sweep: 10, 20, …, 300. Its first ten points are the paper's 10–100.
const SWEEP: std::ops::RangeInclusive<u32> = 1..=30;

/// The paper's sweep within it.
pub(super) const PAPER_SWEEP_POINTS: usize = 10;

/// Folds of the held-out calibration (fewer when there are fewer sequences).
const HOLDOUT_FOLDS: usize = 4;

/// Stage 5: ProFeaSM over 10..300 against the trials the trial jobs stored, as
/// `POST …/evaluations` runs it, with a stratified held-out calibration (4 folds, fewer for
/// fewer sequences); its id and its report, with the sequences in the order the labels
/// generated them (the evaluation lists them by name).
pub(super) async fn evaluate(
    app: &App,
    library: &KeyframedPrimitives,
    sequences: &[Vec<usize>],
    trials: &[i64],
) -> Result<(i64, EvaluationReport)> {
    let request = EvaluationRequest {
        inertial_multipliers: Some(SWEEP.map(|k| 10.0 * k as f64).collect()),
        holdout_folds: (sequences.len() >= 2).then_some(HOLDOUT_FOLDS.min(sequences.len())),
        of_jobs: Some(trials.iter().copied().collect()),
        ..EvaluationRequest::default()
    };
    let stored = evaluations::evaluate(app, library.robot.name.as_str(), request).await?;
    let mut evaluation = stored.report;
    let generated: Vec<Vec<Name>> = sequences
        .iter()
        .map(|s| library.sequence_names(s))
        .collect();
    evaluation
        .sequences
        .sort_by_key(|truth| generated.iter().position(|g| *g == truth.sequence));
    Ok((stored.id, evaluation))
}
