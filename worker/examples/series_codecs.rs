//! Sizes and costs of time-series encodings for one paper-grid case (tug-model, 600 s, 1 Hz):
//! JSON + zstd (the first format), the binary columnar format of `protocol::encode_series`.
//! `cargo run --release -p dpcap-worker --example series_codecs`

use std::time::Instant;

use dpcap_shared::capability::dynamic_capability::{Case, CaseSettings, run_case_recorded};
use dpcap_shared::vessel::Vessel;
use dpcap_worker::protocol::{decode_series, encode_series};

fn main() {
    let vessel = Vessel::builtin("tug-model").expect("tug-model");
    let settings = CaseSettings::default();
    let case = Case {
        speed_kn: 6.0,
        direction_deg: 20.0,
        seed: 1,
    };
    let started = Instant::now();
    let (_, series) = run_case_recorded(&vessel, &settings, &case).expect("runs");
    let run_ms = started.elapsed().as_secs_f64() * 1e3;
    let n = series.channels.len() * series.len();
    println!(
        "case: {run_ms:.1} ms, {} channels x {} samples",
        series.channels.len(),
        series.len()
    );
    let json = serde_json::to_vec(&series).unwrap();
    let t = Instant::now();
    let reps = 50;
    let mut json_zstd = vec![];
    for _ in 0..reps {
        json_zstd = zstd::bulk::compress(&serde_json::to_vec(&series).unwrap(), 3).unwrap();
    }
    let json_ms = t.elapsed().as_secs_f64() * 1e3 / reps as f64;
    let t = Instant::now();
    let mut binary = vec![];
    for _ in 0..reps {
        binary = encode_series(&series).unwrap();
    }
    let bin_ms = t.elapsed().as_secs_f64() * 1e3 / reps as f64;
    let t = Instant::now();
    for _ in 0..reps {
        assert_eq!(decode_series(&binary).unwrap(), series);
    }
    let dec_ms = t.elapsed().as_secs_f64() * 1e3 / reps as f64;
    println!("raw f64: {} B", n * 8);
    println!(
        "JSON: {} B; JSON + zstd 3: {} B, {json_ms:.2} ms to encode",
        json.len(),
        json_zstd.len()
    );
    println!(
        "binary columnar: {} B, {bin_ms:.2} ms to encode, {dec_ms:.2} ms to decode",
        binary.len()
    );
}
