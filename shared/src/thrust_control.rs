//! From each thruster's thrust demand to its motor voltage: a shaft-speed loop per motor.
//!
//! The demand becomes a motor-speed reference through the bollard characteristic
//! (n = sqrt(|T| / (rho K_T0 D^4)), signed), and the drive applies the steady-state voltage for that
//! speed (feedforward V = Ke w + R Q / (Ke eta)) plus a PI correction on the measured speed. A speed
//! loop rather than an inverse map alone, because the DC drive of the paper's model is a speed
//! drive, and because the feedback rejects what the bollard map leaves out (inflow from the
//! vessel's motion and the tunnel's speed loss): the DP loop then sees the thrust it asked for.
//! The loop runs at every integration step; its integral stops while the voltage is limited.

use crate::plant::{Plant, ThrusterModel};
use crate::propeller::{bollard_kq, bollard_kt};
use crate::vessel::MAX_THRUSTERS;

/// Proportional gain, V per rad/s of speed error.
pub const SPEED_KP: f64 = 0.02;
/// Integral gain, V per rad of accumulated speed error.
pub const SPEED_KI: f64 = 0.2;

#[derive(Debug, Clone)]
pub struct ShaftSpeedLoops {
    /// per thruster: rho K_T0 D^4 and rho K_Q0 D^5 (bollard thrust and torque per n^2)
    thrust_per_n2: Vec<f64>,
    torque_per_n2: Vec<f64>,
    integral: [f64; MAX_THRUSTERS],
}

impl ShaftSpeedLoops {
    pub fn new(plant: &Plant) -> ShaftSpeedLoops {
        let per_n2 = |t: &ThrusterModel, torque: bool| {
            let rho = plant.rho_water;
            if torque {
                rho * bollard_kq(&t.characteristic) * t.diameter.powi(5)
            } else {
                rho * bollard_kt(&t.characteristic) * t.diameter.powi(4)
            }
        };
        ShaftSpeedLoops {
            thrust_per_n2: plant.thrusters.iter().map(|t| per_n2(t, false)).collect(),
            torque_per_n2: plant.thrusters.iter().map(|t| per_n2(t, true)).collect(),
            integral: [0.0; MAX_THRUSTERS],
        }
    }

    /// Motor speed reference (rad/s) for a thrust demand (N) of thruster k.
    pub fn speed_reference(&self, plant: &Plant, k: usize, thrust: f64) -> f64 {
        let n = thrust.signum() * (thrust.abs() / self.thrust_per_n2[k]).sqrt();
        plant.thrusters[k].shaft.motor_speed(n)
    }

    /// Voltage for thruster k given its thrust demand and measured motor speed, advancing the
    /// loop's integral by dt.
    pub fn voltage(&mut self, plant: &Plant, k: usize, thrust: f64, omega: f64, dt: f64) -> f64 {
        let t = &plant.thrusters[k];
        let reference = self.speed_reference(plant, k, thrust);
        let n = t.shaft.propeller_speed(reference);
        let load = self.torque_per_n2[k] * n * n.abs() / t.shaft.eta_r / t.shaft.gear_ratio;
        let current = load / (t.motor.ke * t.shaft.efficiency(reference));
        let feedforward = t.motor.ke * reference + t.motor.resistance * current;
        let error = reference - omega;
        let unlimited = feedforward + SPEED_KP * error + SPEED_KI * self.integral[k];
        let limited = t.motor.clamp_voltage(unlimited);
        if limited == unlimited || (unlimited - limited).signum() != error.signum() {
            self.integral[k] += error * dt;
        }
        limited
    }
}
