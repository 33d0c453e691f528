//! `/metrics`: the service in the Prometheus text format (OpenMetrics). Counters the
//! coordinator and the HTTP layer bump as things happen; the state of jobs and cases read from
//! SQLite at each scrape (two grouped counts over indexes). The route and the latency middleware
//! are `routes/metrics.rs`.

use std::sync::Arc;

use prometheus_client::encoding::EncodeLabelSet;
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::Gauge;
use prometheus_client::metrics::histogram::{Histogram, exponential_buckets};
use prometheus_client::registry::Registry;

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct StatusLabel {
    status: String,
}

#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct RequestLabels {
    method: String,
    /// The route's template (`/api/v1/jobs/{id}`), not the path: bounded cardinality.
    route: String,
}

/// The service's counters and gauges.
pub struct Metrics {
    registry: Registry,
    /// Results stored (each case once).
    pub results_stored: Counter,
    /// Results of cases stored already: counted, not stored.
    pub duplicates: Counter,
    /// Leases handed back to the queue because they expired or their worker vanished.
    pub lease_reissues: Counter,
    /// Batches answered (`dpcap/results` queries).
    pub batches: Counter,
    jobs: Family<StatusLabel, Gauge>,
    cases: Family<StatusLabel, Gauge>,
    workers: Gauge,
    requests: Family<RequestLabels, Histogram>,
}

fn latency_histogram() -> Histogram {
    // 0.25 ms .. 8 s
    Histogram::new(exponential_buckets(0.000_25, 2.0, 16))
}

impl Metrics {
    pub fn new() -> Arc<Metrics> {
        let mut registry = Registry::with_prefix("dpcap");
        let m = Metrics {
            results_stored: Counter::default(),
            duplicates: Counter::default(),
            lease_reissues: Counter::default(),
            batches: Counter::default(),
            jobs: Family::default(),
            cases: Family::default(),
            workers: Gauge::default(),
            requests: Family::new_with_constructor(latency_histogram as fn() -> Histogram),
            registry: Registry::default(),
        };
        registry.register(
            "results_stored",
            "Results stored, each case once (rate: results/s)",
            m.results_stored.clone(),
        );
        registry.register(
            "result_duplicates",
            "Results of cases stored already (late or second copies), counted and not stored",
            m.duplicates.clone(),
        );
        registry.register(
            "lease_reissues",
            "Leased cases put back in the queue: lease expired or worker gone",
            m.lease_reissues.clone(),
        );
        registry.register(
            "result_batches",
            "Worker batches answered (results and leases in one transaction each)",
            m.batches.clone(),
        );
        registry.register("jobs", "Jobs by status", m.jobs.clone());
        registry.register("cases", "Cases by status", m.cases.clone());
        registry.register(
            "workers_alive",
            "Workers whose liveliness token is up",
            m.workers.clone(),
        );
        registry.register(
            "http_request_duration_seconds",
            "HTTP request latency by method and route",
            m.requests.clone(),
        );
        Arc::new(Metrics { registry, ..m })
    }
}

impl Metrics {
    /// One request's latency, s, by method and route template.
    pub fn observe_request(&self, method: String, route: String, seconds: f64) {
        self.requests
            .get_or_create(&RequestLabels { method, route })
            .observe(seconds);
    }

    /// The text exposition (OpenMetrics), with jobs and cases by status as counted now and the
    /// workers alive.
    pub fn encode(
        &self,
        jobs: Vec<(String, i64)>,
        cases: Vec<(String, i64)>,
        workers_alive: usize,
    ) -> Result<String, std::fmt::Error> {
        self.jobs.clear();
        for (status, n) in jobs {
            self.jobs.get_or_create(&StatusLabel { status }).set(n);
        }
        self.cases.clear();
        for (status, n) in cases {
            self.cases.get_or_create(&StatusLabel { status }).set(n);
        }
        self.workers.set(workers_alive as i64);
        let mut text = String::new();
        prometheus_client::encoding::text::encode(&mut text, &self.registry)?;
        Ok(text)
    }
}
