//! Design studies: a vessel's capability as a function of its parameters. A study varies
//! parameters addressed by path ([`parameters`]) over a design of variants ([`design`]), computes
//! each variant's objective (DNV-ST-0111 Level 1, Level 2-Site or operability at a site:
//! [`objectives`]) with its installed power and thrust, and finds the least value of an axis that
//! meets a target ([`targets`]). A variant is a pure function of its
//! inputs ([`VariantInput`]: the base vessel, its values, the objective), so it is a work item
//! of its own: a [`Study`] plans the variants, [`run_variant`] computes one wherever it runs,
//! [`Study::report`] gathers them.

pub mod design;
pub mod least;
pub mod objectives;
pub mod parameters;
pub mod searches;
pub mod table;
pub mod targets;

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::capability::level1::capability::{
    DirectionMap, Level1Options, Level1Report, level1_with,
};
use crate::capability::level1::results::{Case, Numbers, WorstCase};
use crate::capability::level3::{Level3Condition, Level3Options, Level3Report, level3};
use crate::vessel::Vessel;
use design::{Axis, Design, Link, variants, with_links};
use least::{Evaluation, Least, next_round, refined_least};
use objectives::{
    Level2SiteObjective, Level2SiteSpec, OperabilityObjective, OperabilitySpec, level2_site_of,
    operability_of,
};
use parameters::with_values;
use targets::Target;

/// A variant's Level 1, as `dpcap level1` writes these fields.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level1Objective {
    pub notation: String,
    pub numbers: Numbers,
    pub intact: Case,
    pub worst_case: Option<WorstCase>,
}

impl From<Level1Report> for Level1Objective {
    fn from(r: Level1Report) -> Self {
        Level1Objective {
            notation: r.notation,
            numbers: r.numbers,
            intact: r.intact,
            worst_case: r.worst_case,
        }
    }
}

/// One variant: its values, what it installs, and its objective or why it has none.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Variant {
    /// Path to value, the links' too.
    pub values: BTreeMap<String, f64>,
    /// The thrusters' installed power, kW (those that give one); null where the variant is not
    /// a vessel (its values failed validation).
    pub installed_power_kw: Option<f64>,
    /// The thrusters' nominal thrust ahead, summed, N (null where the variant failed).
    pub installed_thrust_n: Option<f64>,
    /// `ok`, or why the variant has no result (the vessel validation's message).
    pub status: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level1: Option<Level1Objective>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub operability: Option<OperabilityObjective>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level2_site: Option<Level2SiteObjective>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level3: Option<Box<Level3Objective>>,
}

impl Variant {
    /// The notation and the DP numbers, of its Level 1 or its Level 3 (the same fields).
    pub fn numbers(&self) -> Option<(&str, Numbers)> {
        match (&self.level1, &self.level3) {
            (Some(l), _) => Some((&l.notation, l.numbers)),
            (None, Some(l)) => Some((&l.notation, l.numbers)),
            (None, None) => None,
        }
    }
}

/// A variant's DNV-ST-0111 Level 3, as `dpcap level3` writes these fields: the notation, the
/// numbers, the intact condition's DP number and limiting wind per direction, the worst case,
/// and the runs it took.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Level3Objective {
    pub notation: String,
    pub numbers: Numbers,
    pub intact: Level3Condition,
    pub worst_case: Option<WorstCase>,
    /// Time-domain runs simulated, and their simulated time, s.
    pub runs: usize,
    pub simulated_s: f64,
}

impl From<Level3Report> for Level3Objective {
    fn from(r: Level3Report) -> Self {
        Level3Objective {
            notation: r.notation,
            numbers: r.numbers,
            intact: r.intact,
            worst_case: r.worst_case,
            runs: r.runs,
            simulated_s: r.simulated_s,
        }
    }
}

/// What a study judges each variant by, with the options that change its answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "name", rename_all = "snake_case")]
pub enum Objective {
    /// DNV-ST-0111 Level 1: the numbers, intact and worst case, and the limiting winds.
    Level1 {
        options: Level1Options,
        /// Keep the intact case's per-direction state at the limit (`intact.details`, as
        /// `dpcap level1` writes it: 97 % of a psv-80 variant's 54 kB); false leaves it out
        /// (an empty list), for studies of thousands of variants.
        #[serde(default = "keep")]
        details: bool,
    },
    /// Operability at a site: the workable share over a hindcast or a scatter diagram, per
    /// condition at the best heading and per fixed heading.
    Operability(OperabilitySpec),
    /// Level 2-Site: the limiting wind per direction with the site's relation of wind, sea and
    /// current, intact and worst case.
    #[serde(rename = "level2-site")]
    Level2Site(Level2SiteSpec),
    /// DNV-ST-0111 Level 3 at the options' directions: each direction's limiting wind found in
    /// the time domain (`level3::level3`), intact and, with `failures`, each group lost.
    Level3 { options: Level3Options },
}

fn keep() -> bool {
    true
}

impl Objective {
    /// The name `--objective` and the report give it.
    pub fn name(&self) -> &'static str {
        match self {
            Objective::Level1 { .. } => "level1",
            Objective::Operability(_) => "operability",
            Objective::Level2Site(_) => "level2-site",
            Objective::Level3 { .. } => "level3",
        }
    }

    /// Whether a variant's result meets `target` (None: the variant has no result, or the
    /// target does not fit the objective).
    pub fn meets(&self, target: &Target, variant: &Variant) -> Option<bool> {
        match (self, target) {
            (Objective::Level1 { .. }, Target::Notation(t)) => {
                variant.level1.as_ref().map(|l| t.met_by(&l.numbers))
            }
            (Objective::Level3 { .. }, Target::Notation(t)) => {
                variant.level3.as_ref().map(|l| t.met_by(&l.numbers))
            }
            (Objective::Operability(_), Target::WorkableShare { workable_share }) => variant
                .operability
                .as_ref()
                .map(|o| o.share() >= *workable_share),
            (Objective::Level2Site(_), Target::LimitWind { limit_wind_mps }) => variant
                .level2_site
                .as_ref()
                .and_then(Level2SiteObjective::least_mps)
                .map(|least| least >= *limit_wind_mps),
            _ => None,
        }
    }

    /// The edition every variant is computed in.
    pub fn edition(&self) -> crate::thrust::Edition {
        match self {
            Objective::Level1 { options, .. } => options.edition,
            Objective::Operability(o) => o.site.edition,
            Objective::Level2Site(l) => l.site.edition,
            // the time domain has no edition; its start from Level 1 takes the default
            Objective::Level3 { .. } => crate::thrust::Edition::default(),
        }
    }

    /// The directions of each variant's per-direction arrays (Level 1's, Level 2-Site's and
    /// Level 3's, relative to the bow) or its headings (operability's, from north), deg.
    pub fn directions_deg(&self) -> &[f64] {
        match self {
            Objective::Level1 { options, .. } => &options.directions_deg,
            Objective::Operability(o) => &o.headings_deg,
            Objective::Level2Site(l) => &l.directions_deg,
            Objective::Level3 { options } => &options.directions_deg,
        }
    }
}

/// Everything one variant's result depends on: a work item (its content hash is its identity).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VariantInput {
    /// The base vessel, before the values.
    pub vessel: Vessel,
    /// (path, value), the axes' then the links'.
    pub values: Vec<(String, f64)>,
    pub objective: Objective,
}

/// The variant's vessel and its objective (directions by `map`): a variant whose values fail
/// validation carries the reason in `status`, never an error.
pub fn run_variant(input: &VariantInput, map: &impl DirectionMap) -> Variant {
    variant_of(&input.vessel, &input.values, &input.objective, map)
}

/// [`run_variant`] of `base` with `values` set, without a work item of its own.
fn variant_of(
    base: &Vessel,
    values: &[(String, f64)],
    objective: &Objective,
    map: &impl DirectionMap,
) -> Variant {
    let listed: BTreeMap<String, f64> = values.iter().cloned().collect();
    let mut variant = Variant {
        values: listed,
        installed_power_kw: None,
        installed_thrust_n: None,
        status: "ok".into(),
        level1: None,
        operability: None,
        level2_site: None,
        level3: None,
    };
    let vessel = match with_values(base, values) {
        Ok(v) => v,
        Err(e) => {
            variant.status = e.to_string();
            return variant;
        }
    };
    variant.installed_power_kw = Some(installed_power_kw(&vessel));
    let thrust = |edition| Some(installed_thrust_n(&vessel, edition));
    let outcome = match objective {
        Objective::Level1 { options, details } => level1_with(&vessel, options, map)
            .map(|r| {
                variant.installed_thrust_n = thrust(options.edition);
                let mut level1 = Level1Objective::from(r);
                if !details {
                    level1.intact.details.clear();
                }
                variant.level1 = Some(level1);
            })
            .map_err(|e| e.to_string()),
        Objective::Operability(spec) => operability_of(&vessel, spec)
            .map(|o| {
                variant.installed_thrust_n = thrust(spec.site.edition);
                variant.operability = Some(o);
            })
            .map_err(|e| e.to_string()),
        Objective::Level2Site(spec) => level2_site_of(&vessel, spec)
            .map(|l| {
                variant.installed_thrust_n = thrust(spec.site.edition);
                variant.level2_site = Some(l);
            })
            .map_err(|e| e.to_string()),
        Objective::Level3 { options } => level3_of(&vessel, options).map(|l| {
            variant.installed_thrust_n = thrust(crate::thrust::Edition::default());
            variant.level3 = Some(Box::new(l));
        }),
    };
    if let Err(reason) = outcome {
        variant.status = reason;
    }
    variant
}

/// The variant's Level 3, its searches one after the other (a variant is one work item); its
/// options checked against it first (a variant whose scale changes may need other limits).
fn level3_of(vessel: &Vessel, options: &Level3Options) -> Result<Level3Objective, String> {
    options.validate(vessel).map_err(|e| e.to_string())?;
    level3(vessel, options)
        .map(Level3Objective::from)
        .map_err(|e| e.to_string())
}

/// The thrusters' nominal thrust ahead, summed, N: Level 1's thruster table's, summed
/// (`shared/tests/study.rs` checks the two agree).
pub fn installed_thrust_n(vessel: &Vessel, edition: crate::thrust::Edition) -> f64 {
    vessel
        .thrusters
        .iter()
        .map(|t| crate::thrust::thruster_sets::nominal(t, edition).ahead)
        .sum()
}

/// The thrusters' installed power, kW.
pub fn installed_power_kw(vessel: &Vessel) -> f64 {
    vessel.thrusters.iter().filter_map(|t| t.power_kw).sum()
}

/// A study's question, the base vessel aside: what varies, how, and what is asked of each
/// variant.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    pub design: Design,
    pub axes: Vec<Axis>,
    pub links: Vec<Link>,
    pub objective: Objective,
    pub target: Option<Target>,
    /// With a target on a one-axis full study: narrow the least value's bracket to this width
    /// (the axis's unit) by further variants ([`least`]); None keeps the grid's answer.
    pub resolution: Option<f64>,
}

impl Study {
    /// Each variant's (path, value) pairs on `base`, in the report's order.
    pub fn variants(&self, base: &Vessel) -> Result<Vec<Vec<(String, f64)>>, design::DesignError> {
        let known = parameters::parameters(base);
        let at_base: Vec<f64> = self
            .axes
            .iter()
            .map(|a| {
                known
                    .iter()
                    .find(|(p, _)| *p == a.path)
                    .map_or(f64::NAN, |(_, v)| *v)
            })
            .collect();
        variants(self.design, &self.axes, &self.links, &at_base)
    }

    /// The axis a least value is searched on: the one axis of a full study with a target.
    fn searched_axis(&self) -> Option<&Axis> {
        match self.axes.as_slice() {
            [axis] if self.design == Design::Full && self.target.is_some() => Some(axis),
            _ => None,
        }
    }

    /// The grid's and the refinement's evaluations of `target` (the variants after the axis's
    /// values are the refinement's, in its rounds' order).
    fn evaluations(
        &self,
        axis: &Axis,
        target: &Target,
        variants: &[Variant],
    ) -> (Vec<Evaluation>, Vec<Evaluation>) {
        let judge = |value: f64, v: &Variant| Evaluation {
            value,
            meets: self.objective.meets(target, v),
        };
        let n = axis.values.len().min(variants.len());
        let grid = axis
            .values
            .iter()
            .zip(variants)
            .map(|(&x, v)| judge(x, v))
            .collect();
        let refined = variants[n..]
            .iter()
            .map(|v| judge(v.values.get(&axis.path).copied().unwrap_or(f64::NAN), v))
            .collect();
        (grid, refined)
    }

    fn least(&self, target: &Target, variants: &[Variant]) -> Least {
        match self.searched_axis() {
            Some(axis) => {
                let (grid, refined) = self.evaluations(axis, target, variants);
                refined_least(&grid, &refined, self.resolution)
            }
            None => Least {
                variant: None,
                value: None,
                below: None,
                failing_above: vec![],
                reason: Some("the least value is searched on a one-axis full study".into()),
                refinement: None,
            },
        }
    }

    /// Whether the resolution can be asked of this study: it needs a target on one axis of a
    /// full design, and a width the refinement reaches ([`least::check_resolution`]).
    pub fn check_resolution(&self) -> Result<(), String> {
        let Some(resolution) = self.resolution else {
            return Ok(());
        };
        let axis = self.searched_axis().ok_or_else(|| {
            "refines the least value, which needs a target on a one-axis full study".to_string()
        })?;
        least::check_resolution(resolution, &axis.values)
    }

    /// The next round of the least value's refinement given every variant so far (the grid's,
    /// then the earlier rounds'): each new variant's (path, value) pairs; none when the search
    /// is over or there is none.
    pub fn refinement_round(&self, variants: &[Variant]) -> Vec<Vec<(String, f64)>> {
        let (Some(axis), Some(target), Some(resolution)) =
            (self.searched_axis(), self.target, self.resolution)
        else {
            return vec![];
        };
        if variants.len() < axis.values.len() {
            return vec![];
        }
        let (grid, refined) = self.evaluations(axis, &target, variants);
        next_round(&grid, &refined, resolution)
            .into_iter()
            .map(|x| with_links(&self.axes, &self.links, &[x]))
            .collect()
    }

    /// The report of `vessel`'s study from its variants' results (in [`Study::variants`]'
    /// order, then the refinement's rounds), with the least value meeting the target where
    /// there is one.
    pub fn report(&self, vessel: &str, variants: Vec<Variant>) -> StudyReport {
        let least = self.target.map(|t| self.least(&t, &variants));
        let least_power = self
            .target
            .map(|t| searches::least_power(&self.objective, &t, &variants));
        let pareto = searches::pareto_front(&variants);
        let tornado = (self.design == Design::Tornado).then(|| {
            let (base_mps, bars) = searches::tornado_bars(&self.axes, &variants);
            Tornado { base_mps, bars }
        });
        StudyReport {
            vessel: vessel.to_string(),
            objective: self.objective.name().into(),
            figure: searches::Figure::of(&self.objective),
            edition: self.objective.edition(),
            directions_deg: self.objective.directions_deg().to_vec(),
            design: self.design,
            axes: self.axes.clone(),
            links: self.links.clone(),
            variants,
            target: self.target,
            resolution: self.resolution,
            least,
            least_power,
            pareto,
            tornado,
        }
    }
}

/// A study's answer (the `dpcap study` JSON).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct StudyReport {
    pub vessel: String,
    pub objective: String,
    /// What the Pareto front and the tornado measure each variant by (`searches::figure`).
    pub figure: searches::Figure,
    pub edition: crate::thrust::Edition,
    /// The directions of every variant's per-direction arrays, deg: Level 1's and Level
    /// 2-Site's (the wind from, relative to the bow), or operability's headings (from north).
    pub directions_deg: Vec<f64>,
    /// `full`, `sobol:N`, `latin:N` or `tornado`.
    #[cfg_attr(feature = "openapi", schema(value_type = String, example = "full"))]
    pub design: Design,
    pub axes: Vec<Axis>,
    pub links: Vec<Link>,
    pub variants: Vec<Variant>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<Target>,
    /// The width the least value's bracket was narrowed to, in the axis's unit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resolution: Option<f64>,
    /// With a target on a one-axis full study: the least value that meets it (refined to the
    /// study's resolution where it has one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least: Option<Least>,
    /// With a target: the variant of least installed power that meets it, over every axis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub least_power: Option<searches::LeastPower>,
    /// The variants (indices) on the Pareto front of installed power against the study's
    /// `figure`, by increasing power.
    #[serde(default)]
    pub pareto: Vec<usize>,
    /// A tornado design's sensitivity of the capability figure to each axis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tornado: Option<Tornado>,
}

/// The capability figure at the base design and each axis's bar, the widest swing first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Tornado {
    /// The base design's figure, in the report's `figure.unit` (m/s but for operability's
    /// share; the name is Level 1's).
    pub base_mps: Option<f64>,
    pub bars: Vec<searches::TornadoBar>,
}

/// How a study's variants are computed: in order, or on all cores
/// (`crate::work::parallel::AllVariants`); the same answer either way.
pub trait VariantMap {
    fn map(&self, count: usize, f: &(dyn Fn(usize) -> Variant + Sync)) -> Vec<Variant>;
}

/// The variants one after the other (each Level 1's directions by `InOrder`).
pub struct VariantsInOrder;

impl VariantMap for VariantsInOrder {
    fn map(&self, count: usize, f: &(dyn Fn(usize) -> Variant + Sync)) -> Vec<Variant> {
        (0..count).map(f).collect()
    }
}

/// `study` of `base` in process, its variants by `map` (each variant's directions in order).
pub fn run_study(
    base: &Vessel,
    study: &Study,
    map: &impl VariantMap,
) -> Result<StudyReport, design::DesignError> {
    let chosen = study.variants(base)?;
    let in_order = crate::capability::level1::capability::InOrder;
    let run = |values: &[Vec<(String, f64)>]| {
        map.map(values.len(), &|k| {
            variant_of(base, &values[k], &study.objective, &in_order)
        })
    };
    let mut variants = run(&chosen);
    loop {
        let round = study.refinement_round(&variants);
        if round.is_empty() {
            return Ok(study.report(&base.name, variants));
        }
        variants.extend(run(&round));
    }
}

/// A Level 1 study over `design`'s variants of `axes`.
pub fn level1_study(
    base: &Vessel,
    design: Design,
    axes: Vec<Axis>,
    links: Vec<Link>,
    options: &Level1Options,
    target: Option<design::NotationTarget>,
    map: &impl VariantMap,
) -> Result<StudyReport, design::DesignError> {
    let study = Study {
        design,
        axes,
        links,
        objective: Objective::Level1 {
            options: options.clone(),
            details: true,
        },
        target: target.map(Target::Notation),
        resolution: None,
    };
    run_study(base, &study, map)
}
