//! The tug's adaptive limits (19 directions, 600 s, resolution 0.01 kn) at the steps given as
//! arguments, each against the last: `cargo run --release -p dpcap-shared --example
//! step_convergence 0.05 0.025` (docs/benchmarks.md, "The time domain").
use dpcap_shared::Vessel;

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    let vessel = Vessel::builtin("tug-model").expect("built in");
    let directions: Vec<f64> = (0..19).map(|i| f64::from(i) * 10.0).collect();
    let starts = common::static_limits_kn(&vessel, &directions);
    let steps: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("a step"))
        .collect();
    let mut all = vec![];
    for &dt in &steps {
        let t = std::time::Instant::now();
        all.push(common::adaptive_limits_at_step(
            &vessel,
            &directions,
            &starts,
            dt,
        ));
        eprintln!("dt {dt}: {:.1} s", t.elapsed().as_secs_f64());
    }
    let Some(last) = all.last() else {
        eprintln!("give the steps to compare, in s");
        return;
    };
    for (k, d) in directions.iter().enumerate() {
        let row: Vec<String> = all
            .iter()
            .map(|l| format!("{:.3}", l[k].limit_kn))
            .collect();
        let worst = all
            .iter()
            .map(|l| (l[k].limit_kn / last[k].limit_kn - 1.0).abs())
            .fold(0.0, f64::max);
        println!(
            "{d:5.0} deg: {} (largest change {:.2} %)",
            row.join("  "),
            worst * 100.0
        );
    }
}
