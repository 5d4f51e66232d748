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
pub mod idempotency;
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

/// Why a database file was not opened.
#[derive(Debug, thiserror::Error)]
pub enum OpenError {
    /// SQLite's integrity check found damage.
    #[error(
        "{path} fails SQLite's integrity check ({findings}); restore it from a backup, or start with --skip-integrity-check to serve it anyway"
    )]
    Corrupt {
        /// The file.
        path: String,
        /// What `PRAGMA quick_check` reported, first lines.
        findings: String,
    },
    /// The file holds tables but none of our migration history: another program's database.
    #[error(
        "{path} is a SQLite database of another program (tables {tables}, no profeasm migrations); give a new or a profeasm database"
    )]
    Foreign {
        /// The file.
        path: String,
        /// Some of its tables.
        tables: String,
    },
    /// The file could not be opened, read or migrated.
    #[error(transparent)]
    Database(#[from] sqlx::Error),
    /// Its migrations could not be applied (for example one we do not know was applied).
    #[error(transparent)]
    Migrate(#[from] sqlx::migrate::MigrateError),
}

/// How [`open`] treats an existing file.
#[derive(Debug, Clone, Copy, Default)]
pub struct OpenChecks {
    /// Skip `PRAGMA quick_check`, which reads the whole file (slow on huge ones).
    pub skip_integrity_check: bool,
}

/// Opens (creating if needed), checks and migrates the database file. An existing file must
/// pass SQLite's quick integrity check (unless skipped) and be ours: a file with tables but no
/// migration table is refused, never migrated. Every pooled connection gets the same settings:
/// WAL so readers never block the writer, FULL sync so an acknowledged write survives a crash,
/// a busy timeout so concurrent writers queue instead of failing, and enforced foreign keys so
/// deletes cascade.
pub async fn open_checked(path: &Path, checks: OpenChecks) -> Result<SqlitePool, OpenError> {
    let corrupt = |findings: String| OpenError::Corrupt {
        path: path.display().to_string(),
        findings,
    };
    // SQLITE_CORRUPT, SQLITE_NOTADB: damage that stops SQLite before the check can report it.
    let is_damage =
        |error: &sqlx::Error| sqlite_code(error).is_some_and(|c| c == "11" || c == "26");
    let pool = match connect(path).await {
        Ok(pool) => pool,
        Err(error) if is_damage(&error) => return Err(corrupt(error.to_string())),
        Err(error) => return Err(error.into()),
    };
    if !checks.skip_integrity_check {
        let findings: Vec<String> = match sqlx::query_scalar("PRAGMA quick_check(5)")
            .fetch_all(&pool)
            .await
        {
            Ok(findings) => findings,
            Err(error) if is_damage(&error) => vec![error.to_string()],
            Err(error) => return Err(error.into()),
        };
        if findings != ["ok"] {
            return Err(corrupt(findings.join("; ")));
        }
    }
    let tables: Vec<String> = sqlx::query_scalar(
        "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name",
    )
    .fetch_all(&pool)
    .await?;
    if !tables.is_empty() && !tables.iter().any(|t| t == MIGRATION_TABLE) {
        return Err(OpenError::Foreign {
            path: path.display().to_string(),
            tables: tables
                .iter()
                .take(5)
                .cloned()
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    MIGRATIONS.run(&pool).await?;
    Ok(pool)
}

/// Whether SQLite failed because the disk (or the file-size limit) is full: SQLITE_FULL, its
/// extended codes, or an I/O error writing past the end of the space.
pub fn is_disk_full(error: &sqlx::Error) -> bool {
    sqlite_code(error).is_some_and(|code| code.parse::<i64>().is_ok_and(|c| c & 0xff == 13))
}

/// SQLite's primary result code of a database error.
fn sqlite_code(error: &sqlx::Error) -> Option<String> {
    error
        .as_database_error()
        .and_then(|e| e.code())
        .map(|code| code.into_owned())
}

/// The table in which sqlx records the migrations it applied.
const MIGRATION_TABLE: &str = "_sqlx_migrations";

/// [`open_checked`] with every check.
pub async fn open(path: &Path) -> Result<SqlitePool, OpenError> {
    open_checked(path, OpenChecks::default()).await
}

/// Whether the database takes writes (it takes SQLite's write lock and lets it go) and has
/// every migration of this build applied, none failed.
pub async fn readiness(pool: &SqlitePool) -> Result<Readiness, sqlx::Error> {
    let writable = match pool.begin_with("BEGIN IMMEDIATE").await {
        Ok(tx) => tx.rollback().await.is_ok(),
        Err(_) => false,
    };
    let applied: Vec<(i64, bool)> = sqlx::query_as("SELECT version, success FROM _sqlx_migrations")
        .fetch_all(pool)
        .await?;
    let migrations_current = MIGRATIONS
        .iter()
        .all(|m| applied.iter().any(|&(v, ok)| v == m.version && ok));
    Ok(Readiness {
        writable,
        migrations_current,
    })
}

/// What [`readiness`] found.
#[derive(Debug, Clone, Copy)]
pub struct Readiness {
    /// The write lock could be taken.
    pub writable: bool,
    /// Every migration of this build is applied.
    pub migrations_current: bool,
}

/// A pool over the file with the settings every connection needs.
async fn connect(path: &Path) -> Result<SqlitePool, sqlx::Error> {
    let options = SqliteConnectOptions::new()
        .filename(path)
        .create_if_missing(true)
        .journal_mode(SqliteJournalMode::Wal)
        .synchronous(SqliteSynchronous::Full)
        .busy_timeout(Duration::from_secs(10))
        .foreign_keys(true);
    SqlitePoolOptions::new()
        .max_connections(8)
        .connect_with(options)
        .await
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
