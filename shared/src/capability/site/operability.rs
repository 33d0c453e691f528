//! Operability over a weather time series (a hindcast): per heading policy and condition, the
//! share of hours the vessel keeps position (the design load's utilisation at most the limit)
//! by month and over the record, and weather windows of a required length.
//!
//! Policies: a fixed heading (each of the headings asked), the best heading each hour (the one
//! needing least of the thrusters, among all headings or those of a sector), per condition:
//! intact, each redundancy group lost, and the worst case (per hour and heading the highest
//! utilisation of the failure cases: workable only where every single failure is).
//!
//! Readings: an hour is workable when its utilisation is at most the limit; a skipped hour
//! (missing data the user asked to skip) is neither workable nor counted, and it breaks a weather
//! window. A window of N hours starts at hour t when t .. t + N - 1 are all workable; its share
//! is over the start times a window fits after; the wait from hour t is the time to the next
//! start (0 at one), infinite where none follows in the record, and its P50 / P90 are over every
//! hour, so they are null where more than half / a tenth of the hours never see a window.

use serde::Serialize;

use crate::base::validation::{Checker, ValidationErrors};
use crate::capability::site::utilisation::{SiteError, SiteModel, best_heading};
use crate::capability::site::weather::WeatherState;

/// A regular weather time series: one state per step (`None` where skipped), with each step's
/// month (1 to 12) and time.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct Series {
    pub weather: Vec<Option<WeatherState>>,
    pub months: Vec<u8>,
    /// ISO 8601 UTC of the first and the last step.
    pub first_time: String,
    pub last_time: String,
    /// The series' step, h.
    pub step_h: f64,
}

impl Series {
    pub fn skipped(&self) -> usize {
        self.weather.iter().filter(|w| w.is_none()).count()
    }

    /// Each step's time, s since the epoch (UTC), from the first time and the step.
    pub fn seconds(&self) -> Result<Vec<i64>, String> {
        let first = self
            .first_time
            .parse::<jiff::Timestamp>()
            .map_err(|e| format!("the series' first time '{}': {e}", self.first_time))?
            .as_second();
        let step = (self.step_h * 3600.0).round() as i64;
        Ok((0..self.weather.len() as i64)
            .map(|k| first + k * step)
            .collect())
    }

    /// Each step's time, ISO 8601 UTC.
    pub fn times(&self) -> Result<Vec<String>, String> {
        let utc = jiff::tz::Offset::UTC;
        self.seconds()?
            .into_iter()
            .map(|t| {
                jiff::Timestamp::from_second(t)
                    .map(|t| {
                        utc.to_datetime(t)
                            .strftime("%Y-%m-%dT%H:%M:%SZ")
                            .to_string()
                    })
                    .map_err(|e| e.to_string())
            })
            .collect()
    }
}

/// One condition's group (none: intact) and its utilisation, step-major.
pub type ConditionRows = (Option<String>, Vec<f64>);

/// The utilisation of every step and heading of a series, per condition of a [`SiteModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct UtilisationTable {
    pub headings_deg: Vec<f64>,
    /// Per condition (intact first): its group and the utilisation step-major (step k, heading j
    /// at k * headings + j), NaN at a skipped step.
    pub cases: Vec<ConditionRows>,
}

/// The utilisation of `weather`'s steps at every heading for condition `case`, step-major; NaN
/// where a step is skipped. A chunk of a series is a work item of its own.
pub fn utilisation_rows(
    model: &SiteModel,
    case: usize,
    weather: &[Option<WeatherState>],
    headings_deg: &[f64],
) -> Result<Vec<f64>, SiteError> {
    let mut rows = Vec::with_capacity(weather.len() * headings_deg.len());
    for w in weather {
        for &h in headings_deg {
            rows.push(match w {
                Some(w) => model.utilisation(case, w, h.to_radians())?,
                None => f64::NAN,
            });
        }
    }
    Ok(rows)
}

/// Utilisation rows as they travel in JSON, which has no NaN or infinity: `null` for a skipped
/// step, `f64::MAX` for a load whose direction no scale holds (above any limit).
pub fn rows_to_wire(rows: &[f64]) -> Vec<Option<f64>> {
    rows.iter()
        .map(|&u| match u {
            u if u.is_nan() => None,
            u if u.is_infinite() => Some(f64::MAX),
            u => Some(u),
        })
        .collect()
}

/// [`rows_to_wire`]'s rows back.
pub fn rows_from_wire(rows: &[Option<f64>]) -> Vec<f64> {
    rows.iter()
        .map(|u| match u {
            None => f64::NAN,
            Some(u) if *u == f64::MAX => f64::INFINITY,
            Some(u) => *u,
        })
        .collect()
}

/// [`utilisation_rows`] of the whole series for every condition (the first only unless
/// `failures`), on the calling thread.
pub fn utilisation_table(
    model: &SiteModel,
    series: &Series,
    headings_deg: &[f64],
    failures: bool,
) -> Result<UtilisationTable, SiteError> {
    let count = if failures { model.cases.len() } else { 1 };
    let cases = (0..count)
        .map(|k| {
            let rows = utilisation_rows(model, k, &series.weather, headings_deg)?;
            Ok((model.cases[k].group.clone(), rows))
        })
        .collect::<Result<_, SiteError>>()?;
    Ok(UtilisationTable {
        headings_deg: headings_deg.to_vec(),
        cases,
    })
}

#[derive(Debug, Clone, PartialEq)]
pub struct OperabilityOptions {
    /// The largest workable utilisation (1: the limit itself; an operator's guideline is often
    /// 0.8).
    pub utilisation_limit: f64,
    /// The weather window asked for, h.
    pub window_hours: Option<f64>,
    /// The headings (deg) the best-heading-in-a-sector policy chooses from: clockwise from the
    /// first to the second.
    pub sector_deg: Option<(f64, f64)>,
}

/// One condition at fixed headings: per heading of `headings_deg`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct CaseOperability {
    /// Share of the (not skipped) hours workable, 0 to 1, per heading.
    pub workable_share: Vec<f64>,
    /// Per heading, 12 monthly shares (January first), null for a month without data.
    pub by_month: Vec<Vec<Option<f64>>>,
    /// Weather windows per heading, when a window length was asked for.
    pub windows: Option<Windows>,
}

/// One condition at the best heading each hour.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct BestHeadingCase {
    pub workable_share: f64,
    pub by_month: Vec<Option<f64>>,
    /// The heading chosen per step (deg), null where skipped.
    pub heading_deg: Vec<Option<f64>>,
    pub windows: Option<Window>,
    /// The weather-window curve: windows of each of [`WINDOW_CURVE_HOURS`].
    pub window_curve: Vec<Window>,
}

/// The window lengths of the weather-window curve, h: an hour to three days, the spans of
/// marine operations from a lift to a pipelay.
pub const WINDOW_CURVE_HOURS: [f64; 10] = [1.0, 2.0, 3.0, 6.0, 12.0, 18.0, 24.0, 36.0, 48.0, 72.0];

/// Weather windows of one length, per heading.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Windows {
    pub duration_h: f64,
    pub start_share: Vec<f64>,
    pub p50_wait_h: Vec<Option<f64>>,
    pub p90_wait_h: Vec<Option<f64>>,
}

/// Weather windows of one length for one policy.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Window {
    pub duration_h: f64,
    /// Share of the start times a window fits after that begin one.
    pub start_share: f64,
    /// Median and 90th percentile of the wait for a window's start from any hour, h; null
    /// where that share of the hours never sees one.
    pub p50_wait_h: Option<f64>,
    pub p90_wait_h: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct FailureOperability {
    pub group: String,
    #[serde(flatten)]
    pub case: CaseOperability,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct BestHeadingFailure {
    pub group: String,
    #[serde(flatten)]
    pub case: BestHeadingCase,
}

/// The best-heading policy per condition.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct BestHeading {
    /// The headings it chose from (all, or a sector's).
    pub headings_deg: Vec<f64>,
    pub intact: BestHeadingCase,
    pub failures: Vec<BestHeadingFailure>,
    pub worst_case: Option<BestHeadingCase>,
}

/// What `summarise` finds; the command line and the API wrap it with the vessel and the source.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Operability {
    pub headings_deg: Vec<f64>,
    /// Steps used (not skipped).
    pub hours: usize,
    pub skipped_hours: usize,
    pub step_h: f64,
    pub first_time: String,
    pub last_time: String,
    pub utilisation_limit: f64,
    pub intact: CaseOperability,
    pub failures: Vec<FailureOperability>,
    pub worst_case: Option<CaseOperability>,
    pub best_heading: BestHeading,
    /// The best heading within `sector_deg`, when one was given.
    pub best_in_sector: Option<BestHeading>,
    pub sector_deg: Option<[f64; 2]>,
}

/// The shares, months and windows of a computed table.
pub fn summarise(
    series: &Series,
    table: &UtilisationTable,
    options: &OperabilityOptions,
) -> Operability {
    let limit = options.utilisation_limit;
    let headings = &table.headings_deg;
    let (intact, failures) = table
        .cases
        .split_first()
        .expect("the intact case is always there");
    let worst = worst_of(failures.iter().map(|(_, rows)| rows.as_slice()));
    let fixed = |rows: &[f64]| fixed_headings(series, headings.len(), rows, limit, options);
    let all: Vec<usize> = (0..headings.len()).collect();
    let best = |chosen: &[usize]| {
        let pick = |rows: &[f64]| best_case(series, headings, chosen, rows, limit, options);
        BestHeading {
            headings_deg: chosen.iter().map(|&j| headings[j]).collect(),
            intact: pick(&intact.1),
            failures: failures
                .iter()
                .map(|(group, rows)| BestHeadingFailure {
                    group: group.clone().unwrap_or_default(),
                    case: pick(rows),
                })
                .collect(),
            worst_case: worst.as_deref().map(pick),
        }
    };
    let sector: Option<Vec<usize>> = options.sector_deg.map(|(from, to)| {
        all.iter()
            .copied()
            .filter(|&j| in_sector(headings[j], from, to))
            .collect()
    });
    Operability {
        headings_deg: headings.clone(),
        hours: series.weather.len() - series.skipped(),
        skipped_hours: series.skipped(),
        step_h: series.step_h,
        first_time: series.first_time.clone(),
        last_time: series.last_time.clone(),
        utilisation_limit: limit,
        intact: fixed(&intact.1),
        failures: failures
            .iter()
            .map(|(group, rows)| FailureOperability {
                group: group.clone().unwrap_or_default(),
                case: fixed(rows),
            })
            .collect(),
        worst_case: worst.as_deref().map(fixed),
        best_heading: best(&all),
        best_in_sector: sector.as_deref().map(best),
        sector_deg: options.sector_deg.map(|(a, b)| [a, b]),
    }
}

/// Whether heading h (deg) lies clockwise from `from` to `to` (both included).
pub fn in_sector(h: f64, from: f64, to: f64) -> bool {
    let span = (to - from).rem_euclid(360.0);
    (h - from).rem_euclid(360.0) <= span + 1e-9
}

/// Per step and heading the highest utilisation of the failure cases (NaN where skipped); `None`
/// without failure cases.
pub(crate) fn worst_of<'a>(failures: impl Iterator<Item = &'a [f64]>) -> Option<Vec<f64>> {
    failures.fold(None, |worst: Option<Vec<f64>>, rows| {
        Some(match worst {
            None => rows.to_vec(),
            Some(w) => w
                .iter()
                .zip(rows)
                .map(|(a, b)| {
                    if a.is_nan() || b.is_nan() {
                        f64::NAN
                    } else {
                        a.max(*b)
                    }
                })
                .collect(),
        })
    })
}

/// Per step: `Some(workable)`, `None` where skipped.
type Flags = Vec<Option<bool>>;

fn fixed_headings(
    series: &Series,
    n: usize,
    rows: &[f64],
    limit: f64,
    options: &OperabilityOptions,
) -> CaseOperability {
    let flags: Vec<Flags> = (0..n)
        .map(|j| {
            rows.iter()
                .skip(j)
                .step_by(n)
                .map(|&u| workable(u, limit))
                .collect()
        })
        .collect();
    let windows = options.window_hours.map(|hours| {
        let each: Vec<Window> = flags
            .iter()
            .map(|f| window(f, hours, series.step_h))
            .collect();
        Windows {
            duration_h: hours,
            start_share: each.iter().map(|w| w.start_share).collect(),
            p50_wait_h: each.iter().map(|w| w.p50_wait_h).collect(),
            p90_wait_h: each.iter().map(|w| w.p90_wait_h).collect(),
        }
    });
    CaseOperability {
        workable_share: flags.iter().map(|f| share(f.iter())).collect(),
        by_month: flags.iter().map(|f| by_month(f, &series.months)).collect(),
        windows,
    }
}

fn best_case(
    series: &Series,
    headings: &[f64],
    chosen: &[usize],
    rows: &[f64],
    limit: f64,
    options: &OperabilityOptions,
) -> BestHeadingCase {
    let n = headings.len();
    let mut heading_deg = vec![];
    let mut flags = vec![];
    for step in rows.chunks(n) {
        // the first of the least utilised headings; none at a skipped step
        let best = best_heading(chosen.iter().map(|&j| (headings[j], step[j])));
        heading_deg.push(best.map(|(h, _)| h));
        flags.push(best.map(|(_, u)| u <= limit));
    }
    BestHeadingCase {
        workable_share: share(flags.iter()),
        by_month: by_month(&flags, &series.months),
        heading_deg,
        windows: options
            .window_hours
            .map(|h| window(&flags, h, series.step_h)),
        window_curve: WINDOW_CURVE_HOURS
            .iter()
            .map(|&h| window(&flags, h, series.step_h))
            .collect(),
    }
}

fn workable(u: f64, limit: f64) -> Option<bool> {
    (!u.is_nan()).then_some(u <= limit)
}

/// Workable share of the steps that are not skipped (0 where all are).
fn share<'a>(flags: impl Iterator<Item = &'a Option<bool>>) -> f64 {
    let (mut ok, mut all) = (0usize, 0usize);
    for f in flags.flatten() {
        all += 1;
        ok += usize::from(*f);
    }
    if all == 0 {
        0.0
    } else {
        ok as f64 / all as f64
    }
}

fn by_month(flags: &[Option<bool>], months: &[u8]) -> Vec<Option<f64>> {
    (1..=12u8)
        .map(|m| {
            let of_month: Vec<&Option<bool>> = flags
                .iter()
                .zip(months)
                .filter(|(f, month)| **month == m && f.is_some())
                .map(|(f, _)| f)
                .collect();
            (!of_month.is_empty()).then(|| share(of_month.into_iter()))
        })
        .collect()
}

/// Windows of `hours` h in steps of `step_h` h (see the module's readings).
pub fn window(flags: &[Option<bool>], hours: f64, step_h: f64) -> Window {
    let len = ((hours / step_h).ceil() as usize).max(1);
    let n = flags.len();
    // run[t]: workable steps in a row from t on
    let mut run = vec![0usize; n + 1];
    for t in (0..n).rev() {
        run[t] = if flags[t] == Some(true) {
            run[t + 1] + 1
        } else {
            0
        };
    }
    let starts: Vec<bool> = (0..n).map(|t| run[t] >= len).collect();
    let fits = (n + 1).saturating_sub(len);
    let start_share = if fits == 0 {
        0.0
    } else {
        starts[..fits].iter().filter(|&&s| s).count() as f64 / fits as f64
    };
    let mut waits = vec![f64::INFINITY; n];
    let mut next = f64::INFINITY;
    for t in (0..n).rev() {
        if starts[t] {
            next = t as f64;
        }
        waits[t] = (next - t as f64) * step_h;
    }
    waits.sort_by(f64::total_cmp);
    let quantile = |q: f64| {
        let k = ((q * n as f64).ceil() as usize).clamp(1, n.max(1)) - 1;
        waits.get(k).copied().filter(|w| w.is_finite())
    };
    Window {
        duration_h: hours,
        start_share,
        p50_wait_h: quantile(0.5),
        p90_wait_h: quantile(0.9),
    }
}

/// The most headings one question may ask (one per degree, twice over).
pub const MAX_HEADINGS: usize = 720;

/// What an operability question asks besides the vessel and the weather.
#[derive(Debug, Clone, PartialEq)]
pub struct OperabilityRequest {
    /// The vessel's headings, deg (nautical).
    pub headings_deg: Vec<f64>,
    /// Every redundancy group's loss and the worst case too.
    pub failures: bool,
    pub options: OperabilityOptions,
}

impl OperabilityRequest {
    /// Errors name the field: `headings_deg`, `utilisation_limit`, `window_hours`, `sector_deg`.
    pub fn check(&self) -> Result<(), ValidationErrors> {
        let mut c = Checker::new();
        let h = &self.headings_deg;
        if h.is_empty() || h.len() > MAX_HEADINGS {
            c.fail(
                "headings_deg",
                format!("must hold 1 to {MAX_HEADINGS} headings, got {}", h.len()),
            );
        }
        if let Some(bad) = h.iter().find(|v| !v.is_finite()) {
            c.fail("headings_deg", format!("must be finite numbers, got {bad}"));
        }
        let o = &self.options;
        c.positive_at_most("utilisation_limit", o.utilisation_limit, 10.0);
        if let Some(w) = o.window_hours {
            c.positive_at_most("window_hours", w, 24.0 * 366.0);
        }
        if let Some((a, b)) = o.sector_deg {
            c.finite("sector_deg", a);
            c.finite("sector_deg", b);
        }
        c.finish()
    }
}

/// The conventions every operability answer names.
pub const CONVENTIONS: &str = "headings: the vessel's heading, deg clockwise from north; \
    weather directions: where wind, waves and current come FROM, deg clockwise from north";

/// An operability answer: the vessel, the criterion, the data's source and the result.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct OperabilityReport {
    pub vessel: String,
    pub edition: crate::thrust::Edition,
    pub dynamic_factor: f64,
    pub conventions: String,
    /// How a state is judged.
    pub criterion: String,
    /// Where the weather comes from (a file name), and whom its data credits.
    pub source: Option<String>,
    pub credit: Option<String>,
    /// How the source's directions were read (each turned to FROM where it went TOWARDS).
    pub file_conventions: Option<crate::capability::site::hindcast::FileConventions>,
    #[serde(flatten)]
    pub result: Operability,
}

impl OperabilityReport {
    /// The fixed-heading cases: (name, case), intact first, the worst case last.
    pub fn fixed_cases(&self) -> Vec<(String, &CaseOperability)> {
        let mut cases = vec![("intact".to_string(), &self.result.intact)];
        cases.extend(
            self.result
                .failures
                .iter()
                .map(|f| (f.group.clone(), &f.case)),
        );
        if let Some(w) = &self.result.worst_case {
            cases.push(("worst_case".into(), w));
        }
        cases
    }

    /// One row per heading, then one for the best heading: each case's workable share.
    pub fn to_csv(&self) -> String {
        let cases: Vec<(String, &[f64])> = self
            .fixed_cases()
            .into_iter()
            .map(|(n, c)| (n, c.workable_share.as_slice()))
            .collect();
        crate::capability::site::report::cases_csv(
            "heading_deg",
            &self.result.headings_deg,
            "_workable_share",
            &cases,
            Some(&self.result.best_heading.shares()),
        )
    }
}

impl BestHeading {
    /// The workable share of each condition (intact, each group, the worst case).
    pub fn shares(&self) -> Vec<f64> {
        let mut v = vec![self.intact.workable_share];
        v.extend(self.failures.iter().map(|f| f.case.workable_share));
        v.extend(self.worst_case.iter().map(|w| w.workable_share));
        v
    }
}

/// How a weather state is judged, in words, for every operability answer.
pub fn criterion(model: &SiteModel, utilisation_limit: f64) -> String {
    let o = model.options();
    let loads = match &model.vessel().level2 {
        Some(l2) => format!(
            "Level 2 loads (the vessel's coefficients, {}; Level 1's formulas for any load \
             without a table)",
            l2.source
        ),
        None => "DNV-ST-0111 Level 1 loads".to_string(),
    };
    format!(
        "{loads} with each from its own direction, times {}, plus the external force, \
         against Level 1's thrust ({} edition): workable where the utilisation (1 / the \
         largest scale of the load balanced) is at most {}",
        o.dynamic_factor,
        o.edition.as_str(),
        utilisation_limit
    )
}

/// The whole answer from a computed table.
pub fn report(
    model: &SiteModel,
    series: &Series,
    table: &UtilisationTable,
    request: &OperabilityRequest,
    source: Option<String>,
    credit: Option<String>,
    file_conventions: Option<crate::capability::site::hindcast::FileConventions>,
) -> OperabilityReport {
    let o = model.options();
    OperabilityReport {
        vessel: model.vessel().name.clone(),
        edition: o.edition,
        dynamic_factor: o.dynamic_factor,
        conventions: CONVENTIONS.to_string(),
        criterion: criterion(model, request.options.utilisation_limit),
        source,
        credit,
        file_conventions,
        result: summarise(series, table, &request.options),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_count_runs_long_enough() {
        let f = |s: &str| -> Vec<Option<bool>> {
            s.chars()
                .map(|c| match c {
                    'y' => Some(true),
                    'n' => Some(false),
                    _ => None,
                })
                .collect()
        };
        // 3 h windows in yyyyn yy-yyy: starts at 0, 1 (yyy), and 8 (yyy after the gap)
        let w = window(&f("yyyynyy-yyy"), 3.0, 1.0);
        assert_eq!(w.start_share, 3.0 / 9.0);
        // waits 0 0 6 5 4 3 2 1 0 and never twice: the median is 3
        assert_eq!(w.p50_wait_h, Some(3.0));
        let never = window(&f("nnnn"), 2.0, 1.0);
        assert_eq!((never.start_share, never.p50_wait_h), (0.0, None));
        assert!(in_sector(355.0, 350.0, 10.0) && in_sector(5.0, 350.0, 10.0));
        assert!(!in_sector(20.0, 350.0, 10.0));
    }
}
