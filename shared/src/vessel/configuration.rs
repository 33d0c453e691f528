//! The thrust configuration: each thruster as a force actuator at its place, and the
//! configuration matrix B of the seed paper's eq. (21) h1-h3 (tau = B f) with its rank, a property
//! of the layout alone. The allocators solve over B; the vessel's validation asks only whether
//! it has full rank.

use nalgebra::Matrix3;

use crate::vessel::{ThrusterKind, Vessel};

/// One thruster as a force actuator.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuator {
    pub name: String,
    pub kind: ThrusterKind,
    /// position, m (body frame)
    pub x: f64,
    pub y: f64,
    /// largest thrust, N
    pub max_thrust: f64,
    /// weight w_i of eq. (20)
    pub weight: f64,
}

/// The actuators of a vessel with each thruster's largest thrust from `max_thrust(k)`.
pub fn actuators_with(vessel: &Vessel, max_thrust: impl Fn(usize) -> f64) -> Vec<Actuator> {
    vessel
        .thrusters
        .iter()
        .enumerate()
        .map(|(k, t)| Actuator {
            name: t.name.clone(),
            kind: t.kind,
            x: t.x,
            y: t.y,
            max_thrust: max_thrust(k),
            weight: t.allocation_weight,
        })
        .collect()
}

/// Whether the thrusters can produce any (X, Y, N): a property of their layout alone.
pub fn is_fully_actuated(vessel: &Vessel) -> bool {
    let unit = actuators_with(vessel, |_| 1.0);
    ConfigurationMatrix::new(&unit).is_some_and(|b| b.has_full_rank())
}

/// B on normalised force-variables (X_i, Y_i per azimuth, T_j per tunnel, X_k per shaft line):
/// forces over `force_scale`, moments over `moment_scale`, so that every entry is O(1).
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigurationMatrix {
    /// the largest azimuth thrust (at least 1e-3 of the largest thrust), N
    pub force_scale: f64,
    /// `force_scale` times the largest thruster arm, N m
    pub moment_scale: f64,
    /// B's columns, (X, Y, N) per force-variable
    pub columns: Vec<[f64; 3]>,
    /// each force-variable's weight w
    pub weights: Vec<f64>,
}

impl ConfigurationMatrix {
    /// `None` when no thruster has thrust or every thruster sits at the origin.
    pub fn new(actuators: &[Actuator]) -> Option<ConfigurationMatrix> {
        let force_scale = actuators
            .iter()
            .filter(|a| a.kind == ThrusterKind::Azimuth)
            .map(|a| a.max_thrust)
            .fold(0.0, f64::max)
            .max(actuators.iter().map(|a| a.max_thrust).fold(0.0, f64::max) * 1e-3);
        let arm = actuators
            .iter()
            .map(|a| a.x.abs().max(a.y.abs()))
            .fold(0.0, f64::max);
        if !(force_scale > 0.0 && arm > 0.0) {
            return None;
        }
        let mut columns = vec![];
        let mut weights = vec![];
        for a in actuators {
            let (x, y) = (a.x / arm, a.y / arm);
            match a.kind {
                ThrusterKind::Azimuth => {
                    columns.extend([[1.0, 0.0, -y], [0.0, 1.0, x]]);
                    weights.extend([a.weight, a.weight]);
                }
                ThrusterKind::Tunnel => {
                    columns.push([0.0, 1.0, x]);
                    weights.push(a.weight);
                }
                ThrusterKind::ShaftLine => {
                    columns.push([1.0, 0.0, -y]);
                    weights.push(a.weight);
                }
            }
        }
        Some(ConfigurationMatrix {
            force_scale,
            moment_scale: force_scale * arm,
            columns,
            weights,
        })
    }

    /// Rank 3: B W^-1 B^T is regular on the normalised, well-scaled configuration.
    pub fn has_full_rank(&self) -> bool {
        weighted_gram(&self.columns, &self.weights)
            .determinant()
            .abs()
            >= 1e-9
    }
}

/// B W^-1 B^T = sum_i c_i c_i^T / w_i over B's columns c_i and their weights w_i.
pub fn weighted_gram(columns: &[[f64; 3]], weights: &[f64]) -> Matrix3<f64> {
    let mut gram = Matrix3::zeros();
    for (c, w) in columns.iter().zip(weights) {
        let v = nalgebra::Vector3::from(*c);
        gram += v * v.transpose() / *w;
    }
    gram
}
