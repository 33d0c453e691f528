//! A case of the study: its station-keeping scenario in Table 2-1's weather, run to its end or
//! until the position is lost, and the footprint kept of it (the low-frequency motion).

use super::*;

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

/// The channels of a case's footprint: time, the track, the deviations, the wind and each
/// thruster's thrust (a failure shows as the lost ones' thrust falling to zero).
pub(super) fn is_footprint_channel(name: &str) -> bool {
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
pub(super) fn record_hz(vessel: &Vessel, r: &Resolved) -> f64 {
    (FOOTPRINT_HZ * vessel.froude_scale.sqrt()).min(1.0 / r.dt_s)
}
