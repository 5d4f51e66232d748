-- Simulation: robot fields the simulator needs, the seed of simulated recordings, a job
-- queue, and trials (whole-sequence outcomes, simulated or recorded on a real robot).

ALTER TABLE robots ADD COLUMN initial_pose TEXT;  -- JSON {joint: angle}; NULL = StandInit
ALTER TABLE robots ADD COLUMN velocity_fraction REAL NOT NULL DEFAULT 0.7
    CHECK (velocity_fraction > 0 AND velocity_fraction <= 1);
ALTER TABLE robots ADD COLUMN interpolation TEXT NOT NULL DEFAULT 'linear'
    CHECK (interpolation IN ('linear', 'minimum_jerk'));

ALTER TABLE recordings ADD COLUMN seed INTEGER;

CREATE TABLE jobs (
    id          INTEGER PRIMARY KEY AUTOINCREMENT,
    robot_id    INTEGER NOT NULL REFERENCES robots (id) ON DELETE CASCADE,
    kind        TEXT    NOT NULL CHECK (kind IN ('single', 'start_single', 'interpolation', 'sequence')),
    -- primitive names: [P] for single/start_single, [from, to], or the whole sequence
    primitives  TEXT    NOT NULL,
    iterations  INTEGER NOT NULL CHECK (iterations >= 1),
    completed   INTEGER NOT NULL DEFAULT 0 CHECK (completed >= 0 AND completed <= iterations),
    seed        INTEGER NOT NULL,
    status      TEXT    NOT NULL DEFAULT 'queued'
        CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
    error       TEXT,
    created_at  TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    started_at  TEXT,
    finished_at TEXT
) STRICT;
CREATE INDEX jobs_queue ON jobs (status, id);
CREATE INDEX jobs_robot ON jobs (robot_id, id);

CREATE TABLE trials (
    id             INTEGER PRIMARY KEY AUTOINCREMENT,
    robot_id       INTEGER NOT NULL REFERENCES robots (id) ON DELETE CASCADE,
    sequence       TEXT    NOT NULL,  -- JSON array of primitive names
    fell           INTEGER NOT NULL CHECK (fell IN (0, 1)),
    fall_time_s    REAL,
    source         TEXT    NOT NULL CHECK (source IN ('uploaded', 'simulated')),
    seed           INTEGER,
    job_id         INTEGER REFERENCES jobs (id) ON DELETE SET NULL,
    sample_rate_hz REAL,
    samples        INTEGER,
    angle_x        BLOB,
    angle_y        BLOB,
    created_at     TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    CHECK (fell = 1 OR fall_time_s IS NULL),
    CHECK ((angle_x IS NULL) = (angle_y IS NULL) AND (angle_x IS NULL) = (samples IS NULL)),
    CHECK (angle_x IS NULL OR (length(angle_x) = 8 * samples AND length(angle_y) = 8 * samples))
) STRICT;
CREATE INDEX trials_robot ON trials (robot_id, id);
CREATE INDEX trials_job ON trials (job_id);
