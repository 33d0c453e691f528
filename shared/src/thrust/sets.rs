//! A thruster's attainable forces as a union of convex pieces in its force plane (disk, wedge,
//! chord polygon, segment, rudder fan), the live thrusters of a condition with their power
//! pools, and the geometry of the pieces (extent, reach, gauge). The sets are built per
//! failure condition by [`super::thruster_sets`]; `allocation::sector` finds the exact optimum
//! over their union, the time domain's tracking allocator follows it.

use crate::base::units::rem_two_pi;
use std::f64::consts::{PI, TAU};

/// One convex piece of a thruster's attainable force set (N, angles rad in the body frame, the
/// thrust angle atan2(F_y, F_x)).
#[derive(Debug, Clone, PartialEq)]
pub enum Piece {
    Disk {
        radius: f64,
    },
    /// Wedge [from, to], to - from <= pi.
    Arc {
        from: f64,
        to: f64,
        radius: f64,
    },
    /// Convex polygon (0, r_0 e(a_0), ..., r_n e(a_n)): `points` (a_k, r_k) in increasing angle,
    /// a_n - a_0 < pi, every vertex turning toward the origin.
    Polygon {
        points: Vec<(f64, f64)>,
        /// The same vertices in Cartesian coordinates, N: (r_k cos a_k, r_k sin a_k), kept so
        /// that gauges and support points need no trigonometry ([`Piece::polygon`] makes it).
        xy: Vec<(f64, f64)>,
        /// The largest r_k, N: the polygon's reach, which every gauge asks for.
        reach: f64,
    },
    /// Thrust t e(axis), t in [lo, hi] (lo <= 0 <= hi).
    Segment {
        axis: f64,
        lo: f64,
        hi: f64,
    },
    /// Propeller ahead along +x with a rudder: T(F) <= t_max, |F_y| <= tan_max F_x.
    RudderFan {
        t_max: f64,
        /// Cx / Cy^2
        c: f64,
        /// F_y / F_x at the largest rudder angle
        tan_max: f64,
    },
}

/// Power drawn by a thruster: P_B u^1.5 kW from pool `pool`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerUse {
    pub pool: usize,
    pub rated_kw: f64,
}

/// One live thruster as the allocator sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrusterSet {
    pub name: String,
    /// position, m (body frame)
    pub x: f64,
    pub y: f64,
    /// pieces in increasing angle (`from`), not overlapping, spanning at most 2 pi
    pub pieces: Vec<Piece>,
    pub power: Option<PowerUse>,
    /// weight on the squared force in `allocate` (eq. 20)
    pub weight: f64,
}

/// The thrusters and the power the pools have for them (kW).
#[derive(Debug, Clone, PartialEq)]
pub struct Configuration {
    pub thrusters: Vec<ThrusterSet>,
    pub pool_kw: Vec<f64>,
}

pub(crate) fn dir(angle: f64) -> (f64, f64) {
    let (s, c) = angle.sin_cos();
    (c, s)
}

/// Unit normal n with n . (r_a e(a)) = n . (r_b e(b)) = 1: the chord's gauge is n . F.
pub(crate) fn chord_normal(a: f64, ra: f64, b: f64, rb: f64) -> (f64, f64) {
    chord_normal_xy(polar(a, ra), polar(b, rb))
}

/// [`chord_normal`] of the chord between points p and q.
pub(crate) fn chord_normal_xy(p: (f64, f64), q: (f64, f64)) -> (f64, f64) {
    let det = p.0 * q.1 - p.1 * q.0;
    ((q.1 - p.1) / det, (p.0 - q.0) / det)
}

/// The point r e(a).
fn polar(a: f64, r: f64) -> (f64, f64) {
    let e = dir(a);
    (e.0 * r, e.1 * r)
}

/// Whether angle `theta` lies in [from, to] (mod 2 pi), with a small tolerance.
pub(crate) fn in_wedge(theta: f64, from: f64, to: f64) -> bool {
    let width = to - from;
    let offset = rem_two_pi(theta - from);
    offset <= width + 1e-9 || offset >= TAU - 1e-9
}

impl Piece {
    /// The polygon (0, r_0 e(a_0), ..., r_n e(a_n)) of `points` (a_k, r_k).
    pub fn polygon(points: Vec<(f64, f64)>) -> Piece {
        let xy = points.iter().map(|&(a, r)| polar(a, r)).collect();
        let reach = points.iter().map(|p| p.1).fold(0.0, f64::max);
        Piece::Polygon { points, xy, reach }
    }

    /// Angular extent [from, to] of the piece (to >= from).
    pub fn span(&self) -> (f64, f64) {
        match *self {
            Piece::Disk { .. } => (0.0, TAU),
            Piece::Arc { from, to, .. } => (from, to),
            Piece::Polygon { ref points, .. } => (points[0].0, points[points.len() - 1].0),
            Piece::Segment { axis, .. } => (axis, axis),
            Piece::RudderFan { tan_max, .. } => (-tan_max.atan(), tan_max.atan()),
        }
    }

    /// Largest force magnitude in the piece, N.
    pub fn reach(&self) -> f64 {
        match *self {
            Piece::Disk { radius } | Piece::Arc { radius, .. } => radius,
            Piece::Polygon { reach, .. } => reach,
            Piece::Segment { lo, hi, .. } => hi.max(-lo),
            Piece::RudderFan { t_max, .. } => t_max,
        }
    }

    /// The piece's gauge of force f (the utilisation that gives it), or `None` outside its
    /// wedge (or off its axis).
    pub fn gauge(&self, f: (f64, f64)) -> Option<f64> {
        self.gauge_at(f, f.0.hypot(f.1), f.1.atan2(f.0))
    }

    /// [`Piece::gauge`] with f's norm and angle given (a thruster's pieces share them).
    fn gauge_at(&self, f: (f64, f64), norm: f64, theta: f64) -> Option<f64> {
        let scale = self.reach().max(f64::MIN_POSITIVE);
        if norm <= 1e-12 * scale {
            return Some(0.0);
        }
        match *self {
            Piece::Disk { radius } => Some(norm / radius),
            Piece::Arc { from, to, radius } => in_wedge(theta, from, to).then_some(norm / radius),
            Piece::Polygon {
                ref points, ref xy, ..
            } => {
                let (from, to) = self.span();
                in_wedge(theta, from, to).then(|| {
                    // a convex polygon seen from the origin: the gauge is that of the chord
                    // whose angles hold theta (the largest of all the chords' gauges)
                    let offset = rem_two_pi(theta - from);
                    let offset = if offset > to - from { 0.0 } else { offset };
                    let after = points.partition_point(|p| p.0 - from <= offset);
                    let k = after.clamp(1, points.len() - 1) - 1;
                    let n = chord_normal_xy(xy[k], xy[k + 1]);
                    n.0 * f.0 + n.1 * f.1
                })
            }
            Piece::Segment { axis, lo, hi } => {
                let e = dir(axis);
                let along = e.0 * f.0 + e.1 * f.1;
                let across = -e.1 * f.0 + e.0 * f.1;
                if across.abs() > 1e-9 * scale {
                    return None;
                }
                match along {
                    t if t >= 0.0 && hi > 0.0 => Some(t / hi),
                    t if t < 0.0 && lo < 0.0 => Some(t / lo),
                    _ => None,
                }
            }
            Piece::RudderFan { t_max, c, tan_max } => {
                if f.0 < 0.0 || f.1.abs() > tan_max * f.0 * (1.0 + 1e-9) + 1e-12 * scale {
                    return None;
                }
                Some((f.0 + (f.0 * f.0 + 4.0 * c * f.1 * f.1).sqrt()) / (2.0 * t_max))
            }
        }
    }
}

impl Piece {
    /// The same piece with every force multiplied by `factor` (>= 0): a loss that does not
    /// depend on the direction.
    pub fn scaled(&self, factor: f64) -> Piece {
        match self {
            Piece::Disk { radius } => Piece::Disk {
                radius: radius * factor,
            },
            Piece::Arc { from, to, radius } => Piece::Arc {
                from: *from,
                to: *to,
                radius: radius * factor,
            },
            Piece::Polygon { points, xy, reach } => Piece::Polygon {
                points: points.iter().map(|&(a, r)| (a, r * factor)).collect(),
                xy: xy.iter().map(|&(x, y)| (x * factor, y * factor)).collect(),
                reach: reach * factor,
            },
            Piece::Segment { axis, lo, hi } => Piece::Segment {
                axis: *axis,
                lo: lo * factor,
                hi: hi * factor,
            },
            Piece::RudderFan { t_max, c, tan_max } => Piece::RudderFan {
                t_max: t_max * factor,
                c: *c,
                tan_max: *tan_max,
            },
        }
    }

    /// Points whose convex hull (with the origin) holds the piece, N.
    pub(crate) fn outer_points(&self) -> Vec<(f64, f64)> {
        let at = |a: f64, r: f64| (r * a.cos(), r * a.sin());
        match *self {
            Piece::Disk { radius } => (0..8)
                .map(|k| at(k as f64 * TAU / 8.0, radius / (PI / 8.0).cos()))
                .collect(),
            Piece::Arc { from, to, radius } => {
                let half = 0.5 * (to - from);
                vec![
                    at(from, radius),
                    at(from + half, radius / half.cos()),
                    at(to, radius),
                ]
            }
            Piece::Polygon { ref xy, .. } => xy.clone(),
            Piece::Segment { axis, lo, hi } => vec![at(axis, hi), at(axis, lo)],
            Piece::RudderFan { t_max, tan_max, .. } => {
                vec![(t_max, t_max * tan_max), (t_max, -t_max * tan_max)]
            }
        }
    }
}

/// Convex hull (counter-clockwise, Andrew's monotone chain) of points in the plane.
pub(crate) fn convex_hull(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    points.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    points.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-15 && (a.1 - b.1).abs() < 1e-15);
    if points.len() < 3 {
        return points;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = vec![];
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

impl ThrusterSet {
    pub(crate) fn is_planar(&self) -> bool {
        !matches!(self.pieces.as_slice(), [Piece::Segment { .. }])
    }

    /// The true utilisation of force f: the smallest gauge over the pieces that hold it.
    pub fn utilisation(&self, f: (f64, f64)) -> Option<f64> {
        let (norm, theta) = (f.0.hypot(f.1), f.1.atan2(f.0));
        self.pieces
            .iter()
            .filter_map(|p| p.gauge_at(f, norm, theta))
            .min_by(f64::total_cmp)
    }

    pub(crate) fn reach(&self) -> f64 {
        self.pieces.iter().map(Piece::reach).fold(0.0, f64::max)
    }
}
