//! Opening a database: where it is ([`Location`]), what the session may take
//! ([`SessionLimits`]), connecting to either backend with the settings every connection
//! needs, refusing what is not ours, and migrating.

use super::{Backend, Connection, Pool, is_transient, sqlite_code};
use sqlx::any::AnyPoolOptions;
use std::fmt;
use std::path::{Path, PathBuf};
use std::str::FromStr;
use std::time::Duration;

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
/// [`begin_write`](super::begin_write) included) after `lock_timeout`, failing with a transient error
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
}
