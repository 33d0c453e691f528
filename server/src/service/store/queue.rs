//! The durable queue of cases: leases to workers (renewed while they run, handed back when they
//! stop or vanish, requeued when they expire) and results stored once per case.

use std::sync::Arc;

use dpcap_worker::protocol::merge_objects;

use super::db::{NOW, Store, now_s};
use crate::service::status::{JobKind, JobStatus};

/// A leased case for a worker.
#[derive(Debug, Clone)]
pub struct LeasedCase {
    pub id: i64,
    pub job_id: i64,
    /// The case's own fields (a JSON object); the work item is them joined with `base`.
    pub input: String,
    /// The fields every work item of its job shares (a JSON object; None for jobs stored
    /// before 0003, whose `input` is the whole item), read once per job and claim.
    pub base: Option<Arc<str>>,
    /// Whether its time series is stored (scenario jobs), or recomputed on demand (the cases
    /// of sweeps and Level 3 studies: `Store::series`).
    pub keep_series: bool,
}

impl LeasedCase {
    /// The whole work item as JSON.
    pub fn work(&self) -> String {
        merge_objects(self.base.as_deref(), &self.input)
    }
}

#[derive(sqlx::FromRow)]
struct ClaimedRow {
    id: i64,
    job_id: i64,
    idx: i64,
    input: String,
}

/// A worker's result for a case.
pub struct Completion<'a> {
    pub case: i64,
    pub result: &'a str,
    /// The series blob (empty: none kept).
    pub series: &'a [u8],
    /// When it started on its worker, Unix s by the worker's clock.
    pub started_s: Option<f64>,
}

/// A batch of one worker's outcomes.
pub struct Batch<'a> {
    pub worker: &'a str,
    pub model_version: &'a str,
    pub done: Vec<Completion<'a>>,
    /// Cases that could not run, with the reason: their jobs fail.
    pub failed: Vec<(i64, &'a str)>,
}

/// What a batch's transaction did.
#[derive(Debug, Default)]
pub struct BatchOutcome {
    pub stored: usize,
    /// Results of cases done already: counted on the case, not stored.
    pub duplicates: usize,
    pub leased: Vec<LeasedCase>,
    /// Jobs this batch finished.
    pub jobs_done: usize,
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
        let mut tx = self.writer.begin_with("BEGIN IMMEDIATE").await?;
        let leased = claim_in(&mut tx, owner, max, lease_s).await?;
        tx.commit().await?;
        Ok(leased)
    }

    /// Stores a batch of results (each once: a second completion of a case changes nothing
    /// but its delivery count; a result by content once, whatever cases share it), fails the
    /// jobs of cases that could not run, closes jobs whose last case is in, and leases the
    /// worker's next `next` cases: one transaction, one commit.
    pub async fn complete_batch(
        &self,
        batch: &Batch<'_>,
        next: usize,
        lease_s: f64,
    ) -> Result<BatchOutcome, sqlx::Error> {
        let mut tx = self.writer.begin_with("BEGIN IMMEDIATE").await?;
        let mut outcome = BatchOutcome::default();
        let stored = complete_all_in(&mut tx, batch).await?;
        outcome.stored = stored.len();
        outcome.duplicates = batch.done.len() - stored.len();
        let mut finished_per_job: Vec<(i64, i64)> = vec![];
        for &(_, job) in &stored {
            match finished_per_job.iter_mut().find(|(j, _)| *j == job) {
                Some((_, n)) => *n += 1,
                None => finished_per_job.push((job, 1)),
            }
        }
        for (job, n) in finished_per_job {
            outcome.jobs_done += count_done_in(&mut tx, job, n).await?;
        }
        for (case, message) in &batch.failed {
            fail_case_in(&mut tx, *case, message).await?;
        }
        outcome.leased = claim_in(&mut tx, batch.worker, next, lease_s).await?;
        tx.commit().await?;
        Ok(outcome)
    }

    /// Puts cases whose lease expired (a worker that hangs with its session alive) back in the
    /// queue. Returns how many.
    pub async fn requeue_expired(&self) -> Result<u64, sqlx::Error> {
        let done = sqlx::query(
            "UPDATE cases SET status = 'queued', lease_owner = NULL, lease_expires = NULL \
             WHERE status = 'leased' AND lease_expires < ?",
        )
        .bind(now_s())
        .execute(&self.writer)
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
        .execute(&self.writer)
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
        .execute(&self.writer)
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
        .execute(&self.writer)
        .await?;
        Ok(done.rows_affected())
    }

    /// Marks the job of a case failed (the case could not run), with the reason; the case
    /// goes back to the queue of its (now ended) job, leased by nobody.
    pub async fn fail_case(&self, case: i64, message: &str) -> Result<(), sqlx::Error> {
        let mut tx = self.writer.begin_with("BEGIN IMMEDIATE").await?;
        fail_case_in(&mut tx, case, message).await?;
        tx.commit().await?;
        Ok(())
    }
}

async fn fail_case_in(
    tx: &mut sqlx::SqliteConnection,
    case: i64,
    message: &str,
) -> Result<(), sqlx::Error> {
    let job: Option<(i64,)> = sqlx::query_as("SELECT job_id FROM cases WHERE id = ?")
        .bind(case)
        .fetch_optional(&mut *tx)
        .await?;
    if let Some((job,)) = job {
        fail_job_in(&mut *tx, job, message).await?;
    }
    sqlx::query(
        "UPDATE cases SET status = 'queued', lease_owner = NULL, lease_expires = NULL \
         WHERE id = ? AND status = 'leased'",
    )
    .bind(case)
    .execute(&mut *tx)
    .await?;
    Ok(())
}

/// Fails a job that has not ended, with the reason.
pub(super) async fn fail_job_in(
    conn: &mut sqlx::SqliteConnection,
    job: i64,
    message: &str,
) -> Result<(), sqlx::Error> {
    sqlx::query(sqlx::AssertSqlSafe(format!(
        "UPDATE jobs SET status = 'failed', error = ?, finished_at = {NOW} \
         WHERE id = ? AND status IN ('queued', 'running')"
    )))
    .bind(message)
    .bind(job)
    .execute(conn)
    .await?;
    Ok(())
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
    // one statement leases them. Few jobs are active; per job the (status, job_id, idx) index
    // yields its queued cases in order. CROSS JOIN keeps jobs the outer loop: with a plain
    // JOIN SQLite's planner walks every queued case (of every job) and sorts them all for
    // each claim, O(queued) per batch
    let mut found: Vec<ClaimedRow> = sqlx::query_as(
        "UPDATE cases SET status = 'leased', lease_owner = ?1, lease_expires = ?2, \
         attempts = attempts + 1 \
         WHERE id IN (SELECT c.id FROM jobs j \
           CROSS JOIN cases c ON c.job_id = j.id AND c.status = 'queued' \
           WHERE j.status IN ('queued', 'running') ORDER BY j.id, c.idx LIMIT ?3) \
         RETURNING id, job_id, idx, input",
    )
    .bind(owner)
    .bind(now_s() + lease_s)
    .bind(max as i64)
    .fetch_all(&mut *tx)
    .await?;
    // RETURNING's order is SQLite's: the queue's is oldest job first, then the case's index
    found.sort_unstable_by_key(|c| (c.job_id, c.idx));
    // per job once: its kind, its shared fields (the vessel: kilobytes), and the start of
    // one that was queued
    let mut jobs: Vec<(i64, bool, Option<Arc<str>>)> = vec![];
    let mut leased = Vec::with_capacity(found.len());
    for r in found {
        if jobs.last().is_none_or(|(job, _, _)| *job != r.job_id) {
            let (kind, status, base): (JobKind, JobStatus, Option<String>) =
                sqlx::query_as("SELECT kind, status, work_base FROM jobs WHERE id = ?")
                    .bind(r.job_id)
                    .fetch_one(&mut *tx)
                    .await?;
            if status == JobStatus::Queued {
                sqlx::query(sqlx::AssertSqlSafe(format!(
                    "UPDATE jobs SET status = 'running', started_at = {NOW} \
                     WHERE id = ? AND status = 'queued'"
                )))
                .bind(r.job_id)
                .execute(&mut *tx)
                .await?;
            }
            jobs.push((r.job_id, kind == JobKind::Scenario, base.map(Arc::from)));
        }
        // sorted by job: the last one read is this case's
        let Some((_, keep_series, base)) = jobs.last() else {
            continue;
        };
        leased.push(LeasedCase {
            id: r.id,
            job_id: r.job_id,
            base: base.clone(),
            input: r.input,
            keep_series: *keep_series,
        });
    }
    Ok(leased)
}

/// The results of `Store::complete_batch`, inside its transaction, a few statements for the
/// whole batch: every case not done yet is done now (the first copy of it in the batch), the
/// others count a delivery each (duplicates); a stored result goes to `results`, keyed by the
/// case's input hash (cases from before hashes keep theirs on the case). Returns the (case,
/// job) of each result this stored.
async fn complete_all_in(
    tx: &mut sqlx::SqliteConnection,
    batch: &Batch<'_>,
) -> Result<Vec<(i64, i64)>, sqlx::Error> {
    if batch.done.is_empty() {
        return Ok(vec![]);
    }
    // [case, summary, series as hex or null, start or null] of each case's first copy in the
    // batch, in order
    let mut seen = std::collections::HashSet::with_capacity(batch.done.len());
    let mut large = vec![];
    let mut items = String::with_capacity(batch.done.len() * 256);
    items.push('[');
    for done in &batch.done {
        if !seen.insert(done.case) {
            continue;
        }
        if items.len() > 1 {
            items.push(',');
        }
        // a large result is bound on its own below: inside the array it would be escaped
        // into it, parsed by SQLite with the whole array and taken out again (a Level 1
        // variant's 54 kB, `docs/benchmarks.md`)
        let inline = done.result.len() + done.series.len() <= INLINE_MAX;
        if !inline {
            large.push(done);
        }
        let series = (inline && !done.series.is_empty()).then(|| hex::encode(done.series));
        let result = inline.then_some(done.result);
        let item = serde_json::to_string(&(done.case, result, series, done.started_s))
            .map_err(|e| sqlx::Error::Protocol(e.to_string()))?;
        items.push_str(&item);
    }
    items.push(']');
    let stored: Vec<(i64, i64, bool)> = sqlx::query_as(sqlx::AssertSqlSafe(format!(
        "UPDATE cases SET status = 'done', worker = ?1, deliveries = deliveries + 1, \
         lease_owner = NULL, lease_expires = NULL, finished_at = {NOW}, started_at = d.value ->> 3, \
         result = IIF(input_hash IS NULL, d.value ->> 1, NULL), \
         series = IIF(input_hash IS NULL, unhex(d.value ->> 2), NULL), \
         model_version = IIF(input_hash IS NULL, ?2, NULL) \
         FROM json_each(?3) d WHERE cases.id = d.value ->> 0 AND cases.status != 'done' \
         RETURNING cases.id, cases.job_id, cases.input_hash IS NULL"
    )))
    .bind(batch.worker)
    .bind(batch.model_version)
    .bind(&items)
    .fetch_all(&mut *tx)
    .await?;
    store_large_in(&mut *tx, batch, &large, &stored).await?;
    let stored: Vec<(i64, i64)> = stored.into_iter().map(|(c, j, _)| (c, j)).collect();
    // every copy not stored is a delivery of a case done already
    let stored_ids: std::collections::HashSet<i64> = stored.iter().map(|(c, _)| *c).collect();
    let mut first = std::collections::HashSet::with_capacity(stored.len());
    let duplicates: Vec<i64> = batch
        .done
        .iter()
        .map(|d| d.case)
        .filter(|c| !(stored_ids.contains(c) && first.insert(*c)))
        .collect();
    if !duplicates.is_empty() {
        sqlx::query(
            "UPDATE cases SET deliveries = deliveries + \
             (SELECT COUNT(*) FROM json_each(?1) d WHERE d.value = cases.id) \
             WHERE id IN (SELECT value FROM json_each(?1))",
        )
        .bind(serde_json::json!(duplicates).to_string())
        .execute(&mut *tx)
        .await?;
    }
    if !stored.is_empty() {
        // another case with the same input may have stored it first: the same bytes; within
        // the batch the first case of a hash gives the row
        sqlx::query(
            "INSERT INTO results (input_hash, model_version, summary, series, case_id, worker) \
             SELECT c.input_hash, ?1, d.value ->> 1, unhex(d.value ->> 2), c.id, ?2 \
             FROM json_each(?3) d JOIN cases c ON c.id = d.value ->> 0 \
             WHERE c.input_hash IS NOT NULL AND d.value ->> 1 IS NOT NULL \
             AND c.id IN (SELECT value FROM json_each(?4)) \
             ORDER BY d.key \
             ON CONFLICT (input_hash) DO NOTHING",
        )
        .bind(batch.model_version)
        .bind(batch.worker)
        .bind(&items)
        .bind(serde_json::json!(stored.iter().map(|(c, _)| *c).collect::<Vec<_>>()).to_string())
        .execute(&mut *tx)
        .await?;
    }
    Ok(stored)
}

/// Results above this many bytes (summary and series) are bound as parameters of their own
/// statement, not carried inside the batch's JSON array.
const INLINE_MAX: usize = 4096;

/// The large results (each case's first copy in the batch, in its order) of the cases the
/// batch stored (`stored`: case, job, and whether the case predates content hashes), one
/// statement each: into `results`, or onto the case itself for a case without a hash.
async fn store_large_in(
    tx: &mut sqlx::SqliteConnection,
    batch: &Batch<'_>,
    large: &[&Completion<'_>],
    stored: &[(i64, i64, bool)],
) -> Result<(), sqlx::Error> {
    if large.is_empty() {
        return Ok(());
    }
    let unhashed: std::collections::HashMap<i64, bool> = stored
        .iter()
        .map(|&(case, _, unhashed)| (case, unhashed))
        .collect();
    for done in large {
        let case = done.case;
        // a copy of a case done already is only counted
        let Some(&unhashed) = unhashed.get(&case) else {
            continue;
        };
        let series = (!done.series.is_empty()).then_some(done.series);
        let query = if unhashed {
            sqlx::query(
                "UPDATE cases SET result = ?1, series = ?2, model_version = ?3 WHERE id = ?4",
            )
            .bind(done.result)
            .bind(series)
            .bind(batch.model_version)
            .bind(case)
        } else {
            sqlx::query(
                "INSERT INTO results (input_hash, model_version, summary, series, case_id, worker) \
                 SELECT input_hash, ?1, ?2, ?3, id, ?4 FROM cases \
                 WHERE id = ?5 AND input_hash IS NOT NULL \
                 ON CONFLICT (input_hash) DO NOTHING",
            )
            .bind(batch.model_version)
            .bind(done.result)
            .bind(series)
            .bind(batch.worker)
            .bind(case)
        };
        query.execute(&mut *tx).await?;
    }
    Ok(())
}

/// Counts `n` more finished cases on a job and closes it when they are all in (unless a round
/// may follow: the round planner closes it). Returns 1 when this closed it.
async fn count_done_in(
    tx: &mut sqlx::SqliteConnection,
    job: i64,
    n: i64,
) -> Result<usize, sqlx::Error> {
    let closed: Option<(i64,)> = sqlx::query_as(sqlx::AssertSqlSafe(format!(
        "UPDATE jobs SET done = done + ?1, \
         status = CASE WHEN done + ?1 >= total AND status = 'running' AND rounds_open = 0 THEN 'done' ELSE status END, \
         finished_at = CASE WHEN done + ?1 >= total AND status = 'running' AND rounds_open = 0 THEN {NOW} ELSE finished_at END \
         WHERE id = ?2 RETURNING status = 'done'"
    )))
    .bind(n)
    .bind(job)
    .fetch_optional(&mut *tx)
    .await?;
    Ok(usize::from(closed.is_some_and(|(d,)| d != 0)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::service::store::NewJob;

    async fn number(store: &Store, sql: &str) -> i64 {
        let (n,): (i64,) = sqlx::query_as(sqlx::AssertSqlSafe(sql.to_string()))
            .fetch_one(&store.pool)
            .await
            .unwrap();
        n
    }

    /// A job of `kind` whose cases, `{"i": index}` each, have these input hashes.
    async fn job_of(store: &Store, kind: JobKind, hashes: &[&str]) -> i64 {
        let cases: Vec<(String, String)> = hashes
            .iter()
            .enumerate()
            .map(|(i, hash)| (format!("{{\"i\":{i}}}"), hash.to_string()))
            .collect();
        let work_base = match kind {
            JobKind::Scenario => "{\"kind\":\"scenario\"}",
            _ => "{\"kind\":\"case\"}",
        };
        let job = NewJob {
            kind,
            vessel: "tug-model",
            revision: 1,
            request: "{}",
            work_base,
            cases: &cases,
            rerun_of: None,
            rounds_open: false,
        };
        store.create_job(&job).await.unwrap().0
    }

    /// A large result (a Level 1 variant's report) is bound on its own, outside the batch's
    /// array, under the same rules: the first copy of a case stored, a hash's first case gives
    /// the row, every other copy a delivery; beside it, small results go in the array.
    #[test]
    fn large_results_keep_the_batch_rules() {
        crate::service::store::block_on(async {
            let dir = tempfile::tempdir().unwrap();
            let store = Store::open(&dir.path().join("db.sqlite")).await.unwrap();
            let id = job_of(&store, JobKind::Scenario, &["hL", "hL", "hs"]).await;
            let ids: Vec<i64> = store
                .claim("w", 10, 60.0)
                .await
                .unwrap()
                .iter()
                .map(|l| l.id)
                .collect();
            let big = |tag: &str| format!("{{\"r\":\"{tag}{}\"}}", "x".repeat(60_000));
            let (first, second) = (big("first"), big("second"));
            let series = vec![7u8; 5000];
            fn done<'a>(case: i64, result: &'a str, series: &'a [u8]) -> Completion<'a> {
                Completion {
                    case,
                    result,
                    series,
                    started_s: Some(1.0),
                }
            }
            let (first, second, series) = (first.as_str(), second.as_str(), series.as_slice());
            let batch = Batch {
                worker: "w",
                model_version: "m",
                done: vec![
                    done(ids[0], first, series),
                    done(ids[0], second, b""),
                    done(ids[1], second, b""),
                    done(ids[2], "{\"r\":2}", b""),
                ],
                failed: vec![],
            };
            let outcome = store.complete_batch(&batch, 0, 60.0).await.unwrap();
            assert_eq!(
                (outcome.stored, outcome.duplicates, outcome.jobs_done),
                (3, 1, 1)
            );
            let (summary, stored_series, from): (String, Option<Vec<u8>>, i64) = sqlx::query_as(
                "SELECT summary, series, case_id FROM results WHERE input_hash = 'hL'",
            )
            .fetch_one(&store.pool)
            .await
            .unwrap();
            assert_eq!((summary.as_str(), from), (first, ids[0]));
            assert_eq!(stored_series.as_deref(), Some(series));
            assert_eq!(number(&store, "SELECT COUNT(*) FROM results").await, 2);
            assert_eq!(
                number(
                    &store,
                    &format!("SELECT deliveries FROM cases WHERE id = {}", ids[0])
                )
                .await,
                2
            );
            let rows = store.results(id).await.unwrap();
            let results: Vec<&str> = rows.iter().filter_map(|r| r.result.as_deref()).collect();
            assert_eq!(results, [first, first, "{\"r\":2}"]);
        });
    }

    /// A large result of a case without a content hash (older than hashes) goes onto the case
    /// itself, as a small one does, and into no `results` row.
    #[test]
    fn a_large_result_of_a_case_without_a_hash_is_kept_on_the_case() {
        crate::service::store::block_on(async {
            let dir = tempfile::tempdir().unwrap();
            let store = Store::open(&dir.path().join("db.sqlite")).await.unwrap();
            job_of(&store, JobKind::Scenario, &["h0"]).await;
            sqlx::query("UPDATE cases SET input_hash = NULL")
                .execute(&store.pool)
                .await
                .unwrap();
            let case = store.claim("w", 10, 60.0).await.unwrap()[0].id;
            let big = format!("{{\"r\":\"{}\"}}", "x".repeat(60_000));
            let series = vec![3u8; 100];
            let batch = Batch {
                worker: "w",
                model_version: "m",
                done: vec![Completion {
                    case,
                    result: &big,
                    series: &series,
                    started_s: None,
                }],
                failed: vec![],
            };
            let outcome = store.complete_batch(&batch, 0, 60.0).await.unwrap();
            assert_eq!((outcome.stored, outcome.duplicates), (1, 0));
            let (result, kept, version): (String, Vec<u8>, String) =
                sqlx::query_as("SELECT result, series, model_version FROM cases WHERE id = ?")
                    .bind(case)
                    .fetch_one(&store.pool)
                    .await
                    .unwrap();
            assert_eq!(
                (result.as_str(), kept, version.as_str()),
                (big.as_str(), series, "m")
            );
            assert_eq!(number(&store, "SELECT COUNT(*) FROM results").await, 0);
        });
    }

    /// The set-based batch keeps the per-case rules: a case's first copy in a batch is stored,
    /// every other copy (in the batch or later) counts a delivery; two cases of one input hash
    /// store one result row, the first case's; the job ends with its last case.
    #[test]
    fn a_batch_stores_each_case_once_and_counts_every_copy() {
        crate::service::store::block_on(async {
            let dir = tempfile::tempdir().unwrap();
            let store = Store::open(&dir.path().join("db.sqlite")).await.unwrap();
            let id = job_of(&store, JobKind::Sweep, &["h0", "h1", "h1", "h3"]).await;
            let leased = store.claim("w", 10, 60.0).await.unwrap();
            assert_eq!(leased.len(), 4);
            assert_eq!(leased[1].work(), "{\"kind\":\"case\",\"i\":1}");
            let ids: Vec<i64> = leased.iter().map(|l| l.id).collect();
            let done = |case, result| Completion {
                case,
                result,
                series: b"",
                started_s: None,
            };
            let batch = Batch {
                worker: "w",
                model_version: "m",
                done: vec![
                    done(ids[0], "{\"r\":0}"),
                    done(ids[1], "{\"r\":1}"),
                    done(ids[0], "{\"r\":\"again\"}"),
                    done(ids[2], "{\"r\":2}"),
                ],
                failed: vec![],
            };
            let outcome = store.complete_batch(&batch, 0, 60.0).await.unwrap();
            assert_eq!(
                (outcome.stored, outcome.duplicates, outcome.jobs_done),
                (3, 1, 0)
            );
            let deliveries = |case: i64| {
                let store = store.clone();
                async move {
                    number(
                        &store,
                        &format!("SELECT deliveries FROM cases WHERE id = {case}"),
                    )
                    .await
                }
            };
            assert_eq!(deliveries(ids[0]).await, 2);
            assert_eq!(deliveries(ids[1]).await, 1);
            assert_eq!(number(&store, "SELECT COUNT(*) FROM results").await, 2);
            let (summary, from): (String, i64) =
                sqlx::query_as("SELECT summary, case_id FROM results WHERE input_hash = 'h1'")
                    .fetch_one(&store.pool)
                    .await
                    .unwrap();
            assert_eq!((summary.as_str(), from), ("{\"r\":1}", ids[1]));
            let (summary,): (String,) =
                sqlx::query_as("SELECT summary FROM results WHERE input_hash = 'h0'")
                    .fetch_one(&store.pool)
                    .await
                    .unwrap();
            assert_eq!(summary, "{\"r\":0}", "the first copy is the one stored");
            assert_eq!(store.job(id).await.unwrap().unwrap().done, 3);

            // the last case, and a late copy of a stored one: the job ends, the copy counts
            let batch = Batch {
                worker: "w",
                model_version: "m",
                done: vec![done(ids[3], "{\"r\":3}"), done(ids[1], "{\"r\":1}")],
                failed: vec![],
            };
            let outcome = store.complete_batch(&batch, 0, 60.0).await.unwrap();
            assert_eq!(
                (outcome.stored, outcome.duplicates, outcome.jobs_done),
                (1, 1, 1)
            );
            assert_eq!(deliveries(ids[1]).await, 2);
            let job = store.job(id).await.unwrap().unwrap();
            assert_eq!((job.done, job.status), (4, JobStatus::Done));
            let rows = store.results(id).await.unwrap();
            let results: Vec<&str> = rows.iter().filter_map(|r| r.result.as_deref()).collect();
            assert_eq!(
                results,
                ["{\"r\":0}", "{\"r\":1}", "{\"r\":1}", "{\"r\":3}"]
            );
        });
    }
}
