//! The paper's figures for a robot's data, as SVG (drawn by [`profeasm_core::figures`]).

use super::error::{Error, Result};
use super::evaluations::find_evaluation;
use super::library;
use super::sequences::resolve_sequences;
use super::{App, find_robot};
use crate::storage;
use profeasm_core::algorithms::Params;
use profeasm_core::batch::keys_needed_by;
use profeasm_core::domain::{Axis, Name};
use profeasm_core::figures::{self, AngleFigure, PrPoint};

/// Fig. 2 of one sequence.
#[derive(Debug)]
pub struct SequenceFigure {
    /// The sequence.
    pub sequence: Vec<Name>,
    /// The prediction's inertialMultiplier (checked by the caller).
    pub inertial_multiplier: f64,
    /// The figure's title; by default the sequence and the multiplier.
    pub title: Option<String>,
}

/// Fig. 2: body angle Y of a sequence — measured (the latest trial with body angles, if any),
/// stitched and predicted — with the fall threshold, where each part starts, and the part in
/// which the prediction first passes the threshold.
#[tracing::instrument(skip(app))]
pub async fn sequence(app: &App, robot: &str, figure: SequenceFigure) -> Result<String> {
    let SequenceFigure {
        sequence: names,
        inertial_multiplier,
        title,
    } = figure;
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    let sequences = resolve_sequences(std::slice::from_ref(&names), &primitives)?;
    // The slot before the recordings, so waiting requests hold no samples; and no
    // connection while they wait.
    drop(conn);
    let slot = app.cpu_slot().await?;
    let mut conn = app.db.acquire().await?;
    let needed = keys_needed_by(&sequences, primitives.len());
    let loaded = library::load(app, &mut conn, &robot, &primitives, needed, Axis::Y)
        .await?
        .complete(&primitives)?;
    // `samples` is set exactly when a trial kept its angles: only that trial's are read.
    let latest_with_angles = storage::trials::all(&mut conn, robot.id)
        .await?
        .into_iter()
        .rev()
        .find(|t| t.sequence == names && t.samples.is_some());
    let actual = match latest_with_angles {
        Some(trial) => storage::trials::find(&mut conn, robot.id, trial.id)
            .await?
            .and_then(|(_, angles)| angles)
            .map(|angles| angles.angle_y),
        None => None,
    };
    drop(conn);
    let params = Params {
        inertial_multiplier,
        ..Params::default()
    };
    let rate = robot.sample_rate_hz;
    let title = title.unwrap_or_else(|| {
        format!(
            "{} (inertialMultiplier {inertial_multiplier})",
            names
                .iter()
                .map(Name::as_str)
                .collect::<Vec<_>>()
                .join(", ")
        )
    });
    slot.run(move || {
        let processed = &loaded.process().processed;
        let prediction = processed.predict(&sequences, &params, true, 1).remove(0);
        let trajectories = prediction.trajectories.expect("asked for trajectories");
        let name = |i: usize| primitives[i].name.to_string();
        let starts = processed.part_starts(&sequences[0], name);
        let first_unsafe = prediction
            .first_fall
            .map(|fall| processed.part_at(&sequences[0], fall, name).0);
        let boundaries: Vec<(f64, String)> = starts
            .into_iter()
            .map(|(i, label)| (i as f64 / rate, label))
            .collect();
        figures::angle_figure(&AngleFigure {
            title: &title,
            sample_rate_hz: rate,
            actual: actual.as_deref(),
            stitched: &trajectories.stitched,
            predicted: &trajectories.predicted,
            fallen_threshold: params.fallen_threshold,
            boundaries: &boundaries,
            first_unsafe,
        })
    })
    .await?
    .map_err(Error::internal)
}

/// Fig. 3: the precision–recall curve of an evaluation, points labelled with their multiplier
/// (points where precision or recall is undefined are left out, as in the paper) and the
/// recommended multiplier marked.
#[tracing::instrument(skip(app))]
pub async fn evaluation(app: &App, robot: &str, id: i64, title: Option<String>) -> Result<String> {
    let mut conn = app.db.acquire().await?;
    let evaluation = find_evaluation(&mut conn, robot, id).await?;
    drop(conn);
    let points: Vec<PrPoint> = evaluation
        .report
        .points
        .iter()
        .filter_map(|p| {
            Some(PrPoint {
                inertial_multiplier: p.inertial_multiplier,
                precision: p.scores.precision?,
                recall: p.scores.recall?,
            })
        })
        .collect();
    let title = title.unwrap_or_else(|| {
        format!(
            "precision and recall, robot {}, evaluation {id}",
            evaluation.report.robot
        )
    });
    let recommended = evaluation.report.recommended_inertial_multiplier;
    app.run_cpu(move || figures::precision_recall_figure(&title, &points, recommended))
        .await?
        .map_err(Error::internal)
}
