//! Lists of values, as the command line and the API give them: `FROM:TO:STEP` (inclusive of TO
//! when it falls on a step) or a comma list `a,b,c` on the command line, `[a, b, c]` or
//! `{"from", "to", "step"}` in JSON. Both forms expand through the one `expand_range`.

use serde::{Deserialize, Serialize};

use crate::base::validation::FieldError;

/// Largest number of values one range may expand to.
pub const MAX_VALUES: usize = 100_000;

/// Why `FROM:TO:STEP` does not expand; the messages are the command line's.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RangeError {
    #[error("from, to and step must be finite numbers")]
    NotFinite,
    #[error("step must be > 0, got {step}")]
    Step { step: f64 },
    #[error("TO ({to}) is below FROM ({from})")]
    Reversed { from: f64, to: f64 },
    /// `count` is a float: a range like 0:1e300:1 has more values than a `usize` holds.
    #[error("{count} values, more than the {MAX_VALUES} allowed")]
    TooMany { count: f64 },
}

/// The values from `from` to `to` (inclusive when it falls on a step) in steps of `step`.
pub fn expand_range(from: f64, to: f64, step: f64) -> Result<Vec<f64>, RangeError> {
    if !(from.is_finite() && to.is_finite() && step.is_finite()) {
        return Err(RangeError::NotFinite);
    }
    if step <= 0.0 {
        return Err(RangeError::Step { step });
    }
    if to < from {
        return Err(RangeError::Reversed { from, to });
    }
    // tolerate rounding so that 0:350:10 ends on 350
    let count = ((to - from) / step + 1e-9).floor() + 1.0;
    if count > MAX_VALUES as f64 {
        return Err(RangeError::TooMany { count });
    }
    Ok((0..count as usize)
        .map(|i| from + i as f64 * step)
        .collect())
}

/// A command-line list: `FROM:TO:STEP` or `a,b,c`.
pub fn parse_list(text: &str) -> Result<Vec<f64>, String> {
    let text = text.trim();
    if text.is_empty() {
        return Err("empty list".into());
    }
    if text.contains(':') {
        return parse_range(text);
    }
    text.split(',').map(|p| number(p.trim())).collect()
}

fn number(p: &str) -> Result<f64, String> {
    let v: f64 = p.parse().map_err(|_| format!("'{p}' is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("'{p}' is not a finite number"))
    }
}

fn parse_range(text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [from, to, step] = parts[..] else {
        return Err(format!("'{text}' is not FROM:TO:STEP"));
    };
    expand_range(number(from)?, number(to)?, number(step)?).map_err(|e| e.to_string())
}

/// Three comma-separated numbers, e.g. a force demand `X,Y,N`.
pub fn parse_triple(text: &str) -> Result<[f64; 3], String> {
    let v: Vec<f64> = text
        .split(',')
        .map(|p| number(p.trim()))
        .collect::<Result<_, _>>()?;
    v.try_into()
        .map_err(|v: Vec<f64>| format!("needs three comma-separated numbers, got {}", v.len()))
}

/// A list of values in JSON: `[a, b, c]` or `{"from", "to", "step"}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(untagged)]
pub enum Values {
    List(Vec<f64>),
    Range { from: f64, to: f64, step: f64 },
}

impl Values {
    /// The values, at least one and all finite; errors name `field` (or `field.step`,
    /// `field.to`).
    pub fn expand(&self, field: &str) -> Result<Vec<f64>, FieldError> {
        let values = match self {
            Values::List(v) => v.clone(),
            Values::Range { from, to, step } => {
                expand_range(*from, *to, *step).map_err(|e| range_field_error(field, &e))?
            }
        };
        if values.is_empty() {
            return Err(FieldError::new(field, "must hold at least one value"));
        }
        if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
            return Err(FieldError::new(
                field,
                format!("must be finite numbers, got {bad}"),
            ));
        }
        Ok(values)
    }
}

/// A range error in the API's words, on the JSON field it concerns.
fn range_field_error(field: &str, e: &RangeError) -> FieldError {
    match e {
        RangeError::NotFinite => FieldError::new(field, e.to_string()),
        RangeError::Step { step } => {
            FieldError::new(format!("{field}.step"), format!("must be > 0, got {step}"))
        }
        RangeError::Reversed { from, to } => FieldError::new(
            format!("{field}.to"),
            format!("must not be below from ({from}), got {to}"),
        ),
        RangeError::TooMany { count } => FieldError::new(
            field,
            format!("expands to {count} values, more than {MAX_VALUES}"),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists() {
        let d = parse_list("0:350:10").unwrap();
        assert_eq!(d.len(), 36);
        assert_eq!(d[35], 350.0);
        assert_eq!(parse_list("6:15:1").unwrap().len(), 10);
        assert_eq!(parse_list("0.5, 7 ,90").unwrap(), vec![0.5, 7.0, 90.0]);
        assert!(parse_list("0:10:0").unwrap_err().contains("step"));
        assert!(parse_list("10:0:1").is_err());
        assert!(parse_list("a,b").unwrap_err().contains("'a'"));
        assert!(parse_list("1,nan").is_err());
        assert!(parse_list("0:1e9:0.001").unwrap_err().contains("more than"));
        assert_eq!(parse_triple("1,-2,0.5").unwrap(), [1.0, -2.0, 0.5]);
        assert!(parse_triple("1,2").is_err());
    }

    #[test]
    fn command_line_messages_are_unchanged() {
        assert_eq!(
            parse_list("0:350:0").unwrap_err(),
            "step must be > 0, got 0"
        );
        assert_eq!(
            parse_list("10:0:1").unwrap_err(),
            "TO (0) is below FROM (10)"
        );
        assert_eq!(
            parse_list("0:1000000:1").unwrap_err(),
            "1000001 values, more than the 100000 allowed"
        );
        // more values than a usize counts: an error, not an overflow
        assert!(parse_list("0:1e300:1").unwrap_err().contains("more than"));
    }

    #[test]
    fn json_values_name_their_field() {
        let range = |from, to, step| Values::Range { from, to, step };
        assert_eq!(
            range(0.0, 20.0, 10.0).expand("d").unwrap(),
            [0.0, 10.0, 20.0]
        );
        let field = |v: Values| v.expand("speeds_kn").unwrap_err().field;
        assert_eq!(field(range(0.0, 1.0, 0.0)), "speeds_kn.step");
        assert_eq!(field(range(1.0, 0.0, 1.0)), "speeds_kn.to");
        assert_eq!(field(range(0.0, 1e9, 1.0)), "speeds_kn");
        assert_eq!(field(range(0.0, f64::INFINITY, 1.0)), "speeds_kn");
        assert_eq!(field(Values::List(vec![])), "speeds_kn");
        let e = Values::List(vec![1.0, f64::NAN]).expand("d").unwrap_err();
        assert_eq!(e.to_string(), "d: must be finite numbers, got NaN");
        let e = range(0.0, 1.0, -1.0).expand("d").unwrap_err();
        assert_eq!(e.to_string(), "d.step: must be > 0, got -1");
        let e = range(0.0, 1e6, 1.0).expand("d").unwrap_err();
        assert_eq!(
            e.to_string(),
            "d: expands to 1000001 values, more than 100000"
        );
    }
}
