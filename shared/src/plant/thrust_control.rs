//! From each thruster's thrust demand to its drive command: a speed reference and its steady
//! voltage for a DC motor's shaft-speed loop (`plant/speed_loop.rs`, closed inside the plant), a
//! speed reference for an electric drive (which closes its own speed loop,
//! `plant/electric_drive.rs`).
//!
//! The demand becomes a motor-speed reference by inverting the thruster's own model at the
//! measured motion (the propeller characteristic at the present inflow, the tunnel's speed loss):
//! the speed at which the thruster delivers the demanded thrust now. The DC drive applies the
//! steady-state voltage for that speed (feedforward V = Ke w + R Q / (Ke eta)) plus a PI correction
//! on the measured speed. A speed loop, because the DC drive of the paper's model is a speed drive
//! and its feedback rejects the motor's load changes; the inflow-aware reference, because a bollard
//! map alone falls short by a quarter of the thrust once the vessel crabs at 0.1 m/s. The
//! controller refreshes the reference at its own rate (the inflow changes slowly).

use crate::plant::speed_loop::SpeedCommand;
use crate::plant::{Drive, Plant, ThrusterModel};
use crate::thrust::propeller::{bollard_kq, bollard_kt};
use crate::vessel::MAX_THRUSTERS;

#[derive(Debug, Clone)]
pub struct ShaftSpeedLoops {
    /// per thruster: rho K_T0 D^4 and rho K_Q0 D^5 (bollard thrust and torque per n^2)
    thrust_per_n2: Vec<f64>,
    torque_per_n2: Vec<f64>,
    /// per thruster, the last speed reference and its steady drive state (the reference changes
    /// at the controller's rate)
    held: [(f64, f64); MAX_THRUSTERS],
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
            held: [(f64::NAN, 0.0); MAX_THRUSTERS],
        }
    }

    /// Motor speed reference (rad/s) for a thrust demand (N) of thruster k.
    pub fn speed_reference(&self, plant: &Plant, k: usize, thrust: f64) -> f64 {
        let n = thrust.signum() * (thrust.abs() / self.thrust_per_n2[k]).sqrt();
        plant.thrusters[k].shaft.motor_speed(n)
    }

    /// Motor speed (rad/s) at which thruster k delivers `thrust` (N) at body velocity nu and
    /// azimuth delta: secant iterations on the thruster model, from `guess` (rad/s) where it
    /// has the bollard speed's sign and gives the thrust to 10 %, else from the bollard speed. The
    /// runner's guess is the last control step's answer brought to the new demand (T goes with
    /// n^2): the inflow has barely changed, so the search starts a step or two from the root.
    pub fn speed_for_thrust(
        &self,
        plant: &Plant,
        k: usize,
        thrust: f64,
        nu: [f64; 3],
        delta: f64,
        guess: Option<f64>,
    ) -> f64 {
        let bollard = self.speed_reference(plant, k, thrust);
        if thrust == 0.0 {
            return 0.0;
        }
        let va = plant.advance_speed(k, nu, plant.direction(k, delta));
        let f = |omega: f64| plant.open_water_thrust(k, omega, va, nu[0]).0 - thrust;
        // a guess within 10 % of the thrust, else the bollard speed (the secant's six steps
        // are sized for a start that close)
        let (start, fa) = guess
            .filter(|g| g.signum() == bollard.signum() && g.abs() <= 4.0 * bollard.abs())
            .map(|g| (g, f(g)))
            .filter(|(_, fg)| fg.abs() <= 0.1 * thrust.abs())
            .unwrap_or_else(|| (bollard, f(bollard)));
        if fa.abs() < 1e-9 * thrust.abs() {
            return start;
        }
        // the second point 5 % off the bollard start, 0.1 % off a guess
        let spread = if start == bollard { 1.05 } else { 1.001 };
        let (mut a, mut b) = (start, start * spread);
        let (mut fa, mut fb) = (fa, f(b));
        for _ in 0..6 {
            if fb == fa || fb.abs() < 1e-9 * thrust.abs() {
                break;
            }
            let c = b - fb * (b - a) / (fb - fa);
            (a, fa) = (b, fb);
            b = c.clamp(-4.0 * bollard.abs(), 4.0 * bollard.abs());
            fb = f(b);
        }
        // no solution of the right sign (inflow beyond the thruster's reach): push at bollard speed
        if b.signum() == bollard.signum() {
            b
        } else {
            bollard
        }
    }

    /// Steady bollard motor speed (rad/s) and drive state (current A, or torque N m) for a
    /// thrust (N) of thruster k.
    pub fn steady_state(&self, plant: &Plant, k: usize, thrust: f64) -> (f64, f64) {
        let omega = self.speed_reference(plant, k, thrust);
        (omega, self.steady_drive_state(plant, k, omega))
    }

    /// Steady drive state at motor speed omega against the bollard propeller torque: the
    /// current (A) of a DC motor, the torque (N m) of an electric drive.
    fn steady_drive_state(&self, plant: &Plant, k: usize, omega: f64) -> f64 {
        let t = &plant.thrusters[k];
        let n = t.shaft.propeller_speed(omega);
        let load = t
            .shaft
            .load_torque(omega, self.torque_per_n2[k] * n * n.abs());
        match &t.drive {
            Drive::Dc(m) => load / m.ke,
            Drive::Electric(_) => load,
        }
    }

    /// A DC drive's speed loop command for thruster k to run at the speed reference (rad/s):
    /// the reference and its steady voltage V = Ke n + R i (`speed_loop` closes the loop inside
    /// the plant, with the azimuth interlock).
    pub fn speed_command(
        &mut self,
        plant: &Plant,
        k: usize,
        reference: f64,
    ) -> Option<SpeedCommand> {
        let t = &plant.thrusters[k];
        let Drive::Dc(motor) = &t.drive else {
            return None;
        };
        if self.held[k].0 != reference {
            self.held[k] = (reference, self.steady_drive_state(plant, k, reference));
        }
        Some(SpeedCommand {
            reference,
            feedforward: motor.ke * reference + motor.resistance * self.held[k].1,
        })
    }
}
