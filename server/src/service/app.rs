//! The service's router: one router per resource (`routes/`), merged here under the layers every
//! request passes (request id and trace, problem+json for every error, the bearer token on
//! mutating calls, the body limit). The state they share is `state.rs`.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderName, HeaderValue, Request};
use tower_http::request_id::{
    MakeRequestId, PropagateRequestIdLayer, RequestId, SetRequestIdLayer,
};
use tower_http::trace::TraceLayer;

use super::auth::require_token;
use super::problem::{Problem, REQUEST_ID, problem_responses};
use super::routes;
use super::state::AppState;

/// Largest request body accepted, bytes.
pub const BODY_LIMIT: usize = 1 << 20;

/// Request ids: this process's start and a counter, unique across restarts in one log.
#[derive(Clone)]
struct Sequential {
    prefix: String,
    next: Arc<AtomicU64>,
}

impl MakeRequestId for Sequential {
    fn make_request_id<B>(&mut self, _: &Request<B>) -> Option<RequestId> {
        let n = self.next.fetch_add(1, Ordering::Relaxed);
        HeaderValue::from_str(&format!("{}-{n}", self.prefix))
            .ok()
            .map(RequestId::new)
    }
}

pub fn router(state: AppState) -> Router {
    let state = Arc::new(state);
    let ids = Sequential {
        prefix: format!("{:x}", std::process::id()),
        next: Arc::new(AtomicU64::new(1)),
    };
    let header = HeaderName::from_static(REQUEST_ID);
    Router::new()
        .merge(routes::workers::router())
        .merge(routes::vessels::router())
        .merge(routes::level1::router())
        .merge(routes::level2::router())
        .merge(routes::hindcasts::router())
        .merge(routes::utilisation::router())
        .merge(routes::site_limits::router())
        .merge(routes::sites::router())
        .merge(routes::jobs::router())
        .merge(routes::results::router())
        .merge(routes::reruns::router())
        .merge(routes::events::router())
        .merge(routes::openapi::router())
        .merge(routes::dashboard::router())
        .route("/metrics", axum::routing::get(routes::metrics::serve))
        .route_layer(axum::middleware::from_fn_with_state(
            state.clone(),
            routes::metrics::track_latency,
        ))
        .fallback(|| async { Problem::not_found("no such endpoint") })
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            require_token,
        ))
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .layer(axum::middleware::from_fn(problem_responses))
        .layer(PropagateRequestIdLayer::new(header.clone()))
        .layer(
            TraceLayer::new_for_http().make_span_with(|request: &Request<axum::body::Body>| {
                let id = request
                    .headers()
                    .get(REQUEST_ID)
                    .and_then(|v| v.to_str().ok())
                    .unwrap_or("-");
                tracing::info_span!("request", id, method = %request.method(), uri = %request.uri())
            }),
        )
        .layer(SetRequestIdLayer::new(header, ids))
        .with_state(state)
}
