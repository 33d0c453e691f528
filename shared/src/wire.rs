//! What travels between the service and its workers: a case to run and its result.

use serde::{Deserialize, Serialize};

use crate::dynamic_capability::{Case, CaseResult, CaseSettings, case_scenario};
use crate::simulation::{SimulationError, TimeSeries, simulate};
use crate::vessel::Vessel;

/// Everything a worker needs to run one sweep case, whatever machine it is on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseInput {
    pub vessel: Vessel,
    pub settings: CaseSettings,
    pub case: Case,
}

/// A case's outcome: the summary row and the recorded time series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseOutput {
    pub result: CaseResult,
    pub series: TimeSeries,
}

/// Runs one case (the same computation as `dynamic_capability::run_case`, keeping the series).
pub fn run_case_input(input: &CaseInput) -> Result<CaseOutput, SimulationError> {
    let run = simulate(
        &input.vessel,
        &case_scenario(&input.vessel, &input.settings, &input.case),
    )?;
    let s = &run.summary;
    let result = CaseResult {
        speed_kn: input.case.speed_kn,
        direction_deg: input.case.direction_deg,
        seed: input.case.seed,
        passed: s.passed,
        max_position_error_m: s.max_position_error_m,
        max_heading_error_deg: s.max_heading_error_deg,
        failure_time_s: s.failure_time_s,
        simulated_s: s.simulated_s,
    };
    Ok(CaseOutput {
        result,
        series: run.series,
    })
}
