//! Recordings: the `recordings` table, the body angles of each execution of a key (a single
//! or start_single primitive, or an interpolation between two), numbered by iteration.
//!
//! A row stores its key as `kind` and primitive row ids (`primitive_id`, or `from_id` and
//! `to_id`). Summaries join `primitives`, the one other table read here, because showing and
//! filtering keys by primitive name is the point of those queries.

use super::{AngleBlobs, Backend, Connection, Dialects, Page, encode_samples, json_text};
use profeasm_core::domain::{Axis, RecordingKey, RecordingKind, Source};
use serde::de::DeserializeOwned;
use std::collections::HashMap;

/// A recording without its samples, as lists show it.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct Summary {
    /// The row id, which addresses the recording.
    pub id: i64,
    /// What it is a recording of, by primitive name.
    #[sqlx(flatten, try_from = "KeyColumns")]
    pub key: RecordingKey,
    /// Its number among the recordings of its key, from 1.
    pub iteration: i64,
    /// The rate of its samples.
    pub sample_rate_hz: f64,
    /// How many samples each body angle has.
    pub samples: i64,
    /// Uploaded or simulated.
    #[sqlx(try_from = "String")]
    pub source: Source,
    /// The simulation seed of a simulated recording.
    pub seed: Option<i64>,
    /// When the recording was stored (RFC 3339, UTC).
    pub created_at: String,
}

/// A recording with its samples.
#[derive(Debug, Clone)]
pub struct Recording {
    /// Everything but the samples.
    pub summary: Summary,
    /// AngleX (roll) at each sample, bit for bit as uploaded or simulated.
    pub angle_x: Vec<f64>,
    /// AngleY (pitch) at each sample.
    pub angle_y: Vec<f64>,
}

/// The samples of one recording, addressed by primitive row ids, for prediction.
#[derive(Debug, Clone)]
pub struct KeyedSamples {
    /// The recording's row id.
    pub id: i64,
    /// What it is a recording of, by primitive row id.
    pub key: RecordingKey<i64>,
    /// As [`Recording::angle_x`].
    pub angle_x: Vec<f64>,
    /// As [`Recording::angle_y`].
    pub angle_y: Vec<f64>,
}

/// Optional filters of a recording list, all of which must match.
#[derive(Debug, Default)]
pub struct Filter<'a> {
    /// The recording kind.
    pub kind: Option<RecordingKind>,
    /// The primitive of a single or start_single recording, by name.
    pub primitive: Option<&'a str>,
    /// The first primitive of an interpolation, by name.
    pub from: Option<&'a str>,
    /// The second primitive of an interpolation, by name.
    pub to: Option<&'a str>,
}

/// What a new recording holds.
pub struct NewRecording<'a> {
    /// What it is a recording of, by primitive row id.
    pub key: RecordingKey<i64>,
    /// As [`Summary::sample_rate_hz`].
    pub sample_rate_hz: f64,
    /// As [`Recording::angle_x`]; as many samples as `angle_y`.
    pub angle_x: &'a [f64],
    /// As [`Recording::angle_y`].
    pub angle_y: &'a [f64],
    /// As [`Summary::source`].
    pub source: Source,
    /// The simulation seed of a simulated recording.
    pub seed: Option<i64>,
}

/// A recording's key as `key_columns!` selects it: the kind, and the primitives as one
/// JSON array in the order [`RecordingKey::of`] takes them (`[P]` or `[from, to]`), where `P`
/// is a primitive's row id or, through the join, its name.
#[derive(sqlx::FromRow)]
struct KeyColumns {
    #[sqlx(try_from = "String")]
    kind: RecordingKind,
    primitives: String,
}

impl<P: Clone + DeserializeOwned> TryFrom<KeyColumns> for RecordingKey<P> {
    type Error = String;

    fn try_from(columns: KeyColumns) -> Result<Self, String> {
        let KeyColumns { kind, primitives } = columns;
        let primitives: Vec<P> = serde_json::from_str(&primitives)
            .map_err(|e| format!("a recording key's primitives: {e}"))?;
        RecordingKey::of(kind, &primitives)
            .ok_or_else(|| format!("a {kind} recording of {} primitives", primitives.len()))
    }
}

/// Selects the key of the recording `r` as [`KeyColumns`] reads it, in the dialect, its
/// primitives given by the three SQL expressions for `primitive_id`, `from_id` and `to_id`
/// (the schema's CHECKs make `primitive_id` NULL exactly for interpolations).
macro_rules! key_columns {
    ($dialect:ident, $primitive:literal, $from:literal, $to:literal) => {
        concat!(
            "r.kind, CAST(CASE WHEN r.primitive_id IS NULL THEN ",
            sql!(@$dialect JSON_ARRAY),
            "(",
            $from,
            ", ",
            $to,
            ") ELSE ",
            sql!(@$dialect JSON_ARRAY),
            "(",
            $primitive,
            ") END AS TEXT) AS primitives"
        )
    };
}

/// `key_columns!` by primitive row id.
macro_rules! key_by_id {
    ($dialect:ident) => {
        key_columns!($dialect, "r.primitive_id", "r.from_id", "r.to_id")
    };
}

/// The columns a [`Summary`] is read from, with `with_primitive_names!`.
macro_rules! summary_columns {
    ($dialect:ident) => {
        concat!(
            "SELECT r.id, ",
            key_columns!($dialect, "p.name", "f.name", "t.name"),
            ", r.iteration, r.sample_rate_hz, r.samples, r.source, r.seed, r.created_at "
        )
    };
}

/// The recordings `r` with their primitives `p` (single, start_single), `f` and `t`
/// (interpolation), whose names summaries show and lists filter by.
macro_rules! with_primitive_names {
    () => {
        " FROM recordings r
         LEFT JOIN primitives p ON p.id = r.primitive_id
         LEFT JOIN primitives f ON f.id = r.from_id
         LEFT JOIN primitives t ON t.id = r.to_id "
    };
}

/// The key columns of a recording to store: (primitive_id, from_id, to_id).
fn id_columns(key: &RecordingKey<i64>) -> (Option<i64>, Option<i64>, Option<i64>) {
    match *key {
        RecordingKey::Single { primitive } | RecordingKey::StartSingle { primitive } => {
            (Some(primitive), None, None)
        }
        RecordingKey::Interpolation { from, to } => (None, Some(from), Some(to)),
    }
}

/// A [`Recording`] as a row holds it.
#[derive(sqlx::FromRow)]
struct RecordingRow {
    #[sqlx(flatten)]
    summary: Summary,
    #[sqlx(flatten)]
    angles: AngleBlobs,
}

impl TryFrom<RecordingRow> for Recording {
    type Error = sqlx::Error;

    fn try_from(row: RecordingRow) -> Result<Self, sqlx::Error> {
        let (angle_x, angle_y) = row.angles.decode()?;
        Ok(Recording {
            summary: row.summary,
            angle_x,
            angle_y,
        })
    }
}

/// A recording [`samples_of`] will read: its id, key and length.
#[derive(sqlx::FromRow)]
struct KeyedRef {
    id: i64,
    samples: i64,
    #[sqlx(flatten, try_from = "KeyColumns")]
    key: RecordingKey<i64>,
}

/// The blobs of one recording, by id.
#[derive(sqlx::FromRow)]
struct BlobRow {
    id: i64,
    #[sqlx(flatten)]
    angles: AngleBlobs,
}

/// How many recordings a key has.
#[derive(sqlx::FromRow)]
struct KeyCount {
    #[sqlx(flatten, try_from = "KeyColumns")]
    key: RecordingKey<i64>,
    n: i64,
}

/// Stores a recording as the next iteration of its key and returns (id, iteration). On SQLite
/// the caller's transaction holds the write lock, so the numbering cannot race; on PostgreSQL
/// the insert first takes the key's transaction-scoped advisory lock, so two transactions
/// storing iterations of one key number them one after the other.
pub async fn insert(
    conn: &mut Connection,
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
    let (primitive, from, to) = id_columns(&key);
    if Backend::of(conn) == Backend::Postgres {
        sqlx::query("SELECT pg_advisory_xact_lock(hashtextextended($1, 0))")
            .bind(json_text(&(
                robot_id,
                key.kind().as_str(),
                primitive,
                from,
                to,
            )))
            .execute(&mut *conn)
            .await?;
    }
    sqlx::query_as(
        "INSERT INTO recordings
             (robot_id, kind, primitive_id, from_id, to_id, iteration, sample_rate_hz, samples, angle_x, angle_y, source, seed)
         SELECT $1, $2, $3, $4, $5, coalesce(max(iteration), 0) + 1, $6, $7, $8, $9, $10, $11
         FROM recordings
         WHERE robot_id = $1 AND kind = $2 AND coalesce(primitive_id, 0) = coalesce($3, 0)
           AND coalesce(from_id, 0) = coalesce($4, 0) AND coalesce(to_id, 0) = coalesce($5, 0)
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
    .await
}

/// The robot's recording with this id, with its samples.
pub async fn find(
    conn: &mut Connection,
    robot_id: i64,
    id: i64,
) -> Result<Option<Recording>, sqlx::Error> {
    let sql = sql!(
        {summary_columns!()} ", r.angle_x, r.angle_y" [with_primitive_names!()]
        "WHERE r.robot_id = $1 AND r.id = $2"
    );
    sqlx::query_as::<_, RecordingRow>(sql.of(conn))
        .bind(robot_id)
        .bind(id)
        .fetch_optional(conn)
        .await?
        .map(Recording::try_from)
        .transpose()
}

/// A page of the robot's recordings that match the filter, in creation (id) order.
pub async fn list(
    conn: &mut Connection,
    robot_id: i64,
    filter: &Filter<'_>,
    after: i64,
    limit: u32,
) -> Result<Page<Summary>, sqlx::Error> {
    let sql = sql!(
        {summary_columns!()} [with_primitive_names!()]
        "WHERE r.robot_id = $1 AND r.id > $2
           AND ($3 IS NULL OR r.kind = $3) AND ($4 IS NULL OR p.name = $4)
           AND ($5 IS NULL OR f.name = $5) AND ($6 IS NULL OR t.name = $6)
         ORDER BY r.id LIMIT $7"
    );
    let query = sqlx::query_as(sql.of(conn))
        .bind(robot_id)
        .bind(after)
        .bind(filter.kind.map(RecordingKind::as_str))
        .bind(filter.primitive)
        .bind(filter.from)
        .bind(filter.to);
    super::fetch_page(conn, query, limit, |s: &Summary| s.id).await
}

/// Deletes one recording; false when the robot has no recording with that id.
pub async fn delete(conn: &mut Connection, robot_id: i64, id: i64) -> Result<bool, sqlx::Error> {
    let done = sqlx::query("DELETE FROM recordings WHERE robot_id = $1 AND id = $2")
        .bind(robot_id)
        .bind(id)
        .execute(conn)
        .await?;
    Ok(done.rows_affected() > 0)
}

/// How many iterations each recorded key has.
pub async fn counts(
    conn: &mut Connection,
    robot_id: i64,
) -> Result<Vec<(RecordingKey<i64>, i64)>, sqlx::Error> {
    let sql = sql!(
        "SELECT " {key_by_id!()} ", count(*) AS n FROM recordings r
         WHERE r.robot_id = $1 GROUP BY r.kind, r.primitive_id, r.from_id, r.to_id"
    );
    let counts: Vec<KeyCount> = sqlx::query_as(sql.of(conn))
        .bind(robot_id)
        .fetch_all(conn)
        .await?;
    Ok(counts.into_iter().map(|c| (c.key, c.n)).collect())
}

/// The most iterations any one recording key of the robot has (0 without recordings): what
/// sizes the ensemble of every prediction on its library, whatever keys a batch reads.
pub async fn most_iterations(conn: &mut Connection, robot_id: i64) -> Result<i64, sqlx::Error> {
    let (most,): (Option<i64>,) = sqlx::query_as(
        "SELECT MAX(n) FROM (SELECT count(*) AS n FROM recordings
         WHERE robot_id = $1 GROUP BY kind, primitive_id, from_id, to_id) AS per_key",
    )
    .bind(robot_id)
    .fetch_one(conn)
    .await?;
    Ok(most.unwrap_or(0))
}

/// The samples of every recording of the given keys, iterations of a key in iteration order.
/// The keys travel as one JSON parameter and the join walks the key index, so only the rows
/// asked for are read, however large the robot's library is.
///
/// Only the axes asked for are read (the other comes back empty), and the blobs are read in
/// chunks of at most 2,000,000 samples, so a large batch holds its decoded
/// samples and one chunk of raw blobs, not every raw blob as well.
pub async fn samples_of(
    conn: &mut Connection,
    robot_id: i64,
    keys: &[RecordingKey<i64>],
    axes: Axes,
) -> Result<Vec<KeyedSamples>, sqlx::Error> {
    // Each key as [kind, primitive_id, from_id, to_id], a missing id as 0 (as the index has it).
    let wanted: Vec<(&str, i64, i64, i64)> = keys
        .iter()
        .map(|key| {
            let (primitive, from, to) = id_columns(key);
            (
                key.kind().as_str(),
                primitive.unwrap_or(0),
                from.unwrap_or(0),
                to.unwrap_or(0),
            )
        })
        .collect();
    // One read transaction: the blobs come from the same snapshot as the list of them
    // (PostgreSQL takes a new snapshot per statement unless asked for repeatable reads).
    let backend = Backend::of(conn);
    let mut snapshot = sqlx::Connection::begin_with(
        &mut *conn,
        match backend {
            Backend::Sqlite => "BEGIN",
            Backend::Postgres => "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY",
        },
    )
    .await?;
    let keys_sql = Dialects {
        // CROSS JOIN: SQLite then keeps the key list outermost and looks each key up in the
        // index. Left to itself it may guess json_each small, scan it once per recording,
        // and take seconds for a few thousand keys.
        sqlite: concat!(
            "SELECT r.id, r.samples, ",
            key_by_id!(sqlite),
            " FROM json_each($2) k
             CROSS JOIN recordings r
               ON r.robot_id = $1
              AND r.kind = json_extract(k.value, '$[0]')
              AND coalesce(r.primitive_id, 0) = json_extract(k.value, '$[1]')
              AND coalesce(r.from_id, 0) = json_extract(k.value, '$[2]')
              AND coalesce(r.to_id, 0) = json_extract(k.value, '$[3]')
             ORDER BY r.iteration, r.id"
        ),
        postgres: concat!(
            "SELECT r.id, r.samples, ",
            key_by_id!(postgres),
            " FROM json_array_elements(CAST($2 AS JSON)) AS k (value)
             JOIN recordings r
               ON r.robot_id = $1
              AND r.kind = k.value ->> 0
              AND coalesce(r.primitive_id, 0) = CAST(k.value ->> 1 AS BIGINT)
              AND coalesce(r.from_id, 0) = CAST(k.value ->> 2 AS BIGINT)
              AND coalesce(r.to_id, 0) = CAST(k.value ->> 3 AS BIGINT)
             ORDER BY r.iteration, r.id"
        ),
    };
    let found: Vec<KeyedRef> = sqlx::query_as(keys_sql.of(&snapshot))
        .bind(robot_id)
        .bind(json_text(&wanted))
        .fetch_all(&mut *snapshot)
        .await?;
    // The blobs in chunks of bounded size: the driver buffers a query's rows, so one query for
    // everything would hold every raw blob beside its decoded samples.
    let blobs_sql = Dialects {
        sqlite: "SELECT r.id,
                    CASE WHEN $2 THEN r.angle_x ELSE X'' END AS angle_x,
                    CASE WHEN $3 THEN r.angle_y ELSE X'' END AS angle_y
             FROM json_each($1) j CROSS JOIN recordings r ON r.id = j.value",
        postgres: "SELECT r.id,
                    CASE WHEN $2 THEN r.angle_x ELSE CAST('' AS BYTEA) END AS angle_x,
                    CASE WHEN $3 THEN r.angle_y ELSE CAST('' AS BYTEA) END AS angle_y
             FROM json_array_elements_text(CAST($1 AS JSON)) AS j (value)
             JOIN recordings r ON r.id = CAST(j.value AS BIGINT)",
    }
    .of(&snapshot);
    let mut samples = Vec::with_capacity(found.len());
    for chunk in chunks_of_samples(&found, MAX_SAMPLES_PER_READ) {
        let ids: Vec<i64> = chunk.iter().map(|r| r.id).collect();
        let mut blobs: HashMap<i64, AngleBlobs> = sqlx::query_as::<_, BlobRow>(blobs_sql)
            .bind(json_text(&ids))
            .bind(axes.x)
            .bind(axes.y)
            .fetch_all(&mut *snapshot)
            .await?
            .into_iter()
            .map(|row| (row.id, row.angles))
            .collect();
        for recording in chunk {
            let angles = blobs
                .remove(&recording.id)
                .ok_or(sqlx::Error::RowNotFound)?; // one snapshot: cannot happen
            let (angle_x, angle_y) = angles.decode()?;
            samples.push(KeyedSamples {
                id: recording.id,
                key: recording.key,
                angle_x,
                angle_y,
            });
        }
    }
    snapshot.commit().await?;
    Ok(samples)
}

/// The most samples (per axis) one read of blobs may hold: 16 MB of doubles.
const MAX_SAMPLES_PER_READ: i64 = 2_000_000;

/// Consecutive runs of recordings whose samples add up to at most `most` (a longer recording
/// alone makes a run of its own).
fn chunks_of_samples(recordings: &[KeyedRef], most: i64) -> Vec<&[KeyedRef]> {
    let mut chunks = Vec::new();
    let (mut start, mut total) = (0, 0);
    for (i, recording) in recordings.iter().enumerate() {
        if i > start && total + recording.samples > most {
            chunks.push(&recordings[start..i]);
            (start, total) = (i, 0);
        }
        total += recording.samples;
    }
    if start < recordings.len() {
        chunks.push(&recordings[start..]);
    }
    chunks
}

/// Which body angles [`samples_of`] reads.
#[derive(Debug, Clone, Copy)]
pub struct Axes {
    /// AngleX.
    pub x: bool,
    /// AngleY.
    pub y: bool,
}

impl From<Axis> for Axes {
    fn from(axis: Axis) -> Self {
        Axes {
            x: axis.watches()[0],
            y: axis.watches()[1],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blob_reads_are_chunked_by_samples_and_keep_the_order() {
        let recordings: Vec<KeyedRef> = [5, 5, 3, 12, 1, 1]
            .into_iter()
            .enumerate()
            .map(|(id, samples)| KeyedRef {
                id: id as i64,
                samples,
                key: RecordingKey::Single { primitive: 1 },
            })
            .collect();
        let chunks: Vec<Vec<i64>> = chunks_of_samples(&recordings, 10)
            .into_iter()
            .map(|chunk| chunk.iter().map(|r| r.id).collect())
            .collect();
        // 5+5, then 3 (12 would pass 10), 12 alone, then 1+1.
        assert_eq!(chunks, [vec![0, 1], vec![2], vec![3], vec![4, 5]]);
        assert!(chunks_of_samples(&[], 10).is_empty());
    }
}
