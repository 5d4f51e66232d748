-- Evaluations: ProFeaSM's predictions against a robot's trials, kept as the report they made.

CREATE TABLE evaluations (
    id         INTEGER PRIMARY KEY AUTOINCREMENT,
    robot_id   INTEGER NOT NULL REFERENCES robots (id) ON DELETE CASCADE,
    report     TEXT    NOT NULL,  -- JSON, as the API returns it
    created_at TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;
CREATE INDEX evaluations_robot ON evaluations (robot_id, id);
