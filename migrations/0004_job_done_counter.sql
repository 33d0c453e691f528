-- Finished cases counted on the job: progress and "is the job complete" without counting a job's
-- cases at every result (a 100,000-case job would be quadratic).
ALTER TABLE jobs ADD COLUMN done INTEGER NOT NULL DEFAULT 0;
UPDATE jobs SET done = (SELECT COUNT(*) FROM cases WHERE cases.job_id = jobs.id AND cases.status = 'done');
