//! Trials: what happened when a whole sequence was executed, by the simulator or on a robot.

use super::error::{ApiError, ApiResult, FieldError};
use super::extract::{JsonBody, PageBody, PageQuery, Path, Query, present};
use super::recordings::check_samples;
use super::{AppState, find_robot};
use crate::domain::{Name, Source};
use crate::storage::trials::{NewAngles, NewTrial, Trial};
use crate::storage::{self};
use axum::Json;
use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::IntoResponse;
use serde::{Deserialize, Serialize};

#[derive(Debug, Serialize)]
pub struct TrialView {
    id: i64,
    sequence: Vec<Name>,
    fell: bool,
    fall_time_s: Option<f64>,
    source: Source,
    seed: Option<i64>,
    job_id: Option<i64>,
    /// Body angles kept with the trial, if any.
    samples: Option<i64>,
    sample_rate_hz: Option<f64>,
    created_at: String,
}

impl From<Trial> for TrialView {
    fn from(t: Trial) -> Self {
        TrialView {
            id: t.id,
            sequence: t.sequence,
            fell: t.fell,
            fall_time_s: t.fall_time_s,
            source: t.source,
            seed: t.seed,
            job_id: t.job_id,
            samples: t.samples,
            sample_rate_hz: t.sample_rate_hz,
            created_at: t.created_at,
        }
    }
}

#[derive(Debug, Serialize)]
pub struct TrialWithAngles {
    #[serde(flatten)]
    trial: TrialView,
    angle_x: Option<Vec<f64>>,
    angle_y: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a trial object")]
pub struct NewTrialBody {
    sequence: Vec<Name>,
    fell: bool,
    #[serde(default, deserialize_with = "present")]
    fall_time_s: Option<f64>,
    #[serde(default, deserialize_with = "present")]
    angle_x: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "present")]
    angle_y: Option<Vec<f64>>,
}

pub async fn list(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<TrialView>>> {
    let (after, limit) = page.resolve()?;
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let page = storage::trials::list(&mut conn, robot.id, after, limit).await?;
    Ok(Json(PageBody::from_page(page, TrialView::from)))
}

pub async fn get(
    State(state): State<AppState>,
    Path((robot, id)): Path<(String, i64)>,
) -> ApiResult<Json<TrialWithAngles>> {
    let mut conn = state.db.acquire().await?;
    let robot = find_robot(&mut conn, &robot).await?;
    let (trial, angles) = storage::trials::find(&mut conn, robot.id, id)
        .await?
        .ok_or_else(|| ApiError::not_found(format!("robot {} has no trial {id}", robot.name)))?;
    let (angle_x, angle_y) = angles.map(|a| (a.angle_x, a.angle_y)).unzip();
    Ok(Json(TrialWithAngles {
        trial: trial.into(),
        angle_x,
        angle_y,
    }))
}

/// Records the outcome of a sequence executed on a real robot, with or without its body angles.
pub async fn create(
    State(state): State<AppState>,
    Path(robot): Path<String>,
    JsonBody(body): JsonBody<NewTrialBody>,
) -> ApiResult<impl IntoResponse> {
    let mut errors = Vec::new();
    super::predictions::check_sequence(&body.sequence, "/sequence", &mut errors);
    match body.fall_time_s {
        Some(_) if !body.fell => errors.push(FieldError {
            pointer: "/fall_time_s".into(),
            detail: "only a trial that fell has a fall time".into(),
        }),
        Some(t) if !(t >= 0.0 && t.is_finite()) => errors.push(FieldError {
            pointer: "/fall_time_s".into(),
            detail: "must be a finite number of seconds, at least 0".into(),
        }),
        _ => {}
    }
    if !errors.is_empty() {
        return Err(ApiError::Invalid(errors));
    }
    let angles = match (body.angle_x, body.angle_y) {
        (Some(x), Some(y)) => Some((x, y)),
        (None, None) => None,
        (x, _) => {
            return Err(ApiError::invalid(
                if x.is_some() { "/angle_y" } else { "/angle_x" },
                "give both angle_x and angle_y, or neither",
            ));
        }
    };
    if let Some((x, y)) = &angles {
        check_samples(x, y)?;
    }
    let mut tx = storage::begin_write(&state.db).await?;
    let robot = find_robot(&mut tx, &robot).await?;
    let primitives = storage::primitives::all(&mut tx, robot.id).await?;
    let unknown: Vec<FieldError> = body
        .sequence
        .iter()
        .enumerate()
        .filter(|(_, name)| !primitives.iter().any(|p| &p.name == *name))
        .map(|(i, name)| FieldError {
            pointer: format!("/sequence/{i}"),
            detail: format!("robot {} has no primitive named {name}", robot.name),
        })
        .collect();
    if !unknown.is_empty() {
        return Err(ApiError::Invalid(unknown));
    }
    let angles = angles.as_ref().map(|(angle_x, angle_y)| NewAngles {
        sample_rate_hz: robot.sample_rate_hz,
        angle_x,
        angle_y,
    });
    let trial = NewTrial {
        sequence: &body.sequence,
        fell: body.fell,
        fall_time_s: body.fall_time_s,
        source: Source::Uploaded,
        seed: None,
        job_id: None,
        angles,
    };
    let stored = storage::trials::insert(&mut tx, robot.id, &trial).await?;
    tx.commit().await?;
    let location = format!("/v1/robots/{}/trials/{}", robot.name, stored.id);
    Ok((
        StatusCode::CREATED,
        [(header::LOCATION, location)],
        Json(TrialView::from(stored)),
    ))
}
