//! Wind loads, DNV-ST-0111 Level 1 (the seed paper's eq. 16) and the gust superposition (eq. 17).
//!
//! Directions are where the wind comes *from*, clockwise from the bow (relative) or from the
//! earth x axis (absolute). DNV (and eq. 16) use y to port; this crate uses y to starboard, so the
//! signs of Y and N are flipped against the printed formulas: a wind from starboard (90 deg) pushes
//! the vessel to port (Y < 0).

use std::f64::consts::PI;

/// Wind areas and arm of one vessel.
#[derive(Debug, Clone, Copy)]
pub struct WindModel {
    pub rho_air: f64,
    pub frontal_area: f64,
    pub lateral_area: f64,
    pub x_lateral: f64,
    pub lpp: f64,
}

/// Eq. (16): (X, Y, N) for a relative wind of `speed` (m/s) from the relative direction given by
/// (sin gamma, cos gamma). gamma' in [0, pi] is the angle off the bow.
pub fn wind_load(w: &WindModel, speed: f64, (sin_g, cos_g): (f64, f64)) -> [f64; 3] {
    let q = 0.5 * w.rho_air * speed * speed;
    let x = q * w.frontal_area * (-0.7 * cos_g);
    let y = -q * w.lateral_area * (0.9 * sin_g);
    let gamma_off_bow = sin_g.abs().atan2(cos_g); // gamma' of eq. (16)
    let arm = w.x_lateral + 0.3 * (1.0 - 2.0 * gamma_off_bow / PI) * w.lpp;
    [x, y, y * arm]
}

/// The wind felt on board: speed (m/s) and relative direction (sin, cos) of the air's velocity
/// over a vessel at heading psi moving with body velocities (u, v), for a true wind of `speed`
/// from the earth direction `from` (rad).
pub fn relative_wind(speed: f64, from: f64, psi: f64, u: f64, v: f64) -> (f64, (f64, f64)) {
    relative_wind_toward(speed, (from - psi).sin_cos(), u, v)
}

/// `relative_wind` with (sin, cos) of (from - psi) given.
pub fn relative_wind_toward(speed: f64, (s, c): (f64, f64), u: f64, v: f64) -> (f64, (f64, f64)) {
    // velocity of the air relative to the hull, body frame; it blows toward -(c, s)
    let ax = -speed * c - u;
    let ay = -speed * s - v;
    let apparent = (ax * ax + ay * ay).sqrt();
    if apparent == 0.0 {
        return (0.0, (0.0, 1.0));
    }
    (apparent, (-ay / apparent, -ax / apparent))
}

/// Eq. (17): V^2 = (V_m + v_g)^2. The paper linearises this to V_m^2 + 2 V_m v_g; with gusts of
/// at most 5 % of the mean the dropped v_g^2 term is below 0.25 % of the load, so the exact
/// square is used.
pub fn gusty_speed(mean: f64, gust: f64) -> f64 {
    (mean + gust).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tug() -> WindModel {
        WindModel {
            rho_air: 1.225,
            frontal_area: 0.05,
            lateral_area: 0.1,
            x_lateral: 0.02,
            lpp: 0.9,
        }
    }

    #[test]
    fn hand_calculation_at_0_90_180_deg() {
        let w = tug();
        let v: f64 = 5.0;
        let q = 0.5 * 1.225 * v * v; // 15.3125 Pa
        let head = wind_load(&w, v, (0.0f64.sin(), 0.0f64.cos()));
        assert!((head[0] - (-0.7 * q * 0.05)).abs() < 1e-12);
        assert!(head[1].abs() < 1e-12 && head[2].abs() < 1e-12);
        let g = 90f64.to_radians();
        let beam = wind_load(&w, v, g.sin_cos());
        assert!(beam[0].abs() < 1e-12);
        assert!((beam[1] - (-0.9 * q * 0.1)).abs() < 1e-12);
        // at 90 deg the arm is x_L alone
        assert!((beam[2] - beam[1] * 0.02).abs() < 1e-12);
        let g = 180f64.to_radians();
        let stern = wind_load(&w, v, g.sin_cos());
        assert!((stern[0] - 0.7 * q * 0.05).abs() < 1e-12);
        assert!(stern[1].abs() < 1e-12);
    }

    #[test]
    fn relative_wind_of_a_vessel_at_rest_is_the_true_wind() {
        let (speed, (s, c)) = relative_wind(4.0, 1.0, 0.25, 0.0, 0.0);
        assert!((speed - 4.0).abs() < 1e-12);
        assert!((s.atan2(c) - 0.75).abs() < 1e-12);
        // steaming into calm air gives a head wind of the vessel's speed
        let (speed, (s, c)) = relative_wind(0.0, 0.0, 0.0, 1.5, 0.0);
        assert!((speed - 1.5).abs() < 1e-12 && s.abs() < 1e-12 && (c - 1.0).abs() < 1e-12);
    }
}
