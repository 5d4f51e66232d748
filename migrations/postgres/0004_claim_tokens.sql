-- Per-claim fencing and storage waits, as migrations/sqlite/0009 adds them: each claim of a
-- job or experiment takes the next lease_token of its row, which every write of the claim
-- names with its owner; storage_wait (JSON) says why a running job's store is being retried.
ALTER TABLE jobs ADD COLUMN lease_token BIGINT NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN storage_wait TEXT;
ALTER TABLE experiments ADD COLUMN lease_token BIGINT NOT NULL DEFAULT 0;
