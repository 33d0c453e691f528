//! The service distributed as it is deployed: `dpcap-server --workers 0` as the zenoh router and
//! coordinator, `dpcap-worker` processes connected to it over TCP on loopback, a SQLite file,
//! HTTP. Workers and servers are killed with SIGKILL mid-sweep.

use std::time::Duration;

use dpcap_shared::capability::dynamic_capability::{CaseSettings, grid_cases, grid_limits};
use dpcap_shared::work::items::{CaseInput, run_case_input};
use dpcap_shared::{StaticOptions, static_polar};
use dpcap_tests::service::{
    Server, assert_problem, assert_stored_once, call, call_with, events, free_port, rerun, submit,
    wait_done, wait_for, worker, worker_with,
};
use dpcap_tests::tug;
use serde_json::{Value, json};

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");
const WORKER: &str = env!("CARGO_BIN_EXE_it-worker");

/// A coordinator without embedded workers on its own zenoh port; returns it and the endpoint.
fn coordinator(db: &std::path::Path, port: u16) -> (Server, String) {
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let server = Server::start(SERVER, db, &["--workers", "0", "--zenoh-listen", &endpoint]);
    (server, endpoint)
}

/// A day of simulated free floating: seconds of work for one worker thread.
/// A day of station keeping in a steady 8 kn wind at a 0.02 s step: 4.3 million steps, several
/// seconds of work (a day of free floating at the default step takes about one).
fn day_long_scenario() -> Value {
    json!({"kind": "scenario", "scenario": {"name": "long", "duration_s": 86400.0, "dt_s": 0.02,
           "record_hz": 0.1, "mode": {"kind": "station_keeping", "setpoints": []},
           "environment": {"wind": {"speed_kn": 8.0, "from_deg": 160.0}}}})
}

fn cases_of(server: &Server, id: i64) -> Vec<Value> {
    let (_, _, cases) = call("GET", &server.api(&format!("jobs/{id}/cases")), None);
    cases.as_array().cloned().unwrap_or_default()
}

#[test]
fn two_workers_over_zenoh_run_a_sweep_whose_polar_and_series_equal_the_librarys() {
    let dir = tempfile::tempdir().unwrap();
    let (server, endpoint) = coordinator(&dir.path().join("dpcap.sqlite"), free_port());
    let _a = worker_with(WORKER, &endpoint, 1, &["--id", "a"], None);
    let _b = worker_with(WORKER, &endpoint, 1, &["--id", "b"], None);
    let workers = wait_for(
        &server.api("workers"),
        |w| w["workers"].as_array().is_some_and(|l| l.len() == 2),
        10,
    );
    assert_eq!(workers["workers"], json!(["a", "b"]), "{workers}");

    // runs of 1200 s: the passing ones take a good part of a second each, longer than an idle
    // worker waits before it asks again (250 ms) even when it misses the wake-up, so one worker
    // cannot take all 12 cases before the other asks
    let (speeds, directions) = (vec![4.0, 8.0, 12.0], vec![0.0, 60.0, 120.0, 180.0]);
    let duration = 1200.0;
    let accepted = submit(
        &server,
        &json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": speeds,
                "directions_deg": directions, "duration_s": duration}),
    );
    let id = accepted["id"].as_i64().unwrap();
    let followed = events(&server, id);
    let (last_kind, last) = followed.last().expect("events");
    assert_eq!(
        (last_kind.as_str(), &last["status"]),
        ("end", &json!("done"))
    );
    assert_eq!(last["progress"], json!({"done": 12, "total": 12}));

    // the same sweep in process
    let vessel = tug();
    let settings = CaseSettings {
        duration_s: duration,
        ..CaseSettings::default()
    };
    let cases = grid_cases(&speeds, &directions, 1);
    let local =
        dpcap_shared::work::parallel::run_cases(&vessel, &settings, &cases, &|_| {}).unwrap();
    let statics = static_polar(
        &vessel,
        &StaticOptions {
            directions_deg: directions.clone(),
            ..StaticOptions::default()
        },
    )
    .unwrap();
    let (_, _, polar) = call("GET", &server.api(&format!("jobs/{id}/polar")), None);
    assert_eq!(polar["directions_deg"], json!(directions));
    assert_eq!(polar["static_limit_kn"], json!(statics.limit_wind_kn));
    assert_eq!(
        polar["dynamic_limit_kn"],
        json!(grid_limits(&speeds, &directions, &local))
    );
    let served = cases_of(&server, id);
    assert_stored_once(&served, 12);
    let by_worker: std::collections::BTreeSet<_> =
        served.iter().map(|c| c["worker"].to_string()).collect();
    assert_eq!(by_worker.len(), 2, "both workers ran cases: {by_worker:?}");
    assert_eq!(
        by_worker,
        ["\"a\"".to_string(), "\"b\"".to_string()].into(),
        "the workers by name"
    );
    for (s, l) in served.iter().zip(&local) {
        assert_eq!(s["max_position_error_m"], json!(l.max_position_error_m));
        assert_eq!(s["passed"], json!(l.passed));
    }
    // one case's time series, bit for bit
    let case = 7;
    let (_, _, series) = call(
        "GET",
        &server.api(&format!("jobs/{id}/cases/{case}/timeseries")),
        None,
    );
    let input = CaseInput {
        vessel,
        settings,
        case: cases[case],
    };
    assert_eq!(series, run_case_input(&input).unwrap().series.to_json());
}

#[test]
fn a_worker_killed_mid_sweep_loses_nothing_and_each_case_is_stored_once() {
    let dir = tempfile::tempdir().unwrap();
    let (server, endpoint) = coordinator(&dir.path().join("dpcap.sqlite"), free_port());
    let mut doomed = worker(WORKER, &endpoint, 1);
    let _survivor = worker(WORKER, &endpoint, 1);
    let accepted = submit(
        &server,
        &json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [5.0, 6.0],
                "directions_deg": {"from": 0, "to": 315, "step": 45}, "duration_s": 1200.0}),
    );
    let (id, total) = (
        accepted["id"].as_i64().unwrap(),
        accepted["total"].as_i64().unwrap(),
    );
    let job_url = server.api(&format!("jobs/{id}"));
    let part = wait_for(&job_url, |j| j["progress"]["done"].as_i64() >= Some(3), 120);
    assert!(
        part["progress"]["done"].as_i64().unwrap() < total,
        "ended before the kill: {part}"
    );
    doomed.kill();
    let job = wait_done(&server, id, 300);
    assert_eq!(job["progress"], json!({"done": total, "total": total}));
    let cases = cases_of(&server, id);
    // each case stored once, and delivered once unless it was re-issued
    assert_stored_once(&cases, total);
    let reissued = cases
        .iter()
        .filter(|c| c["attempts"].as_i64() > Some(1))
        .count();
    assert!(
        reissued >= 1,
        "the killed worker's case was re-issued: {cases:?}"
    );
}

#[test]
fn a_coordinator_killed_mid_sweep_resumes_with_its_workers_and_keeps_finished_cases() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("dpcap.sqlite");
    let port = free_port();
    let (mut server, endpoint) = coordinator(&db, port);
    let _a = worker(WORKER, &endpoint, 1);
    let _b = worker(WORKER, &endpoint, 1);
    let accepted = submit(
        &server,
        &json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [5.0, 6.0],
                "directions_deg": {"from": 0, "to": 315, "step": 45}, "duration_s": 1200.0}),
    );
    let (id, total) = (
        accepted["id"].as_i64().unwrap(),
        accepted["total"].as_i64().unwrap(),
    );
    let part = wait_for(
        &server.api(&format!("jobs/{id}")),
        |j| j["progress"]["done"].as_i64() >= Some(3),
        120,
    );
    assert!(
        part["progress"]["done"].as_i64().unwrap() < total,
        "ended before the kill: {part}"
    );
    let before = cases_of(&server, id);
    server.process.kill();

    // the workers keep running and reconnect to the new coordinator on the same endpoint
    let (server, _) = coordinator(&db, port);
    let job = wait_done(&server, id, 300);
    assert_eq!(job["progress"], json!({"done": total, "total": total}));
    let after = cases_of(&server, id);
    assert_eq!(after.len() as i64, total);
    assert_stored_once(&after, total);
    for b in &before {
        let a = after.iter().find(|a| a["case"] == b["case"]).unwrap();
        assert_eq!(
            a["finished_at"], b["finished_at"],
            "case {} recomputed",
            b["case"]
        );
        assert_eq!(a["attempts"], json!(1), "case {} leased again", b["case"]);
    }
}

#[test]
fn a_worker_told_to_stop_hands_back_its_case() {
    let dir = tempfile::tempdir().unwrap();
    let endpoint = format!("tcp/127.0.0.1:{}", free_port());
    let server = Server::start_logged(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0", "--zenoh-listen", &endpoint],
    );
    let worker_log = dir.path().join("stopping.log");
    let mut stopping = worker_with(
        WORKER,
        &endpoint,
        1,
        &["--drain-s", "0", "--id", "stopping"],
        Some(&worker_log),
    );
    let workers = wait_for(
        &server.api("workers"),
        |w| w["workers"].as_array().is_some_and(|l| l.len() == 1),
        10,
    );
    assert_eq!(workers["workers"], json!(["stopping"]), "{workers}");
    // a day of simulated time: seconds of work, surely running when the signal comes
    let accepted = submit(&server, &day_long_scenario());
    let id = accepted["id"].as_i64().unwrap();
    let running = wait_for(
        &server.api(&format!("jobs/{id}")),
        |j| j["status"] == "running",
        30,
    );
    assert_eq!(running["status"], "running", "{running}");
    std::thread::sleep(Duration::from_millis(300));
    assert!(
        stopping.terminate(Duration::from_secs(10)),
        "the worker exits on SIGTERM"
    );
    // The worker handed the case back itself, before it left: the coordinator re-queued it on
    // the release, and found nothing left to re-issue when the worker's liveliness token went
    // (which re-queues a vanished worker's cases too, so only the logs tell the two apart).
    let worker_said = std::fs::read_to_string(&worker_log).unwrap();
    assert!(
        worker_said.contains("worker stopping stopped: 0 cases completed, 1 handed back"),
        "{worker_said}"
    );
    let deadline = std::time::Instant::now() + Duration::from_secs(10);
    while !server.log_text().contains("worker stopping left")
        && std::time::Instant::now() < deadline
    {
        std::thread::sleep(Duration::from_millis(50));
    }
    let log = server.log_text();
    let released = log.find("worker stopping handed back 1 cases");
    let left = log.find("worker stopping left; 0 of its cases re-issued");
    assert!(
        released.is_some() && left.is_some() && released < left,
        "released, then the token went with nothing left to re-issue:\n{log}"
    );
    let _other = worker_with(WORKER, &endpoint, 1, &["--id", "other"], None);
    let job = wait_done(&server, id, 300);
    assert_eq!(job["progress"], json!({"done": 1, "total": 1}));
    let (_, _, cases) = call("GET", &server.api(&format!("jobs/{id}/cases")), None);
    assert_eq!(cases.as_array().unwrap().len(), 1);
    let case = &cases[0];
    assert_eq!(
        (&case["worker"], &case["attempts"], &case["deliveries"]),
        (&json!("other"), &json!(2), &json!(1)),
        "leased twice, run to the end once, by the other worker: {case}"
    );
}

#[test]
fn a_case_longer_than_its_lease_is_renewed_not_handed_to_a_second_worker() {
    let dir = tempfile::tempdir().unwrap();
    let port = free_port();
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &[
            "--workers",
            "0",
            "--zenoh-listen",
            &endpoint,
            "--lease-s",
            "1",
        ],
    );
    let _a = worker(WORKER, &endpoint, 1);
    let _b = worker(WORKER, &endpoint, 1);
    // a day of simulated time: seconds of work, several leases long
    let accepted = submit(&server, &day_long_scenario());
    let id = accepted["id"].as_i64().unwrap();
    let clock = std::time::Instant::now();
    wait_done(&server, id, 300);
    let wall = clock.elapsed().as_secs_f64();
    assert!(wall > 2.0, "the case outlived its 1 s lease: {wall} s");
    let cases = cases_of(&server, id);
    assert_eq!(
        cases[0]["attempts"], 1,
        "leased once, renewed while it ran: {cases:?}"
    );
    assert_eq!(
        cases[0]["deliveries"], 1,
        "run by one worker only: {cases:?}"
    );
}

#[test]
fn reruns_recompute_exactly_the_cases_whose_inputs_changed() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "2"],
    );
    let sweep = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6.0, 9.0],
                       "directions_deg": [0.0, 90.0], "duration_s": 60.0});
    let first = submit(&server, &sweep)["id"].as_i64().unwrap();
    wait_done(&server, first, 120);

    let same = rerun(&server, first);
    assert_eq!(
        (same["reused"].clone(), same["recomputed"].clone()),
        (json!(4), json!(0)),
        "{same}"
    );
    assert_eq!(same["status"], "done", "nothing to compute: done at once");

    // one thruster parameter changes: a new revision, and every case is recomputed
    let (_, _, current) = call("GET", &server.api("vessels/tug-model"), None);
    let mut vessel = current["vessel"].clone();
    let t = vessel["thrusters"][0]["max_thrust"].as_f64().unwrap();
    vessel["thrusters"][0]["max_thrust"] = json!(t * 1.2);
    let (status, _, put) = call(
        "PUT",
        &server.api("vessels/tug-model"),
        Some(&vessel.to_string()),
    );
    assert_eq!((status, put["revision"].clone()), (201, json!(2)), "{put}");
    let changed = rerun(&server, first);
    assert_eq!(
        (changed["reused"].clone(), changed["recomputed"].clone()),
        (json!(0), json!(4)),
        "{changed}"
    );
    assert_eq!(changed["revision"], 2);
    let changed_id = changed["id"].as_i64().unwrap();
    wait_done(&server, changed_id, 120);
    let cases = cases_of(&server, changed_id);
    assert!(
        cases
            .iter()
            .all(|c| c["reused"] == false && c["attempts"] == 1)
    );

    let (_, _, compared) = call(
        "GET",
        &server.api(&format!("jobs/{first}/compare/{changed_id}")),
        None,
    );
    assert_eq!(compared["a"]["revision"], 1);
    assert_eq!(compared["b"]["revision"], 2);
    let statics = compared["static_difference_kn"].as_array().unwrap();
    let gained = |d: &Value| d.as_f64().unwrap();
    assert!(
        statics.iter().all(|d| gained(d) >= 0.0) && statics.iter().any(|d| gained(d) > 0.0),
        "more thrust holds more wind, never less: {compared}"
    );

    // the vessel's rerun: the one sweep on revision 1 that no job reruns yet is `same`
    let (status, _, all) = call("POST", &server.api("vessels/tug-model/rerun"), None);
    assert_eq!(status, 202, "{all}");
    let started: Vec<i64> = all["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["rerun_of"].as_i64().unwrap())
        .collect();
    assert_eq!(started, vec![same["id"].as_i64().unwrap()], "{all}");
    assert_eq!(
        all["jobs"][0]["reused"], 4,
        "revision 2's results exist already: {all}"
    );
}

#[test]
fn scenario_and_adaptive_jobs_run_on_workers_and_equal_the_library() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "2"],
    );
    let scenario = submit(
        &server,
        &json!({"kind": "scenario", "scenario": "paper-joystick"}),
    );
    let id = scenario["id"].as_i64().unwrap();
    let job = wait_done(&server, id, 120);
    let vessel = tug();
    let local = dpcap_shared::simulation::runner::simulate(
        &vessel,
        &dpcap_shared::simulation::builtin_scenarios::builtin_scenario("paper-joystick").unwrap(),
    )
    .unwrap();
    assert_eq!(job["summary"], json!(local.summary));
    let (_, _, series) = call("GET", &server.api(&format!("jobs/{id}/timeseries")), None);
    assert_eq!(series, local.series.to_json());
    let channel = &local.series.channels[1];
    let (_, _, some) = call(
        "GET",
        &server.api(&format!("jobs/{id}/timeseries?channels={channel}")),
        None,
    );
    let keys: Vec<&String> = some.as_object().unwrap().keys().collect();
    assert_eq!(keys.len(), 2, "time and the channel asked for: {keys:?}");
    let (s, k, b) = call(
        "GET",
        &server.api(&format!("jobs/{id}/timeseries?channels=nope")),
        None,
    );
    assert_problem(s, &k, &b, 422, "no channel 'nope'");
    let (s, k, b) = call("GET", &server.api(&format!("jobs/{id}/polar")), None);
    assert_problem(s, &k, &b, 422, "scenario");

    let directions = vec![0.0, 90.0];
    let adaptive = submit(
        &server,
        &json!({"kind": "sweep", "vessel": "tug-model", "adaptive": 1.0,
                "directions_deg": directions, "duration_s": 120.0}),
    );
    let aid = adaptive["id"].as_i64().unwrap();
    wait_done(&server, aid, 300);
    let settings = CaseSettings {
        duration_s: 120.0,
        ..CaseSettings::default()
    };
    let statics = static_polar(
        &vessel,
        &StaticOptions {
            directions_deg: directions.clone(),
            ..StaticOptions::default()
        },
    )
    .unwrap();
    let start: Vec<f64> = statics
        .limit_wind_kn
        .iter()
        .map(|l| l.unwrap_or(30.0))
        .collect();
    let found = dpcap_shared::work::parallel::adaptive_limits(
        &vessel,
        &settings,
        &directions,
        &start,
        1.0,
        1,
        &|_| {},
    )
    .unwrap();
    let (_, _, polar) = call("GET", &server.api(&format!("jobs/{aid}/polar")), None);
    let expected: Vec<f64> = found.iter().map(|a| a.limit_kn).collect();
    assert_eq!(polar["dynamic_limit_kn"], json!(expected));
    let probed: usize = found.iter().map(|a| a.cases.len()).sum();
    assert_eq!(cases_of(&server, aid).len(), probed);
}

#[test]
fn with_a_token_every_mutating_call_needs_it() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "1", "--token", "s3cret"],
    );
    let sweep = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6.0],
                       "directions_deg": [0.0], "duration_s": 30.0})
    .to_string();
    let (s, k, b) = call("POST", &server.api("jobs"), Some(&sweep));
    assert_problem(s, &k, &b, 401, "Authorization: Bearer");
    let (s, k, b) = call_with("POST", &server.api("jobs"), Some(&sweep), Some("wrong"));
    assert_problem(s, &k, &b, 401, "token");
    let (s, _, accepted) = call_with("POST", &server.api("jobs"), Some(&sweep), Some("s3cret"));
    assert_eq!(s, 202, "{accepted}");
    let (s, _, _) = call("GET", &server.api("jobs"), None);
    assert_eq!(s, 200, "reads need no token");
    let (s, k, b) = call("DELETE", &server.api("jobs/1"), None);
    assert_problem(s, &k, &b, 401, "token");
}

/// A DNV-ST-0111 Level 3 study as a service job: its searches spread over two worker processes,
/// and the report is the library's, bit for bit. Each search stores the footprint of its worst
/// realisation at the limit, the failure within it.
#[test]
fn a_level3_job_on_two_workers_equals_the_librarys_study_and_keeps_footprints() {
    use dpcap_shared::capability::level3::{Level3Options, footprint, level3};
    let dir = tempfile::tempdir().unwrap();
    let (server, endpoint) = coordinator(&dir.path().join("dpcap.sqlite"), free_port());
    let _a = worker_with(WORKER, &endpoint, 1, &["--id", "a"], None);
    let _b = worker_with(WORKER, &endpoint, 1, &["--id", "b"], None);
    let options = json!({"directions_deg": [0.0, 90.0, 180.0], "seeds": 2, "duration_s": 900.0,
                         "failures": true, "failure_at_s": 300.0});
    let accepted = submit(
        &server,
        &json!({"kind": "level3", "vessel": "psv-80", "options": options}),
    );
    let id = accepted["id"].as_i64().unwrap();
    assert_eq!(accepted["total"], 9, "3 directions x (intact + 2 groups)");
    wait_done(&server, id, 600);
    let (status, _, doc) = call("GET", &server.api(&format!("jobs/{id}/level3")), None);
    assert_eq!(status, 200, "{doc}");
    assert_eq!(doc["complete"], true);

    let vessel = dpcap_shared::Vessel::builtin("psv-80").unwrap();
    let options: Level3Options = serde_json::from_value(options).unwrap();
    let local = level3(&vessel, &options).unwrap();
    assert_eq!(
        doc["report"],
        json!(local),
        "the service's report is the library's"
    );
    assert!(
        doc["level1"]["notation"]
            .as_str()
            .unwrap()
            .starts_with("DP capability-L1"),
        "Level 1 beside: {}",
        doc["level1"]
    );
    let cases = cases_of(&server, id);
    let workers: std::collections::HashSet<&str> =
        cases.iter().filter_map(|c| c["worker"].as_str()).collect();
    assert_eq!(workers.len(), 2, "both workers searched: {workers:?}");

    // the beam search without SWBD 1: its footprint is the worst realisation at the limit
    let search = doc["searches"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["condition"] == "SWBD 1" && s["direction_deg"] == 90.0)
        .expect("the SWBD 1 beam search");
    assert_eq!(search["has_timeseries"], true, "{search}");
    let case = search["case"].as_i64().unwrap();
    let (status, _, series) = call(
        "GET",
        &server.api(&format!("jobs/{id}/cases/{case}/timeseries")),
        None,
    );
    assert_eq!(status, 200, "{series}");
    let limit = &local.failures.as_ref().unwrap()[0];
    assert_eq!(limit.group, "SWBD 1");
    let r = options.resolve(&vessel);
    let worst = dpcap_shared::capability::level3::Level3Case {
        direction_deg: 90.0,
        wind_mps: limit.limit_wind_mps[1],
        seed: worst_seed(&cases, case),
        group: Some("SWBD 1".into()),
    };
    let expected = footprint(&vessel, &options, &r, &worst).unwrap();
    assert_eq!(
        series,
        expected.to_json(),
        "the footprint is the replayed worst case"
    );
    let t = series["t_s"].as_array().unwrap();
    assert!(
        t.last().unwrap().as_f64().unwrap() >= 899.0,
        "the whole run"
    );
    let transient = &search["transient"];
    assert_eq!(transient["at_s"], 300.0, "the failure instant: {transient}");

    // the command line's client fetches the same report
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
        .args(["results", &id.to_string(), "--server", &server.url])
        .args(["--level3", "--format", "csv"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim_end(),
        local.to_csv().trim_end(),
        "dpcap results --level3 --format csv is the study's CSV"
    );
}

/// The seed of the realisation that held at the limit with the largest position deviation.
fn worst_seed(cases: &[Value], case: i64) -> u64 {
    let search = cases.iter().find(|c| c["case"] == case).unwrap();
    let limit = search["limit_wind_mps"].as_f64().unwrap();
    search["cases"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["passed"] == true && c["case"]["wind_mps"].as_f64() == Some(limit))
        .max_by(|a, b| {
            a["max_position_error_m"]
                .as_f64()
                .unwrap()
                .total_cmp(&b["max_position_error_m"].as_f64().unwrap())
        })
        .map(|c| c["case"]["seed"].as_u64().unwrap())
        .unwrap()
}
