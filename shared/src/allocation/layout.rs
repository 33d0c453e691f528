//! The paper's allocator's view of the thrusters: the normalised configuration matrix B (forces
//! over the reference thrust, moments over that times the largest arm, as eq. 19-22's starred
//! quantities), its least-norm closed form, the thrust bounds, and the polish of a cone
//! solver's answer to machine precision by Newton's method on the KKT conditions.

use nalgebra::DMatrix;

use crate::allocation::least_norm::LeastNorm;
use crate::vessel::ThrusterKind;
use crate::vessel::configuration::{Actuator, ConfigurationMatrix};

/// Slack weights w_s of the relaxed program on normalised (X, Y, N): heavy on all, heaviest on
/// the yaw moment, so that beyond capability the allocator keeps the heading first (the usual DP
/// priority) and gives up surge and sway.
pub const SLACK_WEIGHT: [f64; 3] = [1.0e4, 1.0e4, 1.0e6];

/// Relative tolerance on thrust bounds when accepting the closed form.
pub(super) const BOUND_TOLERANCE: f64 = 1e-12;

/// The normalised thrust configuration: columns are the force-variables (X_i, Y_i per azimuth,
/// T_j per tunnel), rows (X, Y, N).
#[derive(Debug, Clone)]
pub(super) struct Layout {
    pub(super) actuators: Vec<Actuator>,
    pub(super) force_scale: f64,
    pub(super) moment_scale: f64,
    /// 3 x n_force
    pub(super) b: DMatrix<f64>,
    pub(super) least_norm: LeastNorm,
}

impl Layout {
    pub(super) fn new(actuators: &[Actuator]) -> Option<Layout> {
        let config = ConfigurationMatrix::new(actuators)?;
        if !config.has_full_rank() {
            return None;
        }
        let least_norm = LeastNorm::new(&config.columns, &config.weights)?;
        let n = config.columns.len();
        let b = DMatrix::from_fn(3, n, |r, c| config.columns[c][r]);
        Some(Layout {
            actuators: actuators.to_vec(),
            force_scale: config.force_scale,
            moment_scale: config.moment_scale,
            b,
            least_norm,
        })
    }

    pub(super) fn normalise(&self, tau: [f64; 3]) -> [f64; 3] {
        [
            tau[0] / self.force_scale,
            tau[1] / self.force_scale,
            tau[2] / self.moment_scale,
        ]
    }

    pub(super) fn denormalise(&self, tau: [f64; 3]) -> [f64; 3] {
        [
            tau[0] * self.force_scale,
            tau[1] * self.force_scale,
            tau[2] * self.moment_scale,
        ]
    }

    pub(super) fn n_force(&self) -> usize {
        self.b.ncols()
    }

    /// B f on normalised force-variables.
    pub(super) fn apply(&self, forces: &[f64]) -> [f64; 3] {
        std::array::from_fn(|r| {
            (0..self.n_force())
                .map(|c| self.b[(r, c)] * forces[c])
                .sum()
        })
    }

    /// Force-variable index ranges per actuator: (first, count).
    pub(super) fn slots(&self) -> Vec<(usize, usize)> {
        let mut first = 0;
        self.actuators
            .iter()
            .map(|a| {
                let count = if a.kind == ThrusterKind::Azimuth {
                    2
                } else {
                    1
                };
                first += count;
                (first - count, count)
            })
            .collect()
    }

    /// Pulls forces a solver left a hair outside their bounds back onto them.
    pub(super) fn clip(&self, mut forces: Vec<f64>) -> Vec<f64> {
        for (a, (first, count)) in self.actuators.iter().zip(self.slots()) {
            let limit = a.max_thrust / self.force_scale;
            let norm = forces[first..first + count]
                .iter()
                .map(|f| f * f)
                .sum::<f64>()
                .sqrt();
            if norm > limit {
                forces[first..first + count]
                    .iter_mut()
                    .for_each(|f| *f *= limit / norm);
            }
        }
        forces
    }

    /// Refines an interior-point solution to machine precision: with the active bounds read off
    /// the solver's answer, Newton's method on the KKT conditions of the equality-constrained
    /// problem (bounds active as equalities ||f_i||^2 = T_max,i^2 or f_j = +/-T_max,j; with
    /// `slack_weight`, the relaxed objective instead of the hard B f = tau). Returns `None` when
    /// the refined point fails the optimality checks (a multiplier of the wrong sign, a bound
    /// broken), so the caller keeps the solver's own answer.
    ///
    /// `warm`: the start is the previous demand's optimum rather than a solver's answer for this
    /// one (an active-set warm start). It may then move any distance, but Newton's method must
    /// converge. The KKT checks make a returned point this problem's optimum either way (the
    /// problem is convex).
    pub(super) fn polish(
        &self,
        start: &[f64],
        target: [f64; 3],
        slack_weight: Option<[f64; 3]>,
        warm: bool,
    ) -> Option<Vec<f64>> {
        const ACTIVE: f64 = 1e-5;
        let slots = self.slots();
        let n = self.n_force();
        let mut active = vec![];
        for (k, (a, &(first, count))) in self.actuators.iter().zip(&slots).enumerate() {
            let limit = a.max_thrust / self.force_scale;
            let norm = start[first..first + count]
                .iter()
                .map(|f| f * f)
                .sum::<f64>()
                .sqrt();
            if norm >= limit * (1.0 - ACTIVE) {
                active.push((k, limit * start[first].signum()));
            }
        }
        let equalities = if slack_weight.is_some() { 0 } else { 3 };
        let size = n + equalities + active.len();
        let weight = |i: usize| {
            let k = slots
                .iter()
                .position(|&(f, c)| i >= f && i < f + c)
                .unwrap_or(0);
            self.actuators[k].weight
        };
        let mut z = nalgebra::DVector::zeros(size);
        z.rows_mut(0, n).copy_from_slice(start);
        let mut converged = false;
        for _ in 0..20 {
            let f = z.rows(0, n).clone_owned();
            let mut jac = DMatrix::<f64>::zeros(size, size);
            let mut res = nalgebra::DVector::<f64>::zeros(size);
            for i in 0..n {
                jac[(i, i)] = 2.0 * weight(i);
                res[i] = 2.0 * weight(i) * f[i];
            }
            let bf = &self.b * &f;
            match slack_weight {
                Some(ws) => {
                    // gradient and Hessian of sum_k w_k (B f - tau)_k^2
                    let w = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&ws));
                    let btwb = self.b.transpose() * &w * &self.b;
                    let err: nalgebra::DVector<f64> =
                        bf - nalgebra::DVector::from_row_slice(&target);
                    let grad = self.b.transpose() * (&w * err);
                    for i in 0..n {
                        res[i] += 2.0 * grad[i];
                        for j in 0..n {
                            jac[(i, j)] += 2.0 * btwb[(i, j)];
                        }
                    }
                }
                None => {
                    let lambda = z.rows(n, 3).clone_owned();
                    let bt_l = self.b.transpose() * &lambda;
                    for i in 0..n {
                        res[i] += bt_l[i];
                        for r in 0..3 {
                            jac[(i, n + r)] = self.b[(r, i)];
                            jac[(n + r, i)] = self.b[(r, i)];
                        }
                    }
                    for r in 0..3 {
                        res[n + r] = bf[r] - target[r];
                    }
                }
            }
            for (m, &(k, limit)) in active.iter().enumerate() {
                let row = n + equalities + m;
                let mu = z[row];
                let (first, count) = slots[k];
                if count == 2 {
                    // (||f_a||^2 - T^2) / 2 = 0 with multiplier mu: 2 mu f_a in the gradient
                    for i in first..first + 2 {
                        res[i] += 2.0 * mu * f[i];
                        jac[(i, i)] += 2.0 * mu;
                        jac[(i, row)] = 2.0 * f[i];
                        jac[(row, i)] = f[i];
                    }
                    res[row] =
                        0.5 * (f[first] * f[first] + f[first + 1] * f[first + 1] - limit * limit);
                } else {
                    res[first] += mu;
                    jac[(first, row)] = 1.0;
                    jac[(row, first)] = 1.0;
                    res[row] = f[first] - limit;
                }
            }
            let step = jac.lu().solve(&res)?;
            z -= &step;
            if step.amax() < 1e-15 * z.amax().max(1.0) {
                converged = true;
                break;
            }
        }
        let forces: Vec<f64> = z.rows(0, n).iter().copied().collect();
        let residual_ok = match slack_weight {
            Some(_) => true,
            None => self
                .apply(&forces)
                .iter()
                .zip(&target)
                .all(|(d, t)| (d - t).abs() < 1e-12),
        };
        let multipliers_ok = active.iter().enumerate().all(|(m, &(_, limit))| {
            let mu = z[n + equalities + m];
            // azimuth: mu >= 0; tunnel at +T: mu >= 0, at -T: mu <= 0
            let signed = if slots[active[m].0].1 == 2 {
                mu
            } else {
                mu * limit.signum()
            };
            signed >= -1e-12
        });
        let bounds_ok = self
            .actuators
            .iter()
            .zip(&slots)
            .all(|(a, &(first, count))| {
                let norm = forces[first..first + count]
                    .iter()
                    .map(|f| f * f)
                    .sum::<f64>()
                    .sqrt();
                norm <= a.max_thrust / self.force_scale * (1.0 + BOUND_TOLERANCE)
            });
        let moved = if warm {
            converged
        } else {
            forces.iter().zip(start).all(|(f, s)| (f - s).abs() < 1e-3)
        };
        (residual_ok
            && multipliers_ok
            && bounds_ok
            && moved
            && forces.iter().all(|f| f.is_finite()))
        .then(|| self.clip(forces))
    }

    /// Farkas' certificate that B f = target has no solution within the bounds: with the
    /// multiplier nu = W_s s of the relaxed optimum's slack s, the most any allocation can
    /// deliver along nu, sum_i T_max,i ||B_i^T nu||, falls short of nu . target.
    pub(super) fn proves_infeasible(&self, slack: &[f64; 3], target: [f64; 3]) -> bool {
        let nu: [f64; 3] = std::array::from_fn(|k| SLACK_WEIGHT[k] * slack[k]);
        let reach: f64 = self
            .actuators
            .iter()
            .zip(self.slots())
            .map(|(a, (first, count))| {
                let along = (first..first + count)
                    .map(|c| (0..3).map(|r| self.b[(r, c)] * nu[r]).sum::<f64>().powi(2))
                    .sum::<f64>()
                    .sqrt();
                a.max_thrust / self.force_scale * along
            })
            .sum();
        let wanted: f64 = (0..3).map(|k| nu[k] * target[k]).sum();
        reach < wanted * (1.0 - 1e-9)
    }

    /// Cone-program variables: (X_i, Y_i, T_i) per azimuth, T_j per tunnel.
    pub(super) fn n_cone_vars(&self) -> usize {
        self.actuators
            .iter()
            .map(|a| {
                if a.kind == ThrusterKind::Azimuth {
                    3
                } else {
                    1
                }
            })
            .sum()
    }
}
