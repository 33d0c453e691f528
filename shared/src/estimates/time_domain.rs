//! The time-domain model's data, completed: what the vessel file gives, the rest estimated from
//! the main data ([`super::hull`], [`super::thruster`]), each estimated field named.

use crate::base::validation::{FieldError, ValidationErrors};
use crate::vessel::{
    AddedMass, CrossFlow, DcMotorSpec, ElectricDriveSpec, Hull, LiftCoefficients, PropellerSpec,
    Resistance, Thruster, ThrusterKind, Transmission, Vessel,
};

impl Vessel {
    /// The time-domain model's data: what the file gives, the rest estimated from the main data
    /// (`estimates/hull.rs`, `estimates/thruster.rs`; `estimated` names each estimated field).
    /// Errors name what no estimate can replace: the hull's mass (or C_B or displacement), and
    /// shaft lines, which the time domain does not model.
    pub fn time_domain(&self) -> Result<TimeDomain, ValidationErrors> {
        let rho = self.densities.water;
        let mut estimated = vec![];
        let mut missing: Vec<(String, &'static str)> = vec![];
        let bow_angle = self.hull.bow_angle.or_else(|| {
            let points: Vec<(f64, f64)> =
                self.hull.waterline.iter().map(|p| (p[0], p[1])).collect();
            crate::environment::level1_loads::bow_angle_from_waterline(&points, self.hull.beam)
        });
        let mut hull_estimated = vec![];
        let hull = self.hull.dynamics(
            rho,
            bow_angle,
            self.current.lateral_area,
            &mut hull_estimated,
        );
        estimated.extend(hull_estimated.iter().map(|f| format!("hull.{f}")));
        if let Err((field, reason)) = &hull {
            missing.push((format!("hull.{field}"), reason));
        }
        let mut thrusters = vec![];
        for (i, t) in self.thrusters.iter().enumerate() {
            let mut fields = vec![];
            match t.dynamics(rho, self.froude_scale, &mut fields) {
                Ok(d) => thrusters.push(d),
                Err((field, reason)) => missing.push((format!("thrusters[{i}].{field}"), reason)),
            }
            estimated.extend(fields.iter().map(|f| format!("thrusters[{i}].{f}")));
        }
        match hull {
            Ok(hull) if missing.is_empty() => Ok(TimeDomain {
                hull,
                thrusters,
                estimated,
            }),
            _ => Err(ValidationErrors(
                missing
                    .into_iter()
                    .map(|(field, reason)| FieldError::new(field, reason))
                    .collect(),
            )),
        }
    }

    /// Whether the time-domain model has all its data.
    pub fn is_simulatable(&self) -> bool {
        self.time_domain().is_ok()
    }
}

/// The hull's time-domain data, every part present.
#[derive(Debug, Clone, PartialEq)]
pub struct HullDynamics {
    pub mass: f64,
    pub izz: f64,
    pub x_g: f64,
    pub added_mass: AddedMass,
    pub lift: LiftCoefficients,
    pub crossflow: CrossFlow,
    pub resistance: Resistance,
}

/// One thruster's time-domain data, every part present.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrusterDynamics {
    pub propeller: PropellerSpec,
    pub wake_fraction: f64,
    pub relative_rotative_efficiency: f64,
    pub gear_ratio: f64,
    pub max_thrust: f64,
    pub drive: DriveSpec,
    pub transmission: Transmission,
    /// deg/s (0 for tunnels)
    pub slew_rate_deg_s: f64,
}

/// The drive turning a thruster's shaft.
#[derive(Debug, Clone, PartialEq)]
pub enum DriveSpec {
    /// The seed paper's DC motor (eq. 2-3), voltage-controlled.
    Dc(DcMotorSpec),
    /// A speed-controlled electric drive (`plant/electric_drive.rs`).
    Electric(ElectricDriveSpec),
}

impl DriveSpec {
    /// Inertia of the shaft line referred to the motor, kg m^2.
    pub fn inertia(&self) -> f64 {
        match self {
            DriveSpec::Dc(m) => m.inertia,
            DriveSpec::Electric(d) => d.inertia,
        }
    }
}

/// What the time-domain model needs beyond the Level 1 data, in thruster order.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeDomain {
    pub hull: HullDynamics,
    pub thrusters: Vec<ThrusterDynamics>,
    /// The fields estimated because the file leaves them out (`hull.mass`, `thrusters[0].drive`).
    pub estimated: Vec<String>,
}

/// The value given, or `estimate()` with `name` recorded as estimated.
fn given_or<T: Clone>(
    value: &Option<T>,
    name: &'static str,
    estimated: &mut Vec<&'static str>,
    estimate: impl FnOnce() -> T,
) -> T {
    match value {
        Some(v) => v.clone(),
        None => {
            estimated.push(name);
            estimate()
        }
    }
}

impl Hull {
    /// The time-domain data, estimated where absent (names pushed onto `estimated`), or the
    /// field that no estimate can replace with why. `bow_angle` (rad) and `lateral_area` (the
    /// underwater lateral area, m^2) shape the estimated cross-flow sections.
    pub fn dynamics(
        &self,
        rho: f64,
        bow_angle: Option<f64>,
        lateral_area: Option<f64>,
        estimated: &mut Vec<&'static str>,
    ) -> Result<HullDynamics, (&'static str, &'static str)> {
        use crate::estimates::hull as est;
        let Some(cb) = est::block_coefficient(self, rho) else {
            return Err((
                "block_coefficient",
                "is required to estimate the time-domain model (or give hull.mass or hull.displacement): the vessel has Level 1 data only",
            ));
        };
        let volume = cb * self.lpp * self.beam * self.draft;
        let p = est::main_particulars(self, rho, cb);
        let mass = given_or(&self.mass, "mass", estimated, || rho * volume);
        let x_g = given_or(&self.x_g, "x_g", estimated, || 0.0);
        let izz = given_or(&self.izz, "izz", estimated, || {
            est::yaw_inertia(mass, self.lpp, x_g)
        });
        let added_mass = given_or(&self.added_mass, "added_mass", estimated, || {
            est::added_mass(&p, mass)
        });
        let lift = given_or(&self.lift, "lift", estimated, || est::lift(&p, &added_mass));
        let crossflow = given_or(&self.crossflow, "crossflow", estimated, || {
            est::crossflow(self, bow_angle, lateral_area)
        });
        let resistance = given_or(&self.resistance, "resistance", estimated, || {
            est::resistance(self, rho, volume)
        });
        Ok(HullDynamics {
            mass,
            izz,
            x_g,
            added_mass,
            lift,
            crossflow,
            resistance,
        })
    }
}

impl Thruster {
    /// The time-domain data, estimated where absent (names pushed onto `estimated`), or the
    /// field that makes it impossible with why. `rho`: water density; `lambda`: Froude scale.
    pub fn dynamics(
        &self,
        rho: f64,
        lambda: f64,
        estimated: &mut Vec<&'static str>,
    ) -> Result<ThrusterDynamics, (&'static str, &'static str)> {
        use crate::estimates::thruster as est;
        let mut propeller = given_or(&self.propeller, "propeller", estimated, || {
            est::propeller(self)
        });
        let sized = self.propeller.is_none();
        let power = est::shaft_power(self);
        let design = self.max_thrust.unwrap_or_else(|| est::design_thrust(self));
        let rated = est::rated(&propeller, rho, self.diameter, design, power, sized);
        propeller.kt_scale = rated.kt_scale;
        let max_thrust = given_or(&self.max_thrust, "max_thrust", estimated, || rated.thrust);
        let gear_ratio = given_or(&self.gear_ratio, "gear_ratio", estimated, || 1.0);
        let omega_rated = std::f64::consts::TAU * rated.speed * gear_ratio;
        let drive = match (&self.motor, &self.drive) {
            (Some(motor), _) => DriveSpec::Dc(motor.clone()),
            (None, Some(drive)) => DriveSpec::Electric(drive.clone()),
            (None, None) => {
                estimated.push("drive");
                DriveSpec::Electric(est::electric_drive(&rated, gear_ratio, lambda))
            }
        };
        if matches!(drive, DriveSpec::Dc(_)) && self.transmission.is_none() {
            return Err((
                "transmission",
                "is required with a DC motor (eq. 5's efficiency curve)",
            ));
        }
        // an electric drive's losses are in eta_M (Table 3-4), already out of the shaft power
        let transmission = given_or(&self.transmission, "transmission", estimated, || {
            Transmission {
                eta_idle: 1.0,
                eta_max: 1.0,
                max_speed: omega_rated,
            }
        });
        let slew_rate_deg_s = match (self.kind, &self.rudder) {
            (ThrusterKind::Azimuth, _) => {
                given_or(&self.slew_rate_deg_s, "slew_rate_deg_s", estimated, || {
                    est::slew_rate_deg_s(lambda)
                })
            }
            (ThrusterKind::ShaftLine, Some(_)) => {
                given_or(&self.slew_rate_deg_s, "slew_rate_deg_s", estimated, || {
                    est::rudder_rate_deg_s(lambda)
                })
            }
            _ => 0.0,
        };
        Ok(ThrusterDynamics {
            propeller,
            wake_fraction: given_or(&self.wake_fraction, "wake_fraction", estimated, || 0.0),
            relative_rotative_efficiency: given_or(
                &self.relative_rotative_efficiency,
                "relative_rotative_efficiency",
                estimated,
                || 1.0,
            ),
            gear_ratio,
            max_thrust,
            drive,
            transmission,
            slew_rate_deg_s,
        })
    }
}
