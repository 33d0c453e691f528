//! dpcap worker: takes simulation cases from the dpcap server over zenoh and runs them on its
//! cores with rayon (`dpcap-worker`, and the server's embedded workers).

pub mod process;
pub mod protocol;
pub mod series_codec;
pub mod serve;
pub mod worker_main;
pub mod zenoh_config;

/// Running cases on all cores lives in the model crate (so the command line has it without
/// zenoh); re-exported for the worker's callers.
pub use dpcap_shared::work::parallel::{adaptive_limits, run_cases};
