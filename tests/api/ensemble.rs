//! What the ensemble adds to a prediction (docs/calibration.md), through the API: the
//! probability, the fall interval and the first unsafe segment checked against the paper's
//! algorithms over every recorded iteration, and `fields`.

use crate::helpers::{Lcg, TestApp};
use crate::predictions::{ROBOT, charades_library, reference_lane, sequence_of, trace};
use profeasm_test_support::reference::{self, PAPER_PARAMS, process};
use serde_json::{Value, json};

/// The uncalibrated probability of lanes with these peaks and falls (docs/calibration.md).
fn uncalibrated_p_fall(lanes: &[reference::ReferenceOutcome], threshold: f64) -> f64 {
    let peak =
        |o: &reference::ReferenceOutcome| o.predict_traj.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let score = lanes
        .iter()
        .map(|o| (peak(o) / threshold).min(2.0))
        .sum::<f64>()
        / lanes.len() as f64;
    let p = 1.0 / (1.0 + (-(score - 1.0) / 0.1).exp());
    if lanes[0].has_fallen {
        p.max(0.001)
    } else {
        p.min(0.999)
    }
}

#[tokio::test]
async fn the_ensemble_answers_equal_the_papers_algorithms_over_every_iteration() {
    let app = TestApp::new().await;
    let recorded = charades_library(&app, 3).await;
    let answer = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"generate": {"labels": ["angry", "sad", "surprised"], "order": "any"}}),
        )
        .await
        .expect(200);
    let (mut falls, mut spread) = (0, 0);
    for result in answer["results"].as_array().unwrap() {
        let sequence = sequence_of(result);
        let names: Vec<&str> = sequence.iter().map(String::as_str).collect();
        // Three iterations of every key: three members besides lane 0.
        let lanes: Vec<_> = (0..4)
            .map(|lane| reference_lane(&recorded, &names, true, &PAPER_PARAMS, lane))
            .collect();
        let p = uncalibrated_p_fall(&lanes, 1.0);
        assert!(
            (result["p_fall"].as_f64().unwrap() - p).abs() < 1e-9,
            "{names:?}: {result} vs {p}"
        );
        assert_eq!(result["calibrated"], false, "no trials yet");
        let first: Vec<usize> = lanes.iter().filter_map(|o| o.first_fall_index).collect();
        match (first.iter().min(), first.iter().max()) {
            (Some(&earliest), Some(&latest)) => {
                let interval = result["fall_time_interval_s"].as_array().unwrap();
                assert!((interval[0].as_f64().unwrap() - earliest as f64 / 100.0).abs() < 1e-9);
                assert!((interval[1].as_f64().unwrap() - latest as f64 / 100.0).abs() < 1e-9);
                spread += usize::from(earliest != latest || first.len() < lanes.len());
            }
            _ => assert!(result["fall_time_interval_s"].is_null(), "{result}"),
        }
        let peak = result["peak_abs_angle"].as_f64().unwrap();
        assert!((result["margin_rad"].as_f64().unwrap() - (1.0 - peak)).abs() < 1e-12);
        // The first unsafe segment: the part of the stitched trace holding the first fall.
        match lanes[0].first_fall_index {
            Some(index) => {
                // Lane 0's iterations: Process's choice of each key.
                let length = |kind: &str, a: &str, b: &str| {
                    let runs: Vec<Vec<f64>> = recorded
                        .iterations(kind, a, b)
                        .iter()
                        .map(|(_, y)| y.clone())
                        .collect();
                    runs[process(&runs).expect("recorded")].len()
                };
                let mut start = length("single", names[0], "");
                let mut part = None;
                for (l, pair) in names.windows(2).enumerate() {
                    for (offset, name, kind, a, b) in [
                        (
                            1,
                            format!("{}-{}", pair[0], pair[1]),
                            "interpolation",
                            pair[0],
                            pair[1],
                        ),
                        (2, pair[1].to_string(), "start_single", pair[1], ""),
                    ] {
                        let end = start + length(kind, a, b) - 1;
                        if part.is_none() && index < end {
                            part = Some(json!({"index": 2 * l + offset, "name": name}));
                        }
                        start = end;
                    }
                }
                assert_eq!(result["first_unsafe_segment"], part.unwrap(), "{names:?}");
                falls += 1;
            }
            None => assert!(result["first_unsafe_segment"].is_null()),
        }
        assert_eq!(result["falls"], lanes[0].has_fallen);
    }
    assert!(
        falls > 0 && falls < 48 && spread > 0,
        "{falls} fall, {spread} spread"
    );

    // With trials the probability is calibrated on them, and stays coherent with the bit.
    for (sequence, fell) in [
        (["Sad2", "Angry2", "Surprised1"], true),
        (["Angry1", "Sad1", "Surprised1"], false),
    ] {
        for _ in 0..3 {
            app.post(
                &format!("/v1/robots/{ROBOT}/trials"),
                json!({"sequence": sequence, "fell": fell}),
            )
            .await
            .expect(201);
        }
    }
    let calibrated = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"generate": {"labels": ["angry", "sad", "surprised"], "order": "any"}, "fields": ["falls", "p_fall", "calibrated", "unsure"]}),
        )
        .await
        .expect(200);
    for result in calibrated["results"].as_array().unwrap() {
        assert_eq!(result.as_object().unwrap().len(), 4, "{result}");
        assert_eq!(result["calibrated"], true);
        let p = result["p_fall"].as_f64().unwrap();
        if result["falls"] == true {
            assert!(p >= 0.001, "{result}");
        } else {
            assert!(p <= 0.999, "{result}");
        }
    }
}

#[tokio::test]
async fn a_sequences_probability_does_not_depend_on_what_else_is_asked() {
    let app = TestApp::new().await;
    let recorded = charades_library(&app, 2).await;
    // One key recorded five times: the library's ensemble has five members, for every batch.
    let key = json!({"kind": "single", "primitive": "Angry1"});
    let mut rng = Lcg(3);
    for _ in 0..3 {
        let y = trace(&mut rng, 130, 0.12, -0.06, 0.004);
        app.record(ROBOT, key.clone(), &y, &y).await;
    }
    let uri = format!("/v1/robots/{ROBOT}/predictions");
    let sequence = ["Sad2", "Angry2", "Surprised1"];
    let p_fall = |answer: &Value| answer["results"][0]["p_fall"].as_f64().unwrap();
    let alone = app
        .post(&uri, json!({"sequences": [sequence], "fields": ["p_fall"]}))
        .await
        .expect(200);
    let with_more = app
        .post(
            &uri,
            json!({"sequences": [sequence, ["Angry1", "Sad1"]], "fields": ["p_fall"]}),
        )
        .await
        .expect(200);
    assert_eq!(p_fall(&alone), p_fall(&with_more));
    // Members 0..5 of keys recorded twice: iterations 0, 1, 0, 1, 0.
    let lanes: Vec<_> = (0..6)
        .map(|lane| reference_lane(&recorded, &sequence, true, &PAPER_PARAMS, lane))
        .collect();
    let expected = uncalibrated_p_fall(&lanes, 1.0);
    assert!(
        (p_fall(&alone) - expected).abs() < 1e-9,
        "{} vs {expected}",
        p_fall(&alone)
    );
}

#[tokio::test]
async fn fields_choose_the_keys_of_each_result() {
    let app = TestApp::new().await;
    charades_library(&app, 2).await;
    let uri = format!("/v1/robots/{ROBOT}/predictions");
    let sequences = json!([["Sad2", "Angry2", "Surprised1"], ["Angry1"]]);
    let all = app
        .post(&uri, json!({"sequences": sequences}))
        .await
        .expect(200);
    let keys: std::collections::BTreeSet<&str> = all["results"][0]
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys,
        [
            "sequence",
            "falls",
            "peak_abs_angle",
            "first_fall_time_s",
            "fall_axis",
            "p_fall",
            "calibrated",
            "fall_time_interval_s",
            "margin_rad",
            "first_unsafe_segment",
            "unsure"
        ]
        .into()
    );
    let few = app
        .post(
            &uri,
            json!({"sequences": sequences, "fields": ["p_fall", "falls"]}),
        )
        .await
        .expect(200);
    for (result, full) in few["results"]
        .as_array()
        .unwrap()
        .iter()
        .zip(all["results"].as_array().unwrap())
    {
        assert_eq!(
            result,
            &json!({"p_fall": full["p_fall"], "falls": full["falls"]})
        );
    }
    // Without an ensemble field only lane 0 is predicted, with the same bit and peak.
    let bit = app
        .post(
            &uri,
            json!({"sequences": sequences, "fields": ["falls", "peak_abs_angle", "margin_rad"]}),
        )
        .await
        .expect(200);
    for (result, full) in bit["results"]
        .as_array()
        .unwrap()
        .iter()
        .zip(all["results"].as_array().unwrap())
    {
        assert_eq!(result["falls"], full["falls"]);
        assert_eq!(result["peak_abs_angle"], full["peak_abs_angle"]);
        assert_eq!(result["margin_rad"], full["margin_rad"]);
    }
    let unknown = app
        .post(
            &uri,
            json!({"sequences": sequences, "fields": ["falls", "chance"]}),
        )
        .await
        .problem(400);
    let detail = unknown["detail"].as_str().unwrap();
    assert!(
        detail.contains("chance")
            && detail.contains("p_fall")
            && detail.contains("first_unsafe_segment"),
        "{detail}"
    );
    let trajectory = app
        .post(
            &uri,
            json!({"sequences": sequences, "fields": ["predicted"]}),
        )
        .await
        .problem(422);
    assert_eq!(trajectory["errors"][0]["pointer"], "/fields/0");
    let with = app
        .post(
            &uri,
            json!({"sequences": sequences, "fields": ["stitched"], "include_trajectories": true}),
        )
        .await
        .expect(200);
    assert_eq!(with["results"][0].as_object().unwrap().len(), 1);
    app.post(&uri, json!({"sequences": sequences, "fields": []}))
        .await
        .problem(422);
}
