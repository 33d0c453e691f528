//! Design studies as jobs: the request (`"kind": "study"`), checked field by field into the
//! model's [`Study`], and planned into one work item per variant. A variant's content hash is
//! that of its own vessel document (the base with its values set), its values and the
//! objective: a variant computed before, in any study, is reused, and a base-vessel change
//! recomputes only the variants whose vessel it changed.

use dpcap_shared::Vessel;
use dpcap_shared::base::validation::ValidationErrors;
use dpcap_shared::capability::level1::capability::Level1Options;
use dpcap_shared::capability::study::design::{Axis, Design, DesignError, Link, NotationTarget};
use dpcap_shared::capability::study::parameters::{applied, check_paths, document};
use dpcap_shared::capability::study::{Objective, Study};
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::ranges::Values;
use serde::{Deserialize, Serialize};
use serde_json::json;
use utoipa::ToSchema;

use super::level1::MAX_DIRECTIONS;
use super::planner::{WorkItems, content_hash, digest_of_base};
use super::problem::Problem;
use super::schema;

/// The `kind` of a study request: `"study"`.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum StudyTag {
    Study,
}

/// What each variant is judged by (`level1` for now).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ObjectiveName {
    /// DNV-ST-0111 Level 1: numbers, intact and worst case, limiting winds.
    #[default]
    Level1,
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
    /// Directions of the Level 1 analysis, deg (default 0 to 350 by 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(schema_with = schema::optional_directions)]
    pub directions_deg: Option<Values>,
    /// Keep each variant's intact per-direction state at the limit (`level1.intact.details`,
    /// default true: 97 % of a variant's result); false leaves it out, for thousands of variants.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub details: Option<bool>,
    /// A notation to reach, read as "at least": `L1(8, 6, 5, 3)` (C, D may be NA). On a one-axis
    /// full study the report's `least` is the least value that meets it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<String>,
    /// With a target on a one-axis full study: narrow the least value's bracket to this width
    /// (the axis's unit) by further rounds of variants, bisection where the grid is monotone in
    /// the axis, its quarters where not (the report's `least.refinement`). The job's `total`
    /// grows with each round.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0.0)]
    pub resolution: Option<f64>,
}

impl StudyRequest {
    /// The model's study, every field checked against `vessel` (an unknown path names the
    /// paths near it).
    pub fn study(&self, vessel: &Vessel) -> Result<Study, Problem> {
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
        let target = self
            .target
            .as_deref()
            .map(str::parse::<NotationTarget>)
            .transpose()
            .map_err(|e| Problem::field("target", e))?;
        let mut options = Level1Options {
            edition: self.edition,
            ..Level1Options::default()
        };
        if let Some(d) = &self.directions_deg {
            options.directions_deg = d.expand("directions_deg").map_err(invalid)?;
            if options.directions_deg.len() > MAX_DIRECTIONS {
                return Err(Problem::field(
                    "directions_deg",
                    format!(
                        "at most {MAX_DIRECTIONS} directions, got {}",
                        options.directions_deg.len()
                    ),
                ));
            }
        }
        let study = Study {
            design,
            axes,
            links: self.links.clone(),
            objective: match self.objective {
                ObjectiveName::Level1 => Objective::Level1 {
                    options,
                    details: self.details.unwrap_or(true),
                },
            },
            target,
            resolution: self.resolution,
        };
        study
            .check_resolution()
            .map_err(|e| Problem::field("resolution", e))?;
        Ok(study)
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
pub fn study_items(vessel: &Vessel, request: &StudyRequest) -> Result<WorkItems, Problem> {
    let study = request.study(vessel)?;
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
