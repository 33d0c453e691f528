//! dpcap's command line (and, next, its HTTP service).

pub mod cli;
pub mod plot;
pub mod ranges;
