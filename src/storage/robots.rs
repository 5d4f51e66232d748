use super::{Page, enum_column, json_column, required_name_column};
use profeasm_core::domain::{InterpolationProfile, Model, Name};
use sqlx::sqlite::SqliteRow;
use sqlx::{Row, SqliteConnection};
use std::collections::BTreeMap;

#[derive(Debug, Clone)]
pub struct Robot {
    pub id: i64,
    pub name: Name,
    pub model: Model,
    pub sample_rate_hz: f64,
    /// Joint angles the robot starts every execution from; None: StandInit.
    pub initial_pose: Option<BTreeMap<String, f64>>,
    /// The share of each joint's maximum velocity keyframe timing may use (paper, Section 4.1).
    pub velocity_fraction: f64,
    pub interpolation: InterpolationProfile,
    pub created_at: String,
}

/// What a new robot is given.
pub struct NewRobot<'a> {
    pub name: &'a Name,
    pub model: Model,
    pub sample_rate_hz: f64,
    pub initial_pose: Option<&'a BTreeMap<String, f64>>,
    pub velocity_fraction: f64,
    pub interpolation: InterpolationProfile,
}

macro_rules! columns {
    () => {
        "id, name, model, sample_rate_hz, initial_pose, velocity_fraction, interpolation, created_at"
    };
}

fn from_row(row: &SqliteRow) -> Result<Robot, sqlx::Error> {
    Ok(Robot {
        id: row.try_get("id")?,
        name: required_name_column(row, "name")?,
        model: enum_column(row, "model", Model::parse)?,
        sample_rate_hz: row.try_get("sample_rate_hz")?,
        initial_pose: json_column(row, "initial_pose")?,
        velocity_fraction: row.try_get("velocity_fraction")?,
        interpolation: enum_column(row, "interpolation", InterpolationProfile::parse)?,
        created_at: row.try_get("created_at")?,
    })
}

pub async fn insert(conn: &mut SqliteConnection, new: &NewRobot<'_>) -> Result<Robot, sqlx::Error> {
    let pose = new
        .initial_pose
        .map(|p| serde_json::to_string(p).expect("angles serialize"));
    let row = sqlx::query(concat!(
        "INSERT INTO robots (name, model, sample_rate_hz, initial_pose, velocity_fraction, interpolation)
         VALUES (?, ?, ?, ?, ?, ?) RETURNING ",
        columns!()
    ))
    .bind(new.name.as_str())
    .bind(new.model.as_str())
    .bind(new.sample_rate_hz)
    .bind(pose)
    .bind(new.velocity_fraction)
    .bind(new.interpolation.as_str())
    .fetch_one(conn)
    .await?;
    from_row(&row)
}

/// The robot with this row id (jobs carry ids).
pub async fn get(conn: &mut SqliteConnection, id: i64) -> Result<Option<Robot>, sqlx::Error> {
    let row = sqlx::query(concat!("SELECT ", columns!(), " FROM robots WHERE id = ?"))
        .bind(id)
        .fetch_optional(conn)
        .await?;
    row.as_ref().map(from_row).transpose()
}

pub async fn find(conn: &mut SqliteConnection, name: &str) -> Result<Option<Robot>, sqlx::Error> {
    let row = sqlx::query(concat!(
        "SELECT ",
        columns!(),
        " FROM robots WHERE name = ?"
    ))
    .bind(name)
    .fetch_optional(conn)
    .await?;
    row.as_ref().map(from_row).transpose()
}

pub async fn list(
    conn: &mut SqliteConnection,
    after: i64,
    limit: u32,
) -> Result<Page<Robot>, sqlx::Error> {
    let rows = sqlx::query(concat!(
        "SELECT ",
        columns!(),
        " FROM robots WHERE id > ? ORDER BY id LIMIT ?"
    ))
    .bind(after)
    .bind(i64::from(limit) + 1)
    .fetch_all(conn)
    .await?;
    let robots = rows.iter().map(from_row).collect::<Result<Vec<_>, _>>()?;
    Ok(Page::from_rows(robots, limit, |r| r.id))
}

/// Deletes the robot with its primitives and recordings (foreign-key cascades).
pub async fn delete(conn: &mut SqliteConnection, id: i64) -> Result<(), sqlx::Error> {
    sqlx::query("DELETE FROM robots WHERE id = ?")
        .bind(id)
        .execute(conn)
        .await?;
    Ok(())
}
