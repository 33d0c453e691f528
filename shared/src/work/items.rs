//! What travels between the service and its workers: a piece of work (a sweep case, one
//! direction's adaptive search, one direction of a Level 3 study, a chunk of an operability
//! question, one variant of a design study, or a whole scenario) and its
//! outcome. A work item carries
//! everything it depends on (vessel, settings, seed), so its outcome depends on nothing else:
//! whichever worker runs it, in whatever order.

use serde::{Deserialize, Serialize};

use crate::base::validation::{FieldError, ValidationErrors};
use crate::capability::dynamic_capability::{
    AdaptiveLimit, Case, CaseResult, CaseSettings, adaptive_limit, run_case, run_case_recorded,
};
use crate::capability::level3::{DirectionLimit, Level3Options, search_direction};
use crate::capability::site::operability::{rows_to_wire, utilisation_rows};
use crate::capability::site::utilisation::{SiteError, SiteModel, SiteOptions};
use crate::capability::site::weather::WeatherState;
use crate::capability::study::{Variant, VariantInput, run_variant};
use crate::simulation::runner::{Run, SimulationError, TimeSeries, simulate};
use crate::simulation::scenario::Scenario;
use crate::vessel::Vessel;

/// The model identity stored with every result and part of every work item's content hash:
/// the crate version and a fingerprint of the model crate's sources, data tables and built-in
/// vessels (`build.rs`). Derived rather than bumped by hand so that any change to the model
/// yields a new identity: results stored by other code are never reused by a rerun, and a
/// worker built from other sources is never leased work. A change that alters no result (a
/// comment) also changes it, costing only a recomputation.
pub fn model_version() -> String {
    format!(
        "dpcap-shared {} model {}",
        env!("CARGO_PKG_VERSION"),
        MODEL_FINGERPRINT
    )
}

/// The first 16 hex digits of the SHA-256 over the model crate's files (`build.rs`).
pub const MODEL_FINGERPRINT: &str = env!("DPCAP_MODEL_FINGERPRINT");

/// Everything a worker needs to run one sweep case, whatever machine it is on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseInput {
    pub vessel: Vessel,
    pub settings: CaseSettings,
    pub case: Case,
}

/// One direction of an adaptive sweep: the search of `dynamic_capability::adaptive_limit`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdaptiveInput {
    pub vessel: Vessel,
    pub settings: CaseSettings,
    pub direction_deg: f64,
    /// Where the search starts, kn.
    pub static_limit_kn: f64,
    pub resolution_kn: f64,
    pub seeds: u64,
}

/// One direction of a DNV-ST-0111 Level 3 study in one condition (intact, or `group` lost):
/// the search of `level3::search_direction`, from DP number `start`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Level3Input {
    pub vessel: Vessel,
    pub options: Level3Options,
    pub direction_deg: f64,
    #[serde(default)]
    pub group: Option<String>,
    pub start: u8,
}

/// A Level 3 direction's outcome: its limit with every run of the search, and the footprint of
/// the worst realisation at the limit (none where nothing holds).
#[derive(Debug, Clone, PartialEq)]
pub struct Level3Output {
    pub limit: DirectionLimit,
    pub footprint: Option<TimeSeries>,
}

/// One time-domain scenario run on a vessel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioInput {
    pub vessel: Vessel,
    pub scenario: Scenario,
}

/// A chunk of a weather series for one condition of a site question: the utilisation of each
/// step at every heading (`capability::site::operability::utilisation_rows`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OperabilityInput {
    pub vessel: Vessel,
    pub site: SiteOptions,
    pub headings_deg: Vec<f64>,
    /// The condition: 0 intact, then the redundancy groups in the vessel's order.
    pub case: usize,
    /// The chunk's steps (null: skipped).
    pub weather: Vec<Option<WeatherState>>,
}

/// A unit of work for a worker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Work {
    Case(Box<CaseInput>),
    Adaptive(Box<AdaptiveInput>),
    Level3(Box<Level3Input>),
    Scenario(Box<ScenarioInput>),
    Operability(Box<OperabilityInput>),
    /// One variant of a design study.
    Study(Box<VariantInput>),
}

impl Work {
    /// Parses a work item's JSON, the same as serde's derive: the tag first, then the variant's
    /// fields straight into their type. The derive of an internally tagged enum buffers the
    /// whole item (the vessel's kilobytes) in an intermediate tree before it reads the tag: a
    /// tenth of a one-step case's time on a worker (`docs/benchmarks.md`).
    pub fn from_json(text: &str) -> Result<Work, serde_json::Error> {
        #[derive(Deserialize)]
        struct Tag<'a> {
            #[serde(borrow)]
            kind: std::borrow::Cow<'a, str>,
        }
        fn boxed<T: serde::de::DeserializeOwned>(
            text: &str,
            variant: fn(Box<T>) -> Work,
        ) -> Result<Work, serde_json::Error> {
            serde_json::from_str::<T>(text).map(|v| variant(Box::new(v)))
        }
        const KINDS: &[&str] = &[
            "case",
            "adaptive",
            "level3",
            "scenario",
            "operability",
            "study",
        ];
        let tag: Tag = serde_json::from_str(text)?;
        match tag.kind.as_ref() {
            "case" => boxed(text, Work::Case),
            "adaptive" => boxed(text, Work::Adaptive),
            "level3" => boxed(text, Work::Level3),
            "scenario" => boxed(text, Work::Scenario),
            "operability" => boxed(text, Work::Operability),
            "study" => boxed(text, Work::Study),
            other => Err(serde::de::Error::unknown_variant(other, KINDS)),
        }
    }
}

/// Why a work item could not run.
#[derive(Debug, thiserror::Error)]
pub enum WorkError {
    #[error(transparent)]
    Simulation(#[from] SimulationError),
    #[error(transparent)]
    Site(#[from] SiteError),
}

/// A sweep case's outcome: the summary row and the recorded time series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseOutput {
    pub result: CaseResult,
    pub series: TimeSeries,
}

/// What a work item produced.
#[derive(Debug, Clone, PartialEq)]
pub enum WorkOutput {
    Case(CaseOutput),
    Adaptive(AdaptiveLimit),
    Level3(Level3Output),
    Scenario(Run),
    /// Step-major utilisation of a chunk ([`rows_to_wire`]'s encoding).
    Operability(Vec<Option<f64>>),
    /// A study's variant (its failure to validate included: that is its result).
    Study(Box<Variant>),
}

impl WorkOutput {
    /// The summary as JSON: a `CaseResult`, an `AdaptiveLimit` or a scenario's `Summary`.
    pub fn result_json(&self) -> Result<String, serde_json::Error> {
        match self {
            WorkOutput::Case(o) => serde_json::to_string(&o.result),
            WorkOutput::Adaptive(a) => serde_json::to_string(a),
            WorkOutput::Level3(l) => serde_json::to_string(&l.limit),
            WorkOutput::Scenario(r) => serde_json::to_string(&r.summary),
            WorkOutput::Operability(rows) => serde_json::to_string(rows),
            WorkOutput::Study(v) => serde_json::to_string(v),
        }
    }

    /// The recorded time series, when the work records one (an adaptive search keeps only its
    /// case summaries, a Level 3 search its worst realisation's footprint).
    pub fn series(&self) -> Option<&TimeSeries> {
        match self {
            WorkOutput::Case(o) => Some(&o.series),
            WorkOutput::Adaptive(_) => None,
            WorkOutput::Level3(l) => l.footprint.as_ref(),
            WorkOutput::Scenario(r) => Some(&r.series),
            WorkOutput::Operability(_) | WorkOutput::Study(_) => None,
        }
    }
}

/// Runs one work item on the calling thread.
pub fn run_work(work: &Work) -> Result<WorkOutput, WorkError> {
    Ok(match work {
        Work::Case(input) => WorkOutput::Case(run_case_input(input)?),
        Work::Adaptive(a) => WorkOutput::Adaptive(adaptive_limit(
            a.direction_deg,
            a.static_limit_kn,
            a.resolution_kn,
            a.seeds,
            |batch| {
                batch
                    .iter()
                    .map(|case| run_case(&a.vessel, &a.settings, case))
                    .collect()
            },
        )?),
        Work::Level3(input) => WorkOutput::Level3(run_level3(input)?),
        Work::Scenario(s) => WorkOutput::Scenario(simulate(&s.vessel, &s.scenario)?),
        Work::Operability(o) => {
            let model = SiteModel::new(&o.vessel, o.site)?;
            if o.case >= model.cases.len() {
                return Err(WorkError::Site(SiteError::Invalid(ValidationErrors(vec![
                    FieldError::new(
                        "case",
                        format!("the vessel has {} conditions", model.cases.len()),
                    ),
                ]))));
            }
            let rows = utilisation_rows(&model, o.case, &o.weather, &o.headings_deg)?;
            WorkOutput::Operability(rows_to_wire(&rows))
        }
        // one variant per thread: its directions in order
        Work::Study(input) => WorkOutput::Study(Box::new(run_variant(
            input,
            &crate::capability::level1::capability::InOrder,
        ))),
    })
}

/// One Level 3 direction: the search (its seeds one after the other up to the first lost: a
/// worker runs one item per thread), keeping the footprint of every run that held; the worst
/// realisation at the limit's is the item's series.
pub fn run_level3(input: &Level3Input) -> Result<Level3Output, SimulationError> {
    use crate::capability::level3::{footprint_of, run_case_recorded, run_until_lost};
    let (vessel, options) = (&input.vessel, &input.options);
    let r = options.resolve(vessel);
    let mut held: Vec<(crate::capability::level3::Level3Case, TimeSeries)> = vec![];
    let limit = search_direction(
        input.direction_deg,
        input.group.as_deref(),
        input.start,
        options.seeds,
        &r,
        |batch| {
            run_until_lost(batch, |case| {
                let (result, series) = run_case_recorded(vessel, options, &r, case)?;
                if result.passed {
                    held.push((case.clone(), footprint_of(series, vessel, &r)));
                }
                Ok::<_, SimulationError>(result)
            })
        },
    )?;
    let footprint = limit.worst().and_then(|worst| {
        held.into_iter()
            .find(|(case, _)| *case == worst.case)
            .map(|(_, series)| series)
    });
    Ok(Level3Output { limit, footprint })
}

/// The time series a finished work item recorded, computed again from its inputs and its
/// summary (`WorkOutput::result_json`): a case's result depends only on its inputs and seed, so
/// the same model gives the same series bit for bit. A Level 3 search reruns only its worst
/// realisation at the limit. None where the item records none (an adaptive search, a Level 3
/// direction where nothing held).
pub fn recompute_series(work: &Work, summary_json: &str) -> Result<Option<TimeSeries>, String> {
    match work {
        Work::Case(input) => run_case_input(input)
            .map(|o| Some(o.series))
            .map_err(|e| e.to_string()),
        Work::Adaptive(_) | Work::Operability(_) | Work::Study(_) => Ok(None),
        Work::Scenario(s) => simulate(&s.vessel, &s.scenario)
            .map(|r| Some(r.series))
            .map_err(|e| e.to_string()),
        Work::Level3(input) => {
            let limit: DirectionLimit =
                serde_json::from_str(summary_json).map_err(|e| format!("stored summary: {e}"))?;
            let Some(worst) = limit.worst() else {
                return Ok(None);
            };
            let r = input.options.resolve(&input.vessel);
            let (_, series) = crate::capability::level3::run_case_recorded(
                &input.vessel,
                &input.options,
                &r,
                &worst.case,
            )
            .map_err(|e| e.to_string())?;
            Ok(Some(crate::capability::level3::footprint_of(
                series,
                &input.vessel,
                &r,
            )))
        }
    }
}

/// Runs one case, keeping its time series.
pub fn run_case_input(input: &CaseInput) -> Result<CaseOutput, SimulationError> {
    let (result, series) = run_case_recorded(&input.vessel, &input.settings, &input.case)?;
    Ok(CaseOutput { result, series })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::builtin_scenarios::builtin_scenario;

    fn case_work() -> Work {
        Work::Case(Box::new(CaseInput {
            vessel: Vessel::builtin("tug-model").unwrap(),
            settings: CaseSettings::default(),
            case: Case {
                speed_kn: 12.5,
                direction_deg: 30.0,
                seed: 7,
            },
        }))
    }

    /// `Work::from_json` reads what serde's derive reads, the tag anywhere in the object.
    #[test]
    fn work_items_parse_as_the_derive_parses_them() {
        let scenario_name = crate::simulation::builtin_scenarios::builtin_scenario_names()
            .into_iter()
            .next()
            .unwrap();
        let scenario = Work::Scenario(Box::new(ScenarioInput {
            vessel: Vessel::builtin("tug-model").unwrap(),
            scenario: builtin_scenario(&scenario_name).unwrap(),
        }));
        for work in [case_work(), scenario] {
            let text = serde_json::to_string(&work).unwrap();
            let derived: Work = serde_json::from_str(&text).unwrap();
            assert_eq!(Work::from_json(&text).unwrap(), derived);
            assert_eq!(derived, work);
            // the tag last, as a job's shared fields joined with a case's own may put it
            let mut object: serde_json::Map<String, serde_json::Value> =
                serde_json::from_str(&text).unwrap();
            let kind = object.remove("kind").unwrap();
            object.insert("kind".into(), kind);
            let moved = serde_json::to_string(&object).unwrap();
            assert_eq!(Work::from_json(&moved).unwrap(), work);
        }
    }

    #[test]
    fn a_work_item_of_no_known_kind_is_refused_naming_it() {
        let text = serde_json::to_string(&case_work()).unwrap();
        let other = text.replacen("\"kind\":\"case\"", "\"kind\":\"polar\"", 1);
        let e = Work::from_json(&other).unwrap_err().to_string();
        assert!(e.contains("unknown variant `polar`"), "{e}");
        let none = text.replacen("\"kind\":\"case\",", "", 1);
        let e = Work::from_json(&none).unwrap_err().to_string();
        assert!(e.contains("missing field `kind`"), "{e}");
        let broken = Work::from_json("{\"kind\":\"case\",\"vessel\":1}").unwrap_err();
        assert!(
            broken.to_string().contains("expected struct Vessel"),
            "{broken}"
        );
    }
}
