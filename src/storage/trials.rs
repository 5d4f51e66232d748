//! Trials: the true outcome of executing a whole sequence, simulated or recorded on a robot.

use super::{Page, decode_samples, encode_samples, enum_column, json_column};
use profeasm_core::domain::{Name, Source};
use sqlx::sqlite::SqliteRow;
use sqlx::{Row, SqliteConnection};

#[derive(Debug, Clone)]
pub struct Trial {
    pub id: i64,
    pub sequence: Vec<Name>,
    pub fell: bool,
    pub fall_time_s: Option<f64>,
    pub source: Source,
    pub seed: Option<i64>,
    pub job_id: Option<i64>,
    pub sample_rate_hz: Option<f64>,
    pub samples: Option<i64>,
    pub created_at: String,
}

/// A trial's body angles, when it has them.
#[derive(Debug, Clone)]
pub struct Angles {
    pub sample_rate_hz: f64,
    pub angle_x: Vec<f64>,
    pub angle_y: Vec<f64>,
}

/// Body angles to store with a new trial, borrowed from whoever recorded them.
#[derive(Debug, Clone, Copy)]
pub struct NewAngles<'a> {
    pub sample_rate_hz: f64,
    pub angle_x: &'a [f64],
    pub angle_y: &'a [f64],
}

pub struct NewTrial<'a> {
    pub sequence: &'a [Name],
    pub fell: bool,
    pub fall_time_s: Option<f64>,
    pub source: Source,
    pub seed: Option<i64>,
    pub job_id: Option<i64>,
    pub angles: Option<NewAngles<'a>>,
}

macro_rules! columns {
    () => {
        "id, sequence, fell, fall_time_s, source, seed, job_id, sample_rate_hz, samples, created_at"
    };
}

fn from_row(row: &SqliteRow) -> Result<Trial, sqlx::Error> {
    Ok(Trial {
        id: row.try_get("id")?,
        sequence: json_column(row, "sequence")?,
        fell: row.try_get::<i64, _>("fell")? == 1,
        fall_time_s: row.try_get("fall_time_s")?,
        source: enum_column(row, "source", Source::parse)?,
        seed: row.try_get("seed")?,
        job_id: row.try_get("job_id")?,
        sample_rate_hz: row.try_get("sample_rate_hz")?,
        samples: row.try_get("samples")?,
        created_at: row.try_get("created_at")?,
    })
}

pub async fn insert(
    conn: &mut SqliteConnection,
    robot_id: i64,
    trial: &NewTrial<'_>,
) -> Result<Trial, sqlx::Error> {
    let angles = trial.angles;
    let row = sqlx::query(concat!(
        "INSERT INTO trials (robot_id, sequence, fell, fall_time_s, source, seed, job_id, sample_rate_hz, samples, angle_x, angle_y)
         VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(serde_json::to_string(trial.sequence).expect("names serialize"))
    .bind(i64::from(trial.fell))
    .bind(trial.fall_time_s)
    .bind(trial.source.as_str())
    .bind(trial.seed)
    .bind(trial.job_id)
    .bind(angles.map(|a| a.sample_rate_hz))
    .bind(angles.map(|a| a.angle_x.len() as i64))
    .bind(angles.map(|a| encode_samples(a.angle_x)))
    .bind(angles.map(|a| encode_samples(a.angle_y)))
    .fetch_one(conn)
    .await?;
    from_row(&row)
}

pub async fn find(
    conn: &mut SqliteConnection,
    robot_id: i64,
    id: i64,
) -> Result<Option<(Trial, Option<Angles>)>, sqlx::Error> {
    let Some(row) = sqlx::query(concat!(
        "SELECT ",
        columns!(),
        ", angle_x, angle_y FROM trials WHERE robot_id = ? AND id = ?"
    ))
    .bind(robot_id)
    .bind(id)
    .fetch_optional(conn)
    .await?
    else {
        return Ok(None);
    };
    let trial = from_row(&row)?;
    let x: Option<Vec<u8>> = row.try_get("angle_x")?;
    let y: Option<Vec<u8>> = row.try_get("angle_y")?;
    let angles = match (trial.sample_rate_hz, x, y) {
        (Some(sample_rate_hz), Some(x), Some(y)) => Some(Angles {
            sample_rate_hz,
            angle_x: decode_samples("angle_x", &x)?,
            angle_y: decode_samples("angle_y", &y)?,
        }),
        _ => None,
    };
    Ok(Some((trial, angles)))
}

pub async fn list(
    conn: &mut SqliteConnection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Trial>, sqlx::Error> {
    super::robot_page(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM trials WHERE robot_id = ? AND id > ? ORDER BY id LIMIT ?"
        ),
        robot_id,
        after,
        limit,
        from_row,
        |t| t.id,
    )
    .await
}

/// Every trial of the robot (without body angles), in creation order.
pub async fn all(conn: &mut SqliteConnection, robot_id: i64) -> Result<Vec<Trial>, sqlx::Error> {
    Ok(list(conn, robot_id, 0, u32::MAX - 1).await?.items)
}
