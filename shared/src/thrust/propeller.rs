//! Open-water propeller characteristics, the seed paper's eq. (7)-(9) (and (11) for the tunnel
//! thruster, which uses the same characteristics in K_T(J) form).
//!
//! Two tables, chosen by name in the vessel file:
//! - `b4-70`: Wageningen B4-70 four-quadrant Fourier series C_T*(beta), C_Q*(beta), eq. (7)-(9):
//!   beta = atan(V_A / (0.7 pi n D)), V_r^2 = V_A^2 + (0.7 pi n D)^2,
//!   T = 1/2 rho (pi/4) D^2 V_r^2 C_T, Q = 1/2 rho (pi/4) D^3 V_r^2 C_Q.
//! - `ka4-70-19a`: Wageningen Ka 4-70 in nozzle 19A (the paper's ducted propellers), Oosterveld's
//!   regression K_T(J), K_Q(J) for the first quadrant (n >= 0, 0 <= J <= 1), T = rho K_T n^2 D^4,
//!   Q = rho K_Q n^2 D^5. Outside it: reversed rotation mirrors the characteristic (T(-n, -V_A) =
//!   -T(n, V_A), exact for the symmetric blades of a tunnel thruster, an approximation for an
//!   azimuth, which the allocator never reverses); J < 0 (inflow against the thrust) takes the
//!   bollard values and J > 1 the values at J = 1 (the regression's range).

use std::f64::consts::PI;

use crate::base::data::{B4_70, KA4_70_19A, PolynomialTerm};
use crate::vessel::{PropellerSpec, PropellerTable};

/// Largest advance ratio of the Ka-series regression's range.
pub const KA_MAX_J: f64 = 1.0;

/// Coefficients of J^0 ... J^6: the Ka regression's highest power of J is 6 (Oosterveld 1970).
/// A fixed array lets Horner's rule unroll, where the time domain evaluates it at every stage.
pub type KaPolynomial = [f64; 7];

#[derive(Debug, Clone)]
pub enum Characteristic {
    FourQuadrant {
        at: Vec<f64>,
        bt: Vec<f64>,
        aq: Vec<f64>,
        bq: Vec<f64>,
    },
    /// Polynomial coefficients in powers of J (index = power), P/D already applied.
    FirstQuadrant { kt: KaPolynomial, kq: KaPolynomial },
}

impl Characteristic {
    pub fn new(spec: &PropellerSpec) -> Characteristic {
        match spec.table {
            PropellerTable::B4_70 => Characteristic::FourQuadrant {
                at: scaled(&B4_70.at, spec.kt_scale),
                bt: scaled(&B4_70.bt, spec.kt_scale),
                aq: B4_70.aq.clone(),
                bq: B4_70.bq.clone(),
            },
            PropellerTable::Ka4_70Nozzle19A => {
                let pd = spec.pitch_ratio.unwrap_or(1.0);
                Characteristic::FirstQuadrant {
                    kt: collapse(&KA4_70_19A.kt_total, pd).map(|c| c * spec.kt_scale),
                    kq: collapse(&KA4_70_19A.kq, pd),
                }
            }
        }
    }
}

fn scaled(coefficients: &[f64], factor: f64) -> Vec<f64> {
    coefficients.iter().map(|c| c * factor).collect()
}

/// Sums the P/D powers of a regression into coefficients of J^0, J^1, ... (the table's powers
/// of J are 0 to 6, checked by `base::data`'s tests).
fn collapse(terms: &[PolynomialTerm], pd: f64) -> KaPolynomial {
    let mut c = [0.0; 7];
    for t in terms {
        c[t.j_exponent as usize] += t.coef * pd.powi(t.pd_exponent);
    }
    c
}

fn horner(coefficients: &[f64], x: f64) -> f64 {
    coefficients.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

/// Ka 4-70 / 19A regression at (P/D, J): (K_T total, K_T nozzle share, K_Q).
pub fn ka_coefficients(pd: f64, j: f64) -> (f64, f64, f64) {
    let eval = |terms: &[PolynomialTerm]| {
        terms
            .iter()
            .map(|t| t.coef * pd.powi(t.pd_exponent) * j.powi(t.j_exponent))
            .sum::<f64>()
    };
    (
        eval(&KA4_70_19A.kt_total),
        eval(&KA4_70_19A.kt_nozzle),
        eval(&KA4_70_19A.kq),
    )
}

/// Four-quadrant C_T*(beta), C_Q*(beta) from (sin beta, cos beta); cos(k beta) and sin(k beta)
/// follow by the angle-addition recurrence, so a series costs no transcendental call.
pub fn fourier_coefficients(
    at: &[f64],
    bt: &[f64],
    aq: &[f64],
    bq: &[f64],
    (s1, c1): (f64, f64),
) -> (f64, f64) {
    let (mut ck, mut sk) = (1.0, 0.0);
    let (mut ct, mut cq) = (0.0, 0.0);
    for k in 0..at.len() {
        ct += at[k] * ck + bt[k] * sk;
        cq += aq[k] * ck + bq[k] * sk;
        (ck, sk) = (ck * c1 - sk * s1, sk * c1 + ck * s1);
    }
    (ct, cq)
}

/// Open-water thrust T_O (N) and torque Q_O (N m) of a propeller of diameter D (m) turning at
/// n (rev/s) with advance speed V_A (m/s) in water of density rho (kg/m^3).
pub fn open_water(c: &Characteristic, rho: f64, diameter: f64, n: f64, va: f64) -> (f64, f64) {
    match c {
        Characteristic::FourQuadrant { at, bt, aq, bq } => {
            let tangential = 0.7 * PI * n * diameter;
            let vr2 = va * va + tangential * tangential; // eq. (8)
            if vr2 == 0.0 {
                return (0.0, 0.0);
            }
            let vr = vr2.sqrt();
            let beta = (va / vr, tangential / vr); // eq. (7): (sin beta, cos beta)
            let (ct, cq) = fourier_coefficients(at, bt, aq, bq, beta);
            let q = 0.5 * rho * PI / 4.0 * diameter * diameter * vr2; // eq. (9)
            (q * ct, q * diameter * cq)
        }
        Characteristic::FirstQuadrant { kt, kq } => {
            if n == 0.0 {
                return (0.0, 0.0);
            }
            let sign = n.signum();
            let j = (sign * va / (n.abs() * diameter)).clamp(0.0, KA_MAX_J);
            let n2d4 = n * n * diameter.powi(4);
            (
                sign * rho * horner(kt, j) * n2d4,
                sign * rho * horner(kq, j) * n2d4 * diameter,
            )
        }
    }
}

/// Bollard (V_A = 0) thrust coefficient K_T0 = T / (rho n^2 D^4).
pub fn bollard_kt(c: &Characteristic) -> f64 {
    open_water(c, 1.0, 1.0, 1.0, 0.0).0
}

/// Bollard torque coefficient K_Q0 = Q / (rho n^2 D^5).
pub fn bollard_kq(c: &Characteristic) -> f64 {
    open_water(c, 1.0, 1.0, 1.0, 0.0).1
}
