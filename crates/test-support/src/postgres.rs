//! Scratch PostgreSQL databases on a server the caller may create databases on (a superuser's
//! URL, as `PROFEASM_TEST_POSTGRES` gives it): for the API tests and the scaling benchmark.

use sqlx::Connection;
use sqlx::postgres::PgConnection;

/// Creates the database `name` on the server and returns its URL.
pub async fn create_database(server: &str, name: &str) -> String {
    let mut admin = PgConnection::connect(server)
        .await
        .expect("the PostgreSQL server answers");
    sqlx::raw_sql(sqlx::AssertSqlSafe(format!("CREATE DATABASE {name}")))
        .execute(&mut admin)
        .await
        .expect("a scratch database is created");
    let mut url = url::Url::parse(server).expect("a server URL");
    url.set_path(name);
    url.to_string()
}

/// Drops the database at `url` (through the server's `postgres` database), closing whatever
/// connections it still has. Blocking: it runs from `Drop`, outside any runtime.
pub fn drop_database(url: &str) {
    let url = url::Url::parse(url).expect("a database URL");
    let name = url.path().trim_start_matches('/').to_string();
    let mut server = url.clone();
    server.set_path("postgres");
    on_own_thread(async move {
        if let Ok(mut admin) = PgConnection::connect(server.as_str()).await {
            let drop = format!("DROP DATABASE IF EXISTS {name} WITH (FORCE)");
            let _ = sqlx::raw_sql(sqlx::AssertSqlSafe(drop))
                .execute(&mut admin)
                .await;
        }
    });
}

/// Runs async work to its end on a thread and runtime of its own, for callers that are not
/// async or must not block their runtime.
pub fn on_own_thread<T: Send + 'static>(work: impl Future<Output = T> + Send + 'static) -> T {
    std::thread::spawn(move || {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .expect("a runtime")
            .block_on(work)
    })
    .join()
    .expect("the work ends")
}
