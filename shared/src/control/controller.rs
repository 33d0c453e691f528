//! Station-keeping controller, the seed paper's eq. (18): per-axis PID on the body-frame position
//! and heading errors with back-calculation anti-windup, in the paper's non-dimensional form.
//!
//! tau*_R = K_P e* + K_D e*_dot + xi,  xi_dot = K_I e* - K_AW (tau*_R - tau*_D)
//!
//! e* = (e_x / Loa, e_y / Loa, e_psi) with the earth-frame position error rotated into the body
//! frame and the heading error wrapped to +/-180 deg, against the reference model's setpoint (it
//! moves to a new setpoint at a limited speed); e*_dot from the reference's velocity less the
//! measured one, (v_ref,x - u)/Loa and so on, so the derivative term damps the motion relative to
//! the reference instead of braking a commanded move; forces over the reference thrust T_ref (the largest azimuth's T_max),
//! the moment over T_ref Lpp/2. tau*_D is what the allocator can deliver, so the integral stops
//! winding up while the thrusters saturate.

use std::f64::consts::TAU;

use crate::base::units::wrap_pi;
pub use crate::vessel::ControllerGains;

/// Closed-loop natural periods (surge, sway, yaw) at full scale, s: the tug's tuned loop
/// (`tug-model.toml`: 20 s, 20 s and 12 s at 1:30) brought to full scale. DP loops of 100 to
/// 150 s in surge and sway are usual.
pub const FULL_SCALE_PERIODS_S: [f64; 3] = [110.0, 110.0, 66.0];
/// Closed-loop damping ratio (the tug's).
pub const DAMPING_RATIO: f64 = 0.8;
/// Controller and allocator rate at full scale, Hz.
pub const FULL_SCALE_RATE_HZ: f64 = 1.0;
/// Reference-model move speed at full scale, m/s (0.2 kn).
pub const FULL_SCALE_REFERENCE_SPEED_MPS: f64 = 0.1;
/// Reference-model turn rate at full scale, deg/s.
pub const FULL_SCALE_REFERENCE_YAW_RATE_DEG_S: f64 = 0.5;

impl ControllerGains {
    /// Gains that place each axis's closed loop at natural period T (`FULL_SCALE_PERIODS_S`,
    /// Froude-scaled by 1/sqrt(lambda)) with damping ratio zeta: on the axis's inertia
    /// M = m + a (I_z + a_66 in yaw), K_P = M omega^2 and K_D = 2 zeta omega M, in eq. (18)'s
    /// non-dimensional units (errors over Loa, forces over the scales' T_ref and T_ref Lpp/2);
    /// K_I = K_P omega / 10 (integral time ten periods over 2 pi) and K_AW = 3 omega. For the
    /// tug this reproduces its tuned surge and sway gains (kp 2.2 and 3.4, kd 11 and 17).
    /// `inertia`: the mass matrix's diagonal (kg, kg, kg m^2).
    pub fn from_bandwidth(inertia: [f64; 3], scales: Scales, froude_scale: f64) -> ControllerGains {
        let time = 1.0 / froude_scale.sqrt();
        let error_unit = [scales.length, scales.length, 1.0];
        let force_unit = [scales.force, scales.force, scales.moment];
        let omega: [f64; 3] = std::array::from_fn(|i| TAU / (FULL_SCALE_PERIODS_S[i] * time));
        let unit = |i: usize| inertia[i] * error_unit[i] / force_unit[i];
        let kp: [f64; 3] = std::array::from_fn(|i| unit(i) * omega[i] * omega[i]);
        ControllerGains {
            kp,
            kd: std::array::from_fn(|i| 2.0 * DAMPING_RATIO * omega[i] * unit(i)),
            ki: std::array::from_fn(|i| kp[i] * omega[i] / 10.0),
            kaw: omega.map(|w| 3.0 * w),
            rate_hz: FULL_SCALE_RATE_HZ / time,
            reference_speed_mps: FULL_SCALE_REFERENCE_SPEED_MPS * time,
            reference_yaw_rate_deg_s: FULL_SCALE_REFERENCE_YAW_RATE_DEG_S / time,
        }
    }
}

/// Scales between SI and the paper's non-dimensional quantities.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// Loa, m
    pub length: f64,
    /// T_ref, N
    pub force: f64,
    /// T_ref Lpp / 2, N m
    pub moment: f64,
}

impl Scales {
    pub fn to_si(&self, tau: [f64; 3]) -> [f64; 3] {
        [
            tau[0] * self.force,
            tau[1] * self.force,
            tau[2] * self.moment,
        ]
    }
    pub fn to_unit(&self, tau: [f64; 3]) -> [f64; 3] {
        [
            tau[0] / self.force,
            tau[1] / self.force,
            tau[2] / self.moment,
        ]
    }
}

/// The reference model's step: `reference` (x, y, psi; m, m, rad) moved toward `target` by at most
/// `speed` dt along the straight line and `yaw_rate` dt in heading (the shorter way round).
pub fn move_reference(
    reference: [f64; 3],
    target: [f64; 3],
    speed: f64,
    yaw_rate: f64,
    dt: f64,
) -> [f64; 3] {
    let (dx, dy) = (target[0] - reference[0], target[1] - reference[1]);
    let distance = dx.hypot(dy);
    let step = (speed * dt).min(distance);
    let (x, y) = if distance > 0.0 {
        (
            reference[0] + dx * step / distance,
            reference[1] + dy * step / distance,
        )
    } else {
        (target[0], target[1])
    };
    let turn = wrap_pi(target[2] - reference[2]).clamp(-yaw_rate * dt, yaw_rate * dt);
    [x, y, reference[2] + turn]
}

/// Body-frame errors (e_x, e_y in m, e_psi in rad) of the pose against the setpoint.
pub fn body_errors(setpoint: [f64; 3], pose: [f64; 3]) -> [f64; 3] {
    let (dx, dy) = (setpoint[0] - pose[0], setpoint[1] - pose[1]);
    let (s, c) = pose[2].sin_cos();
    [
        c * dx + s * dy,
        -s * dx + c * dy,
        wrap_pi(setpoint[2] - pose[2]),
    ]
}

#[derive(Debug, Clone)]
pub struct DpController {
    pub gains: ControllerGains,
    pub scales: Scales,
    /// xi of eq. (18), non-dimensional
    integral: [f64; 3],
}

impl DpController {
    pub fn new(gains: ControllerGains, scales: Scales) -> DpController {
        DpController {
            gains,
            scales,
            integral: [0.0; 3],
        }
    }

    fn unit_errors(&self, errors: [f64; 3], error_rate: [f64; 3]) -> ([f64; 3], [f64; 3]) {
        let l = self.scales.length;
        let (e, r) = (errors, error_rate);
        ([e[0] / l, e[1] / l, e[2]], [r[0] / l, r[1] / l, r[2]])
    }

    /// tau_R (N, N, N m) for body-frame errors and their rates: the reference's velocity minus
    /// the measured one, in the body frame (m/s, m/s, rad/s).
    pub fn demand(&self, errors: [f64; 3], error_rate: [f64; 3]) -> [f64; 3] {
        let (e, de) = self.unit_errors(errors, error_rate);
        let g = &self.gains;
        let unit = std::array::from_fn(|k| g.kp[k] * e[k] + g.kd[k] * de[k] + self.integral[k]);
        self.scales.to_si(unit)
    }

    /// Advances the integral over one controller period dt with the demand and what the
    /// allocator delivered (both SI). While the reference model moves (`holding` false) the
    /// integral of the error is frozen, as DP systems do during a move, so a setpoint change does
    /// not wind it up; the anti-windup term always acts.
    pub fn update(
        &mut self,
        errors: [f64; 3],
        requested: [f64; 3],
        delivered: [f64; 3],
        dt: f64,
        holding: bool,
    ) {
        let (mut e, _) = self.unit_errors(errors, [0.0; 3]);
        if !holding {
            e = [0.0; 3];
        }
        let r = self.scales.to_unit(requested);
        let d = self.scales.to_unit(delivered);
        let g = &self.gains;
        for k in 0..3 {
            self.integral[k] += dt * (g.ki[k] * e[k] - g.kaw[k] * (r[k] - d[k]));
        }
    }

    pub fn integral(&self) -> [f64; 3] {
        self.integral
    }

    /// Presets the integral so that zero error demands `tau` (SI): DP already holding a load.
    pub fn preset(&mut self, tau: [f64; 3]) {
        self.integral = self.scales.to_unit(tau);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn errors_rotate_into_the_body_frame_and_wrap() {
        // vessel heading east (90 deg), setpoint 1 m north of it: the error is 1 m to port
        let e = body_errors([1.0, 0.0, FRAC_PI_2], [0.0, 0.0, FRAC_PI_2]);
        assert!(e[0].abs() < 1e-15 && (e[1] + 1.0).abs() < 1e-15 && e[2] == 0.0);
        let e = body_errors(
            [0.0, 0.0, 170f64.to_radians()],
            [0.0, 0.0, -170f64.to_radians()],
        );
        assert!((e[2] - (-20f64).to_radians()).abs() < 1e-12);
    }

    #[test]
    fn anti_windup_stops_the_integral_under_saturation() {
        let scales = Scales {
            length: 1.0,
            force: 1.0,
            moment: 1.0,
        };
        let g = ControllerGains {
            kp: [2.2, 3.4, 2.6],
            kd: [11.0, 17.0, 4.1],
            ki: [0.07, 0.11, 0.3],
            kaw: [1.0, 1.0, 1.0],
            rate_hz: 10.0,
            reference_speed_mps: 0.02,
            reference_yaw_rate_deg_s: 3.0,
        };
        let mut c = DpController::new(g.clone(), scales);
        let errors = [0.5, 0.0, 0.0];
        for _ in 0..10_000 {
            let tau = c.demand(errors, [0.0; 3]);
            let delivered = [tau[0].min(0.5), tau[1], tau[2]];
            c.update(errors, tau, delivered, 0.1, true);
        }
        // equilibrium of xi_dot = ki e - kaw (kp e + xi - 0.5)
        let expected = g.ki[0] * 0.5 / g.kaw[0] - g.kp[0] * 0.5 + 0.5;
        assert!((c.integral()[0] - expected).abs() < 1e-9);
    }
}
