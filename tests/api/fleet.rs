//! The fleet with real processes on a real PostgreSQL: two API replicas
//! (`serve --simulation-workers 0`) and two `profeasm worker`s share one database. A fill
//! queued through one replica and watched through the other completes with every iteration
//! computed and stored once, and the job of a worker killed mid-job is finished by the other
//! after its lease expires, from its last stored iteration. A worker stopped with SIGTERM
//! puts its job back in the queue itself.

use crate::helpers::{TestDb, postgres_server};
use crate::leases::{
    Log, Queued, arm_library, assert_all_stored_once, claims, ended, first_claimant, logged,
    running_midway, spawn, start_serving, wait_for,
};
use axum::http::Method;
use serde_json::json;
use std::ffi::OsStr;
use std::process::Child;
use std::time::{Duration, Instant};

/// A `profeasm worker` process, killed when dropped.
struct Worker {
    child: Child,
    log: Log,
}

impl Worker {
    /// Starts a worker that runs one job at a time with the tests' short lease.
    fn start(db: &TestDb) -> Worker {
        let lease = crate::leases::LEASE_SECONDS.to_string();
        let args: [&OsStr; 7] = [
            "worker".as_ref(),
            "--db".as_ref(),
            db.as_ref(),
            "--concurrency".as_ref(),
            "1".as_ref(),
            "--lease-seconds".as_ref(),
            lease.as_ref(),
        ];
        let (child, log, _) = spawn(&args, "working");
        Worker { child, log }
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

const ITERATIONS: i64 = 5;

#[test]
fn a_fleet_on_postgres_runs_every_job_once_and_loses_nothing_when_a_worker_is_killed() {
    let Some(server) = postgres_server("the fleet test") else {
        return;
    };
    let started = Instant::now();
    let db = TestDb::postgres_blocking(&server, "fleet");
    let replicas = [start_serving(&db, 0), start_serving(&db, 0)];
    let mut workers = vec![Worker::start(&db), Worker::start(&db)];
    for worker in &workers {
        let deadline = Instant::now() + Duration::from_secs(10);
        while logged(&[&worker.log], "listening for queued jobs").is_empty() {
            assert!(Instant::now() < deadline, "the worker LISTENs for jobs");
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    // Three motions: 3 singles, 3 start_singles and 6 interpolations are missing.
    arm_library(&replicas[0], 3);
    let fill = replicas[0]
        .call(
            Method::POST,
            "/v1/robots/nao/simulations",
            Some(json!({"fill": "missing", "iterations": ITERATIONS, "seed": 11})),
        )
        .expect(202);
    let queued: Vec<Queued> = fill["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(Queued::of)
        .collect();
    assert_eq!(queued.len(), 12, "{fill}");

    let watcher = &replicas[1];
    let midway = wait_for(watcher, "a job midway", |jobs| {
        running_midway(jobs).is_some()
    });
    let victim_job = running_midway(&midway).unwrap();
    let owner = first_claimant(
        &workers.iter().map(|w| &w.log).collect::<Vec<_>>(),
        victim_job,
    );
    let mut victim = workers.remove(owner);
    victim.child.kill().unwrap();
    victim.child.wait().unwrap();
    let job = watcher
        .call(Method::GET, &format!("/v1/jobs/{victim_job}"), None)
        .expect(200);
    assert_eq!(
        job["status"], "running",
        "the killed worker's lease still holds: {job}"
    );
    let stored_before = job["completed"].as_i64().unwrap();
    assert!(
        (1..ITERATIONS).contains(&stored_before),
        "killed midway, after {stored_before} iterations"
    );

    let done = wait_for(watcher, "every job to end", ended);
    assert_all_stored_once(watcher, &queued, &done);

    let survivor = &workers[0];
    let claims = claims(&[&victim.log, &survivor.log]);
    assert_eq!(
        claims.keys().copied().collect::<Vec<_>>(),
        queued.iter().map(|q| q.id).collect::<Vec<_>>(),
        "every job was claimed by a worker"
    );
    for (job, claimed) in &claims {
        if *job == victim_job {
            assert_eq!(claimed.len(), 2, "job {job}: {claimed:?}");
            assert_eq!(claimed[0].0, 0, "the killed worker claimed job {job} first");
            assert_eq!(
                claimed[1],
                (1, stored_before),
                "the survivor resumed job {job} after its last stored iteration"
            );
        } else {
            assert_eq!(claimed.len(), 1, "job {job} was claimed once: {claimed:?}");
            assert_eq!(
                claimed[0].1, 0,
                "job {job} started from its first iteration"
            );
        }
    }
    let replica_logs = [&replicas[0].log, &replicas[1].log];
    assert!(
        logged(&replica_logs, "claimed the job").is_empty(),
        "API-only replicas run no job"
    );
    let requeued = logged(
        &[&survivor.log],
        "re-queued jobs whose lease expired (their process stopped renewing it)",
    );
    assert_eq!(requeued.len(), 1, "{requeued:?}");
    assert_eq!(requeued[0].1["jobs"], format!("[{victim_job}]"));
    eprintln!(
        "fleet: {} jobs of {ITERATIONS} iterations, one worker killed, {:?}",
        queued.len(),
        started.elapsed()
    );
}

#[test]
fn a_worker_stopped_with_sigterm_requeues_its_job_at_once() {
    let Some(server) = postgres_server("the worker SIGTERM test") else {
        return;
    };
    let db = TestDb::postgres_blocking(&server, "worker-sigterm");
    let replica = start_serving(&db, 0);
    let mut first = Worker::start(&db);
    arm_library(&replica, 1);
    let queued = replica
        .call(
            Method::POST,
            "/v1/robots/nao/simulations",
            Some(json!({"kind": "single", "primitive": "Raise0", "iterations": ITERATIONS, "seed": 5})),
        )
        .expect(202);
    let queued = Queued::of(&queued["jobs"][0]);
    wait_for(&replica, "the job midway", |jobs| {
        running_midway(jobs).is_some()
    });
    let term = std::process::Command::new("kill")
        .args(["-TERM", &first.child.id().to_string()])
        .status()
        .unwrap();
    assert!(term.success());
    assert!(
        first.child.wait().unwrap().success(),
        "the worker exits cleanly"
    );
    let job = replica
        .call(Method::GET, &format!("/v1/jobs/{}", queued.id), None)
        .expect(200);
    // No other worker runs: only the stopping worker itself can have re-queued it.
    assert_eq!(job["status"], "queued", "back in the queue at once: {job}");
    let stored = job["completed"].as_i64().unwrap();
    assert!((1..ITERATIONS).contains(&stored), "{job}");

    let second = Worker::start(&db);
    let done = wait_for(&replica, "the job to end", ended);
    assert_all_stored_once(&replica, &[queued], &done);
    let resumed = claims(&[&second.log]);
    assert_eq!(
        resumed.values().next().unwrap(),
        &[(0, stored)],
        "resumed after {stored}"
    );
}
