//! Rudders behind propellers, DNV-ST-0111 [3.1.10] (2016) / [3.10] (2021), the same in both:
//! F_surge = T_eff (1 - Cx alpha^2), F_sway = T_eff Cy alpha (alpha in DEGREES, at most 30),
//! Cy = 0.0126 k1 k2 A_r / D^2, Cx = 0.02 Cy; only with positive (ahead) thrust.

use crate::vessel::{RudderProfile, RudderSpec};

/// The largest rudder angle the formulas allow, deg.
pub const MAX_RUDDER_ANGLE_DEG: f64 = 30.0;

/// k1 of Table 3-5 (ahead).
pub fn k1(profile: RudderProfile) -> f64 {
    match profile {
        RudderProfile::NacaGoettingen => 1.1,
        RudderProfile::Hollow => 1.35,
        RudderProfile::FlatSided => 1.1,
        RudderProfile::FishTail => 1.4,
        RudderProfile::Flap => 1.65,
        RudderProfile::Nozzle => 1.9,
        RudderProfile::Mixed => 1.21,
    }
}

/// k2 of Table 3-6: 1.15 behind a fixed nozzle, else 1.0.
pub fn k2(behind_fixed_nozzle: bool) -> f64 {
    if behind_fixed_nozzle { 1.15 } else { 1.0 }
}

/// The usable rudder angle of `spec`, deg: its maximum, capped at 30 deg (and not negative).
pub fn max_rudder_angle_deg(spec: &RudderSpec) -> f64 {
    spec.max_angle_deg.clamp(0.0, MAX_RUDDER_ANGLE_DEG)
}

/// (Cx, Cy) per deg^2 and per deg for a propeller of `diameter` m; zero for a non-positive
/// diameter.
pub fn rudder_coefficients(spec: &RudderSpec, diameter: f64) -> (f64, f64) {
    if diameter.is_nan() || diameter <= 0.0 {
        return (0.0, 0.0);
    }
    let cy = 0.0126 * k1(spec.profile) * k2(spec.behind_fixed_nozzle) * spec.area
        / (diameter * diameter);
    (0.02 * cy, cy)
}

/// (F_surge, F_sway) of a propeller of effective thrust `t_eff` (N) with its rudder at
/// `alpha_deg` (deg, capped at +-30): F_sway has the sign of alpha (the side the rudder turns
/// the race to, in the caller's convention). With negative thrust the rudder is ignored:
/// (t_eff, 0).
pub fn rudder_forces(t_eff: f64, alpha_deg: f64, cx: f64, cy: f64) -> (f64, f64) {
    if t_eff <= 0.0 {
        return (t_eff, 0.0);
    }
    let a = alpha_deg.clamp(-MAX_RUDDER_ANGLE_DEG, MAX_RUDDER_ANGLE_DEG);
    (t_eff * (1.0 - cx * a * a), t_eff * cy * a)
}
