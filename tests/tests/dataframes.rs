//! Dataframes out of the API: `/cases` and the time series as Parquet, read by Python's polars
//! and pandas (pyarrow) exactly as a design tool would, with the column names, dtypes and values
//! of the JSON answers; `/cases` a page at a time (`limit`, `cursor`, `X-Next-Cursor`, `Link`)
//! and as NDJSON. The Python is the venv's of tests/run.sh (polars, pandas, pyarrow).

use std::collections::HashMap;
use std::process::Command;

use dpcap_tests::service::{Server, agent, assert_problem, call, submit, wait_done};
use serde_json::{Value, json};

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");

/// (status, headers by lower-case name, body bytes) of a GET.
fn get(url: &str) -> (u16, HashMap<String, String>, Vec<u8>) {
    let response = agent().get(url).call().expect("the server answers");
    let status = response.status().as_u16();
    let headers = response
        .headers()
        .iter()
        .map(|(k, v)| {
            let value = v.to_str().unwrap_or_default().to_string();
            (k.as_str().to_lowercase(), value)
        })
        .collect();
    let body = response
        .into_body()
        .with_config()
        .limit(64 << 20)
        .read_to_vec()
        .expect("a body");
    (status, headers, body)
}

fn json_of(url: &str) -> Value {
    let (status, _, body) = get(url);
    assert_eq!(status, 200, "{url}: {}", String::from_utf8_lossy(&body));
    serde_json::from_slice(&body).expect("JSON")
}

/// A server with a finished 2 x 2 tug sweep and a finished scenario: (server, sweep, scenario).
fn server_with_jobs(dir: &tempfile::TempDir) -> (Server, i64, i64) {
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let sweep = submit(
        &server,
        &json!({"kind": "sweep", "vessel": "tug-model", "speeds_kn": [6, 12],
                "directions_deg": [0, 90], "duration_s": 60}),
    )["id"]
        .as_i64()
        .expect("an id");
    let scenario = submit(
        &server,
        &json!({"kind": "scenario", "scenario": "paper-joystick"}),
    )["id"]
        .as_i64()
        .expect("an id");
    wait_done(&server, sweep, 300);
    wait_done(&server, scenario, 300);
    (server, sweep, scenario)
}

/// The venv's python3 with polars, pandas and pyarrow: fails (never skips) when they are missing.
fn python_with_dataframes() -> &'static str {
    let probe = Command::new("python3")
        .args(["-c", "import polars, pandas, pyarrow"])
        .output();
    match probe {
        Ok(out) if out.status.success() => "python3",
        Ok(out) => panic!(
            "python3 lacks polars, pandas or pyarrow ({}): run the suite with `bash tests/run.sh`, \
             whose venv has them, or `python3 -m pip install polars pandas pyarrow`",
            String::from_utf8_lossy(&out.stderr).trim()
        ),
        Err(e) => panic!("python3 does not run ({e}): run the suite with `bash tests/run.sh`"),
    }
}

fn run_python(code: &str, env: &[(&str, String)]) -> String {
    let mut command = Command::new(python_with_dataframes());
    command.arg("-c").arg(code);
    for (k, v) in env {
        command.env(k, v);
    }
    let out = command.output().expect("python3 runs");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

/// The checks in Python: every Parquet answer read by URL with `polars.read_parquet` and
/// `pandas.read_parquet` (pyarrow), against the JSON answers of the same endpoints.
const CHECKS: &str = r#"
import io, json, math, os, urllib.request
import polars as pl
import pandas as pd

server = os.environ["DPCAP_SERVER"]
sweep, scenario = os.environ["SWEEP"], os.environ["SCENARIO"]

def fetch(path):
    with urllib.request.urlopen(server + path) as r:
        return r.read()

def expected_polars(values):
    present = [v for v in values if v is not None]
    kinds = {type(v) for v in present}
    if kinds == {bool}:
        return pl.Boolean
    if kinds == {int}:
        return pl.Int64
    if kinds and kinds <= {int, float}:
        return pl.Float64
    return pl.String

def cell(v):
    # nested values are their JSON text
    return json.dumps(v, separators=(",", ":")) if isinstance(v, (dict, list)) else v

def same(a, b):
    if isinstance(a, float) and math.isnan(a):
        a = None
    if isinstance(b, str) and isinstance(a, str) and b.startswith(("{", "[")):
        return json.loads(a) == json.loads(b)
    return a == b

def check_records(job, check):
    docs = json.loads(fetch(f"/api/v1/jobs/{job}/cases"))
    url = f"{server}/api/v1/jobs/{job}/cases?format=parquet"
    df = pl.read_parquet(url)
    keys = sorted(docs[0])
    assert df.columns == keys, (df.columns, keys)
    assert df.height == len(docs)
    for k in keys:
        want = expected_polars([d.get(k) for d in docs])
        assert df.schema[k] == want, (k, df.schema[k], want)
    for row, doc in zip(df.to_dicts(), docs):
        for k in keys:
            assert same(row[k], cell(doc[k])), (k, row[k], doc[k])
    pdf = pd.read_parquet(io.BytesIO(fetch(f"/api/v1/jobs/{job}/cases?format=parquet")), engine="pyarrow")
    assert list(pdf.columns) == keys
    for row, doc in zip(pdf.to_dict("records"), docs):
        for k in keys:
            assert same(row[k], cell(doc[k])), (k, row[k], doc[k])
    check(df, pdf)
    print(f"cases {job}: {df.height} rows, {df.width} columns")

def sweep_columns(df, pdf):
    assert df.schema["case"] == pl.Int64 and df.schema["seed"] == pl.Int64
    assert df.schema["speed_kn"] == pl.Float64 and df.schema["direction_deg"] == pl.Float64
    assert df.schema["passed"] == pl.Boolean and df.schema["has_timeseries"] == pl.Boolean
    assert df.schema["worker"] == pl.String and df.schema["finished_at"] == pl.String
    assert str(pdf.dtypes["case"]) == "int64" and str(pdf.dtypes["speed_kn"]) == "float64"
    assert str(pdf.dtypes["passed"]) == "bool"
    assert sorted(df["speed_kn"].unique().to_list()) == [6.0, 12.0]

def scenario_columns(df, pdf):
    assert df.schema["case"] == pl.Int64 and df.schema["summary"] == pl.String
    assert "statistics" in json.loads(df["summary"][0])

def check_series(path):
    channels = fetch(path + "?format=csv").decode().splitlines()[0].split(",")
    series = json.loads(fetch(path))
    df = pl.read_parquet(f"{server}{path}?format=parquet")
    assert df.columns == channels and channels[0] == "t_s", (df.columns, channels)
    assert all(t == pl.Float64 for t in df.dtypes), df.schema
    for c in channels:
        assert df[c].to_list() == series[c], c
    pdf = pd.read_parquet(f"{server}{path}?format=parquet", engine="pyarrow")
    assert list(pdf.columns) == channels
    assert all(str(t) == "float64" for t in pdf.dtypes)
    assert pdf["x_m"].tolist() == series["x_m"]
    some = pl.read_parquet(f"{server}{path}?format=parquet&channels=x_m,position_error_m")
    assert some.columns == ["t_s", "x_m", "position_error_m"], some.columns
    print(f"series {path}: {df.height} samples, {df.width} channels")

check_records(sweep, sweep_columns)
check_records(scenario, scenario_columns)
check_series(f"/api/v1/jobs/{sweep}/cases/0/timeseries")
check_series(f"/api/v1/jobs/{scenario}/timeseries")
# a page as Parquet is a page: the cursor header comes with it
page = pl.read_parquet(f"{server}/api/v1/jobs/{sweep}/cases?format=parquet&limit=3")
assert page.height == 3, page.height
# past the end: a file without rows (nor columns: there is no row to infer them from)
empty = pl.read_parquet(f"{server}/api/v1/jobs/{sweep}/cases?format=parquet&cursor=99999")
assert empty.height == 0, empty
assert len(pd.read_parquet(f"{server}/api/v1/jobs/{sweep}/cases?format=parquet&cursor=99999")) == 0
print("dataframes ok", flush=True)
# every check has passed: leave without the interpreter's teardown, where the thread pools of
# polars and pyarrow together abort about one run in six ("terminate called without an active
# exception", after this line was printed)
os._exit(0)
"#;

#[test]
fn cases_and_time_series_as_parquet_read_by_polars_and_pandas_equal_the_json() {
    python_with_dataframes();
    let dir = tempfile::tempdir().unwrap();
    let (server, sweep, scenario) = server_with_jobs(&dir);
    let (status, headers, body) = get(&server.api(&format!("jobs/{sweep}/cases?format=parquet")));
    assert_eq!(status, 200);
    assert_eq!(headers["content-type"], "application/vnd.apache.parquet");
    assert_eq!(&body[..4], b"PAR1", "a Parquet file starts with its magic");
    let printed = run_python(
        CHECKS,
        &[
            ("DPCAP_SERVER", server.url.clone()),
            ("SWEEP", sweep.to_string()),
            ("SCENARIO", scenario.to_string()),
        ],
    );
    assert!(printed.contains("dataframes ok"), "{printed}");
}

/// The docs' dataframe example (the `python` block of docs/api.md that reads Parquet) runs
/// against a real server: polars reads the URLs itself.
#[test]
fn the_dataframe_example_in_the_api_docs_runs() {
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/api.md")).unwrap();
    let code = doc
        .split("```python\n")
        .skip(1)
        .filter_map(|block| block.split("```").next())
        .find(|block| block.contains("read_parquet"))
        .expect("a python block reading Parquet in docs/api.md");
    let dir = tempfile::tempdir().unwrap();
    let (server, sweep, _) = server_with_jobs(&dir);
    let printed = run_python(
        code,
        &[
            ("DPCAP_SERVER", server.url.clone()),
            ("DPCAP_JOB", sweep.to_string()),
        ],
    );
    assert!(printed.contains("direction_deg"), "{printed}");
}

/// Pages of `limit` concatenated are all the cases; the last page has no next; a cursor past the
/// end is an empty page; NDJSON is the same documents, one a line, whole or paged.
#[test]
fn cases_come_in_pages_by_cursor_and_as_ndjson() {
    let dir = tempfile::tempdir().unwrap();
    let (server, sweep, _) = server_with_jobs(&dir);
    let cases = server.api(&format!("jobs/{sweep}/cases"));
    let all = json_of(&cases);
    assert_eq!(all.as_array().map(Vec::len), Some(4));

    // pages of 3: the first names the next by X-Next-Cursor and Link, the second is the last
    let (status, h, body) = get(&format!("{cases}?limit=3"));
    assert_eq!(status, 200);
    let first: Vec<Value> = serde_json::from_slice(&body).unwrap();
    assert_eq!(first.len(), 3);
    assert_eq!(h["x-next-cursor"], first[2]["case"].to_string());
    let link = &h["link"];
    assert!(link.ends_with(">; rel=\"next\""), "{link}");
    let next = &link[1..link.find('>').unwrap()];
    assert_eq!(
        next,
        format!(
            "/api/v1/jobs/{sweep}/cases?limit=3&cursor={}",
            h["x-next-cursor"]
        )
    );
    let (_, h2, body) = get(&format!("{}{next}", server.url));
    let second: Vec<Value> = serde_json::from_slice(&body).unwrap();
    assert!(!h2.contains_key("x-next-cursor") && !h2.contains_key("link"));
    let joined: Vec<Value> = first.into_iter().chain(second).collect();
    assert_eq!(Value::from(joined), all);

    // a page holding the rest exactly has no next either; past the end is empty, without next
    let (_, h, _) = get(&format!("{cases}?limit=4"));
    assert!(!h.contains_key("x-next-cursor"));
    for cursor in ["3", "99999", "99999999999999999999999"] {
        let (status, h, body) = get(&format!("{cases}?limit=2&cursor={cursor}"));
        assert_eq!(
            (status, body.as_slice()),
            (200, b"[]".as_slice()),
            "{cursor}"
        );
        assert!(!h.contains_key("x-next-cursor") && !h.contains_key("link"));
    }

    // NDJSON: the same documents, one per line; paged with the same headers
    let (status, h, body) = get(&format!("{cases}?format=ndjson"));
    assert_eq!(
        (status, h["content-type"].as_str()),
        (200, "application/x-ndjson")
    );
    let lines: Vec<Value> = String::from_utf8(body)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON document a line"))
        .collect();
    assert_eq!(Value::from(lines), all);
    let (_, h, body) = get(&format!("{cases}?format=ndjson&limit=2&cursor=0"));
    let text = String::from_utf8(body).unwrap();
    assert_eq!(text.lines().count(), 2);
    assert_eq!(
        serde_json::from_str::<Value>(text.lines().next().unwrap()).unwrap(),
        all[1]
    );
    assert_eq!(h["x-next-cursor"], all[2]["case"].to_string());
    assert!(h["link"].contains("&format=ndjson>"), "{}", h["link"]);
    let (_, h, body) = get(&format!("{cases}?format=parquet&limit=2"));
    assert_eq!(&body[..4], b"PAR1");
    assert_eq!(h["x-next-cursor"], all[1]["case"].to_string());
}

/// A bad limit, cursor or format is a 422 naming the field; Parquet where an endpoint has none
/// too.
#[test]
fn bad_page_parameters_and_formats_are_refused_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let (server, sweep, _) = server_with_jobs(&dir);
    let cases = server.api(&format!("jobs/{sweep}/cases"));
    for (query, field) in [
        ("limit=0", "limit"),
        ("limit=10001", "limit"),
        ("limit=two", "limit"),
        ("limit=", "limit"),
        ("cursor=-1", "cursor"),
        ("cursor=abc", "cursor"),
        ("cursor=", "cursor"),
        ("format=csv", "format"),
    ] {
        let (s, k, b) = call("GET", &format!("{cases}?{query}"), None);
        assert_problem(s, &k, &b, 422, field);
        assert_eq!(b["errors"][0]["field"], field, "{query}: {b}");
    }
    // a sweep's polar has a Parquet form: one row per direction (the Python client reads it)
    let polar = agent()
        .get(&server.api(&format!("jobs/{sweep}/polar?format=parquet")))
        .call()
        .expect("the polar as Parquet");
    assert_eq!(
        polar.headers()["content-type"],
        "application/vnd.apache.parquet"
    );
    let bytes = polar.into_body().read_to_vec().expect("its bytes");
    assert!(bytes.starts_with(b"PAR1") && bytes.ends_with(b"PAR1"));
    for path in [
        format!("jobs/{sweep}/level3"),
        format!("jobs/{sweep}/compare/{sweep}"),
        "vessels/tug-model/static-polar".to_string(),
    ] {
        let (s, k, b) = call("GET", &server.api(&format!("{path}?format=parquet")), None);
        assert_problem(s, &k, &b, 422, "format");
        assert_eq!(b["errors"][0]["field"], "format", "{path}: {b}");
    }
}

/// An operability job's per-step results as Parquet, read by polars: one row per step,
/// condition and heading, whose workable shares per condition and heading are the JSON answer's.
const OPERABILITY_CHECKS: &str = r#"
import json, os, urllib.request
import polars as pl

server, job = os.environ["DPCAP_SERVER"], os.environ["JOB"]
answer = json.loads(urllib.request.urlopen(f"{server}/api/v1/jobs/{job}/operability").read())
df = pl.read_parquet(f"{server}/api/v1/jobs/{job}/operability?format=parquet")
assert df.columns == ["time", "month", "condition", "heading_deg", "utilisation", "workable"], df.columns
assert [str(t) for t in df.dtypes] == ["String", "Int64", "String", "Float64", "Float64", "Boolean"], df.dtypes
headings = answer["headings_deg"]
assert df.height == answer["hours"] * len(headings) * 3, df.height
assert df["time"][0] == answer["first_time"] and df["time"][-1] == answer["last_time"]
cases = [("intact", answer["intact"])] + [(f["group"], f) for f in answer["failures"]]
for name, case in cases:
    shares = (df.filter(pl.col("condition") == name).group_by("heading_deg")
              .agg(pl.col("workable").mean()).sort("heading_deg"))
    assert shares["heading_deg"].to_list() == headings
    for got, want in zip(shares["workable"].to_list(), case["workable_share"]):
        assert abs(got - want) < 1e-12, (name, got, want)
print("operability dataframe ok", flush=True)
os._exit(0)
"#;

#[test]
fn an_operability_answer_per_step_as_parquet_has_the_json_shares() {
    python_with_dataframes();
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let (status, stored) = dpcap_tests::service::upload_hindcast(
        &server,
        "",
        &dpcap_tests::service::hindcast_text(None),
    );
    assert_eq!(status, 201, "{stored}");
    let job = submit(
        &server,
        &json!({"kind": "operability", "vessel": "psv-80", "hindcast": stored["id"],
                "options": {"headings_deg": [0.0, 45.0, 90.0], "failures": true}}),
    )["id"]
        .as_i64()
        .expect("an id");
    wait_done(&server, job, 120);
    let out = run_python(
        OPERABILITY_CHECKS,
        &[
            ("DPCAP_SERVER", server.url.clone()),
            ("JOB", job.to_string()),
        ],
    );
    assert!(out.contains("operability dataframe ok"), "{out}");
}

/// A hindcast as pandas writes it (`to_parquet`: nanosecond UTC timestamps, float columns, a
/// null where a value is missing) reads as the same series as its CSV: the command line and the
/// upload answer the same, and a missing value names its Parquet row.
#[test]
fn a_hindcast_in_parquet_reads_as_its_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("gale.csv");
    let parquet = dir.path().join("gale.parquet");
    let broken = dir.path().join("broken.parquet");
    std::fs::write(&csv, dpcap_tests::service::hindcast_text(None)).unwrap();
    run_python(
        r##"
import os
import pandas as pd
df = pd.read_csv(os.environ["CSV"], comment="#")
df["time"] = pd.to_datetime(df["time"], utc=True)
df.to_parquet(os.environ["PARQUET"], index=False)
df.loc[4, "hs"] = float("nan")
df.to_parquet(os.environ["BROKEN"], index=False)
"##,
        &[
            ("CSV", csv.display().to_string()),
            ("PARQUET", parquet.display().to_string()),
            ("BROKEN", broken.display().to_string()),
        ],
    );
    let operability = |file: &std::path::Path| -> Value {
        let out = Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
            .args(["operability", "--vessel", "psv-80", "--hindcast"])
            .arg(file)
            // the CSV's comments name NORA3's waves (towards); the Parquet file has none
            .args([
                "--wave-convention",
                "towards",
                "--headings",
                "0:330:30",
                "--failures",
            ])
            .args(["--window-hours", "6", "--format", "json"])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let (a, b) = (operability(&csv), operability(&parquet));
    for key in [
        "hours",
        "first_time",
        "last_time",
        "intact",
        "worst_case",
        "best_heading",
    ] {
        assert_eq!(a[key], b[key], "{key}");
    }
    assert_eq!(b["hours"], 120);
    let out = Command::new(env!("CARGO_BIN_EXE_it-dpcap"))
        .args(["operability", "--vessel", "psv-80", "--hindcast"])
        .arg(&broken)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(stderr.contains("row 5, column 'hs'"), "{stderr}");

    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0"],
    );
    let upload = |bytes: Vec<u8>| {
        agent()
            .post(&server.api("hindcasts?name=gale.parquet&wave_convention=towards"))
            .header("content-type", "application/vnd.apache.parquet")
            .config()
            .http_status_as_error(false)
            .build()
            .send(&bytes[..])
            .unwrap()
    };
    let mut response = upload(std::fs::read(&parquet).unwrap());
    assert_eq!(response.status().as_u16(), 201);
    let stored: Value =
        serde_json::from_str(&response.body_mut().read_to_string().unwrap()).unwrap();
    assert_eq!(stored["summary"]["steps"], 120, "{stored}");
    assert_eq!(stored["summary"]["first_time"], a["first_time"]);
    let mut refused = upload(std::fs::read(&broken).unwrap());
    assert_eq!(refused.status().as_u16(), 422);
    let problem = refused.body_mut().read_to_string().unwrap();
    assert!(problem.contains("row 5, column 'hs'"), "{problem}");
}

/// A design study's report as Parquet, read by URL with polars: one row per variant whose values,
/// installed power, status and numbers are the JSON report's, and the same rows as its CSV.
#[test]
fn a_studys_variants_as_parquet_read_by_polars_equal_the_json() {
    python_with_dataframes();
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(SERVER, &dir.path().join("dpcap.sqlite"), &[]);
    let job = submit(
        &server,
        &json!({"kind": "study", "vessel": "psv-80",
                "axes": [{"path": "thrusters.BT1.power_kw", "values": [-100.0, 600.0, 900.0, 1200.0]}],
                "links": [{"path": "thrusters.BT2.power_kw", "follows": "thrusters.BT1.power_kw"}]}),
    )["id"]
    .as_i64()
    .expect("an id");
    wait_done(&server, job, 120);
    let out = run_python(
        r#"
import io, json, os, urllib.request
import polars as pl
base = f"{os.environ['DPCAP_SERVER']}/api/v1/jobs/{os.environ['JOB']}/study"
doc = json.load(urllib.request.urlopen(base))
df = pl.read_parquet(base + "?format=parquet")
csv = pl.read_csv(io.BytesIO(urllib.request.urlopen(base + "?format=csv").read()))
assert df.height == len(doc["variants"]) == 4, df
assert df.sort("thrusters.BT1.power_kw").equals(csv.sort("thrusters.BT1.power_kw").select(df.columns)), (df, csv)
for row, v in zip(df.iter_rows(named=True), doc["variants"]):
    assert row["thrusters.BT1.power_kw"] == v["values"]["thrusters.BT1.power_kw"]
    assert row["thrusters.BT2.power_kw"] == v["values"]["thrusters.BT2.power_kw"]
    assert row["status"] == v["status"]
    assert row["installed_power_kw"] == v["installed_power_kw"]
    l = v.get("level1")
    assert row["notation"] == (l["notation"] if l else None)
    assert row["D"] == (l["numbers"]["D"] if l else None)
assert df["status"][0] != "ok" and df["A"][0] is None, df
print("study dataframe ok")
"#,
        &[
            ("DPCAP_SERVER", server.url.clone()),
            ("JOB", job.to_string()),
        ],
    );
    assert!(out.contains("study dataframe ok"), "{out}");
}
