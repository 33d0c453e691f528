//! The HTTP service: SQLite store, problem+json errors, the REST API.

pub mod api;
pub mod problem;
pub mod store;
