//! A hindcast's text (CSV) into a regular weather [`Series`]: metocean-api's NORA3 column names
//! as they are (`time`, `wind_speed_10m`, `wind_direction_10m`, `hs`, `tp`, `thq`), or columns
//! named by the caller; a current from columns of the same file, a constant, or none.
//!
//! Checks, each naming the file's line and the column: times in ISO 8601 (UTC where no offset is
//! written), strictly increasing at one step; values finite numbers, speeds and Hs not negative,
//! directions within [0, 360], a positive Tp where Hs > 0. Missing values (empty, NaN, the
//! 99 / 999 / 9999 codes of buoy files) and gaps in the times are errors unless `skip_gaps`:
//! then each such step is kept as skipped, and counted.

use crate::base::validation::FieldError;
use crate::capability::site::operability::Series;
use crate::capability::site::weather::{MAX_CURRENT_MPS, MAX_SEA, MAX_WIND_MPS, WeatherState};

/// Where each quantity is read from.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Columns {
    pub time: String,
    pub wind_speed: String,
    pub wind_direction: String,
    pub hs: String,
    pub tp: String,
    pub wave_direction: String,
    /// The current's speed and direction columns, if the file has them.
    #[cfg_attr(feature = "openapi", schema(value_type = Option<Vec<String>>, min_items = 2, max_items = 2))]
    pub current: Option<(String, String)>,
    /// The wind's eastward and northward components (m/s) instead of its speed and direction
    /// (ERA5's `u10`, `v10`): the direction they give is where the wind comes FROM.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "openapi", schema(value_type = Option<Vec<String>>, min_items = 2, max_items = 2))]
    pub wind_components: Option<(String, String)>,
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
            wind_components: None,
        }
    }

    /// metocean-api's ERA5 names (ECMWF's short names): Hs `swh`, Tp `pp1d`, the mean wave
    /// direction `mwd` (FROM), the wind as `wind_speed_10m` and `wind_direction_10m` where the
    /// file has them (its ERA5_ts product), else from the components `u10` and `v10`.
    pub fn era5(header: &[&str]) -> Columns {
        let has = |name: &str| header.contains(&name);
        Columns {
            hs: "swh".into(),
            tp: "pp1d".into(),
            wave_direction: "mwd".into(),
            wind_components: (!has("wind_speed_10m") && has("u10") && has("v10"))
                .then(|| ("u10".into(), "v10".into())),
            ..Columns::nora3()
        }
    }

    /// The names of the file's own product: ERA5's where its header has ERA5's wave columns and
    /// not NORA3's, else NORA3's.
    pub fn of_file(text: &[u8]) -> Columns {
        let Ok((_, header)) = open_csv(text) else {
            return Columns::nora3();
        };
        let names: Vec<&str> = header.iter().collect();
        if names.contains(&"swh") && names.contains(&"mwd") && !names.contains(&"hs") {
            Columns::era5(&names)
        } else {
            Columns::nora3()
        }
    }

    /// The keys [`Columns::with_names`] takes.
    pub const KEYS: &'static str = "time, wind_speed, wind_direction, hs, tp, wave_direction, \
        current_speed, current_direction";

    /// Names the columns of a `KEY=NAME,KEY=NAME` list (the command line's repeated `--column`
    /// and the API's `columns`); both current columns or neither.
    pub fn with_names<'a>(
        mut self,
        entries: impl IntoIterator<Item = &'a str>,
    ) -> Result<Columns, String> {
        let mut current = self
            .current
            .take()
            .map_or((None, None), |(s, d)| (Some(s), Some(d)));
        for entry in entries {
            let (key, name) = entry
                .split_once('=')
                .ok_or_else(|| format!("'{entry}' is not KEY=NAME"))?;
            let name = name.trim().to_string();
            match key.trim() {
                "time" => self.time = name,
                "wind_speed" => self.wind_speed = name,
                "wind_direction" => self.wind_direction = name,
                "hs" => self.hs = name,
                "tp" => self.tp = name,
                "wave_direction" => self.wave_direction = name,
                "current_speed" => current.0 = Some(name),
                "current_direction" => current.1 = Some(name),
                other => return Err(format!("unknown key '{other}' ({})", Columns::KEYS)),
            }
        }
        self.current = match current {
            (Some(s), Some(d)) => Some((s, d)),
            (None, None) => None,
            _ => return Err("name both current_speed and current_direction".into()),
        };
        Ok(self)
    }
}

/// Whether a file's directions say where a load comes from or where it goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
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

/// How a caller asks for a column's convention: as the file says (`auto`: FROM, unless its
/// comment lines name a product that writes towards, [`FileConventions::of`]), or either one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "lowercase")]
pub enum ConventionChoice {
    #[default]
    Auto,
    From,
    Towards,
}

impl ConventionChoice {
    /// The convention to read with, `file` being the file's own.
    pub fn or(self, file: Convention) -> Convention {
        match self {
            ConventionChoice::Auto => file,
            ConventionChoice::From => Convention::From,
            ConventionChoice::Towards => Convention::Towards,
        }
    }
}

impl std::str::FromStr for ConventionChoice {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        match text {
            "auto" => Ok(ConventionChoice::Auto),
            "from" => Ok(ConventionChoice::From),
            "towards" => Ok(ConventionChoice::Towards),
            other => Err(format!("'{other}' is not auto, from or towards")),
        }
    }
}

/// A constant current `SPEED,FROM` (m/s, deg), as the command line's `--current` and the
/// API's `current` give it.
pub fn parse_constant_current(text: &str) -> Result<(f64, f64), String> {
    let parts: Vec<Option<f64>> = text
        .split(',')
        .map(|p| p.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect();
    match parts[..] {
        [Some(speed), Some(from)] if (0.0..=MAX_CURRENT_MPS).contains(&speed) => Ok((speed, from)),
        _ => Err(format!(
            "'{text}' is not SPEED,FROM with SPEED in [0, {MAX_CURRENT_MPS}] m/s"
        )),
    }
}

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ReadOptions {
    pub columns: Columns,
    /// How the file's directions are written (see [`FileConventions::of`]).
    pub conventions: FileConventions,
    /// A current (m/s, FROM deg) for every step where the file has none.
    #[cfg_attr(feature = "openapi", schema(value_type = Option<Vec<f64>>, min_items = 2, max_items = 2))]
    pub constant_current: Option<(f64, f64)>,
    pub skip_gaps: bool,
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions {
            columns: Columns::nora3(),
            conventions: FileConventions::default(),
            constant_current: None,
            skip_gaps: false,
        }
    }
}

impl ReadOptions {
    /// The reading a caller asks for of the file `text`: columns by `KEY=NAME` entries over
    /// metocean-api's NORA3 names, each direction's convention (wind, waves, current) against
    /// the file's own, a constant current `SPEED,FROM` where the file has none. Errors name the
    /// field: `columns` or `current`.
    pub fn asked<'a>(
        text: &[u8],
        columns: impl IntoIterator<Item = &'a str>,
        [wind, waves, current]: [ConventionChoice; 3],
        constant_current: Option<&str>,
        skip_gaps: bool,
    ) -> Result<ReadOptions, FieldError> {
        let columns = Columns::of_file(text)
            .with_names(columns)
            .map_err(|e| FieldError::new("columns", e))?;
        let constant_current = constant_current
            .filter(|c| !c.trim().is_empty())
            .map(parse_constant_current)
            .transpose()
            .map_err(|e| FieldError::new("current", e))?;
        if constant_current.is_some() && columns.current.is_some() {
            return Err(FieldError::new(
                "current",
                "the file's current columns are named too; give one",
            ));
        }
        let file = FileConventions::of(text);
        Ok(ReadOptions {
            columns,
            conventions: FileConventions {
                wind: wind.or(file.wind),
                waves: waves.or(file.waves),
                current: current.or(file.current),
            },
            constant_current,
            skip_gaps,
        })
    }
}

/// How a file's wind, wave and current directions are written; every answer names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct FileConventions {
    pub wind: Convention,
    pub waves: Convention,
    pub current: Convention,
}

impl FileConventions {
    /// FROM for every column, except where the file's comment lines name a metocean-api
    /// product whose directions go TOWARDS (metocean-api's own convention table): its NORA3
    /// wave products (`NORA3_wave`, `NORA3_wave_sub`: `thq`, `Pdir`) and its NorKyst-800
    /// currents. Read from the file, so a user who exported one need not know it.
    pub fn of(text: &[u8]) -> FileConventions {
        let comments = comment_lines(text);
        let named = |what: &str| comments.iter().any(|l| l.contains(what));
        let mut c = FileConventions::default();
        if named("NORA3_wave") {
            c.waves = Convention::Towards;
        }
        if named("Norkyst") || named("NorKyst") {
            c.current = Convention::Towards;
        }
        c
    }
}

fn comment_lines(text: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(text)
        .lines()
        .take_while(|l| l.starts_with('#'))
        .map(str::to_string)
        .collect()
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum HindcastError {
    #[error("line {line}, column '{column}': {reason}")]
    Value {
        line: u64,
        column: String,
        reason: String,
    },
    /// A Parquet file's row (1: the first row of data).
    #[error("row {row}, column '{column}': {reason}")]
    Row {
        row: u64,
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

/// A CSV reader of `text` (lines starting with `#` are comments, cells trimmed) and its header:
/// the hindcast's, a scatter diagram's and a site relation's.
pub(crate) fn open_csv(
    text: &[u8],
) -> Result<(csv::Reader<&[u8]>, csv::StringRecord), HindcastError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text);
    let header = reader
        .headers()
        .map_err(|e| HindcastError::Format(format!("the header: {e}")))?
        .clone();
    Ok((reader, header))
}

/// The error of a column `column` the header lacks, listing those it has.
pub(crate) fn missing_column(header: &csv::StringRecord, column: &str) -> HindcastError {
    HindcastError::MissingColumn {
        column: column.to_string(),
        found: header.iter().collect::<Vec<_>>().join(", "),
    }
}

/// Cell `k` of a record as a number within [lo, hi]; errors name the line and the column.
pub(crate) fn number_in(
    record: &csv::StringRecord,
    header: &csv::StringRecord,
    k: usize,
    (lo, hi): (f64, f64),
) -> Result<f64, HindcastError> {
    let text = record.get(k).unwrap_or("");
    let fail = |reason: String| HindcastError::Value {
        line: record.position().map_or(0, |p| p.line()),
        column: header.get(k).unwrap_or("?").to_string(),
        reason,
    };
    let v: f64 = text
        .parse()
        .map_err(|_| fail(format!("not a number: '{text}'")))?;
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(fail(format!("{v} is outside [{lo}, {hi}]")))
    }
}

/// Reads a CSV hindcast (lines starting with `#` are comments).
pub fn read_csv(text: &[u8], options: &ReadOptions) -> Result<Series, HindcastError> {
    let (mut reader, header) = open_csv(text)?;
    let index = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| missing_column(&header, name))
    };
    let c = &options.columns;
    let at = ColumnIndex {
        time: index(&c.time)?,
        wind: match &c.wind_components {
            Some((u, v)) => Wind::Components(index(u)?, index(v)?),
            None => Wind::SpeedDirection(index(&c.wind_speed)?, index(&c.wind_direction)?),
        },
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

/// Where a line's wind is.
enum Wind {
    SpeedDirection(usize, usize),
    /// Eastward and northward components.
    Components(usize, usize),
}

struct ColumnIndex {
    time: usize,
    wind: Wind,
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
    // the bounds of `WeatherState::check`: physical values only
    const SPEED: (f64, f64) = (0.0, MAX_WIND_MPS);
    const SEA: (f64, f64) = (0.0, MAX_SEA);
    const CURRENT: (f64, f64) = (0.0, MAX_CURRENT_MPS);
    const DIRECTION: (f64, f64) = (0.0, 360.0);
    // a value, None where missing; out-of-range values are errors even where gaps are skipped
    let value = |k: usize, range: (f64, f64)| -> Result<Option<f64>, HindcastError> {
        match number(raw(k), range == DIRECTION) {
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
    // (speed, direction FROM in the file's convention)
    let wind = match at.wind {
        Wind::SpeedDirection(s, d) => (value(s, SPEED)?, value(d, DIRECTION)?),
        Wind::Components(u, v) => {
            let component = (-MAX_WIND_MPS, MAX_WIND_MPS);
            match (value(u, component)?, value(v, component)?) {
                (Some(u), Some(v)) => {
                    // the direction the wind comes FROM, clockwise from north
                    let from = (180.0 + u.atan2(v).to_degrees()).rem_euclid(360.0);
                    // components have no convention: undo the turn below that reads one
                    let from = options.conventions.wind.coming_from_deg(from);
                    (Some(u.hypot(v)), Some(from))
                }
                _ => (None, None),
            }
        }
    };
    let (hs, tp) = (value(at.hs, SEA)?, value(at.tp, SEA)?);
    let waves = value(at.waves, DIRECTION)?;
    let current = match at.current {
        Some((s, d)) => (value(s, CURRENT)?, value(d, DIRECTION)?),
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
            wind_from: options
                .conventions
                .wind
                .coming_from_deg(wind.1?)
                .to_radians(),
            hs_m: hs?,
            tp_s: tp?,
            waves_from: options
                .conventions
                .waves
                .coming_from_deg(waves?)
                .to_radians(),
            current_mps: current.0?,
            current_from: options
                .conventions
                .current
                .coming_from_deg(current.1?)
                .to_radians(),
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

/// The missing-value codes of buoy and hindcast files. 99 is one only where it cannot be a
/// value: a wind speed, Hs or Tp, not a direction.
const MISSING_CODES: [f64; 5] = [99.0, 999.0, 9999.0, -999.0, -9999.0];

fn number(text: &str, direction: bool) -> Value<'_> {
    if text.is_empty() {
        return Value::Missing("empty");
    }
    let code = |v: f64| MISSING_CODES.contains(&v) && !(direction && v == 99.0);
    match text.parse::<f64>() {
        Ok(v) if v.is_nan() => Value::Missing("NaN"),
        Ok(v) if code(v) => Value::Missing("a missing-value code"),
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

/// The month (1 to 12, UTC) of a time (s since the epoch).
fn month_of(seconds: i64) -> u8 {
    jiff::Timestamp::from_second(seconds)
        .map_or(1, |t| jiff::tz::Offset::UTC.to_datetime(t).month() as u8)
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
            // the missing steps: skipped, each in its own month
            for i in 1..gap / step {
                series.weather.push(None);
                series.months.push(month_of(p + i * step));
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

/// What reading a hindcast found: its steps, the skipped ones, its times and whom it credits.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct HindcastSummary {
    pub steps: usize,
    pub skipped: usize,
    pub step_h: f64,
    pub first_time: String,
    pub last_time: String,
    pub credit: Option<String>,
    pub conventions: FileConventions,
}

impl HindcastSummary {
    pub fn of(series: &Series, text: &[u8], reading: &ReadOptions) -> HindcastSummary {
        HindcastSummary {
            steps: series.weather.len(),
            skipped: series.skipped(),
            step_h: series.step_h,
            first_time: series.first_time.clone(),
            last_time: series.last_time.clone(),
            credit: credit(text),
            conventions: reading.conventions,
        }
    }
}

/// A current series of its own (another file: another place or other years), as velocity
/// components so that it interpolates across a turn of direction.
#[derive(Debug, Clone, PartialEq)]
pub struct CurrentSeries {
    seconds: Vec<i64>,
    /// The first and the last year it covers.
    years: (i16, i16),
    /// The water's velocity, m/s: east and north components (where it goes).
    east: Vec<f64>,
    north: Vec<f64>,
}

impl CurrentSeries {
    /// Reads `time`, `speed` (m/s) and `direction` (deg, in `convention`) columns of a CSV.
    pub fn read_csv(
        text: &[u8],
        (time, speed, direction): (&str, &str, &str),
        convention: Convention,
    ) -> Result<CurrentSeries, HindcastError> {
        let options = ReadOptions {
            // the series reader wants wind and wave columns: read the current through them
            columns: Columns {
                time: time.into(),
                wind_speed: speed.into(),
                wind_direction: direction.into(),
                hs: speed.into(),
                tp: speed.into(),
                wave_direction: direction.into(),
                current: None,
                wind_components: None,
            },
            conventions: FileConventions {
                wind: convention,
                ..FileConventions::default()
            },
            constant_current: None,
            skip_gaps: false,
        };
        let series = read_csv(text, &options)?;
        let seconds = series.seconds().map_err(HindcastError::Format)?;
        let year = |t: i64| {
            jiff::Timestamp::from_second(t)
                .map_or(1970, |t| jiff::tz::Offset::UTC.to_datetime(t).year())
        };
        let mut c = CurrentSeries {
            years: (year(seconds[0]), year(seconds[seconds.len() - 1])),
            seconds,
            east: vec![],
            north: vec![],
        };
        for w in &series.weather {
            let w = w.ok_or_else(|| HindcastError::Format("the current has gaps".into()))?;
            // it comes from wind_from: it goes the other way
            let (s, cs) = w.wind_from.sin_cos();
            c.east.push(-w.wind_mps * s);
            c.north.push(-w.wind_mps * cs);
        }
        Ok(c)
    }

    /// Speed (m/s) and FROM direction (rad) at time t (s), interpolated; `None` outside.
    fn at(&self, t: i64) -> Option<(f64, f64)> {
        let k = self.seconds.partition_point(|&s| s <= t);
        if k == 0 || (k == self.seconds.len() && t > self.seconds[k - 1]) {
            return None;
        }
        let (a, b) = (k - 1, k.min(self.seconds.len() - 1));
        let f = if a == b {
            0.0
        } else {
            (t - self.seconds[a]) as f64 / (self.seconds[b] - self.seconds[a]) as f64
        };
        let east = self.east[a] + f * (self.east[b] - self.east[a]);
        let north = self.north[a] + f * (self.north[b] - self.north[a]);
        Some((east.hypot(north), (-east).atan2(-north)))
    }

    /// The current at the same date and time of day as `t` (s) in the first of the series'
    /// years that has it (29 February as the 28th where that year has none).
    fn same_time_of_year(&self, t: i64) -> Option<(f64, f64)> {
        let utc = jiff::tz::Offset::UTC;
        let when = utc.to_datetime(jiff::Timestamp::from_second(t).ok()?);
        (self.years.0..=self.years.1).find_map(|year| {
            let day = if when.month() == 2 && when.day() == 29 {
                28
            } else {
                when.day()
            };
            let moved = jiff::civil::date(year, when.month(), day).to_datetime(when.time());
            self.at(utc.to_timestamp(moved).ok()?.as_second())
        })
    }
}

/// Gives every step of `series` the current of `current` at the same date and time of day (a
/// stand-in current from another place or years, for studies of a site without its own);
/// errors where a step's date is in none of the current's years.
pub fn with_stand_in_current(
    series: &mut Series,
    current: &CurrentSeries,
) -> Result<(), HindcastError> {
    let seconds = series.seconds().map_err(HindcastError::Format)?;
    for (w, &t) in series.weather.iter_mut().zip(&seconds) {
        let (speed, from) = current.same_time_of_year(t).ok_or_else(|| {
            HindcastError::Format(format!(
                "the current has no value at the date and time of {} in any of its years",
                utc_text(t)
            ))
        })?;
        if let Some(w) = w {
            w.current_mps = speed;
            w.current_from = from.rem_euclid(std::f64::consts::TAU);
        }
    }
    Ok(())
}

fn utc_text(t: i64) -> String {
    jiff::Timestamp::from_second(t).map_or(t.to_string(), |ts| ts.to_string())
}

/// Whom a file's data credits, read from its comment lines: MET Norway for its NORA3 and
/// NorKyst-800 hindcasts (their licence asks for the credit wherever results are shown).
pub fn credit(text: &[u8]) -> Option<String> {
    let comments = comment_lines(text);
    let named = |what: &str| comments.iter().any(|l| l.contains(what));
    if named("NORA3") {
        Some("MET Norway (NORA3 hindcast)".into())
    } else if named("Norkyst") || named("NorKyst") {
        Some("MET Norway (NorKyst-800)".into())
    } else if named("MET Norway") {
        Some("MET Norway".into())
    } else if named("ERA5") {
        Some(
            "Copernicus Climate Change Service (C3S): ERA5 reanalysis (Hersbach et al. 2020)"
                .into(),
        )
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn era5_names_read_as_they_are_and_its_wind_components_give_where_it_comes_from() {
        // metocean-api's ERA5 product: ECMWF's short names, the wind as components
        let text = "#ERA5;LONGITUDE:1.3000;LATITUDE:53.3000\n\
                    time,u10,v10,swh,pp1d,mwd\n\
                    2000-01-01 00:00:00,0.0,-10.0,2.0,8.0,10.0\n\
                    2000-01-01 01:00:00,-6.0,0.0,2.5,8.5,95.0\n";
        let options = ReadOptions::asked(
            text.as_bytes(),
            [],
            [ConventionChoice::Auto; 3],
            None,
            false,
        )
        .unwrap();
        assert_eq!(options.columns.hs, "swh");
        let series = read_csv(text.as_bytes(), &options).unwrap();
        let [a, b] = [0, 1].map(|k| series.weather[k].unwrap());
        // blowing south is from the north; blowing west is from the east
        assert!((a.wind_mps - 10.0).abs() < 1e-12 && a.wind_from.to_degrees().abs() < 1e-9);
        assert!((b.wind_mps - 6.0).abs() < 1e-12);
        assert!((b.wind_from.to_degrees() - 90.0).abs() < 1e-9);
        assert!((b.waves_from.to_degrees() - 95.0).abs() < 1e-9 && b.tp_s == 8.5);
        assert!(credit(text.as_bytes()).unwrap().contains("ERA5"));
        // its time-series product has the wind's speed but no peak period: the error says so
        let ts =
            "time,wind_speed_10m,wind_direction_10m,swh,mwp,mwd\n2000-01-01 00:00:00,5,10,1,6,20\n";
        let options =
            ReadOptions::asked(ts.as_bytes(), [], [ConventionChoice::Auto; 3], None, false)
                .unwrap();
        assert!(options.columns.wind_components.is_none());
        let e = read_csv(ts.as_bytes(), &options).unwrap_err().to_string();
        assert!(e.starts_with("column 'pp1d' is not in the file"), "{e}");
    }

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
        assert!((w.waves_from - 80f64.to_radians()).abs() < 1e-12);
    }

    #[test]
    fn a_stand_in_current_comes_from_the_same_time_of_another_year() {
        let current = "time,speed,dir\n2017-01-02 00:00,0.2,90\n2017-01-02 02:00,0.4,90\n2018-01-01 00:00,0.3,0\n2018-01-01 02:00,0.3,0\n";
        // a gap in the current is an error of its own: make it regular at 2 h
        assert!(
            CurrentSeries::read_csv(
                current.as_bytes(),
                ("time", "speed", "dir"),
                Convention::Towards
            )
            .is_err()
        );
        // 200 days from 2 January 2017, every 2 h, going east at 0.2 and 0.4 m/s in turn
        let mut rows = String::from("time,speed,dir\n");
        for h in (0..24 * 200).step_by(2) {
            let t =
                jiff::civil::date(2017, 1, 2).at(0, 0, 0, 0) + jiff::SignedDuration::from_hours(h);
            rows.push_str(&format!("{t},{},90\n", if h % 4 == 2 { 0.4 } else { 0.2 }));
        }
        let c = CurrentSeries::read_csv(
            rows.as_bytes(),
            ("time", "speed", "dir"),
            Convention::Towards,
        )
        .unwrap();
        let mut s = read(
            "2000-01-02 00:00,8,270,1,6,260\n2000-01-02 01:00,8,270,1,6,260\n",
            false,
        )
        .unwrap();
        with_stand_in_current(&mut s, &c).unwrap();
        let w = s.weather[1].unwrap();
        // halfway between 0.2 and 0.4 m/s, going east: coming from the west
        assert!((w.current_mps - 0.3).abs() < 1e-12);
        assert!((w.current_from.to_degrees() - 270.0).abs() < 1e-9);
        // 29 February reads the 28th
        let mut leap = read(
            "2000-02-29 00:00,8,270,1,6,260\n2000-02-29 01:00,8,270,1,6,260\n",
            false,
        )
        .unwrap();
        with_stand_in_current(&mut leap, &c).unwrap();
        // 1 January is in none of the current's days
        let mut jan1 = read(
            "2000-01-01 00:00,8,270,1,6,260\n2000-01-01 01:00,8,270,1,6,260\n",
            false,
        )
        .unwrap();
        let e = with_stand_in_current(&mut jan1, &c)
            .unwrap_err()
            .to_string();
        assert!(e.contains("2000-01-01T00:00:00Z"), "{e}");
    }

    #[test]
    fn metocean_api_nora3_waves_go_towards() {
        let text = b"#NORA3_wave_sub DATA. LONGITUDE:1.3358\n#NORA3_wind_sub DATA.\ntime,x\n";
        let c = FileConventions::of(text);
        assert_eq!(
            (c.wind, c.waves, c.current),
            (Convention::From, Convention::Towards, Convention::From)
        );
        assert_eq!(credit(text).as_deref(), Some("MET Norway (NORA3 hindcast)"));
        let options = ReadOptions {
            conventions: c,
            ..ReadOptions::default()
        };
        let body = "time,wind_speed_10m,wind_direction_10m,hs,tp,thq\n2000-01-01 00:00,8,230,1,5,50\n2000-01-01 01:00,8,230,1,5,350\n";
        let s = read_csv(body.as_bytes(), &options).unwrap();
        let from = |k: usize| s.weather[k].unwrap().waves_from.to_degrees();
        assert!((from(0) - 230.0).abs() < 1e-9 && (from(1) - 170.0).abs() < 1e-9);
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
        // a gap across midnight at a month's end: the skipped step is in the new month
        let across = "2000-01-31 23:00,8,270,1.5,6,260\n2000-02-01 01:00,8,270,1.5,6,260\n";
        let mut body2 = String::from("2000-01-31 22:00,8,270,1.5,6,260\n");
        body2.push_str(across);
        let s = read(&body2, true).unwrap();
        assert_eq!((s.skipped(), s.months), (1, vec![1, 1, 2, 2]));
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
