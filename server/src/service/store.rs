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
}

/// A leased case for a worker.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct LeasedCase {
    pub id: i64,
    pub job_id: i64,
    pub input: String,
}

/// A finished case's stored summary.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct CaseRow {
    pub idx: i64,
    pub result: Option<String>,
    pub finished_at: Option<String>,
}

fn now_s() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
}

const JOB_COLUMNS: &str =
    "id, kind, vessel, revision, request, status, total, created_at, started_at, finished_at";

impl Store {
    /// Writes a job and all its case inputs in one transaction; returns the job id.
    pub async fn create_job(
        &self,
        kind: &str,
        vessel: &str,
        revision: i64,
        request: &str,
        inputs: &[String],
    ) -> Result<i64, sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let (id,): (i64,) = sqlx::query_as(
            "INSERT INTO jobs (kind, vessel, revision, request, total) VALUES (?, ?, ?, ?, ?) RETURNING id",
        )
        .bind(kind)
        .bind(vessel)
        .bind(revision)
        .bind(request)
        .bind(inputs.len() as i64)
        .fetch_one(&mut *tx)
        .await?;
        for (idx, input) in inputs.iter().enumerate() {
            sqlx::query("INSERT INTO cases (job_id, idx, input) VALUES (?, ?, ?)")
                .bind(id)
                .bind(idx as i64)
                .bind(input)
                .execute(&mut *tx)
                .await?;
        }
        tx.commit().await?;
        Ok(id)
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

    /// Cases done of a job.
    pub async fn done_count(&self, job: i64) -> Result<i64, sqlx::Error> {
        let (n,): (i64,) =
            sqlx::query_as("SELECT COUNT(*) FROM cases WHERE job_id = ? AND status = 'done'")
                .bind(job)
                .fetch_one(&self.pool)
                .await?;
        Ok(n)
    }

    /// Leases the oldest runnable case (queued, or leased with an expired lease) to `owner` for
    /// `lease_s` seconds, and marks its job running.
    pub async fn claim(
        &self,
        owner: &str,
        lease_s: f64,
    ) -> Result<Option<LeasedCase>, sqlx::Error> {
        let now = now_s();
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let found: Option<LeasedCase> = sqlx::query_as(
            "SELECT c.id, c.job_id, c.input FROM cases c JOIN jobs j ON j.id = c.job_id \
             WHERE j.status IN ('queued', 'running') \
             AND (c.status = 'queued' OR (c.status = 'leased' AND c.lease_expires < ?)) \
             ORDER BY c.job_id, c.idx LIMIT 1",
        )
        .bind(now)
        .fetch_optional(&mut *tx)
        .await?;
        if let Some(case) = &found {
            sqlx::query("UPDATE cases SET status = 'leased', lease_owner = ?, lease_expires = ? WHERE id = ?")
                .bind(owner)
                .bind(now + lease_s)
                .bind(case.id)
                .execute(&mut *tx)
                .await?;
            sqlx::query(
                "UPDATE jobs SET status = 'running', started_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') \
                 WHERE id = ? AND status = 'queued'",
            )
            .bind(case.job_id)
            .execute(&mut *tx)
            .await?;
        }
        tx.commit().await?;
        Ok(found)
    }

    /// Stores a case's result once (a second completion of the same case changes nothing) and
    /// closes the job when its last case is in. Returns whether this call stored it.
    pub async fn complete(
        &self,
        case: i64,
        result: &str,
        series: &[u8],
    ) -> Result<bool, sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let stored = sqlx::query(
            "UPDATE cases SET status = 'done', result = ?, series = ?, lease_owner = NULL, lease_expires = NULL, \
             finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ? AND status != 'done'",
        )
        .bind(result)
        .bind(series)
        .bind(case)
        .execute(&mut *tx)
        .await?
        .rows_affected()
            == 1;
        sqlx::query(
            "UPDATE jobs SET status = 'done', finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') \
             WHERE id = (SELECT job_id FROM cases WHERE id = ?) AND status = 'running' \
             AND NOT EXISTS (SELECT 1 FROM cases WHERE job_id = jobs.id AND status != 'done')",
        )
        .bind(case)
        .execute(&mut *tx)
        .await?;
        tx.commit().await?;
        Ok(stored)
    }

    /// Hands back the cases leased by embedded workers of an earlier server process (it is gone:
    /// one server owns the file), so a restarted server resumes them at once instead of waiting
    /// for their leases to expire. Returns how many.
    pub async fn release_leases_of_other_processes(
        &self,
        own_prefix: &str,
    ) -> Result<u64, sqlx::Error> {
        let done = sqlx::query(
            "UPDATE cases SET status = 'queued', lease_owner = NULL, lease_expires = NULL \
             WHERE status = 'leased' AND lease_owner LIKE 'embedded-%' AND lease_owner NOT LIKE ? || '%'",
        )
        .bind(own_prefix)
        .execute(&self.pool)
        .await?;
        Ok(done.rows_affected())
    }

    /// Cancels a job: its unfinished cases are no longer handed out. False when it had ended.
    pub async fn cancel_job(&self, job: i64) -> Result<bool, sqlx::Error> {
        let changed = sqlx::query(
            "UPDATE jobs SET status = 'cancelled', finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') \
             WHERE id = ? AND status IN ('queued', 'running')",
        )
        .bind(job)
        .execute(&self.pool)
        .await?
        .rows_affected();
        Ok(changed == 1)
    }

    /// Marks a job failed (a case could not run).
    pub async fn fail_job(&self, job: i64) -> Result<(), sqlx::Error> {
        sqlx::query("UPDATE jobs SET status = 'failed', finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ? AND status IN ('queued', 'running')")
            .bind(job)
            .execute(&self.pool)
            .await?;
        Ok(())
    }

    /// Every finished case of a job, in case order.
    pub async fn results(&self, job: i64) -> Result<Vec<CaseRow>, sqlx::Error> {
        sqlx::query_as(
            "SELECT idx, result, finished_at FROM cases WHERE job_id = ? AND status = 'done' ORDER BY idx",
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
