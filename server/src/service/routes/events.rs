//! A job's progress as server-sent events.

use std::convert::Infallible;
use std::time::Duration;

use axum::Router;
use axum::extract::State;
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::routing::get;
use futures_util::Stream;
use tokio::time::Instant;

use super::jobs::{JobDoc, load_job};
use crate::service::extract::Path;
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::snapshots::EVENT_POLL;
use crate::service::state::Shared;

pub fn router() -> Router<Shared> {
    Router::new().route("/api/v1/jobs/{id}/events", get(job_events))
}

/// Progress events of a stream are at least this far apart (the end event is not held back).
const EVENT_SPACING: Duration = Duration::from_millis(100);

/// One server-sent event of a job's stream.
#[derive(serde::Serialize, utoipa::ToSchema)]
pub struct JobEvent {
    /// `progress` (the job moved) or `end` (it ended; the stream closes).
    #[schema(pattern = "^(progress|end)$")]
    pub event: String,
    /// The job document (as `GET /api/v1/jobs/{id}`) as JSON text.
    pub data: String,
}

/// Where a stream is: the last document sent and when, whether it ended, the change counter.
struct Cursor {
    last: Option<String>,
    sent_at: Instant,
    ended: bool,
    changed: tokio::sync::watch::Receiver<u64>,
}

/// Server-sent events of a job: `progress` (the job document) whenever the count of finished cases
/// or the status changes (at most every 100 ms), then one `end` event as soon as the job has
/// ended. Streams wake on the coordinator's commits, and end on shutdown.
#[utoipa::path(get, path = "/api/v1/jobs/{id}/events", tag = "jobs",
    params(("id" = i64, Path, description = "job id")),
    responses((status = 200, description = "server-sent events: `progress` (the job document, as GET /api/v1/jobs/{id}) on every change, then `end`", content_type = "text/event-stream", body = JobEvent),
        (status = 404, response = ProblemResponse)))]
async fn job_events(
    State(s): State<Shared>,
    Path(id): Path<i64>,
) -> Result<Sse<impl Stream<Item = Result<Event, Infallible>>>, Problem> {
    load_job(&s.store, id).await?;
    let shutdown = s.shutdown.clone();
    let start = Cursor {
        last: None,
        sent_at: Instant::now() - EVENT_SPACING,
        ended: false,
        changed: s.changed.subscribe(),
    };
    let stream = futures_util::stream::unfold(start, move |cursor| {
        next_event(s.clone(), shutdown.clone(), id, cursor)
    });
    Ok(Sse::new(stream).keep_alive(KeepAlive::default()))
}

async fn next_event(
    s: Shared,
    mut shutdown: tokio::sync::watch::Receiver<bool>,
    id: i64,
    mut cursor: Cursor,
) -> Option<(Result<Event, Infallible>, Cursor)> {
    if cursor.ended || *shutdown.borrow() {
        return None;
    }
    loop {
        let version = *cursor.changed.borrow_and_update();
        let snapshot = s
            .snapshots
            .get(&s.store, id, version, |job| {
                serde_json::to_string(&JobDoc::of(job)).ok()
            })
            .await?;
        let news = cursor.last.as_deref() != Some(snapshot.doc.as_str());
        if news && (snapshot.terminal || cursor.sent_at.elapsed() >= EVENT_SPACING) {
            let event = Event::default()
                .event("progress")
                .data(snapshot.doc.as_str());
            cursor.last = Some(snapshot.doc.clone());
            cursor.sent_at = Instant::now();
            return Some((Ok(event), cursor));
        }
        if snapshot.terminal {
            let event = Event::default().event("end").data(snapshot.doc.as_str());
            cursor.ended = true;
            return Some((Ok(event), cursor));
        }
        let wait = if news {
            // a change to send once the spacing allows
            EVENT_SPACING.saturating_sub(cursor.sent_at.elapsed())
        } else {
            EVENT_POLL
        };
        tokio::select! {
            _ = tokio::time::timeout(wait, cursor.changed.changed()) => {}
            _ = shutdown.changed() => return None,
        }
    }
}
