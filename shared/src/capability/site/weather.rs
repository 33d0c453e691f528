//! One weather state at a site: wind, waves and current each with its own direction, and the
//! constant external forces of an operation (a tow, a pipelay tension, a hawser).
//!
//! Conventions: directions are earth directions in rad, nautical (clockwise from north), and
//! each load's is where it comes FROM (the meteorological convention); a vessel's heading is
//! nautical too. So the direction a load comes from relative to the bow, clockwise (the Level 1
//! loads' `from`), is the load's direction less the heading.

use serde::{Deserialize, Serialize};

use crate::base::validation::{Checker, ValidationErrors};
use crate::environment::level1_loads::SeaState;

/// The largest physical values of a weather state: a wind (m/s), an Hs (m) or Tp (s), a
/// current (m/s). Its check and a hindcast's reading both hold to them.
pub const MAX_WIND_MPS: f64 = 100.0;
pub const MAX_SEA: f64 = 40.0;
pub const MAX_CURRENT_MPS: f64 = 10.0;

/// Wind (10 m, 1 h mean), waves and current, each with the earth direction it comes from.
/// Speeds m/s, lengths m, periods s, directions rad.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WeatherState {
    pub wind_mps: f64,
    pub wind_from: f64,
    /// Significant wave height, m (0: no waves).
    pub hs_m: f64,
    /// Peak period, s.
    pub tp_s: f64,
    pub waves_from: f64,
    pub current_mps: f64,
    pub current_from: f64,
}

impl WeatherState {
    /// All three from one direction (rad): Level 1's collinear weather.
    pub fn collinear(sea: &SeaState, from: f64) -> WeatherState {
        WeatherState {
            wind_mps: sea.wind_mps,
            wind_from: from,
            hs_m: sea.hs_m,
            tp_s: sea.tp_s,
            waves_from: from,
            current_mps: sea.current_mps,
            current_from: from,
        }
    }

    /// The same weather at a model of Froude scale `lambda` (full-scale length over model
    /// length): speeds and periods over sqrt(lambda), heights over lambda.
    pub fn froude_scaled(&self, lambda: f64) -> WeatherState {
        let root = lambda.sqrt();
        WeatherState {
            wind_mps: self.wind_mps / root,
            hs_m: self.hs_m / lambda,
            tp_s: self.tp_s / root,
            current_mps: self.current_mps / root,
            ..*self
        }
    }

    /// The Level 1 sea state of its speeds and wave parameters (the directions apart).
    pub fn sea_state(&self) -> SeaState {
        SeaState {
            wind_mps: self.wind_mps,
            current_mps: self.current_mps,
            hs_m: self.hs_m,
            tp_s: self.tp_s,
        }
    }

    /// Every value finite and physical (a wind up to 100 m/s, Hs and Tp up to 40 m and s, a
    /// current up to 10 m/s, none negative), a positive peak period where there are waves;
    /// errors name the field.
    pub fn check(&self, c: &mut Checker) {
        c.within("wind_mps", self.wind_mps, 0.0, MAX_WIND_MPS);
        c.within("hs_m", self.hs_m, 0.0, MAX_SEA);
        c.within("tp_s", self.tp_s, 0.0, MAX_SEA);
        c.within("current_mps", self.current_mps, 0.0, MAX_CURRENT_MPS);
        for (field, value) in [
            ("wind_from", self.wind_from),
            ("waves_from", self.waves_from),
            ("current_from", self.current_from),
        ] {
            c.finite(field, value);
        }
        if self.hs_m > 0.0 && self.tp_s <= 0.0 {
            c.fail(
                "tp_s",
                format!("must be > 0 where hs_m > 0, got {}", self.tp_s),
            );
        }
    }

    pub fn validate(&self) -> Result<(), ValidationErrors> {
        let mut c = Checker::new();
        self.check(&mut c);
        c.finish()
    }
}

/// A weather state as a person gives one: directions in deg (FROM, nautical), the waves' and the
/// current's the wind's where not given. The command line's `dpcap utilisation` and the API's
/// `/utilisation` take it; their answers echo it resolved.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct WeatherInput {
    pub wind_mps: f64,
    pub wind_from_deg: f64,
    pub hs_m: f64,
    pub tp_s: f64,
    pub waves_from_deg: Option<f64>,
    pub current_mps: f64,
    pub current_from_deg: Option<f64>,
}

impl WeatherInput {
    /// With the waves' and the current's directions filled in.
    pub fn resolved(&self) -> WeatherInput {
        WeatherInput {
            waves_from_deg: Some(self.waves_from_deg.unwrap_or(self.wind_from_deg)),
            current_from_deg: Some(self.current_from_deg.unwrap_or(self.wind_from_deg)),
            ..*self
        }
    }

    /// The state, checked: directions within [-360, 720] deg and [`WeatherState::check`]'s
    /// bounds; errors name this input's fields.
    pub fn state(&self) -> Result<WeatherState, ValidationErrors> {
        let r = self.resolved();
        let (waves, current) = (
            r.waves_from_deg.unwrap_or(r.wind_from_deg),
            r.current_from_deg.unwrap_or(r.wind_from_deg),
        );
        let mut c = Checker::new();
        for (field, deg) in [
            ("wind_from_deg", r.wind_from_deg),
            ("waves_from_deg", waves),
            ("current_from_deg", current),
        ] {
            c.within(field, deg, -360.0, 720.0);
        }
        // the directions first: the state's own check would name them again, in rad
        c.finish()?;
        let state = WeatherState {
            wind_mps: r.wind_mps,
            wind_from: r.wind_from_deg.to_radians(),
            hs_m: r.hs_m,
            tp_s: r.tp_s,
            waves_from: waves.to_radians(),
            current_mps: r.current_mps,
            current_from: current.to_radians(),
        };
        state.validate().map(|()| state)
    }
}

/// The axes an external force is given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(rename_all = "lowercase")]
pub enum Axes {
    /// Body axes: x forward, y to starboard, the moment clockwise seen from above.
    #[default]
    Vessel,
    /// x north, y east: the force keeps its earth direction as the vessel turns; the moment is
    /// about the vessel's origin.
    Earth,
}

/// A constant force on the vessel (N, N, N m), not multiplied by the dynamic factor: it is the
/// operation's own steady load, not the weather's.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct ExternalForce {
    pub fx_n: f64,
    pub fy_n: f64,
    pub mz_nm: f64,
    #[serde(default)]
    pub axes: Axes,
}

impl ExternalForce {
    /// The force in body axes at heading psi (rad).
    pub fn in_body(&self, psi: f64) -> [f64; 3] {
        match self.axes {
            Axes::Vessel => [self.fx_n, self.fy_n, self.mz_nm],
            Axes::Earth => {
                let (s, c) = psi.sin_cos();
                [
                    c * self.fx_n + s * self.fy_n,
                    -s * self.fx_n + c * self.fy_n,
                    self.mz_nm,
                ]
            }
        }
    }

    /// Finite and within what any vessel's thrusters could meet (10^9 N, 10^12 N m).
    pub fn check(&self, c: &mut Checker) {
        c.within("fx_n", self.fx_n, -1e9, 1e9);
        c.within("fy_n", self.fy_n, -1e9, 1e9);
        c.within("mz_nm", self.mz_nm, -1e12, 1e12);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_earth_force_turns_against_the_heading() {
        let north = ExternalForce {
            fx_n: 1000.0,
            axes: Axes::Earth,
            ..ExternalForce::default()
        };
        // heading east: a pull to the north is on the vessel's port side
        let f = north.in_body(std::f64::consts::FRAC_PI_2);
        assert!(f[0].abs() < 1e-9 && (f[1] + 1000.0).abs() < 1e-9);
        let body = ExternalForce {
            fx_n: 1000.0,
            ..ExternalForce::default()
        };
        assert_eq!(body.in_body(1.0), [1000.0, 0.0, 0.0]);
    }

    #[test]
    fn bad_weather_names_its_fields() {
        let w = WeatherState {
            wind_mps: -1.0,
            hs_m: 2.0,
            tp_s: 0.0,
            current_from: f64::NAN,
            ..WeatherState::default()
        };
        let e = w.validate().unwrap_err().to_string();
        assert!(e.contains("wind_mps") && e.contains("tp_s") && e.contains("current_from"));
    }
}
