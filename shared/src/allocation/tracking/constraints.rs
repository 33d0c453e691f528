//! The constraints the tracking allocator keeps active: each thruster's leaf (the convex piece
//! it works in) as radius, wedge-edge, chord, axis and rudder-thrust bounds, the pools' power
//! (P_B u^1.5 with its smooth start), their values, gradients and Hessians, and which one is
//! most violated. The Newton solver ([`super::newton`]) solves the KKT conditions over them.

use super::*;

/// Below this utilisation the power law u^1.5 is replaced by the cubic with the same value and
/// slope at it and zero slope at rest: u^1.5's unbounded curvature at 0 sends Newton's method
/// from t to -t for ever. It draws at most 4e-5 of the rated power less than u^1.5 does.
pub(super) const POWER_LAW_BLEND: f64 = 0.01;

/// P / P_B at utilisation u (DNV-ST-0111's part-load law u^1.5, `allocation/sector.rs`), with
/// its first and second derivatives.
pub(super) fn power_law(u: f64) -> (f64, f64, f64) {
    let u0 = POWER_LAW_BLEND;
    if u <= 0.0 {
        (0.0, 0.0, 0.0)
    } else if u < u0 {
        let (a, b) = (1.5 / u0.sqrt(), -0.5 / u0.powf(1.5));
        (
            a * u * u + b * u * u * u,
            2.0 * a * u + 3.0 * b * u * u,
            2.0 * a + 6.0 * b * u,
        )
    } else {
        (u.powf(1.5), 1.5 * u.sqrt(), 0.75 / u.sqrt())
    }
}

/// What lies past one side of a piece: the piece that continues it, else the nearest piece
/// beyond the forbidden sector there (`None` for a piece alone or a side with no edge).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Side {
    pub(super) continued: Option<usize>,
    pub(super) beyond: Option<usize>,
}

#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Sides {
    pub(super) from: Side,
    pub(super) to: Side,
}

impl Sides {
    pub(super) fn of(&self, edge: Edge) -> Side {
        match edge {
            Edge::From => self.from,
            Edge::To => self.to,
            Edge::None => Side::default(),
        }
    }
}

/// The sides of every piece of one thruster.
pub(super) fn sides(pieces: &[Piece]) -> Vec<Sides> {
    use std::f64::consts::TAU;
    let same = |a: f64, b: f64| {
        let d = (a - b).rem_euclid(TAU);
        !(1e-9..=TAU - 1e-9).contains(&d)
    };
    let side = |j: usize, gap: &dyn Fn(usize) -> f64| {
        let others = || (0..pieces.len()).filter(move |&i| i != j);
        Side {
            continued: others().find(|&i| same(gap(i), 0.0)),
            beyond: others().min_by(|&a, &b| gap(a).total_cmp(&gap(b))),
        }
    };
    (0..pieces.len())
        .map(|j| {
            let (from, to) = pieces[j].span();
            Sides {
                from: side(j, &|i| (from - pieces[i].span().1).rem_euclid(TAU)),
                to: side(j, &|i| (pieces[i].span().0 - to).rem_euclid(TAU)),
            }
        })
        .collect()
}

/// A polygon piece as one triangle (0, p_k, p_k+1) per chord; any other piece as it is.
pub(super) fn triangles(piece: &Piece) -> Vec<Piece> {
    match piece {
        Piece::Polygon { points, .. } if points.len() > 2 => points
            .windows(2)
            .map(|w| Piece::polygon(w.to_vec()))
            .collect(),
        other => vec![other.clone()],
    }
}

/// One constraint of a thruster's leaf on its normalised force variables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Bound {
    /// (|f|^2 - r^2) / 2 <= 0
    Radius(f64),
    /// n . f <= c; `edge` tells a wedge's side (`From` or `To`), which a neighbouring piece may
    /// continue
    Linear { n: (f64, f64), c: f64, edge: Edge },
    /// the propeller thrust behind a rudder, (F_x + sqrt(F_x^2 + 4 c F_y^2)) / 2 <= t_max
    /// (`allocation/sector.rs`: `Piece::RudderFan`)
    RudderThrust { c: f64, t_max: f64 },
    /// n . f = 0: a planar thruster's force along one axis (a shaft line astern); always active
    Across { n: (f64, f64) },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Edge {
    None,
    From,
    To,
}

/// How a leaf measures utilisation (for the power it draws, P_B u^1.5).
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Gauge {
    /// |f| / r
    Radius(f64),
    /// max over the chords of n . f
    Chords(Vec<(f64, f64)>),
    /// t / hi ahead, t / lo astern (one-dimensional thruster)
    Axis { lo: f64, hi: f64 },
    /// the rudder's propeller thrust over t_max
    Rudder { c: f64, t_max: f64 },
    /// e . f / hi (a planar thruster along one axis)
    Along { e: (f64, f64), hi: f64 },
}

/// (F_x + R) / 2 with R = sqrt(F_x^2 + 4 c F_y^2), its gradient and Hessian: the propeller
/// thrust that gives force F through a rudder.
pub(super) fn rudder_thrust(c: f64, f: (f64, f64)) -> (f64, [f64; 2], [[f64; 2]; 2]) {
    let r = (f.0 * f.0 + 4.0 * c * f.1 * f.1).sqrt().max(1e-12);
    let r3 = r * r * r;
    (
        0.5 * (f.0 + r),
        [0.5 * (1.0 + f.0 / r), 2.0 * c * f.1 / r],
        [
            [2.0 * c * f.1 * f.1 / r3, -2.0 * c * f.0 * f.1 / r3],
            [-2.0 * c * f.0 * f.1 / r3, 2.0 * c * f.0 * f.0 / r3],
        ],
    )
}

#[derive(Debug, Clone, PartialEq)]
pub(super) struct Leaf {
    pub(super) bounds: Vec<Bound>,
    pub(super) gauge: Gauge,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Constraint {
    /// thruster k's bound j
    Bound(usize, usize),
    Pool(usize),
}

impl TrackingAllocator {
    /// Whether a constraint is an equality (always active, its multiplier of either sign).
    pub(super) fn is_equality(&self, c: Constraint) -> bool {
        matches!(c, Constraint::Bound(k, j) if matches!(self.leaves[k].bounds[j], Bound::Across { .. }))
    }

    /// The normalised constraints of thruster k's piece j.
    pub(super) fn leaf_of(&self, k: usize, j: usize) -> Leaf {
        let s = self.force_scale;
        let piece = &self.pieces[k][j];
        let edge = |a: f64, side: Edge| {
            let (ex, ey) = dir(a);
            let n = match side {
                // cross(e(from), F) >= 0
                Edge::From => (ey, -ex),
                // cross(F, e(to)) >= 0
                _ => (-ey, ex),
            };
            Bound::Linear {
                n,
                c: 0.0,
                edge: side,
            }
        };
        match piece {
            Piece::Disk { radius } => Leaf {
                bounds: vec![Bound::Radius(radius / s)],
                gauge: Gauge::Radius(radius / s),
            },
            Piece::Arc { from, to, radius } => Leaf {
                bounds: vec![
                    Bound::Radius(radius / s),
                    edge(*from, Edge::From),
                    edge(*to, Edge::To),
                ],
                gauge: Gauge::Radius(radius / s),
            },
            Piece::Polygon { points, .. } => {
                let chords: Vec<(f64, f64)> = points
                    .windows(2)
                    .map(|w| chord_normal(w[0].0, w[0].1 / s, w[1].0, w[1].1 / s))
                    .collect();
                let (from, to) = piece.span();
                let mut bounds = vec![edge(from, Edge::From), edge(to, Edge::To)];
                bounds.extend(chords.iter().map(|&n| Bound::Linear {
                    n,
                    c: 1.0,
                    edge: Edge::None,
                }));
                Leaf {
                    bounds,
                    gauge: Gauge::Chords(chords),
                }
            }
            Piece::Segment { lo, hi, .. } if self.slots[k].1 == 1 => Leaf {
                bounds: vec![
                    Bound::Linear {
                        n: (1.0, 0.0),
                        c: hi / s,
                        edge: Edge::None,
                    },
                    Bound::Linear {
                        n: (-1.0, 0.0),
                        c: -lo / s,
                        edge: Edge::None,
                    },
                ],
                gauge: Gauge::Axis {
                    lo: lo / s,
                    hi: hi / s,
                },
            },
            // one of a planar thruster's pieces (a shaft line astern): 0 <= lo <= e . F <= hi
            Piece::Segment { axis, lo, hi } => {
                let e = dir(*axis);
                Leaf {
                    bounds: vec![
                        Bound::Across { n: (-e.1, e.0) },
                        // at rest: the way to the piece beyond (a shaft line going ahead)
                        Bound::Linear {
                            n: (-e.0, -e.1),
                            c: -lo / s,
                            edge: Edge::From,
                        },
                        Bound::Linear {
                            n: e,
                            c: hi / s,
                            edge: Edge::None,
                        },
                    ],
                    gauge: Gauge::Along { e, hi: hi / s },
                }
            }
            Piece::RudderFan { t_max, c, tan_max } => Leaf {
                bounds: vec![
                    // -tan F_x - F_y <= 0 and F_y - tan F_x <= 0: the rudder's angles
                    Bound::Linear {
                        n: (-tan_max, -1.0),
                        c: 0.0,
                        edge: Edge::From,
                    },
                    Bound::Linear {
                        n: (-tan_max, 1.0),
                        c: 0.0,
                        edge: Edge::To,
                    },
                    Bound::RudderThrust {
                        c: *c,
                        t_max: t_max / s,
                    },
                ],
                gauge: Gauge::Rudder {
                    c: *c,
                    t_max: t_max / s,
                },
            },
        }
    }

    pub(super) fn most_violated(&self, forces: &[f64]) -> Option<Constraint> {
        (0..self.leaf.len())
            .flat_map(|k| (0..self.leaves[k].bounds.len()).map(move |j| Constraint::Bound(k, j)))
            .chain((0..self.pools.len()).map(Constraint::Pool))
            .filter(|c| !self.active.contains(c))
            .map(|c| (c, self.value(c, forces)))
            .filter(|(_, v)| *v > VIOLATION)
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(c, _)| c)
    }

    /// Thruster k's power use in its leaf, u^1.5 (`power_law`), with its gradient and Hessian
    /// over the thruster's (one or two) variables.
    pub(super) fn power_term(&self, k: usize, forces: &[f64]) -> (f64, [f64; 2], [[f64; 2]; 2]) {
        let first = self.slots[k].0;
        // the gauge u, its gradient and Hessian over the thruster's variables
        let (u, du, d2u): (f64, [f64; 2], [[f64; 2]; 2]) = match &self.leaves[k].gauge {
            Gauge::Radius(r) => {
                let f = (forces[first], forces[first + 1]);
                let norm = f.0.hypot(f.1).max(1e-12);
                let e = (f.0 / norm, f.1 / norm);
                let c = 1.0 / (r * norm);
                (
                    norm / r,
                    [e.0 / r, e.1 / r],
                    [
                        [c * (1.0 - e.0 * e.0), -c * e.0 * e.1],
                        [-c * e.0 * e.1, c * (1.0 - e.1 * e.1)],
                    ],
                )
            }
            Gauge::Chords(chords) => {
                let along = |n: &(f64, f64)| n.0 * forces[first] + n.1 * forces[first + 1];
                let n = chords
                    .iter()
                    .max_by(|a, b| along(a).total_cmp(&along(b)))
                    .copied()
                    .unwrap_or((0.0, 0.0));
                (along(&n), [n.0, n.1], [[0.0; 2]; 2])
            }
            Gauge::Axis { lo, hi } => {
                let t = forces[first];
                let h = if t >= 0.0 { *hi } else { *lo };
                if h == 0.0 {
                    (0.0, [0.0; 2], [[0.0; 2]; 2])
                } else {
                    (t / h, [1.0 / h, 0.0], [[0.0; 2]; 2])
                }
            }
            Gauge::Rudder { c, t_max } => {
                let (t, g, h) = rudder_thrust(*c, (forces[first], forces[first + 1]));
                (
                    t / t_max,
                    [g[0] / t_max, g[1] / t_max],
                    [
                        [h[0][0] / t_max, h[0][1] / t_max],
                        [h[1][0] / t_max, h[1][1] / t_max],
                    ],
                )
            }
            Gauge::Along { e, hi } => (
                (e.0 * forces[first] + e.1 * forces[first + 1]) / hi,
                [e.0 / hi, e.1 / hi],
                [[0.0; 2]; 2],
            ),
        };
        let (p, dp, d2p) = power_law(u);
        let hessian =
            std::array::from_fn(|i| std::array::from_fn(|j| d2p * du[i] * du[j] + dp * d2u[i][j]));
        (p, [dp * du[0], dp * du[1]], hessian)
    }

    /// A constraint's value alone (`evaluate` without the derivatives; a pool's without its
    /// thrusters' power Hessians).
    pub(super) fn value(&self, c: Constraint, forces: &[f64]) -> f64 {
        match c {
            Constraint::Bound(..) => self.evaluate(c, forces, |_, _| {}, |_, _, _| {}).0,
            Constraint::Pool(p) => {
                self.pools[p]
                    .iter()
                    .map(|&(k, share)| share * power_law(self.gauge(k, forces)).0)
                    .sum::<f64>()
                    - 1.0
            }
        }
    }

    /// Thruster k's utilisation in its leaf.
    pub(super) fn gauge(&self, k: usize, forces: &[f64]) -> f64 {
        let first = self.slots[k].0;
        match &self.leaves[k].gauge {
            Gauge::Radius(r) => forces[first].hypot(forces[first + 1]) / r,
            Gauge::Chords(chords) => chords
                .iter()
                .map(|n| n.0 * forces[first] + n.1 * forces[first + 1])
                .fold(f64::NEG_INFINITY, f64::max),
            Gauge::Axis { lo, hi } => {
                let t = forces[first];
                let h = if t >= 0.0 { *hi } else { *lo };
                if h == 0.0 { 0.0 } else { t / h }
            }
            Gauge::Rudder { c, t_max } => {
                rudder_thrust(*c, (forces[first], forces[first + 1])).0 / t_max
            }
            Gauge::Along { e, hi } => (e.0 * forces[first] + e.1 * forces[first + 1]) / hi,
        }
    }

    /// A constraint's value at f, its gradient passed to `gradient(variable, d/df)` and its
    /// Hessian to `hessian(variable, variable, d2/df2)`; whether it is linear.
    pub(super) fn evaluate(
        &self,
        c: Constraint,
        forces: &[f64],
        mut gradient: impl FnMut(usize, f64),
        mut hessian: impl FnMut(usize, usize, f64),
    ) -> (f64, bool) {
        match c {
            Constraint::Bound(k, j) => {
                let (first, width) = self.slots[k];
                match self.leaves[k].bounds[j] {
                    Bound::Radius(r) => {
                        let (fx, fy) = (forces[first], forces[first + 1]);
                        gradient(first, fx);
                        gradient(first + 1, fy);
                        hessian(first, first, 1.0);
                        hessian(first + 1, first + 1, 1.0);
                        (0.5 * (fx * fx + fy * fy - r * r), false)
                    }
                    Bound::Linear { n, c, .. } => {
                        gradient(first, n.0);
                        let mut value = n.0 * forces[first] - c;
                        if width == 2 {
                            gradient(first + 1, n.1);
                            value += n.1 * forces[first + 1];
                        }
                        (value, true)
                    }
                    Bound::Across { n } => {
                        gradient(first, n.0);
                        gradient(first + 1, n.1);
                        (n.0 * forces[first] + n.1 * forces[first + 1], true)
                    }
                    Bound::RudderThrust { c, t_max } => {
                        let (t, g, h) = rudder_thrust(c, (forces[first], forces[first + 1]));
                        for i in 0..2 {
                            gradient(first + i, g[i]);
                            for (jj, hij) in h[i].iter().enumerate() {
                                hessian(first + i, first + jj, *hij);
                            }
                        }
                        (t - t_max, false)
                    }
                }
            }
            Constraint::Pool(p) => {
                let mut value = -1.0;
                for &(k, share) in &self.pools[p] {
                    let (first, width) = self.slots[k];
                    let (power, grad, hess) = self.power_term(k, forces);
                    value += share * power;
                    for i in 0..width {
                        gradient(first + i, share * grad[i]);
                        for (j, h) in hess[i].iter().enumerate().take(width) {
                            hessian(first + i, first + j, share * h);
                        }
                    }
                }
                (value, false)
            }
        }
    }
}
