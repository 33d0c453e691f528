-- no-transaction
-- DNV-ST-0111 Level 3 studies as a job kind: jobs.kind's CHECK gains 'level3'. SQLite cannot
-- alter a CHECK, so the table is rebuilt (SQLite's documented procedure: foreign keys off,
-- which a transaction cannot switch, so this migration manages its own). With foreign keys on,
-- dropping the old table would cascade to every case.
PRAGMA foreign_keys = OFF;
BEGIN;
CREATE TABLE jobs_new (
    id          INTEGER PRIMARY KEY,
    kind        TEXT    NOT NULL CHECK (kind IN ('sweep', 'scenario', 'level3')),
    vessel      TEXT    NOT NULL,
    revision    INTEGER NOT NULL,
    request     TEXT    NOT NULL,           -- the submitted job as JSON
    status      TEXT    NOT NULL DEFAULT 'queued' CHECK (status IN ('queued', 'running', 'done', 'failed', 'cancelled')),
    total       INTEGER NOT NULL,
    created_at  TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    started_at  TEXT,
    finished_at TEXT,
    work_base   TEXT,
    rerun_of    INTEGER REFERENCES jobs (id),
    error       TEXT,
    reused      INTEGER NOT NULL DEFAULT 0,
    done        INTEGER NOT NULL DEFAULT 0,
    FOREIGN KEY (vessel, revision) REFERENCES vessels (name, revision)
) STRICT;
INSERT INTO jobs_new (id, kind, vessel, revision, request, status, total, created_at, started_at,
                      finished_at, work_base, rerun_of, error, reused, done)
    SELECT id, kind, vessel, revision, request, status, total, created_at, started_at,
           finished_at, work_base, rerun_of, error, reused, done FROM jobs;
DROP TABLE jobs;
ALTER TABLE jobs_new RENAME TO jobs;
CREATE INDEX jobs_vessel ON jobs (vessel, status);
CREATE INDEX jobs_rerun_of ON jobs (rerun_of);
COMMIT;
PRAGMA foreign_keys = ON;
