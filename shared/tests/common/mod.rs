//! Helpers of the model's integration tests (`shared/tests/*.rs`).

use dpcap_shared::Vessel;

/// The built-in tug.
pub fn tug() -> Vessel {
    Vessel::builtin("tug-model").expect("the built-in tug loads")
}
