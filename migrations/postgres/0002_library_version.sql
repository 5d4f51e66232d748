-- A robot's library version, as migrations/sqlite/0007 adds it: bumped by every write to its
-- primitives or recordings, in the writing transaction, so that every instance of the fleet
-- can tell whether what it cached of the library is still current.

ALTER TABLE robots ADD COLUMN library_version BIGINT NOT NULL DEFAULT 0;

CREATE FUNCTION profeasm_bump_library_version() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
    UPDATE robots SET library_version = library_version + 1
     WHERE id = CASE WHEN TG_OP = 'DELETE' THEN OLD.robot_id ELSE NEW.robot_id END;
    RETURN NULL;
END
$$;

CREATE TRIGGER primitives_bump_library AFTER INSERT OR UPDATE OR DELETE ON primitives
    FOR EACH ROW EXECUTE FUNCTION profeasm_bump_library_version();
CREATE TRIGGER recordings_bump_library AFTER INSERT OR UPDATE OR DELETE ON recordings
    FOR EACH ROW EXECUTE FUNCTION profeasm_bump_library_version();
