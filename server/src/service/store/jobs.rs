//! Jobs and their finished cases: a job and all its cases are written in one transaction before
//! the API answers 202; a case whose content hash matches a finished one reuses its result.

use super::{NOW, Store};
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

const JOB_COLUMNS: &str = "id, kind, vessel, revision, request, status, total, created_at, started_at, finished_at, rerun_of, error, reused, done";

impl Store {
    /// Writes a job and all its cases in one transaction; a case whose input hash matches a
    /// finished case is stored finished, with that case's result and series copied. Returns the
    /// job id and how many cases were reused.
    pub async fn create_job(&self, job: &NewJob<'_>) -> Result<(i64, i64), sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let (id,): (i64,) = sqlx::query_as(
            "INSERT INTO jobs (kind, vessel, revision, request, total, work_base, rerun_of) \
             VALUES (?, ?, ?, ?, ?, ?, ?) RETURNING id",
        )
        .bind(job.kind)
        .bind(job.vessel)
        .bind(job.revision)
        .bind(job.request)
        .bind(job.cases.len() as i64)
        .bind(job.work_base)
        .bind(job.rerun_of)
        .fetch_one(&mut *tx)
        .await?;
        // every case in one statement (a job may have 100,000): each copies the result and series
        // of the oldest finished case with its hash, when there is one
        let cases =
            serde_json::to_string(job.cases).map_err(|e| sqlx::Error::Protocol(e.to_string()))?;
        sqlx::query(sqlx::AssertSqlSafe(format!(
            "INSERT INTO cases (job_id, idx, input, input_hash, status, result, series, model_version, \
             reused_from, finished_at) \
             SELECT ?1, e.key, e.value ->> 0, e.value ->> 1, IIF(d.id IS NULL, 'queued', 'done'), \
             d.result, d.series, d.model_version, d.id, IIF(d.id IS NULL, NULL, {NOW}) \
             FROM json_each(?2) e LEFT JOIN cases d ON d.id = (SELECT f.id FROM cases f \
             WHERE f.input_hash = e.value ->> 1 AND f.status = 'done' ORDER BY f.id LIMIT 1) \
             ORDER BY e.key"
        )))
        .bind(id)
        .bind(cases)
        .execute(&mut *tx)
        .await?;
        let (reused,): (i64,) =
            sqlx::query_as("SELECT COUNT(*) FROM cases WHERE job_id = ? AND status = 'done'")
                .bind(id)
                .fetch_one(&mut *tx)
                .await?;
        let status_sql = if reused == job.cases.len() as i64 {
            format!(
                "UPDATE jobs SET reused = ?1, done = ?1, status = 'done', started_at = {NOW}, finished_at = {NOW} WHERE id = ?2"
            )
        } else {
            "UPDATE jobs SET reused = ?1, done = ?1 WHERE id = ?2".to_string()
        };
        sqlx::query(sqlx::AssertSqlSafe(status_sql))
            .bind(reused)
            .bind(id)
            .execute(&mut *tx)
            .await?;
        tx.commit().await?;
        Ok((id, reused))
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
        .execute(&self.pool)
        .await?
        .rows_affected();
        Ok(changed == 1)
    }

    /// Every finished case of a job, in case order.
    pub async fn results(&self, job: i64) -> Result<Vec<CaseRow>, sqlx::Error> {
        sqlx::query_as(
            "SELECT idx, result, finished_at, reused_from, worker, attempts, deliveries FROM cases \
             WHERE job_id = ? AND status = 'done' ORDER BY idx",
        )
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
        sqlx::query_as(
            "SELECT idx, result, finished_at, reused_from, worker, attempts, deliveries FROM cases \
             WHERE job_id = ? AND status = 'done' AND idx > ? ORDER BY idx LIMIT ?",
        )
        .bind(job)
        .bind(after)
        .bind(limit)
        .fetch_all(&self.pool)
        .await
    }

    /// A finished case's time series blob.
    pub async fn series(&self, job: i64, idx: i64) -> Result<Option<Vec<u8>>, sqlx::Error> {
        let row: Option<(Option<Vec<u8>>,)> = sqlx::query_as(
            "SELECT series FROM cases WHERE job_id = ? AND idx = ? AND status = 'done'",
        )
        .bind(job)
        .bind(idx)
        .fetch_optional(&self.pool)
        .await?;
        Ok(row.and_then(|r| r.0))
    }
}
