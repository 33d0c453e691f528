//! The store itself: the SQLite pool, opened with the migrations applied.

use std::path::Path;
use std::str::FromStr;
use std::time::Duration;

use sqlx::sqlite::{
    SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions, SqliteSynchronous,
};

#[derive(Clone, Debug)]
pub struct Store {
    /// Reads, and the writes that are not the queue's.
    pub(super) pool: SqlitePool,
    /// The queue's writes (leases, results, a job's creation and end) on one connection: its
    /// page cache stays warm. SQLite empties a connection's cache whenever another connection
    /// wrote since its last transaction, and a pool hands its connections out in turn, so
    /// batches spread over eight connections read their index pages from the OS at every
    /// commit (`docs/benchmarks.md`, coordinator throughput).
    pub(super) writer: SqlitePool,
}

/// SQLite's current time as the API prints timestamps.
pub(super) const NOW: &str = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

/// Unix seconds (lease expiries).
pub(super) fn now_s() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64())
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
            .foreign_keys(true)
            // a checkpoint (two fsyncs) every 4,000 pages of WAL, not every 1,000
            .pragma("wal_autocheckpoint", "4000");
        let pool = SqlitePoolOptions::new()
            .max_connections(8)
            .connect_with(options.clone())
            .await?;
        sqlx::migrate!("../migrations").run(&pool).await?;
        // the writer's page cache 32 MB (SQLite's default, which the 8 readers keep, is 2 MB):
        // a batch touches pages all over the results' and the done cases' hash indexes, which a
        // small cache reads again from the OS at every batch; 32 MB on every reader as well had
        // the server at 300 MB under the load test
        let writer = SqlitePoolOptions::new()
            .max_connections(1)
            .connect_with(options.pragma("cache_size", "-32768"))
            .await?;
        let store = Store { pool, writer };
        store.seed_builtins().await?;
        Ok(store)
    }

    /// Whether the database answers.
    pub async fn ping(&self) -> Result<(), sqlx::Error> {
        sqlx::query("SELECT 1")
            .execute(&self.pool)
            .await
            .map(|_| ())
    }

    pub async fn close(&self) {
        self.writer.close().await;
        self.pool.close().await;
    }
}
