//! DNV-ST-0111 Level 1: the standard's quasi-static DP capability for a vessel described by the
//! data a design office has (main dimensions, projected areas, thruster types, diameters and
//! powers, switchboards and redundancy groups).
//!
//! Frames: everything here takes and returns the crate's body frame (x forward, y to starboard,
//! angles clockwise seen from above, thrust angle 0 = pushing forward, +90 deg = pushing to
//! starboard). The standard's frame has y to port and angles counter-clockwise; the formulas that
//! are printed in it mirror y and negate angles at their entry and exit, and say so.
//! Environmental directions are where the weather comes from, clockwise from the bow (the same in
//! both frames: 0 = head, 90 deg = from starboard).

pub mod angle;
pub mod capability;
pub mod environment_table;
pub mod interaction;
pub mod loads;
pub mod nominal_thrust;
pub mod report;
pub mod rudder;
pub mod thruster_sets;
pub mod ventilation;

use serde::{Deserialize, Serialize};

/// Which text of DNV-ST-0111 a computation follows where the editions differ (cycloidal eta1,
/// permanent-magnet eta_M, ventilation, skeg interaction, the total thrust loss).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub enum Edition {
    /// DNVGL-ST-0111, July 2016.
    #[serde(rename = "2016")]
    Dnv2016,
    /// DNV-ST-0111, December 2021 (the default).
    #[default]
    #[serde(rename = "2021")]
    Dnv2021,
}

impl Edition {
    pub fn as_str(self) -> &'static str {
        match self {
            Edition::Dnv2016 => "2016",
            Edition::Dnv2021 => "2021",
        }
    }
}

impl std::str::FromStr for Edition {
    type Err = String;
    fn from_str(s: &str) -> Result<Edition, String> {
        match s {
            "2016" => Ok(Edition::Dnv2016),
            "2021" => Ok(Edition::Dnv2021),
            other => Err(format!("must be 2016 or 2021, got '{other}'")),
        }
    }
}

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
