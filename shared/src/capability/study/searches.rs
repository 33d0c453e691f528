//! What a study's variants answer beyond each one: the least installed power that meets a
//! target over every axis, the Pareto front of installed power against the study's figure, and
//! the sensitivity of the figure to each axis around the base design (a tornado chart).
//!
//! The figure is the objective's ([`figure`]). For Level 1 and Level 2-Site it is the mean
//! limiting wind over the directions, m/s (the polar's average radius): in the worst single
//! failure where there is one, else intact. It is continuous where the DP numbers step, and
//! unlike the least limiting wind it moves when any sector gains (a direction held in no wind
//! after a failure pins the least at 0). For operability it is the workable share at the best
//! heading (worst case where failures are asked, else intact), 0 to 1: what a share target
//! reads.

use serde::{Deserialize, Serialize};

use super::design::Axis;
use super::targets::Target;
use super::{Objective, Variant};

/// What a study's figure is, for the charts' labels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Figure {
    /// A chart axis's words, with the unit where it has one: `worst case's mean limiting wind,
    /// m/s`, `best-heading workable share`.
    pub label: String,
    /// `m/s`, or `share` (0 to 1).
    pub unit: String,
    /// What it is, in a sentence.
    pub description: String,
}

impl Figure {
    pub fn of(objective: &Objective) -> Figure {
        let (label, unit, description) = match objective {
            Objective::Level1 { .. } => (
                "worst case's mean limiting wind, m/s",
                "m/s",
                "the mean Level 1 limiting wind over the directions, worst case (else intact)",
            ),
            Objective::Operability(_) => (
                "best-heading workable share",
                "share",
                "the workable share at the best heading, worst case where failures are asked \
                 (else intact), 0 to 1",
            ),
            Objective::Level3 { .. } => (
                "worst case's mean Level 3 limiting wind, m/s",
                "m/s",
                "the mean Level 3 limiting wind over the directions (the worst realisation's), \
                 worst case where failures are asked (else intact)",
            ),
            Objective::Level2Site(_) => (
                "worst case's mean limiting wind at the site, m/s",
                "m/s",
                "the mean Level 2-Site limiting wind over the directions, worst case where \
                 failures are asked (else intact)",
            ),
        };
        Figure {
            label: label.into(),
            unit: unit.into(),
            description: description.into(),
        }
    }
}

/// A variant's figure, whatever its objective (see the module's notes): the Pareto front's and
/// the tornado's measure.
pub fn figure(v: &Variant) -> Option<f64> {
    if let Some(o) = &v.operability {
        return Some(o.share());
    }
    if let Some(l) = &v.level2_site {
        return l.mean_mps();
    }
    capability_mps(v)
}

/// The mean of `values` (None for none): a polar's average radius.
pub fn mean(values: &[f64]) -> Option<f64> {
    (!values.is_empty()).then(|| values.iter().sum::<f64>() / values.len() as f64)
}

/// A variant's mean limiting wind over the directions, intact and in the worst case, m/s (its
/// Level 1's or its Level 3's).
pub fn mean_limits(v: &Variant) -> Option<(f64, Option<f64>)> {
    let (intact, worst) = match (&v.level1, &v.level3) {
        (Some(l), _) => (&l.intact.limit_wind_mps, l.worst_case.as_ref()),
        (None, Some(l)) => (&l.intact.limit_wind_mps, l.worst_case.as_ref()),
        (None, None) => return None,
    };
    Some((mean(intact)?, worst.and_then(|w| mean(&w.limit_wind_mps))))
}

/// Level 1's and Level 3's figure: the worst case's mean limiting wind, else the intact one's,
/// m/s.
pub fn capability_mps(v: &Variant) -> Option<f64> {
    mean_limits(v).map(|(intact, worst)| worst.unwrap_or(intact))
}

/// The variant of least installed power that meets the target, over every axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct LeastPower {
    /// Its index in the study (null where no variant meets the target).
    pub variant: Option<usize>,
    pub installed_power_kw: Option<f64>,
    /// Variants that meet the target.
    pub meeting: usize,
    pub reason: Option<String>,
}

/// The least installed power among the variants that meet `target` (ties: the first).
pub fn least_power(objective: &Objective, target: &Target, variants: &[Variant]) -> LeastPower {
    let meeting: Vec<(usize, f64)> = variants
        .iter()
        .enumerate()
        .filter(|(_, v)| objective.meets(target, v) == Some(true))
        .filter_map(|(k, v)| v.installed_power_kw.map(|p| (k, p)))
        .collect();
    let best = meeting
        .iter()
        .copied()
        .reduce(|a, b| if b.1 < a.1 { b } else { a });
    LeastPower {
        variant: best.map(|b| b.0),
        installed_power_kw: best.map(|b| b.1),
        meeting: meeting.len(),
        reason: best
            .is_none()
            .then(|| "no variant meets the target".to_string()),
    }
}

/// The variants no other beats on both installed power (less) and the figure (more), by
/// increasing power: the front of what power buys.
pub fn pareto_front(variants: &[Variant]) -> Vec<usize> {
    let mut points: Vec<(usize, f64, f64)> = variants
        .iter()
        .enumerate()
        .filter_map(|(k, v)| Some((k, v.installed_power_kw?, figure(v)?)))
        .collect();
    // by power, and at equal power the most capable first: a sweep keeps each new best
    points.sort_by(|a, b| a.1.total_cmp(&b.1).then(b.2.total_cmp(&a.2)));
    let mut front = vec![];
    let mut best = f64::NEG_INFINITY;
    for (k, _, capability) in points {
        if capability > best {
            front.push(k);
            best = capability;
        }
    }
    front
}

/// One axis's bar of a tornado chart: the capability figure with the axis at its least and its
/// greatest value, the others at the base design's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct TornadoBar {
    pub path: String,
    pub low_value: f64,
    pub high_value: f64,
    /// The study's figure (in its `figure.unit`: m/s, or operability's share) at the low and
    /// high value (null where that variant failed).
    pub low_mps: Option<f64>,
    pub high_mps: Option<f64>,
    /// The greater of the two changes from the base (the figure's unit): what orders the bars.
    pub swing_mps: Option<f64>,
}

/// The bars of a tornado design's variants (the base first, then each axis's low and high), the
/// widest swing first, with the base's figure.
pub fn tornado_bars(axes: &[Axis], variants: &[Variant]) -> (Option<f64>, Vec<TornadoBar>) {
    let base = variants.first().and_then(figure);
    let mut bars: Vec<TornadoBar> = axes
        .iter()
        .enumerate()
        .map(|(j, axis)| {
            let (low_value, high_value) = axis.range();
            let at = |k: usize| variants.get(k).and_then(figure);
            let (low_mps, high_mps) = (at(1 + 2 * j), at(2 + 2 * j));
            let change = |x: Option<f64>| Some((x? - base?).abs());
            let swing_mps = match (change(low_mps), change(high_mps)) {
                (Some(a), Some(b)) => Some(a.max(b)),
                (a, b) => a.or(b),
            };
            TornadoBar {
                path: axis.path.clone(),
                low_value,
                high_value,
                low_mps,
                high_mps,
                swing_mps,
            }
        })
        .collect();
    bars.sort_by(|a, b| {
        b.swing_mps
            .unwrap_or(-1.0)
            .total_cmp(&a.swing_mps.unwrap_or(-1.0))
    });
    (base, bars)
}
