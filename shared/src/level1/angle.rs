//! Angle helpers shared by the Level 1 formula modules, and the frame change between the
//! crate's body frame (y to starboard, angles clockwise from above) and DNV-ST-0111's
//! (y to port, angles counter-clockwise) [2.1.8.2] (2016) / [2.8.2] (2021).

use std::f64::consts::{PI, TAU};

/// `a` (rad) brought into [0, 2 pi).
pub fn wrap_2pi(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    // rem_euclid can round a tiny negative angle up to exactly 2 pi
    if w >= TAU { 0.0 } else { w }
}

/// `a` (rad) brought into [-pi, pi).
pub fn wrap_pi(a: f64) -> f64 {
    wrap_2pi(a + PI) - PI
}

/// The folded direction of [3.1.5]-[3.1.7] (2016) / [3.5]-[3.7] (2021): the angle off the bow in
/// [0, pi] of a direction `from` (rad), the same on either side.
pub fn folded(from: f64) -> f64 {
    let d = wrap_2pi(from);
    if d <= PI { d } else { TAU - d }
}

/// A thrust angle of the DNV frame (counter-clockwise, 90 deg = to port) in the crate's body
/// frame (clockwise, +90 deg = to starboard), in [0, 2 pi); the map is its own inverse.
pub fn from_dnv_angle(alpha_dnv: f64) -> f64 {
    wrap_2pi(-alpha_dnv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_into_the_half_open_ranges() {
        assert_eq!(wrap_2pi(-1e-18), 0.0);
        assert!((wrap_2pi(-PI / 2.0) - 1.5 * PI).abs() < 1e-12);
        assert!((wrap_pi(1.5 * PI) + PI / 2.0).abs() < 1e-12);
        assert!((folded(1.5 * PI) - PI / 2.0).abs() < 1e-12);
        assert!((from_dnv_angle(PI / 2.0) - 1.5 * PI).abs() < 1e-12);
    }
}
