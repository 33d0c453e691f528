//! A job's finished cases: a sweep's results, a scenario's summary or a Level 3 study's
//! searches, each with how it was computed; as JSON, NDJSON or Parquet, whole or a page at a
//! time (`limit`, `cursor`).

use axum::Json;
use axum::body::{Body, Bytes};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderName, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use dpcap_shared::capability::dynamic_capability::CaseResult;
use futures_util::stream;
use serde::{Deserialize, Serialize};
use utoipa::{IntoParams, ToSchema};

use super::formats::{ParquetFile, parquet_response};
use super::level3::{condition_name, parse_search};
use super::polar::{SweepRow, parse_sweep_row, sweep_plan};
use crate::service::extract::{Path, Query};
use crate::service::problem::{Problem, ProblemResponse};
use crate::service::routes::jobs::load_job;
use crate::service::state::Shared;
use crate::service::status::JobKind;
use crate::service::store::CaseRow;
use crate::service::store::JobRow;
use dpcap_shared::capability::level3::DirectionLimit;
use dpcap_shared::work::parquet::records_parquet;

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

/// A design study's case: one variant, as the study's report lists it (the whole study is
/// `/api/v1/jobs/{id}/study`).
#[derive(Serialize, ToSchema)]
pub struct StudyVariantCase {
    #[serde(flatten)]
    pub variant: dpcap_shared::capability::study::Variant,
    #[serde(flatten)]
    pub record: CaseRecord,
}

/// A finished case of a sweep, a scenario, a Level 3 study, an operability question or a design
/// study.
#[derive(Serialize, ToSchema)]
#[serde(untagged)]
pub enum CaseDoc {
    Sweep(SweepCase),
    Scenario(ScenarioCase),
    Level3(Level3SearchCase),
    Operability(OperabilityChunkCase),
    Study(StudyVariantCase),
}

/// `json` (the default: one array), `ndjson` (one document per line, streamed) or `parquet` (one
/// row per document, one column per field).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum CasesFormat {
    #[default]
    Json,
    Ndjson,
    Parquet,
}

impl CasesFormat {
    fn name(self) -> &'static str {
        match self {
            CasesFormat::Json => "json",
            CasesFormat::Ndjson => "ndjson",
            CasesFormat::Parquet => "parquet",
        }
    }
}

/// The most cases one page holds.
pub const MAX_LIMIT: i64 = 10_000;

/// Rows read from SQLite at a time while an NDJSON answer without `limit` streams.
const STREAM_CHUNK: i64 = 1_000;

/// The header carrying the next page's cursor (with `Link: <...>; rel="next"`).
const NEXT_CURSOR: &str = "x-next-cursor";

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct CasesQuery {
    format: Option<CasesFormat>,
    /// At most this many cases (work items: an adaptive sweep's search counts once, with all its
    /// cases), 1 to 10,000; default all. When more follow, the answer has `X-Next-Cursor` and
    /// `Link: <...>; rel="next"`.
    #[param(value_type = Option<i64>, minimum = 1, maximum = 10000)]
    limit: Option<String>,
    /// Where the page starts: the previous page's `X-Next-Cursor` (opaque; default the first
    /// case). A cursor past the last case is an empty page.
    #[param(pattern = "^[0-9]+$")]
    cursor: Option<String>,
}

/// Which cases a request asks for: those after case `after`, at most `limit`.
struct Page {
    after: i64,
    limit: Option<i64>,
}

impl Page {
    fn from_query(q: &CasesQuery) -> Result<Page, Problem> {
        let limit = match q.limit.as_deref() {
            None => None,
            Some(text) => Some(
                text.trim()
                    .parse::<i64>()
                    .ok()
                    .filter(|n| (1..=MAX_LIMIT).contains(n))
                    .ok_or_else(|| {
                        Problem::field(
                            "limit",
                            format!("{text:?} is not an integer from 1 to {MAX_LIMIT}"),
                        )
                    })?,
            ),
        };
        let after = match q.cursor.as_deref() {
            None => -1,
            Some(text) => cursor_case(text)?,
        };
        Ok(Page { after, limit })
    }
}

/// The case a cursor names (the last one of the previous page). Digits beyond any case number
/// are past the end, not an error: the page is then empty.
fn cursor_case(text: &str) -> Result<i64, Problem> {
    if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
        return Err(Problem::field(
            "cursor",
            format!("{text:?} is not a cursor: give the X-Next-Cursor of the previous page"),
        ));
    }
    Ok(text.parse::<i64>().unwrap_or(i64::MAX))
}

/// An operability job's case: a chunk of hours of one condition at every heading (the whole
/// answer is `/api/v1/jobs/{id}/operability`).
#[derive(Serialize, ToSchema)]
pub struct OperabilityChunkCase {
    /// Utilisations computed (steps x headings; skipped steps count as null).
    pub values: usize,
    /// The largest finite utilisation of the chunk (null where none is).
    pub utilisation_max: Option<f64>,
    #[serde(flatten)]
    pub record: CaseRecord,
}

/// How a job's stored rows become case documents (decided once per job).
#[derive(Clone, Copy)]
enum Builder {
    Scenario,
    Level3,
    Operability,
    Study,
    Sweep { adaptive: bool },
}

impl Builder {
    fn for_job(job: &JobRow) -> Result<Builder, Problem> {
        Ok(match job.kind {
            JobKind::Scenario => Builder::Scenario,
            JobKind::Level3 => Builder::Level3,
            JobKind::Operability => Builder::Operability,
            JobKind::Study => Builder::Study,
            JobKind::Sweep => Builder::Sweep {
                adaptive: sweep_plan(job)?.adaptive_kn.is_some(),
            },
        })
    }

    /// The documents of some rows, in case order (an adaptive search gives one per case it ran).
    fn docs(self, rows: &[CaseRow]) -> Result<Vec<CaseDoc>, Problem> {
        let mut out = Vec::with_capacity(rows.len());
        for row in rows {
            match self {
                Builder::Scenario => out.push(scenario_doc(row)?),
                Builder::Level3 => out.push(level3_doc(row)?),
                Builder::Operability => out.push(operability_doc(row)?),
                Builder::Study => out.push(study_doc(row)?),
                Builder::Sweep { adaptive } => out.extend(sweep_docs(row, adaptive)?),
            }
        }
        Ok(out)
    }
}

fn scenario_doc(row: &CaseRow) -> Result<CaseDoc, Problem> {
    let summary =
        serde_json::from_str(row.result.as_deref().unwrap_or("null")).map_err(Problem::internal)?;
    Ok(CaseDoc::Scenario(ScenarioCase {
        summary,
        record: CaseRecord::from(row),
    }))
}

fn operability_doc(row: &CaseRow) -> Result<CaseDoc, Problem> {
    let rows: Vec<Option<f64>> =
        serde_json::from_str(row.result.as_deref().unwrap_or("[]")).map_err(Problem::internal)?;
    let finite = rows.iter().flatten().filter(|u| **u < f64::MAX);
    Ok(CaseDoc::Operability(OperabilityChunkCase {
        values: rows.len(),
        utilisation_max: finite.copied().reduce(f64::max),
        record: CaseRecord::from(row),
    }))
}

fn study_doc(row: &CaseRow) -> Result<CaseDoc, Problem> {
    let variant =
        serde_json::from_str(row.result.as_deref().unwrap_or("null")).map_err(Problem::internal)?;
    Ok(CaseDoc::Study(StudyVariantCase {
        variant,
        record: CaseRecord::from(row),
    }))
}

fn level3_doc(row: &CaseRow) -> Result<CaseDoc, Problem> {
    let limit = parse_search(row)?;
    Ok(CaseDoc::Level3(Level3SearchCase {
        condition: condition_name(&limit),
        has_timeseries: limit.worst().is_some(),
        record: CaseRecord::from(row),
        limit,
    }))
}

fn sweep_docs(row: &CaseRow, adaptive: bool) -> Result<Vec<CaseDoc>, Problem> {
    let results = match parse_sweep_row(row, adaptive)? {
        SweepRow::Grid(case) => vec![case],
        SweepRow::Adaptive(found) => found.cases,
    };
    Ok(results
        .into_iter()
        .map(|result| {
            CaseDoc::Sweep(SweepCase {
                result,
                record: CaseRecord::from(row),
                // adaptive searches keep no series
                has_timeseries: !adaptive,
            })
        })
        .collect())
}

#[utoipa::path(get, path = "/api/v1/jobs/{id}/cases", tag = "results",
    params(("id" = i64, Path, description = "job id"), CasesQuery),
    responses((status = 200, description = "finished cases in case order: a sweep's results (speed_kn, direction_deg, seed, passed, max_position_error_m, ...), a scenario's summary, or a Level 3 study's searches (condition, direction_deg, dp_number, limit_wind_mps, cases: every run), each with how it was computed. NDJSON: one document per line. Parquet: one row per document, one column per field (nested fields as JSON text). With `limit`, a page: when more follow, `X-Next-Cursor` and `Link: <...>; rel=\"next\"` give the next one",
            headers(
                ("X-Next-Cursor" = String, description = "the `cursor` of the next page; absent on the last page"),
                ("Link" = String, description = "`</api/v1/jobs/{id}/cases?...&cursor=C>; rel=\"next\"`: the next page, same limit and format; absent on the last page")),
            content((Vec<CaseDoc> = "application/json"), (String = "application/x-ndjson"),
                (ParquetFile = "application/vnd.apache.parquet"))),
        (status = 206, description = "the byte range asked for (`Range: bytes=...`) of the Parquet file", content((ParquetFile = "application/vnd.apache.parquet"))),
        (status = 404, response = ProblemResponse),
        (status = 422, response = ProblemResponse)))]
pub async fn job_cases(
    State(s): State<Shared>,
    Path(id): Path<i64>,
    Query(q): Query<CasesQuery>,
    headers: HeaderMap,
) -> Result<Response, Problem> {
    let page = Page::from_query(&q)?;
    let format = q.format.unwrap_or_default();
    let job = load_job(&s.store, id).await?;
    let builder = Builder::for_job(&job)?;
    if format == CasesFormat::Ndjson && page.limit.is_none() {
        return Ok(ndjson_stream(s, id, builder, page.after));
    }
    let (rows, next) = read_page(&s, id, &page).await?;
    let docs = builder.docs(&rows)?;
    let mut response = match format {
        CasesFormat::Json => Json(docs).into_response(),
        CasesFormat::Ndjson => ndjson_response(Body::from(ndjson_lines(&docs)?)),
        CasesFormat::Parquet => {
            parquet_response(cases_parquet(docs).await?, headers.get(header::RANGE))
        }
    };
    if let (Some(cursor), Some(limit)) = (next, page.limit) {
        next_page_headers(response.headers_mut(), id, limit, cursor, q.format);
    }
    Ok(response)
}

/// The rows of a page and, when more follow, the next page's cursor (its last case).
async fn read_page(
    s: &Shared,
    id: i64,
    page: &Page,
) -> Result<(Vec<CaseRow>, Option<i64>), Problem> {
    let Some(limit) = page.limit else {
        return Ok((s.store.results_after(id, page.after, i64::MAX).await?, None));
    };
    // one row more than asked says whether another page follows
    let mut rows = s.store.results_after(id, page.after, limit + 1).await?;
    if rows.len() as i64 <= limit {
        return Ok((rows, None));
    }
    rows.truncate(limit as usize);
    let next = rows.last().map(|r| r.idx);
    Ok((rows, next))
}

/// `X-Next-Cursor` and `Link: <...>; rel="next"` (relative to the request, RFC 8288).
fn next_page_headers(
    headers: &mut HeaderMap,
    id: i64,
    limit: i64,
    cursor: i64,
    format: Option<CasesFormat>,
) {
    let format = format.map_or(String::new(), |f| format!("&format={}", f.name()));
    let link =
        format!("</api/v1/jobs/{id}/cases?limit={limit}&cursor={cursor}{format}>; rel=\"next\"");
    // digits and ASCII punctuation only: always a valid header value
    if let Ok(v) = HeaderValue::from_str(&link) {
        headers.insert(header::LINK, v);
    }
    headers.insert(
        HeaderName::from_static(NEXT_CURSOR),
        HeaderValue::from(cursor),
    );
}

/// The documents as Parquet, encoded off the async threads (a page may hold 10,000 rows, a whole
/// job 100,000).
async fn cases_parquet(docs: Vec<CaseDoc>) -> Result<Vec<u8>, Problem> {
    tokio::task::spawn_blocking(move || {
        let records = docs
            .iter()
            .map(serde_json::to_value)
            .collect::<Result<Vec<_>, _>>()
            .map_err(Problem::internal)?;
        records_parquet(&records).map_err(Problem::internal)
    })
    .await
    .map_err(Problem::internal)?
}

fn ndjson_response(body: Body) -> Response {
    ([(header::CONTENT_TYPE, "application/x-ndjson")], body).into_response()
}

/// One JSON document per line, each line ended by a newline.
fn ndjson_lines(docs: &[CaseDoc]) -> Result<Vec<u8>, Problem> {
    let mut out = vec![];
    for doc in docs {
        serde_json::to_writer(&mut out, doc).map_err(Problem::internal)?;
        out.push(b'\n');
    }
    Ok(out)
}

/// Every case after `after` as NDJSON, read from SQLite a chunk at a time as the client takes
/// them, so a job of 100,000 cases is never in memory at once. A failure midway (logged) ends
/// the body early: the status has been sent, and the client sees a cut-off stream.
fn ndjson_stream(s: Shared, id: i64, builder: Builder, after: i64) -> Response {
    let chunks = stream::try_unfold(Some(after), move |after| {
        let s = s.clone();
        async move {
            let Some(after) = after else {
                return Ok(None);
            };
            let rows = s
                .store
                .results_after(id, after, STREAM_CHUNK)
                .await
                .map_err(|e| stream_error(id, &Problem::from(e)))?;
            let Some(last) = rows.last().map(|r| r.idx) else {
                return Ok(None);
            };
            let lines = builder
                .docs(&rows)
                .and_then(|docs| ndjson_lines(&docs))
                .map_err(|p| stream_error(id, &p))?;
            // a short chunk is the last one
            let next = (rows.len() as i64 == STREAM_CHUNK).then_some(last);
            Ok::<_, std::io::Error>(Some((Bytes::from(lines), next)))
        }
    });
    ndjson_response(Body::from_stream(chunks))
}

fn stream_error(id: i64, p: &Problem) -> std::io::Error {
    tracing::error!(job = id, "NDJSON of the cases cut short: {}", p.detail);
    std::io::Error::other(p.detail.clone())
}
