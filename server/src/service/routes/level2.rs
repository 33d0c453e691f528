//! A vessel's DNV-ST-0111 Level 2 capability (`dpcap level2`): Level 1's method with the vessel's
//! own load coefficients and a dynamic factor per load (its `level2` data), the notation
//! DP capability-L2(A, B, C, D), Level 1 beside it and both methods' loads at Level 1's B and D;
//! as JSON, CSV or the HTML report. Computed on request, off the async threads, at most one per
//! core with Level 1's.

use axum::Router;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use dpcap_shared::capability::level1::capability::{Level1Error, Level1Options};
use dpcap_shared::capability::level2::{Level2Report, level2_with, report};
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::parallel::AllCores;
use serde::Deserialize;
use utoipa::IntoParams;

use super::level1::Level1Format;
use super::vessels::find;
use crate::service::extract::{Path, Query};
use crate::service::level1::{directions_param, level1_problem, permits};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::Shared;

pub fn router() -> Router<Shared> {
    Router::new().route("/api/v1/vessels/{name}/level2", get(vessel_level2))
}

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct Level2Query {
    /// The revision (default: the newest).
    #[param(minimum = 1)]
    revision: Option<i64>,
    /// The edition of DNV-ST-0111 where the two differ: `2021` (the default) or `2016`.
    edition: Option<Edition>,
    /// Directions the environment comes from, deg, clockwise from the bow: a list `0,90` or a
    /// range `0:350:10` (the default); at most 360 directions.
    directions: Option<String>,
    format: Option<Level1Format>,
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}/level2", tag = "vessels",
    params(("name" = String, Path, description = "vessel name"), Level2Query),
    responses((status = 200, description = "DNV-ST-0111 Level 2 capability with the vessel's own load coefficients (its `level2` data): per direction the DP number and limiting wind speed (m/s), intact, per redundancy group lost and the worst case; the notation DP capability-L2(A, B, C, D); Level 1 beside it and both methods' loads per direction at Level 1's B and D numbers. CSV: a row per direction with Level 1's intact number and wind beside; HTML: the report",
            content((Level2Report = "application/json"), (String = "text/csv"), (String = "text/html"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn vessel_level2(
    axum::extract::State(s): axum::extract::State<Shared>,
    Path(name): Path<String>,
    Query(q): Query<Level2Query>,
) -> Result<Response, Problem> {
    let found = find(&s.store, &name, q.revision).await?;
    let directions_deg = directions_param(q.directions.as_deref())?;
    let options = Level1Options {
        edition: q.edition.unwrap_or_default(),
        directions_deg,
        ..Level1Options::default()
    };
    let vessel = found.vessel;
    let permit = permits().acquire_owned().await.map_err(Problem::internal)?;
    let report = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        level2_with(&vessel, &options, &AllCores).map_err(|e| level2_problem(&vessel.name, e))
    })
    .await
    .map_err(Problem::internal)??;
    Ok(match q.format.unwrap_or_default() {
        Level1Format::Json => axum::Json(report).into_response(),
        Level1Format::Csv => {
            ([(header::CONTENT_TYPE, "text/csv")], report.to_csv()).into_response()
        }
        Level1Format::Html => (
            [(header::CONTENT_TYPE, "text/html; charset=utf-8")],
            report::html(&report),
        )
            .into_response(),
    })
}

/// Level 1's problems, and a vessel without Level 2 data: 422 naming `level2`.
fn level2_problem(vessel: &str, e: Level1Error) -> Problem {
    match e {
        Level1Error::Missing(errors) if errors.0.iter().any(|f| f.field == "level2") => Problem {
            title: "no Level 2 data",
            detail: format!(
                "vessel '{vessel}' has no Level 2 load coefficients: add a [level2] section \
                 (dpcap level2 --tabulate-level1 writes Level 1's formulas as one to start from)"
            ),
            ..Problem::invalid(&errors)
        },
        other => level1_problem(vessel, other),
    }
}
