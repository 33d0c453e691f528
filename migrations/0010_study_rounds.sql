-- A job that may grow by rounds: a design study refining its least value plans each round of
-- variants when the last one is in, so its last case closes it only once no round is left
-- (the server's round planner clears the flag then).
ALTER TABLE jobs ADD COLUMN rounds_open INTEGER NOT NULL DEFAULT 0;
