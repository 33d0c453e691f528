//! DNV-ST-0111 Level 2 loads [PDF16 Sec.4]: the loads of a vessel's own coefficient tables
//! (`vessel::load_coefficients`, whose module notes give the normalisation) in place of Level
//! 1's formulas, where given, and a dynamic factor per load type; Level 1's formulas as such
//! tables (`tabulate_level1`).

use crate::environment::level1_loads::{
    GRAVITY_DNV, Level1Hull, Loads, SeaState, current_load, wave_drift_load, wind_load,
};
use crate::vessel::load_coefficients::{
    CoefficientTable, DynamicFactors, Level2Loads, Reference, WaveDriftTable,
};

/// The load (N, N, N m) of flow `speed` m/s from beta rad, with density `rho` and the
/// references `defaults` (A_F, A_L, L) where the table gives none.
fn flow_load(
    t: &CoefficientTable,
    rho: f64,
    speed: f64,
    beta: f64,
    defaults: [f64; 3],
) -> [f64; 3] {
    let r = &t.reference;
    let a_f = r.frontal_area_m2.unwrap_or(defaults[0]);
    let a_l = r.lateral_area_m2.unwrap_or(defaults[1]);
    let l = r.length_m.unwrap_or(defaults[2]);
    let q = 0.5 * rho * speed * speed;
    let [cx, cy, cn] = t.at(beta);
    [q * a_f * cx, q * a_l * cy, q * a_l * l * cn]
}

/// How a load is computed: Level 1's formulas, or a vessel's Level 2 tables where it has them,
/// and the dynamic factor per type.
#[derive(Debug, Clone, Copy)]
pub struct LoadModel<'a> {
    pub hull: Level1Hull,
    pub tables: Option<&'a Level2Loads>,
    pub factors: DynamicFactors,
}

impl<'a> LoadModel<'a> {
    /// Level 1: the standard's formulas, one factor on all.
    pub fn level1(hull: Level1Hull, dynamic_factor: f64) -> Self {
        LoadModel {
            hull,
            tables: None,
            factors: DynamicFactors::all(dynamic_factor),
        }
    }

    /// Level 2: the vessel's tables and factors.
    pub fn level2(hull: Level1Hull, tables: &'a Level2Loads) -> Self {
        LoadModel {
            hull,
            tables: Some(tables),
            factors: tables.dynamic_factors,
        }
    }

    /// The vessel's tables (where given) with one factor on all: a site question's.
    pub fn with_tables(hull: Level1Hull, tables: Option<&'a Level2Loads>, factor: f64) -> Self {
        LoadModel {
            hull,
            tables,
            factors: DynamicFactors::all(factor),
        }
    }

    /// The wind load (N, N, N m, body frame) of `speed` m/s from beta rad.
    pub fn wind(&self, speed: f64, beta: f64) -> [f64; 3] {
        let h = &self.hull;
        match self.tables.and_then(|t| t.wind.as_ref()) {
            Some(t) => flow_load(
                t,
                h.rho_air,
                speed,
                beta,
                [h.wind_frontal_area, h.wind_lateral_area, h.lpp],
            ),
            None => wind_load(h, speed, beta),
        }
    }

    pub fn current(&self, speed: f64, beta: f64) -> [f64; 3] {
        let h = &self.hull;
        match self.tables.and_then(|t| t.current.as_ref()) {
            Some(t) => flow_load(
                t,
                h.rho_water,
                speed,
                beta,
                [h.beam * h.draft, h.current_lateral_area, h.lpp],
            ),
            None => current_load(h, speed, beta),
        }
    }

    pub fn waves(&self, hs: f64, tp: f64, beta: f64) -> [f64; 3] {
        let h = &self.hull;
        match self.tables.and_then(|t| t.wave_drift.as_ref()) {
            Some(t) if hs > 0.0 && tp > 0.0 => {
                let l = t.length_m.unwrap_or(h.lpp);
                let q = 0.5 * h.rho_water * GRAVITY_DNV * hs * hs;
                let [cx, cy, cn] = t.at(beta, tp);
                [q * l * cx, q * l * cy, q * l * l * cn]
            }
            Some(_) => [0.0; 3],
            None => wave_drift_load(h, hs, tp, beta),
        }
    }

    /// All three for collinear weather `sea` from beta rad.
    pub fn loads(&self, sea: &SeaState, beta: f64) -> Loads {
        Loads {
            wind: self.wind(sea.wind_mps, beta),
            current: self.current(sea.current_mps, beta),
            waves: self.waves(sea.hs_m, sea.tp_s, beta),
        }
    }

    /// What the effective thrust must balance: each load times its factor (N, N, N m).
    pub fn design(&self, loads: &Loads) -> [f64; 3] {
        let f = self.factors;
        std::array::from_fn(|k| {
            f.wind * loads.wind[k] + f.current * loads.current[k] + f.waves * loads.waves[k]
        })
    }
}

/// Level 1's own formulas as Level 2 tables: directions every `step_deg` over [0, 360), the
/// wave drift at `periods_s`. Level 2 fed these and 1.25 is Level 1 (at the tables' points).
pub fn tabulate_level1(hull: &Level1Hull, step_deg: f64, periods_s: &[f64]) -> Level2Loads {
    let directions_deg: Vec<f64> = (0..)
        .map(|k| f64::from(k) * step_deg)
        .take_while(|&d| d < 360.0 - 1e-9)
        .collect();
    let flow_table = |rho: f64, refs: [f64; 3], load: &dyn Fn(f64) -> [f64; 3]| {
        // the load of a unit speed over its normalisation
        let q = 0.5 * rho;
        let scale = [q * refs[0], q * refs[1], q * refs[1] * refs[2]];
        let c: Vec<[f64; 3]> = directions_deg
            .iter()
            .map(|d| {
                let f = load(d.to_radians());
                std::array::from_fn(|k| f[k] / scale[k])
            })
            .collect();
        CoefficientTable {
            reference: Reference::default(),
            directions_deg: directions_deg.clone(),
            cx: c.iter().map(|v| v[0]).collect(),
            cy: c.iter().map(|v| v[1]).collect(),
            cn: c.iter().map(|v| v[2]).collect(),
        }
    };
    let h = hull;
    let wind = flow_table(
        h.rho_air,
        [h.wind_frontal_area, h.wind_lateral_area, h.lpp],
        &|b| wind_load(h, 1.0, b),
    );
    let current = flow_table(
        h.rho_water,
        [h.beam * h.draft, h.current_lateral_area, h.lpp],
        &|b| current_load(h, 1.0, b),
    );
    let q = 0.5 * h.rho_water * GRAVITY_DNV;
    let drift: Vec<Vec<[f64; 3]>> = periods_s
        .iter()
        .map(|&tp| {
            directions_deg
                .iter()
                .map(|d| {
                    let f = wave_drift_load(h, 1.0, tp, d.to_radians());
                    [
                        f[0] / (q * h.lpp),
                        f[1] / (q * h.lpp),
                        f[2] / (q * h.lpp * h.lpp),
                    ]
                })
                .collect()
        })
        .collect();
    let part = |k: usize| -> Vec<Vec<f64>> {
        drift
            .iter()
            .map(|row| row.iter().map(|c| c[k]).collect())
            .collect()
    };
    Level2Loads {
        source: format!("DNV-ST-0111 Level 1's formulas tabulated every {step_deg} deg"),
        wind: Some(wind),
        current: Some(current),
        wave_drift: Some(WaveDriftTable {
            length_m: None,
            directions_deg: directions_deg.clone(),
            periods_s: periods_s.to_vec(),
            cx: part(0),
            cy: part(1),
            cn: part(2),
        }),
        dynamic_factors: DynamicFactors::default(),
    }
}
