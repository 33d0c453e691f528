//! Operability from a scatter diagram: the probability of each (Hs, Tp or Tz) cell, with its wind
//! and current given or from the site relation, optionally by direction and month. The workable
//! probability at a heading is the sum of the workable cells' probabilities over the total; at
//! the best heading each cell takes the heading that needs least. A scatter diagram has no
//! persistence: it gives no weather windows (a time series does).
//!
//! Readings: a cell without a direction comes from 0 deg (north), so the headings are then
//! headings relative to the weather; wind, waves and current of a cell are collinear. A cell
//! without wind takes the site relation's wind for its Hs (Table 2-1 at full scale read
//! backwards: the wind of the rows between which its Hs lies, linearly; the last row's beyond
//! it), and its current at that wind. Tz becomes Tp = 1.4049 Tz (the standard's
//! Pierson-Moskowitz relation, [3.1.3.3]).

use serde::Serialize;

use crate::capability::site::hindcast::{HindcastError, missing_column, number_in, open_csv};
use crate::capability::site::operability::{CONVENTIONS, criterion, utilisation_rows, worst_of};
use crate::capability::site::utilisation::{SiteError, SiteModel};
use crate::capability::site::weather::{MAX_CURRENT_MPS, MAX_SEA, MAX_WIND_MPS, WeatherState};
use crate::environment::level1_loads::TP_OVER_TZ;
use crate::environment::table_2_1::{EnvironmentRow, sea_at_wind, table_2_1};

/// One cell: its sea, probability (any unit: occurrences or parts per thousand) and what it
/// says of wind, current, direction and month.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Cell {
    pub hs_m: f64,
    pub tp_s: f64,
    pub probability: f64,
    pub wind_mps: Option<f64>,
    pub current_mps: Option<f64>,
    /// Where the weather comes from, deg (nautical).
    pub from_deg: Option<f64>,
    /// 1 to 12.
    pub month: Option<u8>,
}

/// The site relation's wind (m/s) for a sea of Hs `hs_m`: Table 2-1's rows read backwards.
pub fn wind_for_hs(rows: &[EnvironmentRow], hs_m: f64) -> f64 {
    let Some(last) = rows.last() else { return 0.0 };
    if hs_m >= last.sea.hs_m {
        return last.sea.wind_mps;
    }
    let k = rows.partition_point(|r| r.sea.hs_m < hs_m);
    if k == 0 {
        return rows[0].sea.wind_mps;
    }
    let (lo, hi) = (&rows[k - 1].sea, &rows[k].sea);
    let t = (hs_m - lo.hs_m) / (hi.hs_m - lo.hs_m);
    lo.wind_mps + t * (hi.wind_mps - lo.wind_mps)
}

impl Cell {
    /// The cell's weather (full scale), its wind and current from the site relation where not
    /// given.
    pub fn weather(&self, rows: &[EnvironmentRow]) -> WeatherState {
        let wind = self
            .wind_mps
            .unwrap_or_else(|| wind_for_hs(rows, self.hs_m));
        let current = self
            .current_mps
            .unwrap_or_else(|| sea_at_wind(rows, wind).current_mps);
        let from = self.from_deg.unwrap_or(0.0).to_radians();
        WeatherState {
            wind_mps: wind,
            wind_from: from,
            hs_m: self.hs_m,
            tp_s: self.tp_s,
            waves_from: from,
            current_mps: current,
            current_from: from,
        }
    }
}

/// Reads a scatter diagram: columns `hs` and `tp` or `tz` and `probability` (or
/// `occurrences`), optionally `wind_speed`, `current_speed`, `direction` (FROM, deg) and `month`
/// (1 to 12); lines starting with `#` are comments. Errors name the line and the column.
pub fn read_scatter_csv(text: &[u8]) -> Result<Vec<Cell>, HindcastError> {
    let (mut reader, header) = open_csv(text)?;
    let find = |names: &[&str]| header.iter().position(|h| names.contains(&h));
    let missing = |what: &str| missing_column(&header, what);
    let hs = find(&["hs", "hs_m"]).ok_or_else(|| missing("hs"))?;
    let (period, is_tz) = match (find(&["tp", "tp_s"]), find(&["tz", "tz_s"])) {
        (Some(k), _) => (k, false),
        (None, Some(k)) => (k, true),
        (None, None) => return Err(missing("tp or tz")),
    };
    let probability =
        find(&["probability", "occurrences", "p"]).ok_or_else(|| missing("probability"))?;
    let wind = find(&["wind_speed", "wind_mps"]);
    let current = find(&["current_speed", "current_mps"]);
    let direction = find(&["direction", "direction_deg"]);
    let month = find(&["month"]);
    let mut cells = vec![];
    for record in reader.records() {
        let record = record.map_err(|e| HindcastError::Format(e.to_string()))?;
        let value = |k: usize, lo: f64, hi: f64| number_in(&record, &header, k, (lo, hi));
        let optional = |k: Option<usize>, lo: f64, hi: f64| k.map(|k| value(k, lo, hi)).transpose();
        let (h, t) = (value(hs, 0.0, MAX_SEA)?, value(period, 0.0, MAX_SEA)?);
        if h > 0.0 && t <= 0.0 {
            return Err(HindcastError::Value {
                line: record.position().map_or(0, |p| p.line()),
                column: header.get(period).unwrap_or("?").to_string(),
                reason: format!("must be > 0 where Hs is {h} m"),
            });
        }
        cells.push(Cell {
            hs_m: h,
            tp_s: if is_tz { TP_OVER_TZ * t } else { t },
            probability: value(probability, 0.0, f64::MAX)?,
            wind_mps: optional(wind, 0.0, MAX_WIND_MPS)?,
            current_mps: optional(current, 0.0, MAX_CURRENT_MPS)?,
            from_deg: optional(direction, 0.0, 360.0)?,
            month: optional(month, 1.0, 12.0)?.map(|m| m.round() as u8),
        });
    }
    if cells.iter().map(|c| c.probability).sum::<f64>() <= 0.0 {
        return Err(HindcastError::Format(
            "the cells' probabilities sum to nothing".into(),
        ));
    }
    Ok(cells)
}

/// One condition at fixed headings: the workable probability per heading.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ScatterCase {
    /// Per heading, 0 to 1.
    pub workable_share: Vec<f64>,
    /// Per heading, 12 monthly shares (null for a month without cells); null where the cells
    /// have no month.
    pub by_month: Option<Vec<Vec<Option<f64>>>>,
}

/// One condition at the best heading of each cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ScatterBest {
    pub workable_share: f64,
    pub by_month: Option<Vec<Option<f64>>>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ScatterFailure {
    pub group: String,
    #[serde(flatten)]
    pub case: ScatterCase,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ScatterBestFailure {
    pub group: String,
    #[serde(flatten)]
    pub case: ScatterBest,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ScatterBestHeading {
    pub intact: ScatterBest,
    pub failures: Vec<ScatterBestFailure>,
    pub worst_case: Option<ScatterBest>,
}

impl ScatterBestHeading {
    /// The workable share of each condition (intact, each group, the worst case).
    pub fn shares(&self) -> Vec<f64> {
        let mut v = vec![self.intact.workable_share];
        v.extend(self.failures.iter().map(|f| f.case.workable_share));
        v.extend(self.worst_case.iter().map(|w| w.workable_share));
        v
    }
}

impl ScatterOperability {
    /// The fixed-heading cases: (name, workable share per heading), intact first, the worst
    /// case last.
    pub fn fixed_cases(&self) -> Vec<(String, &[f64])> {
        let mut cases = vec![("intact".to_string(), self.intact.workable_share.as_slice())];
        cases.extend(
            self.failures
                .iter()
                .map(|f| (f.group.clone(), f.case.workable_share.as_slice())),
        );
        if let Some(w) = &self.worst_case {
            cases.push(("worst_case".into(), w.workable_share.as_slice()));
        }
        cases
    }
}

/// Operability over a scatter diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ScatterOperability {
    pub headings_deg: Vec<f64>,
    /// The cells' probabilities summed (the shares are over it).
    pub probability_total: f64,
    pub cells: usize,
    /// Always 0: a scatter diagram skips nothing (every operability answer has the field).
    pub skipped_hours: usize,
    pub utilisation_limit: f64,
    pub intact: ScatterCase,
    pub failures: Vec<ScatterFailure>,
    pub worst_case: Option<ScatterCase>,
    pub best_heading: ScatterBestHeading,
}

/// An answer over a scatter diagram: the vessel, the criterion, where the cells came from and
/// the result (the JSON of `dpcap operability --scatter` or `--site`, and of the service's
/// operability job on a site).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ScatterReport {
    pub vessel: String,
    pub edition: crate::thrust::Edition,
    pub dynamic_factor: f64,
    pub conventions: String,
    pub criterion: String,
    /// A built-in site's name, where the cells are one's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub site: Option<String>,
    /// Where the cells come from (a file name or a site's title), and the citation.
    pub source: Option<String>,
    pub credit: Option<String>,
    #[serde(flatten)]
    pub result: ScatterOperability,
}

/// Where a scatter's cells come from, as its answer names them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ScatterSource {
    pub site: Option<String>,
    pub source: Option<String>,
    pub credit: Option<String>,
}

impl ScatterReport {
    pub fn new(model: &SiteModel, from: ScatterSource, result: ScatterOperability) -> Self {
        let o = model.options();
        ScatterReport {
            vessel: model.vessel().name.clone(),
            edition: o.edition,
            dynamic_factor: o.dynamic_factor,
            conventions: CONVENTIONS.to_string(),
            criterion: criterion(model, result.utilisation_limit),
            site: from.site,
            source: from.source,
            credit: from.credit,
            result,
        }
    }

    /// One row per heading, then one for the best heading: each case's workable share.
    pub fn to_csv(&self) -> String {
        crate::capability::site::report::cases_csv(
            "heading_deg",
            &self.result.headings_deg,
            "_workable_share",
            &self.result.fixed_cases(),
            Some(&self.result.best_heading.shares()),
        )
    }
}

/// The cells' weather states (full scale), as a work item carries them.
pub fn scatter_weather(cells: &[Cell]) -> Vec<Option<WeatherState>> {
    let rows = table_2_1(1.0);
    cells.iter().map(|c| Some(c.weather(&rows))).collect()
}

/// The scatter's operability for every condition (the first only unless `failures`).
pub fn scatter_operability(
    model: &SiteModel,
    cells: &[Cell],
    headings_deg: &[f64],
    failures: bool,
    limit: f64,
) -> Result<ScatterOperability, SiteError> {
    let weather = scatter_weather(cells);
    let count = if failures { model.cases.len() } else { 1 };
    // per condition, cell-major as a series is step-major
    let utilisation = (0..count)
        .map(|case| utilisation_rows(model, case, &weather, headings_deg))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(scatter_summary(
        model,
        cells,
        headings_deg,
        &utilisation,
        limit,
    ))
}

/// The shares of computed utilisation: `utilisation[condition]` cell-major over `headings_deg`,
/// intact first, then the model's groups in order.
pub fn scatter_summary(
    model: &SiteModel,
    cells: &[Cell],
    headings_deg: &[f64],
    utilisation: &[Vec<f64>],
    limit: f64,
) -> ScatterOperability {
    let count = utilisation.len();
    let n = headings_deg.len();
    let worst = worst_of(utilisation[1..].iter().map(Vec::as_slice));
    let months = cells.iter().all(|c| c.month.is_some());
    let fixed = |u: &[f64]| ScatterCase {
        workable_share: (0..n)
            .map(|j| share(cells, |i| u[i * n + j] <= limit, |_| true))
            .collect(),
        by_month: months.then(|| {
            (0..n)
                .map(|j| monthly(cells, |i| u[i * n + j] <= limit))
                .collect()
        }),
    };
    let best = |u: &[f64]| {
        let ok = |i: usize| u[i * n..(i + 1) * n].iter().any(|&x| x <= limit);
        ScatterBest {
            workable_share: share(cells, ok, |_| true),
            by_month: months.then(|| monthly(cells, ok)),
        }
    };
    let groups: Vec<String> = (1..count)
        .map(|c| model.cases[c].group.clone().unwrap_or_default())
        .collect();
    ScatterOperability {
        headings_deg: headings_deg.to_vec(),
        probability_total: cells.iter().map(|c| c.probability).sum(),
        cells: cells.len(),
        skipped_hours: 0,
        utilisation_limit: limit,
        intact: fixed(&utilisation[0]),
        failures: groups
            .iter()
            .zip(&utilisation[1..])
            .map(|(g, u)| ScatterFailure {
                group: g.clone(),
                case: fixed(u),
            })
            .collect(),
        worst_case: worst.as_deref().map(fixed),
        best_heading: ScatterBestHeading {
            intact: best(&utilisation[0]),
            failures: groups
                .iter()
                .zip(&utilisation[1..])
                .map(|(g, u)| ScatterBestFailure {
                    group: g.clone(),
                    case: best(u),
                })
                .collect(),
            worst_case: worst.as_deref().map(best),
        },
    }
}

/// The probability of the cells that `within` admits and `ok` finds workable, over theirs.
fn share(cells: &[Cell], ok: impl Fn(usize) -> bool, within: impl Fn(&Cell) -> bool) -> f64 {
    let (mut good, mut all) = (0.0, 0.0);
    for (i, c) in cells.iter().enumerate().filter(|(_, c)| within(c)) {
        all += c.probability;
        if ok(i) {
            good += c.probability;
        }
    }
    if all > 0.0 { good / all } else { 0.0 }
}

fn monthly(cells: &[Cell], ok: impl Fn(usize) -> bool) -> Vec<Option<f64>> {
    (1..=12u8)
        .map(|m| {
            cells
                .iter()
                .any(|c| c.month == Some(m))
                .then(|| share(cells, &ok, |c| c.month == Some(m)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_site_relation_reads_table_2_1_backwards() {
        let rows = table_2_1(1.0);
        for r in &rows[1..] {
            assert!((wind_for_hs(&rows, r.sea.hs_m) - r.sea.wind_mps).abs() < 1e-9);
        }
        let mid = wind_for_hs(&rows, 0.5 * (rows[5].sea.hs_m + rows[6].sea.hs_m));
        assert!((mid - 0.5 * (rows[5].sea.wind_mps + rows[6].sea.wind_mps)).abs() < 1e-9);
        assert_eq!(wind_for_hs(&rows, 99.0), rows.last().unwrap().sea.wind_mps);
    }

    #[test]
    fn scatter_files_name_their_bad_line() {
        let text = b"# a scatter\nhs,tz,probability\n1.5,6.5,10\n2.5,x,5\n";
        let e = read_scatter_csv(text).unwrap_err().to_string();
        assert_eq!(e, "line 4, column 'tz': not a number: 'x'");
        let cells = read_scatter_csv(b"hs,tz,probability\n1.5,6.5,10\n").unwrap();
        assert!((cells[0].tp_s - 1.4049 * 6.5).abs() < 1e-12);
        assert!(read_scatter_csv(b"hs,tp,probability\n1.5,6.5,0\n").is_err());
    }
}
