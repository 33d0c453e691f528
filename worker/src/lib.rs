//! dpcap worker: runs simulation cases on its cores with rayon, in process (`dpcap sweep`) or
//! taking them from the dpcap server over zenoh (`dpcap-worker`, and the server's embedded
//! workers).

pub mod process;
pub mod protocol;
pub mod serve;
pub mod worker_main;
pub mod zenoh_config;

use dpcap_shared::dynamic_capability::{
    AdaptiveLimit, Case, CaseResult, CaseSettings, adaptive_limit, run_case,
};
use dpcap_shared::simulation::SimulationError;
use dpcap_shared::vessel::Vessel;
use rayon::prelude::*;

/// Runs cases in parallel, one per rayon task (cases are independent; one case is not split),
/// calling `done` after each. Results come back in the order of `cases`.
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
