//! The series the process records as it works, in one `prometheus-client` registry: the HTTP
//! layer counts requests and predictions into it, the simulation workers their iterations and
//! jobs, and `GET /metrics` encodes it with the series read at scrape time. A leaf module: it
//! knows no layer of the service, so each of them may record into it.

use profeasm_core::domain::{JobKind, JobStatus};
use prometheus_client::encoding::EncodeLabelSet;
use prometheus_client::encoding::text::{encode_eof, encode_registry};
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::histogram::Histogram;
use prometheus_client::registry::{Registry, Unit};
use std::time::Duration;

/// Upper bounds of the request latency buckets (s).
const LATENCY_BUCKETS_S: [f64; 12] = [
    0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 10.0,
];

/// Upper bounds of the real-time factor buckets (simulated seconds per wall second).
const REAL_TIME_FACTOR_BUCKETS: [f64; 12] = [
    0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 512.0,
];

/// Upper bounds of the job duration buckets (s): a one-iteration job takes under a second, a
/// large fill an hour.
const JOB_DURATION_BUCKETS_S: [f64; 15] = [
    0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0, 120.0, 300.0, 600.0, 1200.0, 1800.0, 3600.0,
];

/// A request's series: its route template (never the concrete path, which would let clients
/// grow the label set without bound), method and status.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct RequestLabels {
    route: String,
    method: String,
    status: u16,
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct RouteLabels {
    route: String,
    method: String,
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct JobLabels {
    kind: &'static str,
    outcome: &'static str,
}

type Histograms<L> = Family<L, Histogram, fn() -> Histogram>;

/// The registry and the families recorded into it; shared by `Arc`.
#[derive(Debug)]
pub struct Metrics {
    registry: Registry,
    requests: Family<RequestLabels, Counter>,
    request_duration: Histograms<RouteLabels>,
    predicted_sequences: Counter,
    prediction_batches: Counter,
    real_time_factor: Histogram,
    job_duration: Histograms<JobLabels>,
    storage_retries: Counter,
}

impl Default for Metrics {
    fn default() -> Self {
        let requests = Family::default();
        let request_duration: Histograms<RouteLabels> =
            Family::new_with_constructor(|| Histogram::new(LATENCY_BUCKETS_S));
        let predicted_sequences = Counter::default();
        let prediction_batches = Counter::default();
        let real_time_factor = Histogram::new(REAL_TIME_FACTOR_BUCKETS);
        let job_duration: Histograms<JobLabels> =
            Family::new_with_constructor(|| Histogram::new(JOB_DURATION_BUCKETS_S));
        let storage_retries = Counter::default();
        let mut registry = Registry::default();
        registry.register(
            "profeasm_http_requests",
            "HTTP requests answered, by route template, method and status",
            requests.clone(),
        );
        registry.register_with_unit(
            "profeasm_http_request_duration",
            "Time from receiving a request to its response head, by route template and method",
            Unit::Seconds,
            request_duration.clone(),
        );
        registry.register(
            "profeasm_predicted_sequences",
            "Sequences predicted, over all batches",
            predicted_sequences.clone(),
        );
        registry.register(
            "profeasm_prediction_batches",
            "Prediction requests answered with predictions",
            prediction_batches.clone(),
        );
        registry.register(
            "profeasm_simulation_real_time_factor",
            "Simulated seconds (settling included) per wall second, a histogram over the \
             simulation iterations this process's workers finished",
            real_time_factor.clone(),
        );
        registry.register_with_unit(
            "profeasm_job_duration",
            "Time from this process's claim of a simulation job to its end, by kind and \
             outcome (succeeded, failed, cancelled while it ran)",
            Unit::Seconds,
            job_duration.clone(),
        );
        registry.register(
            "profeasm_job_storage_retries",
            "Failed attempts of this process's simulation jobs to store an iteration, each \
             with an error that may pass (disk full, connection lost, a lock timeout) and \
             tried again after a backoff",
            storage_retries.clone(),
        );
        Metrics {
            registry,
            requests,
            request_duration,
            predicted_sequences,
            prediction_batches,
            real_time_factor,
            job_duration,
            storage_retries,
        }
    }
}

impl Metrics {
    /// Counts one answered request and its latency.
    pub fn record_request(&self, route: &str, method: &str, status: u16, latency: Duration) {
        let (route, method) = (route.to_owned(), method.to_owned());
        self.request_duration
            .get_or_create(&RouteLabels {
                route: route.clone(),
                method: method.clone(),
            })
            .observe(latency.as_secs_f64());
        self.requests
            .get_or_create(&RequestLabels {
                route,
                method,
                status,
            })
            .inc();
    }

    /// Counts one answered batch of `sequences` predictions.
    pub fn count_predictions(&self, sequences: usize) {
        self.prediction_batches.inc();
        self.predicted_sequences.inc_by(sequences as u64);
    }

    /// Records one finished simulation iteration: `simulated_s` of physics in `wall` time.
    pub fn observe_iteration(&self, simulated_s: f64, wall: Duration) {
        self.real_time_factor
            .observe(simulated_s / wall.as_secs_f64());
    }

    /// Records a job this process ended with `outcome`, `ran` after claiming it.
    pub fn observe_job(&self, kind: JobKind, outcome: JobStatus, ran: Duration) {
        self.job_duration
            .get_or_create(&JobLabels {
                kind: kind.as_str(),
                outcome: outcome.as_str(),
            })
            .observe(ran.as_secs_f64());
    }

    /// Counts a failed store that a job tries again.
    pub fn count_storage_retry(&self) {
        self.storage_retries.inc();
    }

    /// The OpenMetrics text of the recorded series, then of `sampled` (series the caller read
    /// for this scrape), then `# EOF`.
    pub fn encode(&self, sampled: &Registry) -> String {
        let mut text = String::new();
        encode_registry(&mut text, &self.registry)
            .and_then(|()| encode_registry(&mut text, sampled))
            .and_then(|()| encode_eof(&mut text))
            .expect("writing to a String does not fail");
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value of the sample named `series` (with its labels) in `text`.
    fn sample(text: &str, series: &str) -> f64 {
        text.lines()
            .find_map(|line| line.strip_prefix(series)?.strip_prefix(' ')?.parse().ok())
            .unwrap_or_else(|| panic!("{series} missing from\n{text}"))
    }

    #[test]
    fn each_family_keeps_its_name_labels_and_buckets() {
        let metrics = Metrics::default();
        let ms = Duration::from_millis;
        metrics.record_request("/a", "GET", 200, ms(0));
        metrics.record_request("/a", "GET", 404, ms(30));
        metrics.record_request("/a", "GET", 200, ms(99_000));
        metrics.count_predictions(3);
        metrics.observe_iteration(3.0, ms(500));
        metrics.observe_job(JobKind::Sequence, JobStatus::Cancelled, ms(1500));
        let text = metrics.encode(&Registry::default());
        let latency = |le: &str| {
            let series = r#"profeasm_http_request_duration_seconds_bucket{le=""#;
            sample(
                &text,
                &format!(r#"{series}{le}",route="/a",method="GET"}}"#),
            )
        };
        assert_eq!(latency("0.001"), 1.0);
        assert_eq!(latency("0.05"), 2.0);
        assert_eq!(latency("10.0"), 2.0);
        assert_eq!(latency("+Inf"), 3.0);
        assert_eq!(
            sample(
                &text,
                r#"profeasm_http_requests_total{route="/a",method="GET",status="200"}"#
            ),
            2.0
        );
        assert_eq!(sample(&text, "profeasm_predicted_sequences_total"), 3.0);
        assert_eq!(sample(&text, "profeasm_prediction_batches_total"), 1.0);
        assert_eq!(
            sample(&text, "profeasm_simulation_real_time_factor_sum"),
            6.0
        );
        assert_eq!(
            sample(
                &text,
                r#"profeasm_simulation_real_time_factor_bucket{le="4.0"}"#
            ),
            0.0
        );
        assert_eq!(
            sample(
                &text,
                r#"profeasm_simulation_real_time_factor_bucket{le="8.0"}"#
            ),
            1.0
        );
        let job = r#"kind="sequence",outcome="cancelled""#;
        let job_bucket = |le: &str| {
            let series = format!(r#"profeasm_job_duration_seconds_bucket{{le="{le}",{job}}}"#);
            sample(&text, &series)
        };
        assert_eq!(
            sample(
                &text,
                &format!("profeasm_job_duration_seconds_sum{{{job}}}")
            ),
            1.5
        );
        assert_eq!(job_bucket("1.0"), 0.0);
        assert_eq!(job_bucket("2.5"), 1.0);
        assert!(text.ends_with("# EOF\n"), "{text}");
    }
}
