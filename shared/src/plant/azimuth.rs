//! Azimuth thruster: slewing with a rate limit and the thrust's body-frame forces (eq. 10).

use crate::base::units::wrap_pi;

/// The azimuth angle after `dt` seconds of slewing from `current` toward `command` (rad) at
/// `rate` (rad/s), along the shorter way round, stopping exactly on the command. This is the exact
/// solution of the rate-limited motion for a command held over the interval, so the integrator
/// evaluates it at each stage time instead of integrating a discontinuous ODE.
pub fn slew(current: f64, command: f64, rate: f64, dt: f64) -> f64 {
    let error = wrap_pi(command - current);
    let reach = rate * dt;
    wrap_pi(current + error.clamp(-reach, reach))
}

/// Eq. (10): X = T cos delta, Y = T sin delta, N = Y x_p - X y_p, for thrust T (N) along the
/// azimuth delta (rad) from (x_p, y_p) (m).
pub fn forces(thrust: f64, (sin_delta, cos_delta): (f64, f64), x: f64, y: f64) -> [f64; 3] {
    let fx = thrust * cos_delta;
    let fy = thrust * sin_delta;
    [fx, fy, fy * x - fx * y]
}

/// Axial inflow speed at the thruster (m/s, before the wake fraction): the water's velocity
/// relative to the thruster, along its axis, for body velocities (u, v, r).
pub fn axial_inflow(nu: [f64; 3], (sin_delta, cos_delta): (f64, f64), x: f64, y: f64) -> f64 {
    let [u, v, r] = nu;
    (u - r * y) * cos_delta + (v + r * x) * sin_delta
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn slewing_is_rate_limited_and_takes_the_short_way() {
        let rate = 30f64.to_radians();
        let after = slew(0.0, PI / 2.0, rate, 1.0);
        assert!((after - rate).abs() < 1e-12);
        assert!((slew(0.0, PI / 2.0, rate, 10.0) - PI / 2.0).abs() < 1e-12);
        // from 170 deg to -170 deg is 20 deg through 180, not 340 deg back
        let a = slew(170f64.to_radians(), -170f64.to_radians(), rate, 0.5);
        assert!((a - (-175f64).to_radians()).abs() < 1e-12);
    }

    #[test]
    fn forces_follow_eq_10() {
        let f = forces(2.0, (1.0, 0.0), -0.4, 0.1);
        assert!(f[0].abs() < 1e-15);
        assert_eq!(f[1], 2.0);
        assert!((f[2] - (2.0 * -0.4)).abs() < 1e-15);
    }
}
