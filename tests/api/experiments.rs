//! The charades protocol through the API (`…/experiments`), on a robot's own library: progress
//! while it runs, a report that is its own trials', validation, the one-unfinished rule,
//! cancelling, and the failing of an experiment whose process died. Unlike the command line's
//! experiment (`experiment.rs`), these run on both backends.

use crate::experiment::library_json;
use crate::helpers::TestApp;
use serde_json::{Value, json};

/// A robot `nao` with the experiment test's library as its primitives, through the API.
async fn robot_with_library(app: &TestApp) {
    app.create_robot("nao").await;
    for primitive in library_json().as_array().unwrap() {
        app.post("/v1/robots/nao/primitives", primitive.clone())
            .await
            .expect(201);
    }
}

/// Follows an experiment with GETs until its status is final; the stages seen on the way,
/// and the experiment as it ended.
async fn follow(app: &TestApp, location: &str) -> (Vec<String>, Value) {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(300);
    let mut stages: Vec<String> = Vec::new();
    loop {
        let experiment = app.get(location).await.expect(200);
        if let Some(stage) = experiment["stage"].as_str()
            && stages.last().map(String::as_str) != Some(stage)
        {
            stages.push(stage.to_string());
        }
        let (done, total) = (
            experiment["progress"]["done"].as_u64().unwrap(),
            experiment["progress"]["total"].as_u64().unwrap(),
        );
        assert!(done <= total || total == 0, "{experiment}");
        if ["succeeded", "failed", "cancelled"].contains(&experiment["status"].as_str().unwrap()) {
            return (stages, experiment);
        }
        assert!(
            std::time::Instant::now() < deadline,
            "the experiment did not end: {experiment}"
        );
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    }
}

/// Every item of a list, following its cursors.
async fn all_items(app: &TestApp, path: &str) -> Vec<Value> {
    let mut items = Vec::new();
    let mut uri = format!("{path}?limit=1000");
    loop {
        let page = app.get(&uri).await.expect(200);
        items.extend(page["items"].as_array().unwrap().iter().cloned());
        match page["next_cursor"].as_str() {
            Some(cursor) => uri = format!("{path}?limit=1000&cursor={cursor}"),
            None => return items,
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_experiment_runs_on_the_robots_library_and_reports_its_own_trials() {
    let app = TestApp::new().await;
    robot_with_library(&app).await;
    let workers = app.workers.start(2).await.expect("workers start");
    let created = app
        .post(
            "/v1/robots/nao/experiments",
            json!({"iterations": 1, "runs": 2, "seed": 7}),
        )
        .await;
    let experiment = created.expect(202);
    let location = created.headers["location"].to_str().unwrap().to_string();
    assert_eq!(
        location,
        format!("/v1/robots/nao/experiments/{}", experiment["id"])
    );
    assert_eq!(experiment["status"], "queued");
    assert_eq!(
        experiment["options"],
        json!({"labels": ["angry", "sad", "surprised"], "max_sequences": 100, "iterations": 1,
               "runs": 2, "fidelity_check": false, "seed": 7})
    );
    let (stages, ended) = follow(&app, &location).await;
    app.workers.shut_down();
    for worker in workers {
        worker.await.unwrap();
    }
    assert_eq!(ended["status"], "succeeded", "{ended}");
    assert!(ended["error"].is_null() && ended["finished_at"].is_string());
    assert_eq!(ended["stage"], "evaluation");
    assert_eq!(ended["progress"], json!({"done": 1, "total": 1}));
    // The stages came in order (a fast one may pass between two GETs).
    let order = ["singles", "recordings", "trials", "evaluation"];
    let positions: Vec<usize> = stages
        .iter()
        .map(|s| order.iter().position(|o| o == s).expect("a stage"))
        .collect();
    assert!(positions.is_sorted() && stages.len() >= 2, "{stages:?}");

    // The truth is that of the trials stored, as the API lists them.
    let report = &ended["report"];
    let trials = all_items(&app, "/v1/robots/nao/trials").await;
    assert_eq!(trials.len(), 6 * 2);
    let mut runs: std::collections::BTreeMap<String, (u64, u64)> = Default::default();
    for trial in &trials {
        let entry = runs.entry(trial["sequence"].to_string()).or_default();
        entry.0 += 1;
        entry.1 += u64::from(trial["fell"].as_bool().unwrap());
    }
    let falling = runs.values().filter(|(n, fell)| 2 * fell > *n).count();
    assert_eq!(report["falling_sequences"], falling);
    assert_eq!(report["falling_fraction"], falling as f64 / 6.0);
    let sequences = report["sequences"].as_array().unwrap();
    assert_eq!(sequences.len(), 6);
    for truth in sequences {
        let (n, fell) = runs[&truth["sequence"].to_string()];
        assert_eq!(
            (truth["runs"].clone(), truth["runs_fell"].clone()),
            (json!(n), json!(fell))
        );
        assert_eq!(truth["fell"], 2 * fell > n);
    }
    assert_eq!(report["trial_runs"], 2);
    assert_eq!(report["model"], "nao-h25");
    assert_eq!(report["velocity_fraction"], 0.7);
    assert!(report["fidelity"].is_null());
    assert_eq!(report["points"].as_array().unwrap().len(), 30);
    let singles = report["singles"].as_array().unwrap();
    assert_eq!(singles.len(), 3);
    assert!(singles.iter().all(|s| s["runs"] == 2));
    assert_eq!(
        report["singles_stable"],
        singles.iter().all(|s| s["runs_fell"] == 0)
    );

    // The evaluation is stored, and every figure link draws.
    let evaluation = app
        .get(&format!(
            "/v1/robots/nao/evaluations/{}",
            report["evaluation_id"]
        ))
        .await
        .expect(200);
    assert_eq!(
        evaluation["recommended_inertial_multiplier"],
        report["recommended_inertial_multiplier"]
    );
    let figures = report["figures"].as_array().unwrap();
    assert_eq!(figures.last().unwrap()["kind"], "precision_recall");
    assert_eq!(
        figures.len(),
        1 + usize::from(falling > 0) + usize::from(falling < 6)
    );
    for figure in figures {
        let drawn = app.get(figure["href"].as_str().unwrap()).await;
        assert_eq!(drawn.status, 200, "{figure}: {}", drawn.text());
        assert_eq!(drawn.content_type().as_deref(), Some("image/svg+xml"));
    }

    // Its jobs: one per recording key (3 singles, 3 start_singles, 6 interpolations) and one
    // per sequence, all succeeded.
    let jobs = all_items(&app, "/v1/robots/nao/jobs").await;
    assert_eq!(jobs.len(), 12 + 6);
    assert!(jobs.iter().all(|j| j["status"] == "succeeded"));
    let listed = app.get("/v1/robots/nao/experiments").await.expect(200);
    assert_eq!(listed["items"].as_array().unwrap().len(), 1);
    assert_eq!(listed["items"][0], ended);
}

#[tokio::test]
async fn experiment_requests_are_checked_against_the_request_and_the_library() {
    let app = TestApp::new().await;
    let post = |body: Value| {
        let app = &app;
        async move { app.post("/v1/robots/nao/experiments", body).await }
    };
    post(json!({})).await.problem(404);
    app.create_robot("nao").await;
    let empty = post(json!({})).await.problem(422);
    assert_eq!(empty["errors"][0]["pointer"], "");
    for p in library_json().as_array().unwrap() {
        app.post("/v1/robots/nao/primitives", p.clone())
            .await
            .expect(201);
    }
    let pointers = |problem: &Value| -> Vec<String> {
        problem["errors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["pointer"].as_str().unwrap().to_string())
            .collect()
    };
    let ranges = post(json!({"iterations": 0, "runs": 101, "max_sequences": 0, "seed": -1}))
        .await
        .problem(422);
    assert_eq!(
        pointers(&ranges),
        ["/iterations", "/runs", "/max_sequences", "/seed"]
    );
    let labels = post(json!({"labels": ["angry", "angry", "joy"]}))
        .await
        .problem(422);
    assert_eq!(pointers(&labels), ["/labels/1", "/labels/2"]);
    let too_many = post(json!({"max_sequences": 5})).await.problem(422);
    assert_eq!(pointers(&too_many), ["/max_sequences"]);
    let unknown = post(json!({"m": 1})).await.problem(422);
    assert_eq!(unknown["type"], "urn:profeasm:problem:unprocessable-entity");
    app.get("/v1/robots/nao/experiments/1").await.problem(404);
    app.delete("/v1/robots/nao/experiments/1")
        .await
        .problem(404);
    assert_eq!(
        app.get("/v1/robots/nao/experiments").await.expect(200)["items"],
        json!([])
    );
}

/// Waits until the experiment has queued its recordings.
async fn until_recording(app: &TestApp, location: &str) -> Value {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    loop {
        let experiment = app.get(location).await.expect(200);
        if experiment["stage"] == "recordings" && experiment["progress"]["total"] != 0 {
            return experiment;
        }
        assert!(std::time::Instant::now() < deadline, "{experiment}");
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn one_unfinished_experiment_a_robot_and_cancelling_cancels_its_jobs() {
    // No workers: the experiment waits for its recordings.
    let app = TestApp::new().await;
    robot_with_library(&app).await;
    let body = json!({"iterations": 1, "runs": 1});
    let first = app.post("/v1/robots/nao/experiments", body.clone()).await;
    let location = first.headers["location"].to_str().unwrap().to_string();
    first.expect(202);
    app.post("/v1/robots/nao/experiments", body.clone())
        .await
        .problem(409);
    let waiting = until_recording(&app, &location).await;
    assert_eq!(waiting["status"], "running");
    assert_eq!(waiting["progress"], json!({"done": 0, "total": 12}));
    let cancelled = app.delete(&location).await.expect(200);
    assert_eq!(cancelled["status"], "cancelled");
    let jobs = all_items(&app, "/v1/robots/nao/jobs").await;
    assert_eq!(jobs.len(), 12);
    assert!(jobs.iter().all(|j| j["status"] == "cancelled"), "{jobs:?}");
    assert_eq!(
        app.delete(&location).await.expect(200)["status"],
        "cancelled"
    );
    // The orchestration stopped: it queues no trials.
    tokio::time::sleep(std::time::Duration::from_millis(600)).await;
    assert_eq!(all_items(&app, "/v1/robots/nao/jobs").await.len(), 12);
    assert_eq!(app.get(&location).await.expect(200)["status"], "cancelled");

    // The next one may run; deleting the robot takes it along.
    let second = app.post("/v1/robots/nao/experiments", body).await;
    second.expect(202);
    let second = second.headers["location"].to_str().unwrap().to_string();
    let page = app
        .get("/v1/robots/nao/experiments?limit=1")
        .await
        .expect(200);
    assert_eq!(page["items"].as_array().unwrap().len(), 1);
    let cursor = page["next_cursor"]
        .as_str()
        .expect("a second page")
        .to_string();
    let next = app
        .get(&format!(
            "/v1/robots/nao/experiments?limit=1&cursor={cursor}"
        ))
        .await
        .expect(200);
    assert_eq!(
        next["items"][0]["status"]
            .as_str()
            .map(|s| s != "cancelled"),
        Some(true)
    );
    app.delete("/v1/robots/nao").await.expect(204);
    app.get(&second).await.problem(404);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_experiment_whose_process_died_is_failed_and_its_jobs_cancelled() {
    let app = TestApp::new().await;
    robot_with_library(&app).await;
    let created = app
        .post(
            "/v1/robots/nao/experiments",
            json!({"iterations": 1, "runs": 1}),
        )
        .await;
    let location = created.headers["location"].to_str().unwrap().to_string();
    created.expect(202);
    until_recording(&app, &location).await;
    // As another process that held it and died would leave it: its owner gone, its lease
    // expired (this process's orchestration loses it too, and stops).
    let pool = app.pool().await;
    sqlx::query("UPDATE experiments SET owner = $1, lease_expires_at = 0")
        .bind("a-dead-process")
        .execute(&pool)
        .await
        .unwrap();
    pool.close().await;
    let failed = app.get(&location).await.expect(200);
    assert_eq!(failed["status"], "failed");
    assert!(
        failed["error"].as_str().unwrap().contains("stopped"),
        "{failed}"
    );
    let jobs = all_items(&app, "/v1/robots/nao/jobs").await;
    assert!(jobs.iter().all(|j| j["status"] == "cancelled"), "{jobs:?}");
    app.delete(&location).await.problem(409);
    // A new one may start.
    app.post(
        "/v1/robots/nao/experiments",
        json!({"iterations": 1, "runs": 1}),
    )
    .await
    .expect(202);
}
