//! Hull forces after Oltmann & Sharma (1984), the seed paper's eq. (14):
//! X_h = X_I + X_HL - R_T, Y_h = Y_I + Y_HL + Y_HC, N_h = N_I + N_HL + N_HC.
//!
//! - Ideal fluid (I): added-mass forces. Their acceleration part lives in the constant mass
//!   matrix (`plant/rigid_body.rs`); the velocity part (Coriolis of the added mass, with the Munk
//!   moment (a11 - a22) u v) is here.
//! - Lift (HL): the hull as a low-aspect-ratio wing, forces proportional to u v and u r, signed so
//!   that sway and yaw are damped ahead and astern alike.
//! - Cross-flow drag (HC): Y_HC = -rho/2 int T(x) C_D(x) |v + x r| (v + x r) dx and N_HC the same
//!   with x, integrated exactly over the strips (T C_D constant on each): on each side of the
//!   zero of w = v + x r, |w| w is +-(v^2 + 2 v r x + r^2 x^2), so both integrals are the
//!   strips' moments int T C_D x^k dx (k = 0..3), summed once per hull, times powers of v and r
//!   (see `crossflow`).
//! - Resistance R_T(u) against the surge speed.

use crate::base::data::hoerner_cd;
use crate::estimates::HullDynamics;
use crate::vessel::{CrossFlow, Hull, Section};

#[derive(Debug, Clone)]
pub struct HullModel {
    /// a11 = -X_udot, a22 = -Y_vdot, a23 = -Y_rdot
    a11: f64,
    a22: f64,
    a23: f64,
    lpp: f64,
    /// 1/2 rho Lpp T
    q_area: f64,
    lift: crate::vessel::LiftCoefficients,
    resistance_linear: f64,
    resistance_quadratic: f64,
    strips: Vec<Strip>,
    /// int T C_D x^k dx (k = 0..3) from the aft end to each strip's aft edge, and to the fore end
    moments: Vec<[f64; 4]>,
    rho: f64,
}

/// One strip [x0, x1] with its draft times sectional drag coefficient T C_D (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Strip {
    pub x0: f64,
    pub x1: f64,
    pub draft_cd: f64,
}

impl HullModel {
    pub fn new(hull: &Hull, dynamics: &HullDynamics, rho_water: f64) -> HullModel {
        let strips = strips(hull, &dynamics.crossflow);
        HullModel {
            a11: dynamics.added_mass.surge,
            a22: dynamics.added_mass.sway,
            a23: dynamics.added_mass.sway_yaw,
            lpp: hull.lpp,
            q_area: 0.5 * rho_water * hull.lpp * hull.draft,
            lift: dynamics.lift.clone(),
            resistance_linear: dynamics.resistance.linear,
            resistance_quadratic: dynamics.resistance.quadratic,
            moments: moments(&strips),
            strips,
            rho: rho_water,
        }
    }

    pub fn strips(&self) -> &[Strip] {
        &self.strips
    }

    /// Velocity-dependent ideal-fluid forces X_I, Y_I, N_I (N, N, N m).
    pub fn ideal_fluid(&self, [u, v, r]: [f64; 3]) -> [f64; 3] {
        let sway_momentum = self.a22 * v + self.a23 * r;
        [
            sway_momentum * r,
            -self.a11 * u * r,
            (self.a11 - self.a22) * u * v - self.a23 * u * r,
        ]
    }

    /// Lift and induced drag X_HL, Y_HL, N_HL.
    pub fn lift(&self, [u, v, r]: [f64; 3]) -> [f64; 3] {
        let c = &self.lift;
        let rl = r * self.lpp;
        let q = self.q_area;
        [
            q * (c.x_vv * v * v + c.x_vr * v * rl),
            q * (c.y_uv * u.abs() * v + c.y_ur * u * rl),
            q * self.lpp * (c.n_uv * u * v + c.n_ur * u.abs() * rl),
        ]
    }

    /// Calm-water resistance R_T(u) (N), positive when u > 0 (it is subtracted in eq. 14).
    pub fn resistance(&self, u: f64) -> f64 {
        u * (self.resistance_linear + self.resistance_quadratic * u.abs())
    }

    /// Cross-flow drag (Y_HC, N_HC), N and N m: the strips' moments (`moments`) on each side of
    /// the zero of w = v + x r, where |w| w keeps one sign.
    pub fn crossflow(&self, v: f64, r: f64) -> (f64, f64) {
        let (aft, fore) = (self.strips[0].x0, self.strips[self.strips.len() - 1].x1);
        let zero = -v / r;
        let (y, n) = if r != 0.0 && zero > aft && zero < fore {
            let to_zero = self.moments_to(zero);
            let whole = self.moments[self.moments.len() - 1];
            let beyond: [f64; 4] = std::array::from_fn(|k| whole[k] - to_zero[k]);
            // aft of the zero w has the sign of -r, ahead of it that of r
            let (ya, na) = signed_square_moments(v, r, -r.signum(), &to_zero);
            let (yf, nf) = signed_square_moments(v, r, r.signum(), &beyond);
            (ya + yf, na + nf)
        } else {
            let sign = (v + 0.5 * (aft + fore) * r).signum();
            signed_square_moments(v, r, sign, &self.moments[self.moments.len() - 1])
        };
        (-0.5 * self.rho * y, -0.5 * self.rho * n)
    }

    /// The moments int T C_D x^k dx from the aft end to x (within the hull).
    fn moments_to(&self, x: f64) -> [f64; 4] {
        let i = self
            .strips
            .partition_point(|s| s.x1 <= x)
            .min(self.strips.len() - 1);
        let s = &self.strips[i];
        let part = power_integrals(s.x0, x);
        std::array::from_fn(|k| self.moments[i][k] + s.draft_cd * part[k])
    }

    /// All hull forces of eq. (14) except the added-mass accelerations.
    pub fn forces(&self, nu: [f64; 3]) -> [f64; 3] {
        let ideal = self.ideal_fluid(nu);
        let lift = self.lift(nu);
        let (y_hc, n_hc) = self.crossflow(nu[1], nu[2]);
        [
            ideal[0] + lift[0] - self.resistance(nu[0]),
            ideal[1] + lift[1] + y_hc,
            ideal[2] + lift[2] + n_hc,
        ]
    }
}

/// The strips over [-Lpp/2, Lpp/2]: exactly `strips` of them, edge to edge, each with T C_D at
/// its midpoint (Hoerner's C_D at that section's B/2T unless the vessel fixes C_D).
pub fn strips(hull: &Hull, crossflow: &CrossFlow) -> Vec<Strip> {
    let n = crossflow.strips.max(1);
    let dx = hull.lpp / n as f64;
    let aft = -hull.lpp / 2.0;
    (0..n)
        .map(|i| {
            let edge = |j: usize| {
                if j == n {
                    hull.lpp / 2.0
                } else {
                    aft + j as f64 * dx
                }
            };
            let (x0, x1) = (edge(i), edge(i + 1));
            let (beam, draft) = section_at(hull, crossflow, 0.5 * (x0 + x1));
            let cd = crossflow
                .cd
                .unwrap_or_else(|| hoerner_cd(beam / (2.0 * draft)));
            Strip {
                x0,
                x1,
                draft_cd: draft * cd,
            }
        })
        .collect()
}

/// int x^k dx over [a, b], k = 0..3.
fn power_integrals(a: f64, b: f64) -> [f64; 4] {
    std::array::from_fn(|k| {
        let p = k as i32 + 1;
        (b.powi(p) - a.powi(p)) / f64::from(p)
    })
}

/// The strips' moments int T C_D x^k dx from the aft end to each strip's aft edge, then to the
/// fore end (one more entry than strips).
fn moments(strips: &[Strip]) -> Vec<[f64; 4]> {
    let mut sum = [0.0; 4];
    let mut out = vec![sum];
    for s in strips {
        let part = power_integrals(s.x0, s.x1);
        for k in 0..4 {
            sum[k] += s.draft_cd * part[k];
        }
        out.push(sum);
    }
    out
}

/// (int T C_D |w| w dx, int T C_D x |w| w dx) over a stretch where w = v + x r has `sign`,
/// from its moments m_k = int T C_D x^k dx: |w| w = sign (v^2 + 2 v r x + r^2 x^2).
fn signed_square_moments(v: f64, r: f64, sign: f64, m: &[f64; 4]) -> (f64, f64) {
    let (a, b, c) = (v * v, 2.0 * v * r, r * r);
    (
        sign * (a * m[0] + b * m[1] + c * m[2]),
        sign * (a * m[1] + b * m[2] + c * m[3]),
    )
}

/// Beam and draft at x, linearly interpolated in the section table (constant beyond its ends).
fn section_at(hull: &Hull, crossflow: &CrossFlow, x: f64) -> (f64, f64) {
    let s: &[Section] = &crossflow.sections;
    if s.is_empty() {
        return (hull.beam, hull.draft);
    }
    let i = s.partition_point(|p| p.x <= x);
    if i == 0 {
        return (s[0].beam, s[0].draft);
    }
    if i == s.len() {
        return (s[i - 1].beam, s[i - 1].draft);
    }
    let (a, b) = (s[i - 1], s[i]);
    let t = (x - a.x) / (b.x - a.x);
    (
        a.beam + t * (b.beam - a.beam),
        a.draft + t * (b.draft - a.draft),
    )
}

/// (int T C_D |w| w dx, int x T C_D |w| w dx) over the strips, w = v + x r.
///
/// On a strip T C_D is constant and w linear in x, so |w| w is a quadratic on each side of the
/// zero of w: splitting there and applying 2-point Gauss-Legendre (exact for cubics) integrates
/// both integrands exactly, whatever the number of strips.
pub fn crossflow_integrals(strips: &[Strip], v: f64, r: f64) -> (f64, f64) {
    let zero = if r != 0.0 { -v / r } else { f64::NAN };
    let mut y = 0.0;
    let mut n = 0.0;
    for s in strips {
        // at most one strip holds the zero of w; it is split there
        let (dy, dn) = if zero > s.x0 && zero < s.x1 {
            let (y0, n0) = gauss2(v, r, s.x0, zero);
            let (y1, n1) = gauss2(v, r, zero, s.x1);
            (y0 + y1, n0 + n1)
        } else {
            gauss2(v, r, s.x0, s.x1)
        };
        y += s.draft_cd * dy;
        n += s.draft_cd * dn;
    }
    (y, n)
}

#[inline]
fn gauss2(v: f64, r: f64, a: f64, b: f64) -> (f64, f64) {
    const OFFSET: f64 = 0.577_350_269_189_625_8; // 1/sqrt(3)
    let mid = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    let (x1, x2) = (mid - half * OFFSET, mid + half * OFFSET);
    let (w1, w2) = (v + x1 * r, v + x2 * r);
    let (f1, f2) = (w1.abs() * w1, w2.abs() * w2);
    ((f1 + f2) * half, (x1 * f1 + x2 * f2) * half)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Antiderivative of |w| w dx for w = v + x r, and of x |w| w dx.
    fn analytic(v: f64, r: f64, a: f64, b: f64) -> (f64, f64) {
        let w = |x: f64| v + x * r;
        let f1 = |x: f64| w(x).abs() * w(x) * w(x) / (3.0 * r);
        let f2 = |x: f64| {
            (w(x).abs() * w(x).powi(3) / 4.0 - v * w(x).abs() * w(x) * w(x) / 3.0) / (r * r)
        };
        (f1(b) - f1(a), f2(b) - f2(a))
    }

    #[test]
    fn strip_integration_is_exact_for_constant_cd_and_draft() {
        let t_cd = 0.085 * 0.67;
        for n in [1, 3, 20, 37] {
            let strips: Vec<Strip> = (0..n)
                .map(|i| {
                    let dx = 0.9 / n as f64;
                    Strip {
                        x0: -0.45 + i as f64 * dx,
                        x1: -0.45 + (i + 1) as f64 * dx,
                        draft_cd: t_cd,
                    }
                })
                .collect();
            for (v, r) in [(0.1, 0.3), (0.05, -0.4), (-0.2, 0.05), (0.0, 0.5)] {
                let (y, m) = crossflow_integrals(&strips, v, r);
                let (ya, ma) = analytic(v, r, -0.45, 0.45);
                assert!(
                    (y - t_cd * ya).abs() <= 1e-14,
                    "n={n} v={v} r={r}: {y} vs {}",
                    t_cd * ya
                );
                assert!(
                    (m - t_cd * ma).abs() <= 1e-14,
                    "n={n} v={v} r={r}: {m} vs {}",
                    t_cd * ma
                );
            }
            // pure sway: |v| v T C_D L, no moment
            let (y, m) = crossflow_integrals(&strips, 0.2, 0.0);
            assert!((y - t_cd * 0.04 * 0.9).abs() < 1e-15 && m.abs() < 1e-15);
        }
    }

    #[test]
    fn strips_cover_the_length_exactly_once() {
        let vessel = crate::vessel::Vessel::builtin("tug-model").unwrap();
        let (hull, crossflow) = (&vessel.hull, vessel.time_domain().unwrap().hull.crossflow);
        let s = strips(hull, &crossflow);
        assert_eq!(s.len(), crossflow.strips);
        assert_eq!(s[0].x0, -hull.lpp / 2.0);
        assert_eq!(s[s.len() - 1].x1, hull.lpp / 2.0);
        for w in s.windows(2) {
            assert_eq!(w[0].x1, w[1].x0);
        }
    }
}
