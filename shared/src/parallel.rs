//! Running cases on all cores with rayon (feature `parallel`): the command line's sweeps and a
//! worker's batches. One case is one task (cases are independent; one case is not split).

use rayon::prelude::*;

use crate::dynamic_capability::{
    AdaptiveLimit, Case, CaseResult, CaseSettings, adaptive_limit, run_case,
};
use crate::simulation::SimulationError;
use crate::vessel::Vessel;

/// Runs cases in parallel, calling `done` after each. Results come back in the order of `cases`.
pub fn run_cases(
    vessel: &Vessel,
    settings: &CaseSettings,
    cases: &[Case],
    done: &(dyn Fn(&CaseResult) + Sync),
) -> Result<Vec<CaseResult>, SimulationError> {
    cases
        .par_iter()
        .map(|case| {
            let result = run_case(vessel, settings, case)?;
            done(&result);
            Ok(result)
        })
        .collect()
}

/// The adaptive search in every direction, directions in parallel and the seeds of each probe in
/// parallel too.
pub fn adaptive_limits(
    vessel: &Vessel,
    settings: &CaseSettings,
    directions_deg: &[f64],
    static_limits_kn: &[f64],
    resolution_kn: f64,
    seeds: u64,
    done: &(dyn Fn(&CaseResult) + Sync),
) -> Result<Vec<AdaptiveLimit>, SimulationError> {
    directions_deg
        .par_iter()
        .zip(static_limits_kn)
        .map(|(&direction, &static_kn)| {
            adaptive_limit(direction, static_kn, resolution_kn, seeds, |batch| {
                run_cases(vessel, settings, batch, done)
            })
        })
        .collect()
}

/// DNV-ST-0111 Level 1 with the directions of each condition on all cores (the same report as
/// `level1::capability::level1`).
pub struct AllCores;

impl crate::level1::capability::DirectionMap for AllCores {
    fn map<T: Send>(
        &self,
        directions_deg: &[f64],
        f: &(dyn Fn(f64) -> Result<T, crate::level1::capability::Level1Error> + Sync),
    ) -> Result<Vec<T>, crate::level1::capability::Level1Error> {
        directions_deg.par_iter().map(|&d| f(d)).collect()
    }
}

/// [`crate::level1::capability::level1`] on all cores.
pub fn level1(
    vessel: &Vessel,
    options: &crate::level1::capability::Level1Options,
) -> Result<crate::level1::capability::Level1Report, crate::level1::capability::Level1Error> {
    crate::level1::capability::level1_with(vessel, options, &AllCores)
}
