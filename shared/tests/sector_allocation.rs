//! The allocator with forbidden sectors, losses and power (`allocation/sector.rs`):
//! - with no sector, loss or power limit it equals the seed paper's allocator (`allocation/paper.rs`),
//!   capability and allocation alike;
//! - with forbidden sectors (DNV-ST-0111 [3.1.11.3]) it equals a brute-force search over the
//!   azimuth angles on a fine grid, to the grid's resolution, on random loads and demands;
//! - its power limit (P = P_B u^1.5 per pool) holds at the optimum and binds when it should.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use dpcap_shared::allocation::paper::actuators;
use dpcap_shared::allocation::sector::{Configuration, Piece, PowerUse, ThrusterSet};
use dpcap_shared::capability::static_capability::max_load_scale;
use dpcap_shared::vessel::ThrusterKind;
use dpcap_shared::{Allocator, Vessel};
use nalgebra::{Matrix3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
mod common;
use common::tug;

/// The tug's thrusters as unrestricted sets.
fn plain(vessel: &Vessel) -> Configuration {
    let thrusters = vessel
        .thrusters
        .iter()
        .map(|t| {
            let max = t.max_thrust.unwrap();
            let piece = match t.kind {
                ThrusterKind::Azimuth => Piece::Disk { radius: max },
                _ => Piece::Segment {
                    axis: FRAC_PI_2,
                    lo: -max,
                    hi: max,
                },
            };
            ThrusterSet {
                name: t.name.clone(),
                x: t.x,
                y: t.y,
                pieces: vec![piece],
                power: None,
                weight: 1.0,
            }
        })
        .collect();
    Configuration {
        thrusters,
        pool_kw: vec![],
    }
}

/// The disk minus the sector `centre +- half` as arcs of at most 180 deg.
fn disk_without(radius: f64, centre: f64, half: f64) -> Vec<Piece> {
    let from = centre + half;
    let to = centre - half + TAU;
    let mid = 0.5 * (from + to);
    vec![
        Piece::Arc {
            from,
            to: mid,
            radius,
        },
        Piece::Arc {
            from: mid,
            to,
            radius,
        },
    ]
}

/// The tug with a forbidden sector on each azimuth: the port one may not push to starboard-aft,
/// the starboard one not to port-aft (the kind of zone two azimuths aft flushing each other get).
fn with_sectors(vessel: &Vessel, half_deg: f64) -> Configuration {
    let mut config = plain(vessel);
    for t in &mut config.thrusters {
        if let [Piece::Disk { radius }] = t.pieces[..] {
            let centre = if t.y < 0.0 { 100f64 } else { -100f64 }.to_radians();
            t.pieces = disk_without(radius, centre, half_deg.to_radians());
        }
    }
    config
}

fn random_directions(count: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            [
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                0.3 * rng.random_range(-1.0..1.0),
            ]
        })
        .collect()
}

#[test]
fn with_no_sector_the_capability_equals_the_papers_allocator() {
    let vessel = tug();
    let config = plain(&vessel);
    for load in random_directions(40, 1) {
        let exact = max_load_scale(&actuators(&vessel), load).unwrap().unwrap();
        let ours = config.max_load_scale(load).unwrap().unwrap();
        assert_eq!(ours.nodes, 1, "one cone program, no branching");
        assert!(
            (ours.value - exact).abs() <= 1e-7 * exact,
            "{load:?}: {} vs {exact}",
            ours.value
        );
    }
}

#[test]
fn with_no_sector_the_allocation_equals_the_papers_allocator() {
    let vessel = tug();
    let config = plain(&vessel);
    let mut paper = Allocator::new(&vessel).unwrap();
    for direction in random_directions(40, 2) {
        let scale = max_load_scale(&actuators(&vessel), direction)
            .unwrap()
            .unwrap();
        let tau = direction.map(|c| 0.8 * c * scale);
        let theirs = paper.allocate(tau).unwrap();
        let ours = config.allocate(tau).unwrap().unwrap();
        for (a, b) in ours.shares.iter().zip(&theirs.thrusters) {
            let tol = 1e-6 * vessel.reference_thrust();
            assert!(
                (a.fx - b.fx).abs() <= tol && (a.fy - b.fy).abs() <= tol,
                "{tau:?}: ({}, {}) vs ({}, {})",
                a.fx,
                a.fy,
                b.fx,
                b.fy
            );
        }
    }
}

/// Azimuth angles on a grid of `step`, skipping forbidden ones, for the tug's two azimuths.
fn allowed_angles(config: &Configuration, k: usize, step: f64) -> Vec<f64> {
    let t = &config.thrusters[k];
    (0..(TAU / step).round() as usize)
        .map(|i| i as f64 * step)
        .filter(|&a| t.utilisation((a.cos(), a.sin())).is_some())
        .collect()
}

/// For fixed azimuth angles the unknowns (T_port, T_stbd, T_bow) follow from a 3x3 system.
fn fixed_angle_matrix(config: &Configuration, a: f64, b: f64) -> Option<Matrix3<f64>> {
    let [p, s, bow] = &config.thrusters[..] else {
        return None;
    };
    let col = |t: &ThrusterSet, angle: f64| {
        let (ey, ex) = angle.sin_cos();
        Vector3::new(ex, ey, t.x * ey - t.y * ex)
    };
    let m = Matrix3::from_columns(&[col(p, a), col(s, b), col(bow, FRAC_PI_2)]);
    m.try_inverse()
}

fn brute_force_capability(config: &Configuration, load: [f64; 3], step: f64) -> f64 {
    let limits: Vec<f64> = config
        .thrusters
        .iter()
        .map(|t| t.pieces[0].reach())
        .collect();
    let l = Vector3::from(load);
    let mut best: f64 = 0.0;
    for &a in &allowed_angles(config, 0, step) {
        for &b in &allowed_angles(config, 1, step) {
            let Some(inv) = fixed_angle_matrix(config, a, b) else {
                continue;
            };
            let c = -(inv * l);
            if c[0] < 0.0 || c[1] < 0.0 {
                continue;
            }
            let lambda = (0..3)
                .map(|i| limits[i] / c[i].abs())
                .fold(f64::INFINITY, f64::min);
            best = best.max(lambda);
        }
    }
    best
}

#[test]
fn with_forbidden_sectors_the_capability_equals_a_brute_force_search_over_angles() {
    let vessel = tug();
    let config = with_sectors(&vessel, 20.0);
    let step = 0.25f64.to_radians();
    let mut branched = 0;
    for load in random_directions(12, 3) {
        let exact = config.max_load_scale(load).unwrap().unwrap();
        let brute = brute_force_capability(&config, load, step);
        if exact.nodes > 1 {
            branched += 1;
        }
        // the grid is a subset of the feasible angles: it can only be lower, and by no more
        // than what a quarter-degree turn of the thrust costs
        assert!(
            brute <= exact.value * (1.0 + 1e-6),
            "{load:?}: {brute} > {}",
            exact.value
        );
        assert!(
            brute >= exact.value * (1.0 - 5e-3),
            "{load:?}: brute {brute} vs exact {}",
            exact.value
        );
        for (t, s) in config.thrusters.iter().zip(&exact.shares) {
            assert!(t.utilisation((s.fx, s.fy)).is_some_and(|u| u <= 1.0 + 1e-6));
        }
    }
    assert!(branched > 0, "some loads must need the sectors' pieces");
    // a sector never adds capability
    let free = plain(&vessel);
    for load in random_directions(12, 3) {
        let with = config.max_load_scale(load).unwrap().unwrap().value;
        let without = free.max_load_scale(load).unwrap().unwrap().value;
        assert!(with <= without * (1.0 + 1e-7));
    }
}

fn brute_force_allocation(config: &Configuration, tau: [f64; 3], step: f64) -> Option<f64> {
    let limits: Vec<f64> = config
        .thrusters
        .iter()
        .map(|t| t.pieces[0].reach())
        .collect();
    let t = Vector3::from(tau);
    let mut best: Option<f64> = None;
    for &a in &allowed_angles(config, 0, step) {
        for &b in &allowed_angles(config, 1, step) {
            let Some(inv) = fixed_angle_matrix(config, a, b) else {
                continue;
            };
            let f = inv * t;
            if f[0] < 0.0 || f[1] < 0.0 || (0..3).any(|i| f[i].abs() > limits[i]) {
                continue;
            }
            let cost = f.norm_squared();
            best = Some(best.map_or(cost, |c: f64| c.min(cost)));
        }
    }
    best
}

#[test]
fn with_forbidden_sectors_the_allocation_equals_a_brute_force_search_over_angles() {
    let vessel = tug();
    let config = with_sectors(&vessel, 20.0);
    let step = 0.25f64.to_radians();
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let mut checked = 0;
    for direction in random_directions(16, 5) {
        let scale = config.max_load_scale(direction).unwrap().unwrap().value;
        let tau = direction.map(|c| rng.random_range(0.3..0.9) * c * scale);
        let exact = config.allocate(tau).unwrap().expect("inside capability");
        let Some(brute) = brute_force_allocation(&config, tau, step) else {
            continue;
        };
        checked += 1;
        assert!(
            exact.value <= brute * (1.0 + 1e-6),
            "{tau:?}: {} > {brute}",
            exact.value
        );
        assert!(
            exact.value >= brute * (1.0 - 1e-2),
            "{tau:?}: exact {} vs brute {brute}",
            exact.value
        );
        let delivered = exact
            .shares
            .iter()
            .zip(&config.thrusters)
            .fold([0.0; 3], |acc, (s, t)| {
                [
                    acc[0] + s.fx,
                    acc[1] + s.fy,
                    acc[2] + t.x * s.fy - t.y * s.fx,
                ]
            });
        for k in 0..3 {
            assert!((delivered[k] - tau[k]).abs() <= 1e-6 * vessel.reference_thrust());
        }
    }
    assert!(checked >= 10);
}

#[test]
fn a_pool_limit_caps_the_thrust_at_the_power_it_allows() {
    let vessel = tug();
    let mut config = plain(&vessel);
    // both azimuths of 1 kW rated share a pool of 1 kW: together at most u1^1.5 + u2^1.5 <= 1
    for t in config.thrusters.iter_mut().take(2) {
        t.power = Some(PowerUse {
            pool: 0,
            rated_kw: 1.0,
        });
    }
    config.pool_kw = vec![1.0];
    let surge = [-1.0, 0.0, 0.0];
    let free = plain(&vessel).max_load_scale(surge).unwrap().unwrap();
    let limited = config.max_load_scale(surge).unwrap().unwrap();
    // symmetric pair ahead: each at u with 2 u^1.5 = 1, u = 0.63
    let u = 0.5f64.powf(2.0 / 3.0);
    assert!(
        (limited.value / free.value - u).abs() < 1e-6,
        "{} vs {}",
        limited.value,
        free.value
    );
    let used: f64 = limited.shares.iter().map(|s| s.power_kw).sum();
    assert!((used - 1.0).abs() < 1e-6, "{used}");
    // a pool with power to spare changes nothing
    config.pool_kw = vec![2.5];
    let spare = config.max_load_scale(surge).unwrap().unwrap();
    assert!((spare.value - free.value).abs() < 1e-7 * free.value);
}

#[test]
fn a_rudder_fan_reaches_its_side_force_at_full_rudder() {
    // DNV-ST-0111 [3.1.10]: A_r = D^2, NACA (k1 1.1), 30 deg: F = (0.7505, 0.4158) T
    let cy = 0.0126 * 1.1;
    let cx = 0.02 * cy;
    let alpha: f64 = 30.0;
    let f = (1.0 - cx * alpha * alpha, cy * alpha);
    let fan = Piece::RudderFan {
        t_max: 1.0,
        c: cx / (cy * cy),
        tan_max: f.1 / f.0,
    };
    assert!((f.0 - 0.7505).abs() < 5e-5 && (f.1 - 0.4158).abs() < 5e-5);
    assert!((fan.gauge(f).unwrap() - 1.0).abs() < 1e-12);
    assert!((fan.gauge((0.5, 0.0)).unwrap() - 0.5).abs() < 1e-12);
    assert!(
        fan.gauge((0.5, 0.4)).is_none(),
        "beyond the largest rudder angle"
    );
    assert!(fan.gauge((-0.1, 0.0)).is_none(), "astern is not the fan");
    let _ = PI;
}

#[test]
fn a_rudder_gives_side_force_only_with_thrust_ahead() {
    // a shaft line with a rudder aft (ahead: the fan; astern: the axis only) and a bow tunnel
    let cy = 0.0126 * 1.1;
    let cx = 0.02 * cy;
    let alpha: f64 = 30.0;
    let tan_max = cy * alpha / (1.0 - cx * alpha * alpha);
    let shaft = ThrusterSet {
        name: "shaft".into(),
        x: -30.0,
        y: 0.0,
        pieces: vec![
            Piece::RudderFan {
                t_max: 100.0,
                c: cx / (cy * cy),
                tan_max,
            },
            Piece::Segment {
                axis: PI,
                lo: 0.0,
                hi: 60.0,
            },
        ],
        power: None,
        weight: 1.0,
    };
    let tunnel = ThrusterSet {
        name: "tunnel".into(),
        x: 30.0,
        y: 0.0,
        pieces: vec![Piece::Segment {
            axis: FRAC_PI_2,
            lo: -40.0,
            hi: 40.0,
        }],
        power: None,
        weight: 1.0,
    };
    let config = Configuration {
        thrusters: vec![shaft, tunnel],
        pool_kw: vec![],
    };
    // pure sway without surge: the rudder has no flow, the tunnel alone cannot hold the yaw
    assert!(config.allocate([0.0, 10.0, 0.0]).unwrap().is_none());
    // astern there is no rudder force either
    assert!(config.allocate([-30.0, 10.0, 0.0]).unwrap().is_none());
    // ahead with a side force the rudder and the tunnel share it: Y_r = Y_b, N = 0
    let a = config
        .allocate([50.0, 10.0, 0.0])
        .unwrap()
        .expect("feasible");
    assert!((a.shares[0].fy - 5.0).abs() < 1e-6 && (a.shares[1].fy - 5.0).abs() < 1e-6);
    assert!((a.shares[0].fx - 50.0).abs() < 1e-6);
    // the largest pure surge loads: ahead t_max, astern the astern thrust
    let ahead = config
        .max_load_scale([-1.0, 0.0, 0.0])
        .unwrap()
        .unwrap()
        .value;
    let astern = config
        .max_load_scale([1.0, 0.0, 0.0])
        .unwrap()
        .unwrap()
        .value;
    assert!(
        (ahead - 100.0).abs() < 1e-6 && (astern - 60.0).abs() < 1e-6,
        "{ahead} {astern}"
    );
}
