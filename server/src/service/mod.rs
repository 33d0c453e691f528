//! The HTTP service: SQLite store, problem+json errors, the REST API.

pub mod api;
pub mod jobs;
pub mod problem;
pub mod store;
pub mod workers;
