//! The service's shared state, what every handler and middleware may use. It imports no route
//! and no router: the routes and middleware import it, and `app.rs` builds the router from them.

use std::sync::Arc;

use dpcap_shared::capability::dynamic_capability::CapabilityPolar;
use dpcap_shared::capability::static_capability::StaticPolar;

use super::coordinator::{JobsChanged, Workers};
use super::memo::Memo;
use super::metrics::Metrics;
use super::snapshots::Snapshots;
use super::store::Store;

/// What every handler may use.
#[derive(Clone)]
pub struct AppState {
    pub store: Store,
    /// Turns true when the server shuts down, so open event streams end.
    pub shutdown: tokio::sync::watch::Receiver<bool>,
    /// The coordinator's zenoh session (to wake idle workers on new work).
    pub session: zenoh::Session,
    /// The bearer token mutating calls must carry, if any.
    pub token: Option<String>,
    pub workers: Workers,
    /// Bumped whenever a job may have moved.
    pub changed: JobsChanged,
    /// Bounds the time series computed again at once (`series::case_series`).
    pub recompute: Arc<tokio::sync::Semaphore>,
    pub metrics: Arc<Metrics>,
    /// Static polars by vessel revision and directions.
    pub statics: Arc<Memo<StaticPolar>>,
    /// Finished sweeps' polars.
    pub polars: Arc<Memo<CapabilityPolar>>,
    /// The documents event streams send, one read per job and change.
    pub snapshots: Arc<Snapshots>,
}

/// The state as handlers extract it (`State<Shared>`).
pub type Shared = Arc<AppState>;
