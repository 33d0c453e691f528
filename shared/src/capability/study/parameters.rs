//! A vessel's parameters addressed by path, as its file spells them: `hull.lpp`,
//! `wind.lateral_area`, `thrusters.BT1.power_kw` (a list of named items by name),
//! `power.switchboards.SWBD 1.generated_kw`, `hull.skegs.0.x` (an unnamed list by index). Every
//! number of the vessel's document is one; a study varies some of them.

use serde_json::Value;

use crate::vessel::Vessel;

/// Why a path or a value cannot be applied.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParameterError {
    #[error("no parameter '{path}'{}", near_text(.near))]
    Unknown { path: String, near: Vec<String> },
    #[error("'{path}': {reason}")]
    Invalid { path: String, reason: String },
}

fn near_text(near: &[String]) -> String {
    if near.is_empty() {
        String::new()
    } else {
        format!(" (near it: {})", near.join(", "))
    }
}

/// The vessel as its document (the JSON of its file).
pub fn document(vessel: &Vessel) -> Value {
    serde_json::to_value(vessel).expect("a vessel is always a JSON document")
}

/// An element's segment: a named item's name, else its index.
fn segment(item: &Value, index: usize) -> String {
    item.get("name")
        .and_then(Value::as_str)
        .map_or_else(|| index.to_string(), str::to_string)
}

fn walk(value: &Value, prefix: &str, out: &mut Vec<(String, f64)>) {
    let join = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match value {
        Value::Number(n) => out.extend(n.as_f64().map(|v| (prefix.to_string(), v))),
        Value::Object(map) => map.iter().for_each(|(k, v)| walk(v, &join(k), out)),
        Value::Array(items) => items
            .iter()
            .enumerate()
            .for_each(|(i, v)| walk(v, &join(&segment(v, i)), out)),
        _ => {}
    }
}

/// Every number the vessel's document has, with its path and value, in the document's order.
pub fn parameters(vessel: &Vessel) -> Vec<(String, f64)> {
    let mut out = vec![];
    walk(&document(vessel), "", &mut out);
    out
}

/// The paths most like `path` (at most five), for an error that helps.
pub fn near(path: &str, known: &[(String, f64)]) -> Vec<String> {
    let mut scored: Vec<(f64, &String)> = known
        .iter()
        .map(|(p, _)| (strsim::normalized_damerau_levenshtein(path, p), p))
        .filter(|(score, _)| *score > 0.5)
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0));
    scored.into_iter().take(5).map(|(_, p)| p.clone()).collect()
}

/// Every path the vessel has, or the first it lacks with the paths near it (a study checks its
/// axes and links before its variants).
pub fn check_paths<'a>(
    vessel: &Vessel,
    paths: impl IntoIterator<Item = &'a str>,
) -> Result<(), ParameterError> {
    let known = parameters(vessel);
    match paths
        .into_iter()
        .find(|p| !known.iter().any(|(k, _)| k == p))
    {
        Some(path) => Err(ParameterError::Unknown {
            path: path.to_string(),
            near: near(path, &known),
        }),
        None => Ok(()),
    }
}

/// The value slot at `path` in `doc`, following named items by name and others by index.
fn slot<'a>(doc: &'a mut Value, path: &str) -> Option<&'a mut Value> {
    let mut here = doc;
    let mut rest = path;
    while !rest.is_empty() {
        here = match here {
            Value::Object(map) => {
                // the vessel's keys have no dots (items' names may have spaces and dots)
                let (key, tail) = rest.split_once('.').unwrap_or((rest, ""));
                rest = tail;
                map.get_mut(key)?
            }
            Value::Array(items) => {
                // the first item whose name (or index) ends at a segment boundary of the path
                let found = items.iter().enumerate().find_map(|(i, item)| {
                    let name = segment(item, i);
                    let tail = rest.strip_prefix(name.as_str())?;
                    (tail.is_empty() || tail.starts_with('.')).then_some((i, tail.len()))
                });
                let (i, tail_len) = found?;
                rest = rest[rest.len() - tail_len..].trim_start_matches('.');
                &mut items[i]
            }
            _ => return None,
        };
    }
    Some(here)
}

/// The vessel's document (its file's JSON) with each `(path, value)` set: what a variant is,
/// before its validation. Two variants with the same document are the same vessel, so a study
/// keys a variant's result by it. An unknown path names the paths near it.
pub fn applied(doc: &Value, values: &[(String, f64)]) -> Result<Value, ParameterError> {
    let mut out = doc.clone();
    for (path, v) in values {
        let Some(target) = slot(&mut out, path).filter(|t| t.is_number()) else {
            let mut known = vec![];
            walk(doc, "", &mut known);
            return Err(ParameterError::Unknown {
                path: path.clone(),
                near: near(path, &known),
            });
        };
        *target = serde_json::Number::from_f64(*v).map_or(Value::Null, Value::Number);
    }
    Ok(out)
}

/// The vessel with each `(path, value)` set, validated: an unknown path names the paths near
/// it; a value the vessel cannot take fails with the vessel validation's message.
pub fn with_values(vessel: &Vessel, values: &[(String, f64)]) -> Result<Vessel, ParameterError> {
    let doc = applied(&document(vessel), values)?;
    let invalid = |reason: String| ParameterError::Invalid {
        path: values
            .iter()
            .map(|(p, _)| p.as_str())
            .collect::<Vec<_>>()
            .join(", "),
        reason,
    };
    let changed: Vessel = serde_json::from_value(doc).map_err(|e| invalid(e.to_string()))?;
    changed.validate().map_err(|e| invalid(e.to_string()))?;
    Ok(changed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_name_items_by_name_and_set_what_they_name() {
        let psv = Vessel::builtin("psv-80").unwrap();
        let all = parameters(&psv);
        let get = |p: &str| all.iter().find(|(q, _)| q == p).map(|(_, v)| *v);
        assert_eq!(get("thrusters.BT1.power_kw"), Some(900.0));
        assert_eq!(get("wind.lateral_area"), Some(700.0));
        assert_eq!(get("hull.lpp"), Some(80.0));
        assert!(
            all.iter()
                .any(|(p, _)| p.starts_with("power.switchboards.SWBD 1."))
        );
        let changed = with_values(&psv, &[("thrusters.BT1.power_kw".into(), 1200.0)]).unwrap();
        assert_eq!(changed.thrusters[2].power_kw, Some(1200.0));
        assert_eq!(changed.thrusters[3], psv.thrusters[3]);
        // the same value back is the same vessel
        let same = with_values(&psv, &[("thrusters.BT1.power_kw".into(), 900.0)]).unwrap();
        assert_eq!(same, psv);
    }

    #[test]
    fn an_unknown_path_names_those_near_it_and_a_bad_value_the_vessels_reason() {
        let psv = Vessel::builtin("psv-80").unwrap();
        let e = with_values(&psv, &[("thrusters.BT1.power_kv".into(), 1.0)]).unwrap_err();
        let text = e.to_string();
        assert!(
            text.starts_with("no parameter 'thrusters.BT1.power_kv' (near it: "),
            "{text}"
        );
        assert!(text.contains("thrusters.BT1.power_kw"), "{text}");
        let e = with_values(&psv, &[("hull.lpp".into(), -5.0)]).unwrap_err();
        assert!(e.to_string().contains("hull.lpp"), "{e}");
    }
}
