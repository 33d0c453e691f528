//! psv-80's Level 1 run N times (default 40) on one core, for profilers: `perf record
//! target/release/examples/level1_profile`, or `valgrind --tool=callgrind ... level1_profile 2`
//! for the instruction counts in docs/benchmarks.md.
use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::{Level1Options, level1};
fn main() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    for _ in 0..std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(40)
    {
        level1(&vessel, &Level1Options::default()).unwrap();
    }
}
