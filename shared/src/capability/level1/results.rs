//! The Level 1 report's data, the contract of `dpcap level1 --format json` and of
//! `GET /api/v1/vessels/{name}/level1`: the options, the numbers and notation, per condition and
//! direction the DP number, the limiting wind and the state at the limit (loads, thrusters,
//! switchboards), and the thruster, hull and environment summaries the report prints.

use serde::{Deserialize, Serialize};

use crate::environment::level1_loads::DYNAMIC_FACTOR;
use crate::environment::table_2_1::Notation;
use crate::thrust::Edition;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Level1Options {
    pub edition: Edition,
    pub directions_deg: Vec<f64>,
    /// The factor on the environmental loads, the standard's dynamic allowance 1.25
    /// ([`DYNAMIC_FACTOR`]); 1 compares with a time-domain run in constant weather.
    pub dynamic_factor: f64,
}

/// The whole Level 1 result (the `dpcap level1` and `GET /api/v1/vessels/{name}/level1` JSON).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level1Report {
    pub vessel: String,
    pub edition: Edition,
    pub froude_scale: f64,
    /// Environmental directions (coming from, clockwise from the bow), deg.
    pub directions_deg: Vec<f64>,
    /// e.g. "DP capability-L1(9, 7, 5, 2)"
    pub notation: String,
    pub numbers: Numbers,
    pub intact: Case,
    /// One per redundancy group lost.
    pub failures: Vec<Failure>,
    /// The combined worst case: per direction the lowest failure case; null without
    /// redundancy groups.
    pub worst_case: Option<WorstCase>,
    pub thrusters: Vec<ThrusterSummary>,
    pub hull: HullSummary,
    /// Table 2-1 at the vessel's scale.
    pub environment: Vec<EnvironmentDoc>,
    /// Whether the vessel also has the time-domain data (it can be simulated).
    pub simulatable: bool,
    /// The factor the loads were taken with: the standard's 1.25 unless asked otherwise.
    #[serde(default = "standard_factor")]
    pub dynamic_factor: f64,
}

/// A, B, C, D of the notation (C, D null when NA).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Numbers {
    #[serde(rename = "A")]
    pub a: u8,
    #[serde(rename = "B")]
    pub b: u8,
    #[serde(rename = "C")]
    pub c: Option<u8>,
    #[serde(rename = "D")]
    pub d: Option<u8>,
}

/// One condition (intact, or a group lost) over all directions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Case {
    pub dp_number: Vec<u8>,
    pub limit_wind_mps: Vec<f64>,
    /// Per direction, at the limit (Tables ).
    pub details: Vec<DirectionDetail>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Failure {
    pub group: String,
    pub dp_number: Vec<u8>,
    pub limit_wind_mps: Vec<f64>,
    pub details: Vec<DirectionDetail>,
}

impl Failure {
    /// (group, DP number, limiting wind) per direction: what the combined worst case reads.
    pub fn curve(&self) -> (&str, &[u8], &[f64]) {
        (&self.group, &self.dp_number, &self.limit_wind_mps)
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct WorstCase {
    pub dp_number: Vec<u8>,
    pub limit_wind_mps: Vec<f64>,
    /// The redundancy group that decides each direction.
    pub group: Vec<String>,
}

/// What holds the vessel at the limit in one direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct DirectionDetail {
    pub direction_deg: f64,
    pub dp_number: u8,
    pub limit_wind_mps: f64,
    /// The weather at the limit (Table 2-1 interpolated).
    pub wind_mps: f64,
    pub current_mps: f64,
    pub hs_m: f64,
    pub tp_s: f64,
    /// Loads at the limit, (X N, Y N, N N m), body frame; `design` = 1.25 x their sum.
    pub wind_load: [f64; 3],
    pub current_load: [f64; 3],
    pub wave_load: [f64; 3],
    pub design_load: [f64; 3],
    /// What limits: thrusters at full utilisation, switchboards at their power.
    pub binding: Vec<String>,
    pub thrusters: Vec<ThrusterAtLimit>,
    pub switchboards: Vec<SwitchboardAtLimit>,
}

/// Table: one thruster at the limit (the allocation that holds the design load there,
/// `Configuration::allocation_at_limit`; least-effort where the last row holds with thrust to spare).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ThrusterAtLimit {
    pub name: String,
    pub alive: bool,
    /// Gross thrust over its largest in that direction, 0 to 1.
    pub utilisation: f64,
    /// Effective force, N.
    pub thrust_n: f64,
    /// Thrust direction, deg (0 ahead, 90 pushing to starboard).
    pub angle_deg: f64,
    /// beta_T in that direction (beta_misc, ventilation, skeg, dead flushing).
    pub loss_factor: f64,
    pub power_kw: f64,
}

/// Table A-10: one power pool (switchboards joined by closed bus-ties) at the limit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct SwitchboardAtLimit {
    pub name: String,
    pub power_kw: f64,
    /// kW for thrusters (generated less the 10 % reserve of electrical power)
    pub available_kw: f64,
    pub utilisation: f64,
}

/// Table per thruster.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ThrusterSummary {
    pub name: String,
    pub actuator_type: crate::vessel::ActuatorType,
    pub x: f64,
    pub y: f64,
    pub z: Option<f64>,
    pub diameter: f64,
    pub power_kw: Option<f64>,
    pub switchboards: Vec<String>,
    /// T_nom ahead, N (the maker's `max_thrust` when given).
    pub nominal_thrust_n: f64,
    pub nominal_thrust_astern_n: f64,
    /// T_nom x beta_misc, N.
    pub effective_thrust_n: f64,
    /// `max_thrust` given: the maker's figure, not the formula.
    pub from_maker: bool,
    /// Intact forbidden sectors of the thrust direction, [from, to] deg (clockwise from ahead,
    /// 90 = pushing to starboard).
    pub forbidden_sectors_deg: Vec<[f64; 2]>,
}

/// Table A-2 as used.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct HullSummary {
    pub loa: f64,
    pub lpp: f64,
    pub beam: f64,
    pub draft: f64,
    pub los: f64,
    pub x_los: f64,
    pub bow_angle_rad: f64,
    pub c_wl_aft: f64,
    pub skegs: Vec<[f64; 2]>,
    pub wind_frontal_area: f64,
    pub wind_lateral_area: f64,
    pub wind_x_lateral: f64,
    pub current_frontal_area: f64,
    pub current_lateral_area: f64,
    pub current_x_lateral: f64,
    pub rho_air: f64,
    pub rho_water: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct EnvironmentDoc {
    pub dp_number: u8,
    pub wind_mps: f64,
    pub hs_m: f64,
    pub tp_s: f64,
    pub current_mps: f64,
}

impl Default for Level1Options {
    fn default() -> Self {
        Level1Options {
            edition: Edition::default(),
            directions_deg: (0..36).map(|i| f64::from(i) * 10.0).collect(),
            dynamic_factor: DYNAMIC_FACTOR,
        }
    }
}

fn standard_factor() -> f64 {
    DYNAMIC_FACTOR
}

impl From<Notation> for Numbers {
    fn from(n: Notation) -> Numbers {
        Numbers {
            a: n.a,
            b: n.b,
            c: n.c,
            d: n.d,
        }
    }
}
