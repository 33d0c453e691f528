//! The web dashboard in a real headless Chromium, driven over WebDriver (chromedriver), against a
//! real `dpcap-server --workers 0` with a real `dpcap-worker` process over zenoh: the sweep page's
//! polar reads back as the API's polar, the job form (from the keyboard, to a server with a token)
//! submits jobs whose live progress reaches 100 %, case and scenario pages draw their time-series
//! figures, the vessel pages save a revision and rerun and show the DNV-ST-0111 Level 1 panel
//! (notation, polars, table, report). No page logs a console error. Each page's screenshot is kept in
//! `target/tmp/dashboard-screenshots/` (or `$DPCAP_SCREENSHOT_DIR`); the docs' screenshots,
//! `docs/figures/dashboard-*.png`, are written only when `DPCAP_UPDATE_FIGURES=1` asks for them.
//!
//! Needs Debian's `chromium` and `chromium-driver` (`tests/run.sh` installs them); without them
//! these tests fail, saying so. `DPCAP_CHROMIUM` and `DPCAP_CHROMEDRIVER` point elsewhere.

use std::future::Future;
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

use dpcap_tests::service::{
    Process, Server, agent, call, free_port, submit, wait_done, wait_for, worker,
};
use fantoccini::{Client, ClientBuilder, Locator};
use serde_json::{Value, json};

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");
const WORKER: &str = env!("CARGO_BIN_EXE_it-worker");

/// One browser at a time: two cores run the server, the worker and Chromium already.
static SERIAL: Mutex<()> = Mutex::new(());

fn run(test: impl Future<Output = ()>) {
    // fail at once, before any service starts, when the browser is missing
    program("chromium", "DPCAP_CHROMIUM");
    program("chromedriver", "DPCAP_CHROMEDRIVER");
    let _one_at_a_time = SERIAL.lock().unwrap_or_else(PoisonError::into_inner);
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .expect("a tokio runtime")
        .block_on(test);
}

// ------------------------------------------------------------------ the service

/// A coordinator and one worker process with two threads, over zenoh on loopback.
struct Service {
    server: Server,
    _worker: Process,
    _dir: tempfile::TempDir,
}

fn service() -> Service {
    service_with(&[])
}

/// As `service`, with more server flags.
fn service_with(extra: &[&str]) -> Service {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let endpoint = format!("tcp/127.0.0.1:{}", free_port());
    let mut flags = vec!["--workers", "0", "--zenoh-listen", &endpoint];
    flags.extend_from_slice(extra);
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &flags);
    let worker = worker(WORKER, &endpoint, 2);
    let up = wait_for(
        &server.api("workers"),
        |w| w["workers"].as_array().is_some_and(|l| l.len() == 1),
        20,
    );
    assert_eq!(up["workers"].as_array().map(Vec::len), Some(1), "{up}");
    Service {
        server,
        _worker: worker,
        _dir: dir,
    }
}

fn sweep(speeds: &[f64], directions: Value) -> Value {
    json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": speeds,
           "directions_deg": directions, "duration_s": 60.0})
}

/// Submits a job and waits for it to be done; returns its id.
fn run_job(s: &Service, job: &Value) -> i64 {
    let id = submit(&s.server, job)["id"].as_i64().expect("a job id");
    wait_done(&s.server, id, 300);
    id
}

fn get(s: &Service, path: &str) -> Value {
    let (status, _, body) = call("GET", &s.server.api(path), None);
    assert_eq!(status, 200, "GET {path}: {body}");
    body
}

// ------------------------------------------------------------------ the browser

/// `name` from `$var`, else from PATH; a missing browser fails the test (CI installs it).
fn program(name: &str, var: &str) -> PathBuf {
    let given = std::env::var_os(var).map(PathBuf::from);
    let mut candidates: Vec<PathBuf> = match given {
        Some(p) => vec![p],
        None => std::env::var_os("PATH")
            .iter()
            .flat_map(std::env::split_paths)
            .map(|dir| dir.join(name))
            .collect(),
    };
    candidates.retain(|p| p.is_file());
    candidates.into_iter().next().unwrap_or_else(|| {
        panic!(
            "`{name}` not found: the dashboard tests need Debian's chromium and \
                 chromium-driver (`apt-get install -y chromium chromium-driver`; tests/run.sh does), \
                 or ${var} pointing at it"
        )
    })
}

struct Browser {
    client: Client,
    /// chromedriver's URL and the session's id, for the calls fantoccini has no method for
    webdriver: String,
    session: String,
    _driver: Process,
    _profile: tempfile::TempDir,
}

/// The flags this machine needs: without the background-networking ones Chromium keeps trying
/// Google's hosts, which the closed network refuses.
const CHROMIUM_FLAGS: [&str; 8] = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
];

const WIDTH: u32 = 1366; // a laptop screen

impl Browser {
    async fn start() -> Browser {
        let chromium = program("chromium", "DPCAP_CHROMIUM");
        let driver = program("chromedriver", "DPCAP_CHROMEDRIVER");
        let port = free_port();
        let child = Command::new(&driver)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|e| panic!("{} starts: {e}", driver.display()));
        let driver = Process { child };
        let deadline = Instant::now() + Duration::from_secs(20);
        while TcpStream::connect(("127.0.0.1", port)).is_err() {
            assert!(Instant::now() < deadline, "chromedriver listens on {port}");
            std::thread::sleep(Duration::from_millis(50));
        }
        let profile = tempfile::tempdir().expect("a profile directory");
        let mut args: Vec<String> = CHROMIUM_FLAGS.iter().map(|s| s.to_string()).collect();
        args.push(format!("--user-data-dir={}", profile.path().display()));
        args.push(format!("--window-size={WIDTH},900"));
        let capabilities = json!({
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": chromium, "args": args},
            "goog:loggingPrefs": {"browser": "ALL"},
        });
        let webdriver = format!("http://127.0.0.1:{port}");
        let client = ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new())
            .capabilities(capabilities.as_object().cloned().unwrap_or_default())
            .connect(&webdriver)
            .await
            .expect("a WebDriver session with Chromium");
        let session = client
            .session_id()
            .await
            .expect("the session id")
            .expect("a session");
        Browser {
            client,
            webdriver,
            session,
            _driver: driver,
            _profile: profile,
        }
    }

    /// Loads `route` of the dashboard afresh and waits until the page says it is complete.
    async fn open(&self, base: &str, route: &str) {
        self.client.goto("about:blank").await.expect("about:blank");
        self.client
            .goto(&format!("{base}/#/{route}"))
            .await
            .expect("the dashboard loads");
        self.ready(route).await;
    }

    /// Waits for the view of `#/route` to be complete (app.js marks it `data-ready`).
    async fn ready(&self, route: &str) {
        let selector = format!(".view[data-ready][data-route=\"#/{route}\"]");
        self.until(
            &format!("#/{route} shown"),
            30,
            &format!("return !!document.querySelector('{selector}')"),
        )
        .await;
    }

    async fn js(&self, script: &str) -> Value {
        self.client
            .execute(script, vec![])
            .await
            .unwrap_or_else(|e| panic!("script fails: {e}\n{script}"))
    }

    /// Polls `script` (returning a boolean) until it is true.
    async fn until(&self, what: &str, seconds: u64, script: &str) {
        let deadline = Instant::now() + Duration::from_secs(seconds);
        loop {
            if self.js(script).await == json!(true) {
                return;
            }
            assert!(Instant::now() < deadline, "timed out waiting: {what}");
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
    }

    async fn find(&self, css: &str) -> fantoccini::elements::Element {
        self.client
            .wait()
            .at_most(Duration::from_secs(20))
            .for_element(Locator::Css(css))
            .await
            .unwrap_or_else(|e| panic!("no element {css}: {e}"))
    }

    /// The console's errors since the last call (console.error, uncaught exceptions, failed
    /// loads), from chromedriver's browser log.
    fn console_errors(&self) -> Vec<String> {
        let url = format!("{}/session/{}/se/log", self.webdriver, self.session);
        let response = agent()
            .post(&url)
            .header("content-type", "application/json")
            .send(json!({"type": "browser"}).to_string())
            .expect("chromedriver answers");
        let text = response.into_body().read_to_string().expect("the log");
        let log: Value = serde_json::from_str(&text).expect("the log is JSON");
        let entries = log["value"]
            .as_array()
            .unwrap_or_else(|| panic!("a browser log, got {log}"));
        entries
            .iter()
            .filter(|e| e["level"] == "SEVERE")
            .map(|e| e["message"].as_str().unwrap_or_default().to_string())
            .collect()
    }

    fn assert_no_console_errors(&self, page: &str) {
        let errors = self.console_errors();
        assert!(
            errors.is_empty(),
            "console errors on the {page} page: {errors:#?}"
        );
    }

    /// The whole page as a PNG, kept as a test artifact, and in docs/figures when
    /// `DPCAP_UPDATE_FIGURES` asks for it.
    async fn screenshot(&self, name: &str) {
        self.js("document.activeElement && document.activeElement.blur(); window.scrollTo(0, 0)")
            .await;
        // a window as tall as the page (the viewport is a little smaller than the window)
        let mut height = 900;
        for _ in 0..3 {
            let sizes = self
                .js("return [document.documentElement.scrollHeight, window.innerHeight]")
                .await;
            let (page, inner) = (
                sizes[0].as_i64().unwrap_or(900),
                sizes[1].as_i64().unwrap_or(900),
            );
            if page == inner {
                break;
            }
            height = (i64::from(height) + page - inner).clamp(600, 8000) as u32;
            self.client
                .set_window_size(WIDTH, height)
                .await
                .expect("the window resizes");
            // Plotly re-lays its plots out on resize: let it settle
            tokio::time::sleep(Duration::from_millis(500)).await;
        }
        let png = self.client.screenshot().await.expect("a screenshot");
        self.client
            .set_window_size(WIDTH, 900)
            .await
            .expect("the window resizes");
        let dir = artifact_dir();
        std::fs::create_dir_all(&dir).expect("the screenshot directory");
        std::fs::write(dir.join(format!("dashboard-{name}.png")), &png).expect("a screenshot file");
        if std::env::var_os("DPCAP_UPDATE_FIGURES").is_some() {
            let figure = workspace().join(format!("docs/figures/dashboard-{name}.png"));
            std::fs::write(&figure, &png).expect("a docs figure");
        }
    }

    /// Every form control has a label (or an aria-label): the keyboard and screen-reader check.
    async fn assert_labelled(&self, page: &str) {
        let unlabelled = self
            .js(
                "return [...document.querySelectorAll('main input, main select, main textarea')]
                   .filter(e => !e.labels.length && !e.getAttribute('aria-label'))
                   .map(e => e.outerHTML)",
            )
            .await;
        assert_eq!(
            unlabelled,
            json!([]),
            "form fields without a label on the {page} page"
        );
    }
}

impl Drop for Browser {
    /// Ends the session (and so Chromium) before chromedriver is killed.
    fn drop(&mut self) {
        let url = format!("{}/session/{}", self.webdriver, self.session);
        let _ = agent().delete(&url).call();
    }
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace")
        .to_path_buf()
}

fn artifact_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("DPCAP_SCREENSHOT_DIR") {
        return dir.into();
    }
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("dashboard-screenshots")
}

// ------------------------------------------------------------------ the tests

/// The traces of a Plotly graph div: [{name, theta, r, x, y}].
async fn traces(b: &Browser, id: &str) -> Vec<Value> {
    let v = b
        .js(&format!(
            "const d = document.getElementById('{id}');
             return d && d.data ? d.data.map(t => ({{name: t.name, theta: t.theta, r: t.r, x: t.x, y: t.y}})) : null"
        ))
        .await;
    v.as_array()
        .cloned()
        .unwrap_or_else(|| panic!("no Plotly graph #{id}"))
}

/// A JSON array as numbers: JavaScript hands 0.0 back as the integer 0, which `Value` tells apart.
fn numbers(v: &Value) -> Vec<Option<f64>> {
    v.as_array()
        .unwrap_or_else(|| panic!("an array, got {v}"))
        .iter()
        .map(Value::as_f64)
        .collect()
}

/// A polar trace holds the API's points first, then (0-180 deg of a symmetric vessel) their
/// mirror images 360 - d, then 0 deg again at 360 deg to close the curve.
fn assert_polar_trace(trace: &Value, directions: &[f64], limits: &Value) {
    let limits = numbers(limits);
    let mut theta: Vec<Option<f64>> = directions.iter().copied().map(Some).collect();
    let mut r = limits.clone();
    for (d, l) in directions.iter().zip(&limits).rev() {
        if *d > 0.0 && *d < 180.0 {
            theta.push(Some(360.0 - d));
            r.push(*l);
        }
    }
    theta.push(Some(360.0));
    r.push(limits[0]);
    assert_eq!(numbers(&trace["theta"]), theta, "{}", trace["name"]);
    assert_eq!(numbers(&trace["r"]), r, "{}", trace["name"]);
}

#[test]
fn a_sweeps_page_shows_the_apis_polar_its_cases_and_a_rerun_overlaid() {
    run(async {
        let s = service();
        let base = s.server.url.clone();
        let id = run_job(
            &s,
            &sweep(&[4.0, 8.0, 12.0], json!({"from": 0, "to": 180, "step": 45})),
        );
        // a stronger bow thruster, then the sweep rerun on it: something to compare
        let mut tug = get(&s, "vessels/tug-model")["vessel"].clone();
        tug["thrusters"][2]["max_thrust"] = json!(0.4);
        let (status, _, _) = call(
            "PUT",
            &s.server.api("vessels/tug-model"),
            Some(&tug.to_string()),
        );
        assert_eq!(status, 201);
        let rerun = dpcap_tests::service::rerun(&s.server, id)["id"]
            .as_i64()
            .expect("the rerun's id");
        wait_done(&s.server, rerun, 300);

        let b = Browser::start().await;
        b.open(&base, &format!("jobs/{id}")).await;
        let polar = get(&s, &format!("jobs/{id}/polar"));
        let directions: Vec<f64> =
            serde_json::from_value(polar["directions_deg"].clone()).expect("directions");
        assert_eq!(directions, [0.0, 45.0, 90.0, 135.0, 180.0]);
        let shown = traces(&b, "polar").await;
        assert_eq!(shown.len(), 3, "static, dynamic and Level 1: {shown:?}");
        assert_eq!(
            (
                shown[0]["name"].as_str(),
                shown[1]["name"].as_str(),
                shown[2]["name"].as_str()
            ),
            (
                Some("static limit"),
                Some("dynamic limit"),
                Some("DNV-ST-0111 Level 1 (2021, intact)")
            )
        );
        assert_polar_trace(&shown[0], &directions, &polar["static_limit_kn"]);
        assert_polar_trace(&shown[1], &directions, &polar["dynamic_limit_kn"]);
        assert_polar_trace(&shown[2], &directions, &polar["level1"]["limit_wind_kn"]);
        assert!(
            polar["dynamic_limit_kn"]
                .as_array()
                .is_some_and(|d| d.iter().all(Value::is_number)),
            "{polar}"
        );
        let note = b.find("#polar-note").await.text().await.expect("the note");
        assert!(
            note.contains("mirrored"),
            "the page says the half is mirrored: {note}"
        );
        let notation = polar["level1"]["notation"].as_str().expect("a notation");
        assert!(note.contains(notation), "the note gives {notation}: {note}");

        // the grid: one cell per case, coloured by its result
        let cases = get(&s, &format!("jobs/{id}/cases"));
        let cases = cases.as_array().expect("cases");
        let passed = cases.iter().filter(|c| c["passed"] == true).count();
        let cells = b.js("return [document.querySelectorAll('#case-grid td.pass').length, document.querySelectorAll('#case-grid td.fail').length]").await;
        assert_eq!(cells, json!([passed, cases.len() - passed]));
        assert_eq!(cases.len(), 15);

        // overlay the rerun: two more traces, its polar; and the difference table
        b.find("#compare-with")
            .await
            .select_by_value(&rerun.to_string())
            .await
            .expect("the rerun is offered");
        b.until("the overlay", 20, "const d = document.getElementById('polar'); return d.data.length === 5 && !!document.getElementById('compare-table')").await;
        let other = get(&s, &format!("jobs/{rerun}/polar"));
        let shown = traces(&b, "polar").await;
        assert_polar_trace(&shown[2], &directions, &other["static_limit_kn"]);
        assert_polar_trace(&shown[3], &directions, &other["dynamic_limit_kn"]);
        let links = b.js("return [...document.querySelectorAll('#downloads a, #compare a')].map(a => a.getAttribute('href'))").await;
        for want in [
            format!("/api/v1/jobs/{id}/polar"),
            format!("/api/v1/jobs/{id}/polar?format=csv"),
            format!("/api/v1/jobs/{id}/compare/{rerun}?format=csv"),
        ] {
            assert!(
                links.as_array().is_some_and(|l| l.contains(&json!(want))),
                "{want} in {links}"
            );
        }
        b.screenshot("sweep").await;
        b.assert_no_console_errors("sweep");
    });
}

#[test]
fn the_form_submits_jobs_that_appear_in_the_list_with_live_progress_to_100_percent() {
    run(async {
        // a server with a token: the page sends what is typed into its token field
        let s = service_with(&["--token", "dashboard-secret"]);
        let base = s.server.url.clone();
        let b = Browser::start().await;
        b.open(&base, "jobs").await;
        b.assert_labelled("jobs").await;
        let tab = char::from(fantoccini::key::Key::Tab).to_string();
        b.find("#token")
            .await
            .send_keys(&format!("dashboard-secret{tab}"))
            .await
            .expect("the token");
        for (field, value) in [
            ("#f-speeds", "4, 8"),
            ("#f-directions", "0:180:90"),
            ("#f-duration", "60"),
        ] {
            let input = b.find(field).await;
            input.clear().await.expect("clear");
            input.send_keys(value).await.expect("typing");
        }
        // submitted from the keyboard: Enter in a field
        b.find("#f-duration")
            .await
            .send_keys(&char::from(fantoccini::key::Key::Enter).to_string())
            .await
            .expect("Enter");
        let link = b.find("#submit-result a").await;
        let id: i64 = link
            .text()
            .await
            .expect("the link")
            .trim_start_matches("job ")
            .parse()
            .expect("a job id");
        let job = get(&s, &format!("jobs/{id}"));
        assert_eq!(job["request"]["speeds_kn"], json!([4.0, 8.0]), "{job}");
        assert_eq!(
            job["request"]["directions_deg"],
            json!({"from": 0.0, "to": 180.0, "step": 90.0})
        );
        assert_eq!(job["progress"]["total"], 6);

        // the row is there without a reload, and the event stream carries it to 100 %
        let row = format!("#job-{id}");
        b.find(&row).await;
        b.until("the sweep at 100 %", 300, &format!(
            "const r = document.querySelector('{row}'); return !!r && r.dataset.status === 'done' && r.querySelector('.progress-text').textContent.endsWith('(100 %)')"
        )).await;
        assert_eq!(get(&s, &format!("jobs/{id}"))["status"], "done");

        // a built-in scenario through the same form
        b.find("input[name=kind][value=scenario]")
            .await
            .click()
            .await
            .expect("the scenario kind");
        b.find("#f-scenario")
            .await
            .select_by_value("paper-joystick")
            .await
            .expect("a built-in");
        b.find("#submit-job").await.click().await.expect("submit");
        b.until("the scenario submitted", 20, &format!(
            "const a = document.querySelector('#submit-result a'); return !!a && a.textContent !== 'job {id}'"
        )).await;
        let scenario = id + 1;
        assert_eq!(
            get(&s, &format!("jobs/{scenario}"))["request"]["scenario"],
            "paper-joystick"
        );
        b.until("the scenario at 100 %", 300, &format!(
            "const r = document.querySelector('#job-{scenario}'); return !!r && r.dataset.status === 'done' && r.querySelector('.progress-text').textContent.endsWith('(100 %)')"
        )).await;
        b.screenshot("jobs").await;
        b.assert_no_console_errors("jobs");
    });
}

/// Every figure of a run page is drawn, each line over the whole series.
async fn assert_run_figures(b: &Browser, series: &Value, with_wind: bool, with_circle: bool) {
    let samples = series["t_s"].as_array().map_or(0, Vec::len);
    assert!(samples > 10, "a series: {samples} samples");
    let expected: [(&str, usize); 5] = [
        ("plot-forces", 6),  // X, Y, N requested and delivered
        ("plot-azimuth", 4), // two azimuths, commanded and actual
        ("plot-thrust", 6),  // three thrusters, commanded and delivered
        ("plot-voltage", 3), // three motors
        ("plot-displacements", 3),
    ];
    for (id, count) in expected {
        let shown = traces(b, id).await;
        assert_eq!(shown.len(), count, "{id}: {shown:?}");
        for t in &shown {
            assert_eq!(
                t["x"].as_array().map(Vec::len),
                Some(samples),
                "{id} {}",
                t["name"]
            );
        }
    }
    let forces = traces(b, "plot-forces").await;
    assert_eq!(numbers(&forces[0]["y"]), numbers(&series["tau_r_x_n"]));
    assert_eq!(numbers(&forces[1]["y"]), numbers(&series["tau_d_x_n"]));
    let path = traces(b, "plot-path").await;
    let midship = path
        .iter()
        .find(|t| t["name"] == "midship path")
        .expect("the path");
    assert_eq!(numbers(&midship["x"]), numbers(&series["y_m"]));
    assert_eq!(numbers(&midship["y"]), numbers(&series["x_m"]));
    for name in ["waterline at start", "waterline at end"] {
        assert!(path.iter().any(|t| t["name"] == name), "{name}");
    }
    let circle = path
        .iter()
        .any(|t| t["name"].as_str().is_some_and(|n| n.contains("0.7 Loa")));
    assert_eq!(circle, with_circle, "the 0.7 Loa circle");
    let wind = b.js("return !!document.getElementById('plot-wind')").await;
    assert_eq!(wind, json!(with_wind));
    if with_wind {
        let w = traces(b, "plot-wind").await;
        assert_eq!(w[0]["x"].as_array().map(Vec::len), Some(samples));
    }
    let titles = b.js("return ['plot-forces', 'plot-voltage', 'plot-path'].map(id => { const l = document.getElementById(id).layout; return [l.yaxis.title.text, l.xaxis.title.text]; })").await;
    assert_eq!(
        titles,
        json!([
            ["surge force X (N)", "time (s)"],
            ["armature voltage (V)", "time (s)"],
            ["x, north (m)", "y, east (m)"]
        ])
    );
}

#[test]
fn case_and_scenario_pages_draw_the_papers_time_series_figures() {
    run(async {
        let s = service();
        let base = s.server.url.clone();
        let sweep_id = run_job(&s, &sweep(&[8.0], json!([0.0, 90.0])));
        let scenario = run_job(
            &s,
            &json!({"kind": "scenario", "scenario": "paper-sk-160-8kn"}),
        );
        let b = Browser::start().await;

        // from the sweep's grid to a case, by its link
        b.open(&base, &format!("jobs/{sweep_id}")).await;
        let cases = get(&s, &format!("jobs/{sweep_id}/cases"));
        let case = cases[0]["case"].as_i64().expect("a case");
        b.find(&format!("#case-grid td[data-case=\"{case}\"] a"))
            .await
            .click()
            .await
            .expect("the case link");
        b.ready(&format!("jobs/{sweep_id}/cases/{case}")).await;
        let series = get(&s, &format!("jobs/{sweep_id}/cases/{case}/timeseries"));
        assert_run_figures(&b, &series, true, true).await;
        // wind in % of the case's mean
        let w = traces(&b, "plot-wind").await;
        let mean = cases[0]["speed_kn"].as_f64().expect("a speed") * 1852.0 / 3600.0;
        let first = series["wind_speed_mps"][0].as_f64().expect("wind") * 100.0 / mean;
        assert!((w[0]["y"][0].as_f64().expect("a sample") - first).abs() < 1e-9);
        b.screenshot("case").await;
        b.assert_no_console_errors("case");

        b.open(&base, &format!("jobs/{scenario}")).await;
        let series = get(&s, &format!("jobs/{scenario}/timeseries"));
        assert_run_figures(&b, &series, true, true).await;
        b.screenshot("scenario").await;
        b.assert_no_console_errors("scenario");
    });
}

#[test]
fn a_large_sweeps_page_lists_its_cases_by_pages_and_opens_one() {
    run(async {
        let s = service();
        let base = s.server.url.clone();
        // 2,100 short cases: more than the grid shows (12 s each: a series the figures can
        // check)
        let job = json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": {"from": 1, "to": 21, "step": 1},
                         "directions_deg": {"from": 0, "to": 99, "step": 1}, "duration_s": 12.0});
        let id = run_job(&s, &job);
        let b = Browser::start().await;
        b.open(&base, &format!("jobs/{id}")).await;
        let rows = "document.querySelectorAll('#cases-table tr[data-case]')";
        let first_is = |case: i64| {
            format!("return {rows}.length === 100 && {rows}[0].dataset.case === '{case}'")
        };
        b.until("the first page", 30, &first_is(0)).await;
        assert_eq!(
            b.js("return !!document.querySelector('#case-grid')").await,
            json!(false)
        );
        b.find("#cases-next").await.click().await.expect("next");
        b.until("the second page", 30, &first_is(100)).await;
        b.find("#cases-previous")
            .await
            .click()
            .await
            .expect("previous");
        b.until("the first page again", 30, &first_is(0)).await;
        b.find("#cases-next").await.click().await.expect("next");
        b.until("the second page again", 30, &first_is(100)).await;
        b.find("#cases-table tr[data-case=\"150\"] a")
            .await
            .click()
            .await
            .expect("the case link");
        b.ready(&format!("jobs/{id}/cases/150")).await;
        let series = get(&s, &format!("jobs/{id}/cases/150/timeseries"));
        assert_run_figures(&b, &series, true, true).await;
        b.screenshot("large-sweep-case").await;
        b.assert_no_console_errors("large sweep");
    });
}

#[test]
fn the_vessel_pages_list_edit_into_a_new_revision_and_rerun() {
    run(async {
        let s = service();
        let base = s.server.url.clone();
        let first = run_job(&s, &sweep(&[8.0], json!([0.0, 90.0])));
        let b = Browser::start().await;

        b.open(&base, "vessels").await;
        let names = b.js("return [...document.querySelectorAll('#vessels-table tbody a')].map(a => a.textContent)").await;
        assert_eq!(names, json!(["psv-80", "tug-model"]));
        b.screenshot("vessels").await;
        b.assert_no_console_errors("vessels");

        b.find("#vessels-table tbody a[href='#/vessels/tug-model']")
            .await
            .click()
            .await
            .expect("the vessel link");
        b.ready("vessels/tug-model").await;
        b.assert_labelled("vessel").await;
        let thrusters = b
            .js("return document.querySelectorAll('#thrusters-table tbody tr').length")
            .await;
        assert_eq!(thrusters, json!(3));
        // edit the definition as a user would in the text area: a stronger bow thruster
        b.js(
            "const t = document.getElementById('vessel-json'); const v = JSON.parse(t.value);
              v.thrusters[2].max_thrust = 0.4; t.value = JSON.stringify(v, null, 2);",
        )
        .await;
        b.find("#save-vessel").await.click().await.expect("save");
        b.ready("vessels/tug-model?revision=2").await;
        let stored = get(&s, "vessels/tug-model");
        assert_eq!(
            (
                stored["revision"].as_i64(),
                &stored["vessel"]["thrusters"][2]["max_thrust"]
            ),
            (Some(2), &json!(0.4))
        );
        let status = b
            .find("#status")
            .await
            .text()
            .await
            .expect("the status line");
        assert!(status.contains("revision 2"), "{status}");

        b.find("#rerun-vessel").await.click().await.expect("rerun");
        b.until(
            "the rerun's answer",
            20,
            "return !!document.querySelector('#rerun-result .ok')",
        )
        .await;
        let jobs = get(&s, "jobs");
        let rerun = jobs
            .as_array()
            .and_then(|l| l.iter().find(|j| j["rerun_of"] == first))
            .cloned();
        let rerun = rerun.unwrap_or_else(|| panic!("a rerun of job {first} in {jobs}"));
        assert_eq!(rerun["revision"], 2);
        let shown = b
            .find("#rerun-result")
            .await
            .text()
            .await
            .expect("the answer");
        assert!(shown.contains(&format!("job {}", rerun["id"])), "{shown}");
        b.until("the rerun among the vessel's jobs", 20, &format!(
            "return [...document.querySelectorAll('#vessel-jobs a')].some(a => a.textContent === 'job {}')",
            rerun["id"]
        ))
        .await;
        wait_done(&s.server, rerun["id"].as_i64().expect("an id"), 300);
        b.screenshot("vessel").await;
        b.assert_no_console_errors("vessel");
    });
}

/// The vessel page of psv-80 (DNV-ST-0111 Level 1, edition 2021 then 2016): its notation, the
/// DP-number and limiting-wind polars as the API's numbers, the per-direction table and the
/// report link, after a loading state while the server computes.
#[test]
fn the_vessel_page_of_a_level1_vessel_shows_its_notation_polars_and_table() {
    run(async {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let server = Server::start(
            SERVER,
            &dir.path().join("dpcap.sqlite"),
            &["--workers", "0"],
        );
        let base = server.url.clone();
        let b = Browser::start().await;
        b.open(&base, "vessels/psv-80").await;
        // the page is complete before the computation is: it says it is computing
        let state = b
            .js("return !!document.getElementById('level1-loading') || !!document.getElementById('level1-notation')")
            .await;
        assert_eq!(state, json!(true));
        b.until(
            "the Level 1 notation",
            120,
            "return !!document.getElementById('level1-notation')",
        )
        .await;
        let (status, _, report) =
            call("GET", &server.api("vessels/psv-80/level1?revision=1"), None);
        assert_eq!(status, 200, "{report}");
        let notation = b
            .find("#level1-notation")
            .await
            .text()
            .await
            .expect("the notation");
        assert_eq!(json!(notation), report["notation"]);
        assert_eq!(notation, "DP capability-L1(8, 6, 5, 3)");
        b.until(
            "the polars drawn",
            20,
            "return ['plot-level1-numbers', 'plot-level1-wind'].every(id => \
               document.querySelector(`#${id} svg.main-svg g.trace`))",
        )
        .await;
        let dp = traces(&b, "plot-level1-numbers").await;
        let names: Vec<&Value> = dp.iter().map(|t| &t["name"]).collect();
        assert_eq!(
            names,
            [
                &json!("intact"),
                &json!("SWBD 1 lost"),
                &json!("SWBD 2 lost"),
                &json!("worst case")
            ]
        );
        let first = |t: &Value| numbers(&t["r"])[..36].to_vec();
        assert_eq!(first(&dp[0]), numbers(&report["intact"]["dp_number"]));
        assert_eq!(first(&dp[3]), numbers(&report["worst_case"]["dp_number"]));
        let wind = traces(&b, "plot-level1-wind").await;
        assert_eq!(
            first(&wind[0]),
            numbers(&report["intact"]["limit_wind_mps"])
        );
        let rows = b
            .js("return document.querySelectorAll('#level1-table tbody tr').length")
            .await;
        assert_eq!(rows, json!(36));
        let head = b
            .js("return [...document.querySelectorAll('#level1-table thead th')].map(th => th.textContent)")
            .await;
        assert_eq!(
            head,
            json!([
                "from (deg)",
                "intact",
                "SWBD 1 lost",
                "SWBD 2 lost",
                "worst case",
                "worst group",
                "binding, intact",
                "binding, worst case"
            ])
        );
        let link = b
            .find("#level1-report")
            .await
            .attr("href")
            .await
            .expect("the link")
            .unwrap_or_default();
        assert!(
            link.ends_with("level1?revision=1&edition=2021&format=html"),
            "{link}"
        );
        let (status, kind, html) = call("GET", &format!("{base}{link}"), None);
        assert_eq!(status, 200);
        assert!(kind.starts_with("text/html"), "{kind}");
        assert!(
            html.as_str().is_some_and(|t| t.contains(&notation)),
            "the report has the notation"
        );
        b.assert_labelled("vessel psv-80").await;
        b.screenshot("vessel-level1").await;
        b.assert_no_console_errors("vessel psv-80");

        // the other edition
        b.js(
            "const s = document.getElementById('level1-edition'); s.value = '2016'; \
              s.dispatchEvent(new Event('change'))",
        )
        .await;
        b.until(
            "the 2016 result",
            120,
            "const n = document.getElementById('level1-notation'); \
             return !!n && n.parentElement.textContent.includes('edition 2016')",
        )
        .await;
        b.assert_no_console_errors("vessel psv-80, edition 2016");
    });
}

/// A Level 3 study's page: its notation beside Level 1's, the polars of Level 3 (intact and worst
/// case) beside Level 1 read back as the API's, a row per search; a failure search's page draws
/// the footprint with the failure instant marked on the track and on the time axes.
#[test]
fn a_level3_studys_page_shows_it_beside_level1_and_a_footprint_with_the_failure() {
    run(async {
        let s = service();
        let base = s.server.url.clone();
        let id = run_job(
            &s,
            &json!({"kind": "level3", "vessel": "psv-80", "options": {
                "directions_deg": [0.0, 90.0], "seeds": 1, "duration_s": 900.0,
                "failures": true, "failure_at_s": 300.0}}),
        );
        let doc = get(&s, &format!("jobs/{id}/level3"));
        let b = Browser::start().await;
        b.open(&base, &format!("jobs/{id}")).await;
        let shown = b.find("#level3-notation").await.text().await.expect("text");
        assert_eq!(json!(shown), doc["report"]["notation"]);
        let l1 = b.find("#level1-notation").await.text().await.expect("text");
        assert_eq!(json!(l1), doc["level1"]["notation"]);
        b.until(
            "the Level 3 polars drawn",
            20,
            "return ['plot-level3-numbers', 'plot-level3-wind'].every(id => \
               document.querySelector(`#${id} svg.main-svg g.trace`))",
        )
        .await;
        let dp = traces(&b, "plot-level3-numbers").await;
        let names: Vec<&Value> = dp.iter().map(|t| &t["name"]).collect();
        assert_eq!(
            names,
            [
                &json!("Level 3 intact"),
                &json!("Level 3 worst case"),
                &json!("Level 1 intact")
            ]
        );
        let first = |t: &Value| numbers(&t["r"])[..2].to_vec();
        let report = &doc["report"];
        assert_eq!(first(&dp[0]), numbers(&report["intact"]["dp_number"]));
        assert_eq!(first(&dp[1]), numbers(&report["worst_case"]["dp_number"]));
        assert_eq!(first(&dp[2]), numbers(&doc["level1"]["dp_number"]));
        let wind = traces(&b, "plot-level3-wind").await;
        assert_eq!(
            first(&wind[1]),
            numbers(&report["worst_case"]["limit_wind_mps"])
        );
        let rows = b
            .js("return document.querySelectorAll('#searches-table tbody tr').length")
            .await;
        assert_eq!(rows, json!(6), "2 directions x (intact + 2 groups)");
        b.screenshot("level3").await;
        b.assert_no_console_errors("Level 3 study");

        // the beam search without SWBD 1: its footprint
        let search = doc["searches"]
            .as_array()
            .unwrap()
            .iter()
            .find(|x| x["condition"] == "SWBD 1" && x["direction_deg"] == 90.0)
            .cloned()
            .expect("the SWBD 1 beam search");
        let case = search["case"].as_i64().unwrap();
        b.open(&base, &format!("jobs/{id}/cases/{case}")).await;
        b.until(
            "the footprint drawn",
            20,
            "return ['plot-footprint', 'plot-deviations', 'plot-footprint-thrust'].every(id => \
               document.querySelector(`#${id} svg.main-svg g.trace`))",
        )
        .await;
        let path = traces(&b, "plot-footprint").await;
        let marker = path
            .iter()
            .find(|t| t["name"] == "SWBD 1 lost (300 s)")
            .unwrap_or_else(|| panic!("the failure marked on the track: {path:?}"));
        let series = get(&s, &format!("jobs/{id}/cases/{case}/timeseries"));
        let t = numbers(&series["t_s"]);
        let at = t.iter().position(|v| v.unwrap() >= 300.0).unwrap();
        assert_eq!(numbers(&marker["x"]), [series["y_m"][at].as_f64()]);
        assert_eq!(numbers(&marker["y"]), [series["x_m"][at].as_f64()]);
        let instant = b
            .js("return document.getElementById('plot-deviations').layout.shapes.map(s => s.x0)")
            .await;
        assert_eq!(
            numbers(&instant),
            [Some(300.0)],
            "the failure instant on the time axis"
        );
        b.screenshot("level3-footprint").await;
        b.assert_no_console_errors("Level 3 search");
    });
}

/// An operability question's page: the rose of workable shares per heading (intact and worst
/// case), the month x heading heat map and the best heading's weather-window curve read back as
/// the API's answer, the best heading's shares and the weather data's credit (MET Norway)
/// beside them and in the figures' captions.
#[test]
fn an_operability_page_draws_the_rose_the_month_map_and_the_window_curve_with_the_credit() {
    run(async {
        let s = service();
        let base = s.server.url.clone();
        let (status, stored) = dpcap_tests::service::upload_hindcast(
            &s.server,
            "?name=gale.csv",
            &dpcap_tests::service::hindcast_text(None),
        );
        assert_eq!(status, 201, "{stored}");
        let id = run_job(
            &s,
            &json!({"kind": "operability", "vessel": "psv-80", "hindcast": stored["id"],
                "options": {"headings_deg": {"from": 0.0, "to": 330.0, "step": 30.0}, "failures": true}}),
        );
        let doc = get(&s, &format!("jobs/{id}/operability"));
        let b = Browser::start().await;
        b.open(&base, &format!("jobs/{id}")).await;
        b.until(
            "the operability plots drawn",
            20,
            "return ['plot-operability-rose', 'plot-operability-months'].every(id => \
               document.querySelector(`#${id} svg.main-svg g.trace`) || \
               document.querySelector(`#${id} svg.main-svg g.hm`))",
        )
        .await;
        let rose = traces(&b, "plot-operability-rose").await;
        let names: Vec<&Value> = rose.iter().map(|t| &t["name"]).collect();
        assert_eq!(names, [&json!("intact"), &json!("worst case")]);
        let percent = |v: &Value| -> Vec<Option<f64>> {
            numbers(v).iter().map(|x| x.map(|x| 100.0 * x)).collect()
        };
        let twelve = |t: &Value| numbers(&t["r"])[..12].to_vec();
        assert_eq!(twelve(&rose[0]), percent(&doc["intact"]["workable_share"]));
        assert_eq!(
            twelve(&rose[1]),
            percent(&doc["worst_case"]["workable_share"])
        );
        // January's row of the heat map is the worst case's January per heading
        let january = b
            .js("return document.getElementById('plot-operability-months').data[0].z[0]")
            .await;
        let expected: Vec<Option<f64>> = doc["worst_case"]["by_month"]
            .as_array()
            .unwrap()
            .iter()
            .map(|h| h[0].as_f64().map(|x| 100.0 * x))
            .collect();
        assert_eq!(numbers(&january), expected);
        // the weather-window curve: start share (%) against the window's length (h)
        let curve = traces(&b, "plot-operability-windows").await;
        let names: Vec<&Value> = curve.iter().map(|t| &t["name"]).collect();
        assert_eq!(names, [&json!("intact"), &json!("worst case")]);
        for (trace, case) in curve.iter().zip(["intact", "worst_case"]) {
            let windows = doc["best_heading"][case]["window_curve"]
                .as_array()
                .expect("a window curve");
            assert_eq!(windows.len(), 10, "{case}");
            let field = |f: &str, scale: f64| -> Vec<Option<f64>> {
                windows
                    .iter()
                    .map(|w| w[f].as_f64().map(|x| scale * x))
                    .collect()
            };
            assert_eq!(numbers(&trace["x"]), field("duration_h", 1.0), "{case}");
            assert_eq!(numbers(&trace["y"]), field("start_share", 100.0), "{case}");
        }
        let title = b
            .js("return document.getElementById('plot-operability-windows').layout.title.text")
            .await;
        assert!(
            title.as_str().is_some_and(|t| t.contains("MET Norway")),
            "{title}"
        );
        let credit = b
            .find("#operability-credit")
            .await
            .text()
            .await
            .expect("text");
        assert!(credit.contains("MET Norway"), "{credit}");
        let best = b
            .find("#operability-best")
            .await
            .text()
            .await
            .expect("text");
        assert!(best.contains("after the worst single failure"), "{best}");
        b.screenshot("operability").await;
        b.assert_no_console_errors("operability");

        // a built-in site's answer: the rose of its scatter, no months and no windows, its
        // citation named
        let site = run_job(
            &s,
            &json!({"kind": "operability", "vessel": "psv-80", "site": "north-atlantic",
                "options": {"headings_deg": {"from": 0.0, "to": 330.0, "step": 30.0}, "failures": true}}),
        );
        let doc = get(&s, &format!("jobs/{site}/operability"));
        b.open(&base, &format!("jobs/{site}")).await;
        b.until(
            "the site's rose drawn",
            20,
            "const d = document.getElementById('plot-operability-rose'); \
             return !!(d && d.data && d.data.length > 0 && document.getElementById('operability-best'))",
        )
        .await;
        let rose = traces(&b, "plot-operability-rose").await;
        assert_eq!(twelve(&rose[0]), percent(&doc["intact"]["workable_share"]));
        let page = b.js("return document.body.innerText").await;
        let text = page.as_str().unwrap_or_default();
        assert!(
            text.contains("No month map") && text.contains("No weather windows"),
            "{text}"
        );
        assert!(text.contains("Bales (1983)"), "{text}");
        assert!(text.contains("built-in site north-atlantic"), "{text}");
        b.assert_no_console_errors("operability at a site");
    });
}

/// The vessel page's weather-state and site panels for psv-80: the utilisation polar (intact,
/// worst case, then each group lost when asked) and the Level 2-Site limiting-wind polar (intact,
/// worst case) read back as the API's answers, and drawn anew when the form changes.
#[test]
fn the_vessel_page_draws_the_utilisation_and_site_limit_polars() {
    run(async {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let server = Server::start(
            SERVER,
            &dir.path().join("dpcap.sqlite"),
            &["--workers", "0"],
        );
        let base = server.url.clone();
        let api = |path: &str| {
            let (status, _, body) = call("GET", &server.api(path), None);
            assert_eq!(status, 200, "GET {path}: {body}");
            body
        };
        let b = Browser::start().await;
        b.open(&base, "vessels/psv-80").await;
        b.until(
            "the utilisation and site polars drawn",
            60,
            "return ['plot-utilisation', 'plot-site-limits'].every(id => \
               document.querySelector(`#${id} svg.main-svg g.trace`))",
        )
        .await;

        // the form's defaults: 20 m/s from 90 deg, Hs 4 m, Tp 8 s, 0.5 m/s current
        let doc = api(
            "vessels/psv-80/utilisation?revision=1&wind_mps=20&wind_from_deg=90&hs_m=4&tp_s=8\
             &current_mps=0.5&headings=0:350:10&failures=true",
        );
        let percent = |e: &Value| -> Vec<Option<f64>> {
            e["headings"]
                .as_array()
                .expect("headings")
                .iter()
                .map(|h| h["utilisation"].as_f64().map(|u| 100.0 * u))
                .collect()
        };
        let first = |t: &Value, key: &str| numbers(&t[key])[..36].to_vec();
        let polar = traces(&b, "plot-utilisation").await;
        let names: Vec<&Value> = polar.iter().map(|t| &t["name"]).collect();
        assert_eq!(
            names,
            [
                &json!("intact"),
                &json!("worst case"),
                &json!("limit (100 %)")
            ]
        );
        assert_eq!(first(&polar[0], "r"), percent(&doc["intact"]));
        let worst: Vec<Option<f64>> = (0..36)
            .map(|k| {
                let each: Vec<Option<f64>> = doc["failures"]
                    .as_array()
                    .expect("failures")
                    .iter()
                    .map(|f| percent(f)[k])
                    .collect();
                each.iter()
                    .copied()
                    .collect::<Option<Vec<f64>>>()
                    .map(|v| v.into_iter().fold(f64::MIN, f64::max))
            })
            .collect();
        assert_eq!(first(&polar[1], "r"), worst);
        assert!(
            worst.iter().flatten().count() > 0,
            "the worst case has data"
        );
        let best = b
            .find("#utilisation-best")
            .await
            .text()
            .await
            .expect("text");
        let heading = doc["intact"]["best_heading_deg"]
            .as_f64()
            .expect("a best heading");
        assert!(
            best.starts_with(&format!("Best heading intact: {heading:.0}°")),
            "{best}"
        );

        // each group lost too
        b.js(
            "const c = document.getElementById('util-each'); c.checked = true; \
              c.dispatchEvent(new Event('change'))",
        )
        .await;
        b.until(
            "each group's trace",
            30,
            "const d = document.getElementById('plot-utilisation'); \
             return !!d && !!d.data && d.data.length === 5",
        )
        .await;
        let polar = traces(&b, "plot-utilisation").await;
        assert_eq!(polar[2]["name"], "SWBD 1 lost");
        assert_eq!(first(&polar[2], "r"), percent(&doc["failures"][0]));
        assert_eq!(polar[3]["name"], "SWBD 2 lost");

        // the site polar at Table 2-1, then with the waves 90 deg off the wind
        let site = |query: &str| {
            api(&format!(
                "vessels/psv-80/site-limits?revision=1&directions=0:350:10{query}&failures=true"
            ))
        };
        let assert_site = |polar: &[Value], doc: &Value| {
            let names: Vec<&Value> = polar.iter().map(|t| &t["name"]).collect();
            assert_eq!(names, [&json!("intact"), &json!("worst case")]);
            assert_eq!(first(&polar[0], "r"), numbers(&doc["intact"]));
            assert_eq!(
                first(&polar[1], "r"),
                numbers(&doc["worst_case"]["limit_wind_mps"])
            );
            assert_eq!(first(&polar[0], "theta"), numbers(&doc["directions_deg"]));
        };
        let table = site("&waves_offset_deg=0&current_offset_deg=0");
        assert_site(&traces(&b, "plot-site-limits").await, &table);
        b.js(
            "document.getElementById('site-waves-offset').value = '90'; \
              document.getElementById('site-limits-submit').click()",
        )
        .await;
        b.until(
            "the site polar with the waves off the wind",
            30,
            "const d = document.getElementById('plot-site-limits'); \
             return !!d && !!d.layout && d.layout.title.text.includes('waves 90°')",
        )
        .await;
        let offset = site("&waves_offset_deg=90&current_offset_deg=0");
        assert_ne!(offset["intact"], table["intact"], "the offset counts");
        assert_site(&traces(&b, "plot-site-limits").await, &offset);
        let link = b
            .find("#site-limits-csv")
            .await
            .attr("href")
            .await
            .expect("the link")
            .unwrap_or_default();
        let (status, kind, csv) = call("GET", &format!("{base}{link}"), None);
        assert_eq!((status, kind.as_str()), (200, "text/csv"));
        assert!(
            csv.as_str()
                .is_some_and(|t| t.starts_with("direction_deg,intact_limit_wind_mps")),
            "{csv}"
        );
        b.assert_labelled("vessel psv-80 with the site panels")
            .await;
        b.screenshot("vessel-site").await;
        b.assert_no_console_errors("vessel psv-80 with the site panels");
    });
}

/// A study variant's page once its polars are drawn: its notation and its limiting-wind traces.
async fn open_variant(b: &Browser, base: &str, job: i64, k: usize) -> (String, Vec<Value>) {
    b.open(base, &format!("jobs/{job}/variants/{k}")).await;
    b.until(
        "the variant's polars drawn",
        20,
        "const d = document.getElementById('plot-variant-wind'); return !!(d && d.data)",
    )
    .await;
    let notation = b
        .find("#variant-notation")
        .await
        .text()
        .await
        .expect("text");
    (notation, traces(b, "plot-variant-wind").await)
}

/// A design study's pages: a two-axis study draws its heat map (the API's figure per cell) and
/// its Pareto front (the API's front), lists its variants, and a variant opens its own Level 1
/// polars; a one-axis study draws the DP numbers against the axis with the target's line, and a
/// tornado design its bars.
#[test]
fn a_studys_page_draws_the_heat_map_pareto_front_axis_and_tornado_and_opens_a_variant() {
    run(async {
        let s = service();
        let base = s.server.url.clone();
        let bt = json!({"path": "thrusters.BT1.power_kw", "values": [600.0, 900.0, 1200.0]});
        let id = run_job(
            &s,
            &json!({"kind": "study", "vessel": "psv-80",
                "axes": [bt, {"path": "thrusters.AZ1.power_kw", "values": [1600.0, 2400.0]}],
                "links": [{"path": "thrusters.BT2.power_kw", "follows": "thrusters.BT1.power_kw"}],
                "target": "L1(0, 0, NA, 4)"}),
        );
        let doc = get(&s, &format!("jobs/{id}/study"));
        let b = Browser::start().await;
        b.open(&base, &format!("jobs/{id}")).await;
        b.until(
            "the study's heat map and front drawn",
            20,
            "return ['plot-study-heatmap', 'plot-study-pareto'].every(id => \
               document.getElementById(id) && document.getElementById(id).data) && \
               !!document.getElementById('study-table')",
        )
        .await;
        // the heat map's cells are each variant's worst case mean limiting wind
        let z = b
            .js("return document.getElementById('plot-study-heatmap').data[0].z")
            .await;
        let mean = |v: &Value| {
            let w = numbers(&v["level1"]["worst_case"]["limit_wind_mps"]);
            w.iter().flatten().sum::<f64>() / w.len() as f64
        };
        let variants = doc["variants"].as_array().unwrap();
        // variant k = 2 i + j: BT power i (x), azimuth power j (y)
        for (k, v) in variants.iter().enumerate() {
            let cell = z[k % 2][k / 2].as_f64().unwrap();
            assert!((cell - mean(v)).abs() < 1e-9, "variant {k}: {cell}");
        }
        let pareto = traces(&b, "plot-study-pareto").await;
        let front = b
            .js("return document.getElementById('plot-study-pareto').data[1].customdata")
            .await;
        assert_eq!(front, doc["pareto"]);
        assert_eq!(pareto[1]["name"], "Pareto front");
        assert!(
            b.js("return !document.getElementById('plot-study-axis')")
                .await
                == json!(true)
        );
        let rows = b
            .js("return document.querySelectorAll('#study-table tbody tr').length")
            .await;
        assert_eq!(rows, json!(6));
        let least = b
            .find("#study-least-power")
            .await
            .text()
            .await
            .expect("text");
        assert!(least.contains("kW"), "{least}");
        b.screenshot("study").await;
        b.assert_no_console_errors("study");

        // a variant's own Level 1 page
        let (notation, wind) = open_variant(&b, &base, id, 3).await;
        assert_eq!(
            notation,
            doc["variants"][3]["level1"]["notation"].as_str().unwrap()
        );
        assert_eq!(wind[0]["name"], "intact");
        b.assert_no_console_errors("variant");

        // one axis: the DP numbers against it and the target's D; a tornado's bars
        let one = run_job(
            &s,
            &json!({"kind": "study", "vessel": "psv-80", "axes": [bt], "target": "L1(0, 0, NA, 4)"}),
        );
        b.open(&base, &format!("jobs/{one}")).await;
        b.until(
            "the axis chart drawn",
            20,
            "const d = document.getElementById('plot-study-axis'); return !!(d && d.data)",
        )
        .await;
        let axis = traces(&b, "plot-study-axis").await;
        let names: Vec<&str> = axis.iter().filter_map(|t| t["name"].as_str()).collect();
        assert_eq!(names, ["A", "B", "C", "D", "target D ≥ 4"]);
        assert_eq!(
            numbers(&axis[0]["x"]),
            [Some(600.0), Some(900.0), Some(1200.0)]
        );
        let tornado = run_job(
            &s,
            &json!({"kind": "study", "vessel": "psv-80", "design": "tornado",
                "axes": [bt, {"path": "wind.lateral_area", "values": [500.0, 900.0]}]}),
        );
        let t = get(&s, &format!("jobs/{tornado}/study"));
        b.open(&base, &format!("jobs/{tornado}")).await;
        b.until(
            "the tornado drawn",
            20,
            "const d = document.getElementById('plot-study-tornado'); return !!(d && d.data)",
        )
        .await;
        let bars = traces(&b, "plot-study-tornado").await;
        // the widest bar on top: plotly draws the last category highest
        let paths: Vec<String> = t["tornado"]["bars"]
            .as_array()
            .unwrap()
            .iter()
            .rev()
            .map(|b| b["path"].as_str().unwrap().to_string())
            .collect();
        assert_eq!(bars[0]["y"], json!(paths));
        b.screenshot("study-tornado").await;
        b.assert_no_console_errors("tornado");

        // a Level 3 study's variant opens its own Level 3 polars
        let level3 = run_job(
            &s,
            &json!({"kind": "study", "vessel": "psv-80", "objective": "level3",
                "level3": {"directions_deg": [0.0, 90.0], "seeds": 1, "duration_s": 1200.0},
                "axes": [{"path": "thrusters.BT1.power_kw", "values": [600.0, 900.0]}]}),
        );
        let l3 = get(&s, &format!("jobs/{level3}/study"));
        let (shown, wind) = open_variant(&b, &base, level3, 1).await;
        assert_eq!(
            shown,
            l3["variants"][1]["level3"]["notation"].as_str().unwrap()
        );
        assert_eq!(
            numbers(&wind[0]["r"])[..2],
            numbers(&l3["variants"][1]["level3"]["intact"]["limit_wind_mps"])[..]
        );
        b.assert_no_console_errors("level3 variant");

        // an operability study: the share against the axis, and a variant's shares per heading
        let site = run_job(
            &s,
            &json!({"kind": "study", "vessel": "psv-80", "objective": "operability",
                "site": "north-atlantic", "headings_deg": {"from": 0.0, "to": 330.0, "step": 30.0},
                "axes": [{"path": "thrusters.BT1.power_kw", "values": [600.0, 900.0]}]}),
        );
        let o = get(&s, &format!("jobs/{site}/study"));
        b.open(&base, &format!("jobs/{site}")).await;
        b.until(
            "the share against the axis drawn",
            20,
            "const d = document.getElementById('plot-study-axis'); return !!(d && d.data)",
        )
        .await;
        let axis = traces(&b, "plot-study-axis").await;
        let shares: Vec<Option<f64>> = o["variants"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v["operability"]["intact"]["best_heading"].as_f64())
            .collect();
        assert_eq!(numbers(&axis[0]["y"]), shares);
        // the variants table reads each objective's answer, not Level 1's
        let answer = b
            .js("return document.querySelector('#study-table tbody tr td:nth-child(4)').textContent")
            .await;
        let first = 100.0 * shares[0].unwrap();
        assert_eq!(answer, json!(format!("{first:.1} % workable")), "{answer}");
        b.open(&base, &format!("jobs/{site}/variants/1")).await;
        b.until(
            "the variant's shares drawn",
            20,
            "const d = document.getElementById('plot-variant-shares'); return !!(d && d.data)",
        )
        .await;
        let rose = traces(&b, "plot-variant-shares").await;
        let per_heading: Vec<Option<f64>> =
            numbers(&o["variants"][1]["operability"]["intact"]["per_heading"])
                .into_iter()
                .map(|x| x.map(|x| 100.0 * x))
                .collect();
        assert_eq!(numbers(&rose[0]["r"])[..12], per_heading[..]);
        b.assert_no_console_errors("operability variant");
    });
}
