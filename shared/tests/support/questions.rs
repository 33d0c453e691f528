//! Random static capability questions on psv-80's Level 1 sets, shared by the ray cast's tests
//! (`shared/tests/ray_cast.rs`) and its timing (`shared/examples/feasibility_timing.rs`).

use dpcap_shared::Vessel;
use dpcap_shared::environment::table_2_1::{sea_at_wind, table_2_1};
use dpcap_shared::thrust::Edition;
use dpcap_shared::thrust::thruster_sets::{ConditionBase, ConditionSets};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Random questions: (sets, load) over every condition and both editions.
pub fn questions(n: usize, seed: u64, near_limit: bool) -> Vec<(ConditionSets, [f64; 3])> {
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
