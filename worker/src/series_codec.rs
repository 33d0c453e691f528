//! The stored and sent form of a time series: binary and columnar, exact to the bit.
//!
//! `DPB1`, then zstd over: the channel count and the sample count (u32 LE each), each channel's
//! name (u16 LE length, UTF-8), then the samples column by column, each value's bits XORed with
//! the previous sample of its channel and the whole block split into its eight byte planes.
//! The XOR zeroes the sign, exponent and leading mantissa bits a smooth channel keeps from one
//! sample to the next, and the byte planes put those zeros side by side for zstd. A 600 s paper
//! case at 1 Hz (41 channels x 601 samples) takes 138 kB, against 200 kB as JSON in zstd (the
//! earlier `DPZ1` format, still read, as is plain JSON): `cargo run --release -p dpcap-worker
//! --example series_codecs`.

use dpcap_shared::simulation::runner::TimeSeries;

const MAGIC: &[u8; 4] = b"DPB1";
/// The JSON-in-zstd format stored before `DPB1`.
const JSON_ZSTD_MAGIC: &[u8; 4] = b"DPZ1";
/// zstd's fast levels: higher ones gain about 1 % on these planes at several times the cost.
const LEVEL: i32 = 3;

pub fn encode_series(series: &TimeSeries) -> Result<Vec<u8>, std::io::Error> {
    let samples = series.len();
    let mut raw = Vec::with_capacity(8 + series.channels.len() * (16 + 8 * samples));
    raw.extend((series.channels.len() as u32).to_le_bytes());
    raw.extend((samples as u32).to_le_bytes());
    for name in &series.channels {
        let len = u16::try_from(name.len()).map_err(|_| invalid("channel name too long"))?;
        raw.extend(len.to_le_bytes());
        raw.extend(name.as_bytes());
    }
    if series.columns.iter().any(|c| c.len() != samples) {
        return Err(invalid("channels of different lengths"));
    }
    let xored: Vec<u64> = series.columns.iter().flat_map(|c| xor_delta(c)).collect();
    for plane in 0..8 {
        raw.extend(xored.iter().map(|bits| (bits >> (8 * plane)) as u8));
    }
    let mut bytes = MAGIC.to_vec();
    bytes.extend(zstd::bulk::compress(&raw, LEVEL)?);
    Ok(bytes)
}

pub fn decode_series(bytes: &[u8]) -> Result<TimeSeries, String> {
    if let Some(packed) = bytes.strip_prefix(MAGIC) {
        let raw = zstd::stream::decode_all(packed).map_err(|e| format!("stored series: {e}"))?;
        return decode_columns(&raw).ok_or_else(|| "stored series: truncated".to_string());
    }
    let json = match bytes.strip_prefix(JSON_ZSTD_MAGIC) {
        Some(packed) => std::borrow::Cow::Owned(
            zstd::stream::decode_all(packed).map_err(|e| format!("stored series: {e}"))?,
        ),
        None => std::borrow::Cow::Borrowed(bytes),
    };
    serde_json::from_slice(&json).map_err(|e| format!("stored series: {e}"))
}

fn invalid(why: &str) -> std::io::Error {
    std::io::Error::new(std::io::ErrorKind::InvalidInput, why)
}

fn xor_delta(column: &[f64]) -> impl Iterator<Item = u64> + '_ {
    let mut previous = 0u64;
    column.iter().map(move |v| {
        let bits = v.to_bits();
        let x = bits ^ previous;
        previous = bits;
        x
    })
}

/// The body after zstd; None where it is shorter than its counts say.
fn decode_columns(raw: &[u8]) -> Option<TimeSeries> {
    let mut at = 0usize;
    let mut take = |n: usize| {
        let slice = raw.get(at..at.checked_add(n)?)?;
        at += n;
        Some(slice)
    };
    let count = |b: &[u8]| u32::from_le_bytes(b.try_into().unwrap_or_default()) as usize;
    let channels = count(take(4)?);
    let samples = count(take(4)?);
    let mut names = Vec::with_capacity(channels.min(4096));
    for _ in 0..channels {
        let len = u16::from_le_bytes(take(2)?.try_into().ok()?) as usize;
        names.push(String::from_utf8(take(len)?.to_vec()).ok()?);
    }
    let values = channels.checked_mul(samples)?;
    let planes = take(values.checked_mul(8)?)?;
    let mut columns = Vec::with_capacity(channels);
    for c in 0..channels {
        let mut previous = 0u64;
        let column = (0..samples)
            .map(|s| {
                let i = c * samples + s;
                let x = (0..8).fold(0u64, |bits, p| {
                    bits | (u64::from(planes[p * values + i]) << (8 * p))
                });
                previous ^= x;
                f64::from_bits(previous)
            })
            .collect();
        columns.push(column);
    }
    Some(TimeSeries {
        channels: names,
        columns,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> TimeSeries {
        TimeSeries {
            channels: vec!["t_s".into(), "x_m".into(), "nan".into()],
            columns: vec![
                vec![0.0, 0.1, 0.2, 0.3],
                vec![1.0 / 3.0, -2.5e-300, f64::MAX, -0.0],
                vec![f64::NAN, f64::INFINITY, f64::MIN_POSITIVE, 5e-324],
            ],
        }
    }

    #[test]
    fn series_survive_bit_for_bit() {
        let series = sample();
        let back = decode_series(&encode_series(&series).unwrap()).unwrap();
        assert_eq!(back.channels, series.channels);
        for (a, b) in back.columns.iter().zip(&series.columns) {
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(a), bits(b));
        }
        let empty = TimeSeries {
            channels: vec![],
            columns: vec![],
        };
        assert_eq!(
            decode_series(&encode_series(&empty).unwrap()).unwrap(),
            empty
        );
    }

    #[test]
    fn earlier_formats_still_read_and_garbage_is_an_error() {
        let series = TimeSeries {
            channels: vec!["t_s".into()],
            columns: vec![vec![0.0, 1.5]],
        };
        let json = serde_json::to_vec(&series).unwrap();
        assert_eq!(decode_series(&json).unwrap(), series);
        let mut old = JSON_ZSTD_MAGIC.to_vec();
        old.extend(zstd::bulk::compress(&json, 3).unwrap());
        assert_eq!(decode_series(&old).unwrap(), series);
        assert!(decode_series(b"DPZ1garbage").is_err());
        assert!(decode_series(b"DPB1garbage").is_err());
        let mut truncated = MAGIC.to_vec();
        truncated.extend(zstd::bulk::compress(&[2, 0, 0, 0, 9, 0, 0, 0], 3).unwrap());
        assert!(decode_series(&truncated).is_err());
    }

    #[test]
    fn ragged_channels_are_refused() {
        let ragged = TimeSeries {
            channels: vec!["t_s".into(), "x_m".into()],
            columns: vec![vec![0.0, 1.0], vec![0.0]],
        };
        assert!(encode_series(&ragged).is_err());
    }
}
