//! The `dpcap` binary as a user runs it: real process, real files.

use std::process::{Command, Output};

use dpcap_shared::Vessel;
use serde_json::Value;

fn dpcap(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dpcap"))
        .args(args)
        .output()
        .expect("dpcap runs")
}

fn stdout_json(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

fn assert_clean_failure(out: &Output, needle: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(!out.status.success(), "expected failure, got {stdout}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        stderr.contains(needle) || stdout.contains(needle),
        "missing '{needle}' in: {stderr}{stdout}"
    );
}

#[test]
fn vessel_show_prints_the_whole_vessel_as_json() {
    let doc = stdout_json(&dpcap(&["vessel", "show", "tug-model", "--format", "json"]));
    let shown: Vessel = serde_json::from_value(doc).unwrap();
    assert_eq!(shown, Vessel::builtin("tug-model").unwrap());
}

#[test]
fn vessel_check_reports_every_error_and_exits_1() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("tug.toml");
    std::fs::write(&good, Vessel::builtin_source("tug-model").unwrap()).unwrap();
    let out = dpcap(&["vessel", "check", good.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );

    let bad = dir.path().join("bad.toml");
    let text = Vessel::builtin_source("tug-model")
        .unwrap()
        .replace(
            "x = -0.38\ny = 0.075\ndiameter = 0.045",
            "x = -0.38\ny = 0.075\ndiameter = -0.05",
        )
        .replace("mass = 11.9", "mass = nan");
    std::fs::write(&bad, text).unwrap();
    let out = dpcap(&["vessel", "check", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(
        report.contains("thrusters[1].diameter: must be > 0, got -0.05"),
        "{report}"
    );
    assert!(
        report.contains("hull.mass: must be a finite number, got NaN"),
        "{report}"
    );

    let broken = dir.path().join("broken.toml");
    std::fs::write(&broken, "name = \"x\"\n[hull\n").unwrap();
    assert_eq!(
        dpcap(&["vessel", "check", broken.to_str().unwrap()])
            .status
            .code(),
        Some(1)
    );
    let missing = dpcap(&["vessel", "check", "/no/such/file.toml"]);
    assert_eq!(missing.status.code(), Some(1));
}

#[test]
fn allocate_prints_the_contracted_json() {
    let doc = stdout_json(&dpcap(&[
        "allocate",
        "--vessel",
        "tug-model",
        "--tau",
        "0.4,-0.25,0.06",
        "--format",
        "json",
    ]));
    let thrusters = doc["thrusters"].as_array().unwrap();
    assert_eq!(thrusters.len(), 3);
    for t in thrusters {
        for field in ["name", "thrust_n", "angle_deg", "fx_n", "fy_n"] {
            assert!(!t[field].is_null(), "missing {field} in {t}");
        }
    }
    let delivered: Vec<f64> = doc["delivered"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    for (d, want) in delivered.iter().zip([0.4, -0.25, 0.06]) {
        assert!((d - want).abs() < 1e-9);
    }
    assert_eq!(doc["saturated"], Value::Bool(false));
    assert!(doc["objective"].as_f64().unwrap() > 0.0);
    // far beyond capability: saturated, and still a clean answer
    let doc = stdout_json(&dpcap(&["allocate", "--tau", "5,0,0", "--format", "json"]));
    assert_eq!(doc["saturated"], Value::Bool(true));
}

#[test]
fn static_polar_json_csv_and_svg() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("polar.svg");
    let doc = stdout_json(&dpcap(&[
        "static",
        "--vessel",
        "tug-model",
        "--directions",
        "0:350:10",
        "--format",
        "json",
        "--plot",
        svg.to_str().unwrap(),
    ]));
    assert_eq!(doc["vessel"], "tug-model");
    let dirs = doc["directions_deg"].as_array().unwrap();
    let kn = doc["limit_wind_kn"].as_array().unwrap();
    let mps = doc["limit_wind_mps"].as_array().unwrap();
    assert_eq!((dirs.len(), kn.len(), mps.len()), (36, 36, 36));
    for i in 1..36 {
        let (a, b) = (kn[i].as_f64().unwrap(), kn[36 - i].as_f64().unwrap());
        assert!((a - b).abs() <= 1e-9 * a);
    }
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(
        plot.starts_with("<svg")
            && plot.contains("Static DP capability")
            && plot.contains("90°")
            && plot.contains("kn")
    );
    assert!(plot.contains("<polyline"), "the polar is drawn");

    let out = dpcap(&["static", "--directions", "0,45,90", "--format", "csv"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "direction_deg,limit_wind_kn,limit_wind_mps");
    assert_eq!(lines.len(), 4);
    let table = dpcap(&[
        "static",
        "--format",
        "table",
        "--current-and-waves",
        "--dynamic-allowance",
        "1.25",
    ]);
    assert!(table.status.success());
}

#[test]
fn bad_arguments_fail_cleanly() {
    assert_clean_failure(
        &dpcap(&["static", "--vessel", "no-such-boat"]),
        "unknown vessel 'no-such-boat'",
    );
    assert_clean_failure(
        &dpcap(&["static", "--directions", "0:350:0"]),
        "--directions: step must be > 0",
    );
    assert_clean_failure(&dpcap(&["static", "--directions", "a,b"]), "--directions");
    assert_clean_failure(
        &dpcap(&["static", "--dynamic-allowance", "nan"]),
        "dynamic_allowance",
    );
    assert_clean_failure(&dpcap(&["allocate", "--tau", "1,2"]), "--tau");
    assert_clean_failure(&dpcap(&["allocate", "--tau", "1,nan,2"]), "--tau");
    assert_clean_failure(&dpcap(&["static", "--format", "xml"]), "xml");
    assert_clean_failure(&dpcap(&["vessel", "show", "nope"]), "unknown vessel 'nope'");
}
