//! A study as a flat table, one row per variant: its values by path, installed power and
//! thrust, status, and its objective's figures. For Level 1 (and Level 3, under the same
//! columns): the notation, A to D, and the mean limiting wind over the directions intact and in
//! the worst case; for operability: the
//! best-heading workable share intact and in the worst case; for Level 2-Site: the mean and the
//! least limiting wind over the directions intact and in the worst case. The CSV of `dpcap
//! study` and of the API, and the records their Parquet files are written from.

use serde_json::{Map, Value, json};

use super::searches::{mean, mean_limits};
use super::{StudyReport, Variant};
use crate::capability::static_capability::csv_field;

/// Level 1's columns after the variant's own.
const LEVEL1_COLUMNS: [&str; 7] = [
    "notation",
    "A",
    "B",
    "C",
    "D",
    "intact_mean_limit_wind_mps",
    "worst_case_mean_limit_wind_mps",
];

/// Operability's columns.
const OPERABILITY_COLUMNS: [&str; 2] = [
    "intact_best_heading_workable_share",
    "worst_case_best_heading_workable_share",
];

/// Level 2-Site's columns.
const LEVEL2_SITE_COLUMNS: [&str; 4] = [
    "intact_mean_limit_wind_mps",
    "worst_case_mean_limit_wind_mps",
    "intact_least_limit_wind_mps",
    "worst_case_least_limit_wind_mps",
];

/// The objective's columns (by its name) and a variant's figures in them.
fn objective_columns(objective: &str) -> &'static [&'static str] {
    match objective {
        "operability" => &OPERABILITY_COLUMNS,
        "level2-site" => &LEVEL2_SITE_COLUMNS,
        _ => &LEVEL1_COLUMNS,
    }
}

fn figures(objective: &str, v: &Variant) -> Vec<Value> {
    let least = |w: &[f64]| w.iter().copied().reduce(f64::min);
    match objective {
        "operability" => {
            let o = v.operability.as_ref();
            vec![
                json!(o.map(|o| o.intact.best_heading)),
                json!(o.and_then(|o| o.worst_case.as_ref().map(|w| w.best_heading))),
            ]
        }
        "level2-site" => {
            let l = v.level2_site.as_ref();
            let worst = l.and_then(|l| l.worst_case.as_ref().map(|w| &w.limit_wind_mps));
            vec![
                json!(l.and_then(|l| mean(&l.intact))),
                json!(worst.and_then(|w| mean(w))),
                json!(l.and_then(|l| least(&l.intact))),
                json!(worst.and_then(|w| least(w))),
            ]
        }
        _ => {
            // Level 1's, or Level 3's under the same columns
            let l = v.numbers();
            let means = mean_limits(v);
            vec![
                json!(l.map(|l| l.0)),
                json!(l.map(|l| l.1.a)),
                json!(l.map(|l| l.1.b)),
                json!(l.and_then(|l| l.1.c)),
                json!(l.and_then(|l| l.1.d)),
                json!(means.map(|m| m.0)),
                json!(means.and_then(|m| m.1)),
            ]
        }
    }
}

/// One variant's row: every column present (null where the variant has no figure).
fn record(objective: &str, paths: &[String], v: &Variant) -> Map<String, Value> {
    let mut row = Map::new();
    for p in paths {
        row.insert(p.clone(), json!(v.values.get(p)));
    }
    row.insert("installed_power_kw".into(), json!(v.installed_power_kw));
    row.insert("installed_thrust_n".into(), json!(v.installed_thrust_n));
    row.insert("status".into(), json!(v.status));
    for (name, value) in objective_columns(objective)
        .iter()
        .zip(figures(objective, v))
    {
        row.insert((*name).into(), value);
    }
    row
}

impl StudyReport {
    /// The paths of the variants' values: the axes' then the links'.
    pub fn value_paths(&self) -> Vec<String> {
        let axes = self.axes.iter().map(|a| a.path.clone());
        axes.chain(self.links.iter().map(|l| l.path.clone()))
            .collect()
    }

    /// One record per variant, in the study's order, every record with every column.
    pub fn records(&self) -> Vec<Value> {
        let paths = self.value_paths();
        self.variants
            .iter()
            .map(|v| Value::Object(record(&self.objective, &paths, v)))
            .collect()
    }

    /// The records as CSV: a header, then one row per variant (an empty cell where null).
    pub fn to_csv(&self) -> String {
        let paths = self.value_paths();
        let columns: Vec<String> = paths
            .iter()
            .cloned()
            .chain(["installed_power_kw", "installed_thrust_n", "status"].map(String::from))
            .chain(
                objective_columns(&self.objective)
                    .iter()
                    .map(|c| c.to_string()),
            )
            .collect();
        let mut csv = columns
            .iter()
            .map(|c| csv_field(c))
            .collect::<Vec<_>>()
            .join(",");
        csv.push('\n');
        for v in &self.variants {
            let row = record(&self.objective, &paths, v);
            let cells: Vec<String> = columns
                .iter()
                .map(|c| match row.get(c) {
                    Some(Value::String(s)) => csv_field(s),
                    Some(Value::Null) | None => String::new(),
                    Some(other) => other.to_string(),
                })
                .collect();
            csv.push_str(&cells.join(","));
            csv.push('\n');
        }
        csv
    }
}
