//! Starting the real binary: what it refuses to start with (empty tokens, an unreachable or
//! foreign or damaged database, a busy port, limits that contradict each other), each with an
//! exit status and a message that says why, and a token file that guards `/v1`.

use crate::helpers::{TestDb, remove_db, sqlite_only, temp_db_path};
use crate::process::Server;
use axum::http::Method;
use serde_json::json;
use std::ffi::OsStr;
use std::process::Command;
use std::time::Duration;

#[test]
fn an_empty_token_is_a_start_up_error_not_an_open_door() {
    let db = TestDb::blocking("empty-token");
    let empty_file = temp_db_path("empty-token").with_extension("token");
    std::fs::write(&empty_file, "\n").unwrap();
    for (what, args) in [
        ("--token \"\"", vec!["--token".to_string(), String::new()]),
        (
            "an empty --token-file",
            vec!["--token-file".to_string(), empty_file.display().to_string()],
        ),
    ] {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, stderr) = refused_start(&db, &args);
        assert!(code.is_some_and(|c| c != 0), "{what} started the service");
        assert!(stderr.contains("is empty"), "{what}: {stderr}");
    }
    std::fs::remove_file(&empty_file).unwrap();
}

#[test]
fn a_token_file_guards_v1() {
    let db = TestDb::blocking("token-file");
    let token_file = temp_db_path("token-file").with_extension("token");
    std::fs::write(&token_file, "s3cret-from-a-file\n").unwrap();
    let server = Server::start_with(&db, &["--token-file", token_file.to_str().unwrap()]);
    server.call(Method::GET, "/v1/robots", None).problem(401);
    let allowed = server.call_with(
        Method::GET,
        "/v1/robots",
        None,
        "Authorization: Bearer s3cret-from-a-file\r\n",
    );
    allowed.expect(200);
    // Readiness needs no token, and sees the workers the server started.
    let ready = server.call(Method::GET, "/readyz", None).expect(200);
    assert_eq!(ready["ready"], true, "{ready}");
    assert!(ready["workers_started"].as_u64().unwrap() >= 1, "{ready}");
    assert_eq!(ready["workers_alive"], ready["workers_started"], "{ready}");
    drop(server);
    std::fs::remove_file(&token_file).unwrap();
}

/// Runs `profeasm serve` on `db` until it exits by itself (it should refuse to start).
fn refused_start(db: impl AsRef<OsStr>, args: &[&str]) -> (Option<i32>, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_profeasm"))
        .args(["serve", "--addr", "127.0.0.1:0", "--db"])
        .arg(db)
        .args(args)
        .env_remove("PROFEASM_TOKEN")
        .env_remove("PROFEASM_TOKEN_FILE")
        .env("NO_COLOR", "1")
        .output()
        .expect("the binary runs");
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// A port on which nothing listens: bound, then let go.
fn closed_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

#[test]
fn an_unreachable_database_exits_1_naming_the_server_and_the_cause() {
    let port = closed_port();
    let url = format!("postgres://profeasm@127.0.0.1:{port}/profeasm");
    for (wait, attempts) in [("0", "1 attempt(s)"), ("2", "3 attempt(s)")] {
        let started = std::time::Instant::now();
        let (code, stderr) = refused_start(&url, &["--db-wait", wait]);
        let took = started.elapsed();
        assert_eq!(code, Some(1), "{stderr}");
        assert!(stderr.contains(&format!("127.0.0.1:{port}")), "{stderr}");
        assert!(
            stderr.to_lowercase().contains("refused"),
            "the cause: {stderr}"
        );
        assert!(stderr.contains(attempts), "--db-wait {wait}: {stderr}");
        let wait: u64 = wait.parse().unwrap();
        assert!(
            took >= Duration::from_secs(wait) && took < Duration::from_secs(wait + 4),
            "--db-wait {wait} exited after {took:?}"
        );
    }
}

#[test]
fn a_file_that_is_not_a_database_is_refused_at_once_saying_what_it_is() {
    if sqlite_only("a_file_that_is_not_a_database_is_refused_at_once_saying_what_it_is") {
        return;
    }
    let path = temp_db_path("not-a-db");
    for (content, what) in [
        (
            &b"robot,angle\n1,0.5\n"[..],
            "text beginning \"robot,angle\"",
        ),
        (&b"\x1f\x8b\x08\x00\x00\x00"[..], "gzip-compressed data"),
        (
            &[0xde, 0xad, 0xbe, 0xef, 0, 1, 2, 3, 4][..],
            "bytes deadbeef00010203",
        ),
    ] {
        std::fs::write(&path, content).unwrap();
        let started = std::time::Instant::now();
        let (code, stderr) = refused_start(&path, &[]);
        assert_eq!(code, Some(3), "{stderr}");
        assert!(stderr.contains("is not a SQLite database"), "{stderr}");
        assert!(stderr.contains(what), "{what}: {stderr}");
        assert!(
            started.elapsed() < Duration::from_secs(3),
            "{:?}",
            started.elapsed()
        );
        assert_eq!(
            std::fs::read(&path).unwrap(),
            content,
            "the file is left as it was"
        );
    }
    remove_db(&path);
}

#[test]
fn a_busy_port_is_named_in_the_start_up_error() {
    let db = TestDb::blocking("busy-port");
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = taken.local_addr().unwrap().to_string();
    let output = Command::new(env!("CARGO_BIN_EXE_profeasm"))
        .args([
            "serve",
            "--simulation-workers",
            "0",
            "--addr",
            &addr,
            "--db",
        ])
        .arg(&db)
        .env_remove("PROFEASM_TOKEN")
        .env_remove("PROFEASM_TOKEN_FILE")
        .env("NO_COLOR", "1")
        .output()
        .expect("the binary runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(&format!("cannot listen on {addr}")),
        "{stderr}"
    );
}

#[test]
fn limits_that_outlast_the_request_or_the_lease_are_a_bad_command_line() {
    let db = TestDb::blocking("bad-limits");
    for (args, says) in [
        (
            &["--db-lock-timeout-seconds", "60"][..],
            "below --request-timeout-seconds",
        ),
        (
            &[
                "--lease-seconds",
                "5",
                "--db-idle-in-transaction-seconds",
                "5",
            ][..],
            "below --lease-seconds",
        ),
    ] {
        let (code, stderr) = refused_start(&db, args);
        assert_eq!(code, Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(says), "{args:?}: {stderr}");
    }
}

#[tokio::test]
async fn a_foreign_sqlite_file_is_refused_not_migrated() {
    if sqlite_only("a_foreign_sqlite_file_is_refused_not_migrated") {
        return;
    }
    let db = temp_db_path("foreign");
    let options = sqlx::sqlite::SqliteConnectOptions::new()
        .filename(&db)
        .create_if_missing(true);
    let pool = sqlx::SqlitePool::connect_with(options).await.unwrap();
    sqlx::query("CREATE TABLE notes (body TEXT)")
        .execute(&pool)
        .await
        .unwrap();
    pool.close().await;
    let (code, stderr) = tokio::task::spawn_blocking({
        let db = db.clone();
        move || refused_start(&db, &[])
    })
    .await
    .unwrap();
    assert_eq!(code, Some(3), "{stderr}");
    assert!(stderr.contains("another program"), "{stderr}");
    let pool =
        sqlx::SqlitePool::connect_with(sqlx::sqlite::SqliteConnectOptions::new().filename(&db))
            .await
            .unwrap();
    let tables: Vec<String> =
        sqlx::query_scalar("SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name")
            .fetch_all(&pool)
            .await
            .unwrap();
    assert_eq!(tables, ["notes"], "nothing of ours was added");
    pool.close().await;
    remove_db(&db);
}

#[tokio::test]
async fn a_corrupt_database_is_refused_unless_the_check_is_skipped() {
    if sqlite_only("a_corrupt_database_is_refused_unless_the_check_is_skipped") {
        return;
    }
    let db = temp_db_path("corrupt");
    let pool = profeasm::storage::open(&profeasm::storage::Location::Sqlite(db.clone()))
        .await
        .unwrap();
    let app = profeasm::app::App::new(pool.clone(), profeasm::app::Config::default());
    let robot =
        serde_json::from_value(json!({"name": "nao", "model": "nao-h25", "sample_rate_hz": 100}))
            .unwrap();
    profeasm::app::robots::register(&app, robot).await.unwrap();
    for i in 0..300 {
        let primitive =
            serde_json::from_value(json!({"name": format!("P{i}"), "labels": ["x".repeat(60)]}))
                .unwrap();
        profeasm::app::primitives::create(&app, "nao", primitive)
            .await
            .unwrap();
    }
    pool.close().await; // checkpoints the WAL into the file
    // Zero the last page (primitives rows or an index of them): the file still opens.
    let mut bytes = std::fs::read(&db).unwrap();
    let pages = bytes.len() / 4096;
    let page = pages - 1;
    bytes[page * 4096..(page + 1) * 4096].fill(0);
    std::fs::write(&db, &bytes).unwrap();

    let (code, stderr) = tokio::task::spawn_blocking({
        let db = db.clone();
        move || refused_start(&db, &[])
    })
    .await
    .unwrap();
    assert_eq!(code, Some(3), "{stderr}");
    assert!(stderr.contains("integrity check"), "{stderr}");
    let server = tokio::task::spawn_blocking({
        let db = db.clone();
        move || Server::start_with(&db, &["--skip-integrity-check"])
    })
    .await
    .unwrap();
    server.call(Method::GET, "/healthz", None).expect(200);
    drop(server);
    remove_db(&db);
}
