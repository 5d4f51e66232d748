//! What operators see: a request id on every response and on every log line written while a
//! request is handled, one log line per finished request, and `GET /metrics` in the
//! Prometheus text format.

use super::export_route;
use crate::app::library::CacheStats;
use axum::extract::{MatchedPath, Request, State};
use axum::http::{HeaderName, HeaderValue};
use axum::middleware::Next;
use axum::response::Response;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;
use tracing::Instrument;

/// The header that carries a request's id, both ways.
pub const REQUEST_ID: HeaderName = HeaderName::from_static("x-request-id");
/// A caller's own request id is kept when it is this short and made of these characters, so
/// ids from a gateway line up across services; anything else is replaced by ours.
const MAX_REQUEST_ID_CHARS: usize = 64;

/// Upper bounds of the latency histogram's buckets, in seconds.
const LATENCY_BUCKETS_S: [f64; 12] = [
    0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 10.0,
];

/// What is counted for one route template and method.
#[derive(Default)]
struct RouteStats {
    by_status: BTreeMap<u16, u64>,
    /// Latency counts per bucket (not cumulative; rendering accumulates).
    buckets: [u64; LATENCY_BUCKETS_S.len()],
    sum_s: f64,
    count: u64,
}

/// Request counters and latencies by route template (not by concrete path, which would let
/// clients grow the label set without bound), plus the service's own counters.
pub struct Metrics {
    /// Distinguishes the ids of this process from those of earlier runs.
    process_tag: String,
    next_request: AtomicU64,
    routes: Mutex<BTreeMap<(String, String), RouteStats>>,
    predicted_sequences: AtomicU64,
    prediction_batches: AtomicU64,
}

impl Default for Metrics {
    fn default() -> Self {
        let started = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default();
        Metrics {
            process_tag: format!("{:x}{:x}", started.as_secs(), std::process::id()),
            next_request: AtomicU64::new(1),
            routes: Mutex::default(),
            predicted_sequences: AtomicU64::new(0),
            prediction_batches: AtomicU64::new(0),
        }
    }
}

impl Metrics {
    /// Counts one answered batch of `sequences` predictions.
    pub fn count_predictions(&self, sequences: usize) {
        self.prediction_batches.fetch_add(1, Ordering::Relaxed);
        self.predicted_sequences
            .fetch_add(sequences as u64, Ordering::Relaxed);
    }

    fn request_id(&self, given: Option<&HeaderValue>) -> HeaderValue {
        let acceptable = |id: &&HeaderValue| {
            let bytes = id.as_bytes();
            !bytes.is_empty()
                && bytes.len() <= MAX_REQUEST_ID_CHARS
                && bytes
                    .iter()
                    .all(|b| b.is_ascii_alphanumeric() || b"-_.:".contains(b))
        };
        match given.filter(acceptable) {
            Some(id) => id.clone(),
            None => {
                let n = self.next_request.fetch_add(1, Ordering::Relaxed);
                HeaderValue::try_from(format!("{}-{n}", self.process_tag))
                    .expect("hex digits, a dash and digits")
            }
        }
    }

    fn record(&self, method: String, route: String, status: u16, seconds: f64) {
        let mut routes = self.routes.lock().unwrap_or_else(|e| e.into_inner());
        let stats = routes.entry((route, method)).or_default();
        *stats.by_status.entry(status).or_default() += 1;
        if let Some(bucket) = LATENCY_BUCKETS_S.iter().position(|&le| seconds <= le) {
            stats.buckets[bucket] += 1;
        }
        stats.sum_s += seconds;
        stats.count += 1;
    }

    /// The Prometheus text exposition (format 0.0.4) of every series, with `jobs` the number
    /// of simulation jobs per status and `library` what the library cache holds and served.
    pub fn render(&self, jobs: &[(String, i64)], library: CacheStats) -> String {
        let routes = self.routes.lock().unwrap_or_else(|e| e.into_inner());
        let labels =
            |route: &str, method: &str| format!("route=\"{}\",method=\"{method}\"", escape(route));
        let mut out = String::new();
        out.push_str(
            "# HELP profeasm_http_requests_total HTTP requests answered, by route template, method and status.\n\
             # TYPE profeasm_http_requests_total counter\n",
        );
        for ((route, method), stats) in routes.iter() {
            let labels = labels(route, method);
            for (status, count) in &stats.by_status {
                let _ = writeln!(
                    out,
                    "profeasm_http_requests_total{{{labels},status=\"{status}\"}} {count}"
                );
            }
        }
        out.push_str(
            "# HELP profeasm_http_request_duration_seconds Time from receiving a request to its response head, by route template and method.\n\
             # TYPE profeasm_http_request_duration_seconds histogram\n",
        );
        for ((route, method), stats) in routes.iter() {
            let labels = labels(route, method);
            let mut cumulative = 0;
            for (le, count) in LATENCY_BUCKETS_S.iter().zip(stats.buckets) {
                cumulative += count;
                let _ = writeln!(
                    out,
                    "profeasm_http_request_duration_seconds_bucket{{{labels},le=\"{le}\"}} {cumulative}"
                );
            }
            let _ = writeln!(
                out,
                "profeasm_http_request_duration_seconds_bucket{{{labels},le=\"+Inf\"}} {}\n\
                 profeasm_http_request_duration_seconds_sum{{{labels}}} {}\n\
                 profeasm_http_request_duration_seconds_count{{{labels}}} {}",
                stats.count, stats.sum_s, stats.count
            );
        }
        drop(routes);
        let _ = write!(
            out,
            "# HELP profeasm_predicted_sequences_total Sequences predicted, over all batches.\n\
             # TYPE profeasm_predicted_sequences_total counter\n\
             profeasm_predicted_sequences_total {}\n\
             # HELP profeasm_prediction_batches_total Prediction requests answered with predictions.\n\
             # TYPE profeasm_prediction_batches_total counter\n\
             profeasm_prediction_batches_total {}\n\
             # HELP profeasm_jobs Simulation jobs in the database, by status.\n\
             # TYPE profeasm_jobs gauge\n",
            self.predicted_sequences.load(Ordering::Relaxed),
            self.prediction_batches.load(Ordering::Relaxed),
        );
        for (status, count) in jobs {
            let _ = writeln!(out, "profeasm_jobs{{status=\"{status}\"}} {count}");
        }
        let _ = write!(
            out,
            "# HELP profeasm_library_cache_keys_total Recording keys batches needed, by where their processed traces came from.\n\
             # TYPE profeasm_library_cache_keys_total counter\n\
             profeasm_library_cache_keys_total{{source=\"cache\"}} {}\n\
             profeasm_library_cache_keys_total{{source=\"database\"}} {}\n\
             # HELP profeasm_library_cache_bytes Bytes of processed traces and segment tables cached.\n\
             # TYPE profeasm_library_cache_bytes gauge\n\
             profeasm_library_cache_bytes {}\n\
             # HELP profeasm_library_cache_robots Robots with a cached library.\n\
             # TYPE profeasm_library_cache_robots gauge\n\
             profeasm_library_cache_robots {}\n",
            library.served_keys, library.loaded_keys, library.bytes, library.robots,
        );
        out
    }
}

/// Label values in the text format escape backslashes, quotes and newlines.
fn escape(value: &str) -> String {
    value
        .replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}

/// Gives the request its id, runs it inside a span carrying that id (so every log line of
/// the request has it), records its route, status and latency, and logs the outcome.
pub async fn observe(
    State(metrics): State<Arc<Metrics>>,
    request: Request,
    next: Next,
) -> Response {
    let started = Instant::now();
    let id = metrics.request_id(request.headers().get(&REQUEST_ID));
    let method = request.method().as_str().to_owned();
    // Unrouted paths share one label so scanners cannot inflate the series.
    let route = match request.extensions().get::<MatchedPath>() {
        None => "unmatched",
        Some(matched) => {
            export_route(matched.as_str(), request.uri().path()).unwrap_or(matched.as_str())
        }
    }
    .to_owned();
    let span = tracing::info_span!(
        "request",
        request_id = id.to_str().unwrap_or_default(),
        method = %method,
        route = %route,
    );
    let mut response = next.run(request).instrument(span.clone()).await;
    let seconds = started.elapsed().as_secs_f64();
    let status = response.status();
    metrics.record(method, route, status.as_u16(), seconds);
    span.in_scope(|| {
        let latency_ms = seconds * 1000.0;
        if status.is_server_error() {
            tracing::error!(status = status.as_u16(), latency_ms, "answered");
        } else {
            tracing::info!(status = status.as_u16(), latency_ms, "answered");
        }
    });
    response.headers_mut().insert(REQUEST_ID, id);
    response
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn request_ids_are_kept_when_sane_and_made_otherwise() {
        let metrics = Metrics::default();
        let theirs = HeaderValue::from_static("gw-42.a:b_c");
        assert_eq!(metrics.request_id(Some(&theirs)), theirs);
        let made = [
            metrics.request_id(None),
            metrics.request_id(Some(&HeaderValue::from_static("has space"))),
            metrics.request_id(Some(&HeaderValue::from_str(&"x".repeat(65)).unwrap())),
        ];
        assert_ne!(made[0], made[1]);
        assert_ne!(made[1], made[2]);
        for id in made {
            assert!(id.to_str().unwrap().starts_with(&metrics.process_tag));
        }
    }

    #[test]
    fn the_histogram_is_cumulative_and_counts_every_request() {
        let metrics = Metrics::default();
        let record = |status, seconds| metrics.record("GET".into(), "/a".into(), status, seconds);
        record(200, 0.0005);
        record(404, 0.03);
        record(200, 99.0);
        let library = CacheStats {
            bytes: 4096,
            robots: 1,
            served_keys: 7,
            loaded_keys: 3,
        };
        let text = metrics.render(&[("queued".into(), 2)], library);
        let line = |prefix: &str| {
            text.lines()
                .find(|l| l.starts_with(prefix))
                .unwrap_or_else(|| panic!("{prefix} missing from\n{text}"))
                .rsplit(' ')
                .next()
                .unwrap()
                .to_owned()
        };
        let series = "profeasm_http_request_duration_seconds";
        let labels = "route=\"/a\",method=\"GET\"";
        assert_eq!(
            line(&format!("{series}_bucket{{{labels},le=\"0.001\"}}")),
            "1"
        );
        assert_eq!(
            line(&format!("{series}_bucket{{{labels},le=\"0.05\"}}")),
            "2"
        );
        assert_eq!(line(&format!("{series}_bucket{{{labels},le=\"10\"}}")), "2");
        assert_eq!(
            line("profeasm_library_cache_keys_total{source=\"cache\"}"),
            "7"
        );
        assert_eq!(line("profeasm_library_cache_bytes"), "4096");
        assert_eq!(
            line(&format!("{series}_bucket{{{labels},le=\"+Inf\"}}")),
            "3"
        );
        assert_eq!(line(&format!("{series}_count{{{labels}}}")), "3");
        assert_eq!(
            line("profeasm_http_requests_total{route=\"/a\",method=\"GET\",status=\"200\"}"),
            "2"
        );
        assert_eq!(line("profeasm_jobs{status=\"queued\"}"), "2");
    }

    #[test]
    fn label_values_are_escaped() {
        assert_eq!(escape("a\"b\\c\nd"), "a\\\"b\\\\c\\nd");
    }
}
