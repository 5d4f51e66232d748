//! HTTP around the API: compressed answers, gzip request bodies (bounded once decompressed),
//! CORS for configured origins, ETags on the contract.

use crate::helpers::TestApp;
use axum::body::Body;
use axum::http::{Request, header};
use flate2::Compression;
use flate2::read::GzDecoder;
use flate2::write::GzEncoder;
use profeasm::http::ServiceConfig;
use std::io::{Read, Write};

fn gzip(bytes: &[u8]) -> Vec<u8> {
    let mut encoder = GzEncoder::new(Vec::new(), Compression::default());
    encoder.write_all(bytes).unwrap();
    encoder.finish().unwrap()
}

fn get(uri: &str, headers: &[(&str, &str)]) -> Request<Body> {
    let mut builder = Request::get(uri);
    for (name, value) in headers {
        builder = builder.header(*name, *value);
    }
    builder.body(Body::empty()).unwrap()
}

#[tokio::test]
async fn answers_are_compressed_for_clients_that_accept_it() {
    let app = TestApp::new().await;
    let plain = app.get("/openapi.yaml").await;
    assert_eq!(plain.headers.get(header::CONTENT_ENCODING), None);
    let gzipped = app
        .send_unchecked(get("/openapi.yaml", &[("accept-encoding", "gzip")]))
        .await;
    assert_eq!(gzipped.headers[header::CONTENT_ENCODING], "gzip");
    assert!(
        gzipped.body.len() * 4 < plain.body.len(),
        "{} bytes",
        gzipped.body.len()
    );
    let mut unzipped = Vec::new();
    GzDecoder::new(&gzipped.body[..])
        .read_to_end(&mut unzipped)
        .unwrap();
    assert_eq!(unzipped, plain.body);
    let brotli = app
        .send_unchecked(get(
            "/openapi.yaml",
            &[("accept-encoding", "br;q=1, gzip;q=0.5")],
        ))
        .await;
    assert_eq!(brotli.headers[header::CONTENT_ENCODING], "br");
}

#[tokio::test]
async fn gzip_bodies_are_read_within_the_body_limit() {
    let app = TestApp::with_config(ServiceConfig {
        max_body_bytes: 64 * 1024,
        ..ServiceConfig::default()
    })
    .await;
    app.create_robot("nao").await;
    app.create_primitive("nao", "A", &[]).await;
    let post = |body: Vec<u8>, encoding: &str| {
        Request::post("/v1/robots/nao/recordings?kind=single&primitive=A")
            .header(header::CONTENT_TYPE, "text/csv")
            .header(header::CONTENT_ENCODING, encoding)
            .body(Body::from(body))
            .unwrap()
    };
    let csv = "t,angle_x,angle_y\n0,0.1,0.2\n0.01,0.3,0.4\n";
    let created = app
        .send(post(gzip(csv.as_bytes()), "gzip"))
        .await
        .expect(201);
    assert_eq!(created["samples"], 2);

    // 10 MB of zeros gzip to about 10 kB: refused once past the 64 KiB limit, not stored.
    let bomb = gzip(&vec![b'0'; 10_000_000]);
    assert!(bomb.len() < 64 * 1024);
    let problem = app.send(post(bomb, "gzip")).await.problem(413);
    assert!(
        problem["detail"]
            .as_str()
            .unwrap()
            .contains("PROFEASM_MAX_BODY_BYTES")
    );
    app.send(post(b"not gzip".to_vec(), "gzip"))
        .await
        .problem(400);
    let problem = app.send(post(csv.into(), "br")).await.problem(415);
    assert!(
        problem["detail"].as_str().unwrap().contains("gzip"),
        "{problem}"
    );
    let listed = app.get("/v1/robots/nao/recordings").await.expect(200);
    assert_eq!(listed["items"].as_array().unwrap().len(), 1);
}

#[tokio::test]
async fn the_contract_carries_an_etag_and_a_client_holding_it_gets_304() {
    let app = TestApp::new().await;
    let first = app.get("/openapi.yaml").await;
    let tag = first.headers[header::ETAG].to_str().unwrap().to_owned();
    let again = app
        .send(get("/openapi.yaml", &[("if-none-match", &tag)]))
        .await;
    assert_eq!(again.status, 304);
    assert!(again.body.is_empty());
    let stale = app
        .send(get("/openapi.yaml", &[("if-none-match", "W/\"0123\"")]))
        .await;
    assert_eq!(stale.status, 200);
    assert_eq!(stale.body, first.body);
}

#[tokio::test]
async fn browsers_on_a_configured_origin_may_call_the_api() {
    let origin = "https://planner.example";
    let app = TestApp::with_config(ServiceConfig {
        cors_origins: vec![origin.parse().unwrap()],
        token: Some("secret".into()),
        ..ServiceConfig::default()
    })
    .await;
    let preflight = |from: &str| {
        Request::options("/v1/robots")
            .header(header::ORIGIN, from)
            .header(header::ACCESS_CONTROL_REQUEST_METHOD, "POST")
            .header(
                header::ACCESS_CONTROL_REQUEST_HEADERS,
                "authorization,content-type,idempotency-key",
            )
            .body(Body::empty())
            .unwrap()
    };
    // The preflight carries no token and is answered before authentication.
    let allowed = app.send_unchecked(preflight(origin)).await;
    assert_eq!(allowed.status, 200);
    assert_eq!(allowed.headers[header::ACCESS_CONTROL_ALLOW_ORIGIN], origin);
    let headers = allowed.headers[header::ACCESS_CONTROL_ALLOW_HEADERS]
        .to_str()
        .unwrap()
        .to_owned();
    assert!(headers.contains("authorization") && headers.contains("idempotency-key"));
    let other = app.send_unchecked(preflight("https://evil.example")).await;
    assert_eq!(other.headers.get(header::ACCESS_CONTROL_ALLOW_ORIGIN), None);

    let listed = app
        .send(get(
            "/v1/robots",
            &[("origin", origin), ("authorization", "Bearer secret")],
        ))
        .await;
    assert_eq!(listed.status, 200);
    assert_eq!(listed.headers[header::ACCESS_CONTROL_ALLOW_ORIGIN], origin);
    let exposed = listed.headers[header::ACCESS_CONTROL_EXPOSE_HEADERS]
        .to_str()
        .unwrap();
    assert!(
        exposed.contains("x-request-id") && exposed.contains("location"),
        "{exposed}"
    );

    // Without --cors-origin, no origin is allowed.
    let closed = TestApp::new().await;
    let answer = closed.send(get("/v1/robots", &[("origin", origin)])).await;
    assert_eq!(
        answer.headers.get(header::ACCESS_CONTROL_ALLOW_ORIGIN),
        None
    );
}

/// The API reference in a browser: our page, and the Swagger UI files the binary carries.
#[tokio::test]
async fn the_reference_page_is_served_with_everything_it_loads() {
    let app = TestApp::with_config(ServiceConfig {
        token: Some("secret".into()),
        ..ServiceConfig::default()
    })
    .await;
    let page = app.get("/docs").await;
    assert_eq!(page.status, 200, "open without the token");
    assert_eq!(page.content_type().as_deref(), Some("text/html"));
    let html = page.text();
    // Everything it loads is on this server: the contract and the two vendored files.
    let loaded: Vec<&str> = html
        .split(['"', '\''])
        .filter(|part| part.starts_with('/') || part.contains("://"))
        .collect();
    assert_eq!(
        loaded,
        [
            "/docs/swagger-ui.css",
            "/docs/swagger-ui-bundle.js",
            "/openapi.yaml"
        ]
    );
    for (file, media_type) in [
        ("swagger-ui-bundle.js", "text/javascript"),
        ("swagger-ui.css", "text/css"),
    ] {
        let asset = app.get(&format!("/docs/{file}")).await;
        assert_eq!(asset.status, 200);
        assert_eq!(asset.content_type().as_deref(), Some(media_type));
        let vendored = std::fs::read(format!("web/vendor/swagger-ui/{file}")).unwrap();
        assert_eq!(asset.body, vendored, "{file} as vendored");
    }
    app.get("/docs/index.html").await.problem(404);
}
