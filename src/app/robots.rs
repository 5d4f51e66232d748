//! Robots: registering one with its model, sample rate and simulation settings, reading,
//! listing and deleting them.

use super::error::{Error, FieldError, OrConflict, Result};
use super::primitives::check_joints;
use super::{App, find_robot, present};
use crate::storage::{self, Page, robots::Robot};
use profeasm_core::domain::{InterpolationProfile, Model, Name};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The sample rates a robot may declare; NAO's inertial unit runs at 100 Hz.
pub const SAMPLE_RATES_HZ: std::ops::RangeInclusive<f64> = 1.0..=10_000.0;

/// The velocity fraction of simulated robots when none is given (paper, Section 4.1: 70 % of
/// the maximum joint velocity in simulation, 40 % on the real NAO).
pub const DEFAULT_VELOCITY_FRACTION: f64 = 0.7;

/// A robot to register.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a robot object")]
pub struct RegisterRobot {
    /// Its name, unique in the service.
    pub name: Name,
    /// Which joint table its keyframes are checked against and the simulator builds.
    pub model: Model,
    /// The rate of every recording of it.
    pub sample_rate_hz: f64,
    /// Joint angles every execution starts from; StandInit when omitted.
    pub initial_pose: Option<BTreeMap<String, f64>>,
    /// Share of each joint's maximum velocity its motions use.
    #[serde(default, deserialize_with = "present")]
    pub velocity_fraction: Option<f64>,
    /// How joints move between keyframes.
    #[serde(default, deserialize_with = "present")]
    pub interpolation: Option<InterpolationProfile>,
}

/// A robot as clients see it.
#[derive(Debug, Serialize)]
pub struct RobotView {
    /// Its name.
    pub name: Name,
    /// The NAO it is.
    pub model: Model,
    /// The rate its recordings are resampled to.
    pub sample_rate_hz: f64,
    /// null: StandInit.
    pub initial_pose: Option<BTreeMap<String, f64>>,
    /// Share of each joint's maximum velocity its motions run at.
    pub velocity_fraction: f64,
    /// How its interpolations between primitives move.
    pub interpolation: InterpolationProfile,
    /// When it was registered.
    pub created_at: String,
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

/// Registers a robot; its name must be free.
#[tracing::instrument(skip_all, fields(robot = %new.name))]
pub async fn register(app: &App, new: RegisterRobot) -> Result<RobotView> {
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
    Error::check(errors)?;
    let mut conn = app.db.acquire().await?;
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
    .or_conflict(|| format!("a robot named {:?} exists already", new.name.as_str()))?;
    Ok(robot.into())
}

/// A page of robots, oldest first.
#[tracing::instrument(skip(app))]
pub async fn list(app: &App, after: i64, limit: u32) -> Result<Page<RobotView>> {
    let mut conn = app.db.acquire().await?;
    let page = storage::robots::list(&mut conn, after, limit).await?;
    Ok(page.map(RobotView::from))
}

/// One robot.
#[tracing::instrument(skip(app))]
pub async fn get(app: &App, robot: &str) -> Result<RobotView> {
    let mut conn = app.db.acquire().await?;
    Ok(find_robot(&mut conn, robot).await?.into())
}

/// Deletes the robot with everything recorded for it.
#[tracing::instrument(skip(app))]
pub async fn delete(app: &App, robot: &str) -> Result<()> {
    let mut tx = storage::begin_write(&app.db).await?;
    let robot = find_robot(&mut tx, robot).await?;
    storage::robots::delete(&mut tx, robot.id).await?;
    tx.commit().await?;
    app.library.forget(robot.id);
    Ok(())
}
