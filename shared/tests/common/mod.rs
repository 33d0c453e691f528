//! Helpers of the model's integration tests (`shared/tests/*.rs`).

use dpcap_shared::{StaticOptions, Vessel, static_polar};

/// The built-in tug.
pub fn tug() -> Vessel {
    Vessel::builtin("tug-model").expect("the built-in tug loads")
}

/// The static limits of `vessel` in `directions_deg`, kn (each direction has one).
#[allow(dead_code)] // not every test file needs it
pub fn static_limits_kn(vessel: &Vessel, directions_deg: &[f64]) -> Vec<f64> {
    let options = StaticOptions {
        directions_deg: directions_deg.to_vec(),
        ..StaticOptions::default()
    };
    let polar = static_polar(vessel, &options).expect("the static polar");
    polar
        .limit_wind_kn
        .iter()
        .map(|l| l.expect("a limit"))
        .collect()
}
