//! The recorder: the channels of every run (pose, velocities, demands and deliveries, weather,
//! per thruster thrust, angle, speed, drive), sampled at the recorder's rate.

use crate::environment::EnvironmentAt;
use crate::plant::{ActuatorInputs, Drive, Plant, PlantState};
use crate::simulation::outcome::TimeSeries;
use crate::simulation::scenario::Scenario;

pub(super) struct Sample<'s> {
    pub(super) time: f64,
    pub(super) state: &'s PlantState,
    pub(super) inputs: &'s ActuatorInputs,
    pub(super) requested: [f64; 3],
    pub(super) delivered: [f64; 3],
    pub(super) thrust_demand: &'s [f64],
    pub(super) thrust: Vec<f64>,
    /// per thruster, what its drive applies (`Plant::drive_command`)
    pub(super) drive_command: Vec<f64>,
    pub(super) env: EnvironmentAt,
    pub(super) position_error: f64,
    pub(super) heading_error: f64,
}

pub(super) struct Recorder {
    pub(super) thrusters: usize,
    /// Loa, m: the paper's displacement plots are in ship lengths
    pub(super) loa: f64,
    pub(super) series: TimeSeries,
}

/// Channels of every run, in order; per thruster k the `thrusters[k].*` block follows.
pub(super) const VESSEL_CHANNELS: [&str; 19] = [
    "t_s",
    "x_m",
    "y_m",
    "psi_deg",
    "u_mps",
    "v_mps",
    "r_deg_s",
    "tau_r_x_n",
    "tau_r_y_n",
    "tau_r_n_nm",
    "tau_d_x_n",
    "tau_d_y_n",
    "tau_d_n_nm",
    "wind_speed_mps",
    "wind_from_deg",
    "position_error_m",
    "heading_error_deg",
    "setpoint_distance_loa",
    "x_over_l",
];

pub(super) const THRUSTER_CHANNELS: [&str; 5] = [
    "azimuth_cmd_deg",
    "azimuth_deg",
    "thrust_cmd_n",
    "thrust_n",
    "shaft_speed_rad_s",
];

/// The drive's command and state channels: a DC motor's voltage and current, an electric
/// drive's speed reference and torque.
pub(super) fn drive_channels(drive: &Drive) -> [&'static str; 2] {
    match drive {
        Drive::Dc(_) => ["voltage_v", "current_a"],
        Drive::Electric(_) => ["speed_ref_rad_s", "torque_nm"],
    }
}

impl Recorder {
    pub(super) fn new(plant: &Plant, scenario: &Scenario) -> Recorder {
        let mut channels: Vec<String> = VESSEL_CHANNELS.iter().map(|c| c.to_string()).collect();
        channels.push("y_over_l".into());
        for k in 0..plant.thrusters.len() {
            channels.extend(
                THRUSTER_CHANNELS
                    .iter()
                    .chain(&drive_channels(&plant.thrusters[k].drive))
                    .map(|c| format!("thrusters[{k}].{c}")),
            );
        }
        let capacity = (scenario.duration_s * scenario.record_hz) as usize + 2;
        let columns = channels
            .iter()
            .map(|_| Vec::with_capacity(capacity))
            .collect();
        Recorder {
            thrusters: plant.thrusters.len(),
            loa: plant.loa,
            series: TimeSeries { channels, columns },
        }
    }

    pub(super) fn push(&mut self, s: &Sample) {
        let [x, y, psi] = s.state.pose();
        let [u, v, r] = s.state.velocity();
        let loa_len = self.loa;
        let mut row = vec![
            s.time,
            x,
            y,
            psi.to_degrees(),
            u,
            v,
            r.to_degrees(),
            s.requested[0],
            s.requested[1],
            s.requested[2],
            s.delivered[0],
            s.delivered[1],
            s.delivered[2],
            s.env.wind_speed,
            s.env.wind_from.to_degrees(),
            s.position_error,
            s.heading_error,
            s.position_error / loa_len,
            x / loa_len,
            y / loa_len,
        ];
        for k in 0..self.thrusters {
            row.extend([
                s.inputs.azimuth_command[k].to_degrees(),
                s.state.azimuth(k).to_degrees(),
                s.thrust_demand[k],
                s.thrust[k],
                s.state.motor_speed(k),
                s.drive_command[k],
                s.state.current(k),
            ]);
        }
        for (column, value) in self.series.columns.iter_mut().zip(row) {
            column.push(value);
        }
    }
}
