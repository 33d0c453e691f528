//! DNV-ST-0111 Level 1 capability ([2.1.2]-[2.1.5] 2016; [2.2]-[2.5] 2021): per environmental
//! direction the DP number (the highest Table 2-1 row that the effective thrust balances together
//! with every row below it, [2.1.2.2]) and the limiting wind speed, for the intact vessel and for
//! the loss of each redundancy group; the combined worst case; the notation
//! DP capability-L1(A, B, C, D).
//!
//! Readings where the standard is silent (docs/model.md):
//! - limiting wind speed, m/s: the highest wind at which the vessel holds when Hs, Tp and the
//!   current between two Table 2-1 rows are interpolated linearly in the wind speed (found by
//!   bracketing between the DP number's row and the next); 11 holds to the table's end: the
//!   last row's wind (32.6 m/s at full scale) is reported.
//! - a condition "holds" when the largest scale of its design load (x 1.25) that the thrusters
//!   balance is at least 1.

use crate::allocation::sector::{SectorError, Solution};
use crate::base::validation::ValidationErrors;
pub use crate::capability::level1::results::*;
pub use crate::environment::level1_loads::level1_hull;
use crate::environment::level1_loads::{DYNAMIC_FACTOR, Level1Hull, SeaState};
use crate::environment::level2_loads::LoadModel;
use crate::environment::table_2_1::{EnvironmentRow, notation, sea_at_wind, table_2_1, worst_case};
use crate::thrust::Edition;
use crate::thrust::nominal_thrust::BETA_MISC;
use crate::thrust::thruster_sets::{ConditionBase, ConditionSets, nominal};
use crate::vessel::Vessel;
use crate::vessel::power::Condition;

/// Resolution of the limiting wind speed, as a fraction of the table's largest wind: 0.01 m/s
/// at full scale (32.6 m/s).
const WIND_TOLERANCE: f64 = 3e-4;
/// What binds where the vessel holds no weather at all from a direction.
pub const NO_DIRECTION: &str =
    "no allocation: the live thrusters cannot produce this load's direction at any size";

/// A thruster or pool at least this utilised at the limit is reported as binding.
const BINDING: f64 = 0.995;

#[derive(Debug, thiserror::Error)]
pub enum Level1Error {
    #[error("{0}")]
    Missing(ValidationErrors),
    #[error("directions_deg: {0}")]
    Directions(String),
    #[error("dynamic_factor: {0}")]
    DynamicFactor(String),
    #[error("the allocator failed at {direction_deg} deg: {source}")]
    Solver {
        direction_deg: f64,
        source: SectorError,
    },
}

/// One direction of one condition: its DP number, limiting wind and the state at the limit.
pub struct DirectionResult {
    dp_number: u8,
    limit_wind_mps: f64,
    detail: DirectionDetail,
}

struct Analysis<'a> {
    vessel: &'a Vessel,
    edition: Edition,
    /// Level 1's formulas, or Level 2's tables, and the factors on them.
    loads: LoadModel<'a>,
    rows: Vec<EnvironmentRow>,
}

impl Analysis<'_> {
    /// Whether the design load at `sea` from `from` is balanced (a zero load always is).
    fn holds(&self, base: &ConditionBase, sea: &SeaState, from: f64) -> Result<bool, SectorError> {
        let design = self.loads.design(&self.loads.loads(sea, from));
        if design.iter().all(|&v| v == 0.0) {
            return Ok(true);
        }
        let sets = base.at(self.vessel, self.edition, sea, from);
        Ok(sets.config.balances(design)?.is_some())
    }

    fn direction(
        &self,
        base: &ConditionBase,
        direction_deg: f64,
    ) -> Result<DirectionResult, SectorError> {
        let from = direction_deg.to_radians();
        let mut dp_number = 0;
        for row in &self.rows[1..] {
            if self.holds(base, &row.sea, from)? {
                dp_number = row.dp_number;
            } else {
                break;
            }
        }
        let n = usize::from(dp_number);
        let limit = if self.holds_to_the_end(dp_number) {
            self.rows[n].sea.wind_mps
        } else {
            self.limit_between(
                base,
                from,
                self.rows[n].sea.wind_mps,
                self.rows[n + 1].sea.wind_mps,
            )?
        };
        let detail = self.detail(base, direction_deg, dp_number, limit)?;
        Ok(DirectionResult {
            dp_number,
            limit_wind_mps: limit,
            detail,
        })
    }

    /// Whether DP number `dp_number` is the table's last row: no limit lies beyond it.
    fn holds_to_the_end(&self, dp_number: u8) -> bool {
        usize::from(dp_number) + 1 >= self.rows.len()
    }

    /// The highest wind in [lo, hi] that holds (lo holds, hi does not), by bisection on the
    /// interpolated table.
    fn limit_between(
        &self,
        base: &ConditionBase,
        from: f64,
        mut lo: f64,
        mut hi: f64,
    ) -> Result<f64, SectorError> {
        let tolerance = WIND_TOLERANCE * self.rows.last().map_or(1.0, |r| r.sea.wind_mps);
        while hi - lo > tolerance {
            let mid = 0.5 * (lo + hi);
            if self.holds(base, &sea_at_wind(&self.rows, mid), from)? {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        // below the resolution nothing holds: a load of a few newtons passes the feasibility
        // tolerances of any direction
        Ok(if lo < tolerance { 0.0 } else { lo })
    }

    fn detail(
        &self,
        base: &ConditionBase,
        direction_deg: f64,
        dp_number: u8,
        limit: f64,
    ) -> Result<DirectionDetail, SectorError> {
        let from = direction_deg.to_radians();
        let sea = sea_at_wind(&self.rows, limit);
        let loads = self.loads.loads(&sea, from);
        let sets = base.at(self.vessel, self.edition, &sea, from);
        let design = self.loads.design(&loads);
        // the state at the limit: the allocation that balances the design load there (the only
        // one at an exact limit); where the table's last row holds with thrust to spare, the
        // least-effort one
        let allocation = if design.iter().all(|&v| v == 0.0) {
            None
        } else if self.holds_to_the_end(dp_number) {
            sets.config.allocate(design.map(|v| -v))?
        } else {
            sets.config.allocation_at_limit(design)?
        };
        let mut binding = vec![];
        if let Some(a) = &allocation {
            for (k, share) in a.shares.iter().enumerate() {
                if share.utilisation >= BINDING {
                    binding.push(sets.config.thrusters[k].name.clone());
                }
            }
        }
        let mut thrusters = vec![];
        for (k, t) in self.vessel.thrusters.iter().enumerate() {
            let slot = sets.index.iter().position(|&i| i == k);
            let share = slot.and_then(|s| allocation.as_ref().map(|a| a.shares[s]));
            let (fx, fy) = share.map_or((0.0, 0.0), |s| (s.fx, s.fy));
            let angle = fy.atan2(fx);
            thrusters.push(ThrusterAtLimit {
                name: t.name.clone(),
                alive: slot.is_some(),
                utilisation: share.map_or(0.0, |s| s.utilisation),
                thrust_n: fx.hypot(fy),
                angle_deg: angle.to_degrees(),
                loss_factor: slot.map_or(0.0, |s| sets.beta[s] * base.profiles[k].factor(angle)),
                power_kw: share.map_or(0.0, |s| s.power_kw),
            });
        }
        let switchboards = self.pools_at_limit(&sets, allocation.as_ref(), &mut binding);
        if limit <= 0.0 {
            // not even the lightest weather holds: the thrusters left cannot produce the load's
            // direction at all (forbidden zones, too few thrusters), whatever its size
            binding.push(NO_DIRECTION.to_string());
        }
        Ok(DirectionDetail {
            direction_deg,
            dp_number,
            limit_wind_mps: limit,
            wind_mps: sea.wind_mps,
            current_mps: sea.current_mps,
            hs_m: sea.hs_m,
            tp_s: sea.tp_s,
            wind_load: loads.wind,
            current_load: loads.current,
            wave_load: loads.waves,
            design_load: design,
            binding,
            thrusters,
            switchboards,
        })
    }

    fn pools_at_limit(
        &self,
        sets: &ConditionSets,
        allocation: Option<&Solution>,
        binding: &mut Vec<String>,
    ) -> Vec<SwitchboardAtLimit> {
        let Some(power) = &self.vessel.power else {
            return vec![];
        };
        let used = |solution: Option<&Solution>, pool: usize| -> f64 {
            solution.map_or(0.0, |s| {
                s.shares
                    .iter()
                    .zip(&sets.config.thrusters)
                    .filter(|(_, t)| t.power.is_some_and(|p| p.pool == pool))
                    .map(|(sh, _)| sh.power_kw)
                    .sum()
            })
        };
        sets.pools
            .iter()
            .enumerate()
            .map(|(k, pool)| {
                let name = pool
                    .switchboards
                    .iter()
                    .map(|&s| power.switchboards[s].name.as_str())
                    .collect::<Vec<_>>()
                    .join(" + ");
                let kw = used(allocation, k);
                if kw >= BINDING * pool.available_kw {
                    binding.push(format!("power {name}"));
                }
                SwitchboardAtLimit {
                    name,
                    power_kw: kw,
                    available_kw: pool.available_kw,
                    utilisation: kw / pool.available_kw.max(f64::MIN_POSITIVE),
                }
            })
            .collect()
    }

    fn case(
        &self,
        condition: &Condition,
        directions_deg: &[f64],
        map: &impl DirectionMap,
    ) -> Result<Vec<DirectionResult>, Level1Error> {
        let base = ConditionBase::new(self.vessel, self.edition, condition);
        map.map(directions_deg, &|d| {
            self.direction(&base, d)
                .map_err(|source| Level1Error::Solver {
                    direction_deg: d,
                    source,
                })
        })
    }
}

/// How the directions of one condition are computed: one after the other here
/// ([`InOrder`]), on all cores with the `parallel` feature (`crate::work::parallel::AllCores`). The
/// result is the same either way: each direction depends on its inputs only.
pub trait DirectionMap {
    fn map<T: Send>(
        &self,
        directions_deg: &[f64],
        f: &(dyn Fn(f64) -> Result<T, Level1Error> + Sync),
    ) -> Result<Vec<T>, Level1Error>;
}

/// The directions one after the other on the calling thread.
pub struct InOrder;

impl DirectionMap for InOrder {
    fn map<T: Send>(
        &self,
        directions_deg: &[f64],
        f: &(dyn Fn(f64) -> Result<T, Level1Error> + Sync),
    ) -> Result<Vec<T>, Level1Error> {
        directions_deg.iter().map(|&d| f(d)).collect()
    }
}

fn case_doc(results: Vec<DirectionResult>) -> Case {
    Case {
        dp_number: results.iter().map(|r| r.dp_number).collect(),
        limit_wind_mps: results.iter().map(|r| r.limit_wind_mps).collect(),
        details: results.into_iter().map(|r| r.detail).collect(),
    }
}

fn check_directions(directions_deg: &[f64]) -> Result<(), Level1Error> {
    if directions_deg.is_empty() {
        return Err(Level1Error::Directions(
            "must list at least one direction".into(),
        ));
    }
    if let Some(bad) = directions_deg.iter().find(|d| !d.is_finite()) {
        return Err(Level1Error::Directions(format!(
            "must be finite numbers, got {bad}"
        )));
    }
    if directions_deg.len() > 3600 {
        return Err(Level1Error::Directions(format!(
            "at most 3600 directions, got {}",
            directions_deg.len()
        )));
    }
    Ok(())
}

/// The vessel's DNV-ST-0111 Level 1 capability, on the calling thread.
pub fn level1(vessel: &Vessel, options: &Level1Options) -> Result<Level1Report, Level1Error> {
    level1_with(vessel, options, &InOrder)
}

/// [`level1`] with the directions of each condition computed by `map`.
pub fn level1_with(
    vessel: &Vessel,
    options: &Level1Options,
    map: &impl DirectionMap,
) -> Result<Level1Report, Level1Error> {
    let factor = options.dynamic_factor;
    if !(factor.is_finite() && factor > 0.0) {
        return Err(Level1Error::DynamicFactor(format!(
            "must be a positive number (the standard's is {DYNAMIC_FACTOR}), got {factor}"
        )));
    }
    let hull = level1_hull(vessel).map_err(Level1Error::Missing)?;
    capability(vessel, options, LoadModel::level1(hull, factor), 1, map)
}

/// The capability with the loads of `loads`, its notation at Level `level` (1 or 2).
pub fn capability(
    vessel: &Vessel,
    options: &Level1Options,
    loads: LoadModel,
    level: u8,
    map: &impl DirectionMap,
) -> Result<Level1Report, Level1Error> {
    check_directions(&options.directions_deg)?;
    let analysis = Analysis {
        vessel,
        edition: options.edition,
        loads,
        rows: table_2_1(vessel.froude_scale),
    };
    let conditions = vessel.conditions();
    let dirs = &options.directions_deg;
    let intact = case_doc(analysis.case(&conditions[0], dirs, map)?);
    let mut failures = vec![];
    for condition in &conditions[1..] {
        let case = case_doc(analysis.case(condition, dirs, map)?);
        failures.push(Failure {
            group: condition.group.clone().unwrap_or_default(),
            dp_number: case.dp_number,
            limit_wind_mps: case.limit_wind_mps,
            details: case.details,
        });
    }
    let worst = combined_worst_case(failures.iter().map(Failure::curve));
    let numbers = notation(
        dirs,
        &intact.dp_number,
        worst.as_ref().map(|w| w.dp_number.as_slice()),
    );
    Ok(Level1Report {
        vessel: vessel.name.clone(),
        edition: options.edition,
        froude_scale: vessel.froude_scale,
        directions_deg: dirs.clone(),
        notation: numbers.label(level),
        numbers: numbers.into(),
        intact,
        failures,
        worst_case: worst,
        thrusters: thruster_summaries(vessel, options.edition),
        hull: hull_summary(vessel, &analysis.loads.hull),
        environment: analysis
            .rows
            .iter()
            .map(|r| EnvironmentDoc {
                dp_number: r.dp_number,
                wind_mps: r.sea.wind_mps,
                hs_m: r.sea.hs_m,
                tp_s: r.sea.tp_s,
                current_mps: r.sea.current_mps,
            })
            .collect(),
        simulatable: vessel.is_simulatable(),
        dynamic_factor: analysis.loads.factors.wind,
    })
}

/// The combined worst case of failure cases `(group, DP number, limiting wind per direction)`:
/// per direction the lowest number, and of the groups giving it the one with the lowest wind.
/// None without failure cases. Level 1 and Level 3 both report it.
pub fn combined_worst_case<'a>(
    failures: impl IntoIterator<Item = (&'a str, &'a [u8], &'a [f64])>,
) -> Option<WorstCase> {
    let failures: Vec<_> = failures.into_iter().collect();
    if failures.is_empty() {
        return None;
    }
    let numbers: Vec<Vec<u8>> = failures.iter().map(|f| f.1.to_vec()).collect();
    let (dp_number, first) = worst_case(&numbers);
    let mut group = vec![];
    let mut limit = vec![];
    for (k, (&n, &g)) in dp_number.iter().zip(&first).enumerate() {
        let (g, wind) = failures
            .iter()
            .enumerate()
            .filter(|(_, f)| f.1[k] == n)
            .map(|(i, f)| (i, f.2[k]))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((g, failures[g].2[k]));
        group.push(failures[g].0.to_string());
        limit.push(wind);
    }
    Some(WorstCase {
        dp_number,
        limit_wind_mps: limit,
        group,
    })
}

fn thruster_summaries(vessel: &Vessel, edition: Edition) -> Vec<ThrusterSummary> {
    let intact = crate::thrust::thruster_sets::profiles(
        vessel,
        edition,
        &vec![true; vessel.thrusters.len()],
    );
    vessel
        .thrusters
        .iter()
        .zip(intact)
        .map(|(t, profile)| {
            let n = nominal(t, edition);
            ThrusterSummary {
                name: t.name.clone(),
                actuator_type: t.actuator_type(),
                x: t.x,
                y: t.y,
                z: t.z,
                diameter: t.diameter,
                power_kw: t.power_kw,
                switchboards: t.switchboards.clone(),
                nominal_thrust_n: n.ahead,
                nominal_thrust_astern_n: n.astern,
                effective_thrust_n: n.ahead * BETA_MISC,
                from_maker: t.max_thrust.is_some(),
                forbidden_sectors_deg: profile
                    .forbidden
                    .iter()
                    .map(|s| {
                        let from = (s.centre - s.half_width).to_degrees();
                        let to = (s.centre + s.half_width).to_degrees();
                        [from.rem_euclid(360.0), to.rem_euclid(360.0)]
                    })
                    .collect(),
            }
        })
        .collect()
}

fn hull_summary(vessel: &Vessel, h: &Level1Hull) -> HullSummary {
    HullSummary {
        loa: vessel.hull.loa,
        lpp: h.lpp,
        beam: h.beam,
        draft: h.draft,
        los: h.los,
        x_los: h.x_los,
        bow_angle_rad: h.bow_angle,
        c_wl_aft: h.c_wl_aft,
        skegs: vessel.hull.skegs.iter().map(|s| [s.x, s.y]).collect(),
        wind_frontal_area: h.wind_frontal_area,
        wind_lateral_area: h.wind_lateral_area,
        wind_x_lateral: h.wind_x_lateral,
        current_frontal_area: vessel.current.frontal_area.unwrap_or(h.beam * h.draft),
        current_lateral_area: h.current_lateral_area,
        current_x_lateral: h.current_x_lateral,
        rho_air: h.rho_air,
        rho_water: h.rho_water,
    }
}
