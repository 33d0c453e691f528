//! Partitions between hosts, for real: the coordinator and each worker in a Linux network
//! namespace of its own, joined by veth links (addresses private to the test), and links cut
//! and healed mid-sweep with `ip link set ... down`. Every case is stored exactly once, the job
//! completes, nothing is lost, and results that arrive after their case went to another worker
//! are counted as duplicates, not stored. Needs root (CAP_NET_ADMIN); where namespaces cannot
//! be created the tests say so and skip, or fail when `DPCAP_PRIVILEGED_TESTS=required`
//! (`dpcap_tests::privileged`).

use std::process::Command;
use std::time::{Duration, Instant};

use dpcap_tests::privileged;
use dpcap_tests::service::{
    Process, Server, assert_stored_once, call, start_in_netns, submit, wait_done, wait_for,
};
use serde_json::{Value, json};

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");
const WORKER: &str = env!("CARGO_BIN_EXE_it-worker");
/// The coordinator's lease in these tests, s: a cut of `CUT` outlasts it.
const LEASE_S: &str = "3";
const CUT: Duration = Duration::from_secs(8);
/// Time for what was on its way at a cut (a batch already at the coordinator) to land.
const SETTLE: Duration = Duration::from_millis(500);

fn ip(args: &[&str]) -> bool {
    Command::new("ip")
        .args(args)
        .status()
        .is_ok_and(|s| s.success())
}

fn must(args: &[&str]) {
    assert!(ip(args), "ip {}", args.join(" "));
}

/// The namespaces of one test: `c` (the coordinator), `w1`.. (workers), each worker's joined to
/// `c` by a veth pair on a /24 of its own, and `c` to the test's own namespace for HTTP.
struct Net {
    tag: String,
    /// Second octet of every address of this test (from the process id and the test number).
    octet: u32,
    workers: usize,
}

impl Net {
    /// Err (why) where this machine cannot create network namespaces.
    fn new(test: u32, workers: usize) -> Result<Net, String> {
        let pid = std::process::id();
        let net = Net {
            tag: format!("{}{test}", pid % 100_000),
            octet: 100 + (pid * 4 + test) % 150,
            workers,
        };
        privileged::probe("ip", &["netns", "add", &net.ns("c")])?;
        for w in 1..=workers {
            must(&["netns", "add", &net.ns(&format!("w{w}"))]);
        }
        for ns in std::iter::once("c".to_string()).chain((1..=workers).map(|w| format!("w{w}"))) {
            must(&["-n", &net.ns(&ns), "link", "set", "lo", "up"]);
        }
        // HTTP from this namespace to the coordinator's
        let (a, b) = net.veth(0);
        must(&["link", "add", &a, "type", "veth", "peer", "name", &b]);
        must(&["link", "set", &a, "netns", &net.ns("c")]);
        must(&[
            "-n",
            &net.ns("c"),
            "addr",
            "add",
            &format!("{}/24", net.addr(0, 1)),
            "dev",
            &a,
        ]);
        must(&["-n", &net.ns("c"), "link", "set", &a, "up"]);
        must(&["addr", "add", &format!("{}/24", net.addr(0, 2)), "dev", &b]);
        must(&["link", "set", &b, "up"]);
        for w in 1..=workers {
            let (a, b) = net.veth(w);
            let ns = net.ns(&format!("w{w}"));
            must(&["link", "add", &a, "type", "veth", "peer", "name", &b]);
            must(&["link", "set", &a, "netns", &net.ns("c")]);
            must(&["link", "set", &b, "netns", &ns]);
            must(&[
                "-n",
                &net.ns("c"),
                "addr",
                "add",
                &format!("{}/24", net.addr(w, 1)),
                "dev",
                &a,
            ]);
            must(&[
                "-n",
                &ns,
                "addr",
                "add",
                &format!("{}/24", net.addr(w, 2)),
                "dev",
                &b,
            ]);
            must(&["-n", &net.ns("c"), "link", "set", &a, "up"]);
            must(&["-n", &ns, "link", "set", &b, "up"]);
        }
        Ok(net)
    }

    fn ns(&self, name: &str) -> String {
        format!("dpcap{}{name}", self.tag)
    }

    /// The pair of link `k` (0: to this namespace, w: to worker w): its end in `c`, the other.
    fn veth(&self, k: usize) -> (String, String) {
        (format!("dc{}{k}", self.tag), format!("dw{}{k}", self.tag))
    }

    fn addr(&self, k: usize, host: u32) -> String {
        format!("10.{}.{k}.{host}", self.octet)
    }

    /// The coordinator's zenoh endpoint as worker `w` sees it.
    fn endpoint(&self, w: usize) -> String {
        format!("tcp/{}:7447", self.addr(w, 1))
    }

    /// Cuts (false) or heals (true) the link of worker `w` at the coordinator's end.
    fn link(&self, w: usize, up: bool) {
        let (a, _) = self.veth(w);
        must(&[
            "-n",
            &self.ns("c"),
            "link",
            "set",
            &a,
            if up { "up" } else { "down" },
        ]);
    }

    fn coordinator(&self, db: &std::path::Path) -> Server {
        let listen = format!("{}:0", self.addr(0, 1));
        Server::start_in_netns(
            &self.ns("c"),
            SERVER,
            &listen,
            &[
                "--database",
                db.to_str().unwrap(),
                "--workers",
                "0",
                "--zenoh-listen",
                "tcp/0.0.0.0:7447",
                "--lease-s",
                LEASE_S,
            ],
        )
    }

    /// Worker `id` (one thread) in namespace `w{ns}`, connected over link `ns`.
    fn worker(&self, ns: usize, id: &str) -> Process {
        let endpoint = self.endpoint(ns);
        let args = ["--connect", &endpoint, "--threads", "1", "--id", id];
        let (process, line) = start_in_netns(&self.ns(&format!("w{ns}")), WORKER, &args, None);
        assert!(line.contains("ready"), "worker ready line, got '{line}'");
        process
    }
}

impl Drop for Net {
    fn drop(&mut self) {
        // deleting a namespace deletes its veth ends, and their peers with them
        for w in 1..=self.workers {
            ip(&["netns", "del", &self.ns(&format!("w{w}"))]);
        }
        ip(&["netns", "del", &self.ns("c")]);
        ip(&["link", "del", &self.veth(0).1]);
    }
}

/// Where namespaces cannot be made: a skip, or a failure where they are required.
fn skip(why: String) {
    privileged::skip(&format!(
        "this machine cannot create network namespaces (needs root): no partition test: {why}"
    ));
}

/// About 470 cases of 25-50 ms: long enough to cut a link mid-sweep.
/// 468 cases of 20 min at a 0.02 s step: well over the cut's 8 s of work on two workers (with
/// 300 s cases at the default step the sweep ended within the cut).
fn sweep() -> Value {
    json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": {"from": 2, "to": 8, "step": 0.5},
           "directions_deg": {"from": 0, "to": 350, "step": 10}, "duration_s": 1200, "dt_s": 0.02})
}

fn workers_alive(server: &Server, n: usize) {
    let alive = |w: &Value| w["workers"].as_array().map_or(0, Vec::len);
    let workers = wait_for(&server.api("workers"), |w| alive(w) >= n, 30);
    assert!(alive(&workers) >= n, "{n} workers within 30 s: {workers}");
}

fn started(server: &Server) -> (i64, i64) {
    let accepted = submit(server, &sweep());
    let (id, total) = (
        accepted["id"].as_i64().unwrap(),
        accepted["total"].as_i64().unwrap(),
    );
    let part = wait_for(
        &server.api(&format!("jobs/{id}")),
        |j| j["progress"]["done"].as_i64() >= Some(20),
        120,
    );
    assert!(
        part["progress"]["done"].as_i64().unwrap() < total / 2,
        "too quick: {part}"
    );
    (id, total)
}

fn finished_once(server: &Server, id: i64, total: i64) -> Vec<Value> {
    let job = wait_done(server, id, 600);
    assert_eq!(job["progress"], json!({"done": total, "total": total}));
    let (_, _, cases) = call("GET", &server.api(&format!("jobs/{id}/cases")), None);
    let cases = cases.as_array().unwrap().clone();
    assert_stored_once(&cases, total);
    cases
}

fn metric(server: &Server, name: &str) -> f64 {
    let (_, _, text) = call("GET", &format!("{}/metrics", server.url), None);
    text.as_str()
        .unwrap_or("")
        .lines()
        .find_map(|l| l.strip_prefix(name)?.strip_prefix(' ')?.parse().ok())
        .unwrap_or(f64::NAN)
}

#[test]
fn a_worker_cut_off_longer_than_its_lease_delivers_late_results_as_duplicates() {
    let net = match Net::new(0, 2) {
        Ok(net) => net,
        Err(why) => return skip(why),
    };
    let dir = tempfile::tempdir().unwrap();
    let server = net.coordinator(&dir.path().join("db.sqlite"));
    let _w1 = net.worker(1, "cut-off");
    let _w2 = net.worker(2, "steady");
    workers_alive(&server, 2);
    let (id, total) = started(&server);
    net.link(1, false);
    let cut_at = Instant::now();
    std::thread::sleep(CUT);
    let reissued = metric(&server, "dpcap_lease_reissues_total");
    assert!(
        reissued >= 1.0,
        "the cut worker's leases went back to the queue: {reissued}"
    );
    net.link(1, true);
    let cases = finished_once(&server, id, total);
    assert!(cut_at.elapsed() > CUT);
    let duplicates = metric(&server, "dpcap_result_duplicates_total");
    let delivered: i64 = cases.iter().filter_map(|c| c["deliveries"].as_i64()).sum();
    assert!(duplicates >= 1.0, "late results counted: {duplicates}");
    assert_eq!(
        delivered - total,
        duplicates as i64,
        "each extra delivery is a duplicate"
    );
    // the cut worker came back and worked on
    let by_cut: usize = cases.iter().filter(|c| c["worker"] == "cut-off").count();
    assert!(by_cut > 0);
}

#[test]
fn a_coordinator_cut_off_from_every_worker_gets_the_job_done_after_the_heal() {
    let net = match Net::new(1, 2) {
        Ok(net) => net,
        Err(why) => return skip(why),
    };
    let dir = tempfile::tempdir().unwrap();
    let server = net.coordinator(&dir.path().join("db.sqlite"));
    let _w1 = net.worker(1, "one");
    let _w2 = net.worker(2, "two");
    workers_alive(&server, 2);
    let (id, total) = started(&server);
    net.link(1, false);
    net.link(2, false);
    // a batch that reached the coordinator before the cut may still be committing: let it land
    std::thread::sleep(SETTLE);
    let (_, _, during) = call("GET", &server.api(&format!("jobs/{id}")), None);
    std::thread::sleep(CUT);
    let (_, _, after) = call("GET", &server.api(&format!("jobs/{id}")), None);
    assert_eq!(
        during["progress"]["done"], after["progress"]["done"],
        "nothing is stored while no worker reaches the coordinator"
    );
    net.link(1, true);
    net.link(2, true);
    finished_once(&server, id, total);
    assert!(metric(&server, "dpcap_lease_reissues_total") >= 1.0);
}

#[test]
fn a_worker_restarted_in_another_namespace_takes_up_the_work() {
    let net = match Net::new(2, 3) {
        Ok(net) => net,
        Err(why) => return skip(why),
    };
    let dir = tempfile::tempdir().unwrap();
    let server = net.coordinator(&dir.path().join("db.sqlite"));
    let mut moved = net.worker(1, "mover");
    let _w2 = net.worker(2, "stayer");
    workers_alive(&server, 2);
    let (id, total) = started(&server);
    moved.kill();
    let by_mover = |cases: &[Value]| cases.iter().filter(|c| c["worker"] == "mover").count();
    let (_, _, before) = call("GET", &server.api(&format!("jobs/{id}/cases")), None);
    let before = by_mover(before.as_array().unwrap());
    // the same worker id, on another host: another namespace, address and link
    let _again = net.worker(3, "mover");
    let cases = finished_once(&server, id, total);
    assert!(
        cases.iter().any(|c| c["attempts"].as_i64() > Some(1)),
        "re-issued"
    );
    assert!(
        by_mover(&cases) > before,
        "the restarted worker computed cases too"
    );
}
