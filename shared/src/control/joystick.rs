//! Joystick (open-loop) mode: lever positions (X*, Y*, N*) as a time table, in the paper's
//! non-dimensional units (forces over the reference thrust, moment over T_ref Lpp/2).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct LeverPoint {
    pub t_s: f64,
    pub x: f64,
    pub y: f64,
    pub n: f64,
}

/// Levers interpolated linearly between points, held after the last.
pub fn levers_at(table: &[LeverPoint], t: f64) -> [f64; 3] {
    let Some(first) = table.first() else {
        return [0.0; 3];
    };
    if t <= first.t_s {
        return [first.x, first.y, first.n];
    }
    let i = table.partition_point(|p| p.t_s <= t);
    let a = table[i - 1];
    let Some(&b) = table.get(i) else {
        return [a.x, a.y, a.n];
    };
    let f = (t - a.t_s) / (b.t_s - a.t_s);
    [
        a.x + f * (b.x - a.x),
        a.y + f * (b.y - a.y),
        a.n + f * (b.n - a.n),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levers_interpolate_and_hold() {
        let t = [
            LeverPoint {
                t_s: 0.0,
                x: 0.0,
                y: 0.0,
                n: 0.0,
            },
            LeverPoint {
                t_s: 2.0,
                x: 0.0,
                y: -0.5,
                n: 0.0,
            },
            LeverPoint {
                t_s: 10.0,
                x: 0.0,
                y: -0.5,
                n: 0.2,
            },
        ];
        assert_eq!(levers_at(&t, 1.0), [0.0, -0.25, 0.0]);
        assert_eq!(levers_at(&t, 6.0), [0.0, -0.5, 0.1]);
        assert_eq!(levers_at(&t, 20.0), [0.0, -0.5, 0.2]);
        assert_eq!(levers_at(&[], 1.0), [0.0; 3]);
    }
}
