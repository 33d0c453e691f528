//! The vessel definition: a plain serde document (TOML file, or JSON through the API) holding every
//! parameter of the plant model, validated on load. All values SI unless the field name says
//! otherwise (`_deg`, `_deg_s`).
//!
//! Body frame (SNAME): x forward, y to starboard, z down, origin at midship (Lpp/2) on the centre
//! line. Angles are positive clockwise seen from above.

use serde::{Deserialize, Serialize};

use crate::validation::{Checker, FieldError, ValidationErrors};

/// The largest thruster count the plant's fixed-size state holds.
pub const MAX_THRUSTERS: usize = 8;

const TUG_MODEL_TOML: &str = include_str!("../vessels/tug-model.toml");
const PSV_80_TOML: &str = include_str!("../vessels/psv-80.toml");

/// The vessels compiled into the crate: (name, TOML source).
const BUILTIN: [(&str, &str); 2] = [("tug-model", TUG_MODEL_TOML), ("psv-80", PSV_80_TOML)];

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Vessel {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// Froude scale factor lambda = L_full / L_model (1 for a full-scale vessel). Used only to bring
    /// full-scale environment tables (DNV-ST-0111 Level 1) to the vessel's scale.
    #[serde(default = "one")]
    pub froude_scale: f64,
    /// Absent: DNV-ST-0111's full-scale 1026 kg/m^3 water and 1.226 kg/m^3 air.
    #[serde(default)]
    pub densities: Densities,
    pub hull: Hull,
    pub wind: WindAreas,
    #[serde(default)]
    pub current: CurrentAreas,
    pub thrusters: Vec<Thruster>,
    /// Switchboards, bus-ties and redundancy groups (DNV-ST-0111 Level 1 power and failure
    /// cases); absent: no power limit and no failure cases.
    #[serde(default)]
    pub power: Option<crate::power::PowerSystem>,
    /// The vessel's tuned DP controller (eq. 18); absent: gains derived from its mass and the
    /// default closed-loop periods (`ControllerGains::from_bandwidth`). A scenario's own gains
    /// override both.
    #[serde(default)]
    pub controller: Option<crate::controller::ControllerGains>,
    /// How the time domain treats the thrusters (absent: `level1`).
    #[serde(default, skip_serializing_if = "ThrustModel::is_default")]
    pub thrust_model: ThrustModel,
}

/// The time domain's thrust model.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum ThrustModel {
    /// DNV-ST-0111 Level 1's thrust sets (Level 3 [6.1.10.3]): the allocator keeps out of the
    /// forbidden sectors and within the switchboards' power (`tracking_allocation.rs`), and the
    /// thrust loses Level 1's skeg, dead-thruster flushing and ventilation factors.
    #[default]
    Level1,
    /// The seed paper's allocator (eq. 19-22: thrust limits only) and loss-free thrust, as the
    /// paper's model tug is validated.
    Paper,
}

impl ThrustModel {
    fn is_default(&self) -> bool {
        *self == ThrustModel::Level1
    }
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Densities {
    /// kg/m^3
    pub water: f64,
    /// kg/m^3
    pub air: f64,
}

impl Default for Densities {
    /// DNV-ST-0111 [3.1.5]-[3.1.7]: sea water 1026 kg/m^3, air 1.226 kg/m^3.
    fn default() -> Self {
        Densities {
            water: 1026.0,
            air: 1.226,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Hull {
    /// Length over all, m.
    pub loa: f64,
    /// Length between perpendiculars, m (the body frame origin is at Lpp/2).
    pub lpp: f64,
    /// Maximum beam, m.
    pub beam: f64,
    /// Mean draft, m.
    pub draft: f64,
    /// Block coefficient C_B = V / (Lpp B T); derived from `displacement` or `mass` when absent.
    #[serde(default)]
    pub block_coefficient: Option<f64>,
    /// Displaced volume V, m^3.
    #[serde(default)]
    pub displacement: Option<f64>,
    // --- time domain: each value given overrides its estimate (`hull_estimates.rs`), which
    // needs one of mass, displacement or block_coefficient ---
    /// Displacement mass, kg.
    #[serde(default)]
    pub mass: Option<f64>,
    /// Yaw moment of inertia about the origin's vertical axis, kg m^2.
    #[serde(default)]
    pub izz: Option<f64>,
    /// Longitudinal position of the centre of gravity, m (positive forward).
    #[serde(default)]
    pub x_g: Option<f64>,
    #[serde(default)]
    pub added_mass: Option<AddedMass>,
    #[serde(default)]
    pub lift: Option<LiftCoefficients>,
    #[serde(default)]
    pub crossflow: Option<CrossFlow>,
    #[serde(default)]
    pub resistance: Option<Resistance>,
    // --- DNV-ST-0111 Level 1 (Table A-2) ---
    /// Length of the submerged hull L_os (foremost to aftmost underwater point), m.
    #[serde(default)]
    pub los: Option<f64>,
    /// x of the middle of L_os from Lpp/2, m (negative aft).
    #[serde(default)]
    pub x_los: Option<f64>,
    /// Bow angle of the waterline, rad (DNV-ST-0111 Figure 3-2); or give `waterline`.
    #[serde(default)]
    pub bow_angle: Option<f64>,
    /// Waterline ahead of Lpp/2 as (x, half-breadth) points, m; the bow angle is computed from it
    /// when `bow_angle` is absent.
    #[serde(default)]
    pub waterline: Vec<[f64; 2]>,
    /// Waterplane area aft of Lpp/2, A_WLaft, m^2; or give `c_wl_aft`.
    #[serde(default)]
    pub waterplane_area_aft: Option<f64>,
    /// C_WLaft = A_WLaft / (Lpp/2 B).
    #[serde(default)]
    pub c_wl_aft: Option<f64>,
    /// Aftmost skeg (or gondola) points, body frame, m.
    #[serde(default)]
    pub skegs: Vec<Skeg>,
}

/// Added masses as positive numbers: surge = -X_udot (kg), sway = -Y_vdot (kg),
/// yaw = -N_rdot (kg m^2), sway_yaw = -Y_rdot = -N_vdot (kg m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct AddedMass {
    pub surge: f64,
    pub sway: f64,
    pub yaw: f64,
    #[serde(default)]
    pub sway_yaw: f64,
}

/// Oltmann & Sharma hull lift (and induced drag) coefficients, non-dimensional on
/// 1/2 rho Lpp T (forces) and 1/2 rho Lpp^2 T (moments); yaw rate enters as r Lpp:
/// X_HL = q' (x_vv v^2 + x_vr v r L), Y_HL = q' (y_uv |u| v + y_ur u r L),
/// N_HL = q' L (n_uv u v + n_ur |u| r L), q' = 1/2 rho L T.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct LiftCoefficients {
    pub x_vv: f64,
    pub x_vr: f64,
    pub y_uv: f64,
    pub y_ur: f64,
    pub n_uv: f64,
    pub n_ur: f64,
}

/// Cross-flow drag by strip integration over the Lpp.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct CrossFlow {
    /// Number of strips over the length.
    pub strips: usize,
    /// Sectional 2D drag coefficient for every strip; when absent, Hoerner's curve at each
    /// section's B/(2T).
    #[serde(default)]
    pub cd: Option<f64>,
    /// Section beam and draft along the hull (x increasing), linearly interpolated; when empty,
    /// the hull's beam and draft over the whole Lpp.
    #[serde(default)]
    pub sections: Vec<Section>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Section {
    /// m, body frame
    pub x: f64,
    /// m
    pub beam: f64,
    /// m
    pub draft: f64,
}

/// Calm-water resistance R_T(u) = linear |u| + quadratic u^2, acting against u, N.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Resistance {
    /// N s/m
    pub linear: f64,
    /// N s^2/m^2
    pub quadratic: f64,
}

/// Wind areas above the waterline (DNV-ST-0111 Level 1 wind model).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct WindAreas {
    /// Frontal projected area A_F, m^2.
    pub frontal_area: f64,
    /// Lateral projected area A_L, m^2.
    pub lateral_area: f64,
    /// Longitudinal position of the lateral area's centre x_L,air, m (body frame).
    pub x_lateral: f64,
}

/// Underwater areas for the current load; absent values are B T and Lpp T.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct CurrentAreas {
    #[serde(default)]
    pub frontal_area: Option<f64>,
    #[serde(default)]
    pub lateral_area: Option<f64>,
    /// x of the underwater lateral area's centre x_L,current, m (absent: 0, midship).
    #[serde(default)]
    pub x_lateral: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum ThrusterKind {
    /// Azimuthing thruster: thrust along its azimuth angle, slewed at a finite rate.
    Azimuth,
    /// Transverse tunnel (bow) thruster: thrust along y, either sign.
    Tunnel,
    /// Shaft-line propeller: thrust along x, ahead or astern, with an optional rudder behind it.
    ShaftLine,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Thruster {
    pub name: String,
    pub kind: ThrusterKind,
    /// Position in the body frame, m.
    pub x: f64,
    pub y: f64,
    /// Propeller diameter, m (DNV-ST-0111 [3.1.9.2]: the largest propeller of a contra-rotating
    /// unit, sqrt(blade length x pivot circle diameter) of a cycloidal).
    pub diameter: f64,
    /// Largest thrust, N: the maker's data. Absent: DNV-ST-0111's T_nom from `power_kw`.
    #[serde(default)]
    pub max_thrust: Option<f64>,
    // --- DNV-ST-0111 Level 1 (Tables) ---
    /// Actuator type (Table 3-1); absent: azimuth, tunnel or shaft_line after `kind`.
    #[serde(default, rename = "type")]
    pub actuator_type: Option<crate::level1::ActuatorType>,
    #[serde(default)]
    pub ducted: bool,
    #[serde(default)]
    pub pitch: crate::level1::Pitch,
    #[serde(default)]
    pub permanent_magnet: bool,
    /// Rim-driven permanent-magnet actuator (2021 Table 3-4).
    #[serde(default)]
    pub rim_driven: bool,
    #[serde(default)]
    pub contra_rotating: bool,
    /// Tunnel inlet (Table 3-2), tunnel thrusters only.
    #[serde(default)]
    pub inlet: Option<crate::level1::TunnelInlet>,
    /// MCR brake power available in DP, P_B, kW.
    #[serde(default)]
    pub power_kw: Option<f64>,
    /// Height of the reference point (the shaft) above the keel, m.
    #[serde(default)]
    pub z: Option<f64>,
    /// Rudder behind the propeller (shaft lines).
    #[serde(default)]
    pub rudder: Option<RudderSpec>,
    /// Switchboards or prime movers (names in `power.switchboards`) that feed this thruster.
    #[serde(default)]
    pub switchboards: Vec<String>,
    // --- time domain: each value given overrides its estimate (`thruster_estimates.rs`) ---
    #[serde(default)]
    pub propeller: Option<PropellerSpec>,
    /// Wake fraction w: V_A = V (1 - w).
    #[serde(default)]
    pub wake_fraction: Option<f64>,
    /// Relative rotative efficiency eta_R (eq. 6).
    #[serde(default)]
    pub relative_rotative_efficiency: Option<f64>,
    /// Motor speed / propeller speed.
    #[serde(default)]
    pub gear_ratio: Option<f64>,
    /// Azimuth slewing rate, or the rudder's rate of a shaft line with a rudder, deg/s.
    #[serde(default)]
    pub slew_rate_deg_s: Option<f64>,
    /// Loss of tunnel thrust with forward speed (tunnel thrusters only; absent = no loss).
    #[serde(default)]
    pub tunnel_loss: Option<TunnelLoss>,
    /// Allocation weight on this thruster's squared thrust (eq. 20 uses 1 for all).
    #[serde(default = "one")]
    pub allocation_weight: f64,
    /// The seed paper's DC motor (with `transmission`); absent: a speed-controlled electric
    /// drive, `drive`.
    #[serde(default)]
    pub motor: Option<DcMotorSpec>,
    /// The speed-controlled electric drive of a full-scale thruster (`electric_drive.rs`);
    /// absent (and no `motor`): estimated from the rated point.
    #[serde(default)]
    pub drive: Option<ElectricDriveSpec>,
    #[serde(default)]
    pub transmission: Option<Transmission>,
}

pub use crate::level1::interaction::Skeg;
pub use crate::level1::rudder::RudderSpec;

/// Which open-water characteristic the propeller follows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct PropellerSpec {
    pub table: PropellerTable,
    /// P/D, for the Ka-series polynomial (0.6 to 1.4).
    #[serde(default)]
    pub pitch_ratio: Option<f64>,
    /// Factor on the table's K_T (all quadrants): sizes a series propeller to a known bollard
    /// thrust (`thruster_estimates::rated`); 1 = the table as published.
    #[serde(default = "one")]
    pub kt_scale: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub enum PropellerTable {
    /// Wageningen Ka 4-70 in nozzle 19A regression polynomial (first quadrant), `data/ka4-70-19a-polynomial.csv`.
    #[serde(rename = "ka4-70-19a")]
    Ka4_70Nozzle19A,
    /// Wageningen B4-70 four-quadrant Fourier series, `data/b4-70-four-quadrant-fourier.csv`.
    #[serde(rename = "b4-70")]
    B4_70,
}

/// Tunnel-thrust ratio versus u / V_jet: 1 - (1 - min_ratio) s e^(1 - s), s = (u/V_jet) / at_speed_ratio.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct TunnelLoss {
    /// Smallest thrust ratio T/T0.
    pub min_ratio: f64,
    /// u / V_jet at which it occurs.
    pub at_speed_ratio: f64,
}

/// DC motor (eq. 2-3) and the inertia of the whole shaft line referred to the motor (eq. 4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct DcMotorSpec {
    /// Armature resistance R, ohm.
    pub resistance: f64,
    /// Armature inductance L, H.
    pub inductance: f64,
    /// Back-EMF and torque constant Ke, V s/rad = N m/A.
    pub ke: f64,
    /// Total inertia I_T referred to the motor shaft, kg m^2.
    pub inertia: f64,
    /// Largest applied voltage magnitude, V.
    pub voltage_limit: f64,
}

/// A speed-controlled electric drive (`electric_drive.rs`), quantities at the motor shaft.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct ElectricDriveSpec {
    /// Motor speed at the rated (bollard, full power) point, rad/s.
    pub rated_speed: f64,
    /// Largest motor torque, N m.
    pub torque_limit: f64,
    /// Largest shaft power, kW.
    pub power_limit_kw: f64,
    /// Time of the speed reference's ramp from standstill to rated speed, s.
    pub ramp_time_s: f64,
    /// Speed-loop time constant, s.
    pub speed_time_constant_s: f64,
    /// Torque (current) loop time constant, s.
    pub torque_time_constant_s: f64,
    /// Inertia of motor, shaft and propeller with entrained water, referred to the motor, kg m^2.
    pub inertia: f64,
}

/// Transmission efficiency eta_TR(n), logarithmic from eta_idle at rest to eta_max at max_speed (eq. 5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Transmission {
    pub eta_idle: f64,
    pub eta_max: f64,
    /// Motor speed at which eta_max is reached, rad/s.
    pub max_speed: f64,
}

/// Why a vessel document could not be used.
#[derive(Debug, thiserror::Error)]
pub enum VesselError {
    #[error("{0}")]
    Parse(String),
    #[error("{0}")]
    Invalid(#[from] ValidationErrors),
    #[error("unknown vessel '{0}' (built in: {names})", names = builtin_names().join(", "))]
    UnknownBuiltin(String),
}

/// Names of the vessels compiled into the crate.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|(name, _)| *name).collect()
}

impl Vessel {
    /// A built-in vessel by name.
    pub fn builtin(name: &str) -> Result<Vessel, VesselError> {
        match Vessel::builtin_source(name) {
            Some(source) => Vessel::from_toml_str(source),
            None => Err(VesselError::UnknownBuiltin(name.to_string())),
        }
    }

    /// The built-in vessel's TOML source.
    pub fn builtin_source(name: &str) -> Option<&'static str> {
        BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, source)| *source)
    }

    pub fn from_toml_str(text: &str) -> Result<Vessel, VesselError> {
        let vessel: Vessel = toml::from_str(text).map_err(|e| VesselError::Parse(e.to_string()))?;
        vessel.validate()?;
        Ok(vessel)
    }

    pub fn from_json_str(text: &str) -> Result<Vessel, VesselError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let vessel: Vessel = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            VesselError::Parse(if path == "." {
                e.inner().to_string()
            } else {
                format!("{path}: {}", e.inner())
            })
        })?;
        vessel.validate()?;
        Ok(vessel)
    }

    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// The paper's non-dimensional reference: the largest azimuth thruster's maximum thrust
    /// (the largest of any thruster when there is no azimuth), N.
    pub fn reference_thrust(&self) -> f64 {
        let actuators = crate::allocation::actuators(self);
        let largest = |azimuth_only: bool| {
            actuators
                .iter()
                .filter(|a| !azimuth_only || a.kind == ThrusterKind::Azimuth)
                .map(|a| a.max_thrust)
                .fold(0.0, f64::max)
        };
        let azimuth = largest(true);
        if azimuth > 0.0 {
            azimuth
        } else {
            largest(false)
        }
    }

    /// The time-domain model's data: what the file gives, the rest estimated from the main data
    /// (`hull_estimates.rs`, `thruster_estimates.rs`; `estimated` names each estimated field).
    /// Errors name what no estimate can replace: the hull's mass (or C_B or displacement), and
    /// shaft lines, which the time domain does not model.
    pub fn time_domain(&self) -> Result<TimeDomain, ValidationErrors> {
        let rho = self.densities.water;
        let mut estimated = vec![];
        let mut missing: Vec<(String, &'static str)> = vec![];
        let bow_angle = self.hull.bow_angle.or_else(|| {
            let points: Vec<(f64, f64)> =
                self.hull.waterline.iter().map(|p| (p[0], p[1])).collect();
            crate::level1::loads::bow_angle_from_waterline(&points, self.hull.beam)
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

    /// Every value finite and in its physical range; errors name the field.
    pub fn validate(&self) -> Result<(), ValidationErrors> {
        let mut c = Checker::new();
        if self.name.trim().is_empty() {
            c.fail("name", "must not be empty");
        }
        c.positive("froude_scale", self.froude_scale);
        c.at("densities", |c| {
            c.positive("water", self.densities.water);
            c.positive("air", self.densities.air);
        });
        c.at("hull", |c| self.hull.check(c));
        c.at("wind", |c| {
            c.non_negative("frontal_area", self.wind.frontal_area);
            c.non_negative("lateral_area", self.wind.lateral_area);
            c.within(
                "x_lateral",
                self.wind.x_lateral,
                -self.hull.loa,
                self.hull.loa,
            );
        });
        c.at("current", |c| {
            if let Some(a) = self.current.frontal_area {
                c.non_negative("frontal_area", a);
            }
            if let Some(a) = self.current.lateral_area {
                c.non_negative("lateral_area", a);
            }
        });
        self.check_thrusters(&mut c);
        self.check_power(&mut c);
        c.finish()
    }

    fn check_power(&self, c: &mut Checker) {
        let names: Vec<&str> = self.thrusters.iter().map(|t| t.name.as_str()).collect();
        let power = self.power.as_ref();
        if let Some(p) = power {
            c.at("power", |c| p.check(c, &names));
        }
        for (i, t) in self.thrusters.iter().enumerate() {
            for (k, s) in t.switchboards.iter().enumerate() {
                if power.and_then(|p| p.switchboard_index(s)).is_none() {
                    c.fail(
                        &format!("thrusters[{i}].switchboards[{k}]"),
                        format!("no switchboard named '{s}' in power.switchboards"),
                    );
                }
            }
        }
    }

    /// Each thruster's feeding switchboards as indices into `power.switchboards`.
    pub fn feeds(&self) -> Vec<Vec<usize>> {
        self.thrusters
            .iter()
            .map(|t| {
                t.switchboards
                    .iter()
                    .filter_map(|s| self.power.as_ref()?.switchboard_index(s))
                    .collect()
            })
            .collect()
    }

    fn check_thrusters(&self, c: &mut Checker) {
        if self.thrusters.is_empty() {
            c.fail("thrusters", "must list at least one thruster");
            return;
        }
        if self.thrusters.len() > MAX_THRUSTERS {
            c.fail(
                "thrusters",
                format!(
                    "at most {MAX_THRUSTERS} thrusters, got {}",
                    self.thrusters.len()
                ),
            );
        }
        for (i, t) in self.thrusters.iter().enumerate() {
            c.at("thrusters", |c| {
                c.at(&format!("[{i}]"), |c| t.check(c, self.hull.loa));
            });
            if self.thrusters[..i].iter().any(|o| o.name == t.name) {
                c.fail(
                    &format!("thrusters[{i}].name"),
                    format!("'{}' is used twice", t.name),
                );
            }
        }
        if !crate::allocation::is_fully_actuated(self) {
            c.fail(
                "thrusters",
                "cannot produce every combination of surge, sway and yaw (the thrust configuration matrix has rank < 3)",
            );
        }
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
    /// A speed-controlled electric drive (`electric_drive.rs`).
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
        use crate::hull_estimates as est;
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

    fn check(&self, c: &mut Checker) {
        for (name, v) in [
            ("loa", self.loa),
            ("lpp", self.lpp),
            ("beam", self.beam),
            ("draft", self.draft),
        ] {
            c.positive(name, v);
        }
        if self.lpp > self.loa {
            c.fail(
                "lpp",
                format!("must not exceed loa ({}), got {}", self.loa, self.lpp),
            );
        }
        self.check_dynamics(c);
        self.check_level1(c);
    }

    fn check_dynamics(&self, c: &mut Checker) {
        for (name, v) in [("mass", self.mass), ("izz", self.izz)] {
            if let Some(v) = v {
                c.positive(name, v);
            }
        }
        if let Some(x_g) = self.x_g {
            c.within("x_g", x_g, -self.lpp / 2.0, self.lpp / 2.0);
        }
        if let Some(a) = &self.added_mass {
            c.at("added_mass", |c| {
                c.non_negative("surge", a.surge);
                c.non_negative("sway", a.sway);
                c.non_negative("yaw", a.yaw);
                c.finite("sway_yaw", a.sway_yaw);
            });
        }
        if let Some(l) = &self.lift {
            c.at("lift", |c| {
                for (name, v) in [
                    ("x_vv", l.x_vv),
                    ("x_vr", l.x_vr),
                    ("y_uv", l.y_uv),
                    ("y_ur", l.y_ur),
                    ("n_uv", l.n_uv),
                    ("n_ur", l.n_ur),
                ] {
                    c.finite(name, v);
                }
            });
        }
        if let Some(cf) = &self.crossflow {
            c.at("crossflow", |c| cf.check(c));
        }
        if let Some(r) = &self.resistance {
            c.at("resistance", |c| {
                c.non_negative("linear", r.linear);
                c.non_negative("quadratic", r.quadratic);
            });
        }
        if let Some(cb) = self.block_coefficient {
            c.within("block_coefficient", cb, 0.3, 1.0);
        }
        // time-domain data without anything to take the mass from is a half-given model (a NaN
        // mass arrives as null through JSON): refused, where Level 1 data alone are accepted
        let dynamic = self.izz.is_some()
            || self.x_g.is_some()
            || self.added_mass.is_some()
            || self.lift.is_some()
            || self.crossflow.is_some()
            || self.resistance.is_some();
        if dynamic
            && self.mass.is_none()
            && self.displacement.is_none()
            && self.block_coefficient.is_none()
        {
            c.fail(
                "mass",
                "is required with the other time-domain data (or give displacement or block_coefficient)",
            );
        }
        if let Some(v) = self.displacement {
            c.positive_at_most("displacement", v, self.lpp * self.beam * self.draft);
        }
    }

    fn check_level1(&self, c: &mut Checker) {
        if let Some(los) = self.los {
            c.positive_at_most("los", los, 1.5 * self.loa);
        }
        if let Some(x) = self.x_los {
            c.within("x_los", x, -self.loa, self.loa);
        }
        if let Some(a) = self.bow_angle {
            c.within("bow_angle", a, 1e-3, std::f64::consts::FRAC_PI_2);
        }
        for (i, p) in self.waterline.iter().enumerate() {
            c.at("waterline", |c| {
                c.at(&format!("[{i}]"), |c| {
                    c.finite("x", p[0]);
                    c.non_negative("half_breadth", p[1]);
                });
            });
        }
        if let Some(a) = self.waterplane_area_aft {
            c.positive_at_most("waterplane_area_aft", a, self.lpp * self.beam);
        }
        if let Some(cw) = self.c_wl_aft {
            c.within("c_wl_aft", cw, 0.1, 2.0);
        }
        if self.waterplane_area_aft.is_some() && self.c_wl_aft.is_some() {
            c.fail("c_wl_aft", "give waterplane_area_aft or c_wl_aft, not both");
        }
        for (i, s) in self.skegs.iter().enumerate() {
            c.at("skegs", |c| {
                c.at(&format!("[{i}]"), |c| {
                    c.within("x", s.x, -self.loa, self.loa);
                    c.within("y", s.y, -self.beam, self.beam);
                });
            });
        }
    }
}

impl CrossFlow {
    fn check(&self, c: &mut Checker) {
        if !(1..=1000).contains(&self.strips) {
            c.fail(
                "strips",
                format!("must be between 1 and 1000, got {}", self.strips),
            );
        }
        if let Some(cd) = self.cd {
            c.positive("cd", cd);
        }
        if self.sections.len() == 1 {
            c.fail("sections", "needs at least two sections (or none)");
        }
        for (i, s) in self.sections.iter().enumerate() {
            c.at("sections", |c| {
                c.at(&format!("[{i}]"), |c| {
                    c.finite("x", s.x);
                    c.non_negative("beam", s.beam);
                    c.positive("draft", s.draft);
                });
            });
            if i > 0 && s.x <= self.sections[i - 1].x {
                c.fail(
                    &format!("sections[{i}].x"),
                    "sections must be in increasing x",
                );
            }
        }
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
        use crate::thruster_estimates as est;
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

    /// The Level 1 actuator type: as given, or the one `kind` implies.
    pub fn actuator_type(&self) -> crate::level1::ActuatorType {
        use crate::level1::ActuatorType;
        self.actuator_type.unwrap_or(match self.kind {
            ThrusterKind::Azimuth => ActuatorType::Azimuth,
            ThrusterKind::Tunnel => ActuatorType::Tunnel,
            ThrusterKind::ShaftLine => ActuatorType::ShaftLine,
        })
    }

    fn check(&self, c: &mut Checker, loa: f64) {
        if self.name.trim().is_empty() {
            c.fail("name", "must not be empty");
        }
        c.within("x", self.x, -loa, loa);
        c.within("y", self.y, -loa, loa);
        c.positive("diameter", self.diameter);
        if let Some(t) = self.max_thrust {
            c.positive("max_thrust", t);
        }
        c.positive("allocation_weight", self.allocation_weight);
        self.check_level1(c, loa);
        self.check_dynamics(c);
    }

    fn check_level1(&self, c: &mut Checker, loa: f64) {
        use crate::level1::ActuatorType;
        let kind_fits = matches!(
            (self.actuator_type(), self.kind),
            (
                ActuatorType::Azimuth | ActuatorType::Pod | ActuatorType::Cycloidal,
                ThrusterKind::Azimuth
            ) | (ActuatorType::Tunnel, ThrusterKind::Tunnel)
                | (ActuatorType::ShaftLine, ThrusterKind::ShaftLine)
        );
        if !kind_fits {
            c.fail(
                "type",
                format!(
                    "a {:?} thruster cannot have kind {:?} (azimuth, pod and cycloidal turn: kind azimuth; tunnel: tunnel; shaft_line: shaft_line)",
                    self.actuator_type(),
                    self.kind
                ),
            );
        }
        if let Some(p) = self.power_kw {
            c.positive("power_kw", p);
        }
        if self.max_thrust.is_none() && self.power_kw.is_none() {
            c.fail(
                "power_kw",
                "is required when max_thrust (the maker's thrust) is absent",
            );
        }
        if let Some(z) = self.z {
            c.within("z", z, -loa, loa);
        }
        if self.inlet.is_some() && self.kind != ThrusterKind::Tunnel {
            c.fail("inlet", "applies to tunnel thrusters only");
        }
        if let Some(r) = &self.rudder {
            if self.kind != ThrusterKind::ShaftLine {
                c.fail("rudder", "applies to shaft_line thrusters only");
            }
            c.at("rudder", |c| {
                c.positive("area", r.area);
                c.positive_at_most("max_angle_deg", r.max_angle_deg, 90.0);
            });
        }
        for (i, s) in self.switchboards.iter().enumerate() {
            if s.trim().is_empty() {
                c.fail(&format!("switchboards[{i}]"), "must not be empty");
            }
        }
    }

    fn check_dynamics(&self, c: &mut Checker) {
        if let Some(p) = &self.propeller {
            c.at("propeller", |c| c.positive("kt_scale", p.kt_scale));
            c.at("propeller", |c| match p.table {
                PropellerTable::Ka4_70Nozzle19A => match p.pitch_ratio {
                    Some(pd) => c.within("pitch_ratio", pd, 0.6, 1.4),
                    None => c.fail("pitch_ratio", "is required for table ka4-70-19a"),
                },
                PropellerTable::B4_70 => {
                    if p.pitch_ratio.is_some() {
                        c.fail(
                            "pitch_ratio",
                            "the b4-70 table is for P/D about 1.0 only; remove it",
                        );
                    }
                }
            });
        }
        if let Some(w) = self.wake_fraction
            && c.finite("wake_fraction", w)
            && !(0.0..1.0).contains(&w)
        {
            c.fail("wake_fraction", format!("must be in [0, 1), got {w}"));
        }
        if let Some(eta) = self.relative_rotative_efficiency {
            c.within("relative_rotative_efficiency", eta, 0.5, 1.5);
        }
        if let Some(g) = self.gear_ratio {
            c.positive("gear_ratio", g);
        }
        match (self.kind, self.slew_rate_deg_s) {
            (ThrusterKind::Azimuth, Some(rate)) => c.positive("slew_rate_deg_s", rate),
            (ThrusterKind::ShaftLine, Some(rate)) if self.rudder.is_some() => {
                c.positive("slew_rate_deg_s", rate)
            }
            (ThrusterKind::Tunnel | ThrusterKind::ShaftLine, Some(_)) => c.fail(
                "slew_rate_deg_s",
                "applies to azimuths and to the rudders of shaft lines only",
            ),
            _ => {}
        }
        if let Some(loss) = &self.tunnel_loss {
            if self.kind != ThrusterKind::Tunnel {
                c.fail("tunnel_loss", "applies to tunnel thrusters only");
            }
            c.at("tunnel_loss", |c| {
                c.within("min_ratio", loss.min_ratio, 0.0, 1.0);
                c.positive("at_speed_ratio", loss.at_speed_ratio);
            });
        }
        if let Some(m) = &self.motor {
            c.at("motor", |c| {
                for (name, v) in [
                    ("resistance", m.resistance),
                    ("inductance", m.inductance),
                    ("ke", m.ke),
                    ("inertia", m.inertia),
                    ("voltage_limit", m.voltage_limit),
                ] {
                    c.positive(name, v);
                }
            });
        }
        if let Some(t) = &self.transmission {
            c.at("transmission", |c| {
                c.within("eta_idle", t.eta_idle, 0.01, 1.0);
                c.within("eta_max", t.eta_max, 0.01, 1.0);
                if t.eta_idle > t.eta_max {
                    c.fail(
                        "eta_idle",
                        format!(
                            "must not exceed eta_max ({}), got {}",
                            t.eta_max, t.eta_idle
                        ),
                    );
                }
                c.positive("max_speed", t.max_speed);
            });
        }
        if let Some(d) = &self.drive {
            if self.motor.is_some() {
                c.fail(
                    "drive",
                    "give a DC motor (motor) or an electric drive (drive), not both",
                );
            }
            c.at("drive", |c| {
                for (name, v) in [
                    ("rated_speed", d.rated_speed),
                    ("torque_limit", d.torque_limit),
                    ("power_limit_kw", d.power_limit_kw),
                    ("ramp_time_s", d.ramp_time_s),
                    ("speed_time_constant_s", d.speed_time_constant_s),
                    ("torque_time_constant_s", d.torque_time_constant_s),
                    ("inertia", d.inertia),
                ] {
                    c.positive(name, v);
                }
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_tug_loads_and_validates() {
        let v = Vessel::builtin("tug-model").unwrap();
        assert_eq!(v.hull.loa, 0.97);
        assert_eq!(v.hull.beam, 0.30);
        let azimuths = v
            .thrusters
            .iter()
            .filter(|t| t.kind == ThrusterKind::Azimuth)
            .count();
        assert_eq!(azimuths, 2);
        assert_eq!(v.thrusters.len(), 3);
    }

    #[test]
    fn toml_round_trip_is_lossless() {
        let v = Vessel::builtin("tug-model").unwrap();
        let again = Vessel::from_toml_str(&v.to_toml_string()).unwrap();
        assert_eq!(v, again);
        let json = serde_json::to_string(&v).unwrap();
        assert_eq!(Vessel::from_json_str(&json).unwrap(), v);
    }
}
