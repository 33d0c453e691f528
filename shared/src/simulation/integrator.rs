//! Fixed-step integrator: fourth-order exponential time differencing (ETDRK4, Cox & Matthews
//! 2002) with the motors' electrical decay -(R/L) i as the exactly integrated linear part.
//!
//! The armature's time constant L/R (sub-millisecond at model scale) would force an explicit
//! method to steps far below the mechanical time scales. ETDRK4 integrates y' = c y + N(y, t)
//! with the exponentials of c h, so it is stable for any R/L and reproduces the quasi-static
//! current; where c = 0 (pose, velocity, shaft speed) it reduces to classical RK4. The azimuth
//! angles follow the exact rate-limited slew at each stage time (`azimuth::slew`).

use crate::environment::EnvironmentAt;
use crate::plant::azimuth::slew;
use crate::plant::{ActuatorInputs, Directions, Plant, PlantState, STATE_LEN};

/// Per-component ETDRK4 coefficients for one step h (component's linear coefficient c, z = c h).
#[derive(Debug, Clone)]
pub struct Integrator {
    pub dt: f64,
    /// c of each component (-R/L on currents, 0 elsewhere)
    linear: [f64; STATE_LEN],
    e_half: [f64; STATE_LEN],
    e_full: [f64; STATE_LEN],
    /// (h/2) phi1(z/2)
    a_half: [f64; STATE_LEN],
    /// h (phi1 - 3 phi2 + 4 phi3), h (2 phi2 - 4 phi3), h (4 phi3 - phi2) at z
    f1: [f64; STATE_LEN],
    f2: [f64; STATE_LEN],
    f3: [f64; STATE_LEN],
    slew_rates: Vec<f64>,
}

/// phi1, phi2, phi3 of z: phi_k(z) = sum_j z^j / (j + k)!, by series near 0 (where the closed
/// forms cancel) and by the closed forms elsewhere.
pub fn phi(z: f64) -> (f64, f64, f64) {
    if z == 0.0 {
        // the series' value, exactly: most components (pose, velocity, shaft speed) have no
        // linear part, and a one-step case would spend a twentieth of its time summing zeros
        return (1.0, 0.5, 1.0 / 6.0);
    }
    if z.abs() < 1.0 {
        let series = |k: u32| {
            let mut term = 1.0 / (1..=k).map(f64::from).product::<f64>();
            let mut sum = term;
            for j in 1..30 {
                term *= z / f64::from(j + k);
                sum += term;
            }
            sum
        };
        (series(1), series(2), series(3))
    } else {
        let e = z.exp();
        let p1 = (e - 1.0) / z;
        let p2 = (e - 1.0 - z) / (z * z);
        let p3 = (e - 1.0 - z - 0.5 * z * z) / (z * z * z);
        (p1, p2, p3)
    }
}

impl Integrator {
    pub fn new(plant: &Plant, dt: f64) -> Integrator {
        let mut linear = [0.0; STATE_LEN];
        for (k, t) in plant.thrusters.iter().enumerate() {
            linear[PlantState::current_index(k)] = -t.drive.decay_rate();
        }
        let mut it = Integrator {
            dt,
            linear,
            e_half: [0.0; STATE_LEN],
            e_full: [0.0; STATE_LEN],
            a_half: [0.0; STATE_LEN],
            f1: [0.0; STATE_LEN],
            f2: [0.0; STATE_LEN],
            f3: [0.0; STATE_LEN],
            slew_rates: plant.thrusters.iter().map(|t| t.slew_rate).collect(),
        };
        for (j, &c) in linear.iter().enumerate() {
            let z = c * dt;
            let (p1, p2, p3) = phi(z);
            let (half1, _, _) = phi(z / 2.0);
            it.e_half[j] = (z / 2.0).exp();
            it.e_full[j] = z.exp();
            it.a_half[j] = dt / 2.0 * half1;
            it.f1[j] = dt * (p1 - 3.0 * p2 + 4.0 * p3);
            it.f2[j] = dt * (2.0 * p2 - 4.0 * p3);
            it.f3[j] = dt * (4.0 * p3 - p2);
        }
        it
    }

    /// N(y) = f(y) - c y: the derivative without the exactly integrated linear part.
    fn nonlinear(
        &self,
        plant: &Plant,
        y: &PlantState,
        directions: &Directions,
        inputs: &ActuatorInputs,
        env: &EnvironmentAt,
    ) -> [f64; STATE_LEN] {
        let f = plant.derivative_with(y, directions, inputs, env);
        std::array::from_fn(|j| f.0[j] - self.linear[j] * y.0[j])
    }

    fn slew_to(
        &self,
        state: &mut PlantState,
        start: &PlantState,
        inputs: &ActuatorInputs,
        elapsed: f64,
    ) {
        for (k, &rate) in self.slew_rates.iter().enumerate() {
            if rate > 0.0 {
                let i = PlantState::azimuth_index(k);
                state.0[i] = slew(start.0[i], inputs.azimuth_command[k], rate, elapsed);
            }
        }
    }

    /// Advances the state by one step dt from time t, with the inputs held and the environment
    /// given as a function of time.
    pub fn step(
        &self,
        plant: &Plant,
        y: &PlantState,
        inputs: &ActuatorInputs,
        environment: impl Fn(f64) -> EnvironmentAt,
        t: f64,
    ) -> PlantState {
        self.step_from(plant, (y, None), inputs, environment, t).0
    }

    /// `step` from y and, if known, the directions of another state (the last step's end),
    /// taken where its angles are y's; returns the next state and its directions.
    pub fn step_from(
        &self,
        plant: &Plant,
        (y, known): (&PlantState, Option<&Directions>),
        inputs: &ActuatorInputs,
        environment: impl Fn(f64) -> EnvironmentAt,
        t: f64,
    ) -> (PlantState, Directions) {
        let h = self.dt;
        let env_start = environment(t);
        let env_mid = environment(t + h / 2.0);
        let env_end = environment(t + h);
        // the azimuths' directions, computed once per angle: b slews as far as a, the step's
        // end as far as c, and an azimuth at its command has one angle throughout
        let directions = plant.directions(y, known);
        let nu = self.nonlinear(plant, y, &directions, inputs, &env_start);
        let mut a = PlantState(std::array::from_fn(|j| {
            self.e_half[j] * y.0[j] + self.a_half[j] * nu[j]
        }));
        self.slew_to(&mut a, y, inputs, h / 2.0);
        let directions = plant.directions(&a, Some(&directions));
        let na = self.nonlinear(plant, &a, &directions, inputs, &env_mid);
        let mut b = PlantState(std::array::from_fn(|j| {
            self.e_half[j] * y.0[j] + self.a_half[j] * na[j]
        }));
        self.slew_to(&mut b, y, inputs, h / 2.0);
        let nb = self.nonlinear(plant, &b, &directions, inputs, &env_mid);
        let mut c = PlantState(std::array::from_fn(|j| {
            self.e_half[j] * a.0[j] + self.a_half[j] * (2.0 * nb[j] - nu[j])
        }));
        self.slew_to(&mut c, y, inputs, h);
        let directions = plant.directions(&c, Some(&directions));
        let nc = self.nonlinear(plant, &c, &directions, inputs, &env_end);
        let mut next = PlantState(std::array::from_fn(|j| {
            self.e_full[j] * y.0[j]
                + self.f1[j] * nu[j]
                + self.f2[j] * (na[j] + nb[j])
                + self.f3[j] * nc[j]
        }));
        self.slew_to(&mut next, y, inputs, h);
        (next, directions)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phi_at_zero_is_the_series_at_zero() {
        let series_at_zero = phi(f64::MIN_POSITIVE);
        assert_eq!(phi(0.0), series_at_zero);
        assert_eq!(phi(0.0), (1.0, 0.5, 1.0 / 6.0));
    }

    #[test]
    fn phi_functions_are_continuous_across_the_series_switch() {
        for z in [-1.0 - 1e-9, -1.0 + 1e-9, 0.999_999_999, 1.000_000_001] {
            let (a1, a2, a3) = phi(z);
            let e = f64::exp(z);
            assert!((a1 - (e - 1.0) / z).abs() < 1e-12);
            assert!((a2 - (e - 1.0 - z) / (z * z)).abs() < 1e-12);
            assert!((a3 - (e - 1.0 - z - z * z / 2.0) / z.powi(3)).abs() < 1e-11);
        }
        let (p1, p2, p3) = phi(0.0);
        assert_eq!((p1, p2, p3), (1.0, 0.5, 1.0 / 6.0));
    }

    #[test]
    fn etd_solves_a_stiff_linear_decay_exactly() {
        // y' = -2000 y + 2000 (forcing constant): y(h) = 1 - e^(-2000 h) from 0, any step
        let lam = 2000.0;
        let h = 0.01;
        let z = -lam * h;
        let (p1, p2, p3) = phi(z);
        let forcing = lam;
        // constant N: every stage sees the same forcing
        let y1 = h * (p1 - 3.0 * p2 + 4.0 * p3) * forcing
            + 2.0 * h * (2.0 * p2 - 4.0 * p3) * forcing
            + h * (4.0 * p3 - p2) * forcing;
        assert!((y1 - (1.0 - z.exp())).abs() < 1e-12);
    }
}
