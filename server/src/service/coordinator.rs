//! The coordinator: the server's side of the zenoh protocol (`dpcap_worker::protocol`). It
//! answers lease, result and release queries from the SQLite queue, follows the workers'
//! liveliness tokens, and hands the cases of a vanished worker back to the queue.

use std::collections::HashSet;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use anyhow::{Result, anyhow};
use dpcap_shared::work::model_version;
use dpcap_worker::protocol::{
    LEASE_KEY, LeaseReply, LeaseRequest, Leased, Outcome, RELEASE_KEY, RENEW_KEY, RESULT_KEY,
    ReleaseRequest, ResultAck, WORK_AVAILABLE_KEY, WORKER_TOKEN_KEY, decode_result,
    worker_of_token,
};
use tokio::task::JoinHandle;
use zenoh::Session;
use zenoh::qos::CongestionControl;
use zenoh::query::Query;
use zenoh::sample::SampleKind;

use super::store::{Completion, LeasedCase, Store};

/// How long a lease lasts (unless its worker renews it) before the case may go to another
/// worker, s: the backstop for a worker that hangs with its session alive (a dead one loses its
/// token within milliseconds). Workers renew the leases of running cases every third of it.
pub const DEFAULT_LEASE_S: f64 = 120.0;
/// A lease younger than this is kept even when its owner's token has not been seen yet (the
/// token and the first lease query race), s.
const TOKEN_GRACE_S: f64 = 3.0;
/// How often leases of vanished workers are looked for.
const REAPER_PERIOD: Duration = Duration::from_secs(1);
/// Largest batch one lease query may take.
const MAX_LEASE_BATCH: usize = 64;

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
    ) -> Result<Coordinator> {
        let workers = Workers::default();
        let mut tasks = vec![];
        let lease = session
            .declare_queryable(LEASE_KEY)
            .await
            .map_err(|e| anyhow!("declaring {LEASE_KEY}: {e}"))?;
        let results = session
            .declare_queryable(format!("{RESULT_KEY}/*"))
            .await
            .map_err(|e| anyhow!("declaring {RESULT_KEY}/*: {e}"))?;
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
        let s = store.clone();
        let refused = Arc::new(Mutex::new(HashSet::new()));
        tasks.push(tokio::spawn(async move {
            while let Ok(q) = lease.recv_async().await {
                let (s, r) = (s.clone(), refused.clone());
                tokio::spawn(async move { answer(q, |p| on_lease(s, r, lease_s, p)).await });
            }
        }));
        let (s, c) = (store.clone(), changed.clone());
        tasks.push(tokio::spawn(async move {
            while let Ok(q) = results.recv_async().await {
                let (s, c) = (s.clone(), c.clone());
                tokio::spawn(async move {
                    answer(q, |p| on_result(s, lease_s, p)).await;
                    c.bump();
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
        let (s, w) = (store.clone(), workers.clone());
        tasks.push(tokio::spawn(async move {
            while let Ok(sample) = tokens.recv_async().await {
                let Some(worker) = worker_of_token(sample.key_expr().as_str()) else {
                    continue;
                };
                if sample.kind() == SampleKind::Delete {
                    w.lock().remove(worker);
                    match s.release(worker, None).await {
                        Ok(n) => tracing::info!("worker {worker} left; {n} of its cases re-issued"),
                        Err(e) => tracing::error!("re-issuing the cases of {worker}: {e}"),
                    }
                } else if w.lock().insert(worker.to_string()) {
                    tracing::info!("worker {worker} joined");
                }
            }
        }));
        let (s, w, z) = (store, workers.clone(), session.clone());
        tasks.push(tokio::spawn(async move {
            // a restarted server waits a little for its workers' tokens to come back
            tokio::time::sleep(Duration::from_secs_f64(TOKEN_GRACE_S)).await;
            loop {
                let expired = s.requeue_expired().await.unwrap_or_else(|e| {
                    tracing::error!("looking for expired leases: {e}");
                    0
                });
                if expired > 0 {
                    tracing::warn!("{expired} leases expired (a worker hangs?): re-issued");
                    announce_work(&z).await;
                }
                match s.release_orphans(&w.alive(), lease_s, TOKEN_GRACE_S).await {
                    Ok(0) => {}
                    Ok(n) => {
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
    if let Err(e) = session
        .put(WORK_AVAILABLE_KEY, "")
        .congestion_control(CongestionControl::Block)
        .await
    {
        tracing::warn!("announcing work: {e}");
    }
}

/// Replies to a query with its handler's answer, or a reply error saying why (logged at debug:
/// the asking worker logs it).
async fn answer<F, Fut>(query: Query, handler: F)
where
    F: FnOnce(Vec<u8>) -> Fut,
    Fut: std::future::Future<Output = Result<Vec<u8>>>,
{
    let payload = query
        .payload()
        .map(|p| p.to_bytes().into_owned())
        .unwrap_or_default();
    let outcome = handler(payload).await;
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
}

async fn on_lease(
    store: Store,
    refused: Arc<Mutex<HashSet<String>>>,
    lease_s: f64,
    payload: Vec<u8>,
) -> Result<Vec<u8>> {
    let request: LeaseRequest = serde_json::from_slice(&payload)?;
    let max = request.max.clamp(1, MAX_LEASE_BATCH);
    if request.model_version != model_version() {
        let first = refused
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .insert(request.worker.clone());
        if first {
            tracing::warn!(
                "worker {} runs {}, this server {}: it gets no cases",
                request.worker,
                request.model_version,
                model_version()
            );
        }
        return Err(anyhow!(
            "worker {} runs {}, this server {}: no cases for it",
            request.worker,
            request.model_version,
            model_version()
        ));
    }
    let cases = store
        .claim(&request.worker, max, lease_s)
        .await?
        .into_iter()
        .map(leased)
        .collect();
    Ok(serde_json::to_vec(&LeaseReply { cases, lease_s })?)
}

async fn on_result(store: Store, lease_s: f64, payload: Vec<u8>) -> Result<Vec<u8>> {
    let (header, series) = decode_result(&payload).map_err(|e| anyhow!(e))?;
    let ours = model_version();
    let stored = match &header.outcome {
        Outcome::Done { .. } if header.model_version != ours => {
            // its numbers come from other code: not this server's result for these inputs
            tracing::warn!(
                "case {} from worker {} ({}) rejected: the server runs {ours}",
                header.case_id,
                header.worker,
                header.model_version
            );
            store
                .release(&header.worker, Some(&[header.case_id]))
                .await?;
            false
        }
        Outcome::Done { result } => {
            let done = Completion {
                case: header.case_id,
                result,
                series,
                model_version: &header.model_version,
                worker: &header.worker,
            };
            let max = header.next.min(MAX_LEASE_BATCH);
            let (stored, next) = store.complete_and_claim(&done, max, lease_s).await?;
            let next = next.into_iter().map(leased).collect();
            return Ok(serde_json::to_vec(&ResultAck { stored, next })?);
        }
        Outcome::Failed { message } => {
            tracing::error!("case {} cannot run: {message}", header.case_id);
            store.fail_case(header.case_id, message).await?;
            false
        }
    };
    Ok(serde_json::to_vec(&ResultAck {
        stored,
        next: vec![],
    })?)
}

fn leased(c: LeasedCase) -> Leased {
    Leased {
        case_id: c.id,
        job_id: c.job_id,
        work: c.work,
    }
}

async fn on_renew(store: Store, lease_s: f64, payload: Vec<u8>) -> Result<Vec<u8>> {
    let request: ReleaseRequest = serde_json::from_slice(&payload)?;
    let n = store
        .renew(&request.worker, &request.case_ids, lease_s)
        .await?;
    Ok(serde_json::to_vec(&ResultAck {
        stored: n > 0,
        next: vec![],
    })?)
}

async fn on_release(store: Store, payload: Vec<u8>) -> Result<Vec<u8>> {
    let request: ReleaseRequest = serde_json::from_slice(&payload)?;
    let n = store
        .release(&request.worker, Some(&request.case_ids))
        .await?;
    tracing::info!("worker {} handed back {n} cases", request.worker);
    Ok(serde_json::to_vec(&ResultAck {
        stored: n > 0,
        next: vec![],
    })?)
}
