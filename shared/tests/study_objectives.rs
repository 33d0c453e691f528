//! A design study's site objectives (issue 22) as a design office checks them, on psv-80's bow
//! tunnels over a month of MET Norway's NORA3 hindcast (southern North Sea, January 2000):
//! - an operability variant is `dpcap operability`'s shares on the vessel with the tunnels'
//!   power set by hand (a hindcast and a built-in site's scatter);
//! - in the 2016 edition more tunnel power never lowers the intact workable share (at the best
//!   heading and at each fixed one);
//! - the least power for a share target (90 % in the worst single failure, at an operator's
//!   40 % utilisation) meets it and the value below does not;
//! - a Level 2-Site variant is `site_limits` on the vessel set by hand, and the least power for
//!   a limiting-wind target meets it where the value below does not.

mod common;

use dpcap_shared::Vessel;
use dpcap_shared::capability::site::builtin_sites::builtin_site;
use dpcap_shared::capability::site::hindcast::{FileConventions, ReadOptions, read_csv};
use dpcap_shared::capability::site::operability::{
    OperabilityOptions, Series, summarise, utilisation_table,
};
use dpcap_shared::capability::site::scatter::scatter_operability;
use dpcap_shared::capability::site::site_limits::{Offsets, SiteRelation, site_limits};
use dpcap_shared::capability::site::utilisation::{SiteModel, SiteOptions};
use dpcap_shared::capability::study::design::{Axis, Design, Link};
use dpcap_shared::capability::study::objectives::{Level2SiteSpec, OperabilitySpec, StudyWeather};
use dpcap_shared::capability::study::searches::figure;
use dpcap_shared::capability::study::targets::Target;
use dpcap_shared::capability::study::{Objective, Study, StudyReport, Variant, run_study};
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::parallel::AllVariants;

/// January 2000 of the NORA3 year, read as metocean-api writes it; None where the file is
/// absent (the test says so).
fn january() -> Option<Series> {
    let text = common::nora3_year()?;
    let reading = ReadOptions {
        conventions: FileConventions::of(&text),
        ..ReadOptions::default()
    };
    let year = read_csv(&text, &reading).expect("the year reads");
    Some(Series {
        weather: year.weather[..744].to_vec(),
        months: year.months[..744].to_vec(),
        last_time: "2000-01-31T23:00:00Z".into(),
        ..year
    })
}

fn headings() -> Vec<f64> {
    (0..12).map(|k| f64::from(k) * 30.0).collect()
}

/// Both bow tunnels at each of `values` kW (BT2 follows BT1).
fn tunnels(values: Vec<f64>) -> (Vec<Axis>, Vec<Link>) {
    (
        vec![Axis {
            path: "thrusters.BT1.power_kw".into(),
            values,
        }],
        vec![Link {
            path: "thrusters.BT2.power_kw".into(),
            follows: "thrusters.BT1.power_kw".into(),
        }],
    )
}

/// psv-80 with both tunnels at `kw`, set on the vessel's own fields (not through the paths).
fn tunnels_by_hand(kw: f64) -> Vessel {
    let mut v = Vessel::builtin("psv-80").unwrap();
    for t in v.thrusters.iter_mut().filter(|t| t.name.starts_with("BT")) {
        t.power_kw = Some(kw);
    }
    v
}

fn study(values: Vec<f64>, objective: Objective, target: Option<Target>) -> StudyReport {
    let (axes, links) = tunnels(values);
    let s = Study {
        design: Design::Full,
        axes,
        links,
        objective,
        target,
        resolution: None,
    };
    run_study(&Vessel::builtin("psv-80").unwrap(), &s, &AllVariants).unwrap()
}

/// A site that takes the tunnels' help for more than the calmest hours: psv-80 holds all
/// January at its best heading at the limit itself, not at an operator's 40 %.
const GUIDELINE: f64 = 0.4;

fn operability(site: SiteOptions, failures: bool, weather: StudyWeather) -> Objective {
    operability_at(site, failures, weather, 1.0)
}

fn operability_at(
    site: SiteOptions,
    failures: bool,
    weather: StudyWeather,
    limit: f64,
) -> Objective {
    Objective::Operability(OperabilitySpec {
        site,
        headings_deg: headings(),
        failures,
        utilisation_limit: limit,
        weather,
    })
}

/// `(best heading, per heading)` of every condition of a variant: intact, groups, worst case.
fn shares_of(v: &Variant) -> Vec<(f64, Vec<f64>)> {
    let o = v.operability.as_ref().expect("an operability result");
    let mut all = vec![(o.intact.best_heading, o.intact.per_heading.clone())];
    all.extend(
        o.failures
            .iter()
            .map(|f| (f.shares.best_heading, f.shares.per_heading.clone())),
    );
    all.extend(
        o.worst_case
            .iter()
            .map(|w| (w.best_heading, w.per_heading.clone())),
    );
    all
}

#[test]
fn an_operability_variant_is_dpcap_operability_on_the_vessel_set_by_hand() {
    let Some(series) = january() else { return };
    let weather = StudyWeather::Hindcast {
        series: series.clone(),
    };
    let r = study(
        vec![500.0, 900.0],
        operability(SiteOptions::default(), true, weather),
        None,
    );
    assert_eq!(
        (r.objective.as_str(), r.figure.unit.as_str()),
        ("operability", "share")
    );
    for v in &r.variants {
        let kw = v.values["thrusters.BT1.power_kw"];
        let vessel = tunnels_by_hand(kw);
        let model = SiteModel::new(&vessel, SiteOptions::default()).unwrap();
        let table = utilisation_table(&model, &series, &headings(), true).unwrap();
        let options = OperabilityOptions {
            utilisation_limit: 1.0,
            window_hours: None,
            sector_deg: None,
        };
        let own = summarise(&series, &table, &options);
        let mut by_hand = vec![(
            own.best_heading.intact.workable_share,
            own.intact.workable_share.clone(),
        )];
        for (f, b) in own.failures.iter().zip(&own.best_heading.failures) {
            by_hand.push((b.case.workable_share, f.case.workable_share.clone()));
        }
        let (w, b) = (
            own.worst_case.unwrap(),
            own.best_heading.worst_case.unwrap(),
        );
        by_hand.push((b.workable_share, w.workable_share));
        assert_eq!(shares_of(v), by_hand, "tunnels at {kw} kW");
        assert_eq!(
            figure(v),
            Some(b.workable_share),
            "the worst case's best heading"
        );
        assert!(v.installed_thrust_n.unwrap() > 0.0);
    }
    // a built-in site's scatter: the same as dpcap operability --site
    let site = builtin_site("north-atlantic").unwrap();
    let cells = StudyWeather::Scatter {
        cells: site.cells.clone(),
    };
    let r = study(
        vec![600.0],
        operability(SiteOptions::default(), false, cells),
        None,
    );
    let vessel = tunnels_by_hand(600.0);
    let model = SiteModel::new(&vessel, SiteOptions::default()).unwrap();
    let own = scatter_operability(&model, &site.cells, &headings(), false, 1.0).unwrap();
    let o = r.variants[0].operability.as_ref().unwrap();
    assert_eq!(o.intact.per_heading, own.intact.workable_share);
    assert_eq!(
        o.intact.best_heading,
        own.best_heading.intact.workable_share
    );
    assert!(o.worst_case.is_none() && o.failures.is_empty());
}

/// The 2016 edition: the tunnels' thrust follows their power.
fn site_2016() -> SiteOptions {
    SiteOptions {
        edition: Edition::Dnv2016,
        ..SiteOptions::default()
    }
}

/// Intact, 2016 edition, at the guideline's utilisation: a share per power.
fn intact_shares_2016(series: &Series, powers: Vec<f64>) -> StudyReport {
    study(powers, guideline_2016(series), None)
}

fn guideline_2016(series: &Series) -> Objective {
    let weather = StudyWeather::Hindcast {
        series: series.clone(),
    };
    operability_at(site_2016(), false, weather, GUIDELINE)
}

#[test]
fn in_the_2016_edition_more_tunnel_power_never_lowers_the_intact_workable_share() {
    let Some(series) = january() else { return };
    let powers: Vec<f64> = (1..=6).map(|k| f64::from(k) * 200.0).collect();
    let r = intact_shares_2016(&series, powers);
    let shares: Vec<Vec<(f64, Vec<f64>)>> = r.variants.iter().map(shares_of).collect();
    for pair in shares.windows(2) {
        let (lo, hi) = (&pair[0][0], &pair[1][0]);
        assert!(hi.0 >= lo.0, "best heading: {shares:?}");
        for j in 0..lo.1.len() {
            assert!(hi.1[j] >= lo.1[j], "heading {}: {shares:?}", headings()[j]);
        }
    }
    // the power buys hours at every fixed heading (the best heading holds all January at
    // 200 kW already): the check is not of a flat line
    let (first, last) = (&shares[0][0].1, &shares[shares.len() - 1][0].1);
    assert!(
        first.iter().zip(last).all(|(a, b)| b > a),
        "{first:?} {last:?}"
    );
}

#[test]
fn the_least_power_for_a_workable_share_meets_it_and_the_value_below_does_not() {
    let Some(series) = january() else { return };
    let powers: Vec<f64> = (1..=6).map(|k| f64::from(k) * 200.0).collect();
    // the worst single failure at the guideline: 85 % of January at 200 kW, 99 % at 1200 kW
    let weather = StudyWeather::Hindcast {
        series: series.clone(),
    };
    let objective = operability_at(site_2016(), true, weather, GUIDELINE);
    let target: Target = "90%".parse().unwrap();
    let r = study(powers, objective, Some(target));
    let least = r.least.as_ref().unwrap();
    let (found, below) = (least.value.unwrap(), least.below.unwrap());
    assert!(least.failing_above.is_empty(), "{least:?}");
    // by hand: the vessel with the tunnels at the found value and at the one below, the worst
    // case's share at the best heading
    let share_at = |kw: f64| {
        let vessel = tunnels_by_hand(kw);
        let model = SiteModel::new(&vessel, site_2016()).unwrap();
        let table = utilisation_table(&model, &series, &headings(), true).unwrap();
        let options = OperabilityOptions {
            utilisation_limit: GUIDELINE,
            window_hours: None,
            sector_deg: None,
        };
        let own = summarise(&series, &table, &options);
        own.best_heading.worst_case.unwrap().workable_share
    };
    assert!(share_at(found) >= 0.9, "{found} kW");
    assert!(share_at(below) < 0.9, "{below} kW");
    assert_eq!(found - below, 200.0);
    // the least power over the axis is the same variant: power rises with the axis
    assert_eq!(r.least_power.as_ref().unwrap().variant, least.variant);
    // the CSV carries the objective's columns
    let csv = r.to_csv();
    assert!(
        csv.lines().next().unwrap().ends_with(
            "status,intact_best_heading_workable_share,worst_case_best_heading_workable_share"
        ),
        "{csv}"
    );
}

/// The waves 30 deg and the current 45 deg the other way off the wind.
const OFFSETS: Offsets = Offsets {
    waves_deg: 30.0,
    current_deg: -45.0,
};

/// `dpcap site`'s limits of psv-80 with both tunnels at `kw` set by hand, Table 2-1, OFFSETS.
fn limits_by_hand(kw: f64) -> dpcap_shared::capability::site::site_limits::SiteLimits {
    let vessel = tunnels_by_hand(kw);
    let model = SiteModel::new(&vessel, SiteOptions::default()).unwrap();
    let relation = SiteRelation::table_2_1();
    site_limits(&model, &relation, OFFSETS, &headings(), true).unwrap()
}

fn level2_site(failures: bool) -> Objective {
    Objective::Level2Site(Level2SiteSpec {
        site: SiteOptions::default(),
        relation: None,
        offsets: OFFSETS,
        directions_deg: headings(),
        failures,
    })
}

#[test]
fn a_level2_site_variant_is_site_limits_by_hand_and_a_wind_target_finds_its_least_power() {
    let powers: Vec<f64> = (3..=12).map(|k| f64::from(k) * 100.0).collect();
    let r = study(powers.clone(), level2_site(true), None);
    assert_eq!(r.objective, "level2-site");
    for v in &r.variants {
        let kw = v.values["thrusters.BT1.power_kw"];
        let own = limits_by_hand(kw);
        let l = v.level2_site.as_ref().unwrap();
        assert_eq!(l.intact, own.intact, "{kw} kW");
        assert_eq!(l.worst_case, own.worst_case, "{kw} kW");
        let worst = &own.worst_case.unwrap().limit_wind_mps;
        let mean = worst.iter().sum::<f64>() / worst.len() as f64;
        assert_eq!(figure(v), Some(mean));
    }
    // a least-wind target halfway between the weakest and the strongest variant's
    let least_of = |v: &Variant| v.level2_site.as_ref().unwrap().least_mps().unwrap();
    let (lo, hi) = (
        least_of(&r.variants[0]),
        least_of(&r.variants[powers.len() - 1]),
    );
    assert!(
        hi > lo,
        "the tunnels' power moves the worst case's least limit"
    );
    let wind = 0.5 * (lo + hi);
    let asked = Study {
        design: Design::Full,
        axes: tunnels(powers).0,
        links: tunnels(vec![]).1,
        objective: level2_site(true),
        target: Some(Target::LimitWind {
            limit_wind_mps: wind,
        }),
        resolution: None,
    };
    let report = asked.report("psv-80", r.variants.clone());
    let least = report.least.as_ref().unwrap();
    let (found, below) = (least.value.unwrap(), least.below.unwrap());
    let by_hand = |kw: f64| {
        let w = limits_by_hand(kw).worst_case.unwrap().limit_wind_mps;
        w.into_iter().fold(f64::INFINITY, f64::min)
    };
    assert!(by_hand(found) >= wind, "{found} kW");
    assert!(by_hand(below) < wind, "{below} kW");
    // a share target does not fit this objective: no variant is judged by it
    let share = Target::WorkableShare {
        workable_share: 0.5,
    };
    assert_eq!(asked.objective.meets(&share, &r.variants[0]), None);
    assert!(share.fits("level2-site").is_err());
}
