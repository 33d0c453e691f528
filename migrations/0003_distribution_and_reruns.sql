-- Distribution over zenoh and content-addressed reruns.
-- A job's work items share most of their input (vessel, settings): it is stored once per job in
-- work_base (a JSON object) and each case holds only its own fields, merged at lease time.
-- Rows of 0002 have work_base NULL and their whole input in cases.input.
ALTER TABLE jobs ADD COLUMN work_base TEXT;
ALTER TABLE jobs ADD COLUMN rerun_of INTEGER REFERENCES jobs (id);
ALTER TABLE jobs ADD COLUMN error TEXT;
ALTER TABLE jobs ADD COLUMN reused INTEGER NOT NULL DEFAULT 0;

-- input_hash: SHA-256 of the model version and the case's whole input; a done case with the same
-- hash is copied instead of recomputed (reused_from names it).
ALTER TABLE cases ADD COLUMN input_hash TEXT;
ALTER TABLE cases ADD COLUMN reused_from INTEGER;
ALTER TABLE cases ADD COLUMN model_version TEXT;
ALTER TABLE cases ADD COLUMN worker TEXT;
ALTER TABLE cases ADD COLUMN attempts INTEGER NOT NULL DEFAULT 0;   -- times leased
ALTER TABLE cases ADD COLUMN deliveries INTEGER NOT NULL DEFAULT 0; -- results received (duplicates included)

CREATE INDEX cases_done_by_hash ON cases (input_hash) WHERE status = 'done';
CREATE INDEX cases_runnable ON cases (status, job_id, idx);
CREATE INDEX jobs_rerun_of ON jobs (rerun_of);
