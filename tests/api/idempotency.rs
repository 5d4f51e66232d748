//! Idempotent retries: a POST with an `Idempotency-Key` runs once, and its answer is replayed
//! for retries with the same key and body.

use crate::helpers::{TestApp, TestResponse};
use axum::body::Body;
use axum::http::{Method, Request, header};
use serde_json::{Value, json};

/// A JSON POST with an `Idempotency-Key`.
async fn post_with_key(app: &TestApp, uri: &str, key: &str, body: &Value) -> TestResponse {
    let request = Request::builder()
        .method(Method::POST)
        .uri(uri)
        .header(header::CONTENT_TYPE, "application/json")
        .header("idempotency-key", key)
        .body(Body::from(body.to_string()))
        .unwrap();
    app.send(request).await
}

async fn library(app: &TestApp) {
    app.create_robot("nao").await;
    app.create_primitive("nao", "A", &["a"]).await;
}

fn recording(samples: &[f64]) -> Value {
    json!({"kind": "single", "primitive": "A", "angle_x": samples, "angle_y": samples})
}

async fn recordings(app: &TestApp) -> usize {
    app.get("/v1/robots/nao/recordings").await.expect(200)["items"]
        .as_array()
        .unwrap()
        .len()
}

async fn stored_keys(app: &TestApp) -> i64 {
    let pool = app.pool().await;
    let count = sqlx::query_scalar("SELECT COUNT(*) FROM idempotency_keys")
        .fetch_one(&pool)
        .await
        .unwrap();
    pool.close().await;
    count
}

fn replayed(response: &TestResponse) -> bool {
    response
        .headers
        .get("idempotency-replayed")
        .is_some_and(|v| v == "true")
}

#[tokio::test]
async fn a_retried_recording_is_stored_once_and_its_answer_replayed() {
    let app = TestApp::new().await;
    library(&app).await;
    let uri = "/v1/robots/nao/recordings";
    let body = recording(&[0.0, 0.1, 0.2]);
    let first = post_with_key(&app, uri, "upload-1", &body).await;
    first.expect(201);
    assert!(!replayed(&first));
    let second = post_with_key(&app, uri, "upload-1", &body).await;
    second.expect(201);
    assert!(replayed(&second), "the retry is a replay");
    assert_eq!(
        second.headers.get(header::LOCATION),
        first.headers.get(header::LOCATION)
    );
    assert_eq!(second.content_type(), first.content_type());
    assert_eq!(second.body, first.body);
    assert_eq!(recordings(&app).await, 1, "one iteration stored");
    assert_eq!(stored_keys(&app).await, 1);

    // The same key with another body is refused, and nothing is stored.
    let problem = post_with_key(&app, uri, "upload-1", &recording(&[0.5]))
        .await
        .problem(422);
    assert_eq!(
        problem["type"],
        "urn:profeasm:problem:idempotency-key-reused"
    );
    assert_eq!(recordings(&app).await, 1);

    // Without a key, every POST runs.
    app.post(uri, body.clone()).await.expect(201);
    app.post(uri, body.clone()).await.expect(201);
    assert_eq!(recordings(&app).await, 3);
    // Another key runs again too.
    post_with_key(&app, uri, "upload-2", &body)
        .await
        .expect(201);
    assert_eq!(recordings(&app).await, 4);
}

#[tokio::test]
async fn a_retried_simulation_queues_its_jobs_once() {
    let app = TestApp::new().await;
    app.create_robot("nao").await;
    let primitive = json!({"name": "A", "labels": [], "keyframes": [{"duration_s": 0.3, "joints": {"HeadYaw": 0.3}}]});
    app.post("/v1/robots/nao/primitives", primitive)
        .await
        .expect(201);
    let uri = "/v1/robots/nao/simulations";
    let body = json!({"kind": "single", "primitive": "A", "iterations": 1});
    let first = post_with_key(&app, uri, "sim-1", &body).await;
    let second = post_with_key(&app, uri, "sim-1", &body).await;
    assert_eq!(first.expect(202), second.expect(202));
    assert!(replayed(&second));
    let jobs = app.get("/v1/robots/nao/jobs").await.expect(200);
    assert_eq!(jobs["items"].as_array().unwrap().len(), 1, "{jobs}");
}

#[tokio::test]
async fn concurrent_requests_with_one_key_run_once() {
    let app = TestApp::new().await;
    library(&app).await;
    let uri = "/v1/robots/nao/recordings";
    let body = recording(&[0.0, 0.1]);
    let (a, b) = tokio::join!(
        post_with_key(&app, uri, "same", &body),
        post_with_key(&app, uri, "same", &body)
    );
    let mut answers = [a, b];
    answers.sort_by_key(|r| replayed(r) || r.status.as_u16() == 409);
    let [first, other] = answers;
    first.expect(201);
    assert!(!replayed(&first));
    match other.status.as_u16() {
        409 => {
            let problem = other.problem(409);
            assert!(
                problem["detail"]
                    .as_str()
                    .unwrap()
                    .contains("Idempotency-Key"),
                "{problem}"
            );
        }
        201 => {
            assert!(replayed(&other));
            assert_eq!(other.body, first.body);
        }
        status => panic!("unexpected {status}: {}", other.text()),
    }
    assert_eq!(recordings(&app).await, 1);
    assert_eq!(stored_keys(&app).await, 1);
}

#[tokio::test]
async fn keys_must_be_visible_ascii_of_at_most_255() {
    let app = TestApp::new().await;
    library(&app).await;
    let uri = "/v1/robots/nao/recordings";
    let body = recording(&[0.0]);
    for key in [String::new(), "a b".to_string(), "k".repeat(256)] {
        post_with_key(&app, uri, &key, &body).await.problem(400);
    }
    post_with_key(&app, uri, &"k".repeat(255), &body)
        .await
        .expect(201);
    assert_eq!(recordings(&app).await, 1);
}

#[tokio::test]
async fn a_4xx_answer_is_stored_and_replayed_too() {
    let app = TestApp::new().await;
    library(&app).await;
    // A 404 is an answer like any other: replayed for the same request.
    let uri = "/v1/robots/ghost/recordings";
    let body = recording(&[0.0]);
    post_with_key(&app, uri, "ghost", &body).await.problem(404);
    let again = post_with_key(&app, uri, "ghost", &body).await;
    again.problem(404);
    assert!(replayed(&again));
}

#[tokio::test]
async fn expired_keys_run_again_and_bodies_past_the_limit_are_413() {
    let app = TestApp::with_config(profeasm::http::ServiceConfig {
        max_body_bytes: 512,
        app: profeasm::app::Config {
            idempotency_retention: std::time::Duration::ZERO,
            ..profeasm::app::Config::default()
        },
        ..profeasm::http::ServiceConfig::default()
    })
    .await;
    library(&app).await;
    let uri = "/v1/robots/nao/recordings";
    let body = recording(&[0.0]);
    post_with_key(&app, uri, "old", &body).await.expect(201);
    tokio::time::sleep(std::time::Duration::from_millis(5)).await;
    let again = post_with_key(&app, uri, "old", &body).await;
    again.expect(201);
    assert!(!replayed(&again), "an expired key is new again");
    assert_eq!(recordings(&app).await, 2);
    post_with_key(&app, uri, "big", &recording(&[0.125; 200]))
        .await
        .problem(413);
    assert_eq!(recordings(&app).await, 2);
}

#[tokio::test]
async fn a_key_left_pending_by_a_crashed_process_is_taken_over_later() {
    let app = TestApp::new().await;
    library(&app).await;
    let body = recording(&[0.1, 0.2]);
    // As a process that crashed mid-request leaves it: pending, claimed 11 minutes ago.
    let pool = app.pool().await;
    let eleven_minutes_ago = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_millis() as i64
        - 11 * 60 * 1000;
    sqlx::query("INSERT INTO idempotency_keys (key, request_hash, created_at) VALUES ($1, $2, $3)")
        .bind("crashed")
        .bind(vec![0u8; 32])
        .bind(eleven_minutes_ago)
        .execute(&pool)
        .await
        .unwrap();
    pool.close().await;
    post_with_key(&app, "/v1/robots/nao/recordings", "crashed", &body)
        .await
        .expect(201);
    assert_eq!(recordings(&app).await, 1);
}
