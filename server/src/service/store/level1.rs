//! The cache of DNV-ST-0111 Level 1 results, by content hash (`migrations/0005_level1_cache.sql`).

use super::db::Store;

/// A result to keep.
pub struct NewLevel1<'a> {
    pub content_hash: &'a str,
    pub model_version: &'a str,
    pub vessel: &'a str,
    pub edition: &'a str,
    pub report: &'a str,
}

impl Store {
    /// The stored report (JSON) of this content hash, if it was computed before.
    pub async fn level1_result(&self, content_hash: &str) -> Result<Option<String>, sqlx::Error> {
        let row: Option<(String,)> =
            sqlx::query_as("SELECT report FROM level1_results WHERE content_hash = ?")
                .bind(content_hash)
                .fetch_optional(&self.pool)
                .await?;
        Ok(row.map(|r| r.0))
    }

    /// Keeps a result; a second copy of the same hash (two requests computing it at once) is
    /// ignored: the same inputs give the same report.
    pub async fn store_level1_result(&self, new: &NewLevel1<'_>) -> Result<(), sqlx::Error> {
        sqlx::query(
            "INSERT OR IGNORE INTO level1_results (content_hash, model_version, vessel, edition, report) \
             VALUES (?, ?, ?, ?, ?)",
        )
        .bind(new.content_hash)
        .bind(new.model_version)
        .bind(new.vessel)
        .bind(new.edition)
        .bind(new.report)
        .execute(&self.pool)
        .await?;
        Ok(())
    }
}
