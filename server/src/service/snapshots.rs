//! The newest document of each job its event streams follow (`routes/events.rs`), shared by
//! all of a job's streams. Kept out of the routes so the state (`state.rs`) imports no route.

use std::collections::HashMap;
use std::sync::Arc;
use std::time::Duration;

use tokio::time::Instant;

use super::store::{JobRow, Store};

/// A stream looks at its job at least this often even when nothing says it changed.
pub const EVENT_POLL: Duration = Duration::from_millis(1000);

/// A job's document as its streams send it.
pub struct Snapshot {
    /// The job document as JSON text (`render` of `Snapshots::get`).
    pub doc: String,
    /// Whether the job had ended.
    pub terminal: bool,
    taken: Instant,
}

/// The newest document of each followed job, read once per change for all its streams: 200
/// streams of one job cost one database read per commit, not 200.
#[derive(Default)]
pub struct Snapshots(tokio::sync::Mutex<HashMap<i64, (u64, Arc<Snapshot>)>>);

impl Snapshots {
    /// The job's document as of change `version` (or later), read from the database and turned
    /// into text by `render` when no stream has read it since that change (or within
    /// `EVENT_POLL`); None when the job is gone or cannot be rendered.
    pub async fn get(
        &self,
        store: &Store,
        id: i64,
        version: u64,
        render: impl FnOnce(&JobRow) -> Option<String>,
    ) -> Option<Arc<Snapshot>> {
        // held across the read: the streams of a job wait for the one that reads
        let mut map = self.0.lock().await;
        if let Some((v, snap)) = map.get(&id)
            && *v == version
            && snap.taken.elapsed() < EVENT_POLL
        {
            return Some(snap.clone());
        }
        let job = store.job(id).await.ok()??;
        let snap = Arc::new(Snapshot {
            doc: render(&job)?,
            terminal: job.status.is_terminal(),
            taken: Instant::now(),
        });
        if job.status.is_terminal() && map.len() > 1024 {
            map.retain(|_, (_, s)| !s.terminal);
        }
        map.insert(id, (version, snap.clone()));
        Some(snap)
    }
}
