//! Evaluations against trials: the counts must be those of the predictions themselves.

use crate::helpers::TestApp;
use serde_json::{Value, json};

const ROBOT: &str = "nao";

/// Three primitives; the interpolation A→B swings hard, so A,B falls for large multipliers
/// only, while B,C stays calm.
async fn library(app: &TestApp) {
    app.create_robot(ROBOT).await;
    for name in ["A", "B", "C"] {
        app.create_primitive(ROBOT, name, &[]).await;
    }
    let ramp = |n: usize, lean: f64| -> Vec<f64> {
        (0..n)
            .map(|i| lean * (i as f64 / n as f64).powi(3))
            .collect()
    };
    for p in ["A", "B", "C"] {
        for kind in ["single", "start_single"] {
            let y = ramp(100, 0.05);
            app.record(
                ROBOT,
                json!({"kind": kind, "primitive": p}),
                &vec![0.0; y.len()],
                &y,
            )
            .await;
        }
    }
    for (from, to, samples, lean) in [
        ("A", "B", 15, 0.4),
        ("B", "A", 40, 0.02),
        ("B", "C", 40, 0.02),
        ("C", "B", 40, 0.02),
        ("A", "C", 40, 0.02),
        ("C", "A", 40, 0.02),
    ] {
        let y = ramp(samples, lean);
        app.record(
            ROBOT,
            json!({"kind": "interpolation", "from": from, "to": to}),
            &vec![0.0; y.len()],
            &y,
        )
        .await;
    }
}

async fn trial(app: &TestApp, sequence: &[&str], fell: bool) {
    app.post(
        &format!("/v1/robots/{ROBOT}/trials"),
        json!({"sequence": sequence, "fell": fell}),
    )
    .await
    .expect(201);
}

/// Whether the predictions endpoint says each of `sequences` falls at multiplier `m`.
async fn predicted_falls(app: &TestApp, sequences: Value, m: f64) -> Vec<bool> {
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"sequences": sequences, "params": {"inertial_multiplier": m}}),
        )
        .await
        .expect(200);
    answer["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["falls"].as_bool().unwrap())
        .collect()
}

#[tokio::test]
async fn an_evaluation_scores_every_multiplier_and_recommends_one() {
    let app = TestApp::new().await;
    library(&app).await;
    // A,B fell in 2 of 3 trials (falls); B,C in 1 of 2 (a tie is not a majority: stands).
    for fell in [true, true, false] {
        trial(&app, &["A", "B"], fell).await;
    }
    trial(&app, &["B", "C"], true).await;
    trial(&app, &["B", "C"], false).await;
    trial(&app, &["C", "A"], false).await;

    let multipliers = [0.0, 10.0, 90.0, 400.0];
    let created = app
        .post(
            &format!("/v1/robots/{ROBOT}/evaluations"),
            json!({"inertial_multipliers": multipliers, "source": "uploaded"}),
        )
        .await;
    let evaluation = created.expect(201);
    let truth: Vec<(Value, Value, Value)> = evaluation["sequences"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["sequence"].clone(),
                s["runs_fell"].clone(),
                s["fell"].clone(),
            )
        })
        .collect();
    assert_eq!(
        truth,
        [
            (json!(["A", "B"]), json!(2), json!(true)),
            (json!(["B", "C"]), json!(1), json!(false)),
            (json!(["C", "A"]), json!(0), json!(false)),
        ]
    );
    let mut falls_at = Vec::new();
    for (point, &m) in evaluation["points"]
        .as_array()
        .unwrap()
        .iter()
        .zip(&multipliers)
    {
        assert_eq!(point["inertial_multiplier"], m);
        let falls = predicted_falls(&app, json!([["A", "B"], ["B", "C"], ["C", "A"]]), m).await;
        let actual = [true, false, false];
        let count = |p: bool, a: bool| {
            falls
                .iter()
                .zip(&actual)
                .filter(|&(&f, &t)| f == p && t == a)
                .count()
        };
        assert_eq!(
            (
                point["tp"].clone(),
                point["fp"].clone(),
                point["fn"].clone(),
                point["tn"].clone()
            ),
            (
                json!(count(true, true)),
                json!(count(true, false)),
                json!(count(false, true)),
                json!(count(false, false))
            ),
            "multiplier {m}"
        );
        falls_at.push(falls[0]);
    }
    assert_eq!(
        falls_at,
        [false, false, true, true],
        "the swing falls only with a large multiplier"
    );
    assert_eq!(evaluation["points"][2]["recall"], 1.0);
    assert_eq!(
        evaluation["stitch_only"]["tp"], 0,
        "the stitched trace alone never passes the threshold"
    );
    assert_eq!(evaluation["stitch_only"]["recall"], 0.0);
    assert!(
        evaluation["points"][0]["precision"].is_null(),
        "nothing predicted to fall"
    );
    assert_eq!(evaluation["recommended_inertial_multiplier"], 90.0);

    let id = &evaluation["id"];
    assert_eq!(
        app.get(&format!("/v1/robots/{ROBOT}/evaluations/{id}"))
            .await
            .expect(200),
        evaluation
    );
    let page = app
        .get(&format!("/v1/robots/{ROBOT}/evaluations"))
        .await
        .expect(200);
    assert_eq!(page["items"], json!([evaluation]));
}

#[tokio::test]
async fn bad_evaluations_are_refused() {
    let app = TestApp::new().await;
    library(&app).await;
    let uri = format!("/v1/robots/{ROBOT}/evaluations");
    app.post(&uri, json!({})).await.problem(422); // no trials yet
    trial(&app, &["A", "B"], true).await;
    for (body, needle) in [
        (json!({"inertial_multipliers": []}), "1 to 100"),
        (json!({"inertial_multipliers": [-1]}), "between 0"),
        (json!({"params": {"inertial_multiplier": 90}}), "sweeps"),
        (json!({"target_recall": 0}), "above 0"),
        (json!({"source": "simulated"}), "no trials"),
        (json!({"source": "real"}), "unknown variant"),
    ] {
        let problem = app.post(&uri, body.clone()).await.problem(422);
        assert!(
            problem["detail"].as_str().unwrap().contains(needle),
            "{body}: {problem}"
        );
    }
    let answer = app.post(&uri, json!({})).await.expect(201);
    assert_eq!(
        answer["points"].as_array().unwrap().len(),
        10,
        "the paper's sweep, 10 to 100"
    );
    app.get(&format!("{uri}/999")).await.problem(404);
    app.post("/v1/robots/ghost/evaluations", json!({}))
        .await
        .problem(404);
}

/// The texts of an SVG answer, which must be well-formed XML.
fn svg_texts(response: &crate::helpers::TestResponse) -> Vec<String> {
    assert_eq!(response.status.as_u16(), 200, "{}", response.text());
    assert_eq!(response.content_type().as_deref(), Some("image/svg+xml"));
    let text = response.text();
    let document = roxmltree::Document::parse(&text).expect("well-formed SVG");
    assert_eq!(document.root_element().tag_name().name(), "svg");
    document
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect()
}

#[tokio::test]
async fn figures_are_svg_holding_their_curves() {
    let app = TestApp::new().await;
    library(&app).await;
    trial(&app, &["A", "B"], true).await;
    trial(&app, &["C", "A"], false).await;
    let evaluation = app
        .post(
            &format!("/v1/robots/{ROBOT}/evaluations"),
            json!({"inertial_multipliers": [10, 90, 400]}),
        )
        .await
        .expect(201);
    let texts = svg_texts(
        &app.get(&format!(
            "/v1/robots/{ROBOT}/evaluations/{}/plot.svg",
            evaluation["id"]
        ))
        .await,
    );
    // 90 and 400 score alike here, so they share one label; the recommendation is named.
    for label in [
        "90–400",
        "recall",
        "precision",
        "recommended inertialMultiplier: 90",
    ] {
        assert!(texts.iter().any(|t| t == label), "{label} in {texts:?}");
    }
    assert!(
        !texts.iter().any(|t| t == "10"),
        "no precision at 10 (nothing predicted to fall): left out"
    );

    let uri = format!("/v1/robots/{ROBOT}/predictions/plot.svg");
    let without_trial = svg_texts(&app.get(&format!("{uri}?sequence=B,C")).await);
    assert!(
        without_trial.iter().any(|t| t == "predicted")
            && without_trial.iter().any(|t| t == "stitched")
    );
    assert!(
        !without_trial.iter().any(|t| t == "actual"),
        "B,C was never executed"
    );
    app.post(
        &format!("/v1/robots/{ROBOT}/trials"),
        json!({"sequence": ["B", "C"], "fell": false, "angle_x": [0.0, 0.0], "angle_y": [0.0, 0.01]}),
    )
    .await
    .expect(201);
    let with_trial = svg_texts(
        &app.get(&format!("{uri}?sequence=B,C&inertial_multiplier=90"))
            .await,
    );
    for label in ["actual", "stitched", "predicted", "B-C"] {
        assert!(
            with_trial.iter().any(|t| t.contains(label)),
            "{label} in {with_trial:?}"
        );
    }
    // A plot a client holds is 304 while the data are the same.
    let plot_uri = format!("{uri}?sequence=B,C&inertial_multiplier=90");
    let plot = app.get(&plot_uri).await;
    let request = axum::http::Request::get(&plot_uri)
        .header(axum::http::header::IF_NONE_MATCH, &plot.headers["etag"])
        .body(axum::body::Body::empty())
        .unwrap();
    assert_eq!(app.send(request).await.status, 304);
    app.get(&format!("{uri}?sequence=A,Nope"))
        .await
        .problem(422);
    app.get(&format!("{uri}?sequence=A,bad%20name"))
        .await
        .problem(400);
    app.get(&format!("{uri}?sequence=A&inertial_multiplier=5000"))
        .await
        .problem(400);
    app.get(&uri).await.problem(400);
    app.get(&format!("/v1/robots/{ROBOT}/evaluations/999/plot.svg"))
        .await
        .problem(404);
}

/// `(tp, fp, fn, tn)` of a point or a scores object.
fn counts(v: &Value) -> [u64; 4] {
    ["tp", "fp", "fn", "tn"].map(|k| v[k].as_u64().unwrap())
}

#[tokio::test]
async fn knife_edge_sequences_are_flagged_scored_apart_and_held_out_folds_choose_without_them() {
    let app = TestApp::new().await;
    library(&app).await;
    // A,B falls 3 of 3; B,C falls 1 of 2 (knife-edge, stands by majority); B,A, C,A and
    // A,C never fall.
    for (sequence, runs) in [
        (["A", "B"], &[true, true, true][..]),
        (["B", "C"], &[true, false]),
        (["B", "A"], &[false, false, false]),
        (["C", "A"], &[false]),
        (["A", "C"], &[false, false]),
    ] {
        for &fell in runs {
            trial(&app, &sequence, fell).await;
        }
    }
    let multipliers = [10.0, 90.0, 400.0];
    let evaluation = app
        .post(
            &format!("/v1/robots/{ROBOT}/evaluations"),
            json!({"inertial_multipliers": multipliers, "holdout_folds": 2}),
        )
        .await
        .expect(201);
    let names: Vec<Value> = evaluation["sequences"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["sequence"].clone())
        .collect();
    let truth: Vec<(f64, bool, bool)> = evaluation["sequences"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["fall_fraction"].as_f64().unwrap(),
                s["knife_edge"].as_bool().unwrap(),
                s["fell"].as_bool().unwrap(),
            )
        })
        .collect();
    // In name order: A,B; A,C; B,A; B,C; C,A.
    assert_eq!(
        truth,
        [
            (1.0, false, true),
            (0.0, false, false),
            (0.0, false, false),
            (0.5, true, false),
            (0.0, false, false)
        ]
    );
    assert_eq!(evaluation["knife_edge_sequences"], json!([["B", "C"]]));

    // What each multiplier predicts, from the predictions endpoint.
    let mut predicted = Vec::new();
    for m in multipliers {
        predicted.push(predicted_falls(&app, json!(names), m).await);
    }
    let count_over = |row: &[bool], subset: &[usize]| {
        let mut c = [0u64; 4];
        for &s in subset {
            let index = match (row[s], truth[s].2) {
                (true, true) => 0,
                (true, false) => 1,
                (false, true) => 2,
                (false, false) => 3,
            };
            c[index] += 1;
        }
        c
    };
    let robust: Vec<usize> = (0..5).filter(|&s| !truth[s].1).collect();
    for (m, point) in evaluation["robust_points"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
    {
        assert_eq!(point["inertial_multiplier"], multipliers[m]);
        assert_eq!(
            counts(point),
            count_over(&predicted[m], &robust),
            "multiplier {}",
            multipliers[m]
        );
    }

    let holdout = &evaluation["holdout"];
    let folds = holdout["folds"].as_array().unwrap();
    assert_eq!(folds.len(), 2);
    let mut pooled = [0u64; 4];
    let mut pooled_robust = [0u64; 4];
    let mut seen = Vec::new();
    for fold in folds {
        let test: Vec<usize> = fold["sequences"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| names.iter().position(|n| n == s).unwrap())
            .collect();
        seen.extend(test.iter().copied());
        let train: Vec<usize> = (0..5).filter(|s| !test.contains(s)).collect();
        // The chosen multiplier: best precision at recall 1 on the other fold, else the
        // highest recall; the smaller on a tie.
        let score = |m: usize| {
            let [tp, fp, fn_, _] = count_over(&predicted[m], &train);
            let recall = if tp + fn_ == 0 {
                None
            } else {
                Some(tp as f64 / (tp + fn_) as f64)
            };
            let precision = if tp + fp == 0 {
                0.0
            } else {
                tp as f64 / (tp + fp) as f64
            };
            (recall, precision)
        };
        let reaching: Vec<usize> = (0..3).filter(|&m| score(m).0 == Some(1.0)).collect();
        let chosen = if reaching.is_empty() {
            (0..3).fold(0, |b, m| {
                if score(m).0.unwrap_or(0.0) > score(b).0.unwrap_or(0.0) {
                    m
                } else {
                    b
                }
            })
        } else {
            reaching.iter().copied().fold(
                reaching[0],
                |b, m| if score(m).1 > score(b).1 { m } else { b },
            )
        };
        assert_eq!(
            fold["chosen_inertial_multiplier"], multipliers[chosen],
            "{fold}"
        );
        assert_eq!(fold["reached_target_recall"], !reaching.is_empty());
        let fold_counts = count_over(&predicted[chosen], &test);
        assert_eq!(counts(fold), fold_counts);
        let robust_test: Vec<usize> = test.iter().copied().filter(|s| !truth[*s].1).collect();
        let robust_counts = count_over(&predicted[chosen], &robust_test);
        for k in 0..4 {
            pooled[k] += fold_counts[k];
            pooled_robust[k] += robust_counts[k];
        }
    }
    seen.sort();
    assert_eq!(seen, [0, 1, 2, 3, 4], "every sequence held out once");
    assert_eq!(counts(&holdout["scores"]), pooled);
    assert_eq!(counts(&holdout["robust_scores"]), pooled_robust);

    let uri = format!("/v1/robots/{ROBOT}/evaluations");
    for (folds, needle) in [(1, "at least 2"), (6, "at most one fold per sequence")] {
        let problem = app
            .post(&uri, json!({"holdout_folds": folds}))
            .await
            .problem(422);
        assert!(
            problem["detail"].as_str().unwrap().contains(needle),
            "{problem}"
        );
    }
    let without = app.post(&uri, json!({})).await.expect(201);
    assert!(without["holdout"].is_null());
}
