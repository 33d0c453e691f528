//! Hindcasts: weather time series uploaded once (CSV, up to 64 MiB), read and checked on upload
//! (a refused file stores nothing), kept by the content hash of the bytes and of how they are
//! read, and referenced by operability jobs.

use axum::extract::{DefaultBodyLimit, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use dpcap_shared::capability::site::hindcast::{
    ConventionChoice, HindcastError, HindcastSummary, ReadOptions,
};
use dpcap_shared::capability::site::hindcast_parquet::HindcastFile;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use utoipa::{IntoParams, ToSchema};

use crate::service::extract::{Path, Query, RawBody};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::Shared;
use crate::service::store::{HindcastRow, NewHindcast};

/// Largest hindcast accepted, bytes: decades of hourly data with every column metocean-api
/// writes.
pub const HINDCAST_LIMIT: usize = 64 << 20;

pub fn router() -> Router<Shared> {
    Router::new()
        .route(
            "/api/v1/hindcasts",
            get(list_hindcasts)
                .post(upload_hindcast)
                .layer(DefaultBodyLimit::max(HINDCAST_LIMIT)),
        )
        .route("/api/v1/hindcasts/{id}", get(get_hindcast))
}

/// How an uploaded file is read.
#[derive(Debug, Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct UploadQuery {
    /// A name for it (a file name); default "hindcast".
    name: Option<String>,
    /// Columns other than metocean-api's NORA3 names, `KEY=NAME` comma-separated; keys: time,
    /// wind_speed, wind_direction, hs, tp, wave_direction, current_speed, current_direction.
    columns: Option<String>,
    wind_convention: Option<ConventionChoice>,
    wave_convention: Option<ConventionChoice>,
    current_convention: Option<ConventionChoice>,
    /// A constant current for every step where the file has none: `SPEED,FROM` (m/s, deg).
    current: Option<String>,
    /// Keep steps with missing values or missing times as skipped (counted) instead of refusing
    /// the file.
    skip_gaps: Option<bool>,
}

/// A stored hindcast: its id (for `"hindcast"` in an operability job), how it is read and what
/// reading found.
#[derive(Debug, Serialize, ToSchema)]
pub struct HindcastDoc {
    /// SHA-256 (hex) of the bytes and the reading.
    pub id: String,
    pub name: String,
    pub created_at: String,
    pub bytes: usize,
    pub reading: ReadOptions,
    pub summary: HindcastSummary,
}

fn doc(row: &HindcastRow) -> Result<HindcastDoc, Problem> {
    Ok(HindcastDoc {
        id: row.id.clone(),
        name: row.name.clone(),
        created_at: row.created_at.clone(),
        bytes: row.bytes as usize,
        reading: serde_json::from_str(&row.reading).map_err(Problem::internal)?,
        summary: serde_json::from_str(&row.summary).map_err(Problem::internal)?,
    })
}

/// The reading the query asks for, against the file's own conventions.
fn reading(q: &UploadQuery, text: &[u8]) -> Result<ReadOptions, Problem> {
    let entries = q.columns.as_deref().map_or(vec![], |c| {
        c.split(',').filter(|e| !e.trim().is_empty()).collect()
    });
    ReadOptions::asked(
        text,
        entries,
        [q.wind_convention, q.wave_convention, q.current_convention].map(Option::unwrap_or_default),
        q.current.as_deref(),
        q.skip_gaps.unwrap_or(false),
    )
    .map_err(|e| Problem::field(&e.field, e.reason))
}

#[utoipa::path(post, path = "/api/v1/hindcasts", tag = "hindcasts", params(UploadQuery),
    request_body(content = String, content_type = "text/csv",
        description = "a CSV or Parquet hindcast (Parquet by its magic number; kept as the CSV of its rows): time (UTC), wind speed (10 m, 1 h mean) and direction, Hs, Tp, mean wave direction, optionally current speed and direction; metocean-api's NORA3 names unless `columns` says otherwise"),
    responses((status = 201, description = "read and stored", body = HindcastDoc,
            links(("hindcast" = (operation_id = "get_hindcast", parameters(("id" = "$response.body#/id")))))),
        (status = 200, description = "the same bytes read the same way were stored before", body = HindcastDoc),
        (status = 413, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn upload_hindcast(
    State(s): State<Shared>,
    Query(q): Query<UploadQuery>,
    RawBody(raw): RawBody,
) -> Result<Response, Problem> {
    let name = q
        .name
        .clone()
        .filter(|n| !n.trim().is_empty())
        .unwrap_or_else(|| "hindcast".into());
    // a Parquet body is kept as the CSV of its rows (one format to read back); its errors name
    // the Parquet row
    let (body, reading, series) = tokio::task::spawn_blocking(move || -> Result<_, Problem> {
        let body_error = |e: HindcastError| Problem::field("body", e.to_string());
        let file = HindcastFile::of(&raw).map_err(body_error)?;
        let reading = reading(&q, &file.text)?;
        let series = file.read(&reading).map_err(body_error)?;
        Ok((file.text.into_owned(), reading, series))
    })
    .await
    .map_err(Problem::internal)??;
    let summary = HindcastSummary::of(&series, &body, &reading);
    let reading_json = serde_json::to_string(&reading).map_err(Problem::internal)?;
    let mut h = Sha256::new();
    h.update(&body);
    h.update(b"\n");
    h.update(reading_json.as_bytes());
    let id = hex::encode(h.finalize());
    let new = s
        .store
        .store_hindcast(&NewHindcast {
            id: &id,
            name: &name,
            reading: &reading_json,
            content: &body,
            summary: &serde_json::to_string(&summary).map_err(Problem::internal)?,
        })
        .await?;
    let row = s
        .store
        .hindcast(&id)
        .await?
        .ok_or_else(|| Problem::internal("a stored hindcast vanished"))?;
    let status = if new {
        StatusCode::CREATED
    } else {
        StatusCode::OK
    };
    Ok((status, Json(doc(&row)?)).into_response())
}

#[utoipa::path(get, path = "/api/v1/hindcasts", tag = "hindcasts",
    responses((status = 200, description = "every stored hindcast, newest first", body = [HindcastDoc])))]
pub async fn list_hindcasts(State(s): State<Shared>) -> Result<Json<Vec<HindcastDoc>>, Problem> {
    let rows = s.store.hindcasts().await?;
    Ok(Json(rows.iter().map(doc).collect::<Result<Vec<_>, _>>()?))
}

#[utoipa::path(get, path = "/api/v1/hindcasts/{id}", tag = "hindcasts",
    params(("id" = String, Path, description = "the hindcast's id")),
    responses((status = 200, description = "how it is read and what reading it found", body = HindcastDoc),
        (status = 404, response = ProblemResponse)))]
pub async fn get_hindcast(
    State(s): State<Shared>,
    Path(id): Path<String>,
) -> Result<Json<HindcastDoc>, Problem> {
    let row = s
        .store
        .hindcast(&id)
        .await?
        .ok_or_else(|| Problem::not_found(format!("no hindcast {id}")))?;
    Ok(Json(doc(&row)?))
}
