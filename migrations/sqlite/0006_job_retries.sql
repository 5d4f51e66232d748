-- A job whose iteration could not be stored (a full disk, say) is retried later instead of
-- failing at once: how many store attempts failed, and not before when (unix ms) it is
-- claimed again.
ALTER TABLE jobs ADD COLUMN attempts INTEGER NOT NULL DEFAULT 0 CHECK (attempts >= 0);
ALTER TABLE jobs ADD COLUMN retry_at INTEGER;
