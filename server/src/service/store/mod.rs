//! The SQLite store (sqlx, migrations from `migrations/`, WAL), one file per concern: vessels,
//! jobs (with their finished cases), the queue of cases, the cache of Level 1 results, uploaded
//! hindcasts. SQL only
//! with bound parameters. `Store` and its pool are `db.rs`; the other files add its methods.

mod backup;
mod db;
mod hindcasts;
mod jobs;
mod level1;
mod queue;
mod retention;
mod vessels;

pub use backup::{BackupStats, backup};
pub use db::Store;
pub use hindcasts::{HindcastRow, NewHindcast};
pub use jobs::{CaseRow, JobRow, NewJob, RoundOutcome, SeriesRow};
pub use level1::NewLevel1;
pub use queue::{Batch, BatchOutcome, Completion, LeasedCase};
pub use retention::Purged;
pub use vessels::VesselRevision;

/// Runs a store test's body on a current-thread runtime (the tests of every store file).
#[cfg(test)]
pub(crate) fn block_on<F: std::future::Future>(body: F) -> F::Output {
    tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a test runtime")
        .block_on(body)
}

#[cfg(test)]
mod tests {
    use std::str::FromStr;

    use sqlx::migrate::Migrator;
    use sqlx::sqlite::{SqliteConnectOptions, SqlitePool};

    use super::*;

    /// Migration 0006 rebuilds `jobs`: a database of the migrations before it keeps every job
    /// and case (dropping the old table must not cascade), and then takes Level 3 jobs.
    #[test]
    fn the_jobs_rebuild_keeps_every_case_and_admits_level3() {
        block_on(async {
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("old.sqlite");
            let all = sqlx::migrate!("../migrations");
            let before = Migrator {
                migrations: std::borrow::Cow::Owned(
                    all.iter().filter(|m| m.version < 6).cloned().collect(),
                ),
                ..Migrator::DEFAULT
            };
            let options = SqliteConnectOptions::from_str(&format!("sqlite://{}", path.display()))
                .unwrap()
                .create_if_missing(true)
                .foreign_keys(true);
            let pool = SqlitePool::connect_with(options).await.unwrap();
            before.run(&pool).await.unwrap();
            for sql in [
                "INSERT INTO vessels (name, revision, definition) VALUES ('v', 1, '{}')",
                "INSERT INTO jobs (kind, vessel, revision, request, total, done) \
                 VALUES ('sweep', 'v', 1, '{}', 2, 1)",
                "INSERT INTO cases (job_id, idx, input, status, result) VALUES (1, 0, '{}', 'done', '1')",
                "INSERT INTO cases (job_id, idx, input) VALUES (1, 1, '{}')",
            ] {
                sqlx::query(sql).execute(&pool).await.unwrap();
            }
            let refused = sqlx::query(
                "INSERT INTO jobs (kind, vessel, revision, request, total) VALUES ('level3', 'v', 1, '{}', 1)",
            )
            .execute(&pool)
            .await;
            assert!(refused.is_err(), "0002's CHECK knows no level3");
            pool.close().await;

            let store = Store::open(&path).await.unwrap();
            let (cases, done): (i64, i64) =
                sqlx::query_as("SELECT COUNT(*), (SELECT done FROM jobs WHERE id = 1) FROM cases")
                    .fetch_one(&store.pool)
                    .await
                    .unwrap();
            assert_eq!((cases, done), (2, 1), "the job and its cases survive");
            let broken: Vec<(String, i64, String, i64)> =
                sqlx::query_as("PRAGMA foreign_key_check")
                    .fetch_all(&store.pool)
                    .await
                    .unwrap();
            assert!(broken.is_empty(), "{broken:?}");
            sqlx::query(
                "INSERT INTO jobs (kind, vessel, revision, request, total) VALUES ('level3', 'v', 1, '{}', 1)",
            )
            .execute(&store.pool)
            .await
            .unwrap();
            sqlx::query("DELETE FROM jobs WHERE id = 1")
                .execute(&store.pool)
                .await
                .unwrap();
            let (left,): (i64,) = sqlx::query_as("SELECT COUNT(*) FROM cases")
                .fetch_one(&store.pool)
                .await
                .unwrap();
            assert_eq!(left, 0, "cases still cascade with their job");
        });
    }
}
