//! Capability at a site (`capability/site/`) as a DP engineer checks it:
//! - agreement with Level 1: collinear weather on Table 2-1's relation at Level 1's limiting wind
//!   needs the thrusters fully (utilisation 1), and a little more wind is too much, on psv-80
//!   (full scale) and the tug (model scale: the site's weather is Froude-scaled to it);
//! - invariance: turning the weather and the heading together changes nothing; mirroring every
//!   direction on a port-starboard symmetric vessel mirrors nothing away;
//! - failures only remove: no failure case needs less than the intact vessel;
//! - operability: a series of one repeated state is 0 % or 100 % workable, the best heading each
//!   hour is never below any fixed heading, the worst case never above intact.

mod common;

use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::{Level1Options, level1};
use dpcap_shared::capability::site::operability::{
    OperabilityOptions, Series, WINDOW_CURVE_HOURS, summarise, utilisation_table,
};
use dpcap_shared::capability::site::utilisation::{SiteModel, SiteOptions};
use dpcap_shared::capability::site::weather::WeatherState;
use dpcap_shared::environment::table_2_1::{sea_at_wind, table_2_1};

fn model(vessel: &Vessel) -> SiteModel<'_> {
    SiteModel::new(vessel, SiteOptions::default()).expect("the vessel has the Level 1 data")
}

#[test]
fn utilisation_is_one_at_level1_limiting_wind() {
    for name in ["psv-80", "tug-model"] {
        let vessel = Vessel::builtin(name).unwrap();
        let options = Level1Options {
            directions_deg: (0..360).step_by(30).map(f64::from).collect(),
            ..Level1Options::default()
        };
        let report = level1(&vessel, &options).unwrap();
        let site = model(&vessel);
        // the site's weather is full scale, Level 1's at the vessel's scale
        let root = vessel.froude_scale.sqrt();
        let rows = table_2_1(1.0);
        let last = rows.last().unwrap().sea.wind_mps;
        let mut checked = 0;
        for (k, &d) in report.directions_deg.iter().enumerate() {
            let limit = report.intact.limit_wind_mps[k] * root;
            if limit <= 0.0 || limit >= last - 1e-9 {
                continue;
            }
            let at = |wind: f64| {
                let w = WeatherState::collinear(&sea_at_wind(&rows, wind), d.to_radians());
                site.utilisation(0, &w, 0.0).unwrap()
            };
            let (u, beyond) = (at(limit), at(limit + 0.02 * root));
            assert!(
                (0.995..=1.0 + 1e-6).contains(&u) && beyond > 1.0,
                "{name} from {d} deg: utilisation {u} at the limit {limit} m/s, {beyond} beyond"
            );
            checked += 1;
        }
        assert!(
            checked >= 6,
            "{name}: only {checked} directions had a limit"
        );
    }
}

fn weather(wind_from_deg: f64, current_from_deg: f64, waves_from_deg: f64) -> WeatherState {
    WeatherState {
        wind_mps: 14.0,
        wind_from: wind_from_deg.to_radians(),
        hs_m: 3.5,
        tp_s: 8.5,
        waves_from: waves_from_deg.to_radians(),
        current_mps: 0.6,
        current_from: current_from_deg.to_radians(),
    }
}

#[test]
fn turning_weather_and_heading_together_changes_nothing() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    let site = model(&vessel);
    for case in 0..site.cases.len() {
        for turn in [37.0, 180.0, 301.0] {
            let a = site
                .utilisation(case, &weather(20.0, 250.0, 60.0), 0.0)
                .unwrap();
            let turned = weather(20.0 + turn, 250.0 + turn, 60.0 + turn);
            let b = site
                .utilisation(case, &turned, f64::to_radians(turn))
                .unwrap();
            assert!(
                (a - b).abs() < 1e-9 * a,
                "case {case}, turned {turn}: {a} against {b}"
            );
        }
    }
}

#[test]
fn mirrored_weather_on_a_symmetric_vessel_mirrors_the_utilisation() {
    let vessel = common::symmetric_psv();
    let site = model(&vessel);
    for (wind, current, waves) in [
        (30.0, 100.0, 45.0),
        (135.0, 200.0, 160.0),
        (80.0, 10.0, 90.0),
    ] {
        let a = site
            .breakdown(0, &weather(wind, current, waves), 0.0)
            .unwrap();
        let b = site
            .breakdown(0, &weather(-wind, -current, -waves), 0.0)
            .unwrap();
        let (ua, ub) = (a.utilisation.unwrap(), b.utilisation.unwrap());
        assert!(
            (ua - ub).abs() < 1e-7 * ua,
            "{wind}/{current}/{waves}: {ua} against {ub}"
        );
        assert!((a.design_load[1] + b.design_load[1]).abs() < 1e-6 * a.design_load[1].abs());
    }
}

#[test]
fn no_failure_needs_less_than_the_intact_vessel() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    let site = model(&vessel);
    assert!(site.cases.len() >= 3, "psv-80 has two redundancy groups");
    for heading in (0..360).step_by(45) {
        let w = weather(10.0, 40.0, 20.0);
        let psi = f64::from(heading).to_radians();
        let intact = site.utilisation(0, &w, psi).unwrap();
        for case in 1..site.cases.len() {
            let failed = site.utilisation(case, &w, psi).unwrap();
            assert!(
                failed >= intact * (1.0 - 1e-9),
                "heading {heading}: {failed} < {intact}"
            );
        }
    }
    // the breakdown: every live thruster at most fully used where the whole is under 1
    let b = site.breakdown(0, &weather(10.0, 40.0, 20.0), 0.0).unwrap();
    assert!(b.utilisation.unwrap() < 1.0);
    assert!(
        b.thrusters
            .iter()
            .flatten()
            .all(|&u| (0.0..=1.0 + 1e-7).contains(&u))
    );
    assert!(b.pools.iter().all(|&p| (0.0..=1.0 + 1e-7).contains(&p)));
}

fn series(states: Vec<WeatherState>) -> Series {
    let months = (0..states.len()).map(|k| (k % 12) as u8 + 1).collect();
    Series {
        weather: states.into_iter().map(Some).collect(),
        months,
        first_time: "2000-01-01T00:00:00Z".into(),
        last_time: "2000-01-02T00:00:00Z".into(),
        step_h: 1.0,
    }
}

#[test]
fn operability_of_one_repeated_state_is_all_or_nothing() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    let site = model(&vessel);
    let headings: Vec<f64> = (0..360).step_by(30).map(f64::from).collect();
    let options = OperabilityOptions {
        utilisation_limit: 1.0,
        window_hours: Some(6.0),
        sector_deg: None,
    };
    let state = WeatherState {
        wind_mps: 20.0,
        hs_m: 5.5,
        tp_s: 10.0,
        current_mps: 0.9,
        ..weather(90.0, 90.0, 90.0)
    };
    let s = series(vec![state; 24]);
    let table = utilisation_table(&site, &s, &headings, true).unwrap();
    let report = summarise(&s, &table, &options);
    for (j, &h) in headings.iter().enumerate() {
        let u = site.utilisation(0, &state, h.to_radians()).unwrap();
        let expected = if u <= 1.0 { 1.0 } else { 0.0 };
        assert_eq!(report.intact.workable_share[j], expected, "heading {h}");
        let windows = report.intact.windows.as_ref().unwrap();
        assert_eq!(windows.start_share[j], expected);
        assert_eq!(windows.p50_wait_h[j], (expected == 1.0).then_some(0.0));
    }
    // a beam sea that some headings hold and others do not
    assert!(report.intact.workable_share.contains(&1.0));
    assert!(report.intact.workable_share.contains(&0.0));
}

#[test]
fn best_heading_beats_every_fixed_one_and_failures_never_help() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    let site = model(&vessel);
    let headings: Vec<f64> = (0..360).step_by(20).map(f64::from).collect();
    // weather turning and growing through the day, the current across it
    let states: Vec<WeatherState> = (0..48)
        .map(|k| {
            let k = f64::from(k);
            WeatherState {
                wind_mps: 6.0 + 0.6 * k,
                wind_from: (15.0 * k).to_radians(),
                hs_m: 1.0 + 0.14 * k,
                tp_s: 6.0 + 0.1 * k,
                waves_from: (15.0 * k + 20.0).to_radians(),
                current_mps: 0.5,
                current_from: (90.0 + 7.0 * k).to_radians(),
            }
        })
        .collect();
    let s = series(states);
    let options = OperabilityOptions {
        utilisation_limit: 1.0,
        window_hours: Some(4.0),
        sector_deg: Some((300.0, 60.0)),
    };
    let table = utilisation_table(&site, &s, &headings, true).unwrap();
    let r = summarise(&s, &table, &options);
    let best = &r.best_heading;
    for (j, &fixed) in r.intact.workable_share.iter().enumerate() {
        assert!(
            best.intact.workable_share >= fixed,
            "heading {}",
            headings[j]
        );
    }
    let worst = r.worst_case.as_ref().unwrap();
    for (j, &w) in worst.workable_share.iter().enumerate() {
        assert!(w <= r.intact.workable_share[j]);
        for f in &r.failures {
            assert!(w <= f.case.workable_share[j]);
        }
    }
    let best_worst = best.worst_case.as_ref().unwrap();
    assert!(best_worst.workable_share <= best.intact.workable_share);
    let sector = r.best_in_sector.as_ref().unwrap();
    assert!(sector.intact.workable_share <= best.intact.workable_share);
    assert_eq!(
        sector.headings_deg,
        vec![0.0, 20.0, 40.0, 60.0, 300.0, 320.0, 340.0]
    );
    // the weather is strong enough that the policies and the cases differ, so the checks bite
    assert!(best_worst.workable_share < best.intact.workable_share);
    assert!(
        r.intact
            .workable_share
            .iter()
            .all(|&f| f < best.intact.workable_share)
    );
    // the window curve: longer windows start no more often, the asked length is on it
    let curve = &best.intact.window_curve;
    assert_eq!(curve.len(), WINDOW_CURVE_HOURS.len());
    assert!(
        curve
            .windows(2)
            .all(|w| w[1].start_share <= w[0].start_share)
    );
    assert!(curve[0].start_share > curve[curve.len() - 1].start_share);
    let four = best.intact.windows.as_ref().unwrap();
    let (lo, hi) = (&curve[2], &curve[3]); // 3 h and 6 h bracket the asked 4 h
    assert!(four.start_share <= lo.start_share && four.start_share >= hi.start_share);
    // the chosen heading is the least utilised one of its hour
    for (k, h) in best.intact.heading_deg.iter().enumerate() {
        let chosen = h.unwrap();
        let u = |d: f64| {
            site.utilisation(0, &s.weather[k].unwrap(), d.to_radians())
                .unwrap()
        };
        assert!(headings.iter().all(|&d| u(chosen) <= u(d) + 1e-12));
    }
}

#[test]
fn the_nora3_january_reads_as_metocean_api_writes_it_and_psv80_holds_at_its_best_heading() {
    use dpcap_shared::capability::site::hindcast::{
        Convention, FileConventions, ReadOptions, credit, read_csv,
    };
    let Some(text) = common::nora3_year() else {
        return;
    };
    let conventions = FileConventions::of(&text);
    assert_eq!(conventions.waves, Convention::Towards);
    assert_eq!(
        credit(&text).as_deref(),
        Some("MET Norway (NORA3 hindcast)")
    );
    let reading = ReadOptions {
        conventions,
        ..ReadOptions::default()
    };
    let year = read_csv(&text, &reading).expect("the year reads");
    assert_eq!((year.weather.len(), year.skipped()), (8784, 0));
    // as written the waves run against the wind; read towards, they come with it
    let against = year
        .weather
        .iter()
        .flatten()
        .filter(|w| w.hs_m > 1.5)
        .map(|w| (w.waves_from - w.wind_from).cos())
        .sum::<f64>();
    assert!(
        against > 0.0,
        "waves read as coming with the wind: {against}"
    );
    let january = Series {
        weather: year.weather[..744].to_vec(),
        months: year.months[..744].to_vec(),
        ..year.clone()
    };
    let vessel = Vessel::builtin("psv-80").unwrap();
    let site = model(&vessel);
    let headings: Vec<f64> = (0..36).map(|k| f64::from(k) * 10.0).collect();
    let table = utilisation_table(&site, &january, &headings, false).unwrap();
    let options = OperabilityOptions {
        utilisation_limit: 1.0,
        window_hours: Some(12.0),
        sector_deg: None,
    };
    let r = summarise(&january, &table, &options);
    // docs/validation.md: all January at the best heading, not at heading 0
    assert_eq!(r.best_heading.intact.workable_share, 1.0);
    assert!(
        r.intact.workable_share[0] < 1.0,
        "{}",
        r.intact.workable_share[0]
    );
    assert_eq!(r.best_heading.intact.by_month[0], Some(1.0));
    assert!(
        r.best_heading.intact.by_month[1..]
            .iter()
            .all(Option::is_none)
    );
}

#[test]
fn a_three_cell_scatter_is_the_sum_of_its_workable_cells() {
    use dpcap_shared::capability::site::scatter::{Cell, scatter_operability};
    let vessel = Vessel::builtin("psv-80").unwrap();
    let site = model(&vessel);
    let cell = |hs_m: f64, wind_mps: f64, probability: f64| Cell {
        hs_m,
        tp_s: 4.0 + 1.2 * hs_m,
        probability,
        wind_mps: Some(wind_mps),
        current_mps: Some(0.5),
        from_deg: Some(90.0),
        month: None,
    };
    // calm, fresh and a storm from the east, in parts per thousand
    let cells = [
        cell(1.0, 6.0, 600.0),
        cell(3.5, 15.0, 300.0),
        cell(7.0, 27.0, 100.0),
    ];
    let headings = [0.0, 90.0];
    let r = scatter_operability(&site, &cells, &headings, true, 1.0).unwrap();
    assert_eq!((r.probability_total, r.cells), (1000.0, 3));
    for (j, &h) in headings.iter().enumerate() {
        // by hand: each cell's utilisation at the heading, the workable ones' probability summed
        let by_hand: f64 = cells
            .iter()
            .filter(|c| {
                let w = c.weather(&dpcap_shared::environment::table_2_1::table_2_1(1.0));
                site.utilisation(0, &w, h.to_radians()).unwrap() <= 1.0
            })
            .map(|c| c.probability)
            .sum::<f64>()
            / 1000.0;
        assert_eq!(r.intact.workable_share[j], by_hand, "heading {h}");
    }
    // beam-on (heading 0) to an easterly storm loses cells that head-on (90) keeps
    assert!(r.intact.workable_share[0] < r.intact.workable_share[1]);
    assert!(r.best_heading.intact.workable_share >= r.intact.workable_share[1]);
    let worst = r.worst_case.as_ref().unwrap();
    assert!(
        worst
            .workable_share
            .iter()
            .zip(&r.intact.workable_share)
            .all(|(w, i)| w <= i)
    );
    assert!(r.intact.by_month.is_none(), "cells without months");
}

#[test]
fn site_limits_on_table_2_1_collinear_are_level1s_limiting_winds() {
    use dpcap_shared::capability::site::site_limits::{
        Offsets, SiteRelation, site_limits, weather_at,
    };
    let vessel = Vessel::builtin("psv-80").unwrap();
    let directions: Vec<f64> = (0..360).step_by(30).map(f64::from).collect();
    let l1 = level1(
        &vessel,
        &Level1Options {
            directions_deg: directions.clone(),
            ..Level1Options::default()
        },
    )
    .unwrap();
    let site = model(&vessel);
    let relation = SiteRelation::table_2_1();
    let r = site_limits(&site, &relation, Offsets::default(), &directions, true).unwrap();
    let close = |a: &[f64], b: &[f64], what: &str| {
        for (k, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                (x - y).abs() <= 0.05,
                "{what} at {} deg: {x} against Level 1's {y}",
                directions[k]
            );
        }
    };
    close(&r.intact, &l1.intact.limit_wind_mps, "intact");
    for (f, g) in r.failures.iter().zip(&l1.failures) {
        assert_eq!(f.group, g.group);
        close(&f.limit_wind_mps, &g.limit_wind_mps, &f.group);
    }
    // the utilisation is 1 at a limit below the table's end
    for (k, &d) in directions.iter().enumerate() {
        let v = r.intact[k];
        if v > 0.0 && v < relation.strongest() {
            let u = |wind: f64| {
                site.utilisation(0, &weather_at(&relation, Offsets::default(), d, wind), 0.0)
                    .unwrap()
            };
            assert!(
                u(v) <= 1.0 && u(v + 0.01) > 1.0,
                "{d} deg: {} {}",
                u(v),
                u(v + 0.01)
            );
        }
    }
}

#[test]
fn site_limits_mirror_with_the_weather_on_a_symmetric_vessel() {
    use dpcap_shared::capability::site::site_limits::{Offsets, SiteRelation, site_limits};
    let vessel = common::symmetric_psv();
    let site = model(&vessel);
    let relation = SiteRelation::table_2_1();
    let directions = [30.0, 90.0, 150.0];
    let mirrored = [330.0, 270.0, 210.0];
    let offsets = Offsets {
        waves_deg: 20.0,
        current_deg: 70.0,
    };
    let back = Offsets {
        waves_deg: -20.0,
        current_deg: -70.0,
    };
    let a = site_limits(&site, &relation, offsets, &directions, false).unwrap();
    let b = site_limits(&site, &relation, back, &mirrored, false).unwrap();
    for (x, y) in a.intact.iter().zip(&b.intact) {
        assert!((x - y).abs() <= 0.01, "{x} against {y}");
    }
    // the current across the wind changes the limits: the offsets are not ignored
    let collinear = site_limits(&site, &relation, Offsets::default(), &directions, false).unwrap();
    assert!(
        a.intact
            .iter()
            .zip(&collinear.intact)
            .any(|(x, y)| (x - y).abs() > 0.1)
    );
}

#[test]
fn something_binds_beyond_the_limit_and_nothing_is_overdrawn_within_it() {
    // the thrusters at the largest scale of a load too large: a thruster or a pool at its
    // limit (else the scale could grow); within the limit none above it
    let vessel = Vessel::builtin("psv-80").unwrap();
    let site = model(&vessel);
    let mut beyond = 0;
    for case in 0..site.cases.len() {
        for (wind, heading) in [
            (12.0, 0.0),
            (20.0, 0.0),
            (30.0, 45.0),
            (35.0, 90.0),
            (25.0, 300.0),
        ] {
            let w = WeatherState {
                wind_mps: wind,
                hs_m: 0.2 * wind,
                tp_s: 4.0 + 0.3 * wind,
                ..weather(90.0, 120.0, 80.0)
            };
            let b = site.breakdown(case, &w, heading).unwrap();
            let most = b
                .thrusters
                .iter()
                .flatten()
                .chain(&b.pools)
                .fold(0.0_f64, |m, &u| m.max(u));
            match b.utilisation {
                Some(u) if u > 1.0 => {
                    beyond += 1;
                    assert!(
                        (most - 1.0).abs() < 1e-6,
                        "case {case}, {wind} m/s: at most {most} beyond the limit ({u})"
                    );
                }
                Some(_) => assert!(
                    most <= 1.0 + 1e-7,
                    "case {case}, {wind} m/s: {most} within the limit"
                ),
                None => {}
            }
        }
    }
    assert!(
        beyond >= 3,
        "only {beyond} states beyond the limit: the check would be vacuous"
    );
}
