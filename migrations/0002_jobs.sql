-- Jobs and their cases: the durable queue. A job and all its cases are written in one
-- transaction before the API answers 202; workers lease cases; a result is stored once per case.
CREATE TABLE jobs (
    id          INTEGER PRIMARY KEY,
    kind        TEXT    NOT NULL CHECK (kind IN ('sweep', 'scenario')),
    vessel      TEXT    NOT NULL,
    revision    INTEGER NOT NULL,
    request     TEXT    NOT NULL,           -- the submitted job as JSON
    status      TEXT    NOT NULL DEFAULT 'queued' CHECK (status IN ('queued', 'running', 'done', 'failed', 'cancelled')),
    total       INTEGER NOT NULL,
    created_at  TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
    started_at  TEXT,
    finished_at TEXT,
    FOREIGN KEY (vessel, revision) REFERENCES vessels (name, revision)
) STRICT;

CREATE TABLE cases (
    id            INTEGER PRIMARY KEY,
    job_id        INTEGER NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
    idx           INTEGER NOT NULL,
    input         TEXT    NOT NULL,         -- what the worker runs, as JSON
    status        TEXT    NOT NULL DEFAULT 'queued' CHECK (status IN ('queued', 'leased', 'done')),
    lease_owner   TEXT,
    lease_expires REAL,                     -- unix seconds
    result        TEXT,                     -- summary as JSON
    series        BLOB,                     -- time series (JSON, columns), written once
    finished_at   TEXT,
    UNIQUE (job_id, idx)
) STRICT;

CREATE INDEX cases_queue ON cases (status, lease_expires);
CREATE INDEX jobs_vessel ON jobs (vessel, status);
