//! DNV-ST-0111 Level 2 capability [PDF16 Sec.4]: Level 1's method, environment (Table 2-1),
//! thrust and failure cases with the vessel's own load coefficients and a dynamic factor per
//! load type (`environment::level2_loads`); the notation DP capability-L2(A, B, C, D).
//!
//! The standard asks ship-shaped hulls to report Level 1 beside Level 2, and loads computed
//! another way to be compared with Level 1's per heading at Level 1's B and D numbers: the
//! report carries both, and the two load sets at the sea of each of those numbers. Every
//! vessel dpcap models is ship-shaped (Level 1's formulas need a ship's Lpp, beam and bow
//! angle), so Level 1 is always beside it.

use serde::Serialize;

pub mod report;

use crate::base::validation::{FieldError, ValidationErrors};
use crate::capability::level1::capability::{
    DirectionMap, Level1Error, Level1Options, Level1Report, capability, level1_hull, level1_with,
};
use crate::environment::level1_loads::SeaState;
use crate::environment::level2_loads::LoadModel;
use crate::environment::table_2_1::table_2_1;
use crate::vessel::Vessel;
use crate::vessel::load_coefficients::DynamicFactors;

/// One load set, each (Fx N, Fy N, Mz N m) in the body frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct LoadSet {
    pub wind: [f64; 3],
    pub current: [f64; 3],
    pub waves: [f64; 3],
    /// Each times its factor, summed: what the thrust must balance.
    pub design: [f64; 3],
}

/// Level 1's and Level 2's loads per direction at the sea of one of Level 1's numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct LoadComparison {
    /// "B" (intact, all headings) or "D" (worst case single failure, all headings).
    pub number: String,
    pub dp_number: u8,
    pub wind_mps: f64,
    pub hs_m: f64,
    pub tp_s: f64,
    pub current_mps: f64,
    pub level1: Vec<LoadSet>,
    pub level2: Vec<LoadSet>,
}

/// The `dpcap level2` JSON.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level2Report {
    pub vessel: String,
    /// e.g. "DP capability-L2(10, 8, 7, 5)"
    pub notation: String,
    /// Where the coefficients come from, as the vessel file says.
    pub source: String,
    pub dynamic_factors: DynamicFactors,
    /// The loads taken from the vessel's tables; the others are Level 1's formulas.
    pub from_tables: Vec<String>,
    /// The capability with Level 2's loads.
    pub level2: Level1Report,
    /// Level 1 beside it (ship-shaped hulls).
    pub level1: Level1Report,
    /// Directions of the comparison's lists, deg (those of the capability).
    pub directions_deg: Vec<f64>,
    /// The loads per direction at Level 1's B and, where the vessel has failure cases, D.
    pub comparison: Vec<LoadComparison>,
}

/// The vessel's Level 2 capability, with Level 1's beside it.
pub fn level2_with(
    vessel: &Vessel,
    options: &Level1Options,
    map: &impl DirectionMap,
) -> Result<Level2Report, Level1Error> {
    let Some(tables) = &vessel.level2 else {
        return Err(Level1Error::Missing(ValidationErrors(vec![
            FieldError::new(
                "level2",
                "is required for Level 2: the vessel's load coefficients (wind, current, wave drift) and dynamic factors",
            ),
        ])));
    };
    let hull = level1_hull(vessel).map_err(Level1Error::Missing)?;
    let model = LoadModel::level2(hull, tables);
    let level2 = capability(vessel, options, model, 2, map)?;
    let level1 = level1_with(vessel, options, map)?;
    let level1_model = LoadModel::level1(hull, options.dynamic_factor);
    let mut comparison = vec![compare(
        "B",
        level1.numbers.b,
        vessel,
        [&level1_model, &model],
        &options.directions_deg,
    )];
    if let Some(d) = level1.numbers.d {
        comparison.push(compare(
            "D",
            d,
            vessel,
            [&level1_model, &model],
            &options.directions_deg,
        ));
    }
    let from_tables = [
        ("wind", tables.wind.is_some()),
        ("current", tables.current.is_some()),
        ("wave_drift", tables.wave_drift.is_some()),
    ]
    .into_iter()
    .filter(|(_, given)| *given)
    .map(|(name, _)| name.to_string())
    .collect();
    Ok(Level2Report {
        vessel: vessel.name.clone(),
        notation: level2.notation.clone(),
        source: tables.source.clone(),
        dynamic_factors: tables.dynamic_factors,
        from_tables,
        directions_deg: options.directions_deg.clone(),
        level2,
        level1,
        comparison,
    })
}

fn load_set(model: &LoadModel, sea: &SeaState, from: f64) -> LoadSet {
    let loads = model.loads(sea, from);
    LoadSet {
        wind: loads.wind,
        current: loads.current,
        waves: loads.waves,
        design: model.design(&loads),
    }
}

/// Both models' loads per direction at the sea of DP number `dp_number` (Table 2-1's row).
fn compare(
    number: &str,
    dp_number: u8,
    vessel: &Vessel,
    [level1, level2]: [&LoadModel; 2],
    directions_deg: &[f64],
) -> LoadComparison {
    let rows = table_2_1(vessel.froude_scale);
    let sea = rows
        .iter()
        .find(|r| r.dp_number == dp_number)
        .map_or(rows[0].sea, |r| r.sea);
    let sets = |model: &LoadModel| {
        directions_deg
            .iter()
            .map(|d| load_set(model, &sea, d.to_radians()))
            .collect()
    };
    LoadComparison {
        number: number.into(),
        dp_number,
        wind_mps: sea.wind_mps,
        hs_m: sea.hs_m,
        tp_s: sea.tp_s,
        current_mps: sea.current_mps,
        level1: sets(level1),
        level2: sets(level2),
    }
}

impl Level2Report {
    /// One row per direction: Level 2's DP number and limiting wind (m/s) intact, per group lost
    /// and in the worst case (with its group), then Level 1's intact number and wind beside.
    pub fn to_csv(&self) -> String {
        use crate::capability::static_capability::csv_field;
        let r = &self.level2;
        let mut head = vec![
            "direction_deg".to_string(),
            "intact_dp_number".into(),
            "intact_limit_wind_mps".into(),
        ];
        for f in &r.failures {
            head.push(csv_field(&format!("{}_dp_number", f.group)));
            head.push(csv_field(&format!("{}_limit_wind_mps", f.group)));
        }
        head.extend(
            [
                "worst_dp_number",
                "worst_limit_wind_mps",
                "worst_group",
                "level1_intact_dp_number",
                "level1_intact_limit_wind_mps",
            ]
            .map(String::from),
        );
        let mut out = head.join(",") + "\n";
        for (k, d) in r.directions_deg.iter().enumerate() {
            let mut row = vec![
                d.to_string(),
                r.intact.dp_number[k].to_string(),
                format!("{:.4}", r.intact.limit_wind_mps[k]),
            ];
            for f in &r.failures {
                row.push(f.dp_number[k].to_string());
                row.push(format!("{:.4}", f.limit_wind_mps[k]));
            }
            match &r.worst_case {
                Some(w) => row.extend([
                    w.dp_number[k].to_string(),
                    format!("{:.4}", w.limit_wind_mps[k]),
                    csv_field(&w.group[k]),
                ]),
                None => row.extend([String::new(), String::new(), String::new()]),
            }
            row.push(self.level1.intact.dp_number[k].to_string());
            row.push(format!("{:.4}", self.level1.intact.limit_wind_mps[k]));
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }
}
