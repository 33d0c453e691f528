-- When a case started on its worker, Unix s by the worker's clock (NULL: not reported, or a
-- case reused or finished before this column): a cancelled job is checked against it (no case
-- of it starts after the cancel), and an operator reads a case's wait in the queue from it.
ALTER TABLE cases ADD COLUMN started_at REAL;
