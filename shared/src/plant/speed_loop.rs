//! A DC motor's shaft-speed loop (PI with feedforward), closed inside the plant.
//!
//! The thrust control (`plant/thrust_control.rs`) turns a thrust demand into a motor-speed
//! reference and the steady voltage for it, at the controller's rate. The loop itself runs
//! inside the drive, as a drive's digital loop at a kilohertz does, so the plant evaluates it
//! at every stage of every step:
//!
//!   n_ref = s n_cmd,  V = clamp(s V_ff + K_P (n_ref - n_e) + K_I z),  dz/dt = n_ref - n_e,
//!
//! with z the loop's integral, which stops while the voltage is limited against the error or
//! the error exceeds `INTEGRATION_BAND`, and s the azimuth interlock: the square root of the
//! cosine of the angle the azimuth still has to turn (none beyond 90 deg), so a thruster
//! turning round does not push the vessel sideways on the way (thrust goes with the square of
//! speed). The feedforward scales with the reference: its back-EMF part exactly, its resistive
//! part (R i of the steady current, a few per cent of V) to first order, the loop taking the
//! rest. Sampling any of this at the integration step instead (as a loop outside the plant
//! would) costs the step's accuracy long before the plant's integration does.

use crate::plant::dc_motor::DcMotor;

/// Proportional gain, V per rad/s of speed error.
pub const SPEED_KP: f64 = 0.02;
/// Integral gain, V per rad of accumulated speed error.
pub const SPEED_KI: f64 = 0.1;
/// The integral trims only small speed errors (rad/s): during a spin-up the feedforward and the
/// proportional term do the work, and integrating the large transient error would overshoot.
pub const INTEGRATION_BAND: f64 = 10.0;

/// What the thrust control tells a DC drive's speed loop, held until it changes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedCommand {
    /// motor speed reference n_cmd, rad/s
    pub reference: f64,
    /// the steady voltage V_ff at the reference, V
    pub feedforward: f64,
}

/// The interlock factor s of an azimuth at `angle` commanded to `command` (rad).
pub fn interlock(command: f64, angle: f64) -> f64 {
    if command == angle {
        return 1.0;
    }
    (command - angle).cos().max(0.0).sqrt()
}

/// The armature voltage (V, within the motor's limit) and the integral's rate dz/dt (rad/s)
/// of the loop at motor speed omega (rad/s), integral z (rad) and interlock factor s
/// (`interlock`, 1 for a thruster that does not turn).
pub fn voltage_and_integral_rate(
    motor: &DcMotor,
    command: &SpeedCommand,
    omega: f64,
    integral: f64,
    s: f64,
) -> (f64, f64) {
    let error = s * command.reference - omega;
    let unlimited = s * command.feedforward + SPEED_KP * error + SPEED_KI * integral;
    let limited = motor.clamp_voltage(unlimited);
    let unsaturated = limited == unlimited || (unlimited - limited).signum() != error.signum();
    let rate = if unsaturated && error.abs() < INTEGRATION_BAND {
        error
    } else {
        0.0
    };
    (limited, rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn motor() -> DcMotor {
        DcMotor {
            resistance: 1.5,
            inductance: 6e-4,
            ke: 0.02,
            voltage_limit: 4.8,
        }
    }

    fn command(reference: f64) -> SpeedCommand {
        SpeedCommand {
            reference,
            feedforward: 0.02 * reference + 0.1,
        }
    }

    #[test]
    fn at_its_reference_the_loop_applies_the_feedforward_and_its_integral() {
        let (v, rate) = voltage_and_integral_rate(&motor(), &command(150.0), 150.0, 2.0, 1.0);
        assert_eq!(v, 0.02 * 150.0 + 0.1 + SPEED_KI * 2.0);
        assert_eq!(rate, 0.0);
    }

    #[test]
    fn the_integral_stops_at_the_voltage_limit_and_outside_its_band() {
        // far below the reference: limited, and the error beyond the band
        let (v, rate) = voltage_and_integral_rate(&motor(), &command(220.0), 100.0, 0.0, 1.0);
        assert_eq!((v, rate), (4.8, 0.0));
        // a small error integrates
        let (_, rate) = voltage_and_integral_rate(&motor(), &command(150.0), 147.0, 0.0, 1.0);
        assert_eq!(rate, 3.0);
    }

    #[test]
    fn the_interlock_takes_the_square_root_of_the_cosine_and_stops_beyond_90_deg() {
        assert_eq!(interlock(0.5, 0.5), 1.0);
        assert!((interlock(1.0, 1.0 - std::f64::consts::FRAC_PI_3) - 0.5f64.sqrt()).abs() < 1e-15);
        assert_eq!(interlock(0.0, 2.0), 0.0);
        // a thruster turned away drives toward zero speed
        let (v, _) =
            voltage_and_integral_rate(&motor(), &command(150.0), 0.0, 0.0, interlock(0.5, 2.5));
        assert_eq!(v, 0.0);
    }
}
