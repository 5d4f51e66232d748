//! Operations: metrics by route template, simulations and the job queue, and the request id
//! on responses.

use crate::helpers::TestApp;
use serde_json::json;
use std::collections::HashMap;

/// The value of the sample whose series-and-labels part is `series`.
pub fn sample(metrics: &str, series: &str) -> Option<f64> {
    metrics
        .lines()
        .find_map(|line| line.strip_prefix(series)?.strip_prefix(' ')?.parse().ok())
}

/// The sum of the samples named `name` whose labels include `label`.
fn total(metrics: &str, name: &str, label: &str) -> f64 {
    metrics
        .lines()
        .filter_map(|line| line.strip_prefix(name)?.strip_prefix('{'))
        .filter_map(|rest| rest.split_once("} "))
        .filter(|(labels, _)| labels.split(',').any(|l| l == label))
        .map(|(_, value)| value.parse::<f64>().unwrap())
        .sum()
}

/// Checks that `text` is an OpenMetrics text exposition: `# HELP`, `# TYPE` and `# UNIT`
/// lines naming each family once, every sample `name{label="value",…} value` of a declared
/// family with its type's suffixes, and `# EOF` last.
fn assert_openmetrics(text: &str) {
    let body = text
        .strip_suffix("# EOF\n")
        .unwrap_or_else(|| panic!("no # EOF at the end of\n{text}"));
    let is_name = |name: &str| {
        name.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
            && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
    };
    let mut families: HashMap<&str, &str> = HashMap::new();
    for line in body.lines() {
        if let Some(comment) = line.strip_prefix("# ") {
            let mut words = comment.splitn(3, ' ');
            let (kind, family, rest) = (words.next(), words.next(), words.next());
            let (Some(kind), Some(family), Some(rest)) = (kind, family, rest) else {
                panic!("a comment without a family and text: {line}");
            };
            assert!(is_name(family), "{line}");
            match kind {
                "HELP" => assert!(!rest.contains('"'), "unescaped quote: {line}"),
                "TYPE" => assert!(
                    families.insert(family, rest).is_none(),
                    "{family} declared twice"
                ),
                "UNIT" => assert!(family.ends_with(&format!("_{rest}")), "{line}"),
                _ => panic!("not a HELP, TYPE or UNIT line: {line}"),
            }
            continue;
        }
        let (series, value) = line
            .rsplit_once(' ')
            .unwrap_or_else(|| panic!("no value: {line}"));
        assert!(value.parse::<f64>().is_ok(), "not a number: {line}");
        let name = match series.split_once('{') {
            None => series,
            Some((name, labels)) => {
                let labels = labels
                    .strip_suffix('}')
                    .unwrap_or_else(|| panic!("unclosed labels: {line}"));
                for label in labels.split(',') {
                    let (key, value) = label
                        .split_once('=')
                        .unwrap_or_else(|| panic!("a label without a value: {line}"));
                    assert!(is_name(key), "label {key}: {line}");
                    let quoted = value.strip_prefix('"').and_then(|v| v.strip_suffix('"'));
                    assert!(
                        quoted.is_some_and(|v| !v.contains('"') && !v.contains('\\')),
                        "label value {value}: {line}"
                    );
                }
                name
            }
        };
        let declared = families.iter().any(|(&family, &kind)| {
            let suffixes: &[&str] = match kind {
                "counter" => &["_total"],
                "histogram" => &["_bucket", "_sum", "_count"],
                _ => &[""],
            };
            suffixes.iter().any(|s| name == format!("{family}{s}"))
        });
        assert!(declared, "{name} belongs to no family declared before it");
    }
}

#[tokio::test]
async fn metrics_count_requests_predictions_and_jobs() {
    let app = TestApp::new().await;
    app.create_robot("nao").await;
    for name in ["A", "B"] {
        let body =
            json!({"name": name, "keyframes": [{"duration_s": 0.5, "joints": {"HeadYaw": 0.2}}]});
        app.post("/v1/robots/nao/primitives", body)
            .await
            .expect(201);
    }
    let samples = [0.0, 0.001, 0.002];
    for key in [
        json!({"kind": "single", "primitive": "A"}),
        json!({"kind": "start_single", "primitive": "A"}),
        json!({"kind": "start_single", "primitive": "B"}),
        json!({"kind": "interpolation", "from": "A", "to": "B"}),
    ] {
        app.record("nao", key, &samples, &samples).await;
    }
    let predicted = app
        .post(
            "/v1/robots/nao/predictions",
            json!({"sequences": [["A", "B"], ["A", "B"], ["A"]]}),
        )
        .await
        .expect(200);
    assert_eq!(predicted["results"].as_array().unwrap().len(), 3);
    for missing in ["/v1/robots/ghost", "/v1/robots/ghost2", "/nowhere"] {
        app.get(missing).await.problem(404);
    }
    app.get("/v1/robots/nao/primitives/A.motion")
        .await
        .expect(200);
    app.get("/v1/robots/nao/trials/7.mcap").await.problem(404);
    let queued = app
        .post(
            "/v1/robots/nao/simulations",
            json!({"fill": "missing", "iterations": 1}),
        )
        .await
        .expect(202);
    let queued_jobs = queued["jobs"].as_array().unwrap().len() as f64;
    assert!(queued_jobs > 0.0);

    let response = app.get("/metrics").await;
    response.expect(200);
    assert_eq!(
        response.headers["content-type"],
        "application/openmetrics-text; version=1.0.0; charset=utf-8"
    );
    let metrics = response.text();
    assert_openmetrics(&metrics);
    let count =
        |series: &str| sample(&metrics, series).unwrap_or_else(|| panic!("{series} in\n{metrics}"));
    assert_eq!(
        count(
            r#"profeasm_http_requests_total{route="/v1/robots/{robot}/primitives",method="POST",status="201"}"#
        ),
        2.0
    );
    assert_eq!(
        count(
            r#"profeasm_http_requests_total{route="/v1/robots/{robot}",method="GET",status="404"}"#
        ),
        2.0,
        "concrete paths fold into their template"
    );
    assert_eq!(
        count(r#"profeasm_http_requests_total{route="unmatched",method="GET",status="404"}"#),
        1.0
    );
    assert_eq!(
        count(
            r#"profeasm_http_requests_total{route="/v1/robots/{robot}/primitives/{primitive}.motion",method="GET",status="200"}"#
        ),
        1.0,
        "exports have their own label though they share the primitive's route"
    );
    assert_eq!(
        count(
            r#"profeasm_http_requests_total{route="/v1/robots/{robot}/trials/{id}.mcap",method="GET",status="404"}"#
        ),
        1.0
    );
    assert_eq!(
        count(
            r#"profeasm_http_request_duration_seconds_count{route="/v1/robots/{robot}/recordings",method="POST"}"#
        ),
        4.0
    );
    assert_eq!(
        count(
            r#"profeasm_http_request_duration_seconds_bucket{le="+Inf",route="/v1/robots/{robot}/recordings",method="POST"}"#
        ),
        4.0
    );
    assert_eq!(count("profeasm_predicted_sequences_total"), 3.0);
    assert_eq!(count("profeasm_prediction_batches_total"), 1.0);
    assert_eq!(count(r#"profeasm_jobs{status="queued"}"#), queued_jobs);
    assert_eq!(count(r#"profeasm_jobs{status="succeeded"}"#), 0.0);
    let age = count("profeasm_jobs_oldest_queued_age_seconds");
    assert!(
        (0.0..60.0).contains(&age),
        "the oldest job queued {age} s ago"
    );
    assert_eq!(count("profeasm_simulation_real_time_factor_count"), 0.0);

    assert_eq!(app.drain_jobs().await as f64, queued_jobs);
    let metrics = app.get("/metrics").await.text();
    assert_openmetrics(&metrics);
    let count =
        |series: &str| sample(&metrics, series).unwrap_or_else(|| panic!("{series} in\n{metrics}"));
    assert_eq!(count(r#"profeasm_jobs{status="queued"}"#), 0.0);
    assert_eq!(count(r#"profeasm_jobs{status="succeeded"}"#), queued_jobs);
    assert_eq!(count("profeasm_jobs_oldest_queued_age_seconds"), 0.0);
    assert_eq!(
        count("profeasm_simulation_real_time_factor_count"),
        queued_jobs,
        "one iteration a job"
    );
    assert!(count("profeasm_simulation_real_time_factor_sum") > 0.0);
    let durations = |series| total(&metrics, series, r#"outcome="succeeded""#);
    assert_eq!(
        durations("profeasm_job_duration_seconds_count"),
        queued_jobs
    );
    assert!(durations("profeasm_job_duration_seconds_sum") > 0.0);
    assert_eq!(
        total(
            &metrics,
            "profeasm_job_duration_seconds_count",
            r#"outcome="failed""#
        ),
        0.0
    );
}

#[tokio::test]
async fn a_callers_request_id_comes_back_and_ours_are_distinct() {
    let app = TestApp::new().await;
    let request = |id: Option<&str>| {
        let mut builder = axum::http::Request::get("/healthz");
        if let Some(id) = id {
            builder = builder.header("x-request-id", id);
        }
        builder.body(axum::body::Body::empty()).unwrap()
    };
    let theirs = app.send(request(Some("gateway-1234"))).await;
    assert_eq!(theirs.headers["x-request-id"], "gateway-1234");
    let ours: Vec<String> = [
        app.send(request(None)).await,
        app.send(request(None)).await,
        app.send(request(Some("a space is not allowed"))).await,
    ]
    .iter()
    .map(|r| r.headers["x-request-id"].to_str().unwrap().to_owned())
    .collect();
    assert!(
        ours[0] != ours[1] && ours[1] != ours[2] && ours[0] != ours[2],
        "{ours:?}"
    );
}

#[tokio::test]
async fn readyz_reports_each_check() {
    let app = TestApp::new().await;
    let ready = app.get("/readyz").await.expect(200);
    assert_eq!(
        ready,
        json!({
            "ready": true,
            "database_writable": true,
            "migrations_current": true,
            "workers_alive": 0,
            "workers_started": 0
        })
    );
}
