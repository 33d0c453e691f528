//! Dynamic DP capability polar (the seed paper's section 4.2): station-keeping runs over a wind
//! speed x direction grid, a case failing when midship leaves 0.7 Loa or |heading error| exceeds
//! 15 deg; per direction the highest speed up to which every case passes. Beyond the grid: an
//! adaptive bisection per direction seeded by the static limit, and several gust seeds per case
//! with the worst taken.
//!
//! Running the cases is left to the caller (`run` closures), so the same search runs on one core,
//! on rayon, or over zenoh workers; a case's result depends only on the vessel and the case.

use serde::{Deserialize, Serialize};

use crate::capability::static_capability::StaticPolar;
use crate::simulation::builtin_scenarios::station_keeping;
use crate::simulation::runner::{SimulationError, Summary, TimeSeries, simulate};
use crate::simulation::scenario::{Criteria, Scenario, ThrusterStart};
use crate::vessel::Vessel;

/// Most gust seeds per case.
pub const MAX_SEEDS: u64 = 100;

/// How every case of a sweep is run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct CaseSettings {
    pub duration_s: f64,
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    #[serde(default)]
    pub criteria: Criteria,
    #[serde(default)]
    pub start: ThrusterStart,
    /// A redundancy group lost in every case at `at_s` (failure transients over the grid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure: Option<crate::simulation::scenario::FailureSpec>,
}

fn default_dt() -> f64 {
    crate::simulation::scenario::DEFAULT_DT_S
}

impl Default for CaseSettings {
    fn default() -> Self {
        CaseSettings {
            duration_s: 600.0,
            dt_s: default_dt(),
            criteria: Criteria::default(),
            start: ThrusterStart::Idle,
            failure: None,
        }
    }
}

/// One case: mean wind speed (kn), direction it comes from (deg), gust seed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Case {
    pub speed_kn: f64,
    pub direction_deg: f64,
    pub seed: u64,
}

/// One case's outcome: the case and its run's station-keeping summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct CaseResult {
    pub speed_kn: f64,
    pub direction_deg: f64,
    pub seed: u64,
    pub passed: bool,
    pub max_position_error_m: f64,
    pub max_heading_error_deg: f64,
    pub failure_time_s: Option<f64>,
    pub simulated_s: f64,
}

impl CaseResult {
    pub fn new(case: &Case, summary: &Summary) -> CaseResult {
        CaseResult {
            speed_kn: case.speed_kn,
            direction_deg: case.direction_deg,
            seed: case.seed,
            passed: summary.passed,
            max_position_error_m: summary.max_position_error_m,
            max_heading_error_deg: summary.max_heading_error_deg,
            failure_time_s: summary.failure_time_s,
            simulated_s: summary.simulated_s,
        }
    }
}

/// The station-keeping scenario of a case.
pub fn case_scenario(vessel: &Vessel, settings: &CaseSettings, case: &Case) -> Scenario {
    let name = format!(
        "sweep {} kn from {} deg seed {}",
        case.speed_kn, case.direction_deg, case.seed
    );
    let mut s = station_keeping(
        &name,
        case.speed_kn,
        case.direction_deg,
        settings.duration_s,
        case.seed,
    );
    s.vessel = vessel.name.clone();
    s.dt_s = settings.dt_s;
    s.record_hz = 1.0;
    s.criteria = Some(settings.criteria.clone());
    s.initial.thrusters = settings.start;
    s.failure = settings.failure.clone();
    s
}

/// Runs one case: its summary row and its recorded time series.
pub fn run_case_recorded(
    vessel: &Vessel,
    settings: &CaseSettings,
    case: &Case,
) -> Result<(CaseResult, TimeSeries), SimulationError> {
    let run = simulate(vessel, &case_scenario(vessel, settings, case))?;
    Ok((CaseResult::new(case, &run.summary), run.series))
}

/// Runs one case.
pub fn run_case(
    vessel: &Vessel,
    settings: &CaseSettings,
    case: &Case,
) -> Result<CaseResult, SimulationError> {
    run_case_recorded(vessel, settings, case).map(|(result, _)| result)
}

/// Every (speed, direction, seed) of a grid, direction-major.
pub fn grid_cases(speeds_kn: &[f64], directions_deg: &[f64], seeds: u64) -> Vec<Case> {
    let mut cases = vec![];
    for &direction_deg in directions_deg {
        for &speed_kn in speeds_kn {
            for seed in 1..=seeds.max(1) {
                cases.push(Case {
                    speed_kn,
                    direction_deg,
                    seed,
                });
            }
        }
    }
    cases
}

/// Per direction, the highest grid speed up to which every case (every seed) passes; `None` when
/// even the lowest speed fails. A speed with no result yet counts as passing. One pass over the
/// results (a 100,000-case sweep has 1,000 directions: comparing every pair would be 10^10).
pub fn grid_limits(
    speeds_kn: &[f64],
    directions_deg: &[f64],
    results: &[CaseResult],
) -> Vec<Option<f64>> {
    // + 0.0 makes -0.0 the key of 0.0, as == compares them
    let key = |direction: f64, speed: f64| ((direction + 0.0).to_bits(), (speed + 0.0).to_bits());
    let mut failed = std::collections::HashSet::new();
    for r in results.iter().filter(|r| !r.passed) {
        failed.insert(key(r.direction_deg, r.speed_kn));
    }
    let mut sorted = speeds_kn.to_vec();
    sorted.sort_by(f64::total_cmp);
    directions_deg
        .iter()
        .map(|&d| {
            let mut limit = None;
            for &s in &sorted {
                if failed.contains(&key(d, s)) {
                    break;
                }
                limit = Some(s);
            }
            limit
        })
        .collect()
}

/// The outcome of the adaptive search in one direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct AdaptiveLimit {
    pub direction_deg: f64,
    /// Highest speed found to pass with every seed, kn (0 when nothing passes down to the floor).
    pub limit_kn: f64,
    /// Lowest speed found to fail, kn.
    pub failing_kn: f64,
    /// Spread over the seeds of the largest position error at `limit_kn`, m.
    pub position_error_spread_m: f64,
    pub cases: Vec<CaseResult>,
}

/// An adaptive search's outcome without its cases: what a polar reports per direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct AdaptiveSummary {
    pub direction_deg: f64,
    /// Highest speed found to pass with every seed, kn.
    pub limit_kn: f64,
    /// Lowest speed found to fail, kn.
    pub failing_kn: f64,
    /// Cases the search ran.
    pub cases: usize,
    /// Spread over the seeds of the largest position error at `limit_kn`, m.
    pub position_error_spread_m: f64,
}

impl From<&AdaptiveLimit> for AdaptiveSummary {
    fn from(a: &AdaptiveLimit) -> Self {
        AdaptiveSummary {
            direction_deg: a.direction_deg,
            limit_kn: a.limit_kn,
            failing_kn: a.failing_kn,
            cases: a.cases.len(),
            position_error_spread_m: a.position_error_spread_m,
        }
    }
}

/// The static and the dynamic capability polar side by side: the one polar document of
/// `dpcap sweep --format json` and of a sweep job's polar.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct CapabilityPolar {
    pub directions_deg: Vec<f64>,
    /// Per direction the static limit wind speed, kn (`None`: no limit).
    pub static_limit_kn: Vec<Option<f64>>,
    /// Per direction the dynamic limit wind speed, kn (`None`: even the lowest speed fails, or
    /// not known yet).
    pub dynamic_limit_kn: Vec<Option<f64>>,
    /// Adaptive sweeps: each direction's search.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub adaptive: Option<Vec<AdaptiveSummary>>,
}

impl CapabilityPolar {
    /// A grid sweep's polar: per direction the grid limit of `results`.
    pub fn grid(statics: &StaticPolar, speeds_kn: &[f64], results: &[CaseResult]) -> Self {
        CapabilityPolar {
            directions_deg: statics.directions_deg.clone(),
            static_limit_kn: statics.limit_wind_kn.clone(),
            dynamic_limit_kn: grid_limits(speeds_kn, &statics.directions_deg, results),
            adaptive: None,
        }
    }

    /// An adaptive sweep's polar: per direction the limit its search found (`None` for a
    /// direction not searched yet).
    pub fn adaptive(statics: &StaticPolar, found: &[AdaptiveLimit]) -> Self {
        let limit_in = |d: &f64| {
            found
                .iter()
                .find(|a| a.direction_deg == *d)
                .map(|a| a.limit_kn)
        };
        CapabilityPolar {
            directions_deg: statics.directions_deg.clone(),
            static_limit_kn: statics.limit_wind_kn.clone(),
            dynamic_limit_kn: statics.directions_deg.iter().map(limit_in).collect(),
            adaptive: Some(found.iter().map(AdaptiveSummary::from).collect()),
        }
    }
}

/// Lowest speed the adaptive search tries, kn.
pub const ADAPTIVE_FLOOR_KN: f64 = 0.5;

/// Bracketing upward (the static limit passed): each step twice the last, since every probe
/// that passes costs a whole run.
const UPWARD_GROWTH: f64 = 2.0;

/// Bracketing downward (the usual case: dynamic limits sit a few per cent below static ones):
/// steps of one resolution, since failing runs stop at their failure, a few seconds to minutes
/// into the run; after this many such probes the step doubles each time, for a limit far below.
const DOWNWARD_PATIENCE: usize = 8;

/// Where a bisection step probes inside [lo, hi]: above the middle, because a failing run stops at
/// its failure (seconds, typically) while a passing one runs its whole duration.
const PROBE_AT: f64 = 0.7;

/// Adaptive search on the wind speed for one direction, seeded by the static limit: bracket the
/// limit from the static limit (downward in steps of one resolution, upward in doubling steps;
/// see the constants for why), then bisect the bracket until it is no wider than
/// `resolution_kn`, probing above its middle, again because failing probes are the cheap ones. A speed
/// passes when every one of `seeds` passes; `limit_kn` is the highest speed seen to pass and
/// `failing_kn` the lowest seen to fail. `run` runs a batch of cases (one speed, all seeds) and
/// returns their results in order.
pub fn adaptive_limit<E>(
    direction_deg: f64,
    static_limit_kn: f64,
    resolution_kn: f64,
    seeds: u64,
    mut run: impl FnMut(&[Case]) -> Result<Vec<CaseResult>, E>,
) -> Result<AdaptiveLimit, E> {
    let mut cases = vec![];
    let mut probe = |speed_kn: f64, cases: &mut Vec<CaseResult>| -> Result<(bool, f64), E> {
        let batch: Vec<Case> = (1..=seeds.max(1))
            .map(|seed| Case {
                speed_kn,
                direction_deg,
                seed,
            })
            .collect();
        let results = run(&batch)?;
        let passed = results.iter().all(|r| r.passed);
        let errors = results.iter().map(|r| r.max_position_error_m);
        let spread = errors.clone().fold(f64::MIN, f64::max) - errors.fold(f64::MAX, f64::min);
        cases.extend(results);
        Ok((passed, spread))
    };
    let start = static_limit_kn.max(ADAPTIVE_FLOOR_KN);
    let (mut lo, mut hi, mut spread);
    let mut step = resolution_kn;
    let (passed, s) = probe(start, &mut cases)?;
    if passed {
        (lo, spread) = (start, s);
        loop {
            hi = lo + step;
            let (p, s) = probe(hi, &mut cases)?;
            if !p {
                break;
            }
            (lo, spread) = (hi, s);
            step *= UPWARD_GROWTH;
        }
    } else {
        hi = start;
        let mut failures = 0;
        loop {
            lo = hi - step;
            if lo < ADAPTIVE_FLOOR_KN {
                return Ok(AdaptiveLimit {
                    direction_deg,
                    limit_kn: 0.0,
                    failing_kn: hi,
                    position_error_spread_m: 0.0,
                    cases,
                });
            }
            let (p, s) = probe(lo, &mut cases)?;
            if p {
                spread = s;
                break;
            }
            hi = lo;
            failures += 1;
            if failures >= DOWNWARD_PATIENCE {
                step *= 2.0;
            }
        }
    }
    while hi - lo > resolution_kn {
        let next = lo + PROBE_AT * (hi - lo);
        let (p, s) = probe(next, &mut cases)?;
        if p {
            (lo, spread) = (next, s);
        } else {
            hi = next;
        }
    }
    Ok(AdaptiveLimit {
        direction_deg,
        limit_kn: lo,
        failing_kn: hi,
        position_error_spread_m: spread,
        cases,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn result(speed_kn: f64, direction_deg: f64, passed: bool) -> CaseResult {
        CaseResult {
            speed_kn,
            direction_deg,
            seed: 1,
            passed,
            max_position_error_m: speed_kn / 10.0,
            max_heading_error_deg: 0.0,
            failure_time_s: None,
            simulated_s: 600.0,
        }
    }

    #[test]
    fn grid_limit_is_the_last_speed_before_the_first_failure() {
        let speeds = [6.0, 7.0, 8.0, 9.0];
        let results = vec![
            result(6.0, 0.0, true),
            result(7.0, 0.0, true),
            result(8.0, 0.0, false),
            result(9.0, 0.0, true), // passing above a failure does not count
            result(6.0, 90.0, false),
            result(7.0, 90.0, true),
            result(8.0, 90.0, true),
            result(9.0, 90.0, true),
        ];
        assert_eq!(
            grid_limits(&speeds, &[0.0, 90.0], &results),
            vec![Some(7.0), None]
        );
    }

    /// The one-pass `grid_limits` against its definition read literally (every result of a
    /// direction and speed compared), on a grid with several seeds, gaps and -0.0.
    #[test]
    fn grid_limits_agree_with_the_definition_compared_pair_by_pair() {
        let speeds = [9.0, 6.0, 7.0, 8.0];
        let directions = [0.0, 45.0, 90.0, 135.0, 180.0];
        let mut results = vec![];
        for (i, &d) in directions.iter().enumerate() {
            for (j, &s) in speeds.iter().enumerate() {
                for seed in 0..3u64 {
                    if (i + j + seed as usize) % 7 == 3 {
                        continue; // a case not in yet
                    }
                    let passed = !(i * 5 + j * 3 + seed as usize).is_multiple_of(11);
                    let direction = if d == 0.0 { -0.0 } else { d };
                    results.push(result(s, direction, passed));
                }
            }
        }
        let literal: Vec<Option<f64>> = directions
            .iter()
            .map(|&d| {
                let mut sorted = speeds.to_vec();
                sorted.sort_by(f64::total_cmp);
                let mut limit = None;
                for s in sorted {
                    let here = results
                        .iter()
                        .filter(|r| r.direction_deg == d && r.speed_kn == s);
                    if !here.clone().all(|r| r.passed) {
                        break;
                    }
                    limit = Some(s);
                }
                limit
            })
            .collect();
        assert_eq!(grid_limits(&speeds, &directions, &results), literal);
        // the data reach both a limit below the top speed and one at it or above none
        assert!(
            literal.iter().any(Option::is_some) && literal.iter().any(|l| *l != Some(9.0)),
            "{literal:?}"
        );
    }

    #[test]
    fn adaptive_search_brackets_a_threshold_to_the_resolution() {
        let threshold = 9.37;
        let run = |batch: &[Case]| -> Result<Vec<CaseResult>, ()> {
            Ok(batch
                .iter()
                .map(|c| result(c.speed_kn, c.direction_deg, c.speed_kn <= threshold))
                .collect())
        };
        for start in [5.0, 9.0, 9.37, 12.0, 30.0] {
            let a = adaptive_limit(40.0, start, 0.1, 2, run).unwrap();
            assert!(
                a.limit_kn <= threshold && threshold < a.failing_kn,
                "{start}: {a:?}"
            );
            assert!(a.failing_kn - a.limit_kn <= 0.1);
        }
        let none = adaptive_limit(
            40.0,
            3.0,
            0.1,
            1,
            |b: &[Case]| -> Result<Vec<CaseResult>, ()> {
                Ok(b.iter().map(|c| result(c.speed_kn, 40.0, false)).collect())
            },
        )
        .unwrap();
        assert_eq!(none.limit_kn, 0.0);
    }
}
