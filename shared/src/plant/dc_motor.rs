//! DC motor, the seed paper's eq. (2)-(3).
//!
//! di/dt = -(R/L) i - (Ke/L) n_e + V/L;  Q_DC = Ke i.
//! The armature's electrical time constant L/R is far below the integration step at model scale,
//! so the integrator takes the linear decay -(R/L) i exactly (see `simulation/integrator.rs`): this module
//! exposes it apart from the rest of the right-hand side.

use crate::vessel::DcMotorSpec;

#[derive(Debug, Clone, Copy)]
pub struct DcMotor {
    pub resistance: f64,
    pub inductance: f64,
    pub ke: f64,
    pub voltage_limit: f64,
}

impl DcMotor {
    pub fn new(spec: &DcMotorSpec) -> DcMotor {
        DcMotor {
            resistance: spec.resistance,
            inductance: spec.inductance,
            ke: spec.ke,
            voltage_limit: spec.voltage_limit,
        }
    }

    /// di/dt of eq. (2), A/s, for current i (A), motor speed omega (rad/s), voltage (V).
    pub fn current_rate(&self, current: f64, omega: f64, voltage: f64) -> f64 {
        -self.decay_rate() * current + self.forcing(omega, voltage)
    }

    /// R/L, 1/s: the stiff linear part of eq. (2).
    pub fn decay_rate(&self) -> f64 {
        self.resistance / self.inductance
    }

    /// (V - Ke n_e)/L, A/s: the rest of eq. (2).
    pub fn forcing(&self, omega: f64, voltage: f64) -> f64 {
        (self.clamp_voltage(voltage) - self.ke * omega) / self.inductance
    }

    /// Eq. (3): delivered torque, N m.
    pub fn torque(&self, current: f64) -> f64 {
        self.ke * current
    }

    /// The drive cannot apply more than its voltage limit.
    pub fn clamp_voltage(&self, voltage: f64) -> f64 {
        voltage.clamp(-self.voltage_limit, self.voltage_limit)
    }

    /// Closed-form steady state (current A, speed rad/s) against a viscous load torque b omega
    /// (N m s/rad) with a lossless transmission: V = R i + Ke omega, Ke i = b omega.
    pub fn steady_state_viscous(&self, voltage: f64, damping: f64) -> (f64, f64) {
        let v = self.clamp_voltage(voltage);
        let omega = v * self.ke / (self.ke * self.ke + self.resistance * damping);
        (damping * omega / self.ke, omega)
    }
}
