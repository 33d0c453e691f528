//! Recorded time series: a sweep case's or a scenario job's, as JSON, CSV or Parquet, optionally
//! only some channels.

use std::collections::BTreeMap;

use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use dpcap_shared::simulation::runner::TimeSeries;
use serde::{Deserialize, Serialize};
use utoipa::{IntoParams, ToSchema};

use crate::service::extract::{Path, Query};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::routes::jobs::load_job;
use crate::service::routes::vessels::{Format, csv_response};
use crate::service::series::case_series;
use crate::service::state::Shared;
use dpcap_shared::work::parquet::series_parquet;

use super::formats::{ParquetFile, parquet_response};
use crate::service::status::JobKind;

/// Channel name -> samples at the recorder rate (`t_s` first).
#[derive(Serialize, ToSchema)]
#[schema(value_type = BTreeMap<String, Vec<f64>>)]
pub struct SeriesDoc(BTreeMap<String, Vec<f64>>);

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct SeriesQuery {
    format: Option<Format>,
    /// Comma-separated channel names (`t_s` is always kept).
    channels: Option<String>,
}

/// A series, optionally cut down to some channels, as JSON, CSV or Parquet.
fn series_response(
    mut series: TimeSeries,
    q: &SeriesQuery,
    range: Option<&HeaderValue>,
) -> Result<Response, Problem> {
    if let Some(list) = &q.channels {
        keep_channels(&mut series, list)?;
    }
    match q.format.unwrap_or_default() {
        Format::Csv => Ok(csv_response(series.to_csv())),
        Format::Parquet => {
            let bytes = series_parquet(&series).map_err(Problem::internal)?;
            Ok(parquet_response(bytes, range))
        }
        Format::Json => Ok(Json(series.to_json()).into_response()),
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
    responses((status = 200, description = "channel name -> samples at the recorder rate (CSV and Parquet: one column each, Parquet's REQUIRED DOUBLE named as the channel, `t_s` first)",
            content((SeriesDoc = "application/json"), (String = "text/csv"),
                (ParquetFile = "application/vnd.apache.parquet"))),
        (status = 206, description = "the byte range asked for (`Range: bytes=...`) of the Parquet file", content((ParquetFile = "application/vnd.apache.parquet"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn case_timeseries(
    State(s): State<Shared>,
    Path((id, case)): Path<(i64, i64)>,
    Query(q): Query<SeriesQuery>,
    headers: HeaderMap,
) -> Result<Response, Problem> {
    load_job(&s.store, id).await?;
    let row = s
        .store
        .series(id, case)
        .await?
        .ok_or_else(|| Problem::not_found(format!("job {id} has no finished case {case}")))?;
    let series = case_series(&s.recompute, id, case, row).await?;
    series_response(series, &q, headers.get(header::RANGE))
}

/// A scenario job's time series (its one case).
#[utoipa::path(get, path = "/api/v1/jobs/{id}/timeseries", tag = "results",
    params(("id" = i64, Path, description = "job id"), SeriesQuery),
    responses((status = 200, description = "a scenario job's time series (CSV and Parquet: one column per channel)",
            content((SeriesDoc = "application/json"), (String = "text/csv"),
                (ParquetFile = "application/vnd.apache.parquet"))),
        (status = 206, description = "the byte range asked for (`Range: bytes=...`) of the Parquet file", content((ParquetFile = "application/vnd.apache.parquet"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn job_timeseries(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<SeriesQuery>,
    headers: HeaderMap,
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
    let row = s.store.series(id, 0).await?.ok_or_else(|| {
        Problem::not_found(format!("job {id} has not finished (status {})", job.status))
    })?;
    let series = case_series(&s.recompute, id, 0, row).await?;
    series_response(series, &q, headers.get(header::RANGE))
}
