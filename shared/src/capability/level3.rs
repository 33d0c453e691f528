//! DNV-ST-0111 Level 3 capability (2016 Section 6; DNV-ST-0111.md section 6): time-domain
//! station keeping in the Level 1 environment of Table 2-1, per direction, at zero speed.
//!
//! - A case is one 3 h run (Froude-scaled at model scale) at one mean wind speed from one
//!   direction, collinear with current and waves of Table 2-1 interpolated at that wind
//!   (`level1::environment_table::sea_at_wind`). The wind gusts with a spectrum (NPD /
//!   ISO 19901-1 at full scale, the paper's Davenport at model scale), the waves add the
//!   slowly varying drift to the Level 1 mean drift (`slow_drift.rs`), and the current is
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

/// The station-keeping scenario of a case.
pub fn case_scenario(
    vessel: &Vessel,
    options: &Level3Options,
    r: &Resolved,
    case: &Level3Case,
) -> Scenario {
    let sea = sea_at_wind(&r.rows, case.wind_mps);
    let from_deg = case.direction_deg;
    let time = vessel.froude_scale.sqrt();
    let gust = options.gusts.then(|| GustSpec {
        spectrum: r.wind_spectrum,
        components: 100,
        // the spectrum is that of a 1 h mean wind: nothing slower than an hour
        f_min_hz: time / 3600.0,
        f_max_hz: 0.5 * time,
        peak_fraction: None,
    });
    Scenario {
        name: format!(
            "level3 {} m/s from {from_deg} deg seed {}{}",
            case.wind_mps,
            case.seed,
            case.group
                .as_ref()
                .map_or(String::new(), |g| format!(" without {g}"))
        ),
        description: "DNV-ST-0111 Level 3 case".into(),
        vessel: vessel.name.clone(),
        duration_s: r.duration_s,
        dt_s: r.dt_s,
        record_hz: record_hz(vessel, r),
        controller: None,
        mode: Mode::StationKeeping { setpoints: vec![] },
        environment: EnvironmentSpec {
            wind: (case.wind_mps > 0.0).then(|| WindSpec {
                speed_kn: mps_to_knots(case.wind_mps),
                from_deg,
                gust,
            }),
            current: (sea.current_mps > 0.0).then_some(CurrentSpec {
                speed_mps: sea.current_mps,
                from_deg,
            }),
            waves: (sea.hs_m > 0.0 && sea.tp_s > 0.0).then(|| WaveSpec {
                hs_m: sea.hs_m,
                tp_s: sea.tp_s,
                from_deg,
                slow_drift: options.slow_drift.then_some(SlowDriftSpec {
                    spectrum: options.wave_spectrum,
                    components: 200,
                }),
            }),
        },
        criteria: Some(Criteria {
            max_position_error_loa: r.position_limit_m / vessel.hull.loa,
            max_heading_error_deg: HEADING_LIMIT_DEG,
            stop_on_failure: true,
        }),
        seed: case.seed,
        initial: InitialState {
            thrusters: ThrusterStart::Balanced,
            ..InitialState::default()
        },
        failure: case.group.as_ref().map(|g| FailureSpec {
            group: g.clone(),
            at_s: r.failure_at_s,
        }),
        sensors: options.sensors.clone(),
    }
}

/// Runs one case.
pub fn run_case(
    vessel: &Vessel,
    options: &Level3Options,
    r: &Resolved,
    case: &Level3Case,
) -> Result<Level3CaseResult, SimulationError> {
    run_case_recorded(vessel, options, r, case).map(|(result, _)| result)
}

/// Runs one case, keeping its recorded series (the footprint's rate, 0.2 Hz at full scale).
pub fn run_case_recorded(
    vessel: &Vessel,
    options: &Level3Options,
    r: &Resolved,
    case: &Level3Case,
) -> Result<(Level3CaseResult, TimeSeries), SimulationError> {
    let run = simulate(vessel, &case_scenario(vessel, options, r, case))?;
    let s = run.summary;
    let result = Level3CaseResult {
        case: case.clone(),
        passed: s.passed,
        max_position_error_m: s.max_position_error_m,
        max_heading_error_deg: s.max_heading_error_deg,
        statistics: s.statistics,
        failure: s.failure,
        simulated_s: s.simulated_s,
    };
    Ok((result, run.series))
}

/// Runs a batch's cases one after the other, up to the first one lost.
pub fn run_until_lost<E>(
    batch: &[Level3Case],
    mut run: impl FnMut(&Level3Case) -> Result<Level3CaseResult, E>,
) -> Result<Vec<Level3CaseResult>, E> {
    let mut results = vec![];
    for case in batch {
        let result = run(case)?;
        let lost = !result.passed;
        results.push(result);
        if lost {
            break;
        }
    }
    Ok(results)
}

/// One direction's Level 3 limit in one condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct DirectionLimit {
    pub direction_deg: f64,
    pub dp_number: u8,
    /// Highest wind seen to hold (every seed), m/s.
    pub limit_wind_mps: f64,
    /// The worst realisation at the limit (largest position deviation): its statistics.
    pub statistics: Option<DeviationStatistics>,
    /// The worst realisation's failure transient at the limit.
    pub transient: Option<FailureOutcome>,
    /// Every run of the search.
    pub cases: Vec<Level3CaseResult>,
}

/// The search in one direction for one condition (`group` lost, or intact), starting at DP
/// number `start`. `run` runs a batch (one wind, every seed) and returns the results in order;
/// it may stop after the first one lost (`run_until_lost`): the search keeps the results up to
/// that one, whatever came after.
pub fn search_direction<E>(
    direction_deg: f64,
    group: Option<&str>,
    start: u8,
    seeds: u64,
    r: &Resolved,
    mut run: impl FnMut(&[Level3Case]) -> Result<Vec<Level3CaseResult>, E>,
) -> Result<DirectionLimit, E> {
    let mut cases: Vec<Level3CaseResult> = vec![];
    let mut probe = |wind_mps: f64, cases: &mut Vec<Level3CaseResult>| -> Result<bool, E> {
        let batch: Vec<Level3Case> = (1..=seeds.max(1))
            .map(|seed| Level3Case {
                direction_deg,
                wind_mps,
                seed,
                group: group.map(str::to_string),
            })
            .collect();
        let mut results = run(&batch)?;
        // the first realisation lost decides: the seeds after it are not part of the search
        // (a runner may skip them, `run_until_lost`, or run them all in parallel)
        let lost = results.iter().position(|c| !c.passed);
        if let Some(first) = lost {
            results.truncate(first + 1);
        }
        cases.extend(results);
        Ok(lost.is_none())
    };
    let wind = |n: usize| r.rows[n].sea.wind_mps;
    let top = r.rows.len() - 1;
    let mut n = usize::from(start).min(top);
    // the highest number held: up from a holding start, down from a failing one
    let held = if probe(wind(n), &mut cases)? {
        while n < top && probe(wind(n + 1), &mut cases)? {
            n += 1;
        }
        Some(n)
    } else {
        loop {
            if n == 0 {
                break None;
            }
            n -= 1;
            if probe(wind(n), &mut cases)? {
                break Some(n);
            }
        }
    };
    let Some(number) = held else {
        return Ok(finish(direction_deg, 0, 0.0, cases));
    };
    let (mut lo, mut hi) = (
        wind(number),
        if number < top {
            wind(number + 1)
        } else {
            wind(top)
        },
    );
    while hi - lo > r.resolution_mps {
        let mid = 0.5 * (lo + hi);
        if probe(mid, &mut cases)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(finish(direction_deg, number as u8, lo, cases))
}

fn finish(
    direction_deg: f64,
    dp_number: u8,
    limit: f64,
    cases: Vec<Level3CaseResult>,
) -> DirectionLimit {
    let mut found = DirectionLimit {
        direction_deg,
        dp_number,
        limit_wind_mps: limit,
        statistics: None,
        transient: None,
        cases,
    };
    let worst = found.worst().cloned();
    found.statistics = worst.as_ref().and_then(|c| c.statistics);
    found.transient = worst.and_then(|c| c.failure);
    found
}

impl DirectionLimit {
    /// The condition searched: the redundancy group its runs lose (none: intact). A search
    /// always runs at least one case.
    pub fn group(&self) -> Option<&str> {
        self.cases.first().and_then(|c| c.case.group.as_deref())
    }

    /// The worst realisation at the limiting wind: of the runs that held there, the one with
    /// the largest position deviation (none where nothing holds).
    pub fn worst(&self) -> Option<&Level3CaseResult> {
        self.cases
            .iter()
            .filter(|c| c.passed && c.case.wind_mps == self.limit_wind_mps)
            .max_by(|a, b| a.max_position_error_m.total_cmp(&b.max_position_error_m))
    }
}

/// The channels of a case's footprint: time, the track, the deviations, the wind and each
/// thruster's thrust (a failure shows as the lost ones' thrust falling to zero).
fn is_footprint_channel(name: &str) -> bool {
    matches!(
        name,
        "t_s"
            | "x_m"
            | "y_m"
            | "psi_deg"
            | "position_error_m"
            | "heading_error_deg"
            | "wind_speed_mps"
    ) || name.ends_with(".thrust_n")
}

/// A case's footprint from its recorded series: the footprint's channels at 0.2 Hz full scale
/// (every k-th sample; the low-frequency motion's periods are minutes).
pub fn footprint_of(mut series: TimeSeries, vessel: &Vessel, r: &Resolved) -> TimeSeries {
    let recorded_hz = record_hz(vessel, r);
    let every = (recorded_hz / (FOOTPRINT_HZ * vessel.froude_scale.sqrt()))
        .round()
        .max(1.0) as usize;
    let keep: Vec<bool> = series
        .channels
        .iter()
        .map(|c| is_footprint_channel(c))
        .collect();
    let mut k = keep.iter();
    series.columns.retain(|_| *k.next().unwrap_or(&false));
    series.channels.retain(|c| is_footprint_channel(c));
    for column in &mut series.columns {
        *column = column.iter().step_by(every).copied().collect();
    }
    series
}

/// A case run again for its footprint (the same run, so the same footprint as its search's).
pub fn footprint(
    vessel: &Vessel,
    options: &Level3Options,
    r: &Resolved,
    case: &Level3Case,
) -> Result<TimeSeries, SimulationError> {
    let (_, series) = run_case_recorded(vessel, options, r, case)?;
    Ok(footprint_of(series, vessel, r))
}

/// The footprint's rate at full scale, Hz: the low-frequency motion's periods are minutes.
pub const FOOTPRINT_HZ: f64 = 0.2;

/// The recorder's rate of a case: the footprint's, Froude-scaled, at most one sample a step (a
/// case's statistics come from every step, not from the record, and 1 Hz kept 5 MB a 3 h run
/// to drop four samples in five).
fn record_hz(vessel: &Vessel, r: &Resolved) -> f64 {
    (FOOTPRINT_HZ * vessel.froude_scale.sqrt()).min(1.0 / r.dt_s)
}

/// One condition over all directions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3Condition {
    pub dp_number: Vec<u8>,
    pub limit_wind_mps: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3Failure {
    pub group: String,
    pub dp_number: Vec<u8>,
    pub limit_wind_mps: Vec<f64>,
    /// Per direction, the worst realisation's transient at the limit.
    pub transients: Vec<Option<FailureOutcome>>,
}

impl Level3Failure {
    /// (group, DP number, limiting wind) per direction: what the combined worst case reads.
    pub fn curve(&self) -> (&str, &[u8], &[f64]) {
        (&self.group, &self.dp_number, &self.limit_wind_mps)
    }
}

/// The `dpcap level3` JSON: as `dpcap level1`'s, plus statistics per case and direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3Report {
    pub vessel: String,
    pub froude_scale: f64,
    pub directions_deg: Vec<f64>,
    /// e.g. "DP capability-L3(10, 8, 6, 4)"
    pub notation: String,
    pub numbers: crate::capability::level1::capability::Numbers,
    pub intact: Level3Condition,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failures: Option<Vec<Level3Failure>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub worst_case: Option<WorstCase>,
    /// Per case ("intact" and each group) and direction: the deviation statistics of the worst
    /// realisation at the limiting wind (null where nothing holds).
    pub statistics: std::collections::BTreeMap<String, Vec<Option<DeviationStatistics>>>,
    pub options: Level3Options,
    /// Runs simulated, and their simulated time, s.
    pub runs: usize,
    pub simulated_s: f64,
}

impl Level3Report {
    /// One row per direction: intact, each group, the worst case, and the intact statistics.
    pub fn to_csv(&self) -> String {
        let r = self;
        let mut header = vec![
            "direction_deg".to_string(),
            "intact_dp_number".into(),
            "intact_limit_wind_mps".into(),
        ];
        let failures = r.failures.as_deref().unwrap_or(&[]);
        for f in failures {
            // as `dpcap level1`'s columns
            header.push(csv_field(&format!("{}_dp_number", f.group)));
            header.push(csv_field(&format!("{}_limit_wind_mps", f.group)));
        }
        if r.worst_case.is_some() {
            header.extend(
                ["worst_dp_number", "worst_limit_wind_mps", "worst_group"].map(String::from),
            );
        }
        header.extend(
            [
                "intact_position_mean_m",
                "intact_position_std_m",
                "intact_position_max_m",
                "intact_heading_mean_deg",
                "intact_heading_std_deg",
                "intact_heading_min_deg",
                "intact_heading_max_deg",
            ]
            .map(String::from),
        );
        let mut s = header.join(",") + "\n";
        let stats = r.statistics.get("intact");
        for (k, d) in r.directions_deg.iter().enumerate() {
            let mut row = vec![
                d.to_string(),
                r.intact.dp_number[k].to_string(),
                format!("{:.2}", r.intact.limit_wind_mps[k]),
            ];
            for f in failures {
                row.push(f.dp_number[k].to_string());
                row.push(format!("{:.2}", f.limit_wind_mps[k]));
            }
            if let Some(w) = &r.worst_case {
                row.push(w.dp_number[k].to_string());
                row.push(format!("{:.2}", w.limit_wind_mps[k]));
                row.push(csv_field(&w.group[k]));
            }
            match stats.and_then(|s| s[k]) {
                Some(st) => row.extend(
                    [
                        st.position_m.mean,
                        st.position_m.std,
                        st.position_m.max,
                        st.heading_deg.mean,
                        st.heading_deg.std,
                        st.heading_deg.min,
                        st.heading_deg.max,
                    ]
                    .map(|v| format!("{v:.3}")),
                ),
                None => row.extend(std::iter::repeat_n(String::new(), 7)),
            }
            s.push_str(&row.join(","));
            s.push('\n');
        }
        s
    }
}

/// The conditions of a study: intact, then each redundancy group when `failures`.
pub fn conditions(vessel: &Vessel, failures: bool) -> Vec<Option<String>> {
    let mut all = vec![None];
    if failures && let Some(p) = &vessel.power {
        all.extend(p.redundancy_groups.iter().map(|g| Some(g.name.clone())));
    }
    all
}

/// The start guess per direction: the Level 1 intact number (without its 1.25 factor Level 3
/// usually holds as much or more), 5 without Level 1 data.
pub fn start_numbers(vessel: &Vessel, directions_deg: &[f64]) -> Vec<u8> {
    let options = crate::capability::level1::capability::Level1Options {
        directions_deg: directions_deg.to_vec(),
        ..Default::default()
    };
    match crate::capability::level1::capability::level1(vessel, &options) {
        Ok(report) => report.intact.dp_number,
        Err(_) => vec![5; directions_deg.len()],
    }
}

/// The report from every (condition, direction) limit; `limits[c][k]` for condition c of
/// [`conditions`] and direction k.
pub fn report(
    vessel: &Vessel,
    options: &Level3Options,
    conditions: &[Option<String>],
    limits: &[Vec<DirectionLimit>],
) -> Level3Report {
    let dirs = &options.directions_deg;
    let numbers = |l: &[DirectionLimit]| l.iter().map(|d| d.dp_number).collect::<Vec<_>>();
    let winds = |l: &[DirectionLimit]| l.iter().map(|d| d.limit_wind_mps).collect::<Vec<_>>();
    let intact = Level3Condition {
        dp_number: numbers(&limits[0]),
        limit_wind_mps: winds(&limits[0]),
    };
    let failures: Vec<Level3Failure> = conditions[1..]
        .iter()
        .zip(&limits[1..])
        .map(|(g, l)| Level3Failure {
            group: g.clone().unwrap_or_default(),
            dp_number: numbers(l),
            limit_wind_mps: winds(l),
            transients: l.iter().map(|d| d.transient.clone()).collect(),
        })
        .collect();
    let worst = combined_worst_case(failures.iter().map(Level3Failure::curve));
    let n = notation(
        dirs,
        &intact.dp_number,
        worst.as_ref().map(|w| w.dp_number.as_slice()),
    );
    let na = |v: Option<u8>| v.map_or_else(|| "NA".to_string(), |v| v.to_string());
    let mut statistics = std::collections::BTreeMap::new();
    for (g, l) in conditions.iter().zip(limits) {
        statistics.insert(
            g.clone().unwrap_or_else(|| "intact".into()),
            l.iter().map(|d| d.statistics).collect(),
        );
    }
    let all_runs = limits.iter().flatten().flat_map(|d| &d.cases);
    Level3Report {
        vessel: vessel.name.clone(),
        froude_scale: vessel.froude_scale,
        directions_deg: dirs.clone(),
        notation: format!(
            "DP capability-L3({}, {}, {}, {})",
            n.a,
            n.b,
            na(n.c),
            na(n.d)
        ),
        numbers: n.into(),
        intact,
        failures: options.failures.then_some(failures),
        worst_case: if options.failures { worst } else { None },
        statistics,
        options: options.clone(),
        runs: all_runs.clone().count(),
        simulated_s: all_runs.map(|c| c.simulated_s).sum(),
    }
}

/// The whole study on the calling thread (`parallel::level3` for all cores).
pub fn level3(vessel: &Vessel, options: &Level3Options) -> Result<Level3Report, SimulationError> {
    let r = options.resolve(vessel);
    let conditions = conditions(vessel, options.failures);
    let starts = start_numbers(vessel, &options.directions_deg);
    let mut limits = vec![];
    for group in &conditions {
        let mut per_direction = vec![];
        for (k, &d) in options.directions_deg.iter().enumerate() {
            per_direction.push(search_direction(
                d,
                group.as_deref(),
                starts[k],
                options.seeds,
                &r,
                |batch| run_until_lost(batch, |c| run_case(vessel, options, &r, c)),
            )?);
        }
        limits.push(per_direction);
    }
    Ok(report(vessel, options, &conditions, &limits))
}
