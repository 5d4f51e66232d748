//! Evaluation reports, stored whole as the JSON the API answered with.

use super::{Page, json_column};
use sqlx::sqlite::SqliteRow;
use sqlx::{Row, SqliteConnection};

#[derive(Debug, Clone)]
pub struct Evaluation {
    pub id: i64,
    pub report: serde_json::Value,
    pub created_at: String,
}

fn from_row(row: &SqliteRow) -> Result<Evaluation, sqlx::Error> {
    Ok(Evaluation {
        id: row.try_get("id")?,
        report: json_column(row, "report")?,
        created_at: row.try_get("created_at")?,
    })
}

pub async fn insert(
    conn: &mut SqliteConnection,
    robot_id: i64,
    report: &serde_json::Value,
) -> Result<Evaluation, sqlx::Error> {
    let row = sqlx::query(
        "INSERT INTO evaluations (robot_id, report) VALUES (?, ?) RETURNING id, report, created_at",
    )
    .bind(robot_id)
    .bind(report.to_string())
    .fetch_one(conn)
    .await?;
    from_row(&row)
}

pub async fn find(
    conn: &mut SqliteConnection,
    robot_id: i64,
    id: i64,
) -> Result<Option<Evaluation>, sqlx::Error> {
    let row =
        sqlx::query("SELECT id, report, created_at FROM evaluations WHERE robot_id = ? AND id = ?")
            .bind(robot_id)
            .bind(id)
            .fetch_optional(conn)
            .await?;
    row.as_ref().map(from_row).transpose()
}

pub async fn list(
    conn: &mut SqliteConnection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Evaluation>, sqlx::Error> {
    super::robot_page(
        conn,
        "SELECT id, report, created_at FROM evaluations WHERE robot_id = ? AND id > ? ORDER BY id LIMIT ?",
        robot_id,
        after,
        limit,
        from_row,
        |e| e.id,
    )
    .await
}
