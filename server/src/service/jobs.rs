//! Sweep job requests: parsing with field-named errors, planning into cases.

use dpcap_shared::Vessel;
use dpcap_shared::dynamic_capability::{Case, CaseSettings, grid_cases};
use dpcap_shared::scenario::Criteria;
use dpcap_shared::wire::CaseInput;
use serde::{Deserialize, Serialize};

use super::problem::Problem;

/// Largest number of cases one job may plan.
pub const MAX_CASES: usize = 100_000;

/// A list of values: `[a, b, c]` or `{"from", "to", "step"}`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Values {
    List(Vec<f64>),
    Range { from: f64, to: f64, step: f64 },
}

impl Values {
    fn expand(&self, field: &str) -> Result<Vec<f64>, Problem> {
        let values = match self {
            Values::List(v) => v.clone(),
            Values::Range { from, to, step } => {
                if !(from.is_finite() && to.is_finite() && step.is_finite()) {
                    return Err(Problem::field(
                        field,
                        "from, to and step must be finite numbers",
                    ));
                }
                if *step <= 0.0 {
                    return Err(Problem::field(
                        &format!("{field}.step"),
                        format!("must be > 0, got {step}"),
                    ));
                }
                if to < from {
                    return Err(Problem::field(
                        &format!("{field}.to"),
                        format!("must not be below from ({from}), got {to}"),
                    ));
                }
                let count = ((to - from) / step + 1e-9).floor() + 1.0;
                if count > MAX_CASES as f64 {
                    return Err(Problem::field(
                        field,
                        format!("expands to {count} values, more than {MAX_CASES}"),
                    ));
                }
                (0..count as usize)
                    .map(|i| from + i as f64 * step)
                    .collect()
            }
        };
        if values.is_empty() {
            return Err(Problem::field(field, "must hold at least one value"));
        }
        if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
            return Err(Problem::field(
                field,
                format!("must be finite numbers, got {bad}"),
            ));
        }
        Ok(values)
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepRequest {
    pub kind: String,
    pub vessel: String,
    #[serde(default)]
    pub revision: Option<i64>,
    pub speeds_kn: Values,
    pub directions_deg: Values,
    pub duration_s: f64,
    #[serde(default)]
    pub criteria: Option<Criteria>,
    #[serde(default)]
    pub adaptive: Option<f64>,
    #[serde(default)]
    pub seeds: Option<u64>,
    #[serde(default)]
    pub dt_s: Option<f64>,
}

/// A checked sweep: its grid and the settings every case runs with.
pub struct PlannedSweep {
    pub speeds_kn: Vec<f64>,
    pub directions_deg: Vec<f64>,
    pub settings: CaseSettings,
    pub cases: Vec<Case>,
}

pub fn plan(request: &SweepRequest) -> Result<PlannedSweep, Problem> {
    if request.kind != "sweep" {
        return Err(Problem::field(
            "kind",
            format!(
                "must be \"sweep\" (scenario jobs come later), got \"{}\"",
                request.kind
            ),
        ));
    }
    if request.adaptive.is_some() {
        return Err(Problem::field(
            "adaptive",
            "adaptive sweeps run with `dpcap sweep --adaptive`; the service runs grids so far",
        ));
    }
    let speeds_kn = request.speeds_kn.expand("speeds_kn")?;
    if let Some(bad) = speeds_kn.iter().find(|s| **s <= 0.0 || **s > 200.0) {
        return Err(Problem::field(
            "speeds_kn",
            format!("wind speeds must be in (0, 200] kn, got {bad}"),
        ));
    }
    let directions_deg = request.directions_deg.expand("directions_deg")?;
    let d = request.duration_s;
    if !(d.is_finite() && d > 0.0 && d <= 86_400.0) {
        return Err(Problem::field(
            "duration_s",
            format!("must be a number of seconds in (0, 86400], got {d}"),
        ));
    }
    let seeds = request.seeds.unwrap_or(1);
    if !(1..=100).contains(&seeds) {
        return Err(Problem::field(
            "seeds",
            format!("must be between 1 and 100, got {seeds}"),
        ));
    }
    let dt = request.dt_s.unwrap_or(0.02);
    if !(dt.is_finite() && (1e-4..=0.1).contains(&dt)) {
        return Err(Problem::field(
            "dt_s",
            format!("must be between 0.0001 and 0.1, got {dt}"),
        ));
    }
    let criteria = request.criteria.clone().unwrap_or_default();
    if !(criteria.max_position_error_loa.is_finite() && criteria.max_position_error_loa > 0.0) {
        return Err(Problem::field(
            "criteria.max_position_error_loa",
            format!("must be > 0, got {}", criteria.max_position_error_loa),
        ));
    }
    if !(criteria.max_heading_error_deg > 0.0 && criteria.max_heading_error_deg <= 180.0) {
        return Err(Problem::field(
            "criteria.max_heading_error_deg",
            format!(
                "must be in (0, 180], got {}",
                criteria.max_heading_error_deg
            ),
        ));
    }
    let total = speeds_kn.len() as f64 * directions_deg.len() as f64 * seeds as f64;
    if total > MAX_CASES as f64 {
        return Err(Problem::field(
            "speeds_kn",
            format!("the grid has {total} cases, more than the {MAX_CASES} allowed per job"),
        ));
    }
    let settings = CaseSettings {
        duration_s: d,
        dt_s: dt,
        criteria,
        ..CaseSettings::default()
    };
    let cases = grid_cases(&speeds_kn, &directions_deg, seeds);
    Ok(PlannedSweep {
        speeds_kn,
        directions_deg,
        settings,
        cases,
    })
}

/// The worker inputs of a planned sweep, as stored JSON.
pub fn case_inputs(vessel: &Vessel, planned: &PlannedSweep) -> Result<Vec<String>, Problem> {
    planned
        .cases
        .iter()
        .map(|case| {
            let input = CaseInput {
                vessel: vessel.clone(),
                settings: planned.settings.clone(),
                case: *case,
            };
            serde_json::to_string(&input).map_err(Problem::internal)
        })
        .collect()
}
