//! The weighted least-norm allocation, the closed form every allocator here tries first: with no
//! bound active, the optimum of eq. (20) subject to B f = tau (eq. 21 h1-h3) is
//! f = W^-1 B^T (B W^-1 B^T)^-1 tau.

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
