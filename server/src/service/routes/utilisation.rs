//! A vessel's thrust utilisation at one weather state (`dpcap utilisation`): per heading the
//! whole, each thruster and each power pool, intact and after each redundancy group's loss, the
//! best heading and the safe sectors. Computed at once (milliseconds: one static question per
//! heading and condition), nothing stored.

use axum::Json;
use axum::Router;
use axum::routing::get;
use dpcap_shared::capability::site::operability::{OperabilityOptions, OperabilityRequest};
use dpcap_shared::capability::site::utilisation::{Envelope, SiteError, SiteModel, SiteOptions};
use dpcap_shared::capability::site::weather::{Axes, ExternalForce, WeatherInput};
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::ranges::parse_list;
use serde::{Deserialize, Serialize};
use utoipa::{IntoParams, ToSchema};

use super::vessels::find;
use crate::service::extract::{Path, Query};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::Shared;

pub fn router() -> Router<Shared> {
    Router::new().route(
        "/api/v1/vessels/{name}/utilisation",
        get(vessel_utilisation),
    )
}

/// One weather state (full scale; directions FROM, deg clockwise from north) and the question.
#[derive(Debug, Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct UtilisationQuery {
    /// The revision (default: the newest).
    #[param(minimum = 1)]
    revision: Option<i64>,
    /// Mean wind speed at 10 m, m/s (default 0).
    #[param(minimum = 0.0, maximum = 100.0)]
    wind_mps: Option<f64>,
    #[param(minimum = -360.0, maximum = 720.0)]
    wind_from_deg: Option<f64>,
    /// Significant wave height, m (default 0).
    #[param(minimum = 0.0, maximum = 40.0)]
    hs_m: Option<f64>,
    /// Peak period, s (needed where hs_m > 0).
    #[param(minimum = 0.0, maximum = 40.0)]
    tp_s: Option<f64>,
    /// Default: the wind's direction.
    #[param(minimum = -360.0, maximum = 720.0)]
    waves_from_deg: Option<f64>,
    #[param(minimum = 0.0, maximum = 10.0)]
    current_mps: Option<f64>,
    /// Default: the wind's direction.
    #[param(minimum = -360.0, maximum = 720.0)]
    current_from_deg: Option<f64>,
    /// An external force (N, N, N m), in `axes`.
    #[param(minimum = -1e9, maximum = 1e9)]
    fx_n: Option<f64>,
    #[param(minimum = -1e9, maximum = 1e9)]
    fy_n: Option<f64>,
    #[param(minimum = -1e12, maximum = 1e12)]
    mz_nm: Option<f64>,
    axes: Option<Axes>,
    /// The vessel's headings, deg clockwise from north: a list `0,90` or a range `0:350:10` (the
    /// default); at most 720.
    headings: Option<String>,
    /// Every redundancy group's loss too.
    failures: Option<bool>,
    /// Safe where the utilisation is at most this (default 1).
    #[param(exclusive_minimum = 0.0, maximum = 10.0)]
    utilisation_limit: Option<f64>,
    /// The factor on the environmental loads (default 1.25).
    #[param(exclusive_minimum = 0.0, maximum = 10.0)]
    dynamic_factor: Option<f64>,
    edition: Option<Edition>,
}

/// The utilisation envelope of one weather state.
#[derive(Debug, Serialize, ToSchema)]
pub struct UtilisationDoc {
    pub vessel: String,
    pub revision: i64,
    pub conventions: String,
    /// The weather asked about, its waves' and current's directions filled in.
    pub weather: WeatherInput,
    /// The vessel's thrusters, in the order of each heading's `thrusters`.
    pub thrusters: Vec<String>,
    pub headings_deg: Vec<f64>,
    pub utilisation_limit: f64,
    pub intact: Envelope,
    /// One per redundancy group lost (with `failures`).
    pub failures: Vec<Envelope>,
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}/utilisation", tag = "vessels",
    params(("name" = String, Path, description = "vessel name"), UtilisationQuery),
    responses((status = 200, description = "per heading the utilisation of Level 1's design load (1 / the largest scale balanced), of each thruster and power pool, intact and per group lost; the best heading and the safe sectors (IMCA M 140's envelope)", body = UtilisationDoc),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn vessel_utilisation(
    axum::extract::State(s): axum::extract::State<Shared>,
    Path(name): Path<String>,
    Query(q): Query<UtilisationQuery>,
) -> Result<Json<UtilisationDoc>, Problem> {
    let found = find(&s.store, &name, q.revision).await?;
    let headings_deg = parse_list(q.headings.as_deref().unwrap_or("0:350:10"))
        .map_err(|e| Problem::field("headings", e))?;
    let input = WeatherInput {
        wind_mps: q.wind_mps.unwrap_or(0.0),
        wind_from_deg: q.wind_from_deg.unwrap_or(0.0),
        hs_m: q.hs_m.unwrap_or(0.0),
        tp_s: q.tp_s.unwrap_or(0.0),
        waves_from_deg: q.waves_from_deg,
        current_mps: q.current_mps.unwrap_or(0.0),
        current_from_deg: q.current_from_deg,
    };
    let weather = input.state().map_err(|e| Problem::invalid(&e))?;
    let limit = q.utilisation_limit.unwrap_or(1.0);
    // the headings and the limit as an operability question checks them
    OperabilityRequest {
        headings_deg: headings_deg.clone(),
        failures: false,
        options: OperabilityOptions {
            utilisation_limit: limit,
            window_hours: None,
            sector_deg: None,
        },
    }
    .check()
    .map_err(|mut e| {
        for f in &mut e.0 {
            if f.field == "headings_deg" {
                f.field = "headings".into();
            }
        }
        Problem::invalid(&e)
    })?;
    let options = site_options(
        q.edition,
        q.dynamic_factor,
        [q.fx_n, q.fy_n, q.mz_nm],
        q.axes,
    );
    let failures = q.failures.unwrap_or(false);
    let vessel = found.vessel.clone();
    let headings = headings_deg.clone();
    let envelopes = tokio::task::spawn_blocking(move || -> Result<Vec<Envelope>, Problem> {
        let model = SiteModel::new(&vessel, options).map_err(|e| match e {
            SiteError::Missing(m) | SiteError::Invalid(m) => Problem::invalid(&m),
            other => Problem::internal(other),
        })?;
        let count = if failures { model.cases.len() } else { 1 };
        (0..count)
            .map(|k| {
                model
                    .envelope(k, &weather, &headings, limit)
                    .map_err(Problem::internal)
            })
            .collect()
    })
    .await
    .map_err(Problem::internal)??;
    let mut envelopes = envelopes.into_iter();
    let intact = envelopes
        .next()
        .ok_or_else(|| Problem::internal("no intact condition"))?;
    Ok(Json(UtilisationDoc {
        vessel: found.name.clone(),
        revision: found.revision,
        conventions: dpcap_shared::capability::site::operability::CONVENTIONS.to_string(),
        weather: input.resolved(),
        thrusters: found
            .vessel
            .thrusters
            .iter()
            .map(|t| t.name.clone())
            .collect(),
        headings_deg,
        utilisation_limit: limit,
        intact,
        failures: envelopes.collect(),
    }))
}

/// The criterion's options from a query's fields (each absent: its default; no external force).
pub(crate) fn site_options(
    edition: Option<dpcap_shared::thrust::Edition>,
    dynamic_factor: Option<f64>,
    [fx_n, fy_n, mz_nm]: [Option<f64>; 3],
    axes: Option<dpcap_shared::capability::site::weather::Axes>,
) -> SiteOptions {
    SiteOptions {
        edition: edition.unwrap_or_default(),
        dynamic_factor: dynamic_factor.unwrap_or(SiteOptions::default().dynamic_factor),
        external: ExternalForce {
            fx_n: fx_n.unwrap_or(0.0),
            fy_n: fy_n.unwrap_or(0.0),
            mz_nm: mz_nm.unwrap_or(0.0),
            axes: axes.unwrap_or_default(),
        },
    }
}
