-- Results stored once by content: a case's result (summary and, where kept, time series) is a
-- row of `results` keyed by the case's input_hash (SHA-256 of the model version and the whole
-- work item), shared by every case of every job with that input. A rerun or a second job writes
-- no result bytes: its cases are done at once when their hash is here.
CREATE TABLE results (
    input_hash    TEXT    PRIMARY KEY,
    model_version TEXT    NOT NULL,
    summary       TEXT    NOT NULL,         -- the summary as JSON
    series        BLOB,                     -- the time series (worker::series_codec), or NULL:
                                            -- recomputed on demand from the inputs
    case_id       INTEGER,                  -- the case that computed it (reused_from of later ones)
    worker        TEXT,
    created_at    TEXT    NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;

-- what finished before: the oldest case of each hash gives the row
INSERT OR IGNORE INTO results (input_hash, model_version, summary, series, case_id, worker, created_at)
    SELECT input_hash, COALESCE(model_version, ''), result, series, id, worker,
           COALESCE(finished_at, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
    FROM cases WHERE status = 'done' AND input_hash IS NOT NULL AND result IS NOT NULL ORDER BY id;
UPDATE cases SET result = NULL, series = NULL
    WHERE status = 'done' AND input_hash IN (SELECT input_hash FROM results);

-- which finished cases reference a result (deleting a job deletes the results no other job's
-- finished case references) is 0003's index on done cases: a partial index costs nothing when
-- a job's cases are inserted queued (a full one cost 0.4 s of a 100,000-case submission)
