//! Two sweeps compared: both polars and b minus a per direction.

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use dpcap_shared::capability::static_capability::polar_csv;
use serde::Serialize;
use utoipa::ToSchema;

use super::formats::FormatQuery;
use super::polar::{Polar, sweep_polar};
use crate::service::extract::{Path, Query};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::routes::jobs::load_job;
use crate::service::routes::vessels::{Format, csv_response, json_or_csv};
use crate::service::state::Shared;
use crate::service::store::JobRow;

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

fn difference(a: &[Option<f64>], b: &[Option<f64>]) -> Vec<Option<f64>> {
    a.iter().zip(b).map(|(a, b)| Some((*b)? - (*a)?)).collect()
}

fn side(job: &JobRow, p: &Polar) -> CompareSide {
    CompareSide {
        job: job.id,
        vessel: job.vessel.clone(),
        revision: job.revision,
        complete: p.complete,
        static_limit_kn: p.polar.static_limit_kn.clone(),
        dynamic_limit_kn: p.polar.dynamic_limit_kn.clone(),
    }
}

/// The polar difference of two sweeps over the same directions: b minus a, per direction.
#[utoipa::path(get, path = "/api/v1/jobs/{a}/compare/{b}", tag = "reruns",
    params(("a" = i64, Path, description = "job id"), ("b" = i64, Path, description = "job id"), FormatQuery),
    responses((status = 200, description = "both polars and b minus a per direction",
            content((Comparison = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn compare_jobs(
    State(s): State<Shared>,
    Path((a, b)): Path<(i64, i64)>,
    Query(q): Query<FormatQuery>,
) -> Result<Response, Problem> {
    let format = json_or_csv(q.format)?;
    let (job_a, job_b) = (load_job(&s.store, a).await?, load_job(&s.store, b).await?);
    let (pa, pb) = (
        sweep_polar(&s, &job_a).await?,
        sweep_polar(&s, &job_b).await?,
    );
    if pa.polar.directions_deg != pb.polar.directions_deg {
        return Err(Problem::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "not comparable",
            format!(
                "jobs {a} and {b} have different directions: {:?} and {:?}",
                pa.polar.directions_deg, pb.polar.directions_deg
            ),
        ));
    }
    let static_diff = difference(&pa.polar.static_limit_kn, &pb.polar.static_limit_kn);
    let dynamic_diff = difference(&pa.polar.dynamic_limit_kn, &pb.polar.dynamic_limit_kn);
    if format == Format::Csv {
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
            &pa.polar.directions_deg,
            &[
                &pa.polar.static_limit_kn,
                &pa.polar.dynamic_limit_kn,
                &pb.polar.static_limit_kn,
                &pb.polar.dynamic_limit_kn,
                &static_diff,
                &dynamic_diff,
            ],
        )));
    }
    Ok(Json(Comparison {
        directions_deg: pa.polar.directions_deg.clone(),
        a: side(&job_a, &pa),
        b: side(&job_b, &pb),
        static_difference_kn: static_diff,
        dynamic_difference_kn: dynamic_diff,
    })
    .into_response())
}
