//! The capability question answered by the ray cast (`allocation/ray_cast.rs`) against the same
//! branch and bound with every node a cone program (clarabel), on psv-80's Level 1 sets: random
//! directions, weather and loads, every condition (intact, each redundancy group lost), both
//! editions.

#[path = "support/questions.rs"]
mod support;
use support::questions;

#[test]
fn the_largest_scale_equals_the_cone_programs_on_10000_random_questions() {
    // relative to the scale, with the cone program's own accuracy near a scale of 0 (it answers
    // up to 5e-8 where nothing of the load's direction can be produced and the cast answers 0)
    let mut worst: (f64, usize) = (0.0, 0);
    for (k, (sets, load)) in questions(10_000, 7, false).iter().enumerate() {
        let fast = sets.config.max_load_scale(*load).unwrap();
        let reference = sets.config.max_load_scale_by_programs(*load).unwrap();
        let (a, b) = (fast.map(|s| s.value), reference.map(|s| s.value));
        let (Some(a), Some(b)) = (a, b) else {
            panic!("question {k}: {a:?} against {b:?}");
        };
        let error = (a - b).abs() / (1e-6 * b + 1e-7);
        if error > worst.0 {
            worst = (error, k);
        }
    }
    assert!(
        worst.0 <= 1.0,
        "worst difference {worst:?} in units of 1e-6 of the scale + 1e-7"
    );
}

#[test]
fn feasibility_equals_the_cone_programs_largest_scale_on_random_questions() {
    let mut disagreements = vec![];
    let (mut feasible_ones, mut all) = (0, 0);
    for (k, (sets, load)) in questions(5_000, 11, false)
        .iter()
        .chain(&questions(5_000, 13, true))
        .enumerate()
    {
        let feasible = sets.config.balances(*load).unwrap().is_some();
        let scale = sets
            .config
            .max_load_scale_by_programs(*load)
            .unwrap()
            .map_or(f64::INFINITY, |s| s.value);
        if (scale - 1.0).abs() > 1e-6 && feasible != (scale >= 1.0) {
            disagreements.push((k, scale, feasible));
        }
        feasible_ones += usize::from(feasible);
        all += 1;
    }
    assert!(disagreements.is_empty(), "{disagreements:?}");
    // the loads near the limit make about a quarter of the questions feasible
    assert!(feasible_ones * 6 > all, "{feasible_ones} of {all} feasible");
}

/// psv-80 has disks, arcs, polygons and segments but no rudder: a configuration with a piece of
/// every kind (a rudder fan behind each of two shaft lines, an azimuth with a forbidden sector as
/// arcs and a chord polygon, a full-circle azimuth, a tunnel) on two pools, one short of power.
fn every_piece_kind() -> dpcap_shared::thrust::sets::Configuration {
    use dpcap_shared::thrust::sets::{Configuration, Piece, PowerUse, ThrusterSet};
    use std::f64::consts::PI;
    let set = |name: &str, x: f64, y: f64, pieces: Vec<Piece>, pool: usize, kw: f64| ThrusterSet {
        name: name.into(),
        x,
        y,
        pieces,
        power: Some(PowerUse { pool, rated_kw: kw }),
        weight: 1.0,
    };
    let fan = || {
        vec![
            Piece::RudderFan {
                t_max: 400e3,
                c: 0.8,
                tan_max: 0.6,
            },
            Piece::Segment {
                axis: PI,
                lo: 0.0,
                hi: 250e3,
            },
        ]
    };
    Configuration {
        thrusters: vec![
            set("SL1", -40.0, -5.0, fan(), 0, 2500.0),
            set("SL2", -40.0, 5.0, fan(), 1, 2500.0),
            set(
                "AZ",
                -30.0,
                0.0,
                vec![
                    Piece::Arc {
                        from: 0.3,
                        to: 0.3 + 0.9 * PI,
                        radius: 300e3,
                    },
                    Piece::polygon(vec![
                        (0.3 + 0.9 * PI, 300e3),
                        (1.3 * PI, 260e3),
                        (1.5 * PI, 240e3),
                    ]),
                    Piece::Arc {
                        from: 1.5 * PI,
                        to: 2.0 * PI - 0.2,
                        radius: 300e3,
                    },
                ],
                0,
                2000.0,
            ),
            set(
                "AZF",
                30.0,
                0.0,
                vec![Piece::Disk { radius: 150e3 }],
                1,
                1000.0,
            ),
            set(
                "BT",
                35.0,
                0.0,
                vec![Piece::Segment {
                    axis: PI / 2.0,
                    lo: -120e3,
                    hi: 120e3,
                }],
                1,
                900.0,
            ),
        ],
        pool_kw: vec![3000.0, 3500.0],
    }
}

#[test]
fn every_piece_kind_gives_the_cone_programs_largest_scale_and_feasibility() {
    use rand::{Rng, SeedableRng};
    let config = every_piece_kind();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let (mut worst, mut feasible, mut disagreements) = (0.0f64, 0, vec![]);
    for k in 0..2_000 {
        let angle: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let size = rng.random_range(1e4..1.5e6);
        let load = [
            size * angle.cos(),
            size * angle.sin(),
            rng.random_range(-5e7..5e7),
        ];
        let fast = config.max_load_scale(load).unwrap().unwrap().value;
        let reference = config
            .max_load_scale_by_programs(load)
            .unwrap()
            .unwrap()
            .value;
        worst = worst.max((fast - reference).abs() / (1e-6 * reference + 1e-7));
        let balances = config.balances(load).unwrap().is_some();
        if (reference - 1.0).abs() > 1e-6 && balances != (reference >= 1.0) {
            disagreements.push((k, reference, balances));
        }
        feasible += usize::from(balances);
    }
    assert!(
        worst <= 1.0,
        "worst difference {worst} x (1e-6 scale + 1e-7)"
    );
    assert!(disagreements.is_empty(), "{disagreements:?}");
    // both answers occur
    assert!(
        feasible > 200 && feasible < 1_800,
        "{feasible} of 2000 feasible"
    );
}
