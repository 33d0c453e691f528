//! Median wall time of the psv-80 Level 1 on one core and on all cores, alternated, 7 runs each:
//! `cargo run --release -p dpcap-shared --example level1_timing` (docs/benchmarks.md).
use std::time::Instant;

use dpcap_shared::Vessel;
use dpcap_shared::allocation::sector::SOLVES;
use dpcap_shared::capability::level1::capability::{Level1Options, level1};

fn main() {
    let vessel = Vessel::builtin("psv-80").expect("psv-80");
    let options = Level1Options::default();
    let (mut one, mut all) = (vec![], vec![]);
    for _ in 0..7 {
        let t = Instant::now();
        level1(&vessel, &options).expect("Level 1");
        one.push(t.elapsed().as_secs_f64() * 1e3);
        let t = Instant::now();
        dpcap_shared::work::parallel::level1(&vessel, &options).expect("Level 1");
        all.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let solves = SOLVES.load(std::sync::atomic::Ordering::Relaxed) / 14;
    println!(
        "psv-80 Level 1 (2021, 36 directions, intact + 2 groups): one core {:.1} ms, all cores ({}) {:.1} ms, {} cone programs per run",
        median(&mut one),
        std::thread::available_parallelism().map_or(1, |n| n.get()),
        median(&mut all),
        solves
    );
}
