//! Vessels: definitions with revisions (every PUT makes a new one; old ones are kept) and the
//! static DP capability polar of any revision, computed at once.

use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use dpcap_shared::vessel::VesselError;
use dpcap_shared::work::ranges::parse_list;
use dpcap_shared::{StaticOptions, Vessel, static_polar};
use serde::{Deserialize, Serialize};
use utoipa::{IntoParams, ToSchema};

use crate::service::extract::{Path, Query, RawBody, json_text};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::Shared;
use crate::service::store::{Store, VesselRevision};

pub fn router() -> Router<Shared> {
    Router::new()
        .route("/api/v1/vessels", get(list_vessels).post(create_vessel))
        .route("/api/v1/vessels/{name}", get(get_vessel).put(put_vessel))
        .route("/api/v1/vessels/{name}/revisions", get(vessel_revisions))
        .route(
            "/api/v1/vessels/{name}/static-polar",
            get(vessel_static_polar),
        )
        .route("/api/v1/vessels/{name}/parameters", get(vessel_parameters))
}

/// A number of a vessel's document, as a study's axis addresses it.
#[derive(Serialize, ToSchema)]
pub struct ParameterDoc {
    /// e.g. `thrusters.BT1.power_kw`: named items by name, others by index.
    pub path: String,
    pub value: f64,
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}/parameters", tag = "vessels",
    params(("name" = String, Path, description = "vessel name"), RevisionQuery),
    responses((status = 200, description = "every number of the vessel's document with its path, in the document's order: what a study's `axes` and `links` may vary (`dpcap study --list-parameters`)", body = [ParameterDoc]),
        (status = 404, response = ProblemResponse)))]
pub async fn vessel_parameters(
    State(s): State<Shared>,
    Path(name): Path<String>,
    Query(q): Query<RevisionQuery>,
) -> Result<Json<Vec<ParameterDoc>>, Problem> {
    let found = find(&s.store, &name, q.revision).await?;
    let listed = dpcap_shared::capability::study::parameters::parameters(&found.vessel);
    Ok(Json(
        listed
            .into_iter()
            .map(|(path, value)| ParameterDoc { path, value })
            .collect(),
    ))
}

/// A vessel's newest revision, in brief.
#[derive(Serialize, ToSchema)]
pub struct VesselSummary {
    pub name: String,
    pub revision: i64,
    pub created_at: String,
    pub description: String,
    /// How many thrusters it has.
    pub thrusters: usize,
    /// Whether it has the time-domain data (sweeps and scenarios); every vessel with the Level 1
    /// data has a Level 1 capability either way.
    pub simulatable: bool,
}

impl From<&VesselRevision> for VesselSummary {
    fn from(r: &VesselRevision) -> Self {
        VesselSummary {
            name: r.name.clone(),
            revision: r.revision,
            created_at: r.created_at.clone(),
            description: r.vessel.description.clone(),
            thrusters: r.vessel.thrusters.len(),
            simulatable: r.vessel.is_simulatable(),
        }
    }
}

/// A stored revision.
#[derive(Serialize, ToSchema)]
pub struct StoredRevision {
    pub name: String,
    pub revision: i64,
}

#[derive(Serialize, ToSchema)]
pub struct RevisionEntry {
    pub revision: i64,
    pub created_at: String,
}

/// Every revision of a vessel, oldest first.
#[derive(Serialize, ToSchema)]
pub struct RevisionList {
    pub name: String,
    pub revisions: Vec<RevisionEntry>,
}

/// Json (the default), CSV, or Parquet (where a result has a Parquet form; elsewhere a 422
/// naming `format`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    #[default]
    Json,
    Csv,
    Parquet,
}

/// The `format` of the endpoints that answer JSON (the default) or CSV, and no Parquet: the
/// schema their parameter documents (they parse `Format` and refuse `parquet` with a 422).
#[derive(Serialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum TableFormat {
    Json,
    Csv,
}

/// The format of an endpoint without a Parquet form: `parquet` is a 422 naming `format`.
pub fn json_or_csv(format: Option<Format>) -> Result<Format, Problem> {
    match format.unwrap_or_default() {
        Format::Parquet => Err(Problem::field(
            "format",
            "this endpoint answers json or csv; parquet is offered by /cases and the time series",
        )),
        other => Ok(other),
    }
}

/// A CSV response.
pub fn csv_response(text: String) -> Response {
    ([(header::CONTENT_TYPE, "text/csv")], text).into_response()
}

#[utoipa::path(get, path = "/api/v1/vessels", tag = "vessels",
    responses((status = 200, description = "the newest revision of every vessel", body = [VesselSummary])))]
async fn list_vessels(State(s): State<Shared>) -> Result<Json<Vec<VesselSummary>>, Problem> {
    let all = s.store.list().await?;
    Ok(Json(all.iter().map(VesselSummary::from).collect()))
}

/// A vessel from a request body: malformed JSON is a 400, a document that is not a valid vessel a
/// 422 naming the field.
fn parse_vessel(body: &[u8]) -> Result<Vessel, Problem> {
    match Vessel::from_json_str(json_text(body)?) {
        Ok(v) => Ok(v),
        Err(VesselError::Invalid(errors)) => Err(Problem::invalid(&errors)),
        Err(VesselError::Parse(message)) => Err(Problem::from_field_message(&message, "body")),
        Err(other) => Err(Problem::field("body", other.to_string())),
    }
}

#[utoipa::path(post, path = "/api/v1/vessels", tag = "vessels",
    request_body(content = Object, description = "a vessel definition (`dpcap vessel show tug-model --format json`)"),
    responses((status = 201, description = "stored as revision 1", body = StoredRevision),
        (status = 409, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn create_vessel(
    State(s): State<Shared>,
    RawBody(body): RawBody,
) -> Result<Response, Problem> {
    let vessel = parse_vessel(&body)?;
    if !s.store.create(&vessel).await? {
        return Err(Problem::new(
            StatusCode::CONFLICT,
            "conflict",
            format!(
                "vessel '{}' exists; PUT /api/v1/vessels/{} makes a new revision",
                vessel.name, vessel.name
            ),
        ));
    }
    let stored = StoredRevision {
        name: vessel.name,
        revision: 1,
    };
    Ok((StatusCode::CREATED, Json(stored)).into_response())
}

#[utoipa::path(put, path = "/api/v1/vessels/{name}", tag = "vessels",
    params(("name" = String, Path, description = "vessel name")),
    request_body(content = Object, description = "the vessel definition; its `name` is the path's"),
    responses((status = 201, description = "stored as the next revision; older ones are kept", body = StoredRevision),
        (status = 422, response = ProblemResponse)))]
async fn put_vessel(
    State(s): State<Shared>,
    Path(name): Path<String>,
    RawBody(body): RawBody,
) -> Result<Response, Problem> {
    let vessel = parse_vessel(&body)?;
    if vessel.name != name {
        return Err(Problem::field(
            "name",
            format!(
                "must equal the path's vessel name '{name}', got '{}'",
                vessel.name
            ),
        ));
    }
    let revision = s.store.new_revision(&vessel).await?;
    Ok((StatusCode::CREATED, Json(StoredRevision { name, revision })).into_response())
}

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct RevisionQuery {
    /// The revision (default: the newest).
    #[param(minimum = 1)]
    revision: Option<i64>,
}

/// A stored revision of a vessel (the newest without `revision`), or 404.
pub async fn find(
    store: &Store,
    name: &str,
    revision: Option<i64>,
) -> Result<VesselRevision, Problem> {
    let found = match revision {
        Some(r) => store.revision(name, r).await?,
        None => store.latest(name).await?,
    };
    found.ok_or_else(|| match revision {
        Some(r) => Problem::not_found(format!("vessel '{name}' has no revision {r}")),
        None => Problem::not_found(format!("no vessel '{name}'")),
    })
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}", tag = "vessels",
    params(("name" = String, Path, description = "vessel name"), RevisionQuery),
    responses((status = 200, description = "one revision with its definition", body = VesselRevision),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn get_vessel(
    State(s): State<Shared>,
    Path(name): Path<String>,
    Query(q): Query<RevisionQuery>,
) -> Result<Json<VesselRevision>, Problem> {
    Ok(Json(find(&s.store, &name, q.revision).await?))
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}/revisions", tag = "vessels",
    params(("name" = String, Path, description = "vessel name")),
    responses((status = 200, description = "the vessel's revisions, oldest first", body = RevisionList),
        (status = 404, response = ProblemResponse)))]
async fn vessel_revisions(
    State(s): State<Shared>,
    Path(name): Path<String>,
) -> Result<Json<RevisionList>, Problem> {
    let all = s.store.revisions(&name).await?;
    if all.is_empty() {
        return Err(Problem::not_found(format!("no vessel '{name}'")));
    }
    let revisions = all
        .iter()
        .map(|r| RevisionEntry {
            revision: r.revision,
            created_at: r.created_at.clone(),
        })
        .collect();
    Ok(Json(RevisionList { name, revisions }))
}

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct PolarQuery {
    /// The revision (default: the newest).
    #[param(minimum = 1)]
    revision: Option<i64>,
    /// Directions the environment comes from, deg: a list `0,90` or a range `0:350:10` (the
    /// default).
    directions: Option<String>,
    #[param(value_type = Option<TableFormat>)]
    format: Option<Format>,
    /// Add the DNV-ST-0111 Level 1 current and waves that go with each wind speed.
    current_and_waves: Option<bool>,
    /// Factor on the environmental load, >= 1 (default 1; DNV Level 1: 1.25).
    #[param(minimum = 1.0)]
    dynamic_allowance: Option<f64>,
}

/// The static polar of a revision.
#[derive(Serialize, ToSchema)]
pub struct StaticPolarDoc {
    pub vessel: String,
    pub revision: i64,
    pub directions_deg: Vec<f64>,
    /// Limit mean wind speed per direction, kn (null where even calm is too much).
    pub limit_wind_kn: Vec<Option<f64>>,
    pub limit_wind_mps: Vec<Option<f64>>,
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}/static-polar", tag = "vessels",
    params(("name" = String, Path, description = "vessel name"), PolarQuery),
    responses((status = 200, description = "limit wind speed per direction, computed at once",
            content((StaticPolarDoc = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
async fn vessel_static_polar(
    State(s): State<Shared>,
    Path(name): Path<String>,
    Query(q): Query<PolarQuery>,
) -> Result<Response, Problem> {
    let format = json_or_csv(q.format)?;
    let found = find(&s.store, &name, q.revision).await?;
    let directions_deg = parse_list(q.directions.as_deref().unwrap_or("0:350:10"))
        .map_err(|e| Problem::field("directions", e))?;
    let options = StaticOptions {
        directions_deg,
        current_and_waves: q.current_and_waves.unwrap_or(false),
        dynamic_allowance: q.dynamic_allowance.unwrap_or(1.0),
    };
    // the cone programs take milliseconds: off the async workers all the same
    let vessel = found.vessel;
    let polar = tokio::task::spawn_blocking(move || static_polar(&vessel, &options))
        .await
        .map_err(Problem::internal)?
        .map_err(|e| Problem::from_field_message(&e.to_string(), "vessel"))?;
    if format == Format::Csv {
        return Ok(csv_response(polar.to_csv()));
    }
    Ok(Json(StaticPolarDoc {
        vessel: polar.vessel,
        revision: found.revision,
        directions_deg: polar.directions_deg,
        limit_wind_kn: polar.limit_wind_kn,
        limit_wind_mps: polar.limit_wind_mps,
    })
    .into_response())
}
