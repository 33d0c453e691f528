//! One 3 h psv-80 Level 3 case (beam, 14 m/s, seed 1), timed, with the cone programs its
//! allocator solved: `cargo run --release -p dpcap-shared --example level3_case_timing`.
use dpcap_shared::Vessel;
use dpcap_shared::capability::level3::{Level3Case, Level3Options, case_scenario};
use std::sync::atomic::Ordering;

fn main() {
    let vessel = Vessel::builtin("psv-80").expect("psv-80 is built in");
    let options = Level3Options::default();
    let r = options.resolve(&vessel);
    let cases: Vec<(f64, f64)> = match std::env::args().nth(1) {
        Some(d) => vec![(
            d.parse().expect("a direction"),
            std::env::args()
                .nth(2)
                .and_then(|w| w.parse().ok())
                .unwrap_or(10.5),
        )],
        None => vec![(90.0, 14.0), (90.0, 10.5), (20.0, 20.0), (0.0, 25.0)],
    };
    for (direction_deg, wind_mps) in cases {
        let case = Level3Case {
            direction_deg,
            wind_mps,
            seed: 1,
            group: None,
        };
        let mut scenario = case_scenario(&vessel, &options, &r, &case);
        if let Some(c) = scenario.criteria.as_mut() {
            c.stop_on_failure = false;
        }
        let before = dpcap_shared::allocation::sector::SOLVES.load(Ordering::Relaxed);
        let start = std::time::Instant::now();
        let run =
            dpcap_shared::simulation::runner::simulate(&vessel, &scenario).expect("the case runs");
        let elapsed = start.elapsed();
        let solves = dpcap_shared::allocation::sector::SOLVES.load(Ordering::Relaxed) - before;
        println!(
            "from {direction_deg} deg, {wind_mps} m/s: {:.3} s, {solves} cone programs, max deviation {:.2} m",
            elapsed.as_secs_f64(),
            run.summary.max_position_error_m
        );
    }
}
