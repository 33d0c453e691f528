//! The service itself: health, and the workers that are connected.

use axum::routing::get;
use axum::{Json, Router};
use serde::Serialize;
use utoipa::ToSchema;

use axum::extract::State;

use crate::service::problem::Problem;
use crate::service::state::Shared;

pub fn router() -> Router<Shared> {
    Router::new()
        .route("/healthz", get(health))
        .route("/api/v1/workers", get(list_workers))
}

/// The service and its database are up.
#[derive(Serialize, ToSchema)]
pub struct Health {
    /// `ok`
    pub status: String,
    /// `ok`: the SQLite database answered.
    pub database: String,
    /// This server's zenoh id.
    pub zenoh_id: String,
    /// How many workers are live (their zenoh liveliness tokens are up).
    pub workers: usize,
}

#[utoipa::path(get, path = "/healthz", tag = "service",
    responses((status = 200, description = "the service is up: its database answers", body = Health), (status = 503, response = crate::service::problem::ProblemResponse)))]
async fn health(State(s): State<Shared>) -> Result<Json<Health>, Problem> {
    s.store.ping().await.map_err(|e| {
        Problem::new(
            axum::http::StatusCode::SERVICE_UNAVAILABLE,
            "database unavailable",
            format!("the SQLite database does not answer: {e}"),
        )
    })?;
    Ok(Json(Health {
        status: "ok".to_string(),
        database: "ok".to_string(),
        zenoh_id: s.session.zid().to_string(),
        workers: s.workers.alive().len(),
    }))
}

/// The workers whose zenoh liveliness tokens are up.
#[derive(Serialize, ToSchema)]
pub struct WorkerList {
    /// Worker ids, sorted.
    pub workers: Vec<String>,
}

#[utoipa::path(get, path = "/api/v1/workers", tag = "service", responses((status = 200, description = "the workers whose zenoh liveliness tokens are up", body = WorkerList)))]
async fn list_workers(State(s): State<Shared>) -> Json<WorkerList> {
    Json(WorkerList {
        workers: s.workers.alive(),
    })
}
