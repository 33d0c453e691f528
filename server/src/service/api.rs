//! The REST API (axum): health, vessels with revisions, the static polar of a stored vessel.
//! Errors are RFC 9457 problem+json (`problem.rs`).

use std::sync::Arc;

use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, QueryRejection};
use axum::extract::{DefaultBodyLimit, FromRequest, FromRequestParts, Path, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use dpcap_shared::capability::polar_csv;
use dpcap_shared::vessel::VesselError;
use dpcap_shared::{StaticOptions, Vessel, static_polar};
use serde::Deserialize;
use serde_json::json;

use super::jobs::{SweepRequest, case_inputs, plan};
use super::problem::Problem;
use super::store::JobRow;
use super::store::{Store, VesselRevision};
use crate::ranges::parse_list;

/// Largest request body accepted, bytes.
pub const BODY_LIMIT: usize = 1 << 20;

#[derive(Clone)]
pub struct AppState {
    pub store: Store,
    /// Turns true when the server shuts down, so open event streams end.
    pub shutdown: tokio::sync::watch::Receiver<bool>,
}

pub fn router(state: AppState) -> Router {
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
        .fallback(|| async { Problem::not_found("no such endpoint") })
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .with_state(Arc::new(state))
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

async fn health() -> Json<serde_json::Value> {
    Json(json!({"status": "ok"}))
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

async fn get_vessel(
    State(s): State<Arc<AppState>>,
    Path(name): Path<String>,
    Query(q): Query<RevisionQuery>,
) -> ApiResult<Json<VesselRevision>> {
    Ok(Json(find(&s.store, &name, q.revision).await?))
}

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

fn parse_sweep(body: &[u8]) -> ApiResult<SweepRequest> {
    let de = &mut serde_json::Deserializer::from_str(json_text(body)?);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        Problem::field(
            if path == "." { "body" } else { &path },
            e.inner().to_string(),
        )
    })
}

async fn submit_job(State(s): State<Arc<AppState>>, RawBody(body): RawBody) -> ApiResult<Response> {
    let request = parse_sweep(&body)?;
    let planned = plan(&request)?;
    let found = find(&s.store, &request.vessel, request.revision)
        .await
        .map_err(|p| {
            if p.status == StatusCode::NOT_FOUND {
                Problem::field("vessel", p.detail)
            } else {
                p
            }
        })?;
    let inputs = case_inputs(&found.vessel, &planned)?;
    let stored = serde_json::to_string(&request).map_err(Problem::internal)?;
    let id = s
        .store
        .create_job("sweep", &found.name, found.revision, &stored, &inputs)
        .await?;
    let doc = json!({"id": id, "status": "queued", "vessel": found.name, "revision": found.revision, "total": inputs.len()});
    Ok((StatusCode::ACCEPTED, Json(doc)).into_response())
}

async fn job_json(store: &Store, job: &JobRow) -> ApiResult<serde_json::Value> {
    let done = store.done_count(job.id).await?;
    Ok(json!({
        "id": job.id,
        "kind": job.kind,
        "vessel": job.vessel,
        "revision": job.revision,
        "status": job.status,
        "progress": {"done": done, "total": job.total},
        "created_at": job.created_at,
        "started_at": job.started_at,
        "finished_at": job.finished_at,
    }))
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

async fn list_jobs(
    State(s): State<Arc<AppState>>,
    Query(q): Query<JobsQuery>,
) -> ApiResult<Json<serde_json::Value>> {
    let jobs = s
        .store
        .jobs(q.vessel.as_deref(), q.status.as_deref())
        .await?;
    let mut list = vec![];
    for j in &jobs {
        list.push(job_json(&s.store, j).await?);
    }
    Ok(Json(json!(list)))
}

async fn get_job(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
) -> ApiResult<Json<serde_json::Value>> {
    let job = load_job(&s.store, id).await?;
    Ok(Json(job_json(&s.store, &job).await?))
}

async fn cancel_job(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
) -> ApiResult<Json<serde_json::Value>> {
    load_job(&s.store, id).await?;
    s.store.cancel_job(id).await?;
    let job = load_job(&s.store, id).await?;
    Ok(Json(job_json(&s.store, &job).await?))
}

type StoredCase = (
    i64,
    Option<String>,
    dpcap_shared::dynamic_capability::CaseResult,
);

async fn case_results(store: &Store, id: i64) -> ApiResult<Vec<StoredCase>> {
    store
        .results(id)
        .await?
        .into_iter()
        .map(|row| {
            let text = row.result.unwrap_or_default();
            serde_json::from_str(&text)
                .map(|r| (row.idx, row.finished_at, r))
                .map_err(Problem::internal)
        })
        .collect()
}

async fn job_cases(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
) -> ApiResult<Json<serde_json::Value>> {
    load_job(&s.store, id).await?;
    let rows: Vec<_> = case_results(&s.store, id)
        .await?
        .into_iter()
        .map(|(idx, finished_at, r)| {
            let mut v = json!(r);
            v["case"] = json!(idx);
            v["finished_at"] = json!(finished_at);
            v
        })
        .collect();
    Ok(Json(json!(rows)))
}

#[derive(Deserialize)]
struct FormatQuery {
    format: Option<String>,
}

async fn job_polar(
    State(s): State<Arc<AppState>>,
    Path(id): Path<i64>,
    Query(q): Query<FormatQuery>,
) -> ApiResult<Response> {
    let job = load_job(&s.store, id).await?;
    let request: SweepRequest = serde_json::from_str(&job.request).map_err(Problem::internal)?;
    let planned = plan(&request)?;
    let vessel = find(&s.store, &job.vessel, Some(job.revision))
        .await?
        .vessel;
    let results: Vec<_> = case_results(&s.store, id)
        .await?
        .into_iter()
        .map(|(_, _, r)| r)
        .collect();
    let complete = results.len() as i64 == job.total;
    let dynamic = dpcap_shared::dynamic_capability::grid_limits(
        &planned.speeds_kn,
        &planned.directions_deg,
        &results,
    );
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
    match q.format.as_deref() {
        None | Some("json") => Ok(Json(json!({
            "job": id,
            "complete": complete,
            "directions_deg": planned.directions_deg,
            "static_limit_kn": statics.limit_wind_kn,
            "dynamic_limit_kn": if complete { json!(dynamic) } else { json!(vec![serde_json::Value::Null; dynamic.len()]) },
        }))
        .into_response()),
        Some("csv") => {
            let shown = if complete { dynamic.clone() } else { vec![None; dynamic.len()] };
            let csv = polar_csv(
                &["direction_deg", "static_limit_kn", "dynamic_limit_kn"],
                &planned.directions_deg,
                &[&statics.limit_wind_kn, &shown],
            );
            Ok(([(header::CONTENT_TYPE, "text/csv")], csv).into_response())
        }
        Some(other) => Err(Problem::field("format", format!("must be json or csv, got '{other}'"))),
    }
}

async fn case_timeseries(
    State(s): State<Arc<AppState>>,
    Path((id, case)): Path<(i64, i64)>,
    Query(q): Query<FormatQuery>,
) -> ApiResult<Response> {
    load_job(&s.store, id).await?;
    let blob = s
        .store
        .series(id, case)
        .await?
        .ok_or_else(|| Problem::not_found(format!("job {id} has no finished case {case}")))?;
    let series: dpcap_shared::simulation::TimeSeries =
        serde_json::from_slice(&blob).map_err(Problem::internal)?;
    match q.format.as_deref() {
        None | Some("json") => Ok(Json(series.to_json()).into_response()),
        Some("csv") => Ok(([(header::CONTENT_TYPE, "text/csv")], series.to_csv()).into_response()),
        Some(other) => Err(Problem::field(
            "format",
            format!("must be json or csv, got '{other}'"),
        )),
    }
}

/// How often an event stream looks at its job, ms.
const EVENT_POLL_MS: u64 = 200;

/// Server-sent events of a job: `progress` (the job document) whenever the count of finished cases
/// or the status changes, then one `end` event when the job has ended. Streams end on shutdown.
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
    // state: (last document sent, ended)
    let stream = futures_util::stream::unfold(
        (None::<serde_json::Value>, false),
        move |(last, ended)| {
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
                    let Ok(doc) = job_json(&store, &job).await else {
                        return None;
                    };
                    let terminal = matches!(job.status.as_str(), "done" | "failed" | "cancelled");
                    if last.as_ref() != Some(&doc) {
                        let event = Event::default().event("progress").data(doc.to_string());
                        return Some((Ok(event), (Some(doc), false)));
                    }
                    if terminal {
                        let event = Event::default().event("end").data(doc.to_string());
                        return Some((Ok(event), (Some(doc), true)));
                    }
                    tokio::select! {
                        () = tokio::time::sleep(std::time::Duration::from_millis(EVENT_POLL_MS)) => {}
                        _ = shutdown.changed() => return None,
                    }
                }
            }
        },
    );
    Ok(Sse::new(stream).keep_alive(KeepAlive::default()))
}
