//! Jobs and their finished cases: a job and all its cases are written in one transaction before
//! the API answers 202; a case whose content hash matches a finished one reuses its result.

use super::db::{NOW, Store};
use crate::service::status::{JobKind, JobStatus};

/// A job as stored.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct JobRow {
    pub id: i64,
    pub kind: JobKind,
    pub vessel: String,
    pub revision: i64,
    pub request: String,
    pub status: JobStatus,
    pub total: i64,
    pub created_at: String,
    pub started_at: Option<String>,
    pub finished_at: Option<String>,
    pub rerun_of: Option<i64>,
    pub error: Option<String>,
    pub reused: i64,
    /// Finished cases (reused ones included).
    pub done: i64,
}

/// A job to store: its request, the part its work items share, and one entry per case.
pub struct NewJob<'a> {
    pub kind: JobKind,
    pub vessel: &'a str,
    pub revision: i64,
    pub request: &'a str,
    /// JSON object shared by every work item (see migration 0003).
    pub work_base: &'a str,
    /// Per case: its own JSON object fields and its content hash.
    pub cases: &'a [(String, String)],
    pub rerun_of: Option<i64>,
    /// More cases may follow in rounds (a study refining its least value): the last case in
    /// does not close the job; `Store::append_round` does once no round is left.
    pub rounds_open: bool,
}

impl NewJob<'_> {
    /// The status the job is stored in with `reused` of its cases finished already: done when
    /// they all are and no round may follow, running when a round is due at once (the round
    /// planner adds it), else queued.
    pub fn status_with(&self, reused: i64) -> JobStatus {
        match (reused == self.cases.len() as i64, self.rounds_open) {
            (true, false) => JobStatus::Done,
            (true, true) => JobStatus::Running,
            (false, _) => JobStatus::Queued,
        }
    }
}

/// What `Store::append_round` did.
#[derive(Debug, PartialEq, Eq)]
pub enum RoundOutcome {
    /// The job had moved on (cancelled, failed, another round already added): nothing.
    Stale,
    /// No round left: the job is done.
    Closed,
    /// The round's cases were added, `reused` of them finished at once by content.
    Added { cases: i64, reused: i64 },
}

/// A finished case's stored summary.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct CaseRow {
    pub idx: i64,
    pub result: Option<String>,
    pub finished_at: Option<String>,
    pub reused_from: Option<i64>,
    pub worker: Option<String>,
    pub attempts: i64,
    pub deliveries: i64,
}

/// A finished case's stored series, or what recomputes it.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct SeriesRow {
    /// The stored series (`dpcap_worker::series_codec`), when it is kept.
    pub series: Option<Vec<u8>>,
    /// The model that computed the case's result.
    pub model_version: Option<String>,
    /// The case's own fields and its job's shared ones (the work item, joined).
    pub input: String,
    pub work_base: Option<String>,
    /// The case's summary JSON.
    pub summary: Option<String>,
}

impl SeriesRow {
    /// The case's work item as JSON.
    pub fn work(&self) -> String {
        dpcap_worker::protocol::merge_objects(self.work_base.as_deref(), &self.input)
    }
}

/// A finished case's columns (`CaseRow`), its result from `results` (or, for cases stored
/// before results had their own table and without a hash, its own column).
const CASE_COLUMNS: &str = "c.idx, COALESCE(r.summary, c.result) AS result, c.finished_at, \
    c.reused_from, c.worker, c.attempts, c.deliveries";
const CASE_JOIN: &str = "FROM cases c LEFT JOIN results r ON r.input_hash = c.input_hash";

const JOB_COLUMNS: &str = "id, kind, vessel, revision, request, status, total, created_at, started_at, finished_at, rerun_of, error, reused, done";

impl Store {
    /// Writes a job and all its cases in one transaction; a case whose input hash has a stored
    /// result is stored finished, referencing it. Returns the job id and how many cases were
    /// reused.
    pub async fn create_job(&self, job: &NewJob<'_>) -> Result<(i64, i64), sqlx::Error> {
        let mut tx = self.writer.begin_with("BEGIN IMMEDIATE").await?;
        let (id,): (i64,) = sqlx::query_as(
            "INSERT INTO jobs (kind, vessel, revision, request, total, work_base, rerun_of, rounds_open) \
             VALUES (?, ?, ?, ?, ?, ?, ?, ?) RETURNING id",
        )
        .bind(job.kind)
        .bind(job.vessel)
        .bind(job.revision)
        .bind(job.request)
        .bind(job.cases.len() as i64)
        .bind(job.work_base)
        .bind(job.rerun_of)
        .bind(job.rounds_open)
        .fetch_one(&mut *tx)
        .await?;
        let reused = insert_cases_in(&mut tx, id, 0, job.cases).await?;
        let status_sql = match job.status_with(reused) {
            JobStatus::Done => format!(
                "UPDATE jobs SET reused = ?1, done = ?1, status = 'done', started_at = {NOW}, finished_at = {NOW} WHERE id = ?2"
            ),
            JobStatus::Running => format!(
                "UPDATE jobs SET reused = ?1, done = ?1, status = 'running', started_at = {NOW} WHERE id = ?2"
            ),
            _ => "UPDATE jobs SET reused = ?1, done = ?1 WHERE id = ?2".to_string(),
        };
        sqlx::query(sqlx::AssertSqlSafe(status_sql))
            .bind(reused)
            .bind(id)
            .execute(&mut *tx)
            .await?;
        tx.commit().await?;
        Ok((id, reused))
    }

    /// Running jobs whose every case is in while a round may follow: the round planner's work.
    pub async fn jobs_awaiting_round(&self) -> Result<Vec<i64>, sqlx::Error> {
        let ids: Vec<(i64,)> = sqlx::query_as(
            "SELECT id FROM jobs WHERE rounds_open = 1 AND status = 'running' AND done >= total",
        )
        .fetch_all(&self.pool)
        .await?;
        Ok(ids.into_iter().map(|(id,)| id).collect())
    }

    /// Adds a round of cases to a job awaiting one (planned from its first `planned_from`
    /// cases; a job that has moved since is left alone), or closes it when `cases` is empty.
    /// A case whose input hash has a result is finished at once, as at creation.
    pub async fn append_round(
        &self,
        job: i64,
        planned_from: i64,
        cases: &[(String, String)],
    ) -> Result<RoundOutcome, sqlx::Error> {
        let mut tx = self.writer.begin_with("BEGIN IMMEDIATE").await?;
        let awaiting: Option<(i64,)> = sqlx::query_as(
            "SELECT id FROM jobs WHERE id = ? AND rounds_open = 1 AND status = 'running' \
             AND done >= total AND total = ?",
        )
        .bind(job)
        .bind(planned_from)
        .fetch_optional(&mut *tx)
        .await?;
        if awaiting.is_none() {
            return Ok(RoundOutcome::Stale);
        }
        let outcome = if cases.is_empty() {
            sqlx::query(sqlx::AssertSqlSafe(format!(
                "UPDATE jobs SET rounds_open = 0, status = 'done', finished_at = {NOW} WHERE id = ?"
            )))
            .bind(job)
            .execute(&mut *tx)
            .await?;
            RoundOutcome::Closed
        } else {
            let reused = insert_cases_in(&mut tx, job, planned_from, cases).await?;
            sqlx::query(
                "UPDATE jobs SET total = total + ?1, done = done + ?2, reused = reused + ?2 \
                 WHERE id = ?3",
            )
            .bind(cases.len() as i64)
            .bind(reused)
            .bind(job)
            .execute(&mut *tx)
            .await?;
            RoundOutcome::Added {
                cases: cases.len() as i64,
                reused,
            }
        };
        tx.commit().await?;
        Ok(outcome)
    }

    pub async fn job(&self, id: i64) -> Result<Option<JobRow>, sqlx::Error> {
        sqlx::query_as(sqlx::AssertSqlSafe(format!(
            "SELECT {JOB_COLUMNS} FROM jobs WHERE id = ?"
        )))
        .bind(id)
        .fetch_optional(&self.pool)
        .await
    }

    /// Jobs, newest first, optionally only of one vessel and/or status.
    pub async fn jobs(
        &self,
        vessel: Option<&str>,
        status: Option<JobStatus>,
    ) -> Result<Vec<JobRow>, sqlx::Error> {
        sqlx::query_as(sqlx::AssertSqlSafe(format!(
            "SELECT {JOB_COLUMNS} FROM jobs WHERE (?1 IS NULL OR vessel = ?1) AND (?2 IS NULL OR status = ?2) ORDER BY id DESC"
        )))
        .bind(vessel)
        .bind(status)
        .fetch_all(&self.pool)
        .await
    }

    /// Fails a job that has not ended, with the reason.
    pub async fn fail_job(&self, job: i64, message: &str) -> Result<(), sqlx::Error> {
        let mut conn = self.writer.acquire().await?;
        super::queue::fail_job_in(&mut conn, job, message).await
    }

    /// Whether a later job reruns this one.
    pub async fn has_rerun(&self, job: i64) -> Result<bool, sqlx::Error> {
        let found: Option<(i64,)> =
            sqlx::query_as("SELECT id FROM jobs WHERE rerun_of = ? LIMIT 1")
                .bind(job)
                .fetch_optional(&self.pool)
                .await?;
        Ok(found.is_some())
    }

    /// Cancels a job: its unfinished cases are no longer handed out. False when it had ended.
    pub async fn cancel_job(&self, job: i64) -> Result<bool, sqlx::Error> {
        let changed = sqlx::query(sqlx::AssertSqlSafe(format!(
            "UPDATE jobs SET status = 'cancelled', finished_at = {NOW} \
             WHERE id = ? AND status IN ('queued', 'running')"
        )))
        .bind(job)
        .execute(&self.writer)
        .await?
        .rows_affected();
        Ok(changed == 1)
    }

    /// Every finished case of a job, in case order.
    pub async fn results(&self, job: i64) -> Result<Vec<CaseRow>, sqlx::Error> {
        sqlx::query_as(sqlx::AssertSqlSafe(format!(
            "SELECT {CASE_COLUMNS} {CASE_JOIN} WHERE c.job_id = ? AND c.status = 'done' ORDER BY c.idx"
        )))
        .bind(job)
        .fetch_all(&self.pool)
        .await
    }

    /// A page of a job's finished cases: at most `limit` after case `after`, in case order (a
    /// page of `/cases` reads only its own rows).
    pub async fn results_after(
        &self,
        job: i64,
        after: i64,
        limit: i64,
    ) -> Result<Vec<CaseRow>, sqlx::Error> {
        sqlx::query_as(sqlx::AssertSqlSafe(format!(
            "SELECT {CASE_COLUMNS} {CASE_JOIN} WHERE c.job_id = ? AND c.status = 'done' AND c.idx > ? \
             ORDER BY c.idx LIMIT ?"
        )))
        .bind(job)
        .bind(after)
        .bind(limit)
        .fetch_all(&self.pool)
        .await
    }

    /// A finished case's stored series and what recomputing it needs: None when the job has
    /// no finished case `idx`.
    pub async fn series(&self, job: i64, idx: i64) -> Result<Option<SeriesRow>, sqlx::Error> {
        sqlx::query_as(
            "SELECT COALESCE(r.series, c.series) AS series, COALESCE(r.model_version, c.model_version) \
             AS model_version, c.input, j.work_base, COALESCE(r.summary, c.result) AS summary \
             FROM cases c JOIN jobs j ON j.id = c.job_id \
             LEFT JOIN results r ON r.input_hash = c.input_hash \
             WHERE c.job_id = ? AND c.idx = ? AND c.status = 'done'",
        )
        .bind(job)
        .bind(idx)
        .fetch_optional(&self.pool)
        .await
    }

    /// Jobs by status and cases by status (for `/metrics`).
    pub async fn status_counts(&self) -> Result<StatusCounts, sqlx::Error> {
        let jobs = sqlx::query_as("SELECT status, COUNT(*) FROM jobs GROUP BY status")
            .fetch_all(&self.pool)
            .await?;
        let cases = sqlx::query_as("SELECT status, COUNT(*) FROM cases GROUP BY status")
            .fetch_all(&self.pool)
            .await?;
        Ok((jobs, cases))
    }
}

/// Stores `cases` as the job's cases from index `first` on, in one statement (a job may have
/// 100,000): a case whose input hash has a result is done at once and references it; no result
/// bytes are written. Returns how many were done so.
async fn insert_cases_in(
    tx: &mut sqlx::SqliteConnection,
    job: i64,
    first: i64,
    cases: &[(String, String)],
) -> Result<i64, sqlx::Error> {
    let json = serde_json::to_string(cases).map_err(|e| sqlx::Error::Protocol(e.to_string()))?;
    sqlx::query(sqlx::AssertSqlSafe(format!(
        "INSERT INTO cases (job_id, idx, input, input_hash, status, reused_from, finished_at) \
         SELECT ?1, ?3 + e.key, e.value ->> 0, e.value ->> 1, IIF(r.input_hash IS NULL, 'queued', 'done'), \
         IIF(r.input_hash IS NULL, NULL, COALESCE(r.case_id, 0)), IIF(r.input_hash IS NULL, NULL, {NOW}) \
         FROM json_each(?2) e LEFT JOIN results r ON r.input_hash = e.value ->> 1 \
         ORDER BY e.key"
    )))
    .bind(job)
    .bind(json)
    .bind(first)
    .execute(&mut *tx)
    .await?;
    let (reused,): (i64,) = sqlx::query_as(
        "SELECT COUNT(*) FROM cases WHERE job_id = ? AND idx >= ? AND status = 'done'",
    )
    .bind(job)
    .bind(first)
    .fetch_one(&mut *tx)
    .await?;
    Ok(reused)
}

/// (status, count) of jobs and of cases.
pub type StatusCounts = (Vec<(String, i64)>, Vec<(String, i64)>);
