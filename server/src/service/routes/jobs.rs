//! Jobs: submitted (planned into work items and stored with all their cases before the 202),
//! listed, looked at, cancelled.

use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use serde::{Deserialize, Serialize};
use utoipa::{IntoParams, ToSchema};

use super::vessels::find;
use crate::service::coordinator::{announce_cancel, announce_work};
use crate::service::extract::{Path, Query, RawBody, json_text};
use crate::service::planner::{
    JobRequest, OperabilityJobRequest, Weather, WeatherSource, job_items,
};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::{AppState, Shared};
use crate::service::status::{JobKind, JobStatus};
use crate::service::store::{HindcastRow, JobRow, NewJob, Purged, Store, VesselRevision};
use dpcap_shared::capability::site::builtin_sites::{
    BuiltinSite, builtin_site, builtin_site_names,
};
use dpcap_shared::capability::site::hindcast::{ReadOptions, read_csv};
use dpcap_shared::capability::site::operability::Series;

pub fn router() -> Router<Shared> {
    Router::new()
        .route("/api/v1/jobs", get(list_jobs).post(submit_job))
        .route("/api/v1/jobs/{id}", get(get_job).delete(cancel_job))
}

/// A job as stored, with its cases reused from earlier results counted.
#[derive(Serialize, ToSchema)]
pub struct JobAccepted {
    pub id: i64,
    pub kind: JobKind,
    /// `done` when every case was reused, else `queued`.
    pub status: JobStatus,
    pub vessel: String,
    pub revision: i64,
    /// Cases (work items) in the job.
    pub total: i64,
    /// Cases whose inputs matched a finished case: its result is reused.
    pub reused: i64,
    /// Cases to compute.
    pub recomputed: i64,
    /// The job this one reruns.
    pub rerun_of: Option<i64>,
}

#[derive(Serialize, ToSchema)]
pub struct Progress {
    /// Finished cases, reused ones included.
    pub done: i64,
    pub total: i64,
}

/// A job: its request, status, progress and timings (UTC, ISO 8601).
#[derive(Serialize, ToSchema)]
pub struct JobDoc {
    pub id: i64,
    pub kind: JobKind,
    pub vessel: String,
    pub revision: i64,
    pub status: JobStatus,
    pub progress: Progress,
    pub reused: i64,
    pub rerun_of: Option<i64>,
    pub created_at: String,
    pub started_at: Option<String>,
    pub finished_at: Option<String>,
    /// The request as stored (pinned to its revision).
    #[schema(value_type = Object)]
    pub request: serde_json::Value,
    /// Why the job failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// A finished scenario's summary.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub summary: Option<serde_json::Value>,
}

impl JobDoc {
    pub fn of(job: &JobRow) -> JobDoc {
        JobDoc {
            id: job.id,
            kind: job.kind,
            vessel: job.vessel.clone(),
            revision: job.revision,
            status: job.status,
            progress: Progress {
                done: job.done,
                total: job.total,
            },
            reused: job.reused,
            rerun_of: job.rerun_of,
            created_at: job.created_at.clone(),
            started_at: job.started_at.clone(),
            finished_at: job.finished_at.clone(),
            request: serde_json::from_str(&job.request).unwrap_or_default(),
            error: job.error.clone(),
            summary: None,
        }
    }
}

/// A job, or 404.
pub async fn load_job(store: &Store, id: i64) -> Result<JobRow, Problem> {
    store
        .job(id)
        .await?
        .ok_or_else(|| Problem::not_found(format!("no job {id}")))
}

/// A stored vessel named in a job request: unknown names and revisions are the request's fault.
pub async fn job_vessel(
    store: &Store,
    name: &str,
    revision: Option<i64>,
) -> Result<VesselRevision, Problem> {
    find(store, name, revision).await.map_err(|p| {
        if p.status == StatusCode::NOT_FOUND {
            let field = if revision.is_some() && p.detail.contains("revision") {
                "revision"
            } else {
                "vessel"
            };
            Problem::field(field, p.detail)
        } else {
            p
        }
    })
}

/// The stored hindcast an operability job names: an unknown one is the request's fault.
pub async fn job_hindcast(store: &Store, id: &str) -> Result<HindcastRow, Problem> {
    store.hindcast(id).await?.ok_or_else(|| {
        Problem::field(
            "hindcast",
            format!("no hindcast {id}: upload it with POST /api/v1/hindcasts"),
        )
    })
}

/// A stored hindcast read as it was on upload.
pub fn read_hindcast(row: &HindcastRow) -> Result<Series, Problem> {
    let reading: ReadOptions = serde_json::from_str(&row.reading).map_err(Problem::internal)?;
    read_csv(&row.content, &reading).map_err(Problem::internal)
}

/// An operability job's weather, found: a stored hindcast (read off the async threads with
/// [`JobWeather::read`]) or a built-in site.
pub enum JobWeather {
    Hindcast(HindcastRow),
    Site(BuiltinSite),
}

impl JobWeather {
    /// What the request names: an unknown hindcast or site is the request's fault.
    pub async fn find(store: &Store, r: &OperabilityJobRequest) -> Result<JobWeather, Problem> {
        JobWeather::named(store, r.weather_source()?).await
    }

    /// The weather `source` names (an operability job's, or an operability study's).
    pub async fn named(store: &Store, source: WeatherSource<'_>) -> Result<JobWeather, Problem> {
        Ok(match source {
            WeatherSource::Hindcast(id) => JobWeather::Hindcast(job_hindcast(store, id).await?),
            WeatherSource::Site(name) => JobWeather::Site(builtin_site(name).ok_or_else(|| {
                Problem::field(
                    "site",
                    format!(
                        "no built-in site '{name}' (there are: {})",
                        builtin_site_names()
                    ),
                )
            })?),
        })
    }

    pub fn read(self) -> Result<Weather, Problem> {
        Ok(match self {
            JobWeather::Hindcast(row) => Weather::Series(read_hindcast(&row)?),
            JobWeather::Site(site) => Weather::Site(site),
        })
    }
}

/// The weather a job names, found: an operability job's, or an operability study's (none for
/// the other kinds).
pub async fn job_weather(
    store: &Store,
    request: &JobRequest,
) -> Result<Option<JobWeather>, Problem> {
    let source = match request {
        JobRequest::Operability(r) => Some(r.weather_source()?),
        JobRequest::Study(r) => r.weather_source()?,
        _ => None,
    };
    match source {
        Some(source) => Ok(Some(JobWeather::named(store, source).await?)),
        None => Ok(None),
    }
}

/// Plans and stores a job (reusing every finished case with the same inputs).
pub async fn create_job(
    s: &AppState,
    request: JobRequest,
    rerun_of: Option<i64>,
) -> Result<JobAccepted, Problem> {
    let (name, revision) = request.vessel()?;
    let found = job_vessel(&s.store, &name, revision).await?;
    let vessel = found.vessel.clone();
    let planned = request.clone();
    let weather = job_weather(&s.store, &request).await?;
    // an adaptive plan computes the static polar, an operability one reads its hindcast: off
    // the async threads
    let items = tokio::task::spawn_blocking(move || {
        let weather = weather.map(JobWeather::read).transpose()?;
        job_items(&vessel, &planned, weather)
    })
    .await
    .map_err(Problem::internal)??;
    let stored = request.to_stored(found.revision)?;
    let job = NewJob {
        kind: request.kind(),
        vessel: &found.name,
        revision: found.revision,
        request: &stored,
        work_base: &items.base,
        cases: &items.cases,
        rerun_of,
        rounds_open: request.has_rounds(),
    };
    let (id, reused) = s.store.create_job(&job).await?;
    let status = job.status_with(reused);
    let total = items.cases.len() as i64;
    if status == JobStatus::Running {
        // every case reused and a round may follow: the round planner's at once
        s.changed.bump();
    }
    if reused < total {
        announce_work(&s.session).await;
    }
    Ok(JobAccepted {
        id,
        kind: request.kind(),
        status,
        vessel: found.name,
        revision: found.revision,
        total,
        reused,
        recomputed: total - reused,
        rerun_of,
    })
}

#[utoipa::path(post, path = "/api/v1/jobs", tag = "jobs",
    request_body(content = JobRequest, description = "a sweep or a scenario job"),
    responses((status = 202, description = "stored with all its cases; `reused` of them had results already", body = JobAccepted,
            links(("job" = (operation_id = "get_job", parameters(("id" = "$response.body#/id")))),
                  ("polar" = (operation_id = "job_polar", parameters(("id" = "$response.body#/id")))),
                  ("cases" = (operation_id = "job_cases", parameters(("id" = "$response.body#/id")))),
                  ("events" = (operation_id = "job_events", parameters(("id" = "$response.body#/id")))),
                  ("timeseries" = (operation_id = "job_timeseries", parameters(("id" = "$response.body#/id")))),
                  ("rerun" = (operation_id = "rerun_job", parameters(("id" = "$response.body#/id")))),
                  ("cancel" = (operation_id = "cancel_job", parameters(("id" = "$response.body#/id")))))),
        (status = 422, response = ProblemResponse)))]
async fn submit_job(State(s): State<Shared>, RawBody(body): RawBody) -> Result<Response, Problem> {
    let request = JobRequest::parse(json_text(&body)?)?;
    let accepted = create_job(&s, request, None).await?;
    Ok((StatusCode::ACCEPTED, Json(accepted)).into_response())
}

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct JobsQuery {
    /// Only this vessel's jobs.
    vessel: Option<String>,
    /// Only jobs in this state.
    status: Option<JobStatus>,
}

#[utoipa::path(get, path = "/api/v1/jobs", tag = "jobs", params(JobsQuery),
    responses((status = 200, description = "jobs, newest first", body = [JobDoc]),
        (status = 422, response = ProblemResponse)))]
async fn list_jobs(
    State(s): State<Shared>,
    Query(q): Query<JobsQuery>,
) -> Result<Json<Vec<JobDoc>>, Problem> {
    let jobs = s.store.jobs(q.vessel.as_deref(), q.status).await?;
    Ok(Json(jobs.iter().map(JobDoc::of).collect()))
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}", tag = "jobs",
    params(("id" = i64, Path, description = "job id")),
    responses((status = 200, description = "status, progress, timings; a scenario's summary when done", body = JobDoc),
        (status = 404, response = ProblemResponse)))]
async fn get_job(State(s): State<Shared>, Path(id): Path<i64>) -> Result<Json<JobDoc>, Problem> {
    let job = load_job(&s.store, id).await?;
    let mut doc = JobDoc::of(&job);
    if job.kind == JobKind::Scenario
        && let Some(row) = s.store.results(id).await?.into_iter().next()
    {
        doc.summary = Some(
            serde_json::from_str(row.result.as_deref().unwrap_or("null"))
                .map_err(Problem::internal)?,
        );
    }
    Ok(Json(doc))
}

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct DeleteQuery {
    /// Delete the job, its cases and the results no other job references, instead of only
    /// cancelling it (a running job is cancelled first).
    #[serde(default)]
    purge: bool,
}

/// A cancelled job, or what purging one deleted.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum Deleted {
    Cancelled(Box<JobDoc>),
    Purged(Purged),
}

#[utoipa::path(delete, path = "/api/v1/jobs/{id}", tag = "jobs",
    params(("id" = i64, Path, description = "job id"), DeleteQuery),
    responses((status = 200, description = "the job, cancelled unless it had ended: its unfinished cases are no longer handed out; it and its results are kept. With purge=true: what was deleted (the job, its cases, the results only it referenced)", body = Deleted),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn cancel_job(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<DeleteQuery>,
) -> Result<Json<Deleted>, Problem> {
    load_job(&s.store, id).await?;
    if s.store.cancel_job(id).await? {
        announce_cancel(&s.session, id).await;
    }
    s.changed.bump();
    if q.purge {
        let purged = s
            .store
            .delete_job(id)
            .await?
            .ok_or_else(|| Problem::not_found(format!("no job {id}")))?;
        tracing::info!(
            "job {id} deleted: {} cases, {} results ({} bytes)",
            purged.cases,
            purged.results,
            purged.result_bytes
        );
        return Ok(Json(Deleted::Purged(purged)));
    }
    let job = load_job(&s.store, id).await?;
    Ok(Json(Deleted::Cancelled(Box::new(JobDoc::of(&job)))))
}
