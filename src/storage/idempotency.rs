//! The `idempotency_keys` table: the first answer to a POST that carried an
//! `Idempotency-Key`, pending (`status` NULL) while its request is handled.

use super::Connection;

/// A stored key.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct IdempotencyRow {
    /// The SHA-256 of the request the key was first used with.
    pub request_hash: Vec<u8>,
    /// The answer's status; None while the request is being handled.
    pub status: Option<i64>,
    /// The answer's `Content-Type`.
    pub content_type: Option<String>,
    /// The answer's `Location`.
    pub location: Option<String>,
    /// The answer's body.
    pub body: Option<Vec<u8>>,
}

/// Deletes the keys created before `cutoff_ms` (unix milliseconds).
pub async fn purge_before(conn: &mut Connection, cutoff_ms: i64) -> Result<u64, sqlx::Error> {
    Ok(
        sqlx::query("DELETE FROM idempotency_keys WHERE created_at < $1")
            .bind(cutoff_ms)
            .execute(conn)
            .await?
            .rows_affected(),
    )
}

/// Forgets pending keys claimed before `cutoff_ms`: their process stopped without answering.
pub async fn purge_pending_before(
    conn: &mut Connection,
    cutoff_ms: i64,
) -> Result<u64, sqlx::Error> {
    Ok(
        sqlx::query("DELETE FROM idempotency_keys WHERE status IS NULL AND created_at < $1")
            .bind(cutoff_ms)
            .execute(conn)
            .await?
            .rows_affected(),
    )
}

/// The key's row, if it is stored.
pub async fn find(conn: &mut Connection, key: &str) -> Result<Option<IdempotencyRow>, sqlx::Error> {
    sqlx::query_as(
        "SELECT request_hash, status, content_type, location, body FROM idempotency_keys WHERE key = $1",
    )
    .bind(key)
    .fetch_optional(conn)
    .await
}

/// Stores the key as pending for the request with this hash.
pub async fn insert_pending(
    conn: &mut Connection,
    key: &str,
    request_hash: &[u8],
    created_ms: i64,
) -> Result<(), sqlx::Error> {
    sqlx::query("INSERT INTO idempotency_keys (key, request_hash, created_at) VALUES ($1, $2, $3)")
        .bind(key)
        .bind(request_hash)
        .bind(created_ms)
        .execute(conn)
        .await
        .map(drop)
}

/// Stores the answer of a pending key.
pub async fn complete(
    conn: &mut Connection,
    key: &str,
    status: i64,
    content_type: Option<&str>,
    location: Option<&str>,
    body: &[u8],
) -> Result<(), sqlx::Error> {
    sqlx::query(
        "UPDATE idempotency_keys SET status = $1, content_type = $2, location = $3, body = $4 WHERE key = $5 AND status IS NULL",
    )
    .bind(status)
    .bind(content_type)
    .bind(location)
    .bind(body)
    .bind(key)
    .execute(conn)
    .await
    .map(drop)
}

/// Forgets a pending key, so a retry runs the request again.
pub async fn delete_pending(conn: &mut Connection, key: &str) -> Result<(), sqlx::Error> {
    sqlx::query("DELETE FROM idempotency_keys WHERE key = $1 AND status IS NULL")
        .bind(key)
        .execute(conn)
        .await
        .map(drop)
}
