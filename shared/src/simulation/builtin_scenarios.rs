//! Built-in scenarios: the seed paper's experiments and the DNV-ST-0111 Level 3 simulator tests.
//!
//! The DNV tests ([6.1.3.10]) are specified at full scale (10 m steps, full thrust, free floating).
//! `psv-80-dnv-*` runs them on the full-scale psv-80, with the standard's free-floating loads
//! (1 m/s current, 20 m/s wind, Hs 2 m) one at a time. `dnv-*` runs them on the tug model,
//! Froude-scaled at lambda = 30 (lengths / lambda, speeds and times / sqrt(lambda)); its
//! free-floating tests use Beaufort 4 wind, current and waves together.

use crate::base::units::mps_to_knots;
use crate::control::joystick::LeverPoint;
use crate::environment::gust::{GustSpec, Spectrum};
use crate::environment::level1_conditions;
use crate::simulation::scenario::{
    Criteria, CurrentSpec, EnvironmentSpec, InitialState, Mode, Scenario, Setpoint, WaveSpec,
    WindSpec,
};

/// Froude scale of the tug model the built-ins are written for.
pub const TUG_SCALE: f64 = 30.0;

/// The paper's gusts: Davenport, peak deviation 5 % of the mean.
pub fn paper_gust() -> GustSpec {
    GustSpec {
        spectrum: Spectrum::Davenport {
            kappa: 0.003,
            length_m: 1200.0,
        },
        components: 64,
        f_min_hz: 0.002,
        f_max_hz: 0.5,
        peak_fraction: Some(0.05),
    }
}

fn base(name: &str, description: &str, duration_s: f64, mode: Mode) -> Scenario {
    on_vessel(&TUG, name, description, duration_s, mode)
}

/// A vessel the DNV simulator tests are written for: its name, Froude scale and the prefix of
/// its scenarios' names.
pub struct TestVessel {
    pub name: &'static str,
    pub scale: f64,
    pub prefix: &'static str,
}

pub const TUG: TestVessel = TestVessel {
    name: "tug-model",
    scale: TUG_SCALE,
    prefix: "",
};

pub const PSV_80: TestVessel = TestVessel {
    name: "psv-80",
    scale: 1.0,
    prefix: "psv-80-",
};

fn on_vessel(
    vessel: &TestVessel,
    name: &str,
    description: &str,
    duration_s: f64,
    mode: Mode,
) -> Scenario {
    // the tug's step and 10 Hz recording, Froude-scaled (0.18 s and 1.8 Hz at full scale)
    let time = (TUG_SCALE / vessel.scale).sqrt();
    Scenario {
        name: format!("{}{name}", vessel.prefix),
        description: description.into(),
        vessel: vessel.name.into(),
        duration_s,
        dt_s: (crate::simulation::scenario::DEFAULT_DT_S * time)
            .min(crate::simulation::scenario::MAX_DT_S),
        record_hz: 10.0 / time,
        controller: None,
        mode,
        environment: EnvironmentSpec::default(),
        criteria: None,
        seed: 1,
        initial: InitialState::default(),
        failure: None,
        sensors: None,
    }
}

fn lever(t_s: f64, x: f64, y: f64, n: f64) -> LeverPoint {
    LeverPoint { t_s, x, y, n }
}

/// Station keeping in the paper's wind: `speed_kn` from `from_deg`, Davenport gusts, criteria
/// 0.7 Loa and 15 deg.
pub fn station_keeping(
    name: &str,
    speed_kn: f64,
    from_deg: f64,
    duration_s: f64,
    seed: u64,
) -> Scenario {
    let mut s = base(
        name,
        &format!("station keeping, {speed_kn} kn from {from_deg} deg, Davenport gusts 5 %"),
        duration_s,
        Mode::StationKeeping { setpoints: vec![] },
    );
    s.environment.wind = Some(WindSpec {
        speed_kn,
        from_deg,
        gust: Some(paper_gust()),
    });
    s.criteria = Some(Criteria::default());
    s.seed = seed;
    s
}

fn paper_joystick() -> Scenario {
    // crab to port, slow down, surge, stop, yaw anticlockwise on the spot (paper, Figures 4-7)
    let levers = vec![
        lever(0.0, 0.0, 0.0, 0.0),
        lever(1.0, 0.0, -0.6, 0.0),
        lever(15.0, 0.0, -0.6, 0.0),
        lever(16.0, 0.0, 0.5, 0.0),
        lever(21.0, 0.0, 0.5, 0.0),
        lever(22.0, 0.6, 0.0, 0.0),
        lever(37.0, 0.6, 0.0, 0.0),
        lever(38.0, -0.5, 0.0, 0.0),
        lever(43.0, -0.5, 0.0, 0.0),
        lever(44.0, 0.0, 0.0, -0.2),
        lever(54.0, 0.0, 0.0, -0.2),
        lever(55.0, 0.0, 0.0, 0.2),
        lever(57.0, 0.0, 0.0, 0.2),
        lever(58.0, 0.0, 0.0, 0.0),
    ];
    base(
        "paper-joystick",
        "joystick: crab to port 15 s, slow down, surge, stop, yaw on the spot about 180 deg (paper Figs. 4-7)",
        70.0,
        Mode::Joystick { levers },
    )
}

/// DNV full-thrust test: the lever far beyond capability along one axis, so the allocator delivers
/// its maximum in that direction. Full scale: 900 s (the tug: 30 s at 1:30, to its steady speed).
fn full_thrust(vessel: &TestVessel, axis: usize, sign: f64) -> Scenario {
    let names = ["surge", "sway", "yaw"];
    let side = if sign > 0.0 { "pos" } else { "neg" };
    let mut l = [0.0; 3];
    l[axis] = 5.0 * sign;
    let levers = vec![lever(0.0, 0.0, 0.0, 0.0), lever(1.0, l[0], l[1], l[2])];
    let duration = if vessel.scale == TUG_SCALE {
        30.0
    } else {
        900.0 / vessel.scale.sqrt()
    };
    on_vessel(
        vessel,
        &format!("dnv-full-thrust-{}-{side}", names[axis]),
        &format!(
            "DNV-ST-0111 L3: full thrust in {} {}",
            if sign > 0.0 { "+" } else { "-" },
            names[axis]
        ),
        duration,
        Mode::Joystick { levers },
    )
}

/// DNV setpoint step: 10 m surge or sway, or 20 deg yaw, at full scale (Froude-scaled).
fn setpoint_step(vessel: &TestVessel, axis: usize) -> Scenario {
    let step_m = 10.0 / vessel.scale;
    let (x, y, psi, what) = match axis {
        0 => (step_m, 0.0, 0.0, "surge-10m"),
        1 => (0.0, step_m, 0.0, "sway-10m"),
        _ => (0.0, 0.0, 20.0, "yaw-20deg"),
    };
    let time = vessel.scale.sqrt();
    let setpoints = vec![
        Setpoint {
            t_s: 0.0,
            x_m: 0.0,
            y_m: 0.0,
            psi_deg: 0.0,
        },
        Setpoint {
            t_s: 5.0,
            x_m: x,
            y_m: y,
            psi_deg: psi,
        },
    ];
    // the tug: 150 s at 1:30; full scale: 900 s, enough for a 110 s loop to settle
    let duration = if vessel.scale == TUG_SCALE {
        150.0
    } else {
        900.0 / time
    };
    let mut s = on_vessel(
        vessel,
        &format!("dnv-step-{what}"),
        &format!(
            "DNV-ST-0111 L3: setpoint step {what} (full scale; here {x:.3} m, {y:.3} m, {psi} deg)"
        ),
        duration,
        Mode::StationKeeping { setpoints },
    );
    // a step is a manoeuvre, not a station-keeping test: the run records, nothing fails it
    s.criteria = Some(Criteria {
        max_position_error_loa: 100.0,
        max_heading_error_deg: 180.0,
        stop_on_failure: false,
    });
    s
}

/// The DNV-ST-0111 [6.1.3.10] free-floating tests for a full-scale vessel, one load at a time:
/// 1 m/s current, 20 m/s wind, or Hs 2 m (Pierson-Moskowitz, Tz 8 s: Tp = 1.4049 Tz) with its
/// slowly varying drift, from `from_deg`; 600 s, thrusters off.
fn free_floating_one(vessel: &TestVessel, load: &str, from_deg: f64) -> Scenario {
    let mut s = on_vessel(
        vessel,
        &format!("dnv-free-floating-{load}-{from_deg}"),
        &format!("DNV-ST-0111 L3: free floating in {load} from {from_deg} deg, thrusters off"),
        600.0,
        Mode::FreeFloating,
    );
    match load {
        "current" => {
            s.environment.current = Some(CurrentSpec {
                speed_mps: 1.0,
                from_deg,
            })
        }
        "wind" => {
            s.environment.wind = Some(WindSpec {
                speed_kn: mps_to_knots(20.0),
                from_deg,
                gust: None,
            })
        }
        _ => {
            s.environment.waves = Some(WaveSpec {
                hs_m: 2.0,
                tp_s: 8.0 * crate::environment::level1_loads::TP_OVER_TZ,
                from_deg,
                slow_drift: Some(crate::environment::slow_drift::SlowDriftSpec {
                    spectrum: crate::environment::wave_spectrum::WaveSpectrum::PiersonMoskowitz,
                    components: 200,
                }),
            })
        }
    }
    s
}

/// DNV free-floating test: no thrust, Beaufort 4 wind, current and waves from one direction.
fn free_floating(from_deg: f64) -> Scenario {
    let wind_full = 7.9; // Beaufort 4 upper limit, m/s
    let wind = wind_full / TUG_SCALE.sqrt();
    let c = level1_conditions(wind, TUG_SCALE);
    let mut s = base(
        &format!("dnv-free-floating-{from_deg}"),
        &format!(
            "DNV-ST-0111 L3: free floating, Beaufort 4 wind, current and waves from {from_deg} deg"
        ),
        60.0,
        Mode::FreeFloating,
    );
    s.environment = EnvironmentSpec {
        wind: Some(WindSpec {
            speed_kn: mps_to_knots(wind),
            from_deg,
            gust: None,
        }),
        current: Some(CurrentSpec {
            speed_mps: c.current_mps,
            from_deg,
        }),
        waves: Some(WaveSpec {
            hs_m: c.hs_m,
            tp_s: c.tp_s,
            from_deg,
            slow_drift: None,
        }),
    };
    s
}

/// Names of every built-in scenario.
pub fn builtin_scenario_names() -> Vec<String> {
    let mut names = vec!["paper-joystick".to_string(), "paper-sk-160-8kn".to_string()];
    names.extend(all_dnv().into_iter().map(|s| s.name));
    names
}

fn all_dnv() -> Vec<Scenario> {
    let mut list = vec![];
    for vessel in [&TUG, &PSV_80] {
        for axis in 0..3 {
            list.push(full_thrust(vessel, axis, 1.0));
            list.push(full_thrust(vessel, axis, -1.0));
        }
        for axis in 0..3 {
            list.push(setpoint_step(vessel, axis));
        }
    }
    for from in [0.0, 90.0, 180.0, 270.0] {
        list.push(free_floating(from));
    }
    for load in ["current", "wind", "waves"] {
        for from in [0.0, 90.0, 180.0, 270.0] {
            list.push(free_floating_one(&PSV_80, load, from));
        }
    }
    list
}

/// A built-in scenario by name.
pub fn builtin_scenario(name: &str) -> Option<Scenario> {
    match name {
        "paper-joystick" => Some(paper_joystick()),
        "paper-sk-160-8kn" => Some(station_keeping("paper-sk-160-8kn", 8.0, 160.0, 600.0, 1)),
        other => all_dnv().into_iter().find(|s| s.name == other),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_is_valid_and_found_by_name() {
        let names = builtin_scenario_names();
        assert_eq!(names.len(), 2 + 6 + 3 + 4 + 6 + 3 + 12);
        for n in names {
            let s = builtin_scenario(&n).unwrap();
            assert_eq!(s.name, n);
            s.validate().unwrap();
        }
        assert!(builtin_scenario("nope").is_none());
    }
}
