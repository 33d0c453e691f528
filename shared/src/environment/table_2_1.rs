//! DNV-ST-0111 Table 2-1 (the DP number's environment, [2.1.2.1] 2016 / [2.2] 2021, the same in
//! both editions), the weather between its rows, and the capability number notation
//! DP capability-L1(A, B, C, D) of [2.1.5] (2016) / [2.5] (2021), with the combined worst case
//! single failure curve of [2.1.4.7] (2016) / [2.4.7] (2021).

use std::fmt;

use serde::Serialize;

use crate::base::data::LEVEL1_ENVIRONMENT;
use crate::environment::level1_loads::SeaState;

/// One row of Table 2-1: the weather of DP number `dp_number` (= the Beaufort number).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvironmentRow {
    pub dp_number: u8,
    pub sea: SeaState,
}

/// Table 2-1, DP numbers 0 to 11 (12 has no DP number), Froude-scaled by `froude_scale` = lambda
/// (> 0; 1 = full scale): speeds / sqrt(lambda), Hs / lambda, Tp / sqrt(lambda).
/// BF 0 has Tp 0 (printed "NA"): no waves.
pub fn table_2_1(froude_scale: f64) -> Vec<EnvironmentRow> {
    let root = froude_scale.sqrt();
    LEVEL1_ENVIRONMENT
        .iter()
        .filter(|r| r.beaufort <= 11)
        .map(|r| EnvironmentRow {
            dp_number: r.beaufort as u8,
            sea: SeaState {
                wind_mps: r.wind_mps / root,
                current_mps: r.current_mps / root,
                hs_m: r.hs_m / froude_scale,
                tp_s: r.tp_s / root,
            },
        })
        .collect()
}

/// The weather at a wind speed between the rows of `rows` (ascending wind speed): Hs, Tp and the
/// current interpolated linearly in the wind speed, held at the first / last row beyond the
/// table; the returned wind speed is `wind_mps` itself.
///
/// Reading: the standard (2016) does not define the Level 1 limiting wind speed between the rows;
/// this is the reading of the VV implementation (bisection on the wind with Table 2-1
/// interpolated). A row without waves (Tp = 0, BF 0) does not pull Tp toward 0: between it and
/// the next row Tp is the next row's, Hs still goes linearly to 0.
pub fn sea_at_wind(rows: &[EnvironmentRow], wind_mps: f64) -> SeaState {
    let at = |r: &EnvironmentRow| SeaState { wind_mps, ..r.sea };
    let (Some(first), Some(last)) = (rows.first(), rows.last()) else {
        return SeaState {
            wind_mps,
            current_mps: 0.0,
            hs_m: 0.0,
            tp_s: 0.0,
        };
    };
    if wind_mps <= first.sea.wind_mps {
        return at(first);
    }
    if wind_mps >= last.sea.wind_mps {
        return at(last);
    }
    let k = rows
        .windows(2)
        .position(|w| wind_mps <= w[1].sea.wind_mps)
        .unwrap_or(rows.len() - 2);
    between(&rows[k].sea, &rows[k + 1].sea, wind_mps)
}

/// Linear interpolation between two rows at `wind_mps` (lo.wind < wind <= hi.wind).
fn between(lo: &SeaState, hi: &SeaState, wind_mps: f64) -> SeaState {
    let span = hi.wind_mps - lo.wind_mps;
    let t = if span > 0.0 {
        (wind_mps - lo.wind_mps) / span
    } else {
        1.0
    };
    let lerp = |a: f64, b: f64| a + t * (b - a);
    let tp_lo = if lo.tp_s > 0.0 { lo.tp_s } else { hi.tp_s };
    SeaState {
        wind_mps,
        current_mps: lerp(lo.current_mps, hi.current_mps),
        hs_m: lerp(lo.hs_m, hi.hs_m),
        tp_s: lerp(tp_lo, hi.tp_s),
    }
}

/// DP capability-L1(A, B, C, D), [2.1.5] (2016) / [2.5] (2021). A, B intact; C, D in the worst
/// case single failure, NA (None) for a non-redundant system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Notation {
    /// Intact, heading within +-30 deg of the weather.
    pub a: u8,
    /// Intact, all headings.
    pub b: u8,
    /// Worst case single failure, within +-30 deg.
    pub c: Option<u8>,
    /// Worst case single failure, all headings.
    pub d: Option<u8>,
}

impl Notation {
    /// "DP capability-L{level}(A, B, C, D)", NA for a missing C or D.
    pub fn label(&self, level: u8) -> String {
        let na = |n: Option<u8>| n.map_or_else(|| "NA".to_string(), |v| v.to_string());
        format!(
            "DP capability-L{level}({}, {}, {}, {})",
            self.a,
            self.b,
            na(self.c),
            na(self.d)
        )
    }
}

impl fmt::Display for Notation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.label(1))
    }
}

/// Directions within this many degrees of the +-30 deg edges still count (float noise).
const SECTOR_TOLERANCE_DEG: f64 = 1e-6;

/// True when the environmental direction `deg` (from, clockwise from the bow) lies in the bow
/// sector 330..=30 deg, edges included.
pub fn in_bow_sector(deg: f64) -> bool {
    let d = deg.rem_euclid(360.0);
    d <= 30.0 + SECTOR_TOLERANCE_DEG || d >= 330.0 - SECTOR_TOLERANCE_DEG
}

/// The notation from per-direction DP numbers: `directions_deg[k]` is the environmental
/// direction of `intact[k]` and `worst[k]` (the combined worst case single failure curve, see
/// [`worst_case`]; None for a non-redundant system).
///
/// A (C) = the lowest number over the directions in 330..=30 deg (the bow into the weather,
/// +-30 deg, edges included: the standard's example, Table A-1 / Figure A-2, has A and C equal to
/// the 30 deg values); B (D) = the lowest over all directions. Readings: if no direction lies in
/// the bow sector, A (C) is B (D); with no directions at all every number is 0. Directions past
/// the shorter of the lists are ignored.
pub fn notation(directions_deg: &[f64], intact: &[u8], worst: Option<&[u8]>) -> Notation {
    let (a, b) = sector_and_all(directions_deg, intact);
    let (c, d) = match worst {
        Some(w) => {
            let (c, d) = sector_and_all(directions_deg, w);
            (Some(c), Some(d))
        }
        None => (None, None),
    };
    Notation { a, b, c, d }
}

/// (min over the bow sector, min over all) of `numbers` at `directions_deg`.
fn sector_and_all(directions_deg: &[f64], numbers: &[u8]) -> (u8, u8) {
    let pairs = || directions_deg.iter().zip(numbers);
    let all = pairs().map(|(_, &n)| n).min().unwrap_or(0);
    let bow = pairs()
        .filter(|(d, _)| in_bow_sector(**d))
        .map(|(_, &n)| n)
        .min()
        .unwrap_or(all);
    (bow, all)
}

/// The combined worst case single failure curve [2.1.4.7] (2016) / [2.4.7] (2021): for each
/// direction the lowest DP number over the redundancy-group failures `failures[g][k]`, and the
/// index g of the failure giving it (the first on ties). The curves are cut to the shortest;
/// no failures give empty lists.
pub fn worst_case(failures: &[Vec<u8>]) -> (Vec<u8>, Vec<usize>) {
    let n = failures.iter().map(Vec::len).min().unwrap_or(0);
    (0..n)
        .map(|k| {
            failures
                .iter()
                .enumerate()
                .map(|(g, f)| (f[k], g))
                .min()
                .map_or((0, 0), |(v, g)| (v, g))
        })
        .unzip()
}
