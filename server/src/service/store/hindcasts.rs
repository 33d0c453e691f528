//! Uploaded hindcasts (`migrations/0008_operability.sql`): kept once by the content hash of their
//! bytes and of how they are read; operability jobs reference them by that id.

use super::db::Store;

/// A hindcast to keep: what was uploaded, how it reads, and what reading it found.
pub struct NewHindcast<'a> {
    pub id: &'a str,
    pub name: &'a str,
    pub reading: &'a str,
    pub content: &'a [u8],
    pub summary: &'a str,
}

/// A stored hindcast.
#[derive(Debug, Clone, sqlx::FromRow)]
pub struct HindcastRow {
    pub id: String,
    pub name: String,
    /// `ReadOptions` as JSON.
    pub reading: String,
    pub content: Vec<u8>,
    /// `HindcastSummary` as JSON.
    pub summary: String,
    pub created_at: String,
    /// The content's length, bytes.
    pub bytes: i64,
}

impl Store {
    /// Keeps a hindcast; the same id again (the same bytes read the same way) keeps the first.
    /// Returns whether it was new.
    pub async fn store_hindcast(&self, new: &NewHindcast<'_>) -> Result<bool, sqlx::Error> {
        let done = sqlx::query(
            "INSERT OR IGNORE INTO hindcasts (id, name, reading, content, summary) VALUES (?, ?, ?, ?, ?)",
        )
        .bind(new.id)
        .bind(new.name)
        .bind(new.reading)
        .bind(new.content)
        .bind(new.summary)
        .execute(&self.pool)
        .await?;
        Ok(done.rows_affected() == 1)
    }

    pub async fn hindcast(&self, id: &str) -> Result<Option<HindcastRow>, sqlx::Error> {
        sqlx::query_as(
            "SELECT id, name, reading, content, summary, created_at, length(content) AS bytes \
             FROM hindcasts WHERE id = ?",
        )
        .bind(id)
        .fetch_optional(&self.pool)
        .await
    }

    /// Every hindcast without its bytes (`content` empty), newest first.
    pub async fn hindcasts(&self) -> Result<Vec<HindcastRow>, sqlx::Error> {
        sqlx::query_as(
            "SELECT id, name, reading, X'' AS content, summary, created_at, length(content) AS bytes \
             FROM hindcasts \
             ORDER BY created_at DESC, id",
        )
        .fetch_all(&self.pool)
        .await
    }
}
