-- Vessel definitions: every PUT makes a new revision; old revisions are kept.
CREATE TABLE vessels (
    name        TEXT    NOT NULL,
    revision    INTEGER NOT NULL,
    definition  TEXT    NOT NULL,           -- the vessel as JSON (shared::Vessel)
    created_at  TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    PRIMARY KEY (name, revision)
) STRICT;
