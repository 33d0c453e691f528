//! Operating the service: `/metrics`, online backups while a sweep runs, deleting jobs with the
//! results only they referenced, and a database that cannot write (full disk, read-only file
//! system) answering 503 without losing what was committed. (Linux refuses to remount a file
//! system read-only while a server has its database open for writing, so the read-only test
//! starts a server on one.) Real processes, real SQLite files;
//! the disk tests mount a small tmpfs (root), and say so when the machine cannot.

use std::path::Path;
use std::process::Command;

use dpcap_tests::service::{Server, assert_problem, call, submit, wait_done};
use serde_json::{Value, json};

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");

fn small_sweep(duration_s: f64) -> Value {
    json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6, 8],
           "directions_deg": [0, 90], "duration_s": duration_s})
}

/// The value of a metric line `name{labels} value` (labels as written, or none).
fn metric(text: &str, series: &str) -> Option<f64> {
    text.lines()
        .find_map(|l| l.strip_prefix(series)?.strip_prefix(' ')?.parse().ok())
}

#[test]
fn metrics_count_jobs_cases_results_workers_and_request_latency() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("db.sqlite"), &["--workers", "1"]);
    let id = submit(&server, &small_sweep(30.0))["id"].as_i64().unwrap();
    wait_done(&server, id, 120);
    // the same job again: every case reused, nothing computed or stored
    let again = submit(&server, &small_sweep(30.0));
    assert_eq!(again["reused"], json!(4));
    for _ in 0..3 {
        call("GET", &server.api(&format!("jobs/{id}")), None);
    }
    let (status, kind, body) = call("GET", &format!("{}/metrics", server.url), None);
    assert_eq!(status, 200);
    assert!(kind.starts_with("application/openmetrics-text"), "{kind}");
    let text = body.as_str().expect("text");
    assert_eq!(
        metric(text, "dpcap_jobs{status=\"done\"}"),
        Some(2.0),
        "{text}"
    );
    assert_eq!(metric(text, "dpcap_cases{status=\"done\"}"), Some(8.0));
    assert_eq!(metric(text, "dpcap_results_stored_total"), Some(4.0));
    assert_eq!(metric(text, "dpcap_result_duplicates_total"), Some(0.0));
    assert_eq!(metric(text, "dpcap_lease_reissues_total"), Some(0.0));
    assert_eq!(metric(text, "dpcap_workers_alive"), Some(1.0));
    let job_route =
        "dpcap_http_request_duration_seconds_count{method=\"GET\",route=\"/api/v1/jobs/{id}\"}";
    assert!(metric(text, job_route).is_some_and(|n| n >= 3.0), "{text}");
    assert!(text.trim_end().ends_with("# EOF"));
}

/// `dpcap-server backup FILE --database DB`.
fn backup_to(db: &Path, file: &Path) -> std::process::Output {
    Command::new(SERVER)
        .arg("backup")
        .arg(file)
        .arg("--database")
        .arg(db)
        .output()
        .expect("dpcap-server backup runs")
}

#[test]
fn a_backup_taken_while_a_sweep_runs_is_a_consistent_database() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("db.sqlite");
    let server = Server::start(SERVER, &db, &["--workers", "2"]);
    let sweep = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": {"from": 2, "to": 12, "step": 1},
                       "directions_deg": {"from": 0, "to": 180, "step": 10}, "duration_s": 20});
    let id = submit(&server, &sweep)["id"].as_i64().unwrap();
    let backup = dir.path().join("backup.sqlite");
    let out = backup_to(&db, &backup);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("quick_check ok"));
    let (_, _, live) = call("GET", &server.api(&format!("jobs/{id}")), None);
    let again = backup_to(&db, &backup);
    assert!(
        !again.status.success(),
        "an existing file is not overwritten"
    );
    assert!(String::from_utf8_lossy(&again.stderr).contains("exists"));
    wait_done(&server, id, 300);
    drop(server);

    // the copy opens as a database of its own: its job's counter equals its finished cases
    let copy = Server::start(SERVER, &backup, &["--workers", "0"]);
    let (status, _, job) = call("GET", &copy.api(&format!("jobs/{id}")), None);
    assert_eq!(status, 200);
    let (_, _, cases) = call("GET", &copy.api(&format!("jobs/{id}/cases")), None);
    let finished = cases.as_array().unwrap().len() as i64;
    assert_eq!(job["progress"]["done"].as_i64(), Some(finished), "{job}");
    assert!(finished <= live["progress"]["done"].as_i64().unwrap_or(i64::MAX));
    assert_eq!(job["progress"]["total"], json!(11 * 19));
}

#[test]
fn purging_a_job_deletes_the_results_only_it_referenced() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("db.sqlite"), &["--workers", "1"]);
    let first = submit(&server, &small_sweep(20.0))["id"].as_i64().unwrap();
    wait_done(&server, first, 120);
    let wider = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6, 8, 10],
                       "directions_deg": [0, 90], "duration_s": 20});
    let second = submit(&server, &wider);
    assert_eq!(second["reused"], json!(4));
    let second = second["id"].as_i64().unwrap();
    wait_done(&server, second, 120);

    let url = server.api(&format!("jobs/{first}?purge=true"));
    let (status, _, purged) = call("DELETE", &url, None);
    assert_eq!(status, 200, "{purged}");
    assert_eq!(
        (purged["cases"].clone(), purged["results"].clone()),
        (json!(4), json!(0))
    );
    let (status, kind, body) = call("GET", &server.api(&format!("jobs/{first}")), None);
    assert_problem(status, &kind, &body, 404, "no job");
    // the second job still has every result and series
    let (_, _, cases) = call("GET", &server.api(&format!("jobs/{second}/cases")), None);
    assert_eq!(cases.as_array().unwrap().len(), 6);
    let (status, _, _) = call(
        "GET",
        &server.api(&format!("jobs/{second}/cases/0/timeseries")),
        None,
    );
    assert_eq!(status, 200);
    let (_, _, purged) = call(
        "DELETE",
        &server.api(&format!("jobs/{second}?purge=true")),
        None,
    );
    assert_eq!(
        (purged["cases"].clone(), purged["results"].clone()),
        (json!(6), json!(6))
    );
    let (status, kind, body) = call("DELETE", &server.api("jobs/1?purge=maybe"), None);
    assert_problem(status, &kind, &body, 422, "purge");
}

/// A tmpfs of `size` mounted at `dir` for the test, unmounted on drop; None where this machine
/// cannot mount (not root, or no CAP_SYS_ADMIN).
struct Mount(std::path::PathBuf);

impl Mount {
    fn tmpfs(dir: &Path, size: &str) -> Option<Mount> {
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(dir)
            .status()
            .is_ok_and(|s| s.success());
        ok.then(|| Mount(dir.to_path_buf()))
    }

    fn remount(&self, option: &str) {
        let status = Command::new("mount")
            .args(["-o", &format!("remount,{option}")])
            .arg(&self.0)
            .status()
            .unwrap();
        assert!(status.success(), "remount {option}");
    }
}

impl Drop for Mount {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg("-l").arg(&self.0).status();
    }
}

fn fill(dir: &Path) {
    // dd stops with "No space left on device"; the file then holds every free block
    let _ = Command::new("dd")
        .args(["if=/dev/zero", "bs=64k"])
        .arg(format!("of={}", dir.join("filler").display()))
        .output();
}

#[test]
fn a_full_disk_or_a_read_only_database_answers_503_and_loses_nothing_committed() {
    let dir = tempfile::tempdir().unwrap();
    let Some(mount) = Mount::tmpfs(dir.path(), "24m") else {
        println!("SKIPPED: this machine cannot mount a tmpfs (needs root): no disk-full test");
        return;
    };
    let server = Server::start(SERVER, &dir.path().join("db.sqlite"), &["--workers", "1"]);
    let first = submit(&server, &small_sweep(20.0))["id"].as_i64().unwrap();
    wait_done(&server, first, 120);

    fill(dir.path());
    let big = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": {"from": 1, "to": 100, "step": 1},
                     "directions_deg": {"from": 0, "to": 359, "step": 1}, "duration_s": 20});
    let (status, kind, body) = call("POST", &server.api("jobs"), Some(&big.to_string()));
    assert_problem(status, &kind, &body, 503, "disk is full");
    let (_, _, job) = call("GET", &server.api(&format!("jobs/{first}")), None);
    assert_eq!(job["status"], json!("done"), "what was committed is there");
    let (_, _, cases) = call("GET", &server.api(&format!("jobs/{first}/cases")), None);
    assert_eq!(cases.as_array().unwrap().len(), 4);

    std::fs::remove_file(dir.path().join("filler")).unwrap();
    let second = submit(&server, &small_sweep(30.0))["id"].as_i64().unwrap();
    wait_done(&server, second, 120);
    drop(server);

    // killed, the server leaves its WAL index; a server started on the file system turned
    // read-only serves what was committed and answers writes 503
    mount.remount("ro");
    let server = Server::start(SERVER, &dir.path().join("db.sqlite"), &["--workers", "0"]);
    let (status, _, job) = call("GET", &server.api(&format!("jobs/{second}")), None);
    assert_eq!(
        (status, job["status"].clone()),
        (200, json!("done")),
        "reads go on"
    );
    let (_, _, cases) = call("GET", &server.api(&format!("jobs/{first}/cases")), None);
    assert_eq!(cases.as_array().unwrap().len(), 4);
    let (status, kind, body) = call(
        "POST",
        &server.api("jobs"),
        Some(&small_sweep(40.0).to_string()),
    );
    assert_problem(status, &kind, &body, 503, "read-only");
    drop(server);
    mount.remount("rw");
}
