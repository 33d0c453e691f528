//! The weighted least-norm allocation, the closed form the paper's and the sector allocator try
//! first: with no
//! bound active, the optimum of eq. (20) subject to B f = tau (eq. 21 h1-h3) is
//! f = W^-1 B^T (B W^-1 B^T)^-1 tau: [`LeastNorm`] keeps the pseudo-inverse's rows for a layout
//! that serves many demands, [`forces_once`] evaluates it for one.

use nalgebra::Vector3;

use crate::vessel::configuration::weighted_gram;

/// The rows of the weighted pseudo-inverse W^-1 B^T (B W^-1 B^T)^-1, one per force-variable.
#[derive(Debug, Clone, PartialEq)]
pub struct LeastNorm {
    rows: Vec<Vector3<f64>>,
}

impl LeastNorm {
    /// For B's columns and their weights; `None` when B W^-1 B^T is singular (B has rank < 3).
    pub fn new(columns: &[[f64; 3]], weights: &[f64]) -> Option<LeastNorm> {
        let inverse = weighted_gram(columns, weights).try_inverse()?;
        let rows = columns
            .iter()
            .zip(weights)
            .map(|(c, w)| inverse * Vector3::from(*c) / *w)
            .collect();
        Some(LeastNorm { rows })
    }

    /// f for the demand tau, one force per column of B.
    pub fn forces(&self, tau: [f64; 3]) -> Vec<f64> {
        let tau = Vector3::from(tau);
        self.rows.iter().map(|row| row.dot(&tau)).collect()
    }
}

/// f for one demand tau when B is built for it (no rows kept): y = (B W^-1 B^T)^-1 tau, then
/// f_i = c_i . y / w_i, one 3-vector solve and a dot product per column; `None` when singular.
pub fn forces_once<'a>(
    columns: &'a [[f64; 3]],
    weights: &'a [f64],
    tau: [f64; 3],
) -> Option<impl Iterator<Item = f64> + 'a> {
    let y = weighted_gram(columns, weights).try_inverse()? * Vector3::from(tau);
    Some(
        columns
            .iter()
            .zip(weights)
            .map(move |(c, w)| Vector3::from(*c).dot(&y) / *w),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two azimuths and a tunnel, normalised (X_1, Y_1, X_2, Y_2, T_3), unequal weights.
    fn layout() -> (Vec<[f64; 3]>, Vec<f64>) {
        let columns = vec![
            [1.0, 0.0, 0.4],
            [0.0, 1.0, -1.0],
            [1.0, 0.0, -0.4],
            [0.0, 1.0, -1.0],
            [0.0, 1.0, 0.9],
        ];
        (columns, vec![1.0, 1.0, 2.0, 2.0, 0.5])
    }

    fn delivered(columns: &[[f64; 3]], f: &[f64]) -> [f64; 3] {
        std::array::from_fn(|r| columns.iter().zip(f).map(|(c, fi)| c[r] * fi).sum())
    }

    #[test]
    fn both_evaluations_deliver_the_demand_and_agree() {
        let (columns, weights) = layout();
        let tau = [0.3, -0.2, 0.05];
        let kept = LeastNorm::new(&columns, &weights).unwrap().forces(tau);
        let once: Vec<f64> = forces_once(&columns, &weights, tau).unwrap().collect();
        for (a, b) in kept.iter().zip(&once) {
            assert!((a - b).abs() < 1e-14, "{kept:?} {once:?}");
        }
        let d = delivered(&columns, &kept);
        for k in 0..3 {
            assert!((d[k] - tau[k]).abs() < 1e-14, "B f = {d:?}, tau = {tau:?}");
        }
    }

    #[test]
    fn no_other_force_that_delivers_the_demand_costs_less() {
        let (columns, weights) = layout();
        let tau = [0.3, -0.2, 0.05];
        let f = LeastNorm::new(&columns, &weights).unwrap().forces(tau);
        let cost = |f: &[f64]| f.iter().zip(&weights).map(|(f, w)| w * f * f).sum::<f64>();
        // directions in B's null space: moving along them leaves B f = tau
        let a = 0.8 / 1.9;
        let null = [[0.0, 1.0, 0.0, -1.0, 0.0], [1.0, a, -1.0, 0.0, -a]];
        for n in null {
            assert!(delivered(&columns, &n).iter().all(|v| v.abs() < 1e-12));
            for step in [-0.1, -1e-3, 1e-3, 0.1] {
                let g: Vec<f64> = f.iter().zip(n).map(|(f, n)| f + step * n).collect();
                assert!(cost(&g) > cost(&f), "step {step} along {n:?}");
            }
        }
    }

    #[test]
    fn a_rank_deficient_layout_has_no_closed_form() {
        // two tunnels: no surge
        let columns = [[0.0, 1.0, 1.0], [0.0, 1.0, -1.0]];
        assert!(LeastNorm::new(&columns, &[1.0, 1.0]).is_none());
        assert!(forces_once(&columns, &[1.0, 1.0], [1.0, 0.0, 0.0]).is_none());
    }
}
