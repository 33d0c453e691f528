//! Reruns: a job again on another revision of its vessel (cases with unchanged inputs reuse
//! their results), and every sweep of a vessel rerun on its newest revision. Comparing two
//! sweeps is in `results.rs`.

use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::post;
use axum::{Json, Router};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use super::jobs::{JobAccepted, create_job, job_vessel, load_job};
use super::vessels::find;
use crate::service::extract::{JsonBody, Path};
use crate::service::planner::JobRequest;
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::Shared;
use crate::service::status::{JobKind, JobStatus};

pub fn router() -> Router<Shared> {
    Router::new()
        .route("/api/v1/jobs/{id}/rerun", post(rerun_job))
        .route("/api/v1/vessels/{name}/rerun", post(rerun_vessel))
}

/// Which revision to rerun on.
#[derive(Debug, Default, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct RerunBody {
    /// The vessel's revision (default: its newest).
    #[schema(minimum = 1)]
    revision: Option<i64>,
}

/// The same job on another revision of its vessel (default: the newest). Cases whose inputs are
/// unchanged reuse their results; the answer counts them (`reused`, `recomputed`).
#[utoipa::path(post, path = "/api/v1/jobs/{id}/rerun", tag = "reruns",
    params(("id" = i64, Path, description = "job id")),
    request_body(content = Option<RerunBody>, description = "optional; an empty body reruns on the newest revision"),
    responses((status = 202, description = "the new job; `reused` and `recomputed` count its cases", body = JobAccepted),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn rerun_job(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    JsonBody(wanted): JsonBody<RerunBody>,
) -> Result<Response, Problem> {
    let job = load_job(&s.store, id).await?;
    let revision = match wanted.revision {
        Some(r) => r,
        None => job_vessel(&s.store, &job.vessel, None).await?.revision,
    };
    let request = JobRequest::from_stored(job.kind, &job.request)?.with_revision(revision);
    let accepted = create_job(&s, request, Some(id)).await?;
    Ok((StatusCode::ACCEPTED, Json(accepted)).into_response())
}

/// Why a sweep was not rerun.
#[derive(Serialize, ToSchema)]
pub struct Skipped {
    pub job: i64,
    pub reason: String,
}

/// The reruns of a vessel's sweeps.
#[derive(Serialize, ToSchema)]
pub struct VesselRerun {
    pub vessel: String,
    /// The newest revision, which the reruns use.
    pub revision: i64,
    pub jobs: Vec<JobAccepted>,
    pub skipped: Vec<Skipped>,
}

/// Reruns every sweep of a vessel that is not on its newest revision and not rerun already.
#[utoipa::path(post, path = "/api/v1/vessels/{name}/rerun", tag = "reruns",
    params(("name" = String, Path, description = "vessel name")),
    responses((status = 202, description = "every sweep of the vessel not on its newest revision and not rerun yet, rerun on the newest; `skipped` says why the others were not", body = VesselRerun),
        (status = 404, response = ProblemResponse)))]
async fn rerun_vessel(
    State(s): State<Shared>,
    Path(name): Path<String>,
) -> Result<Response, Problem> {
    let newest = find(&s.store, &name, None).await?;
    let mut jobs = vec![];
    let mut skipped = vec![];
    for job in s.store.jobs(Some(&name), None).await? {
        let why_not = if job.kind == JobKind::Scenario {
            Some("a scenario")
        } else if matches!(job.status, JobStatus::Cancelled | JobStatus::Failed) {
            Some("cancelled or failed")
        } else if job.revision == newest.revision {
            Some("on the newest revision already")
        } else if s.store.has_rerun(job.id).await? {
            Some("rerun already")
        } else {
            None
        };
        if let Some(reason) = why_not {
            skipped.push(Skipped {
                job: job.id,
                reason: reason.to_string(),
            });
            continue;
        }
        let request =
            JobRequest::from_stored(job.kind, &job.request)?.with_revision(newest.revision);
        jobs.push(create_job(&s, request, Some(job.id)).await?);
    }
    let doc = VesselRerun {
        vessel: name,
        revision: newest.revision,
        jobs,
        skipped,
    };
    Ok((StatusCode::ACCEPTED, Json(doc)).into_response())
}
