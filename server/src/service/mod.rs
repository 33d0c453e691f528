//! The HTTP service: the REST API by resource (`routes/`), its state and router (`app.rs`),
//! problem+json errors and extractors, the planner of jobs and of their rounds, DNV-ST-0111 Level 1 results with their
//! cache, the SQLite store, and the zenoh coordinator of the workers.

pub mod app;
pub mod auth;
pub mod coordinator;
pub mod extract;
pub mod level1;
pub mod memo;
pub mod metrics;
pub mod planner;
pub mod problem;
pub mod rounds;
pub mod routes;
pub mod schema;
pub mod series;
pub mod snapshots;
pub mod state;
pub mod status;
pub mod store;
pub mod study;
