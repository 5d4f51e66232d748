//! The web page through the router: what each page shows of the stored data (experiments
//! included), the figures it links, refusals shown as pages, and the login that trades the
//! token for a session cookie.
//! (A real browser loads it in the client stage, tests/clients/browser.py.)

use crate::helpers::{TestApp, TestResponse};
use axum::body::Body;
use axum::http::{Method, Request, header};
use profeasm::http::ServiceConfig;
use serde_json::{Value, json};
use std::collections::BTreeMap;

const ROBOT: &str = "page-nao";

fn ramp(samples: usize, lean: f64) -> Vec<f64> {
    (0..samples)
        .map(|i| lean * i as f64 / samples as f64)
        .collect()
}

/// Each coverage cell of a page by its recording's name: (state, text).
fn coverage_cells(html: &str) -> BTreeMap<String, (String, String)> {
    html.split("<td class=\"")
        .skip(1)
        .filter_map(|cell| {
            let (state, rest) = cell.split_once("\" data-key=\"")?;
            let (key, rest) = rest.split_once('"')?;
            let text = rest.split_once('>')?.1.split_once("</td>")?.0;
            Some((key.to_string(), (state.to_string(), text.to_string())))
        })
        .collect()
}

/// The `src` of the image with this id.
fn image_source(html: &str, id: &str) -> String {
    let tag = html
        .split("<img ")
        .find(|tag| tag.contains(&format!("id=\"{id}\"")))
        .unwrap_or_else(|| panic!("no image {id}"));
    let src = tag.split_once("src=\"").expect("a src").1;
    src.split_once('"').unwrap().0.replace("&amp;", "&")
}

fn is_page(response: &TestResponse) -> bool {
    response.content_type().as_deref() == Some("text/html")
        && response.text().starts_with("<!DOCTYPE html>")
}

/// Two primitives with keyframes; every recording but single_B and interpolation_{B,A}.
async fn robot_with_gaps(app: &TestApp) {
    app.create_robot(ROBOT).await;
    for (name, label, joint) in [
        ("A", "calm", "LShoulderPitch"),
        ("B", "<b>bold</b>", "HeadYaw"),
    ] {
        let body = json!({"name": name, "labels": [label],
            "keyframes": [{"duration_s": 0.3, "joints": {joint: 0.3}}]});
        app.post(&format!("/v1/robots/{ROBOT}/primitives"), body)
            .await
            .expect(201);
    }
    let keys = [
        json!({"kind": "single", "primitive": "A"}),
        json!({"kind": "single", "primitive": "A"}),
        json!({"kind": "start_single", "primitive": "A"}),
        json!({"kind": "start_single", "primitive": "B"}),
        json!({"kind": "interpolation", "from": "A", "to": "B"}),
    ];
    for key in keys {
        let y = ramp(50, 0.05);
        app.record(ROBOT, key, &vec![0.0; y.len()], &y).await;
    }
}

#[tokio::test]
async fn a_robots_page_shows_its_coverage_jobs_trials_and_figures() {
    let app = TestApp::new().await;
    robot_with_gaps(&app).await;
    let job = app
        .post(
            &format!("/v1/robots/{ROBOT}/simulations"),
            json!({"kind": "single", "primitive": "B", "iterations": 1}),
        )
        .await
        .expect(202)["jobs"][0]["id"]
        .clone();
    app.post(
        &format!("/v1/robots/{ROBOT}/trials"),
        json!({"sequence": ["A", "B"], "fell": true}),
    )
    .await
    .expect(201);
    let evaluation = app
        .post(
            &format!("/v1/robots/{ROBOT}/evaluations"),
            json!({"inertial_multipliers": [0, 90], "source": "uploaded"}),
        )
        .await
        .expect(201)["id"]
        .clone();

    let page = app.get(&format!("/robots/{ROBOT}")).await;
    assert!(is_page(&page));
    let html = page.text();
    let cells = coverage_cells(&html);
    let cell = |key: &str| {
        let (state, text) = &cells[key];
        (state.as_str(), text.as_str())
    };
    assert_eq!(cells.len(), 2 * 3, "|P|(|P|+1) cells");
    assert_eq!(cell("single_A"), ("recorded", "2"));
    assert_eq!(cell("startSingle_A"), ("recorded", "1"));
    assert_eq!(cell("startSingle_B"), ("recorded", "1"));
    assert_eq!(cell("interpolation_{A,B}"), ("recorded", "1"));
    assert_eq!(cell("single_B"), ("queued", "queued"));
    assert_eq!(cell("interpolation_{B,A}"), ("missing", "missing"));
    assert!(html.contains("4 of the 6 recordings exist, 1 more are queued, 1 are missing"));
    assert!(html.contains(&format!("id=\"job-{job}\" data-status=\"queued\"")));
    assert!(html.contains(&format!(
        "data-job-stream=\"/v1/robots/{ROBOT}/jobs/events\""
    )));
    assert!(html.contains("1 trials, 1 fell"));
    // Labels are text, never markup.
    assert!(html.contains("&lt;b&gt;bold&lt;/b&gt;") && !html.contains("<b>bold"));

    let fig3 = image_source(&html, "fig3");
    assert_eq!(
        fig3,
        format!("/v1/robots/{ROBOT}/evaluations/{evaluation}/plot.svg")
    );
    let svg = expect_svg(&app.get(&fig3).await);
    assert!(svg.contains("precision"));

    // The prediction page of a covered sequence, and its Fig. 2.
    let page = app
        .get(&format!(
            "/robots/{ROBOT}/sequence?sequence=A,B&inertial_multiplier=90"
        ))
        .await;
    assert_eq!(page.status, 200);
    let html = page.text();
    let predicted = app
        .post(
            &format!("/v1/robots/{ROBOT}/predictions"),
            json!({"sequences": [["A", "B"]], "params": {"inertial_multiplier": 90}}),
        )
        .await
        .expect(200);
    let verdict = if predicted["results"][0]["falls"] == true {
        "Predicted to fall"
    } else {
        "Predicted to stand"
    };
    assert!(
        html.contains(verdict),
        "the page says what the API predicts"
    );
    let fig2 = image_source(&html, "fig2");
    assert_eq!(
        fig2,
        format!("/v1/robots/{ROBOT}/predictions/plot.svg?sequence=A%2CB&inertial_multiplier=90")
    );
    expect_svg(&app.get(&fig2).await);

    // What the prediction refuses is said on the page, with the API's status.
    let page = app
        .get(&format!("/robots/{ROBOT}/sequence?sequence=B,A"))
        .await;
    assert_eq!(page.status, 422);
    let html = page.text();
    assert!(html.contains("<li>single_B</li>") && html.contains("<li>interpolation_{B,A}</li>"));
    let page = app
        .get(&format!("/robots/{ROBOT}/sequence?sequence=A,Nope"))
        .await;
    assert_eq!(page.status, 422);
    assert!(page.text().contains("no primitive named Nope"));
    let page = app
        .get(&format!(
            "/robots/{ROBOT}/sequence?sequence=A,B&inertial_multiplier=lots"
        ))
        .await;
    assert_eq!(page.status, 400);
    assert!(page.text().contains("&quot;lots&quot; is not a number"));

    // An experiment shows where it is.
    let experiment = app
        .post(
            &format!("/v1/robots/{ROBOT}/experiments"),
            json!({"iterations": 1, "runs": 1}),
        )
        .await
        .expect(202)["id"]
        .clone();
    app.delete(&format!("/v1/robots/{ROBOT}/experiments/{experiment}"))
        .await
        .expect(200);
    let html = app.get(&format!("/robots/{ROBOT}")).await.text();
    assert!(html.contains(&format!(
        "id=\"experiment-{experiment}\" data-status=\"cancelled\""
    )));

    // The search page lists what stands, each linked to its prediction.
    let page = app
        .get(&format!(
            "/robots/{ROBOT}/search?labels=calm&order=any&k=&inertial_multiplier="
        ))
        .await;
    assert_eq!(page.status, 200);
    assert!(
        page.text()
            .contains(&format!("href=\"/robots/{ROBOT}/sequence?sequence=A\""))
    );
}

/// The robot of [`robot_at_risk`].
const RISKY: &str = "risky-nao";

/// A primitive that stays calm (A), one whose start leans past the threshold (B0) and one
/// that does not (B1), labels "calm" and "lean", and every recording their task needs.
async fn robot_at_risk(app: &TestApp) {
    app.create_robot(RISKY).await;
    for (name, label) in [("A", "calm"), ("B0", "lean"), ("B1", "lean")] {
        app.create_primitive(RISKY, name, &[label]).await;
    }
    let lean = |name: &str| if name == "B0" { 1.5 } else { 0.05 };
    for name in ["A", "B0", "B1"] {
        for kind in ["single", "start_single"] {
            let y = ramp(50, lean(name));
            app.record(RISKY, json!({"kind": kind, "primitive": name}), &y, &y)
                .await;
        }
    }
    for (from, to) in [("A", "B0"), ("A", "B1"), ("B0", "A"), ("B1", "A")] {
        let y = ramp(30, 0.02);
        app.record(
            RISKY,
            json!({"kind": "interpolation", "from": from, "to": to}),
            &y,
            &y,
        )
        .await;
    }
}

/// The value of attribute `name` on the first tag that starts with `tag`.
fn attribute(html: &str, tag: &str, name: &str) -> String {
    let start = html
        .find(tag)
        .unwrap_or_else(|| panic!("no {tag} in {html}"));
    let element = html[start..].split_once('>').unwrap().0;
    let value = element
        .split_once(&format!(" {name}=\""))
        .unwrap_or_else(|| panic!("no {name} in {element}"))
        .1;
    value.split_once('"').unwrap().0.to_string()
}

/// The tag of a prediction's probability of falling.
const RISK: &str = "<p class=\"risk\"";

/// The probability of falling a prediction page gives, to the last digit.
fn page_p_fall(html: &str) -> f64 {
    attribute(html, RISK, "data-p-fall").parse().unwrap()
}

/// A probability as the page shows it: two decimals, never rounded to certainty.
fn shown(p: f64) -> String {
    if p > 0.0 && p < 0.005 {
        "&lt; 0.01".into()
    } else if (0.995..1.0).contains(&p) {
        "&gt; 0.99".into()
    } else {
        format!("{p:.2}")
    }
}

/// The repairs the page lists: each row's sequence and probability of falling.
fn listed_repairs(html: &str) -> Vec<(String, f64)> {
    html.split("<tr data-sequence=\"")
        .skip(1)
        .map(|row| {
            let (sequence, rest) = row.split_once('"').unwrap();
            let p = rest.split_once("data-p-fall=\"").unwrap().1;
            (
                sequence.to_string(),
                p.split_once('"').unwrap().0.parse().unwrap(),
            )
        })
        .collect()
}

/// What `POST …/predictions` says of one sequence of the risky robot's.
async fn predict(app: &TestApp, sequence: &[&str]) -> Value {
    let answer = app
        .post(
            &format!("/v1/robots/{RISKY}/predictions"),
            json!({"sequences": [sequence]}),
        )
        .await
        .expect(200);
    answer["results"][0].clone()
}

/// The prediction page of one sequence of the risky robot's.
async fn prediction_page(app: &TestApp, sequence: &[&str]) -> String {
    let page = app
        .get(&format!(
            "/robots/{RISKY}/sequence?sequence={}",
            sequence.join(",")
        ))
        .await;
    assert_eq!(page.status, 200);
    page.text()
}

#[tokio::test]
async fn a_prediction_page_shows_the_risk_where_it_falls_and_the_repairs() {
    let app = TestApp::new().await;
    robot_at_risk(&app).await;
    let falling = predict(&app, &["A", "B0"]).await;
    assert_eq!(falling["falls"], true, "{falling}");
    let html = prediction_page(&app, &["A", "B0"]).await;
    // The probability, calibration and doubt as the API gives them, the number shown.
    let p_fall = page_p_fall(&html);
    assert_eq!(p_fall, falling["p_fall"].as_f64().unwrap());
    assert!(html.contains(&format!("<strong>{}</strong>", shown(p_fall))));
    for field in ["calibrated", "unsure"] {
        assert_eq!(
            attribute(&html, RISK, &format!("data-{field}")),
            falling[field].to_string()
        );
    }
    assert!(attribute(&html, RISK, "style").starts_with("background: hsl("));
    // Where it first falls and when the lanes do.
    let segment = &falling["first_unsafe_segment"];
    assert_eq!(
        attribute(&html, "<p class=\"unsafe-segment\"", "data-index"),
        segment["index"].to_string()
    );
    assert!(html.contains(&format!(
        "First unsafe segment: <strong>{}</strong>",
        segment["name"].as_str().unwrap()
    )));
    let [first, last] = [0, 1].map(|i| {
        format!(
            "{:.2} s",
            falling["fall_time_interval_s"][i].as_f64().unwrap()
        )
    });
    let when = if first == last {
        format!("at {first}.")
    } else {
        format!("between {first} and {last}.")
    };
    assert!(
        html.contains(&format!("pass the threshold {when}")),
        "{when}"
    );
    // Fig. 2 marks the same part.
    let svg = expect_svg(&app.get(&image_source(&html, "fig2")).await);
    assert!(svg.contains(&format!(
        "first unsafe: {}",
        segment["name"].as_str().unwrap()
    )));

    // Its repairs: what POST …/repairs answers, in its order, each linked to its prediction.
    assert!(html.contains("href=\"#repairs\"") && html.contains("id=\"repairs\""));
    let repaired = app
        .post(
            &format!("/v1/robots/{RISKY}/repairs"),
            json!({"sequence": ["A", "B0"], "order": "any"}),
        )
        .await
        .expect(200);
    let expected: Vec<(String, f64)> = repaired["repairs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let names: Vec<&str> = r["sequence"]
                .as_array()
                .unwrap()
                .iter()
                .map(|n| n.as_str().unwrap())
                .collect();
            (names.join(","), r["p_fall"].as_f64().unwrap())
        })
        .collect();
    assert!(!expected.is_empty(), "{repaired}");
    assert_eq!(listed_repairs(&html), expected);
    for (_, p) in &expected {
        assert!(html.contains(&format!("<strong>{}</strong>", shown(*p))));
    }
    for (sequence, _) in &expected {
        let link = format!(
            "/robots/{RISKY}/sequence?sequence={}",
            sequence.replace(',', "%2C")
        );
        assert!(html.contains(&format!("href=\"{link}\"")), "{link}");
        let linked = app.get(&link).await;
        assert_eq!(linked.status, 200);
        assert!(linked.text().contains("Predicted to stand."), "{link}");
    }

    // A standing sequence: its risk, no unsafe part, no repairs sought.
    let standing = predict(&app, &["A", "B1"]).await;
    assert_eq!(standing["falls"], false, "{standing}");
    let html = prediction_page(&app, &["A", "B1"]).await;
    assert_eq!(page_p_fall(&html), standing["p_fall"].as_f64().unwrap());
    assert!(!html.contains("class=\"unsafe-segment\"") && !html.contains("id=\"repairs\""));
    let svg = expect_svg(&app.get(&image_source(&html, "fig2")).await);
    assert!(!svg.contains("first unsafe"));

    // A falling sequence whose task its labels do not tell: the page says why, no repairs.
    app.create_primitive(RISKY, "C", &["lean", "wild"]).await;
    let y = ramp(50, 1.5);
    for key in [
        json!({"kind": "interpolation", "from": "A", "to": "C"}),
        json!({"kind": "start_single", "primitive": "C"}),
    ] {
        app.record(RISKY, key, &y, &y).await;
    }
    assert_eq!(predict(&app, &["A", "C"]).await["falls"], true);
    let html = prediction_page(&app, &["A", "C"]).await;
    assert!(html.contains("id=\"repairs\"") && !html.contains("<tr data-sequence="));
    assert!(html.contains("C carries 2 labels"), "{html}");
}

/// The body of a figure.
fn expect_svg(response: &TestResponse) -> String {
    assert_eq!(response.status, 200);
    assert_eq!(response.content_type().as_deref(), Some("image/svg+xml"));
    response.text()
}

#[tokio::test]
async fn the_robots_are_listed_and_missing_ones_are_a_404_page() {
    let app = TestApp::new().await;
    let html = app.get("/").await.text();
    assert!(html.contains("No robot is registered yet"));
    for name in ["b-robot", "a-robot"] {
        app.create_robot(name).await;
    }
    let html = app.get("/?limit=1").await.text();
    assert!(html.contains("href=\"/robots/b-robot\"") && !html.contains("a-robot"));
    let next = html
        .split_once("href=\"/?cursor=")
        .expect("a next link")
        .1
        .split_once('"')
        .unwrap()
        .0
        .replace("&amp;", "&");
    let html = app.get(&format!("/?cursor={next}")).await.text();
    assert!(html.contains("href=\"/robots/a-robot\"") && !html.contains("b-robot"));

    let page = app.get("/robots/nobody").await;
    assert_eq!(page.status, 404);
    assert!(is_page(&page) && page.text().contains("there is no robot named"));
    let page = app.get("/?cursor=zz").await;
    assert_eq!(page.status, 400);
    assert!(is_page(&page));
}

/// A request with these headers.
async fn send(
    app: &TestApp,
    method: Method,
    uri: &str,
    headers: &[(&str, &str)],
    body: &str,
) -> TestResponse {
    let mut request = Request::builder().method(method).uri(uri);
    for (name, value) in headers {
        request = request.header(*name, *value);
    }
    app.send(request.body(Body::from(body.to_string())).unwrap())
        .await
}

#[tokio::test]
async fn the_login_trades_the_token_for_a_cookie_that_only_reads() {
    let token = "page-token;=,\" x";
    let app = TestApp::with_config(ServiceConfig {
        token: Some(token.into()),
        ..ServiceConfig::default()
    })
    .await;
    let bearer = format!("Bearer {token}");
    send(
        &app,
        Method::POST,
        "/v1/robots",
        &[
            ("authorization", &bearer),
            ("content-type", "application/json"),
        ],
        &json!({"name": ROBOT, "model": "nao-h25", "sample_rate_hz": 100}).to_string(),
    )
    .await
    .expect(201);

    // Without the token, pages send the browser to the login form, which brings it back.
    let page = send(
        &app,
        Method::GET,
        &format!("/robots/{ROBOT}?evaluation=3"),
        &[],
        "",
    )
    .await;
    assert_eq!(page.status, 303);
    assert_eq!(
        page.headers[header::LOCATION],
        "/login?next=%2Frobots%2Fpage-nao%3Fevaluation%3D3"
    );
    let form = send(
        &app,
        Method::GET,
        "/login?next=%2Frobots%2Fpage-nao",
        &[],
        "",
    )
    .await;
    assert!(
        form.text()
            .contains("name=\"next\" value=\"/robots/page-nao\"")
    );
    // A program with the bearer token reads pages too.
    assert_eq!(
        send(&app, Method::GET, "/", &[("authorization", &bearer)], "")
            .await
            .status,
        200
    );

    let form_body = |token: &str, next: &str| {
        url::form_urlencoded::Serializer::new(String::new())
            .append_pair("token", token)
            .append_pair("next", next)
            .finish()
    };
    send(&app, Method::POST, "/login", &[], "token=x")
        .await
        .problem(415);
    let urlencoded = [("content-type", "application/x-www-form-urlencoded")];
    let wrong = send(
        &app,
        Method::POST,
        "/login",
        &urlencoded,
        &form_body("guess", "/"),
    )
    .await;
    assert_eq!(wrong.status, 401);
    assert!(!wrong.headers.contains_key(header::SET_COOKIE));
    assert!(wrong.text().contains("That is not this service's token."));

    // Only a path of this site is followed after logging in.
    let login = send(
        &app,
        Method::POST,
        "/login",
        &urlencoded,
        &form_body(token, "//elsewhere.example/"),
    )
    .await;
    assert_eq!(login.status, 303);
    assert_eq!(login.headers[header::LOCATION], "/");
    let set_cookie = login.headers[header::SET_COOKIE].to_str().unwrap();
    assert!(
        set_cookie.ends_with("; Path=/; HttpOnly; SameSite=Strict"),
        "{set_cookie}"
    );
    assert!(
        !set_cookie.contains("page-token"),
        "the cookie holds a digest, not the token"
    );
    let cookie = set_cookie.split(';').next().unwrap().to_string();
    let with_cookie = [("cookie", cookie.as_str())];
    let login = send(
        &app,
        Method::POST,
        "/login",
        &urlencoded,
        &form_body(token, "/robots/page-nao"),
    )
    .await;
    assert_eq!(login.headers[header::LOCATION], "/robots/page-nao");

    // The cookie reads pages and the API, and changes nothing.
    assert_eq!(
        send(
            &app,
            Method::GET,
            &format!("/robots/{ROBOT}"),
            &with_cookie,
            ""
        )
        .await
        .status,
        200
    );
    send(
        &app,
        Method::GET,
        &format!("/v1/robots/{ROBOT}/coverage"),
        &with_cookie,
        "",
    )
    .await
    .expect(200);
    let json_cookie = [
        ("cookie", cookie.as_str()),
        ("content-type", "application/json"),
    ];
    send(
        &app,
        Method::POST,
        "/v1/robots",
        &json_cookie,
        &json!({"name": "other", "model": "nao-h25", "sample_rate_hz": 100}).to_string(),
    )
    .await
    .problem(401);
    send(
        &app,
        Method::DELETE,
        &format!("/v1/robots/{ROBOT}"),
        &with_cookie,
        "",
    )
    .await
    .problem(401);
    let forged = [("cookie", "profeasm_session=00")];
    assert_eq!(send(&app, Method::GET, "/", &forged, "").await.status, 303);
    send(&app, Method::GET, "/v1/robots", &forged, "")
        .await
        .problem(401);

    let logout = send(&app, Method::POST, "/logout", &with_cookie, "").await;
    assert_eq!(logout.status, 303);
    assert_eq!(logout.headers[header::LOCATION], "/login");
    assert!(
        logout.headers[header::SET_COOKIE]
            .to_str()
            .unwrap()
            .contains("Max-Age=0")
    );
}
