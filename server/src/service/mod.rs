//! The HTTP service: SQLite store, problem+json errors, the REST API, the zenoh coordinator.

pub mod api;
pub mod coordinator;
pub mod dashboard;
pub mod jobs;
pub mod openapi;
pub mod problem;
pub mod store;
