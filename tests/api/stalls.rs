//! The database never stalls the fleet: on PostgreSQL, a transaction left open by a stalled
//! process (one frozen inside a worker's store, which holds its robot's row through the
//! `library_version` trigger) holds other robots' writes up only until the server ends it.

use crate::helpers::{TestApp, TestDb, postgres_server};
use profeasm::http::ServiceConfig;
use profeasm::storage::{self, OpenOptions, SessionLimits};
use serde_json::json;
use std::time::{Duration, Instant};

/// The limits of this test's sessions: short, so the test is quick; the idle-transaction
/// timeout is the one under test, the lock timeout longer so that it is not what ends the
/// wait.
const LIMITS: SessionLimits = SessionLimits {
    statement_timeout: Duration::from_secs(20),
    lock_timeout: Duration::from_secs(10),
    idle_in_transaction_timeout: Duration::from_secs(2),
};

/// An app on a new database of `server` whose sessions run under `limits`.
async fn limited_app(server: &str, tag: &str, limits: SessionLimits) -> (TestDb, TestApp) {
    let db = TestDb::postgres(server, tag).await;
    let options = OpenOptions {
        sessions: limits,
        ..OpenOptions::default()
    };
    let pool = storage::open_with(&db.location, &options).await.unwrap();
    let config = ServiceConfig {
        request_timeout: Duration::from_secs(30),
        ..ServiceConfig::default()
    };
    let app = TestApp::on_pool(pool, &db.location, config);
    (db, app)
}

#[tokio::test]
async fn a_stalled_transaction_holds_other_robots_writes_only_until_the_server_ends_it() {
    let Some(server) = postgres_server("the stalled-transaction test") else {
        return;
    };
    let (db, app) = limited_app(&server, "stall", LIMITS).await;
    for robot in ["stuck", "free"] {
        app.create_robot(robot).await;
        app.create_primitive(robot, "A", &[]).await;
    }

    let version = || async {
        sqlx::query_scalar::<_, i64>("SELECT library_version FROM robots WHERE name = 'stuck'")
            .fetch_one(&app.pool().await)
            .await
            .unwrap()
    };
    let before = version().await;

    // Another process of the fleet (a pool of its own, under the same limits) takes the
    // robot's row as a worker's store does, through the trigger, and then freezes.
    let options = OpenOptions {
        sessions: LIMITS,
        ..OpenOptions::default()
    };
    let stalled_pool = storage::open_with(&db.location, &options).await.unwrap();
    let mut stalled = stalled_pool.begin().await.unwrap();
    sqlx::query("UPDATE robots SET library_version = library_version + 1 WHERE name = 'stuck'")
        .execute(&mut *stalled)
        .await
        .unwrap();
    let stalled_at = Instant::now();

    let upload = |robot: &'static str| {
        let body = json!({"kind": "single", "primitive": "A", "angle_x": [0.0, 0.01], "angle_y": [0.0, 0.02]});
        let app = &app;
        async move {
            let answer = app
                .post(&format!("/v1/robots/{robot}/recordings"), body)
                .await;
            (answer.status.as_u16(), stalled_at.elapsed())
        }
    };
    // The stuck robot's upload takes the write lock and waits for the row; the other
    // robot's upload, sent just after, waits for the write lock behind it.
    let stuck = upload("stuck");
    let free = async {
        tokio::time::sleep(Duration::from_millis(200)).await;
        upload("free").await
    };
    let ((stuck_status, stuck_after), (free_status, free_after)) = tokio::join!(stuck, free);
    eprintln!(
        "stalled transaction: the other robot's upload answered {free_status} after {:.2} s, the stuck robot's {stuck_status} after {:.2} s (idle-in-transaction timeout {} s)",
        free_after.as_secs_f64(),
        stuck_after.as_secs_f64(),
        LIMITS.idle_in_transaction_timeout.as_secs_f64()
    );
    assert_eq!(free_status, 201, "the other robot's upload is stored");
    assert_eq!(
        stuck_status, 201,
        "the stuck robot's upload is stored once the row is free"
    );
    let bound = LIMITS.idle_in_transaction_timeout + Duration::from_secs(2);
    assert!(
        free_after < bound,
        "the other robot's write waited {free_after:?}, beyond the idle-in-transaction timeout"
    );
    // The server ended the stalled session: its transaction is gone, its write with it.
    assert!(
        stalled.commit().await.is_err(),
        "the stalled transaction was ended"
    );
    assert_eq!(
        version().await,
        before + 1,
        "only the upload's bump is stored"
    );
    app.get("/readyz").await.expect(200);
}

/// `/readyz` writes: on either backend a write lock held elsewhere makes it 503, quickly.
#[tokio::test]
async fn readiness_answers_503_while_the_write_lock_is_held() {
    let app = TestApp::new().await;
    app.get("/readyz").await.expect(200);
    // A write transaction that stalls while holding the write lock.
    let other = app.pool().await;
    let holder = storage::begin_write(&other).await.unwrap();
    let started = Instant::now();
    let ready = app.get("/readyz").await.expect(503);
    assert_eq!(ready["database_writable"], false, "{ready}");
    assert!(
        started.elapsed() < storage::READINESS_WRITE_TIMEOUT + Duration::from_secs(2),
        "the check gave up after {:?}",
        started.elapsed()
    );
    holder.rollback().await.unwrap();
    app.get("/readyz").await.expect(200);
}

/// A write that cannot get the database in time is 503 with `Retry-After`, its cause in the
/// log only, and the same request succeeds once the database is free again.
#[tokio::test]
async fn a_write_the_database_cannot_take_in_time_is_503_with_retry_after() {
    let Some(server) = postgres_server("the unavailable-database test") else {
        return;
    };
    let limits = SessionLimits {
        lock_timeout: Duration::from_millis(500),
        ..LIMITS
    };
    let (_db, app) = limited_app(&server, "unavailable", limits).await;
    app.create_robot("nao").await;
    let other = app.pool().await;
    let holder = storage::begin_write(&other).await.unwrap();
    let primitive = json!({"name": "A", "labels": []});
    let answer = app
        .post("/v1/robots/nao/primitives", primitive.clone())
        .await;
    let problem = answer.problem(503);
    assert_eq!(answer.headers["retry-after"], "5");
    let detail = problem["detail"].as_str().unwrap();
    assert!(detail.contains("retry"), "{detail}");
    assert!(!detail.contains("lock"), "no internals: {detail}");
    holder.rollback().await.unwrap();
    app.post("/v1/robots/nao/primitives", primitive)
        .await
        .expect(201);
}
