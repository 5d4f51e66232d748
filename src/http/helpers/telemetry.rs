//! What operators see: a request id on every response and on every log line written while a
//! request is handled, one log line per finished request, and `GET /metrics` in the
//! OpenMetrics text format.

use super::export_route;
use crate::app::jobs::Overview;
use crate::app::library::CacheStats;
use crate::metrics::Metrics;
use axum::extract::{MatchedPath, Request, State};
use axum::http::{HeaderName, HeaderValue};
use axum::middleware::Next;
use axum::response::Response;
use prometheus_client::encoding::EncodeLabelSet;
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::{ConstGauge, Gauge};
use prometheus_client::registry::{Registry, Unit};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;
use tracing::Instrument;

/// The header that carries a request's id, both ways.
pub const REQUEST_ID: HeaderName = HeaderName::from_static("x-request-id");
/// A caller's own request id is kept when it is this short and made of these characters, so
/// ids from a gateway line up across services; anything else is replaced by ours.
const MAX_REQUEST_ID_CHARS: usize = 64;

/// What `GET /metrics` answers: OpenMetrics 1.0, which Prometheus scrapes natively and which
/// `prometheus-client` writes.
pub const METRICS_CONTENT_TYPE: &str = "application/openmetrics-text; version=1.0.0; charset=utf-8";

/// Gives each request its id.
pub struct RequestIds {
    /// Distinguishes the ids of this process from those of earlier runs.
    process_tag: String,
    next: AtomicU64,
}

impl Default for RequestIds {
    fn default() -> Self {
        let started = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default();
        RequestIds {
            process_tag: format!("{:x}{:x}", started.as_secs(), std::process::id()),
            next: AtomicU64::new(1),
        }
    }
}

impl RequestIds {
    fn id(&self, given: Option<&HeaderValue>) -> HeaderValue {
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
                let n = self.next.fetch_add(1, Ordering::Relaxed);
                HeaderValue::try_from(format!("{}-{n}", self.process_tag))
                    .expect("hex digits, a dash and digits")
            }
        }
    }
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct StatusLabel {
    status: &'static str,
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct SourceLabel {
    source: &'static str,
}

/// The exposition: the series the process recorded, then those read for this scrape: the
/// simulation jobs in the database and what the library cache holds and served.
pub fn render(metrics: &Metrics, jobs: &Overview, library: CacheStats) -> String {
    let mut sampled = Registry::default();
    let by_status = Family::<StatusLabel, Gauge>::default();
    for &(status, count) in &jobs.by_status {
        let label = StatusLabel {
            status: status.as_str(),
        };
        by_status.get_or_create(&label).set(count);
    }
    sampled.register(
        "profeasm_jobs",
        "Simulation jobs in the database, by status (the queued ones are the queue's depth)",
        by_status,
    );
    sampled.register_with_unit(
        "profeasm_jobs_oldest_queued_age",
        "How long ago the oldest queued job was created (0 when none is queued)",
        Unit::Seconds,
        ConstGauge::new(jobs.oldest_queued_age_s.unwrap_or(0.0)),
    );
    let CacheStats {
        bytes,
        robots,
        served_keys,
        loaded_keys,
    } = library;
    let keys = Family::<SourceLabel, Counter>::default();
    keys.get_or_create(&SourceLabel { source: "cache" })
        .inc_by(served_keys);
    keys.get_or_create(&SourceLabel { source: "database" })
        .inc_by(loaded_keys);
    sampled.register(
        "profeasm_library_cache_keys",
        "Recording keys batches needed, by where their processed traces came from",
        keys,
    );
    sampled.register_with_unit(
        "profeasm_library_cache",
        "Processed traces and segment tables cached",
        Unit::Bytes,
        ConstGauge::new(bytes as i64),
    );
    sampled.register(
        "profeasm_library_cache_robots",
        "Robots with a cached library",
        ConstGauge::new(robots as i64),
    );
    metrics.encode(&sampled)
}

/// Gives the request its id, runs it inside a span carrying that id (so every log line of
/// the request has it), records its route, status and latency, and logs the outcome.
pub async fn observe(
    State(ids): State<Arc<RequestIds>>,
    State(metrics): State<Arc<Metrics>>,
    request: Request,
    next: Next,
) -> Response {
    let started = Instant::now();
    let id = ids.id(request.headers().get(&REQUEST_ID));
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
    let latency = started.elapsed();
    let status = response.status();
    metrics.record_request(&route, &method, status.as_u16(), latency);
    span.in_scope(|| {
        let latency_ms = latency.as_secs_f64() * 1000.0;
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
    use profeasm_core::domain::JobStatus;

    #[test]
    fn request_ids_are_kept_when_sane_and_made_otherwise() {
        let ids = RequestIds::default();
        let theirs = HeaderValue::from_static("gw-42.a:b_c");
        assert_eq!(ids.id(Some(&theirs)), theirs);
        let made = [
            ids.id(None),
            ids.id(Some(&HeaderValue::from_static("has space"))),
            ids.id(Some(&HeaderValue::from_str(&"x".repeat(65)).unwrap())),
        ];
        assert_ne!(made[0], made[1]);
        assert_ne!(made[1], made[2]);
        for id in made {
            assert!(id.to_str().unwrap().starts_with(&ids.process_tag));
        }
    }

    #[test]
    fn a_scrape_reads_every_job_status_the_queues_age_and_the_cache() {
        let jobs = Overview {
            by_status: JobStatus::ALL
                .iter()
                .map(|&status| (status, i64::from(status == JobStatus::Queued) * 2))
                .collect(),
            oldest_queued_age_s: Some(12.5),
        };
        let library = CacheStats {
            bytes: 4096,
            robots: 1,
            served_keys: 7,
            loaded_keys: 3,
        };
        let text = render(&Metrics::default(), &jobs, library);
        let lines: Vec<&str> = text.lines().collect();
        for (series, value) in [
            (r#"profeasm_jobs{status="queued"}"#, "2"),
            (r#"profeasm_jobs{status="cancelled"}"#, "0"),
            ("profeasm_jobs_oldest_queued_age_seconds", "12.5"),
            (r#"profeasm_library_cache_keys_total{source="cache"}"#, "7"),
            (
                r#"profeasm_library_cache_keys_total{source="database"}"#,
                "3",
            ),
            ("profeasm_library_cache_bytes", "4096"),
            ("profeasm_library_cache_robots", "1"),
        ] {
            let line = format!("{series} {value}");
            assert!(
                lines.contains(&line.as_str()),
                "{line} missing from\n{text}"
            );
        }
        let statuses = lines.iter().filter(|l| l.starts_with("profeasm_jobs{"));
        assert_eq!(statuses.count(), JobStatus::ALL.len());
        assert_eq!(lines.last(), Some(&"# EOF"));
        let empty = Overview {
            by_status: Vec::new(),
            oldest_queued_age_s: None,
        };
        let text = render(&Metrics::default(), &empty, library);
        assert!(
            text.contains("\nprofeasm_jobs_oldest_queued_age_seconds 0.0\n"),
            "{text}"
        );
    }
}
