//! Field-path validation errors: every message names the field and the reason, e.g.
//! `thrusters[1].diameter: must be > 0, got -0.05`.

use std::fmt;

/// One invalid value.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct FieldError {
    pub field: String,
    pub reason: String,
}

impl FieldError {
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> FieldError {
        FieldError {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.reason)
    }
}

/// All invalid values of one document, in the order they were found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub struct ValidationErrors(pub Vec<FieldError>);

impl fmt::Display for ValidationErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let lines: Vec<String> = self.0.iter().map(ToString::to_string).collect();
        f.write_str(&lines.join("\n"))
    }
}

/// Collects errors while walking a document; `at` extends the field path.
#[derive(Debug, Default)]
pub struct Checker {
    prefix: String,
    errors: Vec<FieldError>,
}

impl Checker {
    pub fn new() -> Self {
        Self::default()
    }

    fn path(&self, field: &str) -> String {
        if self.prefix.is_empty() {
            field.to_string()
        } else if field.is_empty() {
            self.prefix.clone()
        } else if field.starts_with('[') {
            format!("{}{}", self.prefix, field)
        } else {
            format!("{}.{}", self.prefix, field)
        }
    }

    /// Runs `f` with the path extended by `field` (e.g. `hull` or `thrusters[1]`).
    pub fn at(&mut self, field: &str, f: impl FnOnce(&mut Checker)) {
        let saved = std::mem::take(&mut self.prefix);
        self.prefix = if saved.is_empty() {
            field.to_string()
        } else if field.starts_with('[') {
            format!("{saved}{field}")
        } else {
            format!("{saved}.{field}")
        };
        f(self);
        self.prefix = saved;
    }

    pub fn fail(&mut self, field: &str, reason: impl Into<String>) {
        let field = self.path(field);
        self.errors.push(FieldError {
            field,
            reason: reason.into(),
        });
    }

    /// Finite; returns whether it was, so range checks can be skipped for NaN.
    pub fn finite(&mut self, field: &str, value: f64) -> bool {
        if value.is_finite() {
            true
        } else {
            self.fail(field, format!("must be a finite number, got {value}"));
            false
        }
    }

    pub fn positive(&mut self, field: &str, value: f64) {
        if self.finite(field, value) && value <= 0.0 {
            self.fail(field, format!("must be > 0, got {value}"));
        }
    }

    pub fn non_negative(&mut self, field: &str, value: f64) {
        if self.finite(field, value) && value < 0.0 {
            self.fail(field, format!("must be >= 0, got {value}"));
        }
    }

    /// Within [lo, hi].
    pub fn within(&mut self, field: &str, value: f64, lo: f64, hi: f64) {
        if self.finite(field, value) && !(lo..=hi).contains(&value) {
            self.fail(field, format!("must be between {lo} and {hi}, got {value}"));
        }
    }

    /// Within (0, max]: for limits where zero leaves no room at all (an error criterion).
    pub fn positive_at_most(&mut self, field: &str, value: f64, max: f64) {
        if !(value > 0.0 && value <= max) {
            self.fail(field, format!("must be in (0, {max}], got {value}"));
        }
    }

    pub fn finish(self) -> Result<(), ValidationErrors> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(ValidationErrors(self.errors))
        }
    }
}

/// A list of directions (deg): at least one, every one finite; errors on `directions_deg`.
pub fn check_directions(c: &mut Checker, directions_deg: &[f64]) {
    if directions_deg.is_empty() {
        c.fail("directions_deg", "must hold at least one value");
    }
    if let Some(bad) = directions_deg.iter().find(|d| !d.is_finite()) {
        c.fail(
            "directions_deg",
            format!("must be finite numbers, got {bad}"),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_name_nested_fields() {
        let mut c = Checker::new();
        c.at("thrusters", |c| {
            c.at("[1]", |c| c.positive("diameter", -0.05))
        });
        c.at("hull", |c| {
            c.finite("mass", f64::NAN);
        });
        let e = c.finish().unwrap_err();
        assert_eq!(
            e.0[0].to_string(),
            "thrusters[1].diameter: must be > 0, got -0.05"
        );
        assert_eq!(
            e.0[1].to_string(),
            "hull.mass: must be a finite number, got NaN"
        );
    }
}
