//! What the database keeps, and for how long: deleting a job deletes the results only it
//! referenced; series of jobs finished long ago are dropped (they are computed again on demand
//! while the model that computed them runs: `series::case_series`).

use super::db::Store;

/// What deleting a job removed.
#[derive(Debug, Clone, Copy, Default, serde::Serialize, utoipa::ToSchema)]
pub struct Purged {
    /// The job deleted.
    pub id: i64,
    pub cases: i64,
    /// Results no other job referenced, deleted with it.
    pub results: i64,
    /// Bytes of summaries and series those results held.
    pub result_bytes: i64,
}

impl Store {
    /// Deletes a job, its cases and every result no other job's finished case references, in
    /// one transaction (a queued case of another job with that input computes it again). Jobs rerunning it keep their results and lose only the link. None when
    /// there is no such job.
    pub async fn delete_job(&self, job: i64) -> Result<Option<Purged>, sqlx::Error> {
        let mut tx = self.pool.begin_with("BEGIN IMMEDIATE").await?;
        let found: Option<(i64,)> = sqlx::query_as("SELECT id FROM jobs WHERE id = ?")
            .bind(job)
            .fetch_optional(&mut *tx)
            .await?;
        if found.is_none() {
            return Ok(None);
        }
        let only_here = "FROM results WHERE input_hash IN (SELECT input_hash FROM cases WHERE job_id = ?1) \
             AND NOT EXISTS (SELECT 1 FROM cases o WHERE o.input_hash = results.input_hash AND o.job_id != ?1 \
             AND o.status = 'done')";
        let (results, result_bytes): (i64, i64) = sqlx::query_as(sqlx::AssertSqlSafe(format!(
            "SELECT COUNT(*), COALESCE(SUM(LENGTH(summary) + COALESCE(LENGTH(series), 0)), 0) {only_here}"
        )))
        .bind(job)
        .fetch_one(&mut *tx)
        .await?;
        sqlx::query(sqlx::AssertSqlSafe(format!("DELETE {only_here}")))
            .bind(job)
            .execute(&mut *tx)
            .await?;
        sqlx::query("UPDATE jobs SET rerun_of = NULL WHERE rerun_of = ?")
            .bind(job)
            .execute(&mut *tx)
            .await?;
        let cases = sqlx::query("DELETE FROM cases WHERE job_id = ?")
            .bind(job)
            .execute(&mut *tx)
            .await?
            .rows_affected() as i64;
        sqlx::query("DELETE FROM jobs WHERE id = ?")
            .bind(job)
            .execute(&mut *tx)
            .await?;
        tx.commit().await?;
        Ok(Some(Purged {
            id: job,
            cases,
            results,
            result_bytes,
        }))
    }

    /// Drops the stored series of results whose every referencing job ended more than `days`
    /// ago. Returns how many were dropped.
    pub async fn drop_old_series(&self, days: f64) -> Result<u64, sqlx::Error> {
        let done = sqlx::query(
            "UPDATE results SET series = NULL WHERE series IS NOT NULL AND input_hash IN \
             (SELECT c.input_hash FROM cases c JOIN jobs j ON j.id = c.job_id \
              WHERE c.input_hash IS NOT NULL GROUP BY c.input_hash \
              HAVING MAX(COALESCE(j.finished_at, '9999')) < strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?))",
        )
        .bind(format!("-{} seconds", (days * 86_400.0).round() as i64))
        .execute(&self.pool)
        .await?;
        Ok(done.rows_affected())
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Batch, Completion, NewJob};
    use super::*;
    use crate::service::status::JobKind;

    fn job<'a>(cases: &'a [(String, String)]) -> NewJob<'a> {
        NewJob {
            kind: JobKind::Scenario,
            vessel: "tug-model",
            revision: 1,
            request: "{}",
            work_base: "{}",
            cases,
            rerun_of: None,
            rounds_open: false,
        }
    }

    async fn count(store: &Store, sql: &str) -> i64 {
        let (n,): (i64,) = sqlx::query_as(sqlx::AssertSqlSafe(sql.to_string()))
            .fetch_one(&store.pool)
            .await
            .unwrap();
        n
    }

    /// A second job with the same inputs writes no result bytes, and deleting jobs deletes a
    /// result only with the last job that references it.
    #[test]
    fn results_are_stored_once_and_go_with_the_last_job_that_references_them() {
        super::super::block_on(async {
            let dir = tempfile::tempdir().unwrap();
            let store = Store::open(&dir.path().join("db.sqlite")).await.unwrap();
            let cases: Vec<(String, String)> = (0..3)
                .map(|i| (format!("{{\"i\":{i}}}"), format!("hash-{i}")))
                .collect();
            let (first, reused) = store.create_job(&job(&cases)).await.unwrap();
            assert_eq!(reused, 0);
            let leased = store.claim("w", 10, 60.0).await.unwrap();
            assert_eq!(leased.len(), 3);
            assert!(
                leased.iter().all(|l| l.keep_series),
                "scenarios keep their series"
            );
            let series = vec![7u8; 1000];
            let batch = Batch {
                worker: "w",
                model_version: "m",
                done: leased
                    .iter()
                    .map(|l| Completion {
                        case: l.id,
                        result: "{\"ok\":true}",
                        series: &series,
                        started_s: None,
                    })
                    .collect(),
                failed: vec![],
            };
            let outcome = store.complete_batch(&batch, 0, 60.0).await.unwrap();
            assert_eq!(
                (outcome.stored, outcome.duplicates, outcome.jobs_done),
                (3, 0, 1)
            );
            // the same batch again (a late copy): counted, not stored
            let again = store.complete_batch(&batch, 0, 60.0).await.unwrap();
            assert_eq!((again.stored, again.duplicates), (0, 3));
            let deliveries = count(&store, "SELECT SUM(deliveries) FROM cases").await;
            assert_eq!(deliveries, 6);

            let bytes = "SELECT SUM(LENGTH(summary) + LENGTH(series)) FROM results";
            let before = count(&store, bytes).await;
            let (second, reused) = store.create_job(&job(&cases)).await.unwrap();
            assert_eq!(reused, 3, "every case reused");
            assert_eq!(
                count(&store, bytes).await,
                before,
                "no result bytes written"
            );
            assert_eq!(count(&store, "SELECT COUNT(*) FROM results").await, 3);
            let inline =
                "SELECT COUNT(*) FROM cases WHERE result IS NOT NULL OR series IS NOT NULL";
            assert_eq!(count(&store, inline).await, 0, "no case holds a copy");
            let rows = store.results(second).await.unwrap();
            assert!(
                rows.iter()
                    .all(|r| r.result.as_deref() == Some("{\"ok\":true}"))
            );
            assert!(rows.iter().all(|r| r.reused_from.is_some()));

            let purged = store.delete_job(first).await.unwrap().unwrap();
            assert_eq!(
                (purged.cases, purged.results),
                (3, 0),
                "the second job keeps them"
            );
            let purged = store.delete_job(second).await.unwrap().unwrap();
            assert_eq!((purged.cases, purged.results), (3, 3));
            assert_eq!(purged.result_bytes, before);
            assert_eq!(count(&store, "SELECT COUNT(*) FROM results").await, 0);
            assert!(store.delete_job(second).await.unwrap().is_none());
        });
    }

    #[test]
    fn series_of_jobs_ended_long_ago_are_dropped_and_their_summaries_kept() {
        super::super::block_on(async {
            let dir = tempfile::tempdir().unwrap();
            let store = Store::open(&dir.path().join("db.sqlite")).await.unwrap();
            let cases = vec![("{}".to_string(), "h".to_string())];
            let (id, _) = store.create_job(&job(&cases)).await.unwrap();
            let leased = store.claim("w", 1, 60.0).await.unwrap();
            let batch = Batch {
                worker: "w",
                model_version: "m",
                done: vec![Completion {
                    case: leased[0].id,
                    result: "{}",
                    series: b"blob",
                    started_s: None,
                }],
                failed: vec![],
            };
            store.complete_batch(&batch, 0, 60.0).await.unwrap();
            assert_eq!(
                store.drop_old_series(1.0).await.unwrap(),
                0,
                "ended just now"
            );
            sqlx::query("UPDATE jobs SET finished_at = '2020-01-01T00:00:00.000Z' WHERE id = ?")
                .bind(id)
                .execute(&store.pool)
                .await
                .unwrap();
            assert_eq!(store.drop_old_series(1.0).await.unwrap(), 1);
            let row = store.series(id, 0).await.unwrap().unwrap();
            assert!(row.series.is_none());
            assert_eq!(row.summary.as_deref(), Some("{}"));
        });
    }
}
