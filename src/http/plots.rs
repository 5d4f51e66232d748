//! The paper's figures for a robot's data, as SVG (see [`crate::plot`]).

use super::error::{ApiError, ApiResult};
use super::extract::{Path, Query};
use super::predictions::{MAX_INERTIAL_MULTIPLIER, load_complete, resolve_sequences};
use super::{AppState, find_robot};
use crate::domain::{Axis, Name};
use crate::plot::{self, AngleFigure, PrPoint};
use crate::profeasm::Params;
use crate::storage;
use axum::extract::State;
use axum::http::header;
use axum::response::IntoResponse;
use serde::Deserialize;

pub const SVG: &str = "image/svg+xml";

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SequencePlot {
    /// Comma-separated primitive names.
    sequence: String,
    inertial_multiplier: Option<f64>,
}

fn svg(body: String) -> impl IntoResponse {
    ([(header::CONTENT_TYPE, SVG)], body)
}

/// Fig. 2: body angle Y of a sequence — measured (the latest trial with body angles, if any),
/// stitched and predicted — with the fall threshold and where each part starts.
pub async fn sequence(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    Query(query): Query<SequencePlot>,
) -> ApiResult<impl IntoResponse> {
    let names: Vec<Name> = query
        .sequence
        .split(',')
        .map(|n| Name::try_from(n.trim().to_string()))
        .collect::<Result<_, _>>()
        .map_err(|e| ApiError::bad_request(format!("sequence: {e}")))?;
    let inertial_multiplier = query
        .inertial_multiplier
        .unwrap_or(Params::default().inertial_multiplier);
    if !(0.0..=MAX_INERTIAL_MULTIPLIER).contains(&inertial_multiplier) {
        return Err(ApiError::bad_request(format!(
            "inertial_multiplier must be between 0 and {MAX_INERTIAL_MULTIPLIER}"
        )));
    }
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    let sequences = resolve_sequences(std::slice::from_ref(&names), &primitives)?;
    let iterations = load_complete(&mut conn, robot.id, &primitives, &sequences).await?;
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
    let body = state
        .run_cpu(move || {
            let processed = iterations.processed(Axis::Y);
            let trajectories = processed
                .predict(&sequences, &params, true)
                .remove(0)
                .trajectories
                .expect("asked for trajectories");
            let starts = processed.part_starts(&sequences[0], |i| primitives[i].name.to_string());
            let boundaries: Vec<(f64, String)> = starts
                .into_iter()
                .map(|(i, label)| (i as f64 / rate, label))
                .collect();
            let title = format!(
                "{} (inertialMultiplier {inertial_multiplier})",
                names
                    .iter()
                    .map(Name::as_str)
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            plot::angle_figure(&AngleFigure {
                title: &title,
                sample_rate_hz: rate,
                actual: actual.as_deref(),
                stitched: &trajectories.stitched,
                predicted: &trajectories.predicted,
                fallen_threshold: params.fallen_threshold,
                boundaries: &boundaries,
            })
        })
        .await?
        .map_err(ApiError::internal)?;
    Ok(svg(body))
}

/// Fig. 3: the precision–recall curve of an evaluation, points labelled with their multiplier
/// (points where precision or recall is undefined are left out, as in the paper).
pub async fn evaluation(
    State(state): State<AppState>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<impl IntoResponse> {
    let mut conn = state.db.acquire().await?;
    let evaluation = super::evaluations::find_evaluation(&mut conn, &robot, id).await?;
    let points: Vec<PrPoint> = evaluation.report["points"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|p| {
            Some(PrPoint {
                inertial_multiplier: p["inertial_multiplier"].as_f64()?,
                precision: p["precision"].as_f64()?,
                recall: p["recall"].as_f64()?,
            })
        })
        .collect();
    // The robot was found by exactly this name.
    let title = format!("precision and recall, robot {robot}, evaluation {id}");
    Ok(svg(
        plot::precision_recall_figure(&title, &points).map_err(ApiError::internal)?
    ))
}
