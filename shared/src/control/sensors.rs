//! Position and heading sensors as the DP controller sees them (DNV-ST-0111 Level 3: "sensors
//! with noise and delays"): the true pose delayed by a fixed time and with white Gaussian noise
//! on x, y and heading, drawn from a seeded ChaCha stream. The criteria and the recorder keep
//! the true pose.

use std::collections::VecDeque;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::base::validation::Checker;

/// Noise and delay of the position reference and the gyro compass.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    /// Standard deviation of the noise on each of x and y, m.
    #[serde(default)]
    pub position_noise_m: f64,
    /// Standard deviation of the heading noise, deg.
    #[serde(default)]
    pub heading_noise_deg: f64,
    /// Delay of every measurement, s.
    #[serde(default)]
    pub delay_s: f64,
}

/// Longest sensor delay accepted, s.
pub const MAX_DELAY_S: f64 = 60.0;

impl SensorSpec {
    pub(crate) fn check(&self, c: &mut Checker) {
        c.non_negative("position_noise_m", self.position_noise_m);
        c.non_negative("heading_noise_deg", self.heading_noise_deg);
        c.within("delay_s", self.delay_s, 0.0, MAX_DELAY_S);
    }
}

/// The sensors of one run.
#[derive(Debug, Clone)]
pub struct Sensors {
    spec: SensorSpec,
    rng: ChaCha8Rng,
    /// (time, true pose) samples not yet older than the delay
    history: VecDeque<(f64, [f64; 3])>,
}

impl Sensors {
    pub fn new(spec: &SensorSpec, seed: u64) -> Sensors {
        Sensors {
            spec: spec.clone(),
            rng: ChaCha8Rng::seed_from_u64(seed),
            history: VecDeque::new(),
        }
    }

    /// The pose measured at time t (s) from the true pose (x m, y m, psi rad): the last sample
    /// at least `delay_s` old (the oldest one early in the run), plus noise.
    pub fn measure(&mut self, t: f64, pose: [f64; 3]) -> [f64; 3] {
        self.history.push_back((t, pose));
        while self.history.len() > 1 && self.history[1].0 <= t - self.spec.delay_s {
            self.history.pop_front();
        }
        let [x, y, psi] = self.history[0].1;
        let heading_noise = self.spec.heading_noise_deg.to_radians();
        [
            x + self.spec.position_noise_m * self.gaussian(),
            y + self.spec.position_noise_m * self.gaussian(),
            psi + heading_noise * self.gaussian(),
        ]
    }

    /// A standard normal draw (Box-Muller).
    fn gaussian(&mut self) -> f64 {
        let u1: f64 = 1.0 - self.rng.random::<f64>();
        let u2: f64 = self.rng.random::<f64>();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_delay_holds_the_pose_back_and_the_noise_has_its_deviation() {
        let spec = SensorSpec {
            position_noise_m: 0.0,
            heading_noise_deg: 0.0,
            delay_s: 2.0,
        };
        let mut s = Sensors::new(&spec, 1);
        let seen: Vec<f64> = (0..10)
            .map(|i| s.measure(f64::from(i), [f64::from(i), 0.0, 0.0])[0])
            .collect();
        assert_eq!(seen, vec![0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
        let noisy = SensorSpec {
            position_noise_m: 0.5,
            ..spec
        };
        let mut s = Sensors::new(&noisy, 7);
        let n = 20_000;
        let xs: Vec<f64> = (0..n)
            .map(|i| s.measure(f64::from(i), [0.0; 3])[0])
            .collect();
        let mean = xs.iter().sum::<f64>() / f64::from(n);
        let std = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / f64::from(n)).sqrt();
        assert!(
            mean.abs() < 0.02 && (std - 0.5).abs() < 0.02,
            "{mean} {std}"
        );
    }
}
