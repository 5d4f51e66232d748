-- Robots, their motion primitives, and the body-angle recordings ProFeaSM predicts from.
-- Samples are stored as little-endian f64 blobs: exact, compact, and cheap to decode.
-- AUTOINCREMENT keeps ids, which clients hold and cursors carry, from being reused after deletes.

CREATE TABLE robots (
    id             INTEGER PRIMARY KEY AUTOINCREMENT,
    name           TEXT    NOT NULL UNIQUE,
    model          TEXT    NOT NULL CHECK (model IN ('nao-h25', 'nao-h21', 'other')),
    sample_rate_hz REAL    NOT NULL CHECK (sample_rate_hz > 0),
    created_at     TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;

CREATE TABLE primitives (
    id         INTEGER PRIMARY KEY AUTOINCREMENT,
    robot_id   INTEGER NOT NULL REFERENCES robots (id) ON DELETE CASCADE,
    name       TEXT    NOT NULL,
    labels     TEXT    NOT NULL,  -- JSON array of strings
    keyframes  TEXT,              -- JSON array of keyframes; NULL for recording-only primitives
    created_at TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    UNIQUE (robot_id, name)
) STRICT;

CREATE TABLE recordings (
    id             INTEGER PRIMARY KEY AUTOINCREMENT,
    robot_id       INTEGER NOT NULL REFERENCES robots (id) ON DELETE CASCADE,
    kind           TEXT    NOT NULL CHECK (kind IN ('single', 'start_single', 'interpolation')),
    primitive_id   INTEGER REFERENCES primitives (id) ON DELETE CASCADE,
    from_id        INTEGER REFERENCES primitives (id) ON DELETE CASCADE,
    to_id          INTEGER REFERENCES primitives (id) ON DELETE CASCADE,
    iteration      INTEGER NOT NULL CHECK (iteration >= 1),
    sample_rate_hz REAL    NOT NULL CHECK (sample_rate_hz > 0),
    samples        INTEGER NOT NULL CHECK (samples >= 1),
    angle_x        BLOB    NOT NULL,
    angle_y        BLOB    NOT NULL,
    source         TEXT    NOT NULL CHECK (source IN ('uploaded', 'simulated')),
    created_at     TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    CHECK ((kind = 'interpolation') = (from_id IS NOT NULL AND to_id IS NOT NULL AND primitive_id IS NULL)),
    CHECK ((kind <> 'interpolation') = (primitive_id IS NOT NULL AND from_id IS NULL AND to_id IS NULL)),
    CHECK (from_id IS NULL OR from_id <> to_id),
    CHECK (length(angle_x) = 8 * samples AND length(angle_y) = 8 * samples)
) STRICT;

-- One iteration number per recording key.
CREATE UNIQUE INDEX recordings_key_iteration ON recordings (
    robot_id, kind, coalesce(primitive_id, 0), coalesce(from_id, 0), coalesce(to_id, 0), iteration
);
-- The foreign keys' cascades look these up.
CREATE INDEX recordings_primitive ON recordings (primitive_id);
CREATE INDEX recordings_from ON recordings (from_id);
CREATE INDEX recordings_to ON recordings (to_id);
CREATE INDEX primitives_robot ON primitives (robot_id);
