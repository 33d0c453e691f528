//! Design studies: a vessel's capability as a function of its parameters. A study varies
//! parameters addressed by path ([`parameters`]) over a design of variants ([`design`]), computes
//! each variant's objective (DNV-ST-0111 Level 1 here) with its installed power and thrust, and
//! finds the least value of an axis that meets a target. A variant is a pure function of its
//! inputs (the base vessel, its values, the options), so it can be a work item of its own.

pub mod design;
pub mod parameters;

use std::collections::BTreeMap;

use serde::Serialize;

use crate::capability::level1::capability::{
    DirectionMap, Level1Options, Level1Report, level1_with,
};
use crate::capability::level1::results::{Case, Numbers, WorstCase};
use crate::vessel::Vessel;
use design::{Axis, Design, Least, Link, NotationTarget, least_meeting, variants};
use parameters::with_values;

/// A variant's Level 1, as `dpcap level1` writes these fields.
#[derive(Debug, Clone, PartialEq, Serialize)]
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
#[derive(Debug, Clone, PartialEq, Serialize)]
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
    #[serde(skip_serializing_if = "Option::is_none")]
    pub level1: Option<Level1Objective>,
}

/// The vessel with `values` applied and its Level 1 (directions by `map`): a failed variant
/// carries its reason in `status`, never an error.
pub fn level1_variant(
    base: &Vessel,
    values: &[(String, f64)],
    options: &Level1Options,
    map: &impl DirectionMap,
) -> Variant {
    let listed: BTreeMap<String, f64> = values.iter().cloned().collect();
    let failed = |power: Option<f64>, status: String| Variant {
        values: listed.clone(),
        installed_power_kw: power,
        installed_thrust_n: None,
        status,
        level1: None,
    };
    let vessel = match with_values(base, values) {
        Ok(v) => v,
        Err(e) => return failed(None, e.to_string()),
    };
    let power = installed_power_kw(&vessel);
    match level1_with(&vessel, options, map) {
        Ok(r) => Variant {
            values: listed,
            installed_power_kw: Some(power),
            installed_thrust_n: Some(r.thrusters.iter().map(|t| t.nominal_thrust_n).sum()),
            status: "ok".into(),
            level1: Some(r.into()),
        },
        Err(e) => failed(Some(power), e.to_string()),
    }
}

/// The thrusters' installed power, kW.
pub fn installed_power_kw(vessel: &Vessel) -> f64 {
    vessel.thrusters.iter().filter_map(|t| t.power_kw).sum()
}

/// A study's answer (the `dpcap study` JSON).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct StudyReport {
    pub vessel: String,
    pub objective: String,
    pub edition: crate::thrust::Edition,
    pub design: Design,
    pub axes: Vec<Axis>,
    pub links: Vec<Link>,
    pub variants: Vec<Variant>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target: Option<NotationTarget>,
    /// With a target on a one-axis study: the least value that meets it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub least: Option<Least>,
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

/// A Level 1 study over `design`'s variants of `axes`.
pub fn level1_study(
    base: &Vessel,
    design: Design,
    axes: Vec<Axis>,
    links: Vec<Link>,
    options: &Level1Options,
    target: Option<NotationTarget>,
    map: &impl VariantMap,
) -> Result<StudyReport, design::DesignError> {
    let chosen = variants(design, &axes, &links)?;
    let in_order = crate::capability::level1::capability::InOrder;
    let variants = map.map(chosen.len(), &|k| {
        level1_variant(base, &chosen[k], options, &in_order)
    });
    let least = match (&target, axes.as_slice()) {
        (Some(t), [axis]) if design == Design::Full => {
            let meets: Vec<Option<bool>> = variants
                .iter()
                .map(|v| v.level1.as_ref().map(|l| t.met_by(&l.numbers)))
                .collect();
            Some(least_meeting(&axis.values, &meets))
        }
        (Some(_), _) => Some(Least {
            variant: None,
            value: None,
            below: None,
            failing_above: vec![],
            reason: Some("the least value is searched on a one-axis full study".into()),
        }),
        (None, _) => None,
    };
    Ok(StudyReport {
        vessel: base.name.clone(),
        objective: "level1".into(),
        edition: options.edition,
        design,
        axes,
        links,
        variants,
        target,
        least,
    })
}
