//! Evaluation reports: the `evaluations` table, each report stored whole as the JSON the API
//! answered with.

use super::{Connection, JsonText, Page, json_text};

/// A stored evaluation report.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct Evaluation {
    /// The row id, which addresses the report.
    pub id: i64,
    /// The report as the API answered with it.
    #[sqlx(try_from = "JsonText")]
    pub report: serde_json::Value,
    /// When the report was stored (RFC 3339, UTC).
    pub created_at: String,
}

/// The columns an [`Evaluation`] is read from.
macro_rules! columns {
    () => {
        "id, report, created_at"
    };
}

/// Stores a report of the robot.
pub async fn insert(
    conn: &mut Connection,
    robot_id: i64,
    report: &serde_json::Value,
) -> Result<Evaluation, sqlx::Error> {
    sqlx::query_as(concat!(
        "INSERT INTO evaluations (robot_id, report) VALUES ($1, $2) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(json_text(report))
    .fetch_one(conn)
    .await
}

/// The robot's report with this id.
pub async fn find(
    conn: &mut Connection,
    robot_id: i64,
    id: i64,
) -> Result<Option<Evaluation>, sqlx::Error> {
    sqlx::query_as(concat!(
        "SELECT ",
        columns!(),
        " FROM evaluations WHERE robot_id = $1 AND id = $2"
    ))
    .bind(robot_id)
    .bind(id)
    .fetch_optional(conn)
    .await
}

/// A page of the robot's reports in creation (id) order.
pub async fn list(
    conn: &mut Connection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Evaluation>, sqlx::Error> {
    super::robot_page(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM evaluations WHERE robot_id = $1 AND id > $2 ORDER BY id LIMIT $3"
        ),
        robot_id,
        after,
        limit,
        |e: &Evaluation| e.id,
    )
    .await
}

/// The robot's `limit` latest reports, newest first.
pub async fn latest(
    conn: &mut Connection,
    robot_id: i64,
    limit: u32,
) -> Result<Vec<Evaluation>, sqlx::Error> {
    super::robot_latest(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM evaluations WHERE robot_id = $1 ORDER BY id DESC LIMIT $2"
        ),
        robot_id,
        limit,
    )
    .await
}
