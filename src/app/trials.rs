//! Trials: what happened when a whole sequence was executed, by the simulator (a sequence
//! job) or on a robot (reported by its operator).

use super::error::{Error, FieldError, Result};
use super::recordings::check_samples;
use super::sequences::check_sequence;
use super::{App, find_robot, present};
use crate::storage::trials::{NewAngles, NewTrial, Trial};
use crate::storage::{self, Page};
use profeasm_core::domain::{Name, Source};
use profeasm_formats::ros_bag;
use serde::{Deserialize, Serialize};

/// A trial as clients see it.
#[derive(Debug, Serialize)]
pub struct TrialView {
    /// Its id, in the robot's list.
    pub id: i64,
    /// The sequence executed.
    pub sequence: Vec<Name>,
    /// Whether it fell.
    pub fell: bool,
    /// When it fell, seconds into the sequence, if known.
    pub fall_time_s: Option<f64>,
    /// Simulated or reported.
    pub source: Source,
    /// The simulator's seed of a simulated trial.
    pub seed: Option<i64>,
    /// The job that simulated it.
    pub job_id: Option<i64>,
    /// Body angles kept with the trial, if any.
    pub samples: Option<i64>,
    /// Their rate.
    pub sample_rate_hz: Option<f64>,
    /// When it was stored.
    pub created_at: String,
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

/// A trial with the body angles kept with it.
#[derive(Debug, Serialize)]
pub struct TrialWithAngles {
    #[serde(flatten)]
    trial: TrialView,
    angle_x: Option<Vec<f64>>,
    angle_y: Option<Vec<f64>>,
}

/// The outcome of a sequence executed on a real robot.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a trial object")]
pub struct ReportTrial {
    sequence: Vec<Name>,
    fell: bool,
    #[serde(default, deserialize_with = "present")]
    fall_time_s: Option<f64>,
    #[serde(default, deserialize_with = "present")]
    angle_x: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "present")]
    angle_y: Option<Vec<f64>>,
}

/// A page of a robot's trials, oldest first.
#[tracing::instrument(skip(app))]
pub async fn list(app: &App, robot: &str, after: i64, limit: u32) -> Result<Page<TrialView>> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let page = storage::trials::list(&mut conn, robot.id, after, limit).await?;
    Ok(page.map(TrialView::from))
}

/// One trial with its body angles.
#[tracing::instrument(skip(app))]
pub async fn get(app: &App, robot: &str, id: i64) -> Result<TrialWithAngles> {
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let (trial, angles) = storage::trials::find(&mut conn, robot.id, id)
        .await?
        .ok_or_else(|| Error::NotFound(format!("robot {} has no trial {id}", robot.name)))?;
    let (angle_x, angle_y) = angles.map(|a| (a.angle_x, a.angle_y)).unzip();
    Ok(TrialWithAngles {
        trial: trial.into(),
        angle_x,
        angle_y,
    })
}

/// A trial's body angles as a ROS 2 bag, to open in Foxglove.
#[derive(Debug)]
pub struct TrialBag {
    /// What to save it as.
    pub file_name: String,
    /// The MCAP file.
    pub bytes: Vec<u8>,
}

/// A trial's body angles as a bag of `sensor_msgs/msg/Imu` on `/imu/torso`;
/// [`Error::Conflict`] when it kept none.
#[tracing::instrument(skip(app))]
pub async fn export_bag(app: &App, robot: &str, id: i64) -> Result<TrialBag> {
    // The slot comes first, so at most `cpu_workers` requests hold a trial's angles at once.
    let slot = app.cpu_slot().await?;
    let mut conn = app.db.acquire().await?;
    let robot = find_robot(&mut conn, robot).await?;
    let (trial, angles) = storage::trials::find(&mut conn, robot.id, id)
        .await?
        .ok_or_else(|| Error::NotFound(format!("robot {} has no trial {id}", robot.name)))?;
    drop(conn);
    let angles = angles.ok_or_else(|| {
        Error::Conflict(format!(
            "trial {} kept no body angles to write as a bag",
            trial.id
        ))
    })?;
    let bytes = slot
        .run(move || {
            ros_bag::write_body_angles(&angles.angle_x, &angles.angle_y, angles.sample_rate_hz)
        })
        .await?;
    Ok(TrialBag {
        file_name: format!("{}-trial-{}.mcap", robot.name, trial.id),
        bytes,
    })
}

/// Records the outcome of a sequence executed on a real robot, with or without its body angles.
#[tracing::instrument(skip(app, body))]
pub async fn report(app: &App, robot: &str, body: ReportTrial) -> Result<TrialView> {
    let mut errors = Vec::new();
    check_sequence(&body.sequence, "/sequence", &mut errors);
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
    Error::check(errors)?;
    let angles = match (body.angle_x, body.angle_y) {
        (Some(x), Some(y)) => Some((x, y)),
        (None, None) => None,
        (x, _) => {
            return Err(Error::invalid(
                if x.is_some() { "/angle_y" } else { "/angle_x" },
                "give both angle_x and angle_y, or neither",
            ));
        }
    };
    if let Some((x, y)) = &angles {
        check_samples(x, y)?;
    }
    let mut tx = storage::begin_write(&app.db).await?;
    let robot = find_robot(&mut tx, robot).await?;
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
    Error::check(unknown)?;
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
    Ok(stored.into())
}
