//! Batch prediction throughput, in-process (the ProFeaSM core alone) and over HTTP (the real
//! service on a loopback port: parsing, loading recordings from SQLite, Process, JSON).
//!
//! Run with `cargo bench --bench predictions`. Two workloads, as in the README:
//! - charades: 6 primitives with 3 labels, the 48 generated sequences, m = 10 iterations;
//! - library: 20 primitives, 10,000 random sequences of 3–5 primitives, m = 1, every recording
//!   2–4 s at 100 Hz.

use profeasm::http::{AppState, ServiceConfig, router};
use profeasm_core::algorithms::{Library, Params, Segment, feasibility, predict_batch};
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

/// Every key of a library of `n` primitives, with `iterations` traces each.
fn library(
    n: usize,
    iterations: usize,
    rng: &mut Lcg,
) -> Vec<(RecordingKey<usize>, Vec<Vec<f64>>)> {
    let mut keys = Vec::new();
    for p in 0..n {
        keys.push(RecordingKey::Single { primitive: p });
        keys.push(RecordingKey::StartSingle { primitive: p });
        for q in (0..n).filter(|&q| q != p) {
            keys.push(RecordingKey::Interpolation { from: p, to: q });
        }
    }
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
    profeasm_core::algorithms::generate_sequences(
        &labels,
        &primitive_labels,
        profeasm_core::algorithms::LabelOrder::Any,
        1000,
    )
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

fn http(addr: SocketAddr, method: &str, path: &str, body: &Value) -> Value {
    let mut stream = TcpStream::connect(addr).unwrap();
    let body = body.to_string();
    write!(stream, "{method} {path} HTTP/1.1\r\nHost: bench\r\nConnection: close\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}", body.len()).unwrap();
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
    serde_json::from_slice(&body).unwrap_or(Value::Null)
}

fn key_json(key: &RecordingKey<usize>, names: &[String]) -> Value {
    serde_json::to_value(key.map(|&p| names[p].clone())).unwrap()
}

fn main() {
    let runtime = tokio::runtime::Runtime::new().unwrap();
    let db_path = std::env::temp_dir().join(format!("profeasm-bench-{}.db", std::process::id()));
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
        let recorded = library(n, iterations, &mut rng);
        let names: Vec<String> = (0..n).map(|p| format!("P{p}")).collect();
        let processed = Traces(
            recorded
                .iter()
                .map(|(k, runs)| (*k, runs[0].clone()))
                .collect(),
        );

        report(
            &format!("{robot}: core predict_batch (shared prefixes)"),
            sequences.len(),
            best_time(|| {
                std::hint::black_box(predict_batch(&processed, &sequences, &params, false));
            }),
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

        http(
            addr,
            "POST",
            "/v1/robots",
            &json!({"name": robot, "model": "nao-h25", "sample_rate_hz": 100}),
        );
        for (p, name) in names.iter().enumerate() {
            let labels = if labelled {
                json!([LABELS[p / 2]])
            } else {
                json!([])
            };
            http(
                addr,
                "POST",
                &format!("/v1/robots/{robot}/primitives"),
                &json!({"name": name, "labels": labels}),
            );
        }
        for (key, runs) in &recorded {
            for run in runs {
                let mut body = key_json(key, &names);
                body["angle_x"] = json!(run);
                body["angle_y"] = json!(run);
                http(
                    addr,
                    "POST",
                    &format!("/v1/robots/{robot}/recordings"),
                    &body,
                );
            }
        }
        let named: Vec<Vec<&str>> = sequences
            .iter()
            .map(|s| s.iter().map(|&p| names[p].as_str()).collect())
            .collect();
        let request = if labelled {
            json!({"generate": {"labels": ["angry", "sad", "surprised"]}})
        } else {
            json!({"sequences": named})
        };
        report(
            &format!("{robot}: HTTP POST /predictions (m = {iterations})"),
            sequences.len(),
            best_time(|| {
                std::hint::black_box(http(
                    addr,
                    "POST",
                    &format!("/v1/robots/{robot}/predictions"),
                    &request,
                ));
            }),
        );
    }
    for suffix in ["", "-wal", "-shm"] {
        let _ = std::fs::remove_file(format!("{}{suffix}", db_path.display()));
    }
}
