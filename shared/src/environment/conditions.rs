//! The environment acting on the vessel (the seed paper's eq. 15: wind + current + waves by linear
//! superposition), and the DNV-ST-0111 Level 1 environment table brought to the vessel's scale.
//!
//! Directions are where each component comes *from*, in the earth frame, rad (0 = from the
//! earth x axis, positive clockwise).

use serde::{Deserialize, Serialize};

use crate::base::data::{LEVEL1_ENVIRONMENT, Level1Row};

/// Instantaneous environment at one time (gusts already applied).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct EnvironmentAt {
    /// m/s
    pub wind_speed: f64,
    /// rad, coming from
    pub wind_from: f64,
    /// m/s
    pub current_speed: f64,
    pub current_from: f64,
    /// Significant wave height, m (0 = no waves).
    pub hs: f64,
    /// Peak period, s.
    pub tp: f64,
    pub waves_from: f64,
    /// The slowly varying wave drift as a fraction of the mean drift (0: the mean only).
    #[serde(default)]
    pub slow_drift: f64,
}

impl EnvironmentAt {
    pub fn calm() -> EnvironmentAt {
        EnvironmentAt::default()
    }

    /// Wind only, of `speed` (m/s) from `from` (rad).
    pub fn wind(speed: f64, from: f64) -> EnvironmentAt {
        EnvironmentAt {
            wind_speed: speed,
            wind_from: from,
            ..EnvironmentAt::default()
        }
    }
}

/// The sine and cosine of the directions an environment's wind, current and waves come from,
/// with the angles they belong to: a run's are the same at every stage, so they are computed once
/// and turned into the body frame by rotation (`relative`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthDirections {
    angles: [f64; 3],
    sin_cos: [(f64, f64); 3],
}

impl EarthDirections {
    pub fn of(env: &EnvironmentAt) -> EarthDirections {
        let angles = [env.wind_from, env.current_from, env.waves_from];
        EarthDirections {
            angles,
            sin_cos: angles.map(f64::sin_cos),
        }
    }

    /// `env`'s: `known` where its angles are env's, else computed.
    pub fn for_env(known: Option<&EarthDirections>, env: &EnvironmentAt) -> EarthDirections {
        match known {
            Some(k) if k.angles == [env.wind_from, env.current_from, env.waves_from] => *k,
            _ => EarthDirections::of(env),
        }
    }

    /// (sin, cos) of each direction less the heading psi, from (sin psi, cos psi): wind,
    /// current, waves.
    pub fn relative(&self, (sin_psi, cos_psi): (f64, f64)) -> [(f64, f64); 3] {
        self.sin_cos
            .map(|(s, c)| (s * cos_psi - c * sin_psi, c * cos_psi + s * sin_psi))
    }
}

/// Current and sea state that DNV-ST-0111 Level 1 pairs with a mean wind speed, at model scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Level1Conditions {
    pub current_mps: f64,
    pub hs_m: f64,
    pub tp_s: f64,
}

/// Level 1 current, Hs and Tp for a wind of `wind_mps` at the vessel's scale, interpolated
/// linearly in wind speed between the table's Beaufort rows. Froude scaling with lambda: speeds
/// and periods scale with sqrt(lambda), lengths with lambda; the table is full scale, so the model
/// wind is first brought to full scale (V sqrt(lambda)) and the result back to the model.
pub fn level1_conditions(wind_mps: f64, froude_scale: f64) -> Level1Conditions {
    let rows: &[Level1Row] = &LEVEL1_ENVIRONMENT;
    let v_full = wind_mps * froude_scale.sqrt();
    let i = rows.partition_point(|r| r.wind_mps <= v_full);
    let (a, b, t) = if i == 0 {
        (rows[0], rows[0], 0.0)
    } else if i == rows.len() {
        (rows[i - 1], rows[i - 1], 0.0)
    } else {
        let (a, b) = (rows[i - 1], rows[i]);
        (a, b, (v_full - a.wind_mps) / (b.wind_mps - a.wind_mps))
    };
    let lerp = |x: f64, y: f64| x + t * (y - x);
    let speed_scale = froude_scale.sqrt();
    Level1Conditions {
        current_mps: lerp(a.current_mps, b.current_mps) / speed_scale,
        hs_m: lerp(a.hs_m, b.hs_m) / froude_scale,
        tp_s: lerp(a.tp_s, b.tp_s) / speed_scale,
    }
}

/// Largest wind speed of the Level 1 table at the vessel's scale, m/s.
pub fn level1_max_wind(froude_scale: f64) -> f64 {
    LEVEL1_ENVIRONMENT.last().map_or(0.0, |r| r.wind_mps) / froude_scale.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_rows_are_reproduced_at_full_scale_and_scaled_for_a_model() {
        let c = level1_conditions(13.8, 1.0);
        assert_eq!(
            c,
            Level1Conditions {
                current_mps: 0.75,
                hs_m: 3.1,
                tp_s: 8.5
            }
        );
        let mid = level1_conditions((1.5 + 3.4) / 2.0, 1.0);
        assert!((mid.current_mps - 0.375).abs() < 1e-12);
        let model = level1_conditions(13.8 / 5.0, 25.0);
        assert!((model.hs_m - 3.1 / 25.0).abs() < 1e-12);
        assert!((model.tp_s - 8.5 / 5.0).abs() < 1e-12);
        assert!((model.current_mps - 0.75 / 5.0).abs() < 1e-12);
    }
}
