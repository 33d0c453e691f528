//! Service benchmarks with real processes: the paper's grid through `dpcap-server` and
//! `dpcap-worker`s over zenoh against the same grid in process; one worker thread against two
//! worker processes of one thread; near-free work items through one coordinator; job
//! submission latency; the event stream's rate; a 1,000-variant design study (`-- study`).
//!
//! `cargo bench -p dpcap-tests --bench service` prints every figure (medians of the repeats).

use std::time::{Duration, Instant};

use dpcap_shared::capability::dynamic_capability::{CaseSettings, grid_cases};
use dpcap_tests::service::{
    Process, Server, call, events, free_port, submit, wait_for, worker_with,
};
use dpcap_tests::tug;
use serde_json::{Value, json};

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");
const WORKER: &str = env!("CARGO_BIN_EXE_it-worker");

/// The server and worker binaries: this build's, or with `DPCAP_BENCH_BIN_DIR` that folder's
/// `it-server` and `it-worker` (another commit's build, to alternate against in one run).
fn binaries() -> (String, String) {
    match std::env::var("DPCAP_BENCH_BIN_DIR") {
        Ok(dir) => (format!("{dir}/it-server"), format!("{dir}/it-worker")),
        Err(_) => (SERVER.to_string(), WORKER.to_string()),
    }
}
const REPEATS: usize = 3;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn paper_grid() -> (Vec<f64>, Vec<f64>) {
    let speeds = (6..=15).map(f64::from).collect();
    let directions = (0..=18).map(|i| f64::from(i) * 10.0).collect();
    (speeds, directions)
}

fn grid_job(speeds: &[f64], directions: &[f64], duration_s: f64) -> Value {
    json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": speeds,
           "directions_deg": directions, "duration_s": duration_s})
}

/// A fresh coordinator (fresh database: nothing to reuse) with `workers` processes of
/// `threads` threads each, or embedded worker threads when `workers` is 0.
fn cluster(dir: &std::path::Path, workers: usize, threads: usize) -> (Server, Vec<Process>) {
    cluster_with(dir, workers, threads, &[])
}

/// As `cluster`, with extra flags for the server and for each worker.
fn cluster_with(
    dir: &std::path::Path,
    workers: usize,
    threads: usize,
    flags: &[&str],
) -> (Server, Vec<Process>) {
    let port = free_port();
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let embedded = if workers == 0 { threads } else { 0 };
    let db = dir.join(format!("bench-{port}.sqlite"));
    let embedded = embedded.to_string();
    let mut server_flags = vec!["--workers", &embedded, "--zenoh-listen", &endpoint];
    server_flags.extend_from_slice(flags);
    let (server_exe, worker_exe) = binaries();
    let server = Server::start(&server_exe, &db, &server_flags);
    let procs: Vec<Process> = (0..workers)
        .map(|_| worker_with(&worker_exe, &endpoint, threads, flags, None))
        .collect();
    let expected = if workers == 0 { 1 } else { workers };
    // a figure measured on fewer workers than it says would be wrong: they must all be there
    let alive = |w: &Value| w["workers"].as_array().map_or(0, Vec::len);
    let workers = wait_for(&server.api("workers"), |w| alive(w) >= expected, 10);
    assert!(
        alive(&workers) >= expected,
        "{expected} workers within 10 s: {workers}"
    );
    (server, procs)
}

/// Wall time from the POST to the `end` event, s.
fn through_service(dir: &std::path::Path, workers: usize, threads: usize, job: &Value) -> f64 {
    let (server, _procs) = cluster(dir, workers, threads);
    let started = Instant::now();
    let id = submit(&server, job)["id"].as_i64().expect("job id");
    let followed = events(&server, id);
    let wall = started.elapsed().as_secs_f64();
    assert_eq!(
        followed.last().map(|e| e.1["status"].clone()),
        Some(json!("done"))
    );
    wall
}

fn in_process(speeds: &[f64], directions: &[f64], duration_s: f64) -> f64 {
    let vessel = tug();
    let settings = CaseSettings {
        duration_s,
        ..CaseSettings::default()
    };
    let cases = grid_cases(speeds, directions, 1);
    let started = Instant::now();
    dpcap_shared::work::parallel::run_cases(&vessel, &settings, &cases, &|_| {})
        .expect("the grid runs");
    started.elapsed().as_secs_f64()
}

/// CPU time a process has used so far, s (utime + stime of /proc/<pid>/stat, 100 ticks/s).
fn cpu_s(pid: u32) -> f64 {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
    let after = stat.rsplit_once(')').map_or("", |(_, rest)| rest);
    let fields: Vec<&str> = after.split_whitespace().collect();
    let ticks = |i: usize| {
        fields
            .get(i)
            .and_then(|f| f.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    // after the command come the fields from 3 (state) on: utime is field 14, stime 15
    (ticks(11) + ticks(12)) / 100.0
}

/// Short cases through a pure coordinator (`--workers 0`) fed by worker processes: results/s
/// and the coordinator's CPU per case, the wall time from the POST to the job's end.
fn short_cases(dir: &std::path::Path, cores: usize) {
    let cases = grid_job(
        &(1..=40).map(f64::from).collect::<Vec<_>>(),
        &(0..100).map(|d| f64::from(d) * 3.6).collect::<Vec<_>>(),
        1.0,
    );
    for (workers, threads, nice) in [(1, cores, "10"), (1, cores, "0"), (2, 1, "10"), (2, 1, "0")] {
        let mut rates = vec![];
        let mut cpu_per_case = vec![];
        for _ in 0..REPEATS {
            let (server, _procs) = cluster_with(dir, workers, threads, &["--case-nice", nice]);
            let pid = server.process.child.id();
            let before = cpu_s(pid);
            let started = Instant::now();
            let id = submit(&server, &cases)["id"].as_i64().expect("job id");
            let followed = events(&server, id);
            let wall = started.elapsed().as_secs_f64();
            let end = followed.last().expect("an end event");
            assert_eq!(end.1["status"], json!("done"));
            let total = end.1["progress"]["total"].as_f64().unwrap_or(0.0);
            rates.push(total / wall);
            cpu_per_case.push((cpu_s(pid) - before) / total * 1e3);
        }
        println!(
            "short cases (4,000 x 1 s): {workers} worker(s) x {threads} thread(s), case threads at nice {nice}, \
             on a pure coordinator: {:.0} results/s, coordinator CPU {:.3} ms per case",
            median(rates),
            median(cpu_per_case)
        );
    }
}

/// Work items that cost almost nothing on a worker, through one pure coordinator
/// (`--workers 0`): a 40,000-case sweep whose cases are one integration step each (`duration_s`
/// equal to `dt_s`), real cases of a real sweep, each stored by its content hash. The figures:
/// results/s from the POST to the job's end, the coordinator's CPU per item (from before the
/// POST to the end: planning, the batches, the event stream), of which the submission (POST to
/// 202), and the workers' CPU per item, medians of 3.
fn trivial_cases(dir: &std::path::Path, cores: usize) {
    const SPEEDS: usize = 200;
    const DIRECTIONS: usize = 200;
    let total = (SPEEDS * DIRECTIONS) as f64;
    let mut job = grid_job(
        &(1..=SPEEDS).map(|s| s as f64 * 0.1).collect::<Vec<_>>(),
        &(0..DIRECTIONS).map(|d| d as f64 * 1.8).collect::<Vec<_>>(),
        0.05,
    );
    job["dt_s"] = json!(0.05);
    for (workers, threads) in [(1, cores), (2, 1)] {
        let (mut rates, mut coordinator, mut submission, mut worker) =
            (vec![], vec![], vec![], vec![]);
        for _ in 0..REPEATS {
            let (server, procs) = cluster_with(dir, workers, threads, &["--case-nice", "0"]);
            let pid = server.process.child.id();
            let workers_cpu = || -> f64 { procs.iter().map(|p| cpu_s(p.child.id())).sum() };
            let (before, workers_before) = (cpu_s(pid), workers_cpu());
            let started = Instant::now();
            let id = submit(&server, &job)["id"].as_i64().expect("job id");
            let submitted = cpu_s(pid);
            let followed = events(&server, id);
            let wall = started.elapsed().as_secs_f64();
            let end = followed.last().expect("an end event");
            assert_eq!(end.1["status"], json!("done"));
            assert_eq!(end.1["progress"]["total"].as_f64(), Some(total));
            assert_eq!(end.1["progress"]["done"].as_f64(), Some(total));
            rates.push(total / wall);
            coordinator.push((cpu_s(pid) - before) / total * 1e3);
            submission.push((submitted - before) / total * 1e3);
            worker.push((workers_cpu() - workers_before) / total * 1e3);
        }
        println!(
            "trivial items (40,000 sweep cases of one 0.05 s step): {workers} worker(s) x {threads} thread(s) \
             on a pure coordinator: {:.0} results/s, coordinator CPU {:.4} ms per item \
             (submission {:.4} ms of it), workers' CPU {:.4} ms per item",
            median(rates),
            median(coordinator),
            median(submission),
            median(worker)
        );
    }
}

/// Median latency of `n` GETs of `url`, ms.
fn get_ms(url: &str, n: usize) -> f64 {
    let times = (0..n)
        .map(|_| {
            let started = Instant::now();
            let (status, _, _) = call("GET", url, None);
            assert_eq!(status, 200, "{url}");
            started.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    median(times)
}

fn file_mb(path: &std::path::Path) -> f64 {
    let size = |p: &std::path::Path| std::fs::metadata(p).map_or(0, |m| m.len());
    let wal = path.with_extension("sqlite-wal");
    (size(path) + size(&wal)) as f64 / 1e6
}

/// A 100,000-case sweep (100 speeds x 1,000 directions, 1 s cases): submission time, database
/// size, and the latency of progress, polar and a page of cases while it runs and after.
fn large_job(dir: &std::path::Path, cores: usize) {
    let (server, _procs) = cluster(dir, 0, cores);
    let db = std::fs::read_dir(dir)
        .expect("bench dir")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "sqlite"))
        .max_by_key(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok())
        .expect("the cluster's database");
    let before = file_mb(&db);
    let job = grid_job(
        &(1..=100).map(|s| f64::from(s) * 0.2).collect::<Vec<_>>(),
        &(0..1000).map(|d| f64::from(d) * 0.36).collect::<Vec<_>>(),
        1.0,
    );
    let started = Instant::now();
    let id = submit(&server, &job)["id"].as_i64().expect("job id");
    let submit_s = started.elapsed().as_secs_f64();
    std::thread::sleep(Duration::from_secs(2));
    let running = |what: &str| server.api(&format!("jobs/{id}{what}"));
    let (_, _, progress) = call("GET", &running(""), None);
    println!(
        "100,000-case sweep: submitted in {submit_s:.3} s; database {:.1} MB after submission (+{:.1} MB); \
         while running ({} done): GET job {:.2} ms, polar {:.2} ms, cases?limit=100 {:.2} ms (medians of 20)",
        file_mb(&db),
        file_mb(&db) - before,
        progress["progress"]["done"],
        get_ms(&running(""), 20),
        get_ms(&running("/polar"), 20),
        get_ms(&running("/cases?limit=100&cursor=50000"), 20),
    );
    let followed = events(&server, id);
    let wall = started.elapsed().as_secs_f64();
    assert_eq!(
        followed.last().map(|e| e.1["status"].clone()),
        Some(json!("done"))
    );
    let first_polar = get_ms(&running("/polar"), 1);
    println!(
        "100,000-case sweep done in {wall:.1} s ({:.0} cases/s); database {:.1} MB; then the first polar \
         (reads every case) {first_polar:.0} ms; GET job {:.2} ms, polar {:.2} ms, cases?limit=100 {:.2} ms",
        100_000.0 / wall,
        file_mb(&db),
        get_ms(&running(""), 20),
        get_ms(&running("/polar"), 20),
        get_ms(&running("/cases?limit=100&cursor=50000"), 20),
    );
}

/// Resident and peak memory of a process, MB (VmRSS, VmHWM).
fn memory_mb(pid: u32) -> (f64, f64) {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    let kb = |key: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(key))
            .and_then(|v| v.split_whitespace().next()?.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    (kb("VmRSS:") / 1e3, kb("VmHWM:") / 1e3)
}

/// The load test: a sweep running on the embedded workers, 200 event streams open on it, and
/// 50 clients each submitting small jobs and reading them back for 20 s. Every response is
/// checked, and any error (a refused or failed request, a status other than 202/200, a stream
/// that does not open with 200 or ends without its `end` event, a client thread that panicked)
/// fails the bench after the figures are printed; the figure is the latency of
/// `GET /api/v1/jobs/{id}` (p50, p99, max).
/// What a load test's clients measured.
struct LoadFigures {
    /// `GET /api/v1/jobs/{id}` latencies, ms, sorted
    latencies: Vec<f64>,
    errors: usize,
    /// what the event streams carried: kB (Rust clients) or streams that ended (Python)
    streams: String,
    /// cases of the long sweep done when the clients stopped
    sweep_done: u64,
}

/// 50 clients submitting small sweeps and reading each back, beside 200 event streams on an
/// 864-case sweep, all on the machine's cores: the clients in Rust (`python` false) or in
/// Python (`tests/load/clients.py`, as a design tool or a notebook would call the API).
fn load(dir: &std::path::Path, cores: usize, python: bool) {
    const CLIENTS: usize = 50;
    const STREAMS: usize = 200;
    const FOR: Duration = Duration::from_secs(20);
    let (server, _procs) = cluster(dir, 0, cores);
    let pid = server.process.child.id();
    let idle = memory_mb(pid);
    // cases of 1 h: the sweep must outlast the clients (asserted below)
    let sweep = grid_job(
        &(4..=15).map(f64::from).collect::<Vec<_>>(),
        &(0..72).map(|d| f64::from(d) * 5.0).collect::<Vec<_>>(),
        3600.0,
    );
    let sweep_id = submit(&server, &sweep)["id"].as_i64().expect("job id");
    let mut peak = 0.0f64;
    let mut watch = |done: &dyn Fn() -> bool| {
        while !done() {
            std::thread::sleep(Duration::from_millis(500));
            peak = peak.max(memory_mb(pid).0);
        }
    };
    let run = LoadRun {
        server: &server,
        sweep_id,
        clients: CLIENTS,
        streams: STREAMS,
        run_for: FOR,
    };
    let mut figures = if python {
        python_clients(&run, &mut watch)
    } else {
        rust_clients(&run, &mut watch)
    };
    let latencies = &mut figures.latencies;
    assert!(!latencies.is_empty(), "no GET job answered");
    latencies.sort_by(f64::total_cmp);
    let rss_under_load = memory_mb(pid);
    let done_meanwhile = figures.sweep_done;
    let followed = events(&server, sweep_id);
    let at = |q: f64| latencies[((latencies.len() as f64 - 1.0) * q).round() as usize];
    println!(
        "load ({} clients): {CLIENTS} clients x {:.0} s with {STREAMS} event streams open and a {}-case \
         sweep running ({} done meanwhile): {} GET job answered, p50 {:.2} ms, p99 {:.2} ms, max {:.2} ms; \
         {} errors; {}, the sweep ended {}; server memory idle {:.0} MB, peak under load {:.0} MB, \
         after {:.0} MB (high-water mark {:.0} MB)",
        if python { "Python" } else { "Rust" },
        FOR.as_secs_f64(),
        12 * 72,
        done_meanwhile,
        latencies.len(),
        at(0.5),
        at(0.99),
        latencies.last().copied().unwrap_or(f64::NAN),
        figures.errors,
        figures.streams,
        followed
            .last()
            .map_or("?".to_string(), |e| e.1["status"].to_string()),
        idle.0,
        peak,
        rss_under_load.0,
        rss_under_load.1
    );
    assert_eq!(
        figures.errors, 0,
        "load: {} errors (see above)",
        figures.errors
    );
    // the streams end with the sweep: it was still running when the clients' last read
    assert!(
        done_meanwhile < 12 * 72,
        "the sweep ended before the clients did: no load beside them"
    );
    assert_eq!(
        followed.last().map(|e| e.1["status"].clone()),
        Some(json!("done")),
        "the sweep under load ends done"
    );
}

/// What a load test's clients are told: the server, the long sweep whose events they follow,
/// how many clients and streams, for how long.
struct LoadRun<'a> {
    server: &'a Server,
    sweep_id: i64,
    clients: usize,
    streams: usize,
    run_for: Duration,
}

/// The load test's clients as threads of this process; `watch` runs while they do.
fn rust_clients(run: &LoadRun, watch: &mut dyn FnMut(&dyn Fn() -> bool)) -> LoadFigures {
    let LoadRun {
        server,
        sweep_id,
        clients,
        streams,
        run_for,
    } = *run;
    use std::io::Read;
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    let stop = Arc::new(AtomicBool::new(false));
    let errors = Arc::new(AtomicUsize::new(0));
    let events_url = server.api(&format!("jobs/{sweep_id}/events"));
    let streams: Vec<_> = (0..streams)
        .map(|_| {
            let (url, errors) = (events_url.clone(), errors.clone());
            std::thread::spawn(move || {
                let response = match dpcap_tests::service::agent().get(&url).call() {
                    Ok(r) if r.status().as_u16() == 200 => r,
                    _ => {
                        errors.fetch_add(1, Ordering::Relaxed);
                        return 0;
                    }
                };
                let mut reader = response.into_body().into_reader();
                let (mut buf, mut text) = ([0u8; 4096], Vec::new());
                loop {
                    match reader.read(&mut buf) {
                        Ok(0) => break,
                        Ok(n) => text.extend_from_slice(&buf[..n]),
                        Err(_) => {
                            errors.fetch_add(1, Ordering::Relaxed);
                            break;
                        }
                    }
                }
                if !String::from_utf8_lossy(&text).contains("event: end") {
                    errors.fetch_add(1, Ordering::Relaxed);
                }
                text.len()
            })
        })
        .collect();
    std::thread::sleep(Duration::from_secs(1));
    let clients: Vec<_> = (0..clients)
        .map(|c| {
            let (api, stop, errors) = (server.api(""), stop.clone(), errors.clone());
            std::thread::spawn(move || {
                let mut latencies = vec![];
                let mut n = 0;
                while !stop.load(Ordering::Relaxed) {
                    n += 1;
                    let job = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6 + c % 5],
                                     "directions_deg": [n % 36 * 10], "duration_s": 10});
                    let (status, _, accepted) = call("POST", &format!("{api}jobs"), Some(&job.to_string()));
                    let Some(id) = accepted["id"].as_i64().filter(|_| status == 202) else {
                        errors.fetch_add(1, Ordering::Relaxed);
                        continue;
                    };
                    for path in [format!("jobs/{id}"), format!("jobs/{id}/cases"), format!("jobs/{id}/polar")] {
                        let started = Instant::now();
                        let (status, _, _) = call("GET", &format!("{api}{path}"), None);
                        if path == format!("jobs/{id}") {
                            latencies.push(started.elapsed().as_secs_f64() * 1e3);
                        }
                        if status != 200 {
                            errors.fetch_add(1, Ordering::Relaxed);
                        }
                    }
                }
                latencies
            })
        })
        .collect();
    let started = Instant::now();
    watch(&|| started.elapsed() >= run_for);
    stop.store(true, Ordering::Relaxed);
    let latencies: Vec<f64> = clients
        .into_iter()
        .flat_map(|c| {
            c.join().unwrap_or_else(|_| {
                errors.fetch_add(1, Ordering::Relaxed);
                vec![]
            })
        })
        .collect();
    let (_, _, sweep) = call("GET", &server.api(&format!("jobs/{sweep_id}")), None);
    // the streams end with the sweep
    let streamed: usize = streams
        .into_iter()
        .map(|t| {
            t.join().unwrap_or_else(|_| {
                errors.fetch_add(1, Ordering::Relaxed);
                0
            })
        })
        .sum();
    LoadFigures {
        latencies,
        errors: errors.load(Ordering::Relaxed),
        streams: format!("{} kB streamed", streamed / 1000),
        sweep_done: sweep["progress"]["done"].as_u64().unwrap_or(u64::MAX),
    }
}

/// The load test's clients as Python processes (`tests/load/clients.py`, with `requests`; the
/// interpreter is `DPCAP_PYTHON` or `python3`): fails, never skips, where they cannot run.
fn python_clients(run: &LoadRun, watch: &mut dyn FnMut(&dyn Fn() -> bool)) -> LoadFigures {
    let python = std::env::var("DPCAP_PYTHON").unwrap_or_else(|_| "python3".into());
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/load/clients.py");
    let mut child = std::process::Command::new(&python)
        .arg(script)
        .args(["--api", &run.server.api("")])
        .args(["--job", &run.sweep_id.to_string()])
        .args(["--clients", &run.clients.to_string()])
        .args(["--streams", &run.streams.to_string()])
        .args(["--seconds", &run.run_for.as_secs_f64().to_string()])
        // one interpreter for all clients: DPCAP_LOAD_PROCESSES=1 (their GIL waits then count)
        .args([
            "--processes",
            &std::env::var("DPCAP_LOAD_PROCESSES").unwrap_or_else(|_| run.clients.to_string()),
        ])
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{python} {script} does not start: {e}"));
    // read while it runs: its figures are more than a pipe holds
    let mut stdout = child.stdout.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut text = String::new();
        std::io::Read::read_to_string(&mut stdout, &mut text).map(|_| text)
    });
    let child = std::sync::Mutex::new(child);
    watch(&|| {
        child
            .lock()
            .map(|mut c| !matches!(c.try_wait(), Ok(None)))
            .unwrap_or(true)
    });
    let status = child
        .into_inner()
        .expect("the clients' process")
        .wait()
        .expect("the Python clients end");
    assert!(status.success(), "the Python clients failed: {status}");
    let text = reader
        .join()
        .expect("the reader")
        .expect("the clients' output");
    let figures: Value = serde_json::from_str(text.trim())
        .unwrap_or_else(|e| panic!("the Python clients printed no figures ({e}): {text}"));
    let latencies = figures["latencies_ms"]
        .as_array()
        .map(|v| v.iter().filter_map(Value::as_f64).collect())
        .unwrap_or_default();
    LoadFigures {
        latencies,
        errors: figures["errors"].as_u64().unwrap_or(u64::MAX) as usize,
        streams: format!(
            "{} of {} streams ended with the sweep",
            figures["streams_ended"], run.streams
        ),
        sweep_done: figures["sweep_done"].as_u64().unwrap_or(u64::MAX),
    }
}

fn main() {
    // `cargo bench` passes --bench; `cargo test --benches` runs this too: keep that quick
    if !std::env::args().any(|a| a == "--bench") {
        println!("service bench: run with `cargo bench -p dpcap-tests --bench service`");
        return;
    }
    // `-- short` (or grid, latency, events) runs only that part
    let only: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    let part = |name: &str| only.is_empty() || only.iter().any(|o| o == name);
    let tmp = tempfile::tempdir().expect("temp dir");
    let dir = tmp.path();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if part("short") {
        short_cases(dir, cores);
    }
    if part("trivial") {
        trivial_cases(dir, cores);
    }
    if part("load") {
        load(dir, cores, false);
    }
    if part("load-python") {
        load(dir, cores, true);
    }
    if part("large") {
        large_job(dir, cores);
    }
    if part("grid") {
        grid(dir, cores);
    }
    if part("latency") {
        latency(dir);
    }
    if part("operability") {
        operability(dir, cores);
    }
    if part("events") {
        event_stream(dir, cores);
    }
    if part("study") {
        study(dir, cores);
    }
}

/// psv-80's three axes of ten values: the tunnels' power (BT2 with BT1), the azimuths' power
/// (AZ2 with AZ1) and the wind area: 1,000 variants, each a Level 1 in 36 directions.
fn thousand_variants(details: bool) -> Value {
    json!({"kind": "study", "vessel": "psv-80", "details": details,
           "axes": [
               {"path": "thrusters.BT1.power_kw", "values": {"from": 600.0, "to": 1500.0, "step": 100.0}},
               {"path": "thrusters.AZ1.power_kw", "values": {"from": 1600.0, "to": 2500.0, "step": 100.0}},
               {"path": "wind.lateral_area", "values": {"from": 500.0, "to": 950.0, "step": 50.0}}],
           "links": [
               {"path": "thrusters.BT2.power_kw", "follows": "thrusters.BT1.power_kw"},
               {"path": "thrusters.AZ2.power_kw", "follows": "thrusters.AZ1.power_kw"}]})
}

/// A 1,000-variant Level 1 study through the service: the wall time from the POST to the end
/// event on 1 and 2 worker processes of one thread (and one of two threads), the coordinator's
/// CPU per variant, and the same study in process on all cores.
fn study(dir: &std::path::Path, cores: usize) {
    for details in [true, false] {
        study_with(dir, cores, details);
    }
}

fn study_with(dir: &std::path::Path, cores: usize, details: bool) {
    let job = thousand_variants(details);
    let mut walls = std::collections::BTreeMap::new();
    for (workers, threads) in [(1, 1), (2, 1), (1, cores)] {
        let mut wall = vec![];
        let mut cpu_per_variant = vec![];
        for _ in 0..REPEATS {
            let (server, _procs) = cluster(dir, workers, threads);
            let pid = server.process.child.id();
            let before = cpu_s(pid);
            let started = Instant::now();
            let id = submit(&server, &job)["id"].as_i64().expect("job id");
            let followed = events(&server, id);
            wall.push(started.elapsed().as_secs_f64());
            assert_eq!(
                followed.last().map(|e| e.1["status"].clone()),
                Some(json!("done"))
            );
            cpu_per_variant.push((cpu_s(pid) - before) / 1000.0 * 1e3);
            // the JSON carries each variant's Level 1 in full (tens of MB here): the CSV rows
            let (status, _, csv) = call(
                "GET",
                &server.api(&format!("jobs/{id}/study?format=csv")),
                None,
            );
            assert_eq!(status, 200, "{csv}");
            let text = csv.as_str().expect("CSV text");
            let mut rows = text.lines();
            let header: Vec<&str> = rows.next().expect("a header").split(',').collect();
            let at = header
                .iter()
                .position(|c| *c == "status")
                .expect("a status column");
            let rows: Vec<&str> = rows.collect();
            let failed = rows
                .iter()
                .filter(|r| r.split(',').nth(at) != Some("ok"))
                .count();
            assert_eq!((rows.len(), failed), (1000, 0), "1,000 variants, 0 failed");
        }
        let median_wall = median(wall);
        walls.insert((workers, threads), median_wall);
        println!(
            "study (1,000 psv-80 variants, Level 1 in 36 directions, details {details}): \
             {workers} worker(s) x {threads} thread(s): {median_wall:.2} s, coordinator CPU \
             {:.3} ms per variant; 0 failed",
            median(cpu_per_variant)
        );
    }
    println!(
        "study (details {details}): 2 workers x 1 thread against 1 x 1: {:.2}x",
        walls[&(1, 1)] / walls[&(2, 1)]
    );
    let vessel = dpcap_shared::Vessel::builtin("psv-80").expect("psv-80");
    let in_process = |threads: usize| -> f64 {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool");
        let times = (0..REPEATS)
            .map(|_| {
                let started = Instant::now();
                let request: dpcap_server::service::study::StudyRequest =
                    serde_json::from_value(job.clone()).expect("the request");
                let planned = request.study(&vessel, None).expect("the study");
                let r = pool
                    .install(|| {
                        dpcap_shared::capability::study::run_study(
                            &vessel,
                            &planned,
                            &dpcap_shared::work::parallel::AllVariants,
                        )
                    })
                    .expect("it runs");
                assert_eq!(r.variants.len(), 1000);
                started.elapsed().as_secs_f64()
            })
            .collect();
        median(times)
    };
    let (one, all) = (in_process(1), in_process(cores));
    // the machine's own gain from its second core bounds what a second worker can add
    println!(
        "study in process: 1 rayon thread {one:.2} s, {cores} threads {all:.2} s ({:.2}x)",
        one / all
    );
}

fn grid(dir: &std::path::Path, cores: usize) {
    let (speeds, directions) = paper_grid();
    let job = grid_job(&speeds, &directions, 600.0);
    println!(
        "machine: {cores} cores; paper grid {} x {} x 600 s",
        speeds.len(),
        directions.len()
    );

    let mut local = vec![];
    let mut remote = vec![];
    let mut embedded = vec![];
    for _ in 0..REPEATS {
        local.push(in_process(&speeds, &directions, 600.0));
        remote.push(through_service(dir, 1, cores, &job));
        embedded.push(through_service(dir, 0, cores, &job));
    }
    let (l, r, e) = (median(local), median(remote), median(embedded));
    println!("paper grid in process ({cores} rayon threads): {l:.3} s");
    println!(
        "paper grid via server + 1 dpcap-worker --threads {cores}: {r:.3} s, overhead {:+.1} %",
        (r / l - 1.0) * 100.0
    );
    println!(
        "paper grid via server --workers {cores} (embedded): {e:.3} s, overhead {:+.1} %",
        (e / l - 1.0) * 100.0
    );

    let mut one = vec![];
    let mut two = vec![];
    for _ in 0..REPEATS {
        one.push(through_service(dir, 1, 1, &job));
        two.push(through_service(dir, 2, 1, &job));
    }
    let (o, t) = (median(one), median(two));
    println!(
        "paper grid, 1 worker x 1 thread: {o:.3} s; 2 workers x 1 thread: {t:.3} s; speed-up {:.2}x",
        o / t
    );
}

/// Submission latency on a coordinator alone (a worker would take the jobs).
fn latency(dir: &std::path::Path) {
    let (speeds, directions) = paper_grid();
    let job = grid_job(&speeds, &directions, 600.0);
    let db = dir.join("latency.sqlite");
    let server = Server::start(&binaries().0, &db, &["--workers", "0"]);
    for (label, job) in [
        ("1 case", grid_job(&[6.0], &[0.0], 600.0)),
        ("190 cases (paper grid)", job.clone()),
        (
            "10,000 cases",
            grid_job(
                &(1..=100).map(f64::from).collect::<Vec<_>>(),
                &(0..100).map(|d| f64::from(d) * 3.6).collect::<Vec<_>>(),
                600.0,
            ),
        ),
    ] {
        let n = if label.starts_with("10,000") { 5 } else { 30 };
        let times: Vec<f64> = (0..n)
            .map(|_| {
                let started = Instant::now();
                submit(&server, &job);
                started.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        println!(
            "submission latency, {label}: median {:.2} ms over {n}",
            median(times)
        );
    }
}

/// The event stream: many short cases, so progress outpaces the stream.
fn event_stream(dir: &std::path::Path, cores: usize) {
    let (server, _procs) = cluster(dir, 0, cores);
    let many = grid_job(
        &(1..=25).map(f64::from).collect::<Vec<_>>(),
        &(0..=36).map(|d| f64::from(d) * 10.0).collect::<Vec<_>>(),
        60.0,
    );
    let id = submit(&server, &many)["id"].as_i64().expect("job id");
    let started = Instant::now();
    let followed = events(&server, id);
    let wall = started.elapsed().as_secs_f64();
    let total = followed
        .last()
        .and_then(|e| e.1["progress"]["total"].as_i64())
        .unwrap_or(0);
    println!(
        "event stream: {} events in {wall:.2} s ({:.1} events/s) for {total} cases ({:.0} cases/s)",
        followed.len(),
        followed.len() as f64 / wall,
        total as f64 / wall
    );
}

/// The NORA3 year (`../shared/data/metocean/`, or `$DPCAP_METOCEAN_DIR`): a bench without it
/// fails, naming where it looked.
fn nora3_year() -> (std::path::PathBuf, String) {
    let dir = std::env::var_os("DPCAP_METOCEAN_DIR").map_or_else(
        || std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/data/metocean"),
        std::path::PathBuf::from,
    );
    let path = dir.join("nora3-southern-north-sea-2000-hourly.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "the NORA3 year at {}: {e} (set DPCAP_METOCEAN_DIR)",
            path.display()
        )
    });
    (path, text)
}

/// The NORA3 year x 36 headings x intact and each group lost on psv-80: in process on one
/// thread and on every core, and through the service with 1 and with 2 embedded worker
/// threads (upload, job, answer); every answer equal to the in-process one.
fn operability(dir: &std::path::Path, cores: usize) {
    use dpcap_shared::capability::site::hindcast::{FileConventions, ReadOptions, read_csv};
    use dpcap_shared::capability::site::operability::{
        OperabilityOptions, OperabilityRequest, report,
    };
    use dpcap_shared::capability::site::utilisation::{SiteModel, SiteOptions};
    let (_, text) = nora3_year();
    let vessel = dpcap_shared::Vessel::builtin("psv-80").expect("psv-80");
    let reading = ReadOptions {
        conventions: FileConventions::of(text.as_bytes()),
        ..ReadOptions::default()
    };
    let series = read_csv(text.as_bytes(), &reading).expect("the NORA3 year reads");
    let headings: Vec<f64> = (0..36).map(|k| f64::from(k) * 10.0).collect();
    let request = OperabilityRequest {
        headings_deg: headings.clone(),
        failures: true,
        options: OperabilityOptions {
            utilisation_limit: 1.0,
            window_hours: Some(12.0),
            sector_deg: None,
        },
    };
    let model = SiteModel::new(&vessel, SiteOptions::default()).expect("psv-80 has Level 1 data");
    let questions = series.weather.len() * headings.len() * model.cases.len();
    println!(
        "machine: {cores} cores; psv-80, NORA3 2000 ({} h) x 36 headings x {} conditions = {questions} questions",
        series.weather.len(),
        model.cases.len()
    );
    let in_process = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool");
        let started = Instant::now();
        let table = pool.install(|| {
            dpcap_shared::work::parallel::site_utilisation_table(&model, &series, &headings, true)
        });
        let wall = started.elapsed().as_secs_f64();
        let answer = report(
            &model,
            &series,
            &table.expect("the table"),
            &request,
            None,
            None,
            None,
        );
        (wall, serde_json::to_value(&answer.result).expect("JSON"))
    };
    let job = |id: &str| {
        json!({"kind": "operability", "vessel": "psv-80", "hindcast": id,
        "options": {"failures": true, "window_hours": 12.0}})
    };
    let service = |threads: usize| {
        let (server, _procs) = cluster(dir, 0, threads);
        let started = Instant::now();
        let (status, stored) = dpcap_tests::service::upload_hindcast(&server, "?name=nora3", &text);
        assert_eq!(status, 201, "{stored}");
        let id = submit(&server, &job(stored["id"].as_str().expect("an id")))["id"]
            .as_i64()
            .expect("job id");
        let followed = events(&server, id);
        assert_eq!(
            followed.last().map(|e| e.1["status"].clone()),
            Some(json!("done"))
        );
        let (status, _, answer) = call("GET", &server.api(&format!("jobs/{id}/operability")), None);
        assert_eq!(status, 200, "{answer}");
        (started.elapsed().as_secs_f64(), answer)
    };
    let (mut one, mut all, mut s1, mut s2) = (vec![], vec![], vec![], vec![]);
    let mut errors = 0;
    let mut reference: Value;
    for _ in 0..REPEATS {
        let (t, a) = in_process(1);
        one.push(t);
        reference = a;
        let (t, a) = in_process(cores);
        all.push(t);
        errors += usize::from(a != reference);
        for (threads, times) in [(1, &mut s1), (cores.min(2), &mut s2)] {
            let (t, mut answer) = service(threads);
            times.push(t);
            for key in [
                "vessel",
                "edition",
                "dynamic_factor",
                "conventions",
                "criterion",
                "source",
                "credit",
                "file_conventions",
            ] {
                answer.as_object_mut().map(|o| o.remove(key));
            }
            errors += usize::from(answer != reference);
        }
    }
    let (one, all, s1, s2) = (median(one), median(all), median(s1), median(s2));
    println!(
        "operability, in process: 1 thread {one:.2} s ({:.1} us per question), {cores} threads {all:.2} s ({:.2}x)",
        1e6 * one / questions as f64,
        one / all
    );
    println!(
        "operability, through the service (upload, job, answer): 1 worker thread {s1:.2} s, 2 {s2:.2} s ({:.2}x); service / in process on 2: {:.2}",
        s1 / s2,
        s2 / all
    );
    println!("operability: {errors} answers differing from the in-process one");
    assert_eq!(errors, 0, "every answer is the in-process one");
}
