//! The OpenAPI document is exact: schemathesis (PyPI) drives a live `dpcap-server` from its own
//! `/api/openapi.json` with all its checks and its stateful phase, and finds no failure, against
//! a server with a token (the bearer scheme exercised) and against one without (whose document
//! declares no scheme: its mutating calls need none). Each has one embedded worker, and finished
//! sweep and scenario jobs exist before the run, so result endpoints answer with data.

use std::process::Command;

use dpcap_tests::service::{Server, call_with, wait_done};
use serde_json::json;

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");
const CONFIG: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/schemathesis/schemathesis.toml"
);
const TOKEN: &str = "conformance-token";
/// The schemathesis version the suite pins (tests/run.sh installs it).
const PINNED: &str = "4.32.5";

/// The `st` executable: `$DPCAP_SCHEMATHESIS` (set by tests/run.sh), else `st` on the PATH.
fn schemathesis() -> String {
    let st = std::env::var("DPCAP_SCHEMATHESIS").unwrap_or_else(|_| "st".to_string());
    let version = Command::new(&st).arg("--version").output();
    match version {
        Ok(out) if out.status.success() => st,
        _ => panic!(
            "schemathesis ({st}) is not installed: run the suite with `bash tests/run.sh`, which \
             installs it, or `python3 -m pip install schemathesis=={PINNED}`"
        ),
    }
}

fn submit(server: &Server, token: Option<&str>, job: serde_json::Value) -> i64 {
    let (status, _, accepted) =
        call_with("POST", &server.api("jobs"), Some(&job.to_string()), token);
    assert_eq!(status, 202, "{accepted}");
    accepted["id"].as_i64().expect("a job id")
}

#[test]
fn schemathesis_finds_the_api_exactly_as_documented() {
    let st = schemathesis();
    for token in [Some(TOKEN), None] {
        conforms(&st, token);
    }
}

/// schemathesis against a fresh server started with `token` (or without one).
fn conforms(st: &str, token: Option<&str>) {
    let dir = tempfile::tempdir().unwrap();
    let mut args = vec!["--workers", "1"];
    args.extend(token.iter().flat_map(|t| ["--token", *t]));
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &args);
    let (_, _, doc) = call_with(
        "GET",
        &format!("{}/api/openapi.json", server.url),
        None,
        None,
    );
    assert_eq!(
        doc["components"].get("securitySchemes").is_some(),
        token.is_some(),
        "the document declares the bearer scheme exactly when the server has a token"
    );
    let sweep = submit(
        &server,
        token,
        json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6, 9],
               "directions_deg": [0, 90], "duration_s": 20}),
    );
    let scenario = submit(
        &server,
        token,
        json!({"kind": "scenario", "scenario": "paper-joystick"}),
    );
    wait_done(&server, sweep, 300);
    wait_done(&server, scenario, 300);

    // every check is on by default; `--checks all` would override the per-operation exceptions
    // of the config file
    let mut run = Command::new(st);
    run.current_dir(dir.path())
        .args(["--config-file", CONFIG, "--no-color", "run"])
        .arg(format!("{}/api/openapi.json", server.url));
    if let Some(t) = token {
        run.args(["-H", &format!("Authorization: Bearer {t}")]);
    }
    let out = run.output().expect("schemathesis runs");
    let report = format!(
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let with = if token.is_some() { "with" } else { "without" };
    println!("schemathesis against a server {with} a token:\n{report}");
    assert!(
        out.status.success(),
        "schemathesis found the API unlike its document (a server {with} a token):\n{report}"
    );
    assert!(
        report.contains("No issues found") || report.contains("passed"),
        "{report}"
    );
}
