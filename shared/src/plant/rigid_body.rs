//! Rigid-body 3-DOF dynamics, the seed paper's eq. (1).
//!
//! The paper writes `M (u_dot - x_G r^2 - u v)`; the textbook rigid-body surge equation (and the
//! one implemented here) has `v r`: m (u_dot - v r - x_G r^2) = X. The ideal-fluid (added-mass)
//! acceleration terms of the hull (eq. 14) are moved to the left-hand side so the accelerations
//! follow from one constant 3x3 mass matrix M = M_RB + M_A.

use nalgebra::{Matrix3, Vector3};

use crate::estimates::HullDynamics;

#[derive(Debug, Clone)]
pub struct RigidBody {
    pub mass: f64,
    pub x_g: f64,
    /// M_RB + M_A
    pub mass_matrix: Matrix3<f64>,
    /// (M_RB + M_A)^-1, constant for the run.
    pub inverse_mass_matrix: Matrix3<f64>,
}

impl RigidBody {
    /// Returns `None` when the mass matrix is singular (cannot happen for a validated hull).
    pub fn new(hull: &HullDynamics) -> Option<RigidBody> {
        let a = &hull.added_mass;
        let m = hull.mass;
        let mxg = m * hull.x_g;
        let mass_matrix = Matrix3::new(
            m + a.surge,
            0.0,
            0.0,
            0.0,
            m + a.sway,
            mxg + a.sway_yaw,
            0.0,
            mxg + a.sway_yaw,
            hull.izz + a.yaw,
        );
        let inverse_mass_matrix = mass_matrix.try_inverse()?;
        Some(RigidBody {
            mass: m,
            x_g: hull.x_g,
            mass_matrix,
            inverse_mass_matrix,
        })
    }

    /// Rigid-body Coriolis and centripetal terms of eq. (1) as forces on the right-hand side:
    /// X_c = m (v r + x_G r^2), Y_c = -m u r, N_c = -m x_G u r (N, N, N m).
    pub fn coriolis(&self, nu: [f64; 3]) -> [f64; 3] {
        let [u, v, r] = nu;
        let m = self.mass;
        [
            m * (v * r + self.x_g * r * r),
            -m * u * r,
            -m * self.x_g * u * r,
        ]
    }

    /// Body accelerations (u_dot, v_dot, r_dot) for the total right-hand-side force.
    pub fn acceleration(&self, force: [f64; 3]) -> [f64; 3] {
        let a = self.inverse_mass_matrix * Vector3::from(force);
        [a[0], a[1], a[2]]
    }
}

/// Earth-frame rates (x_dot, y_dot, psi_dot) of the body velocities at heading psi.
pub fn kinematics(psi: f64, nu: [f64; 3]) -> [f64; 3] {
    kinematics_toward(psi.sin_cos(), nu)
}

/// `kinematics` with (sin psi, cos psi) given.
pub fn kinematics_toward((s, c): (f64, f64), nu: [f64; 3]) -> [f64; 3] {
    [nu[0] * c - nu[1] * s, nu[0] * s + nu[1] * c, nu[2]]
}
