//! Design studies as a design office checks them (issue 22's first part): psv-80's bow-tunnel
//! power varied, each variant's Level 1 against the vessel's own.
//! - the variant at the vessel's own value is the vessel's own Level 1, exactly;
//! - in the 2016 edition more tunnel power never lowers a number;
//! - the least power for a target notation meets it, and the value below does not;
//! - a variant the vessel cannot take fails with the validation's reason, and the study goes on.

use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::{Level1Options, level1};
use dpcap_shared::capability::study::design::{Axis, Design, Link};
use dpcap_shared::capability::study::parameters::with_values;
use dpcap_shared::capability::study::{Level1Objective, VariantsInOrder, level1_study};
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::parallel::AllVariants;

fn bt1(values: Vec<f64>) -> Vec<Axis> {
    vec![Axis {
        path: "thrusters.BT1.power_kw".into(),
        values,
    }]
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
    // both tunnels' power set directly, Level 1 computed afresh
    let d_at = |kw: f64| {
        let v = with_values(
            &psv,
            &[
                ("thrusters.BT1.power_kw".into(), kw),
                ("thrusters.BT2.power_kw".into(), kw),
            ],
        )
        .unwrap();
        level1(&v, &options).unwrap().numbers.d.unwrap()
    };
    assert!(d_at(found) >= 4, "{found}");
    assert!(d_at(below) < 4, "{below}");
    assert_eq!(found - below, 100.0);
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
