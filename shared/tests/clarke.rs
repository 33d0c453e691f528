//! The Clarke et al. (1983) regression (`estimates/clarke.rs`) against the tug's hand-derived coefficients
//! (shared/vessels/tug-model.toml, whose comments cite the same formulas): two derivations of the
//! same numbers, equal to the digits the file prints (to one unit of the last).

use dpcap_shared::Vessel;
use dpcap_shared::estimates::clarke::{MainParticulars, added_mass, displacement_mass, lift};

/// Within one unit of the last digit the file prints (its values were rounded by hand, some
/// cut rather than rounded: yaw 0.0375 is written 0.037).
fn close(value: f64, printed: f64, digits_after_point: i32) -> bool {
    (value - printed).abs() <= 10f64.powi(-digits_after_point) + 1e-12
}

#[test]
fn the_regression_reproduces_the_tugs_hand_derived_coefficients() {
    let tug = Vessel::builtin("tug-model").unwrap();
    let d = tug.time_domain().unwrap();
    // the file's C_B (its mass comment: rho Cb Lpp B T = 11.9 kg with Cb = 0.52)
    let p = MainParticulars {
        lpp: tug.hull.lpp,
        beam: tug.hull.beam,
        draft: tug.hull.draft,
        block_coefficient: 0.52,
        rho_water: tug.densities.water,
    };
    assert!(close(displacement_mass(&p), d.hull.mass, 1));
    let (sway, yaw) = added_mass(&p);
    assert!(close(sway, d.hull.added_mass.sway, 1), "{sway}");
    assert!(close(yaw, d.hull.added_mass.yaw, 3), "{yaw}");
    let (a11, a22) = (d.hull.added_mass.surge, d.hull.added_mass.sway);
    let (y_uv, y_ur, n_uv, n_ur) = lift(&p, a11, a22);
    let file = &d.hull.lift;
    assert!(close(y_uv, file.y_uv, 2), "y_uv {y_uv}");
    assert!(close(y_ur, file.y_ur, 3), "y_ur {y_ur}");
    assert!(close(n_uv, file.n_uv, 3), "n_uv {n_uv}");
    assert!(close(n_ur, file.n_ur, 3), "n_ur {n_ur}");
}

#[test]
fn a_larger_ship_of_the_same_shape_has_the_same_prime_derivatives() {
    // the regression depends on ratios only: scale every length by 30
    let model = MainParticulars {
        lpp: 0.9,
        beam: 0.3,
        draft: 0.085,
        block_coefficient: 0.52,
        rho_water: 1000.0,
    };
    let full = MainParticulars {
        lpp: 27.0,
        beam: 9.0,
        draft: 2.55,
        ..model
    };
    let (a, b) = (
        dpcap_shared::estimates::clarke::derivatives(&model),
        dpcap_shared::estimates::clarke::derivatives(&full),
    );
    assert!((a.y_v - b.y_v).abs() < 1e-15 && (a.n_rdot - b.n_rdot).abs() < 1e-15);
    // added masses scale as lambda^3 and lambda^5
    let (sm, ym) = added_mass(&model);
    let (sf, yf) = added_mass(&full);
    assert!((sf / sm - 30f64.powi(3)).abs() < 1e-6 * 30f64.powi(3));
    assert!((yf / ym - 30f64.powi(5)).abs() < 1e-6 * 30f64.powi(5));
}
