//! A sweep's polar: per direction the static limit and (once every case is in) the dynamic one,
//! and beside them the vessel's DNV-ST-0111 Level 1 on the sweep's directions.

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use dpcap_shared::base::units::mps_to_knots;
use dpcap_shared::capability::dynamic_capability::{AdaptiveLimit, CapabilityPolar, CaseResult};
use dpcap_shared::capability::level1::capability::{Numbers, level1_hull};
use dpcap_shared::capability::static_capability::polar_csv;
use dpcap_shared::capability::static_capability::{CapabilityError, StaticPolar};
use dpcap_shared::plant::PlantError;
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::sweep::SweepSpec;
use dpcap_shared::{StaticOptions, static_polar};
use serde::Serialize;
use utoipa::ToSchema;

use super::formats::{ParquetFile, TabularQuery, parquet_response};
use crate::service::extract::{Path, Query};
use crate::service::level1::level1_result;
use crate::service::planner::not_simulatable;
use crate::service::planner::{JobRequest, plan};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::routes::jobs::load_job;
use crate::service::routes::vessels::{Format, csv_response, find};
use crate::service::state::{AppState, Shared};
use crate::service::store::{CaseRow, JobRow, Store};
use dpcap_shared::work::parquet::records_parquet;

/// A sweep's polar: per direction the static limit and (once every case is in) the dynamic one,
/// the fields of `dpcap sweep`.
#[derive(Serialize, ToSchema)]
pub struct JobPolar {
    pub job: i64,
    pub vessel: String,
    pub revision: i64,
    /// Every case is in (the dynamic limits are null until then).
    pub complete: bool,
    #[serde(flatten)]
    pub polar: CapabilityPolar,
    /// DNV-ST-0111 Level 1 of the job's vessel revision on the sweep's directions (edition
    /// 2021); null when the vessel lacks Level 1 data.
    pub level1: Option<PolarLevel1>,
}

/// The intact vessel's DNV-ST-0111 Level 1 per direction of the sweep (edition 2021), beside the
/// static and dynamic limits; the whole result is `GET /api/v1/vessels/{name}/level1` with
/// `revision` and these `directions`.
#[derive(Serialize, ToSchema)]
pub struct PolarLevel1 {
    pub edition: Edition,
    /// DP capability-L1(A, B, C, D) over the sweep's directions (A: those within 330-30 deg).
    pub notation: String,
    pub numbers: Numbers,
    /// The intact DP number per direction of `directions_deg`.
    pub dp_number: Vec<u8>,
    /// The intact limiting wind speed per direction, m/s.
    pub limit_wind_mps: Vec<f64>,
    /// The same, kn.
    pub limit_wind_kn: Vec<f64>,
    /// The Level 1 result's content hash (its `ETag` on the vessel's level1 endpoint).
    pub content_hash: String,
}

/// Level 1 beside a sweep's polar: null when the vessel lacks its data (and, logged, when the
/// computation fails: the polar itself is still answered).
pub(super) async fn polar_level1(
    s: &AppState,
    job: &JobRow,
    directions_deg: &[f64],
) -> Result<Option<PolarLevel1>, Problem> {
    let vessel = find(&s.store, &job.vessel, Some(job.revision))
        .await?
        .vessel;
    if level1_hull(&vessel).is_err() {
        return Ok(None);
    }
    let edition = Edition::Dnv2021;
    let result = match level1_result(&s.store, &vessel, edition, directions_deg.to_vec()).await {
        Ok(r) => r,
        Err(p) if p.status.is_server_error() => {
            tracing::warn!(job = job.id, "Level 1 beside the polar: {}", p.detail);
            return Ok(None);
        }
        Err(p) => {
            tracing::info!(job = job.id, "no Level 1 beside the polar: {}", p.detail);
            return Ok(None);
        }
    };
    let content_hash = result.content_hash.clone();
    let report = result.report()?;
    Ok(Some(PolarLevel1 {
        edition,
        notation: report.notation,
        numbers: report.numbers,
        limit_wind_kn: report
            .intact
            .limit_wind_mps
            .iter()
            .map(|&v| mps_to_knots(v))
            .collect(),
        dp_number: report.intact.dp_number,
        limit_wind_mps: report.intact.limit_wind_mps,
        content_hash,
    }))
}

/// A sweep job's plan, or 422 when the job is a scenario.
pub(super) fn sweep_plan(job: &JobRow) -> Result<SweepSpec, Problem> {
    match JobRequest::from_stored(job.kind, &job.request)? {
        JobRequest::Sweep(r) => plan(&r),
        JobRequest::Level3(_) => Err(Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "not a sweep",
            format!(
                "job {} is a Level 3 study: its report is /api/v1/jobs/{}/level3, no polar",
                job.id, job.id
            ),
        )),
        JobRequest::Operability(_) => Err(Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "not a sweep",
            format!(
                "job {} is an operability question: its answer is /api/v1/jobs/{}/operability, no polar",
                job.id, job.id
            ),
        )),
        JobRequest::Study(_) => Err(Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "not a sweep",
            format!(
                "job {} is a design study: its report is /api/v1/jobs/{}/study, no polar",
                job.id, job.id
            ),
        )),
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

/// A sweep's finished cases: grid cases, or every case each adaptive search ran.
pub(super) struct SweepResults {
    /// One per grid case, or every case of each adaptive search.
    pub cases: Vec<CaseResult>,
    adaptive: Vec<AdaptiveLimit>,
    complete: bool,
}

impl SweepResults {
    /// A running grid sweep's, for its polar: no cases read.
    fn pending() -> SweepResults {
        SweepResults {
            cases: vec![],
            adaptive: vec![],
            complete: false,
        }
    }
}

pub(super) async fn sweep_results(
    store: &Store,
    job: &JobRow,
    planned: &SweepSpec,
) -> Result<SweepResults, Problem> {
    let rows = store.results(job.id).await?;
    let complete = rows.len() as i64 == job.total;
    let mut out = SweepResults {
        cases: vec![],
        adaptive: vec![],
        complete,
    };
    for row in &rows {
        match parse_sweep_row(row, planned.adaptive_kn.is_some())? {
            SweepRow::Adaptive(found) => {
                out.cases.extend(found.cases.iter().cloned());
                out.adaptive.push(found);
            }
            SweepRow::Grid(case) => out.cases.push(case),
        }
    }
    Ok(out)
}

/// A stored sweep row: one grid case, or an adaptive search with every case it ran.
pub(super) enum SweepRow {
    Grid(CaseResult),
    Adaptive(AdaptiveLimit),
}

pub(super) fn parse_sweep_row(row: &CaseRow, adaptive: bool) -> Result<SweepRow, Problem> {
    let text = row.result.as_deref().unwrap_or("null");
    Ok(if adaptive {
        SweepRow::Adaptive(serde_json::from_str(text).map_err(Problem::internal)?)
    } else {
        SweepRow::Grid(serde_json::from_str(text).map_err(Problem::internal)?)
    })
}

/// A sweep's polar as `dpcap sweep` computes it (`CapabilityPolar`), its dynamic limits null until
/// every case is in.
pub(super) struct Polar {
    pub polar: CapabilityPolar,
    pub complete: bool,
}

pub(super) async fn sweep_polar(s: &AppState, job: &JobRow) -> Result<Polar, Problem> {
    // a finished job's polar never changes (its id and creation time name it: SQLite may
    // give a deleted job's id to the next)
    let key = format!("{}@{}", job.id, job.created_at);
    if let Some(polar) = s.polars.get(&key) {
        return Ok(Polar {
            polar: (*polar).clone(),
            complete: true,
        });
    }
    let planned = sweep_plan(job)?;
    let statics = static_limits(s, job, &planned.directions_deg).await?;
    // while a grid sweep runs its dynamic limits are not given: no need to read its cases
    let adaptive = planned.adaptive_kn.is_some();
    let results = if adaptive || job.done >= job.total {
        sweep_results(&s.store, job, &planned).await?
    } else {
        SweepResults::pending()
    };
    let mut polar = if adaptive {
        CapabilityPolar::adaptive(&statics, &results.adaptive)
    } else {
        CapabilityPolar::grid(&statics, &planned.speeds_kn, &results.cases)
    };
    if !results.complete {
        polar.dynamic_limit_kn.fill(None);
    }
    if polar.adaptive.as_ref().is_some_and(Vec::is_empty) {
        polar.adaptive = None;
    }
    if results.complete {
        s.polars.put(key, polar.clone());
    }
    Ok(Polar {
        polar,
        complete: results.complete,
    })
}

/// The static polar of a job's vessel revision on its directions, computed once per process
/// (a revision never changes).
async fn static_limits(
    s: &AppState,
    job: &JobRow,
    directions_deg: &[f64],
) -> Result<StaticPolar, Problem> {
    let key = format!(
        "{}:{}:{}",
        job.vessel,
        job.revision,
        serde_json::to_string(directions_deg).map_err(Problem::internal)?
    );
    if let Some(statics) = s.statics.get(&key) {
        return Ok((*statics).clone());
    }
    let vessel = find(&s.store, &job.vessel, Some(job.revision))
        .await?
        .vessel;
    let directions = directions_deg.to_vec();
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
    .map_err(|e| match e {
        // a job stored before submissions checked this
        CapabilityError::Plant(PlantError::NotSimulatable { name, missing }) => {
            not_simulatable(&name, &missing)
        }
        other => Problem::internal(other.to_string()),
    })?;
    Ok((*s.statics.put(key, statics)).clone())
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/polar", tag = "results",
    params(("id" = i64, Path, description = "job id"), TabularQuery),
    responses((status = 200, description = "directions_deg, static_limit_kn, dynamic_limit_kn (null until complete), as `dpcap sweep`; JSON also `level1`, the vessel's DNV-ST-0111 Level 1 on these directions (null without Level 1 data); CSV and Parquet one row per direction with these three columns",
            content((JobPolar = "application/json"), (String = "text/csv"), (ParquetFile = "application/vnd.apache.parquet"))),
        (status = 206, description = "the byte range asked of the Parquet file", content((ParquetFile = "application/vnd.apache.parquet"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn job_polar(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<TabularQuery>,
    headers: axum::http::HeaderMap,
) -> Result<Response, Problem> {
    let format = q.format.unwrap_or_default();
    let job = load_job(&s.store, id).await?;
    let Polar { polar, complete } = sweep_polar(&s, &job).await?;
    match format {
        Format::Csv => {
            return Ok(csv_response(polar_csv(
                &["direction_deg", "static_limit_kn", "dynamic_limit_kn"],
                &polar.directions_deg,
                &[&polar.static_limit_kn, &polar.dynamic_limit_kn],
            )));
        }
        Format::Parquet => {
            let rows: Vec<serde_json::Value> = (0..polar.directions_deg.len())
                .map(|k| {
                    serde_json::json!({
                        "direction_deg": polar.directions_deg[k],
                        "static_limit_kn": polar.static_limit_kn.get(k).copied().flatten(),
                        "dynamic_limit_kn": polar.dynamic_limit_kn.get(k).copied().flatten(),
                    })
                })
                .collect();
            let bytes = records_parquet(&rows).map_err(Problem::internal)?;
            return Ok(parquet_response(
                bytes,
                headers.get(axum::http::header::RANGE),
            ));
        }
        Format::Json => {}
    }
    let level1 = polar_level1(&s, &job, &polar.directions_deg).await?;
    Ok(Json(JobPolar {
        job: id,
        vessel: job.vessel,
        revision: job.revision,
        complete,
        polar,
        level1,
    })
    .into_response())
}
