//! Batch prediction and search throughput, in-process (the ProFeaSM core alone, one core; a
//! first batch that tabulates its segments, and later ones with the tables kept) and over
//! HTTP (the real service on a loopback port: parsing, the library cache or SQLite and
//! Process, JSON; the first request and the cached ones, from sending prepared bytes to the
//! answer's last byte), with a plain Python transcription of Algorithm 3
//! (`benches/algorithm3.py`) run on the same traces as the denominator of the speed ratios.
//!
//! Run with `cargo bench --bench predictions`. Workloads, as in docs/performance.md:
//! - charades: 6 primitives with 3 labels, the 48 generated sequences, m = 10 iterations;
//! - library: 20 primitives, 10,000 random sequences of 3–5 primitives, m = 1, every recording
//!   2–4 s at 100 Hz;
//! - search: k = 10 over 25 primitives a label, 8 labels in a fixed order (about 1.5 × 10^11
//!   candidates) and 6 labels in any order, recordings as above;
//! - repairs: `POST …/repairs` (k = 3, any order) of each of the charades robot's 48
//!   sequences, with one trial of each so that every answer is calibrated, over HTTP: the
//!   percentiles of the answers' times.

use profeasm::http::{AppState, ServiceConfig, router};
use profeasm_core::algorithms::{
    LabelOrder, Params, SearchLimits, Segment, SegmentTables, TraceSource, feasibility,
    predict_batch, predict_outcomes, search_safest,
};
use profeasm_core::batch::Traces;
use profeasm_core::domain::RecordingKey;
use serde_json::{Value, json};
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::{Duration, Instant};

const LABELS: [&str; 3] = ["angry", "sad", "surprised"];

struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() * n as f64) as usize % n
    }
}

/// A body-angle trace of 2–4 s at 100 Hz: a slow lean with a wobble.
fn trace(rng: &mut Lcg) -> Vec<f64> {
    let samples = 201 + rng.below(201);
    let (lean, wobble, phase) = (rng.next() * 0.3 - 0.15, rng.next() * 0.05, rng.next() * 6.0);
    (0..samples)
        .map(|i| {
            let t = i as f64 / 100.0;
            lean * t / 4.0 + wobble * (3.0 * t + phase).sin()
        })
        .collect()
}

/// Every key of a library of `n` primitives.
fn every_key(n: usize) -> Vec<RecordingKey<usize>> {
    let mut keys = Vec::new();
    for p in 0..n {
        keys.push(RecordingKey::Single { primitive: p });
        keys.push(RecordingKey::StartSingle { primitive: p });
        for q in (0..n).filter(|&q| q != p) {
            keys.push(RecordingKey::Interpolation { from: p, to: q });
        }
    }
    keys
}

/// `iterations` traces of each key.
fn record(
    keys: impl IntoIterator<Item = RecordingKey<usize>>,
    iterations: usize,
    rng: &mut Lcg,
) -> Vec<(RecordingKey<usize>, Vec<Vec<f64>>)> {
    keys.into_iter()
        .map(|k| (k, (0..iterations).map(|_| trace(rng)).collect()))
        .collect()
}

fn random_sequences(n: usize, count: usize, rng: &mut Lcg) -> Vec<Vec<usize>> {
    (0..count)
        .map(|_| {
            let length = 3 + rng.below(3);
            let mut sequence = vec![rng.below(n)];
            while sequence.len() < length {
                let next = rng.below(n);
                if next != *sequence.last().unwrap() {
                    sequence.push(next);
                }
            }
            sequence
        })
        .collect()
}

fn charades_sequences() -> Vec<Vec<usize>> {
    let labels = ["angry", "sad", "surprised"].map(String::from);
    let primitive_labels: Vec<Vec<String>> = (0..6).map(|p| vec![labels[p / 2].clone()]).collect();
    profeasm_core::algorithms::generate_sequences(&labels, &primitive_labels, LabelOrder::Any, 1000)
        .unwrap()
}

/// Runs `f` until at least a second has passed (at least 3 times) and returns the best time.
fn best_time(mut f: impl FnMut()) -> Duration {
    let (mut best, start, mut runs) = (Duration::MAX, Instant::now(), 0);
    while runs < 3 || start.elapsed() < Duration::from_secs(1) {
        let t = Instant::now();
        f();
        best = best.min(t.elapsed());
        runs += 1;
    }
    best
}

fn report(what: &str, sequences: usize, time: Duration) {
    println!(
        "{what:<58} {sequences:>6} seq  {:>9.2} ms  {:>10.0} seq/s",
        time.as_secs_f64() * 1e3,
        sequences as f64 / time.as_secs_f64()
    );
}

/// The JSON answer to a request with a JSON body.
fn http(addr: SocketAddr, method: &str, path: &str, body: &Value) -> Value {
    serde_json::from_slice(&exchange(addr, method, path, body.to_string().as_bytes()))
        .unwrap_or(Value::Null)
}

/// Sends a JSON body as it is and reads the whole answer's body: what a client waits for.
fn exchange(addr: SocketAddr, method: &str, path: &str, body: &[u8]) -> Vec<u8> {
    let mut stream = TcpStream::connect(addr).unwrap();
    write!(stream, "{method} {path} HTTP/1.1\r\nHost: bench\r\nConnection: close\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n", body.len()).unwrap();
    stream.write_all(body).unwrap();
    let mut raw = Vec::new();
    stream.read_to_end(&mut raw).unwrap();
    let split = raw.windows(4).position(|w| w == b"\r\n\r\n").unwrap();
    let head = String::from_utf8_lossy(&raw[..split]);
    assert!(head.starts_with("HTTP/1.1 20"), "{method} {path}: {head}");
    let mut payload = &raw[split + 4..];
    let mut body = Vec::new();
    if head
        .to_ascii_lowercase()
        .contains("transfer-encoding: chunked")
    {
        loop {
            let end = payload.windows(2).position(|w| w == b"\r\n").unwrap();
            let size =
                usize::from_str_radix(std::str::from_utf8(&payload[..end]).unwrap(), 16).unwrap();
            if size == 0 {
                break;
            }
            body.extend_from_slice(&payload[end + 2..end + 2 + size]);
            payload = &payload[end + 2 + size + 2..];
        }
    } else {
        body = payload.to_vec();
    }
    body
}

fn key_json(key: &RecordingKey<usize>, names: &[String]) -> Value {
    serde_json::to_value(key.map(|&p| names[p].clone())).unwrap()
}

/// The service on a loopback port over a temporary SQLite file, and that file.
struct Server {
    _runtime: tokio::runtime::Runtime,
    addr: SocketAddr,
    db_path: std::path::PathBuf,
}

impl Server {
    fn start() -> Self {
        let runtime = tokio::runtime::Runtime::new().unwrap();
        let db_path =
            std::env::temp_dir().join(format!("profeasm-bench-{}.db", std::process::id()));
        let db = runtime
            .block_on(profeasm::storage::open(
                &profeasm::storage::Location::Sqlite(db_path.clone()),
            ))
            .unwrap();
        let listener = runtime
            .block_on(tokio::net::TcpListener::bind("127.0.0.1:0"))
            .unwrap();
        let addr = listener.local_addr().unwrap();
        let app = router(AppState::new(db, ServiceConfig::default()));
        runtime.spawn(async move { axum::serve(listener, app).await.unwrap() });
        Self {
            _runtime: runtime,
            addr,
            db_path,
        }
    }

    /// A robot with primitives `P0…` (labelled as given) and every recorded iteration.
    fn upload(
        &self,
        robot: &str,
        labels_of: &[Vec<String>],
        recorded: &[(RecordingKey<usize>, Vec<Vec<f64>>)],
    ) -> Vec<String> {
        let names: Vec<String> = (0..labels_of.len()).map(|p| format!("P{p}")).collect();
        let body = json!({"name": robot, "model": "nao-h25", "sample_rate_hz": 100});
        http(self.addr, "POST", "/v1/robots", &body);
        for (name, labels) in names.iter().zip(labels_of) {
            let body = json!({"name": name, "labels": labels});
            http(
                self.addr,
                "POST",
                &format!("/v1/robots/{robot}/primitives"),
                &body,
            );
        }
        for (key, runs) in recorded {
            for run in runs {
                let mut body = key_json(key, &names);
                body["angle_x"] = json!(run);
                body["angle_y"] = json!(run);
                http(
                    self.addr,
                    "POST",
                    &format!("/v1/robots/{robot}/recordings"),
                    &body,
                );
            }
        }
        names
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        for suffix in ["", "-wal", "-shm"] {
            let _ = std::fs::remove_file(format!("{}{suffix}", self.db_path.display()));
        }
    }
}

/// What `benches/algorithm3.py` measured: sequences a second, and how many fell.
fn python_transcription(
    processed: &Traces,
    sequences: &[Vec<usize>],
    params: &Params,
) -> (f64, usize) {
    let mut single = serde_json::Map::new();
    let mut start_single = serde_json::Map::new();
    let mut interpolation = serde_json::Map::new();
    for (key, trace) in &processed.0 {
        let (map, name) = match *key {
            RecordingKey::Single { primitive } => (&mut single, primitive.to_string()),
            RecordingKey::StartSingle { primitive } => (&mut start_single, primitive.to_string()),
            RecordingKey::Interpolation { from, to } => {
                (&mut interpolation, format!("{from},{to}"))
            }
        };
        map.insert(name, json!(trace));
    }
    let workload = json!({
        "single": single, "start_single": start_single, "interpolation": interpolation,
        "sequences": sequences, "params": params,
    });
    let path = std::env::temp_dir().join(format!("profeasm-bench-{}.json", std::process::id()));
    std::fs::write(&path, workload.to_string()).unwrap();
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/algorithm3.py");
    let output = std::process::Command::new("python3")
        .arg(script)
        .arg(&path)
        .output()
        .expect("python3 runs");
    let _ = std::fs::remove_file(&path);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let measured: Value = serde_json::from_slice(&output.stdout).unwrap();
    let rate = measured["sequences"].as_f64().unwrap() / measured["seconds"].as_f64().unwrap();
    (rate, measured["falls"].as_u64().unwrap() as usize)
}

/// The first iteration of each key: what Process picks for m = 1.
fn first_iterations(recorded: &[(RecordingKey<usize>, Vec<Vec<f64>>)]) -> Traces {
    Traces(
        recorded
            .iter()
            .map(|(k, runs)| (*k, runs[0].as_slice().into()))
            .collect(),
    )
}

/// The sequences the Python transcription runs (a share of the batch: it is slow).
const PYTHON_SEQUENCES: usize = 2_000;

fn main() {
    let server = Server::start();
    let params = Params::default();
    let mut rng = Lcg(2014);
    for (robot, n, iterations, sequences, labelled) in [
        ("charades", 6, 10, charades_sequences(), true),
        (
            "library",
            20,
            1,
            random_sequences(20, 10_000, &mut Lcg(90)),
            false,
        ),
    ] {
        let recorded = record(every_key(n), iterations, &mut rng);
        let processed = first_iterations(&recorded);

        let cold = best_time(|| {
            std::hint::black_box(predict_batch(&processed, &sequences, &params, false));
        });
        report(
            &format!("{robot}: core, tabulating every segment, one core"),
            sequences.len(),
            cold,
        );
        // What the service's library cache holds after a first batch.
        let mut tables = SegmentTables::new(params);
        let _ = predict_outcomes(&processed, &sequences, &mut tables);
        let kept = std::sync::Arc::new(tables.added().clone());
        let core = best_time(|| {
            let mut tables = SegmentTables::with_shared(params, kept.clone());
            std::hint::black_box(predict_outcomes(&processed, &sequences, &mut tables));
        });
        report(
            &format!("{robot}: core, segment tables kept, one core"),
            sequences.len(),
            core,
        );
        report(
            &format!("{robot}: core feasibility per sequence (no sharing)"),
            sequences.len(),
            best_time(|| {
                for s in &sequences {
                    let segments: Vec<Segment<'_>> = s
                        .windows(2)
                        .map(|w| Segment {
                            interpolation: processed.interpolation(w[0], w[1]),
                            start_single: processed.start_single(w[1]),
                        })
                        .collect();
                    std::hint::black_box(feasibility(processed.single(s[0]), &segments, &params));
                }
            }),
        );

        let labels_of: Vec<Vec<String>> = (0..n)
            .map(|p| {
                if labelled {
                    vec![LABELS[p / 2].to_string()]
                } else {
                    Vec::new()
                }
            })
            .collect();
        let names = server.upload(robot, &labels_of, &recorded);
        let named: Vec<Vec<&str>> = sequences
            .iter()
            .map(|s| s.iter().map(|&p| names[p].as_str()).collect())
            .collect();
        let request = if labelled {
            json!({"generate": {"labels": LABELS}})
        } else {
            json!({"sequences": named})
        };
        // A planner sends bytes it has; the answer is read to its last byte and decoded
        // after the clock stops (a typed client decodes faster than this DOM).
        let request = request.to_string().into_bytes();
        let path = format!("/v1/robots/{robot}/predictions");
        let first = Instant::now();
        exchange(server.addr, "POST", &path, &request);
        report(
            &format!("{robot}: HTTP POST /predictions, first (nothing cached)"),
            sequences.len(),
            first.elapsed(),
        );
        let mut answer = Vec::new();
        let over_http = best_time(|| {
            answer = exchange(server.addr, "POST", &path, &request);
        });
        report(
            &format!("{robot}: HTTP POST /predictions (m = {iterations}), cached"),
            sequences.len(),
            over_http,
        );
        let decoding = Instant::now();
        let answer: Value = serde_json::from_slice(&answer).unwrap();
        let decoding = decoding.elapsed();
        let falls = |results: &[Value]| results.iter().filter(|r| r["falls"] == true).count();
        let expected = predict_batch(&processed, &sequences, &params, false);
        assert_eq!(
            falls(answer["results"].as_array().unwrap()),
            expected.iter().filter(|(o, _)| o.falls).count(),
            "the service and the core disagree"
        );
        println!(
            "{robot}: decoding the answer ({} bytes) into a serde_json DOM, not counted above: {:.1} ms",
            answer.to_string().len(),
            decoding.as_secs_f64() * 1e3
        );

        if !labelled {
            let sample = &sequences[..PYTHON_SEQUENCES.min(sequences.len())];
            let (python, python_falls) = python_transcription(&processed, sample, &params);
            let falls = predict_batch(&processed, sample, &params, false)
                .iter()
                .filter(|(o, _)| o.falls)
                .count();
            assert_eq!(
                python_falls, falls,
                "the transcription and the core disagree"
            );
            let rate = |time: Duration| sequences.len() as f64 / time.as_secs_f64();
            println!(
                "{robot}: Python transcription of Algorithm 3 ({} sequences): {python:.0} seq/s; core {:.0}× (tabulating {:.0}×), HTTP {:.0}× of it",
                sample.len(),
                rate(core) / python,
                rate(cold) / python,
                rate(over_http) / python,
            );
        }
    }
    search_benchmarks(&server);
    repairs_benchmark(&server);
}

/// Rounds of the 48 charades repairs whose times make the percentiles.
const REPAIR_ROUNDS: usize = 10;

/// `POST …/repairs` of every charades sequence over HTTP, after one trial of each (a random
/// outcome) so that each answer fits its calibration: p50, p95 and the worst of
/// [`REPAIR_ROUNDS`] rounds, the first (nothing of the ensemble's lanes tabulated) apart.
fn repairs_benchmark(server: &Server) {
    let sequences = charades_sequences();
    let named = |s: &[usize]| -> Vec<String> { s.iter().map(|&p| format!("P{p}")).collect() };
    let mut rng = Lcg(48);
    for s in &sequences {
        let trial = json!({"sequence": named(s), "fell": rng.next() < 0.3});
        http(server.addr, "POST", "/v1/robots/charades/trials", &trial);
    }
    let path = "/v1/robots/charades/repairs";
    let mut times: Vec<Duration> = Vec::new();
    let mut first = None;
    for round in 0..=REPAIR_ROUNDS {
        for s in &sequences {
            let request = json!({"sequence": named(s), "order": "any", "k": 3});
            let started = Instant::now();
            let answer = http(server.addr, "POST", path, &request);
            let time = started.elapsed();
            assert_eq!(answer["calibrated"], true, "{answer}");
            assert_eq!(answer["exhausted"], true, "{answer}");
            if round == 0 {
                first.get_or_insert(time);
            } else {
                times.push(time);
            }
        }
    }
    times.sort_unstable();
    let at = |q: f64| times[((times.len() - 1) as f64 * q).round() as usize].as_secs_f64() * 1e3;
    println!(
        "repairs of the 48 charades sequences (m = 10, calibrated on 48 trials), HTTP POST /repairs over {} answers: p50 {:.2} ms, p95 {:.2} ms, max {:.2} ms; the very first {:.2} ms, client time",
        times.len(),
        at(0.5),
        at(0.95),
        at(1.0),
        first.expect("a first answer").as_secs_f64() * 1e3,
    );
}

/// k = 10 searches over 25 primitives a label, in-process on one core and (fixed order)
/// over HTTP.
fn search_benchmarks(server: &Server) {
    let params = Params::default();
    for (labels, order) in [(8, LabelOrder::Fixed), (6, LabelOrder::Any)] {
        let labels: Vec<String> = (0..labels).map(|l| format!("l{l}")).collect();
        let labels_of: Vec<Vec<String>> = (0..labels.len() * 25)
            .map(|p| vec![labels[p / 25].clone()])
            .collect();
        let keys = profeasm_core::batch::search_keys(&labels, &labels_of, order).unwrap();
        let recorded = record(keys, 1, &mut Lcg(8));
        let processed = first_iterations(&recorded);
        let limits = SearchLimits {
            k: 10,
            max_prefixes: 1_000_000,
        };
        let mut found = None;
        let mut kept = SegmentTables::new(params);
        let search = |tables: &mut SegmentTables| {
            search_safest(
                &[&processed],
                &mut [tables],
                &labels,
                &labels_of,
                order,
                limits,
            )
            .unwrap()
        };
        let cold = best_time(|| {
            kept = SegmentTables::new(params);
            found = Some(search(&mut kept));
        });
        let kept = std::sync::Arc::new(kept.added().clone());
        let warm = best_time(|| {
            std::hint::black_box(search(&mut SegmentTables::with_shared(
                params,
                kept.clone(),
            )));
        });
        let found = found.unwrap();
        println!(
            "search {} labels × 25, {order:?}: core {:.1} ms tabulating, {:.1} ms tables kept, one core; {} candidates, {} prefixes explored, exhausted {}, {} recordings",
            labels.len(),
            cold.as_secs_f64() * 1e3,
            warm.as_secs_f64() * 1e3,
            found.candidates,
            found.explored,
            found.exhausted,
            recorded.len(),
        );
        if order == LabelOrder::Fixed {
            let robot = format!("search-{}", labels.len());
            server.upload(&robot, &labels_of, &recorded);
            let request = json!({"labels": labels, "order": "fixed", "k": 10});
            let path = format!("/v1/robots/{robot}/searches");
            let first = Instant::now();
            http(server.addr, "POST", &path, &request);
            let first = first.elapsed();
            let mut answer = Value::Null;
            let time = best_time(|| {
                answer = http(server.addr, "POST", &path, &request);
            });
            assert_eq!(answer["exhausted"], true);
            println!(
                "search {} labels × 25, Fixed: HTTP POST /searches {:.1} ms first, {:.1} ms cached, client time",
                labels.len(),
                first.as_secs_f64() * 1e3,
                time.as_secs_f64() * 1e3
            );
        }
    }
}
