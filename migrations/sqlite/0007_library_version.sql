-- A robot's library version: bumped by every write to its primitives or recordings, in the
-- writing transaction, so that every process serving the database can tell whether what it
-- cached of the library (processed traces, segment tables) is still current.

ALTER TABLE robots ADD COLUMN library_version INTEGER NOT NULL DEFAULT 0;

CREATE TRIGGER primitives_insert_bumps_library AFTER INSERT ON primitives BEGIN
    UPDATE robots SET library_version = library_version + 1 WHERE id = NEW.robot_id;
END;
CREATE TRIGGER primitives_update_bumps_library AFTER UPDATE ON primitives BEGIN
    UPDATE robots SET library_version = library_version + 1 WHERE id = NEW.robot_id;
END;
CREATE TRIGGER primitives_delete_bumps_library AFTER DELETE ON primitives BEGIN
    UPDATE robots SET library_version = library_version + 1 WHERE id = OLD.robot_id;
END;
CREATE TRIGGER recordings_insert_bumps_library AFTER INSERT ON recordings BEGIN
    UPDATE robots SET library_version = library_version + 1 WHERE id = NEW.robot_id;
END;
CREATE TRIGGER recordings_update_bumps_library AFTER UPDATE ON recordings BEGIN
    UPDATE robots SET library_version = library_version + 1 WHERE id = NEW.robot_id;
END;
CREATE TRIGGER recordings_delete_bumps_library AFTER DELETE ON recordings BEGIN
    UPDATE robots SET library_version = library_version + 1 WHERE id = OLD.robot_id;
END;
