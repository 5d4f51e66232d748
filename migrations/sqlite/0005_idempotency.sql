-- Idempotent retries: the first answer to a POST that carried an `Idempotency-Key`, kept for
-- the retention (24 h by default) and replayed for a retry with the same key and the same
-- request. A row whose `status` is NULL is pending: its request is still being handled, and a
-- second request with the key is refused until it completes. `request_hash` is the SHA-256 of
-- the method, path, query, content type and body; `created_at` is unix milliseconds.

CREATE TABLE idempotency_keys (
    key TEXT PRIMARY KEY NOT NULL,
    request_hash BLOB NOT NULL,
    created_at INTEGER NOT NULL,
    status INTEGER,
    content_type TEXT,
    location TEXT,
    body BLOB
);

CREATE INDEX idempotency_keys_created_at ON idempotency_keys (created_at);
