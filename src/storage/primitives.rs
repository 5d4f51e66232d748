//! Motion primitives: the `primitives` table, a robot's library of named motions (with their
//! keyframes, unless the primitive is only ever recorded). Deleting one cascades to the
//! recordings that involve it.

use super::Page;
use profeasm_core::domain::{Keyframe, Name};
use sqlx::SqliteConnection;
use sqlx::types::Json;

/// A stored primitive.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct Primitive {
    /// The row id (recordings refer to primitives by it).
    pub id: i64,
    /// The name, unique within the robot.
    #[sqlx(try_from = "String")]
    pub name: Name,
    /// Free-form labels sequence generation picks primitives by.
    #[sqlx(json)]
    pub labels: Vec<String>,
    /// The poses to execute; None for a primitive that is only recorded, never simulated.
    #[sqlx(json(nullable))]
    pub keyframes: Option<Vec<Keyframe>>,
    /// When the row was stored (RFC 3339, UTC).
    pub created_at: String,
}

/// The columns a [`Primitive`] is read from.
macro_rules! columns {
    () => {
        "id, name, labels, keyframes, created_at"
    };
}

/// Stores a new primitive of the robot; fails with a unique violation when the name is taken.
pub async fn insert(
    conn: &mut SqliteConnection,
    robot_id: i64,
    name: &Name,
    labels: &[String],
    keyframes: Option<&[Keyframe]>,
) -> Result<Primitive, sqlx::Error> {
    sqlx::query_as(concat!(
        "INSERT INTO primitives (robot_id, name, labels, keyframes) VALUES (?, ?, ?, ?) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(name.as_str())
    .bind(Json(labels))
    .bind(keyframes.map(Json))
    .fetch_one(conn)
    .await
}

/// The robot's primitive with this name.
pub async fn find(
    conn: &mut SqliteConnection,
    robot_id: i64,
    name: &str,
) -> Result<Option<Primitive>, sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM primitives WHERE robot_id = ? AND name = ?"
    ))
    .bind(robot_id)
    .bind(name)
    .fetch_optional(conn)
    .await
}

/// A page of the robot's primitives in creation (id) order.
pub async fn list(
    conn: &mut SqliteConnection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Primitive>, sqlx::Error> {
    super::robot_page(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM primitives WHERE robot_id = ? AND id > ? ORDER BY id LIMIT ?"
        ),
        robot_id,
        after,
        limit,
        |p: &Primitive| p.id,
    )
    .await
}

/// Every primitive of the robot, in creation order: the library predictions and coverage
/// work over.
pub async fn all(
    conn: &mut SqliteConnection,
    robot_id: i64,
) -> Result<Vec<Primitive>, sqlx::Error> {
    Ok(list(conn, robot_id, 0, u32::MAX - 1).await?.items)
}

/// How many primitives the robot has.
pub async fn count(conn: &mut SqliteConnection, robot_id: i64) -> Result<i64, sqlx::Error> {
    sqlx::query_scalar("SELECT count(*) FROM primitives WHERE robot_id = ?")
        .bind(robot_id)
        .fetch_one(conn)
        .await
}

/// Deletes the primitive and, by cascade, every recording that involves it.
pub async fn delete(conn: &mut SqliteConnection, id: i64) -> Result<(), sqlx::Error> {
    sqlx::query("DELETE FROM primitives WHERE id = ?")
        .bind(id)
        .execute(conn)
        .await?;
    Ok(())
}
