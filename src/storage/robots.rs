//! Robots: the `robots` table, one row per robot with what the simulator needs to execute
//! its primitives. Deleting a robot cascades to everything it owns.

use super::{Connection, JsonText, Page, json_text};
use profeasm_core::domain::{InterpolationProfile, Model, Name};
use std::collections::BTreeMap;

/// A stored robot.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct Robot {
    /// The row id (jobs refer to robots by it).
    pub id: i64,
    /// The unique name clients address the robot by.
    #[sqlx(try_from = "String")]
    pub name: Name,
    /// The robot model, which decides the joint table keyframes are checked against.
    #[sqlx(try_from = "String")]
    pub model: Model,
    /// The rate of the robot's body-angle recordings.
    pub sample_rate_hz: f64,
    /// Joint angles the robot starts every execution from; None: StandInit.
    #[sqlx(try_from = "JsonText")]
    pub initial_pose: Option<BTreeMap<String, f64>>,
    /// The share of each joint's maximum velocity keyframe timing may use (paper, Section 4.1).
    pub velocity_fraction: f64,
    /// How joints move between keyframes in simulation.
    #[sqlx(try_from = "String")]
    pub interpolation: InterpolationProfile,
    /// When the robot was stored (RFC 3339, UTC).
    pub created_at: String,
    /// Bumped by every write to the robot's primitives or recordings (a trigger's work):
    /// what a cache of the library checks.
    pub library_version: i64,
}

/// What a new robot is given.
pub struct NewRobot<'a> {
    /// As [`Robot::name`].
    pub name: &'a Name,
    /// As [`Robot::model`].
    pub model: Model,
    /// As [`Robot::sample_rate_hz`].
    pub sample_rate_hz: f64,
    /// As [`Robot::initial_pose`].
    pub initial_pose: Option<&'a BTreeMap<String, f64>>,
    /// As [`Robot::velocity_fraction`].
    pub velocity_fraction: f64,
    /// As [`Robot::interpolation`].
    pub interpolation: InterpolationProfile,
}

/// The columns a [`Robot`] is read from.
macro_rules! columns {
    () => {
        "id, name, model, sample_rate_hz, initial_pose, velocity_fraction, interpolation, created_at, library_version"
    };
}

/// Stores a new robot; fails with a unique violation when the name is taken.
pub async fn insert(conn: &mut Connection, new: &NewRobot<'_>) -> Result<Robot, sqlx::Error> {
    sqlx::query_as(concat!(
        "INSERT INTO robots (name, model, sample_rate_hz, initial_pose, velocity_fraction, interpolation)
         VALUES ($1, $2, $3, $4, $5, $6) RETURNING ",
        columns!()
    ))
    .bind(new.name.as_str())
    .bind(new.model.as_str())
    .bind(new.sample_rate_hz)
    .bind(new.initial_pose.map(json_text))
    .bind(new.velocity_fraction)
    .bind(new.interpolation.as_str())
    .fetch_one(conn)
    .await
}

/// The robot with this row id (jobs carry ids).
pub async fn get(conn: &mut Connection, id: i64) -> Result<Option<Robot>, sqlx::Error> {
    sqlx::query_as(concat!("SELECT ", columns!(), " FROM robots WHERE id = $1"))
        .bind(id)
        .fetch_optional(conn)
        .await
}

/// The robot with this name.
pub async fn find(conn: &mut Connection, name: &str) -> Result<Option<Robot>, sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM robots WHERE name = $1"
    ))
    .bind(name)
    .fetch_optional(conn)
    .await
}

/// The robot's library version now (see [`Robot::library_version`]); `None` once the robot
/// is deleted.
pub async fn library_version(conn: &mut Connection, id: i64) -> Result<Option<i64>, sqlx::Error> {
    sqlx::query_scalar("SELECT library_version FROM robots WHERE id = $1")
        .bind(id)
        .fetch_optional(conn)
        .await
}

/// A page of robots in creation (id) order.
pub async fn list(
    conn: &mut Connection,
    after: i64,
    limit: u32,
) -> Result<Page<Robot>, sqlx::Error> {
    let query = sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM robots WHERE id > $1 ORDER BY id LIMIT $2"
    ))
    .bind(after);
    super::fetch_page(conn, query, limit, |r: &Robot| r.id).await
}

/// Deletes the robot with its primitives and recordings (foreign-key cascades).
pub async fn delete(conn: &mut Connection, id: i64) -> Result<(), sqlx::Error> {
    sqlx::query("DELETE FROM robots WHERE id = $1")
        .bind(id)
        .execute(conn)
        .await?;
    Ok(())
}
