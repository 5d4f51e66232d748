//! SQLite storage through sqlx: connection setup, embedded migrations, and one module of
//! named queries per table. Use cases (`crate::app`) own transaction boundaries; query functions take a
//! connection (or transaction) so several of them can share one.
//!
//! Rows decode through `#[derive(sqlx::FromRow)]`: enum and name columns through their
//! `TryFrom<String>`, JSON TEXT columns with `#[sqlx(json)]`. Where a public type does not map
//! field for field (a recording's key, sample blobs), a private row struct derives `FromRow`
//! and one conversion builds the public type.
//!
//! Each enum is spelled once in Rust (`profeasm_core::domain`): queries bind the values they
//! compare with or set (`.bind(JobStatus::Running.as_str())`) rather than quoting them, and a
//! test holds every `CHECK (<column> IN (...))` list of the migrated schema equal to the Rust
//! enum the column stores.
//!
//! Each table's SQL lives in its own module, which queries no other table except where a join
//! is the point: [`recordings`] joins `primitives` to show and filter keys by primitive name.

#![warn(missing_docs)]

pub mod evaluations;
pub mod jobs;
pub mod primitives;
pub mod recordings;
pub mod robots;
pub mod trials;

use sqlx::query::QueryAs;
use sqlx::sqlite::{
    SqliteArguments, SqliteConnectOptions, SqliteJournalMode, SqlitePoolOptions, SqliteRow,
    SqliteSynchronous,
};
use sqlx::{FromRow, Sqlite, SqliteConnection, SqlitePool, Transaction};
use std::path::Path;
use std::time::Duration;

/// The schema migrations in `migrations/`, embedded at build time. Databases in the field have
/// applied them, so an applied file never changes (sqlx checks their checksums).
pub static MIGRATIONS: sqlx::migrate::Migrator = sqlx::migrate!();

/// Opens (creating if needed) and migrates the database file. Every pooled connection gets the
/// same settings: WAL so readers never block the writer, FULL sync so an acknowledged write
/// survives a crash, a busy timeout so concurrent writers queue instead of failing, and
/// enforced foreign keys so deletes cascade.
pub async fn open(path: &Path) -> Result<SqlitePool, sqlx::Error> {
    let options = SqliteConnectOptions::new()
        .filename(path)
        .create_if_missing(true)
        .journal_mode(SqliteJournalMode::Wal)
        .synchronous(SqliteSynchronous::Full)
        .busy_timeout(Duration::from_secs(10))
        .foreign_keys(true);
    let pool = SqlitePoolOptions::new()
        .max_connections(8)
        .connect_with(options)
        .await?;
    MIGRATIONS.run(&pool).await?;
    Ok(pool)
}

/// Whether the database answers a trivial query.
pub async fn ping(pool: &SqlitePool) -> Result<(), sqlx::Error> {
    sqlx::query("SELECT 1").execute(pool).await.map(drop)
}

/// Starts a write transaction that takes SQLite's write lock at once, so two writers never
/// deadlock upgrading read locks (the busy timeout then orders them).
pub async fn begin_write(pool: &SqlitePool) -> Result<Transaction<'static, Sqlite>, sqlx::Error> {
    pool.begin_with("BEGIN IMMEDIATE").await
}

/// Whether the error is a UNIQUE constraint failing: a name that is taken.
pub fn is_unique_violation(error: &sqlx::Error) -> bool {
    error
        .as_database_error()
        .is_some_and(|e| e.is_unique_violation())
}

/// A page of rows ordered by id: `limit` rows after `after`, and whether more follow.
pub struct Page<T> {
    /// The rows of this page, in id order.
    pub items: Vec<T>,
    /// The cursor of the next page (the last row's id), None when this page is the last.
    pub next_after: Option<i64>,
}

impl<T> Page<T> {
    /// The same page with each row turned into something else.
    pub fn map<U>(self, f: impl FnMut(T) -> U) -> Page<U> {
        Page {
            items: self.items.into_iter().map(f).collect(),
            next_after: self.next_after,
        }
    }

    /// [`Self::map`] for a conversion that can fail.
    pub fn try_map<U, E>(self, f: impl FnMut(T) -> Result<U, E>) -> Result<Page<U>, E> {
        Ok(Page {
            items: self.items.into_iter().map(f).collect::<Result<_, _>>()?,
            next_after: self.next_after,
        })
    }

    /// Builds a page from up to `limit + 1` rows: the extra row only signals that more follow.
    fn from_rows(mut rows: Vec<T>, limit: u32, id: impl Fn(&T) -> i64) -> Self {
        let more = rows.len() > limit as usize;
        rows.truncate(limit as usize);
        let next_after = if more { rows.last().map(id) } else { None };
        Page {
            items: rows,
            next_after,
        }
    }
}

/// Fetches one page: `query` selects rows in id order and ends in `LIMIT ?`, its last
/// parameter, which this binds to one row more than `limit` (the extra row tells whether more
/// follow).
async fn fetch_page<T>(
    conn: &mut SqliteConnection,
    query: QueryAs<'_, Sqlite, T, SqliteArguments>,
    limit: u32,
    id: fn(&T) -> i64,
) -> Result<Page<T>, sqlx::Error>
where
    T: for<'r> FromRow<'r, SqliteRow> + Send + Unpin,
{
    let rows = query.bind(i64::from(limit) + 1).fetch_all(conn).await?;
    Ok(Page::from_rows(rows, limit, id))
}

/// One page of a robot's rows: `sql` selects them ordered by id, with the parameters
/// (robot id, after id, limit).
async fn robot_page<T>(
    conn: &mut SqliteConnection,
    sql: &'static str,
    robot_id: i64,
    after: i64,
    limit: u32,
    id: fn(&T) -> i64,
) -> Result<Page<T>, sqlx::Error>
where
    T: for<'r> FromRow<'r, SqliteRow> + Send + Unpin,
{
    let query = sqlx::query_as(sql).bind(robot_id).bind(after);
    fetch_page(conn, query, limit, id).await
}

/// Body angles as stored: one BLOB of little-endian f64s per angle.
pub(crate) fn encode_samples(samples: &[f64]) -> Vec<u8> {
    samples.iter().flat_map(|s| s.to_le_bytes()).collect()
}

/// The inverse of [`encode_samples`], bit for bit; `column` names the blob in the error.
pub(crate) fn decode_samples(column: &str, bytes: &[u8]) -> Result<Vec<f64>, sqlx::Error> {
    if !bytes.len().is_multiple_of(8) {
        return Err(sqlx::Error::ColumnDecode {
            index: column.to_string(),
            source: "sample blob length is not a multiple of 8".into(),
        });
    }
    Ok(bytes
        .chunks_exact(8)
        .map(|chunk| f64::from_le_bytes(chunk.try_into().expect("chunks of 8")))
        .collect())
}

/// The two sample blobs of a recording or a trial, as a row holds them.
#[derive(FromRow)]
struct AngleBlobs {
    angle_x: Vec<u8>,
    angle_y: Vec<u8>,
}

impl AngleBlobs {
    /// The samples of (angle_x, angle_y).
    fn decode(&self) -> Result<(Vec<f64>, Vec<f64>), sqlx::Error> {
        Ok((
            decode_samples("angle_x", &self.angle_x)?,
            decode_samples("angle_y", &self.angle_y)?,
        ))
    }
}

#[cfg(test)]
mod check_lists;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_round_trip_bit_exactly() {
        let samples = [0.0, -0.0, 1e-300, -1.25, f64::MAX, 0.1 + 0.2];
        let decoded = decode_samples("x", &encode_samples(&samples)).unwrap();
        assert_eq!(
            decoded.iter().map(|s| s.to_bits()).collect::<Vec<_>>(),
            samples.iter().map(|s| s.to_bits()).collect::<Vec<_>>()
        );
        assert!(decode_samples("x", &[0u8; 7]).is_err());
    }
}
