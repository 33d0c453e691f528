//! A worker's life over zenoh: announce itself with a liveliness token, lease cases from the
//! coordinator, run them on a rayon pool of its own, send each result until the coordinator
//! acknowledges the commit; on stop, finish what is running (within a grace time) and hand back
//! the rest. The server's embedded workers run this same code on the server's own session.

use std::collections::HashSet;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use anyhow::{Result, anyhow};
use dpcap_shared::work::{Work, model_version, run_work};
use tokio::sync::{Notify, watch};
use zenoh::Session;
use zenoh::query::ConsolidationMode;

use crate::protocol::{
    LEASE_KEY, LeaseReply, LeaseRequest, Leased, Outcome, RELEASE_KEY, RENEW_KEY, RESULT_KEY,
    ReleaseRequest, ResultAck, ResultHeader, WORK_AVAILABLE_KEY, encode_result, encode_series,
    worker_token,
};

#[derive(Debug, Clone)]
pub struct WorkerOptions {
    /// The worker's id: its liveliness token is `dpcap/worker/<id>`, its leases are held in it.
    pub id: String,
    /// Cases run at once, one per rayon thread.
    pub threads: usize,
    /// On stop, how long running cases may take to finish before they are handed back.
    pub drain: Duration,
}

/// What a worker did, for its log line on exit.
#[derive(Debug, Clone, Copy, Default)]
pub struct WorkerStats {
    pub completed: u64,
    pub handed_back: u64,
}

/// How long an idle worker waits before asking again when no wake-up came.
const IDLE_POLL: Duration = Duration::from_millis(250);
/// A zenoh query's time limit: the coordinator answers from its database within milliseconds.
const QUERY_TIMEOUT: Duration = Duration::from_secs(10);
/// Wait between attempts to deliver a result while the coordinator is unreachable.
const RETRY_DELAY: Duration = Duration::from_millis(500);
/// How often the leases of running cases are extended at most: a third of the coordinator's
/// lease, or this when that is longer.
const RENEW_PERIOD: Duration = Duration::from_secs(20);
const RENEW_TICK: Duration = Duration::from_millis(100);

struct Shared {
    session: Session,
    options: WorkerOptions,
    pool: rayon::ThreadPool,
    wake: Notify,
    /// Case ids leased and not yet acknowledged.
    in_flight: Mutex<HashSet<i64>>,
    stats: Mutex<WorkerStats>,
    /// The last reason a lease was refused, so each new reason is logged once.
    last_refusal: Mutex<String>,
    /// A third of the lease the coordinator grants (learnt from its replies).
    renew_every: Mutex<Duration>,
}

/// Runs until `stop` turns true, then drains and returns.
pub async fn run_worker(
    session: Session,
    options: WorkerOptions,
    mut stop: watch::Receiver<bool>,
) -> Result<WorkerStats> {
    let threads = options.threads.max(1);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("dpcap-case-{i}"))
        .build()?;
    let token = session
        .liveliness()
        .declare_token(worker_token(&options.id))
        .await
        .map_err(|e| anyhow!("declaring the liveliness token: {e}"))?;
    let wake_sub = session
        .declare_subscriber(WORK_AVAILABLE_KEY)
        .await
        .map_err(|e| anyhow!("subscribing to {WORK_AVAILABLE_KEY}: {e}"))?;
    let shared = Arc::new(Shared {
        session,
        options,
        pool,
        wake: Notify::new(),
        in_flight: Mutex::new(HashSet::new()),
        stats: Mutex::new(WorkerStats::default()),
        last_refusal: Mutex::new(String::new()),
        renew_every: Mutex::new(RENEW_PERIOD),
    });
    let renewer = tokio::spawn(renew_leases(shared.clone()));
    let waker = {
        let shared = shared.clone();
        tokio::spawn(async move {
            while wake_sub.recv_async().await.is_ok() {
                shared.wake.notify_waiters();
            }
        })
    };
    let slots: Vec<_> = (0..threads)
        .map(|_| tokio::spawn(slot(shared.clone(), stop.clone())))
        .collect();
    let _ = stop.wait_for(|s| *s).await;
    shared.wake.notify_waiters();
    let _ = tokio::time::timeout(shared.options.drain, async {
        for s in slots {
            let _ = s.await;
        }
    })
    .await;
    // what is still held: cases running past the drain time, or leased with the last result
    hand_back(&shared).await;
    waker.abort();
    renewer.abort();
    drop(token);
    let stats = *lock(&shared.stats);
    Ok(stats)
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// One case at a time: lease, run, deliver (the acknowledgement brings the next case while
/// there is work), again.
async fn slot(shared: Arc<Shared>, mut stop: watch::Receiver<bool>) {
    let mut next: Option<Leased> = None;
    while !*stop.borrow() {
        let leased = match next.take() {
            Some(l) => Ok(Some(l)),
            None => lease(&shared).await,
        };
        match leased {
            Ok(Some(leased)) => {
                lock(&shared.last_refusal).clear();
                lock(&shared.in_flight).insert(leased.case_id);
                let more = !*stop.borrow();
                let message = run_on_pool(&shared, leased.clone(), more).await;
                next = deliver(&shared, leased.case_id, message).await;
                if let Some(n) = &next {
                    // held from here: handed back if the worker stops before running it
                    lock(&shared.in_flight).insert(n.case_id);
                }
            }
            Ok(None) => {
                lock(&shared.last_refusal).clear();
                idle(&shared, &mut stop).await;
            }
            Err(e) => {
                note_refusal(&shared, format!("{e:#}"));
                idle(&shared, &mut stop).await;
            }
        }
    }
}

/// Logs why no lease came, once per new reason (a refused worker asks four times a second).
fn note_refusal(shared: &Shared, reason: String) {
    let mut last = lock(&shared.last_refusal);
    if *last != reason {
        tracing::warn!("{}: no lease: {reason}", shared.options.id);
        *last = reason;
    }
}

async fn idle(shared: &Shared, stop: &mut watch::Receiver<bool>) {
    tokio::select! {
        () = shared.wake.notified() => {}
        () = tokio::time::sleep(IDLE_POLL) => {}
        _ = stop.changed() => {}
    }
}

/// Sends one query and returns its one reply's payload.
async fn ask(session: &Session, key: &str, payload: Vec<u8>) -> Result<Vec<u8>> {
    let replies = session
        .get(key)
        .payload(payload)
        .consolidation(ConsolidationMode::None)
        .timeout(QUERY_TIMEOUT)
        .await
        .map_err(|e| anyhow!("query {key}: {e}"))?;
    let reply = replies
        .recv_async()
        .await
        .map_err(|_| anyhow!("query {key}: no coordinator answered"))?;
    match reply.result() {
        Ok(sample) => Ok(sample.payload().to_bytes().into_owned()),
        Err(e) => Err(anyhow!(
            "query {key}: {}",
            String::from_utf8_lossy(&e.payload().to_bytes())
        )),
    }
}

async fn lease(shared: &Shared) -> Result<Option<Leased>> {
    let request = LeaseRequest {
        worker: shared.options.id.clone(),
        max: 1,
        model_version: model_version(),
    };
    let bytes = ask(&shared.session, LEASE_KEY, serde_json::to_vec(&request)?).await?;
    let reply: LeaseReply = serde_json::from_slice(&bytes)?;
    if reply.lease_s.is_finite() && reply.lease_s > 0.0 {
        *lock(&shared.renew_every) = RENEW_PERIOD.min(Duration::from_secs_f64(reply.lease_s / 3.0));
    }
    Ok(reply.cases.into_iter().next())
}

/// Runs a leased case on the worker's rayon pool and builds its result message (asking for the
/// next case with it when `more`).
async fn run_on_pool(shared: &Shared, leased: Leased, more: bool) -> Vec<u8> {
    let (tx, rx) = tokio::sync::oneshot::channel();
    let worker = shared.options.id.clone();
    shared.pool.spawn(move || {
        let started = Instant::now();
        let (outcome, series) = match compute(&leased.work) {
            Ok((result, series)) => (Outcome::Done { result }, series),
            Err(message) => (Outcome::Failed { message }, vec![]),
        };
        let header = ResultHeader {
            worker,
            case_id: leased.case_id,
            outcome,
            model_version: model_version(),
            elapsed_s: started.elapsed().as_secs_f64(),
            next: usize::from(more),
        };
        tracing::debug!("case {}: {:.1} ms", leased.case_id, header.elapsed_s * 1e3);
        let _ = tx.send(encode_result(&header, &series).unwrap_or_default());
    });
    rx.await.unwrap_or_default()
}

/// The summary JSON and the series blob of a work item.
fn compute(work: &str) -> Result<(String, Vec<u8>), String> {
    let work: Work = serde_json::from_str(work).map_err(|e| format!("work item: {e}"))?;
    let output = run_work(&work).map_err(|e| e.to_string())?;
    let result = output.result_json().map_err(|e| e.to_string())?;
    let series = match output.series() {
        Some(s) => encode_series(s).map_err(|e| e.to_string())?,
        None => vec![],
    };
    Ok((result, series))
}

/// Sends a result until the coordinator acknowledges its commit. A worker told to stop keeps
/// trying for as long as its drain time allows; after that the case is handed back (or, if the
/// coordinator is gone, its lease expires there).
async fn deliver(shared: &Shared, case_id: i64, message: Vec<u8>) -> Option<Leased> {
    let key = format!("{RESULT_KEY}/{case_id}");
    loop {
        match ask(&shared.session, &key, message.clone()).await {
            Ok(bytes) => {
                let ack: Option<ResultAck> = serde_json::from_slice(&bytes).ok();
                if ack.as_ref().is_some_and(|a| !a.stored) {
                    tracing::debug!("case {case_id} had been stored already");
                }
                lock(&shared.in_flight).remove(&case_id);
                lock(&shared.stats).completed += 1;
                return ack.and_then(|a| a.next.into_iter().next());
            }
            Err(e) => {
                tracing::warn!("{}: delivering case {case_id}: {e}", shared.options.id);
                tokio::time::sleep(RETRY_DELAY).await;
            }
        }
    }
}

/// Extends the leases of the cases running here, so a case longer than one lease is not handed
/// to another worker meanwhile.
async fn renew_leases(shared: Arc<Shared>) {
    let mut last = Instant::now();
    loop {
        // short ticks: the period is learnt from the first lease, after this task started
        tokio::time::sleep(RENEW_TICK).await;
        if last.elapsed() < *lock(&shared.renew_every) {
            continue;
        }
        last = Instant::now();
        let case_ids: Vec<i64> = lock(&shared.in_flight).iter().copied().collect();
        if case_ids.is_empty() {
            continue;
        }
        let request = ReleaseRequest {
            worker: shared.options.id.clone(),
            case_ids,
        };
        let Ok(payload) = serde_json::to_vec(&request) else {
            continue;
        };
        if let Err(e) = ask(&shared.session, RENEW_KEY, payload).await {
            tracing::warn!("{}: renewing leases: {e:#}", shared.options.id);
        }
    }
}

async fn hand_back(shared: &Shared) {
    let case_ids: Vec<i64> = lock(&shared.in_flight).iter().copied().collect();
    if case_ids.is_empty() {
        return;
    }
    let request = ReleaseRequest {
        worker: shared.options.id.clone(),
        case_ids: case_ids.clone(),
    };
    let Ok(payload) = serde_json::to_vec(&request) else {
        return;
    };
    match ask(&shared.session, RELEASE_KEY, payload).await {
        Ok(_) => {
            lock(&shared.stats).handed_back += case_ids.len() as u64;
            tracing::info!("{}: handed back cases {case_ids:?}", shared.options.id);
        }
        Err(e) => tracing::warn!("{}: handing back {case_ids:?}: {e}", shared.options.id),
    }
}
