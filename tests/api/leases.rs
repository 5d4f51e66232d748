//! Job leases with real processes: several `serve` processes on one database file share the
//! queue, no job runs twice, no iteration is stored twice, and the jobs of a process killed
//! mid-job resume in another once their lease expires.

use crate::helpers::TestDb;
use crate::process::Server;
use axum::http::Method;
use serde_json::{Value, json};
use std::collections::{BTreeMap, BTreeSet};
use std::ffi::OsStr;
use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Short enough for a test; the jobs of the first test outlive it (so only the heartbeat
/// keeps a job its process's).
pub(crate) const LEASE_SECONDS: u64 = 2;
const JOBS: usize = 4;
/// How long the tests wait for the jobs to make progress.
const PATIENCE: Duration = Duration::from_secs(45);

/// The log lines a process has written so far.
pub(crate) type Log = Arc<Mutex<Vec<String>>>;

/// Starts the binary with `args` and JSON logs, keeping every log line (also those written
/// before it is ready), and returns once it logs `ready`, with that line.
pub(crate) fn spawn(args: &[&OsStr], ready: &str) -> (Child, Log, Value) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_profeasm"))
        .args(args)
        .env("PROFEASM_LOG_FORMAT", "json")
        .env("PROFEASM_LOG", "info")
        .env_remove("PROFEASM_TOKEN")
        .env_remove("PROFEASM_TOKEN_FILE")
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
    let mut kept = Vec::new();
    let ready = loop {
        let line = lines
            .next()
            .unwrap_or_else(|| panic!("the process exited before it logged {ready:?}: {kept:#?}"))
            .unwrap();
        let entry: Value = serde_json::from_str(&line).expect("a JSON log line");
        kept.push(line);
        if entry["message"] == ready {
            break entry;
        }
    };
    let log = Arc::new(Mutex::new(kept));
    let keep = log.clone();
    // Keep draining the log so the process never blocks on a full pipe.
    std::thread::spawn(move || {
        for line in lines.map_while(Result::ok) {
            keep.lock().unwrap().push(line);
        }
    });
    (child, log, ready)
}

/// Starts `profeasm serve` with `workers` simulation workers and a short lease.
pub(crate) fn start_serving(db: &TestDb, workers: usize) -> Server {
    let (lease, workers) = (LEASE_SECONDS.to_string(), workers.to_string());
    let args: [&OsStr; 9] = [
        "serve".as_ref(),
        "--addr".as_ref(),
        "127.0.0.1:0".as_ref(),
        "--db".as_ref(),
        db.as_ref(),
        "--simulation-workers".as_ref(),
        workers.as_ref(),
        "--lease-seconds".as_ref(),
        lease.as_ref(),
    ];
    let (child, log, ready) = spawn(&args, "listening");
    let addr = ready["addr"].as_str().unwrap().parse().unwrap();
    Server { child, addr, log }
}

/// Starts `profeasm serve` with one simulation worker and a short lease.
fn start(db: &TestDb) -> Server {
    start_serving(db, 1)
}

/// A queued job: its id, its series seed, its iterations and the recording key it fills (as
/// the query of a recording list).
pub(crate) struct Queued {
    pub(crate) id: i64,
    pub(crate) seed: i64,
    pub(crate) iterations: i64,
    pub(crate) key: String,
}

impl Queued {
    /// A job as the API shows it.
    pub(crate) fn of(job: &Value) -> Self {
        let primitives = &job["primitives"];
        let key = match job["kind"].as_str().unwrap() {
            "interpolation" => format!(
                "kind=interpolation&from={}&to={}",
                primitives[0].as_str().unwrap(),
                primitives[1].as_str().unwrap()
            ),
            kind => format!("kind={kind}&primitive={}", primitives[0].as_str().unwrap()),
        };
        Queued {
            id: job["id"].as_i64().unwrap(),
            seed: job["seed"].as_i64().unwrap(),
            iterations: job["iterations"].as_i64().unwrap(),
            key,
        }
    }
}

/// Registers the robot `nao` with `count` arm motions of 8 s, `Raise0`, `Raise1`, ….
pub(crate) fn arm_library(server: &Server, count: usize) {
    server
        .call(
            Method::POST,
            "/v1/robots",
            Some(json!({"name": "nao", "model": "nao-h25", "sample_rate_hz": 100})),
        )
        .expect(201);
    for i in 0..count {
        let primitive = format!("Raise{i}");
        let pitch = 0.5 + 0.1 * i as f64;
        server
            .call(
                Method::POST,
                "/v1/robots/nao/primitives",
                Some(json!({"name": primitive, "labels": [], "keyframes": [
                    {"duration_s": 2.0, "joints": {"LShoulderPitch": pitch, "LShoulderRoll": 0.3}},
                    {"duration_s": 2.0, "joints": {"LShoulderPitch": 1.4, "LShoulderRoll": 0.1}},
                    {"duration_s": 2.0, "joints": {"LShoulderPitch": pitch, "LShoulderRoll": 0.3}},
                    {"duration_s": 2.0, "joints": {"LShoulderPitch": 1.4, "LShoulderRoll": 0.1}}
                ]})),
            )
            .expect(201);
    }
}

/// The arm library of `JOBS` motions, and one single job of `iterations` per motion.
fn queue_jobs(server: &Server, iterations: i64) -> Vec<Queued> {
    arm_library(server, JOBS);
    (0..JOBS)
        .map(|i| {
            let primitive = format!("Raise{i}");
            let queued = server
                .call(
                    Method::POST,
                    "/v1/robots/nao/simulations",
                    Some(json!({"kind": "single", "primitive": primitive, "iterations": iterations, "seed": 100 + i})),
                )
                .expect(202);
            Queued::of(&queued["jobs"][0])
        })
        .collect()
}

pub(crate) fn jobs(server: &Server) -> Vec<Value> {
    server
        .call(Method::GET, "/v1/robots/nao/jobs?limit=100", None)
        .expect(200)["items"]
        .as_array()
        .unwrap()
        .clone()
}

/// Polls the jobs until `done` says so; panics once they have made no progress (no
/// iteration stored, no status changed) for `PATIENCE`. Progress rather than a fixed deadline,
/// because the suite's other tests share the two cores and may slow the workers down a lot.
pub(crate) fn wait_for(
    server: &Server,
    what: &str,
    mut done: impl FnMut(&[Value]) -> bool,
) -> Vec<Value> {
    let progress = |jobs: &[Value]| -> Vec<(Value, Value)> {
        jobs.iter()
            .map(|j| (j["status"].clone(), j["completed"].clone()))
            .collect()
    };
    let mut last = None;
    let mut deadline = Instant::now() + PATIENCE;
    loop {
        let now = jobs(server);
        if done(&now) {
            return now;
        }
        let seen = progress(&now);
        if last.as_ref() != Some(&seen) {
            last = Some(seen);
            deadline = Instant::now() + PATIENCE;
        }
        assert!(
            Instant::now() < deadline,
            "waited in vain for {what}, no progress in {PATIENCE:?}: {now:?}"
        );
        std::thread::sleep(Duration::from_millis(25));
    }
}

pub(crate) fn ended(jobs: &[Value]) -> bool {
    jobs.iter()
        .all(|j| !matches!(j["status"].as_str(), Some("queued" | "running")))
}

/// A job that runs, has stored at least one iteration and has two or more to go (so it is
/// still running a moment later).
pub(crate) fn running_midway(jobs: &[Value]) -> Option<i64> {
    jobs.iter()
        .find(|j| {
            j["status"] == "running"
                && (1..j["iterations"].as_i64().unwrap() - 1)
                    .contains(&j["completed"].as_i64().unwrap())
        })
        .map(|j| j["id"].as_i64().unwrap())
}

/// The JSON log lines of the processes with this message, as (process index, line).
pub(crate) fn logged(logs: &[&Log], message: &str) -> Vec<(usize, Value)> {
    logs.iter()
        .enumerate()
        .flat_map(|(index, log)| {
            let log = log.lock().unwrap();
            log.iter()
                .filter_map(|line| serde_json::from_str::<Value>(line).ok())
                .filter(|entry| entry["message"] == message)
                .map(|entry| (index, entry))
                .collect::<Vec<_>>()
        })
        .collect()
}

/// Every claim of a job: job id → [(process index, iterations completed when claimed)].
pub(crate) fn claims(logs: &[&Log]) -> BTreeMap<i64, Vec<(usize, i64)>> {
    let mut claims: BTreeMap<i64, Vec<(usize, i64)>> = BTreeMap::new();
    for (server, entry) in logged(logs, "claimed the job") {
        let job = entry["span"]["job"]
            .as_i64()
            .expect("the job span names the job");
        claims
            .entry(job)
            .or_default()
            .push((server, entry["completed"].as_i64().unwrap()));
    }
    claims
}

/// The index of the process whose log claimed `job` first, waiting for the line.
pub(crate) fn first_claimant(logs: &[&Log], job: i64) -> usize {
    loop {
        if let Some(claimed) = claims(logs).get(&job) {
            return claimed[0].0;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Every job succeeded with all its iterations, and each key holds exactly the job's
/// iterations: numbered from 1, each of the job's iteration seeds once.
pub(crate) fn assert_all_stored_once(server: &Server, queued: &[Queued], jobs: &[Value]) {
    assert_eq!(jobs.len(), queued.len());
    for (job, queued) in jobs.iter().zip(queued) {
        assert_eq!(job["id"], queued.id);
        assert_eq!(job["status"], "succeeded", "{job}");
        assert_eq!(job["completed"], queued.iterations, "{job}");
    }
    let mut every_seed = BTreeSet::new();
    for job in queued {
        let recordings = server
            .call(
                Method::GET,
                &format!("/v1/robots/nao/recordings?{}&limit=100", job.key),
                None,
            )
            .expect(200);
        let items = recordings["items"].as_array().unwrap();
        let iterations: Vec<i64> = items
            .iter()
            .map(|r| r["iteration"].as_i64().unwrap())
            .collect();
        assert_eq!(
            iterations,
            (1..=job.iterations).collect::<Vec<_>>(),
            "job {}: every iteration stored once",
            job.id
        );
        let seeds: BTreeSet<i64> = items.iter().map(|r| r["seed"].as_i64().unwrap()).collect();
        let expected: BTreeSet<i64> = (0..job.iterations)
            .map(|i| profeasm_sim::iteration_seed(job.seed, i) as i64)
            .collect();
        assert_eq!(seeds, expected, "job {}: each of its seeds once", job.id);
        for seed in seeds {
            assert!(every_seed.insert(seed), "seed {seed} stored twice");
        }
    }
}

#[test]
fn two_processes_on_one_database_run_every_job_once() {
    let started = Instant::now();
    let db = TestDb::blocking("leases-two");
    let first = start(&db);
    // About 4 s a job here, twice the lease.
    let queued = queue_jobs(&first, 10);
    // The second process starts while the first runs a job: it must leave that job alone.
    let busy = wait_for(&first, "a job midway", |jobs| {
        running_midway(jobs).is_some()
    });
    let busy = running_midway(&busy).unwrap();
    let second = start(&db);
    // How long each job was seen running: (first seen running, first seen ended).
    let mut seen: BTreeMap<i64, (Instant, Option<Instant>)> = BTreeMap::new();
    let done = wait_for(&second, "every job to end", |jobs| {
        for job in jobs {
            let id = job["id"].as_i64().unwrap();
            match job["status"].as_str().unwrap() {
                "running" => {
                    seen.entry(id).or_insert((Instant::now(), None));
                }
                "queued" => {}
                _ => {
                    if let Some((_, end @ None)) = seen.get_mut(&id) {
                        *end = Some(Instant::now());
                    }
                }
            }
        }
        ended(jobs)
    });
    let longest = seen
        .values()
        .filter_map(|&(start, end)| Some(end? - start))
        .max()
        .unwrap_or_default();
    assert_all_stored_once(&second, &queued, &done);

    let servers = [&first.log, &second.log];
    let claims = claims(&servers);
    assert_eq!(
        claims.keys().copied().collect::<Vec<_>>(),
        queued.iter().map(|q| q.id).collect::<Vec<_>>()
    );
    for (job, claimed) in &claims {
        assert_eq!(claimed, &[(claimed[0].0, 0)], "job {job} was claimed once");
    }
    assert_eq!(claims[&busy][0].0, 0, "the first process ran job {busy}");
    assert!(
        claims.values().any(|c| c[0].0 == 1),
        "the second process ran jobs too: {claims:?}"
    );
    assert!(
        longest > Duration::from_secs(LEASE_SECONDS),
        "a job outlived its lease (only renewals kept it), the longest ran {longest:?}"
    );
    for message in [
        "the job's lease was lost (it expired and the job was re-queued); stopping its simulation without storing",
        "re-queued jobs whose lease expired (their process stopped renewing it)",
        "re-queued jobs left running by a process that stopped",
    ] {
        assert_eq!(logged(&servers, message), [], "{message}");
    }
    drop((first, second));
    eprintln!(
        "two processes: {:?}, longest job {longest:?}",
        started.elapsed()
    );
}

#[test]
fn the_jobs_of_a_killed_process_resume_elsewhere_after_its_lease_expires() {
    let started = Instant::now();
    let db = TestDb::blocking("leases-kill");
    let mut servers = vec![start(&db), start(&db)];
    let queued = queue_jobs(&servers[0], 5);
    let midway = wait_for(&servers[0], "a job midway", |jobs| {
        running_midway(jobs).is_some()
    });
    let victim_job = running_midway(&midway).unwrap();
    // Its owner is the process whose log claimed it.
    let owner = first_claimant(
        &servers.iter().map(|s| &s.log).collect::<Vec<_>>(),
        victim_job,
    );
    let victim = servers.remove(owner);
    victim.signal("KILL");
    let stored_before: i64 = {
        let mut victim = victim;
        victim.child.wait().unwrap();
        let survivor = &servers[0];
        let job = survivor
            .call(Method::GET, &format!("/v1/jobs/{victim_job}"), None)
            .expect(200);
        assert_eq!(
            job["status"], "running",
            "the dead process's lease still holds: {job}"
        );
        job["completed"].as_i64().unwrap()
    };
    assert!(
        (1..5).contains(&stored_before),
        "killed midway, after {stored_before} iterations"
    );
    let survivor = &servers[0];
    let done = wait_for(survivor, "every job to end", ended);
    assert_all_stored_once(survivor, &queued, &done);

    let claims = claims(&[&survivor.log]);
    assert_eq!(
        claims[&victim_job],
        [(0, stored_before)],
        "the survivor resumed job {victim_job} after its last stored iteration"
    );
    let requeued = logged(
        &[&survivor.log],
        "re-queued jobs whose lease expired (their process stopped renewing it)",
    );
    let requeued_ids: Vec<i64> = requeued
        .iter()
        .flat_map(|(_, entry)| {
            let ids = entry["jobs"].as_str().unwrap().trim_matches(['[', ']']);
            ids.split(", ")
                .map(|id| id.parse::<i64>().unwrap())
                .collect::<Vec<_>>()
        })
        .collect();
    assert_eq!(
        requeued_ids,
        [victim_job],
        "the job went back to the queue when its lease expired, and no other did"
    );
    // The survivor ran every job but the victim's first stretch, each once.
    for job in &queued {
        let claimed = claims.get(&job.id).map_or(0, Vec::len);
        assert!(
            claimed <= 1,
            "job {} claimed {claimed} times by the survivor",
            job.id
        );
    }
    drop(servers);
    eprintln!("one killed: {:?}", started.elapsed());
}

#[test]
fn a_process_that_cannot_hand_its_jobs_back_at_shutdown_says_how_many_and_fails() {
    // The outage is another connection holding SQLite's write lock past the busy timeout.
    if crate::helpers::sqlite_only("a_process_that_cannot_hand_its_jobs_back") {
        return;
    }
    let db = TestDb::blocking("leases-unreturned");
    let mut server = start(&db);
    arm_library(&server, 1);
    server
        .call(
            Method::POST,
            "/v1/robots/nao/simulations",
            Some(json!({"kind": "single", "primitive": "Raise0", "iterations": 20})),
        )
        .expect(202);
    wait_for(&server, "a job running midway", |jobs| {
        running_midway(jobs).is_some()
    });
    let runtime = tokio::runtime::Runtime::new().unwrap();
    let (pool, lock) = runtime.block_on(async {
        let pool = profeasm::storage::open(&db.location).await.unwrap();
        let mut lock = pool.acquire().await.unwrap();
        sqlx::raw_sql("BEGIN IMMEDIATE")
            .execute(&mut *lock)
            .await
            .unwrap();
        (pool, lock)
    });
    server.signal("TERM");
    let stopped = Instant::now();
    let status = loop {
        if let Some(status) = server.child.try_wait().unwrap() {
            break status;
        }
        assert!(stopped.elapsed() < PATIENCE, "still running after SIGTERM");
        std::thread::sleep(Duration::from_millis(100));
    };
    runtime.block_on(async {
        drop(lock);
        pool.close().await;
    });
    assert_eq!(status.code(), Some(1), "{status}");
    let failed = logged(&[&server.log], "profeasm failed");
    assert_eq!(failed.len(), 1, "{:#?}", server.log.lock().unwrap());
    let error = failed[0].1["error"].as_str().unwrap();
    assert!(
        error.starts_with("1 running job(s) could not be handed back"),
        "{error}"
    );
}
