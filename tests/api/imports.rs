//! Primitives imported from the files NAO users have (Webots `.motion`, Choregraphe exports)
//! and exported back as Webots files.

use crate::helpers::TestApp;
use axum::http::Method;
use serde_json::{Value, json};

const WEBOTS: &str = "text/x-webots-motion";

fn fixture(name: &str) -> String {
    let path = format!(
        "{}/tests/fixtures/webots/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

async fn robots(app: &TestApp) {
    app.create_robot("h25").await;
    app.create_robot_of("h21", "nao-h21").await;
}

async fn import(app: &TestApp, robot: &str, query: &str, media_type: &str, body: &str) -> Value {
    app.post_raw(
        &format!("/v1/robots/{robot}/primitives?{query}"),
        Some(media_type),
        body.to_owned(),
    )
    .await
    .expect(201)
}

fn keyframe_count(primitive: &Value) -> usize {
    primitive["keyframes"].as_array().expect("keyframes").len()
}

#[tokio::test]
async fn hand_wave_imports_and_round_trips_through_export() {
    let app = TestApp::new().await;
    robots(&app).await;
    let created = app
        .post_raw(
            "/v1/robots/h25/primitives?name=HandWave&labels=greet,friendly",
            Some(WEBOTS),
            fixture("HandWave.motion"),
        )
        .await;
    let wave = created.expect(201);
    assert_eq!(
        created.headers["location"],
        "/v1/robots/h25/primitives/HandWave"
    );
    assert_eq!(wave["labels"], json!(["greet", "friendly"]));
    assert_eq!(
        wave["import"],
        json!({"format": "webots_motion", "poses": 37, "clamps": [], "dropped_joints": []})
    );
    let keyframes = wave["keyframes"].as_array().unwrap();
    assert_eq!(keyframes.len(), 37);
    assert_eq!(
        keyframes[0],
        json!({"duration_s": 0.0, "joints": {"LShoulderPitch": 1.5, "RShoulderPitch": -1.5, "RShoulderRoll": 0.0}})
    );
    // `*` leaves the joint out: it keeps its angle.
    assert_eq!(
        keyframes[1],
        json!({"duration_s": 0.04, "joints": {"RShoulderPitch": -1.5, "RShoulderRoll": 0.1}})
    );
    // 00:01:360 → 00:02:000 and 00:02:000 → 00:05:000.
    assert!((keyframes[35]["duration_s"].as_f64().unwrap() - 0.64).abs() < 1e-12);
    assert!((keyframes[36]["duration_s"].as_f64().unwrap() - 3.0).abs() < 1e-12);

    let stored = app
        .get("/v1/robots/h25/primitives/HandWave")
        .await
        .expect(200);
    assert!(
        stored.get("import").is_none(),
        "the report is only in the answer"
    );
    assert_eq!(stored["keyframes"], wave["keyframes"]);

    let exported = app.get("/v1/robots/h25/primitives/HandWave.motion").await;
    exported.expect(200);
    assert_eq!(exported.headers["content-type"].to_str().unwrap(), WEBOTS);
    assert_eq!(
        exported.headers["content-disposition"],
        "attachment; filename=\"HandWave.motion\""
    );
    let text = exported.text();
    assert!(text.starts_with("#WEBOTS_MOTION,V1.0,"), "{text}");
    assert!(text.lines().any(|l| l.starts_with("00:05:000,")), "{text}");
    let again = import(&app, "h25", "name=HandWave2", WEBOTS, &text).await;
    assert_eq!(again["keyframes"], wave["keyframes"]);
}

#[tokio::test]
async fn every_fixture_round_trips_on_both_models() {
    let app = TestApp::new().await;
    robots(&app).await;
    for (file, poses) in [
        ("HandWave.motion", 37),
        ("TaiChi.motion", 25),
        ("TurnRight40.motion", 72),
        ("SideStepLeftLoop.motion", 49),
        ("Stand.motion", 1),
        ("Shoot.motion", 121),
    ] {
        for robot in ["h25", "h21"] {
            let name = file.trim_end_matches(".motion");
            let first = import(&app, robot, &format!("name={name}"), WEBOTS, &fixture(file)).await;
            assert_eq!(keyframe_count(&first), poses, "{robot} {file}");
            let text = app
                .get(&format!("/v1/robots/{robot}/primitives/{name}.motion"))
                .await
                .text();
            let second = import(&app, robot, &format!("name={name}-again"), WEBOTS, &text).await;
            assert_eq!(second["keyframes"], first["keyframes"], "{robot} {file}");
            assert_eq!(
                second["import"]["clamps"],
                json!([]),
                "{robot} {file}: already fitted"
            );
        }
    }
    let stand = app.get("/v1/robots/h25/primitives/Stand").await.expect(200);
    assert_eq!(
        stand["keyframes"][0]["duration_s"], 1.0,
        "the first pose's time"
    );
}

#[tokio::test]
async fn real_files_are_fitted_to_the_model_and_every_change_is_listed() {
    let app = TestApp::new().await;
    robots(&app).await;
    // Shoot swings RHipRoll past the V4 limit of 0.379435 rad.
    let shoot = import(&app, "h25", "name=Shoot", WEBOTS, &fixture("Shoot.motion")).await;
    let clamps = shoot["import"]["clamps"].as_array().unwrap();
    assert_eq!(clamps.len(), 63);
    assert_eq!(
        clamps[0],
        json!({"pose": 36, "pose_name": "Pose37", "joint": "RHipRoll", "from": 0.394, "to": 0.379435, "reason": "joint_limit"})
    );
    assert_eq!(shoot["keyframes"][36]["joints"]["RHipRoll"], 0.379435);

    // TaiChi: hands as eight phalanges each, elbows at 0 (past the limit), and an
    // RHipYawPitch that disagrees with LHipYawPitch in 18 poses.
    let taichi = import(
        &app,
        "h25",
        "name=TaiChi",
        WEBOTS,
        &fixture("TaiChi.motion"),
    )
    .await;
    let first = &taichi["keyframes"][0];
    assert_eq!(first["duration_s"], 3.0);
    assert!(first["joints"].get("LHand").is_some() && first["joints"].get("LPhalanx1").is_none());
    let reasons = |report: &Value, reason: &str| {
        report["import"]["clamps"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|c| c["reason"] == reason)
            .count()
    };
    assert_eq!(reasons(&taichi, "joint_limit"), 7);
    assert_eq!(reasons(&taichi, "hip_yaw_pitch_coupling"), 18);
    for keyframe in taichi["keyframes"].as_array().unwrap() {
        assert_eq!(
            keyframe["joints"]["LHipYawPitch"],
            keyframe["joints"]["RHipYawPitch"]
        );
    }

    // The H21 has no hands and no wrist yaw.
    let h21 = import(
        &app,
        "h21",
        "name=TaiChi",
        WEBOTS,
        &fixture("TaiChi.motion"),
    )
    .await;
    let mut dropped: Vec<&str> = h21["import"]["dropped_joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j.as_str().unwrap())
        .collect();
    dropped.sort();
    assert_eq!(dropped, ["LHand", "LWristYaw", "RHand", "RWristYaw"]);
    assert!(h21["keyframes"][0]["joints"].get("LHand").is_none());
}

#[tokio::test]
async fn bad_imports_are_refused_with_what_and_where() {
    let app = TestApp::new().await;
    robots(&app).await;
    let uri = "/v1/robots/h25/primitives?name=Bad";
    let refused = |body: &'static str| {
        let app = &app;
        async move { app.post_raw(uri, Some(WEBOTS), body).await.problem(422) }
    };
    let problem = refused("#WEBOTS_MOTION,V1.0,HeadYaw,Tail,Wing\n00:00:000,P,0,1,2\n").await;
    let details: Vec<&str> = problem["errors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["detail"].as_str().unwrap())
        .collect();
    assert_eq!(details.len(), 2, "{problem}");
    assert!(
        details[0].contains("\"Tail\"") && details[1].contains("\"Wing\""),
        "{details:?}"
    );
    for (body, needle) in [
        ("#WEBOTS_MOTION,V2.0,HeadYaw\n00:00:000,P,0\n", "line 1"),
        (
            "#WEBOTS_MOTION,V1.0,HeadYaw\n00:00:100,P,0\n00:00:050,Q,0\n",
            "line 3",
        ),
        (
            "#WEBOTS_MOTION,V1.0,HeadYaw,HeadPitch\n00:00:000,P,0\n",
            "line 2",
        ),
        ("#WEBOTS_MOTION,V1.0,HeadYaw\n00:00:000,P,zero\n", "line 2"),
        ("", ""),
    ] {
        let problem = refused(body).await;
        let detail = problem["errors"][0]["detail"].as_str().unwrap();
        assert!(detail.contains(needle), "{body:?}: {detail}");
        assert_eq!(problem["errors"][0]["pointer"], "");
    }
    let file = fixture("Stand.motion");
    for query in ["", "name=a.b", "name=X&speed=2"] {
        app.post_raw(
            &format!("/v1/robots/h25/primitives?{query}"),
            Some(WEBOTS),
            file.clone(),
        )
        .await
        .problem(422);
    }
    app.post_raw(uri, Some(WEBOTS), vec![0xff, 0xfe, 0x00])
        .await
        .problem(422);
    let problem = app
        .post_raw(uri, Some("text/x-unknown-motion"), file.clone())
        .await
        .problem(415);
    assert!(
        problem["detail"].as_str().unwrap().contains(WEBOTS),
        "{problem}"
    );
    import(&app, "h25", "name=Stand", WEBOTS, &file).await;
    app.post_raw(
        "/v1/robots/h25/primitives?name=Stand",
        Some(WEBOTS),
        file.clone(),
    )
    .await
    .problem(409);
    app.post_raw("/v1/robots/ghost/primitives?name=Stand", Some(WEBOTS), file)
        .await
        .problem(404);
    assert_eq!(
        app.get("/v1/robots/h25/primitives").await.expect(200)["items"]
            .as_array()
            .unwrap()
            .len(),
        1,
        "only the good import was stored"
    );
}

#[tokio::test]
async fn exports_need_keyframes_and_round_json_durations_to_milliseconds() {
    let app = TestApp::new().await;
    robots(&app).await;
    app.create_primitive("h25", "Recorded", &[]).await;
    app.get("/v1/robots/h25/primitives/Recorded.motion")
        .await
        .problem(409);
    // The export shares the primitive's route but serves only GET (and HEAD).
    for method in [Method::DELETE, Method::POST, Method::OPTIONS] {
        let refused = app
            .call(
                method.clone(),
                "/v1/robots/h25/primitives/Recorded.motion",
                None,
            )
            .await;
        refused.problem(405);
        assert_eq!(refused.headers["allow"], "GET,HEAD", "{method}");
    }
    app.get("/v1/robots/h25/primitives/Recorded")
        .await
        .expect(200);
    app.get("/v1/robots/h25/primitives/Ghost.motion")
        .await
        .problem(404);
    let body = json!({"name": "Nod", "keyframes": [
        {"duration_s": 0.3333, "joints": {"HeadPitch": 0.3, "LHand": 0.6}},
        {"duration_s": 0.0002, "joints": {"HeadPitch": -0.2}},
    ]});
    app.post("/v1/robots/h25/primitives", body)
        .await
        .expect(201);
    let text = app.get("/v1/robots/h25/primitives/Nod.motion").await.text();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    assert!(
        lines[0].contains("LPhalanx8") && !lines[0].contains("LHand"),
        "{text}"
    );
    assert!(lines[1].starts_with("00:00:333,"), "{text}");
    assert!(
        lines[2].starts_with("00:00:334,"),
        "1 ms after the pose before: {text}"
    );
    let back = import(&app, "h25", "name=Nod2", WEBOTS, &text).await;
    assert_eq!(
        back["keyframes"][0]["joints"],
        json!({"HeadPitch": 0.3, "LHand": 0.6})
    );
}

#[tokio::test]
async fn choregraphe_exports_import_without_running_them() {
    let app = TestApp::new().await;
    robots(&app).await;
    // Ragged per-joint times: the keyframes are at the union, each joint within its span.
    let simplified = r#"# Choregraphe simplified export in Python.
from naoqi import ALProxy
names = list()
times = list()
keys = list()

names.append("HeadYaw")
times.append([0.4, 1.2])
keys.append([0.3, -0.3])

names.append("LShoulderPitch")
times.append([0.8, 1.2, 2.0])
keys.append([1.0, 0.5, 2.5])

try:
  motion = ALProxy("ALMotion", "127.0.0.1", 9559)
  motion.angleInterpolation(names, keys, times, True)
except BaseException, err:
  print err
"#;
    let nod = import(
        &app,
        "h25",
        "name=Nod&labels=agree",
        "text/x-choregraphe-python",
        simplified,
    )
    .await;
    assert_eq!(nod["import"]["format"], "choregraphe_python");
    let keyframes = nod["keyframes"].as_array().unwrap();
    let times: Vec<f64> = keyframes
        .iter()
        .scan(0.0, |t, k| {
            *t += k["duration_s"].as_f64().unwrap();
            Some(*t)
        })
        .collect();
    assert_eq!(times.len(), 4);
    for (t, expected) in times.iter().zip([0.4, 0.8, 1.2, 2.0]) {
        assert!((t - expected).abs() < 1e-9, "{times:?}");
    }
    assert_eq!(keyframes[0]["joints"], json!({"HeadYaw": 0.3}));
    // HeadYaw halfway between its keys at 0.8 s; LShoulderPitch starts there.
    assert!((keyframes[1]["joints"]["HeadYaw"].as_f64().unwrap()).abs() < 1e-9);
    assert_eq!(keyframes[1]["joints"]["LShoulderPitch"], 1.0);
    // 2.5 rad is past LShoulderPitch's 2.08567: clamped and listed.
    assert_eq!(keyframes[3]["joints"], json!({"LShoulderPitch": 2.08567}));
    assert_eq!(nod["import"]["clamps"][0]["pose"], 3);

    let bezier = r#"# Choregraphe bezier export in Python.
names = list()
times = list()
keys = list()
names.append("HeadPitch")
times.append([ 1.00000, 2.00000])
keys.append([[0.10000, [3, -0.33333, 0.00000], [3, 0.33333, 0.00000]],
             [-0.30000, [3, -0.33333, 0.00000], [3, 0.00000, 0.00000]]])
motion.angleInterpolationBezier(names, times, keys)
"#;
    let bow = import(&app, "h25", "name=Bow", "text/x-choregraphe-python", bezier).await;
    assert_eq!(
        bow["keyframes"],
        json!([
            {"duration_s": 1.0, "joints": {"HeadPitch": 0.1}},
            {"duration_s": 1.0, "joints": {"HeadPitch": -0.3}},
        ])
    );
    let problem = app
        .post_raw(
            "/v1/robots/h25/primitives?name=Broken",
            Some("text/x-choregraphe-python"),
            "names.append(\"HeadYaw\")\ntimes.append([1.0, 0.5])\nkeys.append([0.1, 0.2])\n",
        )
        .await
        .problem(422);
    assert!(
        problem["errors"][0]["detail"]
            .as_str()
            .unwrap()
            .contains("line 2"),
        "{problem}"
    );
}

#[tokio::test]
async fn choregraphe_timelines_import_in_radians() {
    let app = TestApp::new().await;
    robots(&app).await;
    let xar = r#"<?xml version="1.0" encoding="UTF-8" ?>
<ChoregrapheProject xmlns="http://www.aldebaran-robotics.com/schema/choregraphe/project.xsd" xar_version="3">
  <Box name="root" id="-1">
    <Timeline enable="1" fps="25" start_frame="0" end_frame="-1" size="50">
      <ActuatorList model="Nao">
        <ActuatorCurve name="value" actuator="HeadYaw" mute="0" unit="0">
          <Key frame="10" value="30" />
          <Key frame="35" value="-30" />
        </ActuatorCurve>
        <ActuatorCurve name="value" actuator="LHand" mute="0" unit="1">
          <Key frame="10" value="0.8" />
        </ActuatorCurve>
        <ActuatorCurve name="value" actuator="HeadPitch" mute="1" unit="0">
          <Key frame="20" value="10" />
        </ActuatorCurve>
      </ActuatorList>
    </Timeline>
  </Box>
</ChoregrapheProject>
"#;
    let look = import(
        &app,
        "h25",
        "name=Look",
        "application/x-choregraphe-xar",
        xar,
    )
    .await;
    assert_eq!(look["import"]["format"], "choregraphe_xar");
    let keyframes = look["keyframes"].as_array().unwrap();
    assert_eq!(keyframes.len(), 2, "{look}");
    assert!((keyframes[0]["duration_s"].as_f64().unwrap() - 0.4).abs() < 1e-12);
    assert!((keyframes[1]["duration_s"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    let yaw = keyframes[0]["joints"]["HeadYaw"].as_f64().unwrap();
    assert!((yaw - 30f64.to_radians()).abs() < 1e-12, "{yaw}");
    assert_eq!(keyframes[0]["joints"]["LHand"], 0.8);
    assert!(
        keyframes[1]["joints"].get("HeadPitch").is_none(),
        "muted curves are skipped"
    );
    app.post_raw(
        "/v1/robots/h25/primitives?name=Broken",
        Some("application/x-choregraphe-xar"),
        "<ChoregrapheProject><Box>",
    )
    .await
    .problem(422);
}

#[tokio::test]
async fn a_file_with_several_motions_imports_the_one_chosen_and_lists_them_otherwise() {
    let app = TestApp::new().await;
    robots(&app).await;
    let timeline = |joint: &str| {
        format!(
            r#"<Timeline fps="25"><ActuatorList><ActuatorCurve actuator="{joint}" unit="0"><Key frame="5" value="10" /><Key frame="30" value="-10" /></ActuatorCurve></ActuatorList></Timeline>"#
        )
    };
    let xar = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<ChoregrapheProject xar_version=\"3\">\n<Box name=\"root\">\n\
         <Box name=\"Nod\">{}</Box>\n<Box name=\"Look\">{}</Box>\n</Box>\n</ChoregrapheProject>\n",
        timeline("HeadPitch"),
        timeline("HeadYaw")
    );
    let python = "def happy():\n    names = list()\n    times = list()\n    keys = list()\n    names.append(\"HeadPitch\")\n    times.append([0.5, 1.0])\n    keys.append([0.1, 0.2])\n\n\
                  def surprised():\n    names = list()\n    times = list()\n    keys = list()\n    names.append(\"HeadYaw\")\n    times.append([0.4, 2.0])\n    keys.append([0.3, -0.3])\n";
    let files = [
        (
            "application/x-choregraphe-xar",
            xar.as_str(),
            "timeline",
            "Look",
        ),
        ("text/x-choregraphe-python", python, "part", "surprised"),
    ];
    for (i, (media_type, file, parameter, choice)) in files.into_iter().enumerate() {
        let uri = format!("/v1/robots/h25/primitives?name=Unchosen{i}");
        let problem = app
            .post_raw(&uri, Some(media_type), file.to_owned())
            .await
            .problem(422);
        assert_eq!(problem["type"], "urn:profeasm:problem:several-motions");
        let candidates = problem["candidates"].as_array().unwrap();
        assert_eq!(candidates.len(), 2, "{problem}");
        assert_eq!(candidates[1]["joints"], json!(["HeadYaw"]));
        assert!(
            problem["detail"].as_str().unwrap().contains(parameter),
            "{problem}"
        );
        // By name, and by index.
        for (k, selector) in [choice, "2"].into_iter().enumerate() {
            let chosen = import(
                &app,
                "h25",
                &format!("name=Chosen{i}{k}&{parameter}={selector}"),
                media_type,
                file,
            )
            .await;
            let joints = &chosen["keyframes"][0]["joints"];
            assert!(joints.get("HeadYaw").is_some() && joints.get("HeadPitch").is_none());
        }
    }
    // The xar candidates say where each timeline is.
    let problem = app
        .post_raw(
            "/v1/robots/h25/primitives?name=Again",
            Some("application/x-choregraphe-xar"),
            xar.clone(),
        )
        .await
        .problem(422);
    assert_eq!(
        problem["candidates"][0],
        json!({"index": 1, "box_path": "root/Nod", "fps": 25.0, "first_frame": 5, "last_frame": 30, "joints": ["HeadPitch"], "line": 4})
    );
    // A selector the format has nothing to choose with.
    let problem = app
        .post_raw(
            "/v1/robots/h25/primitives?name=Stand&timeline=1",
            Some(WEBOTS),
            fixture("HandWave.motion"),
        )
        .await
        .problem(422);
    assert_eq!(problem["errors"][0]["pointer"], "/timeline");
}
