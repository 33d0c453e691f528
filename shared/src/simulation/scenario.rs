//! A scenario: one time-domain run of one vessel (joystick manoeuvre, station keeping, free
//! floating) in a given environment, as a serde document. Units at this edge are the ones named in
//! the field (`_kn`, `_deg`, `_s`, `_m`); the runner converts to SI.

use serde::{Deserialize, Serialize};

use crate::base::validation::{Checker, ValidationErrors};
use crate::control::controller::ControllerGains;
use crate::control::joystick::LeverPoint;
use crate::environment::gust::GustSpec;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// Vessel name (built in, or a stored vessel at the service).
    #[serde(default = "default_vessel")]
    pub vessel: String,
    pub duration_s: f64,
    /// Integration step, s.
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    /// Recorder rate, Hz.
    #[serde(default = "default_record_hz")]
    pub record_hz: f64,
    /// Controller gains and rate; absent = the tug's tuned defaults.
    #[serde(default)]
    pub controller: Option<ControllerGains>,
    pub mode: Mode,
    #[serde(default)]
    pub environment: EnvironmentSpec,
    /// Station-keeping pass/fail criteria (station keeping only).
    #[serde(default)]
    pub criteria: Option<Criteria>,
    /// Seed of the gust generator.
    #[serde(default)]
    pub seed: u64,
    #[serde(default)]
    pub initial: InitialState,
    /// A redundancy group lost during the run: a failure transient.
    #[serde(default)]
    pub failure: Option<FailureSpec>,
    /// Noise and delay of the position and heading the controller sees (seeded by `seed`);
    /// absent: it sees the true pose.
    #[serde(default)]
    pub sensors: Option<crate::control::sensors::SensorSpec>,
}

/// At `at_s` the redundancy group `group` (a name in the vessel's `power.redundancy_groups`)
/// is lost: its thrusters' drives trip and spin down, and the allocator re-plans with the rest.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct FailureSpec {
    pub group: String,
    pub at_s: f64,
}

impl FailureSpec {
    /// A group named, and a time within the run of `duration_s`.
    pub(crate) fn check(&self, c: &mut Checker, duration_s: f64) {
        if self.group.trim().is_empty() {
            c.fail("group", "must name a redundancy group");
        }
        c.within("at_s", self.at_s, 0.0, duration_s);
    }

    /// The group is one of the vessel's redundancy groups (errors name `failure.group`).
    pub fn check_against(&self, vessel: &crate::vessel::Vessel) -> Result<(), ValidationErrors> {
        let known = vessel
            .power
            .iter()
            .any(|p| p.redundancy_groups.iter().any(|g| g.name == self.group));
        if known {
            Ok(())
        } else {
            Err(self.unknown_group(vessel))
        }
    }

    /// The error of a group the vessel does not have, listing the ones it has.
    pub fn unknown_group(&self, vessel: &crate::vessel::Vessel) -> ValidationErrors {
        let known: Vec<&str> = vessel
            .power
            .iter()
            .flat_map(|p| p.redundancy_groups.iter().map(|g| g.name.as_str()))
            .collect();
        ValidationErrors(vec![crate::base::validation::FieldError::new(
            "failure.group",
            format!(
                "vessel '{}' has no redundancy group '{}' (it has: {})",
                vessel.name,
                self.group,
                if known.is_empty() {
                    "none".to_string()
                } else {
                    known.join(", ")
                }
            ),
        )])
    }
}

fn default_vessel() -> String {
    "tug-model".into()
}
/// The tug's step, s (10 Hz, the controller's rate). With the shaft-speed loops closed inside
/// the plant and the motors' electromechanical mode in the integrator's exact part, its adaptive
/// dynamic limits equal those at half the step (`shared/tests/closed_loop.rs`) and its onset
/// transients are within 0.2 % of those at 0.005 s (`shared/examples/step_transients.rs`),
/// see docs/model.md.
pub const DEFAULT_DT_S: f64 = 0.1;

fn default_dt() -> f64 {
    DEFAULT_DT_S
}
fn default_record_hz() -> f64 {
    10.0
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Mode {
    /// Open loop: lever positions through the allocator.
    Joystick { levers: Vec<LeverPoint> },
    /// Closed loop (eq. 18) on a setpoint table; empty = hold the initial pose.
    StationKeeping {
        #[serde(default)]
        setpoints: Vec<Setpoint>,
    },
    /// No thrust at all: the vessel drifts.
    FreeFloating,
}

/// From `t_s` on, hold (x_m, y_m, psi_deg) (earth frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Setpoint {
    pub t_s: f64,
    pub x_m: f64,
    pub y_m: f64,
    pub psi_deg: f64,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct EnvironmentSpec {
    #[serde(default)]
    pub wind: Option<WindSpec>,
    #[serde(default)]
    pub current: Option<CurrentSpec>,
    #[serde(default)]
    pub waves: Option<WaveSpec>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct WindSpec {
    /// Mean wind speed, kn.
    pub speed_kn: f64,
    /// Direction it comes from, deg (earth frame, 0 = from north = from ahead at heading 0).
    pub from_deg: f64,
    #[serde(default)]
    pub gust: Option<GustSpec>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct CurrentSpec {
    pub speed_mps: f64,
    pub from_deg: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct WaveSpec {
    pub hs_m: f64,
    pub tp_s: f64,
    pub from_deg: f64,
    /// The slowly varying drift (Newman's approximation over this spectrum, seeded by the
    /// scenario's seed) on top of the mean drift; absent: the mean drift only.
    #[serde(default)]
    pub slow_drift: Option<crate::environment::slow_drift::SlowDriftSpec>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Criteria {
    /// Largest distance of midship from the setpoint, in Loa (paper: 0.7).
    #[serde(default = "default_position_limit")]
    pub max_position_error_loa: f64,
    /// Largest |heading error|, deg (paper: 15).
    #[serde(default = "default_heading_limit")]
    pub max_heading_error_deg: f64,
    /// Stop the run at the first failure.
    #[serde(default = "yes")]
    pub stop_on_failure: bool,
}

fn default_position_limit() -> f64 {
    0.7
}
fn default_heading_limit() -> f64 {
    15.0
}
fn yes() -> bool {
    true
}

impl Default for Criteria {
    fn default() -> Self {
        Criteria {
            max_position_error_loa: default_position_limit(),
            max_heading_error_deg: default_heading_limit(),
            stop_on_failure: true,
        }
    }
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct InitialState {
    /// x (m), y (m), psi (deg), earth frame.
    #[serde(default)]
    pub pose: [f64; 3],
    /// u (m/s), v (m/s), r (deg/s), body frame.
    #[serde(default)]
    pub velocity: [f64; 3],
    /// How the thrusters start.
    #[serde(default)]
    pub thrusters: ThrusterStart,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum ThrusterStart {
    /// At rest, azimuths at 0 deg: the environment sets in at t = 0 (the paper's runs).
    #[default]
    Idle,
    /// Already balancing the mean environment: azimuths, shaft speeds, currents and the
    /// controller's integral at the static allocation of the mean load (DP in operation).
    Balanced,
}

/// Longest run accepted, s.
pub const MAX_DURATION_S: f64 = 86_400.0;

/// Integration steps accepted, s: below the smallest the runs take too long to be useful. The
/// largest is the full-scale Level 3 step (0.2 s, a 5 Hz DP controller), the coarsest step whose
/// results were checked against half of it (`shared/tests/level3.rs`): the explicit parts of the
/// model (1 s speed loops of full-scale drives) lose accuracy beyond it. Model-scale vessels need
/// Froude-scaled steps far below it (the tug: 0.02 s).
pub const MIN_DT_S: f64 = 1e-4;
pub const MAX_DT_S: f64 = 0.2;

/// Most integration steps of one run: 5 million (a day of the tug at 0.02 s is 4.3 million, 3 h of
/// a full-scale Level 3 case at 0.1 s 0.1 million). It bounds what one case can cost a worker
/// (about 40 s for psv-80).
pub const MAX_STEPS: f64 = 5.0e6;

/// Largest heading-error criterion, deg: beyond it the vessel may point anywhere.
pub const MAX_HEADING_CRITERION_DEG: f64 = 180.0;

/// The limits on a run's length and step, shared by a scenario and the cases of a sweep.
pub(crate) fn check_duration_and_step(c: &mut Checker, duration_s: f64, dt_s: f64) {
    c.positive("duration_s", duration_s);
    if duration_s > MAX_DURATION_S {
        c.fail(
            "duration_s",
            format!("must be at most {MAX_DURATION_S}, got {duration_s}"),
        );
    }
    c.within("dt_s", dt_s, MIN_DT_S, MAX_DT_S);
    let steps = duration_s / dt_s;
    let each_valid = (MIN_DT_S..=MAX_DT_S).contains(&dt_s) && duration_s <= MAX_DURATION_S;
    if each_valid && steps > MAX_STEPS {
        c.fail(
            "dt_s",
            format!(
                "duration_s / dt_s is {steps:.0} integration steps, more than the {MAX_STEPS:.0} one run may take (a coarser step or a shorter run)"
            ),
        );
    }
}

impl Criteria {
    /// The criteria's limits, fields named below the checker's current path.
    pub(crate) fn check(&self, c: &mut Checker) {
        c.positive("max_position_error_loa", self.max_position_error_loa);
        c.positive_at_most(
            "max_heading_error_deg",
            self.max_heading_error_deg,
            MAX_HEADING_CRITERION_DEG,
        );
    }
}

impl Scenario {
    pub fn validate(&self) -> Result<(), ValidationErrors> {
        let mut c = Checker::new();
        if self.name.trim().is_empty() {
            c.fail("name", "must not be empty");
        }
        check_duration_and_step(&mut c, self.duration_s, self.dt_s);
        c.positive("record_hz", self.record_hz);
        if self.dt_s > 0.0 && self.record_hz * self.dt_s > 1.0 {
            c.fail(
                "record_hz",
                format!(
                    "must not exceed the integration rate 1/dt_s = {}",
                    1.0 / self.dt_s
                ),
            );
        }
        if let Some(g) = &self.controller {
            c.at("controller", |c| check_gains(c, g, self.dt_s));
        }
        c.at("mode", |c| self.check_mode(c));
        c.at("environment", |c| self.check_environment(c));
        if let Some(k) = &self.criteria {
            c.at("criteria", |c| k.check(c));
        }
        if let Some(f) = &self.failure {
            c.at("failure", |c| f.check(c, self.duration_s));
        }
        if let Some(s) = &self.sensors {
            c.at("sensors", |c| s.check(c));
        }
        c.at("initial", |c| {
            for (i, v) in self
                .initial
                .pose
                .iter()
                .chain(&self.initial.velocity)
                .enumerate()
            {
                c.finite(if i < 3 { "pose" } else { "velocity" }, *v);
            }
        });
        c.finish()
    }

    fn check_mode(&self, c: &mut Checker) {
        match &self.mode {
            Mode::Joystick { levers } => {
                if levers.is_empty() {
                    c.fail("levers", "must list at least one lever position");
                }
                for (i, p) in levers.iter().enumerate() {
                    c.at(&format!("levers[{i}]"), |c| {
                        c.non_negative("t_s", p.t_s);
                        for (name, v) in [("x", p.x), ("y", p.y), ("n", p.n)] {
                            c.within(name, v, -10.0, 10.0);
                        }
                    });
                    if i > 0 && p.t_s <= levers[i - 1].t_s {
                        c.fail(&format!("levers[{i}].t_s"), "times must increase");
                    }
                }
            }
            Mode::StationKeeping { setpoints } => {
                for (i, s) in setpoints.iter().enumerate() {
                    c.at(&format!("setpoints[{i}]"), |c| {
                        c.non_negative("t_s", s.t_s);
                        c.finite("x_m", s.x_m);
                        c.finite("y_m", s.y_m);
                        c.finite("psi_deg", s.psi_deg);
                    });
                    if i > 0 && s.t_s <= setpoints[i - 1].t_s {
                        c.fail(&format!("setpoints[{i}].t_s"), "times must increase");
                    }
                }
            }
            Mode::FreeFloating => {}
        }
    }

    fn check_environment(&self, c: &mut Checker) {
        let e = &self.environment;
        if let Some(w) = &e.wind {
            c.at("wind", |c| {
                c.within("speed_kn", w.speed_kn, 0.0, 200.0);
                c.finite("from_deg", w.from_deg);
                if let Some(g) = &w.gust {
                    c.at("gust", |c| {
                        if !(1..=10_000).contains(&g.components) {
                            c.fail(
                                "components",
                                format!("must be between 1 and 10000, got {}", g.components),
                            );
                        }
                        c.positive("f_min_hz", g.f_min_hz);
                        c.positive("f_max_hz", g.f_max_hz);
                        if g.f_max_hz <= g.f_min_hz {
                            c.fail("f_max_hz", "must exceed f_min_hz");
                        }
                        if let Some(p) = g.peak_fraction {
                            c.within("peak_fraction", p, 0.0, 1.0);
                        }
                        c.at("spectrum", |c| g.spectrum.check(c));
                    });
                }
            });
        }
        if let Some(cur) = &e.current {
            c.at("current", |c| {
                c.within("speed_mps", cur.speed_mps, 0.0, 20.0);
                c.finite("from_deg", cur.from_deg);
            });
        }
        if let Some(w) = &e.waves {
            c.at("waves", |c| {
                c.within("hs_m", w.hs_m, 0.0, 30.0);
                c.positive("tp_s", w.tp_s);
                c.finite("from_deg", w.from_deg);
            });
        }
    }
}

fn check_gains(c: &mut Checker, g: &ControllerGains, dt: f64) {
    for (name, values) in [("kp", g.kp), ("kd", g.kd), ("ki", g.ki), ("kaw", g.kaw)] {
        for (i, v) in values.iter().enumerate() {
            c.non_negative(&format!("{name}[{i}]"), *v);
        }
    }
    c.positive("rate_hz", g.rate_hz);
    c.positive("reference_speed_mps", g.reference_speed_mps);
    c.positive("reference_yaw_rate_deg_s", g.reference_yaw_rate_deg_s);
    if dt > 0.0 && g.rate_hz * dt > 1.0 {
        c.fail(
            "rate_hz",
            format!("must not exceed the integration rate 1/dt_s = {}", 1.0 / dt),
        );
    }
}
