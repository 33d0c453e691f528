//! The REST API (axum): health, vessels with revisions and their static polar, jobs (sweeps and
//! scenarios) with their events, polars, cases and time series, reruns and comparisons.
//! Errors are RFC 9457 problem+json (`problem.rs`); mutating calls need the bearer token when
//! the server has one.

use std::sync::Arc;

use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, QueryRejection};
use axum::extract::{DefaultBodyLimit, FromRequest, FromRequestParts, Path, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use dpcap_shared::capability::polar_csv;
use dpcap_shared::dynamic_capability::{AdaptiveLimit, CaseResult, grid_limits};
use dpcap_shared::simulation::TimeSeries;
use dpcap_shared::vessel::VesselError;
use dpcap_shared::{StaticOptions, Vessel, static_polar};
use serde::Deserialize;
use serde_json::json;
use subtle::ConstantTimeEq;

use super::coordinator::{JobsChanged, Workers, announce_work};
use super::jobs::{JobRequest, PlannedSweep, job_items, parse_typed, plan};
use super::openapi::{JobRequestDoc, ProblemDoc};
use super::problem::Problem;
use super::store::{CaseRow, JobRow, NewJob, Store, VesselRevision};
use dpcap_shared::ranges::parse_list;
use dpcap_worker::protocol::decode_series;

/// Largest request body accepted, bytes.
pub const BODY_LIMIT: usize = 1 << 20;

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
}

pub fn router(state: AppState) -> Router {
    let state = Arc::new(state);
    Router::new()
        .route("/healthz", get(health))
        .route("/api/v1/vessels", get(list_vessels).post(create_vessel))
        .route("/api/v1/vessels/{name}", get(get_vessel).put(put_vessel))
        .route("/api/v1/vessels/{name}/revisions", get(vessel_revisions))
        .route(
            "/api/v1/vessels/{name}/static-polar",
            get(vessel_static_polar),
        )
        .route("/api/v1/jobs", get(list_jobs).post(submit_job))
        .route("/api/v1/jobs/{id}", get(get_job).delete(cancel_job))
        .route("/api/v1/jobs/{id}/polar", get(job_polar))
        .route("/api/v1/jobs/{id}/events", get(job_events))
        .route("/api/v1/jobs/{id}/cases", get(job_cases))
        .route(
            "/api/v1/jobs/{id}/cases/{case}/timeseries",
            get(case_timeseries),
        )
        .route("/api/v1/jobs/{id}/timeseries", get(job_timeseries))
        .route("/api/v1/jobs/{id}/rerun", post(rerun_job))
        .route("/api/v1/jobs/{a}/compare/{b}", get(compare_jobs))
        .route("/api/v1/vessels/{name}/rerun", post(rerun_vessel))
        .route("/api/v1/workers", get(list_workers))
        .route("/api/openapi.json", get(super::openapi::serve))
        .merge(super::dashboard::router())
        .fallback(|| async { Problem::not_found("no such endpoint") })
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            require_token,
        ))
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .with_state(state)
}

type ApiResult<T> = Result<T, Problem>;

/// Query parameters whose parse errors are problem+json too.
#[derive(FromRequestParts)]
#[from_request(via(axum::extract::Query), rejection(Problem))]
struct Query<T>(T);

impl From<QueryRejection> for Problem {
    fn from(r: QueryRejection) -> Problem {
        // "Failed to deserialize query string: NAME: REASON"
        let text = r.body_text();
        let detail = text
            .split_once("query string: ")
            .map_or(text.as_str(), |(_, rest)| rest);
        Problem::from_field_message(detail, "query")
    }
}

/// A request body whose rejections (too large, unreadable) are problem+json too.
struct RawBody(Bytes);

impl<S: Send + Sync> FromRequest<S> for RawBody {
    type Rejection = Problem;

    async fn from_request(req: axum::extract::Request, state: &S) -> Result<Self, Problem> {
        Bytes::from_request(req, state)
            .await
            .map(RawBody)
            .map_err(Problem::from)
    }
}

impl From<BytesRejection> for Problem {
    fn from(r: BytesRejection) -> Problem {
        let title = if r.status() == StatusCode::PAYLOAD_TOO_LARGE {
            "payload too large"
        } else {
            "bad request"
        };
        Problem::new(r.status(), title, r.body_text())
    }
}

/// Mutating calls carry `Authorization: Bearer <token>` when the server was given one; reads
/// stay open (the server listens on loopback unless its operator says otherwise).
async fn require_token(
    State(s): State<Arc<AppState>>,
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let reading = matches!(
        *request.method(),
        axum::http::Method::GET | axum::http::Method::HEAD | axum::http::Method::OPTIONS
    );
    if let (Some(token), false) = (&s.token, reading) {
        let given = request
            .headers()
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "));
        let matches = given.is_some_and(|g| bool::from(g.as_bytes().ct_eq(token.as_bytes())));
        if !matches {
            let mut response = Problem::new(
                StatusCode::UNAUTHORIZED,
                "unauthorized",
                "this call changes data: send the server's token as `Authorization: Bearer <token>`",
            )
            .into_response();
            response.headers_mut().insert(
                header::WWW_AUTHENTICATE,
                axum::http::HeaderValue::from_static("Bearer"),
            );
            return response;
        }
    }
    next.run(request).await
}

#[utoipa::path(get, path = "/healthz", tag = "service", responses((status = 200, description = "the service and its database are up; the zenoh id and the number of live workers", body = Object), (status = 503, description = "the database does not answer", body = ProblemDoc, content_type = "application/problem+json")))]
async fn health(State(s): State<Arc<AppState>>) -> ApiResult<Json<serde_json::Value>> {
    s.store.ping().await.map_err(|e| {
        Problem::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "database unavailable",
            format!("the SQLite database does not answer: {e}"),
        )
    })?;
    Ok(Json(json!({
        "status": "ok",
        "database": "ok",
        "zenoh_id": s.session.zid().to_string(),
        "workers": s.workers.alive().len(),
    })))
}

fn summary(r: &VesselRevision) -> serde_json::Value {
    json!({
        "name": r.name,
        "revision": r.revision,
        "created_at": r.created_at,
        "description": r.vessel.description,
        "thrusters": r.vessel.thrusters.len(),
    })
}

#[utoipa::path(get, path = "/api/v1/vessels", tag = "vessels", responses((status = 200, description = "the newest revision of every vessel", body = [Object])))]
async fn list_vessels(State(s): State<Arc<AppState>>) -> ApiResult<Json<serde_json::Value>> {
    let all = s.store.list().await?;
    Ok(Json(json!(all.iter().map(summary).collect::<Vec<_>>())))
}

/// A vessel from a request body: malformed JSON is a 400, a document that is not a valid vessel a
/// 422 naming the field.
fn parse_vessel(body: &[u8]) -> ApiResult<Vessel> {
    match Vessel::from_json_str(json_text(body)?) {
        Ok(v) => Ok(v),
        Err(VesselError::Invalid(errors)) => Err(Problem::invalid(&errors)),
        Err(VesselError::Parse(message)) => Err(Problem::from_field_message(&message, "body")),
        Err(other) => Err(Problem::field("body", other.to_string())),
    }
}

/// The body as text that is well-formed JSON (400 otherwise), for a typed parse that names fields.
fn json_text(body: &[u8]) -> ApiResult<&str> {
    let text =
        std::str::from_utf8(body).map_err(|_| Problem::bad_request("the body is not UTF-8"))?;
    if let Err(e) = serde_json::from_str::<serde::de::IgnoredAny>(text) {
        return Err(Problem::bad_request(format!("malformed JSON: {e}")));
    }
    Ok(text)
}

#[utoipa::path(post, path = "/api/v1/vessels", tag = "vessels", request_body(content = Object, description = "a vessel definition (`dpcap vessel show tug-model --format json`)"), responses((status = 201, description = "stored as revision 1", body = Object), (status = 400, description = "malformed JSON", body = ProblemDoc, content_type = "application/problem+json"), (status = 401, description = "the bearer token is missing or wrong", body = ProblemDoc, content_type = "application/problem+json"), (status = 409, description = "the name exists", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn create_vessel(
    State(s): State<Arc<AppState>>,
    RawBody(body): RawBody,
) -> ApiResult<Response> {
    let vessel = parse_vessel(&body)?;
    if !s.store.create(&vessel).await? {
        return Err(Problem::new(
            StatusCode::CONFLICT,
            "conflict",
            format!(
                "vessel '{}' exists; PUT /api/v1/vessels/{} makes a new revision",
                vessel.name, vessel.name
            ),
        ));
    }
    Ok((
        StatusCode::CREATED,
        Json(json!({"name": vessel.name, "revision": 1})),
    )
        .into_response())
}

#[utoipa::path(put, path = "/api/v1/vessels/{name}", tag = "vessels", params(("name" = String, Path, description = "vessel name")), request_body(content = Object, description = "the vessel definition"), responses((status = 201, description = "stored as the next revision; older ones are kept", body = Object), (status = 400, description = "malformed JSON", body = ProblemDoc, content_type = "application/problem+json"), (status = 401, description = "the bearer token is missing or wrong", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn put_vessel(
    State(s): State<Arc<AppState>>,
    Path(name): Path<String>,
    RawBody(body): RawBody,
) -> ApiResult<Response> {
    let vessel = parse_vessel(&body)?;
    if vessel.name != name {
        return Err(Problem::field(
            "name",
            format!(
                "must equal the path's vessel name '{name}', got '{}'",
                vessel.name
            ),
        ));
    }
    let revision = s.store.new_revision(&vessel).await?;
    Ok((
        StatusCode::CREATED,
        Json(json!({"name": name, "revision": revision})),
    )
        .into_response())
}

#[derive(Deserialize)]
struct RevisionQuery {
    revision: Option<i64>,
}

async fn find(store: &Store, name: &str, revision: Option<i64>) -> ApiResult<VesselRevision> {
    let found = match revision {
        Some(r) => store.revision(name, r).await?,
        None => store.latest(name).await?,
    };
    found.ok_or_else(|| match revision {
        Some(r) => Problem::not_found(format!("vessel '{name}' has no revision {r}")),
        None => Problem::not_found(format!("no vessel '{name}'")),
    })
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}", tag = "vessels", params(("name" = String, Path, description = "vessel name"), ("revision" = Option<i64>, Query, description = "default: the newest")), responses((status = 200, description = "one revision with its definition", body = Object), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json")))]
async fn get_vessel(
    State(s): State<Arc<AppState>>,
    Path(name): Path<String>,
    Query(q): Query<RevisionQuery>,
) -> ApiResult<Json<VesselRevision>> {
    Ok(Json(find(&s.store, &name, q.revision).await?))
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}/revisions", tag = "vessels", params(("name" = String, Path, description = "vessel name")), responses((status = 200, description = "every revision", body = Object), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json")))]
async fn vessel_revisions(
    State(s): State<Arc<AppState>>,
    Path(name): Path<String>,
) -> ApiResult<Json<serde_json::Value>> {
    let all = s.store.revisions(&name).await?;
    if all.is_empty() {
        return Err(Problem::not_found(format!("no vessel '{name}'")));
    }
    let list: Vec<_> = all
        .iter()
        .map(|r| json!({"revision": r.revision, "created_at": r.created_at}))
        .collect();
    Ok(Json(json!({"name": name, "revisions": list})))
}

#[derive(Deserialize)]
struct PolarQuery {
    revision: Option<i64>,
    directions: Option<String>,
    format: Option<String>,
    current_and_waves: Option<bool>,
    dynamic_allowance: Option<f64>,
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}/static-polar", tag = "vessels", params(("name" = String, Path, description = "vessel name"), ("revision" = Option<i64>, Query,), ("directions" = Option<String>, Query, description = "deg, a list `0,90` or a range `0:350:10` (default)"), ("format" = Option<String>, Query, description = "json (default) or csv"), ("current_and_waves" = Option<bool>, Query,), ("dynamic_allowance" = Option<f64>, Query, description = "factor on the environmental load, default 1")), responses((status = 200, description = "limit wind speed per direction, computed at once", body = Object), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn vessel_static_polar(
    State(s): State<Arc<AppState>>,
    Path(name): Path<String>,
    Query(q): Query<PolarQuery>,
) -> ApiResult<Response> {
    let found = find(&s.store, &name, q.revision).await?;
    let directions_deg = parse_list(q.directions.as_deref().unwrap_or("0:350:10"))
        .map_err(|e| Problem::field("directions", e))?;
    let options = StaticOptions {
        directions_deg,
        current_and_waves: q.current_and_waves.unwrap_or(false),
        dynamic_allowance: q.dynamic_allowance.unwrap_or(1.0),
    };
    // the cone programs take milliseconds: off the async workers all the same
    let vessel = found.vessel;
    let polar = tokio::task::spawn_blocking(move || static_polar(&vessel, &options))
        .await
        .map_err(Problem::internal)?
        .map_err(|e| Problem::from_field_message(&e.to_string(), "vessel"))?;
    match q.format.as_deref() {
        None | Some("json") => Ok(Json(json!({
            "vessel": polar.vessel,
            "revision": found.revision,
            "directions_deg": polar.directions_deg,
            "limit_wind_kn": polar.limit_wind_kn,
            "limit_wind_mps": polar.limit_wind_mps,
        }))
        .into_response()),
        Some("csv") => Ok(([(header::CONTENT_TYPE, "text/csv")], polar.to_csv()).into_response()),
        Some(other) => Err(Problem::field(
            "format",
            format!("must be json or csv, got '{other}'"),
        )),
    }
}

/// A stored vessel named in a job request: unknown names and revisions are the request's fault.
async fn job_vessel(store: &Store, name: &str, revision: Option<i64>) -> ApiResult<VesselRevision> {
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

/// Plans and stores a job (reusing every finished case with the same inputs); returns the 202
/// document.
async fn create_job(
    s: &AppState,
    request: JobRequest,
    rerun_of: Option<i64>,
) -> ApiResult<serde_json::Value> {
    let (name, revision) = request.vessel()?;
    let found = job_vessel(&s.store, &name, revision).await?;
    let vessel = found.vessel.clone();
    let planned = request.clone();
    // an adaptive plan computes the static polar: off the async threads
    let items = tokio::task::spawn_blocking(move || job_items(&vessel, &planned))
        .await
        .map_err(Problem::internal)??;
    let stored = request.to_stored(found.revision)?;
    let (id, reused) = s
        .store
        .create_job(&NewJob {
            kind: request.kind(),
            vessel: &found.name,
            revision: found.revision,
            request: &stored,
            work_base: &items.base,
            cases: &items.cases,
            rerun_of,
        })
        .await?;
    let total = items.cases.len() as i64;
    if reused < total {
        announce_work(&s.session).await;
    }
    Ok(json!({
        "id": id,
        "kind": request.kind(),
        "status": if reused == total { "done" } else { "queued" },
        "vessel": found.name,
        "revision": found.revision,
        "total": total,
        "reused": reused,
        "recomputed": total - reused,
        "rerun_of": rerun_of,
    }))
}

#[utoipa::path(post, path = "/api/v1/jobs", tag = "jobs", request_body(content = JobRequestDoc, description = "a sweep or a scenario job"), responses((status = 202, description = "stored with all its cases; `reused` of them had results already", body = Object), (status = 400, description = "malformed JSON", body = ProblemDoc, content_type = "application/problem+json"), (status = 401, description = "the bearer token is missing or wrong", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn submit_job(State(s): State<Arc<AppState>>, RawBody(body): RawBody) -> ApiResult<Response> {
    let request = JobRequest::parse(json_text(&body)?)?;
    let doc = create_job(&s, request, None).await?;
    Ok((StatusCode::ACCEPTED, Json(doc)).into_response())
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RerunBody {
    revision: Option<i64>,
}

fn parse_rerun(body: &[u8]) -> ApiResult<RerunBody> {
    if body.iter().all(u8::is_ascii_whitespace) {
        return Ok(RerunBody::default());
    }
    parse_typed(json_text(body)?)
}

/// The same job on another revision of its vessel (default: the newest). Cases whose inputs are
/// unchanged reuse their results; the answer counts them (`reused`, `recomputed`).
#[utoipa::path(post, path = "/api/v1/jobs/{id}/rerun", tag = "reruns", params(("id" = i64, Path, description = "job id")), request_body(content = Object, description = "`{\"revision\": n}` (optional; default the vessel's newest)"), responses((status = 202, description = "the new job; `reused` and `recomputed` count its cases", body = Object), (status = 401, description = "the bearer token is missing or wrong", body = ProblemDoc, content_type = "application/problem+json"), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn rerun_job(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
    RawBody(body): RawBody,
) -> ApiResult<Response> {
    let wanted = parse_rerun(&body)?;
    let job = load_job(&s.store, id).await?;
    let revision = match wanted.revision {
        Some(r) => r,
        None => job_vessel(&s.store, &job.vessel, None).await?.revision,
    };
    let request = JobRequest::from_stored(&job.kind, &job.request)?.with_revision(revision);
    let doc = create_job(&s, request, Some(id)).await?;
    Ok((StatusCode::ACCEPTED, Json(doc)).into_response())
}

/// Reruns every sweep of a vessel that is not on its newest revision and not rerun already.
#[utoipa::path(post, path = "/api/v1/vessels/{name}/rerun", tag = "reruns", params(("name" = String, Path, description = "vessel name")), responses((status = 202, description = "every sweep of the vessel not on its newest revision and not rerun yet, rerun on the newest; `skipped` says why the others were not", body = Object), (status = 401, description = "the bearer token is missing or wrong", body = ProblemDoc, content_type = "application/problem+json"), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json")))]
async fn rerun_vessel(
    State(s): State<Arc<AppState>>,
    Path(name): Path<String>,
) -> ApiResult<Response> {
    let newest = find(&s.store, &name, None).await?;
    let mut started = vec![];
    let mut skipped = vec![];
    for job in s.store.jobs(Some(&name), None).await? {
        let why_not = if job.kind != "sweep" {
            Some("not a sweep")
        } else if matches!(job.status.as_str(), "cancelled" | "failed") {
            Some("cancelled or failed")
        } else if job.revision == newest.revision {
            Some("on the newest revision already")
        } else if s.store.has_rerun(job.id).await? {
            Some("rerun already")
        } else {
            None
        };
        if let Some(reason) = why_not {
            skipped.push(json!({"job": job.id, "reason": reason}));
            continue;
        }
        let request =
            JobRequest::from_stored(&job.kind, &job.request)?.with_revision(newest.revision);
        started.push(create_job(&s, request, Some(job.id)).await?);
    }
    let doc =
        json!({"vessel": name, "revision": newest.revision, "jobs": started, "skipped": skipped});
    Ok((StatusCode::ACCEPTED, Json(doc)).into_response())
}

fn job_json(job: &JobRow) -> serde_json::Value {
    let done = job.done;
    let mut doc = json!({
        "id": job.id,
        "kind": job.kind,
        "vessel": job.vessel,
        "revision": job.revision,
        "status": job.status,
        "progress": {"done": done, "total": job.total},
        "reused": job.reused,
        "rerun_of": job.rerun_of,
        "created_at": job.created_at,
        "started_at": job.started_at,
        "finished_at": job.finished_at,
        "request": serde_json::from_str::<serde_json::Value>(&job.request).unwrap_or_default(),
    });
    if let Some(error) = &job.error {
        doc["error"] = json!(error);
    }
    doc
}

async fn load_job(store: &Store, id: i64) -> ApiResult<JobRow> {
    store
        .job(id)
        .await?
        .ok_or_else(|| Problem::not_found(format!("no job {id}")))
}

#[derive(Deserialize)]
struct JobsQuery {
    vessel: Option<String>,
    status: Option<String>,
}

#[utoipa::path(get, path = "/api/v1/jobs", tag = "jobs", params(("vessel" = Option<String>, Query,), ("status" = Option<String>, Query, description = "queued, running, done, failed or cancelled")), responses((status = 200, description = "jobs, newest first", body = [Object]), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn list_jobs(
    State(s): State<Arc<AppState>>,
    Query(q): Query<JobsQuery>,
) -> ApiResult<Json<serde_json::Value>> {
    if let Some(status) = &q.status
        && !["queued", "running", "done", "failed", "cancelled"].contains(&status.as_str())
    {
        return Err(Problem::field(
            "status",
            format!("must be one of queued, running, done, failed, cancelled; got '{status}'"),
        ));
    }
    let jobs = s
        .store
        .jobs(q.vessel.as_deref(), q.status.as_deref())
        .await?;
    let mut list = vec![];
    for j in &jobs {
        list.push(job_json(j));
    }
    Ok(Json(json!(list)))
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}", tag = "jobs", params(("id" = i64, Path, description = "job id")), responses((status = 200, description = "status, progress {done, total}, timings; a scenario's summary when done", body = Object), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json")))]
async fn get_job(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
) -> ApiResult<Json<serde_json::Value>> {
    let job = load_job(&s.store, id).await?;
    let mut doc = job_json(&job);
    if job.kind == "scenario"
        && let Some(row) = s.store.results(id).await?.into_iter().next()
    {
        doc["summary"] = serde_json::from_str(row.result.as_deref().unwrap_or("null"))
            .map_err(Problem::internal)?;
    }
    Ok(Json(doc))
}

#[utoipa::path(delete, path = "/api/v1/jobs/{id}", tag = "jobs", params(("id" = i64, Path, description = "job id")), responses((status = 200, description = "the job, cancelled unless it had ended", body = Object), (status = 401, description = "the bearer token is missing or wrong", body = ProblemDoc, content_type = "application/problem+json"), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json")))]
async fn cancel_job(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
) -> ApiResult<Json<serde_json::Value>> {
    load_job(&s.store, id).await?;
    s.store.cancel_job(id).await?;
    s.changed.bump();
    let job = load_job(&s.store, id).await?;
    Ok(Json(job_json(&job)))
}

#[utoipa::path(get, path = "/api/v1/workers", tag = "service", responses((status = 200, description = "the workers whose zenoh liveliness tokens are up", body = Object)))]
async fn list_workers(State(s): State<Arc<AppState>>) -> Json<serde_json::Value> {
    Json(json!({"workers": s.workers.alive()}))
}

/// A sweep job's plan, or 422 when the job is a scenario.
fn sweep_plan(job: &JobRow) -> ApiResult<PlannedSweep> {
    match JobRequest::from_stored(&job.kind, &job.request)? {
        JobRequest::Sweep(r) => plan(&r),
        JobRequest::Scenario(_) => Err(Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "not a sweep",
            format!(
                "job {} is a scenario: it has a time series (/api/v1/jobs/{}/timeseries), no polar",
                job.id, job.id
            ),
        )),
    }
}

/// The rows of a sweep's finished cases: grid cases, or every case each adaptive search ran.
struct SweepResults {
    /// The stored rows, one per finished work item.
    rows: Vec<CaseRow>,
    /// (index into `rows`, case): one per grid case, or every case of each adaptive search
    cases: Vec<(usize, CaseResult)>,
    adaptive: Vec<AdaptiveLimit>,
    complete: bool,
}

async fn sweep_results(
    store: &Store,
    job: &JobRow,
    planned: &PlannedSweep,
) -> ApiResult<SweepResults> {
    let rows = store.results(job.id).await?;
    let complete = rows.len() as i64 == job.total;
    let mut out = SweepResults {
        rows: vec![],
        cases: vec![],
        adaptive: vec![],
        complete,
    };
    for (at, row) in rows.iter().enumerate() {
        let text = row.result.as_deref().unwrap_or("null");
        if planned.adaptive.is_some() {
            let found: AdaptiveLimit = serde_json::from_str(text).map_err(Problem::internal)?;
            out.cases
                .extend(found.cases.iter().map(|c| (at, c.clone())));
            out.adaptive.push(found);
        } else {
            let case: CaseResult = serde_json::from_str(text).map_err(Problem::internal)?;
            out.cases.push((at, case));
        }
    }
    out.rows = rows;
    Ok(out)
}

/// A sweep's polar: the static limit and (when every case is in) the dynamic one per direction,
/// as `dpcap sweep` computes them.
struct Polar {
    directions_deg: Vec<f64>,
    static_limit_kn: Vec<Option<f64>>,
    dynamic_limit_kn: Vec<Option<f64>>,
    complete: bool,
    adaptive: Vec<AdaptiveLimit>,
}

async fn sweep_polar(s: &AppState, job: &JobRow) -> ApiResult<Polar> {
    let planned = sweep_plan(job)?;
    let vessel = find(&s.store, &job.vessel, Some(job.revision))
        .await?
        .vessel;
    let results = sweep_results(&s.store, job, &planned).await?;
    let dynamic: Vec<Option<f64>> = if !results.complete {
        vec![None; planned.directions_deg.len()]
    } else if planned.adaptive.is_some() {
        planned
            .directions_deg
            .iter()
            .map(|d| {
                results
                    .adaptive
                    .iter()
                    .find(|a| a.direction_deg == *d)
                    .map(|a| a.limit_kn)
            })
            .collect()
    } else {
        let cases: Vec<CaseResult> = results.cases.iter().map(|c| c.1.clone()).collect();
        grid_limits(&planned.speeds_kn, &planned.directions_deg, &cases)
    };
    let directions = planned.directions_deg.clone();
    let statics = tokio::task::spawn_blocking(move || {
        static_polar(
            &vessel,
            &StaticOptions {
                directions_deg: directions,
                ..StaticOptions::default()
            },
        )
    })
    .await
    .map_err(Problem::internal)?
    .map_err(|e| Problem::internal(e.to_string()))?;
    Ok(Polar {
        directions_deg: planned.directions_deg,
        static_limit_kn: statics.limit_wind_kn,
        dynamic_limit_kn: dynamic,
        complete: results.complete,
        adaptive: results.adaptive,
    })
}

#[derive(Deserialize)]
struct FormatQuery {
    format: Option<String>,
}

fn wants_csv(format: Option<&str>) -> ApiResult<bool> {
    match format {
        None | Some("json") => Ok(false),
        Some("csv") => Ok(true),
        Some(other) => Err(Problem::field(
            "format",
            format!("must be json or csv, got '{other}'"),
        )),
    }
}

fn csv_response(text: String) -> Response {
    ([(header::CONTENT_TYPE, "text/csv")], text).into_response()
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/polar", tag = "results", params(("id" = i64, Path, description = "job id"), ("format" = Option<String>, Query, description = "json (default) or csv")), responses((status = 200, description = "directions_deg, static_limit_kn, dynamic_limit_kn (null until complete), as `dpcap sweep`", body = Object), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn job_polar(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
    Query(q): Query<FormatQuery>,
) -> ApiResult<Response> {
    let csv = wants_csv(q.format.as_deref())?;
    let job = load_job(&s.store, id).await?;
    let polar = sweep_polar(&s, &job).await?;
    if csv {
        return Ok(csv_response(polar_csv(
            &["direction_deg", "static_limit_kn", "dynamic_limit_kn"],
            &polar.directions_deg,
            &[&polar.static_limit_kn, &polar.dynamic_limit_kn],
        )));
    }
    let mut doc = json!({
        "job": id,
        "vessel": job.vessel,
        "revision": job.revision,
        "complete": polar.complete,
        "directions_deg": polar.directions_deg,
        "static_limit_kn": polar.static_limit_kn,
        "dynamic_limit_kn": polar.dynamic_limit_kn,
    });
    if !polar.adaptive.is_empty() {
        doc["adaptive"] = json!(
            polar
                .adaptive
                .iter()
                .map(|a| json!({
                    "direction_deg": a.direction_deg,
                    "limit_kn": a.limit_kn,
                    "failing_kn": a.failing_kn,
                    "cases": a.cases.len(),
                    "position_error_spread_m": a.position_error_spread_m,
                }))
                .collect::<Vec<_>>()
        );
    }
    Ok(Json(doc).into_response())
}

fn difference(a: &[Option<f64>], b: &[Option<f64>]) -> Vec<Option<f64>> {
    a.iter().zip(b).map(|(a, b)| Some((*b)? - (*a)?)).collect()
}

/// The polar difference of two sweeps over the same directions: b minus a, per direction.
#[utoipa::path(get, path = "/api/v1/jobs/{a}/compare/{b}", tag = "reruns", params(("a" = i64, Path,), ("b" = i64, Path,), ("format" = Option<String>, Query,)), responses((status = 200, description = "both polars and b minus a per direction", body = Object), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn compare_jobs(
    State(s): State<Arc<AppState>>,
    Path((a, b)): Path<(i64, i64)>,
    Query(q): Query<FormatQuery>,
) -> ApiResult<Response> {
    let csv = wants_csv(q.format.as_deref())?;
    let (job_a, job_b) = (load_job(&s.store, a).await?, load_job(&s.store, b).await?);
    let (pa, pb) = (
        sweep_polar(&s, &job_a).await?,
        sweep_polar(&s, &job_b).await?,
    );
    if pa.directions_deg != pb.directions_deg {
        return Err(Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "not comparable",
            format!(
                "jobs {a} and {b} have different directions: {:?} and {:?}",
                pa.directions_deg, pb.directions_deg
            ),
        ));
    }
    let static_diff = difference(&pa.static_limit_kn, &pb.static_limit_kn);
    let dynamic_diff = difference(&pa.dynamic_limit_kn, &pb.dynamic_limit_kn);
    if csv {
        return Ok(csv_response(polar_csv(
            &[
                "direction_deg",
                "a_static_limit_kn",
                "a_dynamic_limit_kn",
                "b_static_limit_kn",
                "b_dynamic_limit_kn",
                "static_difference_kn",
                "dynamic_difference_kn",
            ],
            &pa.directions_deg,
            &[
                &pa.static_limit_kn,
                &pa.dynamic_limit_kn,
                &pb.static_limit_kn,
                &pb.dynamic_limit_kn,
                &static_diff,
                &dynamic_diff,
            ],
        )));
    }
    let side = |job: &JobRow, p: &Polar| {
        json!({
            "job": job.id, "vessel": job.vessel, "revision": job.revision, "complete": p.complete,
            "static_limit_kn": p.static_limit_kn, "dynamic_limit_kn": p.dynamic_limit_kn,
        })
    };
    Ok(Json(json!({
        "directions_deg": pa.directions_deg,
        "a": side(&job_a, &pa),
        "b": side(&job_b, &pb),
        "static_difference_kn": static_diff,
        "dynamic_difference_kn": dynamic_diff,
    }))
    .into_response())
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/cases", tag = "results", params(("id" = i64, Path, description = "job id")), responses((status = 200, description = "finished cases: speed_kn, direction_deg, seed, passed, max_position_error_m, ...", body = [Object]), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json")))]
async fn job_cases(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
) -> ApiResult<Json<serde_json::Value>> {
    let job = load_job(&s.store, id).await?;
    if job.kind == "scenario" {
        let rows = s.store.results(id).await?;
        let list: Vec<_> = rows.iter().map(|r| json!({
            "case": r.idx,
            "summary": serde_json::from_str::<serde_json::Value>(r.result.as_deref().unwrap_or("null")).unwrap_or_default(),
            "finished_at": r.finished_at,
            "reused": r.reused_from.is_some(),
            "worker": r.worker,
            "attempts": r.attempts,
        })).collect();
        return Ok(Json(json!(list)));
    }
    let planned = sweep_plan(&job)?;
    let results = sweep_results(&s.store, &job, &planned).await?;
    let list: Vec<_> = results
        .cases
        .into_iter()
        .map(|(at, r)| {
            let row = &results.rows[at];
            let mut v = json!(r);
            v["case"] = json!(row.idx);
            v["finished_at"] = json!(row.finished_at);
            v["reused"] = json!(row.reused_from.is_some());
            v["worker"] = json!(row.worker);
            v["attempts"] = json!(row.attempts);
            v["has_timeseries"] = json!(planned.adaptive.is_none());
            v
        })
        .collect();
    Ok(Json(json!(list)))
}

#[derive(Deserialize)]
struct SeriesQuery {
    format: Option<String>,
    /// Comma-separated channel names (`t` is always kept).
    channels: Option<String>,
}

/// A stored series, optionally cut down to some channels, as JSON or CSV.
fn series_response(blob: &[u8], q: &SeriesQuery) -> ApiResult<Response> {
    let csv = wants_csv(q.format.as_deref())?;
    let mut series: TimeSeries = decode_series(blob).map_err(Problem::internal)?;
    if let Some(list) = &q.channels {
        let wanted: Vec<&str> = list
            .split(',')
            .map(str::trim)
            .filter(|c| !c.is_empty())
            .collect();
        if let Some(bad) = wanted
            .iter()
            .find(|w| !series.channels.iter().any(|c| c == *w))
        {
            return Err(Problem::field(
                "channels",
                format!(
                    "no channel '{bad}'; the channels are {}",
                    series.channels.join(", ")
                ),
            ));
        }
        let keep: Vec<bool> = series
            .channels
            .iter()
            .enumerate()
            .map(|(i, c)| i == 0 || wanted.contains(&c.as_str()))
            .collect();
        let mut k = keep.iter();
        series.channels.retain(|_| *k.next().unwrap_or(&false));
        let mut k = keep.iter();
        series.columns.retain(|_| *k.next().unwrap_or(&false));
    }
    if csv {
        Ok(csv_response(series.to_csv()))
    } else {
        Ok(Json(series.to_json()).into_response())
    }
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/cases/{case}/timeseries", tag = "results", params(("id" = i64, Path, description = "job id"), ("case" = i64, Path,), ("format" = Option<String>, Query,), ("channels" = Option<String>, Query, description = "comma-separated channel names; `t` is always kept")), responses((status = 200, description = "channel name -> samples at the recorder rate (CSV: one column each)", body = Object), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn case_timeseries(
    State(s): State<Arc<AppState>>,
    Path((id, case)): Path<(i64, i64)>,
    Query(q): Query<SeriesQuery>,
) -> ApiResult<Response> {
    load_job(&s.store, id).await?;
    let blob = s.store.series(id, case).await?.ok_or_else(|| {
        Problem::not_found(format!(
            "job {id} has no finished case {case} with a time series"
        ))
    })?;
    series_response(&blob, &q)
}

/// A scenario job's time series (its one case).
#[utoipa::path(get, path = "/api/v1/jobs/{id}/timeseries", tag = "results", params(("id" = i64, Path, description = "job id"), ("format" = Option<String>, Query,), ("channels" = Option<String>, Query,)), responses((status = 200, description = "a scenario job's time series", body = Object), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json"), (status = 422, description = "invalid input, the field named", body = ProblemDoc, content_type = "application/problem+json")))]
async fn job_timeseries(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
    Query(q): Query<SeriesQuery>,
) -> ApiResult<Response> {
    let job = load_job(&s.store, id).await?;
    if job.kind != "scenario" {
        return Err(Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "not a scenario",
            format!(
                "job {id} is a sweep: its cases have time series at /api/v1/jobs/{id}/cases/{{case}}/timeseries"
            ),
        ));
    }
    let blob = s.store.series(id, 0).await?.ok_or_else(|| {
        Problem::not_found(format!("job {id} has not finished (status {})", job.status))
    })?;
    series_response(&blob, &q)
}

/// Progress events of a stream are at least this far apart, ms (the end event is not held back).
const EVENT_SPACING_MS: u64 = 100;
/// A stream looks at its job at least this often even when nothing says it changed, ms.
const EVENT_POLL_MS: u64 = 1000;

/// Server-sent events of a job: `progress` (the job document) whenever the count of finished cases
/// or the status changes (at most every 100 ms), then one `end` event as soon as the job has
/// ended. Streams wake on the coordinator's commits, and end on shutdown.
#[utoipa::path(get, path = "/api/v1/jobs/{id}/events", tag = "jobs", params(("id" = i64, Path, description = "job id")), responses((status = 200, description = "server-sent events: `progress` (the job document) on every change, then `end`", content_type = "text/event-stream", body = String), (status = 404, description = "not found", body = ProblemDoc, content_type = "application/problem+json")))]
async fn job_events(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
) -> ApiResult<
    axum::response::sse::Sse<
        impl futures_util::Stream<Item = Result<axum::response::sse::Event, std::convert::Infallible>>,
    >,
> {
    use axum::response::sse::{Event, KeepAlive, Sse};
    load_job(&s.store, id).await?;
    let store = s.store.clone();
    let shutdown = s.shutdown.clone();
    let changed = s.changed.subscribe();
    let spacing = std::time::Duration::from_millis(EVENT_SPACING_MS);
    let poll = std::time::Duration::from_millis(EVENT_POLL_MS);
    // state: (last document sent, when, ended, the change counter)
    let start = (
        None::<serde_json::Value>,
        tokio::time::Instant::now() - spacing,
        false,
        changed,
    );
    let stream = futures_util::stream::unfold(start, move |(last, sent_at, ended, mut changed)| {
        let store = store.clone();
        let mut shutdown = shutdown.clone();
        async move {
            if ended || *shutdown.borrow() {
                return None;
            }
            loop {
                let Ok(Some(job)) = store.job(id).await else {
                    return None;
                };
                let doc = job_json(&job);
                let terminal = matches!(job.status.as_str(), "done" | "failed" | "cancelled");
                if last.as_ref() != Some(&doc) && (terminal || sent_at.elapsed() >= spacing) {
                    let event = Event::default().event("progress").data(doc.to_string());
                    let now = tokio::time::Instant::now();
                    return Some((Ok(event), (Some(doc), now, false, changed)));
                }
                if terminal {
                    let event = Event::default().event("end").data(doc.to_string());
                    return Some((Ok(event), (Some(doc), sent_at, true, changed)));
                }
                let wait = if last.as_ref() != Some(&doc) {
                    // a change to send once the spacing allows
                    spacing.saturating_sub(sent_at.elapsed())
                } else {
                    poll
                };
                tokio::select! {
                    _ = tokio::time::timeout(wait, changed.changed()) => {}
                    _ = shutdown.changed() => return None,
                }
            }
        }
    });
    Ok(Sse::new(stream).keep_alive(KeepAlive::default()))
}
