//! `POST …/searches` against brute force: every candidate predicted through
//! `POST …/predictions` (`generate`), the falling ones dropped, the rest sorted.

use crate::helpers::{Lcg, TestApp, missing_a_to_c};
use serde_json::{Value, json};

const ROBOT: &str = "searcher";
/// Nine primitives over four labels, two of them carrying two labels.
const LIBRARY: [(&str, &[&str]); 9] = [
    ("P0", &["a"]),
    ("P1", &["a"]),
    ("P2", &["b"]),
    ("P3", &["b", "d"]),
    ("P4", &["c"]),
    ("P5", &["c"]),
    ("P6", &["d"]),
    ("P7", &["a", "c"]),
    ("P8", &["d"]),
];

async fn library(app: &TestApp) {
    app.create_robot(ROBOT).await;
    for (name, labels) in LIBRARY {
        app.create_primitive(ROBOT, name, labels).await;
    }
    let mut rng = Lcg(13);
    // 20 to 60 samples on each axis
    let axes = |rng: &mut Lcg| {
        let samples = 20 + (rng.next_f64() * 40.0) as usize;
        (
            rng.walk(samples, [0.002, 0.006, 0.04]),
            rng.walk(samples, [0.002, 0.006, 0.04]),
        )
    };
    for (name, _) in LIBRARY {
        for kind in ["single", "start_single"] {
            let key = json!({"kind": kind, "primitive": name});
            let (x, y) = axes(&mut rng);
            app.record(ROBOT, key, &x, &y).await;
        }
        for (to, _) in LIBRARY.iter().filter(|(to, _)| *to != name) {
            let key = json!({"kind": "interpolation", "from": name, "to": to});
            let (x, y) = axes(&mut rng);
            app.record(ROBOT, key, &x, &y).await;
        }
    }
}

/// The library position of each primitive of a result.
fn positions(sequence: &Value) -> Vec<usize> {
    sequence
        .as_array()
        .unwrap()
        .iter()
        .map(|name| LIBRARY.iter().position(|(n, _)| name == n).unwrap())
        .collect()
}

/// Every candidate predicted, the falling ones and those using `excluded` dropped, sorted by
/// peak then library order, the first `k`: what the search must answer.
async fn brute_force(app: &TestApp, task: &Value, excluded: &[&str], k: usize) -> Vec<Value> {
    let request = json!({
        "generate": {"labels": task["labels"], "order": task["order"]},
        "params": task["params"],
    });
    let predicted = app
        .post(&format!("/v1/robots/{ROBOT}/predictions"), request)
        .await
        .expect(200);
    let mut safe: Vec<Value> = predicted["results"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["falls"] == false)
        .filter(|r| {
            let sequence = r["sequence"].as_array().unwrap();
            !sequence.iter().any(|name| excluded.contains(&name.as_str().unwrap()))
        })
        .map(|r| json!({"sequence": r["sequence"], "peak_abs_angle": r["peak_abs_angle"], "falls": false}))
        .collect();
    safe.sort_by(|x, y| {
        let peak = |r: &Value| r["peak_abs_angle"].as_f64().unwrap();
        peak(x)
            .total_cmp(&peak(y))
            .then_with(|| positions(&x["sequence"]).cmp(&positions(&y["sequence"])))
    });
    safe.truncate(k);
    safe
}

#[tokio::test]
async fn searches_answer_the_brute_force_top_k() {
    let app = TestApp::new().await;
    library(&app).await;
    let tasks = [
        (
            json!({"labels": ["a", "b", "c"], "order": "fixed", "k": 5}),
            vec![],
        ),
        (
            json!({"labels": ["a", "b", "c", "d"], "order": "any", "k": 1000, "params": {"axis": "both"}}),
            vec![],
        ),
        (
            json!({"labels": ["d", "a"], "order": "any", "k": 3, "params": {"inertial_multiplier": 200}}),
            vec!["P0", "P6"],
        ),
        (
            json!({"labels": ["b", "c", "a"], "order": "fixed", "k": 1000}),
            vec![],
        ),
    ];
    let mut some_fall = false;
    for (mut task, excluded) in tasks {
        let k = task["k"].as_u64().unwrap() as usize;
        task["params"] = task.get("params").cloned().unwrap_or(json!({}));
        let expected = brute_force(&app, &task, &excluded, k).await;
        task["exclude_primitives"] = json!(excluded);
        let found = app
            .post(&format!("/v1/robots/{ROBOT}/searches"), task.clone())
            .await
            .expect(200);
        assert_eq!(found["results"].as_array().unwrap(), &expected, "{task}");
        assert_eq!(found["exhausted"], true, "{task}");
        assert!(found["explored"].as_u64().unwrap() > 0);
        assert!(found["candidates"].as_u64().unwrap() as usize >= expected.len());
        some_fall |= found["candidates"].as_u64().unwrap() as usize > expected.len() && k == 1000;
    }
    // The library is not all safe: an exhaustive task dropped falling candidates.
    assert!(some_fall);
}

#[tokio::test]
async fn a_budget_answers_the_best_met_and_says_it_stopped() {
    let app = TestApp::new().await;
    library(&app).await;
    let task =
        json!({"labels": ["a", "b", "c", "d"], "order": "any", "k": 1000, "max_prefixes": 30});
    let found = app
        .post(&format!("/v1/robots/{ROBOT}/searches"), task.clone())
        .await
        .expect(200);
    assert_eq!(found["exhausted"], false);
    assert_eq!(found["explored"], 30);
    assert_eq!(found["max_prefixes"], 30);
    let safe = brute_force(
        &app,
        &json!({"labels": task["labels"], "order": "any", "params": {}}),
        &[],
        1000,
    )
    .await;
    let results = found["results"].as_array().unwrap();
    assert!(results.len() < safe.len());
    for result in results {
        assert!(safe.contains(result), "{result} is a safe candidate");
    }
}

#[tokio::test]
async fn a_search_lists_every_missing_recording() {
    let app = TestApp::new().await;
    app.create_library_without_c(ROBOT).await;
    let problem = app
        .post(
            &format!("/v1/robots/{ROBOT}/searches"),
            json!({"labels": ["x", "y"], "order": "fixed"}),
        )
        .await
        .problem(422);
    assert_eq!(problem["type"], "urn:profeasm:problem:missing-recordings");
    let mut missing = problem["missing"].as_array().unwrap().clone();
    missing.sort_by_key(Value::to_string);
    assert_eq!(missing, missing_a_to_c());
    // Excluding C leaves nothing missing.
    let found = app
        .post(
            &format!("/v1/robots/{ROBOT}/searches"),
            json!({"labels": ["x", "y"], "order": "fixed", "exclude_primitives": ["C"]}),
        )
        .await
        .expect(200);
    assert_eq!(found["results"][0]["sequence"], json!(["A", "B"]));
    assert_eq!(found["candidates"], 1);
}

#[tokio::test]
async fn search_inputs_are_checked_field_by_field() {
    let app = TestApp::new().await;
    library(&app).await;
    for (body, pointers) in [
        (json!({"labels": ["a"], "k": 0}), vec!["/k"]),
        (
            json!({"labels": ["a"], "k": 1001, "max_prefixes": 0}),
            vec!["/k", "/max_prefixes"],
        ),
        (json!({"labels": ["a", "zzz"]}), vec!["/labels/1"]),
        (json!({"labels": []}), vec!["/labels"]),
        (
            json!({"labels": ["a"], "exclude_primitives": ["P0", "nope"]}),
            vec!["/exclude_primitives/1"],
        ),
        // Excluding every carrier of a label leaves nothing to express it.
        (
            json!({"labels": ["b"], "exclude_primitives": ["P2", "P3"]}),
            vec!["/labels/0"],
        ),
        (
            json!({"labels": ["a"], "params": {"fallen_threshold": 0}}),
            vec!["/params/fallen_threshold"],
        ),
    ] {
        let problem = app
            .post(&format!("/v1/robots/{ROBOT}/searches"), body.clone())
            .await
            .problem(422);
        let got: Vec<&str> = problem["errors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["pointer"].as_str().unwrap())
            .collect();
        assert_eq!(got, pointers, "{body}");
    }
    // a and c carried by P7 alone cannot be neighbours of themselves: no candidate.
    let problem = app
        .post(
            &format!("/v1/robots/{ROBOT}/searches"),
            json!({"labels": ["a", "c"], "exclude_primitives": ["P0", "P1", "P4", "P5"]}),
        )
        .await
        .problem(422);
    assert!(
        problem["detail"].as_str().unwrap().contains("no sequence"),
        "{problem}"
    );
    app.post("/v1/robots/nobody/searches", json!({"labels": ["a"]}))
        .await
        .problem(404);
}
