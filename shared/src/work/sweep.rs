//! A sweep specification (a wind speed x direction grid of station-keeping cases, or an adaptive
//! search per direction) and the one copy of its limits, used by the command line and the API
//! alike. Field names are the API's (`speeds_kn`, `dt_s`, ...); the command line maps them to its
//! flags.

use crate::base::validation::{Checker, ValidationErrors, check_directions};
use crate::capability::dynamic_capability::{Case, CaseSettings, grid_cases};
use crate::simulation::scenario::check_duration_and_step;

/// Largest number of cases one sweep may plan (an adaptive sweep counts one per direction).
pub const MAX_CASES: usize = 100_000;

/// Where the adaptive search starts in a direction where the static polar has no limit, kn.
pub const ADAPTIVE_START_KN: f64 = 30.0;

pub use crate::capability::dynamic_capability::MAX_SEEDS;

/// Highest mean wind speed of a grid, kn (past hurricane force; beyond it the wind model's
/// coefficients mean nothing).
pub const MAX_SPEED_KN: f64 = 200.0;

/// Coarsest adaptive resolution, kn.
pub const MAX_ADAPTIVE_RESOLUTION_KN: f64 = 10.0;

/// Where the adaptive search starts in each direction: the static limit, or `ADAPTIVE_START_KN`
/// where there is none.
pub fn adaptive_starts(static_limits_kn: &[Option<f64>]) -> Vec<f64> {
    static_limits_kn
        .iter()
        .map(|l| l.unwrap_or(ADAPTIVE_START_KN))
        .collect()
}

/// A sweep, its lists expanded.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// Mean wind speeds of the grid, kn; empty when adaptive.
    pub speeds_kn: Vec<f64>,
    /// Directions the wind comes from, deg.
    pub directions_deg: Vec<f64>,
    pub settings: CaseSettings,
    /// Adaptive search resolution, kn: per direction a search seeded by the static limit instead
    /// of the grid.
    pub adaptive_kn: Option<f64>,
    /// Gust seeds per case (the worst is taken).
    pub seeds: u64,
}

impl SweepSpec {
    /// Every limit, each error naming its field as the API spells it.
    pub fn validate(&self) -> Result<(), ValidationErrors> {
        let mut c = Checker::new();
        if !(1..=MAX_SEEDS).contains(&self.seeds) {
            c.fail(
                "seeds",
                format!("must be between 1 and {MAX_SEEDS}, got {}", self.seeds),
            );
        }
        self.check_speeds(&mut c);
        if let Some(r) = self.adaptive_kn
            && !(r > 0.0 && r <= MAX_ADAPTIVE_RESOLUTION_KN)
        {
            c.fail(
                "adaptive",
                format!("the resolution must be in (0, {MAX_ADAPTIVE_RESOLUTION_KN}] kn, got {r}"),
            );
        }
        check_directions(&mut c, &self.directions_deg);
        check_duration_and_step(&mut c, self.settings.duration_s, self.settings.dt_s);
        c.at("criteria", |c| self.settings.criteria.check(c));
        if let Some(f) = &self.settings.failure {
            c.at("failure", |c| f.check(c, self.settings.duration_s));
        }
        self.check_case_count(&mut c);
        c.finish()
    }

    fn check_speeds(&self, c: &mut Checker) {
        if self.speeds_kn.is_empty() && self.adaptive_kn.is_none() {
            c.fail(
                "speeds_kn",
                "missing: the wind speeds of the grid (or give adaptive, a resolution in kn)",
            );
        }
        // the first offender only: a range of bad speeds is one mistake
        if let Some(bad) = self
            .speeds_kn
            .iter()
            .find(|s| !(**s > 0.0 && **s <= MAX_SPEED_KN))
        {
            c.fail(
                "speeds_kn",
                format!("wind speeds must be in (0, {MAX_SPEED_KN}] kn, got {bad}"),
            );
        }
    }

    fn check_case_count(&self, c: &mut Checker) {
        let total = self.case_count();
        if total > MAX_CASES {
            let field = if self.adaptive_kn.is_some() {
                "directions_deg"
            } else {
                "speeds_kn"
            };
            c.fail(
                field,
                format!("the grid has {total} cases, more than the {MAX_CASES} allowed"),
            );
        }
    }

    /// Work items planned: one per grid case, or one per direction when adaptive (its probes
    /// are not known in advance).
    pub fn case_count(&self) -> usize {
        if self.adaptive_kn.is_some() {
            self.directions_deg.len()
        } else {
            self.speeds_kn
                .len()
                .saturating_mul(self.directions_deg.len())
                .saturating_mul(usize::try_from(self.seeds.max(1)).unwrap_or(usize::MAX))
        }
    }

    /// The grid's cases, direction-major; empty for an adaptive sweep.
    pub fn cases(&self) -> Vec<Case> {
        if self.adaptive_kn.is_some() {
            vec![]
        } else {
            grid_cases(&self.speeds_kn, &self.directions_deg, self.seeds)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::scenario::Criteria;

    fn grid() -> SweepSpec {
        SweepSpec {
            speeds_kn: vec![6.0, 7.0],
            directions_deg: vec![0.0, 90.0, 180.0],
            settings: CaseSettings {
                duration_s: 60.0,
                ..CaseSettings::default()
            },
            adaptive_kn: None,
            seeds: 2,
        }
    }

    fn adaptive() -> SweepSpec {
        SweepSpec {
            speeds_kn: vec![],
            adaptive_kn: Some(0.5),
            ..grid()
        }
    }

    /// The fields named by the errors of `spec`, in order.
    fn fields(spec: &SweepSpec) -> Vec<String> {
        match spec.validate() {
            Ok(()) => vec![],
            Err(e) => e.0.into_iter().map(|e| e.field).collect(),
        }
    }

    fn changed(f: impl FnOnce(&mut SweepSpec)) -> SweepSpec {
        let mut spec = grid();
        f(&mut spec);
        spec
    }

    #[test]
    fn a_valid_grid_and_a_valid_adaptive_sweep_pass() {
        assert_eq!(fields(&grid()), Vec::<String>::new());
        assert_eq!(fields(&adaptive()), Vec::<String>::new());
        assert_eq!(grid().case_count(), 12);
        assert_eq!(grid().cases().len(), 12);
        assert_eq!(adaptive().case_count(), 3);
        assert!(adaptive().cases().is_empty());
    }

    #[test]
    fn seeds_are_between_1_and_100() {
        assert_eq!(fields(&changed(|s| s.seeds = 0)), ["seeds"]);
        assert_eq!(fields(&changed(|s| s.seeds = 101)), ["seeds"]);
        assert_eq!(fields(&changed(|s| s.seeds = 100)), Vec::<String>::new());
    }

    #[test]
    fn speeds_are_given_and_in_0_to_200_kn() {
        assert_eq!(fields(&changed(|s| s.speeds_kn.clear())), ["speeds_kn"]);
        for bad in [0.0, -1.0, 200.5, f64::NAN] {
            assert_eq!(
                fields(&changed(|s| s.speeds_kn.push(bad))),
                ["speeds_kn"],
                "{bad}"
            );
        }
        assert_eq!(
            fields(&changed(|s| s.speeds_kn.push(200.0))),
            Vec::<String>::new()
        );
    }

    #[test]
    fn the_adaptive_resolution_is_in_0_to_10_kn() {
        for bad in [0.0, -0.1, 10.5, f64::NAN, f64::INFINITY] {
            let spec = SweepSpec {
                adaptive_kn: Some(bad),
                ..adaptive()
            };
            assert_eq!(fields(&spec), ["adaptive"], "{bad}");
        }
    }

    #[test]
    fn directions_are_given_and_finite() {
        assert_eq!(
            fields(&changed(|s| s.directions_deg.clear())),
            ["directions_deg"]
        );
        assert_eq!(
            fields(&changed(|s| s.directions_deg.push(f64::NAN))),
            ["directions_deg"]
        );
    }

    #[test]
    fn duration_and_step_are_bounded() {
        for bad in [0.0, -1.0, 86_401.0, f64::NAN] {
            let spec = changed(|s| s.settings.duration_s = bad);
            assert_eq!(fields(&spec)[0], "duration_s", "{bad}");
        }
        for bad in [0.0, 0.5, 1e-5, f64::NAN] {
            assert_eq!(
                fields(&changed(|s| s.settings.dt_s = bad)),
                ["dt_s"],
                "{bad}"
            );
        }
        // each within its range, together more steps than one run may take
        let long = changed(|s| {
            s.settings.duration_s = 86_400.0;
            s.settings.dt_s = 1e-4;
        });
        assert_eq!(fields(&long), ["dt_s"]);
    }

    #[test]
    fn criteria_are_bounded() {
        let with = |max_position_error_loa, max_heading_error_deg| {
            changed(|s| {
                s.settings.criteria = Criteria {
                    max_position_error_loa,
                    max_heading_error_deg,
                    stop_on_failure: true,
                }
            })
        };
        for bad in [0.0, -0.7, f64::INFINITY, f64::NAN] {
            assert_eq!(
                fields(&with(bad, 15.0)),
                ["criteria.max_position_error_loa"]
            );
        }
        for bad in [0.0, 180.5, f64::NAN] {
            assert_eq!(fields(&with(0.7, bad)), ["criteria.max_heading_error_deg"]);
        }
    }

    #[test]
    fn more_than_max_cases_is_refused() {
        let huge = changed(|s| {
            s.speeds_kn = (1..=1000).map(f64::from).map(|v| v / 10.0).collect();
            s.directions_deg = (0..360).map(f64::from).collect();
        });
        let errors = huge.validate().unwrap_err();
        assert_eq!(errors.0[0].field, "speeds_kn");
        assert!(
            errors.0[0].reason.contains("more than the 100000 allowed"),
            "{errors}"
        );
        let many_directions = SweepSpec {
            directions_deg: vec![0.0; MAX_CASES + 1],
            ..adaptive()
        };
        assert_eq!(fields(&many_directions), ["directions_deg"]);
    }

    #[test]
    fn adaptive_starts_where_the_static_polar_has_no_limit_at_30_kn() {
        assert_eq!(
            adaptive_starts(&[Some(9.5), None]),
            [9.5, ADAPTIVE_START_KN]
        );
    }
}
