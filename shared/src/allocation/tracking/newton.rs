//! Newton's method on the KKT conditions of the tracking allocator's equality-constrained
//! program (eq. 20 with `paper`'s slack weights on B f + s = tau, the active constraints of
//! [`super::constraints`] as equalities): its start, least-squares multipliers, the KKT system
//! and the step control.

use super::*;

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
        let (n, m) = (self.n, active.len());
        let ws = DVector::from_row_slice(&SLACK_WEIGHT);
        let linear_term = self.b.transpose() * ws.component_mul(&DVector::from_row_slice(&target));
        let mut z = DVector::<f64>::zeros(n + m);
        z.rows_mut(0, n).copy_from_slice(&self.start(active));
        self.least_squares_multipliers(&mut z, active, &linear_term);
        let (mut jac, mut res, all_linear) = self.kkt(&z, active, &linear_term, true);
        for _ in 0..MAX_NEWTON {
            let step = jac.lu().solve(&res)?;
            let size = step.amax();
            if !size.is_finite() {
                return None;
            }
            if all_linear {
                z -= step;
                (_, res, _) = self.kkt(&z, active, &linear_term, false);
                break;
            }
            let norm = res.norm();
            let mut alpha = 1.0;
            loop {
                let trial = &z - &step * alpha;
                let (j, r, _) = self.kkt(&trial, active, &linear_term, true);
                if r.norm() < norm || alpha < 1e-3 {
                    (z, jac, res) = (trial, j, r);
                    break;
                }
                alpha *= 0.5;
            }
            // the slack weights (1e4-1e6 against 1) leave a round-off floor near 1e-11
            if alpha * size <= 1e-9 * (1.0 + z.rows(0, n).amax()) {
                break;
            }
            if alpha < 1e-3 {
                return None;
            }
        }
        // stationarity and the active constraints, to what the round-off floor allows
        if res.amax() > 1e-6 {
            return None;
        }
        Some((
            z.rows(0, n).iter().copied().collect(),
            z.rows(n, m).iter().copied().collect(),
        ))
    }

    /// Newton's start: the last forces moved onto each violated active constraint (a radius or
    /// chord by scaling, an edge by projection, a pool by scaling its thrusters' forces), so that
    /// a constraint that has just become active does not start Newton's method far outside.
    pub(super) fn start(&self, active: &[Constraint]) -> Vec<f64> {
        let mut f = self.forces.clone();
        for &c in active {
            let Constraint::Bound(k, j) = c else { continue };
            let (first, width) = self.slots[k];
            let value = self.value(c, &f);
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
            let used = self.value(c, &f) + 1.0;
            if used > 1.0 {
                // u^1.5: forces scaled by s draw s^1.5 the power
                let scale = used.powf(-1.0 / 1.5);
                for &(k, _) in &self.pools[p] {
                    let (first, width) = self.slots[k];
                    f[first..first + width].iter_mut().for_each(|v| *v *= scale);
                }
            }
        }
        f
    }

    /// Multipliers that best satisfy stationarity at z's forces: least squares on
    /// grad L = H f - B^T W_s tau + G^T mu.
    pub(super) fn least_squares_multipliers(
        &self,
        z: &mut DVector<f64>,
        active: &[Constraint],
        linear_term: &DVector<f64>,
    ) {
        let (n, m) = (self.n, active.len());
        if m == 0 {
            return;
        }
        let f: Vec<f64> = z.rows(0, n).iter().copied().collect();
        let mut g = DMatrix::<f64>::zeros(m, n);
        for (i, &c) in active.iter().enumerate() {
            self.evaluate(c, &f, |v, d| g[(i, v)] += d, |_, _, _| {});
        }
        let gradient = &self.hessian * DVector::from_column_slice(&f) - linear_term;
        let normal = &g * g.transpose() + DMatrix::<f64>::identity(m, m) * 1e-12;
        if let Some(mu) = normal.lu().solve(&(-(&g * gradient))) {
            z.rows_mut(n, m).copy_from(&mu);
        }
    }

    /// The KKT residual at z = (f, mu) with `active` as equalities and, with `jacobian`, its
    /// Jacobian; whether every active constraint is linear.
    pub(super) fn kkt(
        &self,
        z: &DVector<f64>,
        active: &[Constraint],
        linear_term: &DVector<f64>,
        jacobian: bool,
    ) -> (DMatrix<f64>, DVector<f64>, bool) {
        let (n, m) = (self.n, active.len());
        let f = z.rows(0, n);
        let mut jac = if jacobian {
            let mut j = DMatrix::<f64>::zeros(n + m, n + m);
            j.view_mut((0, 0), (n, n)).copy_from(&self.hessian);
            j
        } else {
            DMatrix::zeros(0, 0)
        };
        let mut res = DVector::<f64>::zeros(n + m);
        res.rows_mut(0, n)
            .copy_from(&(&self.hessian * f - linear_term));
        let mut all_linear = true;
        let forces = f.as_slice();
        for (i, &c) in active.iter().enumerate() {
            let mu = z[n + i];
            let (value, linear) = if jacobian {
                let jac = std::cell::RefCell::new(&mut jac);
                let res = &mut res;
                self.evaluate(
                    c,
                    forces,
                    |v, g| {
                        res[v] += mu * g;
                        let mut j = jac.borrow_mut();
                        j[(v, n + i)] += g;
                        j[(n + i, v)] += g;
                    },
                    |a, b, h| jac.borrow_mut()[(a, b)] += mu * h,
                )
            } else {
                self.evaluate(c, forces, |v, g| res[v] += mu * g, |_, _, _| {})
            };
            all_linear &= linear;
            res[n + i] = value;
        }
        (jac, res, all_linear)
    }

    /// The largest component of B f - tau at the last forces (normalised).
    pub(super) fn demand_error(&self, target: [f64; 3]) -> f64 {
        let delivered = &self.b * DVector::from_column_slice(&self.forces);
        (0..3)
            .map(|r| (delivered[r] - target[r]).abs())
            .fold(0.0, f64::max)
    }

    pub(super) fn objective(&self, forces: &[f64], target: [f64; 3]) -> f64 {
        let f = DVector::from_column_slice(forces);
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
        let delivered = &self.b * f;
        weights
            + (0..3)
                .map(|r| SLACK_WEIGHT[r] * (delivered[r] - target[r]).powi(2))
                .sum::<f64>()
    }
}
