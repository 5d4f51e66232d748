//! The library cache: predictions and searches it serves equal those of a process that
//! caches nothing, after every kind of write to the library, made by another process on the
//! same database (so invalidation cannot rely on this process seeing the write).

use crate::helpers::{Lcg, TestApp};
use profeasm::app;
use profeasm::http::ServiceConfig;
use serde_json::{Value, json};

const ROBOT: &str = "nao";
/// A first (index 0), so that deleting it renumbers the others.
const PRIMITIVES: [(&str, &str); 4] = [("A", "x"), ("B", "x"), ("C", "y"), ("D", "z")];

fn key(kind: &str, a: &str, b: &str) -> Value {
    match kind {
        "interpolation" => json!({"kind": kind, "from": a, "to": b}),
        _ => json!({"kind": kind, "primitive": a}),
    }
}

/// A drifting trace of `samples` samples, seeded.
fn trace(rng: &mut Lcg, samples: usize, swing: f64) -> Vec<f64> {
    let lean = rng.next_f64() * 0.2 - 0.1;
    (0..samples)
        .map(|i| {
            let t = i as f64 / samples as f64;
            lean * t + swing * t * t + 0.01 * rng.next_f64()
        })
        .collect()
}

/// Every key of the four primitives, one iteration each.
async fn library(app: &TestApp) {
    app.create_robot(ROBOT).await;
    for (name, label) in PRIMITIVES {
        app.create_primitive(ROBOT, name, &[label]).await;
    }
    let mut rng = Lcg(5);
    for (p, _) in PRIMITIVES {
        for kind in ["single", "start_single"] {
            let samples = trace(&mut rng, 60, 0.0);
            app.record(ROBOT, key(kind, p, ""), &samples, &samples)
                .await;
        }
        for (q, _) in PRIMITIVES.iter().filter(|(q, _)| *q != p) {
            let samples = trace(&mut rng, 40, 0.05);
            app.record(ROBOT, key("interpolation", p, q), &samples, &samples)
                .await;
        }
    }
}

/// Every sequence of two or three of B, C, D, none following itself.
fn sequences() -> Vec<Vec<&'static str>> {
    let names = ["B", "C", "D"];
    let mut sequences = Vec::new();
    for a in names {
        for b in names.iter().filter(|&&b| b != a) {
            sequences.push(vec![a, b]);
            for c in names.iter().filter(|&&c| c != *b) {
                sequences.push(vec![a, b, c]);
            }
        }
    }
    sequences
}

/// A prediction of every sequence on both axes, and a search.
/// The answers without what the ensemble's other lanes add.
fn algorithm_1((predictions, search): &(Value, Value)) -> (Value, Value) {
    let mut predictions = predictions.clone();
    for result in predictions["results"].as_array_mut().unwrap() {
        let result = result.as_object_mut().unwrap();
        for key in ["p_fall", "calibrated", "fall_time_interval_s", "unsure"] {
            result.remove(key);
        }
    }
    (predictions, search.clone())
}

async fn ask(app: &TestApp) -> (Value, Value) {
    let predictions = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"sequences": sequences(), "params": {"axis": "both", "inertial_multiplier": 80}}),
        )
        .await
        .expect(200);
    let search = app
        .post(
            &format!("/v1/robots/{ROBOT}/searches"),
            json!({"labels": ["x", "y", "z"], "order": "any", "k": 20, "params": {"inertial_multiplier": 80}}),
        )
        .await
        .expect(200);
    (predictions, search)
}

/// `profeasm_library_cache_keys_total` by source: (cache, database).
async fn keys_served(app: &TestApp) -> (u64, u64) {
    let text = app.get("/metrics").await.text();
    let count = |source: &str| {
        let series = format!("profeasm_library_cache_keys_total{{source=\"{source}\"}} ");
        text.lines()
            .find_map(|line| line.strip_prefix(&series))
            .unwrap_or_else(|| panic!("{series} missing"))
            .parse()
            .unwrap()
    };
    (count("cache"), count("database"))
}

#[tokio::test]
async fn a_cached_library_answers_as_an_uncached_one_after_every_write() {
    let cached = TestApp::new().await;
    library(&cached).await;
    // Another process of the fleet on the same database, caching nothing: it writes.
    let uncached = TestApp::open(
        &cached.location,
        ServiceConfig {
            app: app::Config {
                library_cache_bytes: 0,
                ..app::Config::default()
            },
            ..ServiceConfig::default()
        },
    )
    .await;

    let first = ask(&cached).await;
    let falls = first.0["results"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["falls"] == true)
        .count();
    let found = first.1["results"].as_array().unwrap().len();
    assert!(
        falls > 0 && falls < sequences().len() && found > 0,
        "the library must hold both outcomes: {falls} falls, {found} found"
    );
    let (_, loaded) = keys_served(&cached).await;
    assert_eq!(ask(&cached).await, first);
    let (served, loaded_again) = keys_served(&cached).await;
    assert_eq!(loaded_again, loaded, "the second time reads no recording");
    assert!(served > 0);
    assert_eq!(ask(&uncached).await, first);

    // A new recording that Process picks (two equal iterations outvote the first), swinging
    // hard enough to change the answers.
    let swing: Vec<f64> = (0..40).map(|i| 0.02 * f64::from(i)).collect();
    let mut added = Vec::new();
    for _ in 0..2 {
        let recording = uncached
            .record(ROBOT, key("interpolation", "B", "C"), &swing, &swing)
            .await;
        added.push(recording["id"].clone());
    }
    let after_upload = ask(&cached).await;
    assert_ne!(after_upload, first, "the upload must change the answers");
    assert_eq!(after_upload, ask(&uncached).await);

    // One of them deleted: Process picks the first again.
    uncached
        .delete(&format!("/v1/robots/{ROBOT}/recordings/{}", added[0]))
        .await
        .expect(204);
    let after_delete = ask(&cached).await;
    assert_eq!(after_delete, ask(&uncached).await);
    // Algorithm 1's answers are the first ones again; the ensemble still has the other upload.
    assert_eq!(algorithm_1(&after_delete), algorithm_1(&first));
    assert_ne!(after_delete, first);

    // A primitive deleted: every later one is renumbered.
    uncached
        .delete(&format!("/v1/robots/{ROBOT}/primitives/A"))
        .await
        .expect(204);
    let after_renumbering = ask(&cached).await;
    assert_ne!(
        after_renumbering.1["candidates"], after_delete.1["candidates"],
        "A is no longer a candidate"
    );
    assert_eq!(after_renumbering, ask(&uncached).await);
}
