//! Starting the real binary's `serve` on port 0 and learning where it listens.

use std::io::{BufRead, BufReader};
use std::net::SocketAddr;
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};

/// Every line a started server has written to stderr so far.
pub type Log = Arc<Mutex<Vec<String>>>;

/// Spawns `serve` (the command as the caller set it up: the binary, `serve --addr
/// 127.0.0.1:0`, its flags and environment) with stderr piped, reads its log until the line
/// that gives the bound address (`addr=` in text logs, `"addr":"` in JSON ones), and keeps
/// draining the log into the returned [`Log`] so the server never blocks on a full pipe.
///
/// # Panics
/// If the binary does not start, or exits before it says where it listens.
pub fn spawn_serving(mut command: Command) -> (Child, SocketAddr, Log) {
    let mut child = command
        .env("NO_COLOR", "1")
        .env_remove("PROFEASM_TOKEN")
        .env_remove("PROFEASM_TOKEN_FILE")
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let mut log = BufReader::new(child.stderr.take().expect("stderr is piped"));
    let mut line = String::new();
    let addr = loop {
        line.clear();
        assert!(
            log.read_line(&mut line).expect("the log reads") > 0,
            "the server exited before listening"
        );
        let text_addr = line.split("addr=").nth(1);
        let json_addr = line.split("\"addr\":\"").nth(1);
        if let Some(rest) = text_addr.or(json_addr) {
            break rest
                .split(|c: char| c.is_whitespace() || c == '"')
                .next()
                .expect("an address follows")
                .parse()
                .expect("a socket address");
        }
    };
    let lines: Log = Arc::new(Mutex::new(vec![line]));
    let keep = lines.clone();
    std::thread::spawn(move || {
        for line in log.lines().map_while(Result::ok) {
            keep.lock().expect("not poisoned").push(line);
        }
    });
    (child, addr, lines)
}
