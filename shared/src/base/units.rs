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
    let a = rem_two_pi(angle);
    if a > PI { a - TAU } else { a }
}

/// Wraps an angle (rad) into [0, 2 pi).
pub fn wrap_two_pi(angle: f64) -> f64 {
    let a = rem_two_pi(angle);
    // the remainder rounds a tiny negative angle up to exactly 2 pi
    if a >= TAU { 0.0 } else { a }
}

/// `angle.rem_euclid(2 pi)`, to the bit, without the remainder's cost for an angle within two
/// turns of 0 (the thrust sets' gauges and loss profiles take one per question).
pub fn rem_two_pi(angle: f64) -> f64 {
    if (0.0..TAU).contains(&angle) {
        angle
    } else if angle > -TAU && angle < 0.0 {
        // the remainder of such an angle is the angle itself, made positive by one turn
        angle + TAU
    } else if (TAU..2.0 * TAU).contains(&angle) {
        // exact (Sterbenz), as the remainder is
        angle - TAU
    } else if angle > -2.0 * TAU && angle < -TAU {
        // the remainder's first turn is exact (Sterbenz), the second rounds as its own does
        (angle + TAU) + TAU
    } else {
        angle.rem_euclid(TAU)
    }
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
        // the shortcut is the remainder, to the bit, on both sides of every boundary
        for a in [
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            1.0,
            -1.0,
            TAU,
            -TAU,
            3.0 * PI,
            -3.0 * PI,
            7.5,
            -7.5,
            TAU - 1e-15,
            -TAU + 1e-15,
            1e6,
            -1e6,
            f64::MIN_POSITIVE,
            2.0 * TAU,
            2.0 * TAU - 1e-15,
            TAU + 1e-15,
            -TAU - 1e-15,
            5.0 * PI,
            -5.0 * PI,
            -2.0 * TAU,
            -2.0 * TAU + 1e-15,
            -3.0 * PI - 1e-13,
            -7.0,
            -12.0,
        ] {
            assert_eq!(rem_two_pi(a).to_bits(), a.rem_euclid(TAU).to_bits(), "{a}");
        }
        assert!(rem_two_pi(f64::NAN).is_nan());
        assert!((mps_to_knots(knots_to_mps(8.0)) - 8.0).abs() < 1e-12);
    }
}
