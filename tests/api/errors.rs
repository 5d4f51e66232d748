//! Errors through the API: problem+json for every failure, body limits, auth, bad input of every kind.

use crate::helpers::TestApp;
use axum::body::Body;
use axum::http::{Method, Request, header};
use profeasm::http::ServiceConfig;
use serde_json::json;

#[tokio::test]
async fn malformed_json_is_400_and_wrong_shapes_422() {
    let app = TestApp::new().await;
    let problem = app
        .post_raw("/v1/robots", Some("application/json"), "{\"name\": ")
        .await
        .problem(400);
    assert_eq!(problem["type"], "urn:profeasm:problem:bad-request");
    assert_eq!(problem["title"], "Bad Request");
    app.post_raw("/v1/robots", Some("application/json"), "[1, 2]")
        .await
        .problem(422);
    app.post_raw("/v1/robots", Some("text/plain"), "{}")
        .await
        .problem(415);
    // Well-formed JSON that does not fit is 422, wherever serde_json's error category puts
    // it, and it names where; a member whose schema does not allow null refuses it.
    for (body, at) in [
        (
            r#"{"name": "n", "model": null, "sample_rate_hz": 100}"#,
            "model",
        ),
        (
            r#"{"name": "n", "model": "nao-h25", "sample_rate_hz": 100, "interpolation": null}"#,
            "interpolation",
        ),
        (
            r#"{"name": "n", "model": "nao-h25", "sample_rate_hz": 100, "velocity_fraction": null}"#,
            "velocity_fraction",
        ),
        (
            r#"{"name": "n", "model": "nao-h25", "sample_rate_hz": "fast"}"#,
            "sample_rate_hz",
        ),
    ] {
        let problem = app
            .post_raw("/v1/robots", Some("application/json"), body)
            .await
            .problem(422);
        assert!(
            problem["detail"]
                .as_str()
                .unwrap()
                .contains(&format!("at {at}")),
            "{problem}"
        );
    }
    let problem = app
        .post_raw("/v1/robots", Some("application/json"), r#"{"name": 5}"#)
        .await
        .problem(422);
    assert!(
        !problem["detail"].as_str().unwrap().contains("NewRobot"),
        "no Rust type names: {problem}"
    );
    // The robot is still creatable: nothing above was stored.
    app.post("/v1/robots", serde_json::json!({"name": "n", "model": "nao-h25", "sample_rate_hz": 100, "initial_pose": null}))
        .await
        .expect(201);
    // Query parameters only serve file uploads; with a JSON body they are a mistake, not noise.
    let problem = app
        .post_raw(
            "/v1/robots/n/primitives?name=Other",
            Some("application/json"),
            r#"{"name": "Q2"}"#,
        )
        .await
        .problem(400);
    assert!(
        problem["detail"].as_str().unwrap().contains("name=Other"),
        "{problem}"
    );
    app.post_raw(
        "/v1/robots",
        Some("application/json"),
        r#"{"name": "n", "model": "nao-h25", "sample_rate_hz": 1e999}"#,
    )
    .await
    .problem(422);
}

#[tokio::test]
async fn unknown_routes_and_methods_are_problems() {
    let app = TestApp::new().await;
    let response = app
        .send(
            Request::builder()
                .uri("/v2/nothing")
                .body(Body::empty())
                .unwrap(),
        )
        .await;
    assert_eq!(response.status.as_u16(), 404);
    assert_eq!(
        response.content_type().as_deref(),
        Some("application/problem+json")
    );
    let response = app.call(Method::PUT, "/v1/robots", Some(json!({}))).await;
    assert_eq!(
        response.problem(405)["type"],
        "urn:profeasm:problem:method-not-allowed"
    );
}

#[tokio::test]
async fn oversized_bodies_are_413_and_write_nothing() {
    let app = TestApp::with_config(ServiceConfig {
        max_body_bytes: 4096,
        ..ServiceConfig::default()
    })
    .await;
    app.create_robot("nao").await;
    app.create_primitive("nao", "A", &[]).await;
    let samples = vec![0.125; 2000];
    let body = json!({"kind": "single", "primitive": "A", "angle_x": samples, "angle_y": samples});
    let problem = app
        .post("/v1/robots/nao/recordings", body)
        .await
        .problem(413);
    assert!(
        problem["detail"]
            .as_str()
            .unwrap()
            .contains("PROFEASM_MAX_BODY_BYTES")
    );
    let csv = format!(
        "t,angle_x,angle_y\n{}",
        (0..400)
            .map(|i| format!("{}.0,0.1,0.1\n", i))
            .collect::<String>()
    );
    app.post_raw(
        "/v1/robots/nao/recordings?kind=single&primitive=A",
        Some("text/csv"),
        csv,
    )
    .await
    .problem(413);
    assert_eq!(
        app.get("/v1/robots/nao/recordings").await.expect(200)["items"],
        json!([])
    );
}

#[tokio::test]
async fn a_configured_token_guards_v1_but_not_health() {
    let app = TestApp::with_config(ServiceConfig {
        token: Some("s3cret".into()),
        ..ServiceConfig::default()
    })
    .await;
    let problem = app.get("/v1/robots").await.problem(401);
    assert_eq!(problem["type"], "urn:profeasm:problem:unauthorized");
    let wrong = app
        .send(
            Request::builder()
                .uri("/v1/robots")
                .header(header::AUTHORIZATION, "Bearer guess")
                .body(Body::empty())
                .unwrap(),
        )
        .await;
    assert_eq!(wrong.status.as_u16(), 401);
    assert_eq!(wrong.headers[header::WWW_AUTHENTICATE], "Bearer");
    let unauthenticated_write = app
        .post(
            "/v1/robots",
            json!({"name": "nao", "model": "nao-h25", "sample_rate_hz": 100}),
        )
        .await;
    unauthenticated_write.problem(401);
    let authorized = app
        .send(
            Request::builder()
                .method(Method::POST)
                .uri("/v1/robots")
                .header(header::AUTHORIZATION, "Bearer s3cret")
                .header(header::CONTENT_TYPE, "application/json")
                .body(Body::from(
                    json!({"name": "nao", "model": "nao-h25", "sample_rate_hz": 100}).to_string(),
                ))
                .unwrap(),
        )
        .await;
    assert_eq!(authorized.status.as_u16(), 201);
    app.get("/healthz").await.expect(200);
    app.get("/openapi.yaml").await.expect(200);
}

#[tokio::test]
async fn health_and_contract_are_served() {
    let app = TestApp::new().await;
    assert_eq!(
        app.get("/healthz").await.expect(200),
        json!({"status": "ok"})
    );
    let spec = app.get("/openapi.yaml").await;
    assert_eq!(spec.status.as_u16(), 200);
    assert_eq!(
        spec.text(),
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/openapi.yaml")).unwrap()
    );
}

#[tokio::test]
async fn a_413_states_the_limit_in_bytes() {
    let app = TestApp::with_config(ServiceConfig {
        max_body_bytes: 4096,
        ..ServiceConfig::default()
    })
    .await;
    app.create_robot("nao").await;
    let csv = format!("t,angle_x,angle_y\n{}", "0,0.1,0.1\n".repeat(500));
    let problem = app
        .post_raw(
            "/v1/robots/nao/recordings?kind=single&primitive=A",
            Some("text/csv"),
            csv,
        )
        .await
        .problem(413);
    assert_eq!(problem["type"], "urn:profeasm:problem:payload-too-large");
    assert_eq!(
        problem["detail"],
        "the request body is larger than the 4096 bytes this server accepts, counted decompressed (--max-body-bytes, PROFEASM_MAX_BODY_BYTES)"
    );
}

#[tokio::test]
async fn oversized_request_heads_are_414_and_431_as_problems() {
    let app = TestApp::new().await;
    let long = format!("/v1/robots?cursor={}", "9".repeat(9000));
    let problem = app.get(&long).await.problem(414);
    assert_eq!(problem["type"], "urn:profeasm:problem:uri-too-long");

    let mut request = Request::builder().method(Method::GET).uri("/v1/robots");
    for i in 0..70 {
        request = request.header(format!("x-filler-{i}"), "x".repeat(20));
    }
    let problem = app
        .send(request.body(Body::empty()).unwrap())
        .await
        .problem(431);
    assert_eq!(
        problem["type"],
        "urn:profeasm:problem:request-header-fields-too-large"
    );
    // Just under the limits is an ordinary request.
    app.get(&format!("/v1/robots?cursor={}", "9".repeat(100)))
        .await
        .problem(400);
}

#[tokio::test]
async fn a_request_past_its_time_is_503_as_a_problem() {
    let setup = TestApp::new().await;
    setup.create_robot("nao").await;
    for name in ["A", "B"] {
        setup.create_primitive("nao", name, &[]).await;
    }
    let long: Vec<f64> = (0..100_000).map(|i| f64::from(i) * 1e-6).collect();
    for key in [
        json!({"kind": "single", "primitive": "A"}),
        json!({"kind": "interpolation", "from": "A", "to": "B"}),
        json!({"kind": "start_single", "primitive": "B"}),
    ] {
        setup.record("nao", key, &long, &long).await;
    }
    let db = setup.keep_database();
    // The same database behind a 1 ms limit: loading 300,000 samples alone takes longer.
    let impatient = TestApp::open(
        &db.location,
        ServiceConfig {
            request_timeout: std::time::Duration::from_millis(1),
            ..ServiceConfig::default()
        },
    )
    .await;
    let batch = vec![json!(["A", "B"]); 200];
    let problem = impatient
        .post("/v1/robots/nao/predictions", json!({"sequences": batch}))
        .await
        .problem(503);
    assert_eq!(problem["type"], "urn:profeasm:problem:service-unavailable");
    assert!(
        problem["detail"]
            .as_str()
            .unwrap()
            .contains("--request-timeout-seconds"),
        "{problem}"
    );
}
