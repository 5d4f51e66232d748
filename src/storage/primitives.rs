use super::{Page, json_column, required_name_column};
use profeasm_core::domain::{Keyframe, Name};
use sqlx::sqlite::SqliteRow;
use sqlx::{Row, SqliteConnection};

#[derive(Debug, Clone)]
pub struct Primitive {
    pub id: i64,
    pub name: Name,
    pub labels: Vec<String>,
    pub keyframes: Option<Vec<Keyframe>>,
    pub created_at: String,
}

macro_rules! columns {
    () => {
        "id, name, labels, keyframes, created_at"
    };
}

fn from_row(row: &SqliteRow) -> Result<Primitive, sqlx::Error> {
    Ok(Primitive {
        id: row.try_get("id")?,
        name: required_name_column(row, "name")?,
        labels: json_column(row, "labels")?,
        keyframes: json_column(row, "keyframes")?,
        created_at: row.try_get("created_at")?,
    })
}

pub async fn insert(
    conn: &mut SqliteConnection,
    robot_id: i64,
    name: &Name,
    labels: &[String],
    keyframes: Option<&[Keyframe]>,
) -> Result<Primitive, sqlx::Error> {
    let labels = serde_json::to_string(labels).expect("strings serialize");
    let keyframes = keyframes.map(|k| serde_json::to_string(k).expect("keyframes serialize"));
    let row = sqlx::query(concat!(
        "INSERT INTO primitives (robot_id, name, labels, keyframes) VALUES (?, ?, ?, ?) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(name.as_str())
    .bind(labels)
    .bind(keyframes)
    .fetch_one(conn)
    .await?;
    from_row(&row)
}

pub async fn find(
    conn: &mut SqliteConnection,
    robot_id: i64,
    name: &str,
) -> Result<Option<Primitive>, sqlx::Error> {
    let row = sqlx::query(concat!(
        "SELECT ",
        columns!(),
        " FROM primitives WHERE robot_id = ? AND name = ?"
    ))
    .bind(robot_id)
    .bind(name)
    .fetch_optional(conn)
    .await?;
    row.as_ref().map(from_row).transpose()
}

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
        from_row,
        |p| p.id,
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
