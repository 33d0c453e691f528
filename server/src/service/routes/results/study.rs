//! A design study's report once every variant is in: the JSON of `dpcap study`, its CSV (one
//! row per variant) or the same rows as Parquet, gathered from the stored variants (each kept by
//! its content hash, so a reused one reads as computed).

use axum::Json;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use dpcap_shared::Vessel;
use dpcap_shared::capability::study::{Study, StudyReport, Variant};

use super::formats::{ParquetFile, TabularQuery, all_results, other_kind, parquet_response};
use crate::service::extract::{Path, Query};
use crate::service::planner::JobRequest;
use crate::service::planner::Weather;
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::routes::jobs::{JobWeather, job_weather, load_job};
use crate::service::routes::vessels::{Format, csv_response, find};
use crate::service::state::Shared;
use crate::service::store::{CaseRow, JobRow, Store};
use crate::service::study::StudyRequest;
use dpcap_shared::work::parquet::records_parquet;

/// `then` of a stored study job's model study and its variants so far (`rows`, in case order),
/// off the async threads; an operability objective's weather is read again from its stored
/// hindcast or site, as the job was planned.
pub(crate) async fn with_stored_study<T: Send + 'static>(
    store: &Store,
    request: StudyRequest,
    vessel: Vessel,
    rows: &[CaseRow],
    then: impl FnOnce(&Vessel, Study, Vec<Variant>) -> Result<T, Problem> + Send + 'static,
) -> Result<T, Problem> {
    let weather = job_weather(store, &JobRequest::Study(request.clone())).await?;
    let results: Vec<Option<String>> = rows.iter().map(|row| row.result.clone()).collect();
    tokio::task::spawn_blocking(move || {
        let weather = weather.map(JobWeather::read).transpose()?;
        let study = request.study(&vessel, weather.map(Weather::study_weather))?;
        let variants = results
            .iter()
            .map(|r| serde_json::from_str::<Variant>(r.as_deref().unwrap_or("null")))
            .collect::<Result<Vec<_>, _>>()
            .map_err(Problem::internal)?;
        then(&vessel, study, variants)
    })
    .await
    .map_err(Problem::internal)?
}

/// A study job's request, or 422 when the job is of another kind.
fn study_request(job: &JobRow) -> Result<StudyRequest, Problem> {
    match JobRequest::from_stored(job.kind, &job.request)? {
        JobRequest::Study(r) => Ok(r),
        _ => Err(other_kind(job, "not a design study", "/cases")),
    }
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/study", tag = "results",
    params(("id" = i64, Path, description = "job id"), TabularQuery),
    responses((status = 200, description = "the report of `dpcap study`: `axes` (each `path` and `values`), `variants` (each `values` by path, `installed_power_kw`, `installed_thrust_n`, `status` and its objective's report: `level1`, `operability` or `level2_site`), `figure` (what the Pareto front and the tornado measure), with a target `least`. CSV and Parquet: one row per variant (its values by path, installed power and thrust, status, and the objective's figures: Level 1's notation, A to D and the mean limiting wind intact and in the worst case; operability's best-heading workable share intact and in the worst case; Level 2-Site's mean and least limiting wind intact and in the worst case)",
            content((StudyReport = "application/json"), (String = "text/csv"), (ParquetFile = "application/vnd.apache.parquet"))),
        (status = 206, description = "the byte range asked of the Parquet file", content((ParquetFile = "application/vnd.apache.parquet"))),
        (status = 404, response = ProblemResponse),
        (status = 409, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn job_study(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<TabularQuery>,
    headers: axum::http::HeaderMap,
) -> Result<Response, Problem> {
    let range = headers.get(axum::http::header::RANGE).cloned();
    let job = load_job(&s.store, id).await?;
    let request = study_request(&job)?;
    let needs =
        format!("its report needs them all (each finished one is in /api/v1/jobs/{id}/cases)");
    let rows = all_results(&s.store, &job, "study not finished yet", "variants", &needs).await?;
    let vessel = find(&s.store, &job.vessel, Some(job.revision))
        .await?
        .vessel;
    let format = q.format.unwrap_or_default();
    let report = with_stored_study(
        &s.store,
        request,
        vessel,
        &rows,
        |vessel, study, variants| Ok(study.report(&vessel.name, variants)),
    )
    .await?;
    Ok(match format {
        Format::Json => Json(report).into_response(),
        Format::Csv => csv_response(report.to_csv()),
        Format::Parquet => parquet_response(
            records_parquet(&report.records()).map_err(Problem::internal)?,
            range.as_ref(),
        ),
    })
}
