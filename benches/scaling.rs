//! How the job queue scales, on SQLite and on PostgreSQL (docs/scale-out.md):
//! - a fill campaign run by 1 and by 2 `profeasm worker` processes: simulations per second;
//! - the queue's own ceiling with 32 concurrent workers doing no physics, each on its own
//!   pool as a worker process would be: claims per second (re-queue expired, claim, finish,
//!   as a worker does per job) and iteration stores per second (a recording of 500 samples
//!   per axis and the job's count, in one transaction).
//!
//! Run with a PostgreSQL server in `PROFEASM_TEST_POSTGRES` (a superuser's URL; the bench
//! creates and drops its own databases), for example:
//!
//! ```sh
//! eval "$(bash .ci/postgres.sh start --durable)"
//! cargo bench --bench scaling
//! bash .ci/postgres.sh stop "$PROFEASM_PG_DIR"
//! ```
//!
//! Without it, only the SQLite figures are measured. With `PROFEASM_PG_DIR` (the cluster
//! folder `.ci/postgres.sh` makes) the ceilings also tell how much CPU the PostgreSQL server
//! spent per claim and per store, apart from the clients' CPU: the figure from which a
//! dedicated database server's ceiling follows.

use profeasm::app::{self, App};
use profeasm::storage::jobs::{self, NewJob};
use profeasm::storage::recordings::{self, NewRecording};
use profeasm::storage::{self, Location, Pool};
use profeasm_core::domain::{JobKind, JobStatus, Name, RecordingKey, Source};
use serde_json::json;
use std::process::{Child, Command, Stdio};

use profeasm_test_support::postgres;
use std::time::{Duration, Instant};

/// Concurrent workers of the queue-ceiling runs.
const QUEUE_WORKERS: usize = 32;
/// How long each queue-ceiling run lasts.
const QUEUE_RUN: Duration = Duration::from_secs(5);
/// Motions of the fill campaign (every single, start_single and ordered pair: n + n + n(n-1)).
const CAMPAIGN_PRIMITIVES: usize = 4;
/// Iterations of every key of the campaign.
const CAMPAIGN_ITERATIONS: i64 = 3;

fn main() {
    let runtime = tokio::runtime::Runtime::new().unwrap();
    let server = std::env::var("PROFEASM_TEST_POSTGRES")
        .ok()
        .filter(|s| !s.is_empty());
    if server.is_none() {
        eprintln!("PROFEASM_TEST_POSTGRES is not set: measuring SQLite only");
    }
    let mut backends = vec!["sqlite"];
    if server.is_some() {
        backends.push("postgres");
    }
    println!("| backend | measure | figure |");
    println!("|---|---|---|");
    for &backend in &backends {
        for workers in [1, 2] {
            let db = runtime.block_on(Scratch::new(backend, server.as_deref()));
            let (sims, elapsed) = runtime.block_on(campaign(&db.location, workers));
            println!(
                "| {backend} | fill campaign, {workers} worker process(es): {sims} simulations in {:.1} s | {:.2} simulations/s |",
                elapsed.as_secs_f64(),
                sims as f64 / elapsed.as_secs_f64()
            );
        }
        for (what, ceiling) in [
            ("claims", Ceiling::Claims),
            ("iteration stores", Ceiling::Stores),
        ] {
            let db = runtime.block_on(Scratch::new(backend, server.as_deref()));
            let Measured {
                count,
                elapsed,
                server_cpu,
                client_cpu,
            } = runtime.block_on(ceiling.run(backend, &db.location));
            let per = |cpu: Option<Duration>| {
                cpu.map_or("-".to_string(), |cpu| {
                    format!("{:.3}", cpu.as_secs_f64() * 1000.0 / count as f64)
                })
            };
            let (server_ms, client_ms) = (per(server_cpu), per(client_cpu));
            println!(
                "| {backend} | {what}, {QUEUE_WORKERS} workers, no physics: {count} in {:.1} s; CPU ms each: server {server_ms}, clients {client_ms} | {:.0} {what}/s |",
                elapsed.as_secs_f64(),
                count as f64 / elapsed.as_secs_f64()
            );
        }
    }
}

/// The two queue ceilings.
#[derive(Clone, Copy)]
enum Ceiling {
    Claims,
    Stores,
}

impl Ceiling {
    /// Runs it on a fresh database of `backend`.
    async fn run(self, backend: &str, location: &Location) -> Measured {
        match self {
            Ceiling::Claims => claim_ceiling(backend, location).await,
            Ceiling::Stores => store_ceiling(backend, location).await,
        }
    }
}

/// What one ceiling run measured over its timed loop (set-up excluded).
struct Measured {
    /// Claims or stores done.
    count: u64,
    elapsed: Duration,
    /// CPU the PostgreSQL server spent meanwhile (None for SQLite, or unknown).
    server_cpu: Option<Duration>,
    /// CPU this process (the 32 workers' clients) spent meanwhile.
    client_cpu: Option<Duration>,
}

/// Runs `work` on every pool at once until `QUEUE_RUN` passes, timing it and the CPU spent
/// meanwhile; each task returns its count and its pool, which stays open until the
/// server's CPU has been read (its backends' CPU counts while they live).
async fn timed<F>(
    backend: &str,
    pools: Vec<Pool>,
    work: impl Fn(usize, Pool, Instant) -> F,
) -> Measured
where
    F: Future<Output = (u64, Pool)> + Send + 'static,
{
    let (server_before, client_before) = (server_cpu(backend), cpu_of("self"));
    let started = Instant::now();
    let deadline = started + QUEUE_RUN;
    let tasks: Vec<_> = pools
        .into_iter()
        .enumerate()
        .map(|(i, pool)| tokio::spawn(work(i, pool, deadline)))
        .collect();
    let mut count = 0;
    let mut pools = Vec::new();
    for task in tasks {
        let (n, pool) = task.await.unwrap();
        count += n;
        pools.push(pool);
    }
    let elapsed = started.elapsed();
    let since = |before: Option<Duration>, after: Option<Duration>| Some(after? - before?);
    let measured = Measured {
        count,
        elapsed,
        server_cpu: since(server_before, server_cpu(backend)),
        client_cpu: since(client_before, cpu_of("self")),
    };
    for pool in pools {
        pool.close().await;
    }
    measured
}

/// The CPU time (user + system) a process and its reaped children have used, from
/// `/proc/<pid>/stat`; None where that cannot be read.
fn cpu_of(pid: &str) -> Option<Duration> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The fields after the command name, which is in parentheses.
    let fields: Vec<u64> = stat[stat.rfind(')')? + 2..]
        .split(' ')
        .map(|f| f.parse().unwrap_or(0))
        .collect();
    // utime, stime, cutime, cstime are fields 14-17 (12-15 after the name and state).
    let ticks: u64 = fields.get(11..15)?.iter().sum();
    Some(Duration::from_secs_f64(ticks as f64 / 100.0)) // USER_HZ is 100 on Linux
}

/// The PostgreSQL server's CPU time so far: the postmaster, its reaped backends and its
/// live children (`PROFEASM_PG_DIR` names the cluster); None for SQLite or without it.
fn server_cpu(backend: &str) -> Option<Duration> {
    if backend != "postgres" {
        return None;
    }
    let dir = std::env::var("PROFEASM_PG_DIR").ok()?;
    let pid_file = std::fs::read_to_string(format!("{dir}/data/postmaster.pid")).ok()?;
    let postmaster = pid_file.lines().next()?.trim().to_string();
    let mut total = cpu_of(&postmaster)?;
    let children =
        std::fs::read_to_string(format!("/proc/{postmaster}/task/{postmaster}/children")).ok()?;
    for child in children.split_whitespace() {
        total += cpu_of(child).unwrap_or_default();
    }
    Some(total)
}

/// A database for one run, removed afterwards.
struct Scratch {
    location: Location,
}

impl Scratch {
    async fn new(backend: &str, server: Option<&str>) -> Self {
        static RUNS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = RUNS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let name = format!("scaling_{}_{n}", std::process::id());
        let location = match (backend, server) {
            ("postgres", Some(server)) => {
                Location::Postgres(postgres::create_database(server, &name).await)
            }
            _ => Location::Sqlite(std::env::temp_dir().join(format!("{name}.db"))),
        };
        Scratch { location }
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        match &self.location {
            Location::Sqlite(path) => {
                for suffix in ["", "-wal", "-shm"] {
                    let _ = std::fs::remove_file(format!("{}{suffix}", path.display()));
                }
            }
            Location::Postgres(url) => postgres::drop_database(url),
        }
    }
}

/// Queues a fill of `CAMPAIGN_PRIMITIVES` arm motions of 8 s and times `workers` worker
/// processes (one job at a time each) running it; returns (simulations, elapsed).
async fn campaign(location: &Location, workers: usize) -> (i64, Duration) {
    let pool = storage::open(location).await.unwrap();
    let app = App::new(pool.clone(), app::Config::default());
    let robot =
        serde_json::from_value(json!({"name": "nao", "model": "nao-h25", "sample_rate_hz": 100}))
            .unwrap();
    app::robots::register(&app, robot).await.unwrap();
    for i in 0..CAMPAIGN_PRIMITIVES {
        let pitch = 0.5 + 0.1 * i as f64;
        let primitive = serde_json::from_value(
            json!({"name": format!("Raise{i}"), "labels": [], "keyframes": [
                {"duration_s": 2.0, "joints": {"LShoulderPitch": pitch, "LShoulderRoll": 0.3}},
                {"duration_s": 2.0, "joints": {"LShoulderPitch": 1.4, "LShoulderRoll": 0.1}},
                {"duration_s": 2.0, "joints": {"LShoulderPitch": pitch, "LShoulderRoll": 0.3}},
                {"duration_s": 2.0, "joints": {"LShoulderPitch": 1.4, "LShoulderRoll": 0.1}}
            ]}),
        )
        .unwrap();
        app::primitives::create(&app, "nao", primitive)
            .await
            .unwrap();
    }
    let fill = serde_json::from_value(
        json!({"fill": "missing", "iterations": CAMPAIGN_ITERATIONS, "seed": 3}),
    )
    .unwrap();
    let queued = app::simulations::simulate(&app, "nao", fill).await.unwrap();
    let sims = serde_json::to_value(&queued).unwrap()["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|job| job["iterations"].as_i64().unwrap())
        .sum();
    let started = Instant::now();
    let mut processes: Vec<Child> = (0..workers)
        .map(|_| {
            Command::new(env!("CARGO_BIN_EXE_profeasm"))
                .args(["worker", "--concurrency", "1", "--db"])
                .arg(location_arg(location))
                .env("PROFEASM_LOG", "warn")
                .stderr(Stdio::null())
                .spawn()
                .unwrap()
        })
        .collect();
    loop {
        let counts = jobs::count_by_status(&mut pool.acquire().await.unwrap())
            .await
            .unwrap();
        let pending = |status: JobStatus| counts.iter().any(|(s, _)| s == status.as_str());
        if !pending(JobStatus::Queued) && !pending(JobStatus::Running) {
            assert!(
                counts
                    .iter()
                    .all(|(s, _)| s == JobStatus::Succeeded.as_str()),
                "{counts:?}"
            );
            break;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let elapsed = started.elapsed();
    for process in &mut processes {
        let _ = process.kill();
        let _ = process.wait();
    }
    pool.close().await;
    (sims, elapsed)
}

fn location_arg(location: &Location) -> String {
    match location {
        Location::Sqlite(path) => path.display().to_string(),
        Location::Postgres(url) => url.clone(),
    }
}

/// A robot with one primitive per worker (so stores of different workers touch different
/// keys, as distinct jobs do), and the queue's pools, one per worker.
async fn setup(location: &Location) -> (i64, Vec<i64>, Vec<Pool>) {
    let pool = storage::open(location).await.unwrap();
    let mut conn = pool.acquire().await.unwrap();
    let name = Name::try_from("nao".to_string()).unwrap();
    let robot = storage::robots::insert(
        &mut conn,
        &storage::robots::NewRobot {
            name: &name,
            model: profeasm_core::domain::Model::NaoH25,
            sample_rate_hz: 100.0,
            initial_pose: None,
            velocity_fraction: 0.7,
            interpolation: profeasm_core::domain::InterpolationProfile::Linear,
        },
    )
    .await
    .unwrap();
    let mut primitives = Vec::new();
    for i in 0..QUEUE_WORKERS {
        let name = Name::try_from(format!("P{i}")).unwrap();
        let primitive = storage::primitives::insert(&mut conn, robot.id, &name, &[], None)
            .await
            .unwrap();
        primitives.push(primitive.id);
    }
    drop(conn);
    let mut pools = vec![pool];
    for _ in 1..QUEUE_WORKERS {
        pools.push(storage::open(location).await.unwrap());
    }
    (robot.id, primitives, pools)
}

/// Queues `count` one-iteration jobs in one transaction.
async fn queue(pool: &Pool, robot: i64, count: usize, iterations: i64) {
    let mut tx = storage::begin_write(pool).await.unwrap();
    let job = NewJob {
        kind: JobKind::Single,
        primitives: vec![Name::try_from("P0".to_string()).unwrap()],
        iterations,
        seed: 1,
    };
    for _ in 0..count {
        jobs::insert(&mut tx, robot, &job).await.unwrap();
    }
    tx.commit().await.unwrap();
}

/// Claims: each worker re-queues expired leases, claims and finishes, in a loop.
async fn claim_ceiling(backend: &str, location: &Location) -> Measured {
    let (robot, _, pools) = setup(location).await;
    queue(&pools[0], robot, 60_000, 1).await;
    timed(backend, pools, |i, pool, deadline| async move {
        let owner = format!("bench-{i}");
        let lease = Duration::from_secs(30);
        let mut claimed = 0;
        while Instant::now() < deadline {
            let mut conn = pool.acquire().await.unwrap();
            jobs::requeue_expired(&mut conn).await.unwrap();
            let Some(job) = jobs::claim(&mut conn, &owner, lease).await.unwrap() else {
                panic!("the queue ran dry: queue more jobs");
            };
            let claim = job.claim().expect("claimed with an owner");
            assert!(
                jobs::finish(&mut conn, job.id, &claim, JobStatus::Succeeded, None)
                    .await
                    .unwrap()
            );
            claimed += 1;
        }
        (claimed, pool)
    })
    .await
}

/// Iteration stores: each worker holds one long job and stores a recording of 500 samples per
/// axis with the job's count, one transaction each, in a loop (each worker's recordings are
/// of its own primitive, as distinct jobs' are of distinct keys).
async fn store_ceiling(backend: &str, location: &Location) -> Measured {
    let (robot, primitives, pools) = setup(location).await;
    queue(&pools[0], robot, QUEUE_WORKERS, 1_000_000).await;
    let samples: Vec<f64> = (0..500)
        .map(|i| (f64::from(i) * 0.01).sin() * 0.1)
        .collect();
    let samples = std::sync::Arc::new(samples);
    timed(backend, pools, |i, pool, deadline| {
        let (samples, primitive) = (samples.clone(), primitives[i]);
        async move {
            let owner = format!("bench-{i}");
            let lease = Duration::from_secs(60);
            let job = jobs::claim(&mut pool.acquire().await.unwrap(), &owner, lease)
                .await
                .unwrap()
                .expect("a job per worker");
            let claim = job.claim().expect("claimed with an owner");
            let mut stored = 0;
            while Instant::now() < deadline {
                let mut tx = storage::begin_store(&pool).await.unwrap();
                let recording = NewRecording {
                    key: RecordingKey::Single { primitive },
                    sample_rate_hz: 100.0,
                    angle_x: &samples,
                    angle_y: &samples,
                    source: Source::Simulated,
                    seed: Some(stored as i64),
                };
                recordings::insert(&mut tx, robot, &recording)
                    .await
                    .unwrap();
                assert!(
                    jobs::count_iteration(&mut tx, job.id, &claim, 0)
                        .await
                        .unwrap()
                );
                tx.commit().await.unwrap();
                stored += 1;
            }
            (stored, pool)
        }
    })
    .await
}
