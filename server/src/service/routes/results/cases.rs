//! A job's finished cases: a sweep's results or a scenario's summary, each with how it was
//! computed.

use axum::Json;
use axum::extract::State;
use dpcap_shared::dynamic_capability::CaseResult;
use serde::Serialize;
use utoipa::ToSchema;

use super::level3::{Study, condition_name};
use super::polar::{sweep_plan, sweep_results};
use crate::service::app::AppState;
use crate::service::app::Shared;
use crate::service::extract::Path;
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::routes::jobs::load_job;
use crate::service::status::JobKind;
use crate::service::store::CaseRow;
use crate::service::store::JobRow;
use dpcap_shared::level3::DirectionLimit;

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

/// A Level 3 job's case: one direction's search in one condition, every run it made.
#[derive(Serialize, ToSchema)]
pub struct Level3SearchCase {
    /// "intact" or the redundancy group lost.
    pub condition: String,
    #[serde(flatten)]
    pub limit: DirectionLimit,
    #[serde(flatten)]
    pub record: CaseRecord,
    /// Whether `/cases/{case}/timeseries` has the footprint of the worst realisation at the
    /// limit (not where nothing holds).
    pub has_timeseries: bool,
}

/// A finished case of a sweep, a scenario or a Level 3 study.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum CaseDoc {
    Sweep(SweepCase),
    Scenario(ScenarioCase),
    Level3(Level3SearchCase),
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/cases", tag = "results",
    params(("id" = i64, Path, description = "job id")),
    responses((status = 200, description = "finished cases in case order: a sweep's results (speed_kn, direction_deg, seed, passed, max_position_error_m, ...), a scenario's summary, or a Level 3 study's searches (condition, direction_deg, dp_number, limit_wind_mps, cases: every run), each with how it was computed", body = [CaseDoc]),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn job_cases(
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
    if job.kind == JobKind::Level3 {
        return level3_cases(&s, &job).await.map(Json);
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

async fn level3_cases(s: &AppState, job: &JobRow) -> Result<Vec<CaseDoc>, Problem> {
    let study = Study::load(s, job).await?;
    Ok(study
        .searches
        .into_iter()
        .map(|(row, limit)| {
            CaseDoc::Level3(Level3SearchCase {
                condition: condition_name(&limit),
                has_timeseries: limit.worst().is_some(),
                record: CaseRecord::from(&row),
                limit,
            })
        })
        .collect())
}
