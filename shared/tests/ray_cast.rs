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
