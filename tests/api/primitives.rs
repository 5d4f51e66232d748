//! Primitives through the API: JSON bodies, keyframe checks against the model, listing and deleting.

use crate::helpers::TestApp;
use serde_json::json;

#[tokio::test]
async fn primitives_with_and_without_keyframes() {
    let app = TestApp::new().await;
    app.create_robot("nao").await;
    let body = json!({"name": "Sad2", "labels": ["sad"], "keyframes": [
        {"duration_s": 0.8, "joints": {"HeadPitch": 0.35, "LShoulderPitch": 1.2}},
        {"duration_s": 1.5, "joints": {"LHipYawPitch": -0.3, "RHipYawPitch": -0.3, "LHand": 1.0}}
    ]});
    let created = app.post("/v1/robots/nao/primitives", body.clone()).await;
    let primitive = created.expect(201);
    assert_eq!(
        created.headers["location"],
        "/v1/robots/nao/primitives/Sad2"
    );
    assert_eq!(primitive["keyframes"], body["keyframes"]);
    assert_eq!(primitive["labels"], json!(["sad"]));
    let bare = app
        .post("/v1/robots/nao/primitives", json!({"name": "Recorded"}))
        .await
        .expect(201);
    assert!(bare["keyframes"].is_null());
    assert_eq!(bare["labels"], json!([]));
    assert_eq!(
        app.get("/v1/robots/nao/primitives/Sad2").await.expect(200),
        primitive
    );
    let page = app
        .get("/v1/robots/nao/primitives?limit=1")
        .await
        .expect(200);
    assert_eq!(page["items"][0]["name"], "Sad2");
    let rest = app
        .get(&format!(
            "/v1/robots/nao/primitives?limit=1&cursor={}",
            page["next_cursor"].as_str().unwrap()
        ))
        .await
        .expect(200);
    assert_eq!(rest["items"][0]["name"], "Recorded");
    assert!(rest["next_cursor"].is_null());
    app.post("/v1/robots/nao/primitives", json!({"name": "Sad2"}))
        .await
        .problem(409);
}

#[tokio::test]
async fn joint_limits_are_enforced_per_model() {
    let app = TestApp::new().await;
    app.create_robot("h25").await;
    app.create_robot_of("h21", "nao-h21").await;
    app.create_robot_of("any", "other").await;
    let keyframes = |joints: serde_json::Value| json!([{"duration_s": 1.0, "joints": joints}]);

    let problem = app
        .post(
            "/v1/robots/h25/primitives",
            json!({"name": "Nod", "keyframes": keyframes(json!({"HeadPitch": 0.9}))}),
        )
        .await
        .problem(422);
    let detail = problem["detail"].as_str().unwrap();
    assert!(
        detail.contains("HeadPitch") && detail.contains("0.514872"),
        "{detail}"
    );
    assert_eq!(
        problem["errors"][0]["pointer"],
        "/keyframes/0/joints/HeadPitch"
    );

    for (robot, joints, needle) in [
        ("h25", json!({"Elbow": 0.1}), "no joint named"),
        ("h25", json!({"LHipPitch": -1.6}), "LHipPitch"),
        (
            "h25",
            json!({"LHipYawPitch": -0.2, "RHipYawPitch": 0.2}),
            "one motor",
        ),
        ("h21", json!({"LWristYaw": 0.1}), "no joint named"),
        ("h21", json!({"RHand": 0.5}), "no joint named"),
        ("any", json!({"bad joint": 0.5}), "not a valid name"),
    ] {
        let problem = app
            .post(
                &format!("/v1/robots/{robot}/primitives"),
                json!({"name": "P", "keyframes": keyframes(joints.clone())}),
            )
            .await
            .problem(422);
        assert!(
            problem["detail"].as_str().unwrap().contains(needle),
            "{robot} {joints}: {problem}"
        );
    }
    for body in [
        json!({"name": "P", "keyframes": []}),
        json!({"name": "P", "keyframes": [{"duration_s": -0.1, "joints": {}}]}),
        json!({"name": "P", "keyframes": [{"duration_s": 0, "joints": {}}, {"duration_s": 0, "joints": {}}]}),
        json!({"name": "P", "keyframes": [{"duration_s": 1, "joints": {"HeadYaw": "left"}}]}),
        json!({"name": "P", "keyframes": [{"duration_s": 1, "joints": {}, "speed": 2}]}),
        json!({"name": "P", "labels": ["sad", "sad"]}),
        json!({"name": "P", "labels": [""]}),
        json!({"name": "P/Q"}),
    ] {
        app.post("/v1/robots/h25/primitives", body)
            .await
            .problem(422);
    }
    app.post("/v1/robots/h21/primitives", json!({"name": "Ok", "keyframes": keyframes(json!({"HeadPitch": 0.5, "LElbowRoll": -1.0}))}))
        .await
        .expect(201);
    app.post(
        "/v1/robots/any/primitives",
        json!({"name": "Ok", "keyframes": keyframes(json!({"Tail": 12.0}))}),
    )
    .await
    .expect(201);
    assert_eq!(
        app.get("/v1/robots/h25/primitives").await.expect(200)["items"],
        json!([]),
        "nothing was written"
    );
    app.post("/v1/robots/ghost/primitives", json!({"name": "P"}))
        .await
        .problem(404);
}

#[tokio::test]
async fn deleting_a_primitive_deletes_its_recordings() {
    let app = TestApp::new().await;
    app.create_robot("nao").await;
    app.create_primitive("nao", "A", &[]).await;
    app.create_primitive("nao", "B", &[]).await;
    app.record(
        "nao",
        json!({"kind": "single", "primitive": "A"}),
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
    let kept = app
        .record(
            "nao",
            json!({"kind": "single", "primitive": "B"}),
            &[0.0],
            &[0.0],
        )
        .await;
    app.delete("/v1/robots/nao/primitives/A").await.expect(204);
    app.get("/v1/robots/nao/primitives/A").await.problem(404);
    app.delete("/v1/robots/nao/primitives/A").await.problem(404);
    let items = app.get("/v1/robots/nao/recordings").await.expect(200)["items"].clone();
    assert_eq!(items.as_array().unwrap().len(), 1);
    assert_eq!(items[0]["id"], kept["id"]);
}

#[tokio::test]
async fn a_robot_holds_at_most_500_primitives() {
    let app = TestApp::new().await;
    app.create_robot("nao").await;
    for i in 0..500 {
        app.create_primitive("nao", &format!("P{i}"), &[]).await;
    }
    let problem = app
        .post("/v1/robots/nao/primitives", json!({"name": "One-too-many"}))
        .await
        .problem(409);
    assert!(problem["detail"].as_str().unwrap().contains("500"));
}
