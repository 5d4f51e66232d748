//! Idempotent retries: the first answer to a request that carried an idempotency key is kept
//! for [`super::Config::idempotency_retention`] and replayed for a retry with the same key and
//! the same request. Keys are global (not scoped per client or token). The HTTP layer hashes
//! the request and shapes the answers; this module claims, completes and releases keys.

use super::App;
use super::error::Result;
use crate::storage::{self, idempotency as rows};
use std::time::{SystemTime, UNIX_EPOCH};

/// An answer as stored for a replay.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredAnswer {
    /// The status code.
    pub status: u16,
    /// Its `Content-Type`, if it had one.
    pub content_type: Option<String>,
    /// Its `Location`, if it had one.
    pub location: Option<String>,
    /// Its body.
    pub body: Vec<u8>,
}

/// What claiming a key found.
#[derive(Debug, Clone, PartialEq)]
pub enum Claim {
    /// The key was new: the request runs, then [`complete`] or [`release`].
    Claimed,
    /// The same request completed with this answer already.
    Replay(StoredAnswer),
    /// The key was used for a different request.
    Reused,
    /// A request with the key is still being handled.
    Pending,
}

fn now_ms() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| i64::try_from(d.as_millis()).unwrap_or(i64::MAX))
}

/// A pending key older than this was claimed by a process that stopped (a crash) before it
/// answered: no request runs this long (the request timeout is a minute by default), so a
/// retry takes the key over instead of being refused until the retention ends.
pub const PENDING_ABANDONED_AFTER: std::time::Duration = std::time::Duration::from_secs(600);

/// Claims `key` for the request whose hash is `request_hash`, in one write transaction;
/// expired keys, and pending keys abandoned by a stopped process, are purged first, so they
/// never count.
pub async fn claim(app: &App, key: &str, request_hash: &[u8]) -> Result<Claim> {
    let now = now_ms();
    let retention = i64::try_from(app.idempotency_retention.as_millis()).unwrap_or(i64::MAX);
    let mut tx = storage::begin_write(&app.db).await?;
    rows::purge_before(&mut tx, now.saturating_sub(retention)).await?;
    let abandoned = i64::try_from(PENDING_ABANDONED_AFTER.as_millis()).unwrap_or(i64::MAX);
    rows::purge_pending_before(&mut tx, now.saturating_sub(abandoned)).await?;
    let claim = match rows::find(&mut tx, key).await? {
        Some(row) if row.request_hash != request_hash => Claim::Reused,
        Some(row) => match row.status {
            None => Claim::Pending,
            Some(status) => Claim::Replay(StoredAnswer {
                status: u16::try_from(status).unwrap_or(500),
                content_type: row.content_type,
                location: row.location,
                body: row.body.unwrap_or_default(),
            }),
        },
        None => {
            rows::insert_pending(&mut tx, key, request_hash, now).await?;
            Claim::Claimed
        }
    };
    tx.commit().await?;
    Ok(claim)
}

/// Stores the answer of a claimed key.
pub async fn complete(app: &App, key: &str, answer: &StoredAnswer) -> Result<()> {
    let mut conn = app.db.acquire().await?;
    rows::complete(
        &mut conn,
        key,
        i64::from(answer.status),
        answer.content_type.as_deref(),
        answer.location.as_deref(),
        &answer.body,
    )
    .await?;
    Ok(())
}

/// Forgets a claimed key whose request failed or was abandoned, so a retry runs it again.
pub async fn release(app: &App, key: &str) -> Result<()> {
    let mut conn = app.db.acquire().await?;
    rows::delete_pending(&mut conn, key).await?;
    Ok(())
}
