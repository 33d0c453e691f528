//! Job requests (sweeps: grid or adaptive; scenarios): parsing with field-named errors, and
//! planning into work items, each with the content hash that lets reruns reuse results.

use dpcap_shared::dynamic_capability::{Case, CaseSettings, grid_cases};
use dpcap_shared::ranges::Values;
use dpcap_shared::scenario::{Criteria, Scenario};
use dpcap_shared::sweep::MAX_CASES;
use dpcap_shared::work::model_version;
use dpcap_shared::{StaticOptions, Vessel, static_polar};
use serde::{Deserialize, Serialize};
use serde_json::json;
use sha2::{Digest, Sha256};

use super::problem::Problem;

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepRequest {
    pub kind: String,
    pub vessel: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub revision: Option<i64>,
    /// Wind speeds of the grid, kn (not needed with `adaptive`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speeds_kn: Option<Values>,
    pub directions_deg: Values,
    pub duration_s: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub criteria: Option<Criteria>,
    /// Adaptive search resolution, kn: per direction a bisection seeded by the static limit
    /// instead of the grid.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub adaptive: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeds: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dt_s: Option<f64>,
}

/// A built-in scenario by name, or a whole scenario document.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ScenarioRef {
    Name(String),
    Inline(Box<Scenario>),
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioRequest {
    pub kind: String,
    pub scenario: ScenarioRef,
    /// The stored vessel to run it on (default: the scenario's own `vessel`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vessel: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub revision: Option<i64>,
}

/// A job request, by its `kind`.
#[derive(Debug, Clone)]
pub enum JobRequest {
    Sweep(SweepRequest),
    Scenario(ScenarioRequest),
}

impl JobRequest {
    /// Parses a JSON body, naming the offending field on errors.
    pub fn parse(text: &str) -> Result<JobRequest, Problem> {
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| Problem::bad_request(format!("malformed JSON: {e}")))?;
        match value.get("kind").and_then(|k| k.as_str()) {
            Some("sweep") => parse_typed(text).map(JobRequest::Sweep),
            Some("scenario") => parse_typed(text).map(JobRequest::Scenario),
            Some(other) => Err(Problem::field(
                "kind",
                format!("must be \"sweep\" or \"scenario\", got \"{other}\""),
            )),
            None => Err(Problem::field("kind", "missing: \"sweep\" or \"scenario\"")),
        }
    }

    pub fn kind(&self) -> &'static str {
        match self {
            JobRequest::Sweep(_) => "sweep",
            JobRequest::Scenario(_) => "scenario",
        }
    }

    /// The vessel name and revision asked for.
    pub fn vessel(&self) -> Result<(String, Option<i64>), Problem> {
        match self {
            JobRequest::Sweep(r) => Ok((r.vessel.clone(), r.revision)),
            JobRequest::Scenario(r) => {
                let name = match (&r.vessel, &r.scenario) {
                    (Some(v), _) => v.clone(),
                    (None, ScenarioRef::Inline(s)) => s.vessel.clone(),
                    (None, ScenarioRef::Name(_)) => scenario_of(r)?.vessel,
                };
                Ok((name, r.revision))
            }
        }
    }

    /// The request as stored: pinned to the revision it runs on.
    pub fn to_stored(&self, revision: i64) -> Result<String, Problem> {
        match self.with_revision(revision) {
            JobRequest::Sweep(r) => serde_json::to_string(&r),
            JobRequest::Scenario(r) => serde_json::to_string(&r),
        }
        .map_err(Problem::internal)
    }

    /// Parses a stored request (its kind known from the job row).
    pub fn from_stored(kind: &str, text: &str) -> Result<JobRequest, Problem> {
        match kind {
            "scenario" => serde_json::from_str(text).map(JobRequest::Scenario),
            _ => serde_json::from_str(text).map(JobRequest::Sweep),
        }
        .map_err(Problem::internal)
    }

    /// With another revision of the same vessel (for a rerun).
    pub fn with_revision(&self, revision: i64) -> JobRequest {
        let mut copy = self.clone();
        match &mut copy {
            JobRequest::Sweep(r) => r.revision = Some(revision),
            JobRequest::Scenario(r) => r.revision = Some(revision),
        }
        copy
    }
}

/// A typed document from JSON text; errors name the field by its path.
pub fn parse_typed<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, Problem> {
    let de = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        Problem::field(
            if path == "." { "body" } else { &path },
            e.inner().to_string(),
        )
    })
}

fn scenario_of(r: &ScenarioRequest) -> Result<Scenario, Problem> {
    let scenario = match &r.scenario {
        ScenarioRef::Inline(s) => (**s).clone(),
        ScenarioRef::Name(name) => dpcap_shared::builtin_scenarios::builtin_scenario(name)
            .ok_or_else(|| {
                Problem::field(
                    "scenario",
                    format!(
                        "no built-in scenario '{name}' (known: {})",
                        dpcap_shared::builtin_scenarios::builtin_scenario_names().join(", ")
                    ),
                )
            })?,
    };
    scenario.validate().map_err(|errors| {
        let prefixed = dpcap_shared::validation::ValidationErrors(
            errors
                .0
                .into_iter()
                .map(|mut e| {
                    e.field = format!("scenario.{}", e.field);
                    e
                })
                .collect(),
        );
        Problem::invalid(&prefixed)
    })?;
    Ok(scenario)
}

/// A checked sweep: its grid and the settings every case runs with.
pub struct PlannedSweep {
    pub speeds_kn: Vec<f64>,
    pub directions_deg: Vec<f64>,
    pub settings: CaseSettings,
    pub adaptive: Option<f64>,
    pub seeds: u64,
    pub cases: Vec<Case>,
}

pub fn plan(request: &SweepRequest) -> Result<PlannedSweep, Problem> {
    let seeds = request.seeds.unwrap_or(1);
    if !(1..=100).contains(&seeds) {
        return Err(Problem::field(
            "seeds",
            format!("must be between 1 and 100, got {seeds}"),
        ));
    }
    let speeds_kn = match (&request.speeds_kn, request.adaptive) {
        (Some(values), _) => values
            .expand("speeds_kn")
            .map_err(|e| Problem::field(&e.field, e.reason))?,
        (None, Some(_)) => vec![],
        (None, None) => {
            return Err(Problem::field(
                "speeds_kn",
                "missing: the wind speeds of the grid (or give adaptive, a resolution in kn)",
            ));
        }
    };
    if let Some(bad) = speeds_kn.iter().find(|s| **s <= 0.0 || **s > 200.0) {
        return Err(Problem::field(
            "speeds_kn",
            format!("wind speeds must be in (0, 200] kn, got {bad}"),
        ));
    }
    if let Some(r) = request.adaptive
        && !(r.is_finite() && r > 0.0 && r <= 10.0)
    {
        return Err(Problem::field(
            "adaptive",
            format!("the resolution must be in (0, 10] kn, got {r}"),
        ));
    }
    let directions_deg = request
        .directions_deg
        .expand("directions_deg")
        .map_err(|e| Problem::field(&e.field, e.reason))?;
    let d = request.duration_s;
    if !(d.is_finite() && d > 0.0 && d <= 86_400.0) {
        return Err(Problem::field(
            "duration_s",
            format!("must be a number of seconds in (0, 86400], got {d}"),
        ));
    }
    let dt = request.dt_s.unwrap_or(0.02);
    if !(dt.is_finite() && (1e-4..=0.1).contains(&dt)) {
        return Err(Problem::field(
            "dt_s",
            format!("must be between 0.0001 and 0.1, got {dt}"),
        ));
    }
    let criteria = request.criteria.clone().unwrap_or_default();
    if !(criteria.max_position_error_loa.is_finite() && criteria.max_position_error_loa > 0.0) {
        return Err(Problem::field(
            "criteria.max_position_error_loa",
            format!("must be > 0, got {}", criteria.max_position_error_loa),
        ));
    }
    if !(criteria.max_heading_error_deg > 0.0 && criteria.max_heading_error_deg <= 180.0) {
        return Err(Problem::field(
            "criteria.max_heading_error_deg",
            format!(
                "must be in (0, 180], got {}",
                criteria.max_heading_error_deg
            ),
        ));
    }
    let total = if request.adaptive.is_some() {
        directions_deg.len() as f64
    } else {
        speeds_kn.len() as f64 * directions_deg.len() as f64 * seeds as f64
    };
    if total > MAX_CASES as f64 {
        return Err(Problem::field(
            if request.adaptive.is_some() {
                "directions_deg"
            } else {
                "speeds_kn"
            },
            format!("the grid has {total} cases, more than the {MAX_CASES} allowed per job"),
        ));
    }
    let settings = CaseSettings {
        duration_s: d,
        dt_s: dt,
        criteria,
        ..CaseSettings::default()
    };
    let cases = if request.adaptive.is_some() {
        vec![]
    } else {
        grid_cases(&speeds_kn, &directions_deg, seeds)
    };
    Ok(PlannedSweep {
        speeds_kn,
        directions_deg,
        settings,
        adaptive: request.adaptive,
        seeds,
        cases,
    })
}

/// A job's work items as stored: the JSON fields they share and each one's own, with its hash.
pub struct WorkItems {
    pub base: String,
    /// (own fields as a JSON object, content hash)
    pub cases: Vec<(String, String)>,
}

/// SHA-256 (hex) of everything a work item's outcome depends on: the model version, the
/// shared fields (vessel revision's content, settings: environment, controller, duration) and
/// the item's own (speed, direction, seed).
pub fn content_hash(base_digest: &[u8], own: &str) -> String {
    let mut h = Sha256::new();
    h.update(base_digest);
    h.update(own.as_bytes());
    hex::encode(h.finalize())
}

fn digest_of_base(base: &str) -> Vec<u8> {
    let mut h = Sha256::new();
    h.update(model_version().as_bytes());
    h.update(b"\n");
    h.update(base.as_bytes());
    h.update(b"\n");
    h.finalize().to_vec()
}

fn items(base: serde_json::Value, own: Vec<serde_json::Value>) -> WorkItems {
    let base = base.to_string();
    let digest = digest_of_base(&base);
    let cases = own
        .into_iter()
        .map(|v| {
            let text = v.to_string();
            let hash = content_hash(&digest, &text);
            (text, hash)
        })
        .collect();
    WorkItems { base, cases }
}

/// The work items of a planned sweep on a vessel. Adaptive sweeps are one item per direction,
/// starting from the static limit (30 kn where there is none, as `dpcap sweep --adaptive`).
pub fn sweep_items(vessel: &Vessel, planned: &PlannedSweep) -> Result<WorkItems, Problem> {
    match planned.adaptive {
        None => Ok(items(
            json!({"kind": "case", "vessel": vessel, "settings": planned.settings}),
            planned.cases.iter().map(|c| json!({"case": c})).collect(),
        )),
        Some(resolution_kn) => {
            let statics = static_polar(
                vessel,
                &StaticOptions {
                    directions_deg: planned.directions_deg.clone(),
                    ..StaticOptions::default()
                },
            )
            .map_err(|e| Problem::from_field_message(&e.to_string(), "vessel"))?;
            let own = planned
                .directions_deg
                .iter()
                .zip(&statics.limit_wind_kn)
                .map(|(d, l)| json!({"direction_deg": d, "static_limit_kn": l.unwrap_or(30.0)}))
                .collect();
            Ok(items(
                json!({"kind": "adaptive", "vessel": vessel, "settings": planned.settings,
                       "resolution_kn": resolution_kn, "seeds": planned.seeds}),
                own,
            ))
        }
    }
}

/// The one work item of a scenario job.
pub fn scenario_items(vessel: &Vessel, request: &ScenarioRequest) -> Result<WorkItems, Problem> {
    let mut scenario = scenario_of(request)?;
    scenario.vessel = vessel.name.clone();
    Ok(items(
        json!({"kind": "scenario", "vessel": vessel, "scenario": scenario}),
        vec![json!({})],
    ))
}

/// Plans any job on its vessel.
pub fn job_items(vessel: &Vessel, request: &JobRequest) -> Result<WorkItems, Problem> {
    match request {
        JobRequest::Sweep(r) => sweep_items(vessel, &plan(r)?),
        JobRequest::Scenario(r) => scenario_items(vessel, r),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dpcap_shared::work::Work;

    fn merged(base: &str, own: &str) -> Work {
        let mut value: serde_json::Value = serde_json::from_str(base).unwrap();
        let own: serde_json::Value = serde_json::from_str(own).unwrap();
        for (k, v) in own.as_object().unwrap() {
            value[k] = v.clone();
        }
        serde_json::from_value(value).unwrap()
    }

    fn sweep(json: &str) -> SweepRequest {
        match JobRequest::parse(json).unwrap() {
            JobRequest::Sweep(r) => r,
            JobRequest::Scenario(_) => panic!("not a sweep"),
        }
    }

    #[test]
    fn grid_items_are_cases_and_their_hashes_follow_their_inputs() {
        let vessel = Vessel::builtin("tug-model").unwrap();
        let r = sweep(
            r#"{"kind":"sweep","vessel":"tug-model","speeds_kn":[5,6],"directions_deg":[0,90],"duration_s":60}"#,
        );
        let a = sweep_items(&vessel, &plan(&r).unwrap()).unwrap();
        assert_eq!(a.cases.len(), 4);
        assert!(
            matches!(merged(&a.base, &a.cases[3].0), Work::Case(c) if c.case.speed_kn == 6.0 && c.case.direction_deg == 90.0)
        );
        let again = sweep_items(&vessel, &plan(&r).unwrap()).unwrap();
        assert_eq!(a.cases, again.cases, "same inputs, same hashes");
        let hashes: std::collections::HashSet<_> = a.cases.iter().map(|c| &c.1).collect();
        assert_eq!(hashes.len(), 4, "every case its own hash");
        let mut changed = vessel.clone();
        changed.thrusters[0].diameter *= 1.01;
        let b = sweep_items(&changed, &plan(&r).unwrap()).unwrap();
        assert!(
            a.cases.iter().zip(&b.cases).all(|(x, y)| x.1 != y.1),
            "a thruster change changes every hash"
        );
        let longer = sweep(
            r#"{"kind":"sweep","vessel":"tug-model","speeds_kn":[5,6],"directions_deg":[0,90],"duration_s":61}"#,
        );
        let c = sweep_items(&vessel, &plan(&longer).unwrap()).unwrap();
        assert!(
            a.cases.iter().zip(&c.cases).all(|(x, y)| x.1 != y.1),
            "the duration is an input"
        );
    }

    #[test]
    fn adaptive_items_are_directions_and_scenarios_one_item() {
        let vessel = Vessel::builtin("tug-model").unwrap();
        let r = sweep(
            r#"{"kind":"sweep","vessel":"tug-model","adaptive":0.5,"directions_deg":{"from":0,"to":180,"step":90},"duration_s":60}"#,
        );
        let a = sweep_items(&vessel, &plan(&r).unwrap()).unwrap();
        assert_eq!(a.cases.len(), 3);
        assert!(
            matches!(merged(&a.base, &a.cases[1].0), Work::Adaptive(x) if x.direction_deg == 90.0 && x.static_limit_kn > 1.0)
        );
        let JobRequest::Scenario(s) =
            JobRequest::parse(r#"{"kind":"scenario","scenario":"paper-joystick"}"#).unwrap()
        else {
            panic!("not a scenario")
        };
        let items = scenario_items(&vessel, &s).unwrap();
        assert_eq!(items.cases.len(), 1);
        assert!(matches!(
            merged(&items.base, &items.cases[0].0),
            Work::Scenario(_)
        ));
    }

    #[test]
    fn bad_requests_name_their_field() {
        let field = |json: &str| match JobRequest::parse(json) {
            Ok(JobRequest::Sweep(r)) => plan(&r).err().map(|p| p.errors[0].field.clone()),
            Ok(JobRequest::Scenario(r)) => scenario_of(&r).err().map(|p| p.errors[0].field.clone()),
            Err(p) => p.errors.first().map(|e| e.field.clone()),
        };
        assert_eq!(field(r#"{"kind":"mission"}"#).as_deref(), Some("kind"));
        assert_eq!(
            field(r#"{"kind":"sweep","vessel":"t","directions_deg":[0],"duration_s":60}"#)
                .as_deref(),
            Some("speeds_kn")
        );
        assert_eq!(field(r#"{"kind":"sweep","vessel":"t","speeds_kn":[1],"directions_deg":[0],"duration_s":-1}"#).as_deref(), Some("duration_s"));
        assert_eq!(
            field(
                r#"{"kind":"sweep","vessel":"t","adaptive":0,"directions_deg":[0],"duration_s":60}"#
            )
            .as_deref(),
            Some("adaptive")
        );
        assert_eq!(
            field(r#"{"kind":"scenario","scenario":"no-such"}"#).as_deref(),
            Some("scenario")
        );
        assert_eq!(field(r#"{"kind":"scenario","scenario":{"name":"x","duration_s":-5,"mode":{"kind":"free_floating"}}}"#).as_deref(), Some("scenario.duration_s"));
    }
}
