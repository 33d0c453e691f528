//! A study as a flat table, one row per variant: its values by path, installed power and
//! thrust, status, and its objective's figures (for Level 1: the notation, A to D, and the mean
//! limiting wind over the directions intact and in the worst case). The CSV of `dpcap study` and of the API, and the
//! records their Parquet files are written from.

use serde_json::{Map, Value, json};

use super::searches::mean_limits;
use super::{StudyReport, Variant};
use crate::capability::static_capability::csv_field;

/// The objective's columns after the variant's own.
const LEVEL1_COLUMNS: [&str; 7] = [
    "notation",
    "A",
    "B",
    "C",
    "D",
    "intact_mean_limit_wind_mps",
    "worst_case_mean_limit_wind_mps",
];

/// One variant's row: every column present (null where the variant has no figure).
fn record(paths: &[String], v: &Variant) -> Map<String, Value> {
    let mut row = Map::new();
    for p in paths {
        row.insert(p.clone(), json!(v.values.get(p)));
    }
    row.insert("installed_power_kw".into(), json!(v.installed_power_kw));
    row.insert("installed_thrust_n".into(), json!(v.installed_thrust_n));
    row.insert("status".into(), json!(v.status));
    let l = v.level1.as_ref();
    let means = mean_limits(v);
    let figures = [
        json!(l.map(|l| &l.notation)),
        json!(l.map(|l| l.numbers.a)),
        json!(l.map(|l| l.numbers.b)),
        json!(l.and_then(|l| l.numbers.c)),
        json!(l.and_then(|l| l.numbers.d)),
        json!(means.map(|m| m.0)),
        json!(means.and_then(|m| m.1)),
    ];
    for (name, value) in LEVEL1_COLUMNS.iter().zip(figures) {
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
            .map(|v| Value::Object(record(&paths, v)))
            .collect()
    }

    /// The records as CSV: a header, then one row per variant (an empty cell where null).
    pub fn to_csv(&self) -> String {
        let paths = self.value_paths();
        let columns: Vec<String> = paths
            .iter()
            .cloned()
            .chain(["installed_power_kw", "installed_thrust_n", "status"].map(String::from))
            .chain(LEVEL1_COLUMNS.map(String::from))
            .collect();
        let mut csv = columns
            .iter()
            .map(|c| csv_field(c))
            .collect::<Vec<_>>()
            .join(",");
        csv.push('\n');
        for v in &self.variants {
            let row = record(&paths, v);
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
