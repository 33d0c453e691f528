//! Wave spectra S(omega) (m^2 s/rad) of a sea state of significant height Hs (m) and peak period
//! Tp (s), for the slowly varying wave drift of Level 3 (`environment/slow_drift.rs`). Source: DNV-RP-C205
//! (2021) section 3.5.5:
//!
//! - Pierson-Moskowitz: S_PM = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega / omega_p)^-4),
//!   omega_p = 2 pi / Tp;
//! - JONSWAP: S_J = A_gamma S_PM gamma^exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)),
//!   sigma = 0.07 below omega_p and 0.09 above, A_gamma = 1 - 0.287 ln(gamma) (normalises m0).

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum WaveSpectrum {
    PiersonMoskowitz,
    Jonswap {
        /// Peak enhancement factor (DNV-RP-C205: 3.3 for the North Sea, 1 = Pierson-Moskowitz).
        #[serde(default = "default_gamma")]
        gamma: f64,
    },
}

fn default_gamma() -> f64 {
    3.3
}

impl WaveSpectrum {
    /// S(omega), m^2 s/rad, for significant height hs (m) and peak period tp (s).
    pub fn density(&self, omega: f64, hs: f64, tp: f64) -> f64 {
        if omega <= 0.0 || hs <= 0.0 || tp <= 0.0 {
            return 0.0;
        }
        let wp = TAU / tp;
        let ratio = wp / omega;
        let pm = 5.0 / 16.0 * hs * hs * wp.powi(4) * omega.powi(-5) * (-1.25 * ratio.powi(4)).exp();
        match *self {
            WaveSpectrum::PiersonMoskowitz => pm,
            WaveSpectrum::Jonswap { gamma } => {
                let sigma = if omega <= wp { 0.07 } else { 0.09 };
                let peak = (-((omega - wp).powi(2)) / (2.0 * sigma * sigma * wp * wp)).exp();
                (1.0 - 0.287 * gamma.ln()) * pm * gamma.powf(peak)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// m0 by the midpoint rule over [0.1, 10] omega_p.
    fn m0(s: &WaveSpectrum, hs: f64, tp: f64) -> f64 {
        let wp = TAU / tp;
        let n = 200_000;
        let (a, b) = (0.1 * wp, 10.0 * wp);
        let dw = (b - a) / n as f64;
        (0..n)
            .map(|i| s.density(a + (i as f64 + 0.5) * dw, hs, tp) * dw)
            .sum()
    }

    #[test]
    fn both_spectra_hold_the_energy_of_their_significant_height() {
        for s in [
            WaveSpectrum::PiersonMoskowitz,
            WaveSpectrum::Jonswap { gamma: 3.3 },
        ] {
            let m0 = m0(&s, 4.0, 9.0);
            // Hs = 4 sqrt(m0); A_gamma is an approximation good to about 1 %
            assert!((4.0 * m0.sqrt() / 4.0 - 1.0).abs() < 0.01, "{s:?}: m0 {m0}");
        }
    }

    #[test]
    fn the_peak_is_at_the_peak_period() {
        for s in [
            WaveSpectrum::PiersonMoskowitz,
            WaveSpectrum::Jonswap { gamma: 3.3 },
        ] {
            let wp = TAU / 8.0;
            let at = s.density(wp, 3.0, 8.0);
            assert!(at > s.density(0.97 * wp, 3.0, 8.0) && at > s.density(1.03 * wp, 3.0, 8.0));
        }
    }
}
