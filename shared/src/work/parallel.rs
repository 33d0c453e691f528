//! Running cases on all cores with rayon (feature `parallel`): the command line's sweeps and a
//! worker's batches. One case is one task (cases are independent; one case is not split).

use rayon::prelude::*;

use crate::capability::dynamic_capability::{
    AdaptiveLimit, Case, CaseResult, CaseSettings, adaptive_limit, run_case,
};
use crate::simulation::runner::SimulationError;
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
/// `capability::level1::capability::level1`).
pub struct AllCores;

impl crate::capability::level1::capability::DirectionMap for AllCores {
    fn map<T: Send>(
        &self,
        directions_deg: &[f64],
        f: &(dyn Fn(f64) -> Result<T, crate::capability::level1::capability::Level1Error> + Sync),
    ) -> Result<Vec<T>, crate::capability::level1::capability::Level1Error> {
        directions_deg.par_iter().map(|&d| f(d)).collect()
    }
}

/// [`crate::capability::level1::capability::level1`] on all cores.
pub fn level1(
    vessel: &Vessel,
    options: &crate::capability::level1::capability::Level1Options,
) -> Result<
    crate::capability::level1::capability::Level1Report,
    crate::capability::level1::capability::Level1Error,
> {
    crate::capability::level1::capability::level1_with(vessel, options, &AllCores)
}

/// [`crate::capability::level3::level3`] on all cores: every (condition, direction) search in parallel (a
/// study has 36 per condition), the seeds of a probe one after the other up to the first lost, as
/// a service worker runs them. The same report as on one core: each case depends only
/// on its inputs and seed.
pub fn level3(
    vessel: &Vessel,
    options: &crate::capability::level3::Level3Options,
    done: &(dyn Fn(&crate::capability::level3::Level3CaseResult) + Sync),
) -> Result<crate::capability::level3::Level3Report, SimulationError> {
    use crate::capability::level3::{
        conditions, report, run_case, run_until_lost, search_direction, start_numbers,
    };
    let r = options.resolve(vessel);
    let conditions = conditions(vessel, options.failures);
    let starts = start_numbers(vessel, &options.directions_deg);
    let jobs: Vec<(usize, usize)> = (0..conditions.len())
        .flat_map(|c| (0..options.directions_deg.len()).map(move |k| (c, k)))
        .collect();
    let found = jobs
        .par_iter()
        .map(|&(c, k)| {
            search_direction(
                options.directions_deg[k],
                conditions[c].as_deref(),
                starts[k],
                options.seeds,
                &r,
                |batch| {
                    run_until_lost(batch, |case| {
                        let result = run_case(vessel, options, &r, case)?;
                        done(&result);
                        Ok(result)
                    })
                },
            )
        })
        .collect::<Result<Vec<_>, SimulationError>>()?;
    let mut limits: Vec<Vec<_>> = conditions.iter().map(|_| vec![]).collect();
    for ((c, _), limit) in jobs.iter().zip(found) {
        limits[*c].push(limit);
    }
    Ok(report(vessel, options, &conditions, &limits))
}

/// Steps of a series per task of [`site_utilisation_table`]: a few milliseconds of work each.
const SITE_CHUNK: usize = 64;

/// [`crate::capability::site::operability::utilisation_table`] on all cores: chunks of steps of
/// every condition in parallel. The same table as on one core (each step depends only on its
/// weather).
pub fn site_utilisation_table(
    model: &crate::capability::site::utilisation::SiteModel,
    series: &crate::capability::site::operability::Series,
    headings_deg: &[f64],
    failures: bool,
) -> Result<
    crate::capability::site::operability::UtilisationTable,
    crate::capability::site::utilisation::SiteError,
> {
    use crate::capability::site::operability::{UtilisationTable, utilisation_rows};
    let count = if failures { model.cases.len() } else { 1 };
    let chunks: Vec<(usize, usize)> = (0..count)
        .flat_map(|c| {
            (0..series.weather.len())
                .step_by(SITE_CHUNK)
                .map(move |s| (c, s))
        })
        .collect();
    let rows = chunks
        .par_iter()
        .map(|&(case, start)| {
            let end = (start + SITE_CHUNK).min(series.weather.len());
            utilisation_rows(model, case, &series.weather[start..end], headings_deg)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut cases: Vec<(Option<String>, Vec<f64>)> = (0..count)
        .map(|c| (model.cases[c].group.clone(), vec![]))
        .collect();
    for ((case, _), part) in chunks.iter().zip(rows) {
        cases[*case].1.extend(part);
    }
    Ok(UtilisationTable {
        headings_deg: headings_deg.to_vec(),
        cases,
    })
}

/// A study's variants on all cores (each variant's directions in order): the same answer as
/// [`crate::capability::study::VariantsInOrder`], each variant depending on its inputs only.
pub struct AllVariants;

impl crate::capability::study::VariantMap for AllVariants {
    fn map(
        &self,
        count: usize,
        f: &(dyn Fn(usize) -> crate::capability::study::Variant + Sync),
    ) -> Vec<crate::capability::study::Variant> {
        (0..count).into_par_iter().map(f).collect()
    }
}
