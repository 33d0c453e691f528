//! Median and 99th percentile of one static capability question on psv-80's Level 1 sets
//! (random directions, weather and loads; every condition, both editions): the largest scale
//! and the yes-or-no question, by the ray cast and by the cone programs alone, each question
//! timed on its own: `cargo run --release -p dpcap-shared --example feasibility_timing`.
use std::time::Instant;

use dpcap_shared::Vessel;
use dpcap_shared::environment::table_2_1::{sea_at_wind, table_2_1};
use dpcap_shared::thrust::Edition;
use dpcap_shared::thrust::thruster_sets::{ConditionBase, ConditionSets};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn questions(n: usize, seed: u64) -> Vec<(ConditionSets, [f64; 3])> {
    let v = Vessel::builtin("psv-80").expect("psv-80");
    let names: Vec<&str> = v.thrusters.iter().map(|t| t.name.as_str()).collect();
    let conditions = v
        .power
        .as_ref()
        .expect("power")
        .conditions(&names, &v.feeds());
    let rows = table_2_1(v.froude_scale);
    let top = rows.last().map_or(1.0, |r| r.sea.wind_mps);
    let bases: Vec<(Edition, ConditionBase)> = [Edition::Dnv2016, Edition::Dnv2021]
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
            let angle: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let size = rng.random_range(1e4..3e6);
            let moment = rng.random_range(-1e8..1e8);
            (sets, [size * angle.cos(), size * angle.sin(), moment])
        })
        .collect()
}

fn percentiles(mut t: Vec<f64>) -> (f64, f64) {
    t.sort_by(f64::total_cmp);
    (t[t.len() / 2], t[t.len() * 99 / 100])
}

fn timed(qs: &[(ConditionSets, [f64; 3])], f: impl Fn(&ConditionSets, [f64; 3])) -> (f64, f64) {
    percentiles(
        qs.iter()
            .map(|(sets, load)| {
                let t = Instant::now();
                f(sets, *load);
                t.elapsed().as_secs_f64() * 1e6
            })
            .collect(),
    )
}

fn main() {
    let qs = questions(10_000, 3);
    for round in 0..3 {
        let scale = timed(&qs, |s, l| {
            s.config.max_load_scale(l).expect("scale");
        });
        let reference = timed(&qs, |s, l| {
            s.config.max_load_scale_by_programs(l).expect("scale");
        });
        let feasible = timed(&qs, |s, l| {
            s.config.balances(l).expect("balances");
        });
        println!(
            "round {round}: largest scale {:.2} us median, {:.2} us p99; by cone programs {:.1} / {:.1} us; can it balance {:.2} / {:.2} us",
            scale.0, scale.1, reference.0, reference.1, feasible.0, feasible.1
        );
    }
}
