//! How long imports take as files grow (docs/performance.md §Imports): a body-angle CSV log of
//! 10,000, 100,000 and 1,000,000 rows uploaded over HTTP to the real binary (`profeasm serve`
//! on a loopback port over a temporary SQLite file), the same samples as JSON beside it, and
//! every file parser in-process at three sizes. Each figure is the best of three runs; time
//! per row (or keyframe, or message) stays flat when the import is linear.
//!
//! Run with `cargo bench --bench imports`. A 1,000,000-row log is about 26 MB, past the
//! default 16 MiB body limit, so the server is started with `--max-body-bytes 67108864`.

use profeasm_core::domain::Keyframe;
use profeasm_formats::{choregraphe, imu_csv, ros_bag, webots, xar};
use profeasm_test_support::serving::spawn_serving;
use std::fmt::Write as _;
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::process::{Child, Command};
use std::time::{Duration, Instant};

/// The body limit the server is started with: room for the 1,000,000-sample JSON body.
const MAX_BODY_BYTES: usize = 64 << 20;
/// The robot's rate, at which the logs are written (so none is resampled).
const RATE_HZ: f64 = 100.0;
/// Rows of the uploaded logs.
const ROWS: [usize; 3] = [10_000, 100_000, 1_000_000];
/// Keyframes of the keyframe files (10,000 is the most a primitive may have).
const KEYFRAMES: [usize; 3] = [1_000, 3_000, 10_000];
/// Joints of every keyframe, as many as a NAO H25 has.
const JOINTS: usize = 26;

fn main() {
    let server = Server::start();
    server.setup();
    println!("| import | size | bytes | best of 3 | per unit |");
    println!("|---|---|---|---|---|");
    for rows in ROWS {
        let (angle_x, angle_y) = trace(rows);
        let csv = csv(&angle_x, &angle_y);
        let time = best_of_3(|| server.upload("text/csv", "?kind=single&primitive=P", &csv));
        report("CSV over HTTP, 201", rows, "row", csv.len(), time);
        let json = serde_json::json!({
            "kind": "single", "primitive": "P", "angle_x": angle_x, "angle_y": angle_y,
        })
        .to_string()
        .into_bytes();
        let time = best_of_3(|| server.upload("application/json", "", &json));
        report("JSON over HTTP, 201", rows, "sample", json.len(), time);
    }
    for rows in ROWS {
        let (angle_x, angle_y) = trace(rows);
        let text = String::from_utf8(csv(&angle_x, &angle_y)).unwrap();
        let time = best_of_3(|| {
            let trace = imu_csv::parse(&text, RATE_HZ, None).unwrap();
            assert!(trace.rows == rows && !trace.resampled);
        });
        report("CSV parser", rows, "row", text.len(), time);
        let bag = ros_bag::write_body_angles(&angle_x, &angle_y, RATE_HZ);
        let time = best_of_3(|| {
            assert_eq!(ros_bag::parse(&bag, RATE_HZ, None).unwrap().rows, rows);
        });
        report("ROS 2 bag parser", rows, "message", bag.len(), time);
    }
    for count in KEYFRAMES {
        let keyframes = keyframes(count);
        let motion = webots::write(&keyframes);
        let time = best_of_3(|| assert_eq!(webots::parse(&motion).unwrap().len(), count));
        report(
            "Webots .motion parser",
            count,
            "keyframe",
            motion.len(),
            time,
        );
        let python = choregraphe_python(&keyframes);
        let time = best_of_3(|| {
            assert_eq!(
                choregraphe::parse_python(&python, None).unwrap().len(),
                count
            );
        });
        report(
            "Choregraphe Python parser",
            count,
            "keyframe",
            python.len(),
            time,
        );
        let timeline = xar_timeline(count);
        let time = best_of_3(|| assert_eq!(xar::parse(&timeline, None).unwrap().len(), count));
        report(
            "Choregraphe .xar parser",
            count,
            "keyframe",
            timeline.len(),
            time,
        );
    }
}

fn report(what: &str, size: usize, unit: &str, bytes: usize, time: Duration) {
    println!(
        "| {what} | {size} {unit}s | {:.1} MB | {:.3} s | {:.2} µs/{unit} |",
        bytes as f64 / 1e6,
        time.as_secs_f64(),
        time.as_secs_f64() * 1e6 / size as f64
    );
}

fn best_of_3(mut run: impl FnMut()) -> Duration {
    (0..3)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed()
        })
        .min()
        .unwrap()
}

/// A slow lean with some sway, as a robot standing through a long recording would log it.
fn trace(rows: usize) -> (Vec<f64>, Vec<f64>) {
    (0..rows)
        .map(|i| {
            let t = i as f64 / RATE_HZ;
            (0.01 * (t * 0.7).sin(), 0.05 * (t / 3600.0).min(1.0))
        })
        .unzip()
}

/// The trace as a log writes it: seconds with two decimals, angles with six.
fn csv(angle_x: &[f64], angle_y: &[f64]) -> Vec<u8> {
    let mut text = String::from("t,angle_x,angle_y\n");
    for (i, (x, y)) in angle_x.iter().zip(angle_y).enumerate() {
        let _ = writeln!(text, "{:.2},{x:.6},{y:.6}", i as f64 / RATE_HZ);
    }
    text.into_bytes()
}

/// `count` keyframes of 40 ms moving every joint.
fn keyframes(count: usize) -> Vec<Keyframe> {
    (0..count)
        .map(|k| Keyframe {
            duration_s: 0.04,
            joints: (0..JOINTS)
                .map(|j| (format!("Joint{j}"), ((k * 7 + j) % 100) as f64 / 100.0))
                .collect(),
        })
        .collect()
}

/// The keyframes as Choregraphe's simplified Python export writes them.
fn choregraphe_python(keyframes: &[Keyframe]) -> String {
    let mut text = String::from("names = list()\ntimes = list()\nkeys = list()\n\n");
    for j in 0..JOINTS {
        let joint = format!("Joint{j}");
        let times: Vec<String> = (1..=keyframes.len())
            .map(|k| format!("{:.2}", k as f64 * 0.04))
            .collect();
        let keys: Vec<String> = keyframes
            .iter()
            .map(|k| k.joints[&joint].to_string())
            .collect();
        let _ = writeln!(text, "names.append(\"{joint}\")");
        let _ = writeln!(text, "times.append([{}])", times.join(", "));
        let _ = writeln!(text, "keys.append([{}])\n", keys.join(", "));
    }
    text
}

/// A `behavior.xar` timeline of `count` frames at 25 fps with a key of every joint on each.
fn xar_timeline(count: usize) -> String {
    let mut text = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<ChoregrapheProject xar_version=\"3\">\n\
         <Box name=\"root\">\n<Timeline enable=\"1\" fps=\"25\" start_frame=\"1\">\n\
         <ActuatorList model=\"nao\">\n",
    );
    for j in 0..JOINTS {
        let _ = writeln!(
            text,
            "<ActuatorCurve name=\"value\" actuator=\"Joint{j}\" mute=\"0\" unit=\"0\">"
        );
        for k in 1..=count {
            let _ = writeln!(
                text,
                "  <Key frame=\"{}\" value=\"{}\" />",
                k + 1,
                ((k * 7 + j) % 100) as f64 / 10.0
            );
        }
        text.push_str("</ActuatorCurve>\n");
    }
    text.push_str("</ActuatorList>\n</Timeline>\n</Box>\n</ChoregrapheProject>\n");
    text
}

/// `profeasm serve` on a free loopback port over a temporary SQLite file, with no simulation
/// workers.
struct Server {
    child: Child,
    addr: SocketAddr,
    db: std::path::PathBuf,
}

impl Server {
    fn start() -> Self {
        let db = std::env::temp_dir().join(format!("profeasm-imports-{}.db", std::process::id()));
        let mut command = Command::new(env!("CARGO_BIN_EXE_profeasm"));
        command
            .args([
                "serve",
                "--addr",
                "127.0.0.1:0",
                "--simulation-workers",
                "0",
            ])
            .arg("--max-body-bytes")
            .arg(MAX_BODY_BYTES.to_string())
            .arg("--db")
            .arg(&db)
            .env("PROFEASM_LOG", "warn,profeasm=info");
        // Only warnings are logged after start-up; what the log keeps is never read.
        let (child, addr, _log) = spawn_serving(command);
        Server { child, addr, db }
    }

    /// The robot `nao` (100 Hz) and its primitive `P`.
    fn setup(&self) {
        let robot = br#"{"name": "nao", "model": "nao-h25", "sample_rate_hz": 100}"#;
        self.post("/v1/robots", "application/json", robot, 201);
        let primitive = br#"{"name": "P"}"#;
        self.post(
            "/v1/robots/nao/primitives",
            "application/json",
            primitive,
            201,
        );
    }

    /// One recording of robot `nao`, answered 201.
    fn upload(&self, content_type: &str, query: &str, body: &[u8]) {
        let path = format!("/v1/robots/nao/recordings{query}");
        self.post(&path, content_type, body, 201);
    }

    /// A POST on a fresh connection, read to the answer's last byte; panics on another status.
    fn post(&self, path: &str, content_type: &str, body: &[u8], status: u16) {
        let mut stream = TcpStream::connect(self.addr).unwrap();
        write!(
            stream,
            "POST {path} HTTP/1.1\r\nHost: bench\r\nConnection: close\r\nContent-Type: {content_type}\r\nContent-Length: {}\r\n\r\n",
            body.len()
        )
        .unwrap();
        stream.write_all(body).unwrap();
        let mut answer = Vec::new();
        stream.read_to_end(&mut answer).unwrap();
        let answer = String::from_utf8_lossy(&answer);
        assert!(
            answer.starts_with(&format!("HTTP/1.1 {status} ")),
            "POST {path}: {}",
            answer.chars().take(600).collect::<String>()
        );
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        for suffix in ["", "-wal", "-shm"] {
            let _ = std::fs::remove_file(format!("{}{suffix}", self.db.display()));
        }
    }
}
