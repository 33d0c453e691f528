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

/// The memory allocator of dpcap's binaries (each declares it its `#[global_allocator]`): a
/// short case allocates and frees thousands of small blocks (the parsed vessel, the thrust
/// allocator's program, the result), a fifth of its time in glibc's malloc
/// (`docs/benchmarks.md`).
pub use mimalloc::MiMalloc as Allocator;
