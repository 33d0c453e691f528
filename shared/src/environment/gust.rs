//! Wind gust spectra and seeded gust generators (the seed paper's Davenport gusts, eq. 17).
//!
//! Spectra S(f) in (m/s)^2/Hz of the longitudinal gust at 10 m for a mean speed U10 (m/s):
//! - Davenport: S = 4 kappa L U10 x / (1 + x^2)^(4/3), x = f L / U10 (L = 1200 m).
//! - Harris: S = 4 kappa L U10 / (2 + x^2)^(5/6), x = f L / U10 (L = 1800 m).
//! - NPD / ISO 19901-1: S = 320 (U0/10)^2 (z/10)^0.45 / (1 + f~^n)^(5/(3n)),
//!   f~ = 172 f (z/10)^(2/3) (U0/10)^-0.75, n = 0.468.
//!
//! A realisation is a sum of cosines, amplitude sqrt(2 S(f_k) df_k), at frequencies spread
//! log-uniformly over [f_min, f_max] with a random position inside each band and a random phase,
//! both drawn from a ChaCha RNG seeded by the case's seed: the same seed gives the same gusts on
//! any machine. Optionally the realisation is scaled so that its largest deviation over the run is
//! a given fraction of the mean (the paper uses 5 %).

use std::f64::consts::TAU;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Spectrum {
    Davenport {
        #[serde(default = "davenport_kappa")]
        kappa: f64,
        #[serde(default = "davenport_length")]
        length_m: f64,
    },
    Harris {
        #[serde(default = "davenport_kappa")]
        kappa: f64,
        #[serde(default = "harris_length")]
        length_m: f64,
    },
    Npd {
        #[serde(default = "ten")]
        height_m: f64,
    },
}

fn davenport_kappa() -> f64 {
    0.003
}
fn davenport_length() -> f64 {
    1200.0
}
fn harris_length() -> f64 {
    1800.0
}
fn ten() -> f64 {
    10.0
}

impl Spectrum {
    /// Its parameters are physical: positive surface drag, length scale and height.
    pub(crate) fn check(&self, c: &mut crate::base::validation::Checker) {
        match *self {
            Spectrum::Davenport { kappa, length_m } | Spectrum::Harris { kappa, length_m } => {
                c.positive("kappa", kappa);
                c.positive("length_m", length_m);
            }
            Spectrum::Npd { height_m } => c.positive("height_m", height_m),
        }
    }

    /// S(f), (m/s)^2/Hz, at frequency f (Hz) for mean speed u10 (m/s).
    pub fn density(&self, f: f64, u10: f64) -> f64 {
        if u10 <= 0.0 || f <= 0.0 {
            return 0.0;
        }
        match *self {
            Spectrum::Davenport { kappa, length_m } => {
                let x = f * length_m / u10;
                4.0 * kappa * length_m * u10 * x / (1.0 + x * x).powf(4.0 / 3.0)
            }
            Spectrum::Harris { kappa, length_m } => {
                let x = f * length_m / u10;
                4.0 * kappa * length_m * u10 / (2.0 + x * x).powf(5.0 / 6.0)
            }
            Spectrum::Npd { height_m } => {
                let n = 0.468;
                let z = height_m / 10.0;
                let u = u10 / 10.0;
                let ft = 172.0 * f * z.powf(2.0 / 3.0) * u.powf(-0.75);
                320.0 * u * u * z.powf(0.45) / (1.0 + ft.powf(n)).powf(5.0 / (3.0 * n))
            }
        }
    }
}

/// How to draw one gust realisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct GustSpec {
    pub spectrum: Spectrum,
    #[serde(default = "default_components")]
    pub components: usize,
    #[serde(default = "default_f_min")]
    pub f_min_hz: f64,
    #[serde(default = "default_f_max")]
    pub f_max_hz: f64,
    /// When set, the realisation is scaled so its largest |deviation| over the run equals this
    /// fraction of the mean speed (the paper: 0.05).
    #[serde(default)]
    pub peak_fraction: Option<f64>,
}

fn default_components() -> usize {
    64
}
fn default_f_min() -> f64 {
    0.002
}
fn default_f_max() -> f64 {
    0.5
}

/// Sample spacing of the gust series the simulation interpolates, s; also where the peak for
/// `peak_fraction` is measured.
pub const PEAK_SPACING: f64 = 0.1;

/// One realisation: v_g(t) = sum a_k cos(omega_k t + phi_k).
#[derive(Debug, Clone, PartialEq)]
pub struct Gust {
    pub amplitudes: Vec<f64>,
    pub omegas: Vec<f64>,
    pub phases: Vec<f64>,
}

impl Gust {
    /// Draws the realisation for mean speed `mean` (m/s) over `duration` (s) from `seed`.
    pub fn new(spec: &GustSpec, mean: f64, duration: f64, seed: u64) -> Gust {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let n = spec.components.max(1);
        let ratio = (spec.f_max_hz / spec.f_min_hz).ln();
        let mut gust = Gust {
            amplitudes: vec![],
            omegas: vec![],
            phases: vec![],
        };
        for k in 0..n {
            let lo = spec.f_min_hz * (ratio * k as f64 / n as f64).exp();
            let hi = spec.f_min_hz * (ratio * (k + 1) as f64 / n as f64).exp();
            let f = lo + (hi - lo) * rng.random::<f64>();
            let amplitude = (2.0 * spec.spectrum.density(f, mean) * (hi - lo)).sqrt();
            gust.amplitudes.push(amplitude);
            gust.omegas.push(TAU * f);
            gust.phases.push(TAU * rng.random::<f64>());
        }
        if let Some(fraction) = spec.peak_fraction {
            let peak = gust.sampled(duration, PEAK_SPACING).peak();
            let scale = if peak > 0.0 {
                fraction * mean / peak
            } else {
                0.0
            };
            gust.amplitudes.iter_mut().for_each(|a| *a *= scale);
        }
        gust
    }

    /// Gust speed v_g(t), m/s.
    pub fn speed(&self, t: f64) -> f64 {
        self.amplitudes
            .iter()
            .zip(&self.omegas)
            .zip(&self.phases)
            .map(|((a, w), p)| a * (w * t + p).cos())
            .sum()
    }

    /// The realisation sampled every `spacing` s over [0, duration], for evaluation by linear
    /// interpolation in the simulation loop (a sum of cosines per stage would cost more than the
    /// rest of the model). Samples come from rotating each component's phasor by a fixed step,
    /// re-anchored exactly every 256 samples so rounding cannot drift.
    pub fn sampled(&self, duration: f64, spacing: f64) -> GustSeries {
        let count = (duration / spacing).ceil().max(1.0) as usize + 2;
        let mut values = vec![0.0; count];
        let components: Vec<(f64, f64, f64)> = self
            .amplitudes
            .iter()
            .zip(&self.omegas)
            .zip(&self.phases)
            .map(|((&a, &w), &p)| (a, w, p))
            .collect();
        // four phasors at a time: their rotations are independent chains the processor overlaps,
        // and each sample still takes the components in their order (the same sums to the bit)
        let mut quads = components.chunks_exact(4);
        for quad in quads.by_ref() {
            add_components::<4>(&mut values, quad, spacing);
        }
        for one in quads.remainder().chunks(1) {
            add_components::<1>(&mut values, one, spacing);
        }
        GustSeries { spacing, values }
    }

    /// Standard deviation of the realisation, sqrt(sum a_k^2 / 2), m/s.
    pub fn standard_deviation(&self) -> f64 {
        (self.amplitudes.iter().map(|a| a * a).sum::<f64>() / 2.0).sqrt()
    }
}

/// Adds M components (a, omega, phi) to the samples, each by its phasor rotated a fixed step
/// per sample and re-anchored exactly from its phase every 256 samples.
fn add_components<const M: usize>(
    values: &mut [f64],
    components: &[(f64, f64, f64)],
    spacing: f64,
) {
    let amplitude: [f64; M] = std::array::from_fn(|k| components[k].0);
    let step: [(f64, f64); M] = std::array::from_fn(|k| (components[k].1 * spacing).sin_cos());
    let (mut s, mut c) = ([0.0; M], [0.0; M]);
    for (i, value) in values.iter_mut().enumerate() {
        if i % 256 == 0 {
            for (k, &(_, w, p)) in components.iter().enumerate() {
                (s[k], c[k]) = (w * i as f64 * spacing + p).sin_cos();
            }
        }
        for k in 0..M {
            *value += amplitude[k] * c[k];
            let (step_sin, step_cos) = step[k];
            (c[k], s[k]) = (
                c[k] * step_cos - s[k] * step_sin,
                s[k] * step_cos + c[k] * step_sin,
            );
        }
    }
}

/// A gust realisation on a regular time grid.
#[derive(Debug, Clone, PartialEq)]
pub struct GustSeries {
    pub spacing: f64,
    pub values: Vec<f64>,
}

impl GustSeries {
    /// A series of no gusts.
    pub fn calm() -> GustSeries {
        GustSeries {
            spacing: 1.0,
            values: vec![0.0, 0.0],
        }
    }

    /// v_g(t) by linear interpolation (held at the ends), m/s.
    pub fn at(&self, t: f64) -> f64 {
        let x = (t / self.spacing).max(0.0);
        let i = (x as usize).min(self.values.len() - 2);
        let f = (x - i as f64).min(1.0);
        self.values[i] + f * (self.values[i + 1] - self.values[i])
    }

    /// Largest |v_g| over the samples.
    pub fn peak(&self) -> f64 {
        self.values.iter().fold(0.0, |m, v| m.max(v.abs()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn davenport() -> Spectrum {
        Spectrum::Davenport {
            kappa: 0.003,
            length_m: 1200.0,
        }
    }

    #[test]
    fn davenport_peaks_where_x_is_one_over_sqrt_of_two_thirds() {
        // f S(f) = 4 kappa U^2 x^2 / (1 + x^2)^(4/3) is largest at x = sqrt(3/2) ... check numerically
        let u = 10.0;
        let fs = |x: f64| {
            let f = x * u / 1200.0;
            f * davenport().density(f, u)
        };
        let best = (1..4000)
            .map(|i| i as f64 * 0.001)
            .fold(0.0, |b: f64, x| if fs(x) > fs(b) { x } else { b });
        assert!((best - 3f64.sqrt()).abs() < 2e-3, "{best}");
    }

    #[test]
    fn seeds_reproduce_and_differ() {
        let spec = GustSpec {
            spectrum: davenport(),
            components: 32,
            f_min_hz: 0.002,
            f_max_hz: 0.5,
            peak_fraction: Some(0.05),
        };
        let a = Gust::new(&spec, 4.0, 600.0, 7);
        let b = Gust::new(&spec, 4.0, 600.0, 7);
        let c = Gust::new(&spec, 4.0, 600.0, 8);
        assert_eq!(a, b);
        assert_ne!(a.speed(100.0), c.speed(100.0));
        assert!((a.sampled(600.0, PEAK_SPACING).peak() - 0.2).abs() < 1e-12);
    }

    #[test]
    fn sampled_series_matches_the_sum_of_cosines() {
        // 64 components: four at a time only; 67: and three one by one
        for components in [64, 67] {
            let spec = GustSpec {
                spectrum: davenport(),
                components,
                f_min_hz: 0.002,
                f_max_hz: 0.5,
                peak_fraction: Some(0.05),
            };
            let g = Gust::new(&spec, 4.0, 600.0, 3);
            let series = g.sampled(600.0, PEAK_SPACING);
            for i in [0usize, 1, 255, 256, 257, 3000, 6000] {
                let t = i as f64 * PEAK_SPACING;
                assert!(
                    (series.at(t) - g.speed(t)).abs() < 1e-12,
                    "{components}: {i}"
                );
            }
            // between samples: linear interpolation of a gust band-limited to 0.5 Hz
            let t = 123.45;
            assert!((series.at(t) - g.speed(t)).abs() < 0.01 * 0.2);
        }
    }

    #[test]
    fn unscaled_realisation_carries_the_spectrum_variance() {
        let spec = GustSpec {
            spectrum: davenport(),
            components: 2000,
            f_min_hz: 1e-4,
            f_max_hz: 10.0,
            peak_fraction: None,
        };
        let g = Gust::new(&spec, 10.0, 600.0, 1);
        let variance = g.standard_deviation().powi(2);
        // integral of the Davenport spectrum over all f is 6 kappa U^2 (x from 0 to infinity)
        let expected = 6.0 * 0.003 * 100.0;
        assert!(
            (variance / expected - 1.0).abs() < 0.03,
            "{variance} vs {expected}"
        );
    }
}
