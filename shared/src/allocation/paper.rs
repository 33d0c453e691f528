//! Thrust allocation, the seed paper's eq. (19)-(22), as a second-order cone program.
//!
//! Per azimuth thruster i the variables are (X_i, Y_i, T_i) with ||(X_i, Y_i)|| <= T_i <= T_max,i
//! (the paper's equality T_i^2 = X_i^2 + Y_i^2, eq. 21 h4-h5, relaxed to a cone: the objective
//! pushes T_i down onto it, so the optimum is the same and the problem convex); per tunnel
//! thruster j one signed thrust |T_j| <= T_max,j. The demand is met by B f = tau_R (eq. 21 h1-h3)
//! and the objective is eq. (20), sum w_i T_i^2 (w = 1 in the paper).
//!
//! Solution order:
//! 1. the exact closed form: with no bound active the optimum is the weighted least-norm
//!    solution f = W^-1 B^T (B W^-1 B^T)^-1 tau, a 3-column matrix product;
//! 2. otherwise clarabel on the cone program with B f = tau as a hard equality;
//! 3. if that is infeasible (the demand is beyond capability), clarabel on the relaxed program
//!    B f + s = tau, objective sum w_i T_i^2 + w_s ||s||^2 with a heavy slack weight w_s, which
//!    delivers the nearest attainable force.
//!
//! Internally forces are divided by the reference thrust (the paper's `*` quantities) and moments
//! by reference thrust times the largest thruster arm, so every number clarabel sees is O(1).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT, SolverStatus,
    SupportedConeT, ZeroConeT,
};

pub use crate::allocation::layout::SLACK_WEIGHT;
use crate::allocation::layout::{BOUND_TOLERANCE, Layout};
pub use crate::vessel::configuration::{Actuator, actuators_with};
use crate::vessel::{ThrusterKind, Vessel};

/// How an allocation was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    ClosedForm,
    /// The previous demand's active bounds, refined on this demand's KKT conditions.
    ActiveSet,
    Cone,
    ConeWithSlack,
}

/// One thruster's share: thrust (N; signed for tunnels), azimuth angle (rad; +/- pi/2 along the
/// tunnel axis for tunnels) and body-frame force components (N).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ThrusterSetpoint {
    pub thrust: f64,
    pub angle: f64,
    pub fx: f64,
    pub fy: f64,
}

#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Allocation {
    pub thrusters: Vec<ThrusterSetpoint>,
    /// B f: what the allocated thrusts deliver, (N, N, N m).
    pub delivered: [f64; 3],
    /// Eq. (20) on normalised thrusts, plus the slack penalty when the demand was cut.
    pub objective: f64,
    /// The demand was beyond capability: `delivered` is the nearest attainable force.
    pub saturated: bool,
    pub method: Method,
}

#[derive(Debug, thiserror::Error)]
pub enum AllocationError {
    #[error(
        "thrust configuration has rank < 3: cannot produce every combination of surge, sway and yaw"
    )]
    Underactuated,
    #[error("demand component {index} is not a finite number ({value})")]
    NonFiniteDemand { index: usize, value: f64 },
    #[error("the cone solver failed: {0}")]
    Solver(String),
}

/// The actuators of a vessel in its thruster order, each with the time-domain model's largest
/// thrust (the maker's `max_thrust`, else the thruster sized to its Level 1 T_nom).
pub fn actuators(vessel: &Vessel) -> Vec<Actuator> {
    let dynamics = vessel.time_domain().ok();
    actuators_with(vessel, |k| match &dynamics {
        Some(d) => d.thrusters[k].max_thrust,
        None => crate::estimates::thruster::design_thrust(&vessel.thrusters[k]),
    })
}

impl Vessel {
    /// The paper's non-dimensional reference: the largest azimuth thruster's maximum thrust
    /// (the largest of any thruster when there is no azimuth), N.
    pub fn reference_thrust(&self) -> f64 {
        let actuators = actuators(self);
        let largest = |azimuth_only: bool| {
            actuators
                .iter()
                .filter(|a| !azimuth_only || a.kind == ThrusterKind::Azimuth)
                .map(|a| a.max_thrust)
                .fold(0.0, f64::max)
        };
        let azimuth = largest(true);
        if azimuth > 0.0 {
            azimuth
        } else {
            largest(false)
        }
    }
}

/// The thrust allocator of one vessel. Holds its two clarabel solvers, each built on its first
/// use and then updated with each demand (most runs never need one: the closed form and the
/// active sets answer, and building both was half a one-step case's cost on a worker), and
/// the last azimuth angles (kept while a thruster idles).
pub struct Allocator {
    layout: Layout,
    exact: Option<DefaultSolver<f64>>,
    relaxed: Option<DefaultSolver<f64>>,
    /// constraint right-hand side; its first three entries take each normalised demand
    rhs: Vec<f64>,
    last_angles: Vec<f64>,
    /// The last demand's optimum when it met the demand (normalised force-variables): the warm
    /// start of the next demand's active set.
    previous: Option<Vec<f64>>,
    /// ... and when it was beyond capability: the warm start of the relaxed problem.
    previous_saturated: Option<Vec<f64>>,
}

impl std::fmt::Debug for Allocator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Allocator")
            .field("actuators", &self.layout.actuators)
            .finish()
    }
}

pub(crate) fn solver_settings() -> DefaultSettings<f64> {
    // presolve off and every entry kept, so `update_b` is allowed on a built solver
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        input_sparse_dropzeros: false,
        tol_gap_abs: 1e-11,
        tol_gap_rel: 1e-11,
        tol_feas: 1e-11,
        max_iter: 100,
        ..DefaultSettings::default()
    }
}

/// Dense rows to a CSC matrix that keeps every listed entry (zeros too, so `update_b` stays legal).
pub(crate) fn csc(rows: &[Vec<f64>], n: usize) -> CscMatrix<f64> {
    let m = rows.len();
    let mut colptr = vec![0];
    let mut rowval = vec![];
    let mut nzval = vec![];
    for c in 0..n {
        for (r, row) in rows.iter().enumerate() {
            if row[c] != 0.0 {
                rowval.push(r);
                nzval.push(row[c]);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(m, n, colptr, rowval, nzval)
}

/// The diagonal matrix diag(d) in CSC form (zeros left out, as `csc` does): the quadratic
/// objectives' P.
pub(crate) fn diagonal_csc(diagonal: &[f64]) -> CscMatrix<f64> {
    let n = diagonal.len();
    let mut colptr = vec![0];
    let mut rowval = vec![];
    let mut nzval = vec![];
    for (c, &d) in diagonal.iter().enumerate() {
        if d != 0.0 {
            rowval.push(c);
            nzval.push(d);
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(n, n, colptr, rowval, nzval)
}

/// Constraint rows shared by the allocation and capability programs, for `extra` trailing
/// variables: the equality block first (B f in the first three rows, to be completed by the
/// caller), then the thrust bounds, then one second-order cone per azimuth.
pub(crate) struct ConeProgram {
    pub rows: Vec<Vec<f64>>,
    pub b: Vec<f64>,
    pub cones: Vec<SupportedConeT<f64>>,
    pub n: usize,
    /// index of each actuator's first variable
    pub offsets: Vec<usize>,
}

fn cone_program(layout: &Layout, extra: usize) -> ConeProgram {
    let n = layout.n_cone_vars() + extra;
    let mut offsets = vec![];
    let mut offset = 0;
    for a in &layout.actuators {
        offsets.push(offset);
        offset += if a.kind == ThrusterKind::Azimuth {
            3
        } else {
            1
        };
    }
    let mut rows = vec![vec![0.0; n]; 3];
    let scale = layout.force_scale;
    let mut col = 0;
    for (a, &o) in layout.actuators.iter().zip(&offsets) {
        match a.kind {
            ThrusterKind::Azimuth => {
                for (r, row) in rows.iter_mut().enumerate() {
                    row[o] = layout.b[(r, col)];
                    row[o + 1] = layout.b[(r, col + 1)];
                }
                col += 2;
            }
            ThrusterKind::Tunnel | ThrusterKind::ShaftLine => {
                for (r, row) in rows.iter_mut().enumerate() {
                    row[o] = layout.b[(r, col)];
                }
                col += 1;
            }
        }
    }
    let mut b = vec![0.0; 3];
    let mut bounds = 0;
    for (a, &o) in layout.actuators.iter().zip(&offsets) {
        let limit = a.max_thrust / scale;
        let thrust = if a.kind == ThrusterKind::Azimuth {
            o + 2
        } else {
            o
        };
        let mut row = vec![0.0; n];
        row[thrust] = 1.0;
        rows.push(row);
        b.push(limit);
        bounds += 1;
        if a.kind != ThrusterKind::Azimuth {
            let mut row = vec![0.0; n];
            row[thrust] = -1.0;
            rows.push(row);
            b.push(limit);
            bounds += 1;
        }
    }
    let mut cones = vec![ZeroConeT(3), NonnegativeConeT(bounds)];
    for (a, &o) in layout.actuators.iter().zip(&offsets) {
        if a.kind == ThrusterKind::Azimuth {
            // s = (T, X, Y) in the second-order cone
            for k in [2, 0, 1] {
                let mut row = vec![0.0; n];
                row[o + k] = -1.0;
                rows.push(row);
                b.push(0.0);
            }
            cones.push(SecondOrderConeT(3));
        }
    }
    ConeProgram {
        rows,
        b,
        cones,
        n,
        offsets,
    }
}

fn objective_matrix(layout: &Layout, prog: &ConeProgram, slack_weight: [f64; 3]) -> CscMatrix<f64> {
    let n = prog.n;
    let mut diagonal = vec![0.0; n];
    // w_i (X_i^2 + Y_i^2) equals w_i T_i^2 at the optimum (T_i sits on its cone) and, unlike
    // T_i^2, is strongly convex in the forces, which pins them down to the solver's tolerance.
    for (a, &o) in layout.actuators.iter().zip(&prog.offsets) {
        match a.kind {
            ThrusterKind::Azimuth => {
                diagonal[o] = 2.0 * a.weight;
                diagonal[o + 1] = 2.0 * a.weight;
            }
            ThrusterKind::Tunnel | ThrusterKind::ShaftLine => diagonal[o] = 2.0 * a.weight,
        }
    }
    for (d, w) in diagonal
        .iter_mut()
        .skip(layout.n_cone_vars())
        .zip(slack_weight)
    {
        *d = 2.0 * w;
    }
    diagonal_csc(&diagonal)
}

fn build_solver(layout: &Layout, with_slack: bool) -> Result<DefaultSolver<f64>, AllocationError> {
    let extra = if with_slack { 3 } else { 0 };
    let mut prog = cone_program(layout, extra);
    if with_slack {
        for k in 0..3 {
            prog.rows[k][layout.n_cone_vars() + k] = 1.0;
        }
    }
    let p = objective_matrix(layout, &prog, SLACK_WEIGHT);
    let a = csc(&prog.rows, prog.n);
    let q = vec![0.0; prog.n];
    DefaultSolver::new(&p, &q, &a, &prog.b, &prog.cones, solver_settings())
        .map_err(|e| AllocationError::Solver(format!("{e:?}")))
}

impl Allocator {
    pub fn new(vessel: &Vessel) -> Result<Allocator, AllocationError> {
        Allocator::from_actuators(&actuators(vessel))
    }

    pub fn from_actuators(actuators: &[Actuator]) -> Result<Allocator, AllocationError> {
        let layout = Layout::new(actuators).ok_or(AllocationError::Underactuated)?;
        let last_angles = actuators
            .iter()
            .map(|a| {
                if a.kind != ThrusterKind::Azimuth {
                    one_dimensional_angle(a.kind)
                } else {
                    0.0
                }
            })
            .collect();
        let rhs = cone_program(&layout, 0).b;
        Ok(Allocator {
            layout,
            exact: None,
            relaxed: None,
            rhs,
            last_angles,
            previous: None,
            previous_saturated: None,
        })
    }

    pub fn actuators(&self) -> &[Actuator] {
        &self.layout.actuators
    }

    /// Allocates the demand tau_R = (X, Y, N) (N, N, N m).
    pub fn allocate(&mut self, tau: [f64; 3]) -> Result<Allocation, AllocationError> {
        check_demand(tau)?;
        let target = self.layout.normalise(tau);
        let least_norm = self.least_norm(target);
        if self.within_bounds(&least_norm) {
            return Ok(self.finish(&least_norm, [0.0; 3], Method::ClosedForm));
        }
        // guesses of the active bounds, each refined on this demand's KKT conditions and kept
        // when optimal: the previous demand's (demands move little between controller steps),
        // then the thrusters the least-norm answer overdrives, held at their bounds
        if let Some(previous) = self.previous.take()
            && let Some(forces) = self.layout.polish(&previous, target, None, true)
        {
            return Ok(self.finish(&forces, [0.0; 3], Method::ActiveSet));
        }
        let clipped = self.layout.clip(least_norm);
        if let Some(forces) = self.layout.polish(&clipped, target, None, true) {
            return Ok(self.finish(&forces, [0.0; 3], Method::ActiveSet));
        }
        // beyond capability: the relaxed problem's optimum from the same kind of guesses, kept
        // only with a certificate that no allocation meets the demand
        let guesses = [self.previous_saturated.take(), Some(clipped)];
        for start in guesses.into_iter().flatten() {
            if let Some(forces) = self.layout.polish(&start, target, Some(SLACK_WEIGHT), true) {
                let delivered = self.layout.apply(&forces);
                let slack: [f64; 3] = std::array::from_fn(|k| target[k] - delivered[k]);
                if self.layout.proves_infeasible(&slack, target) {
                    return Ok(self.finish(&forces, slack, Method::ConeWithSlack));
                }
            }
        }
        self.allocate_cone(tau)
    }

    /// The cone program alone, skipping the closed form (for tests and benchmarks).
    pub fn allocate_cone(&mut self, tau: [f64; 3]) -> Result<Allocation, AllocationError> {
        check_demand(tau)?;
        let target = self.layout.normalise(tau);
        self.rhs[..3].copy_from_slice(&target);
        let exact = built(&mut self.exact, &self.layout, false)?;
        if matches!(
            solve(exact, &self.rhs)?,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        ) {
            let raw = forces_from(&self.layout, &exact.solution.x);
            let forces = self
                .layout
                .polish(&raw, target, None, false)
                .unwrap_or_else(|| self.layout.clip(raw));
            return Ok(self.finish(&forces, [0.0; 3], Method::Cone));
        }
        let relaxed = built(&mut self.relaxed, &self.layout, true)?;
        let status = solve(relaxed, &self.rhs)?;
        if !matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
            return Err(AllocationError::Solver(format!("{status:?}")));
        }
        let raw = forces_from(&self.layout, &relaxed.solution.x);
        let forces = self
            .layout
            .polish(&raw, target, Some(SLACK_WEIGHT), false)
            .unwrap_or_else(|| self.layout.clip(raw));
        let delivered = self.layout.apply(&forces);
        let slack = std::array::from_fn(|k| target[k] - delivered[k]);
        Ok(self.finish(&forces, slack, Method::ConeWithSlack))
    }

    /// The weighted least-norm solution of B f = target, bounds ignored.
    fn least_norm(&self, target: [f64; 3]) -> Vec<f64> {
        self.layout.least_norm.forces(target)
    }

    /// Whether every thruster's thrust is within its bound.
    fn within_bounds(&self, forces: &[f64]) -> bool {
        let mut col = 0;
        for a in &self.layout.actuators {
            let limit = a.max_thrust / self.layout.force_scale * (1.0 + BOUND_TOLERANCE);
            let thrust = match a.kind {
                ThrusterKind::Azimuth => forces[col].hypot(forces[col + 1]),
                ThrusterKind::Tunnel | ThrusterKind::ShaftLine => forces[col].abs(),
            };
            if thrust > limit {
                return false;
            }
            col += if a.kind == ThrusterKind::Azimuth {
                2
            } else {
                1
            };
        }
        true
    }

    fn finish(&mut self, forces: &[f64], slack: [f64; 3], method: Method) -> Allocation {
        let scale = self.layout.force_scale;
        let mut thrusters = vec![];
        let mut objective = 0.0;
        let mut col = 0;
        for (i, a) in self.layout.actuators.iter().enumerate() {
            let setpoint = match a.kind {
                ThrusterKind::Azimuth => {
                    let (fx, fy) = (forces[col] * scale, forces[col + 1] * scale);
                    col += 2;
                    let thrust = fx.hypot(fy);
                    // an idle azimuth keeps its last angle instead of spinning to atan2(0, 0)
                    let angle = if thrust > 1e-9 * a.max_thrust {
                        fy.atan2(fx)
                    } else {
                        self.last_angles[i]
                    };
                    ThrusterSetpoint {
                        thrust,
                        angle,
                        fx,
                        fy,
                    }
                }
                kind @ (ThrusterKind::Tunnel | ThrusterKind::ShaftLine) => {
                    let t = forces[col] * scale;
                    col += 1;
                    let along_y = kind == ThrusterKind::Tunnel;
                    ThrusterSetpoint {
                        thrust: t,
                        angle: one_dimensional_angle(kind),
                        fx: if along_y { 0.0 } else { t },
                        fy: if along_y { t } else { 0.0 },
                    }
                }
            };
            self.last_angles[i] = setpoint.angle;
            objective += a.weight * (setpoint.thrust / scale).powi(2);
            thrusters.push(setpoint);
        }
        let delivered_normalised = self.layout.apply(forces);
        objective += (0..3)
            .map(|k| SLACK_WEIGHT[k] * slack[k] * slack[k])
            .sum::<f64>();
        let saturated = method == Method::ConeWithSlack;
        self.previous = (!saturated).then(|| forces.to_vec());
        self.previous_saturated = saturated.then(|| forces.to_vec());
        Allocation {
            thrusters,
            delivered: self.layout.denormalise(delivered_normalised),
            objective,
            saturated: method == Method::ConeWithSlack,
            method,
        }
    }
}

/// The fixed axis of a one-dimensional thruster: +y for a tunnel, +x for a shaft line.
fn one_dimensional_angle(kind: ThrusterKind) -> f64 {
    if kind == ThrusterKind::Tunnel {
        std::f64::consts::FRAC_PI_2
    } else {
        0.0
    }
}

fn check_demand(tau: [f64; 3]) -> Result<(), AllocationError> {
    match first_non_finite(tau) {
        Some((index, value)) => Err(AllocationError::NonFiniteDemand { index, value }),
        None => Ok(()),
    }
}

/// Force-variables (X_i, Y_i per azimuth, T_j per tunnel) from cone-program variables.
fn forces_from(layout: &Layout, x: &[f64]) -> Vec<f64> {
    let mut forces = vec![];
    let mut o = 0;
    for a in &layout.actuators {
        match a.kind {
            ThrusterKind::Azimuth => {
                forces.extend([x[o], x[o + 1]]);
                o += 3;
            }
            ThrusterKind::Tunnel | ThrusterKind::ShaftLine => {
                forces.push(x[o]);
                o += 1;
            }
        }
    }
    forces
}

/// The first component of a force (X, Y, N) that is not a finite number, with its index.
pub(crate) fn first_non_finite(v: [f64; 3]) -> Option<(usize, f64)> {
    v.iter().position(|x| !x.is_finite()).map(|i| (i, v[i]))
}

/// The solver in `slot`, built first if it is not yet.
fn built<'a>(
    slot: &'a mut Option<DefaultSolver<f64>>,
    layout: &Layout,
    with_slack: bool,
) -> Result<&'a mut DefaultSolver<f64>, AllocationError> {
    match slot {
        Some(solver) => Ok(solver),
        None => Ok(slot.insert(build_solver(layout, with_slack)?)),
    }
}

fn solve(solver: &mut DefaultSolver<f64>, b: &Vec<f64>) -> Result<SolverStatus, AllocationError> {
    solver
        .update_b(b)
        .map_err(|e| AllocationError::Solver(e.to_string()))?;
    solver.solve();
    Ok(solver.solution.status)
}

/// Normalised configuration and cone constraints for the capability program (`capability/static_capability.rs`).
pub(crate) struct CapabilityProgram {
    pub program: ConeProgram,
    pub force_scale: f64,
    pub moment_scale: f64,
}

pub(crate) fn capability_program(actuators: &[Actuator]) -> Option<CapabilityProgram> {
    let layout = Layout::new(actuators)?;
    Some(CapabilityProgram {
        program: cone_program(&layout, 1),
        force_scale: layout.force_scale,
        moment_scale: layout.moment_scale,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `diagonal_csc` is `csc` of the dense diagonal matrix, zeros left out alike.
    #[test]
    fn the_diagonal_builder_is_the_dense_builder_on_a_diagonal() {
        let diagonal = [2.0, 0.0, 0.5, 3.0, 0.0];
        let n = diagonal.len();
        let dense: Vec<Vec<f64>> = (0..n)
            .map(|r| {
                (0..n)
                    .map(|c| if r == c { diagonal[r] } else { 0.0 })
                    .collect()
            })
            .collect();
        let (a, b) = (diagonal_csc(&diagonal), csc(&dense, n));
        assert_eq!((a.m, a.n), (b.m, b.n));
        assert_eq!(a.colptr, b.colptr);
        assert_eq!(a.rowval, b.rowval);
        assert_eq!(a.nzval, b.nzval);
    }

    /// Clarabel starts every solve afresh: a cone answer does not depend on what the solver
    /// solved before. A used allocator's cone answers equal a fresh one's to the bit, within and
    /// beyond capability. (Building a solver on first use changes no answer either way: a solver
    /// is still built before its first solve from the same program, and solves in the same
    /// order.)
    #[test]
    fn a_cone_answer_does_not_depend_on_what_the_solver_solved_before() {
        let vessel = Vessel::builtin("tug-model").expect("built in");
        // N, N, N m on a 1:30 model: the thrusters give 0.55, 0.55 and 0.3 N
        let demands = [
            [0.4, 0.1, 0.02],
            [-0.3, 0.25, -0.08],
            [4.0, -3.0, 0.6],
            [0.05, 0.6, 0.15],
        ];
        let mut used = Allocator::new(&vessel).expect("allocator");
        for tau in demands.iter().rev() {
            used.allocate_cone(*tau).expect("allocates");
        }
        let mut saturated = 0;
        for tau in demands {
            let mut fresh = Allocator::new(&vessel).expect("allocator");
            let (a, b) = (
                fresh.allocate_cone(tau).expect("allocates"),
                used.allocate_cone(tau).expect("allocates"),
            );
            assert_eq!(a.delivered, b.delivered, "{tau:?}");
            assert_eq!(a.objective.to_bits(), b.objective.to_bits(), "{tau:?}");
            assert_eq!(a.saturated, b.saturated, "{tau:?}");
            saturated += usize::from(a.saturated);
        }
        assert!(saturated > 0 && saturated < demands.len(), "{saturated}");
    }
}
