//! Bow tunnel thruster, the seed paper's eq. (11)-(13), and the loss of tunnel thrust with
//! forward speed.
//!
//! Thrust and torque come from the propeller characteristic in K_T(J) form (eq. 11, see
//! `thrust/propeller.rs`) with the advance speed of eq. (12). Eq. (13) in the paper reads N_b = Y_p x_bt;
//! the moment is the bow thruster's own force times its arm, N_b = Y_b x_bt.

use std::f64::consts::PI;

use crate::vessel::TunnelLoss;

/// Eq. (12): advance speed through the tunnel, V_A = v + r x_BT (m/s).
pub fn advance_speed(v: f64, r: f64, x_bt: f64) -> f64 {
    v + r * x_bt
}

/// Eq. (13): (X_b, Y_b, N_b) = (0, T, T x_bt) for the tunnel thrust T (N, positive to starboard).
pub fn forces(thrust: f64, x_bt: f64) -> [f64; 3] {
    [0.0, thrust, thrust * x_bt]
}

/// Jet speed of a tunnel thruster by momentum theory, V_j = sqrt(|T| / (rho A)), m/s.
pub fn jet_speed(thrust: f64, rho: f64, diameter: f64) -> f64 {
    (thrust.abs() / (rho * PI / 4.0 * diameter * diameter)).sqrt()
}

/// Thrust ratio T/T0 at forward speed u (m/s): the cross-flow bends the jet and its low pressure
/// region sucks the hull back, so tunnel thrust falls to a minimum near u/V_j of a few tenths and
/// recovers at higher speed (Chislett & Bjorheden 1966). Shape: 1 - (1 - min) s e^(1 - s),
/// s = (u / V_j) / at_speed_ratio.
pub fn speed_loss(loss: &TunnelLoss, u: f64, jet_speed: f64) -> f64 {
    if jet_speed <= 0.0 {
        return 1.0;
    }
    let s = (u.abs() / jet_speed) / loss.at_speed_ratio;
    1.0 - (1.0 - loss.min_ratio) * s * (1.0 - s).exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speed_loss_has_its_minimum_where_specified_and_vanishes_at_rest() {
        let loss = TunnelLoss {
            min_ratio: 0.5,
            at_speed_ratio: 0.35,
        };
        assert_eq!(speed_loss(&loss, 0.0, 1.0), 1.0);
        assert!((speed_loss(&loss, 0.35, 1.0) - 0.5).abs() < 1e-12);
        assert!(speed_loss(&loss, 0.30, 1.0) > 0.5);
        assert!(speed_loss(&loss, 0.40, 1.0) > 0.5);
        assert_eq!(speed_loss(&loss, 0.2, 1.0), speed_loss(&loss, -0.2, 1.0));
    }
}
