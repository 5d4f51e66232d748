//! Robots through the API: registration rules, paging, deletion with everything recorded.

use crate::helpers::TestApp;
use serde_json::json;

#[tokio::test]
async fn a_robot_is_created_read_and_listed() {
    let app = TestApp::new().await;
    let created = app
        .post(
            "/v1/robots",
            json!({"name": "sim-nao", "model": "nao-h25", "sample_rate_hz": 100}),
        )
        .await;
    let robot = created.expect(201);
    assert_eq!(created.headers["location"], "/v1/robots/sim-nao");
    assert_eq!(robot["name"], "sim-nao");
    assert_eq!(robot["model"], "nao-h25");
    assert_eq!(robot["sample_rate_hz"], 100.0);
    assert_eq!(app.get("/v1/robots/sim-nao").await.expect(200), robot);
    let page = app.get("/v1/robots").await.expect(200);
    assert_eq!(page["items"], json!([robot]));
    assert!(page["next_cursor"].is_null());
}

#[tokio::test]
async fn duplicate_names_conflict() {
    let app = TestApp::new().await;
    app.create_robot("nao").await;
    let problem = app
        .post(
            "/v1/robots",
            json!({"name": "nao", "model": "nao-h21", "sample_rate_hz": 50}),
        )
        .await
        .problem(409);
    assert!(problem["detail"].as_str().unwrap().contains("nao"));
    assert_eq!(
        app.get("/v1/robots/nao").await.expect(200)["model"],
        "nao-h25",
        "the first robot is untouched"
    );
}

#[tokio::test]
async fn every_model_is_accepted_and_bad_robots_are_refused() {
    let app = TestApp::new().await;
    for model in ["nao-h25", "nao-h21", "other"] {
        app.post(
            "/v1/robots",
            json!({"name": model, "model": model, "sample_rate_hz": 100}),
        )
        .await
        .expect(201);
    }
    let cases = [
        json!({"name": "bad name", "model": "nao-h25", "sample_rate_hz": 100}),
        json!({"name": "x".repeat(65), "model": "nao-h25", "sample_rate_hz": 100}),
        json!({"name": "", "model": "nao-h25", "sample_rate_hz": 100}),
        json!({"name": "ok", "model": "nao-h26", "sample_rate_hz": 100}),
        json!({"name": "ok", "model": "nao-h25", "sample_rate_hz": 0}),
        json!({"name": "ok", "model": "nao-h25", "sample_rate_hz": -5}),
        json!({"name": "ok", "model": "nao-h25", "sample_rate_hz": 1e-320}),
        json!({"name": "ok", "model": "nao-h25", "sample_rate_hz": 0.5}),
        json!({"name": "ok", "model": "nao-h25", "sample_rate_hz": 1e6}),
        json!({"name": "ok", "model": "nao-h25", "sample_rate_hz": "fast"}),
        json!({"name": "ok", "model": "nao-h25"}),
        json!({"name": "ok", "model": "nao-h25", "sample_rate_hz": 100, "colour": "blue"}),
    ];
    for body in cases {
        app.post("/v1/robots", body.clone()).await.problem(422);
    }
    assert_eq!(
        app.get("/v1/robots").await.expect(200)["items"]
            .as_array()
            .unwrap()
            .len(),
        3,
        "nothing was written"
    );
}

#[tokio::test]
async fn lists_page_with_cursors() {
    let app = TestApp::new().await;
    for i in 0..5 {
        app.create_robot(&format!("r{i}")).await;
    }
    let mut names = Vec::new();
    let mut uri = "/v1/robots?limit=2".to_string();
    loop {
        let page = app.get(&uri).await.expect(200);
        let items = page["items"].as_array().unwrap();
        assert!(items.len() <= 2);
        names.extend(
            items
                .iter()
                .map(|r| r["name"].as_str().unwrap().to_string()),
        );
        match page["next_cursor"].as_str() {
            Some(cursor) => uri = format!("/v1/robots?limit=2&cursor={cursor}"),
            None => break,
        }
    }
    assert_eq!(names, ["r0", "r1", "r2", "r3", "r4"]);
    assert_eq!(
        app.get("/v1/robots").await.expect(200)["items"]
            .as_array()
            .unwrap()
            .len(),
        5,
        "default limit 100"
    );
    for bad in [
        "limit=0",
        "limit=1001",
        "limit=ten",
        "cursor=abc",
        "cursor=-4",
        "sort=name",
    ] {
        app.get(&format!("/v1/robots?{bad}")).await.problem(400);
    }
    app.get("/v1/robots?limit=1000").await.expect(200);
}

#[tokio::test]
async fn unknown_robots_are_404_and_delete_cascades() {
    let app = TestApp::new().await;
    app.get("/v1/robots/ghost").await.problem(404);
    app.delete("/v1/robots/ghost").await.problem(404);
    app.create_robot("nao").await;
    app.create_primitive("nao", "Wave", &["happy"]).await;
    app.record(
        "nao",
        json!({"kind": "single", "primitive": "Wave"}),
        &[0.0, 0.1],
        &[0.0, 0.2],
    )
    .await;
    app.delete("/v1/robots/nao").await.expect(204);
    app.get("/v1/robots/nao").await.problem(404);
    app.create_robot("nao").await;
    assert!(
        app.get("/v1/robots/nao/primitives").await.expect(200)["items"]
            .as_array()
            .unwrap()
            .is_empty()
    );
    assert!(
        app.get("/v1/robots/nao/recordings").await.expect(200)["items"]
            .as_array()
            .unwrap()
            .is_empty()
    );
}
