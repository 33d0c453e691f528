//! The HTTP service as a client sees it: a real `dpcap-server` process, a real SQLite file, real HTTP.

use dpcap_tests::service::{
    Server, agent, assert_problem, assert_stored_once, call, free_port, hindcast_text, submit,
    upload_hindcast as upload, wait_done, wait_for, worker,
};
use dpcap_tests::sqlite::Sqlite;
use std::process::Command;

use dpcap_shared::{StaticOptions, Vessel, static_polar};
use serde_json::{Value, json};

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");
const WORKER: &str = env!("CARGO_BIN_EXE_it-worker");

#[test]
fn vessels_revisions_and_static_polar_over_http_persist_in_sqlite() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("dpcap.sqlite");
    let server = Server::start(SERVER, &db, &[]);
    let u = &server.url;

    let (status, _, body) = call("GET", &format!("{u}/healthz"), None);
    assert_eq!((status, body["status"].as_str()), (200, Some("ok")));

    // the built-in vessels are there from the first start
    let (_, _, list) = call("GET", &format!("{u}/api/v1/vessels"), None);
    let names: Vec<&str> = list
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|v| v["name"].as_str())
        .collect();
    let mut builtins = dpcap_shared::vessel::builtin_names();
    builtins.sort_unstable();
    assert_eq!(names, builtins, "by name");
    let (_, _, tug) = call("GET", &format!("{u}/api/v1/vessels/tug-model"), None);
    let stored: Vessel = serde_json::from_value(tug["vessel"].clone()).unwrap();
    assert_eq!(stored, Vessel::builtin("tug-model").unwrap());

    // a new vessel, then a revision with a stronger bow thruster
    let mut other = Vessel::builtin("tug-model").unwrap();
    other.name = "tug-b".into();
    let (status, _, created) = call(
        "POST",
        &format!("{u}/api/v1/vessels"),
        Some(&serde_json::to_string(&other).unwrap()),
    );
    assert_eq!((status, created["revision"].as_i64()), (201, Some(1)));
    let (status, kind, conflict) = call(
        "POST",
        &format!("{u}/api/v1/vessels"),
        Some(&serde_json::to_string(&other).unwrap()),
    );
    assert_problem(status, &kind, &conflict, 409, "exists");
    other.thrusters[2].max_thrust = Some(0.4);
    let (status, _, put) = call(
        "PUT",
        &format!("{u}/api/v1/vessels/tug-b"),
        Some(&serde_json::to_string(&other).unwrap()),
    );
    assert_eq!((status, put["revision"].as_i64()), (201, Some(2)));
    let (_, _, revisions) = call("GET", &format!("{u}/api/v1/vessels/tug-b/revisions"), None);
    assert_eq!(revisions["revisions"].as_array().unwrap().len(), 2);
    let (_, _, first) = call("GET", &format!("{u}/api/v1/vessels/tug-b?revision=1"), None);
    assert_eq!(first["vessel"]["thrusters"][2]["max_thrust"], 0.3);

    // the static polar equals the library's for the same vessel
    let (status, _, polar) = call(
        "GET",
        &format!("{u}/api/v1/vessels/tug-b/static-polar?directions=0:180:30"),
        None,
    );
    assert_eq!(status, 200);
    let expected = static_polar(
        &other,
        &StaticOptions {
            directions_deg: (0..7).map(|i| f64::from(i) * 30.0).collect(),
            ..StaticOptions::default()
        },
    )
    .unwrap();
    assert_eq!(polar["revision"], 2);
    assert_eq!(polar["limit_wind_kn"], json!(expected.limit_wind_kn));
    assert_eq!(polar["directions_deg"], json!(expected.directions_deg));

    // restart on the same file: nothing lost
    drop(server);
    let server = Server::start(SERVER, &db, &[]);
    let (_, _, revisions) = call(
        "GET",
        &format!("{}/api/v1/vessels/tug-b/revisions", server.url),
        None,
    );
    assert_eq!(revisions["revisions"].as_array().unwrap().len(), 2);
}

#[test]
fn bad_requests_get_problem_json_naming_the_field_and_the_server_stays_up() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let u = &server.url;
    let vessels = format!("{u}/api/v1/vessels");

    let (s, k, b) = call("POST", &vessels, Some("{not json"));
    assert_problem(s, &k, &b, 400, "malformed JSON");

    let mut v = Vessel::builtin("tug-model").unwrap();
    v.name = "broken".into();
    v.thrusters[1].diameter = -0.05;
    let (s, k, b) = call("POST", &vessels, Some(&serde_json::to_string(&v).unwrap()));
    assert_problem(
        s,
        &k,
        &b,
        422,
        "thrusters[1].diameter: must be > 0, got -0.05",
    );
    assert_eq!(b["errors"][0]["field"], "thrusters[1].diameter");

    let mut doc = serde_json::to_value(Vessel::builtin("tug-model").unwrap()).unwrap();
    doc["name"] = json!("nan-boat");
    doc["hull"]["mass"] = Value::Null; // what a NaN becomes in JSON
    let (s, k, b) = call("POST", &vessels, Some(&doc.to_string()));
    assert_problem(s, &k, &b, 422, "hull.mass");

    let (s, k, b) = call("GET", &format!("{u}/api/v1/vessels/no-such-boat"), None);
    assert_problem(s, &k, &b, 404, "no-such-boat");
    let (s, k, b) = call(
        "GET",
        &format!("{u}/api/v1/vessels/tug-model/static-polar?directions=0:350:0"),
        None,
    );
    assert_problem(s, &k, &b, 422, "directions: step must be > 0");
    let (s, k, b) = call(
        "GET",
        &format!("{u}/api/v1/vessels/tug-model/static-polar?dynamic_allowance=abc"),
        None,
    );
    assert_problem(s, &k, &b, 422, "dynamic_allowance");
    let (s, k, b) = call(
        "GET",
        &format!("{u}/api/v1/vessels/tug-model/static-polar?dynamic_allowance=0.5"),
        None,
    );
    assert_problem(s, &k, &b, 422, "dynamic_allowance");
    let (s, k, b) = call(
        "PUT",
        &format!("{u}/api/v1/vessels/other-name"),
        Some(&serde_json::to_string(&Vessel::builtin("tug-model").unwrap()).unwrap()),
    );
    assert_problem(s, &k, &b, 422, "name: must equal");
    // over the body limit: a 413 problem, or the connection closed before the client finished
    // sending (the server stops reading at the limit)
    let huge = format!("{{\"name\": \"{}\"}}", "x".repeat(2 << 20));
    match agent()
        .post(&vessels)
        .header("content-type", "application/json")
        .send(&huge)
    {
        Ok(r) => assert_eq!(r.status().as_u16(), 413),
        Err(ureq::Error::Io(e)) => assert!(matches!(
            e.kind(),
            std::io::ErrorKind::BrokenPipe | std::io::ErrorKind::ConnectionReset
        )),
        Err(other) => panic!("unexpected {other}"),
    }
    let (s, k, b) = call("GET", &format!("{u}/api/v2/nothing"), None);
    assert_problem(s, &k, &b, 404, "no such endpoint");

    // still answering
    let (status, _, body) = call("GET", &format!("{u}/healthz"), None);
    assert_eq!((status, body["status"].as_str()), (200, Some("ok")));
    let (_, _, list) = call("GET", &vessels, None);
    assert_eq!(
        list.as_array().unwrap().len(),
        dpcap_shared::vessel::builtin_names().len(),
        "nothing invalid was stored (the built-in vessels only)"
    );
}

#[test]
fn a_sweep_job_runs_on_the_embedded_workers_and_its_polar_equals_the_librarys() {
    use dpcap_shared::capability::dynamic_capability::{
        CaseSettings, grid_cases, grid_limits, run_case,
    };
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let u = &server.url;
    let request = json!({
        "kind": "sweep", "vessel": "tug-model",
        "speeds_kn": [6.0, 9.0], "directions_deg": {"from": 0.0, "to": 90.0, "step": 90.0},
        "duration_s": 60.0
    });
    let (status, _, accepted) = call(
        "POST",
        &format!("{u}/api/v1/jobs"),
        Some(&request.to_string()),
    );
    assert_eq!(status, 202, "{accepted}");
    assert_eq!(accepted["total"], 4);
    let id = accepted["id"].as_i64().unwrap();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    let job = loop {
        let (_, _, job) = call("GET", &format!("{u}/api/v1/jobs/{id}"), None);
        if job["status"] == "done" || std::time::Instant::now() > deadline {
            break job;
        }
        std::thread::sleep(std::time::Duration::from_millis(100));
    };
    assert_eq!(job["status"], "done", "{job}");
    assert_eq!(job["progress"], json!({"done": 4, "total": 4}));

    // the same cases in-process
    let vessel = Vessel::builtin("tug-model").unwrap();
    let settings = CaseSettings {
        duration_s: 60.0,
        ..CaseSettings::default()
    };
    let (speeds, directions) = ([6.0, 9.0], [0.0, 90.0]);
    let local: Vec<_> = grid_cases(&speeds, &directions, 1)
        .iter()
        .map(|c| run_case(&vessel, &settings, c).unwrap())
        .collect();
    let (_, _, polar) = call("GET", &format!("{u}/api/v1/jobs/{id}/polar"), None);
    assert_eq!(
        polar["dynamic_limit_kn"],
        json!(grid_limits(&speeds, &directions, &local))
    );
    assert_eq!(polar["directions_deg"], json!(directions));
    let (_, _, cases) = call("GET", &format!("{u}/api/v1/jobs/{id}/cases"), None);
    let cases = cases.as_array().unwrap();
    assert_eq!(cases.len(), 4);
    assert_stored_once(cases, 4);
    for (c, l) in cases.iter().zip(&local) {
        assert_eq!(c["speed_kn"], l.speed_kn);
        assert_eq!(c["passed"], l.passed);
        assert_eq!(
            c["max_position_error_m"].as_f64().unwrap(),
            l.max_position_error_m,
            "bit-identical"
        );
    }
    let csv = agent()
        .get(&format!(
            "{u}/api/v1/jobs/{id}/cases/0/timeseries?format=csv"
        ))
        .call()
        .unwrap()
        .into_body()
        .read_to_string()
        .unwrap();
    assert!(csv.starts_with("t_s,x_m,y_m,psi_deg"));
    let (_, _, listed) = call(
        "GET",
        &format!("{u}/api/v1/jobs?vessel=tug-model&status=done"),
        None,
    );
    assert_eq!(listed[0]["id"], id);
}

#[test]
fn bad_jobs_are_refused_with_the_field_named() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let jobs = format!("{}/api/v1/jobs", server.url);
    let base = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6.0], "directions_deg": [0.0], "duration_s": 60.0});
    let with = |key: &str, value: Value| {
        let mut b = base.clone();
        b[key] = value;
        b.to_string()
    };
    let (s, k, b) = call("POST", &jobs, Some("{\"kind\": \"sweep\","));
    assert_problem(s, &k, &b, 400, "malformed JSON");
    let (s, k, b) = call("POST", &jobs, Some(&with("vessel", json!("no-such-boat"))));
    assert_problem(s, &k, &b, 422, "no-such-boat");
    assert_eq!(b["errors"][0]["field"], "vessel");
    let (s, k, b) = call("POST", &jobs, Some(&with("duration_s", json!(-5.0))));
    assert_problem(s, &k, &b, 422, "duration_s");
    let (s, k, b) = call("POST", &jobs, Some(&with("duration_s", Value::Null)));
    assert_problem(s, &k, &b, 422, "duration_s");
    // JSON has no NaN: as a bare word it is malformed, as a string the wrong type
    let (s, k, b) = call(
        "POST",
        &jobs,
        Some(&with("duration_s", json!(0)).replace(":0", ":NaN")),
    );
    assert_problem(s, &k, &b, 400, "malformed JSON");
    let (s, k, b) = call("POST", &jobs, Some(&with("duration_s", json!("NaN"))));
    assert_problem(s, &k, &b, 422, "duration_s");
    assert_eq!(b["errors"][0]["field"], "duration_s");
    let (s, k, b) = call("POST", &jobs, Some(&with("kind", json!("mission"))));
    assert_problem(
        s,
        &k,
        &b,
        422,
        "\"sweep\", \"scenario\", \"level3\", \"operability\" or \"study\"",
    );
    // a Level 3 study: each bad option named under options
    let level3 = |options: Value| {
        json!({"kind": "level3", "vessel": "psv-80", "options": options}).to_string()
    };
    let (s, k, b) = call(
        "POST",
        &jobs,
        Some(&level3(
            json!({"seeds": 0, "dt_s": 5.0, "resolution_mps": -1.0}),
        )),
    );
    assert_problem(s, &k, &b, 422, "options.seeds");
    let fields: Vec<&str> = b["errors"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|e| e["field"].as_str())
        .collect();
    assert_eq!(
        fields,
        ["options.seeds", "options.dt_s", "options.resolution_mps"]
    );
    let (s, k, b) = call(
        "POST",
        &jobs,
        Some(&level3(
            json!({"failures": true, "failure_at_s": 900.0, "duration_s": 600.0}),
        )),
    );
    assert_problem(s, &k, &b, 422, "options.failure_at_s");
    let (s, k, b) = call("POST", &jobs, Some(&level3(json!({"seed": 3}))));
    assert_problem(s, &k, &b, 422, "seed");
    let (s, k, b) = call(
        "POST",
        &jobs,
        Some(&json!({"kind": "scenario", "scenario": "no-such-run"}).to_string()),
    );
    assert_problem(s, &k, &b, 422, "no built-in scenario 'no-such-run'");
    let huge = with(
        "speeds_kn",
        json!({"from": 1.0, "to": 10000.0, "step": 0.001}),
    );
    let (s, k, b) = call("POST", &jobs, Some(&huge));
    assert_problem(s, &k, &b, 422, "speeds_kn");
    let mut ten_million = base.clone();
    ten_million["speeds_kn"] = json!({"from": 0.01, "to": 100.0, "step": 0.01});
    ten_million["directions_deg"] = json!({"from": 0.0, "to": 359.0, "step": 0.36});
    let (s, k, b) = call("POST", &jobs, Some(&ten_million.to_string()));
    assert_problem(s, &k, &b, 422, "more than the 100000 allowed");
    let (s, k, b) = call("GET", &format!("{jobs}/999"), None);
    assert_problem(s, &k, &b, 404, "no job 999");
    let (status, _, body) = call("GET", &format!("{}/healthz", server.url), None);
    assert_eq!((status, body["status"].as_str()), (200, Some("ok")));
    let (_, _, listed) = call("GET", &jobs, None);
    assert_eq!(
        listed.as_array().unwrap().len(),
        0,
        "nothing refused was stored"
    );
}

#[test]
fn a_server_killed_mid_sweep_resumes_on_restart_without_recomputing_finished_cases() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("dpcap.sqlite");
    let mut server = Server::start(SERVER, &db, &["--workers", "1"]);
    let request = json!({
        "kind": "sweep", "vessel": "tug-model", "speeds_kn": [6.0, 7.0],
        "directions_deg": {"from": 0.0, "to": 150.0, "step": 50.0}, "duration_s": 1800.0
    });
    let (_, _, accepted) = call(
        "POST",
        &format!("{}/api/v1/jobs", server.url),
        Some(&request.to_string()),
    );
    let id = accepted["id"].as_i64().unwrap();
    let total = accepted["total"].as_i64().unwrap();
    let job_url = format!("{}/api/v1/jobs/{id}", server.url);
    let part = wait_for(
        &job_url,
        |j| j["progress"]["done"].as_i64().unwrap_or(0) >= 2,
        120,
    );
    assert!(
        part["progress"]["done"].as_i64().unwrap() < total,
        "the sweep ended before the kill: {part}"
    );
    let (_, _, before) = call(
        "GET",
        &format!("{}/api/v1/jobs/{id}/cases", server.url),
        None,
    );
    // kill -9: no shutdown, a case in the middle of its run
    server.process.child.kill().unwrap();
    server.process.child.wait().unwrap();

    let server = Server::start(SERVER, &db, &["--workers", "2"]);
    let job = wait_for(
        &format!("{}/api/v1/jobs/{id}", server.url),
        |j| j["status"] == "done",
        180,
    );
    assert_eq!(job["status"], "done", "{job}");
    assert_eq!(job["progress"], json!({"done": total, "total": total}));
    let (_, _, after) = call(
        "GET",
        &format!("{}/api/v1/jobs/{id}/cases", server.url),
        None,
    );
    let after = after.as_array().unwrap();
    assert_eq!(after.len() as i64, total, "each case stored once");
    assert_stored_once(after, total);
    for b in before.as_array().unwrap() {
        let a = after.iter().find(|a| a["case"] == b["case"]).unwrap();
        assert_eq!(
            a["finished_at"], b["finished_at"],
            "case {} was recomputed",
            b["case"]
        );
    }
}

#[test]
fn a_cancelled_job_stops_handing_out_cases() {
    let dir = tempfile::tempdir().unwrap();
    let endpoint = format!("tcp/127.0.0.1:{}", free_port());
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0", "--zenoh-listen", &endpoint],
    );
    let job_url = |id: i64| format!("{}/api/v1/jobs/{id}", server.url);
    let cancel = |id: i64| {
        let response = agent().delete(&job_url(id)).call().unwrap();
        assert_eq!(response.status().as_u16(), 200);
        let job: Value = serde_json::from_str(&response.into_body().read_to_string().unwrap())
            .expect("the job document");
        assert_eq!(job["status"], "cancelled", "{job}");
        job
    };
    let sweep = |speeds: Value, duration: f64| {
        let job = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": speeds,
                         "directions_deg": [0.0, 90.0], "duration_s": duration});
        submit(&server, &job)["id"].as_i64().unwrap()
    };

    // cancelled while queued, before any worker is there
    let queued = sweep(json!([6.0]), 60.0);
    cancel(queued);
    let (_, _, job) = call("GET", &job_url(queued), None);
    assert_eq!(job["status"], "cancelled");
    assert_eq!(job["progress"]["done"], 0, "no worker ran (--workers 0)");

    // cancelled while a worker runs it: 198 short cases, one at a time. Short, so the worker
    // keeps a lookahead queue of several leased cases (LOOKAHEAD_S of work): had the cancel not
    // reached the worker, the queue would run to its end after it
    let _worker = worker(WORKER, &endpoint, 1);
    let running = sweep(json!({"from": 0.5, "to": 25.0, "step": 0.25}), 120.0);
    let part = wait_for(
        &job_url(running),
        |j| j["progress"]["done"].as_i64() >= Some(1),
        120,
    );
    assert!(
        part["progress"]["done"].as_i64() >= Some(1),
        "a worker runs it: {part}"
    );
    let at_cancel = cancel(running)["progress"]["done"].as_i64().unwrap();

    // a job submitted after it runs to the end; the queue hands out the oldest job's cases first,
    // so had the cancelled jobs still handed out cases, the worker would have run them first
    let later = sweep(json!([7.0]), 30.0);
    let ran = wait_done(&server, later, 120);
    assert_eq!(ran["reused"], 0, "computed, not reused: {ran}");
    let (_, _, job) = call("GET", &job_url(running), None);
    let done = job["progress"]["done"].as_i64().unwrap();
    assert_eq!(job["status"], "cancelled", "{job}");
    assert!(
        done >= at_cancel && done < job["progress"]["total"].as_i64().unwrap(),
        "{job}"
    );
    // results finished before the cancel may still arrive after it (a worker sends short cases'
    // results in batches), but no case starts after it: by the start each worker reports, at
    // most one (its one thread may take a waiting case while the notice is on its way); had the
    // lookahead queue not been dropped, its cases would all have started after the cancel
    let sqlite = Sqlite::open(&dir.path().join("dpcap.sqlite"), None);
    let rows: Vec<(i64, i64)> = sqlite.rows(&format!(
        "SELECT COUNT(c.started_at), COALESCE(SUM(c.started_at > \
         (julianday(j.finished_at) - 2440587.5) * 86400.0), 0) \
         FROM cases c JOIN jobs j ON j.id = c.job_id WHERE c.job_id = {running} AND c.status = 'done'"
    ));
    sqlite.close();
    let (reported, started_after) = rows[0];
    assert_eq!(reported, done, "every done case has its start");
    assert!(
        started_after <= 1,
        "{started_after} cases started after the cancel ({done} done, {at_cancel} at it)"
    );
    let (_, _, job) = call("GET", &job_url(queued), None);
    assert_eq!(
        job["progress"]["done"], 0,
        "the worker never ran the queued job's cases"
    );
}

#[test]
fn job_events_stream_progress_until_the_job_ends() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let request = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6.0, 8.0], "directions_deg": [0.0, 90.0], "duration_s": 120.0});
    let (_, _, accepted) = call(
        "POST",
        &format!("{}/api/v1/jobs", server.url),
        Some(&request.to_string()),
    );
    let id = accepted["id"].as_i64().unwrap();
    let response = agent()
        .get(&format!("{}/api/v1/jobs/{id}/events", server.url))
        .call()
        .unwrap();
    assert_eq!(response.status().as_u16(), 200);
    assert!(
        response
            .headers()
            .get("content-type")
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .starts_with("text/event-stream")
    );
    // the stream ends by itself after the `end` event
    let text = response.into_body().read_to_string().unwrap();
    let events: Vec<(String, Value)> = text
        .split("\n\n")
        .filter_map(|block| {
            let kind = block.lines().find_map(|l| l.strip_prefix("event: "))?;
            let data = block.lines().find_map(|l| l.strip_prefix("data: "))?;
            Some((kind.to_string(), serde_json::from_str(data).ok()?))
        })
        .collect();
    let (last_kind, last) = events.last().unwrap();
    assert_eq!(last_kind, "end");
    assert_eq!(last["status"], "done");
    assert_eq!(last["progress"], json!({"done": 4, "total": 4}));
    let done: Vec<i64> = events
        .iter()
        .map(|(_, e)| e["progress"]["done"].as_i64().unwrap())
        .collect();
    assert!(
        done.windows(2).all(|w| w[0] <= w[1]),
        "progress only grows: {done:?}"
    );
    let (s, k, b) = call(
        "GET",
        &format!("{}/api/v1/jobs/12345/events", server.url),
        None,
    );
    assert_problem(s, &k, &b, 404, "no job 12345");
}

#[test]
fn sigterm_stops_the_server_promptly_even_with_an_event_stream_open() {
    let dir = tempfile::tempdir().unwrap();
    let mut server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0"],
    );
    let request = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6.0], "directions_deg": [0.0], "duration_s": 60.0});
    let (_, _, accepted) = call(
        "POST",
        &format!("{}/api/v1/jobs", server.url),
        Some(&request.to_string()),
    );
    let url = format!("{}/api/v1/jobs/{}/events", server.url, accepted["id"]);
    // a client following a job that never ends (no workers)
    let follower = std::thread::spawn(move || {
        agent()
            .get(&url)
            .call()
            .map(|r| r.into_body().read_to_string().is_ok())
    });
    std::thread::sleep(std::time::Duration::from_millis(500));
    let pid = server.process.child.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-TERM", &pid])
            .status()
            .unwrap()
            .success()
    );
    let started = std::time::Instant::now();
    let status = loop {
        if let Some(status) = server.process.child.try_wait().unwrap() {
            break status;
        }
        assert!(
            started.elapsed() < std::time::Duration::from_secs(10),
            "still running 10 s after SIGTERM"
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    assert!(status.success(), "{status}");
    let _ = follower.join();
}

#[test]
fn dpcap_submit_follows_the_job_and_dpcap_results_fetches_it() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let dpcap = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
            .args(args)
            .output()
            .unwrap()
    };
    let out = dpcap(&[
        "submit",
        "--server",
        &server.url,
        "--speeds",
        "6,9",
        "--directions",
        "0,90",
        "--duration",
        "60",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let last: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(last["status"], "done");
    let id = last["id"].to_string();
    let polar = dpcap(&["results", &id, "--server", &server.url, "--polar"]);
    let polar: Value = serde_json::from_slice(&polar.stdout).unwrap();
    assert_eq!(polar["directions_deg"], json!([0.0, 90.0]));
    assert!(polar["dynamic_limit_kn"].is_array());
    let cases = dpcap(&["results", &id, "--server", &server.url, "--cases"]);
    assert_eq!(
        serde_json::from_slice::<Value>(&cases.stdout)
            .unwrap()
            .as_array()
            .unwrap()
            .len(),
        4
    );
    let series = dpcap(&[
        "results",
        &id,
        "--server",
        &server.url,
        "--timeseries",
        "1",
        "--format",
        "csv",
    ]);
    assert!(String::from_utf8_lossy(&series.stdout).starts_with("t_s,"));
    let missing = dpcap(&["results", "999", "--server", &server.url, "--polar"]);
    assert!(!missing.status.success());
    assert!(String::from_utf8_lossy(&missing.stderr).contains("no job 999"));
    let down = dpcap(&["results", "1", "--server", "http://127.0.0.1:9", "--polar"]);
    assert!(String::from_utf8_lossy(&down.stderr).contains("cannot reach the server"));
}

#[test]
fn the_python_example_in_the_api_docs_runs() {
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/api.md")).unwrap();
    let start = doc.find("```python\n").expect("a python block") + "```python\n".len();
    let code = &doc[start..start + doc[start..].find("```").unwrap()];
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let out = Command::new("python3")
        .arg("-c")
        .arg(code)
        .env("DPCAP_SERVER", &server.url)
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = String::from_utf8_lossy(&out.stdout);
    assert!(
        printed.contains("static limits (kn)") && printed.contains("dynamic limits (kn)"),
        "{printed}"
    );
}

#[test]
fn the_openapi_document_is_3_1_and_lists_every_endpoint() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0"],
    );
    let (status, _, doc) = call("GET", &format!("{}/api/openapi.json", server.url), None);
    assert_eq!(status, 200);
    assert!(
        doc["openapi"].as_str().unwrap().starts_with("3.1"),
        "{}",
        doc["openapi"]
    );
    for (path, method) in [
        ("/healthz", "get"),
        ("/api/v1/vessels", "post"),
        ("/api/v1/vessels/{name}", "put"),
        ("/api/v1/vessels/{name}/revisions", "get"),
        ("/api/v1/vessels/{name}/static-polar", "get"),
        ("/api/v1/vessels/{name}/rerun", "post"),
        ("/api/v1/jobs", "post"),
        ("/api/v1/jobs", "get"),
        ("/api/v1/jobs/{id}", "delete"),
        ("/api/v1/jobs/{id}/events", "get"),
        ("/api/v1/jobs/{id}/polar", "get"),
        ("/api/v1/jobs/{id}/operability", "get"),
        ("/api/v1/hindcasts", "post"),
        ("/api/v1/hindcasts", "get"),
        ("/api/v1/hindcasts/{id}", "get"),
        ("/api/v1/vessels/{name}/utilisation", "get"),
        ("/api/v1/vessels/{name}/site-limits", "get"),
        ("/api/v1/vessels/{name}/site-limits", "post"),
        ("/api/v1/jobs/{id}/cases", "get"),
        ("/api/v1/jobs/{id}/cases/{case}/timeseries", "get"),
        ("/api/v1/jobs/{id}/timeseries", "get"),
        ("/api/v1/jobs/{id}/rerun", "post"),
        ("/api/v1/jobs/{a}/compare/{b}", "get"),
    ] {
        assert!(
            doc["paths"][path][method].is_object(),
            "{method} {path} missing"
        );
    }
}

/// (status, response headers by lower-case name, body) of a GET, with `If-None-Match` when given.
fn fetch(
    url: &str,
    if_none_match: Option<&str>,
) -> (u16, std::collections::HashMap<String, String>, String) {
    let mut r = agent().get(url);
    if let Some(tag) = if_none_match {
        r = r.header("if-none-match", tag);
    }
    let response = r.call().expect("the server answers");
    let status = response.status().as_u16();
    let headers = response
        .headers()
        .iter()
        .map(|(k, v)| {
            (
                k.as_str().to_lowercase(),
                v.to_str().unwrap_or_default().to_string(),
            )
        })
        .collect();
    let body = response.into_body().read_to_string().expect("a body");
    (status, headers, body)
}

/// DNV-ST-0111 Level 1 over HTTP (edition 2021 unless said; the numbers are the library's, whose
/// own tests check them against the reference): psv-80's notation and per-direction numbers,
/// CSV, the HTML report, the field-named refusals, the content hash as ETag with 304, and PUTs of
/// more thruster power, more generated power or another redundancy group giving another hash
/// and (2016 for thruster power, 2021 for generated power) numbers that never drop.
#[test]
fn level1_over_http_is_the_librarys_kept_by_content_hash_and_follows_the_vessel() {
    use dpcap_shared::capability::level1::capability::{Level1Options, Level1Report, level1};
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let url = server.api("vessels/psv-80/level1");
    let psv = Vessel::builtin("psv-80").unwrap();

    // the list says which vessels can run sweeps and scenarios
    let (status, _, list) = fetch(&server.api("vessels"), None);
    assert_eq!(status, 200, "{list}");
    let list: serde_json::Value = serde_json::from_str(&list).unwrap();
    let simulatable = |name: &str| {
        list.as_array()
            .unwrap()
            .iter()
            .find(|v| v["name"] == name)
            .map(|v| v["simulatable"].clone())
    };
    // psv-80's dynamic model is estimated from its Level 1 data and C_B
    assert_eq!(simulatable("psv-80"), Some(serde_json::json!(true)));
    assert_eq!(simulatable("tug-model"), Some(serde_json::json!(true)));

    let (status, headers, text) = fetch(&url, None);
    assert_eq!(status, 200, "{text}");
    assert_eq!(headers["content-type"], "application/json");
    let report: Level1Report = serde_json::from_str(&text).unwrap();
    let expected = level1(&psv, &Level1Options::default()).unwrap();
    assert_eq!(report, expected, "the library's result");
    assert_eq!(report.notation, "DP capability-L1(8, 6, 5, 3)");
    assert_eq!(report.directions_deg.len(), 36);
    assert_eq!(report.intact.dp_number.len(), 36);
    let groups: Vec<&str> = report.failures.iter().map(|f| f.group.as_str()).collect();
    assert_eq!(groups, ["SWBD 1", "SWBD 2"]);
    let worst = report.worst_case.as_ref().expect("a worst case");
    for k in 0..36 {
        let lowest = report.failures.iter().map(|f| f.dp_number[k]).min();
        assert_eq!(Some(worst.dp_number[k]), lowest, "worst case at {k}");
        assert!(worst.dp_number[k] <= report.intact.dp_number[k]);
    }
    let hash = headers["content_hash"].clone();
    assert_eq!(hash.len(), 64);
    assert_eq!(headers["etag"], format!("\"{hash}\""));

    // the same inputs: the kept result, and 304 for the client that has it
    let (status, again, same) = fetch(&url, None);
    assert_eq!((status, &again["etag"]), (200, &headers["etag"]));
    assert_eq!(same, text);
    let (status, unchanged, body) = fetch(&url, Some(&headers["etag"]));
    assert_eq!((status, body.as_str()), (304, ""));
    assert_eq!(unchanged["content_hash"], hash);
    let (status, _, _) = fetch(&url, Some("\"something-else\""));
    assert_eq!(status, 200);

    // CSV: a row per direction
    let (status, h, csv) = fetch(&format!("{url}?format=csv"), None);
    assert_eq!((status, h["content-type"].as_str()), (200, "text/csv"));
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 37);
    assert_eq!(
        lines[0],
        "direction_deg,intact_dp_number,intact_limit_wind_mps,SWBD 1 dp_number,SWBD 1 limit_wind_mps,\
         SWBD 2 dp_number,SWBD 2 limit_wind_mps,worst_dp_number,worst_limit_wind_mps,worst_group"
    );
    let row: Vec<&str> = lines[11].split(',').collect();
    assert_eq!(row[0], "100");
    assert_eq!(row[1], report.intact.dp_number[10].to_string());
    assert_eq!(row[3], report.failures[0].dp_number[10].to_string());
    assert_eq!(row[9], worst.group[10]);

    // the report: one self-contained HTML file
    let (status, h, html) = fetch(&format!("{url}?format=html"), None);
    assert_eq!(status, 200);
    assert!(h["content-type"].starts_with("text/html"), "{h:?}");
    assert_eq!(
        html,
        dpcap_shared::capability::level1::report::html(&expected)
    );
    assert!(html.contains("DP capability-L1(8, 6, 5, 3)") && html.contains("<svg"));
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "nothing from the network"
    );
    assert_eq!(h["content_hash"], hash);

    // edition and directions are inputs: another hash
    let (status, h16, text16) = fetch(&format!("{url}?edition=2016&directions=0:90:30"), None);
    assert_eq!(status, 200, "{text16}");
    let r16: Level1Report = serde_json::from_str(&text16).unwrap();
    assert_eq!(
        (r16.edition.as_str(), r16.directions_deg.len()),
        ("2016", 4)
    );
    assert_ne!(h16["content_hash"], hash);

    // refusals name the field
    let (s, k, b) = call("GET", &format!("{url}?edition=2019"), None);
    assert_problem(s, &k, &b, 422, "edition");
    assert_eq!(b["errors"][0]["field"], "edition");
    let (s, k, b) = call("GET", &format!("{url}?directions=0:350:0"), None);
    assert_problem(s, &k, &b, 422, "directions: step must be > 0");
    let (s, k, b) = call("GET", &format!("{url}?directions=0:359.5:0.5"), None);
    assert_problem(s, &k, &b, 422, "at most 360 directions");
    assert_eq!(b["errors"][0]["field"], "directions");
    let (s, k, b) = call("GET", &format!("{url}?format=pdf"), None);
    assert_problem(s, &k, &b, 422, "format");
    let (s, k, b) = call("GET", &server.api("vessels/no-such-boat/level1"), None);
    assert_problem(s, &k, &b, 404, "no-such-boat");
    let (s, k, b) = call("GET", &format!("{url}?revision=9"), None);
    assert_problem(s, &k, &b, 404, "no revision 9");
    let mut no_los = psv.clone();
    no_los.name = "psv-no-los".into();
    no_los.hull.los = None;
    let (status, _, created) = call(
        "POST",
        &server.api("vessels"),
        Some(&serde_json::to_string(&no_los).unwrap()),
    );
    assert_eq!(status, 201, "{created}");
    let (s, k, b) = call("GET", &server.api("vessels/psv-no-los/level1"), None);
    assert_problem(s, &k, &b, 422, "hull.los");
    let fields: Vec<&str> = b["errors"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|e| e["field"].as_str())
        .collect();
    assert_eq!(fields, ["hull.los"], "{b}");

    // more power on the bow tunnels (a PUT, revision 2): another hash and the library's result;
    // in edition 2016 no number lower and some limit higher. (In 2021 more thruster power can
    // cost thrust where a switchboard limits: the ventilation's load term grows with T_nom,
    // shared/tests/level1.rs; more generated power never lowers a number, below.)
    let never_lower = |old: &Level1Report, new: &Level1Report, what: &str| {
        let pairs = [(&old.intact.dp_number, &new.intact.dp_number)]
            .into_iter()
            .chain(
                old.failures
                    .iter()
                    .zip(&new.failures)
                    .map(|(a, b)| (&a.dp_number, &b.dp_number)),
            )
            .chain(
                old.worst_case
                    .iter()
                    .zip(&new.worst_case)
                    .map(|(a, b)| (&a.dp_number, &b.dp_number)),
            );
        for (a, b) in pairs {
            for (k, (x, y)) in a.iter().zip(b).enumerate() {
                assert!(y >= x, "{what}: at {} deg {x} -> {y}", k * 10);
            }
        }
    };
    let r16_before: Level1Report =
        serde_json::from_str(&fetch(&format!("{url}?edition=2016"), None).2).unwrap();
    let mut stronger = psv.clone();
    for t in stronger
        .thrusters
        .iter_mut()
        .filter(|t| t.name.starts_with("BT"))
    {
        t.power_kw = t.power_kw.map(|p| p * 1.5);
    }
    let (status, _, put) = call(
        "PUT",
        &server.api("vessels/psv-80"),
        Some(&serde_json::to_string(&stronger).unwrap()),
    );
    assert_eq!((status, put["revision"].as_i64()), (201, Some(2)), "{put}");
    let (status, h2, text2) = fetch(&url, None);
    assert_eq!(status, 200, "{text2}");
    assert_ne!(h2["content_hash"], hash, "power_kw is an input");
    let (status, _, _) = fetch(&url, Some(&headers["etag"]));
    assert_eq!(status, 200, "the old tag no longer matches");
    let r2: Level1Report = serde_json::from_str(&text2).unwrap();
    assert_eq!(r2, level1(&stronger, &Level1Options::default()).unwrap());
    let r16_after: Level1Report =
        serde_json::from_str(&fetch(&format!("{url}?edition=2016"), None).2).unwrap();
    never_lower(&r16_before, &r16_after, "2016, tunnels x 1.5");
    let gained = |old: &[f64], new: &[f64]| old.iter().zip(new).any(|(a, b)| b > a);
    assert!(
        gained(
            &r16_before.intact.limit_wind_mps,
            &r16_after.intact.limit_wind_mps
        ),
        "stronger tunnels hold more wind somewhere"
    );
    // more generated power (revision 3): never a number lower in 2021
    let mut more_generated = stronger.clone();
    if let Some(power) = more_generated.power.as_mut() {
        for s in &mut power.switchboards {
            s.generated_kw *= 1.25;
        }
    }
    let (status, _, put) = call(
        "PUT",
        &server.api("vessels/psv-80"),
        Some(&serde_json::to_string(&more_generated).unwrap()),
    );
    assert_eq!((status, put["revision"].as_i64()), (201, Some(3)), "{put}");
    let (status, h3, text3) = fetch(&url, None);
    assert_eq!(status, 200, "{text3}");
    assert_ne!(
        h3["content_hash"], h2["content_hash"],
        "generated_kw is an input"
    );
    let r3: Level1Report = serde_json::from_str(&text3).unwrap();
    never_lower(&r2, &r3, "2021, switchboards x 1.25");
    assert!(
        gained(&r2.intact.limit_wind_mps, &r3.intact.limit_wind_mps),
        "psv-80 is power limited: more generated power holds more wind somewhere"
    );
    // the first revision's result is still the kept one
    let (status, h1, _) = fetch(&format!("{url}?revision=1"), None);
    assert_eq!((status, &h1["content_hash"]), (200, &hash));

    // one redundancy group less: another hash, one failure case
    let mut one_group = more_generated.clone();
    if let Some(power) = one_group.power.as_mut() {
        power.redundancy_groups.truncate(1);
    }
    let (status, _, put) = call(
        "PUT",
        &server.api("vessels/psv-80"),
        Some(&serde_json::to_string(&one_group).unwrap()),
    );
    assert_eq!(status, 201, "{put}");
    let (status, h5, text5) = fetch(&url, None);
    assert_eq!(status, 200, "{text5}");
    assert_ne!(
        h5["content_hash"], h3["content_hash"],
        "a redundancy group is an input"
    );
    let r5: Level1Report = serde_json::from_str(&text5).unwrap();
    assert_eq!(r5.failures.len(), 1);

    // kept across a restart
    drop(server);
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let (status, h4, _) = fetch(
        &server.api("vessels/psv-80/level1?revision=1"),
        Some(&headers["etag"]),
    );
    assert_eq!((status, &h4["content_hash"]), (304, &hash));
}

/// A sweep's polar carries the vessel's Level 1 (edition 2021) on the sweep's directions; a job
/// on a vessel with Level 1 data only (psv-80 without its C_B) is refused naming what it lacks.
#[test]
fn a_sweeps_polar_has_level1_beside_it_and_a_level1_only_vessel_is_not_simulated() {
    use dpcap_shared::capability::level1::capability::{Level1Options, level1};
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let id = submit(
        &server,
        &json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6.0],
                "directions_deg": [0.0, 90.0, 180.0], "duration_s": 20.0}),
    )["id"]
        .as_i64()
        .unwrap();
    wait_done(&server, id, 120);
    let (status, _, polar) = call("GET", &server.api(&format!("jobs/{id}/polar")), None);
    assert_eq!(status, 200, "{polar}");
    let expected = level1(
        &Vessel::builtin("tug-model").unwrap(),
        &Level1Options {
            directions_deg: vec![0.0, 90.0, 180.0],
            ..Level1Options::default()
        },
    )
    .unwrap();
    let l1 = &polar["level1"];
    assert_eq!(l1["edition"], "2021");
    assert_eq!(l1["notation"], expected.notation);
    assert_eq!(l1["dp_number"], json!(expected.intact.dp_number));
    assert_eq!(l1["limit_wind_mps"], json!(expected.intact.limit_wind_mps));
    let kn: Vec<f64> = expected
        .intact
        .limit_wind_mps
        .iter()
        .map(|&v| dpcap_shared::base::units::mps_to_knots(v))
        .collect();
    assert_eq!(l1["limit_wind_kn"], json!(kn));
    assert_eq!(l1["content_hash"].as_str().map(str::len), Some(64));
    // the existing fields are as they were
    assert_eq!(polar["directions_deg"], json!([0.0, 90.0, 180.0]));
    assert!(polar["static_limit_kn"].is_array() && polar["dynamic_limit_kn"].is_array());

    // psv-80 without C_B (nor mass, nor displacement): Level 1 only
    let mut level1_only = Vessel::builtin("psv-80").unwrap();
    level1_only.name = "psv-80-l1".into();
    level1_only.hull.block_coefficient = None;
    let (status, _, put) = call(
        "PUT",
        &server.api("vessels/psv-80-l1"),
        Some(&serde_json::to_string(&level1_only).unwrap()),
    );
    assert_eq!(status, 201, "{put}");
    for job in [
        json!({"kind": "sweep", "vessel": "psv-80-l1", "speeds_kn": [6.0], "directions_deg": [0.0], "duration_s": 20.0}),
        json!({"kind": "sweep", "vessel": "psv-80-l1", "adaptive": 1.0, "directions_deg": [0.0], "duration_s": 20.0}),
        json!({"kind": "scenario", "scenario": "paper-joystick", "vessel": "psv-80-l1"}),
    ] {
        let (s, k, b) = call("POST", &server.api("jobs"), Some(&job.to_string()));
        assert_problem(s, &k, &b, 422, "vessel 'psv-80-l1' cannot be simulated");
        let fields: Vec<&str> = b["errors"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|e| e["field"].as_str())
            .collect();
        assert_eq!(fields, vec!["hull.block_coefficient"], "{b}");
    }
    let (_, _, listed) = call("GET", &server.api("jobs?vessel=psv-80-l1"), None);
    assert_eq!(listed, json!([]), "nothing refused was stored");

    // psv-80 itself runs, its dynamic model estimated; a sweep may lose a redundancy group in
    // every case, and only one the vessel has
    let lost = |group: &str| {
        json!({"kind": "sweep", "vessel": "psv-80", "speeds_kn": [20.0], "directions_deg": [90.0],
               "duration_s": 60.0, "dt_s": 0.1, "failure": {"group": group, "at_s": 30.0}})
    };
    let (s, k, b) = call(
        "POST",
        &server.api("jobs"),
        Some(&lost("SWBD 9").to_string()),
    );
    assert_problem(s, &k, &b, 422, "failure.group");
    let id = submit(&server, &lost("SWBD 1"))["id"].as_i64().unwrap();
    wait_done(&server, id, 300);
    let (status, _, cases) = call("GET", &server.api(&format!("jobs/{id}/cases")), None);
    assert_eq!(status, 200, "{cases}");
    assert_eq!(cases.as_array().map(Vec::len), Some(1), "{cases}");
    assert_eq!(cases[0]["simulated_s"], json!(60.0), "{cases}");
}

#[test]
fn an_operability_question_runs_on_the_workers_and_answers_as_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let text = hindcast_text(None);
    let (status, stored) = upload(&server, "?name=gale.csv", &text);
    assert_eq!(status, 201, "{stored}");
    assert_eq!(stored["summary"]["steps"], 120);
    assert_eq!(stored["summary"]["credit"], "MET Norway (NORA3 hindcast)");
    assert_eq!(stored["reading"]["conventions"]["waves"], "towards");
    let id = stored["id"].as_str().unwrap().to_string();
    // the same bytes read the same way are the same hindcast
    let (again, same) = upload(&server, "?name=other-name.csv", &text);
    assert_eq!((again, &same["id"]), (200, &stored["id"]));

    let job = json!({"kind": "operability", "vessel": "psv-80", "hindcast": id,
        "options": {"headings_deg": {"from": 0.0, "to": 330.0, "step": 30.0}, "failures": true,
                    "window_hours": 6.0, "sector_deg": [300.0, 60.0]}});
    let accepted = submit(&server, &job);
    // 120 h in chunks of 96, for intact and the two groups
    assert_eq!(accepted["total"], 6);
    let job_id = accepted["id"].as_i64().unwrap();
    wait_done(&server, job_id, 120);
    let (status, _, answer) = call(
        "GET",
        &server.api(&format!("jobs/{job_id}/operability")),
        None,
    );
    assert_eq!(status, 200, "{answer}");

    // the command line on the same file and options
    let file = dir.path().join("gale.csv");
    std::fs::write(&file, &text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
        .args([
            "operability",
            "--vessel",
            "psv-80",
            "--hindcast",
            file.to_str().unwrap(),
            "--headings",
            "0:330:30",
            "--failures",
            "--window-hours",
            "6",
            "--sector",
            "300:60",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut local: Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut remote = answer.clone();
    local.as_object_mut().unwrap().remove("source");
    remote.as_object_mut().unwrap().remove("source");
    assert_eq!(remote, local, "the service's answer is the command line's");
    // the gale costs hours: the checks are not vacuous
    let share = answer["worst_case"]["workable_share"][0].as_f64().unwrap();
    assert!(share < 1.0, "{share}");

    // asked again: every chunk is stored by content already
    let again = submit(&server, &job);
    assert_eq!(again["reused"], again["total"]);
    let csv = agent()
        .get(&server.api(&format!("jobs/{job_id}/operability?format=csv")))
        .call()
        .unwrap()
        .into_body()
        .read_to_string()
        .unwrap();
    assert!(
        csv.starts_with("heading_deg,intact_workable_share,SWBD 1_workable_share"),
        "{csv}"
    );
    let (status, kind, body) = call("GET", &server.api(&format!("jobs/{job_id}/polar")), None);
    assert_problem(status, &kind, &body, 422, "/operability");
    let (status, _, cases) = call("GET", &server.api(&format!("jobs/{job_id}/cases")), None);
    assert_eq!(status, 200);
    assert_eq!(cases[0]["values"], 96 * 12);
}

#[test]
fn a_built_in_sites_operability_runs_on_the_workers_and_answers_as_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let job = json!({"kind": "operability", "vessel": "psv-80", "site": "north-atlantic",
        "options": {"headings_deg": {"from": 0.0, "to": 330.0, "step": 30.0}, "failures": true}});
    let accepted = submit(&server, &job);
    // the site's 8 cells in one chunk, for intact and the two groups
    assert_eq!(accepted["total"], 3);
    let job_id = accepted["id"].as_i64().unwrap();
    wait_done(&server, job_id, 120);
    let (status, _, answer) = call(
        "GET",
        &server.api(&format!("jobs/{job_id}/operability")),
        None,
    );
    assert_eq!(status, 200, "{answer}");
    let out = Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
        .args([
            "operability",
            "--vessel",
            "psv-80",
            "--site",
            "north-atlantic",
            "--headings",
            "0:330:30",
            "--failures",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let local: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(answer, local, "the service's answer is the command line's");
    assert!(answer["credit"].as_str().unwrap().contains("Bales (1983)"));
    // beam-on loses sea states: the comparison is not of two empty answers
    let beam = answer["worst_case"]["workable_share"][3].as_f64().unwrap();
    assert!(beam < 1.0, "{beam}");
    let (status, kind, body) = call(
        "GET",
        &server.api(&format!("jobs/{job_id}/operability?format=parquet")),
        None,
    );
    assert_problem(
        status,
        &kind,
        &body,
        422,
        "Parquet per step is of a hindcast",
    );
    // the site resource: the names a job takes, each with its citation and cells
    let (status, _, sites) = call("GET", &server.api("sites"), None);
    assert_eq!(status, 200);
    let names: Vec<&str> = sites
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["north-atlantic", "north-pacific"]);
    let (_, _, site) = call("GET", &server.api("sites/north-atlantic"), None);
    assert_eq!(site["cells"].as_array().unwrap().len(), 8);
    assert_eq!(site["probability_total"], answer["probability_total"]);
    assert_eq!(site["source"], answer["credit"]);
    let (status, kind, body) = call("GET", &server.api("sites/mars"), None);
    assert_problem(status, &kind, &body, 404, "no built-in site 'mars'");
    let post = |job: Value| call("POST", &server.api("jobs"), Some(&job.to_string()));
    let (status, kind, body) =
        post(json!({"kind": "operability", "vessel": "psv-80", "site": "mars"}));
    assert_problem(status, &kind, &body, 422, "no built-in site 'mars'");
    assert_eq!(body["errors"][0]["field"], "site");
    let (status, kind, body) = post(json!({"kind": "operability", "vessel": "psv-80"}));
    assert_problem(status, &kind, &body, 422, "a hindcast");
    assert_eq!(body["errors"][0]["field"], "hindcast");
    let (status, kind, body) = post(
        json!({"kind": "operability", "vessel": "psv-80", "site": "north-pacific", "hindcast": "x"}),
    );
    assert_problem(status, &kind, &body, 422, "not both");
    let (status, kind, body) = post(
        json!({"kind": "operability", "vessel": "psv-80", "site": "north-pacific",
               "options": {"window_hours": 12.0}}),
    );
    assert_problem(status, &kind, &body, 422, "no persistence");
    assert_eq!(body["errors"][0]["field"], "options.window_hours");
}

#[test]
fn bad_hindcasts_and_operability_jobs_are_refused_and_nothing_is_stored() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0"],
    );
    let (status, body) = upload(&server, "", &hindcast_text(Some("999")));
    assert_eq!(status, 422, "{body}");
    // three header lines, then hour 60 on line 64
    assert!(
        body["detail"]
            .as_str()
            .unwrap()
            .contains("line 64, column 'hs'"),
        "{body}"
    );
    assert_eq!(body["errors"][0]["field"], "body");
    let (status, body) = upload(&server, "?columns=hs", &hindcast_text(None));
    assert_eq!(
        (status, &body["errors"][0]["field"]),
        (422, &json!("columns")),
        "{body}"
    );
    let (_, _, listed) = call("GET", &server.api("hindcasts"), None);
    assert_eq!(listed, json!([]), "a refused upload stores nothing");
    // skipping the gap stores it, with the hour counted
    let (status, stored) = upload(&server, "?skip_gaps=true", &hindcast_text(Some("999")));
    assert_eq!(
        (status, &stored["summary"]["skipped"]),
        (201, &json!(1)),
        "{stored}"
    );
    let id = stored["id"].as_str().unwrap();

    let post = |job: Value| call("POST", &server.api("jobs"), Some(&job.to_string()));
    let (status, kind, body) =
        post(json!({"kind": "operability", "vessel": "psv-80", "hindcast": "nope"}));
    assert_problem(status, &kind, &body, 422, "no hindcast nope");
    assert_eq!(body["errors"][0]["field"], "hindcast");
    let (status, kind, body) = post(
        json!({"kind": "operability", "vessel": "psv-80", "hindcast": id,
        "options": {"utilisation_limit": 0.0}}),
    );
    assert_problem(status, &kind, &body, 422, "utilisation_limit");
    assert_eq!(body["errors"][0]["field"], "options.utilisation_limit");
    let (status, kind, body) = post(
        json!({"kind": "operability", "vessel": "psv-80", "hindcast": id,
        "options": {"headings_deg": {"from": 0.0, "to": 10.0, "step": 0.0}}}),
    );
    assert_problem(status, &kind, &body, 422, "step");
    let (status, kind, body) = post(
        json!({"kind": "operability", "vessel": "psv-80", "hindcast": id,
        "options": {"site": {"dynamic_factor": -1.0}}}),
    );
    assert_problem(status, &kind, &body, 422, "dynamic_factor");
    let (status, kind, body) =
        post(json!({"kind": "operability", "vessel": "no-such", "hindcast": id}));
    assert_problem(status, &kind, &body, 422, "no-such");
    let (_, _, jobs) = call("GET", &server.api("jobs"), None);
    assert_eq!(jobs, json!([]), "no refused job is stored");
}

#[test]
fn level2_over_http_is_the_command_lines_and_a_vessel_without_its_data_is_refused() {
    use dpcap_shared::capability::level1::capability::level1_hull;
    use dpcap_shared::environment::level2_loads::tabulate_level1;
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0"],
    );
    // psv-80 with Level 1's formulas as its Level 2 tables, the wind's factor lighter
    let mut vessel = Vessel::builtin("psv-80").unwrap();
    vessel.name = "psv-80-l2".into();
    let hull = level1_hull(&vessel).unwrap();
    let mut tables = tabulate_level1(&hull, 10.0, &[6.0, 8.0, 10.0, 12.0]);
    tables.dynamic_factors.wind = 1.1;
    vessel.level2 = Some(tables);
    let text = serde_json::to_string(&vessel).unwrap();
    let (status, _, created) = call("POST", &server.api("vessels"), Some(&text));
    assert_eq!(status, 201, "{created}");
    let (status, _, doc) = call(
        "GET",
        &server.api("vessels/psv-80-l2/level2?directions=0:330:30"),
        None,
    );
    assert_eq!(status, 200, "{doc}");
    let file = dir.path().join("psv-80-l2.json");
    std::fs::write(&file, &text).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
        .args([
            "level2",
            "--vessel",
            file.to_str().unwrap(),
            "--directions",
            "0:330:30",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let local: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc, local, "the service's answer is the command line's");
    assert!(
        doc["notation"]
            .as_str()
            .unwrap()
            .starts_with("DP capability-L2(")
    );
    assert_eq!(doc["dynamic_factors"]["wind"], 1.1);
    // the lighter wind factor holds more wind somewhere than Level 1 beside it
    let winds = |r: &Value| -> Vec<f64> {
        r["intact"]["limit_wind_mps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|w| w.as_f64().unwrap())
            .collect()
    };
    let (l2, l1) = (winds(&doc["level2"]), winds(&doc["level1"]));
    assert!(
        l2.iter().zip(&l1).any(|(a, b)| a > &(b + 0.1)),
        "{l2:?} {l1:?}"
    );
    for (format, start) in [("csv", "direction_deg,"), ("html", "<!DOCTYPE html>")] {
        let body = agent()
            .get(&server.api(&format!("vessels/psv-80-l2/level2?format={format}")))
            .call()
            .unwrap()
            .into_body()
            .read_to_string()
            .unwrap();
        assert!(body.starts_with(start), "{format}: {body:.80}");
    }
    let (status, kind, body) = call("GET", &server.api("vessels/psv-80/level2"), None);
    assert_problem(status, &kind, &body, 422, "no Level 2 load coefficients");
    assert_eq!(body["errors"][0]["field"], "level2");
    // a broken table is refused on upload, naming its field
    vessel.name = "psv-80-bad".into();
    if let Some(t) = vessel.level2.as_mut().and_then(|l| l.wind.as_mut()) {
        t.cx.pop();
    }
    let (status, kind, body) = call(
        "POST",
        &server.api("vessels"),
        Some(&serde_json::to_string(&vessel).unwrap()),
    );
    assert_problem(status, &kind, &body, 422, "level2.wind.cx");
}

#[test]
fn utilisation_over_http_is_the_command_lines_envelope() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0"],
    );
    let query = "wind_mps=20&wind_from_deg=90&hs_m=4&tp_s=8&current_mps=0.5&headings=0:330:30&failures=true";
    let (status, _, doc) = call(
        "GET",
        &server.api(&format!("vessels/psv-80/utilisation?{query}")),
        None,
    );
    assert_eq!(status, 200, "{doc}");
    let out = Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
        .args([
            "utilisation",
            "--vessel",
            "psv-80",
            "--wind",
            "20",
            "--wind-from",
            "90",
            "--hs",
            "4",
            "--tp",
            "8",
            "--current",
            "0.5",
            "--headings",
            "0:330:30",
            "--failures",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let local: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        doc["intact"], local["intact"],
        "the same envelope as the command line's"
    );
    assert_eq!(doc["failures"], local["failures"]);
    assert_eq!(doc["thrusters"], json!(["AZ1", "AZ2", "BT1", "BT2"]));
    assert_eq!(doc["intact"]["best_heading_deg"], 90.0);
    let (status, kind, body) = call(
        "GET",
        &server.api("vessels/psv-80/utilisation?hs_m=3"),
        None,
    );
    assert_problem(status, &kind, &body, 422, "tp_s");
    let (status, kind, body) = call(
        "GET",
        &server.api("vessels/psv-80/utilisation?headings=0:10:0"),
        None,
    );
    assert_problem(status, &kind, &body, 422, "headings");
    let (status, kind, body) = call("GET", &server.api("vessels/nope/utilisation"), None);
    assert_problem(status, &kind, &body, 404, "nope");
}

/// A JSON object without some of its fields.
fn without(doc: &Value, fields: &[&str]) -> Value {
    let mut doc = doc.clone();
    if let Some(o) = doc.as_object_mut() {
        for f in fields {
            o.remove(*f);
        }
    }
    doc
}

/// `dpcap site --vessel psv-80 ARGS --format FORMAT`'s output.
fn site_command(args: &[&str], format: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
        .args(["site", "--vessel", "psv-80", "--format", format])
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The limiting winds of Level 2-Site over HTTP are the command line's, field for field (the
/// answer adds only the revision): Table 2-1 by GET, a site's own rows by POST against
/// `--relation FILE`, the CSV by `Accept: text/csv` against `--format csv`.
#[test]
fn site_limits_over_http_are_the_command_lines() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0"],
    );
    let url = server.api(
        "vessels/psv-80/site-limits?directions=0:330:30&waves_offset_deg=30&current_offset_deg=-45&failures=true",
    );
    let flags = [
        "--directions",
        "0:330:30",
        "--waves-offset",
        "30",
        "--current-offset",
        "-45",
        "--failures",
    ];
    let (status, kind, doc) = call("GET", &url, None);
    assert_eq!((status, kind.as_str()), (200, "application/json"), "{doc}");
    assert_eq!(doc["revision"], 1);
    let local: Value = serde_json::from_str(&site_command(&flags, "json")).unwrap();
    assert_eq!(
        without(&doc, &["revision"]),
        local,
        "the same answer as `dpcap site`"
    );
    assert_eq!(doc["failures"].as_array().map(Vec::len), Some(2));
    assert_eq!(
        doc["worst_case"]["limit_wind_mps"].as_array().map(Vec::len),
        Some(12)
    );

    // the CSV, by content negotiation and by `format`
    let response = agent()
        .get(&url)
        .header("accept", "text/csv")
        .call()
        .expect("the server answers");
    assert_eq!(response.headers()["content-type"], "text/csv");
    let csv = response.into_body().read_to_string().unwrap();
    assert_eq!(csv, site_command(&flags, "csv"));
    let (_, kind, by_format) = call("GET", &format!("{url}&format=csv"), None);
    assert_eq!((kind.as_str(), by_format), ("text/csv", json!(csv)));

    // a milder site than Table 2-1: its rows in the body, and in a file for the command line
    let rows = [
        [0.0, 0.0, 0.0, 0.2],
        [10.0, 1.5, 6.0, 0.4],
        [25.0, 3.5, 9.0, 0.6],
    ];
    let file = dir.path().join("site.csv");
    let mut text = String::from("# a site\nwind_mps,hs_m,tp_s,current_mps\n");
    for r in &rows {
        text.push_str(&format!("{},{},{},{}\n", r[0], r[1], r[2], r[3]));
    }
    std::fs::write(&file, text).unwrap();
    let body = json!({"relation": rows.iter().map(|r| json!({
        "wind_mps": r[0], "hs_m": r[1], "tp_s": r[2], "current_mps": r[3]})).collect::<Vec<_>>()});
    let (status, _, posted) = call("POST", &url, Some(&body.to_string()));
    assert_eq!(status, 200, "{posted}");
    let path = file.to_str().unwrap();
    let local: Value = serde_json::from_str(&site_command(
        &[&flags[..], &["--relation", path]].concat(),
        "json",
    ))
    .unwrap();
    assert_eq!(local["relation"], json!(path));
    assert_eq!(posted["relation"], "the request's 3 rows");
    assert_eq!(
        without(&posted, &["relation", "revision"]),
        without(&local, &["relation"]),
        "the same answer as `dpcap site --relation`"
    );
    assert_eq!(posted["strongest_wind_mps"], 25.0);
    assert_ne!(
        posted["intact"], doc["intact"],
        "the site's relation counts"
    );
    // an empty body is Table 2-1
    let (status, _, empty) = call("POST", &url, Some(""));
    assert_eq!((status, &empty["intact"]), (200, &doc["intact"]));
}

/// What the site limits refuse, each as problem+json naming the field, nothing a 500.
#[test]
fn site_limits_refuse_bad_input_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0"],
    );
    let get = |query: &str| {
        call(
            "GET",
            &server.api(&format!("vessels/psv-80/site-limits?{query}")),
            None,
        )
    };
    let (status, kind, body) = call("GET", &server.api("vessels/nope/site-limits"), None);
    assert_problem(status, &kind, &body, 404, "nope");
    for (query, field) in [
        ("waves_offset_deg=400", "waves_offset_deg"),
        ("current_offset_deg=NaN", "current_offset_deg"),
        ("current_offset_deg=east", "current_offset_deg"),
        ("directions=0:10:0", "directions"),
        ("directions=90:0:10", "directions"),
        ("directions=0:359.9:0.01", "directions"),
        ("directions=a,b", "directions"),
        ("dynamic_factor=0", "dynamic_factor"),
        ("fx_n=1e10", "fx_n"),
        ("format=parquet", "format"),
    ] {
        let (status, kind, body) = get(query);
        assert_problem(status, &kind, &body, 422, field);
        assert_eq!(body["errors"][0]["field"], field, "{query}: {body}");
    }
    // a parameter of the utilisation's, not of this question
    let (status, kind, body) = get("wind_mps=20");
    assert_problem(status, &kind, &body, 422, "wind_mps");
    let post = |body: &str| {
        call(
            "POST",
            &server.api("vessels/psv-80/site-limits?directions=0,90"),
            Some(body),
        )
    };
    let row = |w: f64, hs: f64, tp: f64| json!({"wind_mps": w, "hs_m": hs, "tp_s": tp, "current_mps": 0.5});
    for (body, field) in [
        (json!({"relation": [row(0.0, 0.0, 0.0)]}), "relation"),
        (
            json!({"relation": [row(10.0, 2.0, 7.0), row(5.0, 3.0, 8.0)]}),
            "relation[1].wind_mps",
        ),
        (
            json!({"relation": [row(0.0, 0.0, 0.0), row(10.0, 2.0, 0.0)]}),
            "relation[1].tp_s",
        ),
        (
            json!({"relation": [row(0.0, 0.0, 0.0), row(150.0, 2.0, 7.0)]}),
            "relation[1].wind_mps",
        ),
        (
            json!({"relation": [row(0.0, -1.0, 0.0), row(10.0, 2.0, 7.0)]}),
            "relation[0].hs_m",
        ),
        (
            json!({"relation": [{"wind_mps": 1.0}, row(10.0, 2.0, 7.0)]}),
            "relation[0]",
        ),
        (json!({"rows": []}), "rows"),
    ] {
        let (status, kind, problem) = post(&body.to_string());
        assert_problem(status, &kind, &problem, 422, field);
        assert!(
            problem["errors"][0]["field"]
                .as_str()
                .is_some_and(|f| f.starts_with(field)),
            "{body}: {problem}"
        );
    }
    let (status, kind, problem) = post("{not json");
    assert_problem(status, &kind, &problem, 400, "malformed JSON");
    let (status, _, health) = call("GET", &format!("{}/healthz", server.url), None);
    assert_eq!(
        (status, &health["status"]),
        (200, &json!("ok")),
        "the server is up"
    );
}
