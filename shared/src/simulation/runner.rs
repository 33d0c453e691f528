//! The scenario runner and recorder: fixed integration step, controller, allocator and the thrust
//! control's speed references at the controller's rate (the DC drives' shaft-speed loops run
//! inside the plant, the electric drives' reference ramps at every step), recording at the
//! recorder's rate.
//!
//! A run depends only on the vessel, the scenario and its seed: no clock, no thread, no global
//! state, so the same inputs give bit-identical results on any machine or worker.
//!
//! About 690 lines, kept whole: a step of the closed loop (controller, allocation, planned failure,
//! integration, statistics) works on one `Simulation` state; what a run returns is in
//! `outcome.rs`, the recording in `recorder.rs`.

use crate::allocation::paper::{Allocation, AllocationError, Allocator};
use crate::allocation::tracking::TrackingAllocator;
use crate::base::units::{knots_to_mps, wrap_pi};
use crate::base::validation::ValidationErrors;
use crate::control::controller::{
    ControllerGains, DpController, Scales, body_errors, move_reference,
};
use crate::control::joystick::levers_at;
use crate::environment::EnvironmentAt;
use crate::environment::gust::{Gust, GustSeries, PEAK_SPACING};
use crate::environment::slow_drift::SlowDrift;
use crate::environment::wind::gusty_speed;
use crate::plant::thrust_control::ShaftSpeedLoops;
use crate::plant::{ActuatorInputs, Drive, Plant, PlantState};
use crate::simulation::integrator::Integrator;
use crate::simulation::outcome::Accumulator;
pub use crate::simulation::outcome::{
    DeviationStatistics, FailureOutcome, Run, Statistics, Summary, TimeSeries,
};
use crate::simulation::recorder::{Recorder, Sample};
use crate::simulation::scenario::{Criteria, Mode, Scenario, Setpoint, ThrusterStart};
use crate::vessel::{ThrustModel, ThrusterKind, Vessel};

#[derive(Debug, thiserror::Error)]
pub enum SimulationError {
    #[error("{0}")]
    Invalid(#[from] ValidationErrors),
    #[error(transparent)]
    Plant(#[from] crate::plant::PlantError),
    #[error("allocation: {0}")]
    Allocation(#[from] AllocationError),
    #[error("allocation over the Level 1 thrust sets: {0}")]
    SectorAllocation(#[from] crate::allocation::sector::SectorError),
}

/// The allocator of a run, as the vessel's `thrust_model` says.
enum ThrustAllocator {
    Paper(Box<Allocator>),
    Level1(Box<TrackingAllocator>),
}

impl ThrustAllocator {
    fn allocate(&mut self, tau: [f64; 3]) -> Result<Allocation, SimulationError> {
        Ok(match self {
            ThrustAllocator::Paper(a) => a.allocate(tau)?,
            ThrustAllocator::Level1(a) => a.allocate(tau)?,
        })
    }
}

/// Simulated seconds between the Level 1 allocator's global searches at full scale (Froude-scaled
/// for a model): a safety net, as tracking with its jumps across forbidden sectors stays within
/// 1 % of the global optimum by itself (`shared/tests/tracking_allocation.rs`).
pub const GLOBAL_ALLOCATION_PERIOD_S: f64 = 600.0;

/// The vessel with nothing lost.
fn intact_condition(vessel: &Vessel) -> crate::vessel::power::Condition {
    crate::vessel::power::Condition {
        group: None,
        thruster_alive: vec![true; vessel.thrusters.len()],
        switchboard_alive: vec![true; vessel.power.as_ref().map_or(0, |p| p.switchboards.len())],
    }
}

/// The control period of a scenario, s: its controller's rate (10 Hz without one) on its step.
fn control_period(scenario: &Scenario) -> f64 {
    let rate = scenario.controller.as_ref().map_or(10.0, |g| g.rate_hz);
    ((1.0 / (rate * scenario.dt_s)).round()).max(1.0) * scenario.dt_s
}

/// The Level 1 thrust sets of `condition` at the scenario's sea (ventilation from its waves,
/// relative to the starting heading), their losses set on the plant's live thrusters, and the
/// allocator over them.
fn level1_allocator(
    vessel: &Vessel,
    plant: &mut Plant,
    scenario: &Scenario,
    condition: &crate::vessel::power::Condition,
) -> Result<TrackingAllocator, SimulationError> {
    use crate::thrust::thruster_sets::ConditionBase;
    let edition = crate::thrust::Edition::default();
    let waves = scenario.environment.waves.as_ref();
    let sea = crate::environment::level1_loads::SeaState {
        wind_mps: 0.0,
        current_mps: 0.0,
        hs_m: waves.map_or(0.0, |w| w.hs_m),
        tp_s: waves.map_or(0.0, |w| w.tp_s),
    };
    let from = waves.map_or(0.0, |w| {
        (w.from_deg - scenario.initial.pose[2]).to_radians()
    });
    let base = ConditionBase::new(vessel, edition, condition);
    let max_thrust: Vec<f64> = plant.thrusters.iter().map(|t| t.max_thrust).collect();
    let sets = base.time_domain(vessel, edition, &sea, from, &max_thrust);
    for (j, &k) in sets.index.iter().enumerate() {
        plant.thrusters[k].loss = Some(crate::plant::ThrustLoss {
            profile: base.profiles[k].clone(),
            ventilation: sets.beta[j],
        });
    }
    let period = GLOBAL_ALLOCATION_PERIOD_S / vessel.froude_scale.sqrt();
    let every = (period / control_period(scenario)).round().max(1.0) as usize;
    let set_thrust = sets.index.iter().map(|&k| max_thrust[k]).collect();
    Ok(TrackingAllocator::new(sets.config, set_thrust, every)?)
}

/// The non-dimensional scales of eq. (18) and the joystick for a vessel.
pub fn scales(vessel: &Vessel) -> Scales {
    let force = vessel.reference_thrust();
    Scales {
        length: vessel.hull.loa,
        force,
        moment: force * vessel.hull.lpp / 2.0,
    }
}

/// The scenario's failure against the vessel: which thrusters its group takes down.
fn plan_failure(
    vessel: &Vessel,
    f: &crate::simulation::scenario::FailureSpec,
) -> Result<PlannedFailure, SimulationError> {
    let condition = vessel
        .conditions()
        .into_iter()
        .skip(1)
        .find(|c| c.group.as_deref() == Some(f.group.as_str()))
        .ok_or_else(|| f.unknown_group(vessel))?;
    Ok(PlannedFailure {
        group: f.group.clone(),
        at_s: f.at_s,
        lost: condition
            .thruster_alive
            .iter()
            .map(|alive| !alive)
            .collect(),
        pools_after: crate::plant::power_pools(vessel, &condition.switchboard_alive),
        condition,
        happened: false,
        max_position_error: 0.0,
        max_heading_error: 0.0,
        last_outside: None,
    })
}

/// The waves' random stream: the case's seed moved by a fixed odd constant (the golden ratio's),
/// so gusts and waves of one seed are independent draws.
fn wave_seed(seed: u64) -> u64 {
    seed.wrapping_add(0x9E37_79B9_7F4A_7C15)
}

/// The sensors' random stream: the seed moved by twice the waves' constant.
fn sensor_seed(seed: u64) -> u64 {
    wave_seed(wave_seed(seed))
}

/// Runs a scenario on a vessel.
pub fn simulate(vessel: &Vessel, scenario: &Scenario) -> Result<Run, SimulationError> {
    scenario.validate()?;
    let mut sim = Simulation::new(vessel, scenario)?;
    sim.run()?;
    Ok(sim.finish())
}

struct Simulation<'a> {
    vessel: &'a Vessel,
    scenario: &'a Scenario,
    plant: Plant,
    integrator: Integrator,
    allocator: ThrustAllocator,
    /// every thruster as the paper's allocator sees it
    actuators: Vec<crate::allocation::paper::Actuator>,
    loops: ShaftSpeedLoops,
    controller: DpController,
    scales: Scales,
    gust: GustSeries,
    slow_drift: SlowDrift,
    sensors: Option<crate::control::sensors::Sensors>,
    state: PlantState,
    inputs: ActuatorInputs,
    thrust_demand: Vec<f64>,
    /// motor speed references of the shaft-speed loops, rad/s
    speed_reference: Vec<f64>,
    tau_requested: [f64; 3],
    start_pose: [f64; 3],
    /// the reference model's setpoint, which the PID follows
    reference: [f64; 3],
    criteria: Option<Criteria>,
    recorder: Recorder,
    max_position_error: f64,
    max_heading_error: f64,
    failure_time: Option<f64>,
    utilisation_sum: f64,
    utilisation_max: f64,
    time: f64,
    /// thruster indices in the allocator's order: all of them, the survivors after a failure
    allocated: Vec<usize>,
    failure: Option<PlannedFailure>,
    position_deviation: Accumulator,
    heading_deviation: Accumulator,
    /// the thrusters' directions at the last state the integrator reached
    directions: Option<crate::plant::Directions>,
}

/// The scenario's failure, resolved against the vessel.
struct PlannedFailure {
    group: String,
    at_s: f64,
    /// per thruster: lost with the group
    lost: Vec<bool>,
    /// the power pools of the switchboards left
    pools_after: Vec<crate::plant::PowerPool>,
    /// the vessel after the loss
    condition: crate::vessel::power::Condition,
    happened: bool,
    max_position_error: f64,
    max_heading_error: f64,
    /// last time outside the criteria after the failure
    last_outside: Option<f64>,
}

impl<'a> Simulation<'a> {
    fn new(vessel: &'a Vessel, scenario: &'a Scenario) -> Result<Simulation<'a>, SimulationError> {
        let plant = Plant::new(vessel)?;
        let scales = scales(vessel);
        let gains = match (&scenario.controller, &vessel.controller) {
            (Some(g), _) | (None, Some(g)) => g.clone(),
            (None, None) => {
                let m = &plant.body.mass_matrix;
                let inertia = [m[(0, 0)], m[(1, 1)], m[(2, 2)]];
                ControllerGains::from_bandwidth(inertia, scales, vessel.froude_scale)
            }
        };
        let gust = match &scenario.environment.wind {
            Some(w) => match &w.gust {
                Some(spec) => Gust::new(
                    spec,
                    knots_to_mps(w.speed_kn),
                    scenario.duration_s,
                    scenario.seed,
                )
                .sampled(scenario.duration_s + 1.0, PEAK_SPACING),
                None => GustSeries::calm(),
            },
            None => GustSeries::calm(),
        };
        let slow_drift = match &scenario.environment.waves {
            Some(w) => match &w.slow_drift {
                Some(spec) => SlowDrift::new(
                    spec,
                    w.hs_m,
                    w.tp_s,
                    scenario.duration_s + 1.0,
                    wave_seed(scenario.seed),
                ),
                None => SlowDrift::none(),
            },
            None => SlowDrift::none(),
        };
        let mut state = PlantState::default();
        let [x, y, psi] = scenario.initial.pose;
        state.set_pose([x, y, psi.to_radians()]);
        let [u, v, r] = scenario.initial.velocity;
        state.set_velocity([u, v, r.to_radians()]);
        for (k, t) in plant.thrusters.iter().enumerate() {
            if t.kind == ThrusterKind::Tunnel {
                state.set_azimuth(k, std::f64::consts::FRAC_PI_2);
            }
        }
        let mut inputs = ActuatorInputs::default();
        let free = matches!(scenario.mode, Mode::FreeFloating);
        for k in 0..plant.thrusters.len() {
            inputs.azimuth_command[k] = state.azimuth(k);
            // free floating: every drive disconnected (no torque, the propellers windmill)
            inputs.tripped[k] = free;
        }
        let criteria = match scenario.mode {
            Mode::StationKeeping { .. } => Some(scenario.criteria.clone().unwrap_or_default()),
            _ => None,
        };
        let recorder = Recorder::new(&plant, scenario);
        // the plant's thrust limits: the time-domain model is resolved once
        let actuators =
            crate::allocation::paper::actuators_with(vessel, |k| plant.thrusters[k].max_thrust);
        let failure = match &scenario.failure {
            Some(f) => Some(plan_failure(vessel, f)?),
            None => None,
        };
        let mut plant = plant;
        let allocator = match vessel.thrust_model {
            ThrustModel::Paper => {
                ThrustAllocator::Paper(Box::new(Allocator::from_actuators(&actuators)?))
            }
            ThrustModel::Level1 => {
                let intact = intact_condition(vessel);
                ThrustAllocator::Level1(Box::new(level1_allocator(
                    vessel, &mut plant, scenario, &intact,
                )?))
            }
        };
        let mut sim = Simulation {
            allocated: (0..plant.thrusters.len()).collect(),
            failure,
            position_deviation: Accumulator::new(),
            heading_deviation: Accumulator::new(),
            directions: None,
            integrator: Integrator::with_speed_loops(&plant, scenario.dt_s),
            allocator,
            actuators,
            loops: ShaftSpeedLoops::new(&plant),
            controller: DpController::new(gains, scales),
            thrust_demand: vec![0.0; plant.thrusters.len()],
            speed_reference: vec![0.0; plant.thrusters.len()],
            start_pose: state.pose(),
            reference: state.pose(),
            plant,
            scales,
            gust,
            slow_drift,
            sensors: scenario.sensors.as_ref().map(|spec| {
                crate::control::sensors::Sensors::new(spec, sensor_seed(scenario.seed))
            }),
            state,
            inputs,
            tau_requested: [0.0; 3],
            criteria,
            recorder,
            vessel,
            scenario,
            max_position_error: 0.0,
            max_heading_error: 0.0,
            failure_time: None,
            utilisation_sum: 0.0,
            utilisation_max: 0.0,
            time: 0.0,
        };
        let start = sim.environment(0.0);
        sim.plant.hold(&start);
        if scenario.initial.thrusters == ThrusterStart::Balanced
            && !matches!(scenario.mode, Mode::FreeFloating)
        {
            sim.balance()?;
        }
        Ok(sim)
    }

    /// Starts the thrusters at the static allocation of the mean environmental load.
    fn balance(&mut self) -> Result<(), SimulationError> {
        let mut mean = self.environment(0.0);
        mean.slow_drift = 0.0;
        if let Some(w) = &self.scenario.environment.wind {
            mean.wind_speed = knots_to_mps(w.speed_kn);
        }
        let load = self.plant.load_at_rest(&mean, self.state.pose()[2]);
        let tau = load.map(|f| -f);
        let allocation = self.allocator.allocate(tau)?;
        for (j, s) in allocation.thrusters.iter().enumerate() {
            let k = self.allocated[j];
            let (omega, drive_state) = self.loops.steady_state(&self.plant, k, s.thrust);
            self.state.set_motor(k, drive_state, omega);
            self.speed_reference[k] = omega;
            if matches!(self.plant.thrusters[k].drive, Drive::Electric(_)) {
                self.inputs.drive[k] = omega;
            }
            self.thrust_demand[k] = s.thrust;
            if let Some(angle) = self.commanded_angle(k, s) {
                self.state.set_azimuth(k, angle);
                self.inputs.azimuth_command[k] = angle;
            }
        }
        self.controller.preset(allocation.delivered);
        Ok(())
    }

    fn environment(&self, t: f64) -> EnvironmentAt {
        let e = &self.scenario.environment;
        let mut env = EnvironmentAt::calm();
        if let Some(w) = &e.wind {
            env.wind_speed = gusty_speed(knots_to_mps(w.speed_kn), self.gust.at(t));
            env.wind_from = w.from_deg.to_radians();
        }
        if let Some(c) = &e.current {
            env.current_speed = c.speed_mps;
            env.current_from = c.from_deg.to_radians();
        }
        if let Some(w) = &e.waves {
            env.hs = w.hs_m;
            env.tp = w.tp_s;
            env.waves_from = w.from_deg.to_radians();
            env.slow_drift = self.slow_drift.factor(t) - 1.0;
        }
        env
    }

    /// The setpoint in force at time t (earth frame, rad).
    fn setpoint(&self, t: f64) -> [f64; 3] {
        let table: &[Setpoint] = match &self.scenario.mode {
            Mode::StationKeeping { setpoints } => setpoints,
            _ => &[],
        };
        table
            .iter()
            .rev()
            .find(|s| s.t_s <= t)
            .map_or(self.start_pose, |s| [s.x_m, s.y_m, s.psi_deg.to_radians()])
    }

    fn control(&mut self, dt: f64) -> Result<(), SimulationError> {
        let true_pose = self.state.pose();
        let pose = match self.sensors.as_mut() {
            Some(s) => s.measure(self.time, true_pose),
            None => true_pose,
        };
        let g = &self.controller.gains;
        let (speed, yaw_rate) = (
            g.reference_speed_mps,
            g.reference_yaw_rate_deg_s.to_radians(),
        );
        let previous = self.reference;
        self.reference = move_reference(previous, self.setpoint(self.time), speed, yaw_rate, dt);
        let errors = body_errors(self.reference, pose);
        let (s, c) = pose[2].sin_cos();
        let (dx, dy) = (
            (self.reference[0] - previous[0]) / dt,
            (self.reference[1] - previous[1]) / dt,
        );
        let nu = self.state.velocity();
        let error_rate = [
            c * dx + s * dy - nu[0],
            -s * dx + c * dy - nu[1],
            wrap_pi(self.reference[2] - previous[2]) / dt - nu[2],
        ];
        let tau = match &self.scenario.mode {
            Mode::Joystick { levers } => self.scales.to_si(levers_at(levers, self.time)),
            Mode::StationKeeping { .. } => self.controller.demand(errors, error_rate),
            Mode::FreeFloating => [0.0; 3],
        };
        self.tau_requested = tau;
        if matches!(self.scenario.mode, Mode::FreeFloating) {
            return Ok(());
        }
        let allocation = self.allocator.allocate(tau)?;
        if matches!(self.scenario.mode, Mode::StationKeeping { .. }) {
            let holding = self.reference == previous;
            self.controller
                .update(errors, tau, allocation.delivered, dt, holding);
        }
        // thrusters see the water's velocity (the current is known to the thrust control)
        let nu_r = self
            .plant
            .relative_velocity(&self.environment(self.time), pose[2], nu);
        for (j, s) in allocation.thrusters.iter().enumerate() {
            let k = self.allocated[j];
            // the last speed brought to the new demand (T goes with n^2) starts the search
            let (last_thrust, last_speed) = (self.thrust_demand[k], self.speed_reference[k]);
            let guess = (last_thrust * s.thrust > 0.0)
                .then(|| last_speed * (s.thrust / last_thrust).sqrt());
            self.thrust_demand[k] = s.thrust;
            if let Some(angle) = self.commanded_angle(k, s) {
                self.inputs.azimuth_command[k] = angle;
            }
            // the speed at which the thruster delivers its demand at the present inflow, along
            // the commanded azimuth
            let delta = self.inputs.azimuth_command[k];
            let reference =
                self.loops
                    .speed_for_thrust(&self.plant, k, s.thrust, nu_r, delta, guess);
            self.speed_reference[k] = reference;
            self.inputs.speed_command[k] = self.loops.speed_command(&self.plant, k, reference);
        }
        Ok(())
    }

    /// The angle thruster k is turned to for setpoint s: an azimuth's thrust angle, a shaft
    /// line's rudder angle for the force asked of it (`RudderModel::setting`); `None` for a
    /// thruster that does not turn.
    fn commanded_angle(
        &self,
        k: usize,
        s: &crate::allocation::paper::ThrusterSetpoint,
    ) -> Option<f64> {
        let t = &self.plant.thrusters[k];
        match (t.kind, &t.rudder) {
            (ThrusterKind::Azimuth, _) => Some(s.angle),
            (ThrusterKind::ShaftLine, Some(rudder)) => Some(rudder.setting(s.fx, s.fy).0),
            _ => None,
        }
    }

    /// Moves the electric drives' speed references toward the thrust control's at their ramp
    /// rate over dt (s), less the azimuth interlock (`Plant::interlock`), which the DC drives'
    /// loops apply themselves, inside the plant.
    fn ramp_electric_drives(&mut self, dt: f64) {
        for (k, t) in self.plant.thrusters.iter().enumerate() {
            let Drive::Electric(drive) = &t.drive else {
                continue;
            };
            self.inputs.drive[k] = if self.inputs.tripped[k] {
                0.0
            } else {
                let s = self.plant.interlock(k, &self.state, &self.inputs);
                drive.ramp(self.inputs.drive[k], self.speed_reference[k] * s, dt)
            };
        }
    }

    /// Errors against the setpoint (station keeping) or the start (other modes); false on failure.
    fn check(&mut self) -> bool {
        let pose = self.state.pose();
        let target = self.setpoint(self.time);
        let position = (pose[0] - target[0]).hypot(pose[1] - target[1]);
        let signed_heading = wrap_pi(pose[2] - target[2]).to_degrees();
        let heading = signed_heading.abs();
        self.max_position_error = self.max_position_error.max(position);
        self.max_heading_error = self.max_heading_error.max(heading);
        self.position_deviation.push(position);
        self.heading_deviation.push(signed_heading);
        let ok = self.criteria.as_ref().is_none_or(|c| {
            position <= c.max_position_error_loa * self.plant.loa
                && heading <= c.max_heading_error_deg
        });
        if let Some(f) = self.failure.as_mut().filter(|f| f.happened) {
            f.max_position_error = f.max_position_error.max(position);
            f.max_heading_error = f.max_heading_error.max(heading);
            if !ok {
                f.last_outside = Some(self.time);
            }
        }
        let Some(c) = &self.criteria else { return true };
        if !ok && self.failure_time.is_none() {
            self.failure_time = Some(self.time);
        }
        ok || !c.stop_on_failure
    }

    /// Loses the failure's redundancy group once its time has come: its drives trip, the power
    /// pools are those of the switchboards left, and the allocator re-plans over the survivors.
    fn apply_failure(&mut self) -> Result<(), SimulationError> {
        let Some(f) = self.failure.as_mut() else {
            return Ok(());
        };
        if f.happened || self.time < f.at_s {
            return Ok(());
        }
        f.happened = true;
        self.plant.power_pools = f.pools_after.clone();
        self.allocated = (0..f.lost.len()).filter(|&k| !f.lost[k]).collect();
        for (k, &lost) in f.lost.iter().enumerate() {
            if lost {
                self.inputs.tripped[k] = true;
                self.thrust_demand[k] = 0.0;
                self.speed_reference[k] = 0.0;
            }
        }
        let paper = matches!(self.allocator, ThrustAllocator::Paper(_));
        let condition = f.condition.clone();
        self.allocator = match paper {
            true => {
                let survivors: Vec<_> = self
                    .allocated
                    .iter()
                    .map(|&k| self.actuators[k].clone())
                    .collect();
                ThrustAllocator::Paper(Box::new(Allocator::from_actuators(&survivors)?))
            }
            false => ThrustAllocator::Level1(Box::new(level1_allocator(
                self.vessel,
                &mut self.plant,
                self.scenario,
                &condition,
            )?)),
        };
        Ok(())
    }

    fn record(&mut self) {
        let env = self.environment(self.time);
        let (delivered, outputs) = self.plant.thruster_forces(&self.state, &env);
        let utilisation = outputs
            .iter()
            .zip(&self.plant.thrusters)
            .map(|(o, t)| o.thrust.abs() / t.max_thrust)
            .fold(0.0, f64::max);
        self.utilisation_sum += utilisation;
        self.utilisation_max = self.utilisation_max.max(utilisation);
        let pose = self.state.pose();
        let target = self.setpoint(self.time);
        let sample = Sample {
            time: self.time,
            state: &self.state,
            inputs: &self.inputs,
            requested: self.tau_requested,
            delivered,
            thrust_demand: &self.thrust_demand,
            thrust: outputs.iter().map(|o| o.thrust).collect(),
            drive_command: (0..outputs.len())
                .map(|k| self.plant.drive_command(k, &self.state, &self.inputs))
                .collect(),
            env,
            position_error: (pose[0] - target[0]).hypot(pose[1] - target[1]),
            heading_error: wrap_pi(target[2] - pose[2]).to_degrees(),
        };
        self.recorder.push(&sample);
    }

    fn run(&mut self) -> Result<(), SimulationError> {
        let dt = self.scenario.dt_s;
        let rate = self
            .scenario
            .controller
            .as_ref()
            .map_or(10.0, |g| g.rate_hz);
        let control_every = ((1.0 / (rate * dt)).round() as usize).max(1);
        let record_every = ((1.0 / (self.scenario.record_hz * dt)).round() as usize).max(1);
        let steps = (self.scenario.duration_s / dt).round() as usize;
        let mut failed = false;
        for step in 0..steps {
            self.time = step as f64 * dt;
            self.apply_failure()?;
            if step % control_every == 0 {
                self.control(control_every as f64 * dt)?;
            }
            self.ramp_electric_drives(dt);
            if step % record_every == 0 {
                self.record();
            }
            if !self.check() {
                failed = true;
                break;
            }
            let t = self.time;
            let (next, directions) = {
                let env = |time: f64| self.environment(time);
                let from = (&self.state, self.directions.as_ref());
                self.integrator
                    .step_from(&self.plant, from, &self.inputs, env, t)
            };
            self.state = next;
            self.directions = Some(directions);
        }
        if !failed {
            self.time = steps as f64 * dt;
            self.check();
        }
        self.record();
        Ok(())
    }

    fn finish(self) -> Run {
        let samples = self.recorder.series.len().max(1) as f64;
        Run {
            summary: Summary {
                passed: self.failure_time.is_none(),
                failure_time_s: self.failure_time,
                max_position_error_m: self.max_position_error,
                max_heading_error_deg: self.max_heading_error,
                mean_thrust_utilisation: self.utilisation_sum / samples,
                max_thrust_utilisation: self.utilisation_max,
                simulated_s: self.time,
                statistics: self.position_deviation.statistics().and_then(|position_m| {
                    Some(DeviationStatistics {
                        position_m,
                        heading_deg: self.heading_deviation.statistics()?,
                    })
                }),
                failure: self.failure.as_ref().map(|f| FailureOutcome {
                    group: f.group.clone(),
                    at_s: f.at_s,
                    thrusters_lost: self
                        .plant
                        .thrusters
                        .iter()
                        .zip(&f.lost)
                        .filter(|(_, lost)| **lost)
                        .map(|(t, _)| t.name.clone())
                        .collect(),
                    max_position_error_m: f.max_position_error,
                    max_heading_error_deg: f.max_heading_error,
                    // outside at the last check (the run's end): not recovered
                    recovery_time_s: match f.last_outside {
                        _ if self.criteria.is_none() => None,
                        Some(t) if t == self.time => None,
                        last => Some(last.map_or(0.0, |t| t - f.at_s)),
                    },
                }),
            },
            series: self.recorder.series,
        }
    }
}
