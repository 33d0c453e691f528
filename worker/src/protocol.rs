//! The coordinator–worker protocol over zenoh (docs/architecture.md). zenoh has no queue: the
//! server keeps the queue in SQLite and answers queries on these keys; workers ask.
//!
//! - `dpcap/results` (query, payload [`encode_batch`]) -> one reply [`BatchAck`]: a batch of
//!   finished work items (possibly none) and a request for up to `next` more cases. The reply
//!   comes after the one database transaction that stored the batch and leased the next cases,
//!   so a worker knows its results are durable. A worker keeps as many cases in hand as cover
//!   its threads for a moment, so short cases travel by the dozen.
//! - `dpcap/release` (query, payload [`ReleaseRequest`]) -> [`ResultAck`]: cases handed back.
//! - `dpcap/renew` (query, payload [`ReleaseRequest`]) -> [`ResultAck`]: leases of the cases a
//!   worker holds extended (a long scenario outlives one lease).
//! - `dpcap/work/available` (put by the server): new work, wake up.
//! - `dpcap/work/cancelled` (put by the server, payload the job id in decimal): a job was
//!   cancelled; its leased cases not started yet are dropped and handed back.
//! - `dpcap/worker/<id>` (liveliness token per worker): when it vanishes, the server re-issues
//!   that worker's leased cases.

pub use crate::series_codec::{decode_series, encode_series};
use serde::{Deserialize, Serialize};

pub const RESULTS_KEY: &str = "dpcap/results";
pub const RELEASE_KEY: &str = "dpcap/release";
pub const RENEW_KEY: &str = "dpcap/renew";
pub const WORK_AVAILABLE_KEY: &str = "dpcap/work/available";
pub const JOB_CANCELLED_KEY: &str = "dpcap/work/cancelled";
pub const WORKER_TOKEN_KEY: &str = "dpcap/worker";

/// The liveliness token of a worker.
pub fn worker_token(worker: &str) -> String {
    format!("{WORKER_TOKEN_KEY}/{worker}")
}

/// The worker named by a liveliness token's key, if it is one.
pub fn worker_of_token(key: &str) -> Option<&str> {
    key.strip_prefix(WORKER_TOKEN_KEY)?.strip_prefix('/')
}

/// One leased work item.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Leased {
    pub case_id: i64,
    pub job_id: i64,
    /// A `dpcap_shared::work::items::Work` as JSON, or, when the acknowledgement carries a base
    /// for its job (`BatchAck::bases`), the item's own fields, to join with it
    /// ([`merge_objects`]).
    pub work: String,
    /// Whether the coordinator keeps this item's time series (else it recomputes it on
    /// demand): a worker sends the series only then.
    #[serde(default = "yes")]
    pub keep_series: bool,
}

fn yes() -> bool {
    true
}

/// A work item's outcome.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Outcome {
    Done { result: String },
    Failed { message: String },
}

/// One finished work item of a batch.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Finished {
    pub case_id: i64,
    /// The summary JSON, or the reason the work could not run.
    pub outcome: Outcome,
    /// Wall time the worker spent on the case, s.
    pub elapsed_s: f64,
    /// When the case started on the worker, Unix s by the worker's clock (absent from older
    /// workers): a job's cancel is checked against it (no case starts after one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub started_s: Option<f64>,
    /// Bytes of its result's JSON in the message, before its series blob (0: the result is
    /// `outcome`'s). Sent so only to a coordinator that asked for it (`BatchAck::raw_results`):
    /// a 54 kB Level 1 report is then copied as it is, not escaped into the header and
    /// unescaped from it.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub result_len: usize,
    /// Bytes of its series blob in the message (0: none).
    pub series_len: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// The header of a `dpcap/results` message.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BatchHeader {
    /// The worker's id (its liveliness token is `dpcap/worker/<id>`).
    pub worker: String,
    /// `dpcap_shared::work::items::model_version()` of the worker: the coordinator stores results of,
    /// and leases to, workers running its own model only.
    pub model_version: String,
    pub finished: Vec<Finished>,
    /// How many more cases the worker takes with the acknowledgement.
    pub next: usize,
    /// Whether the worker joins work items with their job's shared fields itself: then the
    /// acknowledgement sends those fields (the vessel: kilobytes) once per job in `bases`, not
    /// in every item. A worker without the field gets whole items; a coordinator that does not
    /// know it sends whole items and no bases.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub bases: bool,
}

/// The fields every work item of a job shares (a JSON object).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JobBase {
    pub job_id: i64,
    pub fields: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BatchAck {
    /// Results stored by this batch.
    pub stored: usize,
    /// Results of cases stored already (another worker's copy came first, or a late result
    /// of a lease that had expired): counted, not stored.
    pub duplicates: usize,
    /// The next cases leased to the worker.
    pub next: Vec<Leased>,
    /// The leases last this long from now, s: a result after it may find the case re-issued.
    pub lease_s: f64,
    /// The shared fields of the jobs of `next` (asked for by `BatchHeader::bases`): an item of
    /// a job listed here holds only its own fields.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub bases: Vec<JobBase>,
    /// Why the coordinator refused the batch (another model version): its cases were handed
    /// back, nothing was stored or leased.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refused: Option<String>,
    /// The coordinator reads results from the message's bytes (`Finished::result_len`): the
    /// worker may send them so from its next batch on. An older coordinator leaves it out.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub raw_results: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResultAck {
    /// Whether anything changed.
    pub stored: bool,
}

/// Cases of one worker: handed back (`dpcap/release`) or still held (`dpcap/renew`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReleaseRequest {
    pub worker: String,
    pub case_ids: Vec<i64>,
}

/// Joins the job's shared fields and the case's own fields (both JSON objects) into one object.
pub fn merge_objects(base: Option<&str>, own: &str) -> String {
    let Some(base) = base else {
        return own.to_string();
    };
    let inner = |text: &str| {
        let t = text.trim();
        t.strip_prefix('{')
            .and_then(|t| t.strip_suffix('}'))
            .unwrap_or(t)
            .trim()
            .to_string()
    };
    let own_fields = inner(own);
    if own_fields.is_empty() {
        return base.to_string();
    }
    format!("{{{},{own_fields}}}", inner(base))
}

/// The bytes of one finished item in a batch message.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ItemBytes<'a> {
    /// Its result's JSON when it travels as bytes (`Finished::result_len` > 0), else empty.
    pub result: &'a str,
    /// Its series blob (empty: none).
    pub series: &'a [u8],
}

/// A batch message: the JSON header, a newline, then each item's bytes one item after the
/// other, its result (`Finished::result_len` bytes) and then its series blob
/// (`Finished::series_len`). Compact JSON has no raw newline, so the first one ends the
/// header.
pub fn encode_batch(
    header: &BatchHeader,
    items: &[ItemBytes],
) -> Result<Vec<u8>, serde_json::Error> {
    let mut bytes = serde_json::to_vec(header)?;
    bytes.push(b'\n');
    let tail: usize = items.iter().map(|i| i.result.len() + i.series.len()).sum();
    bytes.reserve_exact(tail);
    for item in items {
        bytes.extend_from_slice(item.result.as_bytes());
        bytes.extend_from_slice(item.series);
    }
    Ok(bytes)
}

/// Splits a batch message into its header and each item's bytes, a result that travels as
/// bytes checked to be UTF-8.
pub fn decode_batch(bytes: &[u8]) -> Result<(BatchHeader, Vec<ItemBytes<'_>>), String> {
    let at = bytes
        .iter()
        .position(|b| *b == b'\n')
        .ok_or("batch message without a header line")?;
    let header: BatchHeader =
        serde_json::from_slice(&bytes[..at]).map_err(|e| format!("batch header: {e}"))?;
    let mut rest = &bytes[at + 1..];
    let mut take = |len: usize, case_id: i64, what: &str| -> Result<&[u8], String> {
        if len > rest.len() {
            return Err(format!(
                "case {case_id}: {what} of {len} bytes, {} left in the message",
                rest.len()
            ));
        }
        let (taken, tail) = rest.split_at(len);
        rest = tail;
        Ok(taken)
    };
    let mut items = Vec::with_capacity(header.finished.len());
    for item in &header.finished {
        let result = std::str::from_utf8(take(item.result_len, item.case_id, "result")?)
            .map_err(|e| format!("case {}: result: {e}", item.case_id))?;
        let series = take(item.series_len, item.case_id, "series")?;
        items.push(ItemBytes { result, series });
    }
    if !rest.is_empty() {
        return Err(format!("{} bytes after the last item", rest.len()));
    }
    Ok((header, items))
}

impl ItemBytes<'_> {
    /// The result's JSON: the bytes when it travelled as bytes, else `outcome`'s text.
    pub fn result_or<'b>(&'b self, in_outcome: &'b str) -> &'b str {
        if self.result.is_empty() {
            in_outcome
        } else {
            self.result
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_round_trip_with_any_series_bytes() {
        let in_header = "{\"a\":\"line\\nbreak\"}";
        let raw = "{\"b\":\"\\n\u{e9}\"}";
        let item = |case_id, result: &str, series: &[u8]| Finished {
            case_id,
            outcome: Outcome::Done {
                result: if result.is_empty() { in_header } else { "" }.into(),
            },
            elapsed_s: 0.5,
            started_s: Some(1.8e9),
            result_len: result.len(),
            series_len: series.len(),
        };
        let bytes_of: [ItemBytes; 4] = [
            ItemBytes {
                result: "",
                series: b"{\"x\":[1]}\n\nrest!",
            },
            ItemBytes {
                result: "",
                series: b"",
            },
            ItemBytes {
                result: raw,
                series: b"\n\n\n",
            },
            ItemBytes {
                result: raw,
                series: b"",
            },
        ];
        let header = BatchHeader {
            worker: "w".into(),
            model_version: "m".into(),
            finished: (7..)
                .zip(&bytes_of)
                .map(|(id, b)| item(id, b.result, b.series))
                .collect(),
            next: 2,
            bases: true,
        };
        let bytes = encode_batch(&header, &bytes_of).unwrap();
        let (back, items) = decode_batch(&bytes).unwrap();
        assert_eq!(back, header);
        assert_eq!(items, bytes_of);
        let results: Vec<&str> = back
            .finished
            .iter()
            .zip(&items)
            .map(|(f, b)| match &f.outcome {
                Outcome::Done { result } => b.result_or(result),
                Outcome::Failed { message } => message,
            })
            .collect();
        assert_eq!(results, [in_header, in_header, raw, raw]);
        assert!(
            decode_batch(&bytes[..bytes.len() - 1]).is_err(),
            "truncated"
        );
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode_batch(&longer).is_err(), "trailing bytes");
        let mut not_utf8 = bytes.clone();
        let at = not_utf8.len() - raw.len();
        not_utf8[at] = 0xff;
        let refused = decode_batch(&not_utf8).unwrap_err();
        assert!(refused.starts_with("case 10: result:"), "{refused}");
    }

    #[test]
    fn tokens_name_their_worker() {
        assert_eq!(worker_of_token(&worker_token("abc")), Some("abc"));
        assert_eq!(worker_of_token("dpcap/lease"), None);
    }

    #[test]
    fn work_items_are_the_job_base_joined_with_the_case_fields() {
        assert_eq!(
            merge_objects(Some(r#"{"v":{"a":1}}"#), r#"{"b":{"c":2}}"#),
            r#"{"v":{"a":1},"b":{"c":2}}"#
        );
        assert_eq!(merge_objects(Some(r#"{"a":1}"#), "{}"), r#"{"a":1}"#);
        assert_eq!(merge_objects(None, r#"{"x":1}"#), r#"{"x":1}"#);
        let merged: serde_json::Value =
            serde_json::from_str(&merge_objects(Some(r#"{"a":"}"}"#), r#"{"b":"{"}"#)).unwrap();
        assert_eq!(merged, serde_json::json!({"a": "}", "b": "{"}));
    }
}
