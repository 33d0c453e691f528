//! Newton's method on the KKT conditions of the tracking allocator's equality-constrained
//! program (eq. 20 with `paper`'s slack weights on B f + s = tau, the active constraints of
//! [`super::constraints`] as equalities): its start, least-squares multipliers, the KKT system
//! and the step control.
//!
//! The allocator solves it several times per control step, every step of a 3 h run, so the
//! systems are assembled and solved in the allocator's reusable buffers (`Workspace`), with no
//! allocation per iteration.

use super::*;

/// Reusable buffers of Newton's method, row-major dense matrices of the KKT size n + m.
#[derive(Debug, Default)]
pub(super) struct Workspace {
    linear: Vec<f64>,
    z: Vec<f64>,
    trial: Vec<f64>,
    step: Vec<f64>,
    jac: Vec<f64>,
    trial_jac: Vec<f64>,
    res: Vec<f64>,
    trial_res: Vec<f64>,
    factor: Vec<f64>,
    g: Vec<f64>,
    gradient: Vec<f64>,
}

/// Solves a x = b in place (a: dim x dim row-major, overwritten by its LU factors; b becomes x)
/// by Gaussian elimination with partial pivoting; false if a is singular.
fn solve_in_place(a: &mut [f64], b: &mut [f64], dim: usize) -> bool {
    for col in 0..dim {
        let mut pivot = col;
        for row in col + 1..dim {
            if a[row * dim + col].abs() > a[pivot * dim + col].abs() {
                pivot = row;
            }
        }
        let p = a[pivot * dim + col];
        if p == 0.0 || !p.is_finite() {
            return false;
        }
        if pivot != col {
            let (upper, lower) = a.split_at_mut(pivot * dim);
            upper[col * dim..(col + 1) * dim].swap_with_slice(&mut lower[..dim]);
            b.swap(col, pivot);
        }
        // rows below the pivot row, each less its multiple of the pivot row
        let (upper, lower) = a.split_at_mut((col + 1) * dim);
        let pivot_row = &upper[col * dim + col + 1..(col + 1) * dim];
        let (b_upper, b_lower) = b.split_at_mut(col + 1);
        for (row, rhs) in lower.chunks_exact_mut(dim).zip(b_lower.iter_mut()) {
            let factor = row[col] / p;
            if factor != 0.0 {
                for (x, &y) in row[col + 1..].iter_mut().zip(pivot_row) {
                    *x -= factor * y;
                }
                *rhs -= factor * b_upper[col];
            }
        }
    }
    for row in (0..dim).rev() {
        let coefficients = &a[row * dim + row + 1..(row + 1) * dim];
        let sum: f64 = coefficients
            .iter()
            .zip(&b[row + 1..])
            .map(|(c, x)| c * x)
            .sum();
        b[row] = (b[row] - sum) / a[row * dim + row];
    }
    true
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn amax(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

impl TrackingAllocator {
    /// Newton's method on the KKT conditions with `active` as equalities, from the last forces:
    /// the forces and multipliers, or `None` if it does not converge. The step is halved until
    /// the KKT residual falls: a full Newton step on the power's u^1.5 alone jumps from t to -t
    /// for ever.
    pub(super) fn newton(
        &self,
        active: &[Constraint],
        target: [f64; 3],
    ) -> Option<(Vec<f64>, Vec<f64>)> {
        let mut guard = self.workspace.borrow_mut();
        let w = &mut *guard;
        let (n, m) = (self.n, active.len());
        let dim = n + m;
        // B^T W_s tau
        w.linear.clear();
        w.linear.extend((0..n).map(|i| {
            (0..3)
                .map(|r| self.b[(r, i)] * SLACK_WEIGHT[r] * target[r])
                .sum::<f64>()
        }));
        w.z.clear();
        w.z.resize(dim, 0.0);
        self.start_into(active, &mut w.z[..n]);
        self.least_squares_multipliers(w, active);
        let all_linear = self.kkt(&w.z, active, &w.linear, &mut w.jac, &mut w.res, true);
        for _ in 0..MAX_NEWTON {
            w.factor.clear();
            w.factor.extend_from_slice(&w.jac);
            w.step.clear();
            w.step.extend_from_slice(&w.res);
            if !solve_in_place(&mut w.factor, &mut w.step, dim) {
                return None;
            }
            let size = amax(&w.step);
            if !size.is_finite() {
                return None;
            }
            if all_linear {
                w.z.iter_mut().zip(&w.step).for_each(|(z, s)| *z -= s);
                self.kkt(&w.z, active, &w.linear, &mut w.jac, &mut w.res, false);
                break;
            }
            let before = norm(&w.res);
            let mut alpha = 1.0;
            loop {
                w.trial.clear();
                w.trial
                    .extend(w.z.iter().zip(&w.step).map(|(z, s)| z - s * alpha));
                self.kkt(
                    &w.trial,
                    active,
                    &w.linear,
                    &mut w.trial_jac,
                    &mut w.trial_res,
                    true,
                );
                if norm(&w.trial_res) < before || alpha < 1e-3 {
                    std::mem::swap(&mut w.z, &mut w.trial);
                    std::mem::swap(&mut w.jac, &mut w.trial_jac);
                    std::mem::swap(&mut w.res, &mut w.trial_res);
                    break;
                }
                alpha *= 0.5;
            }
            // the slack weights (1e4-1e6 against 1) leave a round-off floor near 1e-11
            if alpha * size <= 1e-9 * (1.0 + amax(&w.z[..n])) {
                break;
            }
            if alpha < 1e-3 {
                return None;
            }
        }
        // stationarity and the active constraints, to what the round-off floor allows
        if amax(&w.res) > 1e-6 {
            return None;
        }
        Some((w.z[..n].to_vec(), w.z[n..].to_vec()))
    }

    /// Newton's start: the last forces moved onto each violated active constraint (a radius or
    /// chord by scaling, an edge by projection, a pool by scaling its thrusters' forces), so that
    /// a constraint that has just become active does not start Newton's method far outside.
    pub(super) fn start(&self, active: &[Constraint]) -> Vec<f64> {
        let mut f = vec![0.0; self.n];
        self.start_into(active, &mut f);
        f
    }

    /// `start` written into `f` (n values).
    fn start_into(&self, active: &[Constraint], f: &mut [f64]) {
        f.copy_from_slice(&self.forces);
        for &c in active {
            let Constraint::Bound(k, j) = c else { continue };
            let (first, width) = self.slots[k];
            let value = self.value(c, f);
            if let Bound::Across { n } = self.leaves[k].bounds[j] {
                // an equality: onto its line from either side
                let size = n.0 * n.0 + n.1 * n.1;
                f[first] -= value * n.0 / size;
                f[first + 1] -= value * n.1 / size;
                continue;
            }
            if value <= 0.0 {
                continue;
            }
            match self.leaves[k].bounds[j] {
                Bound::Radius(r) => {
                    let norm = f[first].hypot(f[first + 1]);
                    f[first] *= r / norm;
                    f[first + 1] *= r / norm;
                }
                Bound::Linear { n, c, .. } if width == 2 => {
                    if c > 0.0 {
                        let along = n.0 * f[first] + n.1 * f[first + 1];
                        f[first] *= c / along;
                        f[first + 1] *= c / along;
                    } else {
                        let size = n.0 * n.0 + n.1 * n.1;
                        f[first] -= value * n.0 / size;
                        f[first + 1] -= value * n.1 / size;
                    }
                }
                Bound::Linear { n, c, .. } => f[first] = c / n.0,
                Bound::RudderThrust { c, t_max } => {
                    // T(F) is homogeneous of degree 1
                    let t = rudder_thrust(c, (f[first], f[first + 1])).0;
                    f[first] *= t_max / t;
                    f[first + 1] *= t_max / t;
                }
                Bound::Across { .. } => {}
            }
        }
        for &c in active {
            let Constraint::Pool(p) = c else { continue };
            let used = self.value(c, f) + 1.0;
            if used > 1.0 {
                // u^1.5: forces scaled by s draw s^1.5 the power
                let scale = used.powf(-1.0 / 1.5);
                for &(k, _) in &self.pools[p] {
                    let (first, width) = self.slots[k];
                    f[first..first + width].iter_mut().for_each(|v| *v *= scale);
                }
            }
        }
    }

    /// Multipliers that best satisfy stationarity at z's forces: least squares on
    /// grad L = H f - B^T W_s tau + G^T mu, into z's multipliers.
    fn least_squares_multipliers(&self, w: &mut Workspace, active: &[Constraint]) {
        let (n, m) = (self.n, active.len());
        if m == 0 {
            return;
        }
        let f = &w.z[..n];
        w.g.clear();
        w.g.resize(m * n, 0.0);
        for (i, &c) in active.iter().enumerate() {
            let row = &mut w.g[i * n..(i + 1) * n];
            self.evaluate(c, f, |v, d| row[v] += d, |_, _, _| {});
        }
        w.gradient.clear();
        w.gradient.extend(self.objective_gradient(f, &w.linear));
        // (G G^T + 1e-12 I) mu = -G gradient
        w.factor.clear();
        w.factor.resize(m * m, 0.0);
        for i in 0..m {
            for k in 0..m {
                let dot: f64 = (0..n).map(|j| w.g[i * n + j] * w.g[k * n + j]).sum();
                w.factor[i * m + k] = dot + if i == k { 1e-12 } else { 0.0 };
            }
        }
        w.step.clear();
        w.step
            .extend((0..m).map(|i| -(0..n).map(|j| w.g[i * n + j] * w.gradient[j]).sum::<f64>()));
        if solve_in_place(&mut w.factor, &mut w.step, m) {
            w.z[n..].copy_from_slice(&w.step);
        }
    }

    /// The KKT residual at z = (f, mu) with `active` as equalities into `res`, and with
    /// `jacobian` its Jacobian into `jac` (row-major); whether every active constraint is linear.
    fn kkt(
        &self,
        z: &[f64],
        active: &[Constraint],
        linear: &[f64],
        jac: &mut Vec<f64>,
        res: &mut Vec<f64>,
        jacobian: bool,
    ) -> bool {
        let (n, m) = (self.n, active.len());
        let dim = n + m;
        let f = &z[..n];
        if jacobian {
            jac.clear();
            jac.resize(dim * dim, 0.0);
            for i in 0..n {
                for j in 0..n {
                    jac[i * dim + j] = self.hessian[(i, j)];
                }
            }
        }
        res.clear();
        res.extend(self.objective_gradient(f, linear));
        res.resize(dim, 0.0);
        let mut all_linear = true;
        for (i, &c) in active.iter().enumerate() {
            let mu = z[n + i];
            let (value, linear) = if jacobian {
                let jac = std::cell::RefCell::new(&mut *jac);
                let res = &mut *res;
                self.evaluate(
                    c,
                    f,
                    |v, g| {
                        res[v] += mu * g;
                        let mut j = jac.borrow_mut();
                        j[v * dim + n + i] += g;
                        j[(n + i) * dim + v] += g;
                    },
                    |a, b, h| jac.borrow_mut()[a * dim + b] += mu * h,
                )
            } else {
                self.evaluate(c, f, |v, g| res[v] += mu * g, |_, _, _| {})
            };
            all_linear &= linear;
            res[n + i] = value;
        }
        all_linear
    }

    /// The largest component of B f - tau at the last forces (normalised).
    pub(super) fn demand_error(&self, target: [f64; 3]) -> f64 {
        let delivered = self.delivered(&self.forces);
        (0..3)
            .map(|r| (delivered[r] - target[r]).abs())
            .fold(0.0, f64::max)
    }

    /// The objective's gradient H f - B^T W_s tau (`linear`), one variable after another.
    fn objective_gradient<'a>(
        &'a self,
        f: &'a [f64],
        linear: &'a [f64],
    ) -> impl Iterator<Item = f64> + 'a {
        (0..self.n).map(move |i| {
            (0..self.n)
                .map(|j| self.hessian[(i, j)] * f[j])
                .sum::<f64>()
                - linear[i]
        })
    }

    /// B f (normalised).
    pub(super) fn delivered(&self, forces: &[f64]) -> [f64; 3] {
        std::array::from_fn(|r| (0..self.n).map(|i| self.b[(r, i)] * forces[i]).sum())
    }

    pub(super) fn objective(&self, forces: &[f64], target: [f64; 3]) -> f64 {
        let weights: f64 = self
            .config
            .thrusters
            .iter()
            .zip(&self.slots)
            .map(|(t, &(first, width))| {
                t.weight
                    * (first..first + width)
                        .map(|i| forces[i].powi(2))
                        .sum::<f64>()
            })
            .sum();
        let delivered = self.delivered(forces);
        weights
            + (0..3)
                .map(|r| SLACK_WEIGHT[r] * (delivered[r] - target[r]).powi(2))
                .sum::<f64>()
    }
}
