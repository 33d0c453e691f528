//! DNV-ST-0111 Level 3 (`level3.rs`, `parallel::level3`): the search, determinism on any core
//! count, the time step, and the physics of the limits.

use dpcap_shared::capability::level3::{
    Level3Case, Level3CaseResult, Level3Options, level3, search_direction,
};
use dpcap_shared::vessel::Vessel;

fn psv() -> Vessel {
    Vessel::builtin("psv-80").unwrap()
}

/// A short study (20 min runs, one seed) that the test suite can afford.
fn short(directions_deg: Vec<f64>) -> Level3Options {
    Level3Options {
        directions_deg,
        seeds: 1,
        duration_s: Some(1200.0),
        resolution_mps: 0.25,
        ..Level3Options::default()
    }
}

#[test]
fn the_search_finds_the_highest_number_held_and_bisects_the_wind_between_rows() {
    let v = psv();
    let options = Level3Options::default();
    let r = options.resolve(&v);
    for (threshold, start) in [(15.3, 3u8), (15.3, 11), (3.0, 6), (40.0, 5), (0.5, 5)] {
        let run = |batch: &[Level3Case]| -> Result<Vec<Level3CaseResult>, ()> {
            Ok(batch
                .iter()
                .map(|c| Level3CaseResult {
                    case: c.clone(),
                    passed: c.wind_mps <= threshold,
                    max_position_error_m: c.wind_mps / 10.0,
                    max_heading_error_deg: 0.0,
                    statistics: None,
                    failure: None,
                    simulated_s: 1.0,
                })
                .collect())
        };
        let d = search_direction(90.0, None, start, 3, &r, run).unwrap();
        let expected = r
            .rows
            .iter()
            .filter(|row| row.sea.wind_mps <= threshold)
            .map(|row| row.dp_number)
            .max()
            .unwrap_or(0);
        assert_eq!(d.dp_number, expected, "threshold {threshold} from {start}");
        assert!(d.limit_wind_mps <= threshold, "{d:?}");
        let top = r.rows.last().unwrap().sea.wind_mps;
        if threshold < top {
            assert!(
                threshold - d.limit_wind_mps <= r.resolution_mps,
                "limit {} for {threshold}",
                d.limit_wind_mps
            );
        }
        // a held wind ran every seed, a lost one stopped at its first lost seed (all seeds
        // lose together here)
        let held = d.cases.iter().filter(|c| c.passed).count();
        assert_eq!(held % 3, 0, "{d:?}");
        assert!(
            d.cases
                .iter()
                .filter(|c| !c.passed)
                .all(|c| c.case.seed == 1),
            "{d:?}"
        );
    }
}

#[test]
fn all_cores_give_the_report_of_one_core_bit_for_bit() {
    let v = psv();
    let options = short(vec![0.0, 90.0]);
    let one = level3(&v, &options).unwrap();
    let all = dpcap_shared::work::parallel::level3(&v, &options, &|_| {}).unwrap();
    assert_eq!(one, all);
    assert!(one.runs > 2);
}

#[test]
fn head_weather_is_held_to_a_higher_number_than_beam_weather() {
    let v = psv();
    let r = dpcap_shared::work::parallel::level3(&v, &short(vec![0.0, 90.0]), &|_| {}).unwrap();
    let (head, beam) = (r.intact.dp_number[0], r.intact.dp_number[1]);
    assert!(head > beam, "head {head} vs beam {beam}: {}", r.notation);
    assert!(r.intact.limit_wind_mps[0] > r.intact.limit_wind_mps[1]);
    // the worst realisation at the limit stays inside 5 m and 3 deg
    let stats = r.statistics["intact"][1].unwrap();
    assert!(
        stats.position_m.max <= 5.0 && stats.heading_deg.max.abs() <= 3.0,
        "{stats:?}"
    );
    assert!(stats.position_m.mean <= stats.position_m.max && stats.position_m.std >= 0.0);
    assert!(
        r.notation.starts_with("DP capability-L3("),
        "{}",
        r.notation
    );
}

#[test]
fn halving_the_step_moves_no_limit_by_a_number_or_one_percent_of_wind() {
    let v = psv();
    let coarse = short(vec![0.0, 90.0, 150.0]);
    let fine = Level3Options {
        dt_s: Some(0.5 * dpcap_shared::capability::level3::DT_S),
        ..coarse.clone()
    };
    let a = dpcap_shared::work::parallel::level3(&v, &coarse, &|_| {}).unwrap();
    let b = dpcap_shared::work::parallel::level3(&v, &fine, &|_| {}).unwrap();
    for k in 0..3 {
        let (na, nb) = (a.intact.dp_number[k], b.intact.dp_number[k]);
        assert!(
            na.abs_diff(nb) <= 1,
            "{} deg: {na} vs {nb}",
            a.directions_deg[k]
        );
        let (wa, wb) = (a.intact.limit_wind_mps[k], b.intact.limit_wind_mps[k]);
        // the bisection's own resolution (0.25 m/s) bounds what the step can be seen to move
        assert!(
            (wa - wb).abs() <= (0.01 * wa).max(0.25 + 1e-9),
            "{} deg: {wa} vs {wb} m/s",
            a.directions_deg[k]
        );
    }
}

#[test]
fn a_failure_run_loses_its_group_and_never_holds_more_than_intact() {
    let v = psv();
    let options = Level3Options {
        failures: true,
        failure_at_s: Some(300.0),
        ..short(vec![90.0])
    };
    let r = dpcap_shared::work::parallel::level3(&v, &options, &|_| {}).unwrap();
    let failures = r.failures.as_ref().unwrap();
    assert_eq!(failures.len(), 2);
    for f in failures {
        assert!(
            f.dp_number[0] <= r.intact.dp_number[0],
            "{}: {:?}",
            f.group,
            f.dp_number
        );
        if let Some(t) = &f.transients[0] {
            assert_eq!(t.at_s, 300.0);
            assert_eq!(t.thrusters_lost.len(), 2);
        }
    }
    let w = r.worst_case.as_ref().unwrap();
    assert_eq!(
        w.dp_number[0],
        failures.iter().map(|f| f.dp_number[0]).min().unwrap()
    );
    assert!(r.numbers.d.is_some());
}

/// The consistency check, in two directions the suite can afford: with the gusts and
/// the slowly varying drift off (one realisation, as nothing is random) against Level 1 without
/// its dynamic factor, the bow-quarter and beam limits agree within 0.5 m/s. They model the same
/// loads there (the time-domain hull's current drag takes Level 1's coefficient), the same
/// thrust sets (forbidden sectors, losses, switchboard power) and the same thrust; what is left
/// is the time domain's inflow into the propellers and its Level 1 allowance beta_misc left out.
/// The whole polar (34 of 36 directions within 0.5 m/s) is in docs/validation.md.
#[test]
fn without_spectra_the_limits_meet_level1_without_its_dynamic_factor() {
    use dpcap_shared::capability::level1::capability::{Level1Options, level1};
    let v = psv();
    let directions_deg = vec![60.0, 90.0];
    let l3 = level3(
        &v,
        &Level3Options {
            directions_deg: directions_deg.clone(),
            seeds: 1,
            gusts: false,
            slow_drift: false,
            ..Level3Options::default()
        },
    )
    .unwrap();
    let l1 = level1(
        &v,
        &Level1Options {
            directions_deg,
            dynamic_factor: 1.0,
            ..Level1Options::default()
        },
    )
    .unwrap();
    for (k, (w3, w1)) in l3
        .intact
        .limit_wind_mps
        .iter()
        .zip(&l1.intact.limit_wind_mps)
        .enumerate()
    {
        assert!(
            (w3 - w1).abs() <= 0.5,
            "direction {k}: Level 3 {w3} m/s against Level 1 {w1} m/s"
        );
    }
}
