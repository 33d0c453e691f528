//! The durable queue of cases: leases to workers (renewed while they run, handed back when they
//! stop or vanish, requeued when they expire) and results stored once per case.

use super::{NOW, Store, now_s};
use crate::service::status::JobStatus;

/// A leased case for a worker.
#[derive(Debug, Clone)]
pub struct LeasedCase {
    pub id: i64,
    pub job_id: i64,
    /// The whole work item as JSON.
    pub work: String,
}

#[derive(sqlx::FromRow)]
struct RunnableRow {
    id: i64,
    job_id: i64,
    input: String,
    work_base: Option<String>,
    job_status: JobStatus,
}

/// Joins the job's shared fields and the case's own fields (both JSON objects) into one object.
fn merge_objects(base: Option<&str>, own: &str) -> String {
    let Some(base) = base else {
        return own.to_string();
    };
    let inner = |text: &str| {
        let t = text.trim();
        t.strip_prefix('{')
            .and_then(|t| t.strip_suffix('}'))
            .unwrap_or(t)
            .trim()
            .to_string()
    };
    let own_fields = inner(own);
    if own_fields.is_empty() {
        return base.to_string();
    }
    format!("{{{},{own_fields}}}", inner(base))
}

/// A worker's result for a case.
pub struct Completion<'a> {
    pub case: i64,
    pub result: &'a str,
    pub series: &'a [u8],
    pub model_version: &'a str,
    pub worker: &'a str,
}

impl Store {
    /// Leases up to `max` queued cases, oldest job first, to `owner` for `lease_s` seconds, and
    /// marks their jobs running. (Expired leases go back to the queue by `requeue_expired`.)
    pub async fn claim(
        &self,
        owner: &str,
        max: usize,
        lease_s: f64,
    ) -> Result<Vec<LeasedCase>, sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let leased = claim_in(&mut tx, owner, max, lease_s).await?;
        tx.commit().await?;
        Ok(leased)
    }

    /// Stores a case's result once (a second completion of the same case changes nothing but
    /// its delivery count) and closes the job when its last case is in. Returns whether this
    /// call stored it.
    pub async fn complete(&self, done: &Completion<'_>) -> Result<bool, sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let stored = complete_in(&mut tx, done).await?;
        tx.commit().await?;
        Ok(stored)
    }

    /// `complete` and then `claim` for the same worker in one transaction: a busy worker's
    /// result and its next case cost one round trip and one commit.
    pub async fn complete_and_claim(
        &self,
        done: &Completion<'_>,
        max: usize,
        lease_s: f64,
    ) -> Result<(bool, Vec<LeasedCase>), sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let stored = complete_in(&mut tx, done).await?;
        let leased = claim_in(&mut tx, done.worker, max, lease_s).await?;
        tx.commit().await?;
        Ok((stored, leased))
    }

    /// Puts cases whose lease expired (a worker that hangs with its session alive) back in the
    /// queue. Returns how many.
    pub async fn requeue_expired(&self) -> Result<u64, sqlx::Error> {
        let done = sqlx::query(
            "UPDATE cases SET status = 'queued', lease_owner = NULL, lease_expires = NULL \
             WHERE status = 'leased' AND lease_expires < ?",
        )
        .bind(now_s())
        .execute(&self.pool)
        .await?;
        Ok(done.rows_affected())
    }

    /// Hands back leased cases (to the queue, at once). With `case_ids` only those of `owner`,
    /// else all of `owner`'s. Returns how many.
    pub async fn release(&self, owner: &str, case_ids: Option<&[i64]>) -> Result<u64, sqlx::Error> {
        let ids = case_ids.map(|ids| serde_json::json!(ids).to_string());
        let done = sqlx::query(
            "UPDATE cases SET status = 'queued', lease_owner = NULL, lease_expires = NULL \
             WHERE status = 'leased' AND lease_owner = ?1 \
             AND (?2 IS NULL OR id IN (SELECT value FROM json_each(?2)))",
        )
        .bind(owner)
        .bind(ids)
        .execute(&self.pool)
        .await?;
        Ok(done.rows_affected())
    }

    /// Extends `owner`'s leases of these cases by `lease_s` from now. Returns how many.
    pub async fn renew(
        &self,
        owner: &str,
        case_ids: &[i64],
        lease_s: f64,
    ) -> Result<u64, sqlx::Error> {
        let done = sqlx::query(
            "UPDATE cases SET lease_expires = ?3 WHERE status = 'leased' AND lease_owner = ?1 \
             AND id IN (SELECT value FROM json_each(?2))",
        )
        .bind(owner)
        .bind(serde_json::json!(case_ids).to_string())
        .bind(now_s() + lease_s)
        .execute(&self.pool)
        .await?;
        Ok(done.rows_affected())
    }

    /// Hands back the leases of workers that are gone: owners not in `alive` whose lease was
    /// granted more than `grace_s` ago (a worker may lease before its liveliness token is seen).
    pub async fn release_orphans(
        &self,
        alive: &[String],
        lease_s: f64,
        grace_s: f64,
    ) -> Result<u64, sqlx::Error> {
        let alive = serde_json::json!(alive).to_string();
        let done = sqlx::query(
            "UPDATE cases SET status = 'queued', lease_owner = NULL, lease_expires = NULL \
             WHERE status = 'leased' AND lease_expires < ?2 \
             AND lease_owner NOT IN (SELECT value FROM json_each(?1))",
        )
        .bind(alive)
        .bind(now_s() + lease_s - grace_s)
        .execute(&self.pool)
        .await?;
        Ok(done.rows_affected())
    }

    /// Marks the job of a case failed (the case could not run), with the reason; the case
    /// goes back to the queue of its (now ended) job, leased by nobody.
    pub async fn fail_case(&self, case: i64, message: &str) -> Result<(), sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        sqlx::query(sqlx::AssertSqlSafe(format!(
            "UPDATE jobs SET status = 'failed', error = ?, finished_at = {NOW} \
             WHERE id = (SELECT job_id FROM cases WHERE id = ?) AND status IN ('queued', 'running')"
        )))
        .bind(message)
        .bind(case)
        .execute(&mut *tx)
        .await?;
        sqlx::query(
            "UPDATE cases SET status = 'queued', lease_owner = NULL, lease_expires = NULL \
             WHERE id = ? AND status = 'leased'",
        )
        .bind(case)
        .execute(&mut *tx)
        .await?;
        tx.commit().await?;
        Ok(())
    }
}

/// The lease of `Store::claim`, inside the caller's transaction.
async fn claim_in(
    tx: &mut sqlx::SqliteConnection,
    owner: &str,
    max: usize,
    lease_s: f64,
) -> Result<Vec<LeasedCase>, sqlx::Error> {
    if max == 0 {
        return Ok(vec![]);
    }
    // few jobs are active; per job the (status, job_id, idx) index yields its queued cases in
    // order
    let found: Vec<RunnableRow> = sqlx::query_as(
        "SELECT c.id, c.job_id, c.input, j.work_base, j.status AS job_status FROM jobs j \
         JOIN cases c ON c.job_id = j.id AND c.status = 'queued' \
         WHERE j.status IN ('queued', 'running') ORDER BY j.id, c.idx LIMIT ?",
    )
    .bind(max as i64)
    .fetch_all(&mut *tx)
    .await?;
    if found.is_empty() {
        return Ok(vec![]);
    }
    let ids = serde_json::json!(found.iter().map(|c| c.id).collect::<Vec<_>>()).to_string();
    sqlx::query(
        "UPDATE cases SET status = 'leased', lease_owner = ?1, lease_expires = ?2, attempts = attempts + 1 \
         WHERE id IN (SELECT value FROM json_each(?3))",
    )
    .bind(owner)
    .bind(now_s() + lease_s)
    .bind(&ids)
    .execute(&mut *tx)
    .await?;
    if found.iter().any(|c| c.job_status == JobStatus::Queued) {
        sqlx::query(sqlx::AssertSqlSafe(format!(
            "UPDATE jobs SET status = 'running', started_at = {NOW} WHERE status = 'queued' \
             AND id IN (SELECT c.job_id FROM cases c WHERE c.id IN (SELECT value FROM json_each(?)))"
        )))
        .bind(&ids)
        .execute(&mut *tx)
        .await?;
    }
    Ok(found
        .into_iter()
        .map(|r| LeasedCase {
            id: r.id,
            job_id: r.job_id,
            work: merge_objects(r.work_base.as_deref(), &r.input),
        })
        .collect())
}

/// The result write of `Store::complete`, inside the caller's transaction.
async fn complete_in(
    tx: &mut sqlx::SqliteConnection,
    done: &Completion<'_>,
) -> Result<bool, sqlx::Error> {
    let stored: Option<(i64,)> = sqlx::query_as(sqlx::AssertSqlSafe(format!(
        "UPDATE cases SET status = 'done', result = ?, series = ?, model_version = ?, worker = ?, \
         deliveries = deliveries + 1, lease_owner = NULL, lease_expires = NULL, finished_at = {NOW} \
         WHERE id = ? AND status != 'done' RETURNING job_id"
    )))
    .bind(done.result)
    .bind((!done.series.is_empty()).then_some(done.series))
    .bind(done.model_version)
    .bind(done.worker)
    .bind(done.case)
    .fetch_optional(&mut *tx)
    .await?;
    match stored {
        Some((job,)) => {
            sqlx::query(sqlx::AssertSqlSafe(format!(
                "UPDATE jobs SET done = done + 1, \
                 status = CASE WHEN done + 1 >= total AND status = 'running' THEN 'done' ELSE status END, \
                 finished_at = CASE WHEN done + 1 >= total AND status = 'running' THEN {NOW} ELSE finished_at END \
                 WHERE id = ?"
            )))
            .bind(job)
            .execute(&mut *tx)
            .await?;
        }
        None => {
            sqlx::query("UPDATE cases SET deliveries = deliveries + 1 WHERE id = ?")
                .bind(done.case)
                .execute(&mut *tx)
                .await?;
        }
    }
    Ok(stored.is_some())
}

#[cfg(test)]
mod tests {
    use super::merge_objects;

    #[test]
    fn work_items_are_the_job_base_joined_with_the_case_fields() {
        assert_eq!(
            merge_objects(Some(r#"{"v":{"a":1}}"#), r#"{"b":{"c":2}}"#),
            r#"{"v":{"a":1},"b":{"c":2}}"#
        );
        assert_eq!(merge_objects(Some(r#"{"a":1}"#), "{}"), r#"{"a":1}"#);
        assert_eq!(merge_objects(None, r#"{"x":1}"#), r#"{"x":1}"#);
        let merged: serde_json::Value =
            serde_json::from_str(&merge_objects(Some(r#"{"a":"}"}"#), r#"{"b":"{"}"#)).unwrap();
        assert_eq!(merged, serde_json::json!({"a": "}", "b": "{"}));
    }
}
