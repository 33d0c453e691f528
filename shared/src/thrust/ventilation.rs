//! Thrust loss by ventilation, DNV-ST-0111 [3.1.9.4] (2016) and [3.9.4] (2021), selected by
//! [`Edition`]. Both are a standard normal CDF of the propeller's submergence against the wave
//! motion; the 2021 formula adds a propeller-load term.
//!
//! 2016: beta = Phi((xi - 0.75 D) / sigma), sigma = 0.25 Hs A min(T', 1), A = Bf C.
//! 2021 (two public transcriptions that agree term by term, the 2021 PDF not seen):
//! beta = Phi(kV1 2 xi / D - kV2 sigma), sigma = 0.25 (A Hs min(T', 1) + max(PLF - 1, 0)),
//! A = kV4 Bf C, PLF = sqrt(T_nom / D^3) / kV3.
//! In both: C = 1 for x >= 0, 1 + 0.4 x / Lpp aft; T' = 0.64 sqrt(Lpp) / Tz, Tz = Tp / 1.4049.

use std::f64::consts::{FRAC_1_SQRT_2, PI};

use crate::base::units::wrap_pi;
use crate::environment::level1_loads::TP_OVER_TZ;
use crate::thrust::Edition;

/// The 2021 constants kV1..kV5.
const KV1: f64 = 2.0;
const KV2: f64 = 1.5;
const KV3: f64 = 15.2;
const KV4: f64 = 0.85;
const KV5: f64 = 0.38;

/// What the ventilation factor of one actuator needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VentilationInput {
    /// xi: submergence of the propeller centre (usually the shaft), draught - z, m; > 0 submerged.
    pub submergence: f64,
    /// Propeller diameter, m.
    pub diameter: f64,
    /// Thruster x, m from Lpp/2 (forward positive).
    pub x: f64,
    /// m.
    pub lpp: f64,
    /// Significant wave height, m.
    pub hs: f64,
    /// Peak period, s (0 = no waves).
    pub tp: f64,
    /// Where the waves come from relative to the bow, rad, clockwise (only |dir| in [0, pi]
    /// matters, so the frame does not).
    pub wave_from: f64,
    /// The actuator's nominal thrust T_nom, N (2021 only).
    pub nominal_thrust_n: f64,
}

/// The ventilation loss factor beta_vent in [0, 1] of `edition`'s formula.
pub fn ventilation_factor(edition: Edition, v: &VentilationInput) -> f64 {
    match edition {
        Edition::Dnv2016 => ventilation_2016(v),
        Edition::Dnv2021 => ventilation_2021(v),
    }
}

/// C = 1 forward of Lpp/2, 1 + 0.4 x / Lpp aft of it.
fn position_factor(x: f64, lpp: f64) -> f64 {
    if x >= 0.0 || lpp <= 0.0 {
        1.0
    } else {
        1.0 + 0.4 * x / lpp
    }
}

/// min(T', 1), T' = 0.64 sqrt(Lpp) / Tz; 1 without a period.
fn period_term(lpp: f64, tp: f64) -> f64 {
    if tp <= 0.0 {
        return 1.0;
    }
    let tz = tp / TP_OVER_TZ;
    (0.64 * lpp.max(0.0).sqrt() / tz).min(1.0)
}

/// Bf of 2016 (k = 1) and 2021 (k = kV5): 1 + k |dir| / pi for |dir| <= pi/2,
/// (1 + k) - k |dir| / pi beyond. The 2016 text prints the second range with an intersection
/// sign where a union is meant.
fn direction_factor(wave_from: f64, k: f64) -> f64 {
    let d = wrap_pi(wave_from).abs();
    if d <= PI / 2.0 {
        1.0 + k * d / PI
    } else {
        1.0 + k - k * d / PI
    }
}

/// [3.1.9.4] (2016). No waves (Hs = 0 or sigma = 0): the limit of the formula, 1 when the
/// propeller centre is at least 0.75 D under water, else 0.
fn ventilation_2016(v: &VentilationInput) -> f64 {
    let margin = v.submergence - 0.75 * v.diameter;
    let a = direction_factor(v.wave_from, 1.0) * position_factor(v.x, v.lpp);
    let sigma = 0.25 * v.hs.max(0.0) * a * period_term(v.lpp, v.tp);
    if sigma <= 0.0 {
        return if margin >= 0.0 { 1.0 } else { 0.0 };
    }
    normal_cdf(margin / sigma)
}

/// [3.9.4] (2021). T_nom is the nominal (maximum) thrust in N, as both public implementations
/// read it. Note: with Hs = 0 the propeller-load term still acts (the formula has no wave-free
/// exception), so a heavily loaded shallow propeller keeps a small loss in calm water.
fn ventilation_2021(v: &VentilationInput) -> f64 {
    if v.diameter <= 0.0 {
        return 1.0;
    }
    let a = KV4 * direction_factor(v.wave_from, KV5) * position_factor(v.x, v.lpp);
    let waves = a * v.hs.max(0.0) * period_term(v.lpp, v.tp);
    let plf = (v.nominal_thrust_n.abs() / v.diameter.powi(3)).sqrt() / KV3;
    let sigma = 0.25 * (waves + (plf - 1.0).max(0.0));
    normal_cdf(KV1 * 2.0 * v.submergence / v.diameter - KV2 * sigma)
}

/// The standard normal cumulative distribution Phi(x) = erfc(-x / sqrt 2) / 2.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x * FRAC_1_SQRT_2)
}

/// The complementary error function, by the Chebyshev fit of W. H. Press et al., Numerical
/// Recipes (2nd ed., sec. 6.2, "erfcc"): fractional error below 1.2e-7 for every x.
pub fn erfc(x: f64) -> f64 {
    const C: [f64; 10] = [
        -1.265_512_23,
        1.000_023_68,
        0.374_091_96,
        0.096_784_18,
        -0.186_288_06,
        0.278_868_07,
        -1.135_203_98,
        1.488_515_87,
        -0.822_152_23,
        0.170_872_77,
    ];
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = C.iter().rev().fold(0.0, |acc, &c| c + t * acc);
    let r = t * (-z * z + poly).exp();
    if x >= 0.0 { r } else { 2.0 - r }
}
