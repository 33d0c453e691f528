//! Time-domain thruster data estimated from DNV-ST-0111 Level 1 data (type, diameter, ducted,
//! P_B). Each estimate is used only when the vessel file leaves that value out; docs/model.md
//! lists them.
//!
//! The propeller is sized so that its bollard thrust at the rated shaft power P_B eta_M equals
//! the Level 1 nominal thrust T_nom (before losses). The table's K_Q sets the rated speed,
//! n_r = (P / (2 pi rho K_Q0 D^5))^(1/3). K_T is then scaled by T_nom / (rho K_T0 n_r^2 D^4). The
//! scale is the ratio of DNV's eta1 to the series' own bollard figure of merit (docs/model.md gives
//! psv-80's). Times and rates are full-scale figures, brought to a
//! model by Froude scaling (times / sqrt(lambda)).

use std::f64::consts::TAU;

use crate::thrust::propeller::{Characteristic, bollard_kq, bollard_kt};
use crate::thrust::{Edition, nominal_thrust::eta_m, thruster_sets};
use crate::vessel::{ElectricDriveSpec, PropellerSpec, PropellerTable, Thruster};

/// Azimuth slewing rate at full scale, deg/s (usual 6-12 deg/s; DESIGN.md section 3).
pub const FULL_SCALE_SLEW_RATE_DEG_S: f64 = 10.0;
/// Time for the drive's speed reference from standstill to rated speed, full scale, s. Makers
/// ramp variable-speed thrusters from zero to full in 5 to 15 s.
pub const FULL_SCALE_RAMP_TIME_S: f64 = 10.0;
/// Speed-loop time constant of the drive, full scale, s.
pub const FULL_SCALE_SPEED_TIME_CONSTANT_S: f64 = 1.0;
/// Torque (current) loop time constant of the converter, full scale, s.
pub const FULL_SCALE_TORQUE_TIME_CONSTANT_S: f64 = 0.2;
/// Mechanical starting time I omega_r^2 / P_r of motor, shaft and propeller with entrained
/// water, full scale, s: it sets the inertia. About 1 s for thrusters of 1-3 MW.
pub const FULL_SCALE_STARTING_TIME_S: f64 = 1.0;
/// Torque limit over the rated torque P_r / omega_r: converters allow about 10-20 % overload.
pub const TORQUE_OVERLOAD: f64 = 1.15;

/// The propeller table: Ka 4-70 in nozzle 19A at P/D 1.0 when ducted and for tunnels (the
/// tunnel is the duct; reversed, the characteristic mirrors, as for a tunnel's symmetric blades:
/// the tug's tunnel is modelled so too), B4-70 four-quadrant otherwise (open azimuths, shaft
/// lines). The K_T scale is set later by [`rated`].
pub fn propeller(t: &Thruster) -> PropellerSpec {
    if t.ducted || t.kind == crate::vessel::ThrusterKind::Tunnel {
        PropellerSpec {
            table: PropellerTable::Ka4_70Nozzle19A,
            pitch_ratio: Some(1.0),
            kt_scale: 1.0,
        }
    } else {
        PropellerSpec {
            table: PropellerTable::B4_70,
            pitch_ratio: None,
            kt_scale: 1.0,
        }
    }
}

/// The rated (bollard, full power) point of a thruster.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rated {
    /// Propeller speed, rev/s.
    pub speed: f64,
    /// Shaft power, W.
    pub power: f64,
    /// Bollard thrust, N.
    pub thrust: f64,
    /// The K_T scale that makes the table's bollard thrust equal `thrust`.
    pub kt_scale: f64,
}

/// Rated point for the thrust `thrust` (N, the Level 1 T_nom or the maker's) with the
/// propeller `spec` of diameter `diameter` (m) in water of density `rho`. With the shaft power
/// `power` (W, P_B eta_M): the speed follows from the torque, and the K_T scale from the thrust
/// (1 when the file gives its own propeller). Without it, the speed follows from the thrust.
pub fn rated(
    spec: &PropellerSpec,
    rho: f64,
    diameter: f64,
    thrust: f64,
    power: Option<f64>,
    size_kt: bool,
) -> Rated {
    let c = Characteristic::new(&PropellerSpec {
        kt_scale: 1.0,
        ..spec.clone()
    });
    let (kt0, kq0) = (bollard_kt(&c), bollard_kq(&c));
    match power {
        Some(power) => {
            let speed = (power / (TAU * rho * kq0 * diameter.powi(5))).cbrt();
            let table_thrust = rho * kt0 * speed * speed * diameter.powi(4);
            let kt_scale = if size_kt {
                thrust / table_thrust
            } else {
                spec.kt_scale
            };
            Rated {
                speed,
                power,
                thrust: table_thrust * kt_scale,
                kt_scale,
            }
        }
        None => {
            let speed = (thrust / (rho * kt0 * spec.kt_scale * diameter.powi(4))).sqrt();
            Rated {
                speed,
                power: TAU * speed * rho * kq0 * speed * speed * diameter.powi(5),
                thrust,
                kt_scale: spec.kt_scale,
            }
        }
    }
}

/// The thrust the time domain sizes to: the maker's `max_thrust`, else T_nom ahead (default
/// edition), N.
pub fn design_thrust(t: &Thruster) -> f64 {
    thruster_sets::nominal(t, Edition::default()).ahead
}

/// Shaft power at P_B, W: P_B eta_M (Table 3-4). None without P_B.
pub fn shaft_power(t: &Thruster) -> Option<f64> {
    let spec = thruster_sets::actuator_spec(t);
    t.power_kw
        .map(|p| p * 1e3 * eta_m(&spec, Edition::default()))
}

/// The electric drive of a thruster with rated point `rated`, gear ratio `gear` (motor /
/// propeller speed) and Froude scale `lambda`.
pub fn electric_drive(rated: &Rated, gear: f64, lambda: f64) -> ElectricDriveSpec {
    let time = 1.0 / lambda.sqrt();
    let omega = TAU * rated.speed * gear;
    ElectricDriveSpec {
        rated_speed: omega,
        torque_limit: TORQUE_OVERLOAD * rated.power / omega,
        power_limit_kw: rated.power / 1e3,
        ramp_time_s: FULL_SCALE_RAMP_TIME_S * time,
        speed_time_constant_s: FULL_SCALE_SPEED_TIME_CONSTANT_S * time,
        torque_time_constant_s: FULL_SCALE_TORQUE_TIME_CONSTANT_S * time,
        inertia: FULL_SCALE_STARTING_TIME_S * time * rated.power / (omega * omega),
    }
}

/// A rudder's rate at full scale, deg/s: SOLAS II-1/29.3.2's 35 deg on one side to 30 deg on the
/// other in 28 s (65 / 28).
pub const FULL_SCALE_RUDDER_RATE_DEG_S: f64 = 65.0 / 28.0;

/// A rudder's rate at the vessel's scale, deg/s.
pub fn rudder_rate_deg_s(lambda: f64) -> f64 {
    FULL_SCALE_RUDDER_RATE_DEG_S * lambda.sqrt()
}

/// Slew rate at the vessel's scale, deg/s.
pub fn slew_rate_deg_s(lambda: f64) -> f64 {
    FULL_SCALE_SLEW_RATE_DEG_S * lambda.sqrt()
}
