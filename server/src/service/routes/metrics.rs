//! `/metrics` and the middleware that times every request (the counters: `metrics.rs`).

use std::time::Instant;

use axum::extract::{MatchedPath, Request, State};
use axum::http::header;
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

use crate::service::problem::Problem;
use crate::service::state::Shared;

/// Middleware: each request's latency, by method and route template.
pub async fn track_latency(
    State(s): State<Shared>,
    matched: Option<MatchedPath>,
    request: Request,
    next: Next,
) -> Response {
    let method = request.method().to_string();
    let route = matched.map_or_else(|| "unmatched".to_string(), |m| m.as_str().to_string());
    let started = Instant::now();
    let response = next.run(request).await;
    s.metrics
        .observe_request(method, route, started.elapsed().as_secs_f64());
    response
}

/// GET /metrics.
pub async fn serve(State(s): State<Shared>) -> Result<Response, Problem> {
    let (jobs, cases) = s.store.status_counts().await?;
    let text = s
        .metrics
        .encode(jobs, cases, s.workers.alive().len())
        .map_err(Problem::internal)?;
    Ok((
        [(
            header::CONTENT_TYPE,
            "application/openmetrics-text; version=1.0.0; charset=utf-8",
        )],
        text,
    )
        .into_response())
}
