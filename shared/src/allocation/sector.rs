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
//! - `Polygon`: the convex polygon (0, r_0 e(a_0), ..., r_n e(a_n)), a wedge whose boundary is
//!   straight between consecutive points. A loss interpolated linearly in Cartesian coordinates
//!   (DNV's dead flushing) is exactly such a triangle; a loss interpolated linearly in angle (the
//!   2021 skeg factor) is a curve, convex seen from the origin (r^2 + 2 r'^2 - r r'' > 0 with
//!   r'' = 0), approximated by its chords from the inside: the approximation never promises
//!   thrust the thruster lacks, and its error falls with the square of the chord angle
//!   (`shared/tests/level1.rs` measures it). The chords of one convex stretch are one piece;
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
//! exact and this is one cone program, the same as `allocation/paper.rs`.
//!
//! About 870 lines, kept whole: the branch and bound, the cone program of a node and the check of
//! its answer against the true sets are one algorithm over one node's state; the sets and their
//! geometry are in `thrust::sets`.

use std::collections::BinaryHeap;
use std::f64::consts::TAU;

use clarabel::solver::{
    DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT, SolverStatus, SupportedConeT,
    ZeroConeT,
};

use crate::allocation::least_norm;
use crate::allocation::paper::{csc, diagonal_csc};
use crate::allocation::ray_cast::{Compiled, Stop};
use crate::thrust::sets::in_wedge;
pub use crate::thrust::sets::{Configuration, Piece, PowerUse, ThrusterSet};
pub(crate) use crate::thrust::sets::{chord_normal, convex_hull, dir};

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

/// Solver settings: interior-point tolerances of 1e-9 on O(1) normalised data (the verification
/// of each node's answer uses `TOLERANCE`). Iterative refinement of the KKT solves is off: on
/// these small, well-scaled programs it costs a quarter of the time and changes no result (the
/// retry of a failed node runs with clarabel's defaults, refinement on).
fn settings() -> clarabel::solver::DefaultSettings<f64> {
    clarabel::solver::DefaultSettings {
        verbose: false,
        tol_gap_abs: 1e-9,
        tol_gap_rel: 1e-9,
        tol_feas: 1e-9,
        max_iter: 200,
        iterative_refinement_enable: false,
        ..clarabel::solver::DefaultSettings::default()
    }
}

/// Cone programs solved by this process (for benchmarks).
pub static SOLVES: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
/// Nodes decided by the ray cast (`allocation/ray_cast.rs`) in this process (for benchmarks).
pub static CASTS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Feasibility tolerance on utilisation and power (relative).
const TOLERANCE: f64 = 1e-7;
/// Most nodes one search may open before it reports failure (a guard, never reached in practice:
/// the tree has at most prod(2 pieces) leaves).
const MAX_NODES: usize = 20_000;

impl ThrusterSet {
    /// Splits a run of pieces around the direction of the relaxed force f: the piece that holds
    /// that direction alone, and the runs before and after it (or, in a gap, the runs on either
    /// side of it).
    fn split(&self, (first, last): Run, f: (f64, f64)) -> Vec<Run> {
        let theta = f.1.atan2(f.0);
        let holds = |p: &Piece| {
            let (a, b) = p.span();
            in_wedge(theta, a, b)
        };
        let at = (first..last).find(|&j| holds(&self.pieces[j]));
        let runs = match at {
            Some(j) => vec![(first, j), (j, j + 1), (j + 1, last)],
            None => {
                // the first piece whose span starts beyond theta (angles unwrapped from `first`)
                let start = self.pieces[first].span().0;
                let offset = |a: f64| (a - start).rem_euclid(TAU);
                let j = (first..last)
                    .find(|&j| offset(self.pieces[j].span().0) > offset(theta))
                    .unwrap_or(first + (last - first) / 2);
                let j = j.clamp(first + 1, last - 1);
                vec![(first, j), (j, last)]
            }
        };
        runs.into_iter().filter(|(a, b)| b > a).collect()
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
    /// minimise sum w |f|^2 + sum w_s s^2 with B f + s = tau (normalised, `allocation/paper.rs`'s
    /// slack weights): always feasible, the nearest attainable force beyond capability
    Nearest([f64; 3]),
}

/// How a search ends.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Until {
    /// the optimum
    Best,
    /// (capability only) the first allocation of lambda = 1, i.e. of the load itself: nodes are
    /// decided at lambda = 1 by the ray cast, by the least-effort program where it cannot tell
    Reached,
}

/// One constraint row: sparse terms (variable, coefficient) and the right-hand side.
type Row = (Vec<(usize, f64)>, f64);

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
    nonneg: Vec<Row>,
    socs: Vec<[Row; 3]>,
}

/// A node's value and the shares that attain it, or `None` (nothing attainable there).
type NodeAnswer = Option<(f64, Vec<Share>)>;

impl Configuration {
    /// The largest reach (N) and that times the largest arm (N m): the normalisation of forces
    /// and moments.
    pub(crate) fn scales(&self) -> (f64, f64) {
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
        self.largest_scale(load, true)
    }

    /// [`Configuration::max_load_scale`] with every node solved as a cone program (clarabel):
    /// the reference the ray cast is tested against.
    pub fn max_load_scale_by_programs(
        &self,
        load: [f64; 3],
    ) -> Result<Option<Solution>, SectorError> {
        self.largest_scale(load, false)
    }

    fn largest_scale(&self, load: [f64; 3], cast: bool) -> Result<Option<Solution>, SectorError> {
        check_finite(load)?;
        if load.iter().all(|&v| v == 0.0) {
            return Ok(None);
        }
        self.search_with(Goal::Capability(load), Until::Best, cast)
    }

    /// The least-effort allocation (eq. 20: minimise sum w_i |f_i|^2) that delivers tau exactly;
    /// `None` when no allocation of the sets delivers it.
    pub fn allocate(&self, tau: [f64; 3]) -> Result<Option<Solution>, SectorError> {
        check_finite(tau)?;
        self.search(Goal::Allocate(tau), Until::Best)
    }

    /// The least-effort allocation of the relaxed program B f + s = tau, whose slack s carries
    /// `allocation/paper.rs`'s heavy weights (heading first): tau itself when it is attainable (to the
    /// slack's 1e-4 of the thrust), else the nearest attainable force. What a DP loop needs each
    /// step; `value` is the relaxed objective on normalised forces.
    pub fn allocate_nearest(&self, tau: [f64; 3]) -> Result<Solution, SectorError> {
        check_finite(tau)?;
        self.search(Goal::Nearest(tau), Until::Best)?
            .ok_or_else(|| SectorError::Solver("the relaxed program has no solution".into()))
    }

    /// Whether the thrusters balance `load` (N, N, N m): some attainable allocation delivers
    /// -load. Stops at the first one found (not the least-effort one) or when no node is left;
    /// each node is decided at lambda = 1 by the ray cast, by its least-effort program (well
    /// posed even where nothing can be balanced) where the cast cannot tell.
    pub fn balances(&self, load: [f64; 3]) -> Result<Option<Solution>, SectorError> {
        check_finite(load)?;
        if let Some(closed) = self.attainable_closed_form(load.map(|v| -v)) {
            return Ok(Some(closed));
        }
        // its value is no scale or effort: 0, as for the closed form's answer
        Ok(self
            .search(Goal::Capability(load), Until::Reached)?
            .map(|s| Solution { value: 0.0, ..s }))
    }

    /// The forces that hold `load` (N, N, N m) where it is the largest the sets balance (to a
    /// limit's resolution): the least-norm closed form where that is attainable (then it is the
    /// least-effort allocation), else the allocation of the largest scale of the load, scaled
    /// back to the load itself: the support point of the attainable set where the load's ray
    /// leaves it, which on a curved boundary is the only allocation of an exact limit, so what
    /// the least-effort allocation tends to as the limit is resolved finer (where the boundary
    /// is flat there are others, `shared/tests/limit_state.rs`); away from a limit the
    /// least-effort allocation ([`Configuration::allocate`]) says more. `None` when the load is
    /// not balanced.
    pub fn allocation_at_limit(&self, load: [f64; 3]) -> Result<Option<Solution>, SectorError> {
        check_finite(load)?;
        if let Some(closed) = self.attainable_closed_form(load.map(|v| -v)) {
            return Ok(Some(closed));
        }
        let Some(largest) = self.max_load_scale(load)? else {
            return Ok(None);
        };
        let lambda = largest.value;
        if !(lambda.is_finite() && lambda >= 1.0 - 1e-9) {
            return Ok(None);
        }
        let scaled: Vec<Share> = largest
            .shares
            .iter()
            .map(|s| Share {
                fx: s.fx / lambda,
                fy: s.fy / lambda,
                ..*s
            })
            .collect();
        Ok(Some(Solution {
            value: 0.0,
            shares: self.true_shares(&scaled),
            nodes: largest.nodes,
        }))
    }

    /// The weighted least-norm allocation of tau where it lies in every thruster's true set and
    /// within every pool's power (then it is the least-effort allocation too).
    fn attainable_closed_form(&self, tau: [f64; 3]) -> Option<Solution> {
        let shares = self.least_norm(tau)?;
        self.attainable(&shares).then(|| Solution {
            value: 0.0,
            shares: self.true_shares(&shares),
            nodes: 0,
        })
    }

    /// Whether every share lies in its thruster's true set and every pool's power holds.
    fn attainable(&self, shares: &[Share]) -> bool {
        let mut pool_kw = vec![0.0; self.pool_kw.len()];
        for (t, s) in self.thrusters.iter().zip(shares) {
            let Some(g) = t.utilisation((s.fx, s.fy)) else {
                return false;
            };
            if g > 1.0 + TOLERANCE {
                return false;
            }
            if let Some(p) = t.power {
                pool_kw[p.pool] += p.rated_kw * g.powf(1.5);
            }
        }
        pool_kw
            .iter()
            .zip(&self.pool_kw)
            .all(|(used, have)| *used <= have * (1.0 + TOLERANCE))
    }

    /// The weighted least-norm forces that deliver tau, ignoring every bound
    /// ([`least_norm::forces_once`]). `None` when B has rank < 3.
    fn least_norm(&self, tau: [f64; 3]) -> Option<Vec<Share>> {
        let n = 2 * self.thrusters.len();
        let mut owners = Vec::with_capacity(n);
        let mut columns = Vec::with_capacity(n);
        let mut weights = Vec::with_capacity(n);
        for (k, t) in self.thrusters.iter().enumerate() {
            let arm = |(ex, ey): (f64, f64)| [ex, ey, t.x * ey - t.y * ex];
            let mut push = |d| {
                owners.push(k);
                columns.push(arm(d));
                weights.push(t.weight);
            };
            match t.pieces.as_slice() {
                [Piece::Segment { axis, .. }] => push(dir(*axis)),
                _ => {
                    push((1.0, 0.0));
                    push((0.0, 1.0));
                }
            }
        }
        let forces = least_norm::forces_once(&columns, &weights, tau)?;
        let mut shares = vec![
            Share {
                fx: 0.0,
                fy: 0.0,
                utilisation: 0.0,
                power_kw: 0.0,
            };
            self.thrusters.len()
        ];
        for ((k, c), f) in owners.iter().zip(&columns).zip(forces) {
            shares[*k].fx += f * c[0];
            shares[*k].fy += f * c[1];
        }
        for (s, t) in shares.iter_mut().zip(&self.thrusters) {
            s.utilisation = t.utilisation((s.fx, s.fy)).unwrap_or(f64::INFINITY);
        }
        Some(shares)
    }

    fn search(&self, goal: Goal, until: Until) -> Result<Option<Solution>, SectorError> {
        self.search_with(goal, until, true)
    }

    /// The branch and bound; `cast`: capability nodes by the ray cast where it can tell.
    fn search_with(
        &self,
        goal: Goal,
        until: Until,
        cast: bool,
    ) -> Result<Option<Solution>, SectorError> {
        let (sf, sm) = self.scales();
        if !(sf > 0.0 && sm > 0.0) {
            return Err(SectorError::Underactuated);
        }
        let root = Node {
            bound: f64::INFINITY,
            runs: self.thrusters.iter().map(|t| (0, t.pieces.len())).collect(),
        };
        // capability nodes by the cast: the compiled sets and the ray's direction, -load
        let compiled = match goal {
            Goal::Capability(load) if cast => Some((Compiled::new(self), load.map(|v| -v))),
            _ => None,
        };
        let mut open = BinaryHeap::from([root]);
        let mut best: Option<Solution> = None;
        let mut nodes = 0;
        while let Some(node) = open.pop() {
            if best
                .as_ref()
                .is_some_and(|b| node.bound <= b.value + 1e-9 * b.value.abs().max(1.0))
            {
                break;
            }
            if nodes >= MAX_NODES {
                return Err(SectorError::Solver(format!("more than {MAX_NODES} nodes")));
            }
            nodes += 1;
            let (solved, normal) = match &compiled {
                Some((c, toward)) => {
                    let beat = best.as_ref().map(|b| b.value * (1.0 + 1e-9));
                    self.cast_node(c, *toward, until, &node.runs, beat)?
                }
                None => (self.solve_node(goal, &node.runs)?, None),
            };
            let Some((value, shares)) = solved else {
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
                    });
                    if until != Until::Best {
                        break;
                    }
                }
                Some(k) => {
                    let share = shares[k];
                    for run in self.thrusters[k].split(node.runs[k], (share.fx, share.fy)) {
                        let mut runs = node.runs.clone();
                        runs[k] = run;
                        // the parent's support plane bounds the child too: one support
                        // evaluation orders the children and prunes the hopeless ones
                        let mut bound = value;
                        if let (Some((c, toward)), Some(n)) = (&compiled, normal) {
                            bound = bound.min(c.bound(&runs, *toward, n));
                        }
                        let reachable = until != Until::Reached || bound >= 1.0;
                        let beaten = best.as_ref().is_some_and(|b| bound <= b.value);
                        if reachable && !beaten {
                            open.push(Node { bound, runs });
                        }
                    }
                }
            }
        }
        Ok(best.map(|mut b| {
            b.nodes = nodes;
            if let Goal::Allocate(_) | Goal::Nearest(_) = goal {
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
                let u = t
                    .utilisation((s.fx, s.fy))
                    .unwrap_or(s.utilisation)
                    .min(1.0);
                Share {
                    utilisation: u,
                    power_kw: t.power.map_or(0.0, |p| p.rated_kw * u.powf(1.5)),
                    ..*s
                }
            })
            .collect()
    }

    /// A capability node by the ray cast along `toward` (= -load; decided at lambda = 1 when
    /// `until` is `Reached`), or by its cone program where the cast cannot tell (the ray along
    /// A's boundary); with the normal of the cast's support plane, which bounds the node's
    /// children too (none from a cone program).
    fn cast_node(
        &self,
        compiled: &Compiled,
        toward: [f64; 3],
        until: Until,
        runs: &[Run],
        beat: Option<f64>,
    ) -> Result<(NodeAnswer, Option<[f64; 3]>), SectorError> {
        let reach = until == Until::Reached;
        // the load itself, by the least-effort program (well posed where lambda = 0 is not)
        let by_program = || self.solve_node(Goal::Allocate(toward), runs);
        let stop = match (reach, beat) {
            (true, _) => Stop::Decided { threshold: 1.0 },
            (false, Some(floor)) => Stop::Above { floor },
            (false, None) => Stop::Converged,
        };
        CASTS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let Some(cast) = compiled.cast(runs, toward, stop) else {
            let solved = if reach {
                by_program()?
            } else {
                self.solve_node(Goal::Capability(toward.map(|v| -v)), runs)?
            };
            return Ok((solved, None));
        };
        let normal = Some(cast.normal);
        let shares = |scale: f64| {
            cast.parts
                .iter()
                .map(|&(fx, fy, u)| Share {
                    fx: fx * scale,
                    fy: fy * scale,
                    utilisation: u * scale,
                    power_kw: 0.0,
                })
                .collect()
        };
        if !reach {
            // under the best answer so far: nothing to gain here
            let beaten = beat.is_some_and(|floor| cast.hi < floor);
            return Ok(((!beaten).then(|| (cast.lo, shares(1.0))), normal));
        }
        let solved = if cast.hi < 1.0 {
            None
        } else if cast.lo > 0.0 {
            // the forces that deliver lambda times the load, scaled back to it (the sets are
            // star-shaped, so they stay inside)
            Some((cast.lo, shares(1.0 / cast.lo)))
        } else {
            by_program()?
        };
        Ok((solved, normal))
    }

    /// Solves one node's convex program: `None` when infeasible.
    fn solve_node(&self, goal: Goal, runs: &[Run]) -> Result<NodeAnswer, SectorError> {
        SOLVES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let prog = self.build(goal, runs);
        let (p, q) = prog.objective(self, goal);
        let (a, b, cones) = prog.matrices();
        let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings())
            .map_err(|e| SectorError::Solver(format!("{e:?}")))?;
        solver.solve();
        if matches!(
            solver.solution.status,
            SolverStatus::InsufficientProgress
                | SolverStatus::NumericalError
                | SolverStatus::MaxIterations
        ) {
            // a nearly degenerate node (a thin wedge, almost parallel chords): once more with
            // the solver's own default tolerances (1e-8) and more iterations
            let retry = clarabel::solver::DefaultSettings {
                verbose: false,
                max_iter: 400,
                ..clarabel::solver::DefaultSettings::default()
            };
            solver = DefaultSolver::new(&p, &q, &a, &b, &cones, retry)
                .map_err(|e| SectorError::Solver(format!("{e:?}")))?;
            solver.solve();
        }
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                return Ok(None);
            }
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
                return Ok(match goal {
                    Goal::Capability(_) => {
                        Some((f64::INFINITY, prog.shares(self, &solver.solution.x)))
                    }
                    Goal::Allocate(_) | Goal::Nearest(_) => None,
                });
            }
            other => {
                return match goal {
                    Goal::Allocate(tau) => self.allocate_by_scale(tau, runs, other),
                    Goal::Capability(_) | Goal::Nearest(_) => {
                        Err(SectorError::Solver(format!("{other:?}")))
                    }
                };
            }
        }
        let x = &solver.solution.x;
        let value = match goal {
            Goal::Capability(_) => x[prog.n - 1],
            Goal::Allocate(_) => -solver.solution.obj_val * prog.scale_force * prog.scale_force,
            Goal::Nearest(_) => -solver.solution.obj_val,
        };
        Ok(Some((value, prog.shares(self, x))))
    }

    /// When the least-effort program of a node fails numerically (a feasible set shrunk almost
    /// to a point, at a capability limit), its feasibility is still decided by the largest scale
    /// of the demand: at least 1 means the node delivers tau, with the largest-scale forces
    /// scaled back to tau (pieces are star-shaped, so the scaled forces are attainable). The
    /// value is then that allocation's effort, a feasible point rather than the node's optimum.
    fn allocate_by_scale(
        &self,
        tau: [f64; 3],
        runs: &[Run],
        status: SolverStatus,
    ) -> Result<Option<(f64, Vec<Share>)>, SectorError> {
        let Some((lambda, shares)) = self.solve_node(Goal::Capability(tau.map(|v| -v)), runs)?
        else {
            return Ok(None);
        };
        if lambda.is_nan() || lambda < 1.0 - 1e-9 {
            return Ok(None);
        }
        if !lambda.is_finite() {
            return Err(SectorError::Solver(format!("{status:?}")));
        }
        let shares: Vec<Share> = shares
            .into_iter()
            .map(|s| Share {
                fx: s.fx / lambda,
                fy: s.fy / lambda,
                utilisation: s.utilisation / lambda,
                power_kw: 0.0,
            })
            .collect();
        let effort = self
            .thrusters
            .iter()
            .zip(&shares)
            .map(|(t, s)| t.weight * (s.fx * s.fx + s.fy * s.fy))
            .sum::<f64>();
        Ok(Some((-effort, shares)))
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
        match goal {
            Goal::Capability(_) => n += 1, // lambda
            Goal::Nearest(_) => n += 3,    // slack
            Goal::Allocate(_) => {}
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
    match crate::allocation::paper::first_non_finite(v) {
        Some((index, value)) => Err(SectorError::NonFinite { index, value }),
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
            Goal::Nearest(tau) => {
                for (r, row) in rows.iter_mut().enumerate() {
                    row[self.n - 3 + r] = 1.0;
                }
                normalised(tau)
            }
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
            // a one-dimensional thruster: its one variable is the signed thrust along the axis
            [Piece::Segment { axis: _, lo, hi }] if !t.is_planar() => {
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
            Piece::Polygon { ref points, .. } => {
                let (from, to) = piece.span();
                self.wedge(o, from, to);
                for w in points.windows(2) {
                    let nrm = chord_normal(w[0].0, w[0].1 / s, w[1].0, w[1].1 / s);
                    self.le(vec![(o, nrm.0), (o + 1, nrm.1), (u, -1.0)], 0.0);
                }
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
            Piece::Segment { axis, lo: _, hi } => {
                // along the axis, 0 <= t <= hi u: cross(e, F) = 0 (two inequalities), e . F >= 0
                let e = dir(axis);
                self.le(vec![(o, -e.1), (o + 1, e.0)], 0.0);
                self.le(vec![(o, e.1), (o + 1, -e.0)], 0.0);
                self.le(vec![(o, -e.0), (o + 1, -e.1)], 0.0);
                self.le(vec![(o, e.0), (o + 1, e.1), (u, -hi / s)], 0.0);
            }
        }
    }

    /// Outer approximation of a run of several pieces: the disk of the largest reach, and the
    /// convex hull of the pieces (arcs replaced by their circumscribed triangles), each hull edge
    /// away from the origin also bounding the utilisation (the hull's gauge is at most the true
    /// one, so the relaxed power is a lower bound too).
    fn relaxed_run(&mut self, pieces: &[Piece], o: usize, u: usize) {
        let reach = pieces.iter().map(Piece::reach).fold(0.0, f64::max);
        self.disk(o, u, reach);
        let s = self.scale_force;
        let mut points = vec![(0.0, 0.0)];
        for p in pieces {
            points.extend(p.outer_points().into_iter().map(|(x, y)| (x / s, y / s)));
        }
        let hull = convex_hull(points);
        if hull.len() < 3 {
            return;
        }
        for k in 0..hull.len() {
            let (p, q) = (hull[k], hull[(k + 1) % hull.len()]);
            // inside: cross(q - p, F - p) >= 0, i.e. n . F <= n . p with n = (dy, -dx)
            let n = (q.1 - p.1, -(q.0 - p.0));
            let c = n.0 * p.0 + n.1 * p.1;
            let size = n.0.hypot(n.1);
            if size < 1e-14 {
                continue;
            }
            if c.abs() <= 1e-12 * size {
                self.le(vec![(o, n.0), (o + 1, n.1)], 0.0);
            } else {
                self.le(vec![(o, n.0 / c), (o + 1, n.1 / c), (u, -1.0)], 0.0);
            }
        }
    }

    fn pools(&mut self, config: &Configuration) {
        for (pool, &kw) in config.pool_kw.iter().enumerate() {
            let mut terms = vec![];
            for (k, t) in config.thrusters.iter().enumerate() {
                if let (Some(use_), (_, _, Some((p, _)))) = (t.power, self.vars(t, k))
                    && use_.pool == pool
                {
                    terms.push((p, use_.rated_kw / kw.max(f64::MIN_POSITIVE)));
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
            Goal::Allocate(_) | Goal::Nearest(_) => {
                for (k, t) in config.thrusters.iter().enumerate() {
                    let (o, _, _) = self.vars(t, k);
                    let width = if t.is_planar() { 2 } else { 1 };
                    for d in diagonal.iter_mut().skip(o).take(width) {
                        *d = 2.0 * t.weight;
                    }
                }
                if let Goal::Nearest(_) = goal {
                    for (r, w) in crate::allocation::paper::SLACK_WEIGHT.iter().enumerate() {
                        diagonal[n - 3 + r] = 2.0 * w;
                    }
                }
            }
        }
        (diagonal_csc(&diagonal), q)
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
