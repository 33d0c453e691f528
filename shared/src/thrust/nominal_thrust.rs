//! Nominal thrust of a Level 1 actuator, DNV-ST-0111 [3.1.9.1]-[3.1.9.2] (2016) /
//! [3.9.1]-[3.9.2] (2021), with Tables 3-1 (eta1), 3-2 and 3-3 (eta2) and 3-4 (eta_M):
//! T_nom = eta1 eta2 (D P)^(2/3) N, P = P_B eta_M in kW, D in m.

use crate::thrust::Edition;
use crate::vessel::{ActuatorType, Pitch, TunnelInlet};

/// The fixed thrust loss for in-line and cross-flow losses, fouling, anodes and ice,
/// [3.1.9.3] (2016) / [3.9.3] (2021): T_eff = T_nom beta_misc (times the other losses).
pub const BETA_MISC: f64 = 0.9;

/// The Table A-3 data of one actuator that its nominal thrust needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorSpec {
    pub kind: ActuatorType,
    /// In a nozzle (azimuths, pods, shaft lines; ignored for tunnels and cycloidals).
    pub ducted: bool,
    pub pitch: Pitch,
    pub permanent_magnet: bool,
    pub rim_driven: bool,
    pub contra_rotating: bool,
    /// Tunnels only.
    pub inlet: TunnelInlet,
    /// m: the blade-tip circle for PM tunnels, the largest propeller of a contra-rotating unit,
    /// sqrt(blade length x pivot circle diameter) for cycloidals ([3.1.9.2]).
    pub diameter: f64,
    /// P_B, the MCR brake power available in DP, kW.
    pub power_kw: f64,
}

/// eta1 of Table 3-1 (N / (m kW)^(2/3)). Cycloidal: 850 in 2016, 900 in 2021 (the 2021 figure
/// is transcribed by one public implementation only). Reading: a ducted unit is 1200 whether or
/// not it is contra-rotating (the table's ducted row has no exception).
pub fn eta1(spec: &ActuatorSpec, edition: Edition) -> f64 {
    match spec.kind {
        ActuatorType::Tunnel => 900.0,
        ActuatorType::Cycloidal => match edition {
            Edition::Dnv2016 => 850.0,
            Edition::Dnv2021 => 900.0,
        },
        ActuatorType::Azimuth | ActuatorType::Pod | ActuatorType::ShaftLine => {
            if spec.ducted {
                1200.0
            } else if spec.contra_rotating {
                950.0
            } else {
                800.0
            }
        }
    }
}

/// eta2 of Tables 3-2 (tunnels) and 3-3 (the others), `reverse` = thrust against the design
/// direction (astern). Tunnels: Table 3-2 by inlet shape in both directions (a tunnel is used
/// both ways; Table 3-3's reverse factors are for the other actuators). Cycloidals: 1.0 (not
/// reversed, they turn the thrust instead).
pub fn eta2(spec: &ActuatorSpec, reverse: bool) -> f64 {
    match spec.kind {
        ActuatorType::Tunnel => match spec.inlet {
            TunnelInlet::Broken => 1.0,
            TunnelInlet::Rounded => 1.07,
            TunnelInlet::Other => 0.93,
        },
        ActuatorType::Cycloidal => 1.0,
        _ if !reverse => 1.0,
        _ => match (spec.pitch, spec.ducted) {
            (Pitch::Fpp, false) => 0.9,
            (Pitch::Fpp, true) => 0.7,
            (Pitch::Cpp, false) => 0.65,
            (Pitch::Cpp, true) => 0.5,
        },
    }
}

/// eta_M of Table 3-4. 2016: permanent-magnet actuators 1.0 (their rated power is taken at the
/// propeller shaft). 2021 (one public transcription): PM cycloidal 0.97, rim-driven PM 0.995.
///
/// Reading for 2021: the 2016 row "permanent magnet actuators 1.0" is replaced by "rim-driven PM
/// actuators 0.995", so a PM actuator that is neither cycloidal nor rim-driven (e.g. a PM motor in
/// a pod) takes its type's row; so does a rim-driven unit not flagged permanent-magnet.
pub fn eta_m(spec: &ActuatorSpec, edition: Edition) -> f64 {
    let by_type = match spec.kind {
        ActuatorType::Cycloidal => 0.91,
        ActuatorType::Tunnel | ActuatorType::Azimuth => 0.93,
        ActuatorType::ShaftLine => 0.97,
        ActuatorType::Pod => 0.98,
    };
    if !spec.permanent_magnet {
        return by_type;
    }
    match edition {
        Edition::Dnv2016 => 1.0,
        Edition::Dnv2021 if spec.kind == ActuatorType::Cycloidal => 0.97,
        Edition::Dnv2021 if spec.rim_driven => 0.995,
        Edition::Dnv2021 => by_type,
    }
}

/// Nominal thrust, N, [3.1.9.2] (2016) / [3.9.2] (2021): eta1 eta2 (D P)^(2/3) with
/// P = P_B eta_M in kW. A non-positive diameter or power gives 0.
pub fn nominal_thrust(spec: &ActuatorSpec, edition: Edition, reverse: bool) -> f64 {
    let p_kw = spec.power_kw * eta_m(spec, edition);
    let dp = spec.diameter * p_kw;
    if dp.is_nan() || dp <= 0.0 || spec.diameter <= 0.0 {
        return 0.0;
    }
    eta1(spec, edition) * eta2(spec, reverse) * dp.powf(2.0 / 3.0)
}
