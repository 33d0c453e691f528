//! Thrust allocation with forbidden sectors, direction-dependent thrust losses and power limits,
//! still exact: the seed paper's eq. (19)-(22) allocator generalised for DNV-ST-0111
//! ([3.1.11]: "the effect of forbidden zones must be included"; [3.1.12]: power per redundancy
//! group).
//!
//! An azimuth whose thrust may not point into a sector, or whose thrust is cut in some directions
//! (skeg interaction, flushing a dead thruster), has a non-convex set of attainable forces. That
//! set is described here as a union of convex *pieces* in the thruster's force plane:
//! - `Disk`: the whole disk |F| <= r (no sector, no loss);
//! - `Arc`: a wedge of at most 180 deg of a disk of radius r;
//! - `Chord`: the triangle (0, r_a e(a), r_b e(b)), a wedge whose boundary is the straight line
//!   between the two edge points. A loss interpolated linearly in Cartesian coordinates (DNV's dead
//!   flushing) is exactly such a triangle; a loss interpolated linearly in angle (the 2021 skeg
//!   factor) is a curve, convex in polar form (r'' = 0), approximated by chords from the inside:
//!   the approximation never promises thrust the thruster lacks, and its error falls with the
//!   square of the chord angle (`shared/tests/sector_allocation.rs` measures it);
//! - `Segment`: a tunnel or shaft-line thruster, thrust along a fixed axis in [lo, hi];
//! - `RudderFan`: a propeller ahead with a rudder behind it ([3.1.10]): with the rudder at alpha,
//!   F = T (1 - Cx alpha^2, Cy alpha); the propeller thrust that gives F is
//!   T(F) = (F_x + sqrt(F_x^2 + 4 (Cx/Cy^2) F_y^2)) / 2, a convex function (a norm plus a linear
//!   term), so T(F) <= T_max with |alpha| <= alpha_max is a convex piece, exact.
//!
//! Each thruster also has a utilisation u (the gross thrust it works at, over its maximum: u = the
//! piece's gauge of F) and, when a switchboard feeds it, a power p >= u^1.5 (P = P_B (T/T_nom)^1.5,
//! the part-load reading of docs/model.md), which is two rotated second-order cones
//! (u^2 <= s p, s^2 <= u). The power of a pool (switchboards joined by closed bus-ties) is at most
//! what it has for thrusters.
//!
//! The exact optimum over the union is found by branch and bound: each node gives every thruster a
//! contiguous run of its pieces and replaces that run by a convex *outer* approximation (the
//! run's wedge, or for runs wider than 180 deg the disk cut by the chord across the gap, with the
//! largest radius of the run). The root's relaxation holds every thruster's whole set; a node's
//! optimum that lies in the true set of every thruster is the node's exact optimum; otherwise the
//! most violated thruster's run is split in two. Runs of one piece are exact, so the search ends,
//! and since every relaxation is an outer bound, the best node found is the global optimum over
//! the union (to the solver's tolerance). With no sector, no loss and no power limit the root is
//! exact and this is one cone program, the same as `allocation.rs`.

use std::collections::BinaryHeap;
use std::f64::consts::{PI, TAU};

use clarabel::solver::{
    DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT, SolverStatus, SupportedConeT,
    ZeroConeT,
};

use crate::allocation::{csc, solver_settings};

/// One convex piece of a thruster's attainable force set (N, angles rad in the body frame, the
/// thrust angle atan2(F_y, F_x)).
#[derive(Debug, Clone, Copy, PartialEq)]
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
    /// Triangle (0, radius_from e(from), radius_to e(to)), to - from < pi.
    Chord {
        from: f64,
        to: f64,
        radius_from: f64,
        radius_to: f64,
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

/// One thruster's share of a solution.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Share {
    /// body-frame force, N
    pub fx: f64,
    pub fy: f64,
    /// gross thrust over its maximum in the direction used (0 to 1)
    pub utilisation: f64,
    /// kW (0 without a power model)
    pub power_kw: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// largest load scale (capability) or the objective (allocation)
    pub value: f64,
    pub shares: Vec<Share>,
    /// cone programs solved (branch-and-bound nodes)
    pub nodes: usize,
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SectorError {
    #[error("the thrusters cannot produce every combination of surge, sway and yaw")]
    Underactuated,
    #[error("load component {index} is not a finite number ({value})")]
    NonFinite { index: usize, value: f64 },
    #[error("the cone solver failed: {0}")]
    Solver(String),
}

/// Feasibility tolerance on utilisation and power (relative).
const TOLERANCE: f64 = 1e-7;
/// Most nodes one search may open before it reports failure (a guard, never reached in practice:
/// the tree has at most prod(2 pieces) leaves).
const MAX_NODES: usize = 20_000;

fn dir(angle: f64) -> (f64, f64) {
    let (s, c) = angle.sin_cos();
    (c, s)
}

/// Unit normal n with n . (r_a e(a)) = n . (r_b e(b)) = 1: the chord's gauge is n . F.
fn chord_normal(a: f64, ra: f64, b: f64, rb: f64) -> (f64, f64) {
    let (p, q) = (dir(a), dir(b));
    let (p, q) = ((p.0 * ra, p.1 * ra), (q.0 * rb, q.1 * rb));
    let det = p.0 * q.1 - p.1 * q.0;
    ((q.1 - p.1) / det, (p.0 - q.0) / det)
}

/// Whether angle `theta` lies in [from, to] (mod 2 pi), with a small tolerance.
fn in_wedge(theta: f64, from: f64, to: f64) -> bool {
    let width = to - from;
    let offset = (theta - from).rem_euclid(TAU);
    offset <= width + 1e-9 || offset >= TAU - 1e-9
}

impl Piece {
    /// Angular extent [from, to] of the piece (to >= from).
    fn span(&self) -> (f64, f64) {
        match *self {
            Piece::Disk { .. } => (0.0, TAU),
            Piece::Arc { from, to, .. } | Piece::Chord { from, to, .. } => (from, to),
            Piece::Segment { axis, .. } => (axis, axis),
            Piece::RudderFan { tan_max, .. } => (-tan_max.atan(), tan_max.atan()),
        }
    }

    /// Largest force magnitude in the piece, N.
    pub fn reach(&self) -> f64 {
        match *self {
            Piece::Disk { radius } | Piece::Arc { radius, .. } => radius,
            Piece::Chord {
                radius_from,
                radius_to,
                ..
            } => radius_from.max(radius_to),
            Piece::Segment { lo, hi, .. } => hi.max(-lo),
            Piece::RudderFan { t_max, .. } => t_max,
        }
    }

    /// The piece's gauge of force f (the utilisation that gives it), or `None` outside its
    /// wedge (or off its axis).
    pub fn gauge(&self, f: (f64, f64)) -> Option<f64> {
        let norm = f.0.hypot(f.1);
        let scale = self.reach().max(f64::MIN_POSITIVE);
        if norm <= 1e-12 * scale {
            return Some(0.0);
        }
        let theta = f.1.atan2(f.0);
        match *self {
            Piece::Disk { radius } => Some(norm / radius),
            Piece::Arc { from, to, radius } => in_wedge(theta, from, to).then_some(norm / radius),
            Piece::Chord {
                from,
                to,
                radius_from,
                radius_to,
            } => in_wedge(theta, from, to).then(|| {
                let n = chord_normal(from, radius_from, to, radius_to);
                n.0 * f.0 + n.1 * f.1
            }),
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

impl ThrusterSet {
    fn is_planar(&self) -> bool {
        !matches!(self.pieces.as_slice(), [Piece::Segment { .. }])
    }

    /// The true utilisation of force f: the smallest gauge over the pieces that hold it.
    pub fn utilisation(&self, f: (f64, f64)) -> Option<f64> {
        self.pieces
            .iter()
            .filter_map(|p| p.gauge(f))
            .min_by(f64::total_cmp)
    }

    fn reach(&self) -> f64 {
        self.pieces.iter().map(Piece::reach).fold(0.0, f64::max)
    }
}

/// A run of pieces [first, last) of one thruster.
type Run = (usize, usize);

#[derive(Debug, Clone)]
struct Node {
    bound: f64,
    runs: Vec<Run>,
}

impl PartialEq for Node {
    fn eq(&self, other: &Self) -> bool {
        self.bound == other.bound
    }
}
impl Eq for Node {}
impl PartialOrd for Node {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Node {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.bound.total_cmp(&other.bound)
    }
}

/// What the program optimises.
#[derive(Debug, Clone, Copy)]
enum Goal {
    /// maximise lambda with B f + lambda L = 0
    Capability([f64; 3]),
    /// minimise sum w |f|^2 with B f = tau
    Allocate([f64; 3]),
}

/// Variable layout of one node's program.
struct Program {
    scale_force: f64,
    scale_moment: f64,
    /// first variable of each thruster: (f..., u, [p, s])
    offsets: Vec<usize>,
    n: usize,
    rows: Vec<Vec<f64>>,
    b: Vec<f64>,
    zero: usize,
    nonneg: Vec<(Vec<(usize, f64)>, f64)>,
    socs: Vec<[(Vec<(usize, f64)>, f64); 3]>,
}

impl Configuration {
    fn scales(&self) -> (f64, f64) {
        let force = self
            .thrusters
            .iter()
            .map(ThrusterSet::reach)
            .fold(0.0, f64::max);
        let arm = self
            .thrusters
            .iter()
            .map(|t| t.x.abs().max(t.y.abs()))
            .fold(0.0, f64::max);
        (force, force * arm)
    }

    /// The largest lambda >= 0 such that the thrusters balance lambda * load (N, N, N m), the
    /// capability question of DNV-ST-0111 Level 1 ([3.1.2.2]: the load already carries the dynamic
    /// factor). `None` when the load is zero or can be balanced at any scale.
    pub fn max_load_scale(&self, load: [f64; 3]) -> Result<Option<Solution>, SectorError> {
        check_finite(load)?;
        if load.iter().all(|&v| v == 0.0) {
            return Ok(None);
        }
        self.search(Goal::Capability(load))
    }

    /// The least-effort allocation (eq. 20: minimise sum w_i |f_i|^2) that delivers tau exactly;
    /// `None` when no allocation of the sets delivers it.
    pub fn allocate(&self, tau: [f64; 3]) -> Result<Option<Solution>, SectorError> {
        check_finite(tau)?;
        self.search(Goal::Allocate(tau))
    }

    fn search(&self, goal: Goal) -> Result<Option<Solution>, SectorError> {
        let (sf, sm) = self.scales();
        if !(sf > 0.0 && sm > 0.0) {
            return Err(SectorError::Underactuated);
        }
        let root = Node {
            bound: f64::INFINITY,
            runs: self.thrusters.iter().map(|t| (0, t.pieces.len())).collect(),
        };
        let mut open = BinaryHeap::from([root]);
        let mut best: Option<Solution> = None;
        let mut nodes = 0;
        while let Some(node) = open.pop() {
            if best.as_ref().is_some_and(|b| node.bound <= b.value + 1e-9 * b.value.abs().max(1.0)) {
                break;
            }
            if nodes >= MAX_NODES {
                return Err(SectorError::Solver(format!("more than {MAX_NODES} nodes")));
            }
            nodes += 1;
            let Some((value, shares)) = self.solve_node(goal, &node.runs)? else {
                continue;
            };
            if best.as_ref().is_some_and(|b| value <= b.value) {
                continue;
            }
            match self.violation(&node.runs, &shares) {
                None => {
                    best = Some(Solution {
                        value,
                        shares: self.true_shares(&shares),
                        nodes,
                    })
                }
                Some(k) => {
                    let (first, last) = node.runs[k];
                    let mid = first + (last - first) / 2;
                    for run in [(first, mid), (mid, last)] {
                        let mut runs = node.runs.clone();
                        runs[k] = run;
                        open.push(Node { bound: value, runs });
                    }
                }
            }
        }
        Ok(best.map(|mut b| {
            b.nodes = nodes;
            if let Goal::Allocate(_) = goal {
                b.value = -b.value;
            }
            b
        }))
    }

    /// The thruster whose relaxed share is farthest outside its true set (and can be split), or
    /// `None` when every share is attainable and the pools' power holds.
    fn violation(&self, runs: &[Run], shares: &[Share]) -> Option<usize> {
        let mut worst: Option<(f64, usize)> = None;
        let mut consider = |excess: f64, k: usize| {
            let (first, last) = runs[k];
            if last - first > 1 && excess > TOLERANCE && worst.is_none_or(|(w, _)| excess > w) {
                worst = Some((excess, k));
            }
        };
        let mut pool_kw = vec![0.0; self.pool_kw.len()];
        for (k, (t, s)) in self.thrusters.iter().zip(shares).enumerate() {
            let g = t.utilisation((s.fx, s.fy)).unwrap_or(f64::INFINITY);
            consider(g - 1.0, k);
            consider(g - s.utilisation, k);
            if let Some(p) = t.power {
                pool_kw[p.pool] += p.rated_kw * g.min(1.0).powf(1.5);
            }
        }
        let infeasible = worst.is_some()
            || pool_kw
                .iter()
                .zip(&self.pool_kw)
                .any(|(used, have)| *used > have * (1.0 + TOLERANCE));
        if !infeasible {
            return None;
        }
        worst.map(|(_, k)| k)
    }

    fn true_shares(&self, shares: &[Share]) -> Vec<Share> {
        self.thrusters
            .iter()
            .zip(shares)
            .map(|(t, s)| {
                let u = t.utilisation((s.fx, s.fy)).unwrap_or(s.utilisation).min(1.0);
                Share {
                    utilisation: u,
                    power_kw: t.power.map_or(0.0, |p| p.rated_kw * u.powf(1.5)),
                    ..*s
                }
            })
            .collect()
    }

    /// Solves one node's convex program: `None` when infeasible.
    fn solve_node(&self, goal: Goal, runs: &[Run]) -> Result<Option<(f64, Vec<Share>)>, SectorError> {
        let prog = self.build(goal, runs);
        let (p, q) = prog.objective(self, goal);
        let (a, b, cones) = prog.matrices();
        let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, solver_settings())
            .map_err(|e| SectorError::Solver(format!("{e:?}")))?;
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                return Ok(None);
            }
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
                return Ok(match goal {
                    Goal::Capability(_) => Some((f64::INFINITY, prog.shares(self, &solver.solution.x))),
                    Goal::Allocate(_) => None,
                });
            }
            other => return Err(SectorError::Solver(format!("{other:?}"))),
        }
        let x = &solver.solution.x;
        let value = match goal {
            Goal::Capability(_) => x[prog.n - 1],
            Goal::Allocate(_) => -solver.solution.obj_val * prog.scale_force * prog.scale_force,
        };
        Ok(Some((value, prog.shares(self, x))))
    }

    fn build(&self, goal: Goal, runs: &[Run]) -> Program {
        let (scale_force, scale_moment) = self.scales();
        let mut offsets = vec![];
        let mut n = 0;
        for t in &self.thrusters {
            offsets.push(n);
            n += if t.is_planar() { 3 } else { 2 };
            if t.power.is_some() {
                n += 2;
            }
        }
        if let Goal::Capability(_) = goal {
            n += 1; // lambda
        }
        let mut prog = Program {
            scale_force,
            scale_moment,
            offsets,
            n,
            rows: vec![],
            b: vec![],
            zero: 3,
            nonneg: vec![],
            socs: vec![],
        };
        prog.balance(self, goal);
        for (k, t) in self.thrusters.iter().enumerate() {
            prog.thruster(t, k, runs[k]);
        }
        prog.pools(self);
        prog
    }
}

fn check_finite(v: [f64; 3]) -> Result<(), SectorError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(SectorError::NonFinite {
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}

impl Program {
    /// Index of thruster k's force variables (1 or 2), its utilisation and power variables.
    fn vars(&self, t: &ThrusterSet, k: usize) -> (usize, usize, Option<(usize, usize)>) {
        let o = self.offsets[k];
        let width = if t.is_planar() { 2 } else { 1 };
        let u = o + width;
        (o, u, t.power.map(|_| (u + 1, u + 2)))
    }

    /// The three balance rows B f + lambda L = 0 (or B f = tau), normalised.
    fn balance(&mut self, config: &Configuration, goal: Goal) {
        let mut rows = vec![vec![0.0; self.n]; 3];
        let scale = [1.0, 1.0, self.scale_moment / self.scale_force];
        for (k, t) in config.thrusters.iter().enumerate() {
            let (o, _, _) = self.vars(t, k);
            let arm = |fx: f64, fy: f64| t.x * fy - t.y * fx;
            if t.is_planar() {
                rows[0][o] = 1.0;
                rows[1][o + 1] = 1.0;
                rows[2][o] = arm(1.0, 0.0) / scale[2];
                rows[2][o + 1] = arm(0.0, 1.0) / scale[2];
            } else if let [Piece::Segment { axis, .. }] = t.pieces.as_slice() {
                let (ex, ey) = dir(*axis);
                rows[0][o] = ex;
                rows[1][o] = ey;
                rows[2][o] = arm(ex, ey) / scale[2];
            }
        }
        let normalised = |v: [f64; 3]| {
            [
                v[0] / self.scale_force,
                v[1] / self.scale_force,
                v[2] / self.scale_moment,
            ]
        };
        let target = match goal {
            Goal::Capability(load) => {
                for (row, value) in rows.iter_mut().zip(normalised(load)) {
                    row[self.n - 1] = value;
                }
                [0.0; 3]
            }
            Goal::Allocate(tau) => normalised(tau),
        };
        self.rows.extend(rows);
        self.b.extend(target);
    }

    fn le(&mut self, terms: Vec<(usize, f64)>, rhs: f64) {
        self.nonneg.push((terms, rhs));
    }

    /// The constraints of thruster k restricted to its run of pieces (exact for one piece, the
    /// convex outer approximation otherwise).
    fn thruster(&mut self, t: &ThrusterSet, k: usize, run: Run) {
        let (o, u, power) = self.vars(t, k);
        let s = self.scale_force;
        self.le(vec![(u, 1.0)], 1.0);
        let pieces = &t.pieces[run.0..run.1];
        match pieces {
            [Piece::Segment { axis: _, lo, hi }] => {
                // t <= hi u, -t <= -lo u
                if *hi > 0.0 {
                    self.le(vec![(o, 1.0), (u, -hi / s)], 0.0);
                } else {
                    self.le(vec![(o, 1.0)], 0.0);
                }
                if *lo < 0.0 {
                    self.le(vec![(o, -1.0), (u, lo / s)], 0.0);
                } else {
                    self.le(vec![(o, -1.0)], 0.0);
                }
            }
            [piece] => self.exact_piece(piece, o, u),
            _ => self.relaxed_run(pieces, o, u),
        }
        if let Some((p, aux)) = power {
            // u^2 <= aux p and aux^2 <= u: u^1.5 <= p
            self.socs.push([
                (vec![(aux, -1.0), (p, -1.0)], 0.0),
                (vec![(u, -2.0)], 0.0),
                (vec![(aux, -1.0), (p, 1.0)], 0.0),
            ]);
            self.socs.push([
                (vec![(u, -1.0)], 1.0),
                (vec![(aux, -2.0)], 0.0),
                (vec![(u, -1.0)], -1.0),
            ]);
        }
    }

    /// |F| <= r u as a second-order cone (r in N).
    fn disk(&mut self, o: usize, u: usize, r: f64) {
        self.socs.push([
            (vec![(u, -r / self.scale_force)], 0.0),
            (vec![(o, -1.0)], 0.0),
            (vec![(o + 1, -1.0)], 0.0),
        ]);
    }

    /// F in the wedge [from, to] (to - from <= pi): cross(e(from), F) >= 0, cross(F, e(to)) >= 0.
    fn wedge(&mut self, o: usize, from: f64, to: f64) {
        let (a, b) = (dir(from), dir(to));
        // -(a.x F_y - a.y F_x) <= 0
        self.le(vec![(o, a.1), (o + 1, -a.0)], 0.0);
        // -(F_x b.y - F_y b.x) <= 0
        self.le(vec![(o, -b.1), (o + 1, b.0)], 0.0);
    }

    fn exact_piece(&mut self, piece: &Piece, o: usize, u: usize) {
        let s = self.scale_force;
        match *piece {
            Piece::Disk { radius } => self.disk(o, u, radius),
            Piece::Arc { from, to, radius } => {
                self.wedge(o, from, to);
                self.disk(o, u, radius);
            }
            Piece::Chord {
                from,
                to,
                radius_from,
                radius_to,
            } => {
                self.wedge(o, from, to);
                let nrm = chord_normal(from, radius_from / s, to, radius_to / s);
                self.le(vec![(o, nrm.0), (o + 1, nrm.1), (u, -1.0)], 0.0);
            }
            Piece::RudderFan { t_max, c, tan_max } => {
                // |F_y| <= tan_max F_x
                self.le(vec![(o + 1, 1.0), (o, -tan_max)], 0.0);
                self.le(vec![(o + 1, -1.0), (o, -tan_max)], 0.0);
                // ||(F_x, 2 sqrt(c) F_y)|| <= 2 t_max u - F_x
                self.socs.push([
                    (vec![(u, -2.0 * t_max / s), (o, 1.0)], 0.0),
                    (vec![(o, -1.0)], 0.0),
                    (vec![(o + 1, -2.0 * c.sqrt())], 0.0),
                ]);
            }
            Piece::Segment { .. } => {}
        }
    }

    /// Outer approximation of a run of several pieces: the disk of the largest reach, cut to the
    /// run's wedge (runs up to 180 deg) or by the chord across its gap (wider runs).
    fn relaxed_run(&mut self, pieces: &[Piece], o: usize, u: usize) {
        let reach = pieces.iter().map(Piece::reach).fold(0.0, f64::max);
        self.disk(o, u, reach);
        let from = pieces.iter().map(|p| p.span().0).fold(f64::INFINITY, f64::min);
        let to = pieces.iter().map(|p| p.span().1).fold(f64::NEG_INFINITY, f64::max);
        let width = to - from;
        if width >= TAU - 1e-12 {
            return;
        }
        if width <= PI {
            self.wedge(o, from, to);
        } else {
            // the gap (to, from + 2 pi) is narrower than pi: F . m <= R cos(gap / 2)
            let gap = TAU - width;
            let m = dir(to + gap / 2.0);
            let limit = reach / self.scale_force * (gap / 2.0).cos();
            self.le(vec![(o, m.0), (o + 1, m.1)], limit);
        }
    }

    fn pools(&mut self, config: &Configuration) {
        for (pool, &kw) in config.pool_kw.iter().enumerate() {
            let mut terms = vec![];
            for (k, t) in config.thrusters.iter().enumerate() {
                if let (Some(use_), (_, _, Some((p, _)))) = (t.power, self.vars(t, k)) {
                    if use_.pool == pool {
                        terms.push((p, use_.rated_kw / kw.max(f64::MIN_POSITIVE)));
                    }
                }
            }
            if !terms.is_empty() {
                self.le(terms, 1.0);
            }
        }
    }

    fn objective(
        &self,
        config: &Configuration,
        goal: Goal,
    ) -> (clarabel::algebra::CscMatrix<f64>, Vec<f64>) {
        let n = self.n;
        let mut q = vec![0.0; n];
        let mut diagonal = vec![0.0; n];
        match goal {
            Goal::Capability(_) => q[n - 1] = -1.0,
            Goal::Allocate(_) => {
                for (k, t) in config.thrusters.iter().enumerate() {
                    let (o, _, _) = self.vars(t, k);
                    let width = if t.is_planar() { 2 } else { 1 };
                    for d in diagonal.iter_mut().skip(o).take(width) {
                        *d = 2.0 * t.weight;
                    }
                }
            }
        }
        let rows: Vec<Vec<f64>> = (0..n)
            .map(|r| (0..n).map(|c| if r == c { diagonal[r] } else { 0.0 }).collect())
            .collect();
        (csc(&rows, n), q)
    }

    fn matrices(
        &self,
    ) -> (
        clarabel::algebra::CscMatrix<f64>,
        Vec<f64>,
        Vec<SupportedConeT<f64>>,
    ) {
        let mut rows = self.rows.clone();
        let mut b = self.b.clone();
        let dense = |terms: &[(usize, f64)]| {
            let mut row = vec![0.0; self.n];
            for &(i, v) in terms {
                row[i] += v;
            }
            row
        };
        for (terms, rhs) in &self.nonneg {
            rows.push(dense(terms));
            b.push(*rhs);
        }
        for cone in &self.socs {
            for (terms, rhs) in cone {
                rows.push(dense(terms));
                b.push(*rhs);
            }
        }
        let mut cones = vec![ZeroConeT(self.zero)];
        if !self.nonneg.is_empty() {
            cones.push(NonnegativeConeT(self.nonneg.len()));
        }
        cones.extend(self.socs.iter().map(|_| SecondOrderConeT(3)));
        (csc(&rows, self.n), b, cones)
    }

    fn shares(&self, config: &Configuration, x: &[f64]) -> Vec<Share> {
        config
            .thrusters
            .iter()
            .enumerate()
            .map(|(k, t)| {
                let (o, u, _) = self.vars(t, k);
                let (fx, fy) = match t.pieces.as_slice() {
                    [Piece::Segment { axis, .. }] => {
                        let (ex, ey) = dir(*axis);
                        (x[o] * ex, x[o] * ey)
                    }
                    _ => (x[o], x[o + 1]),
                };
                Share {
                    fx: fx * self.scale_force,
                    fy: fy * self.scale_force,
                    utilisation: x[u],
                    power_kw: 0.0,
                }
            })
            .collect()
    }
}
