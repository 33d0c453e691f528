//! Acceptance tests of the service as real processes live in `tests/tests/`; this library holds
//! their shared helpers. The model's own tests are in `shared/tests/`.

use dpcap_shared::Vessel;

/// The built-in tug.
pub fn tug() -> Vessel {
    Vessel::builtin("tug-model").expect("the built-in tug loads")
}

pub mod privileged;
pub mod service;
pub mod sqlite;
