//! Median and 99th percentile of one static capability question on psv-80's Level 1 sets
//! (random directions, weather and loads; every condition, both editions): the largest scale
//! and the yes-or-no question, by the ray cast and by the cone programs alone, each question
//! timed on its own: `cargo run --release -p dpcap-shared --example feasibility_timing`
//! (docs/benchmarks.md). Environment: `NEAR=1` loads near the limit (0.7-1.3 of the largest
//! scale) instead of random ones; `COUNT=1` one pass of each question kind, for instruction
//! counts.
use std::time::Instant;

use dpcap_shared::thrust::thruster_sets::ConditionSets;

#[path = "../tests/support/questions.rs"]
mod support;
use support::questions;

fn percentiles(mut t: Vec<f64>) -> (f64, f64) {
    t.sort_by(f64::total_cmp);
    (t[t.len() / 2], t[t.len() * 99 / 100])
}

fn timed(qs: &[(ConditionSets, [f64; 3])], f: impl Fn(&ConditionSets, [f64; 3])) -> (f64, f64) {
    percentiles(
        qs.iter()
            .map(|(sets, load)| {
                let t = Instant::now();
                f(sets, *load);
                t.elapsed().as_secs_f64() * 1e6
            })
            .collect(),
    )
}

/// The questions' largest scales, for instruction counts:
/// `valgrind --tool=callgrind --toggle-collect='feasibility_timing::measured_*' ... COUNT=1`.
#[inline(never)]
fn measured_scales(qs: &[(ConditionSets, [f64; 3])]) -> f64 {
    qs.iter()
        .map(|(s, l)| {
            s.config
                .max_load_scale(*l)
                .expect("scale")
                .map_or(0.0, |r| r.value)
        })
        .sum()
}

#[inline(never)]
fn measured_balances(qs: &[(ConditionSets, [f64; 3])]) -> usize {
    qs.iter()
        .filter(|(s, l)| s.config.balances(*l).expect("balances").is_some())
        .count()
}

fn main() {
    let near = std::env::var("NEAR").is_ok();
    let qs = questions(10_000, 3, near);
    if std::env::var("COUNT").is_ok() {
        println!("{} {}", measured_scales(&qs), measured_balances(&qs));
        return;
    }
    for round in 0..3 {
        let scale = timed(&qs, |s, l| {
            s.config.max_load_scale(l).expect("scale");
        });
        let reference = timed(&qs, |s, l| {
            s.config.max_load_scale_by_programs(l).expect("scale");
        });
        let feasible = timed(&qs, |s, l| {
            s.config.balances(l).expect("balances");
        });
        println!(
            "round {round}: largest scale {:.2} us median, {:.2} us p99; by cone programs {:.1} / {:.1} us; can it balance {:.2} / {:.2} us",
            scale.0, scale.1, reference.0, reference.1, feasible.0, feasible.1
        );
    }
}
