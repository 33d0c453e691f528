//! The thrust allocator (eq. 19-22): exactness inside capability, optimality, the two solution
//! paths agreeing, mirror symmetry and saturation.

use dpcap_shared::allocation::paper::{Allocation, Method, actuators};
use dpcap_shared::capability::static_capability::max_load_scale;
use dpcap_shared::vessel::ThrusterKind;
use dpcap_shared::{Allocator, Vessel};
mod common;
use common::tug;
use nalgebra::{Matrix3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Demands spread over all directions of (X, Y, N), each at `fraction` of the capability
/// along its own direction.
fn demands(vessel: &Vessel, fraction: f64, count: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let arm = 0.4;
    (0..count)
        .map(|_| {
            let d = [
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                arm * rng.random_range(-1.0..1.0),
            ];
            let scale = max_load_scale(&actuators(vessel), d).unwrap().unwrap();
            d.map(|c| c * scale * fraction)
        })
        .collect()
}

fn assert_meets(a: &Allocation, tau: [f64; 3], tolerance: f64) {
    for k in 0..3 {
        assert!(
            (a.delivered[k] - tau[k]).abs() <= tolerance,
            "{:?} vs {tau:?} ({:?})",
            a.delivered,
            a.method
        );
    }
}

fn assert_within_bounds(vessel: &Vessel, a: &Allocation) {
    for (t, s) in vessel.thrusters.iter().zip(&a.thrusters) {
        assert!(
            s.thrust.abs() <= t.max_thrust.unwrap() * (1.0 + 1e-9),
            "{}: {} > {:?}",
            t.name,
            s.thrust,
            t.max_thrust
        );
    }
}

#[test]
fn demands_inside_capability_are_met_to_1e_9() {
    let vessel = tug();
    let mut allocator = Allocator::new(&vessel).unwrap();
    let mut methods = vec![];
    for fraction in [0.05, 0.3, 0.7, 0.95, 0.999] {
        for tau in demands(&vessel, fraction, 40, 1) {
            let a = allocator.allocate(tau).unwrap();
            assert!(!a.saturated);
            assert_meets(&a, tau, 1e-9);
            assert_within_bounds(&vessel, &a);
            methods.push(a.method);
        }
    }
    assert!(methods.contains(&Method::ClosedForm) && methods.contains(&Method::Cone));
    assert!(methods.contains(&Method::ActiveSet));
}

#[test]
fn the_warm_started_active_set_is_the_cone_programs_optimum() {
    // a demand turning slowly round the vessel at 95 % of capability, as a controller asks:
    // each step's active set comes from the last, and it must be the cone program's answer
    // (and beyond it, at 105 %: the relaxed problem, warm-started, with its certificate)
    for (fraction, expected) in [(0.95, Method::ActiveSet), (1.05, Method::ConeWithSlack)] {
        warm_equals_cold(fraction, expected);
    }
}

fn warm_equals_cold(fraction: f64, expected: Method) {
    let vessel = tug();
    let mut warm = Allocator::new(&vessel).unwrap();
    let mut cold = Allocator::new(&vessel).unwrap();
    let mut active_set = 0;
    for step in 0..720 {
        let angle = (step as f64 * 0.5).to_radians();
        let direction = [angle.cos(), angle.sin(), 0.1 * (3.0 * angle).sin()];
        let scale = dpcap_shared::capability::static_capability::max_load_scale(
            &dpcap_shared::allocation::paper::actuators(&vessel),
            direction,
        )
        .unwrap()
        .unwrap();
        let tau = direction.map(|c| c * fraction * scale);
        let a = warm.allocate(tau).unwrap();
        let c = cold.allocate_cone(tau).unwrap();
        assert_eq!(a.saturated, c.saturated, "step {step}");
        let tol = 1e-9 * vessel.reference_thrust();
        for (w, c) in a.thrusters.iter().zip(&c.thrusters) {
            assert!(
                (w.fx - c.fx).abs() < tol && (w.fy - c.fy).abs() < tol,
                "step {step} ({:?}): {w:?} vs {c:?}",
                a.method
            );
        }
        if a.method == expected {
            active_set += 1;
        }
    }
    assert!(
        active_set > 300,
        "the warm start served {active_set} of 720 at {fraction}"
    );
}

#[test]
fn closed_form_and_cone_program_agree_to_1e_8() {
    let vessel = tug();
    let mut allocator = Allocator::new(&vessel).unwrap();
    let mut compared = 0;
    for tau in demands(&vessel, 0.3, 100, 2) {
        let fast = allocator.allocate(tau).unwrap();
        if fast.method != Method::ClosedForm {
            continue;
        }
        let cone = allocator.allocate_cone(tau).unwrap();
        assert_eq!(cone.method, Method::Cone);
        for (f, c) in fast.thrusters.iter().zip(&cone.thrusters) {
            assert!(
                (f.fx - c.fx).abs() < 1e-8 && (f.fy - c.fy).abs() < 1e-8,
                "{f:?} vs {c:?}"
            );
        }
        assert!((fast.objective - cone.objective).abs() < 1e-8);
        compared += 1;
    }
    assert!(
        compared > 50,
        "only {compared} demands took the closed form"
    );
}

/// Random feasible allocations of a demand: port azimuth force drawn in its disc, the other
/// three force variables solved from B f = tau, kept when within their bounds.
fn random_feasible_objectives(vessel: &Vessel, tau: [f64; 3], count: usize) -> Vec<f64> {
    let [port, stbd, bow] = [
        &vessel.thrusters[0],
        &vessel.thrusters[1],
        &vessel.thrusters[2],
    ];
    assert_eq!(
        (port.kind, stbd.kind, bow.kind),
        (
            ThrusterKind::Azimuth,
            ThrusterKind::Azimuth,
            ThrusterKind::Tunnel
        )
    );
    let reference = vessel.reference_thrust();
    // unknowns (X_s, Y_s, T_b)
    let m = Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 1.0, -stbd.y, stbd.x, bow.x);
    let inv = m.try_inverse().unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mut found = vec![];
    let mut tries = 0;
    while found.len() < count && tries < 1_000_000 {
        tries += 1;
        let (r, a) = (
            port.max_thrust.unwrap() * rng.random::<f64>().sqrt(),
            rng.random_range(0.0..std::f64::consts::TAU),
        );
        let (xp, yp) = (r * a.cos(), r * a.sin());
        let rest = Vector3::new(
            tau[0] - xp,
            tau[1] - yp,
            tau[2] - (port.x * yp - port.y * xp),
        );
        let f = inv * rest;
        let ts = f[0].hypot(f[1]);
        if ts <= stbd.max_thrust.unwrap() && f[2].abs() <= bow.max_thrust.unwrap() {
            found.push(
                (r / reference).powi(2) + (ts / reference).powi(2) + (f[2] / reference).powi(2),
            );
        }
    }
    found
}

#[test]
fn cone_optimum_is_no_worse_than_10000_random_feasible_allocations() {
    let vessel = tug();
    let mut allocator = Allocator::new(&vessel).unwrap();
    for tau in demands(&vessel, 0.8, 6, 3) {
        let best = allocator.allocate(tau).unwrap();
        let samples = random_feasible_objectives(&vessel, tau, 10_000);
        assert_eq!(
            samples.len(),
            10_000,
            "found only {} feasible samples",
            samples.len()
        );
        let min = samples.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(
            best.objective <= min + 1e-9,
            "{:?}: optimum {} > sampled {min}",
            best.method,
            best.objective
        );
    }
}

#[test]
fn mirrored_demand_gives_the_mirrored_allocation() {
    let vessel = tug();
    let mut allocator = Allocator::new(&vessel).unwrap();
    for fraction in [0.2, 0.9, 1.5] {
        for tau in demands(&vessel, fraction, 20, 4) {
            let a = allocator.allocate(tau).unwrap();
            let m = allocator.allocate([tau[0], -tau[1], -tau[2]]).unwrap();
            assert_eq!(a.method, m.method);
            let (p, s, b) = (&a.thrusters[0], &a.thrusters[1], &a.thrusters[2]);
            let (mp, ms, mb) = (&m.thrusters[0], &m.thrusters[1], &m.thrusters[2]);
            let tol = 1e-9;
            for (x, y) in [(p, ms), (s, mp)] {
                assert!(
                    (x.fx - y.fx).abs() < tol && (x.fy + y.fy).abs() < tol,
                    "{x:?} vs {y:?}"
                );
            }
            assert!((b.thrust + mb.thrust).abs() < tol);
        }
    }
}

#[test]
fn demands_beyond_capability_saturate_within_bounds() {
    let vessel = tug();
    let mut allocator = Allocator::new(&vessel).unwrap();
    for tau in demands(&vessel, 1.3, 30, 5) {
        let a = allocator.allocate(tau).unwrap();
        assert!(a.saturated, "{tau:?}");
        assert_eq!(a.method, Method::ConeWithSlack);
        assert_within_bounds(&vessel, &a);
        // what is delivered points the way the demand does
        let dot: f64 = (0..3).map(|k| a.delivered[k] * tau[k]).sum();
        assert!(dot > 0.0);
    }
}

#[test]
fn non_finite_demands_are_rejected() {
    let mut allocator = Allocator::new(&tug()).unwrap();
    let e = allocator.allocate([0.1, f64::NAN, 0.0]).unwrap_err();
    assert!(e.to_string().contains("component 1"), "{e}");
}
