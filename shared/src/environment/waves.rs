//! Mean wave drift load for an irregular sea (Hs, Tp) from a relative direction.
//!
//! Model: the mean drift of a fully reflecting vertical wall in irregular waves is
//! rho g Hs^2 / 16 per metre of wall (rho g m0, m0 = Hs^2/16); a ship's side reflects only the
//! part of the wave energy flux that lies above its keel, 1 - exp(-2 k_p T) in deep water
//! (k_p = (2 pi / Tp)^2 / g), so long waves pass under a small hull and short ones are reflected.
//! The beam sees the sea over Lpp (sway) and the bow over B (surge), each with the squared
//! direction cosine of oblique incidence; the yaw arm follows the current's Level 1 law.
//! DNV-ST-0111 Level 1 has its own wave-drift coefficients; they are not among this project's
//! data tables, so this physically derived estimate stands in for them (see docs/model.md).

use std::f64::consts::TAU;

use crate::base::units::GRAVITY;
use crate::environment::current::level1_yaw_arm;

#[derive(Debug, Clone, Copy)]
pub struct WaveModel {
    pub rho_water: f64,
    pub lpp: f64,
    pub beam: f64,
    pub draft: f64,
}

/// Fraction of the incident energy flux above the keel, 1 - exp(-2 k_p T).
pub fn reflected_fraction(m: &WaveModel, tp: f64) -> f64 {
    if tp <= 0.0 {
        return 0.0;
    }
    let k = (TAU / tp).powi(2) / GRAVITY;
    1.0 - (-2.0 * k * m.draft).exp()
}

/// (X, Y, N) for significant height hs (m), peak period tp (s), waves from (sin g, cos g).
pub fn wave_drift_load(m: &WaveModel, hs: f64, tp: f64, (sin_g, cos_g): (f64, f64)) -> [f64; 3] {
    let per_metre = m.rho_water * GRAVITY * hs * hs / 16.0 * reflected_fraction(m, tp);
    let x = -per_metre * m.beam * cos_g * cos_g.abs();
    let y = -per_metre * m.lpp * sin_g * sin_g.abs();
    [x, y, y * level1_yaw_arm((sin_g, cos_g), m.lpp)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_waves_reflect_long_waves_pass() {
        let m = WaveModel {
            rho_water: 1000.0,
            lpp: 0.9,
            beam: 0.3,
            draft: 0.085,
        };
        assert!(reflected_fraction(&m, 0.3) > 0.99);
        assert!(reflected_fraction(&m, 10.0) < 0.01);
        let beam_sea = wave_drift_load(&m, 0.05, 0.5, 90f64.to_radians().sin_cos());
        let expected = -1000.0 * GRAVITY * 0.0025 / 16.0 * reflected_fraction(&m, 0.5) * 0.9;
        assert!((beam_sea[1] - expected).abs() < 1e-12);
        assert!(beam_sea[0].abs() < 1e-12);
    }
}
