//! An operability job's answer once every chunk is in: the JSON of `dpcap operability` (CSV: its
//! table, one row per heading and one for the best heading), from the stored chunks' utilisation
//! and the hindcast they came from.

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use dpcap_shared::capability::site::builtin_sites::BuiltinSite;
use dpcap_shared::capability::site::hindcast::ReadOptions;
use dpcap_shared::capability::site::operability::{
    ConditionRows, OperabilityReport, OperabilityRequest, UtilisationTable, report, rows_from_wire,
};
use dpcap_shared::capability::site::scatter::{ScatterReport, ScatterSource, scatter_summary};
use dpcap_shared::capability::site::utilisation::SiteModel;

use super::formats::{ParquetFile, TabularQuery, all_results, other_kind, parquet_response};
use crate::service::extract::{Path, Query};
use crate::service::planner::{JobRequest, OperabilityJobRequest};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::routes::jobs::{JobWeather, load_job, read_hindcast};
use crate::service::routes::vessels::{Format, csv_response, find, json_or_csv};
use crate::service::state::Shared;
use crate::service::store::{CaseRow, HindcastRow, JobRow};
use dpcap_shared::work::parquet::utilisation_parquet;

/// The answer, or the per-step results as Parquet.
enum Answer {
    Report(Box<OperabilityReport>),
    Scatter(Box<ScatterReport>),
    Parquet(Vec<u8>),
}

/// An operability job's request, or 422 when the job is of another kind.
fn operability_request(job: &JobRow) -> Result<OperabilityJobRequest, Problem> {
    match JobRequest::from_stored(job.kind, &job.request)? {
        JobRequest::Operability(r) => Ok(r),
        _ => Err(other_kind(
            job,
            "not an operability question",
            "/polar, /level3 or /timeseries",
        )),
    }
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/operability", tag = "results",
    params(("id" = i64, Path, description = "job id"), TabularQuery),
    responses((status = 200, description = "the answer of `dpcap operability` (CSV: its table, one row per heading and one for the best heading; Parquet: one row per step, condition and heading with its time, month, utilisation and whether it is workable)",
            content((OperabilityReport = "application/json"), (String = "text/csv"), (ParquetFile = "application/vnd.apache.parquet"))),
        (status = 206, description = "the byte range asked of the Parquet file", content((ParquetFile = "application/vnd.apache.parquet"))),
        (status = 404, response = ProblemResponse),
        (status = 409, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn job_operability(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<TabularQuery>,
    headers: axum::http::HeaderMap,
) -> Result<Response, Problem> {
    let range = headers.get(axum::http::header::RANGE).cloned();
    let parquet = q.format == Some(Format::Parquet);
    let format = if parquet {
        Format::Json
    } else {
        json_or_csv(q.format)?
    };
    let job = load_job(&s.store, id).await?;
    let request = operability_request(&job)?;
    let rows = all_results(
        &s.store,
        &job,
        "question not answered yet",
        "chunks",
        "its answer needs them all",
    )
    .await?;
    let vessel = find(&s.store, &job.vessel, Some(job.revision))
        .await?
        .vessel;
    let weather = JobWeather::find(&s.store, &request).await?;
    let answer = tokio::task::spawn_blocking(move || -> Result<Answer, Problem> {
        let asked = request.options.request()?;
        let model = SiteModel::new(&vessel, request.options.site).map_err(Problem::internal)?;
        let cases = stored_cases(&model, &asked, &rows)?;
        match weather {
            JobWeather::Hindcast(hindcast) => {
                hindcast_answer(&model, &asked, hindcast, cases, parquet)
            }
            JobWeather::Site(site) => site_answer(&model, &asked, site, cases, parquet),
        }
    })
    .await
    .map_err(Problem::internal)??;
    Ok(match (answer, format) {
        (Answer::Parquet(bytes), _) => parquet_response(bytes, range.as_ref()),
        (Answer::Report(r), Format::Csv) => csv_response(r.to_csv()),
        (Answer::Report(r), _) => Json(*r).into_response(),
        (Answer::Scatter(r), Format::Csv) => csv_response(r.to_csv()),
        (Answer::Scatter(r), _) => Json(*r).into_response(),
    })
}

/// Per condition its group and utilisation, step- (or cell-) major: the items are
/// condition-major, each condition's chunks in order.
fn stored_cases(
    model: &SiteModel,
    asked: &OperabilityRequest,
    rows: &[CaseRow],
) -> Result<Vec<ConditionRows>, Problem> {
    let conditions = if asked.failures { model.cases.len() } else { 1 };
    let mut cases: Vec<ConditionRows> = (0..conditions)
        .map(|c| (model.cases[c].group.clone(), vec![]))
        .collect();
    let per_condition = (rows.len() / conditions.max(1)).max(1);
    for (k, row) in rows.iter().enumerate() {
        let chunk: Vec<Option<f64>> = serde_json::from_str(row.result.as_deref().unwrap_or("[]"))
            .map_err(Problem::internal)?;
        cases[k / per_condition].1.extend(rows_from_wire(&chunk));
    }
    Ok(cases)
}

fn hindcast_answer(
    model: &SiteModel,
    asked: &OperabilityRequest,
    hindcast: HindcastRow,
    cases: Vec<ConditionRows>,
    parquet: bool,
) -> Result<Answer, Problem> {
    let series = read_hindcast(&hindcast)?;
    let table = UtilisationTable {
        headings_deg: asked.headings_deg.clone(),
        cases,
    };
    if parquet {
        let bytes = utilisation_parquet(&series, &table, asked.options.utilisation_limit)
            .map_err(Problem::internal)?;
        return Ok(Answer::Parquet(bytes));
    }
    let source = Some(format!("hindcast {} ({})", hindcast.name, hindcast.id));
    let credit = dpcap_shared::capability::site::hindcast::credit(&hindcast.content);
    let reading: ReadOptions =
        serde_json::from_str(&hindcast.reading).map_err(Problem::internal)?;
    Ok(Answer::Report(Box::new(report(
        model,
        &series,
        &table,
        asked,
        source,
        credit,
        Some(reading.conventions),
    ))))
}

/// A built-in site's answer: `dpcap operability --site`'s.
fn site_answer(
    model: &SiteModel,
    asked: &OperabilityRequest,
    site: BuiltinSite,
    cases: Vec<ConditionRows>,
    parquet: bool,
) -> Result<Answer, Problem> {
    if parquet {
        return Err(Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "no per-step results",
            format!(
                "site {} is a scatter diagram: its answer is JSON or CSV; Parquet per step is of a hindcast",
                site.name
            ),
        ));
    }
    let utilisation: Vec<Vec<f64>> = cases.into_iter().map(|(_, u)| u).collect();
    let result = scatter_summary(
        model,
        &site.cells,
        &asked.headings_deg,
        &utilisation,
        asked.options.utilisation_limit,
    );
    let from = ScatterSource {
        site: Some(site.name.into()),
        source: Some(site.title.into()),
        credit: Some(site.source.into()),
    };
    Ok(Answer::Scatter(Box::new(ScatterReport::new(
        model, from, result,
    ))))
}
