//! The vessel definition: a plain serde document (TOML file, or JSON through the API) holding every
//! parameter of the plant model, validated on load. All values SI unless the field name says
//! otherwise (`_deg`, `_deg_s`).
//!
//! Body frame (SNAME): x forward, y to starboard, z down, origin at midship (Lpp/2) on the centre
//! line. Angles are positive clockwise seen from above.

use serde::{Deserialize, Serialize};

use crate::base::validation::ValidationErrors;
use crate::vessel::{RudderSpec, Skeg};

/// The largest thruster count the plant's fixed-size state holds.
pub const MAX_THRUSTERS: usize = 8;

const TUG_MODEL_TOML: &str = include_str!("../../vessels/tug-model.toml");
const PSV_80_TOML: &str = include_str!("../../vessels/psv-80.toml");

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
    pub power: Option<crate::vessel::power::PowerSystem>,
    /// The vessel's tuned DP controller (eq. 18); absent: gains derived from its mass and the
    /// default closed-loop periods (`ControllerGains::from_bandwidth`). A scenario's own gains
    /// override both.
    #[serde(default)]
    pub controller: Option<ControllerGains>,
    /// How the time domain treats the thrusters (absent: `level1`).
    #[serde(default, skip_serializing_if = "ThrustModel::is_default")]
    pub thrust_model: ThrustModel,
    /// DNV-ST-0111 Level 2's vessel-specific load coefficients and dynamic factors (`dpcap
    /// level2`; site questions use its tables too); absent: Level 1's formulas only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level2: Option<crate::vessel::load_coefficients::Level2Loads>,
}

/// The time domain's thrust model.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum ThrustModel {
    /// DNV-ST-0111 Level 1's thrust sets (Level 3 [6.1.10.3]): the allocator keeps out of the
    /// forbidden sectors and within the switchboards' power (`allocation/tracking/`), and the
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
    // --- time domain: each value given overrides its estimate (`estimates/hull.rs`), which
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
    pub actuator_type: Option<crate::vessel::ActuatorType>,
    #[serde(default)]
    pub ducted: bool,
    #[serde(default)]
    pub pitch: crate::vessel::Pitch,
    #[serde(default)]
    pub permanent_magnet: bool,
    /// Rim-driven permanent-magnet actuator (2021 Table 3-4).
    #[serde(default)]
    pub rim_driven: bool,
    #[serde(default)]
    pub contra_rotating: bool,
    /// Tunnel inlet (Table 3-2), tunnel thrusters only.
    #[serde(default)]
    pub inlet: Option<crate::vessel::TunnelInlet>,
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
    // --- time domain: each value given overrides its estimate (`estimates/thruster.rs`) ---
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
    /// The speed-controlled electric drive of a full-scale thruster (`plant/electric_drive.rs`);
    /// absent (and no `motor`): estimated from the rated point.
    #[serde(default)]
    pub drive: Option<ElectricDriveSpec>,
    #[serde(default)]
    pub transmission: Option<Transmission>,
}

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
    /// thrust (`estimates::thruster::rated`); 1 = the table as published.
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

/// A speed-controlled electric drive (`plant/electric_drive.rs`), quantities at the motor shaft.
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

    /// The intact condition first, then one per redundancy group lost (only the intact one
    /// without a power system).
    pub fn conditions(&self) -> Vec<crate::vessel::power::Condition> {
        let names: Vec<&str> = self.thrusters.iter().map(|t| t.name.as_str()).collect();
        match &self.power {
            Some(p) => p.conditions(&names, &self.feeds()),
            None => vec![crate::vessel::power::Condition {
                group: None,
                thruster_alive: vec![true; names.len()],
                switchboard_alive: vec![],
            }],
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
}

impl Thruster {
    /// The Level 1 actuator type: as given, or the one `kind` implies.
    pub fn actuator_type(&self) -> crate::vessel::ActuatorType {
        use crate::vessel::ActuatorType;
        self.actuator_type.unwrap_or(match self.kind {
            ThrusterKind::Azimuth => ActuatorType::Azimuth,
            ThrusterKind::Tunnel => ActuatorType::Tunnel,
            ThrusterKind::ShaftLine => ActuatorType::ShaftLine,
        })
    }
}

/// Gains of eq. (18) per axis (surge, sway, yaw) and the controller's sample rate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct ControllerGains {
    pub kp: [f64; 3],
    /// s
    pub kd: [f64; 3],
    /// 1/s
    pub ki: [f64; 3],
    /// 1/s
    pub kaw: [f64; 3],
    /// Controller and allocator rate, Hz.
    #[serde(default = "default_rate")]
    pub rate_hz: f64,
    /// Reference model: the setpoint the PID sees moves toward a new one at most this fast, m/s.
    #[serde(default = "default_reference_speed")]
    pub reference_speed_mps: f64,
    /// ... and turns toward a new heading at most this fast, deg/s.
    #[serde(default = "default_reference_yaw_rate")]
    pub reference_yaw_rate_deg_s: f64,
}

fn default_rate() -> f64 {
    10.0
}

/// 0.02 m/s at 1:30 is 0.2 kn full scale, a usual DP move speed.
fn default_reference_speed() -> f64 {
    0.02
}

fn default_reference_yaw_rate() -> f64 {
    3.0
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
