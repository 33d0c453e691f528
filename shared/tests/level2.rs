//! DNV-ST-0111 Level 2 as a DP engineer checks it:
//! - Level 2 fed Level 1's own formulas, tabulated every 10 deg, with factor 1.25 is Level 1:
//!   the same DP number in every direction, the limiting winds within 0.05 m/s (full scale), on
//!   psv-80 (full scale, two failure cases) and the tug (model scale);
//! - the loads it compares at Level 1's B and D numbers are then Level 1's;
//! - a half table (0 to 180 deg, mirrored) is the full one on a port-starboard symmetric hull;
//! - the per-type factors act on their own load: a wind table doubled with half the wind factor
//!   gives the same capability, and a lighter current factor never lowers it.

mod common;

use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::{InOrder, Level1Options, level1_hull};
use dpcap_shared::capability::level2::{Level2Report, level2_with};
use dpcap_shared::environment::level2_loads::tabulate_level1;
use dpcap_shared::environment::table_2_1::table_2_1;
use dpcap_shared::thrust::Edition;
use dpcap_shared::vessel::load_coefficients::{CoefficientTable, Level2Loads, WaveDriftTable};

fn options() -> Level1Options {
    Level1Options {
        edition: Edition::Dnv2021,
        directions_deg: (0..36).map(|k| f64::from(k) * 10.0).collect(),
        dynamic_factor: 1.25,
    }
}

/// Level 1's formulas as tables: every 10 deg, the wave drift at periods every 0.05 s (at the
/// vessel's scale) to past Table 2-1's longest.
fn level1_as_tables(vessel: &Vessel) -> Level2Loads {
    let hull = level1_hull(vessel).unwrap();
    let scale = vessel.froude_scale.sqrt();
    let longest = table_2_1(vessel.froude_scale)
        .iter()
        .map(|r| r.sea.tp_s)
        .fold(0.0, f64::max);
    let periods: Vec<f64> = (1..)
        .map(|k| f64::from(k) * 0.05 / scale)
        .take_while(|&t| t <= longest + 0.1 / scale)
        .collect();
    tabulate_level1(&hull, 10.0, &periods)
}

fn level2_of(vessel: &Vessel, tables: Level2Loads) -> Level2Report {
    let mut v = vessel.clone();
    v.level2 = Some(tables);
    v.validate().expect("the tables are a valid vessel's");
    level2_with(&v, &options(), &InOrder).unwrap()
}

fn assert_same_capability(name: &str, r: &Level2Report) {
    // 0.05 m/s at full scale, Froude-scaled
    let tolerance = 0.05 / r.level1.froude_scale.sqrt();
    let cases = [(&r.level1.intact, &r.level2.intact)]
        .into_iter()
        .map(|(a, b)| {
            (
                &a.dp_number,
                &b.dp_number,
                &a.limit_wind_mps,
                &b.limit_wind_mps,
            )
        })
        .chain(
            r.level1
                .failures
                .iter()
                .zip(&r.level2.failures)
                .map(|(a, b)| {
                    (
                        &a.dp_number,
                        &b.dp_number,
                        &a.limit_wind_mps,
                        &b.limit_wind_mps,
                    )
                }),
        );
    for (n1, n2, w1, w2) in cases {
        assert_eq!(n1, n2, "{name}: DP numbers");
        for (k, (a, b)) in w1.iter().zip(w2).enumerate() {
            assert!(
                (a - b).abs() <= tolerance,
                "{name} at {} deg: Level 1 {a} m/s, Level 2 {b} m/s",
                r.directions_deg[k]
            );
        }
    }
    assert_eq!(r.level1.numbers, r.level2.numbers, "{name}");
    assert!(
        r.notation.starts_with("DP capability-L2("),
        "{}",
        r.notation
    );
    assert_eq!(
        r.notation.trim_start_matches("DP capability-L2"),
        r.level1.notation.trim_start_matches("DP capability-L1")
    );
}

#[test]
fn level2_fed_level1s_own_coefficients_is_level1() {
    for name in ["psv-80", "tug-model"] {
        let vessel = Vessel::builtin(name).unwrap();
        let r = level2_of(&vessel, level1_as_tables(&vessel));
        assert_same_capability(name, &r);
        assert_eq!(r.from_tables, ["wind", "current", "wave_drift"]);
        // the loads compared at B (and D) are Level 1's, at the tables' directions and periods
        assert_eq!(r.comparison[0].number, "B");
        for c in &r.comparison {
            for (a, b) in c.level1.iter().zip(&c.level2) {
                for k in 0..3 {
                    let scale = a.design[k].abs().max(1.0);
                    assert!(
                        (a.design[k] - b.design[k]).abs() <= 2e-3 * scale,
                        "{name} {}: {a:?} {b:?}",
                        c.number
                    );
                }
            }
        }
    }
    // psv-80 has two redundancy groups: D is compared too
    let psv = Vessel::builtin("psv-80").unwrap();
    let r = level2_of(&psv, level1_as_tables(&psv));
    assert_eq!(r.comparison.len(), 2);
    assert_eq!(r.comparison[1].number, "D");
    assert_eq!(Some(r.comparison[1].dp_number), r.level1.numbers.d);
}

fn half(t: &CoefficientTable) -> CoefficientTable {
    let keep = t.directions_deg.iter().filter(|&&d| d <= 180.0).count();
    CoefficientTable {
        reference: t.reference,
        directions_deg: t.directions_deg[..keep].to_vec(),
        cx: t.cx[..keep].to_vec(),
        cy: t.cy[..keep].to_vec(),
        cn: t.cn[..keep].to_vec(),
    }
}

#[test]
fn a_mirrored_half_table_is_the_full_one_on_a_symmetric_hull() {
    let vessel = common::symmetric_psv();
    let full = level1_as_tables(&vessel);
    let drift = full.wave_drift.as_ref().unwrap();
    let keep = drift.directions_deg.iter().filter(|&&d| d <= 180.0).count();
    let rows = |m: &[Vec<f64>]| m.iter().map(|r| r[..keep].to_vec()).collect();
    let halved = Level2Loads {
        wind: full.wind.as_ref().map(half),
        current: full.current.as_ref().map(half),
        wave_drift: Some(WaveDriftTable {
            length_m: drift.length_m,
            directions_deg: drift.directions_deg[..keep].to_vec(),
            periods_s: drift.periods_s.clone(),
            cx: rows(&drift.cx),
            cy: rows(&drift.cy),
            cn: rows(&drift.cn),
        }),
        ..full.clone()
    };
    let a = level2_of(&vessel, full);
    let b = level2_of(&vessel, halved);
    assert_eq!(a.level2.intact.dp_number, b.level2.intact.dp_number);
    for (x, y) in a
        .level2
        .intact
        .limit_wind_mps
        .iter()
        .zip(&b.level2.intact.limit_wind_mps)
    {
        assert!((x - y).abs() < 0.02, "{x} {y}");
    }
}

#[test]
fn each_factor_acts_on_its_own_load() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    let base = level1_as_tables(&vessel);
    let mut doubled = base.clone();
    if let Some(w) = doubled.wind.as_mut() {
        for v in w.cx.iter_mut().chain(&mut w.cy).chain(&mut w.cn) {
            *v *= 2.0;
        }
    }
    doubled.dynamic_factors.wind = base.dynamic_factors.wind / 2.0;
    let a = level2_of(&vessel, base.clone());
    let b = level2_of(&vessel, doubled);
    for (x, y) in a
        .level2
        .intact
        .limit_wind_mps
        .iter()
        .zip(&b.level2.intact.limit_wind_mps)
    {
        assert!((x - y).abs() < 0.02, "{x} {y}");
    }
    let mut lighter = base.clone();
    lighter.dynamic_factors.current = 1.0;
    let c = level2_of(&vessel, lighter);
    let winds = |r: &Level2Report| r.level2.intact.limit_wind_mps.clone();
    let (heavy, light) = (winds(&a), winds(&c));
    assert!(heavy.iter().zip(&light).all(|(h, l)| l + 0.02 >= *h));
    // and it matters somewhere: the current is a real share of the load
    assert!(heavy.iter().zip(&light).any(|(h, l)| l - h > 0.1));
}

#[test]
fn site_questions_take_the_vessels_tables_and_level1s_give_level1s_answer() {
    use dpcap_shared::capability::site::utilisation::{SiteModel, SiteOptions};
    use dpcap_shared::capability::site::weather::WeatherState;
    let vessel = Vessel::builtin("psv-80").unwrap();
    let mut with_tables = vessel.clone();
    with_tables.level2 = Some(level1_as_tables(&vessel));
    // wind, waves and current each from its own direction, on a 10 deg grid of relative
    // directions (the tables' points) and between them
    let w = WeatherState {
        wind_mps: 15.0,
        wind_from: 30f64.to_radians(),
        hs_m: 3.5,
        tp_s: 8.7,
        waves_from: 50f64.to_radians(),
        current_mps: 0.8,
        current_from: 120f64.to_radians(),
    };
    let a = SiteModel::new(&vessel, SiteOptions::default()).unwrap();
    let b = SiteModel::new(&with_tables, SiteOptions::default()).unwrap();
    for heading in [0.0, 10.0, 90.0, 200.0, 270.0, 335.0] {
        let psi = f64::to_radians(heading);
        let (ua, ub) = (
            a.utilisation(0, &w, psi).unwrap(),
            b.utilisation(0, &w, psi).unwrap(),
        );
        let tolerance = if heading % 10.0 == 0.0 { 2e-3 } else { 0.05 };
        assert!((ua - ub).abs() <= tolerance * ua, "{heading}: {ua} {ub}");
    }
    // and the tables are what it uses: doubled wind coefficients need more thrust
    let mut heavier = with_tables.clone();
    if let Some(t) = heavier.level2.as_mut().and_then(|l| l.wind.as_mut()) {
        t.cy.iter_mut().for_each(|c| *c *= 2.0);
    }
    let c = SiteModel::new(&heavier, SiteOptions::default()).unwrap();
    let beam = f64::to_radians(120.0); // the wind 90 deg off the bow
    assert!(c.utilisation(0, &w, beam).unwrap() > b.utilisation(0, &w, beam).unwrap() * 1.1);
}

#[test]
fn a_vessel_without_level2_data_is_told_what_it_lacks() {
    let vessel = Vessel::builtin("psv-80").unwrap();
    let e = level2_with(&vessel, &options(), &InOrder)
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("level2: is required for Level 2"), "{e}");
}
