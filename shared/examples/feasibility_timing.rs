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

fn questions(n: usize, seed: u64, near_limit: bool) -> Vec<(ConditionSets, [f64; 3])> {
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

/// The questions' largest scales, for instruction counts:
/// `valgrind --tool=callgrind --toggle-collect='feasibility_timing::measured_*' ... COUNT=1`.
#[inline(never)]
fn measured_scales(qs: &[(ConditionSets, [f64; 3])]) -> f64 {
    qs.iter()
        .map(|(s, l)| {
            s.config
                .max_load_scale(*l)
                .expect("scale")
                .map_or(0.0, |r| r.value)
        })
        .sum()
}

#[inline(never)]
fn measured_balances(qs: &[(ConditionSets, [f64; 3])]) -> usize {
    qs.iter()
        .filter(|(s, l)| s.config.balances(*l).expect("balances").is_some())
        .count()
}

fn main() {
    let near = std::env::var("NEAR").is_ok();
    let qs = questions(10_000, 3, near);
    if std::env::var("COUNT").is_ok() {
        println!("{} {}", measured_scales(&qs), measured_balances(&qs));
        return;
    }
    if std::env::var("SLOW").is_ok() {
        let mut v: Vec<(f64, usize, usize)> = qs
            .iter()
            .map(|(s, l)| {
                let before = dpcap_shared::allocation::sector::SOLVES
                    .load(std::sync::atomic::Ordering::Relaxed);
                let t = Instant::now();
                let r = s.config.max_load_scale(*l).expect("scale");
                let el = t.elapsed().as_secs_f64() * 1e6;
                let solves = dpcap_shared::allocation::sector::SOLVES
                    .load(std::sync::atomic::Ordering::Relaxed)
                    - before;
                (
                    el,
                    r.map_or(0, |r| r.nodes) * 100 + solves,
                    s.config.thrusters.iter().map(|t| t.pieces.len()).sum(),
                )
            })
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut hist = std::collections::BTreeMap::new();
        for x in &v {
            *hist.entry(x.1).or_insert(0) += 1;
        }
        println!("nodes histogram {hist:?}");
        for x in v.iter().rev().take(15) {
            println!("{x:?}");
        }
        for x in v.iter().skip(v.len() * 98 / 100).step_by(20) {
            println!("p98+ {x:?}");
        }
        return;
    }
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
