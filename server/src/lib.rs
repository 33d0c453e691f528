//! dpcap's command line (and, next, its HTTP service).

pub mod cli;
pub mod client;
pub mod figures;
pub mod plot;
pub mod server_main;
pub mod service;
pub mod simulate;
pub mod sweep;
