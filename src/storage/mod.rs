//! Storage through sqlx on either backend, chosen at start-up by [`Location`]: an embedded
//! SQLite file (the default) or a PostgreSQL database that several processes share (API
//! replicas and `profeasm worker`s). Both run the same queries through sqlx's `Any` driver,
//! written once with `$N` parameters, which both engines accept; where their SQL differs (the
//! clock, JSON functions, `FOR UPDATE SKIP LOCKED`) a query is written with the `sql!` macro and picks
//! its dialect at run time. Each backend has its own embedded migrations
//! (`migrations/sqlite`, `migrations/postgres`) that leave the same tables and rules.
//!
//! This module owns connection setup, migrations and transaction kinds; one module of named
//! queries per table follows. Use cases (`crate::app`) own transaction boundaries; query
//! functions take a connection (or transaction) so several of them can share one.
//!
//! Rows decode through `#[derive(sqlx::FromRow)]`: enum and name columns through their
//! `TryFrom<String>`, JSON TEXT columns through `JsonText`. Where a public type does not map
//! field for field (a recording's key, sample blobs), a private row struct derives `FromRow`
//! and one conversion builds the public type.
//!
//! Each enum is spelled once in Rust (`profeasm_core::domain`): queries bind the values they
//! compare with or set (`.bind(JobStatus::Running.as_str())`) rather than quoting them, and a
//! test holds every `CHECK (<column> IN (...))` list of both schemas equal to the Rust enum
//! the column stores.
//!
//! Each table's SQL lives in its own module, which queries no other table except where a join
//! is the point: [`recordings`] joins `primitives` to show and filter keys by primitive name.

#![warn(missing_docs)]

/// SQL written once for both backends: string literals, `[macro!()]` groups that expand to
/// literals, `{macro!()}` groups whose macro takes the dialect (`sqlite` or `postgres`) as its
/// first argument, and these dialect words, which become each backend's spelling:
/// - `NOW`: the current time as the schema's timestamps spell it (RFC 3339, UTC, ms);
/// - `NOW_MS`: the current time in unix milliseconds (the database's clock, which every
///   process sharing the database compares with);
/// - `SKIP_LOCKED`: on PostgreSQL, `FOR UPDATE SKIP LOCKED` (a claim passes over rows
///   another transaction is claiming); nothing on SQLite, whose writers are serialized;
/// - `JSON_ARRAY`: the function that builds a JSON array of its arguments.
///
/// Gives a [`Dialects`].
macro_rules! sql {
    (@sqlite NOW) => { "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')" };
    (@postgres NOW) => { "profeasm_now()" };
    (@sqlite NOW_MS) => { "CAST((julianday('now') - 2440587.5) * 86400000 AS INTEGER)" };
    (@postgres NOW_MS) => { "profeasm_now_ms()" };
    (@sqlite SKIP_LOCKED) => { "" };
    (@postgres SKIP_LOCKED) => { " FOR UPDATE SKIP LOCKED" };
    (@sqlite JSON_ARRAY) => { "json_array" };
    (@postgres JSON_ARRAY) => { "json_build_array" };
    (@$dialect:ident [$($expansion:tt)*]) => { $($expansion)* };
    (@$dialect:ident {$name:ident!($($args:tt)*)}) => { $name!($dialect $($args)*) };
    (@$dialect:ident $literal:literal) => { $literal };
    ($($part:tt)*) => {
        $crate::storage::Dialects {
            sqlite: concat!($(sql!(@sqlite $part)),*),
            postgres: concat!($(sql!(@postgres $part)),*),
        }
    };
}

mod columns;
pub mod evaluations;
pub mod experiments;
pub mod idempotency;
pub mod jobs;
pub mod leases;
mod open;
pub mod primitives;
pub mod recordings;
pub mod robots;
pub mod trials;

pub(crate) use columns::{Flag, JsonText, json_text};
pub use open::{Location, OpenError, OpenOptions, SessionLimits, open, open_with};
use sqlx::any::{AnyArguments, AnyRow};
use sqlx::migrate::Migrator;
use sqlx::query::QueryAs;
use sqlx::{Any, FromRow, Transaction};
use std::time::Duration;

/// A pool of connections to either backend.
pub type Pool = sqlx::AnyPool;
/// One connection (or, through `&mut *tx`, a transaction) to either backend.
pub type Connection = sqlx::AnyConnection;
/// A transaction on either backend.
pub type Tx = Transaction<'static, Any>;

/// The SQLite schema migrations in `migrations/sqlite/`, embedded at build time. Databases in
/// the field have applied them, so an applied file never changes (sqlx checks their checksums).
pub static SQLITE_MIGRATIONS: Migrator = sqlx::migrate!("migrations/sqlite");

/// The PostgreSQL schema migrations in `migrations/postgres/`, embedded at build time; they
/// leave the same tables, columns and rules as [`SQLITE_MIGRATIONS`].
pub static POSTGRES_MIGRATIONS: Migrator = sqlx::migrate!("migrations/postgres");

/// Which engine a database runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Backend {
    /// An embedded SQLite file.
    Sqlite,
    /// A PostgreSQL server.
    Postgres,
}

impl Backend {
    /// The engine behind a connection.
    pub fn of(conn: &Connection) -> Self {
        Self::named(conn.backend_name())
    }

    /// The engine behind a pool.
    pub fn of_pool(pool: &Pool) -> Self {
        match pool.connect_options().database_url.scheme() {
            "postgres" | "postgresql" => Backend::Postgres,
            _ => Backend::Sqlite,
        }
    }

    fn named(name: &str) -> Self {
        if name == <sqlx::Postgres as sqlx::Database>::NAME {
            Backend::Postgres
        } else {
            Backend::Sqlite
        }
    }

    /// This backend's migrations.
    pub fn migrations(self) -> &'static Migrator {
        match self {
            Backend::Sqlite => &SQLITE_MIGRATIONS,
            Backend::Postgres => &POSTGRES_MIGRATIONS,
        }
    }
}

/// A query's SQL in each backend's dialect (as the `sql!` macro of this module writes it).
#[derive(Debug, Clone, Copy)]
pub struct Dialects {
    /// For SQLite.
    pub sqlite: &'static str,
    /// For PostgreSQL.
    pub postgres: &'static str,
}

impl Dialects {
    /// The SQL for the connection's backend.
    pub fn of(&self, conn: &Connection) -> &'static str {
        match Backend::of(conn) {
            Backend::Sqlite => self.sqlite,
            Backend::Postgres => self.postgres,
        }
    }
}

/// Whether the database failed because its disk is full: SQLite's SQLITE_FULL (and its
/// extended codes), or PostgreSQL's `disk_full` (SQLSTATE 53100).
pub fn is_disk_full(error: &sqlx::Error) -> bool {
    let Some(database_error) = error.as_database_error() else {
        return false;
    };
    if database_error
        .try_downcast_ref::<sqlx::postgres::PgDatabaseError>()
        .is_some()
    {
        return database_error.code().as_deref() == Some("53100");
    }
    sqlite_code(error).is_some_and(|code| code.parse::<i64>().is_ok_and(|c| c & 0xff == 13))
}

/// Whether the failure may pass if the same work is tried again later, unchanged: the
/// connection was lost or could not be had, the disk is full, a lock or statement timed out,
/// the server is shutting down or starting, or a transaction lost a serialization race.
/// Anything else (a constraint, a syntax error, a decoding bug) fails the same way again.
pub fn is_transient(error: &sqlx::Error) -> bool {
    match error {
        sqlx::Error::Io(_) | sqlx::Error::PoolTimedOut | sqlx::Error::Tls(_) => true,
        sqlx::Error::Database(database_error) => {
            if database_error
                .try_downcast_ref::<sqlx::postgres::PgDatabaseError>()
                .is_some()
            {
                // SQLSTATE classes 08 (connection), 53 (resources) and 57 (operator
                // intervention: statement_timeout's 57014, shutdowns), lock_timeout (55P03),
                // the idle-in-transaction timeout (25P03), serialization and deadlock (40xxx).
                let code = database_error.code().unwrap_or_default();
                ["08", "53", "57", "40"]
                    .iter()
                    .any(|class| code.starts_with(class))
                    || code == "55P03"
                    || code == "25P03"
            } else {
                // SQLITE_BUSY, SQLITE_LOCKED, SQLITE_IOERR, SQLITE_FULL, SQLITE_PROTOCOL.
                sqlite_code(error).is_some_and(|code| {
                    code.parse::<i64>()
                        .is_ok_and(|c| matches!(c & 0xff, 5 | 6 | 10 | 13 | 15))
                })
            }
        }
        _ => false,
    }
}

/// SQLite's result code of a database error; None for other errors and other backends.
fn sqlite_code(error: &sqlx::Error) -> Option<String> {
    error
        .as_database_error()
        .filter(|e| e.try_downcast_ref::<sqlx::sqlite::SqliteError>().is_some())
        .and_then(|e| e.code())
        .map(|code| code.into_owned())
}

/// Whether the database takes writes and has every migration of this build applied, none
/// failed. The write is real: a transaction that takes the write lock as a use case's does
/// ([`begin_write`]), rewrites a row of the migration table with the values it has and
/// commits, all within [`READINESS_WRITE_TIMEOUT`]. So a read-only server, a full disk or a
/// write lock that a stalled transaction holds all read as not writable.
pub async fn readiness(pool: &Pool) -> Result<Readiness, sqlx::Error> {
    let backend = Backend::of_pool(pool);
    let writable = match tokio::time::timeout(READINESS_WRITE_TIMEOUT, write_probe(pool)).await {
        Ok(Ok(())) => true,
        Ok(Err(error)) => {
            tracing::warn!(%error, "the readiness check could not write");
            false
        }
        Err(_) => {
            tracing::warn!(
                seconds = READINESS_WRITE_TIMEOUT.as_secs_f64(),
                "the readiness check's write did not finish in time"
            );
            false
        }
    };
    // sqlx declares `success` BOOLEAN, which SQLite keeps as an integer.
    let applied: Vec<(i64, i64)> =
        sqlx::query_as("SELECT version, CAST(success AS INTEGER) FROM _sqlx_migrations")
            .fetch_all(pool)
            .await?;
    let migrations_current = backend
        .migrations()
        .iter()
        .all(|m| applied.iter().any(|&(v, ok)| v == m.version && ok != 0));
    Ok(Readiness {
        writable,
        migrations_current,
    })
}

/// How long the write of [`readiness`] may take: a probe answers quickly or not at all.
pub const READINESS_WRITE_TIMEOUT: Duration = Duration::from_secs(2);

/// The write of [`readiness`]. On PostgreSQL its statements and lock waits are also limited
/// by the server to [`READINESS_WRITE_TIMEOUT`], so one that the client gave up on does not
/// keep waiting there. The migration table is the one table every database of ours has
/// from its start, whatever its version; writing its newest row as it is changes nothing.
async fn write_probe(pool: &Pool) -> Result<(), sqlx::Error> {
    let mut tx = match Backend::of_pool(pool) {
        Backend::Sqlite => pool.begin_with("BEGIN IMMEDIATE").await?,
        Backend::Postgres => {
            let mut tx = pool.begin().await?;
            let limit = format!("{}ms", READINESS_WRITE_TIMEOUT.as_millis());
            sqlx::query(
                "SELECT set_config('statement_timeout', $1, true), set_config('lock_timeout', $1, true)",
            )
            .bind(limit)
            .execute(&mut *tx)
            .await?;
            take_write_lock(&mut tx).await?;
            tx
        }
    };
    sqlx::query(
        "UPDATE _sqlx_migrations SET success = success
         WHERE version = (SELECT MAX(version) FROM _sqlx_migrations)",
    )
    .execute(&mut *tx)
    .await?;
    tx.commit().await
}

/// What [`readiness`] found.
#[derive(Debug, Clone, Copy)]
pub struct Readiness {
    /// The database took a write within [`READINESS_WRITE_TIMEOUT`].
    pub writable: bool,
    /// Every migration of this build is applied.
    pub migrations_current: bool,
}
/// Whether the database answers a trivial query.
pub async fn ping(pool: &Pool) -> Result<(), sqlx::Error> {
    sqlx::query("SELECT 1").execute(pool).await.map(drop)
}

/// The advisory lock (two-key form) every [`begin_write`] takes on PostgreSQL.
const WRITE_LOCK: (i32, i32) = (0x5052_4f46, 1); // "PROF", 1

/// Starts a write transaction of a use case, which is serialized with every other one: SQLite
/// takes its write lock at once (so two writers never deadlock upgrading read locks, and the
/// busy timeout orders them); PostgreSQL takes one transaction-scoped advisory lock, so a
/// use case that reads and then writes (a fill that queues what is not yet queued, a name
/// that must be free) sees no other use case's write in between, as on SQLite. Workers' stores
/// do not take it ([`begin_store`]).
///
/// The wait for the lock is bounded by the session's `lock_timeout` ([`SessionLimits`]), as
/// is every row lock the transaction then waits for while holding it: when a stalled
/// transaction holds a robot's row, the one use case queued on that row gives the write lock
/// up after `lock_timeout` at the latest (with a transient error, 503 for a request), rather
/// than holding every other writer up until the requests time out; the stalled transaction
/// itself is ended by `idle_in_transaction_session_timeout`.
pub async fn begin_write(pool: &Pool) -> Result<Tx, sqlx::Error> {
    match Backend::of_pool(pool) {
        Backend::Sqlite => pool.begin_with("BEGIN IMMEDIATE").await,
        Backend::Postgres => {
            let mut tx = pool.begin().await?;
            take_write_lock(&mut tx).await?;
            Ok(tx)
        }
    }
}

/// Takes the PostgreSQL write lock of [`begin_write`] for the rest of the transaction.
async fn take_write_lock(tx: &mut Tx) -> Result<(), sqlx::Error> {
    sqlx::query("SELECT pg_advisory_xact_lock($1, $2)")
        .bind(WRITE_LOCK.0)
        .bind(WRITE_LOCK.1)
        .execute(&mut **tx)
        .await
        .map(drop)
}

/// Starts the transaction in which a worker stores one iteration and counts it. On SQLite it
/// takes the write lock as [`begin_write`] does; on PostgreSQL it takes no database-wide lock,
/// so workers store in parallel: the job row's lock orders a store against a re-queue or a
/// cancel, and a recording key's lock orders its iteration numbers
/// ([`recordings::insert`]).
pub async fn begin_store(pool: &Pool) -> Result<Tx, sqlx::Error> {
    match Backend::of_pool(pool) {
        Backend::Sqlite => pool.begin_with("BEGIN IMMEDIATE").await,
        Backend::Postgres => pool.begin().await,
    }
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

/// Fetches one page: `query` selects rows in id order and ends in `LIMIT $N`, its last
/// parameter, which this binds to one row more than `limit` (the extra row tells whether more
/// follow).
async fn fetch_page<T>(
    conn: &mut Connection,
    query: QueryAs<'_, Any, T, AnyArguments>,
    limit: u32,
    id: fn(&T) -> i64,
) -> Result<Page<T>, sqlx::Error>
where
    T: for<'r> FromRow<'r, AnyRow> + Send + Unpin,
{
    let rows = query.bind(i64::from(limit) + 1).fetch_all(conn).await?;
    Ok(Page::from_rows(rows, limit, id))
}

/// One page of a robot's rows: `sql` selects them ordered by id, with the parameters
/// (robot id, after id, limit).
async fn robot_page<T>(
    conn: &mut Connection,
    sql: &'static str,
    robot_id: i64,
    after: i64,
    limit: u32,
    id: fn(&T) -> i64,
) -> Result<Page<T>, sqlx::Error>
where
    T: for<'r> FromRow<'r, AnyRow> + Send + Unpin,
{
    let query = sqlx::query_as(sql).bind(robot_id).bind(after);
    fetch_page(conn, query, limit, id).await
}

/// The robot's latest rows, newest first: `sql` selects them by robot id (`$1`) in
/// descending id order, and ends in `LIMIT $2`.
async fn robot_latest<T>(
    conn: &mut Connection,
    sql: &'static str,
    robot_id: i64,
    limit: u32,
) -> Result<Vec<T>, sqlx::Error>
where
    T: for<'r> FromRow<'r, AnyRow> + Send + Unpin,
{
    sqlx::query_as(sql)
        .bind(robot_id)
        .bind(i64::from(limit))
        .fetch_all(conn)
        .await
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

/// A migrated in-memory SQLite database, for the storage modules' tests.
#[cfg(test)]
pub(crate) async fn in_memory() -> Connection {
    use sqlx::Connection as _;
    sqlx::any::install_default_drivers();
    let mut conn = Connection::connect("sqlite::memory:").await.unwrap();
    SQLITE_MIGRATIONS.run(&mut conn).await.unwrap();
    conn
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
