use super::{Page, decode_error, decode_samples, encode_samples, enum_column, name_column};
use profeasm_core::domain::{RecordingKey, RecordingKind, Source};
use sqlx::sqlite::SqliteRow;
use sqlx::{Row, SqliteConnection};

/// A recording without its samples, as lists show it.
#[derive(Debug, Clone)]
pub struct Summary {
    pub id: i64,
    pub key: RecordingKey,
    pub iteration: i64,
    pub sample_rate_hz: f64,
    pub samples: i64,
    pub source: Source,
    /// The simulation seed of a simulated recording.
    pub seed: Option<i64>,
    pub created_at: String,
}

#[derive(Debug, Clone)]
pub struct Recording {
    pub summary: Summary,
    pub angle_x: Vec<f64>,
    pub angle_y: Vec<f64>,
}

/// The samples of one recording, addressed by primitive row ids, for prediction.
#[derive(Debug, Clone)]
pub struct KeyedSamples {
    pub key: RecordingKey<i64>,
    pub angle_x: Vec<f64>,
    pub angle_y: Vec<f64>,
}

/// Optional filters of a recording list, all of which must match.
#[derive(Debug, Default)]
pub struct Filter<'a> {
    pub kind: Option<RecordingKind>,
    pub primitive: Option<&'a str>,
    pub from: Option<&'a str>,
    pub to: Option<&'a str>,
}

/// The key columns of a recording: (primitive_id, from_id, to_id).
fn key_columns(key: &RecordingKey<i64>) -> (Option<i64>, Option<i64>, Option<i64>) {
    match *key {
        RecordingKey::Single { primitive } | RecordingKey::StartSingle { primitive } => {
            (Some(primitive), None, None)
        }
        RecordingKey::Interpolation { from, to } => (None, Some(from), Some(to)),
    }
}

fn key_from_columns<P>(
    kind: &str,
    primitive: Option<P>,
    from: Option<P>,
    to: Option<P>,
) -> Result<RecordingKey<P>, sqlx::Error> {
    let kind = RecordingKind::parse(kind).ok_or_else(|| decode_error("kind", kind))?;
    let missing = || decode_error("kind", format!("{kind} recording without its primitives"));
    Ok(match kind {
        RecordingKind::Single => RecordingKey::Single {
            primitive: primitive.ok_or_else(missing)?,
        },
        RecordingKind::StartSingle => RecordingKey::StartSingle {
            primitive: primitive.ok_or_else(missing)?,
        },
        RecordingKind::Interpolation => RecordingKey::Interpolation {
            from: from.ok_or_else(missing)?,
            to: to.ok_or_else(missing)?,
        },
    })
}

macro_rules! summary_columns {
    () => {
        "SELECT r.id, r.kind, p.name AS primitive, f.name AS from_name, t.name AS to_name, r.iteration,
                r.sample_rate_hz, r.samples, r.source, r.seed, r.created_at "
    };
}

macro_rules! with_primitive_names {
    () => {
        " FROM recordings r
         LEFT JOIN primitives p ON p.id = r.primitive_id
         LEFT JOIN primitives f ON f.id = r.from_id
         LEFT JOIN primitives t ON t.id = r.to_id "
    };
}

fn summary_from_row(row: &SqliteRow) -> Result<Summary, sqlx::Error> {
    let name = |column: &str| name_column(row, column);
    let kind: String = row.try_get("kind")?;
    Ok(Summary {
        id: row.try_get("id")?,
        key: key_from_columns(
            &kind,
            name("primitive")?,
            name("from_name")?,
            name("to_name")?,
        )?,
        iteration: row.try_get("iteration")?,
        sample_rate_hz: row.try_get("sample_rate_hz")?,
        samples: row.try_get("samples")?,
        source: enum_column(row, "source", Source::parse)?,
        seed: row.try_get("seed")?,
        created_at: row.try_get("created_at")?,
    })
}

/// What a new recording holds.
pub struct NewRecording<'a> {
    pub key: RecordingKey<i64>,
    pub sample_rate_hz: f64,
    pub angle_x: &'a [f64],
    pub angle_y: &'a [f64],
    pub source: Source,
    /// The simulation seed of a simulated recording.
    pub seed: Option<i64>,
}

/// Stores a recording as the next iteration of its key and returns (id, iteration). The
/// caller's transaction must hold the write lock so the numbering cannot race.
pub async fn insert(
    conn: &mut SqliteConnection,
    robot_id: i64,
    recording: &NewRecording<'_>,
) -> Result<(i64, i64), sqlx::Error> {
    let NewRecording {
        key,
        sample_rate_hz,
        angle_x,
        angle_y,
        source,
        seed,
    } = *recording;
    debug_assert_eq!(angle_x.len(), angle_y.len());
    let (primitive, from, to) = key_columns(&key);
    let row = sqlx::query(
        "INSERT INTO recordings
             (robot_id, kind, primitive_id, from_id, to_id, iteration, sample_rate_hz, samples, angle_x, angle_y, source, seed)
         SELECT ?1, ?2, ?3, ?4, ?5, coalesce(max(iteration), 0) + 1, ?6, ?7, ?8, ?9, ?10, ?11
         FROM recordings
         WHERE robot_id = ?1 AND kind = ?2 AND primitive_id IS ?3 AND from_id IS ?4 AND to_id IS ?5
         RETURNING id, iteration",
    )
    .bind(robot_id)
    .bind(key.kind().as_str())
    .bind(primitive)
    .bind(from)
    .bind(to)
    .bind(sample_rate_hz)
    .bind(angle_x.len() as i64)
    .bind(encode_samples(angle_x))
    .bind(encode_samples(angle_y))
    .bind(source.as_str())
    .bind(seed)
    .fetch_one(conn)
    .await?;
    Ok((row.try_get("id")?, row.try_get("iteration")?))
}

pub async fn find(
    conn: &mut SqliteConnection,
    robot_id: i64,
    id: i64,
) -> Result<Option<Recording>, sqlx::Error> {
    let Some(row) = sqlx::query(concat!(
        summary_columns!(),
        ", r.angle_x, r.angle_y",
        with_primitive_names!(),
        "WHERE r.robot_id = ? AND r.id = ?"
    ))
    .bind(robot_id)
    .bind(id)
    .fetch_optional(conn)
    .await?
    else {
        return Ok(None);
    };
    Ok(Some(Recording {
        summary: summary_from_row(&row)?,
        angle_x: decode_samples("angle_x", row.try_get("angle_x")?)?,
        angle_y: decode_samples("angle_y", row.try_get("angle_y")?)?,
    }))
}

pub async fn list(
    conn: &mut SqliteConnection,
    robot_id: i64,
    filter: &Filter<'_>,
    after: i64,
    limit: u32,
) -> Result<Page<Summary>, sqlx::Error> {
    let rows = sqlx::query(concat!(
        summary_columns!(),
        with_primitive_names!(),
        "WHERE r.robot_id = ?1 AND r.id > ?2
           AND (?3 IS NULL OR r.kind = ?3) AND (?4 IS NULL OR p.name = ?4)
           AND (?5 IS NULL OR f.name = ?5) AND (?6 IS NULL OR t.name = ?6)
         ORDER BY r.id LIMIT ?7"
    ))
    .bind(robot_id)
    .bind(after)
    .bind(filter.kind.map(RecordingKind::as_str))
    .bind(filter.primitive)
    .bind(filter.from)
    .bind(filter.to)
    .bind(i64::from(limit) + 1)
    .fetch_all(conn)
    .await?;
    let summaries = rows
        .iter()
        .map(summary_from_row)
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Page::from_rows(summaries, limit, |s| s.id))
}

/// Deletes one recording; false when the robot has no recording with that id.
pub async fn delete(
    conn: &mut SqliteConnection,
    robot_id: i64,
    id: i64,
) -> Result<bool, sqlx::Error> {
    let done = sqlx::query("DELETE FROM recordings WHERE robot_id = ? AND id = ?")
        .bind(robot_id)
        .bind(id)
        .execute(conn)
        .await?;
    Ok(done.rows_affected() > 0)
}

/// How many iterations each recorded key has.
pub async fn counts(
    conn: &mut SqliteConnection,
    robot_id: i64,
) -> Result<Vec<(RecordingKey<i64>, i64)>, sqlx::Error> {
    let rows = sqlx::query(
        "SELECT kind, primitive_id, from_id, to_id, count(*) AS n FROM recordings
         WHERE robot_id = ? GROUP BY kind, primitive_id, from_id, to_id",
    )
    .bind(robot_id)
    .fetch_all(conn)
    .await?;
    rows.iter()
        .map(|row| {
            let key = key_from_columns(
                &row.try_get::<String, _>("kind")?,
                row.try_get("primitive_id")?,
                row.try_get("from_id")?,
                row.try_get("to_id")?,
            )?;
            Ok((key, row.try_get("n")?))
        })
        .collect()
}

/// The samples of every recording of the given keys, iterations of a key in iteration order.
/// The keys travel as one JSON parameter and the join walks the key index, so only the rows
/// asked for are read, however large the robot's library is.
pub async fn samples_of(
    conn: &mut SqliteConnection,
    robot_id: i64,
    keys: &[RecordingKey<i64>],
) -> Result<Vec<KeyedSamples>, sqlx::Error> {
    let wanted: Vec<serde_json::Value> = keys
        .iter()
        .map(|key| {
            let (primitive, from, to) = key_columns(key);
            serde_json::json!([
                key.kind().as_str(),
                primitive.unwrap_or(0),
                from.unwrap_or(0),
                to.unwrap_or(0)
            ])
        })
        .collect();
    let rows = sqlx::query(
        "SELECT r.kind, r.primitive_id, r.from_id, r.to_id, r.angle_x, r.angle_y
         FROM json_each(?2) k
         JOIN recordings r
           ON r.robot_id = ?1
          AND r.kind = json_extract(k.value, '$[0]')
          AND coalesce(r.primitive_id, 0) = json_extract(k.value, '$[1]')
          AND coalesce(r.from_id, 0) = json_extract(k.value, '$[2]')
          AND coalesce(r.to_id, 0) = json_extract(k.value, '$[3]')
         ORDER BY r.iteration, r.id",
    )
    .bind(robot_id)
    .bind(serde_json::Value::Array(wanted).to_string())
    .fetch_all(conn)
    .await?;
    rows.iter()
        .map(|row| {
            Ok(KeyedSamples {
                key: key_from_columns(
                    &row.try_get::<String, _>("kind")?,
                    row.try_get("primitive_id")?,
                    row.try_get("from_id")?,
                    row.try_get("to_id")?,
                )?,
                angle_x: decode_samples("angle_x", row.try_get("angle_x")?)?,
                angle_y: decode_samples("angle_y", row.try_get("angle_y")?)?,
            })
        })
        .collect()
}
