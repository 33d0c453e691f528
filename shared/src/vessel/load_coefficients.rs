//! A vessel's own load coefficients for DNV-ST-0111 Level 2 [PDF16 Sec.4] (model tests, CFD),
//! as its file gives them: wind, current and wave-drift tables against the relative direction
//! (and the peak period), their references, and a dynamic factor per load type. The loads they
//! make are `environment::level2_loads`'s.
//!
//! Normalisation (every coefficient in the crate's body frame: Fx forward, Fy to starboard, Mz
//! bow to starboard, for weather coming FROM beta, clockwise from the bow):
//! - wind: Fx = q A_F Cx(beta), Fy = q A_L Cy(beta), Mz = q A_L L Cn(beta), q = rho_air V^2 / 2,
//!   V the 1-hour mean wind at 10 m;
//! - current: the same with rho_water and the current's areas;
//! - wave drift: Fx = q L Cx(beta, Tp), Fy = q L Cy(beta, Tp), Mz = q L^2 Cn(beta, Tp),
//!   q = rho_water g Hs^2 / 2 (the drift force grows with Hs^2; its shape with Tp is the table's).
//!
//! The references default to Level 1's: the wind areas A_F and A_L, B T and the underwater
//! lateral area for the current, and Lpp. Directions are given over [0, 360), or over
//! [0, 180] for a port-starboard symmetric hull (the other side mirrored: Cx(-beta) = Cx(beta),
//! Cy(-beta) = -Cy(beta), Cn(-beta) = -Cn(beta)); between points linearly, round the circle.
//! Periods linearly, held beyond the first and the last.

use serde::{Deserialize, Serialize};

use crate::base::validation::{Checker, ValidationErrors};

/// The dynamic factor on the environmental loads in Level 1, DNV-ST-0111 [3.1.2.2] (2016) /
/// [3.2.2] (2021), and Level 2's default for each load. Thrust is not multiplied.
pub const DYNAMIC_FACTOR: f64 = 1.25;

/// A vessel's Level 2 load data: where a table is given it replaces Level 1's formula.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Level2Loads {
    /// Where the coefficients come from (model tests, CFD, a report): named in every result.
    pub source: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind: Option<CoefficientTable>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub current: Option<CoefficientTable>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wave_drift: Option<WaveDriftTable>,
    /// The factor on each load type (the standard lets Level 2 choose them); 1.25 each by
    /// default, Level 1's.
    #[serde(default)]
    pub dynamic_factors: DynamicFactors,
}

/// The dynamic factor per load type.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields, default)]
pub struct DynamicFactors {
    pub wind: f64,
    pub current: f64,
    pub waves: f64,
}

impl Default for DynamicFactors {
    fn default() -> Self {
        DynamicFactors::all(DYNAMIC_FACTOR)
    }
}

impl DynamicFactors {
    pub fn all(f: f64) -> Self {
        DynamicFactors {
            wind: f,
            current: f,
            waves: f,
        }
    }
}

/// Reference area and length of a wind or current table (absent: Level 1's).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Reference {
    /// For Fx, m^2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frontal_area_m2: Option<f64>,
    /// For Fy and Mz, m^2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral_area_m2: Option<f64>,
    /// For Mz, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
}

/// Wind or current coefficients against the relative direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct CoefficientTable {
    #[serde(default)]
    pub reference: Reference,
    /// Where the flow comes from, deg clockwise from the bow, rising: over [0, 360), or [0, 180]
    /// (from 0 to 180, mirrored).
    pub directions_deg: Vec<f64>,
    pub cx: Vec<f64>,
    pub cy: Vec<f64>,
    pub cn: Vec<f64>,
}

/// Wave-drift coefficients against the relative direction (columns) and the peak period (rows).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct WaveDriftTable {
    /// L, m (absent: Lpp).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    pub directions_deg: Vec<f64>,
    /// Peak periods, s, rising.
    pub periods_s: Vec<f64>,
    /// Per period, per direction.
    pub cx: Vec<Vec<f64>>,
    pub cy: Vec<Vec<f64>>,
    pub cn: Vec<Vec<f64>>,
}

/// The factor of a coefficient on the mirrored side: Cx keeps its sign, Cy and Cn change it.
const MIRROR: [f64; 3] = [1.0, -1.0, -1.0];

/// Where `beta` (rad) falls in `directions_deg`: the two neighbours, the weight of the second,
/// and the sign that mirrors a half table.
fn bracket(directions_deg: &[f64], beta: f64) -> (usize, usize, f64, [f64; 3]) {
    let mut deg = beta.to_degrees().rem_euclid(360.0);
    let n = directions_deg.len();
    let half = directions_deg[n - 1] <= 180.0;
    let mut sign = [1.0; 3];
    if half && deg > 180.0 {
        deg = 360.0 - deg;
        sign = MIRROR;
    }
    let k = directions_deg.partition_point(|&d| d <= deg);
    let (lo, hi, span_lo, span_hi) = match k {
        // before the first point: from the last one round the circle (a full table)
        0 => (n - 1, 0, directions_deg[n - 1] - 360.0, directions_deg[0]),
        k if k == n => (n - 1, 0, directions_deg[n - 1], directions_deg[0] + 360.0),
        k => (k - 1, k, directions_deg[k - 1], directions_deg[k]),
    };
    let t = if span_hi > span_lo {
        (deg - span_lo) / (span_hi - span_lo)
    } else {
        0.0
    };
    (lo, hi, t.clamp(0.0, 1.0), sign)
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + t * (b - a)
}

impl CoefficientTable {
    /// (Cx, Cy, Cn) at beta rad.
    pub fn at(&self, beta: f64) -> [f64; 3] {
        let (lo, hi, t, sign) = bracket(&self.directions_deg, beta);
        let c = [&self.cx, &self.cy, &self.cn];
        std::array::from_fn(|k| sign[k] * lerp(c[k][lo], c[k][hi], t))
    }
}

impl WaveDriftTable {
    /// (Cx, Cy, Cn) at beta rad and peak period `tp` s.
    pub fn at(&self, beta: f64, tp: f64) -> [f64; 3] {
        let (lo, hi, t, sign) = bracket(&self.directions_deg, beta);
        let p = &self.periods_s;
        let k = p.partition_point(|&x| x <= tp);
        let (r0, r1, u) = match k {
            0 => (0, 0, 0.0),
            k if k == p.len() => (k - 1, k - 1, 0.0),
            k => (k - 1, k, (tp - p[k - 1]) / (p[k] - p[k - 1])),
        };
        let c = [&self.cx, &self.cy, &self.cn];
        std::array::from_fn(|m| {
            let row = |r: usize| lerp(c[m][r][lo], c[m][r][hi], t);
            sign[m] * lerp(row(r0), row(r1), u)
        })
    }
}

fn check_directions(c: &mut Checker, d: &[f64]) {
    let field = "directions_deg";
    if d.len() < 2 {
        return c.fail(field, "needs at least 2 directions");
    }
    if d.iter()
        .any(|x| !(x.is_finite() && (0.0..360.0).contains(x)))
        || d.windows(2).any(|w| w[1] <= w[0])
    {
        return c.fail(field, "must rise strictly within [0, 360)");
    }
    if d[d.len() - 1] <= 180.0 && (d[0] != 0.0 || d[d.len() - 1] != 180.0) {
        c.fail(
            field,
            "a half table (mirrored) must run from 0 to 180; a full one past 180",
        );
    }
}

/// `values` has one finite value per direction.
fn check_values(c: &mut Checker, field: &str, values: &[f64], n: usize) {
    if values.len() != n {
        c.fail(
            field,
            format!("has {} values for {n} directions", values.len()),
        );
    } else if let Some(k) = values.iter().position(|v| !v.is_finite()) {
        c.fail(&format!("{field}[{k}]"), "must be a finite number");
    }
}

fn check_optional_positive(c: &mut Checker, field: &str, v: Option<f64>) {
    if let Some(v) = v {
        c.positive(field, v);
    }
}

impl CoefficientTable {
    fn check(&self, c: &mut Checker) {
        check_directions(c, &self.directions_deg);
        let n = self.directions_deg.len();
        for (k, v) in [("cx", &self.cx), ("cy", &self.cy), ("cn", &self.cn)] {
            check_values(c, k, v, n);
        }
        let r = &self.reference;
        c.at("reference", |c| {
            check_optional_positive(c, "frontal_area_m2", r.frontal_area_m2);
            check_optional_positive(c, "lateral_area_m2", r.lateral_area_m2);
            check_optional_positive(c, "length_m", r.length_m);
        });
    }
}

impl WaveDriftTable {
    fn check(&self, c: &mut Checker) {
        check_directions(c, &self.directions_deg);
        check_optional_positive(c, "length_m", self.length_m);
        let p = &self.periods_s;
        if p.is_empty()
            || p.iter().any(|x| !(x.is_finite() && *x > 0.0))
            || p.windows(2).any(|w| w[1] <= w[0])
        {
            c.fail(
                "periods_s",
                "must be positive periods, rising (at least one)",
            );
        }
        let n = self.directions_deg.len();
        for (k, rows) in [("cx", &self.cx), ("cy", &self.cy), ("cn", &self.cn)] {
            if rows.len() != p.len() {
                c.fail(
                    k,
                    format!("has {} rows for {} periods", rows.len(), p.len()),
                );
                continue;
            }
            for (r, row) in rows.iter().enumerate() {
                check_values(c, &format!("{k}[{r}]"), row, n);
            }
        }
    }
}

impl Level2Loads {
    /// Every table consistent and finite, every reference and factor positive.
    pub fn check(&self, c: &mut Checker) {
        if self.source.trim().is_empty() {
            c.fail("source", "must say where the coefficients come from");
        }
        if let Some(t) = &self.wind {
            c.at("wind", |c| t.check(c));
        }
        if let Some(t) = &self.current {
            c.at("current", |c| t.check(c));
        }
        if let Some(t) = &self.wave_drift {
            c.at("wave_drift", |c| t.check(c));
        }
        let d = self.dynamic_factors;
        c.at("dynamic_factors", |c| {
            c.positive("wind", d.wind);
            c.positive("current", d.current);
            c.positive("waves", d.waves);
        });
    }

    /// The errors of [`Level2Loads::check`], named under `level2`.
    pub fn validate(&self) -> Result<(), ValidationErrors> {
        let mut c = Checker::new();
        c.at("level2", |c| self.check(c));
        c.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(directions_deg: Vec<f64>, cy: Vec<f64>) -> CoefficientTable {
        let n = directions_deg.len();
        CoefficientTable {
            reference: Reference::default(),
            directions_deg,
            cx: vec![1.0; n],
            cy,
            cn: vec![0.0; n],
        }
    }

    #[test]
    fn directions_interpolate_round_the_circle_and_mirror_a_half_table() {
        let full = table(vec![0.0, 90.0, 180.0, 270.0], vec![0.0, -1.0, 0.0, 1.0]);
        let at = |t: &CoefficientTable, d: f64| t.at(f64::to_radians(d))[1];
        assert!((at(&full, 45.0) + 0.5).abs() < 1e-12);
        assert!((at(&full, 315.0) - 0.5).abs() < 1e-12);
        assert!((at(&full, -45.0) - 0.5).abs() < 1e-12);
        let half = table(vec![0.0, 90.0, 180.0], vec![0.0, -1.0, 0.0]);
        for d in [10.0, 45.0, 90.0, 135.0, 170.0] {
            assert!((at(&half, 360.0 - d) + at(&half, d)).abs() < 1e-12, "{d}");
            assert!((at(&half, d) - at(&full, d)).abs() < 1e-12, "{d}");
        }
        assert_eq!(half.at(f64::to_radians(300.0))[0], 1.0);
    }

    #[test]
    fn a_bad_table_names_its_field() {
        let mut loads = Level2Loads {
            source: "test".into(),
            wind: Some(table(vec![0.0, 90.0, 170.0], vec![0.0, -1.0])),
            current: None,
            wave_drift: None,
            dynamic_factors: DynamicFactors {
                wind: -1.0,
                ..Default::default()
            },
        };
        let e = loads.validate().unwrap_err().to_string();
        assert!(e.contains("level2.wind.directions_deg"), "{e}");
        assert!(
            e.contains("level2.wind.cy: has 2 values for 3 directions"),
            "{e}"
        );
        assert!(e.contains("level2.dynamic_factors.wind"), "{e}");
        loads.wind = Some(table(vec![0.0, 90.0, 180.0], vec![0.0, -1.0, f64::NAN]));
        loads.dynamic_factors = DynamicFactors::default();
        let e = loads.validate().unwrap_err().to_string();
        assert!(
            e.contains("level2.wind.cy[2]: must be a finite number"),
            "{e}"
        );
    }
}
