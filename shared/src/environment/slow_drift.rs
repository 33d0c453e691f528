//! Slowly varying wave drift by Newman's approximation (Newman 1974; Faltinsen 1990, Sea Loads
//! on Ships and Offshore Structures, section 5.4).
//!
//! The sea is a sum of N regular components, amplitude a_i = sqrt(2 S(omega_i) d omega_i), with
//! seeded random phases and frequencies. The second-order difference-frequency drift force is
//! F(t) = sum_ij a_i a_j T_ij cos((omega_i - omega_j) t + phi_i - phi_j). Newman takes the
//! off-diagonal T_ij from the diagonal, T_ij ~ (T_ii + T_jj) / 2, or as here the geometric mean
//! sqrt(T_ii T_jj). DNV-ST-0111's mean-drift formula gives the drift of the whole sea state, not
//! per frequency, so the diagonal is taken flat over the spectrum: T_ii = F_mean / sum a_i^2.
//! Then F(t) = F_mean |A(t)|^2 / sum a_i^2, with A(t) = sum a_i exp(i (omega_i t + phi_i)) the
//! complex wave envelope. Its mean is exactly F_mean, the Level 1 mean drift, and it varies with
//! the wave groups. The factor `envelope(t) = |A(t)|^2 / sum a_i^2` multiplies the mean drift.
//!
//! Frequencies: one per band of N equal bands over [0.5, 3] omega_p, at a random position in its
//! band. With regular spacing the envelope would repeat every 2 pi / d omega (about 40 min at
//! N = 200 for Tp = 10 s), less than the 3 h of a Level 3 run. The envelope is sampled every
//! `SAMPLE_SPACING_S` s (scaled for model scale) and interpolated linearly; its fastest content,
//! the band's width 2.5 omega_p, has periods of Tp / 2.5 or more.
//! First-order (wave-frequency) motion is not modelled: Level 3 judges the low-frequency
//! position, and the wave-frequency motion of a DP vessel is not counteracted by thrust.

use std::f64::consts::TAU;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::environment::wave_spectrum::WaveSpectrum;

/// How the slowly varying drift is drawn.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct SlowDriftSpec {
    pub spectrum: WaveSpectrum,
    #[serde(default = "default_components")]
    pub components: usize,
}

fn default_components() -> usize {
    200
}

/// Lowest and highest component frequency over the peak frequency.
pub const BAND: (f64, f64) = (0.5, 3.0);

/// Envelope samples per peak period: 8 (1.25 s at Tp = 10 s).
pub const SAMPLES_PER_PEAK_PERIOD: f64 = 8.0;

/// One realisation's envelope factor, sampled.
#[derive(Debug, Clone, PartialEq)]
pub struct SlowDrift {
    spacing: f64,
    samples: Vec<f64>,
}

impl SlowDrift {
    /// The envelope factor over [0, duration] s for the spectrum of (hs m, tp s) from `seed`.
    pub fn new(spec: &SlowDriftSpec, hs: f64, tp: f64, duration: f64, seed: u64) -> SlowDrift {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let n = spec.components.max(1);
        let wp = TAU / tp;
        let (lo, hi) = (BAND.0 * wp, BAND.1 * wp);
        let dw = (hi - lo) / n as f64;
        let mut components = Vec::with_capacity(n);
        for i in 0..n {
            let omega = lo + (i as f64 + rng.random::<f64>()) * dw;
            let phase = TAU * rng.random::<f64>();
            let amplitude = (2.0 * spec.spectrum.density(omega, hs, tp) * dw).sqrt();
            components.push((amplitude, omega, phase));
        }
        let spacing = tp / SAMPLES_PER_PEAK_PERIOD;
        let count = (duration / spacing).ceil() as usize + 2;
        SlowDrift {
            spacing,
            samples: envelope(&components, spacing, count),
        }
    }

    /// No slow drift: the factor is 1 at all times.
    pub fn none() -> SlowDrift {
        SlowDrift {
            spacing: 1.0,
            samples: vec![1.0],
        }
    }

    /// |A(t)|^2 / sum a_i^2 at time t (s), linearly interpolated; held beyond the end.
    pub fn factor(&self, t: f64) -> f64 {
        let x = (t / self.spacing).max(0.0);
        let i = x.floor() as usize;
        match (self.samples.get(i), self.samples.get(i + 1)) {
            (Some(a), Some(b)) => a + (x - i as f64) * (b - a),
            (Some(a), None) => *a,
            _ => self.samples.last().copied().unwrap_or(1.0),
        }
    }

    /// The samples (one every `spacing()` s from t = 0).
    pub fn samples(&self) -> &[f64] {
        &self.samples
    }

    pub fn spacing(&self) -> f64 {
        self.spacing
    }
}

/// |sum a exp(i (omega t + phi))|^2 / sum a^2 at t = 0, spacing, 2 spacing, ...: each component
/// is advanced by its rotation exp(i omega spacing) and set exactly from its phase every
/// `REANCHOR` samples, so rounding cannot grow over the run (as the gust series,
/// `environment::gust`); a rotation's modulus error is an ulp, so 256 of them move the
/// envelope by about 1e-13 of itself.
fn envelope(components: &[(f64, f64, f64)], spacing: f64, count: usize) -> Vec<f64> {
    const REANCHOR: usize = 256;
    let power: f64 = components.iter().map(|c| c.0 * c.0).sum();
    if power <= 0.0 {
        return vec![1.0; count.max(1)];
    }
    let exact = |i: usize| -> Vec<(f64, f64)> {
        components
            .iter()
            .map(|&(a, w, phi)| {
                let (s, c) = (w * i as f64 * spacing + phi).sin_cos();
                (a * c, a * s)
            })
            .collect()
    };
    let step: Vec<(f64, f64)> = components
        .iter()
        .map(|&(_, w, _)| ((w * spacing).cos(), (w * spacing).sin()))
        .collect();
    let mut z = exact(0);
    let mut out = Vec::with_capacity(count);
    for i in 0..count {
        if i > 0 && i % REANCHOR == 0 {
            z = exact(i);
        }
        let (re, im) = z
            .iter()
            .fold((0.0, 0.0), |(re, im), &(x, y)| (re + x, im + y));
        out.push((re * re + im * im) / power);
        for (zi, &(c, s)) in z.iter_mut().zip(&step) {
            *zi = (zi.0 * c - zi.1 * s, zi.0 * s + zi.1 * c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> SlowDriftSpec {
        SlowDriftSpec {
            spectrum: WaveSpectrum::PiersonMoskowitz,
            components: 200,
        }
    }

    /// The rotated phasors against the sum evaluated from the phases at each sample: before,
    /// at and after a re-anchoring, and late in a 3 h run.
    #[test]
    fn the_envelope_is_the_phasor_sum_at_every_sample() {
        let components: Vec<(f64, f64, f64)> = (0..50)
            .map(|k| {
                let k = f64::from(k);
                (0.1 + 0.01 * k, 0.02 + 0.003 * k, 0.7 * k)
            })
            .collect();
        let (spacing, count) = (0.2, 54_000);
        let fast = envelope(&components, spacing, count);
        let power: f64 = components.iter().map(|c| c.0 * c.0).sum();
        for i in [0, 1, 255, 256, 257, 30_000, count - 1] {
            let t = i as f64 * spacing;
            let (re, im) = components
                .iter()
                .fold((0.0, 0.0), |(re, im), &(a, w, phi)| {
                    let (s, c) = (w * t + phi).sin_cos();
                    (re + a * c, im + a * s)
                });
            let exact = (re * re + im * im) / power;
            assert!(
                (fast[i] - exact).abs() <= 1e-12 * (1.0 + exact),
                "sample {i}: {} against {exact}",
                fast[i]
            );
        }
    }

    #[test]
    fn the_mean_factor_is_one_so_the_mean_drift_is_level_1s() {
        let d = SlowDrift::new(&spec(), 4.0, 9.0, 3.0 * 3600.0, 7);
        let mean = d.samples().iter().sum::<f64>() / d.samples().len() as f64;
        assert!((mean - 1.0).abs() < 0.05, "mean {mean}");
        assert!(d.samples().iter().all(|&f| f >= 0.0));
        // Gaussian sea: |A|^2 is exponentially distributed, its standard deviation equals its mean
        let var =
            d.samples().iter().map(|f| (f - mean).powi(2)).sum::<f64>() / d.samples().len() as f64;
        assert!((var.sqrt() - 1.0).abs() < 0.1, "std {}", var.sqrt());
    }

    #[test]
    fn the_same_seed_gives_the_same_drift_and_another_seed_another() {
        let a = SlowDrift::new(&spec(), 3.0, 8.0, 600.0, 1);
        assert_eq!(a, SlowDrift::new(&spec(), 3.0, 8.0, 600.0, 1));
        assert_ne!(a, SlowDrift::new(&spec(), 3.0, 8.0, 600.0, 2));
    }
}
