//! The time domain's allocator over Level 1's thrust sets (`allocation/tracking/`), checked
//! against the global branch and bound of `allocation/sector.rs` on psv-80's sets (forbidden
//! sectors between the azimuths, the 2021 skeg loss, switchboard power) along slowly turning
//! demands, inside and beyond capability:
//! - every allocation lies in the sets and within the pools' power;
//! - with a global check every step its objective is the global optimum's, within the switching
//!   margin, the optimum found without the branch and bound by enumerating every combination of
//!   the thrusters' convex pieces (and the branch and bound finds that optimum); with no check
//!   after the first it is never below the global optimum (it cannot beat it) and stays near it
//!   (the time domain checks every 600 s besides);
//! - the same demands give the same allocations (deterministic);
//! - after a switchboard is lost, the survivors' sets carry the dead thruster's flushing loss.

use std::f64::consts::{PI, TAU};

use dpcap_shared::Vessel;
use dpcap_shared::allocation::sector::{Configuration, Piece};
use dpcap_shared::allocation::tracking::{SWITCH_MARGIN, TrackingAllocator};
use dpcap_shared::environment::level1_loads::SeaState;
use dpcap_shared::thrust::Edition;
use dpcap_shared::thrust::thruster_sets::{ConditionBase, ConditionSets};
use dpcap_shared::vessel::power::Condition;
mod common;

fn psv() -> Vessel {
    Vessel::builtin("psv-80").unwrap()
}

fn condition(v: &Vessel, group: Option<&str>) -> Condition {
    let names: Vec<&str> = v.thrusters.iter().map(|t| t.name.as_str()).collect();
    v.power
        .as_ref()
        .unwrap()
        .conditions(&names, &v.feeds())
        .into_iter()
        .find(|c| c.group.as_deref() == group)
        .unwrap()
}

fn sets(v: &Vessel, group: Option<&str>, hs: f64) -> ConditionSets {
    let base = ConditionBase::new(v, Edition::Dnv2021, &condition(v, group));
    let sea = SeaState {
        wind_mps: 0.0,
        current_mps: 0.0,
        hs_m: hs,
        tp_s: if hs > 0.0 { 8.0 } else { 0.0 },
    };
    let thrust: Vec<f64> = v
        .thrusters
        .iter()
        .map(dpcap_shared::estimates::thruster::design_thrust)
        .collect();
    base.time_domain(v, Edition::Dnv2021, &sea, 0.5, &thrust)
}

fn max_thrust(v: &Vessel, s: &ConditionSets) -> Vec<f64> {
    s.index
        .iter()
        .map(|&k| dpcap_shared::estimates::thruster::design_thrust(&v.thrusters[k]))
        .collect()
}

/// A demand of magnitude `scale` of the vessel's reach turning once round, with a yaw moment
/// that changes sign: 720 steps.
fn demands(reach: f64, scale: f64) -> Vec<[f64; 3]> {
    (0..720)
        .map(|i| {
            let a = TAU * i as f64 / 720.0;
            let m = scale * reach;
            [m * a.cos(), m * a.sin(), 0.1 * m * 40.0 * (3.0 * a).sin()]
        })
        .collect()
}

/// Forces within every set (utilisation at most 1, so outside every forbidden sector) and
/// every pool's power.
fn assert_attainable(config: &Configuration, forces: &[(f64, f64)]) {
    let mut pool = vec![0.0; config.pool_kw.len()];
    for (t, f) in config.thrusters.iter().zip(forces) {
        let u = t
            .utilisation(*f)
            .unwrap_or_else(|| panic!("{}: force {f:?} in no piece", t.name));
        assert!(u <= 1.0 + 1e-5, "{}: utilisation {u}", t.name);
        if let Some(p) = t.power {
            pool[p.pool] += p.rated_kw * u.powf(1.5);
        }
    }
    for (used, have) in pool.iter().zip(&config.pool_kw) {
        assert!(*used <= have * (1.0 + 1e-4), "pool {used} kW of {have} kW");
    }
}

fn objective(config: &Configuration, forces: &[(f64, f64)], tau: [f64; 3], reach: f64) -> f64 {
    let arm = config
        .thrusters
        .iter()
        .map(|t| t.x.abs().max(t.y.abs()))
        .fold(0.0, f64::max);
    let mut delivered = [0.0; 3];
    let mut effort = 0.0;
    for (t, f) in config.thrusters.iter().zip(forces) {
        delivered[0] += f.0;
        delivered[1] += f.1;
        delivered[2] += t.x * f.1 - t.y * f.0;
        effort += t.weight * (f.0 * f.0 + f.1 * f.1) / (reach * reach);
    }
    let scale = [reach, reach, reach * arm];
    effort
        + (0..3)
            .map(|k| {
                dpcap_shared::allocation::paper::SLACK_WEIGHT[k]
                    * ((delivered[k] - tau[k]) / scale[k]).powi(2)
            })
            .sum::<f64>()
}

/// How far the forces fall short of the demand in surge and sway, over the reach.
fn miss(config: &Configuration, forces: &[(f64, f64)], tau: [f64; 3], reach: f64) -> f64 {
    let (x, y) = config
        .thrusters
        .iter()
        .zip(forces)
        .fold((0.0, 0.0), |(x, y), (_, f)| (x + f.0, y + f.1));
    (x - tau[0]).hypot(y - tau[1]) / reach
}

fn reach(config: &Configuration) -> f64 {
    config
        .thrusters
        .iter()
        .flat_map(|t| t.pieces.iter().map(|p| p.reach()))
        .fold(0.0, f64::max)
}

fn run(s: &ConditionSets, v: &Vessel, scale: f64, every: usize) -> (usize, Vec<f64>, Vec<f64>) {
    let r = reach(&s.config);
    let mut tracking = TrackingAllocator::new(s.config.clone(), max_thrust(v, s), every).unwrap();
    let mut ours = vec![];
    let mut best = vec![];
    for tau in demands(r, scale) {
        let a = tracking.allocate(tau).unwrap();
        let forces: Vec<(f64, f64)> = a.thrusters.iter().map(|t| (t.fx, t.fy)).collect();
        assert_attainable(&s.config, &forces);
        let global = s.config.allocate_nearest(tau).unwrap();
        let global_forces: Vec<(f64, f64)> = global.shares.iter().map(|s| (s.fx, s.fy)).collect();
        ours.push(objective(&s.config, &forces, tau, r));
        best.push(objective(&s.config, &global_forces, tau, r));
    }
    (tracking.global_searches(), ours, best)
}

/// Force f turned onto the nearest edge of `piece`'s wedge when it lies within a microradian
/// outside it (or within 1e-6 of the reach of its apex: rest); unchanged otherwise.
fn onto_piece(piece: &Piece, f: (f64, f64), reach: f64) -> (f64, f64) {
    let norm = f.0.hypot(f.1);
    if piece.gauge(f).is_some() {
        return f;
    }
    if norm <= 1e-6 * reach {
        return (0.0, 0.0);
    }
    if let Piece::Disk { .. } = piece {
        return f;
    }
    let (from, to) = piece.span();
    let theta = f.1.atan2(f.0);
    let off = |edge: f64| (theta - edge + PI).rem_euclid(TAU) - PI;
    let edge = if off(from).abs() < off(to).abs() {
        from
    } else {
        to
    };
    if off(edge).abs() > 1e-6 {
        return f;
    }
    // along the edge: the force's component on it (a segment's axis keeps its sign)
    let along = norm * off(edge).cos();
    (along * edge.cos(), along * edge.sin())
}

/// The union's optimum without the branch and bound: every way of putting each thruster in one
/// of its convex pieces (`Piece`s: arcs, chord polygons, segments) is one convex program, and the
/// optimum over the union of the pieces is the least of those optima. A force in a piece lies in
/// the thruster's set and its true utilisation is at most that piece's gauge, so each of them is
/// attainable; the union's optimum lies in some piece whose gauge is its utilisation, so it is
/// among them. The objective is this file's `objective` of the forces. Returns (objective,
/// programs solved).
fn exhaustive_nearest(config: &Configuration, tau: [f64; 3], reach: f64) -> (f64, usize) {
    let counts: Vec<usize> = config.thrusters.iter().map(|t| t.pieces.len()).collect();
    let combinations: usize = counts.iter().product();
    let mut best = f64::INFINITY;
    for mut index in 0..combinations {
        let mut one = config.clone();
        for (t, &n) in one.thrusters.iter_mut().zip(&counts) {
            t.pieces = vec![t.pieces[index % n].clone()];
            index /= n;
        }
        let solution = one.allocate_nearest(tau).unwrap();
        // one piece each: the root program is exact, no branching
        assert_eq!(solution.nodes, 1);
        // the interior-point solver's force may lie a hair outside its piece's wedge (a
        // microradian, or a millinewton off a piece's apex): turned onto the wedge's edge
        let forces: Vec<(f64, f64)> = solution
            .shares
            .iter()
            .zip(&one.thrusters)
            .map(|(s, t)| onto_piece(&t.pieces[0], (s.fx, s.fy), reach))
            .collect();
        assert_attainable(config, &forces);
        best = best.min(objective(config, &forces, tau, reach));
    }
    (best, combinations)
}

/// With a global check every step the tracked allocation adopts the branch and bound's leaves
/// when they are better by `SWITCH_MARGIN`; both are checked here against the exhaustive
/// enumeration of the pieces (`exhaustive_nearest`), every 8th step of each turning demand: the
/// tracked objective is within the margin above the enumeration's optimum and never below it
/// (less the 1e-4 of the tracked power law near rest), and the branch and bound finds that
/// optimum to the solver's tolerance. A search that prunes the piece holding the optimum fails.
#[test]
fn with_a_global_check_every_step_it_is_the_global_optimum() {
    let v = psv();
    let mut programs = 0;
    for (group, hs) in [(None, 0.0), (None, 4.0), (Some("SWBD 1"), 2.0)] {
        let s = sets(&v, group, hs);
        let r = reach(&s.config);
        for scale in [0.4, 1.2, 3.0] {
            let taus = demands(r, scale);
            let (_, ours, best) = run(&s, &v, scale, 1);
            for (i, (o, b)) in ours.iter().zip(&best).enumerate() {
                assert!(
                    *o <= b * (1.0 + SWITCH_MARGIN) + 1e-9,
                    "{group:?} scale {scale} step {i}: {o} against the global {b}"
                );
            }
            for i in (0..ours.len()).step_by(8) {
                let (exact, n) = exhaustive_nearest(&s.config, taus[i], r);
                programs += n;
                let (o, b) = (ours[i], best[i]);
                assert!(
                    o <= exact * (1.0 + SWITCH_MARGIN) + 1e-9,
                    "{group:?} scale {scale} step {i}: tracked {o} against the enumeration's {exact}"
                );
                assert!(
                    o >= exact * (1.0 - 1e-4) - 1e-9,
                    "{group:?} scale {scale} step {i}: tracked {o} below the enumeration's {exact}"
                );
                assert!(
                    (b - exact).abs() <= 1e-6 * exact + 1e-9,
                    "{group:?} scale {scale} step {i}: branch and bound {b} against the enumeration's {exact}"
                );
            }
        }
    }
    assert!(programs > 0);
}

#[test]
fn tracking_alone_never_beats_the_global_optimum_and_stays_near_it() {
    let v = psv();
    let s = sets(&v, None, 0.0);
    // (demand over reach, share of steps allowed more than 1 % worse, worst ratio allowed):
    // beyond capability the objective is the squared demand error, and a thruster kept on its
    // side of a forbidden sector until the next global check costs up to a tenth of that error
    for (scale, share, worst) in [(0.4, 0.05, 1.1), (1.2, 0.05, 1.1), (3.0, 0.2, 1.3)] {
        // a global search only at the start and where tracking does not settle
        let (searches, ours, best) = run(&s, &v, scale, usize::MAX);
        let mut worse = 0;
        for (o, b) in ours.iter().zip(&best) {
            // the tracked power law is below u^1.5 by at most 4e-5 of the rating near rest
            assert!(*o >= b * (1.0 - 1e-4) - 1e-9, "{o} below the global {b}");
            assert!(
                *o <= b * worst + 1e-9,
                "scale {scale}: {o} against the global {b}"
            );
            if *o > b * 1.01 + 1e-9 {
                worse += 1;
            }
        }
        // tracked, not searched: a handful over 720 steps, and one per 25 while saturated
        assert!(
            searches < 20 + 720 / 25,
            "scale {scale}: {searches} global searches"
        );
        assert!(
            (worse as f64) < share * ours.len() as f64,
            "scale {scale}: {worse} of {} steps more than 1 % worse than the global optimum",
            ours.len()
        );
    }
}

#[test]
fn the_same_demands_give_the_same_allocations() {
    let v = psv();
    let s = sets(&v, None, 2.0);
    let (_, a, _) = run(&s, &v, 1.2, 150);
    let (_, b, _) = run(&s, &v, 1.2, 150);
    assert_eq!(a, b);
}

#[test]
fn a_lost_switchboard_leaves_its_dead_thrusters_wake_on_the_survivors() {
    let v = psv();
    let intact = ConditionBase::new(&v, Edition::Dnv2021, &condition(&v, None));
    let failed = ConditionBase::new(&v, Edition::Dnv2021, &condition(&v, Some("SWBD 1")));
    // AZ2 (index 1) with its jet at dead AZ1 (thrust to starboard, +y): forbidden while AZ1 runs, a flushing
    // loss once it is dead
    let toward_az1 = std::f64::consts::FRAC_PI_2;
    assert_eq!(intact.profiles[1].factor(toward_az1), 0.0);
    let loss = failed.profiles[1].loss_factor(toward_az1);
    assert!(loss > 0.3 && loss < 0.9, "dead flushing factor {loss}");
}

/// Shaft lines with rudders (a propeller's thrust through its rudder, a convex set with a curved
/// edge; astern along the shaft): the tracked allocation is the global one, inside and beyond
/// capability, and a rudder makes side force.
#[test]
fn shaft_lines_with_rudders_are_tracked_to_the_global_optimum() {
    let v = common::twin_screw(true);
    let s = sets(&v, None, 2.0);
    for scale in [0.4, 1.2, 3.0] {
        let (_, ours, best) = run(&s, &v, scale, 1);
        for (i, (o, b)) in ours.iter().zip(&best).enumerate() {
            assert!(
                *o <= b * (1.0 + SWITCH_MARGIN) + 1e-9,
                "scale {scale} step {i}: {o} against the global {b}"
            );
        }
        // alone, a twin screw may keep the wrong screw backing (two local optima, one leaf
        // change each away from the other) until a global search: more effort, not less
        // force: within 5 % of the demand of the global optimum between the searches while
        // saturated (every 25 steps here, 5 s in a run), 10 % at three times the capability
        let r = reach(&s.config);
        let mut tracking =
            TrackingAllocator::new(s.config.clone(), max_thrust(&v, &s), usize::MAX).unwrap();
        for tau in demands(r, scale) {
            let ours = tracking.allocate(tau).unwrap();
            let forces: Vec<(f64, f64)> = ours.thrusters.iter().map(|t| (t.fx, t.fy)).collect();
            let global = s.config.allocate_nearest(tau).unwrap();
            let global_forces: Vec<(f64, f64)> =
                global.shares.iter().map(|s| (s.fx, s.fy)).collect();
            let (e_ours, e_global) = (
                miss(&s.config, &forces, tau, r),
                miss(&s.config, &global_forces, tau, r),
            );
            let size = (tau[0].hypot(tau[1]) / r).max(1e-3);
            let allowed = if scale > 1.5 { 0.1 } else { 0.05 };
            assert!(
                e_ours <= e_global + allowed * size,
                "scale {scale}: misses {e_ours} where the global optimum misses {e_global}"
            );
        }
    }
    let mut tracking = TrackingAllocator::new(s.config.clone(), max_thrust(&v, &s), 1).unwrap();
    let a = tracking.allocate([2e5, 1e5, 0.0]).unwrap();
    assert!(a.thrusters[..2].iter().any(|t| t.fy.abs() > 1e3), "{a:?}");
}
