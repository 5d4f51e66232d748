-- Job leases: several processes may serve one database file. A claimed job records which
-- process runs it (owner, a per-process instance id) and until when it holds it
-- (lease_expires_at, unix milliseconds, renewed by the owner's heartbeat). Only a job whose
-- lease has expired goes back to the queue, and an iteration is stored only while its process
-- still owns the job. Both are NULL unless the job is running; jobs a process from before
-- this migration left running have neither, and start-up re-queues them.

ALTER TABLE jobs ADD COLUMN owner TEXT;
ALTER TABLE jobs ADD COLUMN lease_expires_at INTEGER
    CHECK (lease_expires_at IS NULL OR owner IS NOT NULL);
