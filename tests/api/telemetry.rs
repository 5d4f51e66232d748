//! Operations: metrics by route template, and the request id on responses.

use crate::helpers::TestApp;
use serde_json::json;

/// The value of the sample whose series-and-labels part is `series`.
fn sample(metrics: &str, series: &str) -> Option<f64> {
    metrics
        .lines()
        .find_map(|line| line.strip_prefix(series)?.strip_prefix(' ')?.parse().ok())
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
    let queued_jobs = queued["jobs"].as_array().unwrap().len();
    assert!(queued_jobs > 0);

    let response = app.get("/metrics").await;
    response.expect(200);
    assert_eq!(
        response.headers["content-type"],
        "text/plain; version=0.0.4; charset=utf-8"
    );
    let metrics = response.text();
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
            r#"profeasm_http_request_duration_seconds_bucket{route="/v1/robots/{robot}/recordings",method="POST",le="+Inf"}"#
        ),
        4.0
    );
    assert_eq!(count("profeasm_predicted_sequences_total"), 3.0);
    assert_eq!(count("profeasm_prediction_batches_total"), 1.0);
    assert_eq!(
        count(r#"profeasm_jobs{status="queued"}"#),
        queued_jobs as f64
    );
    assert!(metrics.ends_with('\n'));
    for line in metrics.lines() {
        assert!(
            line.starts_with("# HELP ")
                || line.starts_with("# TYPE ")
                || line
                    .rsplit_once(' ')
                    .is_some_and(|(_, v)| v.parse::<f64>().is_ok()),
            "not a sample line: {line}"
        );
    }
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
