//! Limiting wind at a site (DNV-ST-0111's Level 2-Site with Level 1's loads): per direction the
//! wind (the site's own relation giving Hs, Tp and current at each wind) up to which the vessel
//! holds, with the waves and the current from their own offsets to the wind, and the external
//! forces; intact, per redundancy group lost and the worst case. The standard asks for plots and
//! tables here, no DP numbers.
//!
//! The relation is a table like Table 2-1's (wind, Hs, Tp, current per row, rising wind),
//! interpolated linearly in the wind (`table_2_1::sea_at_wind`); Table 2-1 itself at full scale
//! by default. The limit is found by bisection on the wind (to `RESOLUTION_MPS`), as Level 1's:
//! the design load grows with the wind. A direction that holds the relation's strongest wind
//! reports that wind; one that holds no wind at all reports 0.

use serde::Serialize;

use crate::base::validation::{Checker, ValidationErrors};
use crate::capability::site::hindcast::{HindcastError, missing_column, number_in, open_csv};
use crate::capability::site::utilisation::{SiteError, SiteModel};
use crate::capability::site::weather::{MAX_CURRENT_MPS, MAX_SEA, MAX_WIND_MPS, WeatherState};
use crate::environment::level1_loads::SeaState;
use crate::environment::table_2_1::{EnvironmentRow, sea_at_wind, table_2_1};

/// The resolution of a limiting wind, m/s (full scale).
pub const RESOLUTION_MPS: f64 = 0.005;

/// A site's relation between the wind and the sea and current, rows of rising wind (full scale).
#[derive(Debug, Clone, PartialEq)]
pub struct SiteRelation {
    rows: Vec<EnvironmentRow>,
}

impl SiteRelation {
    /// Table 2-1 at full scale (DP numbers 0 to 11).
    pub fn table_2_1() -> SiteRelation {
        SiteRelation {
            rows: table_2_1(1.0),
        }
    }

    /// A site's own rows (wind m/s, Hs m, Tp s, current m/s): at least two, wind rising, every
    /// value finite and within the weather's physical bounds, Tp > 0 where Hs > 0; errors name `relation[k].field`.
    pub fn from_rows(rows: &[SeaState]) -> Result<SiteRelation, ValidationErrors> {
        let mut c = Checker::new();
        if rows.len() < 2 {
            c.fail(
                "relation",
                format!("needs at least two rows, got {}", rows.len()),
            );
        }
        for (k, r) in rows.iter().enumerate() {
            c.at(&format!("relation[{k}]"), |c| {
                c.within("wind_mps", r.wind_mps, 0.0, MAX_WIND_MPS);
                c.within("hs_m", r.hs_m, 0.0, MAX_SEA);
                c.within("tp_s", r.tp_s, 0.0, MAX_SEA);
                c.within("current_mps", r.current_mps, 0.0, MAX_CURRENT_MPS);
                if r.hs_m > 0.0 && r.tp_s <= 0.0 {
                    c.fail("tp_s", "must be > 0 where hs_m > 0");
                }
                if k > 0 && r.wind_mps <= rows[k - 1].wind_mps {
                    c.fail("wind_mps", "must rise from row to row");
                }
            });
        }
        c.finish()?;
        Ok(SiteRelation {
            rows: rows
                .iter()
                .map(|&sea| EnvironmentRow { dp_number: 0, sea })
                .collect(),
        })
    }

    /// A site's rows from CSV: columns `wind_mps`, `hs_m`, `tp_s`, `current_mps` (lines
    /// starting with `#` are comments); errors name the line and the column, or the row and
    /// the field ([`SiteRelation::from_rows`]).
    pub fn read_csv(text: &[u8]) -> Result<SiteRelation, HindcastError> {
        let (mut reader, header) = open_csv(text)?;
        let column = |name: &str| {
            header
                .iter()
                .position(|h| h == name)
                .ok_or_else(|| missing_column(&header, name))
        };
        let at = [
            column("wind_mps")?,
            column("hs_m")?,
            column("tp_s")?,
            column("current_mps")?,
        ];
        let mut rows = vec![];
        for record in reader.records() {
            let record = record.map_err(|e| HindcastError::Format(e.to_string()))?;
            let v = |j: usize, hi: f64| number_in(&record, &header, at[j], (0.0, hi));
            rows.push(SeaState {
                wind_mps: v(0, MAX_WIND_MPS)?,
                hs_m: v(1, MAX_SEA)?,
                tp_s: v(2, MAX_SEA)?,
                current_mps: v(3, MAX_CURRENT_MPS)?,
            });
        }
        SiteRelation::from_rows(&rows).map_err(|e| HindcastError::Format(e.to_string()))
    }

    /// The rows (full scale), as [`SiteRelation::from_rows`] takes them.
    pub fn rows(&self) -> Vec<SeaState> {
        self.rows.iter().map(|r| r.sea).collect()
    }

    /// The sea and current at `wind_mps`.
    pub fn at(&self, wind_mps: f64) -> SeaState {
        sea_at_wind(&self.rows, wind_mps)
    }

    /// The strongest wind of the relation, m/s.
    pub fn strongest(&self) -> f64 {
        self.rows.last().map_or(0.0, |r| r.sea.wind_mps)
    }
}

/// Where the waves and the current come from, relative to the wind (deg, clockwise): 0 and 0 is
/// Level 1's collinear weather.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Offsets {
    pub waves_deg: f64,
    pub current_deg: f64,
}

/// The site's weather at wind `wind_mps` from `from_deg` (relative to the bow).
pub fn weather_at(
    relation: &SiteRelation,
    offsets: Offsets,
    from_deg: f64,
    wind_mps: f64,
) -> WeatherState {
    let sea = relation.at(wind_mps);
    WeatherState {
        wind_mps,
        wind_from: from_deg.to_radians(),
        hs_m: sea.hs_m,
        tp_s: sea.tp_s,
        waves_from: (from_deg + offsets.waves_deg).to_radians(),
        current_mps: sea.current_mps,
        current_from: (from_deg + offsets.current_deg).to_radians(),
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct SiteFailure {
    pub group: String,
    pub limit_wind_mps: Vec<f64>,
}

/// Per direction the lowest limit of the failure cases and its group.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct SiteWorstCase {
    pub limit_wind_mps: Vec<f64>,
    pub group: Vec<String>,
}

/// Limiting winds per direction (wind from, relative to the bow).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct SiteLimits {
    pub directions_deg: Vec<f64>,
    pub offsets: Offsets,
    /// The relation's strongest wind: a direction holding it reports it.
    pub strongest_wind_mps: f64,
    pub intact: Vec<f64>,
    pub failures: Vec<SiteFailure>,
    pub worst_case: Option<SiteWorstCase>,
}

/// The conventions every site-limits answer names.
pub const SITE_LIMITS_CONVENTIONS: &str = "directions: where the wind comes FROM, deg clockwise \
    from the bow; offsets: the waves' and the current's direction less the wind's";

impl SiteLimits {
    /// The cases: (name, limiting wind per direction), intact first, the worst case last.
    pub fn cases(&self) -> Vec<(String, &[f64])> {
        let mut cases = vec![("intact".to_string(), self.intact.as_slice())];
        cases.extend(
            self.failures
                .iter()
                .map(|f| (f.group.clone(), f.limit_wind_mps.as_slice())),
        );
        if let Some(w) = &self.worst_case {
            cases.push(("worst_case".into(), w.limit_wind_mps.as_slice()));
        }
        cases
    }
}

/// The limiting wind (m/s, full scale) of condition `case` with the wind from `from_deg`.
pub fn limit_wind(
    model: &SiteModel,
    case: usize,
    relation: &SiteRelation,
    offsets: Offsets,
    from_deg: f64,
) -> Result<f64, SiteError> {
    let holds = |v: f64| -> Result<bool, SiteError> {
        Ok(model.utilisation(case, &weather_at(relation, offsets, from_deg, v), 0.0)? <= 1.0)
    };
    let top = relation.strongest();
    if holds(top)? {
        return Ok(top);
    }
    let (mut lo, mut hi) = (0.0, top);
    while hi - lo > RESOLUTION_MPS {
        let mid = 0.5 * (lo + hi);
        if holds(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(lo)
}

/// Every direction's limit, intact and (with `failures`) per group lost, and the worst case.
pub fn site_limits(
    model: &SiteModel,
    relation: &SiteRelation,
    offsets: Offsets,
    directions_deg: &[f64],
    failures: bool,
) -> Result<SiteLimits, SiteError> {
    let count = if failures { model.cases.len() } else { 1 };
    let mut limits = vec![];
    for case in 0..count {
        limits.push(
            directions_deg
                .iter()
                .map(|&d| limit_wind(model, case, relation, offsets, d))
                .collect::<Result<Vec<f64>, _>>()?,
        );
    }
    let failures: Vec<SiteFailure> = (1..count)
        .map(|c| SiteFailure {
            group: model.cases[c].group.clone().unwrap_or_default(),
            limit_wind_mps: limits[c].clone(),
        })
        .collect();
    let worst_case = (!failures.is_empty()).then(|| {
        let mut w = SiteWorstCase {
            limit_wind_mps: vec![],
            group: vec![],
        };
        for k in 0..directions_deg.len() {
            // the first group of the lowest limit
            let f = failures.iter().fold(&failures[0], |a, b| {
                if b.limit_wind_mps[k] < a.limit_wind_mps[k] {
                    b
                } else {
                    a
                }
            });
            w.limit_wind_mps.push(f.limit_wind_mps[k]);
            w.group.push(f.group.clone());
        }
        w
    });
    Ok(SiteLimits {
        directions_deg: directions_deg.to_vec(),
        offsets,
        strongest_wind_mps: relation.strongest(),
        intact: limits.swap_remove(0),
        failures,
        worst_case,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_relation_must_rise_and_be_physical() {
        let row = |w: f64, hs: f64, tp: f64| SeaState {
            wind_mps: w,
            current_mps: 0.5,
            hs_m: hs,
            tp_s: tp,
        };
        assert!(SiteRelation::from_rows(&[row(0.0, 0.0, 0.0), row(10.0, 2.0, 7.0)]).is_ok());
        let e = SiteRelation::from_rows(&[row(10.0, 2.0, 7.0), row(5.0, 3.0, 0.0)])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("relation[1].wind_mps") && e.contains("relation[1].tp_s"),
            "{e}"
        );
        assert!(SiteRelation::from_rows(&[row(1.0, 0.1, 1.0)]).is_err());
    }
}
