//! Each sub-model against known values.

use dpcap_shared::base::data::{B4_70, hoerner_cd};
use dpcap_shared::plant::hull::{HullModel, crossflow_integrals};
use dpcap_shared::thrust::propeller::{
    Characteristic, fourier_coefficients, ka_coefficients, open_water,
};
use dpcap_shared::vessel::{PropellerSpec, PropellerTable};
use dpcap_shared::{EnvironmentAt, Plant, Vessel};
mod common;
use common::tug;
use std::f64::consts::PI;

/// KT, KT nozzle, KQ and eta0 on a P/D x J grid, evaluated from `ka4-70-19a-polynomial.csv` (the
/// file's header says so): not published measurements. They check our evaluation of the
/// polynomial (exponents, signs, coefficients as read), not the polynomial against the
/// Wageningen charts; the polynomial itself is Oosterveld (1970), NSMB Publication 345, as
/// reproduced in public open-source code (a secondary source, its header says).
const CHECK_VALUES: &str = include_str!("../data/ka4-70-19a-check-values.csv");

#[test]
fn ka4_70_polynomial_evaluates_to_the_check_values_computed_from_it() {
    let mut rows = 0;
    for line in CHECK_VALUES.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<f64> = line
            .split(',')
            .map(|x| x.trim().parse().unwrap_or(f64::NAN))
            .collect();
        let (pd, j) = (f[0], f[1]);
        let (kt, kt_nozzle, kq) = ka_coefficients(pd, j);
        // the table is printed to 4 decimals (5 for KQ)
        assert!(
            (kt - f[2]).abs() <= 0.5e-4 + 1e-12,
            "KT at P/D {pd} J {j}: {kt} vs {}",
            f[2]
        );
        assert!(
            (kt_nozzle - f[3]).abs() <= 0.5e-4 + 1e-12,
            "KT nozzle at {pd} {j}: {kt_nozzle}"
        );
        assert!(
            (kq - f[4]).abs() <= 0.5e-5 + 1e-12,
            "KQ at {pd} {j}: {kq} vs {}",
            f[4]
        );
        if f[5].is_finite() && j > 0.0 {
            let eta0 = j / (2.0 * PI) * kt / kq;
            assert!(
                (eta0 - f[5]).abs() <= 0.5e-3 + 1e-9,
                "eta0 at {pd} {j}: {eta0} vs {}",
                f[5]
            );
        }
        rows += 1;
    }
    assert_eq!(rows, 55);
}

#[test]
fn ka_polynomial_thrust_follows_kt_n2_d4_and_mirrors_in_reverse() {
    let c = Characteristic::new(&PropellerSpec {
        table: PropellerTable::Ka4_70Nozzle19A,
        pitch_ratio: Some(1.0),
        kt_scale: 1.0,
    });
    let (rho, d, n) = (1000.0, 0.045, 20.0);
    let (kt, _, kq) = ka_coefficients(1.0, 0.3);
    let (t, q) = open_water(&c, rho, d, n, 0.3 * n * d);
    assert!((t - rho * kt * n * n * d.powi(4)).abs() < 1e-12);
    assert!((q - rho * kq * n * n * d.powi(5)).abs() < 1e-14);
    let (tr, qr) = open_water(&c, rho, d, -n, -0.3 * n * d);
    assert_eq!((tr, qr), (-t, -q));
}

/// KT0 = 0.445, KQ0 = 0.0666 (J = 0) and KT = -0.347 (beta = 180 deg) are the check values in
/// the header of `shared/data/b4-70-four-quadrant-fourier.csv`, whose series is from NTNU-MCS/
/// MarPowSim, `thrusterInit.m` at ed0aa833 ("Thruster values from Smogeli 2006"), after van
/// Lammeren, van Manen and Oosterveld (1969), The Wageningen B-screw series, SNAME Transactions
/// 77. The header gives no source of its own for these values; they are what the series gives
/// at beta = 0 and 180 deg (sum AT(k) and sum (-1)^k AT(k), times pi/8 (0.7 pi)^2). So this
/// checks our evaluation of the series, not the series against an independent measurement.
#[test]
fn b4_70_four_quadrant_series_gives_the_bollard_and_reverse_values() {
    let scale = PI / 8.0 * (0.7 * PI) * (0.7 * PI);
    let b = &*B4_70;
    let (ct, cq) = fourier_coefficients(&b.at, &b.bt, &b.aq, &b.bq, (0.0, 1.0));
    assert!((ct * scale - 0.445).abs() < 0.5e-3, "KT0 {}", ct * scale);
    assert!((cq * scale - 0.0666).abs() < 0.5e-4, "KQ0 {}", cq * scale);
    let (ct, _) = fourier_coefficients(&b.at, &b.bt, &b.aq, &b.bq, (PI.sin(), PI.cos()));
    assert!(
        (ct * scale - -0.347).abs() < 0.5e-3,
        "KT at 180 deg {}",
        ct * scale
    );
    // the angle-addition recurrence equals the direct series
    let beta: f64 = 0.7;
    let direct: f64 = (0..21)
        .map(|k| b.at[k] * (k as f64 * beta).cos() + b.bt[k] * (k as f64 * beta).sin())
        .sum();
    let (ct, _) = fourier_coefficients(&b.at, &b.bt, &b.aq, &b.bq, beta.sin_cos());
    assert!((ct - direct).abs() < 1e-14);
    // eq. (9) at bollard equals rho KT0 n^2 D^4
    let c = Characteristic::new(&PropellerSpec {
        table: PropellerTable::B4_70,
        pitch_ratio: None,
        kt_scale: 1.0,
    });
    let (t, _) = open_water(&c, 1000.0, 0.1, 10.0, 0.0);
    let (ct0, _) = fourier_coefficients(&b.at, &b.bt, &b.aq, &b.bq, (0.0, 1.0));
    assert!((t - 1000.0 * ct0 * scale * 100.0 * 1e-4).abs() < 1e-10);
}

#[test]
fn tug_wind_loads_at_0_90_180_deg_match_hand_calculation() {
    let v = tug();
    let plant = Plant::new(&v).unwrap();
    let speed = dpcap_shared::base::units::knots_to_mps(10.0);
    let q = 0.5 * v.densities.air * speed * speed;
    let (af, al, xl, lpp) = (
        v.wind.frontal_area,
        v.wind.lateral_area,
        v.wind.x_lateral,
        v.hull.lpp,
    );
    let load = |deg: f64| {
        plant.environment_load(
            &EnvironmentAt::wind(speed, f64::to_radians(deg)),
            0.0,
            [0.0; 3],
        )
    };
    let head = load(0.0);
    let expected_head = [-0.7 * q * af, 0.0, 0.0];
    let beam = load(90.0);
    let expected_beam = [0.0, -0.9 * q * al, -0.9 * q * al * xl];
    let stern = load(180.0);
    let expected_stern = [0.7 * q * af, 0.0, 0.0];
    for (got, want) in [
        (head, expected_head),
        (beam, expected_beam),
        (stern, expected_stern),
    ] {
        for k in 0..3 {
            assert!((got[k] - want[k]).abs() < 1e-12, "{got:?} vs {want:?}");
        }
    }
    // from 45 deg the arm moves 0.15 Lpp forward of x_L
    let bow = load(45.0);
    assert!((bow[2] / bow[1] - (xl + 0.15 * lpp)).abs() < 1e-12);
}

#[test]
fn crossflow_drag_of_a_constant_section_equals_the_analytic_integral() {
    let mut v = tug();
    let cf = v.hull.crossflow.as_mut().unwrap();
    cf.sections.clear();
    cf.cd = Some(0.7);
    let hull = HullModel::new(&v.hull, &v.time_domain().unwrap().hull, v.densities.water);
    let (vv, r) = (0.08, 0.25);
    let (y, n) = hull.crossflow(vv, r);
    let half = v.hull.lpp / 2.0;
    let w = |x: f64| vv + x * r;
    // int |w| w dx = |w| w^2 / (3 r); int x |w| w dx = (|w| w^3 / 4 - v |w| w^2 / 3) / r^2
    let iy = (w(half).abs() * w(half).powi(2) - w(-half).abs() * w(-half).powi(2)) / (3.0 * r);
    let f2 =
        |x: f64| (w(x).abs() * w(x).powi(3) / 4.0 - vv * w(x).abs() * w(x).powi(2) / 3.0) / (r * r);
    let inn = f2(half) - f2(-half);
    let k = -0.5 * v.densities.water * v.hull.draft * 0.7;
    assert!((y - k * iy).abs() < 1e-14 * (k * iy).abs().max(1e-3));
    assert!((n - k * inn).abs() < 1e-14 * (k * inn).abs().max(1e-3));
    // the same through the raw integral with a different strip count
    let (ry, _) = crossflow_integrals(hull.strips(), vv, r);
    assert!((ry * -0.5 * v.densities.water - y).abs() < 1e-15);
}

/// The moments' closed form against the strip-by-strip Gauss integration (exact on each side of
/// the zero of w) on both built-in hulls, across sway-yaw combinations whose zero lies anywhere
/// along the hull, beyond it, on a strip edge, with no yaw and with no sway.
#[test]
fn crossflow_by_moments_equals_the_strip_by_strip_integration() {
    for name in ["tug-model", "psv-80"] {
        let v = Vessel::builtin(name).unwrap();
        let hull = HullModel::new(&v.hull, &v.time_domain().unwrap().hull, v.densities.water);
        let half = v.hull.lpp / 2.0;
        let edge = hull.strips()[3].x1;
        let speed = (v.hull.lpp * 9.81).sqrt() * 0.1;
        let mut cases: Vec<(f64, f64)> = vec![(speed, 0.0), (0.0, speed / half), (-speed, 0.0)];
        cases.push((-edge * speed / half, speed / half));
        for i in 0..400 {
            let a = f64::from(i) * 0.618_033_988_75;
            let (vv, r) = (
                speed * (a * 1.7).sin(),
                2.0 * speed / half * (a * 2.3).cos(),
            );
            cases.push((vv, r));
        }
        for (vv, r) in cases {
            let (y, n) = hull.crossflow(vv, r);
            let (gy, gn) = crossflow_integrals(hull.strips(), vv, r);
            let k = -0.5 * v.densities.water;
            let scale = (vv.abs() + r.abs() * half).powi(2) * v.hull.lpp * v.hull.draft;
            assert!(
                (y - k * gy).abs() <= 1e-12 * scale * v.densities.water,
                "{name} v {vv} r {r}: {y} against {}",
                k * gy
            );
            assert!(
                (n - k * gn).abs() <= 1e-12 * scale * half * v.densities.water,
                "{name} v {vv} r {r}: {n} against {}",
                k * gn
            );
        }
    }
}

#[test]
fn hoerner_cd_of_the_tug_midship_section() {
    // B/2T = 0.30 / 0.17 = 1.765: between the table's 1.6392 (0.6914) and 1.8600 (0.6571)
    let cd = hoerner_cd(0.30 / 0.17);
    let expected = 0.6914 + (0.6571 - 0.6914) * (0.30 / 0.17 - 1.6392) / (1.8600 - 1.6392);
    assert!((cd - expected).abs() < 1e-12);
}
