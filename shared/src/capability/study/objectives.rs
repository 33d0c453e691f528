//! A study's site objectives (issue 22): operability at a site (the workable share over a
//! hindcast's hours or a scatter diagram's cells, per condition at the best heading and per
//! fixed heading) and Level 2-Site (the limiting wind per direction with the site's relation of
//! wind to sea and current). Each variant's report is the summary a study compares, computed by
//! the site module's own functions: a variant equals `dpcap operability` / `dpcap site` on the
//! vessel with its values set by hand.

use serde::{Deserialize, Serialize};

use crate::capability::site::operability::{
    OperabilityOptions, Series, summarise, utilisation_table,
};
use crate::capability::site::scatter::{Cell, scatter_operability};
use crate::capability::site::site_limits::{Offsets, SiteRelation, SiteWorstCase, site_limits};
use crate::capability::site::utilisation::{SiteError, SiteModel, SiteOptions};
use crate::environment::level1_loads::SeaState;
use crate::vessel::Vessel;

/// The weather an operability objective judges every variant over (the same for all: it
/// travels once per job, in the work items' shared base).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum StudyWeather {
    /// A hindcast's steps as read (skipped ones null), with their months and times.
    Hindcast { series: Series },
    /// A scatter diagram's cells (a file's or a built-in site's).
    Scatter { cells: Vec<Cell> },
}

/// What an operability objective asks, as `dpcap operability` does (no weather windows or
/// sector: a study compares shares).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OperabilitySpec {
    pub site: SiteOptions,
    /// The vessel's headings, deg clockwise from north.
    pub headings_deg: Vec<f64>,
    /// Every redundancy group's loss and the worst case too.
    pub failures: bool,
    /// Workable where the utilisation is at most this.
    pub utilisation_limit: f64,
    pub weather: StudyWeather,
}

/// What a Level 2-Site objective asks, as `dpcap site` does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Level2SiteSpec {
    pub site: SiteOptions,
    /// The site's rows of wind, Hs, Tp and current (full scale, wind rising); null: Table 2-1.
    pub relation: Option<Vec<SeaState>>,
    pub offsets: Offsets,
    /// Where the wind comes from, deg clockwise from the bow.
    pub directions_deg: Vec<f64>,
    pub failures: bool,
}

impl Level2SiteSpec {
    /// The relation the rows make (Table 2-1 without rows); errors name `relation[k].field`.
    pub fn relation(&self) -> Result<SiteRelation, crate::base::validation::ValidationErrors> {
        match &self.relation {
            Some(rows) => SiteRelation::from_rows(rows),
            None => Ok(SiteRelation::table_2_1()),
        }
    }
}

/// One condition's workable share, 0 to 1: at the best heading each hour (or cell), and at each
/// fixed heading (the objective's `headings_deg`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ConditionShares {
    pub best_heading: f64,
    pub per_heading: Vec<f64>,
}

/// A redundancy group lost, and its shares.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct GroupShares {
    pub group: String,
    #[serde(flatten)]
    pub shares: ConditionShares,
}

/// A variant's operability: the shares `dpcap operability` reports, per condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct OperabilityObjective {
    pub intact: ConditionShares,
    /// Per redundancy group lost (with `failures`).
    pub failures: Vec<GroupShares>,
    /// Workable only where every single failure is (with `failures` on a vessel with groups).
    pub worst_case: Option<ConditionShares>,
}

impl OperabilityObjective {
    /// The study's figure and a share target's measure: the best-heading share in the worst case
    /// where there is one, else intact.
    pub fn share(&self) -> f64 {
        self.worst_case
            .as_ref()
            .unwrap_or(&self.intact)
            .best_heading
    }
}

/// A variant's limiting winds at the site per direction (m/s, full scale), as `dpcap site`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level2SiteObjective {
    /// The relation's strongest wind: a direction holding it reports it.
    pub strongest_wind_mps: f64,
    pub intact: Vec<f64>,
    pub worst_case: Option<SiteWorstCase>,
}

impl Level2SiteObjective {
    /// The case a study judges: the worst case's limits where there is one, else intact's.
    pub fn judged(&self) -> &[f64] {
        self.worst_case
            .as_ref()
            .map_or(&self.intact, |w| &w.limit_wind_mps)
    }

    /// The study's figure: the judged case's mean limiting wind over the directions, m/s.
    pub fn mean_mps(&self) -> Option<f64> {
        super::searches::mean(self.judged())
    }

    /// A wind target's measure: the judged case's least limiting wind, m/s.
    pub fn least_mps(&self) -> Option<f64> {
        self.judged().iter().copied().reduce(f64::min)
    }
}

/// The operability of `vessel` (a variant's): the hindcast's summary or the scatter's, as the
/// command computes it.
pub fn operability_of(
    vessel: &Vessel,
    spec: &OperabilitySpec,
) -> Result<OperabilityObjective, SiteError> {
    let model = SiteModel::new(vessel, spec.site)?;
    let (headings, limit) = (&spec.headings_deg, spec.utilisation_limit);
    Ok(match &spec.weather {
        StudyWeather::Hindcast { series } => {
            let table = utilisation_table(&model, series, headings, spec.failures)?;
            let options = OperabilityOptions {
                utilisation_limit: limit,
                window_hours: None,
                sector_deg: None,
            };
            let r = summarise(series, &table, &options);
            let mut fixed = vec![r.intact.workable_share.as_slice()];
            fixed.extend(r.failures.iter().map(|f| f.case.workable_share.as_slice()));
            fixed.extend(r.worst_case.iter().map(|w| w.workable_share.as_slice()));
            let groups = r.failures.iter().map(|f| f.group.clone()).collect();
            by_condition(groups, &fixed, &r.best_heading.shares())
        }
        StudyWeather::Scatter { cells } => {
            let r = scatter_operability(&model, cells, headings, spec.failures, limit)?;
            let fixed: Vec<&[f64]> = r.fixed_cases().into_iter().map(|(_, s)| s).collect();
            let groups = r.failures.iter().map(|f| f.group.clone()).collect();
            by_condition(groups, &fixed, &r.best_heading.shares())
        }
    })
}

/// The shares of the conditions as both reports list them: intact, each of `groups`, then the
/// worst case where the lists hold one more.
fn by_condition(groups: Vec<String>, fixed: &[&[f64]], best: &[f64]) -> OperabilityObjective {
    let at = |k: usize| ConditionShares {
        best_heading: best[k],
        per_heading: fixed[k].to_vec(),
    };
    let n = groups.len();
    OperabilityObjective {
        intact: at(0),
        worst_case: (fixed.len() > n + 1).then(|| at(n + 1)),
        failures: groups
            .into_iter()
            .enumerate()
            .map(|(k, group)| GroupShares {
                group,
                shares: at(k + 1),
            })
            .collect(),
    }
}

/// Why a site objective has no result: the model's error, or the relation's rows.
#[derive(Debug, thiserror::Error)]
pub enum SiteObjectiveError {
    #[error(transparent)]
    Site(#[from] SiteError),
    #[error("{0}")]
    Relation(crate::base::validation::ValidationErrors),
}

/// The limiting winds of `vessel` (a variant's) at the site, as `dpcap site` computes them.
pub fn level2_site_of(
    vessel: &Vessel,
    spec: &Level2SiteSpec,
) -> Result<Level2SiteObjective, SiteObjectiveError> {
    let relation = spec.relation().map_err(SiteObjectiveError::Relation)?;
    let model = SiteModel::new(vessel, spec.site)?;
    let r = site_limits(
        &model,
        &relation,
        spec.offsets,
        &spec.directions_deg,
        spec.failures,
    )?;
    Ok(Level2SiteObjective {
        strongest_wind_mps: r.strongest_wind_mps,
        intact: r.intact,
        worst_case: r.worst_case,
    })
}
