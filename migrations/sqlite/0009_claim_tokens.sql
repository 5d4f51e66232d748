-- Per-claim fencing. A process's instance id alone does not tell two claims of one job apart:
-- a runner paused past its lease, whose job a sibling runner of the same process re-queued and
-- claimed again, would still match `owner` and store its iterations twice. Each claim now
-- takes the next lease_token of its row, and every write for a claimed job or experiment
-- names both owner and token.
--
-- storage_wait holds, while a running job's store keeps failing with an error that passes
-- (disk full, connection lost, a lock timeout), the last error and the next attempt (JSON);
-- NULL otherwise.
ALTER TABLE jobs ADD COLUMN lease_token INTEGER NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN storage_wait TEXT;
ALTER TABLE experiments ADD COLUMN lease_token INTEGER NOT NULL DEFAULT 0;
