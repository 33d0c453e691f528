//! The time domain's thrust allocator over DNV-ST-0111 Level 1's thrust sets: the forbidden
//! sectors, the direction-dependent loss factors and the power pools of `sector_allocation`
//! (DNV-ST-0111 [3.1.11]-[3.1.12]; [6.1.10.3] asks the Level 3 model for the same losses), solved
//! at the DP loop's rate.
//!
//! The program is `sector_allocation`'s relaxed one (eq. 20 plus `allocation.rs`'s heavy slack
//! weights on B f + s = tau, so that beyond capability the heading is kept first). Branch and
//! bound over the pieces costs a few hundred microseconds, far too much for every step of a 3 h
//! run at 5 Hz, so each step instead:
//! 1. keeps every thruster in the convex piece it used last (its *leaf*) and the constraints that
//!    were active (radius, wedge edges, chords, axis bounds, pool power), and solves the KKT
//!    conditions of that equality-constrained problem by Newton's method from the last forces;
//! 2. drops a constraint whose multiplier turns negative, adds the most violated one, and moves a
//!    thruster that presses on the edge it shares with a neighbouring piece into that piece,
//!    until the KKT conditions hold: then the forces are the optimum over the leaves (the leaf
//!    problem is convex);
//! 3. runs the global branch and bound (`Configuration::allocate_nearest`) at the start, when
//!    step 2 does not settle, and every `global_every` steps, and adopts its leaves when they
//!    are better by more than `SWITCH_MARGIN`: so a thruster crosses a forbidden sector only
//!    when that is clearly worth it, not back and forth with each gust.
//!
//! Forces are normalised as in `sector_allocation` (by the largest reach; moments by that times
//! the largest arm).

use std::f64::consts::{PI, TAU};

use nalgebra::{DMatrix, DVector};

use crate::allocation::paper::{Allocation, Method, SLACK_WEIGHT, ThrusterSetpoint};
use crate::allocation::sector::{Configuration, Piece, SectorError, chord_normal, dir};

/// Newton iterations per active set.
const MAX_NEWTON: usize = 25;
/// Changes of the active set or of a leaf per step before the global search takes over.
const MAX_CHANGES: usize = 24;
/// Constraint violation (normalised) that makes an inactive constraint active.
const VIOLATION: f64 = 1e-9;
/// Relative objective gain for which a periodic global check changes the leaves.
pub const SWITCH_MARGIN: f64 = 1e-3;
/// Steps before a jump across a forbidden sector that did not pay is tried again.
const JUMP_COOLDOWN_STEPS: usize = 10;
/// Steps between global searches while the demand is beyond what the leaves deliver.
const SATURATED_CHECK_STEPS: usize = 25;
/// Demand error (normalised) beyond which the allocation counts as saturated.
const SATURATED: f64 = 1e-3;

/// Below this utilisation the power law u^1.5 is replaced by the cubic with the same value and
/// slope at it and zero slope at rest: u^1.5's unbounded curvature at 0 sends Newton's method
/// from t to -t for ever. It draws at most 4e-5 of the rated power less than u^1.5 does.
const POWER_LAW_BLEND: f64 = 0.01;

/// P / P_B at utilisation u (DNV-ST-0111's part-load law u^1.5, `sector_allocation.rs`), with
/// its first and second derivatives.
fn power_law(u: f64) -> (f64, f64, f64) {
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
struct Side {
    continued: Option<usize>,
    beyond: Option<usize>,
}

#[derive(Debug, Clone, Copy, Default)]
struct Sides {
    from: Side,
    to: Side,
}

impl Sides {
    fn of(&self, edge: Edge) -> Side {
        match edge {
            Edge::From => self.from,
            Edge::To => self.to,
            Edge::None => Side::default(),
        }
    }
}

/// The sides of every piece of one thruster.
fn sides(pieces: &[Piece]) -> Vec<Sides> {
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
fn triangles(piece: &Piece) -> Vec<Piece> {
    match piece {
        Piece::Polygon { points } if points.len() > 2 => points
            .windows(2)
            .map(|w| Piece::Polygon { points: w.to_vec() })
            .collect(),
        other => vec![other.clone()],
    }
}

/// One constraint of a thruster's leaf on its normalised force variables.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Bound {
    /// (|f|^2 - r^2) / 2 <= 0
    Radius(f64),
    /// n . f <= c; `edge` tells a wedge's side (`From` or `To`), which a neighbouring piece may
    /// continue
    Linear { n: (f64, f64), c: f64, edge: Edge },
    /// the propeller thrust behind a rudder, (F_x + sqrt(F_x^2 + 4 c F_y^2)) / 2 <= t_max
    /// (`sector_allocation.rs`: `Piece::RudderFan`)
    RudderThrust { c: f64, t_max: f64 },
    /// n . f = 0: a planar thruster's force along one axis (a shaft line astern); always active
    Across { n: (f64, f64) },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Edge {
    None,
    From,
    To,
}

/// How a leaf measures utilisation (for the power it draws, P_B u^1.5).
#[derive(Debug, Clone, PartialEq)]
enum Gauge {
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
fn rudder_thrust(c: f64, f: (f64, f64)) -> (f64, [f64; 2], [[f64; 2]; 2]) {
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
struct Leaf {
    bounds: Vec<Bound>,
    gauge: Gauge,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Constraint {
    /// thruster k's bound j
    Bound(usize, usize),
    Pool(usize),
}

/// A tracking state to return to when a trial (a jump, a global search) does not pay.
struct Tracked {
    forces: Vec<f64>,
    leaf: Vec<usize>,
    leaves: Vec<Leaf>,
    active: Vec<Constraint>,
}

pub struct TrackingAllocator {
    config: Configuration,
    /// each thruster's pieces with every polygon cut into its chords' triangles, so that a leaf's
    /// utilisation is smooth (one chord's n . f): the pool power of a polygon's max over chords
    /// has kinks at the vertices, where the optimum likes to sit and Newton's method stalls
    pieces: Vec<Vec<Piece>>,
    /// per thruster and piece, what lies past each side
    next: Vec<Vec<Sides>>,
    /// each set's largest gross thrust, N (the plant's): thrust command = utilisation x this
    max_thrust: Vec<f64>,
    force_scale: f64,
    arm: f64,
    /// first variable and width (1 or 2) per thruster
    slots: Vec<(usize, usize)>,
    n: usize,
    /// 3 x n, normalised
    b: DMatrix<f64>,
    /// diag(w) + B^T W_s B
    hessian: DMatrix<f64>,
    /// pools: (thruster, rated / available) per member
    pools: Vec<Vec<(usize, f64)>>,
    leaf: Vec<usize>,
    leaves: Vec<Leaf>,
    active: Vec<Constraint>,
    forces: Vec<f64>,
    last_angles: Vec<f64>,
    steps: usize,
    /// the step of the last global search
    last_global: usize,
    /// per thruster, the far piece last tried in a jump and the step it was tried at
    jump_tried: Vec<Option<(usize, usize)>>,
    global_every: usize,
    global_searches: usize,
}

impl std::fmt::Debug for TrackingAllocator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TrackingAllocator")
            .field("leaf", &self.leaf)
            .field("global_searches", &self.global_searches)
            .finish_non_exhaustive()
    }
}

impl TrackingAllocator {
    /// `config`: the live thrusters' sets (N); `max_thrust`: each set's largest gross thrust
    /// (N); `global_every`: steps between global checks (at least 1).
    pub fn new(
        config: Configuration,
        max_thrust: Vec<f64>,
        global_every: usize,
    ) -> Result<TrackingAllocator, SectorError> {
        let (force_scale, moment_scale) = config.scales();
        let arm = moment_scale / force_scale;
        if !(force_scale > 0.0 && arm > 0.0) {
            return Err(SectorError::Underactuated);
        }
        let mut slots = vec![];
        let mut columns: Vec<[f64; 3]> = vec![];
        let mut weights = vec![];
        for t in &config.thrusters {
            let (x, y) = (t.x / arm, t.y / arm);
            slots.push((columns.len(), 0));
            match t.pieces.as_slice() {
                [Piece::Segment { axis, .. }] => {
                    let (ex, ey) = dir(*axis);
                    columns.push([ex, ey, x * ey - y * ex]);
                    weights.push(t.weight);
                }
                [] => {}
                _ => {
                    columns.push([1.0, 0.0, -y]);
                    columns.push([0.0, 1.0, x]);
                    weights.extend([t.weight, t.weight]);
                }
            }
            let last = slots.len() - 1;
            slots[last].1 = columns.len() - slots[last].0;
        }
        let n = columns.len();
        let b = DMatrix::from_fn(3, n, |r, c| columns[c][r]);
        let ws = DMatrix::from_diagonal(&DVector::from_row_slice(&SLACK_WEIGHT));
        let hessian = DMatrix::from_diagonal(&DVector::from_vec(weights)) + b.transpose() * ws * &b;
        let pools = (0..config.pool_kw.len())
            .map(|p| {
                config
                    .thrusters
                    .iter()
                    .enumerate()
                    .filter_map(|(k, t)| {
                        let u = t.power.filter(|u| u.pool == p)?;
                        Some((k, u.rated_kw / config.pool_kw[p].max(f64::MIN_POSITIVE)))
                    })
                    .collect()
            })
            .collect();
        let count = config.thrusters.len();
        let pieces: Vec<Vec<Piece>> = config
            .thrusters
            .iter()
            .map(|t| t.pieces.iter().flat_map(triangles).collect())
            .collect();
        let next = pieces.iter().map(|p| sides(p)).collect();
        let mut allocator = TrackingAllocator {
            next,
            pieces,
            max_thrust,
            force_scale,
            arm,
            slots,
            n,
            b,
            hessian,
            pools,
            leaf: vec![0; count],
            leaves: vec![],
            active: vec![],
            forces: vec![0.0; n],
            last_angles: config
                .thrusters
                .iter()
                .map(|t| match t.pieces.as_slice() {
                    [Piece::Segment { axis, .. }] => *axis,
                    _ => 0.0,
                })
                .collect(),
            config,
            steps: 0,
            jump_tried: vec![None; count],
            last_global: 0,
            global_every: global_every.max(1),
            global_searches: 0,
        };
        allocator.leaves = (0..count).map(|k| allocator.leaf_of(k, 0)).collect();
        Ok(allocator)
    }

    /// How many global branch-and-bound searches this allocator has run.
    pub fn global_searches(&self) -> usize {
        self.global_searches
    }

    /// The allocation of demand tau (N, N, N m): the least-effort attainable forces that deliver
    /// it, or the nearest attainable force beyond capability.
    pub fn allocate(&mut self, tau: [f64; 3]) -> Result<Allocation, SectorError> {
        if let Some((index, value)) = crate::allocation::paper::first_non_finite(tau) {
            return Err(SectorError::NonFinite { index, value });
        }
        let target = [
            tau[0] / self.force_scale,
            tau[1] / self.force_scale,
            tau[2] / (self.force_scale * self.arm),
        ];
        self.steps += 1;
        // the first step has no leaves to track from
        let tracked = self.steps > 1 && self.track(target) && self.jump_gaps(target);
        // beyond capability the leaves decide how much of the demand is met: there the global
        // search checks them, at most every SATURATED_CHECK_STEPS
        let saturated = tracked
            && self.demand_error(target) > SATURATED
            && self.steps >= self.last_global + SATURATED_CHECK_STEPS;
        let due = self.steps.is_multiple_of(self.global_every) || saturated;
        let method = if !tracked {
            self.global(tau, target)?;
            Method::Cone
        } else if due {
            let kept = self.snapshot();
            let objective = self.objective(&self.forces, target);
            self.global(tau, target)?;
            if self.objective(&self.forces, target) >= objective * (1.0 - SWITCH_MARGIN) {
                self.restore(kept);
            }
            Method::ActiveSet
        } else {
            Method::ActiveSet
        };
        Ok(self.finish(target, method))
    }

    /// Step 1-2: the active-set Newton solve in the current leaves; false if it did not settle.
    fn track(&mut self, target: [f64; 3]) -> bool {
        let mut switched = vec![false; self.leaf.len()];
        // the active sets met so far: one met again is a cycle, which no more changes will end
        let mut seen: Vec<(Vec<usize>, Vec<Constraint>)> = vec![];
        for _ in 0..MAX_CHANGES {
            let mut key = self.active.clone();
            key.sort_by_key(|c| match *c {
                Constraint::Bound(k, j) => (0, k, j),
                Constraint::Pool(p) => (1, p, 0),
            });
            let key = (self.leaf.clone(), key);
            if seen.contains(&key) {
                return false;
            }
            seen.push(key);
            let Some((forces, multipliers)) = self.newton(&self.active, target).or_else(|| {
                // an active set whose equalities cannot all hold (a constraint just added
                // that the others already fix, as a pool whose thrusters are all at a bound):
                // the first set with one constraint fewer that Newton's method solves
                let i = (0..self.active.len()).rev().find(|&i| {
                    if self.is_equality(self.active[i]) {
                        return false;
                    }
                    let mut fewer = self.active.clone();
                    fewer.remove(i);
                    self.newton(&fewer, target).is_some()
                })?;
                self.active.remove(i);
                self.newton(&self.active, target)
            }) else {
                return false;
            };
            // a constraint whose multiplier says it holds the forces back the wrong way
            let scale = multipliers.iter().fold(1.0, |m: f64, v| m.max(v.abs()));
            if let Some((i, _)) = multipliers
                .iter()
                .enumerate()
                .filter(|(i, m)| **m < -1e-9 * scale && !self.is_equality(self.active[*i]))
                .min_by(|a, b| a.1.total_cmp(b.1))
            {
                self.active.remove(i);
                self.forces = forces;
                continue;
            }
            if let Some(c) = self.most_violated(&forces) {
                self.active.push(c);
                self.forces = forces;
                continue;
            }
            self.forces = forces;
            // an edge shared with the next piece: continue into it (once per thruster and step)
            let crossing = self.active.iter().find_map(|&c| match c {
                Constraint::Bound(k, j) if !switched[k] => {
                    self.neighbour_across(k, j).map(|next| (k, next))
                }
                _ => None,
            });
            match crossing {
                Some((k, next)) => {
                    switched[k] = true;
                    self.set_leaf(k, next);
                }
                None => return true,
            }
        }
        false
    }

    /// A thruster pressed against a forbidden sector's edge: the same problem with it on the far
    /// side of the sector, adopted when better by `SWITCH_MARGIN`. False if that did not settle.
    fn jump_gaps(&mut self, target: [f64; 3]) -> bool {
        let pressed: Vec<(usize, usize)> = self
            .active
            .iter()
            .filter_map(|&c| match c {
                Constraint::Bound(k, j) => self.across_gap(k, j).map(|far| (k, far)),
                Constraint::Pool(_) => None,
            })
            .collect();
        for (k, far) in pressed {
            // a jump that did not pay is not tried again for a while (the demand moves slowly)
            if self.jump_tried[k]
                .is_some_and(|(leaf, at)| leaf == far && self.steps < at + JUMP_COOLDOWN_STEPS)
            {
                continue;
            }
            self.jump_tried[k] = Some((far, self.steps));
            let objective = self.objective(&self.forces, target);
            let kept = self.snapshot();
            self.set_leaf(k, far);
            let better = self.track(target)
                && self.objective(&self.forces, target) < objective * (1.0 - SWITCH_MARGIN);
            if !better {
                self.restore(kept);
            }
        }
        true
    }

    /// The piece beyond the forbidden sector at thruster k's wedge edge j, when that edge
    /// borders a sector (no piece continues it).
    fn across_gap(&self, k: usize, j: usize) -> Option<usize> {
        match self.leaves[k].bounds[j] {
            Bound::Linear { edge, .. } => {
                let side = self.next[k][self.leaf[k]].of(edge);
                side.continued.is_none().then_some(side.beyond)?
            }
            _ => None,
        }
    }

    /// Step 3: the global optimum by branch and bound, its leaves, and its active constraints
    /// refined by Newton's method (kept as the solver gave them if that does not settle).
    fn global(&mut self, tau: [f64; 3], target: [f64; 3]) -> Result<(), SectorError> {
        self.global_searches += 1;
        self.last_global = self.steps;
        let solution = self.config.allocate_nearest(tau)?;
        let mut forces = vec![0.0; self.n];
        for (k, s) in solution.shares.iter().enumerate() {
            let (first, width) = self.slots[k];
            let f = (s.fx / self.force_scale, s.fy / self.force_scale);
            if width == 2 {
                forces[first] = f.0;
                forces[first + 1] = f.1;
            } else if let [Piece::Segment { axis, .. }] = self.config.thrusters[k].pieces.as_slice()
            {
                let e = dir(*axis);
                forces[first] = e.0 * f.0 + e.1 * f.1;
            }
            if let Some(j) = self.piece_holding(k, (s.fx, s.fy)) {
                self.set_leaf(k, j);
            }
        }
        self.active = (0..self.leaf.len())
            .flat_map(|k| (0..self.leaves[k].bounds.len()).map(move |j| Constraint::Bound(k, j)))
            .chain((0..self.pools.len()).map(Constraint::Pool))
            .filter(|&c| self.is_equality(c) || self.value(c, &forces) > -1e-7)
            .collect();
        self.forces = forces.clone();
        let (leaf, leaves) = (self.leaf.clone(), self.leaves.clone());
        let found = self.objective(&forces, target);
        // the refinement must not leave the solver's optimum for a worse leaf
        if !self.track(target) || self.objective(&self.forces, target) > found * (1.0 + 1e-6) {
            // keep the solver's forces, moved onto any bound they overstep by its tolerance;
            // the next step starts from them with no inequality active
            (self.forces, self.leaf, self.leaves) = (forces, leaf, leaves);
            let bounds: Vec<Constraint> = (0..self.leaf.len())
                .flat_map(|k| {
                    (0..self.leaves[k].bounds.len()).map(move |j| Constraint::Bound(k, j))
                })
                .collect();
            let overstepped: Vec<Constraint> = bounds
                .iter()
                .copied()
                .filter(|&c| self.is_equality(c) || self.value(c, &self.forces) > 0.0)
                .collect();
            self.forces = self.start(&overstepped);
            self.active = bounds
                .into_iter()
                .filter(|&c| self.is_equality(c))
                .collect();
        }
        Ok(())
    }

    /// The piece of thruster k that holds force f (N) at the least utilisation; `None` for a
    /// thruster at rest.
    fn piece_holding(&self, k: usize, f: (f64, f64)) -> Option<usize> {
        if f.0.hypot(f.1) <= 1e-9 * self.force_scale {
            return None;
        }
        let holding = self.pieces[k]
            .iter()
            .enumerate()
            .filter_map(|(j, p)| p.gauge(f).map(|g| (j, g)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(j, _)| j);
        // a solver's force a hair outside every piece (at a rudder's largest angle): the piece
        // nearest in angle
        holding.or_else(|| {
            let theta = f.1.atan2(f.0);
            let off = |j: usize| {
                let (from, to) = self.pieces[k][j].span();
                let d = |a: f64| (theta - a + PI).rem_euclid(TAU) - PI;
                d(from).abs().min(d(to).abs())
            };
            (0..self.pieces[k].len()).min_by(|&a, &b| off(a).total_cmp(&off(b)))
        })
    }

    /// What tracking changes: the forces, the leaves and the active set.
    fn snapshot(&self) -> Tracked {
        Tracked {
            forces: self.forces.clone(),
            leaf: self.leaf.clone(),
            leaves: self.leaves.clone(),
            active: self.active.clone(),
        }
    }

    fn restore(&mut self, kept: Tracked) {
        (self.forces, self.leaf, self.leaves, self.active) =
            (kept.forces, kept.leaf, kept.leaves, kept.active);
    }

    /// Whether a constraint is an equality (always active, its multiplier of either sign).
    fn is_equality(&self, c: Constraint) -> bool {
        matches!(c, Constraint::Bound(k, j) if matches!(self.leaves[k].bounds[j], Bound::Across { .. }))
    }

    fn set_leaf(&mut self, k: usize, j: usize) {
        if self.leaf[k] == j && self.leaves.len() == self.leaf.len() {
            return;
        }
        self.leaf[k] = j;
        self.leaves[k] = self.leaf_of(k, j);
        self.active
            .retain(|c| !matches!(c, Constraint::Bound(i, _) if *i == k));
        for (b, bound) in self.leaves[k].bounds.iter().enumerate() {
            if matches!(bound, Bound::Across { .. }) {
                self.active.push(Constraint::Bound(k, b));
            }
        }
    }

    /// The normalised constraints of thruster k's piece j.
    fn leaf_of(&self, k: usize, j: usize) -> Leaf {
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
            Piece::Polygon { points } => {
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

    /// The piece across thruster k's wedge edge j, when one continues it.
    fn neighbour_across(&self, k: usize, j: usize) -> Option<usize> {
        match self.leaves[k].bounds[j] {
            Bound::Linear { edge, .. } => self.next[k][self.leaf[k]].of(edge).continued,
            _ => None,
        }
    }

    fn most_violated(&self, forces: &[f64]) -> Option<Constraint> {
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
    fn power_term(&self, k: usize, forces: &[f64]) -> (f64, [f64; 2], [[f64; 2]; 2]) {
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
    fn value(&self, c: Constraint, forces: &[f64]) -> f64 {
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
    fn gauge(&self, k: usize, forces: &[f64]) -> f64 {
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
    fn evaluate(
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

    /// Newton's method on the KKT conditions with `active` as equalities, from the last forces:
    /// the forces and multipliers, or `None` if it does not converge. The step is halved until
    /// the KKT residual falls: a full Newton step on the power's u^1.5 alone jumps from t to -t
    /// for ever.
    fn newton(&self, active: &[Constraint], target: [f64; 3]) -> Option<(Vec<f64>, Vec<f64>)> {
        let (n, m) = (self.n, active.len());
        let ws = DVector::from_row_slice(&SLACK_WEIGHT);
        let linear_term = self.b.transpose() * ws.component_mul(&DVector::from_row_slice(&target));
        let mut z = DVector::<f64>::zeros(n + m);
        z.rows_mut(0, n).copy_from_slice(&self.start(active));
        self.least_squares_multipliers(&mut z, active, &linear_term);
        let (mut jac, mut res, all_linear) = self.kkt(&z, active, &linear_term, true);
        for _ in 0..MAX_NEWTON {
            let step = jac.lu().solve(&res)?;
            let size = step.amax();
            if !size.is_finite() {
                return None;
            }
            if all_linear {
                z -= step;
                (_, res, _) = self.kkt(&z, active, &linear_term, false);
                break;
            }
            let norm = res.norm();
            let mut alpha = 1.0;
            loop {
                let trial = &z - &step * alpha;
                let (j, r, _) = self.kkt(&trial, active, &linear_term, true);
                if r.norm() < norm || alpha < 1e-3 {
                    (z, jac, res) = (trial, j, r);
                    break;
                }
                alpha *= 0.5;
            }
            // the slack weights (1e4-1e6 against 1) leave a round-off floor near 1e-11
            if alpha * size <= 1e-9 * (1.0 + z.rows(0, n).amax()) {
                break;
            }
            if alpha < 1e-3 {
                return None;
            }
        }
        // stationarity and the active constraints, to what the round-off floor allows
        if res.amax() > 1e-6 {
            return None;
        }
        Some((
            z.rows(0, n).iter().copied().collect(),
            z.rows(n, m).iter().copied().collect(),
        ))
    }

    /// Newton's start: the last forces moved onto each violated active constraint (a radius or
    /// chord by scaling, an edge by projection, a pool by scaling its thrusters' forces), so that
    /// a constraint that has just become active does not start Newton's method far outside.
    fn start(&self, active: &[Constraint]) -> Vec<f64> {
        let mut f = self.forces.clone();
        for &c in active {
            let Constraint::Bound(k, j) = c else { continue };
            let (first, width) = self.slots[k];
            let value = self.value(c, &f);
            if let Bound::Across { n } = self.leaves[k].bounds[j] {
                // an equality: onto its line from either side
                let size = n.0 * n.0 + n.1 * n.1;
                f[first] -= value * n.0 / size;
                f[first + 1] -= value * n.1 / size;
                continue;
            }
            if value <= 0.0 {
                continue;
            }
            match self.leaves[k].bounds[j] {
                Bound::Radius(r) => {
                    let norm = f[first].hypot(f[first + 1]);
                    f[first] *= r / norm;
                    f[first + 1] *= r / norm;
                }
                Bound::Linear { n, c, .. } if width == 2 => {
                    if c > 0.0 {
                        let along = n.0 * f[first] + n.1 * f[first + 1];
                        f[first] *= c / along;
                        f[first + 1] *= c / along;
                    } else {
                        let size = n.0 * n.0 + n.1 * n.1;
                        f[first] -= value * n.0 / size;
                        f[first + 1] -= value * n.1 / size;
                    }
                }
                Bound::Linear { n, c, .. } => f[first] = c / n.0,
                Bound::RudderThrust { c, t_max } => {
                    // T(F) is homogeneous of degree 1
                    let t = rudder_thrust(c, (f[first], f[first + 1])).0;
                    f[first] *= t_max / t;
                    f[first + 1] *= t_max / t;
                }
                Bound::Across { .. } => {}
            }
        }
        for &c in active {
            let Constraint::Pool(p) = c else { continue };
            let used = self.value(c, &f) + 1.0;
            if used > 1.0 {
                // u^1.5: forces scaled by s draw s^1.5 the power
                let scale = used.powf(-1.0 / 1.5);
                for &(k, _) in &self.pools[p] {
                    let (first, width) = self.slots[k];
                    f[first..first + width].iter_mut().for_each(|v| *v *= scale);
                }
            }
        }
        f
    }

    /// Multipliers that best satisfy stationarity at z's forces: least squares on
    /// grad L = H f - B^T W_s tau + G^T mu.
    fn least_squares_multipliers(
        &self,
        z: &mut DVector<f64>,
        active: &[Constraint],
        linear_term: &DVector<f64>,
    ) {
        let (n, m) = (self.n, active.len());
        if m == 0 {
            return;
        }
        let f: Vec<f64> = z.rows(0, n).iter().copied().collect();
        let mut g = DMatrix::<f64>::zeros(m, n);
        for (i, &c) in active.iter().enumerate() {
            self.evaluate(c, &f, |v, d| g[(i, v)] += d, |_, _, _| {});
        }
        let gradient = &self.hessian * DVector::from_column_slice(&f) - linear_term;
        let normal = &g * g.transpose() + DMatrix::<f64>::identity(m, m) * 1e-12;
        if let Some(mu) = normal.lu().solve(&(-(&g * gradient))) {
            z.rows_mut(n, m).copy_from(&mu);
        }
    }

    /// The KKT residual at z = (f, mu) with `active` as equalities and, with `jacobian`, its
    /// Jacobian; whether every active constraint is linear.
    fn kkt(
        &self,
        z: &DVector<f64>,
        active: &[Constraint],
        linear_term: &DVector<f64>,
        jacobian: bool,
    ) -> (DMatrix<f64>, DVector<f64>, bool) {
        let (n, m) = (self.n, active.len());
        let f = z.rows(0, n);
        let mut jac = if jacobian {
            let mut j = DMatrix::<f64>::zeros(n + m, n + m);
            j.view_mut((0, 0), (n, n)).copy_from(&self.hessian);
            j
        } else {
            DMatrix::zeros(0, 0)
        };
        let mut res = DVector::<f64>::zeros(n + m);
        res.rows_mut(0, n)
            .copy_from(&(&self.hessian * f - linear_term));
        let mut all_linear = true;
        let forces = f.as_slice();
        for (i, &c) in active.iter().enumerate() {
            let mu = z[n + i];
            let (value, linear) = if jacobian {
                let jac = std::cell::RefCell::new(&mut jac);
                let res = &mut res;
                self.evaluate(
                    c,
                    forces,
                    |v, g| {
                        res[v] += mu * g;
                        let mut j = jac.borrow_mut();
                        j[(v, n + i)] += g;
                        j[(n + i, v)] += g;
                    },
                    |a, b, h| jac.borrow_mut()[(a, b)] += mu * h,
                )
            } else {
                self.evaluate(c, forces, |v, g| res[v] += mu * g, |_, _, _| {})
            };
            all_linear &= linear;
            res[n + i] = value;
        }
        (jac, res, all_linear)
    }

    /// The largest component of B f - tau at the last forces (normalised).
    fn demand_error(&self, target: [f64; 3]) -> f64 {
        let delivered = &self.b * DVector::from_column_slice(&self.forces);
        (0..3)
            .map(|r| (delivered[r] - target[r]).abs())
            .fold(0.0, f64::max)
    }

    fn objective(&self, forces: &[f64], target: [f64; 3]) -> f64 {
        let f = DVector::from_column_slice(forces);
        let weights: f64 = self
            .config
            .thrusters
            .iter()
            .zip(&self.slots)
            .map(|(t, &(first, width))| {
                t.weight
                    * (first..first + width)
                        .map(|i| forces[i].powi(2))
                        .sum::<f64>()
            })
            .sum();
        let delivered = &self.b * f;
        weights
            + (0..3)
                .map(|r| SLACK_WEIGHT[r] * (delivered[r] - target[r]).powi(2))
                .sum::<f64>()
    }

    fn finish(&mut self, target: [f64; 3], method: Method) -> Allocation {
        let s = self.force_scale;
        let mut thrusters = vec![];
        for (k, t) in self.config.thrusters.iter().enumerate() {
            let (first, width) = self.slots[k];
            let (fx, fy, signed) = if width == 2 {
                // a shaft line astern: its thrust is negative
                let sign = match self.pieces[k][self.leaf[k]] {
                    Piece::Segment { axis, .. } if axis.cos() < 0.0 => -1.0,
                    _ => 1.0,
                };
                (self.forces[first] * s, self.forces[first + 1] * s, sign)
            } else {
                let e = match t.pieces.as_slice() {
                    [Piece::Segment { axis, .. }] => dir(*axis),
                    _ => (1.0, 0.0),
                };
                let v = self.forces[first] * s;
                (v * e.0, v * e.1, v.signum())
            };
            let utilisation = t.utilisation((fx, fy)).unwrap_or(1.0).min(1.0);
            let gross = signed * utilisation * self.max_thrust[k];
            let angle = if width == 1 {
                self.last_angles[k]
            } else if fx.hypot(fy) > 1e-9 * s {
                fy.atan2(fx)
            } else {
                self.last_angles[k]
            };
            self.last_angles[k] = angle;
            thrusters.push(ThrusterSetpoint {
                thrust: gross,
                angle,
                fx,
                fy,
            });
        }
        let delivered = &self.b * DVector::from_column_slice(&self.forces);
        let saturated = (0..3).any(|r| (delivered[r] - target[r]).abs() > SATURATED);
        Allocation {
            objective: self.objective(&self.forces, target),
            thrusters,
            delivered: [
                delivered[0] * s,
                delivered[1] * s,
                delivered[2] * s * self.arm,
            ],
            saturated,
            method,
        }
    }
}
