//! Simulation jobs through the API: filling recordings, whole-sequence trials, cancelling,
//! and jobs that outlive the process that queued them.

use crate::helpers::TestApp;
use crate::telemetry::sample;
use profeasm::http::ServiceConfig;
use profeasm::worker::Ran;
use serde_json::{Value, json};

pub(crate) const ROBOT: &str = "sim-nao";

/// A robot with two gentle, short arm motions.
pub(crate) async fn gentle_library(app: &TestApp) {
    app.create_robot(ROBOT).await;
    for (name, joints) in [
        (
            "RaiseLeft",
            json!({"LShoulderPitch": 0.9, "LShoulderRoll": 0.4}),
        ),
        ("RaiseRight", json!({"RShoulderPitch": 0.9, "HeadYaw": 0.3})),
    ] {
        let body = json!({"name": name, "labels": [], "keyframes": [{"duration_s": 0.3, "joints": joints}]});
        app.post(&format!("/v1/robots/{ROBOT}/primitives"), body)
            .await
            .expect(201);
    }
}

/// Queues simulations of the robot; the 202's body.
async fn queue(app: &TestApp, body: Value) -> Value {
    app.post(&format!("/v1/robots/{ROBOT}/simulations"), body)
        .await
        .expect(202)
}

/// Queues one `single` job of `primitive`; its id.
pub(crate) async fn queue_single(app: &TestApp, primitive: &str, iterations: u32) -> Value {
    let queued = queue(
        app,
        json!({"kind": "single", "primitive": primitive, "iterations": iterations}),
    )
    .await;
    jobs_of(&queued)[0]["id"].clone()
}

/// Asks for a fill when nothing is missing: 200, no jobs, and a detail saying so.
async fn fill_finds_nothing(app: &TestApp) {
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/simulations"),
            json!({"fill": "missing", "iterations": 2}),
        )
        .await
        .expect(200);
    assert_eq!(jobs_of(&answer).len(), 0, "{answer}");
    assert!(
        answer["detail"]
            .as_str()
            .unwrap()
            .starts_with("nothing to fill: every recording of robot sim-nao's primitives"),
        "{answer}"
    );
    assert_eq!(answer["jobs_url"], Value::Null);
}

fn jobs_of(answer: &Value) -> Vec<Value> {
    answer["jobs"].as_array().expect("jobs").clone()
}

pub(crate) async fn job(app: &TestApp, id: &Value) -> Value {
    app.get(&format!("/v1/jobs/{id}")).await.expect(200)
}

#[tokio::test]
async fn fill_missing_records_every_key_by_simulation() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let queued = queue(&app, json!({"fill": "missing", "iterations": 2, "seed": 7})).await;
    let jobs = jobs_of(&queued);
    assert_eq!(
        jobs.len(),
        2 + 2 + 2,
        "single and start_single of both, both interpolations"
    );
    assert!(
        jobs.iter()
            .all(|j| j["status"] == "queued" && j["iterations"] == 2 && j["completed"] == 0)
    );
    assert_eq!(
        queued["progress"],
        json!({"jobs": 6, "completed": 0, "iterations": 12, "fraction": 0.0})
    );
    // What is queued counts: asking again queues nothing, and says so.
    fill_finds_nothing(&app).await;
    // A sequence job queued after the fill is not part of its progress.
    queue(
        &app,
        json!({"kind": "sequence", "sequence": ["RaiseLeft", "RaiseRight"], "iterations": 1}),
    )
    .await;

    assert_eq!(app.drain_jobs().await, 7);
    let fill = app
        .get(queued["jobs_url"].as_str().unwrap())
        .await
        .expect(200);
    assert_eq!(
        fill["progress"],
        json!({"jobs": 6, "completed": 12, "iterations": 12, "fraction": 1.0})
    );
    let ids = |page: &Value| -> Vec<Value> {
        jobs_of(&json!({"jobs": page["items"]}))
            .iter()
            .map(|j| j["id"].clone())
            .collect()
    };
    assert_eq!(
        ids(&fill),
        jobs.iter().map(|j| j["id"].clone()).collect::<Vec<_>>()
    );
    for queued in &jobs {
        let done = job(&app, &queued["id"]).await;
        assert_eq!(done["status"], "succeeded", "{done}");
        assert_eq!(
            (done["completed"].clone(), done["progress"].clone()),
            (json!(2), json!(1.0))
        );
    }
    let coverage = app
        .get(&format!("/v1/robots/{ROBOT}/coverage"))
        .await
        .expect(200);
    assert_eq!(coverage["complete"], true, "{coverage}");
    let recordings = app
        .get(&format!(
            "/v1/robots/{ROBOT}/recordings?kind=single&primitive=RaiseLeft"
        ))
        .await
        .expect(200);
    let items = recordings["items"].as_array().unwrap();
    assert_eq!(items.len(), 2);
    for recording in items {
        assert_eq!(recording["source"], "simulated");
        assert!(recording["seed"].is_i64());
    }
    assert_ne!(
        items[0]["seed"], items[1]["seed"],
        "every iteration is perturbed differently"
    );
    fill_finds_nothing(&app).await;
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"sequences": [["RaiseLeft", "RaiseRight"]]}),
        )
        .await
        .expect(200);
    assert_eq!(
        answer["results"][0]["falls"], false,
        "two gentle arm motions stand"
    );
}

#[tokio::test]
async fn a_sequence_trial_records_its_outcome_and_body_angles() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let queued = queue(
        &app,
        json!({"kind": "sequence", "sequence": ["RaiseLeft", "RaiseRight"], "seed": 3}),
    )
    .await;
    assert_eq!(jobs_of(&queued)[0]["iterations"], 1, "one run unless asked");
    app.drain_jobs().await;
    let trials = app
        .get(&format!("/v1/robots/{ROBOT}/trials"))
        .await
        .expect(200);
    let trial = &trials["items"][0];
    assert_eq!(trial["sequence"], json!(["RaiseLeft", "RaiseRight"]));
    assert_eq!(trial["fell"], false);
    assert!(trial["fall_time_s"].is_null());
    assert_eq!(trial["source"], "simulated");
    assert_eq!(trial["job_id"], jobs_of(&queued)[0]["id"]);
    let full = app
        .get(&format!("/v1/robots/{ROBOT}/trials/{}", trial["id"]))
        .await
        .expect(200);
    let samples = full["angle_y"].as_array().unwrap().len();
    assert_eq!(samples as i64, trial["samples"].as_i64().unwrap());
    assert!(
        samples > 100,
        "two motions, the interpolation and a 1 s hold at 100 Hz: {samples}"
    );
}

#[tokio::test]
async fn single_kinds_and_predictions_that_simulate_what_they_miss() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let one = queue(
        &app,
        json!({"kind": "single", "primitive": "RaiseLeft", "iterations": 1}),
    )
    .await;
    assert_eq!(jobs_of(&one)[0]["primitives"], json!(["RaiseLeft"]));
    queue(
        &app,
        json!({"kind": "interpolation", "from": "RaiseLeft", "to": "RaiseRight", "iterations": 1}),
    )
    .await;
    app.drain_jobs().await;

    let predict = format!("/v1/robots/{ROBOT}/predictions");
    let sequence =
        json!({"sequences": [["RaiseLeft", "RaiseRight"]], "missing": "simulate", "iterations": 1});
    let queued = app.post(&predict, sequence.clone()).await.expect(202);
    let kinds: Vec<Value> = jobs_of(&queued).iter().map(|j| j["kind"].clone()).collect();
    assert_eq!(
        kinds,
        [json!("start_single")],
        "only start_single RaiseRight was missing"
    );
    app.drain_jobs().await;
    assert_eq!(
        app.post(&predict, sequence).await.expect(200)["results"][0]["sequence"],
        json!(["RaiseLeft", "RaiseRight"])
    );
}

#[tokio::test]
async fn simulations_that_cannot_run_are_refused() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    app.create_primitive(ROBOT, "RecordedOnly", &[]).await;
    app.post(
        "/v1/robots",
        json!({"name": "arm", "model": "other", "sample_rate_hz": 100}),
    )
    .await
    .expect(201);
    let uri = format!("/v1/robots/{ROBOT}/simulations");
    for (body, needle) in [
        (
            json!({"kind": "single", "primitive": "RecordedOnly"}),
            "no keyframes",
        ),
        (
            json!({"kind": "single", "primitive": "Nope"}),
            "no primitive named Nope",
        ),
        (
            json!({"kind": "single", "from": "RaiseLeft"}),
            "needs primitive",
        ),
        (
            json!({"kind": "interpolation", "from": "RaiseLeft", "to": "RaiseLeft"}),
            "two different",
        ),
        (json!({"kind": "sequence", "sequence": []}), "1 to"),
        (
            json!({"kind": "sequence", "sequence": ["RaiseLeft", "RaiseLeft"]}),
            "follows itself",
        ),
        (
            json!({"kind": "double", "primitive": "RaiseLeft"}),
            "unknown variant",
        ),
        (
            json!({"fill": "missing", "kind": "single", "primitive": "RaiseLeft"}),
            "either",
        ),
        (
            json!({"fill": "missing", "primitive": "RaiseLeft"}),
            "name no primitives",
        ),
        (json!({"fill": "everything"}), "unknown variant"),
        (json!({"fill": "missing", "iterations": 0}), "between 1 and"),
        (
            json!({"fill": "missing", "iterations": 101}),
            "between 1 and",
        ),
        (json!({}), "either"),
        (json!({"fill": "missing", "seed": -1}), "non-negative"),
    ] {
        let problem = app.post(&uri, body.clone()).await.problem(422);
        assert!(
            problem["detail"].as_str().unwrap().contains(needle),
            "{body}: {problem}"
        );
    }
    let problem = app
        .post("/v1/robots/arm/simulations", json!({"fill": "missing"}))
        .await
        .problem(422);
    assert!(
        problem["detail"].as_str().unwrap().contains("no model"),
        "{problem}"
    );
    app.post("/v1/robots/ghost/simulations", json!({"fill": "missing"}))
        .await
        .problem(404);
    // Primitives without keyframes are skipped by fills; predictions cannot simulate them.
    app.post(
        &format!("/v1/robots/{ROBOT}/predictions"),
        json!({"sequences": [["RecordedOnly"]], "missing": "simulate"}),
    )
    .await
    .problem(422);
    assert_eq!(
        app.get(&format!("/v1/robots/{ROBOT}/jobs"))
            .await
            .expect(200)["items"],
        json!([]),
        "nothing was queued"
    );
}

#[tokio::test]
async fn a_cancelled_job_stops_and_stores_nothing_more() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let id = queue_single(&app, "RaiseLeft", 3).await;
    let cancelled = app.delete(&format!("/v1/jobs/{id}")).await.expect(200);
    assert_eq!(cancelled["status"], "cancelled");
    app.delete(&format!("/v1/jobs/{id}")).await.expect(200);
    assert_eq!(
        app.drain_jobs().await,
        0,
        "a cancelled job is never claimed"
    );

    // Cancelling while it runs: the worker stops at its next check.
    let queued = queue(
        &app,
        json!({"kind": "sequence", "sequence": ["RaiseLeft", "RaiseRight"], "iterations": 100}),
    )
    .await;
    let id = jobs_of(&queued)[0]["id"].clone();
    let workers = app.workers.clone();
    let running = tokio::spawn(async move { workers.run_next().await });
    loop {
        let now = job(&app, &id).await;
        if now["completed"].as_i64().unwrap() >= 1 {
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    app.delete(&format!("/v1/jobs/{id}")).await.expect(200);
    running.await.unwrap().unwrap();
    let stopped = job(&app, &id).await;
    assert_eq!(stopped["status"], "cancelled");
    let completed = stopped["completed"].as_i64().unwrap();
    assert!(completed < 100, "stopped early at {completed}");
    let metrics = app.get("/metrics").await.text();
    let cancelled = r#"profeasm_job_duration_seconds_count{kind="sequence",outcome="cancelled"}"#;
    assert_eq!(sample(&metrics, cancelled), Some(1.0), "{metrics}");
    let simulated = sample(&metrics, "profeasm_simulation_real_time_factor_count").unwrap();
    assert!(
        (completed..=completed + 1).contains(&(simulated as i64)),
        "{simulated} iterations simulated, {completed} stored and maybe one more not"
    );
    let trials = app
        .get(&format!("/v1/robots/{ROBOT}/trials?limit=1000"))
        .await
        .expect(200);
    assert_eq!(
        trials["items"].as_array().unwrap().len() as i64,
        completed,
        "one trial per counted iteration"
    );
    let finished = queue(
        &app,
        json!({"kind": "single", "primitive": "RaiseLeft", "iterations": 1}),
    )
    .await;
    app.drain_jobs().await;
    app.delete(&format!("/v1/jobs/{}", jobs_of(&finished)[0]["id"]))
        .await
        .problem(409);
    app.delete("/v1/jobs/999999").await.problem(404);
    app.get("/v1/jobs/999999").await.problem(404);
}

/// A client follows a job by asking again with `?wait=` until it ends: each answer comes when
/// the job changes, long before the wait is over.
#[tokio::test]
async fn waiting_on_a_job_answers_when_it_changes() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let id = queue_single(&app, "RaiseLeft", 3).await;
    let uri = format!("/v1/jobs/{id}");

    // Nothing runs it: the wait runs out and the job is as it was.
    let started = std::time::Instant::now();
    let unchanged = app.get(&format!("{uri}?wait=0.3")).await.expect(200);
    assert!(started.elapsed() >= std::time::Duration::from_millis(300));
    assert_eq!(unchanged["status"], "queued");

    let workers = app.workers.clone();
    let running = tokio::spawn(async move { workers.run_next().await });
    let started = std::time::Instant::now();
    let mut seen = vec![];
    loop {
        let now = app.get(&format!("{uri}?wait=60")).await.expect(200);
        seen.push((now["status"].clone(), now["completed"].clone()));
        if now["status"] == "succeeded" {
            break;
        }
        assert!(seen.len() <= 8, "{seen:?}");
    }
    assert!(
        started.elapsed() < std::time::Duration::from_secs(60),
        "answered on each change, not at the end of a wait"
    );
    assert_eq!(seen.last().unwrap().1, 3);
    running.await.unwrap().unwrap();
    // An ended job is answered at once, and a wait out of range is refused.
    let started = std::time::Instant::now();
    app.get(&format!("{uri}?wait=60")).await.expect(200);
    assert!(started.elapsed() < std::time::Duration::from_secs(30));
    for wait in ["-1", "61", "soon"] {
        app.get(&format!("{uri}?wait={wait}")).await.problem(400);
    }
    app.get("/v1/jobs/999999?wait=1").await.problem(404);
}

/// The next server-sent event of `body` as (event, data), reading frames as they come.
async fn next_event(body: &mut axum::body::Body, buffer: &mut String) -> (String, Value) {
    use http_body_util::BodyExt;
    loop {
        if let Some(end) = buffer.find("\n\n") {
            let block: String = buffer.drain(..end + 2).collect();
            let field = |name: &str| {
                block
                    .lines()
                    .find_map(|line| line.strip_prefix(name))
                    .map(|value| value.trim_start().to_owned())
            };
            // Keep-alive comments (`:`) carry no event.
            if let Some(event) = field("event:") {
                let data = field("data:").unwrap_or_default();
                return (
                    event,
                    serde_json::from_str(&data).unwrap_or(Value::String(data)),
                );
            }
            continue;
        }
        let frame = tokio::time::timeout(std::time::Duration::from_secs(30), body.frame())
            .await
            .expect("an event within 30 s")
            .expect("the stream goes on")
            .expect("a frame");
        if let Ok(data) = frame.into_data() {
            buffer.push_str(std::str::from_utf8(&data).unwrap());
        }
    }
}

/// A robot's jobs as server-sent events: the unfinished ones first, then each change.
#[tokio::test]
async fn a_robots_jobs_stream_as_server_sent_events() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let first = queue_single(&app, "RaiseLeft", 2).await;
    let stream = app
        .open_stream(&format!("/v1/robots/{ROBOT}/jobs/events"))
        .await;
    assert_eq!(stream.status(), 200);
    assert_eq!(stream.headers()["content-type"], "text/event-stream");
    let mut body = stream.into_body();
    let mut buffer = String::new();
    let (event, job) = next_event(&mut body, &mut buffer).await;
    assert_eq!(
        (event.as_str(), &job["id"], &job["status"]),
        ("job", &first, &json!("queued"))
    );

    let second = queue_single(&app, "RaiseRight", 1).await;
    let (_, job) = next_event(&mut body, &mut buffer).await;
    assert_eq!((&job["id"], &job["status"]), (&second, &json!("queued")));

    // Both run; the stream tells each one's end.
    let workers = app.workers.clone();
    let running =
        tokio::spawn(async move { while let Ran::Job(_) = workers.run_next().await.unwrap() {} });
    let mut ended = std::collections::BTreeMap::new();
    while ended.len() < 2 {
        let (_, job) = next_event(&mut body, &mut buffer).await;
        if job["status"] == "succeeded" {
            ended.insert(job["id"].to_string(), job["completed"].clone());
        }
    }
    running.await.unwrap();
    assert_eq!(ended[&first.to_string()], 2);
    assert_eq!(ended[&second.to_string()], 1);
    app.get("/v1/robots/ghost/jobs/events").await.problem(404);
}

#[tokio::test]
async fn queued_and_interrupted_jobs_survive_a_restart() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let queued = queue(
        &app,
        json!({"kind": "single", "primitive": "RaiseLeft", "iterations": 1}),
    )
    .await;
    let interrupted = queue(
        &app,
        json!({"kind": "single", "primitive": "RaiseRight", "iterations": 1}),
    )
    .await;
    // A job a crash left running: claimed, never finished.
    let db = app.pool().await;
    let claimed = profeasm::storage::jobs::claim_next(&mut db.acquire().await.unwrap())
        .await
        .unwrap()
        .unwrap();
    assert_eq!(serde_json::json!(claimed.id), jobs_of(&queued)[0]["id"]);
    db.close().await;
    let kept = app.keep_database();

    let app = TestApp::open(&kept.location, ServiceConfig::default()).await;
    assert_eq!(
        job(&app, &jobs_of(&queued)[0]["id"]).await["status"],
        "running"
    );
    let tasks = app.workers.start(1).await.unwrap();
    for id in [&jobs_of(&queued)[0]["id"], &jobs_of(&interrupted)[0]["id"]] {
        let mut status = Value::Null;
        for _ in 0..500 {
            status = job(&app, id).await["status"].clone();
            if status == "succeeded" {
                break;
            }
            tokio::time::sleep(std::time::Duration::from_millis(20)).await;
        }
        assert_eq!(status, "succeeded", "job {id}");
    }
    app.workers.shut_down();
    for task in tasks {
        task.await.unwrap();
    }
    let recordings = app
        .get(&format!("/v1/robots/{ROBOT}/recordings?kind=single"))
        .await
        .expect(200);
    assert_eq!(recordings["items"].as_array().unwrap().len(), 2);
}

#[tokio::test]
async fn trials_from_a_real_robot_are_recorded_with_or_without_angles() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let uri = format!("/v1/robots/{ROBOT}/trials");
    let created = app
        .post(
            &uri,
            json!({"sequence": ["RaiseLeft", "RaiseRight"], "fell": true, "fall_time_s": 1.25}),
        )
        .await;
    let trial = created.expect(201);
    assert_eq!(trial["source"], "uploaded");
    assert!(trial["samples"].is_null());
    let with_angles = app
        .post(&uri, json!({"sequence": ["RaiseRight"], "fell": false, "angle_x": [0.0, 0.01], "angle_y": [0.1, 0.12]}))
        .await
        .expect(201);
    let full = app
        .get(&format!("{uri}/{}", with_angles["id"]))
        .await
        .expect(200);
    assert_eq!(full["angle_y"], json!([0.1, 0.12]));
    assert_eq!(full["sample_rate_hz"], 100.0);
    assert!(app.get(&format!("{uri}/{}", trial["id"])).await.expect(200)["angle_x"].is_null());
    for (body, needle) in [
        (json!({"sequence": [], "fell": false}), "1 to"),
        (
            json!({"sequence": ["RaiseLeft", "RaiseLeft"], "fell": false}),
            "follows itself",
        ),
        (
            json!({"sequence": ["Nope"], "fell": false}),
            "no primitive named",
        ),
        (
            json!({"sequence": ["RaiseLeft"], "fell": false, "fall_time_s": 1.0}),
            "only a trial that fell",
        ),
        (
            json!({"sequence": ["RaiseLeft"], "fell": true, "fall_time_s": -1.0}),
            "at least 0",
        ),
        (
            json!({"sequence": ["RaiseLeft"], "fell": true, "angle_x": [0.1]}),
            "both",
        ),
        (
            json!({"sequence": ["RaiseLeft"], "fell": true, "angle_x": [0.1], "angle_y": [0.1, 0.2]}),
            "samples but",
        ),
        (json!({"sequence": ["RaiseLeft"]}), "missing field"),
    ] {
        let problem = app.post(&uri, body.clone()).await.problem(422);
        assert!(
            problem["detail"].as_str().unwrap().contains(needle),
            "{body}: {problem}"
        );
    }
    assert_eq!(
        app.get(&uri).await.expect(200)["items"]
            .as_array()
            .unwrap()
            .len(),
        2
    );
    app.get(&format!("{uri}/999")).await.problem(404);
}

/// For Foxglove: a trial's angles as a bag, which also uploads back as a recording.
#[tokio::test]
async fn a_trials_body_angles_download_as_a_ros_bag() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let uri = format!("/v1/robots/{ROBOT}/trials");
    let angle_x: Vec<f64> = (0..120).map(|k| 0.01 * (k as f64 / 9.0).sin()).collect();
    let angle_y: Vec<f64> = (0..120).map(|k| -0.2 + 0.004 * k as f64).collect();
    let with_angles = app
        .post(&uri, json!({"sequence": ["RaiseRight"], "fell": true, "fall_time_s": 1.1, "angle_x": angle_x, "angle_y": angle_y}))
        .await
        .expect(201);
    let bag_uri = format!("{uri}/{}.mcap", with_angles["id"]);
    let bag = app.get(&bag_uri).await;
    assert_eq!(bag.status, 200, "{}", bag.text());
    assert_eq!(bag.content_type().as_deref(), Some("application/x-mcap"));
    assert_eq!(
        bag.headers["content-disposition"],
        format!(
            "attachment; filename=\"{ROBOT}-trial-{}.mcap\"",
            with_angles["id"]
        )
    );
    let stored = app
        .record_file(
            ROBOT,
            "kind=single&primitive=RaiseRight",
            "application/x-mcap",
            bag.body.clone(),
        )
        .await;
    for (axis, sent) in [("angle_x", &angle_x), ("angle_y", &angle_y)] {
        let back = stored[axis].as_array().unwrap();
        assert_eq!(back.len(), sent.len());
        for (b, s) in back.iter().zip(sent.iter()) {
            assert!(
                (b.as_f64().unwrap() - s).abs() < 1e-12,
                "{axis}: {b} vs {s}"
            );
        }
    }

    let without = app
        .post(&uri, json!({"sequence": ["RaiseLeft"], "fell": false}))
        .await
        .expect(201);
    app.get(&format!("{uri}/{}.mcap", without["id"]))
        .await
        .problem(409);
    app.get(&format!("{uri}/999.mcap")).await.problem(404);
    app.get(&format!("{uri}/one.mcap")).await.problem(400);
    app.get(&format!("{uri}/1.motion")).await.problem(400);
    let post = app.post(&bag_uri, json!({})).await;
    assert_eq!(post.status, 405);
    assert_eq!(post.headers["allow"], "GET,HEAD");
}

#[tokio::test]
async fn a_job_whose_store_fails_with_an_error_that_repeats_fails_at_once() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let id = queue_single(&app, "RaiseLeft", 2).await;
    // Another connection makes every recording insert fail, as a broken constraint would:
    // trying again cannot help (errors that pass are retried: tests/api/claims.rs).
    let db = app.pool().await;
    let refuse = if crate::helpers::on_postgres() {
        "CREATE FUNCTION refuse() RETURNS TRIGGER LANGUAGE plpgsql AS
             $$ BEGIN RAISE EXCEPTION 'no room'; END $$;
         CREATE TRIGGER refuse_recordings BEFORE INSERT ON recordings
             FOR EACH ROW EXECUTE FUNCTION refuse();"
    } else {
        "CREATE TRIGGER refuse_recordings BEFORE INSERT ON recordings
         BEGIN SELECT RAISE(ABORT, 'no room'); END"
    };
    sqlx::raw_sql(refuse).execute(&db).await.unwrap();
    db.close().await;
    assert_eq!(app.drain_jobs().await, 1);
    let failed = job(&app, &id).await;
    assert_eq!(failed["status"], "failed", "{failed}");
    assert_eq!(failed["attempts"], 0, "{failed}");
    assert_eq!(failed["completed"], 0, "{failed}");
    let error = failed["error"].as_str().unwrap();
    assert!(error.starts_with("storing an iteration failed"), "{failed}");
    assert!(error.contains("no room"), "{failed}");
}

#[tokio::test]
async fn jobs_list_by_status_with_their_overall_progress() {
    let app = TestApp::new().await;
    gentle_library(&app).await;
    let first = queue_single(&app, "RaiseLeft", 2).await;
    assert_eq!(app.drain_jobs().await, 1);
    queue_single(&app, "RaiseRight", 3).await;
    let list = |query: &'static str| {
        let app = &app;
        async move {
            app.get(&format!("/v1/robots/{ROBOT}/jobs{query}"))
                .await
                .expect(200)
        }
    };
    let done = list("?status=succeeded").await;
    assert_eq!(done["items"].as_array().unwrap().len(), 1);
    assert_eq!(done["items"][0]["id"], first);
    assert_eq!(
        done["progress"],
        json!({"jobs": 1, "completed": 2, "iterations": 2, "fraction": 1.0})
    );
    let waiting = list("?status=queued").await;
    assert_eq!(waiting["items"][0]["primitives"], json!(["RaiseRight"]));
    assert_eq!(
        waiting["progress"],
        json!({"jobs": 1, "completed": 0, "iterations": 3, "fraction": 0.0})
    );
    // The progress counts every job that matches, not only the page's.
    let page = list("?limit=1").await;
    assert_eq!(page["items"].as_array().unwrap().len(), 1);
    assert_eq!(
        page["progress"],
        json!({"jobs": 2, "completed": 2, "iterations": 5, "fraction": 0.4})
    );
    assert_eq!(
        list("?status=failed").await["progress"],
        json!({"jobs": 0, "completed": 0, "iterations": 0, "fraction": 1.0})
    );
    let refused = app
        .get(&format!("/v1/robots/{ROBOT}/jobs?status=finished"))
        .await
        .problem(400);
    assert!(
        refused["detail"]
            .as_str()
            .unwrap()
            .contains("unknown variant"),
        "{refused}"
    );
}
