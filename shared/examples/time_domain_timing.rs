//! The time domain per simulated second (issue 20): the seed tug's 600 s station-keeping case
//! (paper-sk-160-8kn, as the paper grid runs it: recorded at 1 Hz) and one 3 h psv-80 Level 3
//! case at the beam limit (the whole 3 h), each the median of `RUNS` (default 15) one-core runs,
//! alternated: `cargo run --release -p dpcap-shared --example time_domain_timing`.
//!
//! `ONLY=tug` or `ONLY=psv` runs one of them (for callgrind); `DT=...` overrides the tug's step.
use std::time::Instant;

use dpcap_shared::Vessel;
use dpcap_shared::capability::level3::{Level3Case, Level3Options, case_scenario};
use dpcap_shared::simulation::builtin_scenarios::builtin_scenario;
use dpcap_shared::simulation::runner::simulate;
use dpcap_shared::simulation::scenario::Scenario;

fn tug_case() -> Scenario {
    let mut s = builtin_scenario("paper-sk-160-8kn").expect("built in");
    s.record_hz = 1.0;
    if let Some(dt) = std::env::var("DT").ok().and_then(|d| d.parse().ok()) {
        s.dt_s = dt;
    }
    s
}

fn psv_case(vessel: &Vessel) -> Scenario {
    let options = Level3Options::default();
    let r = options.resolve(vessel);
    let case = Level3Case {
        direction_deg: 90.0,
        wind_mps: 10.5,
        seed: 1,
        group: None,
    };
    let mut s = case_scenario(vessel, &options, &r, &case);
    if let Some(c) = s.criteria.as_mut() {
        c.stop_on_failure = false;
    }
    s
}

fn main() {
    let runs: usize = std::env::var("RUNS")
        .ok()
        .and_then(|r| r.parse().ok())
        .unwrap_or(15);
    let only = std::env::var("ONLY").unwrap_or_default();
    let tug = Vessel::builtin("tug-model").expect("built in");
    let psv = Vessel::builtin("psv-80").expect("built in");
    let mut cases = vec![];
    if only != "psv" {
        cases.push(("tug-model paper-sk-160-8kn 600 s", &tug, tug_case()));
    }
    if only != "tug" {
        cases.push((
            "psv-80 3 h Level 3 case, beam, 10.5 m/s",
            &psv,
            psv_case(&psv),
        ));
    }
    let mut times = vec![vec![]; cases.len()];
    let mut deviations = vec![0.0; cases.len()];
    for _ in 0..runs {
        for (k, (_, vessel, scenario)) in cases.iter().enumerate() {
            let start = Instant::now();
            let run = simulate(vessel, scenario).expect("the case runs");
            times[k].push(start.elapsed().as_secs_f64());
            deviations[k] = run.summary.max_position_error_m;
        }
    }
    for (((name, _, scenario), t), deviation) in cases.iter().zip(&mut times).zip(&deviations) {
        t.sort_by(f64::total_cmp);
        let median = t[t.len() / 2];
        println!(
            "{name} (dt {} s): median {:.2} ms of {runs}, {:.0} simulated s per CPU s, largest deviation {deviation:.15e} m",
            scenario.dt_s,
            median * 1e3,
            scenario.duration_s / median
        );
    }
}
