//! Motion primitives: the `primitives` table, a robot's library of named motions (with their
//! keyframes, unless the primitive is only ever recorded). Deleting one cascades to the
//! recordings that involve it.

use super::{Connection, JsonText, Page, json_text};
use profeasm_core::domain::{Keyframe, Name};

/// A stored primitive.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct Primitive {
    /// The row id (recordings refer to primitives by it).
    pub id: i64,
    /// The name, unique within the robot.
    #[sqlx(try_from = "String")]
    pub name: Name,
    /// Free-form labels sequence generation picks primitives by.
    #[sqlx(try_from = "JsonText")]
    pub labels: Vec<String>,
    /// The poses to execute; None for a primitive that is only recorded, never simulated.
    #[sqlx(try_from = "JsonText")]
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
    conn: &mut Connection,
    robot_id: i64,
    name: &Name,
    labels: &[String],
    keyframes: Option<&[Keyframe]>,
) -> Result<Primitive, sqlx::Error> {
    sqlx::query_as(concat!(
        "INSERT INTO primitives (robot_id, name, labels, keyframes) VALUES ($1, $2, $3, $4) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(name.as_str())
    .bind(json_text(&labels))
    .bind(keyframes.map(|k| json_text(&k)))
    .fetch_one(conn)
    .await
}

/// The robot's primitive with this name.
pub async fn find(
    conn: &mut Connection,
    robot_id: i64,
    name: &str,
) -> Result<Option<Primitive>, sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM primitives WHERE robot_id = $1 AND name = $2"
    ))
    .bind(robot_id)
    .bind(name)
    .fetch_optional(conn)
    .await
}

/// A page of the robot's primitives in creation (id) order.
pub async fn list(
    conn: &mut Connection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Primitive>, sqlx::Error> {
    super::robot_page(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM primitives WHERE robot_id = $1 AND id > $2 ORDER BY id LIMIT $3"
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
pub async fn all(conn: &mut Connection, robot_id: i64) -> Result<Vec<Primitive>, sqlx::Error> {
    Ok(list(conn, robot_id, 0, u32::MAX - 1).await?.items)
}

/// How many primitives the robot has.
pub async fn count(conn: &mut Connection, robot_id: i64) -> Result<i64, sqlx::Error> {
    sqlx::query_scalar("SELECT count(*) FROM primitives WHERE robot_id = $1")
        .bind(robot_id)
        .fetch_one(conn)
        .await
}

/// Deletes the primitive and, by cascade, every recording that involves it.
pub async fn delete(conn: &mut Connection, id: i64) -> Result<(), sqlx::Error> {
    sqlx::query("DELETE FROM primitives WHERE id = $1")
        .bind(id)
        .execute(conn)
        .await?;
    Ok(())
}
