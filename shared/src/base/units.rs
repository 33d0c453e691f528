//! Unit conversions used at the edges (CLI, files, API). Everything inside the model is SI.

use std::f64::consts::{PI, TAU};

/// Metres per second in one knot (1852 m / 3600 s).
pub const MPS_PER_KNOT: f64 = 1852.0 / 3600.0;

/// Standard gravity, m/s^2.
pub const GRAVITY: f64 = 9.80665;

pub fn knots_to_mps(kn: f64) -> f64 {
    kn * MPS_PER_KNOT
}

pub fn mps_to_knots(mps: f64) -> f64 {
    mps / MPS_PER_KNOT
}

/// Wraps an angle (rad) into (-pi, pi]; one already there is returned as it is (exactly, and
/// without the remainder's cost: the time domain wraps every azimuth at every stage).
pub fn wrap_pi(angle: f64) -> f64 {
    if angle > -PI && angle <= PI {
        return angle;
    }
    let a = angle.rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}

/// Wraps an angle (rad) into [0, 2 pi).
pub fn wrap_two_pi(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    // rem_euclid rounds a tiny negative angle up to exactly 2 pi
    if a >= TAU { 0.0 } else { a }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_angles_in_range() {
        assert!((wrap_pi(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_pi(-3.0 * PI / 2.0) - PI / 2.0).abs() < 1e-12);
        // in range: unchanged to the bit; -pi is pi
        assert_eq!(wrap_pi(-0.1), -0.1);
        assert_eq!(wrap_pi(PI), PI);
        assert_eq!(wrap_pi(-PI), PI);
        assert!((wrap_two_pi(-PI / 2.0) - 1.5 * PI).abs() < 1e-12);
        assert_eq!(wrap_two_pi(-1e-18), 0.0);
        assert!((mps_to_knots(knots_to_mps(8.0)) - 8.0).abs() < 1e-12);
    }
}
