//! Per-claim fencing and stores that outlast a storage outage, in-process on either backend:
//! a runner paused past its lease stores nothing once a sibling runner of the same process has
//! claimed its job again, and a store that fails with an error that may pass waits, says so,
//! and stores its iteration once the database takes it again.

use crate::helpers::{TestApp, on_postgres};
use crate::simulations::{ROBOT, gentle_library, job, queue_single};
use crate::telemetry::sample;
use profeasm::http::ServiceConfig;
use profeasm::worker::{Lease, Ran};
use serde_json::Value;
use std::time::{Duration, Instant};

/// How long a test waits for a job to get somewhere.
const PATIENCE: Duration = Duration::from_secs(60);

/// Reads the job until `reached` holds of it, for at most [`PATIENCE`].
async fn job_until(app: &TestApp, id: &Value, reached: impl Fn(&Value) -> bool) -> Value {
    let started = Instant::now();
    loop {
        let now = job(app, id).await;
        if reached(&now) {
            return now;
        }
        assert!(
            started.elapsed() < PATIENCE,
            "the job never got there: {now}"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// How many single recordings of `primitive` the robot has, as its coverage counts them.
async fn singles(app: &TestApp, primitive: &str) -> u64 {
    let coverage = app
        .get(&format!("/v1/robots/{ROBOT}/coverage"))
        .await
        .expect(200);
    let rows = coverage["primitives"].as_array().unwrap();
    let row = rows.iter().find(|p| p["name"] == primitive).unwrap();
    row["single"].as_u64().unwrap()
}

#[tokio::test]
async fn a_runner_paused_past_its_lease_stores_nothing_once_a_sibling_claims_its_job_again() {
    let lease = Lease::of(Duration::from_millis(600));
    let mut config = ServiceConfig::default();
    config.app.job_lease = lease;
    let app = TestApp::with_config(config).await;
    gentle_library(&app).await;
    const ITERATIONS: u64 = 8;
    let id = queue_single(&app, "RaiseLeft", ITERATIONS as u32).await;

    // Runner A claims the job, then is paused (SIGSTOP, a frozen VM) before it stores.
    let paused = app
        .workers
        .claim_next()
        .await
        .unwrap()
        .expect("a queued job");
    tokio::time::sleep(lease.duration * 2).await;
    // Its idle sibling B, of the same process and owner id, re-queues the expired job and
    // claims it again.
    let sibling = {
        let workers = app.workers.clone();
        tokio::spawn(async move { workers.run_next().await })
    };
    job_until(&app, &id, |j| j["completed"].as_u64() >= Some(1)).await;
    // A resumes while B runs: under a superseded claim it must store nothing.
    let resumed = app.workers.run_claimed(paused).await.unwrap();
    assert_eq!(resumed, Ran::Job(id.as_i64().unwrap()));
    assert_eq!(
        sibling.await.unwrap().unwrap(),
        Ran::Job(id.as_i64().unwrap())
    );

    let done = job(&app, &id).await;
    assert_eq!(done["status"], "succeeded", "{done}");
    assert_eq!(done["completed"], ITERATIONS, "{done}");
    assert_eq!(
        singles(&app, "RaiseLeft").await,
        ITERATIONS,
        "no iteration stored twice or lost"
    );
}

/// Makes every store of a recording fail with an error that passes, until [`Outage::end`]:
/// on PostgreSQL a trigger that reports a full disk, on SQLite another connection holding the
/// write lock past the busy timeout.
struct Outage {
    db: profeasm::storage::Pool,
    lock: Option<sqlx::pool::PoolConnection<sqlx::Any>>,
}

impl Outage {
    async fn begin(app: &TestApp) -> Self {
        let db = app.pool().await;
        let lock = if on_postgres() {
            sqlx::raw_sql(
                "CREATE FUNCTION disk_full() RETURNS TRIGGER LANGUAGE plpgsql AS
                     $$ BEGIN RAISE EXCEPTION 'no room' USING ERRCODE = 'disk_full'; END $$;
                 CREATE TRIGGER disk_full BEFORE INSERT ON recordings
                     FOR EACH ROW EXECUTE FUNCTION disk_full();",
            )
            .execute(&db)
            .await
            .unwrap();
            None
        } else {
            let mut conn = db.acquire().await.unwrap();
            sqlx::raw_sql("BEGIN IMMEDIATE")
                .execute(&mut *conn)
                .await
                .unwrap();
            Some(conn)
        };
        Outage { db, lock }
    }

    async fn end(self) {
        match self.lock {
            Some(mut conn) => {
                sqlx::raw_sql("ROLLBACK").execute(&mut *conn).await.unwrap();
            }
            None => {
                sqlx::raw_sql("DROP TRIGGER disk_full ON recordings")
                    .execute(&self.db)
                    .await
                    .unwrap();
            }
        }
        self.db.close().await;
    }
}

#[tokio::test]
async fn a_store_that_fails_with_an_error_that_passes_waits_and_then_stores() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let id = queue_single(&app, "RaiseLeft", 2).await;
    // Claimed first: on SQLite the outage blocks the claim too.
    let claimed = app
        .workers
        .claim_next()
        .await
        .unwrap()
        .expect("a queued job");
    let outage = Outage::begin(&app).await;
    let running = {
        let workers = app.workers.clone();
        tokio::spawn(async move { workers.run_claimed(claimed).await })
    };
    let waiting = job_until(&app, &id, |j| !j["waiting_for_storage"].is_null()).await;
    assert_eq!(waiting["status"], "running", "{waiting}");
    assert_eq!(waiting["completed"], 0, "{waiting}");
    assert!(waiting["attempts"].as_i64() >= Some(1), "{waiting}");
    let wait = &waiting["waiting_for_storage"];
    assert!(!wait["last_error"].as_str().unwrap().is_empty(), "{wait}");
    assert!(
        wait["next_attempt_at"].as_str() > wait["since"].as_str(),
        "{wait}"
    );
    let metrics = app.get("/metrics").await.text();
    assert!(
        sample(&metrics, "profeasm_job_storage_retries_total") >= Some(1.0),
        "{metrics}"
    );

    outage.end().await;
    assert_eq!(
        running.await.unwrap().unwrap(),
        Ran::Job(id.as_i64().unwrap())
    );
    let done = job(&app, &id).await;
    assert_eq!(done["status"], "succeeded", "{done}");
    assert_eq!(done["completed"], 2, "{done}");
    assert_eq!(done["waiting_for_storage"], Value::Null, "{done}");
    assert_eq!(done["error"], Value::Null, "{done}");
    assert!(done["attempts"].as_i64() >= Some(1), "{done}");
    assert_eq!(singles(&app, "RaiseLeft").await, 2, "nothing lost");
}
