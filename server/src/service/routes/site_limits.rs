//! The limiting wind per direction at a site (`dpcap site`: DNV-ST-0111's Level 2-Site with Level
//! 1's loads): the site's relation of wind to Hs, Tp and current (Table 2-1 by default, or the
//! rows a POST carries), the waves and the current off the wind by offsets, intact, per
//! redundancy group lost and the worst case. Computed at once (tens of milliseconds for psv-80's
//! 36 directions and three conditions), nothing stored. JSON, or CSV by `format=csv` or
//! `Accept: text/csv`.

use axum::http::{HeaderMap, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use dpcap_shared::base::validation::{Checker, ValidationErrors};
use dpcap_shared::capability::site::report::cases_csv;
use dpcap_shared::capability::site::site_limits::SITE_LIMITS_CONVENTIONS;
use dpcap_shared::capability::site::site_limits::{Offsets, SiteLimits, SiteRelation, site_limits};
use dpcap_shared::capability::site::utilisation::{SiteError, SiteModel, SiteOptions};
use dpcap_shared::capability::site::weather::Axes;
use dpcap_shared::environment::level1_loads::SeaState;
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::ranges::parse_list;
use serde::{Deserialize, Serialize};
use utoipa::{IntoParams, ToSchema};

use super::vessels::{Format, TableFormat, csv_response, find, json_or_csv};
use crate::service::extract::{JsonBody, Path, Query};
use crate::service::level1::permits;
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::Shared;

const PATH: &str = "/api/v1/vessels/{name}/site-limits";

pub fn router() -> Router<Shared> {
    Router::new().route(PATH, get(get_site_limits).post(post_site_limits))
}

/// Most directions one request may ask for: the command line's bound (a direction is a
/// bisection of about 14 static questions per condition, microseconds each).
pub const MAX_DIRECTIONS: usize = 3600;

/// Most rows of a site's relation (a table like Table 2-1 has 12).
pub const MAX_ROWS: usize = 1000;

/// The offsets' bound, deg: a turn either way says every direction.
const MAX_OFFSET_DEG: f64 = 360.0;

/// The relation's name in the answer when none is given (the command line's words).
const TABLE_2_1: &str = "Table 2-1 (full scale)";

/// The question (directions relative to the bow, where the wind comes FROM).
#[derive(Debug, Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct SiteLimitsQuery {
    /// The revision (default: the newest).
    #[param(minimum = 1)]
    revision: Option<i64>,
    /// Directions the wind comes from, deg clockwise from the bow: a list `0,90` or a range
    /// `0:350:10` (the default; TO not below FROM, the step above 0); at most 3600.
    directions: Option<String>,
    /// Where the waves come from relative to the wind, deg clockwise (default 0).
    #[param(minimum = -360.0, maximum = 360.0)]
    waves_offset_deg: Option<f64>,
    /// Where the current comes from relative to the wind, deg clockwise (default 0).
    #[param(minimum = -360.0, maximum = 360.0)]
    current_offset_deg: Option<f64>,
    /// Every redundancy group's loss and the worst case too.
    failures: Option<bool>,
    /// The factor on the environmental loads (default 1.25).
    #[param(exclusive_minimum = 0.0, maximum = 10.0)]
    dynamic_factor: Option<f64>,
    edition: Option<Edition>,
    /// An external force (N, N, N m), in `axes`.
    #[param(minimum = -1e9, maximum = 1e9)]
    fx_n: Option<f64>,
    #[param(minimum = -1e9, maximum = 1e9)]
    fy_n: Option<f64>,
    #[param(minimum = -1e12, maximum = 1e12)]
    mz_nm: Option<f64>,
    axes: Option<Axes>,
    /// `json` (the default) or `csv`; without it, `Accept: text/csv` asks for the CSV.
    #[param(value_type = Option<TableFormat>)]
    format: Option<Format>,
}

/// One row of a site's relation (full scale), as `dpcap site --relation FILE` reads them.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct RelationRow {
    /// Mean wind speed at 10 m, m/s; rising from row to row.
    #[schema(minimum = 0.0, maximum = 100.0)]
    pub wind_mps: f64,
    /// Significant wave height, m.
    #[schema(minimum = 0.0, maximum = 40.0)]
    pub hs_m: f64,
    /// Peak period, s; above 0 where `hs_m` is.
    #[schema(minimum = 0.0, maximum = 40.0)]
    pub tp_s: f64,
    /// Current speed, m/s.
    #[schema(minimum = 0.0, maximum = 10.0)]
    pub current_mps: f64,
}

/// The body of a POST: the site's own relation (Table 2-1 without it).
#[derive(Debug, Default, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SiteLimitsBody {
    /// At least two rows, at most 1000, the wind rising from row to row.
    #[schema(min_items = 2, max_items = 1000)]
    pub relation: Option<Vec<RelationRow>>,
}

/// The limiting winds: the fields of `dpcap site --format json` and the revision.
#[derive(Debug, Serialize, ToSchema)]
pub struct SiteLimitsDoc {
    pub vessel: String,
    pub revision: i64,
    /// `Table 2-1 (full scale)`, or the request's rows.
    pub relation: String,
    pub dynamic_factor: f64,
    pub conventions: String,
    #[serde(flatten)]
    pub limits: SiteLimits,
}

#[utoipa::path(get, path = "/api/v1/vessels/{name}/site-limits", tag = "vessels",
    params(("name" = String, Path, description = "vessel name"), SiteLimitsQuery),
    responses((status = 200, description = "per direction the limiting wind (m/s, full scale) at Table 2-1's relation of wind to sea and current, the waves and the current off the wind by the offsets; intact, per redundancy group lost and the worst case (Level 2-Site with Level 1's loads). CSV: a row per direction, a column per case",
            content((SiteLimitsDoc = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn get_site_limits(
    axum::extract::State(s): axum::extract::State<Shared>,
    Path(name): Path<String>,
    Query(q): Query<SiteLimitsQuery>,
    headers: HeaderMap,
) -> Result<Response, Problem> {
    answer(&s, &name, q, None, &headers).await
}

#[utoipa::path(post, path = "/api/v1/vessels/{name}/site-limits", tag = "vessels",
    params(("name" = String, Path, description = "vessel name"), SiteLimitsQuery),
    request_body(content = SiteLimitsBody, description = "the site's relation (`dpcap site --relation FILE`'s rows); an empty body or `{}` is Table 2-1"),
    responses((status = 200, description = "as the GET, at the body's relation; nothing is stored",
            content((SiteLimitsDoc = "application/json"), (String = "text/csv"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn post_site_limits(
    axum::extract::State(s): axum::extract::State<Shared>,
    Path(name): Path<String>,
    Query(q): Query<SiteLimitsQuery>,
    headers: HeaderMap,
    JsonBody(body): JsonBody<SiteLimitsBody>,
) -> Result<Response, Problem> {
    answer(&s, &name, q, body.relation, &headers).await
}

/// The question checked, computed off the async threads, answered in the format asked for.
async fn answer(
    s: &Shared,
    name: &str,
    q: SiteLimitsQuery,
    rows: Option<Vec<RelationRow>>,
    headers: &HeaderMap,
) -> Result<Response, Problem> {
    let csv = wants_csv(q.format, headers)?;
    let found = find(&s.store, name, q.revision).await?;
    let directions = directions(q.directions.as_deref())?;
    let offsets = offsets(&q)?;
    let (relation, relation_name) = match &rows {
        Some(rows) => (
            relation(rows)?,
            format!("the request's {} rows", rows.len()),
        ),
        None => (SiteRelation::table_2_1(), TABLE_2_1.to_string()),
    };
    let options = site_options(&q);
    let failures = q.failures.unwrap_or(false);
    let vessel = found.vessel.clone();
    // up to 3600 directions take seconds: Level 1's permits bound the computations at once
    let permit = permits().acquire_owned().await.map_err(Problem::internal)?;
    let limits = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        let model = SiteModel::new(&vessel, options).map_err(site_problem)?;
        site_limits(&model, &relation, offsets, &directions, failures).map_err(site_problem)
    })
    .await
    .map_err(Problem::internal)??;
    if csv {
        let text = cases_csv(
            "direction_deg",
            &limits.directions_deg,
            "_limit_wind_mps",
            &limits.cases(),
            None,
        );
        return Ok(csv_response(text));
    }
    Ok(Json(SiteLimitsDoc {
        vessel: found.name,
        revision: found.revision,
        relation: relation_name,
        dynamic_factor: options.dynamic_factor,
        conventions: SITE_LIMITS_CONVENTIONS.to_string(),
        limits,
    })
    .into_response())
}

/// CSV when `format=csv` asks, or, without `format`, when `Accept` prefers `text/csv` to JSON.
fn wants_csv(format: Option<Format>, headers: &HeaderMap) -> Result<bool, Problem> {
    if format.is_some() {
        return Ok(json_or_csv(format)? == Format::Csv);
    }
    let accept = headers
        .get_all(header::ACCEPT)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .collect::<Vec<_>>()
        .join(",");
    Ok(quality(&accept, "text/csv") > quality(&accept, "application/json"))
}

/// The `q` an `Accept` header gives a media type by name (0 when it does not name it: a
/// wildcard alone keeps the default, JSON).
fn quality(accept: &str, media: &str) -> f64 {
    accept
        .split(',')
        .filter_map(|entry| {
            let mut parts = entry.split(';').map(str::trim);
            if !parts.next()?.eq_ignore_ascii_case(media) {
                return None;
            }
            let q = parts
                .filter_map(|p| p.strip_prefix("q="))
                .find_map(|v| v.parse::<f64>().ok())
                .unwrap_or(1.0);
            Some(q)
        })
        .fold(0.0, f64::max)
}

fn directions(text: Option<&str>) -> Result<Vec<f64>, Problem> {
    let list =
        parse_list(text.unwrap_or("0:350:10")).map_err(|e| Problem::field("directions", e))?;
    if list.len() > MAX_DIRECTIONS {
        return Err(Problem::field(
            "directions",
            format!("at most {MAX_DIRECTIONS}, got {}", list.len()),
        ));
    }
    Ok(list)
}

fn offsets(q: &SiteLimitsQuery) -> Result<Offsets, Problem> {
    offsets_of(q.waves_offset_deg, q.current_offset_deg)
}

/// The offsets (0 where not given), each within a turn either way; errors name
/// `waves_offset_deg` and `current_offset_deg`.
pub(crate) fn offsets_of(waves: Option<f64>, current: Option<f64>) -> Result<Offsets, Problem> {
    let mut c = Checker::new();
    let waves_deg = waves.unwrap_or(0.0);
    let current_deg = current.unwrap_or(0.0);
    c.within(
        "waves_offset_deg",
        waves_deg,
        -MAX_OFFSET_DEG,
        MAX_OFFSET_DEG,
    );
    c.within(
        "current_offset_deg",
        current_deg,
        -MAX_OFFSET_DEG,
        MAX_OFFSET_DEG,
    );
    c.finish().map_err(|e| Problem::invalid(&e))?;
    Ok(Offsets {
        waves_deg,
        current_deg,
    })
}

/// The body's rows as a relation (`SiteRelation::from_rows` checks them); errors name
/// `relation[k].field`.
pub(crate) fn relation(rows: &[RelationRow]) -> Result<SiteRelation, Problem> {
    let mut c = Checker::new();
    if rows.len() > MAX_ROWS {
        c.fail(
            "relation",
            format!("at most {MAX_ROWS} rows, got {}", rows.len()),
        );
    }
    c.finish().map_err(|e| Problem::invalid(&e))?;
    let seas: Vec<SeaState> = rows
        .iter()
        .map(|r| SeaState {
            wind_mps: r.wind_mps,
            hs_m: r.hs_m,
            tp_s: r.tp_s,
            current_mps: r.current_mps,
        })
        .collect();
    SiteRelation::from_rows(&seas).map_err(|e| Problem::invalid(&e))
}

fn site_options(q: &SiteLimitsQuery) -> SiteOptions {
    super::utilisation::site_options(
        q.edition,
        q.dynamic_factor,
        [q.fx_n, q.fy_n, q.mz_nm],
        q.axes,
    )
}

/// The model's refusals as 422s naming the query parameters (the model nests the external
/// force's fields under `external.`; here they are parameters of their own); a solver failure
/// is the server's (500).
fn site_problem(e: SiteError) -> Problem {
    match e {
        SiteError::Missing(m) => Problem {
            title: "no Level 1 data",
            ..Problem::invalid(&m)
        },
        SiteError::Invalid(mut m) => {
            rename_external(&mut m);
            Problem::invalid(&m)
        }
        other => Problem::internal(other),
    }
}

fn rename_external(errors: &mut ValidationErrors) {
    for f in &mut errors.0 {
        if let Some(rest) = f.field.strip_prefix("external.") {
            f.field = rest.to_string();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accept_asks_for_csv_only_when_it_prefers_it() {
        let asked = |accept: &str| {
            let mut h = HeaderMap::new();
            h.insert(header::ACCEPT, accept.parse().expect("a header value"));
            wants_csv(None, &h).expect("no format")
        };
        assert!(asked("text/csv"));
        assert!(asked("application/json;q=0.5, text/csv"));
        assert!(!asked("*/*"));
        assert!(!asked("application/json, text/csv;q=0.9"));
        assert!(!asked("text/csv;q=0"));
        assert!(!wants_csv(None, &HeaderMap::new()).expect("no format"));
        assert!(wants_csv(Some(Format::Csv), &HeaderMap::new()).expect("csv"));
        assert!(wants_csv(Some(Format::Parquet), &HeaderMap::new()).is_err());
    }

    #[test]
    fn a_relation_names_the_row_and_field_it_refuses() {
        let row = |wind_mps: f64, hs_m: f64| RelationRow {
            wind_mps,
            hs_m,
            tp_s: 8.0,
            current_mps: 0.5,
        };
        assert!(relation(&[row(0.0, 0.0), row(20.0, 4.0)]).is_ok());
        let high = relation(&[row(0.0, 0.0), row(200.0, 4.0)]).expect_err("too much wind");
        assert_eq!(high.errors[0].field, "relation[1].wind_mps");
        let falling = relation(&[row(10.0, 0.0), row(5.0, 4.0)]).expect_err("falling");
        assert_eq!(falling.errors[0].field, "relation[1].wind_mps");
        let one = relation(&[row(10.0, 0.0)]).expect_err("one row");
        assert_eq!(one.errors[0].field, "relation");
    }
}
