//! A job's results: a sweep's polar (static beside dynamic, as `dpcap sweep`), the comparison of
//! two sweeps, the finished cases, and the recorded time series, as JSON or CSV.

use std::collections::BTreeMap;

use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use dpcap_shared::capability::polar_csv;
use dpcap_shared::dynamic_capability::{AdaptiveLimit, CaseResult, grid_limits};
use dpcap_shared::simulation::TimeSeries;
use dpcap_shared::sweep::SweepSpec;
use dpcap_shared::{StaticOptions, static_polar};
use dpcap_worker::protocol::decode_series;
use serde::{Deserialize, Serialize};
use utoipa::{IntoParams, ToSchema};

use super::jobs::load_job;
use super::vessels::{Format, csv_response, find};
use crate::service::app::{AppState, Shared};
use crate::service::extract::{Path, Query};
use crate::service::planner::{JobRequest, plan};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::status::JobKind;
use crate::service::store::{CaseRow, JobRow, Store};

pub fn router() -> Router<Shared> {
    Router::new()
        .route("/api/v1/jobs/{id}/polar", get(job_polar))
        .route("/api/v1/jobs/{id}/cases", get(job_cases))
        .route(
            "/api/v1/jobs/{id}/cases/{case}/timeseries",
            get(case_timeseries),
        )
        .route("/api/v1/jobs/{id}/timeseries", get(job_timeseries))
        .route("/api/v1/jobs/{a}/compare/{b}", get(compare_jobs))
}

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct FormatQuery {
    format: Option<Format>,
}

/// One direction's adaptive search.
#[derive(Serialize, ToSchema)]
pub struct AdaptiveDoc {
    pub direction_deg: f64,
    /// Highest wind speed found to hold, kn.
    pub limit_kn: f64,
    /// Lowest wind speed found to fail, kn.
    pub failing_kn: f64,
    /// Cases the search ran.
    pub cases: usize,
    pub position_error_spread_m: f64,
}

/// A sweep's polar: per direction the static limit and (once every case is in) the dynamic one.
#[derive(Serialize, ToSchema)]
pub struct JobPolar {
    pub job: i64,
    pub vessel: String,
    pub revision: i64,
    /// Every case is in (the dynamic limits are null until then).
    pub complete: bool,
    pub directions_deg: Vec<f64>,
    pub static_limit_kn: Vec<Option<f64>>,
    pub dynamic_limit_kn: Vec<Option<f64>>,
    /// Adaptive sweeps: each direction's search.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adaptive: Option<Vec<AdaptiveDoc>>,
}

/// One side of a comparison.
#[derive(Serialize, ToSchema)]
pub struct CompareSide {
    pub job: i64,
    pub vessel: String,
    pub revision: i64,
    pub complete: bool,
    pub static_limit_kn: Vec<Option<f64>>,
    pub dynamic_limit_kn: Vec<Option<f64>>,
}

/// Two sweeps' polars over the same directions and b minus a per direction.
#[derive(Serialize, ToSchema)]
pub struct Comparison {
    pub directions_deg: Vec<f64>,
    pub a: CompareSide,
    pub b: CompareSide,
    pub static_difference_kn: Vec<Option<f64>>,
    pub dynamic_difference_kn: Vec<Option<f64>>,
}

/// How a finished case was computed.
#[derive(Serialize, ToSchema)]
pub struct CaseRecord {
    /// The case's number in its job.
    pub case: i64,
    pub finished_at: Option<String>,
    /// Its result was copied from an earlier case with the same inputs.
    pub reused: bool,
    /// The worker that computed it.
    pub worker: Option<String>,
    /// Times it was leased.
    pub attempts: i64,
    /// Results received for it, duplicates included (one is stored).
    pub deliveries: i64,
}

impl From<&CaseRow> for CaseRecord {
    fn from(row: &CaseRow) -> Self {
        CaseRecord {
            case: row.idx,
            finished_at: row.finished_at.clone(),
            reused: row.reused_from.is_some(),
            worker: row.worker.clone(),
            attempts: row.attempts,
            deliveries: row.deliveries,
        }
    }
}

/// A sweep's case: its result beside how it was computed.
#[derive(Serialize, ToSchema)]
pub struct SweepCase {
    #[serde(flatten)]
    pub result: CaseResult,
    #[serde(flatten)]
    pub record: CaseRecord,
    /// Whether `/cases/{case}/timeseries` has its series (grid cases; not adaptive ones).
    pub has_timeseries: bool,
}

/// A scenario job's one case.
#[derive(Serialize, ToSchema)]
pub struct ScenarioCase {
    /// The run's summary.
    #[schema(value_type = Object)]
    pub summary: serde_json::Value,
    #[serde(flatten)]
    pub record: CaseRecord,
}

/// A finished case of a sweep or a scenario.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum CaseDoc {
    Sweep(SweepCase),
    Scenario(ScenarioCase),
}

/// Channel name -> samples at the recorder rate (`t_s` first).
#[derive(Serialize, ToSchema)]
#[schema(value_type = BTreeMap<String, Vec<f64>>)]
pub struct SeriesDoc(BTreeMap<String, Vec<f64>>);

/// A sweep job's plan, or 422 when the job is a scenario.
fn sweep_plan(job: &JobRow) -> Result<SweepSpec, Problem> {
    match JobRequest::from_stored(job.kind, &job.request)? {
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
    planned: &SweepSpec,
) -> Result<SweepResults, Problem> {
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
        if planned.adaptive_kn.is_some() {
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

async fn sweep_polar(s: &AppState, job: &JobRow) -> Result<Polar, Problem> {
    let planned = sweep_plan(job)?;
    let vessel = find(&s.store, &job.vessel, Some(job.revision))
        .await?
        .vessel;
    let results = sweep_results(&s.store, job, &planned).await?;
    let dynamic: Vec<Option<f64>> = if !results.complete {
        vec![None; planned.directions_deg.len()]
    } else if planned.adaptive_kn.is_some() {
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

#[utoipa::path(get, path = "/api/v1/jobs/{id}/polar", tag = "results",
    params(("id" = i64, Path, description = "job id"), FormatQuery),
    responses((status = 200, description = "directions_deg, static_limit_kn, dynamic_limit_kn (null until complete), as `dpcap sweep`",
            content((JobPolar = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn job_polar(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<FormatQuery>,
) -> Result<Response, Problem> {
    let job = load_job(&s.store, id).await?;
    let polar = sweep_polar(&s, &job).await?;
    if q.format == Some(Format::Csv) {
        return Ok(csv_response(polar_csv(
            &["direction_deg", "static_limit_kn", "dynamic_limit_kn"],
            &polar.directions_deg,
            &[&polar.static_limit_kn, &polar.dynamic_limit_kn],
        )));
    }
    let adaptive = (!polar.adaptive.is_empty()).then(|| {
        polar
            .adaptive
            .iter()
            .map(|a| AdaptiveDoc {
                direction_deg: a.direction_deg,
                limit_kn: a.limit_kn,
                failing_kn: a.failing_kn,
                cases: a.cases.len(),
                position_error_spread_m: a.position_error_spread_m,
            })
            .collect()
    });
    Ok(Json(JobPolar {
        job: id,
        vessel: job.vessel,
        revision: job.revision,
        complete: polar.complete,
        directions_deg: polar.directions_deg,
        static_limit_kn: polar.static_limit_kn,
        dynamic_limit_kn: polar.dynamic_limit_kn,
        adaptive,
    })
    .into_response())
}

fn difference(a: &[Option<f64>], b: &[Option<f64>]) -> Vec<Option<f64>> {
    a.iter().zip(b).map(|(a, b)| Some((*b)? - (*a)?)).collect()
}

fn side(job: &JobRow, p: &Polar) -> CompareSide {
    CompareSide {
        job: job.id,
        vessel: job.vessel.clone(),
        revision: job.revision,
        complete: p.complete,
        static_limit_kn: p.static_limit_kn.clone(),
        dynamic_limit_kn: p.dynamic_limit_kn.clone(),
    }
}

/// The polar difference of two sweeps over the same directions: b minus a, per direction.
#[utoipa::path(get, path = "/api/v1/jobs/{a}/compare/{b}", tag = "reruns",
    params(("a" = i64, Path, description = "job id"), ("b" = i64, Path, description = "job id"), FormatQuery),
    responses((status = 200, description = "both polars and b minus a per direction",
            content((Comparison = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn compare_jobs(
    State(s): State<Shared>,
    Path((a, b)): Path<(i64, i64)>,
    Query(q): Query<FormatQuery>,
) -> Result<Response, Problem> {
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
    if q.format == Some(Format::Csv) {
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
    Ok(Json(Comparison {
        directions_deg: pa.directions_deg.clone(),
        a: side(&job_a, &pa),
        b: side(&job_b, &pb),
        static_difference_kn: static_diff,
        dynamic_difference_kn: dynamic_diff,
    })
    .into_response())
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/cases", tag = "results",
    params(("id" = i64, Path, description = "job id")),
    responses((status = 200, description = "finished cases in case order: a sweep's results (speed_kn, direction_deg, seed, passed, max_position_error_m, ...) or a scenario's summary, each with how it was computed", body = [CaseDoc]),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn job_cases(
    State(s): State<Shared>,
    Path(id): Path<i64>,
) -> Result<Json<Vec<CaseDoc>>, Problem> {
    let job = load_job(&s.store, id).await?;
    if job.kind == JobKind::Scenario {
        let rows = s.store.results(id).await?;
        let mut list = vec![];
        for r in &rows {
            let summary = serde_json::from_str(r.result.as_deref().unwrap_or("null"))
                .map_err(Problem::internal)?;
            list.push(CaseDoc::Scenario(ScenarioCase {
                summary,
                record: CaseRecord::from(r),
            }));
        }
        return Ok(Json(list));
    }
    let planned = sweep_plan(&job)?;
    let results = sweep_results(&s.store, &job, &planned).await?;
    let list = results
        .cases
        .into_iter()
        .map(|(at, result)| {
            CaseDoc::Sweep(SweepCase {
                result,
                record: CaseRecord::from(&results.rows[at]),
                has_timeseries: planned.adaptive_kn.is_none(),
            })
        })
        .collect();
    Ok(Json(list))
}

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct SeriesQuery {
    format: Option<Format>,
    /// Comma-separated channel names (`t_s` is always kept).
    channels: Option<String>,
}

/// A stored series, optionally cut down to some channels, as JSON or CSV.
fn series_response(blob: &[u8], q: &SeriesQuery) -> Result<Response, Problem> {
    let mut series: TimeSeries = decode_series(blob).map_err(Problem::internal)?;
    if let Some(list) = &q.channels {
        keep_channels(&mut series, list)?;
    }
    if q.format == Some(Format::Csv) {
        Ok(csv_response(series.to_csv()))
    } else {
        Ok(Json(series.to_json()).into_response())
    }
}

/// Drops every channel but the time and those listed (an unknown one is the request's fault).
fn keep_channels(series: &mut TimeSeries, list: &str) -> Result<(), Problem> {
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
    Ok(())
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/cases/{case}/timeseries", tag = "results",
    params(("id" = i64, Path, description = "job id"), ("case" = i64, Path, description = "case number"), SeriesQuery),
    responses((status = 200, description = "channel name -> samples at the recorder rate (CSV: one column each)",
            content((SeriesDoc = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn case_timeseries(
    State(s): State<Shared>,
    Path((id, case)): Path<(i64, i64)>,
    Query(q): Query<SeriesQuery>,
) -> Result<Response, Problem> {
    load_job(&s.store, id).await?;
    let blob = s.store.series(id, case).await?.ok_or_else(|| {
        Problem::not_found(format!(
            "job {id} has no finished case {case} with a time series"
        ))
    })?;
    series_response(&blob, &q)
}

/// A scenario job's time series (its one case).
#[utoipa::path(get, path = "/api/v1/jobs/{id}/timeseries", tag = "results",
    params(("id" = i64, Path, description = "job id"), SeriesQuery),
    responses((status = 200, description = "a scenario job's time series",
            content((SeriesDoc = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn job_timeseries(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<SeriesQuery>,
) -> Result<Response, Problem> {
    let job = load_job(&s.store, id).await?;
    if job.kind != JobKind::Scenario {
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
