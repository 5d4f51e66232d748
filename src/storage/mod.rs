//! SQLite storage through sqlx: connection setup, embedded migrations, and one module of
//! named queries per table. Handlers own transaction boundaries; query functions take a
//! connection (or transaction) so several of them can share one.

pub mod evaluations;
pub mod jobs;
pub mod primitives;
pub mod recordings;
pub mod robots;
pub mod trials;

use profeasm_core::domain::Name;
use sqlx::sqlite::SqliteRow;
use sqlx::sqlite::{SqliteConnectOptions, SqliteJournalMode, SqlitePoolOptions, SqliteSynchronous};
use sqlx::{Row, Sqlite, SqlitePool, Transaction};
use std::path::Path;
use std::time::Duration;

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

/// Starts a write transaction that takes SQLite's write lock at once, so two writers never
/// deadlock upgrading read locks (the busy timeout then orders them).
pub async fn begin_write(pool: &SqlitePool) -> Result<Transaction<'static, Sqlite>, sqlx::Error> {
    pool.begin_with("BEGIN IMMEDIATE").await
}

pub fn is_unique_violation(error: &sqlx::Error) -> bool {
    error
        .as_database_error()
        .is_some_and(|e| e.is_unique_violation())
}

/// A page of rows ordered by id: `limit` rows after `after`, and whether more follow.
pub struct Page<T> {
    pub items: Vec<T>,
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

/// One page of a robot's rows: `sql` selects them ordered by id, with the parameters
/// (robot id, after id, limit).
async fn robot_page<T>(
    conn: &mut sqlx::SqliteConnection,
    sql: &'static str,
    robot_id: i64,
    after: i64,
    limit: u32,
    from_row: fn(&sqlx::sqlite::SqliteRow) -> Result<T, sqlx::Error>,
    id: fn(&T) -> i64,
) -> Result<Page<T>, sqlx::Error> {
    let rows = sqlx::query(sql)
        .bind(robot_id)
        .bind(after)
        .bind(i64::from(limit) + 1) // the extra row tells whether more follow
        .fetch_all(conn)
        .await?;
    let items = rows.iter().map(from_row).collect::<Result<Vec<_>, _>>()?;
    Ok(Page::from_rows(items, limit, id))
}

fn decode_error(column: &str, message: impl std::fmt::Display) -> sqlx::Error {
    sqlx::Error::ColumnDecode {
        index: column.to_string(),
        source: message.to_string().into(),
    }
}

/// A TEXT column holding JSON (NULL decodes when `T` is an `Option`).
fn json_column<T: serde::de::DeserializeOwned>(
    row: &SqliteRow,
    column: &str,
) -> Result<T, sqlx::Error> {
    let text: Option<String> = row.try_get(column)?;
    serde_json::from_str(text.as_deref().unwrap_or("null")).map_err(|e| decode_error(column, e))
}

/// A TEXT column holding one of a wire enum's spellings, read by its `parse`.
fn enum_column<E>(
    row: &SqliteRow,
    column: &str,
    parse: fn(&str) -> Option<E>,
) -> Result<E, sqlx::Error> {
    let text: String = row.try_get(column)?;
    parse(&text).ok_or_else(|| decode_error(column, text))
}

/// A (possibly NULL) TEXT column holding a robot or primitive name.
fn name_column(row: &SqliteRow, column: &str) -> Result<Option<Name>, sqlx::Error> {
    row.try_get::<Option<String>, _>(column)?
        .map(|n| Name::try_from(n).map_err(|e| decode_error(column, e)))
        .transpose()
}

/// A NOT NULL name column.
fn required_name_column(row: &SqliteRow, column: &str) -> Result<Name, sqlx::Error> {
    name_column(row, column)?.ok_or_else(|| decode_error(column, "NULL"))
}

pub(crate) fn encode_samples(samples: &[f64]) -> Vec<u8> {
    samples.iter().flat_map(|s| s.to_le_bytes()).collect()
}

pub(crate) fn decode_samples(column: &str, bytes: &[u8]) -> Result<Vec<f64>, sqlx::Error> {
    if !bytes.len().is_multiple_of(8) {
        return Err(decode_error(
            column,
            "sample blob length is not a multiple of 8",
        ));
    }
    Ok(bytes
        .chunks_exact(8)
        .map(|chunk| f64::from_le_bytes(chunk.try_into().expect("chunks of 8")))
        .collect())
}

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
