//! Design studies as a design office checks them (issue 22's first part): psv-80's bow-tunnel
//! power varied, each variant's Level 1 against the vessel's own.
//! - the variant at the vessel's own value is the vessel's own Level 1, exactly;
//! - in the 2016 edition more tunnel power never lowers a number;
//! - the least power for a target notation meets it, and the value below does not; refined by
//!   bisection (or by quarters where more power lowers a number), the same within the
//!   resolution;
//! - a variant the vessel cannot take fails with the validation's reason, and the study goes on;
//! - the least installed power over two axes meets the target and nothing with less does; the
//!   Pareto front dominates every other variant; a tornado centres on the base vessel.

use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::{Level1Options, level1};
use dpcap_shared::capability::study::design::{Axis, Design, Link};
use dpcap_shared::capability::study::least::Method;
use dpcap_shared::capability::study::searches::capability_mps;
use dpcap_shared::capability::study::{
    Level1Objective, Objective, Study, VariantsInOrder, level1_study, run_study,
};
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::parallel::AllVariants;

fn bt1(values: Vec<f64>) -> Vec<Axis> {
    vec![Axis {
        path: "thrusters.BT1.power_kw".into(),
        values,
    }]
}

/// `vessel` with both bow tunnels at `kw`, set on its own fields (not through a study's paths).
fn tunnels_at(vessel: &Vessel, kw: f64) -> Vessel {
    let mut v = vessel.clone();
    for t in v.thrusters.iter_mut().filter(|t| t.name.starts_with("BT")) {
        t.power_kw = Some(kw);
    }
    v
}

fn powers() -> Vec<f64> {
    (6..=12).map(|k| f64::from(k) * 100.0).collect()
}

#[test]
fn the_variant_at_the_vessels_own_value_is_its_own_level1_exactly() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options::default();
    let r = level1_study(
        &psv,
        Design::Full,
        bt1(powers()),
        vec![],
        &options,
        None,
        &AllVariants,
    )
    .unwrap();
    assert_eq!(r.variants.len(), 7);
    let own: Level1Objective = level1(&psv, &options).unwrap().into();
    let at_900 = &r.variants[3];
    assert_eq!(at_900.values["thrusters.BT1.power_kw"], 900.0);
    assert_eq!(at_900.level1.as_ref(), Some(&own));
    assert_eq!(at_900.installed_power_kw, Some(5800.0));
    // on all cores as in order
    let in_order = level1_study(
        &psv,
        Design::Full,
        bt1(powers()),
        vec![],
        &options,
        None,
        &VariantsInOrder,
    );
    assert_eq!(in_order.unwrap(), r);
}

/// Each variant is the vessel with that value in the named field: a study's path and a field
/// set by hand give the same Level 1, for every value of the axis.
#[test]
fn every_variant_equals_the_vessel_with_its_field_set_by_hand() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options::default();
    let r = level1_study(
        &psv,
        Design::Full,
        vec![Axis {
            path: "thrusters.AZ2.y".into(),
            values: vec![4.0, 5.5, 7.0],
        }],
        vec![],
        &options,
        None,
        &AllVariants,
    )
    .unwrap();
    for v in &r.variants {
        let y = v.values["thrusters.AZ2.y"];
        let mut by_hand = psv.clone();
        let az2 = by_hand
            .thrusters
            .iter_mut()
            .find(|t| t.name == "AZ2")
            .unwrap();
        az2.y = y;
        let own: Level1Objective = level1(&by_hand, &options).unwrap().into();
        assert_eq!(v.level1.as_ref(), Some(&own), "AZ2 at y = {y}");
    }
    // and the positions matter: the variants are not all one vessel
    assert_ne!(r.variants[0].level1, r.variants[2].level1);
}

#[test]
fn in_the_2016_edition_more_tunnel_power_never_lowers_a_number() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options {
        edition: Edition::Dnv2016,
        ..Level1Options::default()
    };
    let r = level1_study(
        &psv,
        Design::Full,
        bt1(powers()),
        vec![],
        &options,
        None,
        &AllVariants,
    )
    .unwrap();
    let numbers: Vec<[u8; 4]> = r
        .variants
        .iter()
        .map(|v| {
            let n = v.level1.as_ref().unwrap().numbers;
            [n.a, n.b, n.c.unwrap_or(0), n.d.unwrap_or(0)]
        })
        .collect();
    for w in numbers.windows(2) {
        assert!((0..4).all(|k| w[1][k] >= w[0][k]), "{numbers:?}");
    }
    // and the power buys something: the check is not of a flat line
    assert_ne!(numbers[0], numbers[numbers.len() - 1]);
}

#[test]
fn the_least_power_for_d_4_meets_it_and_the_value_below_does_not() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options::default();
    let links = vec![Link {
        path: "thrusters.BT2.power_kw".into(),
        follows: "thrusters.BT1.power_kw".into(),
    }];
    let values: Vec<f64> = (6..=16).map(|k| f64::from(k) * 100.0).collect();
    let target = "L1(0, 0, NA, 4)".parse().unwrap();
    let r = level1_study(
        &psv,
        Design::Full,
        bt1(values),
        links,
        &options,
        Some(target),
        &AllVariants,
    )
    .unwrap();
    let least = r.least.as_ref().unwrap();
    let (found, below) = (least.value.unwrap(), least.below.unwrap());
    // both tunnels' power set on the vessel's own fields (not through the study's paths),
    // Level 1 computed afresh
    let d_at = |kw: f64| {
        let v = tunnels_at(&psv, kw);
        level1(&v, &options).unwrap().numbers.d.unwrap()
    };
    assert!(d_at(found) >= 4, "{found}");
    assert!(d_at(below) < 4, "{below}");
    assert_eq!(found - below, 100.0);
}

/// The grid's bracket narrowed by bisection (the 2016 edition: the numbers never fall as the
/// power rises, so the grid is monotone): the value found meets A >= 8 and the one below, within
/// the resolution, does not, both checked on the vessel's own fields with Level 1 afresh.
#[test]
fn the_least_power_refined_by_bisection_meets_a_8_and_the_value_a_resolution_below_does_not() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options {
        edition: Edition::Dnv2016,
        ..Level1Options::default()
    };
    let study = Study {
        design: Design::Full,
        axes: bt1(powers()),
        links: vec![Link {
            path: "thrusters.BT2.power_kw".into(),
            follows: "thrusters.BT1.power_kw".into(),
        }],
        objective: Objective::Level1 {
            options: options.clone(),
            details: false,
        },
        target: Some("L1(8, 0, NA, NA)".parse().unwrap()),
        resolution: Some(5.0),
    };
    study.check_resolution().unwrap();
    let r = run_study(&psv, &study, &AllVariants).unwrap();
    let least = r.least.as_ref().unwrap();
    let refinement = least.refinement.as_ref().unwrap();
    assert_eq!(refinement.method, Method::Bisection);
    assert_eq!(
        (refinement.grid_value, refinement.grid_below),
        (1000.0, 900.0)
    );
    // 100 kW to 5 in halvings: five midpoints, each a variant after the grid's seven
    assert_eq!(refinement.evaluated.len(), 5);
    assert_eq!(r.variants.len(), 12);
    let (found, below) = (least.value.unwrap(), least.below.unwrap());
    assert!(
        found > 900.0 && found <= 1000.0 && found - below <= 5.0,
        "{found} {below}"
    );
    assert_eq!(
        r.variants[least.variant.unwrap()].values["thrusters.BT2.power_kw"],
        found
    );
    let a_at = |kw: f64| {
        let v = tunnels_at(&psv, kw);
        level1(&v, &options).unwrap().numbers.a
    };
    assert!(a_at(found) >= 8, "{found}");
    assert!(a_at(below) < 8, "{below}");
    // the same search in order: the same rounds
    assert_eq!(run_study(&psv, &study, &VariantsInOrder).unwrap(), r);
}

/// Where more power lowers a number (the 2021 edition: AZ1 above about 3400 kW drops A from 8
/// to 7) the grid is not monotone, and the bracket is refined by quarters, not bisection; the
/// value found meets A >= 8 and the one below it does not, both on the vessel's own field.
#[test]
fn a_non_monotone_axis_is_refined_by_quarters_and_its_least_meets_a_8() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options::default();
    let study = Study {
        design: Design::Full,
        axes: vec![Axis {
            path: "thrusters.AZ1.power_kw".into(),
            values: (0..=8).map(|k| f64::from(k) * 500.0).collect(),
        }],
        links: vec![],
        objective: Objective::Level1 {
            options: options.clone(),
            details: false,
        },
        target: Some("L1(8, 0, NA, NA)".parse().unwrap()),
        resolution: Some(5.0),
    };
    let r = run_study(&psv, &study, &AllVariants).unwrap();
    let least = r.least.as_ref().unwrap();
    assert_eq!(
        least.failing_above,
        vec![3500.0, 4000.0],
        "more power, A = 7"
    );
    let refinement = least.refinement.as_ref().unwrap();
    assert_eq!(refinement.method, Method::Grid);
    assert_eq!(
        (refinement.grid_value, refinement.grid_below),
        (1000.0, 500.0)
    );
    let (found, below) = (least.value.unwrap(), least.below.unwrap());
    assert!(found - below <= 5.0, "{found} {below}");
    let a_at = |kw: f64| {
        let mut v = psv.clone();
        let az1 = v.thrusters.iter_mut().find(|t| t.name == "AZ1").unwrap();
        az1.power_kw = Some(kw);
        level1(&v, &options).unwrap().numbers.a
    };
    assert!(a_at(found) >= 8, "{found}");
    assert!(a_at(below) < 8, "{below}");
    // no value evaluated below the one found meets the target
    let variants = &r.variants[9..];
    assert!(variants.iter().all(|v| {
        v.values["thrusters.AZ1.power_kw"] >= found || v.level1.as_ref().unwrap().numbers.a < 8
    }));
}

#[test]
fn a_variant_the_vessel_cannot_take_fails_with_its_reason_and_the_study_goes_on() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options::default();
    let r = level1_study(
        &psv,
        Design::Full,
        vec![Axis {
            path: "hull.lpp".into(),
            values: vec![-1.0, 80.0],
        }],
        vec![],
        &options,
        None,
        &VariantsInOrder,
    )
    .unwrap();
    assert!(
        r.variants[0].status.contains("hull.lpp"),
        "{}",
        r.variants[0].status
    );
    assert!(r.variants[0].level1.is_none());
    assert_eq!(r.variants[0].installed_power_kw, None);
    assert_eq!(r.variants[1].status, "ok");
    let own = level1(&psv, &options).unwrap();
    assert_eq!(
        r.variants[1].level1.as_ref().unwrap().notation,
        own.notation
    );
}

/// The tunnels' power (BT2 with BT1) and the azimuths' (AZ2 with AZ1).
fn tunnels_and_azimuths() -> (Vec<Axis>, Vec<Link>) {
    let link = |path: &str, follows: &str| Link {
        path: path.into(),
        follows: follows.into(),
    };
    let axes = vec![
        Axis {
            path: "thrusters.BT1.power_kw".into(),
            values: vec![600.0, 900.0, 1200.0, 1500.0],
        },
        Axis {
            path: "thrusters.AZ1.power_kw".into(),
            values: vec![1600.0, 2000.0, 2400.0],
        },
    ];
    let links = vec![
        link("thrusters.BT2.power_kw", "thrusters.BT1.power_kw"),
        link("thrusters.AZ2.power_kw", "thrusters.AZ1.power_kw"),
    ];
    (axes, links)
}

#[test]
fn the_least_power_over_two_axes_meets_the_target_and_the_pareto_front_dominates_the_rest() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let (axes, links) = tunnels_and_azimuths();
    let target = "L1(0, 0, NA, 4)".parse().unwrap();
    let options = Level1Options::default();
    let r = level1_study(
        &psv,
        Design::Full,
        axes,
        links,
        &options,
        Some(target),
        &AllVariants,
    )
    .unwrap();
    let found = r.least_power.as_ref().unwrap();
    let k = found.variant.unwrap();
    let meets = |v: &dpcap_shared::capability::study::Variant| {
        v.level1.as_ref().unwrap().numbers.d.unwrap() >= 4
    };
    assert!(meets(&r.variants[k]));
    let least_kw = found.installed_power_kw.unwrap();
    for v in &r.variants {
        if v.installed_power_kw.unwrap() < least_kw {
            assert!(
                !meets(v),
                "{:?} has less power and meets the target",
                v.values
            );
        }
    }
    assert!(
        found.meeting > 0 && found.meeting < r.variants.len(),
        "{found:?}"
    );
    // the front: power and capability both rise along it, and each other variant is dominated
    let figure = |k: usize| capability_mps(&r.variants[k]).unwrap();
    let power = |k: usize| r.variants[k].installed_power_kw.unwrap();
    assert!(r.pareto.len() >= 2, "{:?}", r.pareto);
    for w in r.pareto.windows(2) {
        assert!(power(w[1]) > power(w[0]) && figure(w[1]) > figure(w[0]));
    }
    for k in (0..r.variants.len()).filter(|k| !r.pareto.contains(k)) {
        assert!(
            r.pareto
                .iter()
                .any(|&f| power(f) <= power(k) && figure(f) >= figure(k)),
            "variant {k} is not dominated"
        );
    }
}

#[test]
fn a_tornado_centres_on_the_base_and_a_larger_wind_area_holds_less() {
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level1Options {
        edition: Edition::Dnv2016,
        ..Level1Options::default()
    };
    let axes = vec![
        Axis {
            path: "wind.lateral_area".into(),
            values: vec![500.0, 700.0, 900.0],
        },
        Axis {
            path: "thrusters.BT1.power_kw".into(),
            values: vec![600.0, 1200.0],
        },
    ];
    let r = level1_study(
        &psv,
        Design::Tornado,
        axes,
        vec![],
        &options,
        None,
        &AllVariants,
    )
    .unwrap();
    assert_eq!(r.variants.len(), 5);
    // the centre is psv-80 itself
    let own = level1(&psv, &options).unwrap();
    let mean = |w: &[f64]| w.iter().sum::<f64>() / w.len() as f64;
    let tornado = r.tornado.as_ref().unwrap();
    assert_eq!(
        tornado.base_mps,
        Some(mean(&own.worst_case.as_ref().unwrap().limit_wind_mps))
    );
    let bar = |path: &str| tornado.bars.iter().find(|b| b.path == path).unwrap();
    let base = tornado.base_mps.unwrap();
    let area = bar("wind.lateral_area");
    assert!(
        area.low_mps.unwrap() > base && area.high_mps.unwrap() < base,
        "{area:?}"
    );
    let tunnel = bar("thrusters.BT1.power_kw");
    assert!(
        tunnel.low_mps.unwrap() <= base && tunnel.high_mps.unwrap() >= base,
        "{tunnel:?}"
    );
    // the widest swing first
    assert!(tornado.bars[0].swing_mps >= tornado.bars[1].swing_mps);
}

/// A Level 3 study (the time domain at the beam, one realisation of 20 minutes a wind): the
/// variant at psv-80's own tunnel power is psv-80's own Level 3, field for field, each variant
/// equals `level3` on the vessel with the field set by hand, and more tunnel power holds at
/// least as much beam wind (the same realisations: only the thrust differs).
#[test]
fn a_level3_study_is_the_vessels_own_level3_and_more_tunnel_power_holds_more_beam_wind() {
    use dpcap_shared::capability::level3::{Level3Options, level3};
    let psv = Vessel::builtin("psv-80").unwrap();
    let options = Level3Options {
        directions_deg: vec![90.0],
        seeds: 1,
        duration_s: Some(1200.0),
        ..Level3Options::default()
    };
    let study = Study {
        design: Design::Full,
        axes: bt1(vec![600.0, 900.0]),
        links: vec![Link {
            path: "thrusters.BT2.power_kw".into(),
            follows: "thrusters.BT1.power_kw".into(),
        }],
        objective: Objective::Level3 {
            options: options.clone(),
        },
        target: None,
        resolution: None,
    };
    let r = run_study(&psv, &study, &AllVariants).unwrap();
    assert_eq!(r.objective, "level3");
    assert_eq!(r.directions_deg, vec![90.0]);
    let by_hand = |kw: f64| {
        let v = tunnels_at(&psv, kw);
        level3(&v, &options).unwrap()
    };
    for (k, kw) in [600.0, 900.0].into_iter().enumerate() {
        let l3 = r.variants[k].level3.as_ref().unwrap();
        let own = by_hand(kw);
        assert_eq!(
            (&l3.notation, l3.numbers, &l3.intact, l3.runs),
            (&own.notation, own.numbers, &own.intact, own.runs),
            "{kw} kW"
        );
    }
    let beam = |k: usize| r.variants[k].level3.as_ref().unwrap().intact.limit_wind_mps[0];
    assert!(
        beam(1) >= beam(0),
        "{} at 900 kW, {} at 600 kW",
        beam(1),
        beam(0)
    );
    assert!(beam(0) > 0.0);
}

/// The installed thrust a site or Level 3 variant reports (the thrust model's nominal thrust
/// ahead) is the one Level 1's thruster table sums, in both editions and on both vessels.
#[test]
fn installed_thrust_is_level1s_nominal_thrust_summed() {
    use dpcap_shared::capability::study::installed_thrust_n;
    for name in ["psv-80", "tug-model"] {
        let vessel = Vessel::builtin(name).unwrap();
        for edition in [Edition::Dnv2016, Edition::Dnv2021] {
            let options = Level1Options {
                edition,
                ..Level1Options::default()
            };
            let r = level1(&vessel, &options).unwrap();
            let table: f64 = r.thrusters.iter().map(|t| t.nominal_thrust_n).sum();
            let summed = installed_thrust_n(&vessel, edition);
            assert_eq!(summed, table, "{name} {edition:?}");
            assert!(summed > 0.0);
        }
    }
}
