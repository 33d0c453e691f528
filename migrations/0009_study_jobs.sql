-- no-transaction
-- Design studies as a job kind (jobs.kind's CHECK gains 'study'; the table is rebuilt as 0006
-- and 0008 did, foreign keys off for the rebuild). A study's cases are its variants, each
-- stored once by the content hash of the variant's own vessel and objective.
PRAGMA foreign_keys = OFF;
BEGIN;
CREATE TABLE jobs_new (
    id          INTEGER PRIMARY KEY,
    kind        TEXT    NOT NULL CHECK (kind IN ('sweep', 'scenario', 'level3', 'operability', 'study')),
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
