-- no-transaction
-- Operability at a site as a job kind (jobs.kind's CHECK gains 'operability'; the table is
-- rebuilt as 0006 did, foreign keys off for the rebuild), and the uploaded hindcasts the jobs
-- reference: stored once by the content hash of their bytes and of how they are read.
PRAGMA foreign_keys = OFF;
BEGIN;
CREATE TABLE jobs_new (
    id          INTEGER PRIMARY KEY,
    kind        TEXT    NOT NULL CHECK (kind IN ('sweep', 'scenario', 'level3', 'operability')),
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

CREATE TABLE hindcasts (
    id          TEXT    PRIMARY KEY,        -- SHA-256 (hex) of the bytes and the reading
    name        TEXT    NOT NULL,           -- the uploader's name for it (a file name)
    reading     TEXT    NOT NULL,           -- how it is read (columns, conventions, gaps) as JSON
    content     BLOB    NOT NULL,           -- the file's bytes as uploaded
    summary     TEXT    NOT NULL,           -- steps, skipped, times, credit as JSON
    created_at  TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;
COMMIT;
PRAGMA foreign_keys = ON;
