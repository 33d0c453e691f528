//! Operating the service: `/metrics`, online backups while a sweep runs, deleting jobs with the
//! results only they referenced, and a database that cannot write (full disk, read-only file
//! system) answering 503 without losing what was committed. (Linux refuses to remount a file
//! system read-only while a server has its database open for writing, so the read-only test
//! starts a server on one.) Real processes, real SQLite files;
//! the disk tests mount a small tmpfs (root), and say so when the machine cannot (a failure when
//! `DPCAP_PRIVILEGED_TESTS=required`: `dpcap_tests::privileged`).

use std::path::Path;
use std::process::Command;

use dpcap_tests::privileged;
use dpcap_tests::service::{Server, assert_problem, call, submit, wait_done, wait_for};
use dpcap_tests::sqlite::Sqlite;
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
                       "directions_deg": {"from": 0, "to": 180, "step": 10}, "duration_s": 200});
    let accepted = submit(&server, &sweep);
    let (id, total) = (
        accepted["id"].as_i64().unwrap(),
        accepted["total"].as_i64().unwrap(),
    );
    assert_eq!(total, 11 * 19);
    // taken while the sweep runs: after its first case finished, before its last
    let job_url = server.api(&format!("jobs/{id}"));
    let done = |j: &Value| j["progress"]["done"].as_i64().unwrap_or(-1);
    let started = wait_for(&job_url, |j| done(j) >= 1, 120);
    assert!(done(&started) >= 1, "no case finished: {started}");
    let (_, _, at_start) = call("GET", &job_url, None);
    let backup = dir.path().join("backup.sqlite");
    let out = backup_to(&db, &backup);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("quick_check ok"));
    let (_, _, live) = call("GET", &job_url, None);
    assert!(
        done(&live) < total && live["status"] == "running",
        "the sweep ended before the backup did: {live}"
    );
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
    // the copy is the sweep as it was at one moment between the reads before and after it
    assert!(
        done(&at_start) <= finished,
        "{finished} finished in the copy, {at_start} before it"
    );
    assert!(
        0 < finished && finished < total,
        "the copy holds a sweep mid-way: {finished} of {total}"
    );
    assert_eq!(job["status"], json!("running"), "{job}");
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

/// A tmpfs of `size` mounted at `dir` for the test, unmounted on drop; Err (why) where this
/// machine cannot mount (not root, or no CAP_SYS_ADMIN).
struct Mount(std::path::PathBuf);

impl Mount {
    fn tmpfs(dir: &Path, size: &str) -> Result<Mount, String> {
        let dir_text = dir.to_str().ok_or("a temporary directory that is UTF-8")?;
        privileged::probe(
            "mount",
            &[
                "-t",
                "tmpfs",
                "-o",
                &format!("size={size}"),
                "tmpfs",
                dir_text,
            ],
        )?;
        Ok(Mount(dir.to_path_buf()))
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
    let mount = match Mount::tmpfs(dir.path(), "24m") {
        Ok(mount) => mount,
        Err(why) => {
            return privileged::skip(&format!(
                "this machine cannot mount a tmpfs (needs root): no disk-full or read-only test: {why}"
            ));
        }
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

/// A sweep case's time series is not stored: it is computed again from the case's inputs, which
/// gives the stored result's series only with the model that computed it. A result computed by
/// another model version (a database kept across an upgrade) answers 410 Gone, naming that
/// version and the rerun; a case of this version in the same job still answers 200.
#[test]
fn a_series_computed_by_another_model_version_answers_410() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("db.sqlite");
    let server = Server::start(SERVER, &db, &["--workers", "1"]);
    let sweep = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6, 8],
                       "directions_deg": [90], "duration_s": 20});
    let id = submit(&server, &sweep)["id"].as_i64().unwrap();
    wait_done(&server, id, 120);
    let series = |server: &Server, case: i64| {
        call(
            "GET",
            &server.api(&format!("jobs/{id}/cases/{case}/timeseries")),
            None,
        )
    };
    let (status, _, computed) = series(&server, 0);
    assert_eq!(status, 200, "{computed}");
    assert!(computed["t_s"].as_array().is_some_and(|t| t.len() > 1));
    drop(server);

    let sqlite = Sqlite::open(&db, None);
    let changed = sqlite.exec(&format!(
        "UPDATE results SET model_version = 'dpcap-model 0.0.1-older' WHERE input_hash = \
         (SELECT input_hash FROM cases WHERE job_id = {id} AND idx = 0)"
    ));
    assert_eq!(changed, 1, "case 0's result is one row");
    sqlite.close();

    let server = Server::start(SERVER, &db, &["--workers", "0"]);
    let (status, kind, body) = series(&server, 0);
    assert_problem(status, &kind, &body, 410, "dpcap-model 0.0.1-older");
    assert!(
        body["detail"]
            .as_str()
            .is_some_and(|d| d.contains(&format!("/api/v1/jobs/{id}/rerun"))),
        "{body}"
    );
    let (status, _, other) = series(&server, 1);
    assert_eq!(status, 200, "the case of this model version: {other}");
    // the case itself and its summary are still served
    let (status, _, cases) = call("GET", &server.api(&format!("jobs/{id}/cases")), None);
    assert_eq!((status, cases.as_array().map(Vec::len)), (200, Some(2)));
}

/// Migration 0007 moved the results that 0006 kept in each case's row (a reused case held a copy)
/// into `results`, one row per input hash. A database of 0006 with such rows (the jobs of a live
/// server, written back in 0006's form: a sweep and the same sweep again, reused) opened by
/// today's server serves every job, case, polar and series as before; each result is in
/// `results` once, referenced by the cases of both jobs, and no case keeps an inline copy.
#[test]
fn migration_0007_moves_inline_results_into_results_once() {
    let dir = tempfile::tempdir().unwrap();
    let source = dir.path().join("source.sqlite");
    let server = Server::start(SERVER, &source, &["--workers", "1"]);
    let first = submit(&server, &small_sweep(20.0))["id"].as_i64().unwrap();
    wait_done(&server, first, 120);
    let second = submit(&server, &small_sweep(20.0));
    assert_eq!(second["reused"], json!(4));
    let second = second["id"].as_i64().unwrap();
    wait_done(&server, second, 60);
    let paths = [
        format!("jobs/{first}"),
        format!("jobs/{second}"),
        format!("jobs/{first}/cases"),
        format!("jobs/{second}/cases"),
        format!("jobs/{first}/polar"),
        format!("jobs/{second}/polar"),
        format!("jobs/{first}/cases/3/timeseries"),
        format!("jobs/{second}/cases/1/timeseries"),
    ];
    let answers = |server: &Server| -> Vec<Value> {
        paths
            .iter()
            .map(|p| {
                let (status, _, body) = call("GET", &server.api(p), None);
                assert_eq!(status, 200, "{p}: {body}");
                body
            })
            .collect()
    };
    let before = answers(&server);
    drop(server);

    // the same rows as 0006 kept them: each case with its result, series and model version
    let old = dir.path().join("old.sqlite");
    let sqlite = Sqlite::open(&old, Some(6));
    sqlite.exec(&format!("ATTACH DATABASE '{}' AS src", source.display()));
    sqlite
        .exec("INSERT INTO vessels SELECT name, revision, definition, created_at FROM src.vessels");
    sqlite.exec(
        "INSERT INTO jobs (id, kind, vessel, revision, request, status, total, created_at, \
         started_at, finished_at, work_base, rerun_of, error, reused, done) \
         SELECT id, kind, vessel, revision, request, status, total, created_at, started_at, \
         finished_at, work_base, rerun_of, error, reused, done FROM src.jobs",
    );
    let copied = sqlite.exec(
        "INSERT INTO cases (id, job_id, idx, input, status, lease_owner, lease_expires, result, \
         series, finished_at, input_hash, reused_from, model_version, worker, attempts, deliveries) \
         SELECT c.id, c.job_id, c.idx, c.input, c.status, c.lease_owner, c.lease_expires, r.summary, \
         r.series, c.finished_at, c.input_hash, c.reused_from, r.model_version, c.worker, c.attempts, \
         c.deliveries FROM src.cases c JOIN src.results r ON r.input_hash = c.input_hash",
    );
    assert_eq!(copied, 8, "both jobs' cases, each with its result inline");
    let results: Vec<(String, String, String)> = sqlite
        .rows("SELECT input_hash, model_version, summary FROM src.results ORDER BY input_hash");
    assert_eq!(results.len(), 4);
    let tables: Vec<(String,)> = sqlite
        .rows("SELECT name FROM main.sqlite_master WHERE type = 'table' AND name = 'results'");
    assert!(tables.is_empty(), "0006 has no results table");
    sqlite.exec("DETACH DATABASE src");
    sqlite.close();

    let server = Server::start(SERVER, &old, &["--workers", "0"]);
    let after = answers(&server);
    for ((path, a), b) in paths.iter().zip(&after).zip(&before) {
        assert_eq!(a, b, "{path} is served as before the migration");
    }
    drop(server);

    let sqlite = Sqlite::open(&old, None);
    let (version,): (i64,) = sqlite.rows("SELECT MAX(version) FROM _sqlx_migrations")[0];
    // every migration ran: 0007 and those after it
    let newest = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../migrations"))
        .expect("the migrations")
        .count() as i64;
    assert_eq!(version, newest, "migrated through 0007 to the newest");
    let moved: Vec<(String, String, String)> =
        sqlite.rows("SELECT input_hash, model_version, summary FROM results ORDER BY input_hash");
    assert_eq!(moved, results, "each result once, unchanged");
    let inline: Vec<(i64,)> =
        sqlite.rows("SELECT COUNT(*) FROM cases WHERE result IS NOT NULL OR series IS NOT NULL");
    assert_eq!(inline[0].0, 0, "no case keeps its own copy");
    // every finished case of both jobs references its result, made from the oldest case
    let refs: Vec<(i64, i64, i64)> = sqlite.rows(
        "SELECT c.job_id, c.idx, r.case_id FROM cases c JOIN results r ON r.input_hash = c.input_hash \
         WHERE c.status = 'done' ORDER BY c.job_id, c.idx",
    );
    assert_eq!(refs.len(), 8, "{refs:?}");
    let firsts: Vec<(i64,)> = sqlite.rows(&format!(
        "SELECT id FROM cases WHERE job_id = {first} ORDER BY idx"
    ));
    for (job, idx, case_id) in &refs {
        assert!([first, second].contains(job));
        assert_eq!(*case_id, firsts[*idx as usize].0, "job {job} case {idx}");
    }
    sqlite.close();
}
