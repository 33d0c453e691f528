//! The `dpcap` binary as a user runs it: real process, real files.

use std::process::{Command, Output};

use dpcap_shared::Vessel;
use serde_json::{Value, json};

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

#[test]
fn simulate_writes_summary_time_series_and_the_papers_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let plots = dir.path().join("plots");
    let o = dpcap(&[
        "simulate",
        "--scenario",
        "paper-sk-160-8kn",
        "--out",
        out.to_str().unwrap(),
        "--format",
        "json",
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["scenario"], "paper-sk-160-8kn");
    assert_eq!(summary["summary"]["passed"], Value::Bool(true));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for channel in [
        "t_s",
        "x_m",
        "y_m",
        "psi_deg",
        "tau_r_x_n",
        "tau_d_n_nm",
        "wind_speed_mps",
        "thrusters[0].voltage_v",
        "thrusters[2].current_a",
    ] {
        assert!(header.split(',').any(|c| c == channel), "missing {channel}");
    }
    assert_eq!(
        csv.lines().count(),
        1 + 6001,
        "header, then 10 Hz from 0 to 600 s inclusive"
    );
    let series: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("timeseries.json")).unwrap())
            .unwrap();
    assert_eq!(series["t_s"].as_array().unwrap().len(), 6001);
    for f in [
        "forces.svg",
        "azimuth.svg",
        "voltage.svg",
        "wind.svg",
        "path.svg",
        "displacements.svg",
    ] {
        let svg = std::fs::read_to_string(plots.join(f)).unwrap_or_else(|_| panic!("{f}"));
        assert!(svg.starts_with("<svg") && svg.contains("<polyline"), "{f}");
    }
    let forces = std::fs::read_to_string(plots.join("forces.svg")).unwrap();
    assert!(
        forces.contains("requested") && forces.contains("delivered") && forces.contains("time (s)")
    );
}

#[test]
fn scenarios_lists_the_built_ins_and_unknown_ones_fail_cleanly() {
    let o = dpcap(&["scenarios"]);
    let text = String::from_utf8_lossy(&o.stdout);
    for name in [
        "paper-joystick",
        "paper-sk-160-8kn",
        "dnv-full-thrust-yaw-neg",
        "dnv-step-sway-10m",
        "dnv-free-floating-270",
    ] {
        assert!(text.contains(name), "{name}");
    }
    assert_clean_failure(
        &dpcap(&["simulate", "--scenario", "no-such-run"]),
        "unknown scenario 'no-such-run'",
    );
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.json");
    std::fs::write(
        &bad,
        r#"{"name":"x","duration_s":-5,"mode":{"kind":"free_floating"}}"#,
    )
    .unwrap();
    assert_clean_failure(
        &dpcap(&["simulate", "--scenario", bad.to_str().unwrap()]),
        "duration_s: must be > 0",
    );
}

#[test]
fn sweep_prints_the_contracted_json_and_plots_both_polars() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("polar.svg");
    let doc = stdout_json(&dpcap(&[
        "sweep",
        "--vessel",
        "tug-model",
        "--speeds",
        "6,9",
        "--directions",
        "0:180:90",
        "--duration",
        "60",
        "--format",
        "json",
        "--plot",
        svg.to_str().unwrap(),
    ]));
    assert_eq!(doc["directions_deg"].as_array().unwrap().len(), 3);
    assert_eq!(doc["static_limit_kn"].as_array().unwrap().len(), 3);
    assert_eq!(doc["dynamic_limit_kn"].as_array().unwrap().len(), 3);
    let cases = doc["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 6);
    for c in cases {
        for field in [
            "speed_kn",
            "direction_deg",
            "seed",
            "passed",
            "max_position_error_m",
            "max_heading_error_deg",
        ] {
            assert!(!c[field].is_null(), "{field}");
        }
    }
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.contains("static") && plot.contains("dynamic"));
    let adaptive = stdout_json(&dpcap(&[
        "sweep",
        "--directions",
        "90",
        "--duration",
        "60",
        "--adaptive",
        "0.5",
        "--seeds",
        "2",
        "--format",
        "json",
    ]));
    assert_eq!(adaptive["adaptive"][0]["direction_deg"], 90.0);
    assert!(
        adaptive["cases"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c["seed"] == 2)
    );
    assert_clean_failure(&dpcap(&["sweep", "--duration=-1"]), "--duration");
    let default_resolution = stdout_json(&dpcap(&[
        "sweep",
        "--directions",
        "90",
        "--duration",
        "30",
        "--format",
        "json",
        "--adaptive",
    ]));
    let a = &default_resolution["adaptive"][0];
    assert!(a["failing_kn"].as_f64().unwrap() - a["limit_kn"].as_f64().unwrap() <= 0.1 + 1e-12);
    assert_clean_failure(
        &dpcap(&["sweep", "--max-heading-error-deg", "0"]),
        "--max-heading-error-deg",
    );
    // a looser criterion cannot lower the limit
    let strict = stdout_json(&dpcap(&[
        "sweep",
        "--speeds",
        "6:9:1",
        "--directions",
        "90",
        "--duration",
        "60",
        "--format",
        "json",
    ]));
    let loose = stdout_json(&dpcap(&[
        "sweep",
        "--speeds",
        "6:9:1",
        "--directions",
        "90",
        "--duration",
        "60",
        "--format",
        "json",
        "--max-position-error-loa",
        "3",
        "--max-heading-error-deg",
        "45",
    ]));
    let limit = |d: &Value| d["dynamic_limit_kn"][0].as_f64().unwrap_or(0.0);
    assert!(limit(&loose) >= limit(&strict));
    assert_clean_failure(&dpcap(&["sweep", "--speeds", "0,5"]), "--speeds");
    assert_clean_failure(
        &dpcap(&["sweep", "--adaptive", "0", "--directions", "0"]),
        "--adaptive",
    );
}

fn level1_json(args: &[&str]) -> Value {
    let mut all = vec!["level1", "--format", "json"];
    all.extend_from_slice(args);
    stdout_json(&dpcap(&all))
}

fn numbers(v: &Value) -> Vec<u64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not a list: {v}"))
        .iter()
        .map(|n| n.as_u64().unwrap())
        .collect()
}

/// DNV-ST-0111 Level 1 of psv-80, 2021 edition (the default), 36 directions: the JSON contract of
/// the issue's section 7, the worst case the per-direction minimum of the failure cases, T_nom of
/// AZ1 the reference's 377.52 kN check; the 2016 edition differs (ventilation, skeg).
#[test]
fn level1_prints_the_contracted_json() {
    let doc = level1_json(&["--vessel", "psv-80"]);
    assert_eq!(doc["vessel"], "psv-80");
    assert_eq!(doc["edition"], "2021");
    assert_eq!(doc["directions_deg"].as_array().unwrap().len(), 36);
    let notation = doc["notation"].as_str().unwrap();
    assert!(notation.starts_with("DP capability-L1("), "{notation}");
    for n in ["A", "B", "C", "D"] {
        assert!(
            doc["numbers"][n].is_u64(),
            "numbers.{n}: {}",
            doc["numbers"]
        );
    }
    let intact = numbers(&doc["intact"]["dp_number"]);
    assert_eq!(intact.len(), 36);
    assert_eq!(
        doc["intact"]["limit_wind_mps"].as_array().unwrap().len(),
        36
    );
    let failures = doc["failures"].as_array().unwrap();
    let groups: Vec<&str> = failures
        .iter()
        .map(|f| f["group"].as_str().unwrap())
        .collect();
    assert_eq!(groups, ["SWBD 1", "SWBD 2"]);
    let worst = numbers(&doc["worst_case"]["dp_number"]);
    assert_eq!(worst.len(), 36);
    for (k, w) in worst.iter().enumerate() {
        let lowest = failures
            .iter()
            .map(|f| numbers(&f["dp_number"])[k])
            .min()
            .unwrap();
        assert_eq!(*w, lowest, "direction {k}");
        assert!(*w <= intact[k]);
    }
    assert_eq!(doc["worst_case"]["group"].as_array().unwrap().len(), 36);
    let thrusters = doc["thrusters"].as_array().unwrap();
    let az1 = thrusters.iter().find(|t| t["name"] == "AZ1").unwrap();
    let t_nom = az1["nominal_thrust_n"].as_f64().unwrap();
    assert!((t_nom - 377_520.0).abs() <= 10.0, "{t_nom}");
    for t in thrusters {
        assert!(t["forbidden_sectors_deg"].is_array(), "{t}");
    }
    assert!(!az1["forbidden_sectors_deg"].as_array().unwrap().is_empty());

    let old = level1_json(&["--vessel", "psv-80", "--edition", "2016"]);
    assert_eq!(old["edition"], "2016");
    let strip = |d: &Value| {
        let mut d = d.clone();
        d["edition"] = Value::Null;
        d
    };
    assert_ne!(
        strip(&old),
        strip(&doc),
        "the editions give the same result"
    );

    // the comparison with Level 3 without its spectra: the loads without the 1.25
    assert_eq!(doc["dynamic_factor"], 1.25);
    let plain = level1_json(&["--vessel", "psv-80", "--dynamic-factor", "1"]);
    assert_eq!(plain["dynamic_factor"], 1.0);
    let beam = |d: &Value| d["intact"]["limit_wind_mps"][9].as_f64().unwrap();
    assert!(
        beam(&plain) > beam(&doc),
        "{} vs {}",
        beam(&plain),
        beam(&doc)
    );
    assert_clean_failure(
        &dpcap(&["level1", "--vessel", "psv-80", "--dynamic-factor", "0"]),
        "--dynamic-factor",
    );
}

/// The model tug has no redundancy groups: C and D are NA (null in JSON).
#[test]
fn level1_of_a_non_redundant_vessel_has_c_and_d_na() {
    let doc = level1_json(&["--vessel", "tug-model", "--directions", "0:350:30"]);
    assert!(doc["numbers"]["C"].is_null() && doc["numbers"]["D"].is_null());
    assert!(doc["notation"].as_str().unwrap().ends_with(", NA, NA)"));
    assert!(doc["worst_case"].is_null());
    assert_eq!(doc["failures"].as_array().unwrap().len(), 0);
    let table = dpcap(&["level1", "--vessel", "tug-model", "--directions", "0:90:30"]);
    assert!(table.status.success());
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(text.contains("DP capability-L1(") && text.contains("bow tunnel"));
}

/// CSV (a header and 36 rows), the SVG polars and the self-contained HTML report of one run.
#[test]
fn level1_csv_plots_and_report() {
    let dir = tempfile::tempdir().unwrap();
    let html = dir.path().join("psv-80.html");
    let plots = dir.path().join("plots");
    let out = dpcap(&[
        "level1",
        "--vessel",
        "psv-80",
        "--format",
        "csv",
        "--report",
        html.to_str().unwrap(),
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 37);
    assert_eq!(
        lines[0],
        "direction_deg,intact_dp_number,intact_limit_wind_mps,SWBD 1_dp_number,\
         SWBD 1_limit_wind_mps,SWBD 2_dp_number,SWBD 2_limit_wind_mps,worst_dp_number,\
         worst_limit_wind_mps,worst_group,binding_intact"
    );
    assert!(lines[1].starts_with("0,"), "{}", lines[1]);
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("DP capability-L1"));
    assert!(
        !page.contains("http"),
        "the report must not reach the network"
    );
    for name in ["AZ1", "AZ2", "BT1", "BT2"] {
        assert!(page.contains(name), "{name}");
    }
    for f in ["level1_dp_number.svg", "level1_limit_wind.svg"] {
        let svg = std::fs::read_to_string(plots.join(f)).unwrap_or_else(|_| panic!("{f}"));
        assert!(svg.starts_with("<svg") && svg.contains("<polyline"), "{f}");
    }
}

#[test]
fn level1_bad_input_fails_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("no-los.toml");
    let text: String = Vessel::builtin_source("psv-80")
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with("los ="))
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(text.contains("x_los"), "only los is gone");
    std::fs::write(&file, text).unwrap();
    let out = dpcap(&["level1", "--vessel", file.to_str().unwrap()]);
    assert_clean_failure(&out, "hull.los: is required for Level 1");
    assert_clean_failure(
        &dpcap(&["level1", "--vessel", "psv-80", "--edition", "2017"]),
        "--edition",
    );
    assert_clean_failure(
        &dpcap(&["level1", "--vessel", "no-such-boat"]),
        "unknown vessel 'no-such-boat'",
    );
    assert_clean_failure(
        &dpcap(&["level1", "--vessel", "psv-80", "--directions", "0:350:0"]),
        "--directions: step must be > 0",
    );
}

/// `dpcap level3` on psv-80, short runs: the JSON of `dpcap level1`'s fields plus `statistics`,
/// the same numbers in the CSV and table, the polars beside Level 1, and flags checked. Each
/// redundancy group is lost at 200 s of the 600 s runs (the default, 600 s, would be the runs'
/// end: no transient at all): every failure case records its transient, and holds less wind
/// than the intact vessel.
#[test]
fn level3_prints_the_contracted_json_csv_table_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let plots = dir.path().join("figs");
    let args = [
        "level3",
        "--vessel",
        "psv-80",
        "--directions",
        "0,90",
        "--failures",
        "--seeds",
        "1",
        "--duration",
        "600",
        "--failure-at",
        "200",
        "--format",
        "json",
        "--plot",
        plots.to_str().unwrap(),
    ];
    let doc = stdout_json(&dpcap(&args));
    for field in [
        "directions_deg",
        "numbers",
        "notation",
        "intact",
        "failures",
        "worst_case",
        "statistics",
    ] {
        assert!(doc.get(field).is_some(), "{field} in {doc}");
    }
    assert!(
        doc["notation"]
            .as_str()
            .unwrap()
            .starts_with("DP capability-L3(")
    );
    assert_eq!(doc["directions_deg"], serde_json::json!([0.0, 90.0]));
    let intact = numbers(&doc["intact"]["dp_number"]);
    assert_eq!(intact.len(), 2);
    assert_eq!(doc["failures"].as_array().map(Vec::len), Some(2));
    let intact_wind: Vec<f64> = doc["intact"]["limit_wind_mps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let worst = numbers(&doc["worst_case"]["dp_number"]);
    for failure in doc["failures"].as_array().unwrap() {
        let group = failure["group"].as_str().unwrap();
        let transients = failure["transients"].as_array().unwrap();
        assert_eq!(transients.len(), 2, "one per direction: {failure}");
        for t in transients {
            assert_eq!(t["group"], group, "{t}");
            assert_eq!(t["at_s"], 200.0, "the group is lost inside the run: {t}");
            assert!(!t["thrusters_lost"].as_array().unwrap().is_empty(), "{t}");
            let moved = t["max_position_error_m"].as_f64().unwrap();
            assert!(
                moved > 0.0 && moved <= 5.0,
                "a transient, within Level 3's 5 m: {t}"
            );
        }
        let dp = numbers(&failure["dp_number"]);
        for k in 0..2 {
            let wind = failure["limit_wind_mps"][k].as_f64().unwrap();
            assert!(
                wind < intact_wind[k],
                "{group} at direction {k}: {wind} m/s, intact {}",
                intact_wind[k]
            );
            assert!(dp[k] <= intact[k] && worst[k] <= dp[k], "{failure}");
        }
    }
    assert!(
        doc["statistics"]["intact"][1]["position_m"]["max"]
            .as_f64()
            .unwrap()
            <= 5.0
    );
    for f in ["level3_dp_number.svg", "level3_limit_wind.svg"] {
        let svg = std::fs::read_to_string(plots.join(f)).unwrap();
        assert!(
            svg.contains("Level 1 intact") && svg.contains("Level 3 intact"),
            "{f}"
        );
    }
    let mut csv_args = args[..args.len() - 4].to_vec();
    csv_args.extend(["--format", "csv"]);
    let csv = String::from_utf8(dpcap(&csv_args).stdout).unwrap();
    let row: Vec<&str> = csv.lines().nth(2).unwrap().split(',').collect();
    assert_eq!(
        (row[0], row[1]),
        ("90", intact[1].to_string().as_str()),
        "{csv}"
    );
    assert_clean_failure(
        &dpcap(&["level3", "--vessel", "psv-80", "--seeds", "0"]),
        "--seeds",
    );
    assert_clean_failure(&dpcap(&["level3", "--vessel", "psv-80", "--dt=-1"]), "--dt");
}

/// Three days of hourly weather in metocean-api's NORA3 layout (its two comment lines, its
/// column names, the waves' direction going towards), growing from calm to a gale from the west
/// and easing again; `bad` replaces one line's Hs.
fn nora3_like(bad: Option<&str>) -> String {
    let mut s = String::from(
        "#NORA3_wave_sub DATA. LONGITUDE:1.3358, LATITUDE:53.3249\n\
         #NORA3_wind_sub DATA. LONGITUDE:1.32, LATITUDE:53.3237\n\
         time,wind_speed_10m,wind_direction_10m,hs,tp,thq\n",
    );
    for h in 0..72 {
        let x = 1.0 - (f64::from(h) - 36.0).abs() / 36.0;
        let hs = match (h, bad) {
            (40, Some(v)) => v.to_string(),
            _ => format!("{:.2}", 0.5 + 5.0 * x),
        };
        let day = 1 + h / 24;
        s.push_str(&format!(
            "2000-03-{day:02} {:02}:00:00,{:.2},270.0,{hs},{:.2},90.0\n",
            h % 24,
            4.0 + 24.0 * x,
            5.0 + 6.0 * x
        ));
    }
    s
}

#[test]
fn operability_prints_the_contracted_json() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("nora3.csv");
    std::fs::write(&file, nora3_like(None)).unwrap();
    let plots = dir.path().join("plots");
    let doc = stdout_json(&dpcap(&[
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
        "--format",
        "json",
        "--plot",
        plots.to_str().unwrap(),
    ]));
    assert_eq!(doc["headings_deg"].as_array().unwrap().len(), 12);
    assert_eq!(
        (doc["hours"].as_u64(), doc["skipped_hours"].as_u64()),
        (Some(72), Some(0))
    );
    assert_eq!(doc["credit"], "MET Norway (NORA3 hindcast)");
    assert_eq!(doc["file_conventions"]["waves"], "towards");
    assert!(doc["conventions"].as_str().unwrap().contains("FROM"));
    let share = |case: &Value, j: usize| case["workable_share"][j].as_f64().unwrap();
    let intact = &doc["intact"];
    let worst = &doc["worst_case"];
    let failures = doc["failures"].as_array().unwrap();
    assert_eq!(failures.len(), 2);
    assert_eq!(failures[0]["group"], "SWBD 1");
    for j in 0..12 {
        // every month but March has no data
        let months = intact["by_month"][j].as_array().unwrap();
        assert_eq!(months.len(), 12);
        assert!(
            months
                .iter()
                .enumerate()
                .all(|(m, v)| v.is_null() == (m != 2))
        );
        assert!(share(worst, j) <= share(intact, j));
    }
    // beam-on to a westerly gale (heading 0) loses hours the head-to-wind heading (270) keeps,
    // intact and after a failure
    assert!(share(intact, 0) < share(intact, 9) && share(worst, 0) < share(worst, 9));
    let best = &doc["best_heading"];
    for j in 0..12 {
        assert!(best["intact"]["workable_share"].as_f64().unwrap() >= share(intact, j));
    }
    assert_eq!(best["intact"]["heading_deg"].as_array().unwrap().len(), 72);
    assert_eq!(best["worst_case"]["by_month"].as_array().unwrap().len(), 12);
    let windows = &best["intact"]["windows"];
    assert_eq!(windows["duration_h"], 6.0);
    for f in ["operability_rose.svg", "operability_months.svg"] {
        let svg = std::fs::read_to_string(plots.join(f)).unwrap();
        assert!(svg.contains("<svg") && svg.contains("MET Norway"), "{f}");
    }
    let report = dir.path().join("operability.html");
    let out = dpcap(&[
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
        "--report",
        report.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = std::fs::read_to_string(&report).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") && html.contains("<svg"));
    assert!(html.contains("MET Norway (NORA3 hindcast)") && html.contains("worst case"));
    assert!(!html.contains("<script"), "self-contained, no script");
    for format in ["csv", "table"] {
        let out = dpcap(&[
            "operability",
            "--vessel",
            "psv-80",
            "--hindcast",
            file.to_str().unwrap(),
            "--headings",
            "0:330:30",
            "--format",
            format,
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("best"), "{text}");
    }
}

#[test]
fn operability_bad_files_name_the_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.csv");
    std::fs::write(&file, nora3_like(Some("999"))).unwrap();
    let path = file.to_str().unwrap();
    // the header's three lines come first: hour 40 is line 44
    assert_clean_failure(
        &dpcap(&["operability", "--vessel", "psv-80", "--hindcast", path]),
        "line 44, column 'hs'",
    );
    let doc = stdout_json(&dpcap(&[
        "operability",
        "--vessel",
        "psv-80",
        "--hindcast",
        path,
        "--skip-gaps",
        "--format",
        "json",
    ]));
    assert_eq!(
        (doc["hours"].as_u64(), doc["skipped_hours"].as_u64()),
        (Some(71), Some(1))
    );
    std::fs::write(&file, nora3_like(Some("abc"))).unwrap();
    assert_clean_failure(
        &dpcap(&[
            "operability",
            "--vessel",
            "psv-80",
            "--hindcast",
            path,
            "--skip-gaps",
        ]),
        "not a number: 'abc'",
    );
    std::fs::write(&file, nora3_like(None).replace(",thq", ",mwd")).unwrap();
    assert_clean_failure(
        &dpcap(&["operability", "--vessel", "psv-80", "--hindcast", path]),
        "column 'thq' is not in the file",
    );
    let out = dpcap(&[
        "operability",
        "--vessel",
        "psv-80",
        "--hindcast",
        path,
        "--column",
        "wave_direction=mwd",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_clean_failure(
        &dpcap(&[
            "operability",
            "--vessel",
            "psv-80",
            "--hindcast",
            path,
            "--utilisation-limit",
            "0",
        ]),
        "--utilisation-limit",
    );
    assert_clean_failure(
        &dpcap(&[
            "operability",
            "--vessel",
            "psv-80",
            "--hindcast",
            "/no/such/file.csv",
        ]),
        "reading /no/such/file.csv",
    );
}

#[test]
fn utilisation_prints_each_thruster_per_heading_and_the_best_heading() {
    let args = [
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
    ];
    let doc = stdout_json(&dpcap(&args));
    let intact = &doc["intact"];
    let headings = intact["headings"].as_array().unwrap();
    assert_eq!(headings.len(), 12);
    let total = |h: &Value| h["utilisation"].as_f64().unwrap();
    // head to the weather (heading 90) needs least, beam-on (0, 180) most
    assert_eq!(intact["best_heading_deg"], 90.0);
    assert!(total(&headings[0]) > 1.0 && total(&headings[3]) < 1.0);
    assert_eq!(headings[0]["thrusters"].as_array().unwrap().len(), 4);
    let sectors = intact["safe_sectors_deg"].as_array().unwrap();
    assert!(
        sectors
            .iter()
            .any(|s| s[0].as_f64().unwrap() <= 90.0 && 90.0 <= s[1].as_f64().unwrap())
    );
    let failures = doc["failures"].as_array().unwrap();
    assert_eq!(failures[1]["group"], "SWBD 2");
    // a lost thruster shows as null
    assert!(failures[0]["headings"][0]["thrusters"][0].is_null());
    assert_clean_failure(
        &dpcap(&["utilisation", "--vessel", "psv-80", "--wind=-3"]),
        "--wind: must be between 0 and 100",
    );
    assert_clean_failure(
        &dpcap(&["utilisation", "--vessel", "psv-80", "--hs", "2"]),
        "--tp: must be > 0 where --hs > 0",
    );
}

#[test]
fn operability_of_a_scatter_diagram_sums_its_workable_cells() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("scatter.csv");
    // Hs, Tz and occurrences of an omnidirectional scatter: wind and current from Table 2-1
    std::fs::write(
        &file,
        "# three cells\nhs,tz,probability\n1.0,5.5,600\n3.5,7.5,300\n7.0,9.5,100\n",
    )
    .unwrap();
    let path = file.to_str().unwrap();
    let doc = stdout_json(&dpcap(&[
        "operability",
        "--vessel",
        "psv-80",
        "--scatter",
        path,
        "--headings",
        "0,90",
        "--failures",
        "--format",
        "json",
    ]));
    assert_eq!(
        (doc["probability_total"].as_f64(), doc["cells"].as_u64()),
        (Some(1000.0), Some(3))
    );
    assert_eq!(doc["skipped_hours"], 0);
    // every share is a sum of cells: a multiple of 0.1 here
    let shares = doc["intact"]["workable_share"].as_array().unwrap();
    for s in shares
        .iter()
        .chain(doc["worst_case"]["workable_share"].as_array().unwrap())
    {
        let tenths = 10.0 * s.as_f64().unwrap();
        assert!((tenths - tenths.round()).abs() < 1e-9, "{s}");
    }
    assert!(
        doc["best_heading"]["intact"]["workable_share"]
            .as_f64()
            .unwrap()
            >= shares[1].as_f64().unwrap()
    );
    assert_eq!(doc["failures"][0]["group"], "SWBD 1");
    assert!(doc["intact"]["by_month"].is_null());
    let table = dpcap(&["operability", "--vessel", "psv-80", "--scatter", path]);
    assert!(table.status.success());
    assert!(String::from_utf8_lossy(&table.stdout).contains("probability total 1000"));
    assert_clean_failure(
        &dpcap(&[
            "operability",
            "--vessel",
            "psv-80",
            "--scatter",
            path,
            "--window-hours",
            "6",
        ]),
        "a scatter diagram has no persistence",
    );
    std::fs::write(&file, "hs,tz,probability\n1.0,5.5,600\n3.5,-2,300\n").unwrap();
    assert_clean_failure(
        &dpcap(&["operability", "--vessel", "psv-80", "--scatter", path]),
        "line 3, column 'tz'",
    );
    assert_clean_failure(&dpcap(&["operability", "--vessel", "psv-80"]), "--hindcast");
}

#[test]
fn a_built_in_site_is_its_cited_table_read_as_a_scatter_file() {
    use dpcap_shared::capability::site::builtin_sites::builtin_site;
    let ask = |source: &[&str]| {
        let mut args = vec![
            "operability",
            "--vessel",
            "psv-80",
            "--headings",
            "0:330:30",
        ];
        args.extend_from_slice(source);
        args.extend_from_slice(&["--failures", "--format", "json"]);
        stdout_json(&dpcap(&args))
    };
    let built_in = ask(&["--site", "north-atlantic"]);
    assert_eq!(built_in["site"], "north-atlantic");
    assert!(
        built_in["credit"]
            .as_str()
            .unwrap()
            .contains("Bales (1983)")
    );
    assert!((built_in["probability_total"].as_f64().unwrap() - 99.85).abs() < 1e-9);
    // the same cells written out as a scatter file answer the same
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("atlantic.csv");
    let mut text = String::from("hs,tp,probability,wind_speed\n");
    for c in builtin_site("north-atlantic").unwrap().cells {
        let wind = c.wind_mps.unwrap();
        text += &format!("{},{},{},{wind:?}\n", c.hs_m, c.tp_s, c.probability);
    }
    std::fs::write(&file, text).unwrap();
    let from_file = ask(&["--scatter", file.to_str().unwrap()]);
    for key in ["intact", "worst_case", "failures", "best_heading"] {
        assert_eq!(built_in[key], from_file[key], "{key}");
    }
    // beam-on is the hard side: it loses sea states that head-on keeps, and a failure more
    let share = |case: &Value, j: usize| case["workable_share"][j].as_f64().unwrap();
    let (intact, worst) = (&built_in["intact"], &built_in["worst_case"]);
    assert!(share(intact, 3) < share(intact, 0));
    assert!(share(worst, 3) < share(intact, 3));
    // the rougher North Pacific is no more workable beam-on
    let pacific = ask(&["--site", "north-pacific"]);
    assert!(share(&pacific["intact"], 3) <= share(intact, 3));
    assert_clean_failure(
        &dpcap(&["operability", "--vessel", "psv-80", "--site", "mars"]),
        "no built-in site 'mars' (there are: north-atlantic, north-pacific)",
    );
}

#[test]
fn level2_on_level1s_tabulated_formulas_reports_level1s_numbers_beside_them() {
    let dir = tempfile::tempdir().unwrap();
    let tables = dir.path().join("psv80-level1.toml");
    let out = dpcap(&[
        "level2",
        "--vessel",
        "psv-80",
        "--tabulate-level1",
        "--step",
        "10",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::write(&tables, &out.stdout).unwrap();
    let path = tables.to_str().unwrap();
    let report = dir.path().join("level2.html");
    let doc = stdout_json(&dpcap(&[
        "level2",
        "--vessel",
        "psv-80",
        "--coefficients",
        path,
        "--format",
        "json",
        "--report",
        report.to_str().unwrap(),
    ]));
    let level1 = stdout_json(&dpcap(&[
        "level1", "--vessel", "psv-80", "--format", "json",
    ]));
    assert_eq!(doc["level1"]["notation"], level1["notation"]);
    assert_eq!(doc["level2"]["numbers"], level1["numbers"]);
    assert!(
        doc["notation"]
            .as_str()
            .unwrap()
            .starts_with("DP capability-L2(")
    );
    assert_eq!(doc["comparison"][0]["number"], "B");
    assert_eq!(doc["comparison"][1]["number"], "D");
    assert_eq!(doc["comparison"][0]["level2"].as_array().unwrap().len(), 36);
    let page = std::fs::read_to_string(&report).unwrap();
    assert!(page.contains(doc["notation"].as_str().unwrap()));
    assert!(page.contains("Level 1 beside Level 2"));
    // a broken table names its field; a vessel without Level 2 data says what it lacks
    let text = std::fs::read_to_string(&tables).unwrap();
    std::fs::write(&tables, text.replace("wind = 1.25", "wind = -1.0")).unwrap();
    assert_clean_failure(
        &dpcap(&["level2", "--vessel", "psv-80", "--coefficients", path]),
        "level2.dynamic_factors.wind",
    );
    assert_clean_failure(
        &dpcap(&["level2", "--vessel", "psv-80"]),
        "level2: is required for Level 2",
    );
}

#[test]
fn the_site_commands_write_their_reports() {
    let dir = tempfile::tempdir().unwrap();
    let file = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let runs: [(&[&str], &str, &str); 3] = [
        (
            &[
                "operability",
                "--vessel",
                "psv-80",
                "--site",
                "north-pacific",
                "--failures",
            ],
            "scatter.html",
            "Bales (1983)",
        ),
        (
            &[
                "site",
                "--vessel",
                "psv-80",
                "--failures",
                "--waves-offset",
                "30",
            ],
            "site.html",
            "the waves 30 deg",
        ),
        (
            &[
                "utilisation",
                "--vessel",
                "psv-80",
                "--wind",
                "20",
                "--hs",
                "4",
                "--tp",
                "8",
            ],
            "utilisation.html",
            "Wind 20 m/s from 0 deg",
        ),
    ];
    for (args, name, needle) in runs {
        let path = file(name);
        let mut all = args.to_vec();
        all.extend_from_slice(&["--report", &path]);
        let out = dpcap(&all);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let page = std::fs::read_to_string(&path).unwrap();
        assert!(page.starts_with("<!DOCTYPE html>"), "{name}");
        assert!(page.contains(needle), "{name}: {needle}");
        assert_eq!(page.matches("<svg").count(), 1, "{name}: one polar");
        assert!(page.contains("<th>intact</th>"), "{name}");
    }
}

#[test]
fn study_writes_its_contract_json_and_finds_the_least_power_for_a_target() {
    let doc = stdout_json(&dpcap(&[
        "study",
        "--vessel",
        "psv-80",
        "--vary",
        "thrusters.BT1.power_kw=600:1600:100",
        "--link",
        "thrusters.BT2.power_kw=thrusters.BT1.power_kw",
        "--target",
        "L1(0, 0, NA, 4)",
        "--format",
        "json",
    ]));
    assert_eq!(doc["axes"][0]["path"], "thrusters.BT1.power_kw");
    assert_eq!(doc["axes"][0]["values"].as_array().unwrap().len(), 11);
    let variants = doc["variants"].as_array().unwrap();
    assert_eq!(variants.len(), 11);
    let v = &variants[3];
    assert_eq!(v["values"]["thrusters.BT2.power_kw"], 900.0);
    assert_eq!(v["status"], "ok");
    assert_eq!(v["installed_power_kw"], 5800.0);
    // the 900 kW variant is psv-80 itself: its Level 1 as dpcap level1 writes it
    let own = stdout_json(&dpcap(&[
        "level1", "--vessel", "psv-80", "--format", "json",
    ]));
    for key in ["notation", "numbers", "intact", "worst_case"] {
        assert_eq!(v["level1"][key], own[key], "{key}");
    }
    assert_eq!(doc["least"]["value"], 1000.0);
    assert_eq!(doc["least"]["below"], 900.0);
    // refined to 5 kW: five more variants by bisection between 900 and 1000
    let refine = |format: &str| {
        dpcap(&[
            "study",
            "--vessel",
            "psv-80",
            "--vary",
            "thrusters.BT1.power_kw=600:1200:100",
            "--link",
            "thrusters.BT2.power_kw=thrusters.BT1.power_kw",
            "--target",
            "L1(0, 0, NA, 4)",
            "--resolution",
            "5",
            "--no-details",
            "--format",
            format,
        ])
    };
    let refined = stdout_json(&refine("json"));
    let least = &refined["least"];
    let (found, below) = (
        least["value"].as_f64().unwrap(),
        least["below"].as_f64().unwrap(),
    );
    assert!(
        found > 900.0 && found <= 1000.0 && found - below <= 5.0,
        "{least}"
    );
    assert_eq!(least["refinement"]["method"], "bisection");
    assert_eq!(refined["variants"].as_array().unwrap().len(), 12);
    let table = String::from_utf8_lossy(&refine("table").stdout).to_string();
    assert!(
        table.contains("bisection to 5 over 5 further variants"),
        "{table}"
    );
    // --directions sets a Level 1 study's directions as dpcap level1's
    let two = stdout_json(&dpcap(&[
        "study",
        "--vessel",
        "psv-80",
        "--vary",
        "thrusters.BT1.power_kw=900",
        "--directions",
        "0,90",
        "--no-details",
        "--format",
        "json",
    ]));
    let own_two = stdout_json(&dpcap(&[
        "level1",
        "--vessel",
        "psv-80",
        "--directions",
        "0,90",
        "--format",
        "json",
    ]));
    assert_eq!(two["directions_deg"], json!([0.0, 90.0]));
    assert_eq!(
        two["variants"][0]["level1"]["intact"]["limit_wind_mps"],
        own_two["intact"]["limit_wind_mps"]
    );
    // a Level 3 objective: the variant at psv-80's own power is dpcap level3's
    let level3 = |command: &[&str]| {
        let mut args = command.to_vec();
        args.extend([
            "--vessel",
            "psv-80",
            "--directions",
            "90",
            "--seeds",
            "1",
            "--duration",
            "1200",
            "--format",
            "json",
        ]);
        stdout_json(&dpcap(&args))
    };
    let studied = level3(&[
        "study",
        "--objective",
        "level3",
        "--vary",
        "thrusters.BT1.power_kw=900",
    ]);
    // its chart against the axis draws Level 3's numbers
    let charts = tempfile::tempdir().unwrap();
    let dir = charts.path().display().to_string();
    level3(&[
        "study",
        "--objective",
        "level3",
        "--vary",
        "thrusters.BT1.power_kw=600,900",
        "--plot",
        &dir,
    ]);
    let axis = std::fs::read_to_string(charts.path().join("study-axis.svg")).unwrap();
    assert!(axis.contains("DNV-ST-0111 Level 3 against"), "the title");
    assert!(
        axis.contains("\nA\n</text>"),
        "the DP number A in the legend"
    );
    let by_itself = level3(&["level3"]);
    for key in ["notation", "numbers", "intact", "runs"] {
        assert_eq!(
            studied["variants"][0]["level3"][key], by_itself[key],
            "{key}"
        );
    }
    assert_clean_failure(
        &dpcap(&[
            "study",
            "--vessel",
            "psv-80",
            "--vary",
            "hull.lpp=80",
            "--site",
            "north-atlantic",
        ]),
        "--site: the level1 objective does not take it",
    );
    assert_clean_failure(
        &dpcap(&[
            "study",
            "--vessel",
            "psv-80",
            "--vary",
            "hull.lpp=80,90",
            "--resolution",
            "1",
        ]),
        "--resolution: refines the least value, which needs a target on a one-axis full study",
    );
    // without the per-direction details: the same numbers and limits, the details empty
    let light = stdout_json(&dpcap(&[
        "study",
        "--vessel",
        "psv-80",
        "--vary",
        "thrusters.BT1.power_kw=900",
        "--no-details",
        "--format",
        "json",
    ]));
    let l = &light["variants"][0]["level1"];
    assert_eq!(l["intact"]["details"], json!([]));
    assert_eq!(l["numbers"], own["numbers"]);
    assert_eq!(
        l["intact"]["limit_wind_mps"],
        own["intact"]["limit_wind_mps"]
    );
    assert_eq!(l["worst_case"], own["worst_case"]);
    // the charts: the objective against the axis, the Pareto front; a tornado design's bars
    let dir = tempfile::tempdir().unwrap();
    let plots = dir.path().display().to_string();
    let tornado = stdout_json(&dpcap(&[
        "study",
        "--vessel",
        "psv-80",
        "--design",
        "tornado",
        "--vary",
        "thrusters.BT1.power_kw=600,1200",
        "--vary",
        "wind.lateral_area=500,900",
        "--format",
        "json",
        "--plot",
        &plots,
        "--report",
        &format!("{plots}/study.html"),
    ]));
    let html = std::fs::read_to_string(dir.path().join("study.html")).unwrap();
    assert!(
        html.contains("Tornado around the base design") && html.matches("<svg").count() == 2,
        "the report's findings and its two charts"
    );
    assert_eq!(tornado["variants"].as_array().unwrap().len(), 5);
    assert_eq!(tornado["tornado"]["bars"].as_array().unwrap().len(), 2);
    for (file, text) in [
        ("study-pareto.svg", "Pareto front"),
        ("study-tornado.svg", "wind.lateral_area"),
    ] {
        let svg = std::fs::read_to_string(dir.path().join(file)).unwrap();
        assert!(svg.contains("<svg") && svg.contains(text), "{file}");
    }
    let csv = dpcap(&[
        "study",
        "--vessel",
        "psv-80",
        "--vary",
        "thrusters.BT1.power_kw=800,900",
        "--format",
        "csv",
    ]);
    let text = String::from_utf8_lossy(&csv.stdout);
    assert!(
        text.starts_with("thrusters.BT1.power_kw,installed_power_kw,"),
        "{text}"
    );
    assert_eq!(text.lines().count(), 3);
    // the same rows as Parquet on a piped stdout
    let parquet = dpcap(&[
        "study",
        "--vessel",
        "psv-80",
        "--vary",
        "thrusters.BT1.power_kw=800,900",
        "--format",
        "parquet",
    ]);
    assert!(parquet.status.success());
    assert!(
        parquet.stdout.starts_with(b"PAR1") && parquet.stdout.ends_with(b"PAR1"),
        "{} bytes",
        parquet.stdout.len()
    );
    let sobol = stdout_json(&dpcap(&[
        "study",
        "--vessel",
        "psv-80",
        "--vary",
        "thrusters.BT1.power_kw=600:1300:100",
        "--vary",
        "thrusters.AZ1.x=-42,-38",
        "--design",
        "sobol:8",
        "--format",
        "json",
    ]));
    assert_eq!(sobol["design"], "sobol:8");
    let powers: std::collections::BTreeSet<u64> = sobol["variants"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v["values"]["thrusters.BT1.power_kw"].as_f64().unwrap() as u64)
        .collect();
    assert_eq!(powers.len(), 8, "8 points take each of the 8 powers once");
    assert_clean_failure(
        &dpcap(&[
            "study",
            "--vessel",
            "psv-80",
            "--vary",
            "hull.lpp=80",
            "--design",
            "latin",
        ]),
        "--design: 'latin' is not full, tornado, sobol:N or latin:N",
    );
    let listed = dpcap(&["study", "--vessel", "psv-80", "--list-parameters"]);
    assert!(String::from_utf8_lossy(&listed.stdout).contains("thrusters.BT1.power_kw = 900"));
    assert_clean_failure(
        &dpcap(&[
            "study",
            "--vessel",
            "psv-80",
            "--vary",
            "thrusters.BT1.power_kv=1,2",
        ]),
        "near it: thrusters.BT1.power_kw",
    );
    assert_clean_failure(
        &dpcap(&[
            "study",
            "--vessel",
            "psv-80",
            "--vary",
            "hull.lpp=1:1000:0.1",
            "--vary",
            "hull.beam=1:100:1",
        ]),
        "more than the limit of 100000",
    );
}

/// `dpcap study --objective operability`: the variant at psv-80's own tunnel power is `dpcap
/// operability`'s shares on the same hindcast and flags; a Level 2-Site study's variant is `dpcap
/// site`'s limits; a target of the wrong kind is refused under --target.
#[test]
fn study_of_operability_and_level2_site_equals_the_site_commands_on_the_vessel() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("nora3.csv");
    std::fs::write(&file, nora3_like(None)).unwrap();
    let hindcast = file.to_str().unwrap();
    let weather = [
        "--vessel",
        "psv-80",
        "--hindcast",
        hindcast,
        "--headings",
        "0:330:30",
        "--failures",
        "--utilisation-limit",
        "0.8",
        "--format",
        "json",
    ];
    let own = stdout_json(&dpcap(&[&["operability"], &weather[..]].concat()));
    let study = stdout_json(&dpcap(
        &[
            &["study", "--objective", "operability", "--target", "50%"][..],
            &weather[..],
            &["--vary", "thrusters.BT1.power_kw=300,900"][..],
        ]
        .concat(),
    ));
    assert_eq!(study["objective"], "operability");
    assert_eq!(study["figure"]["unit"], "share");
    assert_eq!(study["target"], json!({"workable_share": 0.5}));
    let v = &study["variants"][1]["operability"];
    let best = &own["best_heading"];
    assert_eq!(v["intact"]["per_heading"], own["intact"]["workable_share"]);
    assert_eq!(
        v["intact"]["best_heading"],
        best["intact"]["workable_share"]
    );
    assert_eq!(
        v["worst_case"]["per_heading"],
        own["worst_case"]["workable_share"]
    );
    assert_eq!(
        v["worst_case"]["best_heading"],
        best["worst_case"]["workable_share"]
    );
    for k in 0..2 {
        assert_eq!(v["failures"][k]["group"], own["failures"][k]["group"]);
        assert_eq!(
            v["failures"][k]["per_heading"],
            own["failures"][k]["workable_share"]
        );
    }
    // less tunnel power never works more hours in the worst case
    let worst = |k: usize| {
        study["variants"][k]["operability"]["worst_case"]["best_heading"]
            .as_f64()
            .unwrap()
    };
    assert!(worst(0) <= worst(1), "{} {}", worst(0), worst(1));
    // Level 2-Site: dpcap site's limits
    let relation = [
        "--vessel",
        "psv-80",
        "--directions",
        "0:330:30",
        "--waves-offset",
        "30",
        "--failures",
        "--format",
        "json",
    ];
    let own = stdout_json(&dpcap(&[&["site"], &relation[..]].concat()));
    let study = stdout_json(&dpcap(
        &[
            &["study", "--objective", "level2-site"][..],
            &relation[..],
            &["--vary", "thrusters.BT1.power_kw=900"][..],
        ]
        .concat(),
    ));
    let v = &study["variants"][0]["level2_site"];
    assert_eq!(v["intact"], own["intact"]);
    assert_eq!(v["worst_case"], own["worst_case"]);
    assert_eq!(study["directions_deg"], own["directions_deg"]);
    assert_clean_failure(
        &dpcap(&[
            "study",
            "--vessel",
            "psv-80",
            "--objective",
            "level2-site",
            "--vary",
            "thrusters.BT1.power_kw=900",
            "--target",
            "L1(8, 6, 5, 3)",
        ]),
        "--target: a notation target fits the level1 objective, not level2-site",
    );
    assert_clean_failure(
        &dpcap(&[
            "study",
            "--vessel",
            "psv-80",
            "--objective",
            "operability",
            "--vary",
            "thrusters.BT1.power_kw=900",
        ]),
        "--hindcast, --scatter or --site: give one",
    );
}

#[test]
fn site_prints_the_limiting_wind_per_direction_with_offsets_and_a_relation() {
    let doc = stdout_json(&dpcap(&[
        "site",
        "--vessel",
        "psv-80",
        "--directions",
        "0:330:30",
        "--failures",
        "--format",
        "json",
    ]));
    let level1 = level1_json(&["--vessel", "psv-80", "--directions", "0:330:30"]);
    // Table 2-1, collinear: Level 1's limiting winds
    for (a, b) in doc["intact"]
        .as_array()
        .unwrap()
        .iter()
        .zip(level1["intact"]["limit_wind_mps"].as_array().unwrap())
    {
        assert!(
            (a.as_f64().unwrap() - b.as_f64().unwrap()).abs() <= 0.05,
            "{a} against {b}"
        );
    }
    assert_eq!(doc["failures"][1]["group"], "SWBD 2");
    assert_eq!(doc["worst_case"]["group"].as_array().unwrap().len(), 12);
    let dir = tempfile::tempdir().unwrap();
    let relation = dir.path().join("site.csv");
    // a site whose seas are higher for the wind than Table 2-1's
    std::fs::write(
        &relation,
        "wind_mps,hs_m,tp_s,current_mps\n0,0,0,0.5\n10,3,8,0.6\n20,7,11,0.8\n30,11,13,1.0\n",
    )
    .unwrap();
    let plots = dir.path().join("plots");
    let own = stdout_json(&dpcap(&[
        "site",
        "--vessel",
        "psv-80",
        "--directions",
        "0:330:30",
        "--relation",
        relation.to_str().unwrap(),
        "--waves-offset",
        "-30",
        "--current-offset",
        "90",
        "--format",
        "json",
        "--plot",
        plots.to_str().unwrap(),
    ]));
    assert_eq!(
        own["offsets"],
        serde_json::json!({"waves_deg": -30.0, "current_deg": 90.0})
    );
    assert_eq!(own["strongest_wind_mps"], 30.0);
    assert!(
        std::fs::read_to_string(plots.join("site_limit_wind.svg"))
            .unwrap()
            .contains("<svg")
    );
    std::fs::write(
        &relation,
        "wind_mps,hs_m,tp_s,current_mps\n10,3,8,0.6\n5,3,8,0.6\n",
    )
    .unwrap();
    assert_clean_failure(
        &dpcap(&[
            "site",
            "--vessel",
            "psv-80",
            "--relation",
            relation.to_str().unwrap(),
        ]),
        "relation[1].wind_mps: must rise from row to row",
    );
}
