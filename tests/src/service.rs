//! The service as real processes: a `dpcap-server` on a SQLite file, `dpcap-worker`s over zenoh
//! on loopback, and HTTP calls to them.

use std::io::{BufRead, BufReader};
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

/// A running process, killed (kill -9) when dropped.
pub struct Process {
    pub child: Child,
}

impl Process {
    /// kill -9: no shutdown, no goodbye.
    pub fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// SIGTERM, then waits for the exit; returns whether it exited within `within`.
    pub fn terminate(&mut self, within: Duration) -> bool {
        let _ = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status();
        let deadline = Instant::now() + within;
        while Instant::now() < deadline {
            if let Ok(Some(_)) = self.child.try_wait() {
                return true;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        false
    }
}

impl Drop for Process {
    fn drop(&mut self) {
        self.kill();
    }
}

/// A free TCP port on loopback (for zenoh endpoints a test must know in advance).
///
/// Taken below Linux's ephemeral range (32768-60999): a port the kernel handed out for port 0
/// and this function released could be taken again, before the server binds it, by any
/// outgoing connection or port-0 listener of the parallel tests. Each test process walks its own
/// block of the range (from its pid), each call the next free port of it.
pub fn free_port() -> u16 {
    use std::sync::atomic::{AtomicU32, Ordering};
    static NEXT: AtomicU32 = AtomicU32::new(0);
    const FIRST: u32 = 20_000;
    const SPAN: u32 = 12_000;
    let block = (std::process::id() % 60) * 200;
    loop {
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let port = (FIRST + (block + n) % SPAN) as u16;
        if TcpListener::bind(("127.0.0.1", port)).is_ok() {
            return port;
        }
        assert!(n < SPAN, "no free port in {FIRST}..{}", FIRST + SPAN);
    }
}

/// Starts a process and returns it with its first stdout line; its log (stderr) goes to `log`,
/// or to a temporary file whose tail a failed start reports.
fn start(exe: &str, args: &[String], log: Option<&Path>) -> (Process, String) {
    let log_file = match log {
        Some(path) => std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(true)
            .open(path)
            .expect("the log file"),
        None => tempfile::tempfile().expect("a temporary log file"),
    };
    let mut reader = log_file.try_clone().expect("the log file again");
    let stderr = Stdio::from(log_file);
    let mut child = Command::new(exe)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(stderr)
        .spawn()
        .unwrap_or_else(|e| panic!("{exe} starts: {e}"));
    let mut line = String::new();
    BufReader::new(child.stdout.take().expect("stdout"))
        .read_line(&mut line)
        .expect("first line");
    if line.is_empty() {
        let status = child.wait().ok();
        panic!(
            "{exe} {} printed nothing and exited ({status:?}); its log ends:\n{}",
            args.join(" "),
            log_tail(&mut reader)
        );
    }
    (Process { child }, line.trim().to_string())
}

/// The last 4 kB of a log file.
fn log_tail(file: &mut std::fs::File) -> String {
    use std::io::{Read, Seek, SeekFrom};
    let length = file.seek(SeekFrom::End(0)).unwrap_or(0);
    let _ = file.seek(SeekFrom::Start(length.saturating_sub(4096)));
    let mut text = String::new();
    let _ = file.read_to_string(&mut text);
    text
}

pub struct Server {
    pub process: Process,
    pub url: String,
    /// Where its log goes (`start_logged`).
    pub log: Option<PathBuf>,
}

impl Server {
    /// A server on `database` with a free HTTP port; `extra` flags after the defaults. zenoh
    /// listens on a free port of its own unless `extra` says where.
    pub fn start(exe: &str, database: &Path, extra: &[&str]) -> Server {
        Server::launch(exe, database, extra, None)
    }

    /// As `start`, with its log written beside the database (`<database>.log`, see `log_text`).
    pub fn start_logged(exe: &str, database: &Path, extra: &[&str]) -> Server {
        Server::launch(exe, database, extra, Some(database.with_extension("log")))
    }

    fn launch(exe: &str, database: &Path, extra: &[&str], log: Option<PathBuf>) -> Server {
        let mut args: Vec<String> = ["--listen", "127.0.0.1:0", "--database"]
            .map(String::from)
            .to_vec();
        args.push(database.display().to_string());
        if !extra.contains(&"--zenoh-listen") {
            args.extend(["--zenoh-listen".into(), "tcp/127.0.0.1:0".into()]);
        }
        args.extend(extra.iter().map(|s| s.to_string()));
        let (process, line) = start(exe, &args, log.as_deref());
        let url = line
            .strip_prefix("listening on ")
            .unwrap_or_else(|| panic!("listening line, got '{line}'"))
            .to_string();
        Server { process, url, log }
    }

    /// What it has logged so far (started with `start_logged`).
    pub fn log_text(&self) -> String {
        let path = self
            .log
            .as_ref()
            .expect("a server started with start_logged");
        std::fs::read_to_string(path).expect("the server's log")
    }

    pub fn api(&self, path: &str) -> String {
        format!("{}/api/v1/{path}", self.url)
    }
}

/// A process started inside the network namespace `netns` (`ip netns exec`, which execs the
/// program: the child is the process itself), with its first stdout line.
pub fn start_in_netns(
    netns: &str,
    exe: &str,
    args: &[&str],
    log: Option<&Path>,
) -> (Process, String) {
    let mut all: Vec<String> = ["netns", "exec", netns, exe].map(String::from).to_vec();
    all.extend(args.iter().map(|a| a.to_string()));
    start("ip", &all, log)
}

impl Server {
    /// A server inside the network namespace `netns`, its HTTP API on `listen`.
    pub fn start_in_netns(netns: &str, exe: &str, listen: &str, extra: &[&str]) -> Server {
        let mut args = vec!["--listen", listen];
        args.extend_from_slice(extra);
        let (process, line) = start_in_netns(netns, exe, &args, None);
        let url = line
            .strip_prefix("listening on ")
            .unwrap_or_else(|| panic!("listening line, got '{line}'"))
            .to_string();
        Server {
            process,
            url,
            log: None,
        }
    }
}

/// A `dpcap-worker` connected to `endpoint`, ready when this returns.
pub fn worker(exe: &str, endpoint: &str, threads: usize) -> Process {
    worker_with(exe, endpoint, threads, &[], None)
}

/// As `worker`, with `extra` flags (e.g. `--id`) and its log (stderr) written to `log`.
pub fn worker_with(
    exe: &str,
    endpoint: &str,
    threads: usize,
    extra: &[&str],
    log: Option<&Path>,
) -> Process {
    let mut args = vec![
        "--connect".to_string(),
        endpoint.to_string(),
        "--threads".into(),
        threads.to_string(),
    ];
    args.extend(extra.iter().map(|s| s.to_string()));
    let (process, line) = start(exe, &args, log);
    assert!(line.contains("ready"), "worker ready line, got '{line}'");
    process
}

/// An HTTP client that returns 4xx/5xx responses instead of errors.
pub fn agent() -> ureq::Agent {
    ureq::Agent::config_builder()
        .http_status_as_error(false)
        .build()
        .into()
}

/// (status, content type, body as JSON, or as a JSON string when it is not JSON).
pub fn call(method: &str, url: &str, body: Option<&str>) -> (u16, String, Value) {
    call_with(method, url, body, None)
}

/// As `call`, with a bearer token.
pub fn call_with(
    method: &str,
    url: &str,
    body: Option<&str>,
    token: Option<&str>,
) -> (u16, String, Value) {
    let a = agent();
    let auth = token.map(|t| format!("Bearer {t}"));
    let response = match method {
        "GET" => {
            let mut r = a.get(url);
            if let Some(h) = &auth {
                r = r.header("authorization", h);
            }
            r.call()
        }
        "DELETE" => {
            let mut r = a.delete(url);
            if let Some(h) = &auth {
                r = r.header("authorization", h);
            }
            r.call()
        }
        "POST" | "PUT" => {
            let mut r = if method == "POST" {
                a.post(url)
            } else {
                a.put(url)
            };
            r = r.header("content-type", "application/json");
            if let Some(h) = &auth {
                r = r.header("authorization", h);
            }
            r.send(body.unwrap_or(""))
        }
        _ => panic!("unsupported {method}"),
    }
    .expect("the server answers");
    let status = response.status().as_u16();
    let kind = response
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_string();
    let text = response.into_body().read_to_string().expect("body");
    let body = serde_json::from_str(&text).unwrap_or(Value::String(text));
    (status, kind, body)
}

/// An RFC 9457 problem with this status whose detail mentions `needle`.
pub fn assert_problem(status: u16, kind: &str, body: &Value, expected: u16, needle: &str) {
    assert_eq!(status, expected, "{body}");
    assert_eq!(kind, "application/problem+json");
    assert_eq!(body["status"], expected);
    assert!(
        body["detail"].as_str().unwrap_or("").contains(needle),
        "expected '{needle}' in {body}"
    );
}

/// Polls `url` until `done` holds or `seconds` pass; returns the last document.
pub fn wait_for(url: &str, done: impl Fn(&Value) -> bool, seconds: u64) -> Value {
    let deadline = Instant::now() + Duration::from_secs(seconds);
    loop {
        let (_, _, v) = call("GET", url, None);
        if done(&v) || Instant::now() > deadline {
            return v;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Posts a job and returns the 202 document.
pub fn submit(server: &Server, job: &Value) -> Value {
    let (status, _, accepted) = call("POST", &server.api("jobs"), Some(&job.to_string()));
    assert_eq!(status, 202, "{accepted}");
    accepted
}

/// Reruns a job on its vessel's newest revision and returns the 202 document.
pub fn rerun(server: &Server, job: i64) -> Value {
    let (status, _, doc) = call(
        "POST",
        &server.api(&format!("jobs/{job}/rerun")),
        Some("{}"),
    );
    assert_eq!(status, 202, "{doc}");
    doc
}

/// Waits for a job to end; returns its document.
pub fn wait_done(server: &Server, id: i64, seconds: u64) -> Value {
    let job = wait_for(
        &server.api(&format!("jobs/{id}")),
        |j| matches!(j["status"].as_str(), Some("done" | "failed" | "cancelled")),
        seconds,
    );
    assert_eq!(job["status"], "done", "{job}");
    job
}

/// Follows a job's server-sent events to their end: (event name, data) in order.
pub fn events(server: &Server, id: i64) -> Vec<(String, Value)> {
    let response = agent()
        .get(&server.api(&format!("jobs/{id}/events")))
        .call()
        .expect("the event stream opens");
    assert_eq!(response.status().as_u16(), 200);
    // the stream ends by itself after the `end` event
    let text = response.into_body().read_to_string().expect("the stream");
    text.split("\n\n")
        .filter_map(|block| {
            let kind = block.lines().find_map(|l| l.strip_prefix("event: "))?;
            let data = block.lines().find_map(|l| l.strip_prefix("data: "))?;
            Some((kind.to_string(), serde_json::from_str(data).ok()?))
        })
        .collect()
}

/// Each case of `0..total` stored exactly once, and its result received once unless it was
/// leased again: `deliveries` counts every result received for a case, duplicates included, so a
/// case run twice by two workers (or delivered twice by one) shows here although the schema
/// stores one row. (A case reused from an earlier job was not delivered at all.)
pub fn assert_stored_once(cases: &[Value], total: i64) {
    let mut seen: Vec<i64> = cases.iter().map(|c| c["case"].as_i64().unwrap()).collect();
    seen.sort_unstable();
    assert_eq!(
        seen,
        (0..total).collect::<Vec<_>>(),
        "each case stored once"
    );
    for c in cases.iter().filter(|c| c["reused"] != true) {
        let (attempts, deliveries) = (c["attempts"].as_i64(), c["deliveries"].as_i64());
        if attempts == Some(1) {
            assert_eq!(deliveries, Some(1), "leased once, delivered once: {c}");
        } else {
            assert!(deliveries >= Some(1), "delivered: {c}");
        }
    }
}

/// Five days of hourly weather in metocean-api's NORA3 layout (its comment lines and names,
/// waves going towards), a westerly gale building and easing; `hs_at_60` replaces one Hs.
pub fn hindcast_text(hs_at_60: Option<&str>) -> String {
    let mut s = String::from(
        "#NORA3_wave_sub DATA. LONGITUDE:1.3358, LATITUDE:53.3249\n\
         #NORA3_wind_sub DATA. LONGITUDE:1.32, LATITUDE:53.3237\n\
         time,wind_speed_10m,wind_direction_10m,hs,tp,thq\n",
    );
    for h in 0..120 {
        let x = (1.0 - (f64::from(h) - 60.0).abs() / 60.0).powi(2);
        let hs = match (h, hs_at_60) {
            (60, Some(v)) => v.to_string(),
            _ => format!("{:.2}", 0.6 + 6.0 * x),
        };
        s.push_str(&format!(
            "2000-01-{:02} {:02}:00:00,{:.2},{:.1},{hs},{:.2},{:.1}\n",
            1 + h / 24,
            h % 24,
            5.0 + 25.0 * x,
            250.0 + 0.3 * f64::from(h),
            5.0 + 7.0 * x,
            70.0 + 0.3 * f64::from(h)
        ));
    }
    s
}

/// Uploads a hindcast (CSV) with the query `query` ("" or "?name=..."): (status, body).
pub fn upload_hindcast(server: &Server, query: &str, body: &str) -> (u16, Value) {
    let response = agent()
        .post(&server.api(&format!("hindcasts{query}")))
        .header("content-type", "text/csv")
        .send(body)
        .expect("the server answers");
    let status = response.status().as_u16();
    let text = response.into_body().read_to_string().unwrap();
    (
        status,
        serde_json::from_str(&text).unwrap_or(Value::String(text)),
    )
}
