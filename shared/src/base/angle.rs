//! The folded direction of the Level 1 formulas, and the frame change between the
//! crate's body frame (y to starboard, angles clockwise from above) and DNV-ST-0111's
//! (y to port, angles counter-clockwise) [2.1.8.2] (2016) / [2.8.2] (2021).

use std::f64::consts::{PI, TAU};

use crate::base::units::wrap_two_pi;

/// The folded direction of [3.1.5]-[3.1.7] (2016) / [3.5]-[3.7] (2021): the angle off the bow in
/// [0, pi] of a direction `from` (rad), the same on either side.
pub fn folded(from: f64) -> f64 {
    let d = wrap_two_pi(from);
    if d <= PI { d } else { TAU - d }
}

/// A thrust angle of the DNV frame (counter-clockwise, 90 deg = to port) in the crate's body
/// frame (clockwise, +90 deg = to starboard), in [0, 2 pi); the map is its own inverse.
pub fn from_dnv_angle(alpha_dnv: f64) -> f64 {
    wrap_two_pi(-alpha_dnv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folds_and_changes_frame() {
        assert!((folded(1.5 * PI) - PI / 2.0).abs() < 1e-12);
        assert!((from_dnv_angle(PI / 2.0) - 1.5 * PI).abs() < 1e-12);
    }
}
