//! The REST API, one router per resource; `app.rs` merges them.

pub mod dashboard;
pub mod events;
pub mod hindcasts;
pub mod jobs;
pub mod level1;
pub mod level2;
pub mod metrics;
pub mod openapi;
pub mod reruns;
pub mod results;
pub mod site_limits;
pub mod sites;
pub mod utilisation;
pub mod vessels;
pub mod workers;
