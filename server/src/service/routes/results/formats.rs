//! What the result routes share: the `?format=` query, Parquet bodies answered whole or by byte
//! range, and the answers of a job of another kind (422) or not finished yet (409).

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use utoipa::{IntoParams, ToSchema};

use crate::service::problem::Problem;
use crate::service::routes::vessels::{Format, TableFormat};
use crate::service::store::{CaseRow, JobRow, Store};
use dpcap_shared::work::parquet::PARQUET;

#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct FormatQuery {
    #[param(value_type = Option<TableFormat>)]
    pub format: Option<Format>,
}

/// The `format` of a result that has a Parquet form too: json (the default), csv or parquet.
#[derive(Deserialize, IntoParams)]
#[into_params(parameter_in = Query)]
pub struct TabularQuery {
    #[param(value_type = Option<Format>)]
    pub format: Option<Format>,
}

/// A Parquet file (`application/vnd.apache.parquet`), for polars, pandas (pyarrow) and the like.
#[derive(ToSchema)]
#[schema(value_type = String, format = Binary)]
pub struct ParquetFile(#[allow(dead_code)] Vec<u8>);

/// A Parquet file as the response body, whole or the one byte range asked for: polars reads a
/// URL by ranges (the footer first) and refuses a server that ignores them. The file is made
/// anew for each request, the same bytes while the job's cases stay the same.
pub fn parquet_response(bytes: Vec<u8>, range: Option<&HeaderValue>) -> Response {
    let total = bytes.len();
    let asked = range
        .and_then(|r| r.to_str().ok())
        .and_then(|r| byte_range(r, total));
    let Some((first, last)) = asked else {
        let kind = [
            (header::CONTENT_TYPE, PARQUET),
            (header::ACCEPT_RANGES, "bytes"),
        ];
        return (kind, bytes).into_response();
    };
    let headers = [
        (header::CONTENT_TYPE, PARQUET.to_string()),
        (header::ACCEPT_RANGES, "bytes".to_string()),
        (
            header::CONTENT_RANGE,
            format!("bytes {first}-{last}/{total}"),
        ),
    ];
    let part = bytes[first..=last].to_vec();
    (StatusCode::PARTIAL_CONTENT, headers, part).into_response()
}

/// 422 (`title`): the job is not of the kind the route answers; the detail names its kind and
/// where its results are (`elsewhere`, after `/api/v1/jobs/{id}`).
pub fn other_kind(job: &JobRow, title: &'static str, elsewhere: &str) -> Problem {
    Problem::new(
        StatusCode::UNPROCESSABLE_ENTITY,
        title,
        format!(
            "job {} is a {}: its results are /api/v1/jobs/{}{elsewhere}",
            job.id,
            job.kind.as_str(),
            job.id
        ),
    )
}

/// Every finished case of `job`, or 409 (`title`) while some of its `items` are not done
/// (`needs`: what the answer needs, said after the count).
pub async fn all_results(
    store: &Store,
    job: &JobRow,
    title: &'static str,
    items: &str,
    needs: &str,
) -> Result<Vec<CaseRow>, Problem> {
    let rows = store.results(job.id).await?;
    let done = rows.len() as i64;
    if done < job.total {
        return Err(Problem::new(
            StatusCode::CONFLICT,
            title,
            format!(
                "job {} has {done} of {} {items} done; {needs}",
                job.id, job.total
            ),
        ));
    }
    Ok(rows)
}

/// One range of `bytes=A-B`, `bytes=A-` or `bytes=-N` within `total` bytes, as (first, last)
/// inclusive; several ranges or one outside the body are answered with the whole body (RFC 9110
/// lets a server ignore Range).
fn byte_range(header: &str, total: usize) -> Option<(usize, usize)> {
    let spec = header.trim().strip_prefix("bytes=")?;
    if spec.contains(',') || total == 0 {
        return None;
    }
    let (a, b) = spec.split_once('-')?;
    let (a, b) = (a.trim(), b.trim());
    let (first, last) = if a.is_empty() {
        let n: usize = b.parse().ok()?;
        (total.saturating_sub(n), total - 1)
    } else {
        let first: usize = a.parse().ok()?;
        let last = if b.is_empty() {
            total - 1
        } else {
            b.parse::<usize>().ok()?.min(total - 1)
        };
        (first, last)
    };
    (first <= last && first < total).then_some((first, last))
}

#[cfg(test)]
mod tests {
    use super::byte_range;

    #[test]
    fn byte_ranges() {
        assert_eq!(byte_range("bytes=0-3", 10), Some((0, 3)));
        assert_eq!(byte_range("bytes=4-", 10), Some((4, 9)));
        assert_eq!(byte_range("bytes=-8", 10), Some((2, 9)));
        assert_eq!(byte_range("bytes=-80", 10), Some((0, 9)));
        assert_eq!(byte_range("bytes=5-99", 10), Some((5, 9)));
        assert_eq!(byte_range("bytes=10-12", 10), None);
        assert_eq!(byte_range("bytes=0-1,4-5", 10), None);
        assert_eq!(byte_range("bytes=-0", 10), None);
        assert_eq!(byte_range("lines=1-2", 10), None);
    }
}
