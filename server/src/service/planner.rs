//! The planner: job requests (sweeps: grid or adaptive; scenarios) parsed with field-named
//! errors, and planned into work items, each with the content hash that lets reruns reuse
//! results. The request types are the API's documented request bodies (`ToSchema`, with the
//! limits `plan` enforces stated in the schema: `super::schema`).

use dpcap_shared::base::validation::ValidationErrors;
use dpcap_shared::capability::dynamic_capability::CaseSettings;
use dpcap_shared::capability::site::builtin_sites::BuiltinSite;
use dpcap_shared::capability::site::operability::Series;
use dpcap_shared::capability::site::scatter::scatter_weather;
use dpcap_shared::capability::site::weather::WeatherState;
use dpcap_shared::capability::study::objectives::StudyWeather;
use dpcap_shared::simulation::scenario::{Criteria, Scenario};
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::items::model_version;
use dpcap_shared::work::ranges::Values;
use dpcap_shared::work::sweep::{SweepSpec, adaptive_starts};
use dpcap_shared::{StaticOptions, Vessel, static_polar};
use serde::{Deserialize, Serialize};
use serde_json::json;
use sha2::{Digest, Sha256};
use utoipa::ToSchema;

use super::extract::parse_typed;
use super::problem::Problem;
use super::schema;
use super::status::JobKind;

/// The `kind` of a sweep request: `"sweep"`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SweepTag {
    Sweep,
}

/// The `kind` of a scenario request: `"scenario"`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ScenarioTag {
    Scenario,
}

/// A sweep: the grid (or, with `adaptive`, a search per direction) of station-keeping runs. A
/// job holds at most 100,000 cases (speeds x directions x seeds; adaptive: directions).
#[derive(Debug, Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepRequest {
    pub kind: SweepTag,
    /// A stored vessel's name.
    pub vessel: String,
    /// The vessel's revision (default: the newest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub revision: Option<i64>,
    /// Mean wind speeds of the grid, kn, in (0, 200] (not needed with `adaptive`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = schema::speeds)]
    pub speeds_kn: Option<Values>,
    /// Directions the wind comes from, deg.
    #[schema(schema_with = schema::directions)]
    pub directions_deg: Values,
    /// Length of each run, s, in (0, 86400]; duration_s / dt_s at most 5 million steps.
    #[schema(exclusive_minimum = 0.0, maximum = 86400.0)]
    pub duration_s: f64,
    /// Failure criteria (default: 0.7 Loa, 15 deg, stop at the first failure).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = schema::criteria)]
    pub criteria: Option<Criteria>,
    /// Adaptive search resolution, kn, in (0, 10]: per direction a bisection seeded by the
    /// static limit instead of the grid.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 10.0)]
    pub adaptive: Option<f64>,
    /// Gust seeds per case, 1 to 100 (the worst counts).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1, maximum = 100)]
    pub seeds: Option<u64>,
    /// Integration step, s, in [0.0001, 0.2] (default 0.1 s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 0.0001, maximum = 0.2)]
    pub dt_s: Option<f64>,
    /// A redundancy group lost in every case at `at_s` s: failure transients.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failure: Option<dpcap_shared::simulation::scenario::FailureSpec>,
}

/// The `kind` of a Level 3 request: `"level3"`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Level3Tag {
    Level3,
}

/// A DNV-ST-0111 Level 3 study, as `dpcap level3`: per direction and condition (intact, and with
/// `options.failures` each redundancy group lost) the highest DP number whose runs hold the
/// position within 5 m and the heading within 3 deg, the worst of the seeds. One work item per
/// direction and condition, searched on a worker. `GET /api/v1/jobs/{id}/level3` is the report.
#[derive(Debug, Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Level3Request {
    pub kind: Level3Tag,
    /// A stored vessel's name; it must be simulatable.
    pub vessel: String,
    /// The vessel's revision (default: the newest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub revision: Option<i64>,
    /// How the study runs (absent: every default: 36 directions, 3 seeds, 3 h, intact only).
    #[serde(default)]
    pub options: dpcap_shared::capability::level3::Level3Options,
}

/// The `kind` of an operability request: `"operability"`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum OperabilityTag {
    Operability,
}

/// Operability at a site, as `dpcap operability`: per heading (fixed, and the best each hour)
/// and condition the share of a hindcast's hours, or of a built-in site's probability, the
/// vessel keeps position. The work items are chunks of hours (or the site's cells) of one
/// condition (every heading); `GET /api/v1/jobs/{id}/operability` is the answer.
#[derive(Debug, Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct OperabilityJobRequest {
    pub kind: OperabilityTag,
    /// A stored vessel's name; it needs the Level 1 data only.
    pub vessel: String,
    /// The vessel's revision (default: the newest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub revision: Option<i64>,
    /// A stored hindcast's id (`POST /api/v1/hindcasts`); or `site`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hindcast: Option<String>,
    /// A built-in site's name (`north-atlantic`, `north-pacific`: Bales 1983's open-ocean
    /// annual sea states, a scatter without directions); or `hindcast`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub site: Option<String>,
    #[serde(default)]
    pub options: OperabilityJobOptions,
}

/// The question's options (every one has a default).
#[derive(Debug, Clone, Serialize, Deserialize, ToSchema)]
#[serde(default, deny_unknown_fields)]
pub struct OperabilityJobOptions {
    /// The vessel's headings, deg clockwise from north (default 0 to 350 by 10), at most 720.
    #[schema(schema_with = schema::directions)]
    pub headings_deg: Values,
    /// Every redundancy group's loss and the worst case too.
    pub failures: bool,
    /// Workable where the utilisation is at most this, in (0, 10] (default 1).
    #[schema(exclusive_minimum = 0.0, maximum = 10.0)]
    pub utilisation_limit: f64,
    /// A weather window's length, h.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub window_hours: Option<f64>,
    /// The best heading within [from, to] (deg, clockwise) too.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sector_deg: Option<[f64; 2]>,
    /// The factor on the environmental loads (default 1.25) and the edition, and a constant
    /// external force.
    #[schema(value_type = Object)]
    pub site: dpcap_shared::capability::site::utilisation::SiteOptions,
}

impl Default for OperabilityJobOptions {
    fn default() -> Self {
        OperabilityJobOptions {
            headings_deg: Values::Range {
                from: 0.0,
                to: 350.0,
                step: 10.0,
            },
            failures: false,
            utilisation_limit: 1.0,
            window_hours: None,
            sector_deg: None,
            site: Default::default(),
        }
    }
}

impl OperabilityJobOptions {
    /// The model's request, errors under `options.`.
    pub fn request(
        &self,
    ) -> Result<dpcap_shared::capability::site::operability::OperabilityRequest, Problem> {
        use dpcap_shared::capability::site::operability::{OperabilityOptions, OperabilityRequest};
        let headings_deg = self
            .headings_deg
            .expand("options.headings_deg")
            .map_err(|e| Problem::invalid(&ValidationErrors(vec![e])))?;
        let request = OperabilityRequest {
            headings_deg,
            failures: self.failures,
            options: OperabilityOptions {
                utilisation_limit: self.utilisation_limit,
                window_hours: self.window_hours,
                sector_deg: self.sector_deg.map(|[a, b]| (a, b)),
            },
        };
        request.check().map_err(|mut errors| {
            errors
                .0
                .iter_mut()
                .for_each(|e| e.field = format!("options.{}", e.field));
            Problem::invalid(&errors)
        })?;
        Ok(request)
    }
}

/// Hours of a hindcast per operability work item: every heading of one condition, tens of
/// milliseconds of work.
pub const OPERABILITY_CHUNK: usize = 96;

/// Where an operability question's weather comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum WeatherSource<'a> {
    Hindcast(&'a str),
    Site(&'a str),
}

impl OperabilityJobRequest {
    /// The hindcast or the site: exactly one is given.
    pub fn weather_source(&self) -> Result<WeatherSource<'_>, Problem> {
        match (&self.hindcast, &self.site) {
            (Some(h), None) => Ok(WeatherSource::Hindcast(h)),
            (None, Some(s)) => {
                // a scatter diagram has no persistence and no order of hours
                if self.options.window_hours.is_some() {
                    return Err(Problem::field(
                        "options.window_hours",
                        "a site is a scatter diagram: it has no persistence, so no weather windows (give a hindcast)",
                    ));
                }
                if self.options.sector_deg.is_some() {
                    return Err(Problem::field(
                        "options.sector_deg",
                        "a site's answer has no per-hour best heading in a sector (give a hindcast)",
                    ));
                }
                Ok(WeatherSource::Site(s))
            }
            (Some(_), Some(_)) => Err(Problem::field(
                "site",
                "give a hindcast or a site, not both",
            )),
            (None, None) => Err(Problem::field(
                "hindcast",
                "an operability question needs a hindcast (an uploaded one's id) or a site \
                 (a built-in one's name)",
            )),
        }
    }
}

/// The work items of an operability question: per condition (intact, then each group with
/// `failures`) the weather (a hindcast's steps, a site's cells) in chunks.
pub fn operability_items(
    vessel: &Vessel,
    request: &OperabilityJobRequest,
    weather: &[Option<WeatherState>],
) -> Result<WorkItems, Problem> {
    use dpcap_shared::capability::site::utilisation::{SiteError, SiteModel};
    let asked = request.options.request()?;
    let model = SiteModel::new(vessel, request.options.site).map_err(|e| match e {
        SiteError::Missing(missing) => Problem::invalid(&missing),
        SiteError::Invalid(mut errors) => {
            errors
                .0
                .iter_mut()
                .for_each(|e| e.field = format!("options.site.{}", e.field));
            Problem::invalid(&errors)
        }
        other => Problem::internal(other),
    })?;
    let conditions = if asked.failures { model.cases.len() } else { 1 };
    let own = (0..conditions)
        .flat_map(|case| {
            weather
                .chunks(OPERABILITY_CHUNK)
                .map(move |chunk| json!({"case": case, "weather": chunk}))
        })
        .collect();
    Ok(items(
        json!({"kind": "operability", "vessel": vessel, "site": request.options.site,
               "headings_deg": asked.headings_deg}),
        own,
    ))
}

/// A built-in scenario by name, or a whole scenario document.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ScenarioRef {
    Name(String),
    Inline(Box<Scenario>),
}

/// A scenario: one time-domain run.
#[derive(Debug, Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ScenarioRequest {
    pub kind: ScenarioTag,
    /// A built-in scenario's name (`dpcap scenarios`) or a whole scenario document.
    #[schema(schema_with = schema::scenario_ref)]
    pub scenario: ScenarioRef,
    /// The stored vessel to run it on (default: the scenario's own `vessel`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vessel: Option<String>,
    /// The vessel's revision (default: the newest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub revision: Option<i64>,
}

/// The job kinds a request may name.
const KINDS: &str = "\"sweep\", \"scenario\", \"level3\", \"operability\" or \"study\"";

/// A job request, by its `kind`.
#[derive(Debug, Clone, Serialize, ToSchema)]
#[serde(untagged)]
pub enum JobRequest {
    Sweep(SweepRequest),
    Scenario(ScenarioRequest),
    Level3(Level3Request),
    Operability(OperabilityJobRequest),
    Study(super::study::StudyRequest),
}

impl JobRequest {
    /// Parses a JSON body, naming the offending field on errors.
    pub fn parse(text: &str) -> Result<JobRequest, Problem> {
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| Problem::bad_request(format!("malformed JSON: {e}")))?;
        match value.get("kind").and_then(|k| k.as_str()) {
            Some("sweep") => parse_typed(text).map(JobRequest::Sweep),
            Some("scenario") => parse_typed(text).map(JobRequest::Scenario),
            Some("level3") => parse_typed(text).map(JobRequest::Level3),
            Some("operability") => parse_typed(text).map(JobRequest::Operability),
            Some("study") => parse_typed(text).map(JobRequest::Study),
            Some(other) => Err(Problem::field(
                "kind",
                format!("must be {KINDS}, got \"{other}\""),
            )),
            None => Err(Problem::field("kind", format!("missing: {KINDS}"))),
        }
    }

    pub fn kind(&self) -> JobKind {
        match self {
            JobRequest::Sweep(_) => JobKind::Sweep,
            JobRequest::Scenario(_) => JobKind::Scenario,
            JobRequest::Level3(_) => JobKind::Level3,
            JobRequest::Operability(_) => JobKind::Operability,
            JobRequest::Study(_) => JobKind::Study,
        }
    }

    /// Whether more cases may follow in rounds once its first are in (a study refining its
    /// least value: `rounds`).
    pub fn has_rounds(&self) -> bool {
        matches!(self, JobRequest::Study(r) if r.resolution.is_some())
    }

    /// The vessel name and revision asked for.
    pub fn vessel(&self) -> Result<(String, Option<i64>), Problem> {
        match self {
            JobRequest::Sweep(r) => Ok((r.vessel.clone(), r.revision)),
            JobRequest::Level3(r) => Ok((r.vessel.clone(), r.revision)),
            JobRequest::Operability(r) => Ok((r.vessel.clone(), r.revision)),
            JobRequest::Study(r) => Ok((r.vessel.clone(), r.revision)),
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
            JobRequest::Level3(r) => serde_json::to_string(&r),
            JobRequest::Operability(r) => serde_json::to_string(&r),
            JobRequest::Study(r) => serde_json::to_string(&r),
        }
        .map_err(Problem::internal)
    }

    /// Parses a stored request (its kind known from the job row).
    pub fn from_stored(kind: JobKind, text: &str) -> Result<JobRequest, Problem> {
        match kind {
            JobKind::Scenario => serde_json::from_str(text).map(JobRequest::Scenario),
            JobKind::Sweep => serde_json::from_str(text).map(JobRequest::Sweep),
            JobKind::Level3 => serde_json::from_str(text).map(JobRequest::Level3),
            JobKind::Operability => serde_json::from_str(text).map(JobRequest::Operability),
            JobKind::Study => serde_json::from_str(text).map(JobRequest::Study),
        }
        .map_err(Problem::internal)
    }

    /// With another revision of the same vessel (for a rerun).
    pub fn with_revision(&self, revision: i64) -> JobRequest {
        let mut copy = self.clone();
        match &mut copy {
            JobRequest::Sweep(r) => r.revision = Some(revision),
            JobRequest::Scenario(r) => r.revision = Some(revision),
            JobRequest::Level3(r) => r.revision = Some(revision),
            JobRequest::Operability(r) => r.revision = Some(revision),
            JobRequest::Study(r) => r.revision = Some(revision),
        }
        copy
    }
}

fn scenario_of(r: &ScenarioRequest) -> Result<Scenario, Problem> {
    let scenario = match &r.scenario {
        ScenarioRef::Inline(s) => (**s).clone(),
        ScenarioRef::Name(name) => dpcap_shared::simulation::builtin_scenarios::builtin_scenario(
            name,
        )
        .ok_or_else(|| {
            Problem::field(
                "scenario",
                format!(
                    "no built-in scenario '{name}' (known: {})",
                    dpcap_shared::simulation::builtin_scenarios::builtin_scenario_names()
                        .join(", ")
                ),
            )
        })?,
    };
    scenario.validate().map_err(|errors| {
        let prefixed = dpcap_shared::base::validation::ValidationErrors(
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

/// A sweep request checked against the limits of `SweepSpec::validate` (shared with `dpcap
/// sweep`): its grid and the settings every case runs with.
pub fn plan(request: &SweepRequest) -> Result<SweepSpec, Problem> {
    let expand = |values: &Values, field: &str| {
        values
            .expand(field)
            .map_err(|e| Problem::field(&e.field, e.reason))
    };
    let speeds_kn = match &request.speeds_kn {
        Some(values) => expand(values, "speeds_kn")?,
        None => vec![],
    };
    let spec = SweepSpec {
        speeds_kn,
        directions_deg: expand(&request.directions_deg, "directions_deg")?,
        settings: CaseSettings {
            duration_s: request.duration_s,
            dt_s: request.dt_s.unwrap_or(CaseSettings::default().dt_s),
            criteria: request.criteria.clone().unwrap_or_default(),
            failure: request.failure.clone(),
            ..CaseSettings::default()
        },
        adaptive_kn: request.adaptive,
        seeds: request.seeds.unwrap_or(1),
    };
    spec.validate()
        .map_err(|errors| Problem::invalid(&errors))?;
    Ok(spec)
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

/// The digest every work item's hash of a job starts from: the model version and the fields the
/// items share.
pub fn digest_of_base(base: &str) -> Vec<u8> {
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

/// The content hash of a DNV-ST-0111 Level 1 result: the same hashing as a work item's (model
/// version, then the inputs as one JSON document): the vessel's whole definition, the edition
/// and the directions. A changed thruster power or redundancy group changes it, as any input.
pub fn level1_hash(vessel: &Vessel, edition: Edition, directions_deg: &[f64]) -> String {
    let base = json!({"kind": "level1", "vessel": vessel, "edition": edition,
                      "directions_deg": directions_deg})
    .to_string();
    content_hash(&digest_of_base(&base), "{}")
}

/// The work items of a planned sweep on a vessel. Adaptive sweeps are one item per direction,
/// starting from the static limit (30 kn where there is none, as `dpcap sweep --adaptive`).
pub fn sweep_items(vessel: &Vessel, planned: &SweepSpec) -> Result<WorkItems, Problem> {
    match planned.adaptive_kn {
        None => Ok(items(
            json!({"kind": "case", "vessel": vessel, "settings": planned.settings}),
            planned.cases().iter().map(|c| json!({"case": c})).collect(),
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
                .zip(adaptive_starts(&statics.limit_wind_kn))
                .map(|(d, start)| json!({"direction_deg": d, "static_limit_kn": start}))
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
    if let Some(f) = &scenario.failure {
        f.check_against(vessel).map_err(|errors| {
            let mut errors = errors;
            errors
                .0
                .iter_mut()
                .for_each(|e| e.field = format!("scenario.{}", e.field));
            Problem::invalid(&errors)
        })?;
    }
    Ok(items(
        json!({"kind": "scenario", "vessel": vessel, "scenario": scenario}),
        vec![json!({})],
    ))
}

/// The work items of a Level 3 study: one per condition (intact, then each redundancy group
/// with `failures`) and direction, each starting from the Level 1 intact DP number there.
pub fn level3_items(vessel: &Vessel, request: &Level3Request) -> Result<WorkItems, Problem> {
    use dpcap_shared::capability::level3::{conditions, start_numbers};
    let options = &request.options;
    options.validate(vessel).map_err(|errors| {
        let mut errors = errors;
        errors
            .0
            .iter_mut()
            .for_each(|e| e.field = format!("options.{}", e.field));
        Problem::invalid(&errors)
    })?;
    let starts = start_numbers(vessel, &options.directions_deg);
    let own =
        conditions(vessel, options.failures)
            .into_iter()
            .flat_map(|group| {
                options.directions_deg.iter().zip(&starts).map(
                    move |(d, start)| json!({"direction_deg": d, "group": group, "start": start}),
                )
            })
            .collect();
    Ok(items(
        json!({"kind": "level3", "vessel": vessel, "options": options}),
        own,
    ))
}

/// 422: the vessel lacks the time-domain data (it has Level 1 data only), each missing field
/// named by its path in the vessel.
pub fn not_simulatable(name: &str, missing: &ValidationErrors) -> Problem {
    let mut problem = Problem::invalid(missing);
    problem.title = "vessel cannot be simulated";
    problem.detail = format!(
        "vessel '{name}' cannot be simulated: it lacks the time-domain data ({}); its DNV-ST-0111 \
         Level 1 capability is GET /api/v1/vessels/{name}/level1",
        missing
            .0
            .iter()
            .map(|e| e.field.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    );
    problem
}

/// The weather as read.
pub enum Weather {
    Series(Series),
    Site(BuiltinSite),
}

impl Weather {
    /// The weather as a study's operability objective carries it: the hindcast's steps with
    /// their months and times, or the site's cells.
    pub fn study_weather(self) -> StudyWeather {
        match self {
            Weather::Series(series) => StudyWeather::Hindcast { series },
            Weather::Site(site) => StudyWeather::Scatter { cells: site.cells },
        }
    }

    /// The weather states the work items carry, in order.
    pub fn states(&self) -> Vec<Option<WeatherState>> {
        match self {
            Weather::Series(series) => series.weather.clone(),
            Weather::Site(site) => scatter_weather(&site.cells),
        }
    }
}

/// Plans any job on its vessel: 422 when the vessel cannot be simulated (an operability
/// question and a design study need only the Level 1 data; an operability question, or a
/// study's operability objective, its `weather` read: a hindcast's steps or a site's cells).
pub fn job_items(
    vessel: &Vessel,
    request: &JobRequest,
    weather: Option<Weather>,
) -> Result<WorkItems, Problem> {
    let simulatable = || {
        vessel
            .time_domain()
            .map_err(|missing| not_simulatable(&vessel.name, &missing))
    };
    match request {
        JobRequest::Operability(r) => {
            let weather = weather
                .ok_or_else(|| Problem::internal("an operability job without its weather"))?;
            operability_items(vessel, r, &weather.states())
        }
        // an operability study carries the whole weather in its work base
        JobRequest::Study(r) => {
            super::study::study_items(vessel, r, weather.map(Weather::study_weather))
        }
        JobRequest::Sweep(r) => {
            simulatable()?;
            if let Some(f) = &r.failure {
                f.check_against(vessel)
                    .map_err(|errors| Problem::invalid(&errors))?;
            }
            sweep_items(vessel, &plan(r)?)
        }
        JobRequest::Scenario(r) => {
            simulatable()?;
            scenario_items(vessel, r)
        }
        JobRequest::Level3(r) => {
            simulatable()?;
            level3_items(vessel, r)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dpcap_shared::work::items::Work;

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
            _ => panic!("not a sweep"),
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
    fn a_level1_only_vessel_is_refused_naming_what_it_lacks() {
        // psv-80 without its C_B: Level 1 data only, nothing to estimate the mass from
        let mut vessel = Vessel::builtin("psv-80").unwrap();
        vessel.name = "psv-80-l1".into();
        vessel.hull.block_coefficient = None;
        let r = JobRequest::Sweep(sweep(
            r#"{"kind":"sweep","vessel":"psv-80-l1","speeds_kn":[5],"directions_deg":[0],"duration_s":60}"#,
        ));
        let Err(p) = job_items(&vessel, &r, None) else {
            panic!("psv-80 planned")
        };
        assert_eq!(p.status.as_u16(), 422);
        assert!(p.detail.contains("cannot be simulated"), "{}", p.detail);
        assert!(
            p.errors.iter().any(|e| e.field == "hull.block_coefficient"),
            "{:?}",
            p.errors
        );
    }

    #[test]
    fn level1_hashes_follow_power_groups_edition_and_directions() {
        let vessel = Vessel::builtin("psv-80").unwrap();
        let dirs: Vec<f64> = (0..36).map(|i| f64::from(i) * 10.0).collect();
        let a = level1_hash(&vessel, Edition::Dnv2021, &dirs);
        assert_eq!(a.len(), 64);
        assert_eq!(a, level1_hash(&vessel, Edition::Dnv2021, &dirs), "stable");
        assert_ne!(a, level1_hash(&vessel, Edition::Dnv2016, &dirs), "edition");
        assert_ne!(
            a,
            level1_hash(&vessel, Edition::Dnv2021, &dirs[..35]),
            "directions"
        );
        let mut stronger = vessel.clone();
        stronger.thrusters[2].power_kw = Some(1000.0);
        assert_ne!(
            a,
            level1_hash(&stronger, Edition::Dnv2021, &dirs),
            "power_kw"
        );
        let mut one_group = vessel.clone();
        if let Some(power) = one_group.power.as_mut() {
            power.redundancy_groups.pop();
        }
        assert_ne!(
            a,
            level1_hash(&one_group, Edition::Dnv2021, &dirs),
            "groups"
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
            Ok(JobRequest::Level3(_) | JobRequest::Study(_)) => None,
            Ok(JobRequest::Operability(r)) => {
                r.options.request().err().map(|p| p.errors[0].field.clone())
            }
            Err(p) => p.errors.first().map(|e| e.field.clone()),
        };
        assert_eq!(field(r#"{"kind":"mission"}"#).as_deref(), Some("kind"));
        assert_eq!(
            field(r#"{"kind":"operability","vessel":"v","hindcast":"h","options":{"window_hours":-1}}"#)
                .as_deref(),
            Some("options.window_hours")
        );
        assert_eq!(
            field(
                r#"{"kind":"operability","vessel":"v","hindcast":"h","options":{"heading":[0]}}"#
            )
            .as_deref(),
            Some("options.heading")
        );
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
