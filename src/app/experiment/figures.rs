//! The command line's last stage: Fig. 2 and Fig. 3 of a condition drawn into the output
//! folder.

use super::Findings;
use super::charades::Condition;
use crate::app::App;
use crate::app::error::{Error, Result};
use crate::app::evaluations::{EvaluationReport, SequenceTruth};
use crate::app::figures::{self, SequenceFigure};
use profeasm_core::algorithms::Params;
use profeasm_core::domain::Name;
use serde::Serialize;
use std::path::Path;

/// A figure file the experiment wrote.
#[derive(Debug, Serialize)]
pub struct FigureFile {
    /// Its name in the output folder.
    pub file: String,
    /// The sequence a Fig. 2 shows.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sequence: Option<String>,
    /// Whether that sequence fell.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fell: Option<bool>,
}

/// The sequences a Fig. 2 shows: one that falls and one that stands, `preferred` ones when
/// they are of that kind, otherwise the first of it; with `falls` or `stands`.
pub(crate) fn fig2_sequences<'e>(
    evaluation: &'e EvaluationReport,
    preferred: [&str; 2],
) -> Vec<(&'static str, &'e SequenceTruth)> {
    let mut chosen = Vec::new();
    for ((kind, fell), wanted) in [("falls", true), ("stands", false)]
        .into_iter()
        .zip(preferred)
    {
        let matching: Vec<&SequenceTruth> = evaluation
            .sequences
            .iter()
            .filter(|s| s.fell == fell)
            .collect();
        if let Some(truth) = matching
            .iter()
            .find(|s| sequence_label(&s.sequence) == wanted)
            .or(matching.first())
        {
            chosen.push((kind, *truth));
        }
    }
    chosen
}

/// A sequence as figures and the command line name it: `A, B, C`.
pub(crate) fn sequence_label(sequence: &[Name]) -> String {
    sequence
        .iter()
        .map(Name::as_str)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The command line's last stage: Fig. 2 for one sequence that falls and one that stands,
/// and Fig. 3.
pub(super) async fn draw(
    app: &App,
    out: &Path,
    robot: &str,
    condition: Condition,
    findings: &Findings,
) -> Result<Vec<FigureFile>> {
    let write =
        |file: &str, svg: String| std::fs::write(out.join(file), svg).map_err(Error::internal);
    let mut files = Vec::new();
    let preferred = ["Surprised1, Sad2, Angry2", "Sad2, Angry2, Surprised1"];
    for (kind, truth) in fig2_sequences(&findings.evaluation, preferred) {
        let label = sequence_label(&truth.sequence);
        let figure = SequenceFigure {
            sequence: truth.sequence.clone(),
            inertial_multiplier: Params::default().inertial_multiplier,
            title: Some(format!(
                "{label} ({}): actual {} of {} runs fell",
                condition.name, truth.runs_fell, truth.runs
            )),
        };
        let file = format!("fig2-{}-{kind}.svg", condition.name);
        write(&file, figures::sequence(app, robot, figure).await?)?;
        files.push(FigureFile {
            file,
            sequence: Some(label),
            fell: Some(truth.fell),
        });
    }
    let title = format!("precision-recall, {}", condition.name);
    let file = format!("fig3-{}.svg", condition.name);
    write(
        &file,
        figures::evaluation(app, robot, findings.evaluation_id, Some(title)).await?,
    )?;
    files.push(FigureFile {
        file,
        sequence: None,
        fell: None,
    });
    Ok(files)
}
