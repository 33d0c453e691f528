//! Public coefficient tables shipped with the crate (`shared/data/*.csv`, each citing its source
//! in its header lines), parsed once on first use.
//!
//! The tables are compiled into the binary, so a parse failure is a defect of the build, caught by
//! the tests below, not an input error.

use std::sync::LazyLock;

const B4_70_FOURIER: &str = include_str!("../../data/b4-70-four-quadrant-fourier.csv");
const KA4_70_POLYNOMIAL: &str = include_str!("../../data/ka4-70-19a-polynomial.csv");
const HOERNER_CROSSFLOW: &str = include_str!("../../data/hoerner-crossflow-drag.csv");
const DNV_LEVEL1: &str = include_str!("../../data/dnv-st0111-level1-environment.csv");
const BALES_SEA_STATES: &str = include_str!("../../data/bales-1983-open-ocean-sea-states.csv");

/// Four-quadrant Fourier coefficients: C_T*(beta) = sum AT cos(k beta) + BT sin(k beta), same for C_Q*.
#[derive(Debug, Clone)]
pub struct FourierTable {
    pub at: Vec<f64>,
    pub bt: Vec<f64>,
    pub aq: Vec<f64>,
    pub bq: Vec<f64>,
}

/// One term `coef * (P/D)^x * J^y` of a Wageningen Ka-series regression polynomial.
#[derive(Debug, Clone, Copy)]
pub struct PolynomialTerm {
    pub coef: f64,
    pub pd_exponent: i32,
    pub j_exponent: i32,
}

/// The Ka 4-70 in nozzle 19A regression (Oosterveld 1970).
#[derive(Debug, Clone)]
pub struct KaPolynomial {
    pub kt_total: Vec<PolynomialTerm>,
    pub kt_nozzle: Vec<PolynomialTerm>,
    pub kq: Vec<PolynomialTerm>,
}

/// One row of the DNV-ST-0111 Level 1 environment table (full scale).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Level1Row {
    pub beaufort: u32,
    pub wind_mps: f64,
    pub hs_m: f64,
    pub tp_s: f64,
    pub current_mps: f64,
}

/// One sea state of Bales (1983)'s open-ocean occurrence table, as printed: an open end of a
/// range (">14", "<0.05") is its bound, with `open` set.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaStateRow {
    pub ocean: String,
    pub sea_state: String,
    /// Mean significant wave height, m.
    pub hs_mean_m: f64,
    /// Mean sustained wind at 19.5 m, kn.
    pub wind_mean_kn: f64,
    /// Probability over the year, %.
    pub probability_pct: f64,
    /// Most probable modal period, s; none for the calm sea states.
    pub tp_s: Option<f64>,
    /// Whether any figure was printed as an open bound ("<", ">").
    pub open: bool,
}

fn data_rows(text: &str) -> impl Iterator<Item = Vec<&str>> {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .skip(1) // column header
        .map(|l| l.split(',').map(str::trim).collect())
}

fn num(field: &str) -> f64 {
    field
        .parse()
        .unwrap_or_else(|_| panic!("embedded table holds a non-number: {field}"))
}

/// A figure that may be printed as an open bound: (its number, whether it was open).
fn bound(field: &str) -> (f64, bool) {
    match field.strip_prefix(['<', '>']) {
        Some(rest) => (num(rest), true),
        None => (num(field), false),
    }
}

pub static BALES_1983: LazyLock<Vec<SeaStateRow>> = LazyLock::new(|| {
    data_rows(BALES_SEA_STATES)
        .map(|row| {
            let (hs, hs_open) = bound(row[3]);
            let (wind, wind_open) = bound(row[5]);
            let (p, p_open) = bound(row[6]);
            SeaStateRow {
                ocean: row[0].to_string(),
                sea_state: row[1].to_string(),
                hs_mean_m: hs,
                wind_mean_kn: wind,
                probability_pct: p,
                tp_s: (row[8] != "-").then(|| num(row[8])),
                open: hs_open || wind_open || p_open,
            }
        })
        .collect()
});

pub static B4_70: LazyLock<FourierTable> = LazyLock::new(|| {
    let mut t = FourierTable {
        at: vec![],
        bt: vec![],
        aq: vec![],
        bq: vec![],
    };
    for row in data_rows(B4_70_FOURIER) {
        t.at.push(num(row[1]));
        t.bt.push(num(row[2]));
        t.aq.push(num(row[3]));
        t.bq.push(num(row[4]));
    }
    t
});

pub static KA4_70_19A: LazyLock<KaPolynomial> = LazyLock::new(|| {
    let mut p = KaPolynomial {
        kt_total: vec![],
        kt_nozzle: vec![],
        kq: vec![],
    };
    for row in data_rows(KA4_70_POLYNOMIAL) {
        let term = PolynomialTerm {
            coef: num(row[1]),
            pd_exponent: num(row[2]) as i32,
            j_exponent: num(row[3]) as i32,
        };
        match row[0] {
            "KT_total" => p.kt_total.push(term),
            "KT_nozzle" => p.kt_nozzle.push(term),
            "KQ" => p.kq.push(term),
            other => panic!("embedded Ka table has an unknown quantity {other}"),
        }
    }
    p
});

/// Hoerner's 2D cross-flow drag coefficient of a ship section versus B/(2T), as (B/2T, C_D) pairs.
pub static HOERNER: LazyLock<Vec<(f64, f64)>> = LazyLock::new(|| {
    data_rows(HOERNER_CROSSFLOW)
        .map(|r| (num(r[0]), num(r[1])))
        .collect()
});

pub static LEVEL1_ENVIRONMENT: LazyLock<Vec<Level1Row>> = LazyLock::new(|| {
    data_rows(DNV_LEVEL1)
        .map(|r| Level1Row {
            beaufort: num(r[0]) as u32,
            wind_mps: num(r[1]),
            hs_m: num(r[2]),
            tp_s: num(r[3]),
            current_mps: num(r[4]),
        })
        .collect()
});

/// Linear interpolation in a table of increasing x, held constant beyond its ends.
pub fn interpolate(table: &[(f64, f64)], x: f64) -> f64 {
    let first = table[0];
    let last = table[table.len() - 1];
    if x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    let i = table.partition_point(|p| p.0 <= x);
    let (x0, y0) = table[i - 1];
    let (x1, y1) = table[i];
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// Hoerner's cross-flow drag coefficient at a section's B/(2T).
pub fn hoerner_cd(beam_over_two_draft: f64) -> f64 {
    interpolate(&HOERNER, beam_over_two_draft)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_parse_completely() {
        assert_eq!(B4_70.at.len(), 21);
        assert_eq!(KA4_70_19A.kt_total.len(), 8);
        assert_eq!(KA4_70_19A.kt_nozzle.len(), 18);
        assert_eq!(KA4_70_19A.kq.len(), 10);
        // thrust::propeller collapses K_T and K_Q into seven powers of J
        let powers = KA4_70_19A.kt_total.iter().chain(&KA4_70_19A.kq);
        assert!(powers.map(|t| t.j_exponent).all(|j| (0..=6).contains(&j)));
        assert_eq!(HOERNER.len(), 20);
        assert_eq!(LEVEL1_ENVIRONMENT.len(), 12);
        assert_eq!(LEVEL1_ENVIRONMENT[6].wind_mps, 13.8);
        assert_eq!(BALES_1983.len(), 18);
        assert_eq!(BALES_1983[5].probability_pct, 18.7);
        assert!(BALES_1983[8].open && BALES_1983[8].probability_pct == 0.05);
    }

    #[test]
    fn hoerner_interpolates_between_points() {
        assert!((hoerner_cd(0.8336) - 0.8796).abs() < 1e-12);
        let mid = hoerner_cd((0.8336 + 0.9880) / 2.0);
        assert!((mid - (0.8796 + 0.8284) / 2.0).abs() < 1e-12);
        assert_eq!(hoerner_cd(10.0), 0.5593);
    }
}
