//! A speed-controlled electric thruster drive (frequency converter with an induction or
//! permanent-magnet motor), the drive of full-scale DP thrusters.
//!
//! The drive follows a shaft-speed reference that it ramps at a limited rate. Its speed loop
//! asks for the load torque (the drive's torque observer) plus a proportional correction. The
//! torque is capped at the torque limit and at P_max / |omega|. The motor torque follows that
//! command through the current loop, a first-order lag:
//!
//!   Q_cmd = clamp(Q_load + (I_T / tau_s) (omega_ref - omega), +-min(Q_max, P_max / |omega|)),
//!   dQ/dt = (Q_cmd - Q) / tau_q,
//!
//! and the shaft obeys the seed paper's eq. (4) with Q in place of Q_DC.
//!
//! How it relates to the paper's DC motor (`plant/dc_motor.rs`, eq. 2-3): there the armature current
//! i obeys di/dt = (V - R i - Ke omega) / L, and the shaft-speed loop (`plant/thrust_control.rs`) sets
//! V. The electrical lag is L / R, and the torque and power limits follow from the voltage limit
//! through the back-EMF. Here the converter's current loop is closed inside the drive. So the
//! state is the torque itself, L / R becomes tau_q, and the limits are the converter's explicit
//! ones (torque, power, ramp). These are the quantities a thruster maker gives, where the DC
//! motor's R, L and Ke are a model basin's.
//! A tripped drive (its switchboard lost) commands no torque: the torque decays with tau_q and
//! the propeller coasts down against its own hydrodynamic torque.
//!
//! The drives on one power pool share its power (`plant::PowerPool`): when their commands
//! together would draw more than the pool gives, each drive's positive-power command is cut by
//! the same factor (the power management's load limiting).

use crate::vessel::ElectricDriveSpec;

#[derive(Debug, Clone, Copy)]
pub struct ElectricDrive {
    /// N m at the motor
    pub torque_limit: f64,
    /// W
    pub power_limit: f64,
    /// Largest rate of the speed reference, rad/s^2.
    pub ramp_rate: f64,
    /// Proportional speed gain I_T / tau_s, N m per rad/s.
    pub speed_gain: f64,
    /// tau_q, s
    pub torque_time_constant: f64,
}

impl ElectricDrive {
    pub fn new(spec: &ElectricDriveSpec) -> ElectricDrive {
        ElectricDrive {
            torque_limit: spec.torque_limit,
            power_limit: spec.power_limit_kw * 1e3,
            ramp_rate: spec.rated_speed / spec.ramp_time_s,
            speed_gain: spec.inertia / spec.speed_time_constant_s,
            torque_time_constant: spec.torque_time_constant_s,
        }
    }

    /// The largest torque magnitude at motor speed omega (rad/s), N m.
    pub fn torque_available(&self, omega: f64) -> f64 {
        let power_bound = self.power_limit / omega.abs().max(1e-9);
        self.torque_limit.min(power_bound)
    }

    /// The speed loop's torque command (N m) at motor speed omega toward reference (rad/s), with
    /// the load torque `load` (N m at the motor) fed forward.
    pub fn torque_command(&self, omega: f64, reference: f64, load: f64) -> f64 {
        let limit = self.torque_available(omega);
        (load + self.speed_gain * (reference - omega)).clamp(-limit, limit)
    }

    /// 1/tau_q, 1/s: the linear decay the integrator takes exactly.
    pub fn decay_rate(&self) -> f64 {
        1.0 / self.torque_time_constant
    }

    /// The torque command (N m) of a drive that may be tripped (then none).
    pub fn command(&self, omega: f64, reference: f64, load: f64, tripped: bool) -> f64 {
        if tripped {
            0.0
        } else {
            self.torque_command(omega, reference, load)
        }
    }

    /// dQ/dt (N m/s) of the current loop at torque Q toward `command`: (Q_cmd - Q) / tau_q.
    pub fn lag_rate(&self, torque: f64, command: f64) -> f64 {
        (command - torque) / self.torque_time_constant
    }

    /// The speed reference after dt (s): `previous` moved toward `target` at the ramp rate.
    pub fn ramp(&self, previous: f64, target: f64, dt: f64) -> f64 {
        let step = self.ramp_rate * dt;
        previous + (target - previous).clamp(-step, step)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drive() -> ElectricDrive {
        ElectricDrive::new(&ElectricDriveSpec {
            rated_speed: 20.0,
            torque_limit: 1e5,
            power_limit_kw: 1800.0,
            ramp_time_s: 10.0,
            speed_time_constant_s: 1.0,
            torque_time_constant_s: 0.1,
            inertia: 5000.0,
        })
    }

    #[test]
    fn power_caps_the_torque_above_the_corner_speed() {
        let d = drive();
        assert_eq!(d.torque_available(10.0), 1e5);
        assert!((d.torque_available(20.0) * 20.0 - 1.8e6).abs() < 1e-6);
        assert_eq!(
            d.torque_command(20.0, 1000.0, 0.0),
            d.torque_available(20.0)
        );
    }

    #[test]
    fn the_reference_ramps_at_rated_speed_per_ramp_time() {
        let d = drive();
        assert_eq!(d.ramp(0.0, 20.0, 1.0), 2.0);
        assert_eq!(d.ramp(19.5, 20.0, 1.0), 20.0);
        assert_eq!(d.ramp(0.0, -20.0, 0.5), -1.0);
    }

    #[test]
    fn a_tripped_drive_lets_the_torque_decay() {
        let d = drive();
        let rate = |tripped| d.lag_rate(500.0, d.command(10.0, 10.0, 500.0, tripped));
        assert_eq!(rate(false), 0.0);
        assert_eq!(rate(true), -5000.0);
    }
}
