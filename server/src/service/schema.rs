//! Schemas of request fields whose Rust types say less than the API checks: the limits of
//! `planner::plan` (and `Scenario::validate`) stated in the OpenAPI document, so a client (or a
//! schema-driven fuzzer) knows what is accepted. Composite limits that JSON Schema cannot state
//! (a range's `to` not below its `from`, at most 100,000 cases in a job) are in the descriptions.

use dpcap_shared::simulation::builtin_scenarios::builtin_scenario_names;
use utoipa::openapi::RefOr;
use utoipa::openapi::schema::{
    AdditionalProperties, ArrayBuilder, ObjectBuilder, OneOfBuilder, Schema, Type,
};

fn number(
    minimum: Option<f64>,
    exclusive_minimum: Option<f64>,
    maximum: Option<f64>,
) -> ObjectBuilder {
    ObjectBuilder::new()
        .schema_type(Type::Number)
        .minimum(minimum)
        .exclusive_minimum(exclusive_minimum)
        .maximum(maximum)
}

fn null() -> ObjectBuilder {
    ObjectBuilder::new().schema_type(Type::Null)
}

/// A list of values or `{"from", "to", "step"}` (`to` >= `from`), each value within the bounds.
fn values(description: &str, value: impl Fn() -> ObjectBuilder, optional: bool) -> RefOr<Schema> {
    let list = ArrayBuilder::new()
        .items(value())
        .min_items(Some(1))
        .max_items(Some(100_000));
    let range = ObjectBuilder::new()
        .property("from", value())
        .property("to", value())
        .property("step", number(None, Some(0.0), None))
        .required("from")
        .required("to")
        .required("step");
    let mut one_of = OneOfBuilder::new()
        .item(list)
        .item(range)
        .description(Some(description));
    if optional {
        one_of = one_of.item(null());
    }
    one_of.into()
}

/// Mean wind speeds, kn.
pub fn speeds() -> RefOr<Schema> {
    values(
        "Mean wind speeds, kn, each in (0, 200]: a list or {from, to, step} with to >= from",
        || number(None, Some(0.0), Some(200.0)),
        true,
    )
}

/// Directions the wind comes from, deg.
pub fn directions() -> RefOr<Schema> {
    values(
        "Directions the wind comes from, deg: a list or {from, to, step} with to >= from",
        || number(None, None, None),
        false,
    )
}

/// Directions of a study's Level 1, deg, optional.
pub fn optional_directions() -> RefOr<Schema> {
    values(
        "Directions of the Level 1 analysis, deg, at most 360: a list or {from, to, step} with to >= from",
        || number(None, None, None),
        true,
    )
}

/// Headings of a study's operability, deg, optional.
pub fn optional_headings() -> RefOr<Schema> {
    values(
        "The vessel's headings, deg clockwise from north, at most 720: a list or {from, to, step} with to >= from",
        || number(None, None, None),
        true,
    )
}

/// The values of a study's axis.
pub fn axis_values() -> RefOr<Schema> {
    values(
        "The axis's values: a list or {from, to, step} with to >= from (a value the vessel cannot take fails that variant)",
        || number(None, None, None),
        false,
    )
}

/// Failure criteria of a sweep's cases.
pub fn criteria() -> RefOr<Schema> {
    let object = ObjectBuilder::new()
        .property(
            "max_position_error_loa",
            number(None, Some(0.0), None).description(Some(
                "largest midship distance from the setpoint, in Loa (0.7)",
            )),
        )
        .property(
            "max_heading_error_deg",
            number(None, Some(0.0), Some(180.0))
                .description(Some("largest |heading error|, deg, in (0, 180] (15)")),
        )
        .property(
            "stop_on_failure",
            ObjectBuilder::new()
                .schema_type(Type::Boolean)
                .description(Some("stop a run at its first failure (true)")),
        )
        .additional_properties(Some(AdditionalProperties::FreeForm(false)));
    OneOfBuilder::new().item(object).item(null()).into()
}

/// A built-in scenario's name or a whole scenario document.
pub fn scenario_ref() -> RefOr<Schema> {
    let names = ObjectBuilder::new()
        .schema_type(Type::String)
        .enum_values(Some(builtin_scenario_names()))
        .description(Some("a built-in scenario (`dpcap scenarios`)"));
    let document = ObjectBuilder::new()
        .schema_type(Type::Object)
        .description(Some(
            "a scenario document (`GET /dashboard/scenarios` lists the built-ins as documents); \
         validated as `dpcap simulate` validates scenario files",
        ));
    OneOfBuilder::new().item(names).item(document).into()
}
