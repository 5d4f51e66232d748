//! `POST …/repairs` against brute force: every candidate of the task predicted through
//! `POST …/predictions` (`generate`, asking for `p_fall`), the falling ones and the sequence
//! itself dropped, the rest sorted by probability, then peak, then library order.

use crate::helpers::{Lcg, TestApp, missing_a_to_c};
use serde_json::{Value, json};

const ROBOT: &str = "repairer";
/// Seven primitives over three labels.
const LIBRARY: [(&str, &str); 7] = [
    ("A0", "a"),
    ("A1", "a"),
    ("B0", "b"),
    ("B1", "b"),
    ("B2", "b"),
    ("C0", "c"),
    ("C1", "c"),
];

/// The library, every key recorded three times, and a few trials to calibrate on.
async fn library(app: &TestApp) {
    app.create_robot(ROBOT).await;
    for (name, label) in LIBRARY {
        app.create_primitive(ROBOT, name, &[label]).await;
    }
    let mut rng = Lcg(29);
    let mut keys = Vec::new();
    for (name, _) in LIBRARY {
        keys.push(json!({"kind": "single", "primitive": name}));
        keys.push(json!({"kind": "start_single", "primitive": name}));
        for (to, _) in LIBRARY.iter().filter(|(to, _)| *to != name) {
            keys.push(json!({"kind": "interpolation", "from": name, "to": to}));
        }
    }
    for _ in 0..3 {
        for key in &keys {
            let samples = 20 + (rng.next_f64() * 30.0) as usize;
            let (x, y) = (
                rng.walk(samples, [0.002, 0.008, 0.03]),
                rng.walk(samples, [0.002, 0.008, 0.03]),
            );
            app.record(ROBOT, key.clone(), &x, &y).await;
        }
    }
    for (sequence, fell) in [
        (["A0", "B0", "C0"], true),
        (["C1", "B2", "A1"], false),
        (["B1", "A0", "C1"], false),
    ] {
        app.post(
            &format!("/v1/robots/{ROBOT}/trials"),
            json!({"sequence": sequence, "fell": fell}),
        )
        .await
        .expect(201);
    }
}

fn position(name: &Value) -> usize {
    LIBRARY.iter().position(|(n, _)| name == n).unwrap()
}

/// What the repairs of `sequence` must be: the task's standing candidates but the sequence
/// itself, by (p_fall, peak, library order), the first `k`.
async fn brute_force(
    app: &TestApp,
    sequence: &Value,
    order: &str,
    params: &Value,
    k: usize,
) -> Vec<Value> {
    let labels: Vec<&str> = sequence
        .as_array()
        .unwrap()
        .iter()
        .map(|name| LIBRARY[position(name)].1)
        .collect();
    let predicted = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({
                "generate": {"labels": labels, "order": order},
                "params": params,
                "fields": ["sequence", "falls", "p_fall", "peak_abs_angle", "margin_rad", "unsure"],
            }),
        )
        .await
        .expect(200);
    let mut standing: Vec<Value> = predicted["results"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["falls"] == false && r["sequence"] != *sequence)
        .map(|r| {
            json!({"sequence": r["sequence"], "p_fall": r["p_fall"], "peak_abs_angle": r["peak_abs_angle"], "margin_rad": r["margin_rad"], "unsure": r["unsure"]})
        })
        .collect();
    let key = |r: &Value| {
        let order: Vec<usize> = r["sequence"]
            .as_array()
            .unwrap()
            .iter()
            .map(position)
            .collect();
        (
            r["p_fall"].as_f64().unwrap(),
            r["peak_abs_angle"].as_f64().unwrap(),
            order,
        )
    };
    standing.sort_by(|x, y| {
        let (kx, ky) = (key(x), key(y));
        kx.0.total_cmp(&ky.0)
            .then(kx.1.total_cmp(&ky.1))
            .then(kx.2.cmp(&ky.2))
    });
    standing.truncate(k);
    standing
}

fn assert_same(found: &[Value], expected: &[Value], what: &str) {
    assert_eq!(
        found.len(),
        expected.len(),
        "{what}: {found:?} vs {expected:?}"
    );
    for (f, e) in found.iter().zip(expected) {
        assert_eq!(f["sequence"], e["sequence"], "{what}");
        assert_eq!(f["unsure"], e["unsure"], "{what}");
        for number in ["p_fall", "peak_abs_angle", "margin_rad"] {
            let (a, b) = (f[number].as_f64().unwrap(), e[number].as_f64().unwrap());
            assert!(
                (a - b).abs() <= 1e-9 * a.abs().max(1.0),
                "{what} {number}: {a} vs {b}"
            );
        }
    }
}

#[tokio::test]
async fn repairs_answer_the_brute_force_best_standing_alternatives() {
    let app = TestApp::new().await;
    library(&app).await;
    let cases = [
        (json!(["A0", "B0", "C0"]), "any", json!({}), 3),
        (json!(["B1", "C0", "A1"]), "fixed", json!({}), 5),
        (
            json!(["C1", "A0", "B2"]),
            "any",
            json!({"inertial_multiplier": 250, "axis": "both"}),
            100,
        ),
        (
            json!(["A1", "C1"]),
            "any",
            json!({"inertial_multiplier": 30}),
            2,
        ),
    ];
    let mut fewer = false;
    for (sequence, order, params, k) in cases {
        let what = format!("{sequence} {order} {params}");
        let expected = brute_force(&app, &sequence, order, &params, k).await;
        let answer = app
            .post(
                &format!("/v1/robots/{ROBOT}/repairs"),
                json!({"sequence": sequence, "order": order, "k": k, "params": params}),
            )
            .await
            .expect(200);
        assert_same(answer["repairs"].as_array().unwrap(), &expected, &what);
        assert_eq!(answer["calibrated"], true, "{what}");
        assert_eq!(answer["exhausted"], true, "{what}");
        assert_eq!(answer["missing"], json!([]), "{what}");
        assert_eq!(
            answer["reason"].is_null(),
            expected.len() == k,
            "{what}: {answer}"
        );
        fewer |= expected.len() < k;
        let p: Vec<f64> = expected
            .iter()
            .map(|r| r["p_fall"].as_f64().unwrap())
            .collect();
        assert!(p.windows(2).all(|w| w[0] <= w[1]), "{what}: best first");
    }
    assert!(
        fewer,
        "some task has fewer standing alternatives than asked"
    );
}

#[tokio::test]
async fn repairs_without_the_recordings_name_what_is_missing() {
    let app = TestApp::new().await;
    app.create_library_without_c(ROBOT).await;
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/repairs"),
            json!({"sequence": ["A", "B"], "order": "fixed"}),
        )
        .await
        .expect(200);
    assert_eq!(answer["repairs"], json!([]));
    assert!(
        answer["reason"].as_str().unwrap().contains("2 recordings"),
        "{answer}"
    );
    let mut missing = answer["missing"].as_array().unwrap().clone();
    missing.sort_by_key(Value::to_string);
    assert_eq!(missing, missing_a_to_c());
}

#[tokio::test]
async fn bad_repair_requests_point_at_the_field() {
    let app = TestApp::new().await;
    app.create_robot(ROBOT).await;
    app.create_primitive(ROBOT, "A", &["x"]).await;
    app.create_primitive(ROBOT, "Both", &["x", "y"]).await;
    let uri = format!("/v1/robots/{ROBOT}/repairs");
    for (body, pointer) in [
        (json!({"sequence": ["A", "Nope"]}), "/sequence/1"),
        (json!({"sequence": ["Both", "A"]}), "/sequence/0"),
        (
            json!({"sequence": ["Both", "A"], "labels": ["x", "y"]}),
            "/labels/1",
        ),
        (
            json!({"sequence": ["A", "Both"], "labels": ["x"]}),
            "/labels",
        ),
        (json!({"sequence": ["A"], "k": 0}), "/k"),
        (
            json!({"sequence": ["A"], "max_prefixes": 0}),
            "/max_prefixes",
        ),
        (
            json!({"sequence": ["A", "Both"], "labels": ["x", "x"]}),
            "/labels/1",
        ),
    ] {
        let problem = app.post(&uri, body.clone()).await.problem(422);
        let pointers: Vec<&str> = problem["errors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["pointer"].as_str().unwrap())
            .collect();
        assert!(pointers.contains(&pointer), "{body}: {problem}");
    }
    app.post("/v1/robots/nobody/repairs", json!({"sequence": ["A"]}))
        .await
        .problem(404);
}
