//! The tug's onset transients at the steps given as arguments, the ones a larger step gets
//! wrong first (docs/benchmarks.md, "The step"): the joystick's heading after 15 s of crabbing,
//! and the 10 deg, 11 kn station-keeping case's heading peak and failure time.
//! `cargo run --release -p dpcap-shared --example step_transients 0.1 0.05 1/30 0.005`
use dpcap_shared::Vessel;
use dpcap_shared::simulation::builtin_scenarios::{builtin_scenario, station_keeping};
use dpcap_shared::simulation::runner::simulate;
use dpcap_shared::simulation::scenario::Scenario;

fn parse_step(text: &str) -> f64 {
    match text.split_once('/') {
        Some((a, b)) => a.parse::<f64>().expect("a step") / b.parse::<f64>().expect("a step"),
        None => text.parse().expect("a step"),
    }
}

fn at_step(mut s: Scenario, dt: f64) -> Scenario {
    s.dt_s = dt;
    s.record_hz = s.record_hz.min(1.0 / dt);
    s
}

fn main() {
    let tug = Vessel::builtin("tug-model").expect("built in");
    for dt in std::env::args().skip(1).map(|a| parse_step(&a)) {
        let joystick = at_step(builtin_scenario("paper-joystick").expect("built in"), dt);
        let run = simulate(&tug, &joystick).expect("the joystick runs");
        let (t, psi) = (
            run.series.column("t_s").expect("t"),
            run.series.column("psi_deg").expect("psi"),
        );
        let at_15 = t.iter().position(|&v| v >= 15.0).expect("15 s");
        let gusty = at_step(station_keeping("onset", 11.0, 10.0, 60.0, 1), dt);
        let run = simulate(&tug, &gusty).expect("the case runs");
        println!(
            "dt {dt:.5} s: joystick heading at 15 s {:.3} deg; 10 deg 11 kn heading peak {:.3} deg, failed at {:?} s",
            psi[at_15], run.summary.max_heading_error_deg, run.summary.failure_time_s
        );
    }
}
