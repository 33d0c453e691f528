//! The plant: the vessel's complete dynamic model, its state vector and the derivative function
//! of (state, actuator inputs, environment).
//!
//! State: earth-frame pose (x, y, psi), body velocities (u, v, r), and per thruster the drive's
//! state (the motor current i of a DC motor, A; the motor torque of an electric drive, N m), the
//! motor speed n_e (rad/s), the azimuth angle delta and a DC speed loop's integral z (rad,
//! `speed_loop`). The azimuth angle is part
//! of the state but its motion is the exact rate-limited slew (`azimuth::slew`), applied by the
//! integrator, so its derivative here is zero.
//!
//! About 650 lines, kept whole: the state vector's layout, the thrusters' models and the
//! derivative that reads both are one piece; each physical sub-model is in its own file beside it.

use std::f64::consts::{FRAC_PI_2, PI};

use crate::environment::EnvironmentAt;
use crate::environment::conditions::EarthDirections;
use crate::environment::current::{CurrentModel, current_load};
use crate::environment::level1_loads::WaveDriftSea;
use crate::environment::waves::{WaveModel, wave_drift_load};
use crate::environment::wind::{WindModel, relative_wind_toward, wind_load};
use crate::estimates::DriveSpec;
use crate::plant::azimuth;
use crate::plant::bow_thruster;
use crate::plant::dc_motor::DcMotor;
use crate::plant::electric_drive::ElectricDrive;
use crate::plant::hull::HullModel;
use crate::plant::rigid_body::{RigidBody, kinematics_toward};
use crate::plant::shaft_line::ShaftLine;
use crate::plant::speed_loop::{SpeedCommand, interlock, voltage_and_integral_rate};
use crate::thrust::propeller::{Characteristic, open_water};
use crate::vessel::{MAX_THRUSTERS, ThrusterKind, TunnelLoss, Vessel};

/// Length of the flat state vector: pose 3, velocity 3, then per thruster its current, speed,
/// azimuth and speed loop integral.
pub const STATE_LEN: usize = 6 + 4 * MAX_THRUSTERS;

/// Plant state as a flat vector (see the accessors for the layout).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantState(pub [f64; STATE_LEN]);

impl Default for PlantState {
    fn default() -> Self {
        PlantState([0.0; STATE_LEN])
    }
}

/// Each thruster's four components follow the pose and velocity side by side, so a vessel's
/// state is the vector's first `state_len` entries (the integrator's loops run over those).
const PER_THRUSTER: usize = 4;
const CURRENT: usize = 0;
const SPEED: usize = 1;
const AZIMUTH: usize = 2;
const INTEGRAL: usize = 3;

/// Index of component `field` of thruster k.
const fn at(k: usize, field: usize) -> usize {
    6 + PER_THRUSTER * k + field
}

/// The length of the state of a vessel with `thrusters` thrusters.
pub const fn state_len(thrusters: usize) -> usize {
    6 + PER_THRUSTER * thrusters
}

impl PlantState {
    /// (x, y, psi): m, m, rad, earth frame
    pub fn pose(&self) -> [f64; 3] {
        [self.0[0], self.0[1], self.0[2]]
    }
    /// (u, v, r): m/s, m/s, rad/s, body frame
    pub fn velocity(&self) -> [f64; 3] {
        [self.0[3], self.0[4], self.0[5]]
    }
    pub fn set_pose(&mut self, pose: [f64; 3]) {
        self.0[..3].copy_from_slice(&pose);
    }
    pub fn set_velocity(&mut self, nu: [f64; 3]) {
        self.0[3..6].copy_from_slice(&nu);
    }
    /// Drive state of thruster k: motor current (A, DC motor) or motor torque (N m, electric).
    pub fn current(&self, k: usize) -> f64 {
        self.0[at(k, CURRENT)]
    }
    /// Motor speed of thruster k, rad/s.
    pub fn motor_speed(&self, k: usize) -> f64 {
        self.0[at(k, SPEED)]
    }
    /// Azimuth angle of thruster k, rad.
    pub fn azimuth(&self, k: usize) -> f64 {
        self.0[at(k, AZIMUTH)]
    }
    pub fn set_motor(&mut self, k: usize, current: f64, speed: f64) {
        self.0[at(k, CURRENT)] = current;
        self.0[at(k, SPEED)] = speed;
    }
    pub fn set_azimuth(&mut self, k: usize, angle: f64) {
        self.0[at(k, AZIMUTH)] = angle;
    }
    /// The integral of thruster k's DC speed loop, rad (`speed_loop`).
    pub fn speed_integral(&self, k: usize) -> f64 {
        self.0[at(k, INTEGRAL)]
    }
    pub fn set_speed_integral(&mut self, k: usize, integral: f64) {
        self.0[at(k, INTEGRAL)] = integral;
    }
    /// Index of thruster k's motor current in the flat vector.
    pub fn current_index(k: usize) -> usize {
        at(k, CURRENT)
    }
    /// Index of thruster k's motor speed in the flat vector.
    pub fn speed_index(k: usize) -> usize {
        at(k, SPEED)
    }
    pub fn azimuth_index(k: usize) -> usize {
        at(k, AZIMUTH)
    }
}

/// Per thruster, the azimuth angle of a state (rad) and (sin, cos) of the angle its thrust
/// points at there (`Plant::direction`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Directions {
    angles: [f64; MAX_THRUSTERS],
    sin_cos: [(f64, f64); MAX_THRUSTERS],
}

/// What the drives and the azimuth servos are told per thruster: the drive command (armature
/// voltage of a DC motor, V; speed reference of an electric drive, rad/s), a DC motor's speed
/// loop command in place of its voltage, the azimuth command (rad), and whether the drive is
/// tripped (its power lost: it delivers no torque).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorInputs {
    pub drive: [f64; MAX_THRUSTERS],
    /// A DC motor's shaft-speed loop, closed inside the plant (`speed_loop`); `None` (the
    /// default) applies `drive` as its voltage.
    pub speed_command: [Option<SpeedCommand>; MAX_THRUSTERS],
    pub azimuth_command: [f64; MAX_THRUSTERS],
    pub tripped: [bool; MAX_THRUSTERS],
}

impl Default for ActuatorInputs {
    fn default() -> Self {
        ActuatorInputs {
            drive: [0.0; MAX_THRUSTERS],
            speed_command: [None; MAX_THRUSTERS],
            azimuth_command: [0.0; MAX_THRUSTERS],
            tripped: [false; MAX_THRUSTERS],
        }
    }
}

/// A thruster's drive.
#[derive(Debug, Clone, Copy)]
pub enum Drive {
    Dc(DcMotor),
    Electric(ElectricDrive),
}

impl Drive {
    pub fn new(spec: &DriveSpec) -> Drive {
        match spec {
            DriveSpec::Dc(m) => Drive::Dc(DcMotor::new(m)),
            DriveSpec::Electric(d) => Drive::Electric(ElectricDrive::new(d)),
        }
    }

    /// The DC motor, if this is one.
    pub fn dc(&self) -> Option<&DcMotor> {
        match self {
            Drive::Dc(m) => Some(m),
            Drive::Electric(_) => None,
        }
    }

    /// The linear decay rate of the drive state that the integrator takes exactly, 1/s.
    pub fn decay_rate(&self) -> f64 {
        match self {
            Drive::Dc(m) => m.decay_rate(),
            Drive::Electric(d) => d.decay_rate(),
        }
    }

    /// Motor torque (N m) at drive state x (current or torque).
    pub fn torque(&self, x: f64) -> f64 {
        match self {
            Drive::Dc(m) => m.torque(x),
            Drive::Electric(_) => x,
        }
    }
}

/// One thruster's model.
#[derive(Debug, Clone)]
pub struct ThrusterModel {
    pub name: String,
    pub kind: ThrusterKind,
    pub x: f64,
    pub y: f64,
    pub diameter: f64,
    pub wake_fraction: f64,
    pub characteristic: Characteristic,
    pub drive: Drive,
    pub shaft: ShaftLine,
    /// rad/s (0 for tunnels)
    pub slew_rate: f64,
    pub max_thrust: f64,
    pub tunnel_loss: Option<TunnelLoss>,
    /// A shaft line's rudder (DNV-ST-0111 [3.1.10], Tables 3-5 and 3-6): its angle is the
    /// thruster's azimuth state, slewed at `slew_rate`.
    pub rudder: Option<RudderModel>,
    /// The share of its thrust that reaches the vessel in each direction: DNV-ST-0111 Level 1's
    /// skeg and dead-thruster flushing factors (by thrust angle) times the ventilation factor of
    /// the run's sea, [6.1.10.3]'s thruster-hull, thruster-thruster and ventilation losses.
    /// `None`: no loss (the paper's thrust model, or before a run sets it).
    pub loss: Option<ThrustLoss>,
}

/// A rudder behind a propeller: F = T (1 - Cx a^2, Cy a) ahead (a in deg), none astern.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RudderModel {
    /// per deg^2
    pub cx: f64,
    /// per deg
    pub cy: f64,
    /// rad
    pub max_angle: f64,
}

impl RudderModel {
    pub fn new(spec: &crate::vessel::RudderSpec, diameter: f64) -> RudderModel {
        let (cx, cy) = crate::thrust::rudder::rudder_coefficients(spec, diameter);
        RudderModel {
            cx,
            cy,
            max_angle: crate::thrust::rudder::max_rudder_angle_deg(spec).to_radians(),
        }
    }

    /// The rudder angle (rad) and propeller thrust (N) that give force (fx, fy) ahead: with
    /// q = fy / fx, Cx q a^2 + Cy a - q = 0; astern (fx < 0) the rudder stays amidships.
    pub fn setting(&self, fx: f64, fy: f64) -> (f64, f64) {
        if fx <= 0.0 || fy == 0.0 || self.cy <= 0.0 {
            return (0.0, fx);
        }
        let q = fy / fx;
        let a = if self.cx > 0.0 {
            (-self.cy + (self.cy * self.cy + 4.0 * self.cx * q * q).sqrt()) / (2.0 * self.cx * q)
        } else {
            q / self.cy
        };
        let a = a.clamp(-self.max_angle.to_degrees(), self.max_angle.to_degrees());
        (a.to_radians(), fy / (self.cy * a))
    }
}

/// One thruster's interaction and ventilation losses.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrustLoss {
    pub profile: crate::thrust::thruster_sets::Profile,
    /// beta_vent, constant over a run
    pub ventilation: f64,
}

impl ThrustLoss {
    /// The factor on the thrust pointing at body angle theta (rad).
    pub fn factor(&self, theta: f64) -> f64 {
        self.ventilation * self.profile.loss_factor(theta)
    }
}

/// Thrust, torque and body-frame force of one thruster at one state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ThrusterOutput {
    /// N (signed for tunnels)
    pub thrust: f64,
    /// open-water propeller torque, N m
    pub torque: f64,
    /// (X, Y, N) on the vessel
    pub force: [f64; 3],
}

/// The vessel's model, precomputed from its definition once per run.
#[derive(Debug, Clone)]
pub struct Plant {
    pub name: String,
    pub loa: f64,
    pub lpp: f64,
    pub rho_water: f64,
    pub body: RigidBody,
    pub hull: HullModel,
    pub wind: WindModel,
    pub current: CurrentModel,
    pub waves: WaveModel,
    /// The hull's DNV-ST-0111 Level 1 data: when the vessel has it, the mean wave drift is the
    /// standard's formula ([3.1.7.1]); without it, `waves`' reflection estimate.
    pub level1: Option<crate::environment::level1_loads::Level1Hull>,
    pub thrusters: Vec<ThrusterModel>,
    /// The power pools the electric drives draw on (none without a power system).
    pub power_pools: Vec<PowerPool>,
    /// What the run's environment keeps constant, once `hold` has seen it.
    steady: Steady,
}

/// Thrusters drawing on one power pool (live switchboards joined by closed bus-ties) and the
/// power it gives them: DNV-ST-0111 [3.1.12]'s, the electrical generation less its 10 %
/// reserve, as Level 1 takes it (`power::PowerSystem::pools`).
#[derive(Debug, Clone, PartialEq)]
pub struct PowerPool {
    /// indices of the thrusters it feeds
    pub thrusters: Vec<usize>,
    /// per thruster, the electrical power drawn per W of shaft power: 1 / eta_M (Table 3-4),
    /// the drive's loss, as Level 1's P_B is the power before it
    pub draw_per_shaft_w: Vec<f64>,
    /// W available to their drives
    pub available_w: f64,
}

/// The vessel's power pools with the switchboards `switchboard_alive` (one per switchboard). A
/// thruster fed from several switchboards draws on its first live one's pool (a reading:
/// Level 1's allocator may take its power from any of them).
pub fn power_pools(vessel: &Vessel, switchboard_alive: &[bool]) -> Vec<PowerPool> {
    let Some(power) = &vessel.power else {
        return vec![];
    };
    let feeds = vessel.feeds();
    power
        .pools(switchboard_alive)
        .into_iter()
        .map(|pool| {
            let thrusters: Vec<usize> = feeds
                .iter()
                .enumerate()
                .filter(|(_, fed_by)| {
                    fed_by
                        .iter()
                        .find(|&&s| switchboard_alive.get(s) == Some(&true))
                        .is_some_and(|s| pool.switchboards.contains(s))
                })
                .map(|(k, _)| k)
                .collect();
            let draw_per_shaft_w = thrusters
                .iter()
                .map(|&k| {
                    let t = &vessel.thrusters[k];
                    match (t.power_kw, crate::estimates::thruster::shaft_power(t)) {
                        (Some(p), Some(shaft)) if shaft > 0.0 => p * 1e3 / shaft,
                        _ => 1.0,
                    }
                })
                .collect();
            PowerPool {
                thrusters,
                draw_per_shaft_w,
                available_w: pool.available_kw * 1e3,
            }
        })
        .filter(|p| !p.thrusters.is_empty())
        .collect()
}

/// Why a vessel has no time-domain model.
#[derive(Debug, thiserror::Error)]
pub enum PlantError {
    #[error("the vessel's mass matrix is singular")]
    SingularMass,
    #[error(
        "vessel '{name}' cannot be simulated: it lacks time-domain data ({}); its DNV-ST-0111 Level 1 needs none of it",
        missing_summary(missing)
    )]
    NotSimulatable {
        name: String,
        missing: crate::base::validation::ValidationErrors,
    },
}

/// The missing fields grouped by their parent, parents with the same fields merged:
/// `hull: mass, izz; thrusters[0], thrusters[1]: propeller, motor`.
fn missing_summary(missing: &crate::base::validation::ValidationErrors) -> String {
    let mut groups: Vec<(Vec<String>, Vec<String>)> = vec![];
    let mut current: Option<(String, Vec<String>)> = None;
    let flush =
        |parent: String, fields: Vec<String>, groups: &mut Vec<(Vec<String>, Vec<String>)>| {
            match groups.iter_mut().find(|(_, f)| *f == fields) {
                Some((parents, _)) => parents.push(parent),
                None => groups.push((vec![parent], fields)),
            }
        };
    for e in &missing.0 {
        let (parent, field) = e.field.rsplit_once('.').unwrap_or(("", &e.field));
        match &mut current {
            Some((p, fields)) if p == parent => fields.push(field.to_string()),
            _ => {
                if let Some((p, f)) = current.take() {
                    flush(p, f, &mut groups);
                }
                current = Some((parent.to_string(), vec![field.to_string()]));
            }
        }
    }
    if let Some((p, f)) = current {
        flush(p, f, &mut groups);
    }
    groups
        .iter()
        .map(|(parents, fields)| format!("{}: {}", parents.join(", "), fields.join(", ")))
        .collect::<Vec<_>>()
        .join("; ")
}

impl Plant {
    pub fn new(vessel: &Vessel) -> Result<Plant, PlantError> {
        let dynamics = vessel
            .time_domain()
            .map_err(|missing| PlantError::NotSimulatable {
                name: vessel.name.clone(),
                missing,
            })?;
        let hull = &vessel.hull;
        let rho = vessel.densities.water;
        let thrusters = vessel
            .thrusters
            .iter()
            .zip(&dynamics.thrusters)
            .map(|(t, d)| ThrusterModel {
                name: t.name.clone(),
                kind: t.kind,
                x: t.x,
                y: t.y,
                diameter: t.diameter,
                wake_fraction: d.wake_fraction,
                characteristic: Characteristic::new(&d.propeller),
                drive: Drive::new(&d.drive),
                shaft: ShaftLine::new(d),
                slew_rate: d.slew_rate_deg_s.to_radians(),
                max_thrust: d.max_thrust,
                tunnel_loss: t.tunnel_loss.clone(),
                rudder: match (t.kind, &t.rudder) {
                    (ThrusterKind::ShaftLine, Some(r)) => Some(RudderModel::new(r, t.diameter)),
                    _ => None,
                },
                loss: None,
            })
            .collect();
        Ok(Plant {
            name: vessel.name.clone(),
            loa: hull.loa,
            lpp: hull.lpp,
            rho_water: rho,
            body: RigidBody::new(&dynamics.hull).ok_or(PlantError::SingularMass)?,
            hull: HullModel::new(hull, &dynamics.hull, rho),
            wind: WindModel {
                rho_air: vessel.densities.air,
                frontal_area: vessel.wind.frontal_area,
                lateral_area: vessel.wind.lateral_area,
                x_lateral: vessel.wind.x_lateral,
                lpp: hull.lpp,
            },
            current: CurrentModel {
                rho_water: rho,
                frontal_area: vessel
                    .current
                    .frontal_area
                    .unwrap_or(hull.beam * hull.draft),
                lateral_area: vessel.current.lateral_area.unwrap_or(hull.lpp * hull.draft),
                x_lateral: vessel.current.x_lateral.unwrap_or(0.0),
                lpp: hull.lpp,
            },
            waves: WaveModel {
                rho_water: rho,
                lpp: hull.lpp,
                beam: hull.beam,
                draft: hull.draft,
            },
            level1: crate::environment::level1_loads::level1_hull(vessel).ok(),
            thrusters,
            power_pools: power_pools(
                vessel,
                &vec![true; vessel.power.as_ref().map_or(0, |p| p.switchboards.len())],
            ),
            steady: Steady::default(),
        })
    }

    /// Thrust and force of thruster k at body velocity nu, motor speed omega (rad/s) and azimuth
    /// delta (rad): eq. (7)-(10) for azimuths, (11)-(13) for tunnels.
    pub fn thruster_output(
        &self,
        k: usize,
        nu: [f64; 3],
        omega: f64,
        delta: f64,
    ) -> ThrusterOutput {
        self.thruster_output_toward(k, nu, omega, delta, self.direction(k, delta))
    }

    /// `thruster_output` with `direction` = `self.direction(k, delta)` known.
    fn thruster_output_toward(
        &self,
        k: usize,
        nu: [f64; 3],
        omega: f64,
        delta: f64,
        direction: (f64, f64),
    ) -> ThrusterOutput {
        let t = &self.thrusters[k];
        let va = self.advance_speed(k, nu, direction);
        let (thrust, torque) = self.open_water_thrust(k, omega, va, nu[0]);
        let (mut force, theta) = match t.kind {
            ThrusterKind::Azimuth => (azimuth::forces(thrust, direction, t.x, t.y), delta),
            ThrusterKind::Tunnel => (bow_thruster::forces(thrust, t.x), FRAC_PI_2),
            ThrusterKind::ShaftLine => {
                let (fx, fy) = match &t.rudder {
                    Some(r) => {
                        crate::thrust::rudder::rudder_forces(thrust, delta.to_degrees(), r.cx, r.cy)
                    }
                    None => (thrust, 0.0),
                };
                ([fx, fy, t.x * fy - t.y * fx], 0.0)
            }
        };
        if let Some(loss) = &t.loss {
            let pointing = if thrust < 0.0 { theta + PI } else { theta };
            let factor = loss.factor(pointing);
            force.iter_mut().for_each(|f| *f *= factor);
        }
        ThrusterOutput {
            thrust,
            torque,
            force,
        }
    }

    /// (sin delta, cos delta) of an azimuth at angle delta (rad), the only kind whose thrust turns
    /// with it; (0, 1) for the others (whose models do not read it).
    pub fn direction(&self, k: usize, delta: f64) -> (f64, f64) {
        match self.thrusters[k].kind {
            ThrusterKind::Azimuth => delta.sin_cos(),
            ThrusterKind::Tunnel | ThrusterKind::ShaftLine => (0.0, 1.0),
        }
    }

    /// Every thruster's `direction` in a state, computed afresh except where `known` (another
    /// state's) has the same angle: the stages of a step in which an azimuth does not slew.
    pub fn directions(&self, state: &PlantState, known: Option<&Directions>) -> Directions {
        let mut d = known.copied().unwrap_or(Directions {
            angles: [f64::NAN; MAX_THRUSTERS],
            sin_cos: [(0.0, 1.0); MAX_THRUSTERS],
        });
        for k in 0..self.thrusters.len() {
            let angle = state.azimuth(k);
            if angle != d.angles[k] {
                d.angles[k] = angle;
                d.sin_cos[k] = self.direction(k, angle);
            }
        }
        d
    }

    /// Advance speed V_A (m/s) of thruster k: eq. (7) along an azimuth's axis given as
    /// (sin delta, cos delta), eq. (12) through a tunnel; both with the wake fraction.
    pub fn advance_speed(&self, k: usize, nu: [f64; 3], direction: (f64, f64)) -> f64 {
        let t = &self.thrusters[k];
        let inflow = match t.kind {
            ThrusterKind::Azimuth => azimuth::axial_inflow(nu, direction, t.x, t.y),
            ThrusterKind::Tunnel => bow_thruster::advance_speed(nu[1], nu[2], t.x),
            ThrusterKind::ShaftLine => azimuth::axial_inflow(nu, (0.0, 1.0), t.x, t.y),
        };
        (1.0 - t.wake_fraction) * inflow
    }

    /// Thrust (N) and open-water torque (N m) of thruster k at motor speed omega and advance
    /// speed va, with a tunnel's loss at surge speed u.
    pub fn open_water_thrust(&self, k: usize, omega: f64, va: f64, u: f64) -> (f64, f64) {
        let t = &self.thrusters[k];
        let n = t.shaft.propeller_speed(omega);
        let (mut thrust, torque) = open_water(&t.characteristic, self.rho_water, t.diameter, n, va);
        if let Some(loss) = &t.tunnel_loss {
            let jet = bow_thruster::jet_speed(thrust, self.rho_water, t.diameter);
            thrust *= bow_thruster::speed_loss(loss, u, jet);
        }
        (thrust, torque)
    }

    /// Environmental load (X, Y, N) of eq. (15) on the vessel at heading psi moving with nu, the
    /// current as DNV-ST-0111's current load: the static balance (capability polars).
    pub fn environment_load(&self, env: &EnvironmentAt, psi: f64, nu: [f64; 3]) -> [f64; 3] {
        let mut total = self.wind_and_wave_load(env, psi, nu);
        if env.current_speed > 0.0 {
            let direction = (env.current_from - psi).sin_cos();
            add(
                &mut total,
                current_load(&self.current, env.current_speed, direction),
            );
        }
        total
    }

    /// Body-frame velocity relative to the water, (u - u_c, v - v_c, r): the current's water
    /// velocity (m/s) rotated into the body frame at heading psi (it comes from `current_from`).
    pub fn relative_velocity(&self, env: &EnvironmentAt, psi: f64, nu: [f64; 3]) -> [f64; 3] {
        if env.current_speed <= 0.0 {
            return nu;
        }
        relative_velocity_toward(env, (env.current_from - psi).sin_cos(), nu)
    }

    /// The weather's directions relative to the bow at heading psi, by rotation of the run's
    /// earth directions (`steady`, where they are env's) through (sin psi, cos psi).
    fn bearings(&self, env: &EnvironmentAt, psi: f64, heading: (f64, f64)) -> Bearings {
        let from = EarthDirections::for_env(self.steady.from.as_ref(), env);
        let [wind, current, waves] = from.relative(heading);
        Bearings {
            wind,
            current,
            waves,
            waves_angle: env.waves_from - psi,
        }
    }

    /// Keeps what `env` holds constant over a run (its directions' sines and cosines, its
    /// sea's wave drift coefficients) for the derivatives that follow: any environment still
    /// gets its own load, this one sooner.
    pub fn hold(&mut self, env: &EnvironmentAt) {
        self.steady = Steady {
            from: Some(EarthDirections::of(env)),
            sea: self
                .level1
                .as_ref()
                .and_then(|hull| WaveDriftSea::new(hull, env.hs, env.tp)),
        };
    }

    /// Wind and wave drift loads (X, Y, N) at the bearings of one heading.
    fn wind_and_wave_toward(
        &self,
        env: &EnvironmentAt,
        bearings: &Bearings,
        nu: [f64; 3],
    ) -> [f64; 3] {
        let mut total = [0.0; 3];
        if env.wind_speed > 0.0 {
            let (speed, direction) =
                relative_wind_toward(env.wind_speed, bearings.wind, nu[0], nu[1]);
            add(&mut total, wind_load(&self.wind, speed, direction));
        }
        if env.hs > 0.0 {
            let mean = match &self.level1 {
                Some(hull) => {
                    let sea = match self.steady.sea {
                        Some(sea) if (sea.hs, sea.tp) == (env.hs, env.tp) => Some(sea),
                        _ => WaveDriftSea::new(hull, env.hs, env.tp),
                    };
                    sea.map_or([0.0; 3], |sea| {
                        sea.load(hull, bearings.waves_angle, bearings.waves.0)
                    })
                }
                None => wave_drift_load(&self.waves, env.hs, env.tp, bearings.waves),
            };
            // Newman's slowly varying drift: the mean drift times the envelope factor
            add(&mut total, mean.map(|f| f * (1.0 + env.slow_drift)));
        }
        total
    }

    /// The time domain's load on a vessel at rest at heading psi: wind and waves, and the current
    /// through the hull's forces at the relative velocity (what `derivative` applies).
    pub fn load_at_rest(&self, env: &EnvironmentAt, psi: f64) -> [f64; 3] {
        let mut total = self.wind_and_wave_load(env, psi, [0.0; 3]);
        add(
            &mut total,
            self.hull.forces(self.relative_velocity(env, psi, [0.0; 3])),
        );
        total
    }

    /// Wind (on the velocity through the air) and wave drift loads, (X, Y, N).
    pub fn wind_and_wave_load(&self, env: &EnvironmentAt, psi: f64, nu: [f64; 3]) -> [f64; 3] {
        let direct = |on: bool, from: f64| {
            if on {
                (from - psi).sin_cos()
            } else {
                (0.0, 1.0)
            }
        };
        let bearings = Bearings {
            wind: direct(env.wind_speed > 0.0, env.wind_from),
            current: (0.0, 1.0),
            waves: direct(env.hs > 0.0, env.waves_from),
            waves_angle: env.waves_from - psi,
        };
        self.wind_and_wave_toward(env, &bearings, nu)
    }

    /// The derivative of the state (eq. 1-14 with the loads of eq. 15-17). The hull's forces and
    /// the thrusters' inflow act on the velocity relative to the water: a uniform current acts
    /// through them (the hull drifts with it when free), not as a separate load; the rigid
    /// body's Coriolis terms act on the velocity over ground.
    pub fn derivative(
        &self,
        state: &PlantState,
        inputs: &ActuatorInputs,
        env: &EnvironmentAt,
    ) -> PlantState {
        self.derivative_with(state, &self.directions(state, None), inputs, env)
    }

    /// `derivative` with the state's `directions` known.
    pub fn derivative_with(
        &self,
        state: &PlantState,
        directions: &Directions,
        inputs: &ActuatorInputs,
        env: &EnvironmentAt,
    ) -> PlantState {
        let mut d = PlantState::default();
        self.derivative_into(state, directions, inputs, env, &mut d);
        d
    }

    /// `derivative_with` written into `d`, whose every component it sets: the integrator's
    /// stages keep their buffers instead of copying a state out of each call.
    pub fn derivative_into(
        &self,
        state: &PlantState,
        directions: &Directions,
        inputs: &ActuatorInputs,
        env: &EnvironmentAt,
        d: &mut PlantState,
    ) {
        d.0[..state_len(self.thrusters.len())].fill(0.0);
        let [_, _, psi] = state.pose();
        let nu = state.velocity();
        // one sine and cosine of the heading turns every direction into the body frame
        let heading = psi.sin_cos();
        let bearings = self.bearings(env, psi, heading);
        let nu_r = if env.current_speed > 0.0 {
            relative_velocity_toward(env, bearings.current, nu)
        } else {
            nu
        };
        let mut force = self.hull.forces(nu_r);
        add(&mut force, self.body.coriolis(nu));
        add(&mut force, self.wind_and_wave_toward(env, &bearings, nu));
        // electric drives' torque commands, cut where a power pool cannot give them all
        let mut commands = [0.0; MAX_THRUSTERS];
        for (k, t) in self.thrusters.iter().enumerate() {
            let (x, omega) = (state.current(k), state.motor_speed(k));
            let out = self.thruster_output_toward(
                k,
                nu_r,
                omega,
                state.azimuth(k),
                directions.sin_cos[k],
            );
            add(&mut force, out.force);
            d.0[at(k, SPEED)] = t.shaft.acceleration(t.drive.torque(x), omega, out.torque);
            match &t.drive {
                Drive::Electric(e) => {
                    let load = t.shaft.load_torque(omega, out.torque);
                    commands[k] = e.command(omega, inputs.drive[k], load, inputs.tripped[k]);
                }
                Drive::Dc(m) => {
                    let (volts, integral_rate) = self.dc_voltage(m, k, state, inputs);
                    d.0[at(k, CURRENT)] = m.current_rate(x, omega, volts);
                    d.0[at(k, INTEGRAL)] = integral_rate;
                }
            }
        }
        self.share_power(state, &mut commands);
        for (k, t) in self.thrusters.iter().enumerate() {
            if let Drive::Electric(e) = &t.drive {
                d.0[at(k, CURRENT)] = e.lag_rate(state.current(k), commands[k]);
            }
        }
        d.set_pose(kinematics_toward(heading, nu));
        d.set_velocity(self.body.acceleration(force));
    }

    /// The azimuth interlock's factor on thruster k's speed reference at a state
    /// (`speed_loop::interlock` of its command and angle); 1 for a thruster that does not turn.
    pub fn interlock(&self, k: usize, state: &PlantState, inputs: &ActuatorInputs) -> f64 {
        match self.thrusters[k].kind {
            ThrusterKind::Azimuth => interlock(inputs.azimuth_command[k], state.azimuth(k)),
            ThrusterKind::Tunnel | ThrusterKind::ShaftLine => 1.0,
        }
    }

    /// What thruster k's drive applies at a state: a DC motor's armature voltage (V, within its
    /// limit), an electric drive's speed reference (rad/s).
    pub fn drive_command(&self, k: usize, state: &PlantState, inputs: &ActuatorInputs) -> f64 {
        match &self.thrusters[k].drive {
            Drive::Dc(m) => self.dc_voltage(m, k, state, inputs).0,
            Drive::Electric(_) => inputs.drive[k],
        }
    }

    /// A DC motor's armature voltage (V, within its limit) and its speed loop's integral rate
    /// (rad/s): the loop's where it has a command, `drive` otherwise, none when tripped.
    fn dc_voltage(
        &self,
        motor: &DcMotor,
        k: usize,
        state: &PlantState,
        inputs: &ActuatorInputs,
    ) -> (f64, f64) {
        if inputs.tripped[k] {
            return (0.0, 0.0);
        }
        match &inputs.speed_command[k] {
            Some(command) => voltage_and_integral_rate(
                motor,
                command,
                state.motor_speed(k),
                state.speed_integral(k),
                self.interlock(k, state, inputs),
            ),
            None => (motor.clamp_voltage(inputs.drive[k]), 0.0),
        }
    }

    /// Cuts the electric drives' torque commands (N m) on each power pool by one factor where
    /// their shaft power Q_cmd omega together exceeds what the pool gives. Commands that brake
    /// (negative power) are left: they draw nothing.
    fn share_power(&self, state: &PlantState, commands: &mut [f64; MAX_THRUSTERS]) {
        for pool in &self.power_pools {
            let drawn: f64 = pool
                .thrusters
                .iter()
                .zip(&pool.draw_per_shaft_w)
                .map(|(&k, per)| (commands[k] * state.motor_speed(k)).max(0.0) * per)
                .sum();
            if drawn > pool.available_w {
                let cut = pool.available_w / drawn;
                for &k in &pool.thrusters {
                    if commands[k] * state.motor_speed(k) > 0.0 {
                        commands[k] *= cut;
                    }
                }
            }
        }
    }

    /// Total thruster force and each thruster's output at a state in an environment (its
    /// current sets the inflow).
    pub fn thruster_forces(
        &self,
        state: &PlantState,
        env: &EnvironmentAt,
    ) -> ([f64; 3], Vec<ThrusterOutput>) {
        let nu = self.relative_velocity(env, state.pose()[2], state.velocity());
        let outputs: Vec<ThrusterOutput> = (0..self.thrusters.len())
            .map(|k| self.thruster_output(k, nu, state.motor_speed(k), state.azimuth(k)))
            .collect();
        let mut total = [0.0; 3];
        outputs.iter().for_each(|o| add(&mut total, o.force));
        (total, outputs)
    }
}

fn add(total: &mut [f64; 3], f: [f64; 3]) {
    total[0] += f[0];
    total[1] += f[1];
    total[2] += f[2];
}

/// nu less the current's water velocity, the current coming from the body-frame direction whose
/// (sin, cos) is given.
fn relative_velocity_toward(env: &EnvironmentAt, (s, c): (f64, f64), nu: [f64; 3]) -> [f64; 3] {
    [
        nu[0] + env.current_speed * c,
        nu[1] + env.current_speed * s,
        nu[2],
    ]
}

/// Where the wind, the current and the waves come from relative to the bow: (sin, cos) of each
/// earth direction less the heading, and the waves' angle (rad).
struct Bearings {
    wind: (f64, f64),
    current: (f64, f64),
    waves: (f64, f64),
    waves_angle: f64,
}

/// What a run's environment keeps constant (`Plant::hold`).
#[derive(Debug, Clone, Default, PartialEq)]
struct Steady {
    from: Option<EarthDirections>,
    /// the Level 1 wave drift of the run's sea
    sea: Option<WaveDriftSea>,
}
