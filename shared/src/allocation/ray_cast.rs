//! The capability question of one branch-and-bound node without a cone program: the largest
//! lambda with lambda d in A, where A = sum_i B_i C_i (within each pool's power) is the set of
//! loads the node's convex sets can produce. A is given by its support function, which has a
//! closed form here: per thruster the most a piece (or the convex hull of a run of pieces) gives
//! in a direction, and per pool the best split of its power, a water filling. The ray from the
//! origin along d is cast into A by portal refinement (Minkowski portal refinement, as collision
//! detection uses it on shapes given by their support mappings): a triangle of support points that
//! the ray pierces is refined until its plane and the support plane parallel to it are within
//! `GAP` of each other along the ray. Both bounds are certified: the triangle lies in A (lambda at
//! least the lower one, attained by the convex combination of the triangle's allocations) and
//! the support plane bounds A (lambda at most the upper one), so the answer is exact to
//! `GAP` (1e-9, the cone programs' own tolerance).
//!
//! The structure it uses, checked against the cone program in `allocation/sector.rs` (the
//! reference, and the fallback where the ray runs along A's boundary): every set holds the origin
//! and is star-shaped, the gauge of a piece is its utilisation, power is rated_kw * u^1.5.

use crate::thrust::sets::{Configuration, Piece, dir};

/// Relative gap between the certified bounds at which a cast stops.
const GAP: f64 = 1e-9;
/// Most portal refinements (each costs one support evaluation) before giving up to the
/// reference.
const MAX_STEPS: usize = 80;
/// Zero for normalised quantities (forces over the largest reach).
const TINY: f64 = 1e-13;
/// Most thrusters a cast takes (its support evaluations keep them on the stack); larger
/// configurations go to the cone programs.
const MAX_THRUSTERS: usize = 16;

/// One piece in normalised forces, ready for support evaluations.
#[derive(Debug, Clone)]
enum Shape {
    Disk {
        r: f64,
    },
    /// A wedge of at most 180 deg: its edge directions and radius.
    Arc {
        from: (f64, f64),
        to: (f64, f64),
        r: f64,
    },
    /// Extreme points (with the origin): a segment's two ends.
    Points {
        first: usize,
        last: usize,
    },
    /// A polygon's vertices, with what bounds its support without visiting them: the largest
    /// radius and the unit directions of its first and last vertex (a wedge under 180 deg).
    Polygon {
        first: usize,
        last: usize,
        reach: f64,
        from: (f64, f64),
        to: (f64, f64),
    },
    /// F_x <= t - c F_y^2 / t with |F_y| <= F_y,max (the rudder's largest angle).
    Fan {
        t: f64,
        c: f64,
        fy_max: f64,
    },
}

/// A configuration's pieces in normalised units (forces over `scale_force`, moments over
/// `scale_moment`).
pub(crate) struct Compiled {
    shapes: Vec<Vec<Shape>>,
    points: Vec<(f64, f64)>,
    /// Per thruster the moment arm terms in normalised units: (-y, x) * scale_force / scale_moment.
    arms: Vec<(f64, f64)>,
    /// Per thruster its pool and rated power over the pool's (None without power).
    power: Vec<Option<(usize, f64)>>,
    pools: usize,
    pub(crate) scale_force: f64,
    pub(crate) scale_moment: f64,
}

/// A support point of A and the allocation that makes it: per thruster (f_x, f_y, u).
#[derive(Debug, Clone)]
struct Vertex {
    v: [f64; 3],
    parts: Vec<(f64, f64, f64)>,
}

/// What a cast found.
#[derive(Debug, Clone)]
pub(crate) struct Cast {
    /// Certified bounds on the largest scale of the load asked about.
    pub lo: f64,
    pub hi: f64,
    /// An allocation that delivers `lo` times the load: per thruster (F_x N, F_y N, utilisation
    /// bound).
    pub parts: Vec<(f64, f64, f64)>,
    /// The normal of the support plane that gives `hi` (normalised units): it bounds any subset
    /// of the set too ([`Compiled::bound`]).
    pub normal: [f64; 3],
}

/// When a cast may stop before the bounds meet: as soon as the answer to "is the largest scale
/// at least `threshold`" is known.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Stop {
    Converged,
    Decided {
        threshold: f64,
    },
    /// As soon as the largest scale is known to be under `floor` (a node that cannot beat the
    /// best answer so far), else converged.
    Above {
        floor: f64,
    },
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn det(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    dot(cross(a, b), c)
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

impl Compiled {
    pub(crate) fn new(config: &Configuration) -> Compiled {
        let (sf, sm) = config.scales();
        let mut points = vec![];
        let shapes = config
            .thrusters
            .iter()
            .map(|t| {
                t.pieces
                    .iter()
                    .map(|p| compile(p, sf, &mut points))
                    .collect()
            })
            .collect();
        let kappa = sf / sm;
        Compiled {
            shapes,
            points,
            arms: config
                .thrusters
                .iter()
                .map(|t| (-t.y * kappa, t.x * kappa))
                .collect(),
            power: config
                .thrusters
                .iter()
                .map(|t| {
                    t.power.map(|p| {
                        let have = config.pool_kw[p.pool];
                        let share = if have > 0.0 {
                            p.rated_kw / have
                        } else {
                            f64::INFINITY
                        };
                        (p.pool, share)
                    })
                })
                .collect(),
            pools: config.pool_kw.len(),
            scale_force: sf,
            scale_moment: sm,
        }
    }

    /// The most thruster k's run [first, last) gives in direction z (normalised), and where.
    /// Polygons (tens of vertices each) are visited last, and only where their bound beats
    /// the best so far.
    fn thruster_support(&self, k: usize, run: (usize, usize), z: (f64, f64)) -> (f64, (f64, f64)) {
        let shapes = &self.shapes[k][run.0..run.1];
        let mut best = (0.0, (0.0, 0.0));
        for shape in shapes
            .iter()
            .filter(|s| !matches!(s, Shape::Polygon { .. }))
        {
            let (h, p) = self.shape_support(shape, z);
            if h > best.0 {
                best = (h, p);
            }
        }
        for shape in shapes {
            if let Shape::Polygon {
                reach, from, to, ..
            } = *shape
            {
                let bound = if inside_wedge(from, to, z) {
                    reach * (z.0 * z.0 + z.1 * z.1).sqrt()
                } else {
                    reach * (from.0 * z.0 + from.1 * z.1).max(to.0 * z.0 + to.1 * z.1)
                };
                if bound <= best.0 {
                    continue;
                }
                let (h, p) = self.shape_support(shape, z);
                if h > best.0 {
                    best = (h, p);
                }
            }
        }
        best
    }

    fn shape_support(&self, shape: &Shape, z: (f64, f64)) -> (f64, (f64, f64)) {
        let along = |p: (f64, f64)| p.0 * z.0 + p.1 * z.1;
        let mut best = (0.0, (0.0, 0.0));
        let mut offer = |p: (f64, f64)| {
            let h = along(p);
            if h > best.0 {
                best = (h, p);
            }
        };
        match *shape {
            Shape::Disk { r } => {
                let n = (z.0 * z.0 + z.1 * z.1).sqrt();
                if n > 0.0 {
                    return (r * n, (r * z.0 / n, r * z.1 / n));
                }
            }
            Shape::Arc { from, to, r } => {
                let n = (z.0 * z.0 + z.1 * z.1).sqrt();
                if inside_wedge(from, to, z) && n > 0.0 {
                    return (r * n, (r * z.0 / n, r * z.1 / n));
                }
                offer((r * from.0, r * from.1));
                offer((r * to.0, r * to.1));
            }
            Shape::Points { first, last } | Shape::Polygon { first, last, .. } => {
                for &p in &self.points[first..last] {
                    offer(p);
                }
            }
            Shape::Fan { t, c, fy_max } => {
                let corner = |fy: f64| (t - c * fy * fy / t, fy);
                offer(corner(fy_max));
                offer(corner(-fy_max));
                if z.0 > 0.0 && c > 0.0 {
                    let fy = (z.1 * t / (2.0 * c * z.0)).clamp(-fy_max, fy_max);
                    offer(corner(fy));
                }
            }
        }
        best
    }

    /// The support point of A in direction y (normalised load space), with its allocation.
    fn support(&self, runs: &[(usize, usize)], y: [f64; 3], out: &mut Vertex) {
        let mut gains = [0.0f64; MAX_THRUSTERS];
        out.parts.clear();
        for (k, &(ay, ax)) in self.arms.iter().enumerate() {
            if self.power[k].is_some_and(|(_, s)| !s.is_finite()) {
                // a pool without power: the thruster gives nothing
                out.parts.push((0.0, 0.0, 0.0));
                continue;
            }
            let z = (y[0] + ay * y[2], y[1] + ax * y[2]);
            let (h, p) = self.thruster_support(k, runs[k], z);
            out.parts.push((p.0, p.1, if h > 0.0 { 1.0 } else { 0.0 }));
            gains[k] = h;
        }
        self.fill_pools(&gains, out);
        let mut v = [0.0; 3];
        for (&(fx, fy, _), &(ay, ax)) in out.parts.iter().zip(&self.arms) {
            v[0] += fx;
            v[1] += fy;
            v[2] += ay * fx + ax * fy;
        }
        out.v = v;
    }

    /// Scales each pooled thruster's support point by the utilisation that spends the pool's
    /// power best: maximise sum c_i u_i subject to sum s_i u_i^1.5 <= 1 and u_i <= 1 (s_i the
    /// thruster's rated power over the pool's), whose optimum is u_i = min(1, (q_i / m)^2) with
    /// q_i = c_i / s_i and m the pool's price of power.
    fn fill_pools(&self, gains: &[f64; MAX_THRUSTERS], out: &mut Vertex) {
        for pool in 0..self.pools {
            let mut members = [(0usize, 0.0f64, 0.0f64); MAX_THRUSTERS];
            let mut n = 0;
            let mut demand = 0.0;
            for (k, p) in self.power.iter().enumerate() {
                if let Some((q, s)) = *p
                    && q == pool
                    && k < gains.len()
                    && gains[k] > 0.0
                    && n < members.len()
                {
                    members[n] = (k, gains[k] / s, s);
                    demand += s;
                    n += 1;
                }
            }
            if n == 0 || demand <= 1.0 {
                continue;
            }
            let members = &mut members[..n];
            members.sort_by(|a, b| b.1.total_cmp(&a.1));
            // the cube of the price, compared in cubes: one cube root per pool at the end
            let mut price_cubed = f64::INFINITY;
            let mut spent = 0.0;
            for saturated in 0..n {
                let rest = 1.0 - spent;
                if rest <= 0.0 {
                    break;
                }
                let cubes: f64 = members[saturated..]
                    .iter()
                    .map(|&(_, q, s)| s * q * q * q)
                    .sum();
                let m3 = cubes / rest;
                let cube = |q: f64| q * q * q;
                let fits_above = saturated == 0 || cube(members[saturated - 1].1) >= m3;
                if cube(members[saturated].1) <= m3 && fits_above {
                    price_cubed = m3;
                    break;
                }
                spent += members[saturated].2;
            }
            let price = price_cubed.cbrt();
            for &(k, q, _) in members.iter() {
                let u = if price.is_finite() {
                    (q / price).powi(2).min(1.0)
                } else {
                    0.0
                };
                let part = &mut out.parts[k];
                *part = (part.0 * u, part.1 * u, u);
            }
        }
    }

    /// Casts the ray along `load_dir` (N, N, N m) into the node's A. `None` where the ray runs
    /// along A's boundary through the origin (the reference decides those).
    pub(crate) fn cast(
        &self,
        runs: &[(usize, usize)],
        load_dir: [f64; 3],
        stop: Stop,
    ) -> Option<Cast> {
        if self.arms.len() > MAX_THRUSTERS {
            return None;
        }
        let d = self.normalised(load_dir);
        let size = norm(d);
        if !(size > 0.0 && size.is_finite()) {
            return None;
        }
        let d = [d[0] / size, d[1] / size, d[2] / size];
        let (threshold, floor) = match stop {
            Stop::Converged => (f64::NAN, f64::NAN),
            Stop::Decided { threshold } => (threshold * size, threshold * size),
            Stop::Above { floor } => (f64::NAN, floor * size),
        };
        let found = self.portal(runs, d, (threshold, floor))?;
        Some(Cast {
            lo: found.lo / size,
            hi: found.hi / size,
            parts: found
                .parts
                .into_iter()
                .map(|(fx, fy, u)| (fx * self.scale_force, fy * self.scale_force, u))
                .collect(),
            normal: found.normal,
        })
    }

    /// An upper bound on the largest scale of `load_dir` (N, N, N m) in the runs' set, from
    /// one support plane of normal `normal` (a [`Cast::normal`]): a child node's bound from its
    /// parent's answer, before it is cast. Infinite where the plane does not face the load.
    pub(crate) fn bound(
        &self,
        runs: &[(usize, usize)],
        load_dir: [f64; 3],
        normal: [f64; 3],
    ) -> f64 {
        let facing = dot(normal, self.normalised(load_dir));
        if facing.is_nan() || facing <= 0.0 || self.arms.len() > MAX_THRUSTERS {
            return f64::INFINITY;
        }
        let mut p = self.vertex();
        self.support(runs, normal, &mut p);
        dot(normal, p.v) / facing
    }

    /// A load (N, N, N m) in normalised units.
    fn normalised(&self, load: [f64; 3]) -> [f64; 3] {
        [
            load[0] / self.scale_force,
            load[1] / self.scale_force,
            load[2] / self.scale_moment,
        ]
    }

    fn vertex(&self) -> Vertex {
        Vertex {
            v: [0.0; 3],
            parts: Vec::with_capacity(self.arms.len()),
        }
    }

    /// The cast along the unit direction d in normalised units.
    /// `stops`: the cast ends once lambda is known to be at least the first or under the
    /// second (NaN: never).
    fn portal(&self, runs: &[(usize, usize)], d: [f64; 3], stops: (f64, f64)) -> Option<Cast> {
        let zero = |hi: f64, normal: [f64; 3]| Cast {
            lo: 0.0,
            hi,
            parts: vec![(0.0, 0.0, 0.0); self.arms.len()],
            normal,
        };
        let mut v1 = self.vertex();
        self.support(runs, d, &mut v1);
        let h = dot(v1.v, d);
        if h <= TINY {
            // A lies behind the plane through the origin normal to d
            return Some(zero(h.max(0.0), d));
        }
        let mut n = cross(v1.v, d);
        if norm(n) <= 1e-12 * norm(v1.v) {
            // the support point in d lies on the ray: the answer, met by the support plane
            return Some(Cast {
                lo: h,
                hi: h,
                parts: v1.parts,
                normal: d,
            });
        }
        let mut v2 = self.vertex();
        self.support(runs, n, &mut v2);
        if dot(v2.v, n) <= TINY * norm(n) {
            return None;
        }
        n = cross(v1.v, v2.v);
        if dot(n, d) < 0.0 {
            std::mem::swap(&mut v1, &mut v2);
            n = [-n[0], -n[1], -n[2]];
        }
        if dot(n, d) <= TINY * norm(n) {
            return None;
        }
        let mut v3 = self.vertex();
        let mut found = false;
        for _ in 0..MAX_STEPS {
            self.support(runs, n, &mut v3);
            let size = norm(n);
            let h = dot(v3.v, n);
            if h <= TINY * size {
                // A lies (almost) behind a plane through the origin that d points out of: the
                // plane bounds lambda by h / (n . d), an answer only where that is about 0
                let hi = h.max(0.0) / dot(n, d);
                return (hi <= TINY).then(|| zero(hi, n));
            }
            if det(v3.v, v1.v, d) < 0.0 {
                std::mem::swap(&mut v2, &mut v3);
            } else if det(v2.v, v3.v, d) < 0.0 {
                std::mem::swap(&mut v1, &mut v3);
            } else {
                found = true;
                break;
            }
            n = cross(v1.v, v2.v);
            if dot(n, d) <= TINY * norm(n) {
                return None;
            }
        }
        if !found {
            return None;
        }
        self.refine(runs, d, stops, [v1, v2, v3])
    }

    /// Refines a portal (v1, v2, v3 counter-clockwise seen from outside, pierced by the ray).
    fn refine(
        &self,
        runs: &[(usize, usize)],
        d: [f64; 3],
        (threshold, floor): (f64, f64),
        portal: [Vertex; 3],
    ) -> Option<Cast> {
        let [mut v1, mut v2, mut v3] = portal;
        let mut p = self.vertex();
        let mut hi = f64::INFINITY;
        let mut best_normal = d;
        for _ in 0..MAX_STEPS {
            let n = cross(sub(v2.v, v1.v), sub(v3.v, v1.v));
            let nd = dot(n, d);
            // (a NaN normal fails this too)
            if nd.partial_cmp(&(TINY * norm(n))) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            let lo = dot(n, v1.v) / nd;
            self.support(runs, n, &mut p);
            let bound = dot(n, p.v) / nd;
            if bound < hi {
                hi = bound;
                best_normal = n;
            }
            let done = hi - lo <= GAP * hi.max(TINY) || lo >= threshold || hi < floor;
            if done {
                return Some(Cast {
                    lo: lo.min(hi),
                    hi,
                    parts: blend(&v1, &v2, &v3, d),
                    normal: best_normal,
                });
            }
            let a1 = det(p.v, v1.v, d);
            let a2 = det(p.v, v2.v, d);
            let a3 = det(p.v, v3.v, d);
            if a1 >= 0.0 && a2 <= 0.0 {
                std::mem::swap(&mut v3, &mut p);
            } else if a2 >= 0.0 && a3 <= 0.0 {
                std::mem::swap(&mut v1, &mut p);
            } else {
                std::mem::swap(&mut v2, &mut p);
            }
        }
        None
    }
}

/// Whether direction z lies in the wedge between the unit vectors `from` and `to` (counter-
/// clockwise, at most 180 deg apart): cross(from, z) >= 0 and cross(z, to) >= 0.
fn inside_wedge(from: (f64, f64), to: (f64, f64), z: (f64, f64)) -> bool {
    from.0 * z.1 - from.1 * z.0 >= 0.0 && z.0 * to.1 - z.1 * to.0 >= 0.0
}

/// The allocation of the point where the ray pierces the triangle (v1, v2, v3): the convex
/// combination of the vertices' allocations with the point's barycentric weights.
fn blend(v1: &Vertex, v2: &Vertex, v3: &Vertex, d: [f64; 3]) -> Vec<(f64, f64, f64)> {
    let alpha = [
        det(d, v2.v, v3.v).max(0.0),
        det(v1.v, d, v3.v).max(0.0),
        det(v1.v, v2.v, d).max(0.0),
    ];
    let sum: f64 = alpha.iter().sum();
    let w = if sum > 0.0 {
        alpha.map(|a| a / sum)
    } else {
        [1.0 / 3.0; 3]
    };
    v1.parts
        .iter()
        .zip(&v2.parts)
        .zip(&v3.parts)
        .map(|((a, b), c)| {
            (
                w[0] * a.0 + w[1] * b.0 + w[2] * c.0,
                w[0] * a.1 + w[1] * b.1 + w[2] * c.1,
                w[0] * a.2 + w[1] * b.2 + w[2] * c.2,
            )
        })
        .collect()
}

fn compile(piece: &Piece, scale: f64, points: &mut Vec<(f64, f64)>) -> Shape {
    let at = |a: f64, r: f64| {
        let (x, y) = dir(a);
        (x * r / scale, y * r / scale)
    };
    match *piece {
        Piece::Disk { radius } => Shape::Disk { r: radius / scale },
        Piece::Arc { from, to, radius } => Shape::Arc {
            from: dir(from),
            to: dir(to),
            r: radius / scale,
        },
        Piece::Polygon { ref xy, .. } => {
            let first = points.len();
            points.extend(xy.iter().map(|&(x, y)| (x / scale, y / scale)));
            let (from, to) = piece.span();
            Shape::Polygon {
                first,
                last: points.len(),
                reach: piece.reach() / scale,
                from: dir(from),
                to: dir(to),
            }
        }
        Piece::Segment { axis, lo, hi } => {
            let first = points.len();
            points.push(at(axis, hi));
            points.push(at(axis, lo));
            Shape::Points {
                first,
                last: points.len(),
            }
        }
        Piece::RudderFan { t_max, c, tan_max } => {
            let t = t_max / scale;
            // where the parabola F_x = t - c F_y^2 / t meets |F_y| = tan_max F_x
            let fy_max = if c * tan_max > 1e-12 {
                let k = c * tan_max / t;
                (-1.0 + (1.0 + 4.0 * k * t * tan_max).sqrt()) / (2.0 * k)
            } else {
                t * tan_max
            };
            Shape::Fan { t, c, fy_max }
        }
    }
}
