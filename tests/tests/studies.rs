//! Design studies through the service as deployed: `dpcap-server --workers 0` as the coordinator,
//! two `dpcap-worker` processes over zenoh, a SQLite file, HTTP. A study's variants are work
//! items kept by the content hash of each variant's own vessel: the report equals the model
//! library's, a rerun reuses what it can and recomputes what a change touched.

use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::Level1Options;
use dpcap_shared::capability::study::design::{Axis, Design, Link};
use dpcap_shared::capability::study::{Objective, Study, run_study};
use dpcap_shared::work::parallel::AllVariants;
use dpcap_tests::service::{Server, assert_problem, call, rerun, submit, wait_done, worker};
use serde_json::{Value, json};

const SERVER: &str = env!("CARGO_BIN_EXE_it-server");
const WORKER: &str = env!("CARGO_BIN_EXE_it-worker");

/// psv-80's bow tunnels' power, BT2 kept equal to BT1, for at least D = 4.
fn tunnel_study(to_kw: f64) -> Value {
    json!({"kind": "study", "vessel": "psv-80",
           "axes": [{"path": "thrusters.BT1.power_kw", "values": {"from": 600.0, "to": to_kw, "step": 100.0}}],
           "links": [{"path": "thrusters.BT2.power_kw", "follows": "thrusters.BT1.power_kw"}],
           "target": "L1(0, 0, NA, 4)"})
}

/// The model library's `tunnel_study(1200.0)`: BT1 600 to 1200 kW by 100, BT2 with it, D >= 4.
fn tunnel_library_study(details: bool, resolution: Option<f64>) -> Study {
    Study {
        design: Design::Full,
        axes: vec![Axis {
            path: "thrusters.BT1.power_kw".into(),
            values: (6..=12).map(|k| f64::from(k) * 100.0).collect(),
        }],
        links: vec![Link {
            path: "thrusters.BT2.power_kw".into(),
            follows: "thrusters.BT1.power_kw".into(),
        }],
        objective: Objective::Level1 {
            options: Level1Options::default(),
            details,
        },
        target: Some("L1(0, 0, NA, 4)".parse().unwrap()),
        resolution,
    }
}

fn report(server: &Server, id: i64) -> Value {
    let (status, _, doc) = call("GET", &server.api(&format!("jobs/{id}/study")), None);
    assert_eq!(status, 200, "{doc}");
    doc
}

/// The coordinator (`--workers 0`) and two worker processes over zenoh, its database in `dir`.
fn on_two_workers(dir: &std::path::Path) -> (Server, [dpcap_tests::service::Process; 2]) {
    let port = dpcap_tests::service::free_port();
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let server = Server::start(
        SERVER,
        &dir.join("dpcap.sqlite"),
        &["--workers", "0", "--zenoh-listen", &endpoint],
    );
    let workers = [worker(WORKER, &endpoint, 1), worker(WORKER, &endpoint, 1)];
    (server, workers)
}

/// (reused, recomputed) of a 202.
fn counts(accepted: &Value) -> (i64, i64) {
    (
        accepted["reused"].as_i64().unwrap(),
        accepted["recomputed"].as_i64().unwrap(),
    )
}

#[test]
fn a_study_on_two_workers_equals_the_librarys_and_reruns_recompute_only_what_changed() {
    let dir = tempfile::tempdir().unwrap();
    let (server, _workers) = on_two_workers(dir.path());

    let first = submit(&server, &tunnel_study(1200.0));
    assert_eq!(first["total"], 7, "{first}");
    let id = first["id"].as_i64().unwrap();
    wait_done(&server, id, 300);
    let doc = report(&server, id);

    // the model library's study of the same vessel, in process
    let psv = Vessel::builtin("psv-80").unwrap();
    let study = tunnel_library_study(true, None);
    let library = run_study(&psv, &study, &AllVariants).unwrap();
    assert_eq!(doc, serde_json::to_value(&library).unwrap());
    assert_eq!(doc["least"]["value"], 1000.0, "{}", doc["least"]);
    assert_eq!(doc["least"]["below"], 900.0);
    assert_eq!(doc["variants"][3]["installed_power_kw"], 5800.0);

    let (status, kind, _) = call(
        "GET",
        &server.api(&format!("jobs/{id}/study?format=csv")),
        None,
    );
    assert_eq!((status, kind.as_str()), (200, "text/csv"));
    let (_, _, csv) = call(
        "GET",
        &server.api(&format!("jobs/{id}/study?format=csv")),
        None,
    );
    let text = csv.as_str().unwrap_or_default();
    assert!(text.starts_with("thrusters.BT1.power_kw,thrusters.BT2.power_kw,installed_power_kw,"));
    assert_eq!(text.lines().count(), 8, "{text}");

    // the same study again: nothing to compute
    let again = submit(&server, &tunnel_study(1200.0));
    assert_eq!(
        (counts(&again), again["status"].clone()),
        ((7, 0), json!("done"))
    );
    // an axis two values longer: only the two new variants are computed
    let longer = submit(&server, &tunnel_study(1400.0));
    assert_eq!(counts(&longer), (7, 2), "{longer}");
    wait_done(&server, longer["id"].as_i64().unwrap(), 300);

    // the base vessel's tunnel power changes: every variant sets it, so none of them changed
    let (_, _, current) = call("GET", &server.api("vessels/psv-80"), None);
    let mut vessel = current["vessel"].clone();
    let bt1 = vessel["thrusters"]
        .as_array()
        .unwrap()
        .iter()
        .position(|t| t["name"] == "BT1")
        .unwrap();
    vessel["thrusters"][bt1]["power_kw"] = json!(1100.0);
    let put = |v: &Value| {
        let (status, _, put) = call("PUT", &server.api("vessels/psv-80"), Some(&v.to_string()));
        assert_eq!(status, 201, "{put}");
    };
    put(&vessel);
    let same = rerun(&server, id);
    assert_eq!(
        (same["revision"].clone(), counts(&same)),
        (json!(2), (7, 0)),
        "{same}"
    );
    // its hull changes: every variant is recomputed
    let area = vessel["wind"]["lateral_area"].as_f64().unwrap();
    vessel["wind"]["lateral_area"] = json!(area * 1.2);
    put(&vessel);
    let hull = rerun(&server, id);
    assert_eq!(
        (hull["revision"].clone(), counts(&hull)),
        (json!(3), (0, 7)),
        "{hull}"
    );
    let hull_id = hull["id"].as_i64().unwrap();
    wait_done(&server, hull_id, 300);
    let bigger = report(&server, hull_id);
    let limit =
        |doc: &Value, k: usize| doc["variants"][k]["level1"]["intact"]["limit_wind_mps"].clone();
    let (before, after) = (limit(&doc, 3), limit(&bigger, 3));
    let pairs = before
        .as_array()
        .unwrap()
        .iter()
        .zip(after.as_array().unwrap());
    assert!(
        pairs.clone().all(|(b, a)| a.as_f64() <= b.as_f64())
            && pairs.clone().any(|(b, a)| a.as_f64() < b.as_f64()),
        "a larger wind area holds less wind, never more"
    );
}

/// A study asked to refine its least value grows by rounds: the coordinator plans each round
/// from the variants stored when the last one is in, the workers compute it, and the report
/// equals the library's search in process (the same rounds, the same values). The event
/// stream follows it to the end; the same study again reuses every round.
#[test]
fn a_refined_least_value_grows_the_job_by_rounds_and_equals_the_librarys_search() {
    let dir = tempfile::tempdir().unwrap();
    let port = dpcap_tests::service::free_port();
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "0", "--zenoh-listen", &endpoint],
    );
    let _workers = [worker(WORKER, &endpoint, 1), worker(WORKER, &endpoint, 1)];
    let mut request = tunnel_study(1200.0);
    request["resolution"] = json!(5.0);
    request["details"] = json!(false);
    let first = submit(&server, &request);
    assert_eq!(first["total"], 7, "{first}");
    let id = first["id"].as_i64().unwrap();
    let events = dpcap_tests::service::events(&server, id);
    assert_eq!(
        events.last().map(|e| e.0.as_str()),
        Some("end"),
        "{events:?}"
    );
    let job = wait_done(&server, id, 300);
    // 100 kW to 5 in halvings: five rounds of one variant each
    assert_eq!(job["progress"], json!({"done": 12, "total": 12}), "{job}");
    let doc = report(&server, id);

    let study = tunnel_library_study(false, Some(5.0));
    let psv = Vessel::builtin("psv-80").unwrap();
    let library = run_study(&psv, &study, &AllVariants).unwrap();
    assert_eq!(doc, serde_json::to_value(&library).unwrap());
    let least = &doc["least"];
    let (found, below) = (
        least["value"].as_f64().unwrap(),
        least["below"].as_f64().unwrap(),
    );
    assert!(
        found > 900.0 && found <= 1000.0 && found - below <= 5.0,
        "{least}"
    );
    assert_eq!(least["refinement"]["method"], "bisection", "{least}");
    assert_eq!(
        least["refinement"]["evaluated"].as_array().unwrap().len(),
        5
    );

    // again: the grid reused at once, every round reused as it is planned
    let again = submit(&server, &request);
    assert_eq!(counts(&again), (7, 0), "{again}");
    let again = wait_done(&server, again["id"].as_i64().unwrap(), 60);
    assert_eq!(
        (again["progress"]["total"].clone(), again["reused"].clone()),
        (json!(12), json!(12)),
        "{again}"
    );
}

#[test]
fn a_bad_study_is_refused_naming_its_field_and_a_bad_variant_fails_alone() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start(
        SERVER,
        &dir.path().join("dpcap.sqlite"),
        &["--workers", "1"],
    );
    let refused = |job: Value, field: &str, needle: &str| {
        let (status, kind, body) = call("POST", &server.api("jobs"), Some(&job.to_string()));
        assert_problem(status, &kind, &body, 422, needle);
        assert_eq!(body["errors"][0]["field"], field, "{body}");
    };
    refused(
        json!({"kind": "study", "vessel": "psv-80", "axes": [{"path": "thrusters.BT1.power_kv", "values": [1.0]}]}),
        "axes[0].path",
        "near it: thrusters.BT1.power_kw",
    );
    refused(
        json!({"kind": "study", "vessel": "psv-80", "axes": [
            {"path": "hull.lpp", "values": {"from": 60.0, "to": 100.0, "step": 0.01}},
            {"path": "hull.beam", "values": {"from": 10.0, "to": 30.0, "step": 0.1}}]}),
        "design",
        "more than the limit of 100000",
    );
    refused(
        json!({"kind": "study", "vessel": "psv-80", "axes": [{"path": "hull.lpp", "values": [80.0]}], "target": "L1(8, 6)"}),
        "target",
        "is not a target like",
    );
    refused(
        json!({"kind": "study", "vessel": "psv-80", "axes": [{"path": "hull.lpp", "values": [80.0, 90.0]}],
               "resolution": 1.0}),
        "resolution",
        "needs a target on a one-axis full study",
    );
    refused(
        json!({"kind": "study", "vessel": "psv-80", "axes": [{"path": "hull.lpp", "values": [80.0, 90.0]}],
               "target": "L1(8, 6, NA, NA)", "resolution": 0.0}),
        "resolution",
        "must be a positive number",
    );
    refused(
        json!({"kind": "study", "vessel": "psv-80", "axes": [{"path": "hull.lpp", "values": [80.0]}],
               "links": [{"path": "wind.lateral_area", "follows": "hull.beam"}]}),
        "links",
        "not an axis",
    );

    // a negative power is no vessel: that variant says why, the others are computed
    let accepted = submit(
        &server,
        &json!({"kind": "study", "vessel": "psv-80",
                "axes": [{"path": "thrusters.BT1.power_kw", "values": [-100.0, 900.0]}]}),
    );
    let id = accepted["id"].as_i64().unwrap();
    wait_done(&server, id, 300);
    let doc = report(&server, id);
    let bad = &doc["variants"][0];
    assert!(
        bad["status"]
            .as_str()
            .unwrap()
            .contains("thrusters.BT1.power_kw"),
        "{bad}"
    );
    assert!(bad.get("level1").is_none() && bad["installed_power_kw"].is_null());
    assert_eq!(doc["variants"][1]["status"], "ok");
    let (status, _, listed) = call("GET", &server.api("vessels/psv-80/parameters"), None);
    assert_eq!(status, 200);
    assert!(
        listed
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["path"] == "thrusters.BT1.power_kw" && p["value"] == 900.0),
        "{listed}"
    );
}

/// An operability study through the service as deployed (a stored hindcast, two workers): its
/// report equals the model library's in-process study on the same weather as JSON; a rerun
/// reuses every variant; a target or a field that does not fit the objective is a 422 naming it.
#[test]
fn an_operability_study_on_two_workers_equals_the_librarys_and_a_misfit_is_refused() {
    use dpcap_shared::capability::site::hindcast::{ConventionChoice, ReadOptions, read_csv};
    use dpcap_shared::capability::site::utilisation::SiteOptions;
    use dpcap_shared::capability::study::objectives::{OperabilitySpec, StudyWeather};
    use dpcap_tests::service::{hindcast_text, upload_hindcast};
    let dir = tempfile::tempdir().unwrap();
    let (server, _workers) = on_two_workers(dir.path());
    let text = hindcast_text(None);
    let (status, stored) = upload_hindcast(&server, "?name=gale.csv", &text);
    assert_eq!(status, 201, "{stored}");
    let hindcast = stored["id"].as_str().unwrap().to_string();
    let job = json!({"kind": "study", "vessel": "psv-80", "objective": "operability",
        "hindcast": hindcast, "headings_deg": {"from": 0.0, "to": 330.0, "step": 30.0},
        "failures": true, "utilisation_limit": 0.8, "edition": "2016",
        "axes": [{"path": "thrusters.BT1.power_kw", "values": [300.0, 600.0, 900.0]}],
        "links": [{"path": "thrusters.BT2.power_kw", "follows": "thrusters.BT1.power_kw"}],
        "target": "60%"});
    let accepted = submit(&server, &job);
    assert_eq!(accepted["total"], 3, "{accepted}");
    let id = accepted["id"].as_i64().unwrap();
    wait_done(&server, id, 300);
    let doc = report(&server, id);

    // in process: the same text read as the upload reads it, the same objective
    let reading = ReadOptions::asked(
        text.as_bytes(),
        std::iter::empty(),
        [ConventionChoice::Auto; 3],
        None,
        false,
    )
    .unwrap();
    let series = read_csv(text.as_bytes(), &reading).unwrap();
    let study = Study {
        design: Design::Full,
        axes: vec![Axis {
            path: "thrusters.BT1.power_kw".into(),
            values: vec![300.0, 600.0, 900.0],
        }],
        links: vec![Link {
            path: "thrusters.BT2.power_kw".into(),
            follows: "thrusters.BT1.power_kw".into(),
        }],
        objective: Objective::Operability(OperabilitySpec {
            site: SiteOptions {
                edition: dpcap_shared::thrust::Edition::Dnv2016,
                ..SiteOptions::default()
            },
            headings_deg: (0..12).map(|k| f64::from(k) * 30.0).collect(),
            failures: true,
            utilisation_limit: 0.8,
            weather: StudyWeather::Hindcast { series },
        }),
        target: Some("60%".parse().unwrap()),
        resolution: None,
    };
    let library = run_study(&Vessel::builtin("psv-80").unwrap(), &study, &AllVariants).unwrap();
    assert_eq!(doc, serde_json::to_value(&library).unwrap());
    assert_eq!(doc["objective"], "operability");
    assert!(doc["variants"][2]["operability"]["worst_case"]["best_heading"].is_number());
    let (_, _, csv) = call(
        "GET",
        &server.api(&format!("jobs/{id}/study?format=csv")),
        None,
    );
    let header = csv
        .as_str()
        .unwrap_or_default()
        .lines()
        .next()
        .unwrap_or_default()
        .to_string();
    assert!(
        header.ends_with("worst_case_best_heading_workable_share"),
        "{header}"
    );
    // the same study again: every variant reused (the weather is in the objective's digest)
    let again = submit(&server, &job);
    assert_eq!(counts(&again), (3, 0), "{again}");
    // another limit is another objective: every variant recomputed
    let mut stricter = job.clone();
    stricter["utilisation_limit"] = json!(0.5);
    assert_eq!(counts(&submit(&server, &stricter)), (0, 3));

    let refused = |job: Value, field: &str, needle: &str| {
        let (status, kind, body) = call("POST", &server.api("jobs"), Some(&job.to_string()));
        assert_problem(status, &kind, &body, 422, needle);
        assert_eq!(body["errors"][0]["field"], field, "{body}");
    };
    let with = |key: &str, value: Value| {
        let mut j = job.clone();
        j[key] = value;
        j
    };
    refused(
        with("target", json!("L1(8, 6, 5, 3)")),
        "target",
        "fits the level1 objective, not operability",
    );
    refused(with("target", json!("15 m/s")), "target", "not operability");
    refused(with("relation", json!([])), "relation", "does not take it");
    refused(
        with("hindcast", json!("no-such")),
        "hindcast",
        "no hindcast",
    );
    refused(
        with("utilisation_limit", json!(0.0)),
        "utilisation_limit",
        "",
    );
    refused(
        json!({"kind": "study", "vessel": "psv-80", "objective": "level2-site",
               "axes": [{"path": "hull.lpp", "values": [80.0]}], "target": "90%"}),
        "target",
        "fits the operability objective, not level2-site",
    );
    refused(
        json!({"kind": "study", "vessel": "psv-80", "objective": "operability",
               "axes": [{"path": "hull.lpp", "values": [80.0]}]}),
        "hindcast",
        "needs a hindcast",
    );
    // Level 2-Site through the service: the library's limits too
    let site = json!({"kind": "study", "vessel": "psv-80", "objective": "level2-site",
        "directions_deg": [0.0, 90.0, 180.0], "failures": true, "waves_offset_deg": 30.0,
        "axes": [{"path": "thrusters.BT1.power_kw", "values": [600.0]}], "target": "5 m/s"});
    let accepted = submit(&server, &site);
    let site_id = accepted["id"].as_i64().unwrap();
    wait_done(&server, site_id, 300);
    let doc = report(&server, site_id);
    let study = Study {
        design: Design::Full,
        axes: vec![Axis {
            path: "thrusters.BT1.power_kw".into(),
            values: vec![600.0],
        }],
        links: vec![],
        objective: Objective::Level2Site(
            dpcap_shared::capability::study::objectives::Level2SiteSpec {
                site: SiteOptions::default(),
                relation: None,
                offsets: dpcap_shared::capability::site::site_limits::Offsets {
                    waves_deg: 30.0,
                    current_deg: 0.0,
                },
                directions_deg: vec![0.0, 90.0, 180.0],
                failures: true,
            },
        ),
        target: Some("5 m/s".parse().unwrap()),
        resolution: None,
    };
    let library = run_study(&Vessel::builtin("psv-80").unwrap(), &study, &AllVariants).unwrap();
    assert_eq!(doc, serde_json::to_value(&library).unwrap());
}

/// A Level 3 study through the service: each variant's time-domain search runs on a worker as
/// one item, and the report equals the library's in process; Level 3 fields are refused for
/// another objective, and a bad Level 3 option is named under `level3.`.
#[test]
fn a_level3_study_on_two_workers_equals_the_librarys() {
    let dir = tempfile::tempdir().unwrap();
    let (server, _workers) = on_two_workers(dir.path());
    let options = json!({"directions_deg": [90.0], "seeds": 1, "duration_s": 1200.0});
    let accepted = submit(
        &server,
        &json!({"kind": "study", "vessel": "psv-80", "objective": "level3", "level3": options,
                "axes": [{"path": "thrusters.BT1.power_kw", "values": [600.0, 900.0]}],
                "links": [{"path": "thrusters.BT2.power_kw", "follows": "thrusters.BT1.power_kw"}],
                "target": "L3(0, 6, NA, NA)"}),
    );
    let id = accepted["id"].as_i64().unwrap();
    wait_done(&server, id, 300);
    let doc = report(&server, id);
    let study = Study {
        design: Design::Full,
        axes: vec![Axis {
            path: "thrusters.BT1.power_kw".into(),
            values: vec![600.0, 900.0],
        }],
        links: vec![Link {
            path: "thrusters.BT2.power_kw".into(),
            follows: "thrusters.BT1.power_kw".into(),
        }],
        objective: Objective::Level3 {
            options: serde_json::from_value(options).unwrap(),
        },
        target: Some("L3(0, 6, NA, NA)".parse().unwrap()),
        resolution: None,
    };
    let psv = Vessel::builtin("psv-80").unwrap();
    let library = run_study(&psv, &study, &AllVariants).unwrap();
    assert_eq!(doc, serde_json::to_value(&library).unwrap());
    assert_eq!(doc["objective"], "level3");
    assert!(
        doc["variants"][1]["level3"]["notation"]
            .as_str()
            .is_some_and(|n| n.starts_with("DP capability-L3("))
    );

    let refused = |job: Value, field: &str| {
        let (status, kind, body) = call("POST", &server.api("jobs"), Some(&job.to_string()));
        assert_problem(status, &kind, &body, 422, field);
        assert_eq!(body["errors"][0]["field"], field, "{body}");
    };
    refused(
        json!({"kind": "study", "vessel": "psv-80", "level3": {"seeds": 1},
               "axes": [{"path": "thrusters.BT1.power_kw", "values": [900.0]}]}),
        "level3",
    );
    refused(
        json!({"kind": "study", "vessel": "psv-80", "objective": "level3", "level3": {"seeds": 0},
               "axes": [{"path": "thrusters.BT1.power_kw", "values": [900.0]}]}),
        "level3.seeds",
    );
}
