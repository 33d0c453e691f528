//! The coordinator–worker protocol over zenoh (docs/architecture.md). zenoh has no queue: the
//! server keeps the queue in SQLite and answers queries on these keys; workers ask.
//!
//! - `dpcap/lease` (query, payload [`LeaseRequest`]) -> one reply [`LeaseReply`]: the leased work.
//! - `dpcap/result/<case_id>` (query, payload [`encode_result`]) -> one reply [`ResultAck`],
//!   sent after the database commit, so a worker knows its result is durable; it carries the
//!   worker's next case when the worker asked for one (`ResultHeader::next`).
//! - `dpcap/release` (query, payload [`ReleaseRequest`]) -> [`ResultAck`]: cases handed back.
//! - `dpcap/renew` (query, payload [`ReleaseRequest`]) -> [`ResultAck`]: leases of running
//!   cases extended (a long scenario outlives one lease).
//! - `dpcap/work/available` (put by the server): new work, wake up.
//! - `dpcap/worker/<id>` (liveliness token per worker): when it vanishes, the server re-issues
//!   that worker's leased cases.

use dpcap_shared::simulation::TimeSeries;
use serde::{Deserialize, Serialize};

pub const LEASE_KEY: &str = "dpcap/lease";
pub const RESULT_KEY: &str = "dpcap/result";
pub const RELEASE_KEY: &str = "dpcap/release";
pub const RENEW_KEY: &str = "dpcap/renew";
pub const WORK_AVAILABLE_KEY: &str = "dpcap/work/available";
pub const WORKER_TOKEN_KEY: &str = "dpcap/worker";

/// The liveliness token of a worker.
pub fn worker_token(worker: &str) -> String {
    format!("{WORKER_TOKEN_KEY}/{worker}")
}

/// The worker named by a liveliness token's key, if it is one.
pub fn worker_of_token(key: &str) -> Option<&str> {
    key.strip_prefix(WORKER_TOKEN_KEY)?.strip_prefix('/')
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LeaseRequest {
    /// The worker's id (its liveliness token is `dpcap/worker/<id>`).
    pub worker: String,
    /// How many cases it takes at most.
    pub max: usize,
    /// `dpcap_shared::work::model_version()` of the worker: the coordinator leases only to
    /// workers running its own model.
    pub model_version: String,
}

/// One leased work item.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Leased {
    pub case_id: i64,
    pub job_id: i64,
    /// A `dpcap_shared::work::Work` as JSON.
    pub work: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LeaseReply {
    pub cases: Vec<Leased>,
    /// The lease lasts this long from now, s: the result after it may find the case re-issued.
    pub lease_s: f64,
}

/// A work item's outcome (the header of a result message).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResultHeader {
    pub worker: String,
    pub case_id: i64,
    /// The summary JSON, or the reason the work could not run.
    pub outcome: Outcome,
    /// `dpcap_shared::work::model_version()` of the worker.
    pub model_version: String,
    /// Wall time the worker spent on the case, s.
    pub elapsed_s: f64,
    /// How many cases the worker takes with the acknowledgement (its next work, saving a lease
    /// round trip).
    #[serde(default)]
    pub next: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Outcome {
    Done { result: String },
    Failed { message: String },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResultAck {
    /// False when the case had been stored already (another worker's copy came first).
    pub stored: bool,
    /// The next cases leased to the worker, when it asked for them (`ResultHeader::next`).
    #[serde(default)]
    pub next: Vec<Leased>,
}

/// Cases of one worker: handed back (`dpcap/release`) or still running (`dpcap/renew`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReleaseRequest {
    pub worker: String,
    pub case_ids: Vec<i64>,
}

/// Stored and sent time series: a magic tag, then the series' JSON compressed with zstd (a 600 s
/// sweep case at 1 Hz is 160 kB of JSON and about a quarter of it compressed; exact, unlike a
/// float cast). Series stored before this format are plain JSON and still read.
const SERIES_MAGIC: &[u8; 4] = b"DPZ1";
/// zstd's fast levels: the worker compresses each case once, the database keeps it for good.
const SERIES_LEVEL: i32 = 3;

pub fn encode_series(series: &TimeSeries) -> Result<Vec<u8>, std::io::Error> {
    let json = serde_json::to_vec(series)?;
    let mut bytes = SERIES_MAGIC.to_vec();
    bytes.extend(zstd::bulk::compress(&json, SERIES_LEVEL)?);
    Ok(bytes)
}

pub fn decode_series(bytes: &[u8]) -> Result<TimeSeries, String> {
    let json = match bytes.strip_prefix(SERIES_MAGIC) {
        Some(packed) => std::borrow::Cow::Owned(
            zstd::stream::decode_all(packed).map_err(|e| format!("stored series: {e}"))?,
        ),
        None => std::borrow::Cow::Borrowed(bytes),
    };
    serde_json::from_slice(&json).map_err(|e| format!("stored series: {e}"))
}

/// A result message: the JSON header, a newline, then the time-series blob (may be empty).
/// Compact JSON has no raw newline, so the first one ends the header.
pub fn encode_result(header: &ResultHeader, series: &[u8]) -> Result<Vec<u8>, serde_json::Error> {
    let mut bytes = serde_json::to_vec(header)?;
    bytes.push(b'\n');
    bytes.extend_from_slice(series);
    Ok(bytes)
}

/// Splits a result message into its header and series blob.
pub fn decode_result(bytes: &[u8]) -> Result<(ResultHeader, &[u8]), String> {
    let at = bytes
        .iter()
        .position(|b| *b == b'\n')
        .ok_or("result message without a header line")?;
    let header = serde_json::from_slice(&bytes[..at]).map_err(|e| format!("result header: {e}"))?;
    Ok((header, &bytes[at + 1..]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn result_messages_round_trip_with_any_series_bytes() {
        let header = ResultHeader {
            worker: "w".into(),
            case_id: 7,
            outcome: Outcome::Done {
                result: "{\"a\":\"line\\nbreak\"}".into(),
            },
            model_version: "m".into(),
            elapsed_s: 0.5,
            next: 1,
        };
        let series = b"{\"x\":[1]}\n\nrest";
        let bytes = encode_result(&header, series).unwrap();
        let (back, blob) = decode_result(&bytes).unwrap();
        assert_eq!(back, header);
        assert_eq!(blob, series);
    }

    #[test]
    fn series_survive_compression_bit_for_bit_and_plain_json_still_reads() {
        let series = TimeSeries {
            channels: vec!["t".into(), "x_m".into()],
            columns: vec![vec![0.0, 0.1, 0.2], vec![1.0 / 3.0, -2.5e-300, f64::MAX]],
        };
        let packed = encode_series(&series).unwrap();
        assert_eq!(decode_series(&packed).unwrap(), series);
        let plain = serde_json::to_vec(&series).unwrap();
        assert_eq!(decode_series(&plain).unwrap(), series);
        assert!(decode_series(b"DPZ1garbage").is_err());
    }

    #[test]
    fn tokens_name_their_worker() {
        assert_eq!(worker_of_token(&worker_token("abc")), Some("abc"));
        assert_eq!(worker_of_token("dpcap/lease"), None);
    }
}
