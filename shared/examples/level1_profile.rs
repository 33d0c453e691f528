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
