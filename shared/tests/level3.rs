//! DNV-ST-0111 Level 3 (`capability/level3/`, `parallel::level3`): the search, determinism on any core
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

/// The step (0.2 s at full scale, `level3::DT_S`) is small enough: halving it changes no probe's
/// verdict, so the DP numbers and the limiting winds are the same to the bit (docs/benchmarks.md:
/// "the limits unchanged"), and the motions at the limit converge. Measured on this study
/// (20 min runs, one seed, 0, 90 and 150 deg): limits 25.9, 14.21 and 20.25 m/s at every step;
/// the worst realisation's largest position deviation moves by 0.010, 0.044 and 0.012 m from
/// 0.2 to 0.1 s and by 0.00003, 0.0035 and 0.0002 m from 0.1 to 0.05 s.
#[test]
fn halving_the_step_leaves_the_limits_unchanged_and_the_motions_converge() {
    let v = psv();
    let coarse = short(vec![0.0, 90.0, 150.0]);
    let at = |factor: f64| Level3Options {
        dt_s: Some(factor * dpcap_shared::capability::level3::DT_S),
        ..coarse.clone()
    };
    let a = dpcap_shared::work::parallel::level3(&v, &coarse, &|_| {}).unwrap();
    let b = dpcap_shared::work::parallel::level3(&v, &at(0.5), &|_| {}).unwrap();
    let c = dpcap_shared::work::parallel::level3(&v, &at(0.25), &|_| {}).unwrap();
    assert_eq!(a.intact.dp_number, b.intact.dp_number);
    assert_eq!(a.intact.limit_wind_mps, b.intact.limit_wind_mps);
    assert_eq!(a.notation, b.notation);
    // all three searches held the same wind, so their worst realisations at the limit are the
    // same weather and seed: their motions must converge with the step
    assert_eq!(b.intact.limit_wind_mps, c.intact.limit_wind_mps);
    let stats = |r: &dpcap_shared::capability::level3::Level3Report, k: usize| {
        r.statistics["intact"][k].unwrap()
    };
    for k in 0..3 {
        let deg = a.directions_deg[k];
        let (sa, sb, sc) = (stats(&a, k), stats(&b, k), stats(&c, k));
        for (what, xa, xb, xc) in [
            (
                "largest position deviation",
                sa.position_m.max,
                sb.position_m.max,
                sc.position_m.max,
            ),
            (
                "mean position deviation",
                sa.position_m.mean,
                sb.position_m.mean,
                sc.position_m.mean,
            ),
        ] {
            let (first, second) = ((xa - xb).abs(), (xb - xc).abs());
            // a tenth of the 5 m criterion's 1 % at the first halving (measured up to 0.044 m)
            assert!(
                first <= 0.05,
                "{deg} deg: {what} {xa} m at 0.2 s, {xb} m at 0.1 s"
            );
            // and the second halving moves it less than half as much (first order or better)
            assert!(
                second <= 0.5 * first + 1e-6,
                "{deg} deg: {what} {xa}, {xb}, {xc} m at 0.2, 0.1, 0.05 s"
            );
        }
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
        // the search held some wind in beam weather after the loss, so its worst realisation at
        // the limit ran the failure: a transient there is always recorded
        let t = f.transients[0]
            .as_ref()
            .unwrap_or_else(|| panic!("{}: no transient at the limit", f.group));
        assert_eq!(t.group, f.group);
        assert_eq!(t.at_s, 300.0);
        // each switchboard feeds one azimuth and one tunnel (psv-80.toml)
        let mut lost = t.thrusters_lost.clone();
        lost.sort();
        let expected = if f.group == "SWBD 1" {
            ["AZ1", "BT1"]
        } else {
            ["AZ2", "BT2"]
        };
        assert_eq!(lost, expected, "{}", f.group);
        // held at the limit: within the 5 m and 3 deg criteria after the loss too
        assert!(
            t.max_position_error_m <= 5.0 && t.max_heading_error_deg <= 3.0,
            "{}: {t:?}",
            f.group
        );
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

/// docs/validation.md's Level 3 headline, DP capability-L3(6, 5, 5, 3), from the study the command
/// line runs (`dpcap level3 --vessel psv-80 --directions 30,80,90 --failures --seeds 3`: 3 h
/// runs, step 0.2 s, resolution 0.1 m/s, as the full study) on the three directions that decide
/// it: A and C at 30 deg (the bow sector's edge), B at 80 and 90 deg, D at 80 deg after the loss
/// of SWBD 1. Each direction is searched on its own, so these are the full 36-direction study's
/// numbers there (its table in docs/validation.md gives 30 and 90 deg). Exact: a change of the
/// model that moves any search's verdict fails here. About 50 s on 2 busy cores (test profile).
#[test]
fn the_headline_study_on_its_deciding_directions() {
    let v = psv();
    // what `dpcap level3` builds from those flags (cli/src/level3.rs)
    let options = Level3Options {
        directions_deg: vec![30.0, 80.0, 90.0],
        seeds: 3,
        duration_s: None,
        dt_s: None,
        failures: true,
        failure_at_s: None,
        gusts: true,
        slow_drift: true,
        sensors: None,
        ..Level3Options::default()
    };
    options.validate(&v).unwrap();
    let r = dpcap_shared::work::parallel::level3(&v, &options, &|_| {}).unwrap();
    assert_eq!(r.notation, "DP capability-L3(6, 5, 5, 3)");
    let close = |got: &[f64], want: &[f64]| {
        got.len() == want.len() && got.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-6)
    };
    assert_eq!(r.intact.dp_number, vec![6, 5, 5]);
    assert!(
        close(&r.intact.limit_wind_mps, &[13.8515625, 10.89375, 10.89375]),
        "{:?}",
        r.intact.limit_wind_mps
    );
    let failures = r.failures.as_ref().unwrap();
    let by = |group: &str| failures.iter().find(|f| f.group == group).unwrap();
    let (one, two) = (by("SWBD 1"), by("SWBD 2"));
    assert_eq!(one.dp_number, vec![5, 3, 4]);
    assert!(
        close(&one.limit_wind_mps, &[10.89375, 7.74375, 8.1625]),
        "{:?}",
        one.limit_wind_mps
    );
    assert_eq!(two.dp_number, vec![5, 4, 4]);
    assert!(
        close(&two.limit_wind_mps, &[11.959375, 8.3375, 8.6]),
        "{:?}",
        two.limit_wind_mps
    );
    assert_eq!(r.worst_case.as_ref().unwrap().dp_number, vec![5, 3, 4]);
    let n = &r.numbers;
    assert_eq!((n.a, n.b, n.c, n.d), (6, 5, Some(5), Some(3)));
}
