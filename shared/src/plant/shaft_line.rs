//! Shaft line, the seed paper's eq. (4)-(6).
//!
//! I_T n_e_dot = Q_DC - Q_fric - Q_P, Q_fric = Q_DC (1 - eta_TR(n_e)), Q_P = Q_O / eta_R,
//! with the propeller torque referred to the motor through the gear ratio.

use std::f64::consts::{LN_10, TAU};

use crate::vessel::Transmission;

use crate::estimates::ThrusterDynamics;

#[derive(Debug, Clone, Copy)]
pub struct ShaftLine {
    /// I_T referred to the motor, kg m^2.
    pub inertia: f64,
    /// motor speed / propeller speed
    pub gear_ratio: f64,
    pub eta_r: f64,
    pub eta_idle: f64,
    pub eta_max: f64,
    /// rad/s
    pub max_speed: f64,
}

impl ShaftLine {
    pub fn new(thruster: &ThrusterDynamics) -> ShaftLine {
        let Transmission {
            eta_idle,
            eta_max,
            max_speed,
        } = thruster.transmission;
        ShaftLine {
            inertia: thruster.drive.inertia(),
            gear_ratio: thruster.gear_ratio,
            eta_r: thruster.relative_rotative_efficiency,
            eta_idle,
            eta_max,
            max_speed,
        }
    }

    /// eta_TR(n_e) of eq. (5): logarithmic in speed, eta_idle at rest, eta_max from max_speed on:
    /// eta = eta_idle + (eta_max - eta_idle) log10(1 + 9 |n_e| / n_max).
    pub fn efficiency(&self, omega: f64) -> f64 {
        let x = (omega.abs() / self.max_speed).min(1.0);
        self.eta_idle + (self.eta_max - self.eta_idle) * (1.0 + 9.0 * x).ln() / LN_10
    }

    /// Motor shaft acceleration of eq. (4), rad/s^2, for the motor torque Q_DC (N m), the motor
    /// speed (rad/s) and the propeller's open-water torque Q_O (N m, at the propeller).
    pub fn acceleration(&self, motor_torque: f64, omega: f64, open_water_torque: f64) -> f64 {
        let delivered = motor_torque * self.efficiency(omega); // Q_DC - Q_fric, eq. (5)
        let propeller = open_water_torque / self.eta_r / self.gear_ratio; // eq. (6) at the motor
        (delivered - propeller) / self.inertia
    }

    /// The motor torque (N m) that holds the motor speed omega against the open-water torque Q_O
    /// (N m, at the propeller): the propeller's torque through eq. (6) and the gear, over eta_TR.
    pub fn load_torque(&self, omega: f64, open_water_torque: f64) -> f64 {
        open_water_torque / self.eta_r / self.gear_ratio / self.efficiency(omega)
    }

    /// Propeller speed n_p, rev/s, for the motor speed (rad/s).
    pub fn propeller_speed(&self, omega: f64) -> f64 {
        omega / (TAU * self.gear_ratio)
    }

    /// Motor speed (rad/s) for the propeller speed n_p (rev/s).
    pub fn motor_speed(&self, n: f64) -> f64 {
        n * TAU * self.gear_ratio
    }
}
