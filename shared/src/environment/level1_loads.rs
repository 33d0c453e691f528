//! Level 1 environmental loads: wind [3.1.5.1], current [3.1.6.1] and mean wave drift [3.1.7.1]
//! of DNV-ST-0111 (2016); the 2021 edition ([3.5]-[3.7]) prints the same formulas, so one
//! implementation serves both editions.
//!
//! The standard writes the loads in its frame (y to port, yaw counter-clockwise); they are
//! computed there and returned in the crate's body frame (y to starboard): Y = -Y_dnv,
//! N = -N_dnv. The direction `from` (rad) is where the weather comes from, clockwise from the bow
//! (the same in both frames): from starboard (pi/2) pushes the vessel to port, Y < 0 here.
//! Wind, current and waves are collinear in Level 1 (Table 2-2).

use std::f64::consts::PI;

use crate::base::angle::folded;
use crate::base::validation::{FieldError, ValidationErrors};
use crate::vessel::Vessel;

/// The dynamic factor on the environmental loads in Level 1, DNV-ST-0111 [3.1.2.2] (2016) /
/// [3.2.2] (2021): 1.25. Thrust is not multiplied. (Defined with the vessel's Level 2 data, whose
/// default per load it is.)
pub use crate::vessel::load_coefficients::DYNAMIC_FACTOR;

/// Gravity, m/s^2. The standard uses g in the wave formula [3.1.7.1] without giving a value;
/// 9.81 is what the two public 2021 implementations (WB, VV) use.
pub const GRAVITY_DNV: f64 = 9.81;

/// Tp / Tz of the Pierson-Moskowitz spectrum with cos^2 spreading, [3.1.3.3] (2016) / [3.3.3]
/// (2021).
pub const TP_OVER_TZ: f64 = 1.4049;

/// The hull data of Table A-2 that the Level 1 loads use. Lengths in m from Lpp/2 (x forward),
/// areas in m^2, densities in kg/m^3.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Level1Hull {
    /// Length between perpendiculars, m.
    pub lpp: f64,
    /// Maximum breadth at the waterline, m.
    pub beam: f64,
    /// Summer load line draught, m.
    pub draft: f64,
    /// Length of the submerged hull, foremost to aftmost point, appendages included, m.
    pub los: f64,
    /// x of the middle of Los, m from Lpp/2 (negative aft).
    pub x_los: f64,
    /// Bow angle, rad (see [`bow_angle_from_waterline`]).
    pub bow_angle: f64,
    /// Waterplane area coefficient of the aft half (see [`c_wl_aft`]), -.
    pub c_wl_aft: f64,
    /// Frontal projected wind area above water, m^2.
    pub wind_frontal_area: f64,
    /// Lateral projected wind area above water, m^2.
    pub wind_lateral_area: f64,
    /// x of the centroid of the lateral wind area, m from Lpp/2.
    pub wind_x_lateral: f64,
    /// Lateral projected area under water, m^2.
    pub current_lateral_area: f64,
    /// x of the centroid of the lateral underwater area, m from Lpp/2.
    pub current_x_lateral: f64,
    /// 1.226 kg/m^3 in the standard.
    pub rho_air: f64,
    /// 1026 kg/m^3 in the standard.
    pub rho_water: f64,
}

/// One collinear Level 1 weather condition (a row of Table 2-1 or a point between rows).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SeaState {
    /// Mean wind speed at 10 m, m/s.
    pub wind_mps: f64,
    /// Current speed, m/s.
    pub current_mps: f64,
    /// Significant wave height, m.
    pub hs_m: f64,
    /// Peak period, s (0 = no waves).
    pub tp_s: f64,
}

/// The three environmental loads, each (X N, Y N, N N m) in the crate's body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads {
    pub wind: [f64; 3],
    pub current: [f64; 3],
    pub waves: [f64; 3],
}

impl Loads {
    /// Wind + current + waves, (N, N, N m).
    pub fn total(&self) -> [f64; 3] {
        std::array::from_fn(|k| self.wind[k] + self.current[k] + self.waves[k])
    }

    /// The total times [`DYNAMIC_FACTOR`]: what the effective thrust must balance, (N, N, N m).
    pub fn design(&self) -> [f64; 3] {
        self.design_with(DYNAMIC_FACTOR)
    }

    /// The total times another dynamic factor (a comparison, not the standard's load).
    pub fn design_with(&self, dynamic_factor: f64) -> [f64; 3] {
        self.total().map(|f| f * dynamic_factor)
    }
}

/// All three Level 1 loads for weather from `from` (rad, clockwise from the bow).
pub fn level1_loads(hull: &Level1Hull, sea: &SeaState, from: f64) -> Loads {
    Loads {
        wind: wind_load(hull, sea.wind_mps, from),
        current: current_load(hull, sea.current_mps, from),
        waves: wave_drift_load(hull, sea.hs_m, sea.tp_s, from),
    }
}

/// A load (Fx, Fy, Mz) of the DNV frame in the crate's frame.
fn to_body([fx, fy, mz]: [f64; 3]) -> [f64; 3] {
    [fx, -fy, -mz]
}

/// Wind load, DNV-ST-0111 [3.1.5.1] (2016 = 2021 [3.5]), for `speed` m/s from `from` rad:
/// the crate's one implementation of it, `wind::wind_load` (the seed paper's eq. 16).
/// Returns (N, N, N m), body frame.
pub fn wind_load(hull: &Level1Hull, speed: f64, from: f64) -> [f64; 3] {
    let model = crate::environment::wind::WindModel {
        rho_air: hull.rho_air,
        frontal_area: hull.wind_frontal_area,
        lateral_area: hull.wind_lateral_area,
        x_lateral: hull.wind_x_lateral,
        lpp: hull.lpp,
    };
    crate::environment::wind::wind_load(&model, speed, from.sin_cos())
}

/// Current load, DNV-ST-0111 [3.1.6.1] (2016 = 2021 [3.6]), for `speed` m/s from `from` rad:
/// `current::current_load` with the standard's X area B T (not the frontal underwater area).
/// Returns (N, N, N m), body frame.
pub fn current_load(hull: &Level1Hull, speed: f64, from: f64) -> [f64; 3] {
    let model = crate::environment::current::CurrentModel {
        rho_water: hull.rho_water,
        frontal_area: hull.beam * hull.draft,
        lateral_area: hull.current_lateral_area,
        x_lateral: hull.current_x_lateral,
        lpp: hull.lpp,
    };
    crate::environment::current::current_load(&model, speed, from.sin_cos())
}

/// f(T') of [3.1.7.1]: 1 below T' = 1, T'^-3 exp(1 - T'^-3) above.
pub fn period_function(t_rel: f64) -> f64 {
    if t_rel < 1.0 {
        1.0
    } else {
        let k = t_rel.powi(-3);
        k * (1.0 - k).exp()
    }
}

/// The surge shape function h = 0.09 h1 h2 of [3.1.7.1] (2016 = 2021 [3.7]) at the folded
/// direction `dir` (rad, [0, pi]): h1 = h1A + dir/pi (h1B - h1A), h1A = 0.8 bow_angle^0.45,
/// h1B = 0.7 C_WLaft^2, h2 = 0.05 + 0.95 atan(1.45 (dir - 1.75)).
///
/// Reading: the standard prints "C_WLaft in [0.85, 1.15]" next to h1B without saying what
/// applies outside; C_WLaft is clipped into that range (as WB and VV do).
pub fn wave_surge_shape(bow_angle: f64, c_wl_aft: f64, dir: f64) -> f64 {
    let (h1a, h1b) = surge_shape_ends(bow_angle, c_wl_aft);
    surge_shape_between(h1a, h1b, dir)
}

/// h1A and h1B of `wave_surge_shape`: the hull's, the same in every direction.
fn surge_shape_ends(bow_angle: f64, c_wl_aft: f64) -> (f64, f64) {
    let h1a = 0.8 * bow_angle.max(0.0).powf(0.45);
    let c = c_wl_aft.clamp(0.85, 1.15);
    (h1a, 0.7 * c * c)
}

/// `wave_surge_shape` from h1A and h1B.
fn surge_shape_between(h1a: f64, h1b: f64, dir: f64) -> f64 {
    let h1 = h1a + dir / PI * (h1b - h1a);
    let h2 = 0.05 + 0.95 * (1.45 * (dir - 1.75)).atan();
    0.09 * h1 * h2
}

/// Mean wave drift load, DNV-ST-0111 [3.1.7.1] (2016 = 2021 [3.7]), for waves of significant
/// height `hs` m and peak period `tp` s from `from` rad (Tz = Tp / 1.4049, g = 9.81):
/// Fx = q B h f(T'_surge), Fy = q Los (0.09 sin) f(T'_sway),
/// Mz = Fy (x_Los + (0.05 - 0.14 dir/pi) Los), q = rho_w g Hs^2 / 2,
/// T'_surge = Tz / (0.9 Lpp^0.33), T'_sway = Tz / (0.75 B^0.5).
/// Hs = 0 or Tp = 0 (no waves) gives zero. Returns (N, N, N m), body frame.
pub fn wave_drift_load(hull: &Level1Hull, hs: f64, tp: f64, from: f64) -> [f64; 3] {
    match WaveDriftSea::new(hull, hs, tp) {
        Some(sea) => sea.load(hull, from, from.sin_cos().0),
        None => [0.0; 3],
    }
}

/// What `wave_drift_load` takes from the sea and the hull alone, for a time domain that asks
/// for the load of one sea at every stage from a slowly turning heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveDriftSea {
    pub hs: f64,
    pub tp: f64,
    /// q B f(T'_surge) and q Los 0.09 f(T'_sway), N
    surge: f64,
    sway: f64,
    h1a: f64,
    h1b: f64,
}

impl WaveDriftSea {
    /// `None` without waves (Hs or Tp not positive).
    pub fn new(hull: &Level1Hull, hs: f64, tp: f64) -> Option<WaveDriftSea> {
        if hs <= 0.0 || tp <= 0.0 {
            return None;
        }
        let q = 0.5 * hull.rho_water * GRAVITY_DNV * hs * hs;
        let tz = tp / TP_OVER_TZ;
        let t_surge = tz / (0.9 * hull.lpp.powf(0.33));
        let t_sway = tz / (0.75 * hull.beam.sqrt());
        let (h1a, h1b) = surge_shape_ends(hull.bow_angle, hull.c_wl_aft);
        Some(WaveDriftSea {
            hs,
            tp,
            surge: q * hull.beam * period_function(t_surge),
            sway: q * hull.los * 0.09 * period_function(t_sway),
            h1a,
            h1b,
        })
    }

    /// The load (N, N, N m, body frame) of waves from `from` rad, whose sine is `sin_from`.
    pub fn load(&self, hull: &Level1Hull, from: f64, sin_from: f64) -> [f64; 3] {
        let dir = folded(from);
        let fx = self.surge * surge_shape_between(self.h1a, self.h1b, dir);
        let fy = self.sway * sin_from;
        let arm = hull.x_los + (0.05 - 0.14 * dir / PI) * hull.los;
        to_body([fx, fy, fy * arm])
    }
}

/// C_WLaft = A_WLaft / (Lpp/2 B) of [3.1.7.1]: `a_wl_aft` the waterplane area aft of Lpp/2 (m^2).
pub fn c_wl_aft(a_wl_aft: f64, lpp: f64, beam: f64) -> f64 {
    a_wl_aft / (0.5 * lpp * beam)
}

/// The bow angle of [3.1.7.1] / Figure 3-2 (rad): the angle between the x axis and the line from
/// the foremost point of the waterline (on the centreline) to the waterline point at half-breadth
/// B/4, atan((B/4) / (x_max - x_B/4)).
///
/// `points` are (x m, half-breadth m) of the waterline ahead of Lpp/2, in any order; x_B/4 is
/// interpolated linearly between the two points, walking aft from the foremost one, where the
/// half-breadth first reaches B/4. If the foremost point is already B/4 wide (a blunt bow) the
/// angle is pi/2. None if there are no points, B is not positive, or the waterline never
/// reaches B/4.
pub fn bow_angle_from_waterline(points: &[(f64, f64)], beam: f64) -> Option<f64> {
    let quarter = beam / 4.0;
    if quarter.is_nan()
        || quarter <= 0.0
        || points.iter().any(|p| !p.0.is_finite() || !p.1.is_finite())
    {
        return None;
    }
    let mut sorted = points.to_vec();
    sorted.sort_by(|a, b| b.0.total_cmp(&a.0)); // foremost first
    let x_max = sorted.first()?.0;
    let k = sorted.iter().position(|p| p.1 >= quarter)?;
    if k == 0 {
        return Some(PI / 2.0);
    }
    let (a, b) = (sorted[k - 1], sorted[k]);
    let x_b4 = a.0 + (quarter - a.1) / (b.1 - a.1) * (b.0 - a.0);
    let run = x_max - x_b4;
    Some(if run > 0.0 {
        quarter.atan2(run)
    } else {
        PI / 2.0
    })
}
/// The Level 1 hull data of a vessel, or the fields it lacks.
pub fn level1_hull(vessel: &Vessel) -> Result<Level1Hull, ValidationErrors> {
    let h = &vessel.hull;
    let mut missing = vec![];
    let mut need = |value: Option<f64>, field: &str, why: &str| {
        if value.is_none() {
            missing.push(FieldError::new(field, why));
        }
        value.unwrap_or(0.0)
    };
    let los = need(h.los, "hull.los", "is required for Level 1 (wave drift)");
    let x_los = need(
        h.x_los,
        "hull.x_los",
        "is required for Level 1 (wave drift)",
    );
    let waterline: Vec<(f64, f64)> = h.waterline.iter().map(|p| (p[0], p[1])).collect();
    let bow_angle = need(
        h.bow_angle
            .or_else(|| bow_angle_from_waterline(&waterline, h.beam)),
        "hull.bow_angle",
        "is required for Level 1 (give bow_angle, or a waterline that reaches B/4)",
    );
    let cw = need(
        h.c_wl_aft
            .or_else(|| h.waterplane_area_aft.map(|a| c_wl_aft(a, h.lpp, h.beam))),
        "hull.waterplane_area_aft",
        "is required for Level 1 (or give c_wl_aft)",
    );
    for (i, t) in vessel.thrusters.iter().enumerate() {
        if t.z.is_none() {
            missing.push(FieldError::new(
                format!("thrusters[{i}].z"),
                "is required for Level 1 (ventilation, skeg interaction)",
            ));
        }
    }
    if !missing.is_empty() {
        return Err(ValidationErrors(missing));
    }
    Ok(Level1Hull {
        lpp: h.lpp,
        beam: h.beam,
        draft: h.draft,
        los,
        x_los,
        bow_angle,
        c_wl_aft: cw,
        wind_frontal_area: vessel.wind.frontal_area,
        wind_lateral_area: vessel.wind.lateral_area,
        wind_x_lateral: vessel.wind.x_lateral,
        // the Level 1 defaults of the crate's current model: A_L = Lpp T
        current_lateral_area: vessel.current.lateral_area.unwrap_or(h.lpp * h.draft),
        current_x_lateral: vessel.current.x_lateral.unwrap_or(0.0),
        rho_air: vessel.densities.air,
        rho_water: vessel.densities.water,
    })
}
