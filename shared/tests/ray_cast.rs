//! The capability question answered by the ray cast (`allocation/ray_cast.rs`) against the same
//! branch and bound with every node a cone program (clarabel), on psv-80's Level 1 sets: random
//! directions, weather and loads, every condition (intact, each redundancy group lost), both
//! editions.

use dpcap_shared::Vessel;
use dpcap_shared::environment::table_2_1::{sea_at_wind, table_2_1};
use dpcap_shared::thrust::Edition;
use dpcap_shared::thrust::thruster_sets::{ConditionBase, ConditionSets};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Random questions: (sets, load) over every condition and both editions.
fn questions(n: usize, seed: u64, near_limit: bool) -> Vec<(ConditionSets, [f64; 3])> {
    let v = Vessel::builtin("psv-80").unwrap();
    let names: Vec<&str> = v.thrusters.iter().map(|t| t.name.as_str()).collect();
    let conditions = v.power.as_ref().unwrap().conditions(&names, &v.feeds());
    let rows = table_2_1(v.froude_scale);
    let top = rows.last().unwrap().sea.wind_mps;
    let editions = [Edition::Dnv2016, Edition::Dnv2021];
    let bases: Vec<(Edition, ConditionBase)> = editions
        .iter()
        .flat_map(|&e| conditions.iter().map(move |c| (e, c)))
        .map(|(e, c)| (e, ConditionBase::new(&v, e, c)))
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let (edition, base) = &bases[rng.random_range(0..bases.len())];
            let from = rng.random_range(0.0..std::f64::consts::TAU);
            let sea = sea_at_wind(&rows, rng.random_range(0.0..top));
            let sets = base.at(&v, *edition, &sea, from);
            // a load of a few MN in any direction, with a moment of up to 100 MN m
            let angle: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let size = rng.random_range(1e4..3e6);
            let moment = rng.random_range(-1e8..1e8);
            let load = [size * angle.cos(), size * angle.sin(), moment];
            // Level 1's questions lie near the limit: the load scaled to 0.7-1.3 of its largest
            let largest = sets.config.max_load_scale_by_programs(load);
            let factor = match largest {
                // (a scale of about 0, the cone program's noise where the load's direction cannot be
                // produced, would shrink the load to micronewtons)
                Ok(Some(s)) if near_limit && s.value > 1e-3 => s.value * rng.random_range(0.7..1.3),
                _ => 1.0,
            };
            (sets, load.map(|v| v * factor))
        })
        .collect()
}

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
