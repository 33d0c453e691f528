//! A hindcast's text (CSV) into a regular weather [`Series`]: metocean-api's NORA3 column names
//! as they are (`time`, `wind_speed_10m`, `wind_direction_10m`, `hs`, `tp`, `thq`), or columns
//! named by the caller; a current from columns of the same file, a constant, or none.
//!
//! Checks, each naming the file's line and the column: times in ISO 8601 (UTC where no offset is
//! written), strictly increasing at one step; values finite numbers, speeds and Hs not negative,
//! directions within [0, 360], a positive Tp where Hs > 0. Missing values (empty, NaN, the
//! 99 / 999 / 9999 codes of buoy files) and gaps in the times are errors unless `skip_gaps`:
//! then each such step is kept as skipped, and counted.

use crate::capability::site::operability::Series;
use crate::capability::site::weather::WeatherState;

/// Where each quantity is read from.
#[derive(Debug, Clone, PartialEq)]
pub struct Columns {
    pub time: String,
    pub wind_speed: String,
    pub wind_direction: String,
    pub hs: String,
    pub tp: String,
    pub wave_direction: String,
    /// The current's speed and direction columns, if the file has them.
    pub current: Option<(String, String)>,
}

impl Columns {
    /// metocean-api's NORA3 names (the wind at 10 m, the total sea's Hs, Tp and mean direction).
    pub fn nora3() -> Columns {
        Columns {
            time: "time".into(),
            wind_speed: "wind_speed_10m".into(),
            wind_direction: "wind_direction_10m".into(),
            hs: "hs".into(),
            tp: "tp".into(),
            wave_direction: "thq".into(),
            current: None,
        }
    }
}

/// Whether a file's directions say where a load comes from or where it goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Convention {
    /// Meteorological: the direction it comes from (the default for every column).
    #[default]
    From,
    /// Oceanographic: the direction it goes to.
    Towards,
}

impl Convention {
    /// The FROM direction (deg) of a direction written in this convention.
    fn coming_from_deg(self, deg: f64) -> f64 {
        match self {
            Convention::From => deg,
            Convention::Towards => (deg + 180.0).rem_euclid(360.0),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ReadOptions {
    pub columns: Columns,
    pub wind_convention: Convention,
    pub wave_convention: Convention,
    pub current_convention: Convention,
    /// A current (m/s, FROM deg) for every step where the file has none.
    pub constant_current: Option<(f64, f64)>,
    pub skip_gaps: bool,
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions {
            columns: Columns::nora3(),
            wind_convention: Convention::From,
            wave_convention: Convention::From,
            current_convention: Convention::From,
            constant_current: None,
            skip_gaps: false,
        }
    }
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum HindcastError {
    #[error("line {line}, column '{column}': {reason}")]
    Value {
        line: u64,
        column: String,
        reason: String,
    },
    #[error("column '{column}' is not in the file (its columns: {found})")]
    MissingColumn { column: String, found: String },
    #[error("{0}")]
    Format(String),
}

/// One parsed line: its time (s since the epoch, UTC), month, ISO text and weather (`None` where
/// a value is missing and gaps are skipped).
struct Line {
    /// the file's line number
    line: u64,
    seconds: i64,
    month: u8,
    iso: String,
    weather: Option<WeatherState>,
}

/// Reads a CSV hindcast (lines starting with `#` are comments).
pub fn read_csv(text: &[u8], options: &ReadOptions) -> Result<Series, HindcastError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text);
    let header = reader
        .headers()
        .map_err(|e| HindcastError::Format(format!("the header: {e}")))?
        .clone();
    let index = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| HindcastError::MissingColumn {
                column: name.to_string(),
                found: header.iter().collect::<Vec<_>>().join(", "),
            })
    };
    let c = &options.columns;
    let at = ColumnIndex {
        time: index(&c.time)?,
        wind: (index(&c.wind_speed)?, index(&c.wind_direction)?),
        hs: index(&c.hs)?,
        tp: index(&c.tp)?,
        waves: index(&c.wave_direction)?,
        current: match &c.current {
            Some((speed, dir)) => Some((index(speed)?, index(dir)?)),
            None => None,
        },
    };
    let mut lines = vec![];
    for record in reader.records() {
        let record = record.map_err(|e| HindcastError::Format(e.to_string()))?;
        let line = record.position().map_or(0, |p| p.line());
        lines.push(parse_line(&record, line, &header, &at, options)?);
    }
    regular(lines, options.skip_gaps)
}

struct ColumnIndex {
    time: usize,
    wind: (usize, usize),
    hs: usize,
    tp: usize,
    waves: usize,
    current: Option<(usize, usize)>,
}

fn parse_line(
    record: &csv::StringRecord,
    line: u64,
    header: &csv::StringRecord,
    at: &ColumnIndex,
    options: &ReadOptions,
) -> Result<Line, HindcastError> {
    let fail = |k: usize, reason: String| HindcastError::Value {
        line,
        column: header.get(k).unwrap_or("?").to_string(),
        reason,
    };
    let raw = |k: usize| record.get(k).unwrap_or("");
    let (seconds, month, iso) = parse_time(raw(at.time)).map_err(|r| fail(at.time, r))?;
    // a value, None where missing; out-of-range values are errors even where gaps are skipped
    let value = |k: usize, range: (f64, f64)| -> Result<Option<f64>, HindcastError> {
        match number(raw(k)) {
            Value::Missing(_) if options.skip_gaps => Ok(None),
            Value::Missing(what) => Err(fail(
                k,
                format!("{what} (a missing value; skip such hours with --skip-gaps)"),
            )),
            Value::Bad(text) => Err(fail(k, format!("not a number: '{text}'"))),
            Value::Number(v) if v < range.0 || v > range.1 => Err(fail(
                k,
                format!("{v} is outside [{}, {}]", range.0, range.1),
            )),
            Value::Number(v) => Ok(Some(v)),
        }
    };
    const SPEED: (f64, f64) = (0.0, f64::MAX);
    const DIRECTION: (f64, f64) = (0.0, 360.0);
    let wind = (value(at.wind.0, SPEED)?, value(at.wind.1, DIRECTION)?);
    let (hs, tp) = (value(at.hs, SPEED)?, value(at.tp, SPEED)?);
    let waves = value(at.waves, DIRECTION)?;
    let current = match at.current {
        Some((s, d)) => (value(s, SPEED)?, value(d, DIRECTION)?),
        None => {
            let (speed, from) = options.constant_current.unwrap_or((0.0, 0.0));
            (Some(speed), Some(from))
        }
    };
    if let (Some(h), Some(t)) = (hs, tp)
        && h > 0.0
        && t <= 0.0
    {
        return Err(fail(
            at.tp,
            format!("must be > 0 where Hs is {h} m, got {t}"),
        ));
    }
    let weather = (|| {
        Some(WeatherState {
            wind_mps: wind.0?,
            wind_from: options.wind_convention.coming_from_deg(wind.1?).to_radians(),
            hs_m: hs?,
            tp_s: tp?,
            waves_from: options.wave_convention.coming_from_deg(waves?).to_radians(),
            current_mps: current.0?,
            current_from: options.current_convention.coming_from_deg(current.1?).to_radians(),
        })
    })();
    Ok(Line {
        line,
        seconds,
        month,
        iso,
        weather,
    })
}

enum Value<'a> {
    Number(f64),
    Missing(&'static str),
    Bad(&'a str),
}

/// The missing-value codes of buoy and hindcast files.
const MISSING_CODES: [f64; 5] = [99.0, 999.0, 9999.0, -999.0, -9999.0];

fn number(text: &str) -> Value<'_> {
    if text.is_empty() {
        return Value::Missing("empty");
    }
    match text.parse::<f64>() {
        Ok(v) if v.is_nan() => Value::Missing("NaN"),
        Ok(v) if MISSING_CODES.contains(&v) => Value::Missing("a missing-value code"),
        Ok(v) if v.is_finite() => Value::Number(v),
        Ok(_) => Value::Bad(text),
        Err(_) => Value::Bad(text),
    }
}

/// (seconds since the epoch, month, ISO text) of a UTC time: a civil time (taken as UTC) or
/// one with an offset or `Z`.
fn parse_time(text: &str) -> Result<(i64, u8, String), String> {
    let utc = jiff::tz::Offset::UTC;
    let civil = match text.parse::<jiff::civil::DateTime>() {
        Ok(civil) => civil,
        Err(_) => utc.to_datetime(
            text.parse::<jiff::Timestamp>()
                .map_err(|_| format!("not an ISO 8601 time: '{text}'"))?,
        ),
    };
    let seconds = utc
        .to_timestamp(civil)
        .map_err(|e| e.to_string())?
        .as_second();
    let iso = civil.strftime("%Y-%m-%dT%H:%M:%SZ").to_string();
    Ok((seconds, civil.month() as u8, iso))
}

/// The lines as a series of one step: gaps in the times filled with skipped steps where asked.
fn regular(lines: Vec<Line>, skip_gaps: bool) -> Result<Series, HindcastError> {
    let (Some(first), Some(second)) = (lines.first(), lines.get(1)) else {
        return Err(HindcastError::Format(
            "a series needs at least two lines of data".into(),
        ));
    };
    let step = second.seconds - first.seconds;
    let mut series = Series {
        weather: vec![],
        months: vec![],
        first_time: first.iso.clone(),
        last_time: lines.last().map_or(String::new(), |l| l.iso.clone()),
        step_h: step as f64 / 3600.0,
    };
    let mut previous: Option<i64> = None;
    for (k, l) in lines.iter().enumerate() {
        if let Some(p) = previous {
            let gap = l.seconds - p;
            if gap <= 0 {
                return Err(time_error(k, &lines, "times must increase".into()));
            }
            if gap % step != 0 || (gap != step && !skip_gaps) {
                return Err(time_error(
                    k,
                    &lines,
                    format!(
                        "{} h after the previous time, where the series steps by {} h{}",
                        gap as f64 / 3600.0,
                        series.step_h,
                        if gap % step == 0 {
                            " (skip gaps with --skip-gaps)"
                        } else {
                            ""
                        }
                    ),
                ));
            }
            // the missing steps: skipped, in the month of the step before
            for _ in 1..gap / step {
                series.weather.push(None);
                series.months.push(lines[k - 1].month);
            }
        }
        previous = Some(l.seconds);
        series.weather.push(l.weather);
        series.months.push(l.month);
    }
    Ok(series)
}

fn time_error(k: usize, lines: &[Line], reason: String) -> HindcastError {
    HindcastError::Value {
        line: lines[k].line,
        column: "time".into(),
        reason: format!("{} at {}", reason, lines[k].iso),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = "# a comment\ntime,wind_speed_10m,wind_direction_10m,hs,tp,thq\n";

    fn read(body: &str, skip: bool) -> Result<Series, HindcastError> {
        let options = ReadOptions {
            skip_gaps: skip,
            ..ReadOptions::default()
        };
        read_csv(format!("{HEAD}{body}").as_bytes(), &options)
    }

    #[test]
    fn reads_nora3_names_and_months() {
        let s = read(
            "2000-01-31 23:00:00,8.0,270,1.5,6.0,260\n2000-02-01 00:00:00,9.0,90.0,1.6,6.2,80\n",
            false,
        )
        .unwrap();
        assert_eq!(s.months, vec![1, 2]);
        assert_eq!(s.step_h, 1.0);
        assert_eq!(s.first_time, "2000-01-31T23:00:00Z");
        let w = s.weather[1].unwrap();
        assert!((w.wind_from - 90f64.to_radians()).abs() < 1e-12 && w.hs_m == 1.6);
    }

    #[test]
    fn missing_values_name_the_line_and_column_or_are_skipped() {
        let body = "2000-01-01 00:00,8,270,1.5,6,260\n2000-01-01 01:00,8,270,99,6,260\n2000-01-01 03:00,8,270,1.5,6,260\n";
        let e = read(body, false).unwrap_err();
        assert_eq!(
            e,
            HindcastError::Value {
                line: 4,
                column: "hs".into(),
                reason: "a missing-value code (a missing value; skip such hours with --skip-gaps)"
                    .into()
            }
        );
        let s = read(body, true).unwrap();
        // the 99 and the missing 02:00 are both skipped
        assert_eq!(s.weather.len(), 4);
        assert_eq!(s.skipped(), 2);
        let bad = read(
            "2000-01-01 00:00,8,370,1.5,6,260\n2000-01-01 01:00,8,2,1,6,2\n",
            true,
        );
        assert!(bad.unwrap_err().to_string().contains("wind_direction_10m"));
        let back = read(
            "2000-01-01 01:00,8,3,1,6,2\n2000-01-01 00:00,8,2,1,6,2\n",
            true,
        );
        assert!(
            back.unwrap_err()
                .to_string()
                .contains("times must increase")
        );
    }
}
