//! The coordinator: the server's side of the zenoh protocol (`dpcap_worker::protocol`). It
//! answers result batches (each with the worker's next leases), renewals and releases from the
//! SQLite queue, one transaction per query, follows the workers' liveliness tokens, and hands
//! the cases of a vanished worker back to the queue.

use std::collections::HashSet;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use anyhow::{Result, anyhow};
use dpcap_shared::work::items::model_version;
use dpcap_worker::protocol::{
    BatchAck, BatchHeader, JOB_CANCELLED_KEY, JobBase, Leased, Outcome, RELEASE_KEY, RENEW_KEY,
    RESULTS_KEY, ReleaseRequest, ResultAck, WORK_AVAILABLE_KEY, WORKER_TOKEN_KEY, decode_batch,
    worker_of_token,
};
use tokio::task::JoinHandle;
use zenoh::Session;
use zenoh::qos::CongestionControl;
use zenoh::query::Query;
use zenoh::sample::SampleKind;

use super::metrics::Metrics;
use super::store::{Batch, Completion, LeasedCase, Store};

/// How long a lease lasts (unless its worker renews it) before the case may go to another
/// worker, s: the backstop for a worker that hangs with its session alive (a dead one loses its
/// token within milliseconds). Workers renew the leases of running cases every third of it.
pub const DEFAULT_LEASE_S: f64 = 120.0;
/// A lease younger than this is kept even when its owner's token has not been seen yet (the
/// token and the first lease query race), s.
const TOKEN_GRACE_S: f64 = 3.0;
/// How often leases of vanished workers are looked for.
const REAPER_PERIOD: Duration = Duration::from_secs(1);
/// Most cases one query may lease.
const MAX_LEASE_BATCH: usize = 4096;

/// A counter bumped whenever a job may have moved (a result stored, a job failed or cancelled):
/// event streams wait on it instead of polling.
#[derive(Clone)]
pub struct JobsChanged(Arc<tokio::sync::watch::Sender<u64>>);

impl JobsChanged {
    pub fn new() -> JobsChanged {
        JobsChanged(Arc::new(tokio::sync::watch::Sender::new(0)))
    }

    pub fn bump(&self) {
        self.0.send_modify(|n| *n = n.wrapping_add(1));
    }

    pub fn subscribe(&self) -> tokio::sync::watch::Receiver<u64> {
        self.0.subscribe()
    }
}

impl Default for JobsChanged {
    fn default() -> Self {
        JobsChanged::new()
    }
}

/// The workers whose liveliness tokens are up.
#[derive(Clone, Default)]
pub struct Workers(Arc<Mutex<HashSet<String>>>);

impl Workers {
    fn lock(&self) -> std::sync::MutexGuard<'_, HashSet<String>> {
        self.0
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    pub fn alive(&self) -> Vec<String> {
        let mut v: Vec<String> = self.lock().iter().cloned().collect();
        v.sort();
        v
    }
}

/// The running coordinator; its tasks end with the session or on `stop`.
pub struct Coordinator {
    pub workers: Workers,
    session: Session,
    tasks: Vec<JoinHandle<()>>,
}

impl Coordinator {
    /// `changed` is bumped after every commit that moves a job (event streams wait on it).
    pub async fn start(
        store: Store,
        session: Session,
        lease_s: f64,
        changed: JobsChanged,
        metrics: Arc<Metrics>,
    ) -> Result<Coordinator> {
        let workers = Workers::default();
        let mut tasks = vec![];
        let results = session
            .declare_queryable(RESULTS_KEY)
            .await
            .map_err(|e| anyhow!("declaring {RESULTS_KEY}: {e}"))?;
        let release = session
            .declare_queryable(RELEASE_KEY)
            .await
            .map_err(|e| anyhow!("declaring {RELEASE_KEY}: {e}"))?;
        let renew = session
            .declare_queryable(RENEW_KEY)
            .await
            .map_err(|e| anyhow!("declaring {RENEW_KEY}: {e}"))?;
        let tokens = session
            .liveliness()
            .declare_subscriber(format!("{WORKER_TOKEN_KEY}/*"))
            .history(true)
            .await
            .map_err(|e| anyhow!("following worker tokens: {e}"))?;
        let (s, c, m) = (store.clone(), changed.clone(), metrics.clone());
        let refused = Arc::new(Mutex::new(HashSet::new()));
        tasks.push(tokio::spawn(async move {
            while let Ok(q) = results.recv_async().await {
                let (s, c, r, m) = (s.clone(), c.clone(), refused.clone(), m.clone());
                tokio::spawn(async move {
                    if answer(q, |p| on_batch(s, r, m, lease_s, p)).await {
                        c.bump();
                    }
                });
            }
        }));
        let s = store.clone();
        tasks.push(tokio::spawn(async move {
            while let Ok(q) = release.recv_async().await {
                let s = s.clone();
                tokio::spawn(async move { answer(q, |p| on_release(s, p)).await });
            }
        }));
        let s = store.clone();
        tasks.push(tokio::spawn(async move {
            while let Ok(q) = renew.recv_async().await {
                let s = s.clone();
                tokio::spawn(async move { answer(q, |p| on_renew(s, lease_s, p)).await });
            }
        }));
        let (s, w, m) = (store.clone(), workers.clone(), metrics.clone());
        tasks.push(tokio::spawn(async move {
            while let Ok(sample) = tokens.recv_async().await {
                let Some(worker) = worker_of_token(sample.key_expr().as_str()) else {
                    continue;
                };
                if sample.kind() == SampleKind::Delete {
                    w.lock().remove(worker);
                    match s.release(worker, None).await {
                        Ok(n) => {
                            m.lease_reissues.inc_by(n);
                            tracing::info!("worker {worker} left; {n} of its cases re-issued");
                        }
                        Err(e) => tracing::error!("re-issuing the cases of {worker}: {e}"),
                    }
                } else if w.lock().insert(worker.to_string()) {
                    tracing::info!("worker {worker} joined");
                }
            }
        }));
        let (s, w, z, m) = (store, workers.clone(), session.clone(), metrics);
        tasks.push(tokio::spawn(async move {
            // a restarted server waits a little for its workers' tokens to come back
            tokio::time::sleep(Duration::from_secs_f64(TOKEN_GRACE_S)).await;
            loop {
                let expired = s.requeue_expired().await.unwrap_or_else(|e| {
                    tracing::error!("looking for expired leases: {e}");
                    0
                });
                if expired > 0 {
                    m.lease_reissues.inc_by(expired);
                    tracing::warn!("{expired} leases expired (a worker hangs?): re-issued");
                    announce_work(&z).await;
                }
                match s.release_orphans(&w.alive(), lease_s, TOKEN_GRACE_S).await {
                    Ok(0) => {}
                    Ok(n) => {
                        m.lease_reissues.inc_by(n);
                        tracing::info!("{n} cases of workers that are gone re-issued");
                        announce_work(&z).await;
                    }
                    Err(e) => tracing::error!("looking for orphaned leases: {e}"),
                }
                tokio::time::sleep(REAPER_PERIOD).await;
            }
        }));
        Ok(Coordinator {
            workers,
            session,
            tasks,
        })
    }

    /// Tells idle workers there is work.
    pub async fn announce(&self) {
        announce_work(&self.session).await;
    }

    pub fn stop(self) {
        for t in self.tasks {
            t.abort();
        }
    }
}

pub async fn announce_work(session: &Session) {
    notify(session, WORK_AVAILABLE_KEY, String::new()).await;
}

/// Tells the workers a job was cancelled, so the cases of it they hold and have not started are
/// dropped (without it a worker runs its whole lookahead queue of a cancelled job).
pub async fn announce_cancel(session: &Session, job: i64) {
    notify(session, JOB_CANCELLED_KEY, job.to_string()).await;
}

/// A notice to every worker (a put: nothing waits for an answer; a lost one costs a poll).
async fn notify(session: &Session, key: &str, payload: String) {
    if let Err(e) = session
        .put(key, payload)
        .congestion_control(CongestionControl::Block)
        .await
    {
        tracing::warn!("announcing on {key}: {e}");
    }
}

/// Replies to a query with its handler's answer, or a reply error saying why (logged at debug:
/// the asking worker logs it). Returns whether the handler succeeded.
async fn answer<F, Fut>(query: Query, handler: F) -> bool
where
    F: FnOnce(Vec<u8>) -> Fut,
    Fut: std::future::Future<Output = Result<Vec<u8>>>,
{
    let payload = query
        .payload()
        .map(|p| p.to_bytes().into_owned())
        .unwrap_or_default();
    let outcome = handler(payload).await;
    let ok = outcome.is_ok();
    let sent = match outcome {
        Ok(reply) => query.reply(query.key_expr().clone(), reply).await,
        Err(e) => {
            tracing::debug!("query {}: {e:#}", query.key_expr());
            query.reply_err(format!("{e:#}")).await
        }
    };
    if let Err(e) = sent {
        tracing::warn!("replying to {}: {e}", query.key_expr());
    }
    ok
}

/// A worker's batch: its results stored and its next cases leased in one transaction, or,
/// from a worker running another model, its cases handed back (its numbers come from other
/// code: not this server's results for these inputs).
async fn on_batch(
    store: Store,
    refused: Arc<Mutex<HashSet<String>>>,
    metrics: Arc<Metrics>,
    lease_s: f64,
    payload: Vec<u8>,
) -> Result<Vec<u8>> {
    let (header, bytes) = decode_batch(&payload).map_err(|e| anyhow!(e))?;
    if header.model_version != model_version() {
        return refuse(&store, &refused, &header, lease_s).await;
    }
    let mut batch = Batch {
        worker: &header.worker,
        model_version: &header.model_version,
        done: Vec::with_capacity(header.finished.len()),
        failed: vec![],
    };
    for (item, bytes) in header.finished.iter().zip(&bytes) {
        match &item.outcome {
            Outcome::Done { result } => batch.done.push(Completion {
                case: item.case_id,
                result: bytes.result_or(result),
                series: bytes.series,
                started_s: item.started_s,
            }),
            Outcome::Failed { message } => {
                tracing::error!("case {} cannot run: {message}", item.case_id);
                batch.failed.push((item.case_id, message));
            }
        }
    }
    let next = header.next.min(MAX_LEASE_BATCH);
    let outcome = store.complete_batch(&batch, next, lease_s).await?;
    metrics.batches.inc();
    metrics.results_stored.inc_by(outcome.stored as u64);
    metrics.duplicates.inc_by(outcome.duplicates as u64);
    let (next, bases) = leases(outcome.leased, header.bases);
    Ok(serde_json::to_vec(&BatchAck {
        stored: outcome.stored,
        duplicates: outcome.duplicates,
        next,
        lease_s,
        refused: None,
        bases,
        raw_results: true,
    })?)
}

/// The answer to a worker running another model: its cases go back to the queue.
async fn refuse(
    store: &Store,
    refused: &Mutex<HashSet<String>>,
    header: &BatchHeader,
    lease_s: f64,
) -> Result<Vec<u8>> {
    let reason = format!(
        "worker {} runs {}, this server {}: no cases for it",
        header.worker,
        header.model_version,
        model_version()
    );
    let first = refused
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .insert(header.worker.clone());
    if first {
        tracing::warn!("{reason}");
    }
    let cases: Vec<i64> = header.finished.iter().map(|f| f.case_id).collect();
    if !cases.is_empty() {
        store.release(&header.worker, Some(&cases)).await?;
    }
    Ok(serde_json::to_vec(&BatchAck {
        stored: 0,
        duplicates: 0,
        next: vec![],
        lease_s,
        refused: Some(reason),
        bases: vec![],
        raw_results: true,
    })?)
}

/// The leases of a reply: with `bases` (the worker joins them), each item's own fields and its
/// job's shared fields once; else whole items.
fn leases(cases: Vec<LeasedCase>, bases: bool) -> (Vec<Leased>, Vec<JobBase>) {
    let mut shared: Vec<JobBase> = vec![];
    let next = cases
        .into_iter()
        .map(|c| {
            let work = match &c.base {
                Some(base) if bases => {
                    if shared.iter().all(|b| b.job_id != c.job_id) {
                        shared.push(JobBase {
                            job_id: c.job_id,
                            fields: base.to_string(),
                        });
                    }
                    c.input
                }
                _ => c.work(),
            };
            Leased {
                case_id: c.id,
                job_id: c.job_id,
                work,
                keep_series: c.keep_series,
            }
        })
        .collect();
    (next, shared)
}

async fn on_renew(store: Store, lease_s: f64, payload: Vec<u8>) -> Result<Vec<u8>> {
    let request: ReleaseRequest = serde_json::from_slice(&payload)?;
    let n = store
        .renew(&request.worker, &request.case_ids, lease_s)
        .await?;
    Ok(serde_json::to_vec(&ResultAck { stored: n > 0 })?)
}

async fn on_release(store: Store, payload: Vec<u8>) -> Result<Vec<u8>> {
    let request: ReleaseRequest = serde_json::from_slice(&payload)?;
    let n = store
        .release(&request.worker, Some(&request.case_ids))
        .await?;
    tracing::info!("worker {} handed back {n} cases", request.worker);
    Ok(serde_json::to_vec(&ResultAck { stored: n > 0 })?)
}
