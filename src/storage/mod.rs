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
pub mod primitives;
pub mod recordings;
pub mod robots;
pub mod trials;

pub(crate) use columns::{Flag, JsonText, json_text};
use sqlx::any::{AnyArguments, AnyPoolOptions, AnyRow};
use sqlx::migrate::Migrator;
use sqlx::query::QueryAs;
use sqlx::{Any, FromRow, Transaction};
use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;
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

/// Where the data lives, as `--db` / `PROFEASM_DB` give it: a SQLite file (a path, or a
/// `sqlite://` / `sqlite:` URL) or a PostgreSQL database (`postgres://` or `postgresql://`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    /// A SQLite file, created if missing.
    Sqlite(PathBuf),
    /// A PostgreSQL connection URL; the database must exist.
    Postgres(String),
}

impl FromStr for Location {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        if text.starts_with("postgres://") || text.starts_with("postgresql://") {
            return Ok(Location::Postgres(text.to_string()));
        }
        let path = text
            .strip_prefix("sqlite://")
            .or_else(|| text.strip_prefix("sqlite:"))
            .unwrap_or(text);
        if path.is_empty() {
            return Err(format!(
                "{text:?} names no database: give a file path or a postgres:// URL"
            ));
        }
        if path.contains("://") {
            return Err(format!(
                "{text:?} is not a database this service runs on: give a SQLite file path (or sqlite:// URL) or a postgres:// URL"
            ));
        }
        Ok(Location::Sqlite(PathBuf::from(path)))
    }
}

impl From<&Path> for Location {
    fn from(path: &Path) -> Self {
        Location::Sqlite(path.to_path_buf())
    }
}

impl fmt::Display for Location {
    /// The file, or the URL with its password hidden (it goes into logs and errors).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Sqlite(path) => write!(f, "{}", path.display()),
            Location::Postgres(url) => match url::Url::parse(url) {
                Ok(mut parsed) if parsed.password().is_some() => {
                    let _ = parsed.set_password(Some("***"));
                    write!(f, "{parsed}")
                }
                _ => f.write_str(url),
            },
        }
    }
}

/// Why a database was not opened.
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
    /// The database holds tables but none of our migration history: another program's.
    #[error(
        "{path} is a database of another program (tables {tables}, no profeasm migrations); give a new or a profeasm database"
    )]
    Foreign {
        /// The file or URL.
        path: String,
        /// Some of its tables.
        tables: String,
    },
    /// The file is something other than a SQLite database (or a new, empty file).
    #[error("{path} is not a SQLite database but {what}; give a new file or a profeasm database")]
    NotADatabase {
        /// The file.
        path: String,
        /// What it is, as far as its first bytes tell.
        what: String,
    },
    /// The PostgreSQL server could not be reached, or would not let us in, within the wait.
    #[error(
        "cannot connect to PostgreSQL at {server} (after {attempts} attempt(s) in {waited_s} s): {cause}"
    )]
    Unreachable {
        /// `host:port`.
        server: String,
        /// Connection attempts made.
        attempts: u32,
        /// Seconds spent trying.
        waited_s: u64,
        /// The last attempt's failure.
        cause: sqlx::Error,
    },
    /// The database could not be read or migrated.
    #[error(transparent)]
    Database(#[from] sqlx::Error),
    /// Its migrations could not be applied (for example one we do not know was applied).
    #[error(transparent)]
    Migrate(#[from] sqlx::migrate::MigrateError),
}

/// How [`open_with`] opens a database.
#[derive(Debug, Clone, Copy, Default)]
pub struct OpenOptions {
    /// Skip SQLite's `PRAGMA quick_check`, which reads the whole file (slow on huge ones).
    pub skip_integrity_check: bool,
    /// How long to keep trying to reach a PostgreSQL server that does not answer (one attempt
    /// when zero): a fleet started before its database waits for it this long.
    pub wait: Duration,
    /// The limits of every PostgreSQL session.
    pub sessions: SessionLimits,
}

/// Limits that every PostgreSQL session of the pool runs under, so that no statement, lock
/// wait or abandoned transaction holds the fleet up for long: a process frozen inside a
/// transaction (SIGSTOP, a suspended VM) holds its row locks only until the server ends its
/// idle transaction, and every other session gives up waiting for a lock (the write lock of
/// [`begin_write`] included) after `lock_timeout`, failing with a transient error
/// ([`is_transient`]) instead of queueing until the request times out. Sessions also send
/// TCP keepalives from the server's side, so the locks of a client whose host vanished go
/// within about a minute. SQLite has its busy timeout instead.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SessionLimits {
    /// `statement_timeout`: the longest a statement may run, lock waits included. Below the
    /// request timeout, so a request's statement never outlives the request by much.
    pub statement_timeout: Duration,
    /// `lock_timeout`: the longest a statement waits for a row lock or the write lock.
    pub lock_timeout: Duration,
    /// `idle_in_transaction_session_timeout`: a session that leaves its transaction open
    /// without a statement this long is ended, its locks released. Below the job lease, so a
    /// frozen worker's locks are gone before another process takes its jobs over.
    pub idle_in_transaction_timeout: Duration,
}

impl SessionLimits {
    /// The defaults: statements 30 s (half the default request timeout), lock waits 20 s,
    /// idle transactions 10 s (a third of the default lease).
    pub const DEFAULT: SessionLimits = SessionLimits {
        statement_timeout: Duration::from_secs(30),
        lock_timeout: Duration::from_secs(20),
        idle_in_transaction_timeout: Duration::from_secs(10),
    };

    /// The session parameters, as startup options of each connection. The keepalives are
    /// fixed: the first probe after 30 s of silence, then every 10 s, the peer given up after
    /// 3 unanswered.
    fn parameters(&self) -> [(&'static str, u128); 6] {
        [
            ("statement_timeout", self.statement_timeout.as_millis()),
            ("lock_timeout", self.lock_timeout.as_millis()),
            (
                "idle_in_transaction_session_timeout",
                self.idle_in_transaction_timeout.as_millis(),
            ),
            ("tcp_keepalives_idle", 30),
            ("tcp_keepalives_interval", 10),
            ("tcp_keepalives_count", 3),
        ]
    }

    /// The URL with these parameters as `options[NAME]` query pairs (which sqlx's `Any`
    /// driver passes on as startup options), placed before the URL's own query so that a
    /// parameter the URL sets itself wins.
    fn apply(&self, url: &str) -> Result<String, sqlx::Error> {
        let mut parsed = url::Url::parse(url).map_err(|e| sqlx::Error::Configuration(e.into()))?;
        let own: Vec<(String, String)> = parsed.query_pairs().into_owned().collect();
        parsed
            .query_pairs_mut()
            .clear()
            .extend_pairs(
                self.parameters()
                    .iter()
                    .map(|(name, value)| (format!("options[{name}]"), value.to_string())),
            )
            .extend_pairs(own);
        Ok(parsed.into())
    }
}

impl Default for SessionLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Opens (a SQLite file is created if needed), checks and migrates the database. An existing
/// SQLite file must be a SQLite database and pass the quick integrity check (unless skipped);
/// either backend must be ours: a database with tables but no migration table is refused,
/// never migrated.
///
/// SQLite connections all get the same settings: WAL so readers never block the writer, FULL
/// sync so an acknowledged write survives a crash, a busy timeout so concurrent writers queue
/// instead of failing, and enforced foreign keys so deletes cascade. PostgreSQL connections
/// run under `options.sessions`. Several processes may start on one PostgreSQL database at
/// once: sqlx's migrator holds an advisory lock while it migrates.
pub async fn open_with(location: &Location, options: &OpenOptions) -> Result<Pool, OpenError> {
    sqlx::any::install_default_drivers();
    let pool = match location {
        Location::Sqlite(path) => open_sqlite(path, options).await?,
        Location::Postgres(url) => connect_postgres(url, options).await?,
    };
    let backend = Backend::of_pool(&pool);
    let tables: Vec<String> = sqlx::query_scalar(match backend {
        Backend::Sqlite => {
            "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name"
        }
        Backend::Postgres => {
            "SELECT CAST(table_name AS TEXT) FROM information_schema.tables
             WHERE table_schema = current_schema() AND table_type = 'BASE TABLE' ORDER BY 1"
        }
    })
    .fetch_all(&pool)
    .await?;
    if !tables.is_empty() && !tables.iter().any(|t| t == MIGRATION_TABLE) {
        return Err(OpenError::Foreign {
            path: location.to_string(),
            tables: tables
                .iter()
                .take(5)
                .cloned()
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    migrate(&pool, backend).await?;
    Ok(pool)
}

/// Applies the migrations on a connection of their own, taken out of the pool: on PostgreSQL
/// it runs without the session limits, since a migration may rewrite a large table and
/// sqlx's migrator waits for another process's migrations behind its advisory lock.
async fn migrate(pool: &Pool, backend: Backend) -> Result<(), OpenError> {
    let mut conn = pool.acquire().await?.detach();
    if backend == Backend::Postgres {
        sqlx::raw_sql(
            "SET statement_timeout = 0; SET lock_timeout = 0;
             SET idle_in_transaction_session_timeout = 0",
        )
        .execute(&mut conn)
        .await?;
    }
    let migrated = backend.migrations().run(&mut conn).await;
    let _ = sqlx::Connection::close(conn).await;
    Ok(migrated?)
}

/// A pool over the SQLite file, checked for damage unless `checks` skip it.
async fn open_sqlite(path: &Path, options: &OpenOptions) -> Result<Pool, OpenError> {
    if let Some(what) = not_sqlite(path) {
        return Err(OpenError::NotADatabase {
            path: path.display().to_string(),
            what,
        });
    }
    let corrupt = |findings: String| OpenError::Corrupt {
        path: path.display().to_string(),
        findings,
    };
    // SQLITE_CORRUPT, SQLITE_NOTADB: damage that stops SQLite before the check can report it.
    let is_damage =
        |error: &sqlx::Error| sqlite_code(error).is_some_and(|c| c == "11" || c == "26");
    let pool = match connect_sqlite(path).await {
        Ok(pool) => pool,
        Err(error) if is_damage(&error) => return Err(corrupt(error.to_string())),
        Err(error) => return Err(error.into()),
    };
    if !options.skip_integrity_check {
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
    Ok(pool)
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

/// The table in which sqlx records the migrations it applied.
const MIGRATION_TABLE: &str = "_sqlx_migrations";

/// [`open_with`] with every check and the default limits.
pub async fn open(location: &Location) -> Result<Pool, OpenError> {
    open_with(location, &OpenOptions::default()).await
}

/// What the file is when it exists but is neither empty (SQLite makes a new database of an
/// empty file) nor a SQLite database, as its first bytes tell; None otherwise, and when it
/// cannot be read (SQLite then says why).
fn not_sqlite(path: &Path) -> Option<String> {
    use std::io::Read;
    if path.is_dir() {
        return Some("a directory".to_string());
    }
    let mut head = Vec::with_capacity(64);
    std::fs::File::open(path)
        .ok()?
        .take(64)
        .read_to_end(&mut head)
        .ok()?;
    if head.is_empty() || head.starts_with(b"SQLite format 3\0") {
        return None;
    }
    const MAGIC: [(&[u8], &str); 7] = [
        (
            b"\x37\x7f\x06\x82",
            "a SQLite write-ahead log (the database is the file without -wal)",
        ),
        (
            b"\x37\x7f\x06\x83",
            "a SQLite write-ahead log (the database is the file without -wal)",
        ),
        (b"\x1f\x8b", "gzip-compressed data"),
        (b"PK\x03\x04", "a ZIP archive"),
        (b"\x89PNG", "a PNG image"),
        (b"%PDF", "a PDF document"),
        (b"\x7fELF", "an executable (ELF)"),
    ];
    if let Some((_, what)) = MAGIC.iter().find(|(magic, _)| head.starts_with(magic)) {
        return Some(what.to_string());
    }
    let text = String::from_utf8_lossy(&head);
    if text.chars().all(|c| !c.is_control() || c.is_whitespace()) {
        let first_line: String = text.lines().next().unwrap_or("").chars().take(40).collect();
        return Some(format!("text beginning {first_line:?}"));
    }
    let hex: String = head.iter().take(8).map(|b| format!("{b:02x}")).collect();
    Some(format!("data beginning with the bytes {hex}"))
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

/// A pool over the SQLite file with the settings every connection needs. The `Any` driver
/// takes a URL, so the settings the URL cannot carry are applied as each connection opens.
/// One connection is opened alone first: the pool retries a failing connection until its
/// acquire timeout and then reports only that, where the connection's own error says why.
async fn connect_sqlite(path: &Path) -> Result<Pool, sqlx::Error> {
    let url = sqlite_url(path);
    let mut probe = <Connection as sqlx::Connection>::connect(&url).await?;
    let probed = sqlite_settings(&mut probe).await;
    let _ = sqlx::Connection::close(probe).await;
    probed?;
    AnyPoolOptions::new()
        .max_connections(8)
        .after_connect(|conn, _| Box::pin(sqlite_settings(conn)))
        .connect(&url)
        .await
}

/// The pragmas every SQLite connection runs with.
async fn sqlite_settings(conn: &mut Connection) -> Result<(), sqlx::Error> {
    sqlx::raw_sql(
        "PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL;
         PRAGMA busy_timeout = 10000; PRAGMA foreign_keys = ON;",
    )
    .execute(conn)
    .await
    .map(drop)
}

/// The `sqlite://` URL of a file, created if missing; characters that a URL would read as
/// its own (`%`, `?`, `#`) are escaped.
fn sqlite_url(path: &Path) -> String {
    let mut url = String::from("sqlite://");
    for c in path.to_string_lossy().chars() {
        match c {
            '%' => url.push_str("%25"),
            '?' => url.push_str("%3F"),
            '#' => url.push_str("%23"),
            c => url.push(c),
        }
    }
    url.push_str("?mode=rwc");
    url
}

/// A pool over the PostgreSQL database, its sessions under `options.sessions`. Every process
/// of a fleet holds one, so it stays small: use cases hold a connection for one short
/// transaction, a worker's job for a claim, a store or a lease renewal at a time. Ten, or the
/// cores and four more on a larger machine, where a worker runs a job per core. The server
/// is reached first ([`reach_postgres`]), so that a failure says why.
async fn connect_postgres(url: &str, options: &OpenOptions) -> Result<Pool, OpenError> {
    let url = options.sessions.apply(url)?;
    reach_postgres(&url, options.wait).await?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    Ok(AnyPoolOptions::new()
        .max_connections(u32::try_from(cores + 4).unwrap_or(u32::MAX).max(10))
        .acquire_timeout(Duration::from_secs(10))
        .connect(&url)
        .await?)
}

/// How long one connection attempt may take.
const CONNECT_TIMEOUT: Duration = Duration::from_secs(5);

/// Connects once to the server, and again every second while the failure is transient (the
/// server refuses connections, does not answer, is starting) until `wait` has passed; a
/// failure that will not pass (a wrong password, no such database) ends it at once.
async fn reach_postgres(url: &str, wait: Duration) -> Result<(), OpenError> {
    let started = std::time::Instant::now();
    let mut attempts = 0;
    loop {
        attempts += 1;
        let attempt = tokio::time::timeout(
            CONNECT_TIMEOUT,
            <Connection as sqlx::Connection>::connect(url),
        )
        .await;
        let cause = match attempt {
            Ok(Ok(conn)) => {
                let _ = sqlx::Connection::close(conn).await;
                return Ok(());
            }
            Ok(Err(error)) => error,
            Err(_) => sqlx::Error::Io(std::io::Error::new(
                std::io::ErrorKind::TimedOut,
                format!("no answer within {} s", CONNECT_TIMEOUT.as_secs()),
            )),
        };
        let waited = started.elapsed();
        if !is_transient(&cause) || waited >= wait {
            return Err(OpenError::Unreachable {
                server: server_of(url),
                attempts,
                waited_s: waited.as_secs(),
                cause,
            });
        }
        if attempts == 1 {
            tracing::warn!(server = server_of(url), error = %cause, wait_s = wait.as_secs(), "waiting for the database");
        }
        tokio::time::sleep((wait - waited).min(Duration::from_secs(1))).await;
    }
}

/// The `host:port` a PostgreSQL URL connects to (libpq's defaults where it names none).
fn server_of(url: &str) -> String {
    let parsed = url::Url::parse(url).ok();
    let host = parsed
        .as_ref()
        .and_then(|u| u.host_str().filter(|h| !h.is_empty()).map(str::to_string))
        .unwrap_or_else(|| "localhost".to_string());
    let port = parsed.as_ref().and_then(url::Url::port).unwrap_or(5432);
    format!("{host}:{port}")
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
    fn locations_are_read_from_paths_and_urls() {
        let parse = |text: &str| text.parse::<Location>();
        assert_eq!(parse("./p.db"), Ok(Location::Sqlite("./p.db".into())));
        assert_eq!(
            parse("sqlite:///data/p.db"),
            Ok(Location::Sqlite("/data/p.db".into()))
        );
        assert_eq!(parse("sqlite:p.db"), Ok(Location::Sqlite("p.db".into())));
        let url = "postgres://profeasm:secret@db:5432/profeasm";
        assert_eq!(parse(url), Ok(Location::Postgres(url.into())));
        assert!(parse("postgresql://db/profeasm").is_ok());
        assert!(
            parse("mysql://db/profeasm")
                .unwrap_err()
                .contains("postgres://")
        );
        assert!(parse("sqlite://").is_err());
        // Logs and errors show where the data is, never the password.
        let shown = parse(url).unwrap().to_string();
        assert_eq!(shown, "postgres://profeasm:***@db:5432/profeasm");
        assert_eq!(
            sqlite_url(Path::new("/tmp/a?b#c%d.db")),
            "sqlite:///tmp/a%3Fb%23c%25d.db?mode=rwc"
        );
    }

    #[test]
    fn session_limits_are_startup_options_the_url_may_override() {
        let limits = SessionLimits {
            statement_timeout: Duration::from_millis(1500),
            ..SessionLimits::DEFAULT
        };
        let url = limits
            .apply("postgres://p:secret@db:6000/fleet?options%5Block_timeout%5D=1s&sslmode=disable")
            .unwrap();
        let pairs: Vec<(String, String)> = url::Url::parse(&url)
            .unwrap()
            .query_pairs()
            .into_owned()
            .collect();
        let position = |key: &str, value: &str| {
            pairs
                .iter()
                .position(|(k, v)| k == key && v == value)
                .unwrap_or_else(|| panic!("{key}={value} in {url}"))
        };
        assert!(position("options[statement_timeout]", "1500") < position("sslmode", "disable"));
        // The URL's own lock_timeout comes after ours, so the server applies it.
        assert!(
            position("options[lock_timeout]", "20000") < position("options[lock_timeout]", "1s")
        );
        assert_eq!(
            position("options[idle_in_transaction_session_timeout]", "10000"),
            2
        );
        assert!(url.starts_with("postgres://p:secret@db:6000/fleet?"));
        assert_eq!(server_of(&url), "db:6000");
        assert_eq!(server_of("postgres:///fleet"), "localhost:5432");
    }

    #[test]
    fn files_that_are_not_databases_say_what_they_are() {
        let dir = std::env::temp_dir().join(format!("profeasm-sniff-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("f");
        let what = |bytes: &[u8]| {
            std::fs::write(&file, bytes).unwrap();
            not_sqlite(&file)
        };
        assert_eq!(what(b""), None, "an empty file becomes a new database");
        assert_eq!(what(b"SQLite format 3\0rest"), None);
        assert_eq!(
            what(b"t,angle_x\n0,1\n").unwrap(),
            "text beginning \"t,angle_x\""
        );
        assert!(
            what(b"\x37\x7f\x06\x82xxxx")
                .unwrap()
                .contains("write-ahead log")
        );
        assert_eq!(
            what(&[0, 1, 2, 250]).unwrap(),
            "data beginning with the bytes 000102fa"
        );
        assert_eq!(not_sqlite(&dir).unwrap(), "a directory");
        assert_eq!(not_sqlite(&dir.join("missing")), None);
        std::fs::remove_dir_all(&dir).unwrap();
    }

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
