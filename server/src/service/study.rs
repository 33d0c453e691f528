//! Design studies as jobs: the request (`"kind": "study"`), checked field by field into the
//! model's [`Study`], and planned into one work item per variant. A variant's content hash is
//! that of its own vessel document (the base with its values set), its values and the
//! objective: a variant computed before, in any study, is reused, and a base-vessel change
//! recomputes only the variants whose vessel it changed. The objective is Level 1, operability
//! at a site (a stored hindcast or a built-in site: the weather travels once, in the job's work
//! base, and is in every variant's hash through the objective's digest) or Level 2-Site.

use dpcap_shared::Vessel;
use dpcap_shared::base::validation::ValidationErrors;
use dpcap_shared::capability::level1::capability::Level1Options;
use dpcap_shared::capability::site::operability::{OperabilityOptions, OperabilityRequest};
use dpcap_shared::capability::site::utilisation::{SiteError, SiteModel, SiteOptions};
use dpcap_shared::capability::site::weather::ExternalForce;
use dpcap_shared::capability::study::design::{Axis, Design, DesignError, Link};
use dpcap_shared::capability::study::objectives::{Level2SiteSpec, OperabilitySpec, StudyWeather};
use dpcap_shared::capability::study::parameters::{applied, check_paths, document};
use dpcap_shared::capability::study::targets::Target;
use dpcap_shared::capability::study::{Objective, Study};
use dpcap_shared::environment::level1_loads::DYNAMIC_FACTOR;
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::ranges::Values;
use serde::{Deserialize, Serialize};
use serde_json::json;
use utoipa::ToSchema;

use super::level1::MAX_DIRECTIONS;
use super::planner::{WeatherSource, WorkItems, content_hash, digest_of_base};
use super::problem::Problem;
use super::routes::site_limits::{RelationRow, offsets_of, relation};
use super::schema;

/// The `kind` of a study request: `"study"`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum StudyTag {
    Study,
}

/// What each variant is judged by: `level1`, `operability`, `level2-site` or `level3`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ObjectiveName {
    /// DNV-ST-0111 Level 1: numbers, intact and worst case, limiting winds.
    #[default]
    Level1,
    /// Operability at a site (`hindcast` or `site`): the workable share per condition at the
    /// best heading and per fixed heading, as `dpcap operability`.
    Operability,
    /// DNV-ST-0111 Level 2-Site: the limiting wind per direction at the site's `relation` and
    /// offsets, intact and worst case, as `dpcap site`.
    #[serde(rename = "level2-site")]
    Level2Site,
    /// DNV-ST-0111 Level 3 (`level3`: the options of a Level 3 job, e.g. a few
    /// `directions_deg`): the time-domain limiting wind and DP number per direction, intact and
    /// with `failures` each group lost, as `dpcap level3`; the vessel must be simulatable.
    Level3,
}

impl ObjectiveName {
    /// As the request spells it.
    fn as_str(self) -> &'static str {
        match self {
            ObjectiveName::Level1 => "level1",
            ObjectiveName::Operability => "operability",
            ObjectiveName::Level2Site => "level2-site",
            ObjectiveName::Level3 => "level3",
        }
    }
}

/// One axis of a study: a parameter's path and its values.
#[derive(Debug, Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct StudyAxis {
    /// A number of the vessel's document by path (`GET /api/v1/vessels/{name}/parameters`
    /// lists them): `thrusters.BT1.power_kw`, `wind.lateral_area`, ...
    pub path: String,
    #[schema(schema_with = schema::axis_values)]
    pub values: Values,
}

/// A design study, as `dpcap study`: variants of a stored vessel, its parameters varied by
/// path, each variant's objective with its installed power and thrust. One work item per
/// variant; `GET /api/v1/jobs/{id}/study` is the report. At most 100,000 variants.
#[derive(Debug, Clone, Serialize, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct StudyRequest {
    pub kind: StudyTag,
    /// The base vessel: a stored vessel's name (it needs the Level 1 data only).
    pub vessel: String,
    /// The vessel's revision (default: the newest).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = 1)]
    pub revision: Option<i64>,
    /// The parameters varied, at least one.
    pub axes: Vec<StudyAxis>,
    /// Parameters that take an axis's value (AZ2's power with AZ1's).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub links: Vec<Link>,
    /// `full` (every combination, the default), `sobol:N` (N space-filling points), `latin:N`
    /// (a Latin hypercube of N points) or
    /// `tornado` (each axis at its ends around the base design: the report's `tornado`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<String>, example = "full")]
    pub design: Option<String>,
    #[serde(default)]
    pub objective: ObjectiveName,
    /// DNV-ST-0111 edition where the texts differ (default 2021).
    #[serde(default)]
    pub edition: Edition,
    /// Directions of the Level 1 or Level 2-Site analysis (the wind from, relative to the
    /// bow), deg (default 0 to 350 by 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = schema::optional_directions)]
    pub directions_deg: Option<Values>,
    /// The factor on the environmental loads, in (0, 10] (default 1.25).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 10.0)]
    pub dynamic_factor: Option<f64>,
    /// Operability: a stored hindcast's id (`POST /api/v1/hindcasts`); or `site`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hindcast: Option<String>,
    /// Operability: a built-in site's name (`north-atlantic`, `north-pacific`); or `hindcast`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub site: Option<String>,
    /// Operability: the vessel's headings, deg clockwise from north (default 0 to 350 by 10),
    /// at most 720.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = schema::optional_headings)]
    pub headings_deg: Option<Values>,
    /// Operability and Level 2-Site: every redundancy group's loss and the worst case too
    /// (default false); a target then reads the worst case.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub failures: Option<bool>,
    /// Operability: workable where the utilisation is at most this, in (0, 10] (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0, maximum = 10.0)]
    pub utilisation_limit: Option<f64>,
    /// Operability and Level 2-Site: a constant external force (not times the dynamic factor).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub external: Option<ExternalForce>,
    /// Level 2-Site: the site's relation of wind to sea and current, 2 to 1000 rows of rising
    /// wind (default Table 2-1 at full scale).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(min_items = 2, max_items = 1000)]
    pub relation: Option<Vec<RelationRow>>,
    /// Level 2-Site: where the waves come from relative to the wind, deg clockwise (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = -360.0, maximum = 360.0)]
    pub waves_offset_deg: Option<f64>,
    /// Level 2-Site: where the current comes from relative to the wind, deg clockwise
    /// (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(minimum = -360.0, maximum = 360.0)]
    pub current_offset_deg: Option<f64>,
    /// Keep each variant's intact per-direction state at the limit (`level1.intact.details`,
    /// default true: 97 % of a variant's result); false leaves it out, for thousands of variants.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub details: Option<bool>,
    /// What to reach, read as "at least": a notation `L1(8, 6, 5, 3)` (C, D may be NA; level1), a
    /// best-heading workable share `90%` or `0.9` (operability) or a least limiting wind over
    /// the directions `15 m/s` (level2-site); the worst case's where `failures` is asked (Level
    /// 1: always), else intact's. On a one-axis full study the report's `least` is the least
    /// value that meets it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<String>,
    /// With a target on a one-axis full study: narrow the least value's bracket to this width
    /// (the axis's unit) by further rounds of variants, bisection where the grid is monotone in
    /// the axis, its quarters where not (the report's `least.refinement`). The job's `total`
    /// grows with each round.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0)]
    pub resolution: Option<f64>,
    /// The level3 objective's options, as a Level 3 job's `options` (absent: every default: 36
    /// directions, 3 seeds, 3 h, intact only); errors name `level3.FIELD`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level3: Option<Box<dpcap_shared::capability::level3::Level3Options>>,
}

impl StudyRequest {
    /// The model's study, every field checked against `vessel` (an unknown path names the
    /// paths near it); `weather` is an operability objective's, found by
    /// [`StudyRequest::weather_source`].
    pub fn study(&self, vessel: &Vessel, weather: Option<StudyWeather>) -> Result<Study, Problem> {
        let invalid = |e: dpcap_shared::base::validation::FieldError| {
            Problem::invalid(&ValidationErrors(vec![e]))
        };
        let axes = self
            .axes
            .iter()
            .enumerate()
            .map(|(k, a)| {
                Ok(Axis {
                    path: a.path.clone(),
                    values: a
                        .values
                        .expand(&format!("axes[{k}].values"))
                        .map_err(invalid)?,
                })
            })
            .collect::<Result<Vec<_>, Problem>>()?;
        self.check_paths(vessel)?;
        let design = match &self.design {
            None => Design::Full,
            Some(text) => text.parse().map_err(|e| Problem::field("design", e))?,
        };
        self.check_fields()?;
        let objective = self.objective(vessel, weather)?;
        let target = self
            .target
            .as_deref()
            .map(|text| Target::for_objective(text, objective.name()))
            .transpose()
            .map_err(|e| Problem::field("target", e))?;
        let study = Study {
            design,
            axes,
            links: self.links.clone(),
            objective,
            target,
            resolution: self.resolution,
        };
        study
            .check_resolution()
            .map_err(|e| Problem::field("resolution", e))?;
        Ok(study)
    }

    /// The weather an operability study names (none for the other objectives): a stored
    /// hindcast or a built-in site, exactly one.
    pub fn weather_source(&self) -> Result<Option<WeatherSource<'_>>, Problem> {
        if self.objective != ObjectiveName::Operability {
            return Ok(None);
        }
        match (&self.hindcast, &self.site) {
            (Some(h), None) => Ok(Some(WeatherSource::Hindcast(h))),
            (None, Some(s)) => Ok(Some(WeatherSource::Site(s))),
            (Some(_), Some(_)) => Err(Problem::field(
                "site",
                "give a hindcast or a site, not both",
            )),
            (None, None) => Err(Problem::field(
                "hindcast",
                "the operability objective needs a hindcast (an uploaded one's id) or a site (a \
                 built-in one's name)",
            )),
        }
    }

    /// 422 naming the first field given that the objective does not take.
    fn check_fields(&self) -> Result<(), Problem> {
        use ObjectiveName::{Level1, Level2Site, Level3, Operability};
        let given: [(&str, bool, &[ObjectiveName]); 12] = [
            (
                "directions_deg",
                self.directions_deg.is_some(),
                &[Level1, Level2Site],
            ),
            ("details", self.details.is_some(), &[Level1]),
            ("hindcast", self.hindcast.is_some(), &[Operability]),
            ("site", self.site.is_some(), &[Operability]),
            ("headings_deg", self.headings_deg.is_some(), &[Operability]),
            (
                "utilisation_limit",
                self.utilisation_limit.is_some(),
                &[Operability],
            ),
            (
                "failures",
                self.failures.is_some(),
                &[Operability, Level2Site],
            ),
            (
                "external",
                self.external.is_some(),
                &[Operability, Level2Site],
            ),
            ("relation", self.relation.is_some(), &[Level2Site]),
            (
                "waves_offset_deg",
                self.waves_offset_deg.is_some(),
                &[Level2Site],
            ),
            (
                "current_offset_deg",
                self.current_offset_deg.is_some(),
                &[Level2Site],
            ),
            ("level3", self.level3.is_some(), &[Level3]),
        ];
        match given
            .iter()
            .find(|(_, present, takes)| *present && !takes.contains(&self.objective))
        {
            Some((field, _, takes)) => Err(Problem::field(
                field,
                format!(
                    "the {} objective does not take it ({} do)",
                    self.objective.as_str(),
                    takes
                        .iter()
                        .map(|o| o.as_str())
                        .collect::<Vec<_>>()
                        .join(" and ")
                ),
            )),
            None => Ok(()),
        }
    }

    /// The objective the request asks, its options checked under their fields.
    fn objective(
        &self,
        vessel: &Vessel,
        weather: Option<StudyWeather>,
    ) -> Result<Objective, Problem> {
        let dynamic_factor = self.dynamic_factor.unwrap_or(DYNAMIC_FACTOR);
        let site = SiteOptions {
            edition: self.edition,
            dynamic_factor,
            external: self.external.unwrap_or_default(),
        };
        // the options once, under their fields (a vessel without the Level 1 data fails each
        // variant with the reason, as a Level 1 study's); Level 3 checks its own
        if self.objective != ObjectiveName::Level3 {
            match SiteModel::new(vessel, site) {
                Err(SiteError::Invalid(errors)) => return Err(Problem::invalid(&errors)),
                Err(SiteError::Solver(e)) => return Err(Problem::internal(e)),
                _ => {}
            }
        }
        Ok(match self.objective {
            ObjectiveName::Level1 => Objective::Level1 {
                options: Level1Options {
                    edition: self.edition,
                    directions_deg: self.directions()?,
                    dynamic_factor,
                },
                details: self.details.unwrap_or(true),
            },
            ObjectiveName::Operability => {
                let weather = weather
                    .ok_or_else(|| Problem::internal("an operability study without its weather"))?;
                self.operability(site, weather)?
            }
            ObjectiveName::Level3 => self.level3_objective(vessel)?,
            ObjectiveName::Level2Site => {
                let relation = match &self.relation {
                    Some(rows) => Some(relation(rows)?.rows()),
                    None => None,
                };
                Objective::Level2Site(Level2SiteSpec {
                    site,
                    relation,
                    offsets: offsets_of(self.waves_offset_deg, self.current_offset_deg)?,
                    directions_deg: self.directions()?,
                    failures: self.failures.unwrap_or(false),
                })
            }
        })
    }

    /// The Level 3 objective: a simulatable vessel, its options checked at its scale under
    /// `level3.`.
    fn level3_objective(&self, vessel: &Vessel) -> Result<Objective, Problem> {
        vessel
            .time_domain()
            .map_err(|missing| super::planner::not_simulatable(&vessel.name, &missing))?;
        let options = self.level3.as_deref().cloned().unwrap_or_default();
        options.validate(vessel).map_err(|mut errors| {
            for e in &mut errors.0 {
                e.field = format!("level3.{}", e.field);
            }
            Problem::invalid(&errors)
        })?;
        Ok(Objective::Level3 { options })
    }

    fn operability(&self, site: SiteOptions, weather: StudyWeather) -> Result<Objective, Problem> {
        let headings_deg = match &self.headings_deg {
            Some(h) => h
                .expand("headings_deg")
                .map_err(|e| Problem::invalid(&ValidationErrors(vec![e])))?,
            None => (0..36).map(|k| f64::from(k) * 10.0).collect(),
        };
        let request = OperabilityRequest {
            headings_deg,
            failures: self.failures.unwrap_or(false),
            options: OperabilityOptions {
                utilisation_limit: self.utilisation_limit.unwrap_or(1.0),
                window_hours: None,
                sector_deg: None,
            },
        };
        request.check().map_err(|e| Problem::invalid(&e))?;
        Ok(Objective::Operability(OperabilitySpec {
            site,
            headings_deg: request.headings_deg,
            failures: request.failures,
            utilisation_limit: request.options.utilisation_limit,
            weather,
        }))
    }

    /// The directions asked (0 to 350 by 10 without), at most [`MAX_DIRECTIONS`].
    fn directions(&self) -> Result<Vec<f64>, Problem> {
        let Some(d) = &self.directions_deg else {
            return Ok(Level1Options::default().directions_deg);
        };
        let directions = d
            .expand("directions_deg")
            .map_err(|e| Problem::invalid(&ValidationErrors(vec![e])))?;
        if directions.len() > MAX_DIRECTIONS {
            return Err(Problem::field(
                "directions_deg",
                format!(
                    "at most {MAX_DIRECTIONS} directions, got {}",
                    directions.len()
                ),
            ));
        }
        Ok(directions)
    }

    /// Every axis's and link's path is the vessel's, else 422 naming the field and the paths
    /// near the unknown one.
    fn check_paths(&self, vessel: &Vessel) -> Result<(), Problem> {
        let axes = self
            .axes
            .iter()
            .enumerate()
            .map(|(k, a)| (format!("axes[{k}].path"), a.path.as_str()));
        let links = self.links.iter().enumerate().flat_map(|(k, l)| {
            [
                (format!("links[{k}].path"), l.path.as_str()),
                (format!("links[{k}].follows"), l.follows.as_str()),
            ]
        });
        for (field, path) in axes.chain(links) {
            check_paths(vessel, [path]).map_err(|e| {
                Problem::field(
                    &field,
                    format!(
                        "{e}; GET /api/v1/vessels/{}/parameters lists them",
                        vessel.name
                    ),
                )
            })?;
        }
        Ok(())
    }
}

/// 422 for a design that cannot be made, naming the field it comes from.
fn design_problem(e: DesignError) -> Problem {
    let field = match e {
        DesignError::Unlinked { .. } => "links",
        DesignError::TooMany { .. } | DesignError::TooManyAxes(_) => "design",
        _ => "axes",
    };
    Problem::field(field, e.to_string())
}

/// One work item per variant: the base vessel and the objective shared, each variant's values
/// its own, its hash that of its own vessel document (a variant whose values do not apply
/// keeps them in its hash; the worker reports why).
pub fn study_items(
    vessel: &Vessel,
    request: &StudyRequest,
    weather: Option<StudyWeather>,
) -> Result<WorkItems, Problem> {
    let study = request.study(vessel, weather)?;
    let chosen = study.variants(vessel).map_err(design_problem)?;
    let objective = serde_json::to_value(&study.objective).map_err(Problem::internal)?;
    Ok(WorkItems {
        base: json!({"kind": "study", "vessel": vessel, "objective": objective}).to_string(),
        cases: variant_cases(vessel, &study, &chosen)?,
    })
}

/// Each variant's own fields and content hash (of the model version, the objective and the
/// variant's own vessel document with its values).
pub fn variant_cases(
    vessel: &Vessel,
    study: &Study,
    chosen: &[Vec<(String, f64)>],
) -> Result<Vec<(String, String)>, Problem> {
    let objective = serde_json::to_value(&study.objective).map_err(Problem::internal)?;
    let doc = document(vessel);
    let digest =
        digest_of_base(&json!({"kind": "study-variant", "objective": objective}).to_string());
    Ok(chosen
        .iter()
        .map(|values| {
            let own = json!({ "values": values }).to_string();
            let variant = applied(&doc, values).unwrap_or_else(|_| doc.clone());
            let identity = json!({"vessel": variant, "values": values}).to_string();
            (own, content_hash(&digest, &identity))
        })
        .collect())
}
