//! The real binary: over TCP on port 0, with graceful shutdown, and durability across SIGKILL
//! (what it refuses to start with: `startup`).

use crate::helpers::{SPEC, TestDb, TestResponse, sqlite_only, temp_db_path};
use axum::http::{HeaderMap, HeaderValue, Method, StatusCode};
use profeasm_test_support::serving::spawn_serving;
use serde_json::{Value, json};
use std::ffi::OsStr;
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::Duration;

pub(crate) struct Server {
    pub(crate) child: Child,
    pub(crate) addr: SocketAddr,
    /// Every line the server has written to stderr so far.
    pub(crate) log: Arc<Mutex<Vec<String>>>,
}

impl Server {
    /// Starts `profeasm serve` on a free port and reads the bound address from its log.
    pub(crate) fn start(db: impl AsRef<OsStr>) -> Server {
        Self::start_with(db, &[])
    }

    pub(crate) fn start_with(db: impl AsRef<OsStr>, args: &[&str]) -> Server {
        Self::start_in(db, args, "text")
    }

    /// Starts the server with its logs in `log_format` (`text` or `json`).
    fn start_in(db: impl AsRef<OsStr>, args: &[&str], log_format: &str) -> Server {
        let mut command = Command::new(env!("CARGO_BIN_EXE_profeasm"));
        command
            .args(["serve", "--addr", "127.0.0.1:0", "--db"])
            .arg(db)
            .args(args)
            .env("PROFEASM_LOG_FORMAT", log_format)
            .env("PROFEASM_LOG", "info");
        let (child, addr, log) = spawn_serving(command);
        Server { child, addr, log }
    }

    /// One HTTP/1.1 request over a fresh connection, checked against the contract.
    pub(crate) fn call(&self, method: Method, path: &str, body: Option<Value>) -> TestResponse {
        self.call_with(method, path, body, "")
    }

    /// [`Server::call`] with extra header lines (each ending in `\r\n`).
    pub(crate) fn call_with(
        &self,
        method: Method,
        path: &str,
        body: Option<Value>,
        extra_headers: &str,
    ) -> TestResponse {
        let body = body.map(|b| b.to_string()).unwrap_or_default();
        self.send(method, path, "application/json", &body, extra_headers)
    }

    /// Sends a body of any media type.
    fn send(
        &self,
        method: Method,
        path: &str,
        content_type: &str,
        body: &str,
        extra_headers: &str,
    ) -> TestResponse {
        let mut stream = TcpStream::connect(self.addr).unwrap();
        stream
            .set_read_timeout(Some(Duration::from_secs(30)))
            .unwrap();
        write!(
            stream,
            "{method} {path} HTTP/1.1\r\nHost: {}\r\nConnection: close\r\nContent-Type: {content_type}\r\n{extra_headers}Content-Length: {}\r\n\r\n{body}",
            self.addr,
            body.len()
        )
        .unwrap();
        let mut raw = Vec::new();
        stream.read_to_end(&mut raw).unwrap();
        let split = raw
            .windows(4)
            .position(|w| w == b"\r\n\r\n")
            .expect("a header block");
        let head = String::from_utf8_lossy(&raw[..split]).to_string();
        let mut lines = head.lines();
        let status: u16 = lines
            .next()
            .unwrap()
            .split_whitespace()
            .nth(1)
            .unwrap()
            .parse()
            .unwrap();
        let mut headers = HeaderMap::new();
        for line in lines {
            let (name, value) = line.split_once(':').unwrap();
            headers.insert(
                axum::http::HeaderName::from_bytes(name.trim().as_bytes()).unwrap(),
                HeaderValue::from_str(value.trim()).unwrap(),
            );
        }
        let mut body = raw[split + 4..].to_vec();
        if headers
            .get("transfer-encoding")
            .is_some_and(|v| v == "chunked")
        {
            body = dechunk(&body);
        }
        let response = TestResponse {
            status: StatusCode::from_u16(status).unwrap(),
            headers,
            body,
        };
        SPEC.check(&method, path.split('?').next().unwrap_or(path), &response);
        response
    }

    /// Registers the robot `nao` (H25, 100 Hz) with one recording-only primitive.
    fn robot_with_primitive(&self, primitive: &str) {
        self.call(
            Method::POST,
            "/v1/robots",
            Some(json!({"name": "nao", "model": "nao-h25", "sample_rate_hz": 100})),
        )
        .expect(201);
        self.call(
            Method::POST,
            "/v1/robots/nao/primitives",
            Some(json!({"name": primitive})),
        )
        .expect(201);
    }

    pub(crate) fn signal(&self, signal: &str) {
        let status = Command::new("kill")
            .args([&format!("-{signal}"), &self.child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn dechunk(mut body: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    loop {
        let line_end = body.windows(2).position(|w| w == b"\r\n").unwrap();
        let size =
            usize::from_str_radix(std::str::from_utf8(&body[..line_end]).unwrap().trim(), 16)
                .unwrap();
        if size == 0 {
            return out;
        }
        out.extend_from_slice(&body[line_end + 2..line_end + 2 + size]);
        body = &body[line_end + 2 + size + 2..];
    }
}

#[test]
fn json_logs_carry_the_request_id_the_response_has() {
    let db = TestDb::blocking("json-logs");
    let server = Server::start_in(&db, &[], "json");
    let ours = server.call_with(
        Method::GET,
        "/v1/robots/none",
        None,
        "X-Request-Id: probe-7\r\n",
    );
    ours.problem(404);
    assert_eq!(ours.headers["x-request-id"], "probe-7");
    let made = server.call(Method::GET, "/healthz", None);
    let made_id = made.headers["x-request-id"].to_str().unwrap().to_owned();
    assert_ne!(made_id, "probe-7");

    let answered = |id: &str| -> Option<Value> {
        let log = server.log.lock().unwrap();
        log.iter()
            .filter_map(|line| serde_json::from_str::<Value>(line).ok())
            .find(|entry| entry["span"]["request_id"] == id && entry["message"] == "answered")
    };
    let deadline = std::time::Instant::now() + Duration::from_secs(10);
    let (ours, made) = loop {
        if let (Some(a), Some(b)) = (answered("probe-7"), answered(&made_id)) {
            break (a, b);
        }
        assert!(
            std::time::Instant::now() < deadline,
            "no log lines for the requests"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(ours["status"], 404);
    assert_eq!(ours["span"]["route"], "/v1/robots/{robot}");

    // A line a use case writes inside its own span still names the request.
    server.robot_with_primitive("Wave");
    let log: String = (0..5)
        .map(|i| format!("{},0.1,0.2\n", f64::from(i) / 100.0))
        .collect();
    server
        .send(
            Method::POST,
            "/v1/robots/nao/recordings?kind=single&primitive=Wave",
            "text/csv",
            &format!("t,angle_x,angle_y\n{log}"),
            "X-Request-Id: probe-csv\r\n",
        )
        .expect(201);
    let read_log = loop {
        let found = server
            .log
            .lock()
            .unwrap()
            .iter()
            .filter_map(|line| serde_json::from_str::<Value>(line).ok())
            .find(|entry| entry["message"] == "read a body-angle log");
        if let Some(entry) = found {
            break entry;
        }
        assert!(
            std::time::Instant::now() < deadline,
            "no log line of the upload"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(
        read_log["spans"][0]["request_id"], "probe-csv",
        "{read_log}"
    );
    assert_eq!(read_log["span"]["name"], "upload", "{read_log}");
    assert_eq!(made["status"], 200);
    assert!(
        server
            .log
            .lock()
            .unwrap()
            .iter()
            .all(|line| serde_json::from_str::<Value>(line).is_ok()),
        "every log line is one JSON object"
    );
    drop(server);
}

#[test]
fn serves_over_tcp_and_finishes_in_flight_requests_on_sigterm() {
    let db = TestDb::blocking("tcp");
    let mut server = Server::start(&db);
    // The line that says it listens gives a newcomer the page and the docs to open.
    let listening = server.log.lock().unwrap()[0].clone();
    let root = format!("http://{}/", server.addr);
    for url in [root.clone(), format!("{root}docs")] {
        assert!(listening.contains(&url), "{url} in {listening}");
    }
    assert_eq!(
        server.call(Method::GET, "/healthz", None).expect(200),
        json!({"status": "ok"})
    );
    server
        .call(Method::GET, "/v1/robots/none", None)
        .problem(404);

    // A request whose body is still arriving when SIGTERM comes must still be answered.
    let body = json!({"name": "nao", "model": "nao-h25", "sample_rate_hz": 100}).to_string();
    let (head, tail) = body.split_at(10);
    let mut stream = TcpStream::connect(server.addr).unwrap();
    stream
        .set_read_timeout(Some(Duration::from_secs(30)))
        .unwrap();
    write!(
        stream,
        "POST /v1/robots HTTP/1.1\r\nHost: test\r\nConnection: close\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{head}",
        body.len()
    )
    .unwrap();
    stream.flush().unwrap();
    std::thread::sleep(Duration::from_millis(200));
    server.signal("TERM");
    std::thread::sleep(Duration::from_millis(300));
    stream.write_all(tail.as_bytes()).unwrap();
    let mut answer = String::new();
    stream.read_to_string(&mut answer).unwrap();
    assert!(
        answer.starts_with("HTTP/1.1 201"),
        "the in-flight request was answered: {answer}"
    );

    let status = server.child.wait().unwrap();
    assert!(status.success(), "a graceful stop exits 0, got {status}");
    let server = Server::start(&db);
    server.call(Method::GET, "/v1/robots/nao", None).expect(200);
    drop(server);
}

#[test]
fn a_request_that_never_completes_does_not_hold_the_shutdown_forever() {
    let db = TestDb::blocking("drain");
    let mut server = Server::start_with(&db, &["--drain-seconds", "1"]);
    let mut stream = TcpStream::connect(server.addr).unwrap();
    write!(stream, "POST /v1/robots HTTP/1.1\r\nHost: test\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{{").unwrap();
    stream.flush().unwrap();
    std::thread::sleep(Duration::from_millis(200));
    server.signal("TERM");
    let started = std::time::Instant::now();
    let status = server.child.wait().unwrap();
    assert!(status.success(), "{status}");
    assert!(
        started.elapsed() < Duration::from_secs(10),
        "stopped after the drain time, not never"
    );
    drop(stream);
}

#[test]
fn acknowledged_writes_survive_sigkill() {
    let db = TestDb::blocking("kill");
    let server = Server::start(&db);
    server
        .call(
            Method::POST,
            "/v1/robots",
            Some(json!({"name": "nao", "model": "nao-h25", "sample_rate_hz": 100})),
        )
        .expect(201);
    server
        .call(
            Method::POST,
            "/v1/robots/nao/primitives",
            Some(json!({"name": "A", "labels": ["x"]})),
        )
        .expect(201);
    let mut ids = Vec::new();
    for i in 0..20 {
        let sample = f64::from(i) / 100.0;
        let stored = server
            .call(
                Method::POST,
                "/v1/robots/nao/recordings",
                Some(json!({"kind": "single", "primitive": "A", "angle_x": [sample, 0.5], "angle_y": [0.25, sample]})),
            )
            .expect(201);
        ids.push((stored["id"].as_i64().unwrap(), sample));
    }
    server.signal("KILL");
    drop(server);

    let server = Server::start(&db);
    assert_eq!(
        server
            .call(Method::GET, "/v1/robots/nao/primitives/A", None)
            .expect(200)["labels"],
        json!(["x"])
    );
    for (id, sample) in ids {
        let recording = server
            .call(
                Method::GET,
                &format!("/v1/robots/nao/recordings/{id}"),
                None,
            )
            .expect(200);
        assert_eq!(recording["angle_x"], json!([sample, 0.5]));
        assert_eq!(recording["angle_y"], json!([0.25, sample]));
    }
    drop(server);
}

/// A small tmpfs, unmounted when dropped; None where this process may not mount one.
struct Tmpfs(std::path::PathBuf);

impl Tmpfs {
    fn mount(size: &str) -> Option<Tmpfs> {
        let dir = temp_db_path("tmpfs").with_extension("dir");
        std::fs::create_dir_all(&dir).unwrap();
        let mounted = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(&dir)
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if mounted {
            Some(Tmpfs(dir))
        } else {
            let _ = std::fs::remove_dir(&dir);
            None
        }
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.0).status();
        let _ = std::fs::remove_dir(&self.0);
    }
}

#[test]
fn a_full_disk_is_507_stores_nothing_and_recovers_once_space_is_freed() {
    if sqlite_only("a_full_disk_is_507_stores_nothing_and_recovers_once_space_is_freed") {
        return;
    }
    let Some(disk) = Tmpfs::mount("8m") else {
        eprintln!("skipped: cannot mount a tmpfs here (it needs root on Linux)");
        return;
    };
    let db = disk.0.join("profeasm.db");
    let server = Server::start_with(&db, &["--simulation-workers", "0"]);
    server.robot_with_primitive("A");
    // Fill what is left of the disk.
    let filler = disk.0.join("filler");
    let mut file = std::fs::File::create(&filler).unwrap();
    let chunk = vec![7u8; 64 * 1024];
    while file.write_all(&chunk).is_ok() {}
    drop(file);

    let samples: Vec<f64> = (0..20_000).map(|i| f64::from(i) * 1e-5).collect();
    let recording =
        json!({"kind": "single", "primitive": "A", "angle_x": samples, "angle_y": samples});
    let full = server.call(
        Method::POST,
        "/v1/robots/nao/recordings",
        Some(recording.clone()),
    );
    let problem = full.problem(507);
    assert_eq!(problem["type"], "urn:profeasm:problem:insufficient-storage");
    assert!(
        problem["detail"].as_str().unwrap().contains("Free space"),
        "{problem}"
    );
    // Reads still work, and nothing of the refused upload was stored.
    let listed = server
        .call(Method::GET, "/v1/robots/nao/recordings", None)
        .expect(200);
    assert_eq!(listed["items"], json!([]));

    std::fs::remove_file(&filler).unwrap();
    server
        .call(Method::POST, "/v1/robots/nao/recordings", Some(recording))
        .expect(201);
    drop(server);
}

#[test]
fn silent_sockets_cannot_lock_clients_out() {
    let db = TestDb::blocking("silent");
    let server = Server::start_with(
        &db,
        &["--max-connections", "4", "--header-timeout-seconds", "1"],
    );
    // More silent connections than the server serves at once: each sends nothing.
    let silent: Vec<TcpStream> = (0..8)
        .map(|_| TcpStream::connect(server.addr).unwrap())
        .collect();
    let started = std::time::Instant::now();
    server.call(Method::GET, "/healthz", None).expect(200);
    let waited = started.elapsed();
    // Four silent ones hold the four slots and four more wait ahead of the client in the
    // backlog: each four are dropped by the 1 s header timeout, then the client is served.
    assert!(
        waited >= Duration::from_millis(1500),
        "served after {waited:?}: the connection cap did not hold"
    );
    assert!(
        waited < Duration::from_secs(5),
        "a client waited {waited:?}"
    );
    drop(silent);
    drop(server);
}

#[test]
fn sigterm_is_not_held_by_idle_connections() {
    let db = TestDb::blocking("idle");
    let mut server = Server::start(&db);
    server.call(Method::GET, "/healthz", None).expect(200);
    // An idle connection that never sends a request, well inside the 10 s header timeout.
    let _idle = TcpStream::connect(server.addr).unwrap();
    std::thread::sleep(Duration::from_millis(100));
    let started = std::time::Instant::now();
    server.signal("TERM");
    let status = loop {
        if let Some(status) = server.child.try_wait().unwrap() {
            break status;
        }
        assert!(
            started.elapsed() < Duration::from_secs(5),
            "the server still runs {:?} after SIGTERM",
            started.elapsed()
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    assert!(status.success(), "{status}");
    drop(server);
}

#[test]
fn large_uploads_wait_for_a_slot_small_requests_do_not() {
    let db = TestDb::blocking("uploads");
    let server = Server::start_with(
        &db,
        &["--max-large-uploads", "1", "--simulation-workers", "0"],
    );
    server.robot_with_primitive("A");
    // A slow client holds the one slot: it declares 2 MB and sends a few bytes.
    let mut slow = TcpStream::connect(server.addr).unwrap();
    write!(
        slow,
        "POST /v1/robots/nao/recordings HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 2000000\r\n\r\n{{\"kind\":"
    )
    .unwrap();
    std::thread::sleep(Duration::from_millis(200));

    let samples: Vec<f64> = (0..100_000).map(|i| f64::from(i) * 1e-6).collect();
    let body = json!({"kind": "single", "primitive": "A", "angle_x": samples, "angle_y": samples});
    assert!(body.to_string().len() > 1024 * 1024, "a large body");
    let (done, finished) = std::sync::mpsc::channel();
    std::thread::scope(|scope| {
        let server = &server;
        scope.spawn(move || {
            let answer = server.call(Method::POST, "/v1/robots/nao/recordings", Some(body));
            done.send(answer.status.as_u16()).unwrap();
        });
        // A small request is not held up.
        server.call(Method::GET, "/healthz", None).expect(200);
        assert!(
            finished.recv_timeout(Duration::from_millis(1500)).is_err(),
            "the second large upload did not wait for the slot"
        );
        drop(slow); // the slow client gives up: its slot frees
        assert_eq!(finished.recv_timeout(Duration::from_secs(20)).unwrap(), 201);
    });
    drop(server);
}

#[test]
fn heads_past_the_limits_are_431_problems_at_any_size_the_transport_buffers() {
    let db = TestDb::blocking("heads");
    let server = Server::start(&db);
    let one_large = format!("X-Filler: {}\r\n", "x".repeat(600 * 1024));
    let many_small: String = (0..20_000).map(|i| format!("X-F{i}: 1\r\n")).collect();
    // Far past the service's 32 KiB and 64 fields, past hyper's defaults (about 400 KiB, 100
    // fields, which answered bare), within the transport's 1 MiB and 24,576 fields.
    for (what, extra) in [("600 KB header", one_large), ("20,000 fields", many_small)] {
        let response = server.call_with(Method::GET, "/v1/robots", None, &extra);
        assert_eq!(response.status, 431, "{what}");
        assert_eq!(
            response.content_type().as_deref(),
            Some("application/problem+json"),
            "{what}"
        );
        let problem = response.json();
        assert!(
            problem["detail"]
                .as_str()
                .unwrap()
                .contains("this server reads at most 64 fields of 32768 bytes"),
            "{what}: {problem}"
        );
    }
    drop(server);
}
