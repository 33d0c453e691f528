//! A worker's life over zenoh: announce itself with a liveliness token, keep a few leased cases
//! in hand, run them on a rayon pool of its own, and send the results in batches until the
//! coordinator acknowledges their commit; on stop, finish what is running (within a grace
//! time) and hand back the rest. The server's embedded workers run this same code on the
//! server's own session.
//!
//! One task, the courier, talks to the coordinator: each `dpcap/results` query carries every
//! result finished since the last one and asks for as many cases as keep the local queue
//! `LOOKAHEAD` of work deep. While a round trip is out, results gather; with short cases a
//! query carries dozens, with long ones it goes as soon as a case ends.

use std::collections::{HashSet, VecDeque};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use anyhow::{Result, anyhow};
use dpcap_shared::work::items::{Work, model_version, run_work};
use tokio::sync::{Notify, watch};
use zenoh::Session;
use zenoh::query::ConsolidationMode;

use crate::protocol::{
    BatchAck, BatchHeader, Finished, ItemBytes, JOB_CANCELLED_KEY, Leased, Outcome, RELEASE_KEY,
    RENEW_KEY, RESULTS_KEY, ReleaseRequest, WORK_AVAILABLE_KEY, encode_batch, encode_series,
    merge_objects, worker_token,
};

#[derive(Debug, Clone)]
pub struct WorkerOptions {
    /// The worker's id: its liveliness token is `dpcap/worker/<id>`, its leases are held in it.
    pub id: String,
    /// Cases run at once, one per rayon thread.
    pub threads: usize,
    /// On stop, how long running cases may take to finish before they are handed back.
    pub drain: Duration,
    /// The case threads' nice value (Linux), 0 to 19: above 0 they yield the cores to the
    /// process's own threads.
    pub case_nice: i32,
}

/// The `case_nice` of a server's embedded workers: HTTP and the coordinator keep their latency
/// under full load. A worker process on a host of its own keeps 0: there the nice value would
/// only make its batches smaller (more coordinator CPU per case, `docs/benchmarks.md`).
pub const EMBEDDED_CASE_NICE: i32 = 10;

/// What a worker did, for its log line on exit.
#[derive(Debug, Clone, Copy, Default)]
pub struct WorkerStats {
    pub completed: u64,
    pub handed_back: u64,
    /// Results the coordinator had stored already (a lease that expired here meanwhile).
    pub duplicates: u64,
}

/// How long an idle worker waits before asking again when no wake-up came.
const IDLE_POLL: Duration = Duration::from_millis(250);
/// A zenoh query's time limit: the coordinator answers from its database within milliseconds.
const QUERY_TIMEOUT: Duration = Duration::from_secs(10);
/// Wait between attempts to deliver results while the coordinator is unreachable.
const RETRY_DELAY: Duration = Duration::from_millis(500);
/// How often the leases of held cases are extended at most: a third of the coordinator's
/// lease, or this when that is shorter.
const RENEW_PERIOD: Duration = Duration::from_secs(20);
const RENEW_TICK: Duration = Duration::from_millis(100);
/// Cases waiting here cover the threads for this long (from the mean case time seen so far):
/// enough to hide a round trip, short enough that the end of a job is not held by one worker.
const LOOKAHEAD_S: f64 = 0.1;
/// Most cases one query asks for (the coordinator caps it too).
const MAX_BATCH: usize = 4096;
/// Longest a finished result waits for company while the queue is full: as long as the
/// lookahead queue lasts, longer than the half of it after which the worker asks for cases
/// anyway, so results ride with those requests instead of a round trip of their own.
const LINGER: Duration = Duration::from_millis(100);

/// A finished case waiting for its acknowledgement.
struct Done {
    item: Finished,
    series: Vec<u8>,
    at: Instant,
}

struct Shared {
    session: Session,
    options: WorkerOptions,
    pool: rayon::ThreadPool,
    /// Leased cases not started yet, and the case threads at work on them.
    local: Mutex<Local>,
    /// Set on stop: case threads start no more cases.
    stopping: AtomicBool,
    /// The coordinator takes results as bytes after the batch header (its last answer said so).
    raw_results: AtomicBool,
    /// Finished cases not yet acknowledged.
    outbox: Mutex<Vec<Done>>,
    /// Rung when results fill a batch, the queue wants cases, a thread goes idle, work is
    /// announced or stop comes (else the courier looks every `LINGER`).
    courier: Notify,
    /// Case ids leased and not yet acknowledged (waiting, running or in the outbox).
    held: Mutex<HashSet<i64>>,
    stats: Mutex<WorkerStats>,
    /// The last reason a lease was refused, so each new reason is logged once.
    last_refusal: Mutex<String>,
    /// A third of the lease the coordinator grants (learnt from its replies).
    renew_every: Mutex<Duration>,
    /// Mean wall time per case here, s (exponential average).
    mean_case_s: Mutex<Option<f64>>,
    /// Jobs announced cancelled: a lease of one that was in flight at the cancel is dropped
    /// on arrival (8 bytes per cancelled job for the worker's life).
    cancelled_jobs: Mutex<HashSet<i64>>,
}

/// The cases waiting here and the pool's threads taking them, under one lock: a case is never
/// out of the queue without being counted running, and a runner never ends while one waits.
#[derive(Default)]
struct Local {
    queue: VecDeque<Leased>,
    /// Pool tasks taking cases one after the other (at most one per thread).
    runners: usize,
    /// Cases started and not yet in the outbox.
    running: usize,
}

/// Runs until `stop` turns true, then drains and returns.
pub async fn run_worker(
    session: Session,
    options: WorkerOptions,
    mut stop: watch::Receiver<bool>,
) -> Result<WorkerStats> {
    let threads = options.threads.max(1);
    let nice = options.case_nice.clamp(0, 19);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("dpcap-case-{i}"))
        .start_handler(move |_| lower_priority(nice))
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
    let cancel_sub = session
        .declare_subscriber(JOB_CANCELLED_KEY)
        .await
        .map_err(|e| anyhow!("subscribing to {JOB_CANCELLED_KEY}: {e}"))?;
    let shared = Arc::new(Shared {
        session,
        options,
        pool,
        local: Mutex::new(Local::default()),
        stopping: AtomicBool::new(false),
        raw_results: AtomicBool::new(false),
        outbox: Mutex::new(vec![]),
        courier: Notify::new(),
        held: Mutex::new(HashSet::new()),
        stats: Mutex::new(WorkerStats::default()),
        last_refusal: Mutex::new(String::new()),
        renew_every: Mutex::new(RENEW_PERIOD),
        mean_case_s: Mutex::new(None),
        cancelled_jobs: Mutex::new(HashSet::new()),
    });
    let renewer = tokio::spawn(renew_leases(shared.clone()));
    let waker = {
        let shared = shared.clone();
        tokio::spawn(async move {
            while wake_sub.recv_async().await.is_ok() {
                shared.courier.notify_one();
            }
        })
    };
    let canceller = {
        let shared = shared.clone();
        tokio::spawn(async move {
            while let Ok(sample) = cancel_sub.recv_async().await {
                let text = sample.payload().try_to_string().unwrap_or_default();
                match text.trim().parse::<i64>() {
                    Ok(job) => drop_cancelled(&shared, job).await,
                    Err(_) => tracing::warn!("a cancel notice without a job id: {text:?}"),
                }
            }
        })
    };
    let courier = tokio::spawn(courier(shared.clone(), stop.clone()));
    let _ = stop.wait_for(|s| *s).await;
    shared.stopping.store(true, Ordering::SeqCst);
    shared.courier.notify_one();
    // cases not started go back at once; running ones get the drain time, their results
    // leave with the courier's last batches (it ends when none is running)
    hand_back(&shared, take_queue(&shared)).await;
    let _ = tokio::time::timeout(shared.options.drain, courier).await;
    // what is still held: cases running past the drain time, or results not acknowledged
    let left: Vec<i64> = lock(&shared.held).iter().copied().collect();
    hand_back(&shared, left).await;
    waker.abort();
    canceller.abort();
    renewer.abort();
    drop(token);
    let stats = *lock(&shared.stats);
    Ok(stats)
}

/// Case threads yield the cores to the process's own threads (zenoh, the coordinator and HTTP
/// in a server with embedded workers): a simulation never makes a lease, a result or a request
/// wait. Linux keeps a nice value per thread; elsewhere, or where it is refused, nothing changes.
fn lower_priority(nice: i32) {
    if nice == 0 {
        return;
    }
    #[cfg(target_os = "linux")]
    // SAFETY: setpriority has no memory effects; who = this thread's id.
    unsafe {
        let tid = libc::gettid();
        if libc::setpriority(libc::PRIO_PROCESS, tid as libc::id_t, nice) != 0 {
            tracing::debug!(
                "case thread keeps its priority: {}",
                std::io::Error::last_os_error()
            );
        }
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// A job was cancelled: its cases waiting here go back unstarted (a running one finishes; its
/// result is kept like any other).
async fn drop_cancelled(shared: &Shared, job: i64) {
    lock(&shared.cancelled_jobs).insert(job);
    let dropped = take_waiting(shared, |l| l.job_id == job);
    if !dropped.is_empty() {
        tracing::info!("{}: job {job} cancelled", shared.options.id);
        hand_back(shared, dropped).await;
    }
}

fn take_queue(shared: &Shared) -> Vec<i64> {
    take_waiting(shared, |_| true)
}

/// Takes the waiting cases that `which` picks out of the queue (the others keep their order).
fn take_waiting(shared: &Shared, which: impl Fn(&Leased) -> bool) -> Vec<i64> {
    let mut local = lock(&shared.local);
    let (taken, kept): (Vec<Leased>, Vec<Leased>) = local.queue.drain(..).partition(|l| which(l));
    local.queue.extend(kept);
    taken.into_iter().map(|l| l.case_id).collect()
}

/// Puts newly leased cases in the queue and starts a runner on the pool for each idle thread
/// that has a case to take.
fn enqueue(shared: &Arc<Shared>, cases: Vec<Leased>) {
    let threads = shared.options.threads.max(1);
    let start = {
        let mut local = lock(&shared.local);
        local.queue.extend(cases);
        let start = threads.saturating_sub(local.runners).min(local.queue.len());
        local.runners += start;
        start
    };
    for _ in 0..start {
        let runner = shared.clone();
        shared.pool.spawn(move || run_cases(&runner));
    }
}

/// One pool thread's cases: takes waiting cases one after the other until none is left (or the
/// worker stops), each result to the outbox; no task, channel or wake-up per case. An idle
/// thread goes back to the pool, where a running case's own parallel loops may use it.
fn run_cases(shared: &Shared) {
    loop {
        let leased = {
            let mut local = lock(&shared.local);
            let next = if shared.stopping.load(Ordering::SeqCst) {
                None
            } else {
                local.queue.pop_front()
            };
            match next {
                // counted running before it leaves the lock, so the courier never sees it nowhere
                Some(l) => {
                    local.running += 1;
                    l
                }
                None => {
                    local.runners -= 1;
                    drop(local);
                    shared.courier.notify_one();
                    return;
                }
            }
        };
        let done = run_case(leased);
        note_case_time(shared, done.item.elapsed_s);
        lock(&shared.outbox).push(done);
        lock(&shared.local).running -= 1;
        if courier_has_work(shared) {
            shared.courier.notify_one();
        }
    }
}

/// Whether the courier should go now rather than at its next look (`LINGER`): a batch is full
/// or the queue wants cases.
fn courier_has_work(shared: &Shared) -> bool {
    lock(&shared.outbox).len() >= batch_size(shared) || cases_wanted(shared) > 0
}

fn note_case_time(shared: &Shared, elapsed_s: f64) {
    let mut mean = lock(&shared.mean_case_s);
    *mean = Some(match *mean {
        Some(m) => 0.8 * m + 0.2 * elapsed_s,
        None => elapsed_s,
    });
}

/// Cases to wait here beyond one per thread, so every thread stays busy for `LOOKAHEAD_S`
/// after it finishes (from the mean case time seen so far): none for cases longer than that.
fn lookahead_cases(shared: &Shared) -> usize {
    let threads = shared.options.threads.max(1) as f64;
    match *lock(&shared.mean_case_s) {
        Some(m) if m > 0.0 => ((threads * LOOKAHEAD_S / m).floor() as usize).min(MAX_BATCH),
        _ => 0,
    }
}

/// How many cases to ask for: enough for every idle thread, and to fill the lookahead queue
/// when it is half empty (so leases travel in batches too).
fn cases_wanted(shared: &Shared) -> usize {
    let threads = shared.options.threads.max(1);
    let (waiting, running) = {
        let local = lock(&shared.local);
        (local.queue.len(), local.running)
    };
    let extra = lookahead_cases(shared);
    let in_hand = running + waiting;
    let idle_thread = in_hand < threads;
    let lookahead_low = extra > 0 && waiting * 2 <= extra;
    if idle_thread || lookahead_low {
        (threads + extra).saturating_sub(in_hand).min(MAX_BATCH)
    } else {
        0
    }
}

/// The one task that talks to the coordinator: sends what is finished, asks for what keeps the
/// queue full, and waits when there is neither.
async fn courier(shared: Arc<Shared>, mut stop: watch::Receiver<bool>) {
    loop {
        let stopping = *stop.borrow();
        let want = if stopping { 0 } else { cases_wanted(&shared) };
        let batch = take_ready(&shared, stopping || want > 0);
        if batch.is_empty() && want == 0 {
            // running first: a case thread puts its result in the outbox before it stops
            // counting itself running, so none is missed between the two looks
            if stopping && lock(&shared.local).running == 0 && lock(&shared.outbox).is_empty() {
                return;
            }
            wait_a_little(&shared, &mut stop, LINGER).await;
            continue;
        }
        match exchange(&shared, &batch, want).await {
            Ok(ack) => {
                let got_work = !ack.next.is_empty();
                let stale = accept(&shared, &batch, ack);
                if !stale.is_empty() {
                    lock(&shared.held).extend(stale.iter().copied());
                    hand_back(&shared, stale).await;
                }
                if !got_work && want > 0 && batch.is_empty() {
                    wait_a_little(&shared, &mut stop, IDLE_POLL).await;
                }
            }
            Err(e) => {
                tracing::warn!(
                    "{}: delivering {} results: {e:#}",
                    shared.options.id,
                    batch.len()
                );
                // back to the front, in order: they go with the next attempt
                {
                    let mut outbox = lock(&shared.outbox);
                    let later = std::mem::take(&mut *outbox);
                    *outbox = batch.into_iter().chain(later).collect();
                }
                tokio::time::sleep(RETRY_DELAY).await;
            }
        }
    }
}

/// The outbox's results when they should go now: the courier has a lease query to send anyway,
/// or they fill a batch (one per thread, or the lookahead queue when cases are short: a
/// coordinator pays per batch as well as per item), or the oldest has waited `LINGER`.
fn take_ready(shared: &Shared, going_anyway: bool) -> Vec<Done> {
    let batch = batch_size(shared);
    let mut outbox = lock(&shared.outbox);
    let full = outbox.len() >= batch;
    let old = outbox.first().is_some_and(|d| d.at.elapsed() >= LINGER);
    if going_anyway || full || old {
        std::mem::take(&mut *outbox)
    } else {
        vec![]
    }
}

/// Results that make a batch worth a round trip of their own: one per thread, or the whole
/// lookahead queue when cases are short. Results of short cases go with the request for cases
/// that half the queue makes (a batch costs the coordinator about as much as its first result:
/// at half the queue, results and requests made two round trips where one does).
fn batch_size(shared: &Shared) -> usize {
    shared.options.threads.max(1).max(lookahead_cases(shared))
}

async fn wait_a_little(shared: &Shared, stop: &mut watch::Receiver<bool>, at_most: Duration) {
    tokio::select! {
        () = shared.courier.notified() => {}
        () = tokio::time::sleep(at_most) => {}
        _ = stop.changed() => {}
    }
}

/// One `dpcap/results` round trip.
async fn exchange(shared: &Shared, batch: &[Done], want: usize) -> Result<BatchAck> {
    let raw = shared.raw_results.load(Ordering::Relaxed);
    let (finished, items): (Vec<Finished>, Vec<ItemBytes>) =
        batch.iter().map(|d| wire_item(d, raw)).unzip();
    let header = BatchHeader {
        worker: shared.options.id.clone(),
        model_version: model_version(),
        finished,
        next: want,
        bases: true,
    };
    let bytes = ask(&shared.session, RESULTS_KEY, encode_batch(&header, &items)?).await?;
    Ok(serde_json::from_slice(&bytes)?)
}

/// A finished case's header entry and bytes: with `raw` its result travels as bytes after the
/// header (not copied into it), else inside it as older coordinators read it.
fn wire_item(done: &Done, raw: bool) -> (Finished, ItemBytes<'_>) {
    let (item, series) = (&done.item, done.series.as_slice());
    match &item.outcome {
        Outcome::Done { result } if raw => (
            Finished {
                case_id: item.case_id,
                outcome: Outcome::Done {
                    result: String::new(),
                },
                elapsed_s: item.elapsed_s,
                started_s: item.started_s,
                result_len: result.len(),
                series_len: item.series_len,
            },
            ItemBytes { result, series },
        ),
        _ => (done.item.clone(), ItemBytes { result: "", series }),
    }
}

/// Takes in an acknowledgement: the batch is durable (or refused and handed back), the new
/// cases wait for a thread. Returns the leases of jobs cancelled meanwhile, to hand back.
fn accept(shared: &Arc<Shared>, batch: &[Done], ack: BatchAck) -> Vec<i64> {
    {
        let mut held = lock(&shared.held);
        for d in batch {
            held.remove(&d.item.case_id);
        }
    }
    {
        let mut stats = lock(&shared.stats);
        stats.completed += ack.stored as u64 + ack.duplicates as u64;
        stats.duplicates += ack.duplicates as u64;
    }
    if ack.duplicates > 0 {
        tracing::debug!("{} results had been stored already", ack.duplicates);
    }
    match ack.refused {
        Some(reason) => note_refusal(shared, reason),
        None => lock(&shared.last_refusal).clear(),
    }
    shared.raw_results.store(ack.raw_results, Ordering::Relaxed);
    if ack.lease_s.is_finite() && ack.lease_s > 0.0 {
        *lock(&shared.renew_every) = RENEW_PERIOD.min(Duration::from_secs_f64(ack.lease_s / 3.0));
    }
    let bases = ack.bases;
    let (next, of_cancelled): (Vec<Leased>, Vec<Leased>) = {
        let cancelled = lock(&shared.cancelled_jobs);
        ack.next
            .into_iter()
            .map(|mut l| {
                // an item of a job with a base holds only its own fields
                if let Some(base) = bases.iter().find(|b| b.job_id == l.job_id) {
                    l.work = merge_objects(Some(&base.fields), &l.work);
                }
                l
            })
            .partition(|l| !cancelled.contains(&l.job_id))
    };
    if !next.is_empty() {
        lock(&shared.held).extend(next.iter().map(|l| l.case_id));
        enqueue(shared, next);
    }
    of_cancelled.into_iter().map(|l| l.case_id).collect()
}

/// Logs why no lease came, once per new reason (a refused worker asks four times a second).
fn note_refusal(shared: &Shared, reason: String) {
    let mut last = lock(&shared.last_refusal);
    if *last != reason {
        tracing::warn!("{}: no lease: {reason}", shared.options.id);
        *last = reason;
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

/// Runs a leased case (on the calling pool thread).
fn run_case(leased: Leased) -> Done {
    let started_s = unix_s();
    let started = Instant::now();
    // a panic in the model fails its case, not the worker (the pool would abort on it)
    let computed = std::panic::catch_unwind(|| compute(&leased.work, leased.keep_series))
        .unwrap_or_else(|_| Err("the model panicked on this case".to_string()));
    let (outcome, series) = match computed {
        Ok((result, series)) => (Outcome::Done { result }, series),
        Err(message) => (Outcome::Failed { message }, vec![]),
    };
    let elapsed_s = started.elapsed().as_secs_f64();
    tracing::debug!("case {}: {:.1} ms", leased.case_id, elapsed_s * 1e3);
    Done {
        item: Finished {
            case_id: leased.case_id,
            outcome,
            elapsed_s,
            started_s,
            result_len: 0,
            series_len: series.len(),
        },
        series,
        at: Instant::now(),
    }
}

/// Now, Unix s (None before 1970: a clock that cannot be trusted for a case's start).
fn unix_s() -> Option<f64> {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .ok()
        .map(|d| d.as_secs_f64())
}

/// The summary JSON and, when the coordinator keeps it, the series blob of a work item.
fn compute(work: &str, keep_series: bool) -> Result<(String, Vec<u8>), String> {
    let work = Work::from_json(work).map_err(|e| format!("work item: {e}"))?;
    let output = run_work(&work).map_err(|e| e.to_string())?;
    let result = output.result_json().map_err(|e| e.to_string())?;
    let series = match output.series() {
        Some(s) if keep_series => encode_series(s).map_err(|e| e.to_string())?,
        _ => vec![],
    };
    Ok((result, series))
}

/// Extends the leases of the cases held here, so a case longer than one lease is not handed to
/// another worker meanwhile.
async fn renew_leases(shared: Arc<Shared>) {
    let mut last = Instant::now();
    loop {
        // short ticks: the period is learnt from the first lease, after this task started
        tokio::time::sleep(RENEW_TICK).await;
        if last.elapsed() < *lock(&shared.renew_every) {
            continue;
        }
        last = Instant::now();
        let case_ids: Vec<i64> = lock(&shared.held).iter().copied().collect();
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

async fn hand_back(shared: &Shared, case_ids: Vec<i64>) {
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
            {
                let mut held = lock(&shared.held);
                for id in &case_ids {
                    held.remove(id);
                }
            }
            lock(&shared.stats).handed_back += case_ids.len() as u64;
            tracing::info!("{}: handed back cases {case_ids:?}", shared.options.id);
        }
        Err(e) => tracing::warn!("{}: handing back {case_ids:?}: {e}", shared.options.id),
    }
}
