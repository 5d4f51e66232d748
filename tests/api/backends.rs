//! The two backends answer alike: the same uploads give bit-identical samples back and
//! bit-identical predictions on SQLite and on PostgreSQL (both store samples as the same
//! little-endian f64 bytes), and either refuses another program's database.

use crate::helpers::{Lcg, TestApp, TestDb, postgres_server};
use profeasm::http::ServiceConfig;
use profeasm::storage::{Location, OpenError};
use serde_json::{Value, json};
use sqlx::Connection;
use sqlx::postgres::PgConnection;

/// Registers the same three-primitive library on `app`, every key with two iterations of
/// seeded noise, and returns the samples uploaded in order.
async fn library(app: &TestApp) -> Vec<Vec<f64>> {
    app.create_robot("nao").await;
    let names = ["A", "B", "C"];
    for name in names {
        app.create_primitive("nao", name, &[]).await;
    }
    let mut keys = Vec::new();
    for p in names {
        keys.push(json!({"kind": "single", "primitive": p}));
        keys.push(json!({"kind": "start_single", "primitive": p}));
        for q in names.iter().filter(|&&q| q != p) {
            keys.push(json!({"kind": "interpolation", "from": p, "to": q}));
        }
    }
    let mut rng = Lcg(42);
    let mut uploaded = Vec::new();
    for key in keys {
        for _ in 0..2 {
            let samples: Vec<f64> = (0..150).map(|_| rng.next_f64() * 0.4 - 0.2).collect();
            app.record("nao", key.clone(), &samples, &samples).await;
            uploaded.push(samples);
        }
    }
    uploaded
}

fn bits(samples: &Value) -> Vec<u64> {
    samples
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_f64().unwrap().to_bits())
        .collect()
}

#[tokio::test]
async fn sqlite_and_postgres_store_and_predict_bit_identically() {
    let Some(server) = postgres_server("the cross-backend test") else {
        return;
    };
    let (sqlite, postgres) = (
        TestDb::sqlite("same-sqlite"),
        TestDb::postgres(&server, "same-postgres").await,
    );
    let mut answers = Vec::new();
    for db in [&sqlite, &postgres] {
        let app = TestApp::open(&db.location, ServiceConfig::default()).await;
        let uploaded = library(&app).await;
        let recordings = app
            .get("/v1/robots/nao/recordings?limit=100")
            .await
            .expect(200);
        let ids: Vec<i64> = recordings["items"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r["id"].as_i64().unwrap())
            .collect();
        assert_eq!(ids.len(), uploaded.len());
        for (id, samples) in ids.iter().zip(&uploaded) {
            let stored = app
                .get(&format!("/v1/robots/nao/recordings/{id}"))
                .await
                .expect(200);
            let want: Vec<u64> = samples.iter().map(|s| s.to_bits()).collect();
            assert_eq!(
                bits(&stored["angle_x"]),
                want,
                "{:?}: recording {id}",
                db.location
            );
            assert_eq!(
                bits(&stored["angle_y"]),
                want,
                "{:?}: recording {id}",
                db.location
            );
        }
        // Every sequence of three with no primitive following itself.
        let names = ["A", "B", "C"];
        let mut sequences = Vec::new();
        for a in names {
            for b in names.into_iter().filter(|&b| b != a) {
                for c in names.into_iter().filter(|&c| c != b) {
                    sequences.push(json!([a, b, c]));
                }
            }
        }
        let predicted = app
            .post(
                "/v1/robots/nao/predictions",
                json!({"sequences": sequences}),
            )
            .await;
        predicted.expect(200);
        answers.push(predicted.body);
    }
    assert!(!answers[0].is_empty());
    assert_eq!(
        String::from_utf8_lossy(&answers[0]),
        String::from_utf8_lossy(&answers[1]),
        "the same uploads predict byte for byte the same on both backends"
    );
}

#[tokio::test]
async fn a_postgres_database_of_another_program_is_refused_not_migrated() {
    let Some(server) = postgres_server("the foreign PostgreSQL database test") else {
        return;
    };
    let db = TestDb::postgres(&server, "foreign-postgres").await;
    let Location::Postgres(url) = &db.location else {
        unreachable!("a PostgreSQL database")
    };
    let mut conn = PgConnection::connect(url).await.unwrap();
    sqlx::raw_sql("CREATE TABLE notes (body TEXT)")
        .execute(&mut conn)
        .await
        .unwrap();
    let refused = profeasm::storage::open(&db.location).await.map(drop);
    let Err(OpenError::Foreign { tables, .. }) = refused else {
        panic!("opened another program's database: {refused:?}");
    };
    assert_eq!(tables, "notes");
    let ours: Vec<String> = sqlx::query_scalar(
        "SELECT CAST(table_name AS TEXT) FROM information_schema.tables WHERE table_schema = 'public'",
    )
    .fetch_all(&mut conn)
    .await
    .unwrap();
    assert_eq!(ours, ["notes"], "nothing of ours was added");
}
