//! Static DP capability polar (the seed paper's section 4.2, DNV-ST-0111 Level 1 style).
//!
//! Per direction, the largest wind speed whose mean environmental load the thrusters can
//! balance with the allocator's constraints (eq. 21-22 with the cone relaxation). The vessel
//! heads 0; the environment comes from the direction (relative = absolute).
//! - Wind alone: the load scales with V^2, so one cone program per direction gives the answer:
//!   maximise lambda subject to B f + lambda k L_1 = 0 and the thrust cones, where L_1 is the load
//!   of a 1 m/s wind and k the dynamic-allowance factor; V_lim = sqrt(lambda*).
//! - With current and waves from the DNV-ST-0111 Level 1 table (collinear, tied to the wind
//!   speed): bisection on V, each step asking the same program whether the load fits (lambda* >= 1).

use clarabel::solver::{DefaultSolver, IPSolver, SolverStatus};
use serde::{Deserialize, Serialize};

use crate::allocation::paper::{Actuator, actuators, capability_program, csc, solver_settings};
use crate::base::units::mps_to_knots;
use crate::environment::{EnvironmentAt, level1_conditions, level1_max_wind};
use crate::plant::Plant;
use crate::vessel::Vessel;

/// Relative resolution of the bisection on wind speed.
const BISECTION_TOLERANCE: f64 = 1e-9;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct StaticOptions {
    pub directions_deg: Vec<f64>,
    /// Add the DNV-ST-0111 Level 1 current and waves that go with each wind speed.
    pub current_and_waves: bool,
    /// Factor on the environmental load (DNV Level 1 uses 1.25; the paper 1.0).
    pub dynamic_allowance: f64,
}

impl Default for StaticOptions {
    fn default() -> Self {
        StaticOptions {
            directions_deg: (0..36).map(|i| f64::from(i) * 10.0).collect(),
            current_and_waves: false,
            dynamic_allowance: 1.0,
        }
    }
}

/// The polar: per direction the limit wind speed; `None` where no limit exists (no load from
/// that direction, or, with the Level 1 table, the vessel holds beyond the table's last row).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct StaticPolar {
    pub vessel: String,
    pub directions_deg: Vec<f64>,
    pub limit_wind_kn: Vec<Option<f64>>,
    pub limit_wind_mps: Vec<Option<f64>>,
}

#[derive(Debug, thiserror::Error)]
pub enum CapabilityError {
    #[error("directions_deg: {0}")]
    Directions(String),
    #[error("dynamic_allowance: must be a finite number >= 1, got {0}")]
    Allowance(f64),
    #[error("the vessel cannot produce every combination of surge, sway and yaw")]
    Underactuated,
    #[error(transparent)]
    Plant(#[from] crate::plant::PlantError),
    #[error("the cone solver failed at {direction_deg} deg: {status}")]
    Solver { direction_deg: f64, status: String },
}

/// Computes the static polar of a vessel.
pub fn static_polar(
    vessel: &Vessel,
    options: &StaticOptions,
) -> Result<StaticPolar, CapabilityError> {
    check_options(options)?;
    let plant = Plant::new(vessel)?;
    let actuators = actuators(vessel);
    let mut limits = vec![];
    for &direction_deg in &options.directions_deg {
        let from = direction_deg.to_radians();
        let fits = |load: [f64; 3]| {
            max_load_scale(&actuators, scaled(load, options.dynamic_allowance)).map_err(|status| {
                CapabilityError::Solver {
                    direction_deg,
                    status,
                }
            })
        };
        let limit = if options.current_and_waves {
            level1_limit(&plant, vessel.froude_scale, from, fits)?
        } else {
            let unit = plant.environment_load(&EnvironmentAt::wind(1.0, from), 0.0, [0.0; 3]);
            fits(unit)?.map(f64::sqrt)
        };
        limits.push(limit);
    }
    Ok(StaticPolar {
        vessel: vessel.name.clone(),
        directions_deg: options.directions_deg.clone(),
        limit_wind_kn: limits.iter().map(|l| l.map(mps_to_knots)).collect(),
        limit_wind_mps: limits,
    })
}

/// A CSV field, quoted when it holds a comma, a quote or a line break (RFC 4180).
pub fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// A polar as CSV: a header row, then one row per direction; a missing limit is an empty cell.
pub fn polar_csv(header: &[&str], directions_deg: &[f64], columns: &[&[Option<f64>]]) -> String {
    let mut csv = header.join(",");
    csv.push('\n');
    for (i, d) in directions_deg.iter().enumerate() {
        csv.push_str(&d.to_string());
        for column in columns {
            csv.push(',');
            if let Some(Some(v)) = column.get(i) {
                csv.push_str(&v.to_string());
            }
        }
        csv.push('\n');
    }
    csv
}

impl StaticPolar {
    pub fn to_csv(&self) -> String {
        polar_csv(
            &["direction_deg", "limit_wind_kn", "limit_wind_mps"],
            &self.directions_deg,
            &[&self.limit_wind_kn, &self.limit_wind_mps],
        )
    }
}

fn check_options(options: &StaticOptions) -> Result<(), CapabilityError> {
    if options.directions_deg.is_empty() {
        return Err(CapabilityError::Directions(
            "must list at least one direction".into(),
        ));
    }
    if let Some(bad) = options.directions_deg.iter().find(|d| !d.is_finite()) {
        return Err(CapabilityError::Directions(format!(
            "must be finite numbers, got {bad}"
        )));
    }
    let k = options.dynamic_allowance;
    if !(k.is_finite() && k >= 1.0) {
        return Err(CapabilityError::Allowance(k));
    }
    Ok(())
}

fn scaled(load: [f64; 3], k: f64) -> [f64; 3] {
    [load[0] * k, load[1] * k, load[2] * k]
}

/// Bisection on the wind speed with the Level 1 current and waves tied to it.
fn level1_limit(
    plant: &Plant,
    froude_scale: f64,
    from: f64,
    fits: impl Fn([f64; 3]) -> Result<Option<f64>, CapabilityError>,
) -> Result<Option<f64>, CapabilityError> {
    let load_at = |v: f64| {
        let c = level1_conditions(v, froude_scale);
        let env = EnvironmentAt {
            wind_speed: v,
            wind_from: from,
            current_speed: c.current_mps,
            current_from: from,
            hs: c.hs_m,
            tp: c.tp_s,
            waves_from: from,
            slow_drift: 0.0,
        };
        plant.environment_load(&env, 0.0, [0.0; 3])
    };
    let holds = |v: f64| -> Result<bool, CapabilityError> {
        Ok(fits(load_at(v))?.is_none_or(|scale| scale >= 1.0))
    };
    let top = level1_max_wind(froude_scale);
    if holds(top)? {
        return Ok(None);
    }
    let (mut lo, mut hi) = (0.0, top);
    while hi - lo > BISECTION_TOLERANCE * top {
        let mid = 0.5 * (lo + hi);
        if holds(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Some(0.5 * (lo + hi)))
}

/// The largest lambda such that the thrusters balance lambda * load, or `None` when there is no
/// bound (a zero load). `Err` carries the solver status when clarabel fails.
pub fn max_load_scale(actuators: &[Actuator], load: [f64; 3]) -> Result<Option<f64>, String> {
    if load.iter().all(|&v| v == 0.0) {
        return Ok(None);
    }
    let cap = capability_program(actuators).ok_or("underactuated")?;
    let mut prog = cap.program;
    let n = prog.n;
    let normalised = [
        load[0] / cap.force_scale,
        load[1] / cap.force_scale,
        load[2] / cap.moment_scale,
    ];
    for (row, value) in prog.rows.iter_mut().zip(normalised) {
        row[n - 1] = value;
    }
    let a = csc(&prog.rows, n);
    let p = csc(&vec![vec![0.0; n]; n], n);
    let mut q = vec![0.0; n];
    q[n - 1] = -1.0;
    let mut solver = DefaultSolver::new(&p, &q, &a, &prog.b, &prog.cones, solver_settings())
        .map_err(|e| format!("{e:?}"))?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(Some(solver.solution.x[n - 1])),
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => Ok(None),
        other => Err(format!("{other:?}")),
    }
}
