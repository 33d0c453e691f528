//! Vessel definitions and their revisions: every PUT makes a new one, old ones are kept.

use dpcap_shared::Vessel;
use dpcap_shared::vessel::builtin_names;
use serde::Serialize;
use utoipa::ToSchema;

use super::db::Store;

/// One stored revision of a vessel.
#[derive(Debug, Clone, Serialize, ToSchema)]
pub struct VesselRevision {
    pub name: String,
    pub revision: i64,
    pub created_at: String,
    /// The whole definition (`dpcap vessel show NAME --format json`).
    #[schema(value_type = Object)]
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
    /// Makes sure the built-in vessels exist (revision 1 when absent; a stored vessel of that
    /// name is left as it is).
    pub(super) async fn seed_builtins(&self) -> Result<(), sqlx::Error> {
        for name in builtin_names() {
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
}
