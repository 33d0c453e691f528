//! The OpenAPI 3.1 description of the API, served at `/api/openapi.json` (utoipa, from the
//! handlers' annotations in `api.rs`).

use axum::Json;
use serde::Serialize;
use utoipa::{OpenApi, ToSchema};

use super::api;

/// An RFC 9457 problem, as every error is answered.
#[derive(Serialize, ToSchema)]
pub struct ProblemDoc {
    /// `about:blank`
    #[serde(rename = "type")]
    pub kind: String,
    pub title: String,
    pub status: u16,
    pub detail: String,
    /// The invalid fields, by path (`thrusters[1].diameter`), with the reason.
    pub errors: Vec<FieldDoc>,
}

#[derive(Serialize, ToSchema)]
pub struct FieldDoc {
    pub field: String,
    pub reason: String,
}

/// `{"from", "to", "step"}` or a list of values.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum ValuesDoc {
    List(Vec<f64>),
    Range { from: f64, to: f64, step: f64 },
}

/// A sweep: the grid (or, with `adaptive`, a search per direction) of station-keeping runs.
#[derive(Serialize, ToSchema)]
pub struct SweepDoc {
    /// `sweep`
    pub kind: String,
    pub vessel: String,
    /// Default: the newest.
    pub revision: Option<i64>,
    /// Mean wind speeds, kn (not with `adaptive`).
    pub speeds_kn: Option<ValuesDoc>,
    /// Directions the wind comes from, deg.
    pub directions_deg: ValuesDoc,
    /// Length of each run, s.
    pub duration_s: f64,
    /// `{"max_position_error_loa": 0.7, "max_heading_error_deg": 15}` by default.
    #[schema(value_type = Option<Object>)]
    pub criteria: Option<serde_json::Value>,
    /// Resolution of the adaptive search, kn.
    pub adaptive: Option<f64>,
    /// Gust seeds per case (the worst counts).
    pub seeds: Option<u64>,
    /// Integration step, s (0.02).
    pub dt_s: Option<f64>,
}

/// A scenario: one time-domain run.
#[derive(Serialize, ToSchema)]
pub struct ScenarioDoc {
    /// `scenario`
    pub kind: String,
    /// A built-in scenario's name (`dpcap scenarios`) or a scenario document.
    #[schema(value_type = Object)]
    pub scenario: serde_json::Value,
    /// Default: the scenario's own vessel.
    pub vessel: Option<String>,
    pub revision: Option<i64>,
}

#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum JobRequestDoc {
    Sweep(SweepDoc),
    Scenario(ScenarioDoc),
}

#[derive(OpenApi)]
#[openapi(
    info(
        title = "dpcap",
        description = "DP capability: static and dynamic polars, scenarios, reruns. Mutating calls need `Authorization: Bearer <token>` when the server has a token."
    ),
    paths(
        api::health,
        api::list_vessels,
        api::create_vessel,
        api::get_vessel,
        api::put_vessel,
        api::vessel_revisions,
        api::vessel_static_polar,
        api::rerun_vessel,
        api::submit_job,
        api::list_jobs,
        api::get_job,
        api::cancel_job,
        api::job_events,
        api::job_polar,
        api::job_cases,
        api::case_timeseries,
        api::job_timeseries,
        api::rerun_job,
        api::compare_jobs,
        api::list_workers
    ),
    components(schemas(ProblemDoc, FieldDoc, JobRequestDoc, SweepDoc, ScenarioDoc, ValuesDoc))
)]
pub struct ApiDoc;

pub async fn serve() -> Json<utoipa::openapi::OpenApi> {
    Json(ApiDoc::openapi())
}
