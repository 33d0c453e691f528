//! The time domain's thrust allocator over DNV-ST-0111 Level 1's thrust sets: the forbidden
//! sectors, the direction-dependent loss factors and the power pools of `allocation::sector`
//! (DNV-ST-0111 [3.1.11]-[3.1.12]; [6.1.10.3] asks the Level 3 model for the same losses), solved
//! at the DP loop's rate.
//!
//! The program is `allocation::sector`'s relaxed one (eq. 20 plus `allocation/paper.rs`'s heavy slack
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
//! Forces are normalised as in `allocation::sector` (by the largest reach; moments by that times
//! the largest arm).

use std::f64::consts::{PI, TAU};

use nalgebra::{DMatrix, DVector};

use crate::allocation::paper::{Allocation, Method, SLACK_WEIGHT, ThrusterSetpoint};
use crate::allocation::sector::{Configuration, Piece, SectorError, chord_normal, dir};

mod constraints;
mod newton;

use constraints::*;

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
    /// Newton's method's buffers
    workspace: std::cell::RefCell<newton::Workspace>,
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
            workspace: Default::default(),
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

    /// A fingerprint of the leaves and the active set (in any order): a hash, deterministic
    /// (the standard hasher's fixed keys); two sets sharing one (about 1 in 2^64) would end a
    /// step's tracking early and hand it to the global search, never give a wrong answer.
    fn active_set_key(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut order: [(u8, usize, usize); 64] = [(0, 0, 0); 64];
        let count = self.active.len().min(order.len());
        for (slot, c) in order.iter_mut().zip(&self.active) {
            *slot = match *c {
                Constraint::Bound(k, j) => (0, k, j),
                Constraint::Pool(p) => (1, p, 0),
            };
        }
        order[..count].sort_unstable();
        let mut hasher = std::collections::hash_map::DefaultHasher::new();
        self.leaf.hash(&mut hasher);
        order[..count].hash(&mut hasher);
        self.active.len().hash(&mut hasher);
        hasher.finish()
    }

    /// Step 1-2: the active-set Newton solve in the current leaves; false if it did not settle.
    fn track(&mut self, target: [f64; 3]) -> bool {
        let mut switched = [false; crate::vessel::MAX_THRUSTERS];
        // the active sets met so far: one met again is a cycle, which no more changes will end
        let mut seen = [0u64; MAX_CHANGES];
        for change in 0..MAX_CHANGES {
            let key = self.active_set_key();
            if seen[..change].contains(&key) {
                return false;
            }
            seen[change] = key;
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

    /// The piece across thruster k's wedge edge j, when one continues it.
    fn neighbour_across(&self, k: usize, j: usize) -> Option<usize> {
        match self.leaves[k].bounds[j] {
            Bound::Linear { edge, .. } => self.next[k][self.leaf[k]].of(edge).continued,
            _ => None,
        }
    }

    fn finish(&mut self, target: [f64; 3], method: Method) -> Allocation {
        let s = self.force_scale;
        let mut thrusters = Vec::with_capacity(self.config.thrusters.len());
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
        let delivered = self.delivered(&self.forces);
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
