//! What a run gives: its station-keeping summary (the criteria's verdict, the largest and mean
//! deviations, the failure's transient) and its recorded time series, channel by channel.

use serde::{Deserialize, Serialize};

/// What a run sums up to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Summary {
    /// Station keeping: within the criteria for the whole run; other modes: true.
    pub passed: bool,
    /// Time of the first failure, s.
    pub failure_time_s: Option<f64>,
    /// Largest distance of midship from the setpoint (other modes: from the start), m.
    pub max_position_error_m: f64,
    pub max_heading_error_deg: f64,
    /// max over thrusters of |T| / T_max, averaged over the recorded samples and at its largest.
    pub mean_thrust_utilisation: f64,
    pub max_thrust_utilisation: f64,
    /// Simulated time, s (shorter than the duration when stopped at a failure).
    pub simulated_s: f64,
    /// Mean, standard deviation, minimum and maximum of the position deviation (distance from
    /// the setpoint, m) and of the heading deviation (signed, deg) over every step of the run
    /// (DNV-ST-0111 Level 3 reports them at the limit, [6.1.3.7]).
    #[serde(default)]
    pub statistics: Option<DeviationStatistics>,
    /// The failure transient, when the scenario loses a redundancy group.
    #[serde(default)]
    pub failure: Option<FailureOutcome>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct DeviationStatistics {
    pub position_m: Statistics,
    pub heading_deg: Statistics,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Statistics {
    pub mean: f64,
    pub std: f64,
    pub min: f64,
    pub max: f64,
}

/// Running sums of one signal.
#[derive(Debug, Clone, Copy)]
pub(super) struct Accumulator {
    pub(super) n: f64,
    pub(super) sum: f64,
    pub(super) sum_sq: f64,
    pub(super) min: f64,
    pub(super) max: f64,
}

impl Accumulator {
    pub(super) fn new() -> Accumulator {
        Accumulator {
            n: 0.0,
            sum: 0.0,
            sum_sq: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }

    pub(super) fn push(&mut self, x: f64) {
        self.n += 1.0;
        self.sum += x;
        self.sum_sq += x * x;
        self.min = self.min.min(x);
        self.max = self.max.max(x);
    }

    pub(super) fn statistics(&self) -> Option<Statistics> {
        (self.n > 0.0).then(|| {
            let mean = self.sum / self.n;
            Statistics {
                mean,
                std: (self.sum_sq / self.n - mean * mean).max(0.0).sqrt(),
                min: self.min,
                max: self.max,
            }
        })
    }
}

/// What a lost redundancy group did to the run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct FailureOutcome {
    pub group: String,
    /// When the group was lost, s.
    pub at_s: f64,
    /// The thrusters it took down.
    pub thrusters_lost: Vec<String>,
    /// Largest position deviation after the failure, m.
    pub max_position_error_m: f64,
    /// Largest |heading deviation| after the failure, deg.
    pub max_heading_error_deg: f64,
    /// Time from the failure until the vessel was last outside the criteria: 0 when it never
    /// left them, null when it was still outside them at the end (or the run has no criteria).
    pub recovery_time_s: Option<f64>,
}

/// Recorded channels, column by column.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct TimeSeries {
    pub channels: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl TimeSeries {
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.channels
            .iter()
            .position(|c| c == name)
            .map(|i| self.columns[i].as_slice())
    }

    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The channels as one JSON object of arrays.
    pub fn to_json(&self) -> serde_json::Value {
        let map = self
            .channels
            .iter()
            .zip(&self.columns)
            .map(|(c, v)| (c.clone(), serde_json::json!(v)))
            .collect::<serde_json::Map<_, _>>();
        serde_json::Value::Object(map)
    }

    /// CSV with a header row.
    pub fn to_csv(&self) -> String {
        let mut out = self.channels.join(",");
        out.push('\n');
        for row in 0..self.len() {
            let cells: Vec<String> = self.columns.iter().map(|c| c[row].to_string()).collect();
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Run {
    pub summary: Summary,
    pub series: TimeSeries,
}
