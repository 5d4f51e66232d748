//! Predictions through the API, checked against the loop-by-loop oracle of the paper's algorithms (profeasm_test_support::reference).

use crate::helpers::{Lcg, TestApp};
use profeasm::http::ServiceConfig;
use profeasm_test_support::reference::{
    self, PAPER_PARAMS, ReferenceParams, feasibility, process, stitch,
};
use serde_json::{Value, json};
use std::collections::HashMap;

pub(crate) const ROBOT: &str = "sim-nao";
const CHARADES: [(&str, &str); 6] = [
    ("Angry1", "angry"),
    ("Angry2", "angry"),
    ("Sad1", "sad"),
    ("Sad2", "sad"),
    ("Surprised1", "surprised"),
    ("Surprised2", "surprised"),
];

/// The recordings a test library holds, per key and axis: iterations of samples.
/// (kind, primitive or from, to or "") of a recording key.
type Key = (String, String, String);
/// One uploaded iteration: (angle X, angle Y).
type Iteration = (Vec<f64>, Vec<f64>);

#[derive(Default)]
pub(crate) struct Recorded(HashMap<Key, Vec<Iteration>>);

impl Recorded {
    pub(crate) fn iterations(&self, kind: &str, a: &str, b: &str) -> &[Iteration] {
        &self.0[&(kind.to_string(), a.to_string(), b.to_string())]
    }
}

/// A smooth lean with a primitive-specific swing, plus small per-iteration noise; some
/// interpolations swing hard so that some orders fall and others stand.
pub(crate) fn trace(rng: &mut Lcg, samples: usize, lean: f64, swing: f64, noise: f64) -> Vec<f64> {
    (0..samples)
        .map(|i| {
            let t = i as f64 / samples.max(2) as f64;
            lean * t + swing * (t * t * t) + noise * (rng.next_f64() - 0.5)
        })
        .collect()
}

/// Creates the six charades primitives and `iterations` recordings of every key the 48
/// sequences need, returning what was uploaded.
pub(crate) async fn charades_library(app: &TestApp, iterations: usize) -> Recorded {
    app.create_robot(ROBOT).await;
    for (name, label) in CHARADES {
        app.create_primitive(ROBOT, name, &[label]).await;
    }
    let mut rng = Lcg(7);
    let mut recorded = Recorded::default();
    let lean: HashMap<&str, f64> = [
        ("Angry1", 0.12),
        ("Angry2", 0.25),
        ("Sad1", -0.1),
        ("Sad2", 0.3),
        ("Surprised1", -0.2),
        ("Surprised2", 0.05),
    ]
    .into();
    let mut upload = async |key: Value, kind: &str, a: &str, b: &str, x: Vec<f64>, y: Vec<f64>| {
        let stored = app.record(ROBOT, key, &x, &y).await;
        let list = recorded
            .0
            .entry((kind.to_string(), a.to_string(), b.to_string()))
            .or_default();
        list.push((x, y));
        assert_eq!(stored["iteration"], list.len());
    };
    for _ in 0..iterations {
        for (name, _) in CHARADES {
            let samples = 120 + (rng.next_f64() * 40.0) as usize;
            for kind in ["single", "start_single"] {
                let x = trace(&mut rng, samples, 0.02, 0.01, 0.004);
                let y = trace(&mut rng, samples, lean[name], -lean[name] * 0.5, 0.004);
                upload(
                    json!({"kind": kind, "primitive": name}),
                    kind,
                    name,
                    "",
                    x,
                    y,
                )
                .await;
            }
        }
        for (from, from_label) in CHARADES {
            for (to, to_label) in CHARADES {
                if from_label == to_label {
                    continue;
                }
                let samples = 40 + (rng.next_f64() * 20.0) as usize;
                // Leaning further the same way as the primitive before makes a hard swing.
                let swing = (lean[to] - lean[from])
                    * if lean[from] * lean[to] > 0.0 {
                        4.0
                    } else {
                        1.0
                    };
                let x = trace(&mut rng, samples, 0.01, 0.0, 0.003);
                let y = trace(&mut rng, samples, lean[to] - lean[from], swing, 0.003);
                upload(
                    json!({"kind": "interpolation", "from": from, "to": to}),
                    "interpolation",
                    from,
                    to,
                    x,
                    y,
                )
                .await;
            }
        }
    }
    recorded
}

/// ProFeaSM per the paper, from the uploaded data: Process each key (Algorithm 2), then
/// Stitch and Feasibility (Algorithms 3–5).
fn reference_prediction(
    recorded: &Recorded,
    sequence: &[&str],
    axis_y: bool,
    params: &ReferenceParams,
) -> reference::ReferenceOutcome {
    reference_lane(recorded, sequence, axis_y, params, 0)
}

/// The ensemble's lane `lane` (docs/calibration.md): lane 0 is [`reference_prediction`],
/// member `m` (lane `m + 1`) takes iteration `m mod n` of every key recorded `n` times.
pub(crate) fn reference_lane(
    recorded: &Recorded,
    sequence: &[&str],
    axis_y: bool,
    params: &ReferenceParams,
    lane: usize,
) -> reference::ReferenceOutcome {
    let processed = |kind: &str, a: &str, b: &str| -> Vec<f64> {
        let runs: Vec<Vec<f64>> = recorded
            .iterations(kind, a, b)
            .iter()
            .map(|(x, y)| if axis_y { y.clone() } else { x.clone() })
            .collect();
        match lane {
            0 => runs[process(&runs).expect("recorded")].clone(),
            member => runs[(member - 1) % runs.len()].clone(),
        }
    };
    let single = processed("single", sequence[0], "");
    let mut interpolation = vec![Vec::new(), Vec::new()];
    let mut start_single = vec![Vec::new(), Vec::new()];
    for l in 1..sequence.len() {
        interpolation.push(processed("interpolation", sequence[l - 1], sequence[l]));
        start_single.push(processed("start_single", sequence[l], ""));
    }
    let data = stitch(&single, &interpolation, &start_single);
    feasibility(&single, &data, params)
}

fn assert_close(actual: &Value, expected: &[f64], what: &str) {
    let actual: Vec<f64> = actual
        .as_array()
        .unwrap_or_else(|| panic!("{what} is an array"))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(actual.len(), expected.len(), "{what} length");
    for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!((a - e).abs() <= 1e-9, "{what}[{i}]: {a} vs {e}");
    }
}

pub(crate) fn sequence_of(result: &Value) -> Vec<String> {
    result["sequence"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap().to_string())
        .collect()
}

#[tokio::test]
async fn generated_charades_batch_equals_the_papers_algorithms() {
    let app = TestApp::new().await;
    let recorded = charades_library(&app, 3).await;
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"generate": {"labels": ["angry", "sad", "surprised"], "order": "any"}, "include_trajectories": true}),
        )
        .await
        .expect(200);
    let results = answer["results"].as_array().unwrap();
    assert_eq!(results.len(), 48, "2×2×2×3! sequences");
    assert_eq!(
        answer["params"],
        json!({"inertial_multiplier": 90.0, "fallen_threshold": 1.0, "acc_threshold": 0.005, "step_multiplier_dec": 0.001, "axis": "y"})
    );
    let mut falls = 0;
    for result in results {
        let sequence = sequence_of(result);
        let names: Vec<&str> = sequence.iter().map(String::as_str).collect();
        let expected = reference_prediction(&recorded, &names, true, &PAPER_PARAMS);
        assert_eq!(result["falls"], expected.has_fallen, "{names:?}");
        assert_close(&result["predicted"], &expected.predict_traj, "predicted");
        assert_close(&result["stitched"], &expected.data, "stitched");
        let peak = expected
            .predict_traj
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        assert!((result["peak_abs_angle"].as_f64().unwrap() - peak).abs() <= 1e-9);
        match expected.first_fall_index {
            Some(index) => assert!(
                (result["first_fall_time_s"].as_f64().unwrap() - index as f64 / 100.0).abs() < 1e-9
            ),
            None => assert!(result["first_fall_time_s"].is_null()),
        }
        falls += usize::from(expected.has_fallen);
    }
    assert!(
        falls > 0 && falls < 48,
        "the test data must hold both outcomes, got {falls} falls of 48"
    );
}

#[tokio::test]
async fn a_large_batch_on_two_threads_equals_the_papers_algorithms() {
    let app = TestApp::new().await;
    let recorded = charades_library(&app, 2).await;
    // Random sequences of 2 to 6 primitives over different emotions in turn: more than the
    // batch size that runs on two threads, with prefixes shared across them.
    let mut rng = Lcg(31);
    let mut sequences: Vec<Vec<&str>> = Vec::new();
    while sequences.len() < 1_500 {
        let mut sequence = vec![CHARADES[(rng.next_f64() * 6.0) as usize % 6]];
        let length = 2 + (rng.next_f64() * 5.0) as usize;
        while sequence.len() < length {
            let next = CHARADES[(rng.next_f64() * 6.0) as usize % 6];
            if next.1 != sequence.last().unwrap().1 {
                sequence.push(next);
            }
        }
        sequences.push(sequence.iter().map(|(name, _)| *name).collect());
    }
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"sequences": sequences, "params": {"inertial_multiplier": 60}}),
        )
        .await
        .expect(200);
    let params = ReferenceParams {
        inertial_multiplier: 60.0,
        ..PAPER_PARAMS
    };
    let mut falls = 0;
    for (sequence, result) in sequences.iter().zip(answer["results"].as_array().unwrap()) {
        assert_eq!(sequence_of(result), *sequence);
        let expected = reference_prediction(&recorded, sequence, true, &params);
        assert_eq!(result["falls"], expected.has_fallen, "{sequence:?}");
        let time = expected.first_fall_index.map(|i| i as f64 / 100.0);
        assert_eq!(result["first_fall_time_s"].as_f64(), time, "{sequence:?}");
        let peak = expected
            .predict_traj
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let got = result["peak_abs_angle"].as_f64().unwrap();
        assert!(
            (got - peak).abs() <= 1e-9 * peak.max(1.0),
            "{got} vs {peak}"
        );
        falls += usize::from(expected.has_fallen);
    }
    assert!(falls > 0 && falls < sequences.len(), "{falls} falls");
}

#[tokio::test]
async fn explicit_sequences_answer_in_request_order_with_given_params_and_axes() {
    let app = TestApp::new().await;
    let recorded = charades_library(&app, 2).await;
    let sequences = [
        vec!["Sad2", "Angry2", "Surprised1"],
        vec!["Surprised1", "Sad2", "Angry2"],
        vec!["Angry1"],
    ];
    let params = ReferenceParams {
        inertial_multiplier: 40.0,
        fallen_threshold: 0.5,
        acc_threshold: 0.001,
        step_multiplier_dec: 0.01,
    };
    for (axis, axes) in [
        ("x", vec![false]),
        ("y", vec![true]),
        ("both", vec![false, true]),
    ] {
        let answer = app
            .post(
                &format!("/v1/robots/{ROBOT}/predictions"),
                json!({"sequences": sequences, "params": {"inertial_multiplier": 40, "fallen_threshold": 0.5, "acc_threshold": 0.001, "step_multiplier_dec": 0.01, "axis": axis}}),
            )
            .await
            .expect(200);
        assert_eq!(answer["params"]["axis"], axis);
        assert_eq!(answer["params"]["inertial_multiplier"], 40.0);
        let results = answer["results"].as_array().unwrap();
        for (result, sequence) in results.iter().zip(&sequences) {
            assert_eq!(sequence_of(result), *sequence);
            assert!(
                result.get("predicted").is_none(),
                "no trajectories unless asked"
            );
            let outcomes: Vec<_> = axes
                .iter()
                .map(|&y| reference_prediction(&recorded, sequence, y, &params))
                .collect();
            assert_eq!(
                result["falls"],
                outcomes.iter().any(|o| o.has_fallen),
                "{axis} {sequence:?}"
            );
            let peak = outcomes
                .iter()
                .flat_map(|o| &o.predict_traj)
                .fold(0.0f64, |m, v| m.max(v.abs()));
            assert!((result["peak_abs_angle"].as_f64().unwrap() - peak).abs() <= 1e-9);
            // The earlier fall of the watched axes (x first on a tie) decides time and axis.
            let first_fall = outcomes
                .iter()
                .zip(&axes)
                .filter_map(|(o, &y)| Some((o.first_fall_index?, if y { "y" } else { "x" })))
                .min_by_key(|&(index, _)| index);
            match first_fall {
                Some((index, fall_axis)) => {
                    assert_eq!(result["fall_axis"], fall_axis, "{axis} {sequence:?}");
                    let time = result["first_fall_time_s"].as_f64().unwrap();
                    assert!((time - index as f64 / 100.0).abs() < 1e-9);
                }
                None => {
                    assert!(result["fall_axis"].is_null() && result["first_fall_time_s"].is_null());
                }
            }
        }
        // A one-primitive sequence has nothing predicted, so it never falls.
        assert_eq!(results[2]["falls"], false);
    }
}

#[tokio::test]
async fn both_axes_trajectories_carry_y_and_x() {
    let app = TestApp::new().await;
    let recorded = charades_library(&app, 1).await;
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"sequences": [["Sad2", "Angry2"]], "params": {"axis": "both"}, "include_trajectories": true}),
        )
        .await
        .expect(200);
    let result = &answer["results"][0];
    let y = reference_prediction(&recorded, &["Sad2", "Angry2"], true, &PAPER_PARAMS);
    let x = reference_prediction(&recorded, &["Sad2", "Angry2"], false, &PAPER_PARAMS);
    assert_close(&result["predicted"], &y.predict_traj, "predicted (y)");
    assert_close(&result["stitched"], &y.data, "stitched (y)");
    assert_close(&result["predicted_x"], &x.predict_traj, "predicted_x");
    assert_close(&result["stitched_x"], &x.data, "stitched_x");
}

#[tokio::test]
async fn fixed_order_generation_keeps_the_label_order() {
    let app = TestApp::new().await;
    charades_library(&app, 1).await;
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"generate": {"labels": ["sad", "angry", "surprised"], "order": "fixed"}}),
        )
        .await
        .expect(200);
    let results = answer["results"].as_array().unwrap();
    assert_eq!(results.len(), 8);
    for result in results {
        let sequence = sequence_of(result);
        assert!(
            sequence[0].starts_with("Sad")
                && sequence[1].starts_with("Angry")
                && sequence[2].starts_with("Surprised")
        );
    }
}

#[tokio::test]
async fn missing_recordings_are_all_listed() {
    let app = TestApp::new().await;
    app.create_robot(ROBOT).await;
    for name in ["A", "B", "C"] {
        app.create_primitive(ROBOT, name, &[]).await;
    }
    app.record(
        ROBOT,
        json!({"kind": "single", "primitive": "A"}),
        &[0.0, 0.1],
        &[0.0, 0.1],
    )
    .await;
    let problem = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"sequences": [["A", "B"], ["C", "A", "B"]]}),
        )
        .await
        .problem(422);
    assert_eq!(problem["type"], "urn:profeasm:problem:missing-recordings");
    let missing: Vec<Value> = problem["missing"].as_array().unwrap().clone();
    let expected = [
        json!({"kind": "single", "primitive": "C"}),
        json!({"kind": "start_single", "primitive": "A"}),
        json!({"kind": "start_single", "primitive": "B"}),
        json!({"kind": "interpolation", "from": "A", "to": "B"}),
        json!({"kind": "interpolation", "from": "C", "to": "A"}),
    ];
    assert_eq!(missing.len(), expected.len(), "{missing:?}");
    for key in expected {
        assert!(missing.contains(&key), "{key} missing from {missing:?}");
    }
}

#[tokio::test]
async fn bad_prediction_requests_are_refused() {
    let app = TestApp::new().await;
    charades_library(&app, 1).await;
    let uri = format!("/v1/robots/{ROBOT}/predictions");
    let cases = [
        (
            json!({"sequences": [["Sad2"]], "params": {"inertial_multplier": 90}}),
            422,
            "unknown field",
        ),
        (
            json!({"sequences": [["Sad2"]], "params": {"axis": "z"}}),
            422,
            "unknown variant",
        ),
        (
            json!({"sequences": [["Sad2"]], "params": {"fallen_threshold": 0}}),
            422,
            "fallen_threshold",
        ),
        (
            json!({"sequences": [["Sad2"]], "params": {"inertial_multiplier": -1}}),
            422,
            "inertial_multiplier",
        ),
        (json!({"sequences": []}), 422, "at least one sequence"),
        (json!({"sequences": [[]]}), 422, "1 to"),
        (
            json!({"sequences": [["Sad2", "Sad2"]]}),
            422,
            "follows itself",
        ),
        (
            json!({"sequences": [["Nope", "Sad2"]]}),
            422,
            "no primitive named Nope",
        ),
        (json!({"sequences": [["bad name"]]}), 422, "invalid name"),
        (json!({}), 422, "either sequences or generate"),
        (
            json!({"sequences": [["Sad2"]], "generate": {"labels": ["sad"]}}),
            422,
            "either sequences or generate",
        ),
        (
            json!({"generate": {"labels": ["joy"]}}),
            422,
            "no primitive is labelled",
        ),
        (
            json!({"generate": {"labels": ["sad", "sad"]}}),
            422,
            "twice",
        ),
        (
            json!({"generate": {"labels": ["sad"], "order": "random"}}),
            422,
            "unknown variant",
        ),
        (
            json!({"sequences": [["Sad2"]], "colour": "red"}),
            422,
            "unknown field",
        ),
        (
            json!({"sequences": [["Sad2"]], "iterations": 3}),
            422,
            "only applies",
        ),
        (
            json!({"sequences": [["Sad2"]], "missing": "simulate", "iterations": 0}),
            422,
            "between 1 and",
        ),
    ];
    for (body, status, needle) in cases {
        let problem = app.post(&uri, body.clone()).await.problem(status);
        assert!(
            problem["detail"].as_str().unwrap().contains(needle),
            "{body}: {problem}"
        );
    }
    app.post(
        "/v1/robots/ghost/predictions",
        json!({"sequences": [["A"]]}),
    )
    .await
    .problem(404);
    app.post_raw(&uri, Some("application/json"), "{\"sequences\": [[")
        .await
        .problem(400);
    let huge = r#"{"sequences": [["Sad2"]], "params": {"fallen_threshold": 1e999}}"#;
    app.post_raw(&uri, Some("application/json"), huge)
        .await
        .problem(422);
    app.post_raw(&uri, Some("text/plain"), "{}")
        .await
        .problem(415);
}

#[tokio::test]
async fn oversized_prediction_requests_are_413() {
    let config = ServiceConfig {
        max_body_bytes: 1024,
        ..ServiceConfig::default()
    };
    let app = TestApp::with_config(config).await;
    app.create_robot(ROBOT).await;
    let sequences: Vec<Vec<&str>> = (0..200).map(|_| vec!["Sad2", "Angry2"]).collect();
    let uri = format!("/v1/robots/{ROBOT}/predictions");
    app.post(&uri, json!({"sequences": sequences}))
        .await
        .problem(413);
}

#[tokio::test]
async fn trajectories_are_refused_for_huge_batches() {
    let app = TestApp::new().await;
    charades_library(&app, 1).await;
    let sequences: Vec<Vec<&str>> = (0..1001).map(|_| vec!["Sad2", "Angry2"]).collect();
    let uri = format!("/v1/robots/{ROBOT}/predictions");
    let problem = app
        .post(
            &uri,
            json!({"sequences": sequences, "include_trajectories": true}),
        )
        .await
        .problem(422);
    assert!(
        problem["detail"].as_str().unwrap().contains("at most 1000"),
        "{problem}"
    );
    let answer = app
        .post(&uri, json!({"sequences": sequences}))
        .await
        .expect(200);
    assert_eq!(answer["results"].as_array().unwrap().len(), 1001);
}

#[tokio::test]
async fn an_overflowing_prediction_falls_and_stays_valid_json() {
    let app = TestApp::new().await;
    app.create_robot(ROBOT).await;
    for name in ["A", "B", "C"] {
        app.create_primitive(ROBOT, name, &[]).await;
    }
    app.record(
        ROBOT,
        json!({"kind": "single", "primitive": "A"}),
        &[0.0, 0.0],
        &[0.0, 0.0],
    )
    .await;
    // A -> B: a jump of one radian in one step: a = 1, stepMultiplier reaches 1000 and exp overflows.
    app.record(
        ROBOT,
        json!({"kind": "interpolation", "from": "A", "to": "B"}),
        &[0.0, 0.0, 1.0],
        &[0.0, 0.0, 1.0],
    )
    .await;
    app.record(
        ROBOT,
        json!({"kind": "start_single", "primitive": "B"}),
        &[0.0, 0.1],
        &[0.0, 0.1],
    )
    .await;
    // A -> C: the overflow meets a standstill (0 * infinity must not become NaN).
    app.record(
        ROBOT,
        json!({"kind": "interpolation", "from": "A", "to": "C"}),
        &[0.0, 0.8, 0.8, 0.8],
        &[0.0, 0.8, 0.8, 0.8],
    )
    .await;
    app.record(
        ROBOT,
        json!({"kind": "start_single", "primitive": "C"}),
        &[0.0, 0.5, 1.0],
        &[0.0, 0.5, 1.0],
    )
    .await;
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"sequences": [["A", "B"], ["A", "C"], ["A"]], "params": {"inertial_multiplier": 1000}, "include_trajectories": true}),
        )
        .await
        .expect(200);
    let results = answer["results"].as_array().unwrap();
    assert_eq!(results[0]["falls"], true);
    assert_eq!(
        results[0]["peak_abs_angle"],
        f64::MAX,
        "infinity saturates at the largest double"
    );
    assert_eq!(results[1]["falls"], true);
    assert_eq!(results[1]["first_fall_time_s"], 0.05);
    assert!(
        results[1]["predicted"]
            .as_array()
            .unwrap()
            .iter()
            .all(Value::is_number),
        "{}",
        results[1]["predicted"]
    );
    assert_eq!(
        results[2]["falls"], false,
        "the rest of the batch is answered as usual"
    );
}
