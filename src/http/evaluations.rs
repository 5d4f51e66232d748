//! Evaluations: ProFeaSM run over a robot's trials for several inertial multipliers, with
//! precision and recall per multiplier (the paper's Fig. 3), the multiplier to use for a
//! target recall, and the stitch-only baseline.

use super::error::{ApiError, ApiResult, FieldError};
use super::extract::{JsonBody, PageBody, PageQuery, Path, Query, present};
use super::predictions::{MAX_INERTIAL_MULTIPLIER, ParamsInput, load_complete, resolve_sequences};
use super::{AppState, find_robot};
use crate::domain::{Name, Source};
use crate::evaluation::{PAPER_MULTIPLIERS, Point, Scores, majority_fell, recommend, sweep};
use crate::storage::{self, evaluations::Evaluation};
use axum::Json;
use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::IntoResponse;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use sqlx::SqliteConnection;
use std::collections::BTreeMap;

pub const MAX_MULTIPLIERS: usize = 100;

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TrialSource {
    Simulated,
    Uploaded,
    #[default]
    Any,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "an evaluation request object")]
pub struct EvaluationRequest {
    #[serde(default, deserialize_with = "present")]
    inertial_multipliers: Option<Vec<f64>>,
    #[serde(default)]
    params: ParamsInput,
    #[serde(default)]
    source: TrialSource,
    #[serde(default, deserialize_with = "present")]
    target_recall: Option<f64>,
}

#[derive(Debug, Serialize)]
struct SequenceTruth {
    sequence: Vec<Name>,
    runs: usize,
    runs_fell: usize,
    /// More than half of the runs fell.
    fell: bool,
}

/// The paper's sweep (Section 4.1): 10, 20, …, 100.
fn default_multipliers() -> Vec<f64> {
    PAPER_MULTIPLIERS.to_vec()
}

#[derive(Serialize)]
pub struct EvaluationView {
    id: i64,
    created_at: String,
    #[serde(flatten)]
    report: Value,
}

impl From<Evaluation> for EvaluationView {
    fn from(e: Evaluation) -> Self {
        EvaluationView {
            id: e.id,
            created_at: e.created_at,
            report: e.report,
        }
    }
}

pub async fn create(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    JsonBody(request): JsonBody<EvaluationRequest>,
) -> ApiResult<impl IntoResponse> {
    let multipliers = request
        .inertial_multipliers
        .clone()
        .unwrap_or_else(default_multipliers);
    let target_recall = request.target_recall.unwrap_or(1.0);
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
    if !errors.is_empty() {
        return Err(ApiError::Invalid(errors));
    }
    let params = request.params.resolve()?;

    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let primitives = storage::primitives::all(&mut conn, robot.id).await?;
    // The truth per distinct sequence: the majority of its trials of the chosen source.
    let mut runs: BTreeMap<Vec<Name>, (usize, usize)> = BTreeMap::new();
    for trial in storage::trials::all(&mut conn, robot.id).await? {
        let wanted = match request.source {
            TrialSource::Any => true,
            TrialSource::Simulated => trial.source == Source::Simulated,
            TrialSource::Uploaded => trial.source == Source::Uploaded,
        };
        if wanted {
            let entry = runs.entry(trial.sequence).or_default();
            entry.0 += 1;
            entry.1 += usize::from(trial.fell);
        }
    }
    if runs.is_empty() {
        return Err(ApiError::invalid(
            "/source",
            format!(
                "robot {} has no trials of source {:?} to evaluate against",
                robot.name, request.source
            ),
        ));
    }
    let named: Vec<Vec<Name>> = runs.keys().cloned().collect();
    let sequences = resolve_sequences(&named, &primitives)?;
    let iterations = load_complete(&mut conn, robot.id, &primitives, &sequences).await?;
    drop(conn);
    let actual: Vec<bool> = runs
        .values()
        .map(|&(n, fell)| majority_fell(n, fell))
        .collect();

    let axis = params.axis;
    let base = params.core;
    let (points, stitch_only) = state
        .run_cpu(move || {
            let processed = iterations.processed(axis);
            sweep(&processed, &sequences, &actual, &base, &multipliers)
        })
        .await?;

    let report = serde_json::json!({
        "robot": robot.name,
        "source": request.source,
        "params": {
            "fallen_threshold": base.fallen_threshold,
            "acc_threshold": base.acc_threshold,
            "step_multiplier_dec": base.step_multiplier_dec,
            "axis": axis,
        },
        "target_recall": target_recall,
        "sequences": runs.iter().map(|(sequence, &(n, fell))| SequenceTruth { sequence: sequence.clone(), runs: n, runs_fell: fell, fell: majority_fell(n, fell) }).collect::<Vec<_>>(),
        "points": points.iter().map(Point::of).collect::<Vec<_>>(),
        "recommended_inertial_multiplier": recommend(&points, target_recall),
        "stitch_only": Scores::from(stitch_only),
    });
    let mut tx = storage::begin_write(&state.db).await?;
    let stored = storage::evaluations::insert(&mut tx, robot.id, &report).await?;
    tx.commit().await?;
    let location = format!("/v1/robots/{}/evaluations/{}", robot.name, stored.id);
    Ok((
        StatusCode::CREATED,
        [(header::LOCATION, location)],
        Json(EvaluationView::from(stored)),
    ))
}

/// The evaluation a path names, or 404.
pub(super) async fn find_evaluation(
    conn: &mut SqliteConnection,
    robot: &str,
    id: i64,
) -> ApiResult<storage::evaluations::Evaluation> {
    let robot = find_robot(conn, robot).await?;
    storage::evaluations::find(conn, robot.id, id)
        .await?
        .ok_or_else(|| ApiError::not_found(format!("robot {} has no evaluation {id}", robot.name)))
}

pub async fn get(
    State(state): State<AppState>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<Json<EvaluationView>> {
    let mut conn = state.db.acquire().await?;
    Ok(Json(find_evaluation(&mut conn, &robot, id).await?.into()))
}

pub async fn list(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<EvaluationView>>> {
    let (after, limit) = page.resolve()?;
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let page = storage::evaluations::list(&mut conn, robot.id, after, limit).await?;
    Ok(Json(PageBody::from_page(page, EvaluationView::from)))
}
