//! The thruster's description for DNV-ST-0111's tables: its actuator type (Table 3-1), pitch,
//! tunnel inlet (Table 3-2), a rudder behind it (Table 3-5) and the skeg near it (the
//! interaction of [3.1.7]). Plain data, read from the vessel file.

use serde::{Deserialize, Serialize};

/// Actuator type of Table A-3 (Table 3-1 rows).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum ActuatorType {
    Azimuth,
    Pod,
    ShaftLine,
    Tunnel,
    Cycloidal,
}

/// Fixed- or controllable-pitch propeller (Table 3-3, reversed thrust).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum Pitch {
    #[default]
    Fpp,
    Cpp,
}

/// Tunnel inlet shape (Table 3-2): broken (alpha in [20, 50] deg, b > 0.1 D), rounded
/// (r > 0.05 D), anything else.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum TunnelInlet {
    Broken,
    Rounded,
    #[default]
    Other,
}

/// Rudder profile of Table 3-5 (its k1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum RudderProfile {
    NacaGoettingen,
    Hollow,
    FlatSided,
    FishTail,
    Flap,
    Nozzle,
    Mixed,
}

/// The aftmost point of a skeg or gondola (Table A-2), body frame, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Skeg {
    pub x: f64,
    pub y: f64,
}

/// Table A-4 rudder data.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct RudderSpec {
    pub profile: RudderProfile,
    /// A_r: the movable rudder area directly behind the propeller, with the chord counted at most
    /// 1.0 D (the user gives it so), m^2.
    pub area: f64,
    /// The rudder's maximum angle, deg (the formulas use at most 30).
    pub max_angle_deg: f64,
    /// Behind a fixed nozzle (k2 = 1.15, Table 3-6).
    #[serde(default)]
    pub behind_fixed_nozzle: bool,
}
