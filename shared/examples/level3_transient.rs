//! The transient of psv-80 losing a redundancy group at 600 s while it holds its intact Level 3
//! limit in one direction (docs/validation.md), three seeds of 3 h:
//! `cargo run --release -p dpcap-shared --example level3_transient -- [DIRECTION_DEG [WIND_MPS [GROUP]]]`.
use dpcap_shared::Vessel;
use dpcap_shared::capability::level3::{Level3Case, Level3Options, case_scenario};
use dpcap_shared::simulation::runner::simulate;
use dpcap_shared::simulation::scenario::FailureSpec;

fn main() {
    let mut args = std::env::args().skip(1);
    let direction_deg: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(90.0);
    let wind_mps: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(10.9);
    let group = args.next().unwrap_or_else(|| "SWBD 1".into());
    let vessel = Vessel::builtin("psv-80").expect("built in");
    let options = Level3Options::default();
    let r = options.resolve(&vessel);
    println!("from {direction_deg} deg, {wind_mps} m/s, {group} lost at 600 s");
    println!(
        "seed | max before | leaves 5 m after | 10 m after | at +300 s | at +30 min | at 3 h | heading at 3 h | recovered after"
    );
    for seed in 1..=3 {
        let case = Level3Case {
            direction_deg,
            wind_mps,
            seed,
            group: None,
        };
        let mut scenario = case_scenario(&vessel, &options, &r, &case);
        if let Some(c) = scenario.criteria.as_mut() {
            c.stop_on_failure = false;
        }
        scenario.failure = Some(FailureSpec {
            group: group.clone(),
            at_s: 600.0,
        });
        let run = simulate(&vessel, &scenario).expect("the case runs");
        let s = &run.series;
        let col = |name: &str| s.column(name).expect("a recorded channel");
        let (t, e, psi) = (
            col("t_s"),
            col("position_error_m"),
            col("heading_error_deg"),
        );
        let at = |time: f64| t.iter().position(|&x| x >= time).map_or(f64::NAN, |i| e[i]);
        let first_beyond = |limit: f64| {
            t.iter()
                .zip(e)
                .find(|&(&x, &d)| x > 600.0 && d > limit)
                .map_or("never".to_string(), |(x, _)| format!("{:.0} s", x - 600.0))
        };
        let before = t
            .iter()
            .zip(e)
            .filter(|&(&x, _)| x <= 600.0)
            .fold(0.0_f64, |m, (_, &d)| m.max(d));
        let outcome = run.summary.failure.as_ref();
        println!(
            "{seed} | {before:.2} m | {} | {} | {:.1} m | {:.1} m | {:.1} m | {:.1} deg | {}",
            first_beyond(5.0),
            first_beyond(10.0),
            at(900.0),
            at(2400.0),
            e[e.len() - 1],
            psi[psi.len() - 1],
            outcome
                .and_then(|f| f.recovery_time_s)
                .map_or("not".to_string(), |r| format!("{r:.0} s")),
        );
    }
}
