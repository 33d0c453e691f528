//! Helpers of the model's integration tests (`shared/tests/*.rs`).

use dpcap_shared::Vessel;

/// The built-in tug.
pub fn tug() -> Vessel {
    Vessel::builtin("tug-model").expect("the built-in tug loads")
}

/// The adaptive search in every direction, directions on threads of their own (until
/// `dpcap_shared::parallel` is here).
#[allow(dead_code)]
pub fn adaptive_limits(
    vessel: &Vessel,
    settings: &dpcap_shared::dynamic_capability::CaseSettings,
    directions_deg: &[f64],
    static_limits_kn: &[f64],
    resolution_kn: f64,
    seeds: u64,
) -> Vec<dpcap_shared::dynamic_capability::AdaptiveLimit> {
    use dpcap_shared::dynamic_capability::{adaptive_limit, run_case};
    std::thread::scope(|scope| {
        let searches: Vec<_> = directions_deg
            .iter()
            .zip(static_limits_kn)
            .map(|(&direction, &start)| {
                scope.spawn(move || {
                    adaptive_limit(direction, start, resolution_kn, seeds, |batch| {
                        batch
                            .iter()
                            .map(|c| run_case(vessel, settings, c))
                            .collect()
                    })
                    .unwrap()
                })
            })
            .collect();
        searches.into_iter().map(|s| s.join().unwrap()).collect()
    })
}
