//! Fixed-step integrator: fourth-order exponential time differencing (ETDRK4, Cox & Matthews
//! 2002) with the drives' stiff linear dynamics as the exactly integrated linear part.
//!
//! The armature's time constant L/R (sub-millisecond at model scale) would force an explicit
//! method to steps far below the mechanical time scales, and so, once the step reaches a few
//! hundredths of a second, would the DC motor's electromechanical mode: the back-EMF and the
//! shaft-speed loop's proportional path (closed inside the plant, `plant/speed_loop.rs`) pull
//! the motor speed to its reference within tens of milliseconds. ETDRK4 integrates
//! y' = L y + N(y, t) with the exponentials of L h, so it is stable for any such rate. L is
//! -(1/tau_q) on an electric drive's torque and, per DC motor under its speed loop
//! (`Integrator::with_speed_loops`), the 2 x 2 block of eq. (2) and (4) in (i, n_e):
//!
//!   [ -R/L   -(Ke + K_P)/L ]
//!   [ Ke eta_max / I_T   0 ]
//!
//! whose matrix functions phi_k come from one exponential of an augmented matrix (Sidje 1998,
//! Theorem 1); motors driven by their voltage (`Integrator::new`) keep only -R/L exact. What L
//! leaves out (the transmission's efficiency below eta_max, the propeller's
//! torque, a voltage at its limit) is in N; where L is 0 (pose, velocity) ETDRK4 is classical
//! RK4. The azimuth angles follow the exact rate-limited slew at each stage time
//! (`azimuth::slew`).

use nalgebra::{Matrix2, SMatrix, Vector2};

use crate::environment::EnvironmentAt;
use crate::plant::azimuth::slew;
use crate::plant::speed_loop::SPEED_KP;
use crate::plant::{ActuatorInputs, Directions, Drive, Plant, PlantState, STATE_LEN, state_len};

/// Per-component ETDRK4 coefficients for one step h (component's linear coefficient c, z = c h),
/// and the coupled DC motors' matrix coefficients.
#[derive(Debug, Clone)]
pub struct Integrator {
    pub dt: f64,
    /// the vessel's state length (`plant::state_len`): the rest of the vector stays 0
    len: usize,
    /// c of each component (-1/tau_q on an electric drive's torque, 0 elsewhere and on the
    /// components of `blocks`)
    linear: [f64; STATE_LEN],
    e_half: [f64; STATE_LEN],
    e_full: [f64; STATE_LEN],
    /// (h/2) phi1(z/2)
    a_half: [f64; STATE_LEN],
    /// h (phi1 - 3 phi2 + 4 phi3), h (2 phi2 - 4 phi3), h (4 phi3 - phi2) at z
    f1: [f64; STATE_LEN],
    f2: [f64; STATE_LEN],
    f3: [f64; STATE_LEN],
    /// per DC motor, the same coefficients as matrices on its (current, speed)
    blocks: Vec<Block>,
    slew_rates: Vec<f64>,
}

/// The ETDRK4 coefficients of one coupled pair of components (i, j) with linear part `linear`.
#[derive(Debug, Clone)]
struct Block {
    i: usize,
    j: usize,
    linear: Matrix2<f64>,
    e_half: Matrix2<f64>,
    e_full: Matrix2<f64>,
    a_half: Matrix2<f64>,
    f1: Matrix2<f64>,
    f2: Matrix2<f64>,
    f3: Matrix2<f64>,
}

impl Block {
    fn new((i, j): (usize, usize), linear: Matrix2<f64>, h: f64) -> Block {
        let (e_full, p1, p2, p3) = matrix_phi(linear * h);
        let (e_half, half1, _, _) = matrix_phi(linear * (h / 2.0));
        Block {
            i,
            j,
            linear,
            e_half,
            e_full,
            a_half: half1 * (h / 2.0),
            f1: (p1 - p2 * 3.0 + p3 * 4.0) * h,
            f2: (p2 * 2.0 - p3 * 4.0) * h,
            f3: (p3 * 4.0 - p2) * h,
        }
    }

    fn of(&self, y: &[f64; STATE_LEN]) -> Vector2<f64> {
        Vector2::new(y[self.i], y[self.j])
    }

    fn set(&self, y: &mut [f64; STATE_LEN], v: Vector2<f64>) {
        y[self.i] = v[0];
        y[self.j] = v[1];
    }
}

/// (e^A, phi1(A), phi2(A), phi3(A)) of a 2 x 2 matrix A: the first block row of the
/// exponential of [[A, I, 0, 0], [0, 0, I, 0], [0, 0, 0, I], [0, 0, 0, 0]].
fn matrix_phi(a: Matrix2<f64>) -> (Matrix2<f64>, Matrix2<f64>, Matrix2<f64>, Matrix2<f64>) {
    let mut m = SMatrix::<f64, 8, 8>::zeros();
    m.fixed_view_mut::<2, 2>(0, 0).copy_from(&a);
    for b in 0..3 {
        m.fixed_view_mut::<2, 2>(2 * b, 2 * b + 2)
            .copy_from(&Matrix2::identity());
    }
    let e = m.exp();
    let block = |b: usize| e.fixed_view::<2, 2>(0, 2 * b).into_owned();
    (block(0), block(1), block(2), block(3))
}

/// The linear part of a DC motor's (current, speed) under its speed loop (see the module's
/// doc), or `None` for an electric drive.
fn dc_block(plant: &Plant, k: usize) -> Option<Matrix2<f64>> {
    let t = &plant.thrusters[k];
    let Drive::Dc(m) = &t.drive else { return None };
    Some(Matrix2::new(
        -m.decay_rate(),
        -(m.ke + SPEED_KP) / m.inductance,
        m.ke * t.shaft.eta_max / t.shaft.inertia,
        0.0,
    ))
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
    /// The integrator of a plant whose DC motors are driven by their voltage (`drive`): only
    /// their electrical decay -(R/L) i is in the exact part (the electromechanical mode, about
    /// 13/s on the tug, is slow enough for the explicit part at the steps such runs take).
    pub fn new(plant: &Plant, dt: f64) -> Integrator {
        Integrator::with_linear_part(plant, dt, false)
    }

    /// The integrator of a plant whose DC motors run their shaft-speed loops (`speed_command`),
    /// as the simulation drives them: each motor's (current, speed) block with the loop's
    /// proportional path is in the exact part (see the module's doc).
    pub fn with_speed_loops(plant: &Plant, dt: f64) -> Integrator {
        Integrator::with_linear_part(plant, dt, true)
    }

    fn with_linear_part(plant: &Plant, dt: f64, speed_loops: bool) -> Integrator {
        let mut linear = [0.0; STATE_LEN];
        let mut blocks = vec![];
        for (k, t) in plant.thrusters.iter().enumerate() {
            let pair = (PlantState::current_index(k), PlantState::speed_index(k));
            match dc_block(plant, k).filter(|_| speed_loops) {
                Some(block) => blocks.push(Block::new(pair, block, dt)),
                None => linear[pair.0] = -t.drive.decay_rate(),
            }
        }
        let mut it = Integrator {
            dt,
            len: state_len(plant.thrusters.len()),
            linear,
            e_half: [0.0; STATE_LEN],
            e_full: [0.0; STATE_LEN],
            a_half: [0.0; STATE_LEN],
            f1: [0.0; STATE_LEN],
            f2: [0.0; STATE_LEN],
            f3: [0.0; STATE_LEN],
            blocks,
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

    /// N(y) = f(y) - L y into `n`: the derivative without the exactly integrated linear part.
    fn nonlinear(
        &self,
        plant: &Plant,
        y: &PlantState,
        directions: &Directions,
        inputs: &ActuatorInputs,
        env: &EnvironmentAt,
        n: &mut PlantState,
    ) {
        plant.derivative_into(y, directions, inputs, env, n);
        for j in 0..self.len {
            n.0[j] -= self.linear[j] * y.0[j];
        }
        for b in &self.blocks {
            let rest = b.of(&n.0) - b.linear * b.of(&y.0);
            b.set(&mut n.0, rest);
        }
    }

    /// out = e^(L h/2) base + (h/2) phi1(L h/2) n: the first three stages' form.
    fn half_stage(&self, base: &PlantState, n: &[f64; STATE_LEN], out: &mut PlantState) {
        for (j, o) in out.0[..self.len].iter_mut().enumerate() {
            *o = self.e_half[j] * base.0[j] + self.a_half[j] * n[j];
        }
        for b in &self.blocks {
            b.set(&mut out.0, b.e_half * b.of(&base.0) + b.a_half * b.of(n));
        }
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
        let [mut nu, mut na, mut nb, mut nc] = [PlantState::default(); 4];
        let [mut a, mut b, mut c] = [PlantState::default(); 3];
        self.nonlinear(plant, y, &directions, inputs, &env_start, &mut nu);
        self.half_stage(y, &nu.0, &mut a);
        self.slew_to(&mut a, y, inputs, h / 2.0);
        let directions = plant.directions(&a, Some(&directions));
        self.nonlinear(plant, &a, &directions, inputs, &env_mid, &mut na);
        self.half_stage(y, &na.0, &mut b);
        self.slew_to(&mut b, y, inputs, h / 2.0);
        self.nonlinear(plant, &b, &directions, inputs, &env_mid, &mut nb);
        let mut towards_c = [0.0; STATE_LEN];
        for (j, t) in towards_c[..self.len].iter_mut().enumerate() {
            *t = 2.0 * nb.0[j] - nu.0[j];
        }
        self.half_stage(&a, &towards_c, &mut c);
        self.slew_to(&mut c, y, inputs, h);
        let directions = plant.directions(&c, Some(&directions));
        self.nonlinear(plant, &c, &directions, inputs, &env_end, &mut nc);
        let (nu, na, nb, nc) = (&nu.0, &na.0, &nb.0, &nc.0);
        let mut next = PlantState::default();
        for j in 0..self.len {
            next.0[j] = self.e_full[j] * y.0[j]
                + self.f1[j] * nu[j]
                + self.f2[j] * (na[j] + nb[j])
                + self.f3[j] * nc[j];
        }
        for blk in &self.blocks {
            let sum = blk.of(na) + blk.of(nb);
            let value = blk.e_full * blk.of(&y.0)
                + blk.f1 * blk.of(nu)
                + blk.f2 * sum
                + blk.f3 * blk.of(nc);
            blk.set(&mut next.0, value);
        }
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
    fn the_matrix_phi_functions_satisfy_their_recurrence_and_reduce_to_the_scalar_ones() {
        // A phi_(k+1)(A) = phi_k(A) - I/k!, phi_0 = e^A: a non-normal, stiff A like a motor's
        let a = Matrix2::new(-125.0, -3.3, 49.0, -0.4);
        let (e, p1, p2, p3) = matrix_phi(a);
        let i = Matrix2::identity();
        let close = |x: Matrix2<f64>, y: Matrix2<f64>| (x - y).norm() <= 1e-12 * (1.0 + y.norm());
        assert!(close(a * p1, e - i));
        assert!(close(a * p2, p1 - i));
        assert!(close(a * p3, p2 - i * 0.5));
        // on a diagonal matrix, the scalar functions of its entries
        for z in [-40.0, -0.3, 0.0] {
            let (e, p1, p2, p3) = matrix_phi(Matrix2::new(z, 0.0, 0.0, -2.0));
            let (s1, s2, s3) = phi(z);
            for (m, v) in [(e, z.exp()), (p1, s1), (p2, s2), (p3, s3)] {
                assert!(
                    (m[(0, 0)] - v).abs() <= 1e-13 * v.abs().max(1.0),
                    "{z}: {m} vs {v}"
                );
                assert_eq!(m[(0, 1)], 0.0);
            }
        }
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
