//! The `dpcap` command line: the model in process on all cores (vessels, allocation, static and
//! dynamic polars, scenarios with the paper's figures), and the client of a dpcap-server
//! (`submit`, `results`). It links the model crate only, no service code: no zenoh, axum or sqlx.

/// The command line's memory allocator (its binary's `#[global_allocator]`), the workers' own
/// (`dpcap_worker::Allocator`): the model's runs cost the same in process as on a worker.
pub use mimalloc::MiMalloc as Allocator;

pub mod cli;
pub mod client;
pub mod figures;
pub mod level1;
pub mod level2;
pub mod level3;
pub mod output;
pub mod plot;
pub mod simulate;
pub mod site;
pub mod study;
pub mod study_plots;
pub mod study_report;
pub mod sweep;
pub mod vessels;

pub use cli::main;
