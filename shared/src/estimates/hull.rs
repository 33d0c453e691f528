//! Time-domain hull data estimated from a design office's main data (Lpp, B, T, C_B or the
//! displacement, the bow angle, the underwater lateral area). Each estimate is one formula with
//! its source. Each is used only when the vessel file leaves that value out (`Vessel::time_domain`).
//! docs/model.md lists them with the values they give for psv-80.

use std::f64::consts::PI;

use crate::base::units::GRAVITY;
use crate::estimates::clarke::{self, MainParticulars};
use crate::vessel::{AddedMass, CrossFlow, Hull, LiftCoefficients, Resistance, Section};

/// Radius of gyration in yaw over Lpp: 0.25, the usual estimate for displacement ships
/// (e.g. Fossen 2011, Handbook of Marine Craft Hydrodynamics and Motion Control, section 7.1;
/// the tug file uses the same).
pub const YAW_GYRATION_OVER_LPP: f64 = 0.25;

/// Surge added mass over the mass: 0.08. Rules of thumb give 5 % to 10 % for ships; the 0.90 m
/// tug model of `data/published-3dof-vessels.csv` has 8.6 %.
pub const SURGE_ADDED_MASS_RATIO: f64 = 0.08;

/// Strips of the estimated cross-flow integration (as the tug's).
pub const CROSSFLOW_STRIPS: usize = 20;

/// Form factor (1 + k) on the ITTC-57 friction line: 1.2, a full-form displacement hull.
pub const FORM_FACTOR: f64 = 1.2;

/// Froude number Fn = U / sqrt(g Lpp) at which the quadratic resistance is fitted: 0.1. That is
/// 2.8 m/s (5.4 kn) for an 80 m ship, the top of the speeds a DP vessel meets holding station.
pub const RESISTANCE_FROUDE_NUMBER: f64 = 0.1;

/// Kinematic viscosity of water at 15 deg C, m^2/s (ITTC 2011: 1.19e-6 sea water, 1.14e-6 fresh).
pub fn kinematic_viscosity(rho_water: f64) -> f64 {
    if rho_water > 1010.0 { 1.19e-6 } else { 1.14e-6 }
}

/// C_B from what the file gives: `block_coefficient`, else the displacement (m^3), else the mass
/// over rho Lpp B T. None when none of the three is given.
pub fn block_coefficient(hull: &Hull, rho_water: f64) -> Option<f64> {
    let box_volume = hull.lpp * hull.beam * hull.draft;
    hull.block_coefficient
        .or(hull.displacement.map(|v| v / box_volume))
        .or(hull.mass.map(|m| m / (rho_water * box_volume)))
}

pub fn main_particulars(hull: &Hull, rho_water: f64, block_coefficient: f64) -> MainParticulars {
    MainParticulars {
        lpp: hull.lpp,
        beam: hull.beam,
        draft: hull.draft,
        block_coefficient,
        rho_water,
    }
}

/// Yaw inertia about the origin, kg m^2: m ((0.25 Lpp)^2 + x_G^2).
pub fn yaw_inertia(mass: f64, lpp: f64, x_g: f64) -> f64 {
    mass * ((YAW_GYRATION_OVER_LPP * lpp).powi(2) + x_g * x_g)
}

/// Added masses: surge 8 % of m; sway and yaw from Clarke et al. (1983) (`clarke::added_mass`);
/// no sway-yaw coupling (fore-aft symmetric distribution assumed).
pub fn added_mass(p: &MainParticulars, mass: f64) -> AddedMass {
    let (sway, yaw) = clarke::added_mass(p);
    AddedMass {
        surge: SURGE_ADDED_MASS_RATIO * mass,
        sway,
        yaw,
        sway_yaw: 0.0,
    }
}

/// Lift coefficients: Clarke et al. (1983) less the ideal-fluid parts (`clarke::lift`), and the
/// induced drag of a low-aspect-ratio wing x_vv = -(pi/2) T/L (as the tug's file).
pub fn lift(p: &MainParticulars, added: &AddedMass) -> LiftCoefficients {
    let (y_uv, y_ur, n_uv, n_ur) = clarke::lift(p, added.surge, added.sway);
    LiftCoefficients {
        x_vv: -PI / 2.0 * p.draft / p.lpp,
        x_vr: 0.0,
        y_uv,
        y_ur,
        n_uv,
        n_ur,
    }
}

/// The lateral drag coefficient of DNV-ST-0111 Level 1's current load ([3.1.6.1]: Y = q A_L 0.6
/// sin g, `environment/current.rs`). Hoerner's two-dimensional C_D of a PSV's sections (B/2T about 1.5) is
/// near 0.9 and gave the estimated psv-80 43 % more beam current load than Level 1.
pub const LEVEL1_CURRENT_CD: f64 = 0.6;

/// Cross-flow sections: the full beam from the aft perpendicular to the bow's shoulder, then a
/// waterline closing at the bow angle to the forward perpendicular (entrance length
/// (B/2) / tan(bow angle); no bow angle: a 30 deg bow). The draft is the hull's everywhere, scaled
/// so that the sections' lateral area equals the underwater lateral area `lateral_area` when the
/// file gives it (the skeg and other appendages enter through it). C_D is Level 1's current
/// coefficient (`LEVEL1_CURRENT_CD`), not Hoerner's per section: a vessel described by its
/// Level 1 data then feels the same beam current in the time domain as in Level 1.
pub fn crossflow(hull: &Hull, bow_angle: Option<f64>, lateral_area: Option<f64>) -> CrossFlow {
    let half = hull.lpp / 2.0;
    let angle = bow_angle.unwrap_or(PI / 6.0);
    let entrance = (hull.beam / 2.0 / angle.tan()).min(hull.lpp * 0.5);
    let draft = lateral_area.map_or(hull.draft, |a| a / hull.lpp);
    let section = |x: f64, beam: f64| Section { x, beam, draft };
    CrossFlow {
        strips: CROSSFLOW_STRIPS,
        cd: Some(LEVEL1_CURRENT_CD),
        sections: vec![
            section(-half, hull.beam),
            section(half - entrance, hull.beam),
            section(half, 0.0),
        ],
    }
}

/// Wetted surface, m^2: Denny-Mumford, S = 1.7 Lpp T + V / T.
pub fn wetted_surface(lpp: f64, draft: f64, volume: f64) -> f64 {
    1.7 * lpp * draft + volume / draft
}

/// ITTC-57 friction line C_F = 0.075 / (log10 Re - 2)^2.
pub fn ittc57(reynolds: f64) -> f64 {
    0.075 / (reynolds.log10() - 2.0).powi(2)
}

/// Calm-water resistance R = 1/2 rho S (1 + k) C_F u^2, with C_F at Fn = 0.1 (wave resistance is
/// negligible there); no linear term (viscous resistance of a full-scale hull is quadratic).
pub fn resistance(hull: &Hull, rho_water: f64, volume: f64) -> Resistance {
    let speed = RESISTANCE_FROUDE_NUMBER * (GRAVITY * hull.lpp).sqrt();
    let reynolds = speed * hull.lpp / kinematic_viscosity(rho_water);
    let surface = wetted_surface(hull.lpp, hull.draft, volume);
    Resistance {
        linear: 0.0,
        quadratic: 0.5 * rho_water * surface * FORM_FACTOR * ittc57(reynolds),
    }
}
