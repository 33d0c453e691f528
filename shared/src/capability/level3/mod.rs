//! DNV-ST-0111 Level 3 capability (2016 Section 6; DNV-ST-0111.md section 6): time-domain
//! station keeping in the Level 1 environment of Table 2-1, per direction, at zero speed.
//!
//! - A case is one 3 h run (Froude-scaled at model scale) at one mean wind speed from one
//!   direction, collinear with current and waves of Table 2-1 interpolated at that wind
//!   (`environment::table_2_1::sea_at_wind`). The wind gusts with a spectrum (NPD /
//!   ISO 19901-1 at full scale, the paper's Davenport at model scale), the waves add the
//!   slowly varying drift to the Level 1 mean drift (`environment/slow_drift.rs`), and the current is
//!   constant. Each case starts balanced, that is with DP in operation.
//! - It passes when the position stays within 5 m (Froude-scaled) of the set-point and the
//!   heading within 3 deg over the whole run [6.1.4.1]. A wind passes when every one of the
//!   seeds (at least 3, [6.1.3.6]) passes: the worst realisation decides.
//! - Per direction, the search steps the DP number from a start guess until a number fails
//!   and the one below passes. It then bisects the limiting wind between the two rows' winds to
//!   `resolution_mps`. A row's wind passing means the number is held.
//! - Failures: the same runs with a redundancy group lost at `failure_at_s`, a failure
//!   transient. The worst case per direction, and DP capability-L3(A, B, C, D) as Level 1's
//!   notation.
//!
//! What the model leaves out: first-order wave-frequency motion. Level 3 judges the
//! low-frequency position, and a DP system filters out the wave-frequency motion and does not
//! counteract it. Running the cases is left to the caller (`run`), as for the dynamic polar.

use serde::{Deserialize, Serialize};

use crate::base::units::mps_to_knots;
use crate::base::validation::{Checker, ValidationErrors};
use crate::capability::level1::capability::{WorstCase, combined_worst_case};
use crate::capability::static_capability::csv_field;
use crate::environment::gust::{GustSpec, Spectrum};
use crate::environment::slow_drift::SlowDriftSpec;
use crate::environment::table_2_1::{EnvironmentRow, notation, sea_at_wind, table_2_1};
use crate::environment::wave_spectrum::WaveSpectrum;
use crate::simulation::runner::{
    DeviationStatistics, FailureOutcome, SimulationError, TimeSeries, simulate,
};
use crate::simulation::scenario::{
    Criteria, CurrentSpec, EnvironmentSpec, FailureSpec, InitialState, Mode, Scenario,
    ThrusterStart, WaveSpec, WindSpec,
};
use crate::vessel::Vessel;

mod cases;
mod report;
mod search;

pub use cases::*;
pub use report::*;
pub use search::*;

/// Level 3's limits at full scale [6.1.4.1].
pub const POSITION_LIMIT_M: f64 = 5.0;
pub const HEADING_LIMIT_DEG: f64 = 3.0;
/// Simulated time per case at full scale [6.1.3.4], s.
pub const DURATION_S: f64 = 10_800.0;
/// Integration step at full scale, s: a 5 Hz DP controller; the limits agree with those at half
/// of it (`shared/tests/level3.rs`).
pub const DT_S: f64 = 0.2;
/// Realisations per direction the standard asks for [6.1.3.6].
pub const MIN_SEEDS: u64 = 3;

/// How a Level 3 study runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Level3Options {
    /// Environmental directions (from, clockwise from the bow), deg; absent: 0 to 350 by 10.
    #[serde(default = "every_ten_degrees")]
    pub directions_deg: Vec<f64>,
    /// Realisations per wind speed (the standard: at least 3).
    #[serde(default = "min_seeds")]
    pub seeds: u64,
    /// Simulated time per case, s; absent: 3 h Froude-scaled.
    #[serde(default)]
    pub duration_s: Option<f64>,
    /// Integration step, s; absent: 0.2 s Froude-scaled (0.02 s for the tug).
    #[serde(default)]
    pub dt_s: Option<f64>,
    /// Also run one case per redundancy group lost.
    #[serde(default)]
    pub failures: bool,
    /// When the group is lost, s; absent: 600 s Froude-scaled, after DP has settled.
    #[serde(default)]
    pub failure_at_s: Option<f64>,
    /// Gusts on the mean wind (off: constant wind).
    #[serde(default = "yes")]
    pub gusts: bool,
    /// Slowly varying wave drift on the mean drift (off: the mean drift only).
    #[serde(default = "yes")]
    pub slow_drift: bool,
    /// Wind spectrum; absent: NPD at full scale, the paper's Davenport at model scale.
    #[serde(default)]
    pub wind_spectrum: Option<Spectrum>,
    #[serde(default = "default_wave_spectrum")]
    pub wave_spectrum: WaveSpectrum,
    /// Bisection resolution of the limiting wind, m/s (full scale; Froude-scaled).
    #[serde(default = "default_resolution")]
    pub resolution_mps: f64,
    /// Position and heading measurement noise and delay (seeded per case); absent: none.
    #[serde(default)]
    pub sensors: Option<crate::control::sensors::SensorSpec>,
}

fn yes() -> bool {
    true
}
fn min_seeds() -> u64 {
    MIN_SEEDS
}
fn every_ten_degrees() -> Vec<f64> {
    (0..36).map(|i| f64::from(i) * 10.0).collect()
}
fn default_wave_spectrum() -> WaveSpectrum {
    WaveSpectrum::PiersonMoskowitz
}
fn default_resolution() -> f64 {
    0.1
}

impl Default for Level3Options {
    fn default() -> Self {
        Level3Options {
            directions_deg: every_ten_degrees(),
            seeds: MIN_SEEDS,
            duration_s: None,
            dt_s: None,
            failures: false,
            failure_at_s: None,
            gusts: true,
            slow_drift: true,
            wind_spectrum: None,
            wave_spectrum: default_wave_spectrum(),
            resolution_mps: default_resolution(),
            sensors: None,
        }
    }
}

/// One Level 3 run: a mean wind speed (m/s) from a direction (deg), a seed, and the redundancy
/// group lost (none: intact).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3Case {
    pub direction_deg: f64,
    pub wind_mps: f64,
    pub seed: u64,
    #[serde(default)]
    pub group: Option<String>,
}

/// One run's outcome.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3CaseResult {
    pub case: Level3Case,
    pub passed: bool,
    pub max_position_error_m: f64,
    pub max_heading_error_deg: f64,
    pub statistics: Option<DeviationStatistics>,
    pub failure: Option<FailureOutcome>,
    pub simulated_s: f64,
}

/// The options' values at the vessel's scale.
#[derive(Debug, Clone)]
pub struct Resolved {
    pub duration_s: f64,
    pub dt_s: f64,
    pub failure_at_s: f64,
    pub resolution_mps: f64,
    pub position_limit_m: f64,
    pub wind_spectrum: Spectrum,
    pub rows: Vec<EnvironmentRow>,
}

/// Most directions one study may have (one per degree).
pub const MAX_DIRECTIONS: usize = 360;
/// Coarsest bisection resolution, m/s (full scale).
pub const MAX_RESOLUTION_MPS: f64 = 5.0;

impl Level3Options {
    /// Every limit at the vessel's scale, each error naming its field as the API spells it.
    pub fn validate(&self, vessel: &Vessel) -> Result<(), ValidationErrors> {
        let mut c = Checker::new();
        let max_seeds = crate::capability::dynamic_capability::MAX_SEEDS;
        if !(1..=max_seeds).contains(&self.seeds) {
            c.fail(
                "seeds",
                format!(
                    "must be between 1 and {max_seeds} (DNV-ST-0111 asks for at least {MIN_SEEDS}), got {}",
                    self.seeds
                ),
            );
        }
        crate::base::validation::check_directions(&mut c, &self.directions_deg);
        if self.directions_deg.len() > MAX_DIRECTIONS {
            c.fail(
                "directions_deg",
                format!(
                    "at most {MAX_DIRECTIONS} directions, got {}",
                    self.directions_deg.len()
                ),
            );
        }
        let r = self.resolve(vessel);
        crate::simulation::scenario::check_duration_and_step(&mut c, r.duration_s, r.dt_s);
        if self.failures && r.duration_s.is_finite() {
            let field = if self.failure_at_s.is_some() {
                "failure_at_s"
            } else {
                "duration_s"
            };
            // as a scenario's failure: at most the run's end (then it never happens)
            if !(r.failure_at_s >= 0.0 && r.failure_at_s <= r.duration_s) {
                c.fail(
                    field,
                    format!(
                        "the failure at {} s must fall within the run of {} s",
                        r.failure_at_s, r.duration_s
                    ),
                );
            }
        }
        c.positive_at_most("resolution_mps", self.resolution_mps, MAX_RESOLUTION_MPS);
        if let Some(s) = &self.sensors {
            c.at("sensors", |c| s.check(c));
        }
        if let Some(s) = &self.wind_spectrum {
            c.at("wind_spectrum", |c| s.check(c));
        }
        c.finish()
    }

    /// Durations, limits and the table brought to the vessel's Froude scale lambda.
    pub fn resolve(&self, vessel: &Vessel) -> Resolved {
        let lambda = vessel.froude_scale;
        let time = lambda.sqrt();
        Resolved {
            duration_s: self.duration_s.unwrap_or(DURATION_S / time),
            dt_s: self
                .dt_s
                .unwrap_or((DT_S / time).clamp(0.02, crate::simulation::scenario::MAX_DT_S)),
            failure_at_s: self.failure_at_s.unwrap_or(600.0 / time),
            resolution_mps: self.resolution_mps / time,
            position_limit_m: POSITION_LIMIT_M / lambda,
            wind_spectrum: self.wind_spectrum.unwrap_or(if lambda == 1.0 {
                Spectrum::Npd { height_m: 10.0 }
            } else {
                crate::simulation::builtin_scenarios::paper_gust().spectrum
            }),
            rows: table_2_1(lambda),
        }
    }
}
