-- Experiments: the charades protocol run on a robot's own library in the background
-- (POST /v1/robots/{robot}/experiments). The row holds the resolved options, where the run
-- is (stage, done of total), and its report once it succeeded. A running experiment is
-- leased to the process orchestrating it (owner, lease_expires_at in unix ms, renewed by a
-- heartbeat); one whose lease expired is marked failed, since its orchestration died with
-- its process. experiment_jobs links the simulation jobs it queued, so cancelling or
-- failing it cancels them, and so its evaluation counts only its own trials.

CREATE TABLE experiments (
    id               INTEGER PRIMARY KEY AUTOINCREMENT,
    robot_id         INTEGER NOT NULL REFERENCES robots (id) ON DELETE CASCADE,
    options          TEXT    NOT NULL,  -- JSON, the options as resolved
    status           TEXT    NOT NULL DEFAULT 'queued'
        CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
    stage            TEXT,
    done             INTEGER NOT NULL DEFAULT 0 CHECK (done >= 0),
    total            INTEGER NOT NULL DEFAULT 0 CHECK (total >= 0),
    report           TEXT,              -- JSON, as the API returns it
    error            TEXT,
    owner            TEXT,
    lease_expires_at INTEGER,
    created_at       TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    started_at       TEXT,
    finished_at      TEXT
) STRICT;
CREATE INDEX experiments_robot ON experiments (robot_id, id);
-- At most one unfinished experiment per robot.
CREATE UNIQUE INDEX experiments_one_unfinished ON experiments (robot_id)
    WHERE status IN ('queued', 'running');

CREATE TABLE experiment_jobs (
    experiment_id INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
    job_id        INTEGER NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    PRIMARY KEY (experiment_id, job_id)
) STRICT;
CREATE INDEX experiment_jobs_job ON experiment_jobs (job_id);
