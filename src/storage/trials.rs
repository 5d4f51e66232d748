//! Trials: the `trials` table, the true outcome of executing a whole sequence, simulated or
//! recorded on a robot, with its body angles when it has them.

use super::{AngleBlobs, Connection, Flag, JsonText, Page, encode_samples, json_text};
use profeasm_core::domain::{Name, Source};

/// A stored trial, without its body angles.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct Trial {
    /// The row id, which addresses the trial.
    pub id: i64,
    /// The primitives executed, in order.
    #[sqlx(try_from = "JsonText")]
    pub sequence: Vec<Name>,
    /// Whether the robot fell.
    #[sqlx(try_from = "Flag")]
    pub fell: bool,
    /// When it fell, seconds into the sequence, if known.
    pub fall_time_s: Option<f64>,
    /// Uploaded (recorded on a robot) or simulated.
    #[sqlx(try_from = "String")]
    pub source: Source,
    /// The simulation seed of a simulated trial.
    pub seed: Option<i64>,
    /// The job that simulated it, while that job is kept.
    pub job_id: Option<i64>,
    /// The rate of the body angles, when the trial has them.
    pub sample_rate_hz: Option<f64>,
    /// How many samples each body angle has, when the trial has them.
    pub samples: Option<i64>,
    /// When the trial was stored (RFC 3339, UTC).
    pub created_at: String,
}

/// A trial's body angles, when it has them.
#[derive(Debug, Clone)]
pub struct Angles {
    /// The rate of the samples.
    pub sample_rate_hz: f64,
    /// AngleX (roll) at each sample.
    pub angle_x: Vec<f64>,
    /// AngleY (pitch) at each sample.
    pub angle_y: Vec<f64>,
}

/// Body angles to store with a new trial, borrowed from whoever recorded them.
#[derive(Debug, Clone, Copy)]
pub struct NewAngles<'a> {
    /// As [`Angles::sample_rate_hz`].
    pub sample_rate_hz: f64,
    /// As [`Angles::angle_x`]; as many samples as `angle_y`.
    pub angle_x: &'a [f64],
    /// As [`Angles::angle_y`].
    pub angle_y: &'a [f64],
}

/// What a new trial holds.
pub struct NewTrial<'a> {
    /// As [`Trial::sequence`].
    pub sequence: &'a [Name],
    /// As [`Trial::fell`].
    pub fell: bool,
    /// As [`Trial::fall_time_s`].
    pub fall_time_s: Option<f64>,
    /// As [`Trial::source`].
    pub source: Source,
    /// As [`Trial::seed`].
    pub seed: Option<i64>,
    /// As [`Trial::job_id`].
    pub job_id: Option<i64>,
    /// The body angles, if any were recorded.
    pub angles: Option<NewAngles<'a>>,
}

/// The columns a [`Trial`] is read from.
macro_rules! columns {
    () => {
        "id, sequence, fell, fall_time_s, source, seed, job_id, sample_rate_hz, samples, created_at"
    };
}

/// A trial with its sample blobs, which are NULL together when it has no body angles.
#[derive(sqlx::FromRow)]
struct TrialRow {
    #[sqlx(flatten)]
    trial: Trial,
    angle_x: Option<Vec<u8>>,
    angle_y: Option<Vec<u8>>,
}

impl TryFrom<TrialRow> for (Trial, Option<Angles>) {
    type Error = sqlx::Error;

    fn try_from(row: TrialRow) -> Result<Self, sqlx::Error> {
        let angles = match (row.trial.sample_rate_hz, row.angle_x, row.angle_y) {
            (Some(sample_rate_hz), Some(angle_x), Some(angle_y)) => {
                let (angle_x, angle_y) = AngleBlobs { angle_x, angle_y }.decode()?;
                Some(Angles {
                    sample_rate_hz,
                    angle_x,
                    angle_y,
                })
            }
            _ => None,
        };
        Ok((row.trial, angles))
    }
}

/// Stores a trial of the robot.
pub async fn insert(
    conn: &mut Connection,
    robot_id: i64,
    trial: &NewTrial<'_>,
) -> Result<Trial, sqlx::Error> {
    let angles = trial.angles;
    sqlx::query_as(concat!(
        "INSERT INTO trials (robot_id, sequence, fell, fall_time_s, source, seed, job_id, sample_rate_hz, samples, angle_x, angle_y)
         VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11) RETURNING ",
        columns!()
    ))
    .bind(robot_id)
    .bind(json_text(&trial.sequence))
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
    .await
}

/// The robot's trial with this id, with its body angles when it has them.
pub async fn find(
    conn: &mut Connection,
    robot_id: i64,
    id: i64,
) -> Result<Option<(Trial, Option<Angles>)>, sqlx::Error> {
    sqlx::query_as::<_, TrialRow>(concat!(
        "SELECT ",
        columns!(),
        ", angle_x, angle_y FROM trials WHERE robot_id = $1 AND id = $2"
    ))
    .bind(robot_id)
    .bind(id)
    .fetch_optional(conn)
    .await?
    .map(TryFrom::try_from)
    .transpose()
}

/// A page of the robot's trials (without body angles) in creation (id) order.
pub async fn list(
    conn: &mut Connection,
    robot_id: i64,
    after: i64,
    limit: u32,
) -> Result<Page<Trial>, sqlx::Error> {
    super::robot_page(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM trials WHERE robot_id = $1 AND id > $2 ORDER BY id LIMIT $3"
        ),
        robot_id,
        after,
        limit,
        |t: &Trial| t.id,
    )
    .await
}

/// The robot's `limit` latest trials (without body angles), newest first.
pub async fn latest(
    conn: &mut Connection,
    robot_id: i64,
    limit: u32,
) -> Result<Vec<Trial>, sqlx::Error> {
    super::robot_latest(
        conn,
        concat!(
            "SELECT ",
            columns!(),
            " FROM trials WHERE robot_id = $1 ORDER BY id DESC LIMIT $2"
        ),
        robot_id,
        limit,
    )
    .await
}

/// How many trials the robot has, and how many of them fell.
pub async fn tally(conn: &mut Connection, robot_id: i64) -> Result<(i64, i64), sqlx::Error> {
    sqlx::query_as(
        "SELECT COUNT(*), COUNT(CASE WHEN fell = 1 THEN 1 END) FROM trials WHERE robot_id = $1",
    )
    .bind(robot_id)
    .fetch_one(conn)
    .await
}

/// Every trial of the robot (without body angles), in creation order.
pub async fn all(conn: &mut Connection, robot_id: i64) -> Result<Vec<Trial>, sqlx::Error> {
    Ok(list(conn, robot_id, 0, u32::MAX - 1).await?.items)
}

/// How often one sequence was tried, and how often it fell.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct SequenceRuns {
    /// The primitives executed, in order.
    #[sqlx(try_from = "JsonText")]
    pub sequence: Vec<Name>,
    /// Its trials.
    pub runs: i64,
    /// Those that fell.
    pub fell: i64,
}

/// Per distinct sequence the robot tried (every source): its trials and falls.
pub async fn runs_by_sequence(
    conn: &mut Connection,
    robot_id: i64,
) -> Result<Vec<SequenceRuns>, sqlx::Error> {
    sqlx::query_as(
        "SELECT sequence, COUNT(*) AS runs, COUNT(CASE WHEN fell = 1 THEN 1 END) AS fell \
         FROM trials WHERE robot_id = $1 GROUP BY sequence ORDER BY sequence",
    )
    .bind(robot_id)
    .fetch_all(conn)
    .await
}
