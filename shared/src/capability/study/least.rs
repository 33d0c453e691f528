//! The least value of a one-axis study that meets a target. The grid gives a bracket: the least
//! grid value that meets the target and the grid value below it, which does not. Asked for a
//! resolution, the search narrows the bracket round after round until it is no wider:
//!
//! - by bisection where the grid shows the objective monotone in the axis (no value above the
//!   one found fails again): one midpoint a round;
//! - else by a finer grid over the bracket (its quarters, three values a round). Where more of a
//!   parameter can lower the answer (the 2021 edition's ventilation: more power, a lower number
//!   in places) the midpoint of a bracket may fail where a lower value meets, and bisection
//!   would step over it; the quarters see more of the bracket each round.
//!
//! Each round's values are a pure function of every evaluation so far, in any order, so the
//! service replays the search from the variants it stored, and the command line and the service
//! evaluate the same values.

use serde::{Deserialize, Serialize};

/// The least value of a one-axis study that meets the target, with the value below it that does
/// not. No monotonicity is assumed: a value above that fails again is reported too, so a caller
/// sees where more is not better.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Least {
    /// The variant found (its index in the study's `variants`, the refinement's after the
    /// grid's), null where none meets the target.
    pub variant: Option<usize>,
    pub value: Option<f64>,
    /// The greatest value below it evaluated that does not meet it (null where the axis's
    /// least value meets it).
    pub below: Option<f64>,
    /// Values above the found one that fail again (the objective is not monotone there).
    pub failing_above: Vec<f64>,
    pub reason: Option<String>,
    /// How the grid's bracket was narrowed (only with a resolution).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refinement: Option<Refinement>,
}

impl Least {
    /// What qualifies the value found, for reports: the value below that does not meet the
    /// target, the values above that fail again, and how the value was refined (empty where
    /// there is none of these).
    pub fn qualifiers(&self) -> String {
        let mut s = self
            .below
            .map_or(String::new(), |b| format!(" ({b} does not)"));
        if !self.failing_above.is_empty() {
            s.push_str(&format!("; above it {:?} fail again", self.failing_above));
        }
        if let Some(r) = &self.refinement {
            s.push_str(&format!("; {}", r.summary()));
        }
        s
    }
}

/// How the bracket is narrowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// One midpoint a round: the grid is monotone in the axis.
    Bisection,
    /// The bracket's quarters a round: the grid is not monotone in the axis.
    Grid,
}

impl Method {
    /// How a report names it.
    pub fn as_str(&self) -> &'static str {
        match self {
            Method::Bisection => "bisection",
            Method::Grid => "grid refinement",
        }
    }
}

/// What the refinement of the grid's answer did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Refinement {
    pub method: Method,
    /// The widest bracket accepted, in the axis's unit.
    pub resolution: f64,
    /// The grid's least meeting value and the grid value below it, before refinement.
    pub grid_value: f64,
    pub grid_below: f64,
    /// The values evaluated beyond the grid, round after round.
    pub evaluated: Vec<f64>,
}

impl Refinement {
    /// One line for reports: how the value was narrowed and from what.
    pub fn summary(&self) -> String {
        format!(
            "{} to {} over {} further variants from the grid's {} ({} does not)",
            self.method.as_str(),
            self.resolution,
            self.evaluated.len(),
            self.grid_value,
            self.grid_below
        )
    }
}

/// One evaluated value of the axis and whether its variant met the target (None: the variant
/// has no result, which counts as not meeting it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    pub value: f64,
    pub meets: Option<bool>,
}

/// The most rounds a refinement may take (the axis's widest step over the resolution is at
/// most 2^MAX_ROUNDS; `check_resolution`).
pub const MAX_ROUNDS: u32 = 30;

/// Values a grid round evaluates: the bracket's inner quarter points.
const QUARTERS: u32 = 4;

/// The least meeting value of the grid (`grid`: the axis's values, any order, each with its
/// variant's verdict).
pub fn least_meeting(grid: &[Evaluation]) -> Least {
    let mut order: Vec<usize> = (0..grid.len()).collect();
    order.sort_by(|&i, &j| grid[i].value.total_cmp(&grid[j].value));
    let found = order.iter().position(|&i| grid[i].meets == Some(true));
    let Some(k) = found else {
        return Least {
            variant: None,
            value: None,
            below: None,
            failing_above: vec![],
            reason: Some("no variant meets the target".into()),
            refinement: None,
        };
    };
    let i = order[k];
    Least {
        variant: Some(i),
        value: Some(grid[i].value),
        below: (k > 0).then(|| grid[order[k - 1]].value),
        failing_above: order[k + 1..]
            .iter()
            .filter(|&&j| grid[j].meets == Some(false))
            .map(|&j| grid[j].value)
            .collect(),
        reason: None,
        refinement: None,
    }
}

/// The bracket after the refinement's evaluations: (below, the least meeting value, its index
/// among grid then refined), or None where the grid gives none to narrow.
fn bracket(grid: &[Evaluation], refined: &[Evaluation]) -> Option<(f64, f64, usize)> {
    let found = least_meeting(grid);
    let (mut lo, mut hi, mut at) = (found.below?, found.value?, found.variant?);
    for (k, e) in refined.iter().enumerate() {
        if e.value > lo && e.value < hi && e.meets == Some(true) {
            (hi, at) = (e.value, grid.len() + k);
        }
    }
    for e in refined {
        if e.value > lo && e.value < hi {
            lo = e.value;
        }
    }
    Some((lo, hi, at))
}

/// How the grid's bracket is narrowed: bisection where the grid is monotone in the axis.
fn method(grid: &[Evaluation]) -> Method {
    if least_meeting(grid).failing_above.is_empty() {
        Method::Bisection
    } else {
        Method::Grid
    }
}

/// The values the next round evaluates; none where the bracket is within `resolution` (or the
/// grid has none: no value meets, or the least does).
pub fn next_round(grid: &[Evaluation], refined: &[Evaluation], resolution: f64) -> Vec<f64> {
    let Some((lo, hi, _)) = bracket(grid, refined) else {
        return vec![];
    };
    if hi - lo <= resolution || refined.len() >= (MAX_ROUNDS * (QUARTERS - 1)) as usize {
        return vec![];
    }
    match method(grid) {
        Method::Bisection => vec![lo + 0.5 * (hi - lo)],
        Method::Grid => (1..QUARTERS)
            .map(|k| lo + (hi - lo) * f64::from(k) / f64::from(QUARTERS))
            .collect(),
    }
}

/// The least value after the refinement's evaluations (`refined`, in their rounds' order; the
/// grid's own answer where `resolution` is None).
pub fn refined_least(
    grid: &[Evaluation],
    refined: &[Evaluation],
    resolution: Option<f64>,
) -> Least {
    let found = least_meeting(grid);
    let Some(resolution) = resolution else {
        return found;
    };
    let Some((lo, hi, at)) = bracket(grid, refined) else {
        let reason = match found.value {
            Some(v) => {
                format!("the axis's least value ({v}) meets the target: nothing below it to refine")
            }
            None => "no variant meets the target".into(),
        };
        return Least {
            reason: Some(reason),
            ..found
        };
    };
    let mut failing_above = found.failing_above.clone();
    failing_above.extend(
        refined
            .iter()
            .filter(|e| e.value > hi && e.meets == Some(false))
            .map(|e| e.value),
    );
    failing_above.sort_by(f64::total_cmp);
    failing_above.dedup();
    Least {
        variant: Some(at),
        value: Some(hi),
        below: Some(lo),
        failing_above,
        reason: None,
        refinement: Some(Refinement {
            method: method(grid),
            resolution,
            grid_value: found.value.unwrap_or(hi),
            grid_below: found.below.unwrap_or(lo),
            evaluated: refined.iter().map(|e| e.value).collect(),
        }),
    }
}

/// A resolution the refinement can reach within `MAX_ROUNDS` halvings of the axis's widest
/// step: positive, finite.
pub fn check_resolution(resolution: f64, values: &[f64]) -> Result<(), String> {
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(format!("must be a positive number, got {resolution}"));
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let widest = sorted.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    if widest / resolution > 2f64.powi(MAX_ROUNDS as i32) {
        return Err(format!(
            "{resolution} is finer than {MAX_ROUNDS} halvings of the axis's widest step ({widest})"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(values: &[f64], meets: &[bool]) -> Vec<Evaluation> {
        values
            .iter()
            .zip(meets)
            .map(|(&value, &m)| Evaluation {
                value,
                meets: Some(m),
            })
            .collect()
    }

    /// Runs the search to its end against `meets_at`, as the command line does.
    fn search(grid: &[Evaluation], resolution: f64, meets_at: impl Fn(f64) -> bool) -> Least {
        let mut refined = vec![];
        loop {
            let round = next_round(grid, &refined, resolution);
            if round.is_empty() {
                return refined_least(grid, &refined, Some(resolution));
            }
            refined.extend(round.into_iter().map(|value| Evaluation {
                value,
                meets: Some(meets_at(value)),
            }));
        }
    }

    #[test]
    fn the_least_meeting_value_names_the_one_below_and_failures_above() {
        let values = [900.0, 600.0, 700.0, 800.0, 1000.0];
        let g = grid(&values, &[true, false, false, true, false]);
        let l = least_meeting(&g);
        assert_eq!(
            (l.value, l.below, l.variant),
            (Some(800.0), Some(700.0), Some(3))
        );
        assert_eq!(l.failing_above, vec![1000.0]);
        assert!(least_meeting(&grid(&values, &[false; 5])).value.is_none());
    }

    #[test]
    fn bisection_finds_a_monotone_threshold_to_the_resolution() {
        let threshold = 743.21;
        let values: Vec<f64> = (6..=12).map(|k| f64::from(k) * 100.0).collect();
        let meets: Vec<bool> = values.iter().map(|&v| v >= threshold).collect();
        let l = search(&grid(&values, &meets), 1.0, |v| v >= threshold);
        let r = l.refinement.as_ref().unwrap();
        assert_eq!(r.method, Method::Bisection);
        let (value, below) = (l.value.unwrap(), l.below.unwrap());
        assert!(value >= threshold && below < threshold && value - below <= 1.0);
        // 100 to 1 in halvings: 7 midpoints
        assert_eq!(r.evaluated.len(), 7);
        let at = r.evaluated.iter().position(|&v| v == value).unwrap();
        assert_eq!(l.variant, Some(values.len() + at));
        assert_eq!((r.grid_value, r.grid_below), (800.0, 700.0));
    }

    #[test]
    fn a_non_monotone_grid_is_refined_by_quarters_and_finds_the_lower_window() {
        // meets in [720, 735) and from 800 on: a midpoint of [700, 800] (750) fails, and
        // bisection would end at 800; the quarters see 725
        let meets_at = |v: f64| (720.0..735.0).contains(&v) || (800.0..1000.0).contains(&v);
        let values = [600.0, 700.0, 800.0, 900.0, 1000.0];
        let g: Vec<Evaluation> = values
            .iter()
            .map(|&value| Evaluation {
                value,
                meets: Some(meets_at(value)),
            })
            .collect();
        let l = search(&g, 2.0, meets_at);
        assert_eq!(l.refinement.as_ref().unwrap().method, Method::Grid);
        let (value, below) = (l.value.unwrap(), l.below.unwrap());
        assert!((720.0..722.0).contains(&value), "{value}");
        assert!(!meets_at(below) && value - below <= 2.0);
        assert_eq!(l.failing_above, vec![750.0, 775.0, 1000.0]);
    }

    #[test]
    fn the_rounds_replay_in_any_order() {
        let values = [0.0, 10.0];
        let g = grid(&values, &[false, true]);
        let mut refined = vec![];
        for _ in 0..3 {
            let v = next_round(&g, &refined, 0.1)[0];
            refined.push(Evaluation {
                value: v,
                meets: Some(v >= 3.3),
            });
        }
        let mut shuffled = refined.clone();
        shuffled.reverse();
        assert_eq!(
            next_round(&g, &refined, 0.1),
            next_round(&g, &shuffled, 0.1)
        );
    }

    #[test]
    fn nothing_to_refine_is_said() {
        let g = grid(&[1.0, 2.0], &[true, true]);
        assert!(next_round(&g, &[], 0.1).is_empty());
        let l = refined_least(&g, &[], Some(0.1));
        assert_eq!(l.value, Some(1.0));
        assert!(l.reason.unwrap().contains("nothing below it"));
        assert!(check_resolution(0.0, &[1.0, 2.0]).is_err());
        assert!(check_resolution(1e-12, &[0.0, 1000.0]).is_err());
        assert!(check_resolution(1.0, &[0.0, 1000.0]).is_ok());
    }
}
