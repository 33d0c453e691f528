-- DNV-ST-0111 Level 1 results (GET /api/v1/vessels/{name}/level1 and the `level1` of a sweep's
-- polar), computed on demand and kept by the content hash of everything they depend on: SHA-256
-- (the planner's case hashing) of the model version, the vessel's definition, the edition and
-- the directions. A row is never updated: another input is another hash. The table is a cache:
-- emptying it (DELETE FROM level1_results) only makes the next requests compute again.
CREATE TABLE level1_results (
    content_hash  TEXT    PRIMARY KEY,
    model_version TEXT    NOT NULL,
    vessel        TEXT    NOT NULL,         -- the vessel's name (for operators; not part of the key)
    edition       TEXT    NOT NULL,
    report        TEXT    NOT NULL,         -- the Level1Report as JSON
    created_at    TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;

CREATE INDEX level1_results_vessel ON level1_results (vessel);
