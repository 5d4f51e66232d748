//! Recordings through the API: JSON, CSV and ROS 2 bag uploads, exact samples, filters,
//! coverage.

use crate::helpers::TestApp;
use profeasm_formats::ros_bag::{ImuTopic, write};
use serde_json::{Value, json};

async fn library(app: &TestApp) {
    app.create_robot("nao").await;
    for name in ["A", "B"] {
        app.create_primitive("nao", name, &[]).await;
    }
}

fn count(page: &Value) -> usize {
    page["items"].as_array().unwrap().len()
}

#[tokio::test]
async fn uploads_number_iterations_per_key() {
    let app = TestApp::new().await;
    library(&app).await;
    let first = app
        .record(
            "nao",
            json!({"kind": "single", "primitive": "A", "sample_rate_hz": 100}),
            &[0.0, 0.1, 0.2],
            &[0.0, -0.1, -0.2],
        )
        .await;
    assert_eq!(first["iteration"], 1);
    assert_eq!(first["samples"], 3);
    assert_eq!(first["duration_s"], 0.02, "b = d·f + 1");
    assert_eq!(first["source"], "uploaded");
    assert_eq!(
        app.record(
            "nao",
            json!({"kind": "single", "primitive": "A"}),
            &[0.0],
            &[0.0]
        )
        .await["iteration"],
        2
    );
    assert_eq!(
        app.record(
            "nao",
            json!({"kind": "start_single", "primitive": "A"}),
            &[0.0],
            &[0.0]
        )
        .await["iteration"],
        1
    );
    assert_eq!(
        app.record(
            "nao",
            json!({"kind": "interpolation", "from": "A", "to": "B"}),
            &[0.0],
            &[0.0]
        )
        .await["iteration"],
        1
    );
    assert_eq!(
        app.record(
            "nao",
            json!({"kind": "interpolation", "from": "B", "to": "A"}),
            &[0.0],
            &[0.0]
        )
        .await["iteration"],
        1
    );
    assert_eq!(
        app.record(
            "nao",
            json!({"kind": "interpolation", "from": "A", "to": "B"}),
            &[0.0],
            &[0.0]
        )
        .await["iteration"],
        2
    );

    let stored = app
        .get(&format!("/v1/robots/nao/recordings/{}", first["id"]))
        .await
        .expect(200);
    assert_eq!(stored["angle_x"], json!([0.0, 0.1, 0.2]));
    assert_eq!(stored["angle_y"], json!([0.0, -0.1, -0.2]));
    assert_eq!(stored["kind"], "single");
    assert_eq!(stored["primitive"], "A");
}

#[tokio::test]
async fn csv_uploads_match_json_uploads() {
    let app = TestApp::new().await;
    library(&app).await;
    let csv = "t,angle_x,angle_y\n0.00,0.01,0.10\n0.01,0.02,0.20\n0.02,0.03,0.30\n";
    let stored = app
        .record_csv("nao", "kind=interpolation&from=A&to=B", csv)
        .await;
    assert_eq!(stored["angle_x"], json!([0.01, 0.02, 0.03]));
    assert_eq!(stored["angle_y"], json!([0.1, 0.2, 0.3]));
    assert_eq!(
        (stored["from"].clone(), stored["to"].clone()),
        (json!("A"), json!("B"))
    );
    app.post_raw(
        "/v1/robots/nao/recordings?kind=single&primitive=A&sample_rate_hz=100",
        Some("text/csv; charset=utf-8"),
        csv,
    )
    .await
    .expect(201);
    // As spreadsheets write it: a byte-order mark, quoted headers, CRLF, semicolons with
    // decimal commas; or tabs, named in the query.
    for (query, file) in [
        (
            "kind=start_single&primitive=A",
            "\u{feff}\"t\";\"angle_x\";\"angle_y\"\r\n0;0,01;0,1\r\n0,01;0,02;0,2\r\n0,02;0,03;0,3\r\n",
        ),
        (
            "kind=single&primitive=B&delimiter=tab",
            "t\tangle_x\tangle_y\n0\t0.01\t0.1\n0.01\t0.02\t0.2\n0.02\t0.03\t0.3\n",
        ),
    ] {
        let stored = app.record_csv("nao", query, file).await;
        assert_eq!(stored["angle_x"], json!([0.01, 0.02, 0.03]), "{query}");
        assert_eq!(stored["angle_y"], json!([0.1, 0.2, 0.3]), "{query}");
    }

    for (uri, body, needle) in [
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A",
            "time,x,y\n0,1,1\n",
            "line 1: no angle X",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A",
            "t,angle_x,angle_y\n0,0,0\n0.01,NaN,1\n",
            "line 3",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A",
            "t,angle_x,angle_y\n0,1,1\n0.01,1\n",
            "line 3",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A",
            "t,angle_x,angle_y\n0,1,1\n0,1,1\n",
            "line 3",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A",
            "t,angle_x,angle_y\n0,1,1\n10,1,1\n20,1,1\n",
            "t_ms",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A",
            "t,angle_x,angle_y\n",
            "no data row",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A&sample_rate_hz=50",
            csv,
            "differs",
        ),
        (
            "/v1/robots/nao/recordings?kind=double&primitive=A",
            csv,
            "unknown variant",
        ),
        ("/v1/robots/nao/recordings?primitive=A", csv, "kind"),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A&bogus=1",
            csv,
            "unknown field",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A&delimiter=%3B",
            csv,
            "line 1: no time",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=A&delimiter=pipe",
            csv,
            "unknown variant",
        ),
        (
            "/v1/robots/nao/recordings?kind=single&primitive=bad%20name",
            csv,
            "invalid name",
        ),
    ] {
        let problem = app.post_raw(uri, Some("text/csv"), body).await.problem(422);
        assert!(
            problem["detail"].as_str().unwrap().contains(needle),
            "{body:?}: {problem}"
        );
    }
    assert_eq!(
        count(&app.get("/v1/robots/nao/recordings").await.expect(200)),
        4,
        "nothing else was written"
    );
}

/// The orientation (x, y, z, w) of a torso at yaw, pitch and roll (Z-Y-X, tf2's `setRPY`).
fn quaternion(roll: f64, pitch: f64, yaw: f64) -> [f64; 4] {
    let (sr, cr) = (roll / 2.0).sin_cos();
    let (sp, cp) = (pitch / 2.0).sin_cos();
    let (sy, cy) = (yaw / 2.0).sin_cos();
    [
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    ]
}

/// A naoqi_driver-style bag: the torso's IMU at 100 Hz, turning as it rocks, and a second IMU.
#[tokio::test]
async fn ros_bags_become_recordings_of_their_imu_orientation() {
    let app = TestApp::new().await;
    library(&app).await;
    let rocking: Vec<(f64, f64, f64)> = (0..50)
        .map(|k| {
            let t = k as f64 / 100.0;
            (
                0.2 * (7.0 * t).sin(),
                0.4 * (5.0 * t).cos() - 0.1,
                3.0 * t - 1.5,
            )
        })
        .collect();
    let torso: Vec<(u64, [f64; 4])> = rocking
        .iter()
        .enumerate()
        .map(|(k, &(r, p, y))| {
            (
                1_700_000_000_000_000_000 + k as u64 * 10_000_000,
                quaternion(r, p, y),
            )
        })
        .collect();
    let base = [(0, quaternion(0.0, 0.0, 0.0))];
    let bag = write(&[
        ImuTopic {
            topic: "/imu/torso",
            messages: &torso,
        },
        ImuTopic {
            topic: "/imu/base",
            messages: &base,
        },
    ]);
    let uri = "/v1/robots/nao/recordings?kind=single&primitive=A";
    let problem = app
        .post_raw(uri, Some("application/x-mcap"), bag.clone())
        .await
        .problem(422);
    assert_eq!(problem["type"], "urn:profeasm:problem:several-motions");
    assert_eq!(
        problem["candidates"],
        json!([
            {"index": 1, "topic": "/imu/torso", "messages": 50, "duration_s": 0.49, "message_encoding": "cdr"},
            {"index": 2, "topic": "/imu/base", "messages": 1, "duration_s": 0.0, "message_encoding": "cdr"},
        ]),
        "{problem}"
    );
    let stored = app
        .record_file(
            "nao",
            "kind=single&primitive=A&topic=/imu/torso",
            "application/x-mcap",
            bag.clone(),
        )
        .await;
    let (x, y) = (
        stored["angle_x"].as_array().unwrap(),
        stored["angle_y"].as_array().unwrap(),
    );
    assert_eq!(x.len(), rocking.len(), "{stored}");
    for (k, &(roll, pitch, _)) in rocking.iter().enumerate() {
        assert!(
            (x[k].as_f64().unwrap() - roll).abs() < 1e-9,
            "{k}: {} vs {roll}",
            x[k]
        );
        assert!(
            (y[k].as_f64().unwrap() - pitch).abs() < 1e-9,
            "{k}: {} vs {pitch}",
            y[k]
        );
    }

    for (query, content_type, body, pointer, needle) in [
        (
            "&topic=2&delimiter=%3B",
            "application/x-mcap",
            bag.clone(),
            "/delimiter",
            "separator",
        ),
        (
            "&topic=/imu/torso",
            "text/csv",
            b"t,angle_x,angle_y\n0,0,0\n".to_vec(),
            "/topic",
            "topics",
        ),
        (
            "&topic=/imu",
            "application/x-mcap",
            bag.clone(),
            "",
            "names none",
        ),
        (
            "",
            "application/x-mcap",
            b"t,angle_x,angle_y\n".to_vec(),
            "",
            "not an MCAP file",
        ),
    ] {
        let problem = app
            .post_raw(&format!("{uri}{query}"), Some(content_type), body)
            .await
            .problem(422);
        let error = problem["errors"].get(0).unwrap_or(&problem);
        assert_eq!(
            error["pointer"].as_str().unwrap_or(""),
            pointer,
            "{problem}"
        );
        assert!(
            error["detail"].as_str().unwrap().contains(needle),
            "{problem}"
        );
    }
    assert_eq!(
        count(&app.get("/v1/robots/nao/recordings").await.expect(200)),
        1
    );
}

/// What polling ALMemory from a laptop gives: pandas' index column, the host clock's jitter
/// around 100 Hz, sensors that ProFeaSM does not use, the short key names.
#[tokio::test]
async fn robot_logs_are_resampled_to_the_robots_rate() {
    let app = TestApp::new().await;
    library(&app).await;
    let mut log = String::from(",Time,AccX,AccY,AccZ,GryRef,GyrX,GyrY,AngX,AngY\n");
    let times = [0.0, 0.0093, 0.0212, 0.0301, 0.0405, 0.0499];
    for (i, t) in times.iter().enumerate() {
        // Both angles are linear in time, so resampling must give them exactly at k/100 s.
        log.push_str(&format!(
            "{i},{t},0.1,0.2,-9.8,0,0.01,0.02,{},{}\n",
            0.5 * t,
            -2.0 * t
        ));
    }
    let stored = app.record_csv("nao", "kind=single&primitive=A", log).await;
    let x = stored["angle_x"].as_array().unwrap();
    let y = stored["angle_y"].as_array().unwrap();
    assert_eq!(x.len(), 5, "0 to 0.04 s at 100 Hz: {stored}");
    for (k, (x, y)) in x.iter().zip(y).enumerate() {
        let t = k as f64 / 100.0;
        assert!((x.as_f64().unwrap() - 0.5 * t).abs() < 1e-12, "{k}: {x}");
        assert!((y.as_f64().unwrap() + 2.0 * t).abs() < 1e-12, "{k}: {y}");
    }

    // The full ALMemory keys, with the DCM clock in milliseconds, on a regular 10 ms grid.
    let keys = "DCM/Time,Device/SubDeviceList/InertialSensor/AngleX/Sensor/Value,Device/SubDeviceList/InertialSensor/AngleY/Sensor/Value\n\
                 5000,0.01,0.1\n5010,0.02,0.2\n5020,0.03,0.3\n";
    let stored = app
        .record_csv("nao", "kind=start_single&primitive=A", keys)
        .await;
    assert_eq!(stored["angle_x"], json!([0.01, 0.02, 0.03]));
    assert_eq!(stored["angle_y"], json!([0.1, 0.2, 0.3]));
}

#[tokio::test]
async fn bad_uploads_write_nothing() {
    let app = TestApp::new().await;
    library(&app).await;
    let cases = [
        (
            json!({"kind": "single", "primitive": "A", "angle_x": [], "angle_y": []}),
            "at least one sample",
        ),
        (
            json!({"kind": "single", "primitive": "A", "angle_x": [0.1, 0.2], "angle_y": [0.1]}),
            "samples but angle_x has",
        ),
        (
            json!({"kind": "single", "primitive": "A", "sample_rate_hz": 50, "angle_x": [0.1], "angle_y": [0.1]}),
            "differs",
        ),
        (
            json!({"kind": "single", "primitive": "Z", "angle_x": [0.1], "angle_y": [0.1]}),
            "no primitive named Z",
        ),
        (
            json!({"kind": "interpolation", "from": "A", "to": "A", "angle_x": [0.1], "angle_y": [0.1]}),
            "two different primitives",
        ),
        (
            json!({"kind": "interpolation", "from": "A", "angle_x": [0.1], "angle_y": [0.1]}),
            "needs from and to",
        ),
        (
            json!({"kind": "single", "from": "A", "to": "B", "angle_x": [0.1], "angle_y": [0.1]}),
            "names a primitive",
        ),
        (
            json!({"kind": "interpolation", "primitive": "A", "from": "A", "to": "B", "angle_x": [0.1], "angle_y": [0.1]}),
            "not primitive",
        ),
        (
            json!({"kind": "double", "primitive": "A", "angle_x": [0.1], "angle_y": [0.1]}),
            "unknown variant",
        ),
        (
            json!({"kind": "single", "primitive": "A", "angle_x": ["a"], "angle_y": [0.1]}),
            "invalid type",
        ),
        (
            json!({"kind": "single", "primitive": "A", "angle_x": [0.1], "angle_y": [0.1], "seed": 3}),
            "unknown field",
        ),
    ];
    for (body, needle) in cases {
        let problem = app
            .post("/v1/robots/nao/recordings", body.clone())
            .await
            .problem(422);
        assert!(
            problem["detail"].as_str().unwrap().contains(needle),
            "{body}: {problem}"
        );
    }
    for raw in [
        r#"{"kind": "single", "primitive": "A", "angle_x": [NaN], "angle_y": [0.1]}"#,
        r#"{"kind": "single", "primitive": "A", "angle_x": [Infinity], "angle_y": [0.1]}"#,
        r#"{"kind": "single", "primitive": "A", "angle_x": [1e400], "angle_y": [0.1]}"#,
        r#"{"kind": "single", "primitive": "A", "angle_x": [0.1], "angle_y": [0.1]"#,
    ] {
        let response = app
            .post_raw("/v1/robots/nao/recordings", Some("application/json"), raw)
            .await;
        assert!(
            response.status.is_client_error(),
            "{raw}: {}",
            response.status
        );
        response.problem(response.status.as_u16());
    }
    app.post_raw("/v1/robots/nao/recordings", Some("text/plain"), "0.1,0.2")
        .await
        .problem(415);
    app.post_raw("/v1/robots/nao/recordings", None, "0.1,0.2")
        .await
        .problem(415);
    app.post(
        "/v1/robots/ghost/recordings",
        json!({"kind": "single", "primitive": "A", "angle_x": [0.1], "angle_y": [0.1]}),
    )
    .await
    .problem(404);
    assert_eq!(
        count(&app.get("/v1/robots/nao/recordings").await.expect(200)),
        0
    );
}

#[tokio::test]
async fn lists_filter_and_records_can_be_deleted() {
    let app = TestApp::new().await;
    library(&app).await;
    let a = app
        .record(
            "nao",
            json!({"kind": "single", "primitive": "A"}),
            &[0.0],
            &[0.0],
        )
        .await;
    app.record(
        "nao",
        json!({"kind": "start_single", "primitive": "A"}),
        &[0.0],
        &[0.0],
    )
    .await;
    app.record(
        "nao",
        json!({"kind": "single", "primitive": "B"}),
        &[0.0],
        &[0.0],
    )
    .await;
    app.record(
        "nao",
        json!({"kind": "interpolation", "from": "A", "to": "B"}),
        &[0.0],
        &[0.0],
    )
    .await;
    app.record(
        "nao",
        json!({"kind": "interpolation", "from": "B", "to": "A"}),
        &[0.0],
        &[0.0],
    )
    .await;
    for (query, expected) in [
        ("", 5),
        ("?kind=single", 2),
        ("?primitive=A", 2),
        ("?kind=single&primitive=A", 1),
        ("?kind=interpolation", 2),
        ("?from=A", 1),
        ("?to=A", 1),
        ("?from=B&to=A", 1),
        ("?primitive=Z", 0),
    ] {
        let page = app
            .get(&format!("/v1/robots/nao/recordings{query}"))
            .await
            .expect(200);
        assert_eq!(count(&page), expected, "{query}");
        assert!(
            page["items"]
                .as_array()
                .unwrap()
                .iter()
                .all(|r| r.get("angle_x").is_none()),
            "lists carry no samples"
        );
    }
    let page = app
        .get("/v1/robots/nao/recordings?limit=2")
        .await
        .expect(200);
    assert_eq!(count(&page), 2);
    assert!(page["next_cursor"].is_string());
    app.get("/v1/robots/nao/recordings?kind=double")
        .await
        .problem(400);
    app.get("/v1/robots/nao/recordings/abc").await.problem(400);
    app.get("/v1/robots/nao/recordings/999").await.problem(404);
    app.delete(&format!("/v1/robots/nao/recordings/{}", a["id"]))
        .await
        .expect(204);
    app.get(&format!("/v1/robots/nao/recordings/{}", a["id"]))
        .await
        .problem(404);
    app.delete(&format!("/v1/robots/nao/recordings/{}", a["id"]))
        .await
        .problem(404);
    // Numbering continues from the highest iteration a key has; ids are never reused.
    let record_b = || {
        app.record(
            "nao",
            json!({"kind": "single", "primitive": "B"}),
            &[0.0],
            &[0.0],
        )
    };
    let b1 = record_b().await;
    let b2 = record_b().await;
    assert_eq!(
        (b1["iteration"].clone(), b2["iteration"].clone()),
        (json!(2), json!(3))
    );
    app.delete(&format!("/v1/robots/nao/recordings/{}", b2["id"]))
        .await
        .expect(204);
    let b3 = record_b().await;
    assert_eq!(b3["iteration"], 3);
    assert!(
        b3["id"].as_i64() > b2["id"].as_i64(),
        "a deleted id is not handed out again"
    );
    app.delete(&format!("/v1/robots/nao/recordings/{}", b1["id"]))
        .await
        .expect(204);
    let b4 = record_b().await;
    assert_eq!(
        b4["iteration"], 4,
        "a gap below the highest is not refilled"
    );
}

#[tokio::test]
async fn coverage_lists_counts_and_what_is_missing() {
    let app = TestApp::new().await;
    library(&app).await;
    app.create_primitive("nao", "C", &[]).await;
    for _ in 0..2 {
        app.record(
            "nao",
            json!({"kind": "single", "primitive": "A"}),
            &[0.0],
            &[0.0],
        )
        .await;
    }
    app.record(
        "nao",
        json!({"kind": "interpolation", "from": "A", "to": "C"}),
        &[0.0],
        &[0.0],
    )
    .await;
    let coverage = app.get("/v1/robots/nao/coverage").await.expect(200);
    assert_eq!(
        coverage["primitives"][0],
        json!({"name": "A", "single": 2, "start_single": 0, "single_falling": 0, "start_single_falling": 0})
    );
    assert_eq!(coverage["falls_alone"], json!([]));
    assert_eq!(
        coverage["interpolations"].as_array().unwrap().len(),
        6,
        "ordered pairs of distinct primitives"
    );
    assert!(
        coverage["interpolations"]
            .as_array()
            .unwrap()
            .contains(&json!({"from": "A", "to": "C", "interpolation": 1}))
    );
    let missing = coverage["missing"].as_array().unwrap();
    assert_eq!(missing.len(), 3 + 3 - 1 + 6 - 1);
    assert!(missing.contains(&json!({"kind": "start_single", "primitive": "A"})));
    assert!(missing.contains(&json!({"kind": "interpolation", "from": "C", "to": "A"})));
    assert!(!missing.contains(&json!({"kind": "single", "primitive": "A"})));
    assert_eq!(coverage["complete"], false);
    app.get("/v1/robots/ghost/coverage").await.problem(404);
}

/// Finite doubles over the whole range: random bit patterns (so subnormals and extreme
/// exponents come up), with the edge cases named.
fn awkward_doubles(n: usize) -> Vec<f64> {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut values = vec![
        5e-324,
        f64::from_bits(0x000F_FFFF_FFFF_FFFF), // the largest subnormal
        -0.0,
        f64::MAX,
        0.1 + 0.2,
        1.000_000_000_000_000_2,
    ];
    while values.len() < n {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let value = f64::from_bits(state);
        if value.is_finite() {
            values.push(value);
        }
    }
    values
}

fn bits(values: &Value) -> Vec<u64> {
    values
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap().to_bits())
        .collect()
}

#[tokio::test]
async fn samples_are_stored_bit_for_bit_as_the_decimals_sent() {
    let app = TestApp::new().await;
    library(&app).await;
    let values = awkward_doubles(400);
    let expected: Vec<u64> = values.iter().map(|v| v.to_bits()).collect();
    // The same doubles as shortest round-trip decimals and as 17 significant digits.
    for (form, text) in [
        (
            "shortest",
            values.iter().map(|v| format!("{v:?}")).collect::<Vec<_>>(),
        ),
        (
            "17 digits",
            values.iter().map(|v| format!("{v:.16e}")).collect(),
        ),
    ] {
        let list = text.join(",");
        let body = format!(
            r#"{{"kind": "single", "primitive": "A", "angle_x": [{list}], "angle_y": [{list}]}}"#
        );
        let created = app
            .post_raw("/v1/robots/nao/recordings", Some("application/json"), body)
            .await
            .expect(201);
        let stored = app
            .get(&format!("/v1/robots/nao/recordings/{}", created["id"]))
            .await
            .expect(200);
        assert_eq!(bits(&stored["angle_x"]), expected, "JSON, {form}");
        assert_eq!(bits(&stored["angle_y"]), expected, "JSON, {form}");

        let rows: String = text
            .iter()
            .enumerate()
            .map(|(k, v)| format!("{}.{:02},{v},{v}\n", k / 100, k % 100))
            .collect();
        let stored = app
            .record_csv(
                "nao",
                "kind=single&primitive=A",
                format!("t,angle_x,angle_y\n{rows}"),
            )
            .await;
        assert_eq!(bits(&stored["angle_x"]), expected, "CSV, {form}");
        assert_eq!(bits(&stored["angle_y"]), expected, "CSV, {form}");
    }
}

#[tokio::test]
async fn iterations_per_key_are_capped_for_uploads_and_simulations() {
    let app = TestApp::with_config(profeasm::http::ServiceConfig {
        app: profeasm::app::Config {
            max_iterations_per_key: 2,
            ..profeasm::app::Config::default()
        },
        ..profeasm::http::ServiceConfig::default()
    })
    .await;
    library(&app).await;
    let key = json!({"kind": "single", "primitive": "A"});
    for _ in 0..2 {
        app.record("nao", key.clone(), &[0.0, 0.1], &[0.0, 0.1])
            .await;
    }
    let mut third = key.clone();
    third["angle_x"] = json!([0.0]);
    third["angle_y"] = json!([0.0]);
    let problem = app
        .post("/v1/robots/nao/recordings", third)
        .await
        .problem(422);
    let detail = problem["detail"].as_str().unwrap();
    assert!(
        detail.contains("single A") && detail.contains("--max-iterations-per-key"),
        "{detail}"
    );
    // Other keys still take uploads.
    app.record(
        "nao",
        json!({"kind": "single", "primitive": "B"}),
        &[0.0],
        &[0.0],
    )
    .await;
    let fill = app
        .post(
            "/v1/robots/nao/simulations",
            json!({"fill": "missing", "iterations": 3}),
        )
        .await
        .problem(422);
    assert_eq!(fill["errors"][0]["pointer"], "/iterations", "{fill}");
    app.post(
        "/v1/robots/nao/primitives",
        json!({"name": "K", "keyframes": [{"duration_s": 1.0, "joints": {"HeadYaw": 0.1}}]}),
    )
    .await
    .expect(201);
    let job = json!({"kind": "single", "primitive": "K", "iterations": 2});
    app.post("/v1/robots/nao/simulations", job.clone())
        .await
        .expect(202);
    // Two queued already: one more would pass the cap.
    let mut one_more = job;
    one_more["iterations"] = json!(1);
    let problem = app
        .post("/v1/robots/nao/simulations", one_more)
        .await
        .problem(422);
    assert!(
        problem["detail"].as_str().unwrap().contains("single K"),
        "{problem}"
    );
}

#[tokio::test]
async fn a_primitive_that_falls_on_its_own_is_stored_with_a_warning_and_shown_in_coverage() {
    let app = TestApp::new().await;
    library(&app).await;
    let standing = app
        .record(
            "nao",
            json!({"kind": "single", "primitive": "A"}),
            &[0.0, 1.5, 0.0],
            &[0.1, 0.5, 1.0],
        )
        .await;
    assert_eq!(
        standing["warnings"],
        json!([]),
        "1 rad is not beyond the threshold, and angle X is not watched"
    );
    let falling = app
        .record(
            "nao",
            json!({"kind": "start_single", "primitive": "A"}),
            &[0.0, 0.0, 0.0, 0.0],
            &[0.1, 0.6, -1.25, -1.5],
        )
        .await;
    let warnings = falling["warnings"].as_array().unwrap();
    assert_eq!(warnings.len(), 1, "{falling}");
    let warning = warnings[0].as_str().unwrap();
    for part in [
        "start_single recording of A falls on its own",
        "-1.250 rad at 0.02 s",
        "1 rad",
    ] {
        assert!(warning.contains(part), "{part} in {warning}");
    }
    // An interpolation may fall: the paper does not take those to stand.
    let interpolation = app
        .record(
            "nao",
            json!({"kind": "interpolation", "from": "A", "to": "B"}),
            &[0.0, 0.0],
            &[0.0, 2.0],
        )
        .await;
    assert_eq!(interpolation["warnings"], json!([]));
    // Lists do not carry the upload's warnings.
    let listed = app.get("/v1/robots/nao/recordings").await.expect(200);
    assert!(listed["items"][0].get("warnings").is_none(), "{listed}");

    let coverage = app.get("/v1/robots/nao/coverage").await.expect(200);
    assert_eq!(
        coverage["primitives"][0],
        json!({"name": "A", "single": 1, "start_single": 1, "single_falling": 0, "start_single_falling": 1})
    );
    assert_eq!(
        coverage["falls_alone"],
        json!([{"id": falling["id"], "kind": "start_single", "primitive": "A", "warning": warning}])
    );
}
