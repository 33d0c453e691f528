//! Current load, DNV-ST-0111 Level 1 [3.1.6.1]: X = q B T (-0.07 cos g), Y = q A_L,cur (0.6 sin g),
//! N = Y (x_L,cur + clip(0.4 (1 - 2 g'/pi), -0.2, 0.25) Lpp), q = 1/2 rho_w V_c^2, g the relative
//! direction the current comes from. As for wind, Y and N carry the sign of this crate's
//! y-to-starboard axes. The time domain and Level 1 (`environment/level1_loads.rs`) both use it.

use std::f64::consts::PI;

#[derive(Debug, Clone, Copy)]
pub struct CurrentModel {
    pub rho_water: f64,
    /// B T by default, m^2
    pub frontal_area: f64,
    /// Lpp T by default, m^2
    pub lateral_area: f64,
    /// x of the lateral area's centre x_L,cur, m (body frame; 0 when the vessel gives none)
    pub x_lateral: f64,
    pub lpp: f64,
}

/// (X, Y, N) for a current of `speed` (m/s) from relative direction (sin g, cos g).
pub fn current_load(c: &CurrentModel, speed: f64, (sin_g, cos_g): (f64, f64)) -> [f64; 3] {
    let q = 0.5 * c.rho_water * speed * speed;
    let x = q * c.frontal_area * (-0.07 * cos_g);
    let y = -q * c.lateral_area * (0.6 * sin_g);
    [
        x,
        y,
        y * (c.x_lateral + level1_yaw_arm((sin_g, cos_g), c.lpp)),
    ]
}

/// The Level 1 current's yaw arm clip(0.4 (1 - 2 g'/pi), -0.2, 0.25) Lpp (m), g' the angle off
/// the bow in [0, pi].
pub fn level1_yaw_arm((sin_g, cos_g): (f64, f64), lpp: f64) -> f64 {
    let off_bow = sin_g.abs().atan2(cos_g);
    (0.4 * (1.0 - 2.0 * off_bow / PI)).clamp(-0.2, 0.25) * lpp
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn beam_current_pushes_to_port_with_no_moment() {
        let c = CurrentModel {
            rho_water: 1000.0,
            frontal_area: 0.03,
            lateral_area: 0.08,
            x_lateral: 0.0,
            lpp: 0.9,
        };
        let f = current_load(&c, 0.2, 90f64.to_radians().sin_cos());
        assert!((f[1] - (-0.5 * 1000.0 * 0.04 * 0.08 * 0.6)).abs() < 1e-12);
        assert!(f[2].abs() < 1e-12 && f[0].abs() < 1e-12);
        // head current: arm clipped at 0.25 Lpp, no sway
        let h = current_load(&c, 0.2, (0.0, 1.0));
        assert!((h[0] - (-0.5 * 1000.0 * 0.04 * 0.03 * 0.07)).abs() < 1e-12);
    }
}
