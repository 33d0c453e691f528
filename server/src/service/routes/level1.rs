//! A vessel's DNV-ST-0111 Level 1 capability (`dpcap level1`): per direction the DP number and the
//! limiting wind, intact and after each redundancy group's loss, the worst case and the notation;
//! as JSON, CSV or the HTML report. Computed on the first request for its inputs and kept by
//! content hash (`service::level1`): the hash is the `ETag`, and `If-None-Match` answers 304.

use axum::Router;
use axum::http::{HeaderMap, HeaderName, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use dpcap_shared::capability::level1::capability::Level1Report;
use dpcap_shared::capability::level1::report;
use dpcap_shared::capability::static_capability::csv_field;
use dpcap_shared::thrust::Edition;
use serde::Deserialize;
use utoipa::{IntoParams, ToSchema};

use super::vessels::find;
use crate::service::extract::{Path, Query};
use crate::service::level1::{Level1Result, directions_param, level1_result};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::state::Shared;

pub fn router() -> Router<Shared> {
    Router::new().route("/api/v1/vessels/{name}/level1", get(vessel_level1))
}

/// The response header carrying the result's content hash (also the `ETag`, quoted).
pub const CONTENT_HASH: &str = "content_hash";

/// JSON (the default), CSV (one row per direction) or the HTML report.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum Level1Format {
    #[default]
    Json,
    Csv,
    Html,
}

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct Level1Query {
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

#[utoipa::path(get, path = "/api/v1/vessels/{name}/level1", tag = "vessels",
    params(("name" = String, Path, description = "vessel name"), Level1Query,
        ("If-None-Match" = Option<String>, Header, description = "an `ETag` of an earlier answer: 304 when the result is still the same")),
    responses((status = 200, description = "DNV-ST-0111 Level 1 capability: per direction the DP number and limiting wind speed (m/s), intact, per redundancy group lost and the combined worst case; the notation DP capability-L1(A, B, C, D). Computed on the first request for these inputs (about a second), then kept: `ETag` and `content_hash` are the content hash of the model version, the vessel's definition, the edition and the directions",
            headers(("ETag" = String, description = "the content hash, quoted"),
                    ("content_hash" = String, description = "the content hash (64 hex digits)")),
            content((Level1Report = "application/json"), (String = "text/csv"), (String = "text/html"))),
        (status = 304, description = "the result is the one of the `If-None-Match` tag",
            headers(("ETag" = String, description = "the content hash, quoted"),
                    ("content_hash" = String, description = "the content hash (64 hex digits)"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn vessel_level1(
    axum::extract::State(s): axum::extract::State<Shared>,
    Path(name): Path<String>,
    Query(q): Query<Level1Query>,
    headers: HeaderMap,
) -> Result<Response, Problem> {
    let found = find(&s.store, &name, q.revision).await?;
    let directions_deg = directions_param(q.directions.as_deref())?;
    let edition = q.edition.unwrap_or_default();
    let result = level1_result(&s.store, &found.vessel, edition, directions_deg).await?;
    let tag = format!("\"{}\"", result.content_hash);
    let mut response = if none_match(&headers, &tag) {
        StatusCode::NOT_MODIFIED.into_response()
    } else {
        body(result, q.format.unwrap_or_default())?
    };
    let h = response.headers_mut();
    h.insert(header::ETAG, value(&tag)?);
    let hash = value(tag.trim_matches('"'))?;
    h.insert(HeaderName::from_static(CONTENT_HASH), hash);
    Ok(response)
}

fn value(text: &str) -> Result<HeaderValue, Problem> {
    HeaderValue::from_str(text).map_err(Problem::internal)
}

/// Whether `If-None-Match` lists `tag` (weak comparison, RFC 9110 13.1.2) or is `*`.
fn none_match(headers: &HeaderMap, tag: &str) -> bool {
    headers
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .map(str::trim)
        .any(|t| t == "*" || t.strip_prefix("W/").unwrap_or(t) == tag)
}

fn body(result: Level1Result, format: Level1Format) -> Result<Response, Problem> {
    Ok(match format {
        Level1Format::Json => {
            ([(header::CONTENT_TYPE, "application/json")], result.json).into_response()
        }
        Level1Format::Csv => (
            [(header::CONTENT_TYPE, "text/csv")],
            level1_csv(&result.report()?),
        )
            .into_response(),
        // the self-contained report (inline SVG, no network), laid out as the standard's
        // Appendix A
        Level1Format::Html => (
            [(header::CONTENT_TYPE, "text/html; charset=utf-8")],
            report::html(&result.report()?),
        )
            .into_response(),
    })
}

/// One row per direction: the intact DP number and limiting wind (m/s), each redundancy group's
/// (`<group> dp_number`, `<group> limit_wind_mps`), and the worst case with its group (empty
/// without redundancy groups).
pub fn level1_csv(r: &Level1Report) -> String {
    let mut head = vec![
        "direction_deg".to_string(),
        "intact_dp_number".into(),
        "intact_limit_wind_mps".into(),
    ];
    for f in &r.failures {
        head.push(csv_field(&format!("{} dp_number", f.group)));
        head.push(csv_field(&format!("{} limit_wind_mps", f.group)));
    }
    head.extend([
        "worst_dp_number".into(),
        "worst_limit_wind_mps".into(),
        "worst_group".into(),
    ]);
    let mut out = head.join(",");
    out.push('\n');
    for (k, d) in r.directions_deg.iter().enumerate() {
        let mut row = vec![
            d.to_string(),
            r.intact.dp_number[k].to_string(),
            r.intact.limit_wind_mps[k].to_string(),
        ];
        for f in &r.failures {
            row.push(f.dp_number[k].to_string());
            row.push(f.limit_wind_mps[k].to_string());
        }
        match &r.worst_case {
            Some(w) => {
                row.push(w.dp_number[k].to_string());
                row.push(w.limit_wind_mps[k].to_string());
                row.push(csv_field(&w.group[k]));
            }
            None => row.extend([String::new(), String::new(), String::new()]),
        }
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn if_none_match_compares_weakly_and_lists() {
        let mut h = HeaderMap::new();
        assert!(!none_match(&h, "\"abc\""));
        h.insert(
            header::IF_NONE_MATCH,
            HeaderValue::from_static("\"x\", W/\"abc\""),
        );
        assert!(none_match(&h, "\"abc\""));
        assert!(!none_match(&h, "\"ab\""));
        h.insert(header::IF_NONE_MATCH, HeaderValue::from_static("*"));
        assert!(none_match(&h, "\"anything\""));
    }

    #[test]
    fn csv_quotes_group_names_with_commas() {
        assert_eq!(csv_field("SWBD 1"), "SWBD 1");
        assert_eq!(csv_field("a, b"), "\"a, b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
    }
}
