use super::error::FieldError;
use super::error::{ApiError, ApiResult};
use super::extract::{JsonBody, PageBody, PageQuery, Path, Query, present};
use super::primitives::check_joints;
use super::{AppState, find_robot};
use crate::domain::{InterpolationProfile, Model, Name};
use crate::storage::{self, robots::Robot};
use axum::Json;
use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::IntoResponse;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The sample rates a robot may declare; NAO's inertial unit runs at 100 Hz.
pub const SAMPLE_RATES_HZ: std::ops::RangeInclusive<f64> = 1.0..=10_000.0;

/// The velocity fraction of simulated robots when none is given (paper, Section 4.1: 70 % of
/// the maximum joint velocity in simulation, 40 % on the real NAO).
pub const DEFAULT_VELOCITY_FRACTION: f64 = 0.7;

#[derive(Deserialize)]
#[serde(deny_unknown_fields, expecting = "a robot object")]
pub struct NewRobot {
    name: Name,
    model: Model,
    sample_rate_hz: f64,
    /// Joint angles every execution starts from; StandInit when omitted.
    initial_pose: Option<BTreeMap<String, f64>>,
    #[serde(default, deserialize_with = "present")]
    velocity_fraction: Option<f64>,
    #[serde(default, deserialize_with = "present")]
    interpolation: Option<InterpolationProfile>,
}

#[derive(Serialize)]
pub struct RobotView {
    name: Name,
    model: Model,
    sample_rate_hz: f64,
    /// null: StandInit.
    initial_pose: Option<BTreeMap<String, f64>>,
    velocity_fraction: f64,
    interpolation: InterpolationProfile,
    created_at: String,
}

impl From<Robot> for RobotView {
    fn from(robot: Robot) -> Self {
        RobotView {
            name: robot.name,
            model: robot.model,
            sample_rate_hz: robot.sample_rate_hz,
            initial_pose: robot.initial_pose,
            velocity_fraction: robot.velocity_fraction,
            interpolation: robot.interpolation,
            created_at: robot.created_at,
        }
    }
}

pub async fn create(
    State(state): State<AppState>,
    JsonBody(new): JsonBody<NewRobot>,
) -> ApiResult<impl IntoResponse> {
    let mut errors = Vec::new();
    if !SAMPLE_RATES_HZ.contains(&new.sample_rate_hz) {
        errors.push(FieldError {
            pointer: "/sample_rate_hz".into(),
            detail: format!(
                "must be between {} and {} Hz",
                SAMPLE_RATES_HZ.start(),
                SAMPLE_RATES_HZ.end()
            ),
        });
    }
    let velocity_fraction = new.velocity_fraction.unwrap_or(DEFAULT_VELOCITY_FRACTION);
    if !(velocity_fraction > 0.0 && velocity_fraction <= 1.0) {
        errors.push(FieldError {
            pointer: "/velocity_fraction".into(),
            detail: "must be above 0 and at most 1 (a share of each joint's maximum velocity)"
                .into(),
        });
    }
    if let Some(pose) = &new.initial_pose {
        check_joints(new.model, pose, "/initial_pose", &mut errors);
    }
    if !errors.is_empty() {
        return Err(ApiError::Invalid(errors));
    }
    let mut conn = state.db.acquire().await?;
    let robot = storage::robots::insert(
        &mut conn,
        &storage::robots::NewRobot {
            name: &new.name,
            model: new.model,
            sample_rate_hz: new.sample_rate_hz,
            initial_pose: new.initial_pose.as_ref(),
            velocity_fraction,
            interpolation: new.interpolation.unwrap_or(InterpolationProfile::Linear),
        },
    )
    .await
    .map_err(|e| {
        if storage::is_unique_violation(&e) {
            ApiError::conflict(format!(
                "a robot named {:?} exists already",
                new.name.as_str()
            ))
        } else {
            e.into()
        }
    })?;
    let location = format!("/v1/robots/{}", robot.name);
    Ok((
        StatusCode::CREATED,
        [(header::LOCATION, location)],
        Json(RobotView::from(robot)),
    ))
}

pub async fn list(
    State(state): State<AppState>,
    Query(page): Query<PageQuery>,
) -> ApiResult<Json<PageBody<RobotView>>> {
    let (after, limit) = page.resolve()?;
    let mut conn = state.db.acquire().await?;
    let page = storage::robots::list(&mut conn, after, limit).await?;
    Ok(Json(PageBody::from_page(page, RobotView::from)))
}

pub async fn get(
    State(state): State<AppState>,
    Path(name): Path<String>,
) -> ApiResult<Json<RobotView>> {
    let mut conn = state.db.acquire().await?;
    Ok(Json(find_robot(&mut conn, &name).await?.into()))
}

/// Deletes the robot with everything recorded for it.
pub async fn delete(
    State(state): State<AppState>,
    Path(name): Path<String>,
) -> ApiResult<StatusCode> {
    let mut tx = storage::begin_write(&state.db).await?;
    let robot = find_robot(&mut tx, &name).await?;
    storage::robots::delete(&mut tx, robot.id).await?;
    tx.commit().await?;
    Ok(StatusCode::NO_CONTENT)
}
