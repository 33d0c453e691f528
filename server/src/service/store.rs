//! The SQLite store (sqlx, migrations from `migrations/`, WAL). SQL only with bound parameters.

use std::path::Path;
use std::str::FromStr;
use std::time::Duration;

use dpcap_shared::Vessel;
use dpcap_shared::vessel::builtin_names;
use serde::Serialize;
use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteSynchronous,
};

#[derive(Clone, Debug)]
pub struct Store {
    pool: SqlitePool,
}

/// One stored revision of a vessel.
#[derive(Debug, Clone, Serialize)]
pub struct VesselRevision {
    pub name: String,
    pub revision: i64,
    pub created_at: String,
    pub vessel: Vessel,
}

#[derive(sqlx::FromRow)]
struct VesselRow {
    name: String,
    revision: i64,
    definition: String,
    created_at: String,
}

impl VesselRow {
    fn decode(self) -> Result<VesselRevision, sqlx::Error> {
        let vessel =
            serde_json::from_str(&self.definition).map_err(|e| sqlx::Error::Decode(Box::new(e)))?;
        Ok(VesselRevision {
            name: self.name,
            revision: self.revision,
            created_at: self.created_at,
            vessel,
        })
    }
}

/// Inserts one revision of a vessel inside the caller's transaction.
async fn insert_revision(
    conn: &mut sqlx::SqliteConnection,
    vessel: &Vessel,
    revision: i64,
) -> Result<(), sqlx::Error> {
    let json = serde_json::to_string(vessel).map_err(|e| sqlx::Error::Protocol(e.to_string()))?;
    sqlx::query("INSERT INTO vessels (name, revision, definition) VALUES (?, ?, ?)")
        .bind(&vessel.name)
        .bind(revision)
        .bind(json)
        .execute(conn)
        .await?;
    Ok(())
}

impl Store {
    /// Opens (creating if missing) the database file, applies the migrations and makes sure the
    /// built-in vessels exist.
    pub async fn open(path: &Path) -> Result<Store, sqlx::Error> {
        let url = format!("sqlite://{}", path.display());
        let options = SqliteConnectOptions::from_str(&url)?
            .create_if_missing(true)
            .journal_mode(SqliteJournalMode::Wal)
            .synchronous(SqliteSynchronous::Normal)
            .busy_timeout(Duration::from_secs(10))
            .foreign_keys(true);
        let pool = SqlitePoolOptions::new()
            .max_connections(8)
            .connect_with(options)
            .await?;
        sqlx::migrate!("../migrations").run(&pool).await?;
        let store = Store { pool };
        store.seed_builtins().await?;
        Ok(store)
    }

    async fn seed_builtins(&self) -> Result<(), sqlx::Error> {
        for name in builtin_names() {
            // revision 1 when absent; an existing vessel of that name is left as it is
            let vessel = Vessel::builtin(name).map_err(|e| sqlx::Error::Protocol(e.to_string()))?;
            self.create(&vessel).await?;
        }
        Ok(())
    }

    /// The newest revision of every vessel, by name.
    pub async fn list(&self) -> Result<Vec<VesselRevision>, sqlx::Error> {
        let rows: Vec<VesselRow> = sqlx::query_as(
            "SELECT v.name, v.revision, v.definition, v.created_at FROM vessels v \
             WHERE v.revision = (SELECT MAX(revision) FROM vessels w WHERE w.name = v.name) ORDER BY v.name",
        )
        .fetch_all(&self.pool)
        .await?;
        rows.into_iter().map(VesselRow::decode).collect()
    }

    pub async fn latest(&self, name: &str) -> Result<Option<VesselRevision>, sqlx::Error> {
        let row: Option<VesselRow> = sqlx::query_as(
            "SELECT name, revision, definition, created_at FROM vessels WHERE name = ? ORDER BY revision DESC LIMIT 1",
        )
        .bind(name)
        .fetch_optional(&self.pool)
        .await?;
        row.map(VesselRow::decode).transpose()
    }

    pub async fn revision(
        &self,
        name: &str,
        revision: i64,
    ) -> Result<Option<VesselRevision>, sqlx::Error> {
        let row: Option<VesselRow> =
            sqlx::query_as("SELECT name, revision, definition, created_at FROM vessels WHERE name = ? AND revision = ?")
                .bind(name)
                .bind(revision)
                .fetch_optional(&self.pool)
                .await?;
        row.map(VesselRow::decode).transpose()
    }

    pub async fn revisions(&self, name: &str) -> Result<Vec<VesselRevision>, sqlx::Error> {
        let rows: Vec<VesselRow> =
            sqlx::query_as("SELECT name, revision, definition, created_at FROM vessels WHERE name = ? ORDER BY revision")
                .bind(name)
                .fetch_all(&self.pool)
                .await?;
        rows.into_iter().map(VesselRow::decode).collect()
    }

    /// Stores a new vessel as revision 1; `false` when the name exists already.
    pub async fn create(&self, vessel: &Vessel) -> Result<bool, sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let exists: Option<(i64,)> =
            sqlx::query_as("SELECT revision FROM vessels WHERE name = ? LIMIT 1")
                .bind(&vessel.name)
                .fetch_optional(&mut *tx)
                .await?;
        if exists.is_some() {
            return Ok(false);
        }
        insert_revision(&mut tx, vessel, 1).await?;
        tx.commit().await?;
        Ok(true)
    }

    /// Stores `vessel` as the next revision of `name` (the first when new); returns the revision.
    pub async fn new_revision(&self, vessel: &Vessel) -> Result<i64, sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let (latest,): (Option<i64>,) =
            sqlx::query_as("SELECT MAX(revision) FROM vessels WHERE name = ?")
                .bind(&vessel.name)
                .fetch_one(&mut *tx)
                .await?;
        let revision = latest.unwrap_or(0) + 1;
        insert_revision(&mut tx, vessel, revision).await?;
        tx.commit().await?;
        Ok(revision)
    }

    pub async fn close(&self) {
        self.pool.close().await;
    }
}

/// A job as stored.
#[derive(Debug, Clone, Serialize, sqlx::FromRow)]
pub struct JobRow {
    pub id: i64,
    pub kind: String,
    pub vessel: String,
    pub revision: i64,
    pub request: String,
    pub status: String,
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
    pub kind: &'a str,
    pub vessel: &'a str,
    pub revision: i64,
    pub request: &'a str,
    /// JSON object shared by every work item (see migration 0003).
    pub work_base: &'a str,
    /// Per case: its own JSON object fields and its content hash.
    pub cases: &'a [(String, String)],
    pub rerun_of: Option<i64>,
}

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
    job_status: String,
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

fn now_s() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

const JOB_COLUMNS: &str = "id, kind, vessel, revision, request, status, total, created_at, started_at, finished_at, rerun_of, error, reused, done";

const NOW: &str = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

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
        status: Option<&str>,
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

    /// Whether the database answers.
    pub async fn ping(&self) -> Result<(), sqlx::Error> {
        sqlx::query("SELECT 1")
            .execute(&self.pool)
            .await
            .map(|_| ())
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

/// A worker's result for a case.
pub struct Completion<'a> {
    pub case: i64,
    pub result: &'a str,
    pub series: &'a [u8],
    pub model_version: &'a str,
    pub worker: &'a str,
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
    if found.iter().any(|c| c.job_status == "queued") {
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
