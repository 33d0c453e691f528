//! Hull derivatives from main particulars: the regression of Clarke, Gedling & Hine (1983, "The
//! application of manoeuvring criteria in hull design using linear theory", Trans. RINA 125),
//! the source the tug's hand-derived coefficients cite (shared/vessels/tug-model.toml), in the
//! form this crate's hull model takes them (`vessel/definition.rs`: added masses in kg, kg m^2; Oltmann &
//! Sharma lift coefficients on 1/2 rho Lpp T with the yaw rate as r Lpp, less the ideal-fluid
//! parts the model already has).
//!
//! Clarke's prime derivatives, each over pi (T/L)^2:
//! -Y'_v = 1 + 0.40 C_B B/T,        -Y'_r = -1/2 + 2.2 B/L - 0.080 B/T,
//! -N'_v = 1/2 + 2.4 T/L,           -N'_r = 1/4 + 0.039 B/T - 0.56 B/L,
//! -Y'_vdot = 1 + 0.16 C_B B/T - 5.1 (B/L)^2,
//! -N'_rdot = 1/12 + 0.017 C_B B/T - 0.33 B/L,
//! forces on 1/2 rho L^2 U (velocities) and 1/2 rho L^3 (accelerations), moments with one more L.
//! This is the first piece of the time-domain estimates of the Level 3 issue; the vessel file does
//! not use it yet.

use std::f64::consts::PI;

/// Main particulars the regression needs (m, kg/m^3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MainParticulars {
    pub lpp: f64,
    pub beam: f64,
    pub draft: f64,
    pub block_coefficient: f64,
    pub rho_water: f64,
}

/// Clarke's linear derivatives, prime (non-dimensional) as printed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClarkeDerivatives {
    pub y_v: f64,
    pub y_r: f64,
    pub n_v: f64,
    pub n_r: f64,
    pub y_vdot: f64,
    pub n_rdot: f64,
}

/// The regression at these particulars.
pub fn derivatives(p: &MainParticulars) -> ClarkeDerivatives {
    let (b_l, b_t, t_l) = (p.beam / p.lpp, p.beam / p.draft, p.draft / p.lpp);
    let k = PI * t_l * t_l;
    let cb = p.block_coefficient;
    ClarkeDerivatives {
        y_v: -k * (1.0 + 0.40 * cb * b_t),
        y_r: -k * (-0.5 + 2.2 * b_l - 0.080 * b_t),
        n_v: -k * (0.5 + 2.4 * t_l),
        n_r: -k * (0.25 + 0.039 * b_t - 0.56 * b_l),
        y_vdot: -k * (1.0 + 0.16 * cb * b_t - 5.1 * b_l * b_l),
        n_rdot: -k * (1.0 / 12.0 + 0.017 * cb * b_t - 0.33 * b_l),
    }
}

/// Displacement mass rho C_B Lpp B T, kg.
pub fn displacement_mass(p: &MainParticulars) -> f64 {
    p.rho_water * p.block_coefficient * p.lpp * p.beam * p.draft
}

/// Sway added mass -Y_vdot (kg) and yaw added moment of inertia -N_rdot (kg m^2).
pub fn added_mass(p: &MainParticulars) -> (f64, f64) {
    let d = derivatives(p);
    let half_rho = 0.5 * p.rho_water;
    (
        -d.y_vdot * half_rho * p.lpp.powi(3),
        -d.n_rdot * half_rho * p.lpp.powi(5),
    )
}

/// The hull model's lift coefficients (`vessel::LiftCoefficients`: y_uv, y_ur, n_uv, n_ur on
/// 1/2 rho L T, yaw rate as r L) from Clarke's, less the ideal-fluid parts the model adds itself:
/// -a11 u r in sway and the Munk moment (a11 - a22) u v in yaw. `a11`, `a22`: surge and sway added
/// masses, kg. Returns (y_uv, y_ur, n_uv, n_ur).
pub fn lift(p: &MainParticulars, a11: f64, a22: f64) -> (f64, f64, f64, f64) {
    let d = derivatives(p);
    let l_over_t = p.lpp / p.draft;
    // mass on 1/2 rho L^2 T: the unit of an ideal-fluid u r or u v term in these coefficients
    let unit = 0.5 * p.rho_water * p.lpp * p.lpp * p.draft;
    let y_ur = d.y_r * l_over_t + a11 / unit;
    let n_uv = d.n_v * l_over_t - (a11 - a22) / unit;
    (d.y_v * l_over_t, y_ur, n_uv, d.n_r * l_over_t)
}
