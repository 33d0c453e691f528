//! dpcap-server: the HTTP API, the SQLite store and the zenoh coordinator (`service`), and the
//! process that runs them (`server_main`). The `dpcap` command line is the `dpcap-cli` crate.

pub mod server_main;
pub mod service;
