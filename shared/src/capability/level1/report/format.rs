//! Units and numbers as the report prints them: kN or N by the vessel's size, fixed decimals
//! without a negative zero, HTML escaping of every text that comes from the vessel.

use super::*;

pub(super) fn na(n: Option<u8>) -> String {
    n.map_or_else(|| "NA".to_string(), |v| v.to_string())
}

pub(super) fn at(numbers: &[u8], k: usize) -> String {
    numbers.get(k).map_or("&ndash;".into(), u8::to_string)
}

pub(super) fn at_wind(winds: &[f64], k: usize) -> String {
    winds.get(k).map_or("&ndash;".into(), |&w| fixed(w, 2))
}

/// A display unit: its name and the factor from the SI (or kW) value.
#[derive(Clone, Copy)]
pub(super) struct Unit {
    pub(super) name: &'static str,
    pub(super) factor: f64,
}

impl Unit {
    pub(super) fn show(self, v: f64) -> String {
        num(v * self.factor)
    }
}

/// kN, kN m and kW at full scale; N, N m and W for a model whose thrusters are smaller.
pub(super) struct Units {
    pub(super) force: Unit,
    pub(super) moment: Unit,
    pub(super) power: Unit,
}

impl Units {
    pub(super) fn of(r: &Level1Report) -> Units {
        let thrust = r
            .thrusters
            .iter()
            .map(|t| t.nominal_thrust_n)
            .fold(0.0, f64::max);
        let power = r
            .thrusters
            .iter()
            .filter_map(|t| t.power_kw)
            .fold(0.0, f64::max);
        let big = thrust >= 1000.0;
        Units {
            force: if big {
                Unit {
                    name: "kN",
                    factor: 1e-3,
                }
            } else {
                Unit {
                    name: "N",
                    factor: 1.0,
                }
            },
            moment: if big {
                Unit {
                    name: "kN&middot;m",
                    factor: 1e-3,
                }
            } else {
                Unit {
                    name: "N&middot;m",
                    factor: 1.0,
                }
            },
            power: if power >= 1.0 || power == 0.0 {
                Unit {
                    name: "kW",
                    factor: 1.0,
                }
            } else {
                Unit {
                    name: "W",
                    factor: 1e3,
                }
            },
        }
    }
}

/// `v` with `decimals` decimals; "&ndash;" when not finite; no "-0".
pub fn fixed(v: f64, decimals: usize) -> String {
    if !v.is_finite() {
        return "&ndash;".into();
    }
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// About four significant figures (at most 6 decimals, trailing zeros dropped), as the tables
/// print measured data.
pub fn num(v: f64) -> String {
    if !v.is_finite() {
        return "&ndash;".into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let decimals = (3 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
    let s = fixed(v, decimals);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Text for HTML content and attribute values.
pub fn esc(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            '\'' => s.push_str("&#39;"),
            c => s.push(c),
        }
    }
    s
}

pub(super) fn esc_list(items: &[String]) -> String {
    items.iter().map(|s| esc(s)).collect::<Vec<_>>().join(", ")
}
