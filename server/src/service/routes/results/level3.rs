//! A Level 3 job's report: each work item's search (one direction, one condition) as it comes
//! in, and once all are in the report of `dpcap level3`, beside the vessel's Level 1.

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use dpcap_shared::Vessel;
use dpcap_shared::capability::level3::{DirectionLimit, Level3Report, conditions, report};
use dpcap_shared::simulation::runner::{DeviationStatistics, FailureOutcome};
use serde::Serialize;
use utoipa::ToSchema;

use super::formats::{FormatQuery, other_kind};
use super::polar::{PolarLevel1, polar_level1};
use crate::service::extract::{Path, Query};
use crate::service::planner::{JobRequest, Level3Request};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::routes::jobs::load_job;
use crate::service::routes::vessels::{Format, csv_response, find, json_or_csv};
use crate::service::state::{AppState, Shared};
use crate::service::store::{CaseRow, JobRow};

/// A Level 3 job's progress and, once complete, its report.
#[derive(Serialize, ToSchema)]
pub struct JobLevel3 {
    pub job: i64,
    pub vessel: String,
    pub revision: i64,
    /// Every direction of every condition is searched.
    pub complete: bool,
    /// Searches (direction x condition) finished, of `total`.
    pub done: i64,
    pub total: i64,
    /// The report, as `dpcap level3 --format json` (null until complete).
    pub report: Option<Level3Report>,
    /// Each finished search, in case order.
    pub searches: Vec<Level3Search>,
    /// DNV-ST-0111 Level 1 of the same vessel revision on the same directions (edition 2021).
    pub level1: Option<PolarLevel1>,
}

/// One direction's search in one condition: its limit and the worst realisation there.
#[derive(Serialize, ToSchema)]
pub struct Level3Search {
    /// The case number: its footprint (the worst realisation at the limit) is
    /// `/api/v1/jobs/{id}/cases/{case}/timeseries`.
    pub case: i64,
    /// "intact" or the redundancy group lost.
    pub condition: String,
    pub direction_deg: f64,
    pub dp_number: u8,
    pub limit_wind_mps: f64,
    pub statistics: Option<DeviationStatistics>,
    /// The worst realisation's failure transient at the limit (failure conditions).
    pub transient: Option<FailureOutcome>,
    /// Runs the search simulated.
    pub runs: usize,
    pub has_timeseries: bool,
}

/// A Level 3 job's request, or 422 when the job is of another kind.
pub(super) fn level3_request(job: &JobRow) -> Result<Level3Request, Problem> {
    match JobRequest::from_stored(job.kind, &job.request)? {
        JobRequest::Level3(r) => Ok(r),
        _ => Err(other_kind(
            job,
            "not a Level 3 study",
            "/polar or /timeseries",
        )),
    }
}

/// A Level 3 job's finished searches with what they are read against: the vessel revision it
/// ran on and the study's conditions.
pub(super) struct Study {
    pub request: Level3Request,
    pub vessel: Vessel,
    /// Intact, then each group lost (`level3::conditions`).
    pub conditions: Vec<Option<String>>,
    /// Each finished item's stored row and search, in case order.
    pub searches: Vec<(CaseRow, DirectionLimit)>,
}

impl Study {
    pub async fn load(s: &AppState, job: &JobRow) -> Result<Study, Problem> {
        let request = level3_request(job)?;
        let vessel = find(&s.store, &job.vessel, Some(job.revision))
            .await?
            .vessel;
        let conditions = conditions(&vessel, request.options.failures);
        let searches = s
            .store
            .results(job.id)
            .await?
            .into_iter()
            .map(|row| parse_search(&row).map(|limit| (row, limit)))
            .collect::<Result<_, Problem>>()?;
        Ok(Study {
            request,
            vessel,
            conditions,
            searches,
        })
    }

    /// The report of the finished study: each search under its condition.
    fn report(&self) -> Level3Report {
        let mut limits: Vec<Vec<DirectionLimit>> = self.conditions.iter().map(|_| vec![]).collect();
        for (_, limit) in &self.searches {
            let c = self
                .conditions
                .iter()
                .position(|g| g.as_deref() == limit.group());
            if let Some(c) = c {
                limits[c].push(limit.clone());
            }
        }
        report(
            &self.vessel,
            &self.request.options,
            &self.conditions,
            &limits,
        )
    }
}

/// A stored Level 3 row: one direction's search in one condition.
pub(super) fn parse_search(row: &CaseRow) -> Result<DirectionLimit, Problem> {
    serde_json::from_str(row.result.as_deref().unwrap_or("null")).map_err(Problem::internal)
}

/// A search's condition as the API names it: "intact" or the group lost.
pub(super) fn condition_name(limit: &DirectionLimit) -> String {
    limit.group().unwrap_or("intact").to_string()
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/level3", tag = "results",
    params(("id" = i64, Path, description = "job id"), FormatQuery),
    responses((status = 200, description = "progress, each finished search and, once complete, the report of `dpcap level3` (CSV: its table, one row per direction; 409 until complete), beside Level 1",
            content((JobLevel3 = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 409, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn job_level3(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<FormatQuery>,
) -> Result<Response, Problem> {
    let format = json_or_csv(q.format)?;
    let job = load_job(&s.store, id).await?;
    let study = Study::load(&s, &job).await?;
    let done = study.searches.len() as i64;
    let complete = done == job.total;
    let report = complete.then(|| study.report());
    if format == Format::Csv {
        return match report {
            Some(r) => Ok(csv_response(r.to_csv())),
            None => Err(Problem::new(
                StatusCode::CONFLICT,
                "study not finished",
                format!(
                    "job {id} has {done} of {} searches done; its CSV is the finished report",
                    job.total
                ),
            )),
        };
    }
    let searches = study
        .searches
        .iter()
        .map(|(row, l)| Level3Search {
            case: row.idx,
            condition: condition_name(l),
            direction_deg: l.direction_deg,
            dp_number: l.dp_number,
            limit_wind_mps: l.limit_wind_mps,
            statistics: l.statistics,
            transient: l.transient.clone(),
            runs: l.cases.len(),
            has_timeseries: l.worst().is_some(),
        })
        .collect();
    let level1 = polar_level1(&s, &job, &study.request.options.directions_deg).await?;
    Ok(Json(JobLevel3 {
        job: id,
        vessel: job.vessel,
        revision: job.revision,
        complete,
        done,
        total: job.total,
        report,
        searches,
        level1,
    })
    .into_response())
}
