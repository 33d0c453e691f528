//! What a study may be asked to reach, each read as "at least": a Level 1 notation
//! (`L1(8, 6, 5, 3)`), a workable share at a site (`90%` or `0.9`: operability), or a limiting
//! wind (`15 m/s`: Level 2-Site, the least over the directions). Each fits one objective.

use serde::{Deserialize, Serialize};

use super::design::NotationTarget;

/// A study's target. A notation serialises as it always has (`{"a": 8, "b": 6, ...}`); a share
/// as `{"workable_share": 0.9}`, a wind as `{"limit_wind_mps": 15}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(untagged)]
pub enum Target {
    /// Level 1's numbers A to D at least these.
    Notation(NotationTarget),
    /// The best-heading workable share (worst case where failures are asked, else intact) at
    /// least this, 0 to 1.
    WorkableShare { workable_share: f64 },
    /// The least limiting wind over the directions (worst case where failures are asked, else
    /// intact) at least this, m/s.
    LimitWind { limit_wind_mps: f64 },
}

/// The words every refused target gets: what each objective takes.
const FORMS: &str = "'L1(8, 6, 5, 3)' (level1; 'L3(8, 6, 5, 3)' level3), a workable share '90%' \
                     or '0.9' (operability) or a limiting wind '15 m/s' (level2-site)";

impl std::str::FromStr for Target {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        let t = text.trim();
        if t.starts_with("L1(") || t.starts_with("L3(") || t.starts_with("DP capability-") {
            return t.parse().map(Target::Notation);
        }
        let bad = || format!("'{text}' is not a target: give {FORMS}");
        let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        if let Some(wind) = t.strip_suffix("m/s") {
            let v = number(wind).ok_or_else(bad)?;
            return if (0.0..=100.0).contains(&v) {
                Ok(Target::LimitWind { limit_wind_mps: v })
            } else {
                Err(format!("'{text}': a limiting wind is 0 to 100 m/s"))
            };
        }
        let share = match t.strip_suffix('%') {
            Some(percent) => number(percent).map(|p| p / 100.0),
            None => number(t),
        }
        .ok_or_else(bad)?;
        if (0.0..=1.0).contains(&share) {
            Ok(Target::WorkableShare {
                workable_share: share,
            })
        } else {
            Err(format!(
                "'{text}': a workable share is 0 to 1 (or 0 % to 100 %); a wind needs 'm/s'"
            ))
        }
    }
}

impl std::fmt::Display for Target {
    /// As `--target` takes it back: `L1(8, 6, NA, 3)`, `90%`, `15 m/s`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let or_na = |n: Option<u8>| n.map_or("NA".to_string(), |n| n.to_string());
        match self {
            Target::Notation(t) => {
                write!(f, "L1({}, {}, {}, {})", t.a, t.b, or_na(t.c), or_na(t.d))
            }
            Target::WorkableShare { workable_share } => write!(f, "{}%", 100.0 * workable_share),
            Target::LimitWind { limit_wind_mps } => write!(f, "{limit_wind_mps} m/s"),
        }
    }
}

impl Target {
    /// The objective (by `Objective::name`) this target fits.
    pub fn objective(&self) -> &'static str {
        match self {
            Target::Notation(_) => "level1",
            Target::WorkableShare { .. } => "operability",
            Target::LimitWind { .. } => "level2-site",
        }
    }

    /// `text` read as a target of objective `name` (by `Objective::name`): the form's error, or
    /// why it does not fit.
    pub fn for_objective(text: &str, name: &str) -> Result<Target, String> {
        let t: Target = text.parse()?;
        t.fits(name).map(|()| t)
    }

    /// Ok where the target fits objective `name`, else why not (in words naming both). A
    /// notation fits Level 3 as it fits Level 1: both have numbers A to D.
    pub fn fits(&self, name: &str) -> Result<(), String> {
        let level3_notation = name == "level3" && matches!(self, Target::Notation(_));
        if self.objective() == name || level3_notation {
            Ok(())
        } else {
            Err(format!(
                "a {} target fits the {} objective, not {name}: give {FORMS}",
                self.kind(),
                self.objective()
            ))
        }
    }

    fn kind(&self) -> &'static str {
        match self {
            Target::Notation(_) => "notation",
            Target::WorkableShare { .. } => "workable-share",
            Target::LimitWind { .. } => "limiting-wind",
        }
    }

    /// The notation, where the target is one.
    pub fn notation(&self) -> Option<&NotationTarget> {
        match self {
            Target::Notation(n) => Some(n),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_read_by_their_form_and_fit_one_objective() {
        let t = |s: &str| s.parse::<Target>();
        assert!(matches!(t("L1(8, 6, 5, 3)"), Ok(Target::Notation(_))));
        assert_eq!(
            t("90%"),
            Ok(Target::WorkableShare {
                workable_share: 0.9
            })
        );
        assert_eq!(t("0.9"), t("90 %"));
        assert_eq!(
            t("15 m/s"),
            Ok(Target::LimitWind {
                limit_wind_mps: 15.0
            })
        );
        assert!(t("15").unwrap_err().contains("m/s"));
        assert!(t("fast").is_err() && t("L1(8, 6)").is_err() && t("120%").is_err());
        let share = t("0.5").unwrap();
        assert!(share.fits("operability").is_ok());
        assert!(share.fits("level1").unwrap_err().contains("operability"));
        // a notation serialises as NotationTarget always has
        let n = serde_json::to_value(t("L1(8, 6, NA, 3)").unwrap()).unwrap();
        assert_eq!(n, serde_json::json!({"a": 8, "b": 6, "c": null, "d": 3}));
        let back: Target = serde_json::from_value(n).unwrap();
        assert!(back.notation().is_some());
        let w: Target = serde_json::from_str(r#"{"limit_wind_mps": 15.0}"#).unwrap();
        assert_eq!(w, t("15 m/s").unwrap());
        for text in ["L1(8, 6, NA, 3)", "90%", "15 m/s"] {
            assert_eq!(t(text).unwrap().to_string(), text);
        }
    }
}
