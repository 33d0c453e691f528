//! Thrust utilisation at one weather state and heading (IMCA M 140's utilisation envelope): the
//! design load of Level 1's formulas (the vessel's Level 2 coefficients where it has them) with
//! each load from its own direction, plus the external forces, against the thrust sets of each condition (intact, each redundancy group lost).
//!
//! - The total utilisation is 1 / lambda, lambda the largest scale of the design load that the
//!   condition's thrusters balance (`Configuration::max_load_scale`, exact to 1e-9): 1 at the
//!   limit, 0.5 where the load could double. It is infinite where the thrusters cannot produce
//!   the load's direction at all.
//! - Per thruster: its gross thrust over its largest in the direction used, in the least-effort
//!   allocation of the design load (eq. 20's weights) where that is balanced, else in the
//!   allocation at lambda times the load, which shows what binds.
//! - Per power pool: the power those allocations draw over what the pool gives thrusters.
//!
//! Thrust sets and losses are Level 1's ([3.1.8]-[3.1.9]): nominal thrust, beta_misc, the
//! ventilation of the site's waves from their own direction, forbidden sectors and interaction.

use crate::allocation::sector::{SectorError, Solution};
use crate::base::validation::ValidationErrors;
use crate::capability::site::weather::{ExternalForce, WeatherState};
use crate::environment::level1_loads::{DYNAMIC_FACTOR, Loads, level1_hull};
use crate::environment::level2_loads::LoadModel;
use crate::thrust::Edition;
use crate::thrust::thruster_sets::ConditionBase;
use crate::vessel::Vessel;

/// How the design load is made.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SiteOptions {
    pub edition: Edition,
    /// The factor on the environmental loads (not on the external force): Level 1's 1.25.
    pub dynamic_factor: f64,
    pub external: ExternalForce,
}

impl Default for SiteOptions {
    fn default() -> Self {
        SiteOptions {
            edition: Edition::default(),
            dynamic_factor: DYNAMIC_FACTOR,
            external: ExternalForce::default(),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum SiteError {
    #[error("{0}")]
    Missing(ValidationErrors),
    #[error("{0}")]
    Invalid(ValidationErrors),
    #[error("the allocator failed: {0}")]
    Solver(#[from] SectorError),
}

/// One condition of the vessel: `None` intact, else the redundancy group lost.
pub struct SiteCase {
    pub group: Option<String>,
    base: ConditionBase,
}

/// A vessel's conditions ready for utilisation questions at any weather and heading.
pub struct SiteModel<'a> {
    vessel: &'a Vessel,
    options: SiteOptions,
    /// Level 1's formulas, or the vessel's Level 2 tables where it has them, with the one
    /// dynamic factor of `options`.
    loads: LoadModel<'a>,
    pub cases: Vec<SiteCase>,
}

/// The utilisation of one condition at one heading (see the module's notes).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct HeadingUtilisation {
    /// The vessel's heading, deg (nautical).
    pub heading_deg: f64,
    /// 1 / the largest scale of the design load the thrusters balance; null where they cannot
    /// produce its direction at all.
    pub utilisation: Option<f64>,
    /// Per vessel thruster (null where lost in this condition), 0 to 1.
    pub thrusters: Vec<Option<f64>>,
    /// Per power pool of the condition: power drawn over power available to thrusters.
    pub pools: Vec<f64>,
    /// The design load, body axes (N, N, N m): the environment's times the dynamic factor plus
    /// the external force.
    pub design_load: [f64; 3],
}

impl<'a> SiteModel<'a> {
    pub fn new(vessel: &'a Vessel, options: SiteOptions) -> Result<SiteModel<'a>, SiteError> {
        let mut c = crate::base::validation::Checker::new();
        c.at("dynamic_factor", |c| {
            c.positive_at_most("", options.dynamic_factor, 10.0)
        });
        c.at("external", |c| options.external.check(c));
        c.finish().map_err(SiteError::Invalid)?;
        let hull = level1_hull(vessel).map_err(SiteError::Missing)?;
        let cases = vessel
            .conditions()
            .iter()
            .map(|condition| SiteCase {
                group: condition.group.clone(),
                base: ConditionBase::new(vessel, options.edition, condition),
            })
            .collect();
        Ok(SiteModel {
            vessel,
            options,
            loads: LoadModel::with_tables(hull, vessel.level2.as_ref(), options.dynamic_factor),
            cases,
        })
    }

    pub fn vessel(&self) -> &Vessel {
        self.vessel
    }

    pub fn options(&self) -> &SiteOptions {
        &self.options
    }

    /// The design load (body axes, N, N, N m) of weather `w` (full scale) on the vessel at
    /// heading `psi` (rad), and the weather at the vessel's scale.
    pub fn design_load(&self, w: &WeatherState, psi: f64) -> ([f64; 3], WeatherState) {
        let w = w.froude_scaled(self.vessel.froude_scale);
        let m = &self.loads;
        // each load from its own direction
        let loads = Loads {
            wind: m.wind(w.wind_mps, w.wind_from - psi),
            current: m.current(w.current_mps, w.current_from - psi),
            waves: m.waves(w.hs_m, w.tp_s, w.waves_from - psi),
        };
        let design = m.design(&loads);
        let external = self.options.external.in_body(psi);
        (std::array::from_fn(|k| design[k] + external[k]), w)
    }

    /// The largest scale of the design load that case `case` balances at heading psi (rad),
    /// with its allocation there; `None` where the load is zero or any scale of it is balanced.
    fn largest_scale(
        &self,
        case: usize,
        w: &WeatherState,
        psi: f64,
    ) -> Result<
        (
            Option<Solution>,
            [f64; 3],
            crate::thrust::thruster_sets::ConditionSets,
        ),
        SiteError,
    > {
        let (load, scaled) = self.design_load(w, psi);
        let sets = self.cases[case].base.at(
            self.vessel,
            self.options.edition,
            &scaled.sea_state(),
            scaled.waves_from - psi,
        );
        let largest = sets.config.max_load_scale(load)?;
        Ok((largest, load, sets))
    }

    /// The total utilisation of case `case` at weather `w` and heading psi (rad): 1 / the
    /// largest scale of the design load balanced (0 for no load, infinite for a direction the
    /// thrusters cannot produce).
    pub fn utilisation(&self, case: usize, w: &WeatherState, psi: f64) -> Result<f64, SiteError> {
        let (largest, _, _) = self.largest_scale(case, w, psi)?;
        Ok(largest.map_or(0.0, |s| utilisation_of_scale(s.value)))
    }

    /// Case `case`'s utilisation at heading `heading_deg` in full: the whole, each thruster and
    /// each pool.
    pub fn breakdown(
        &self,
        case: usize,
        w: &WeatherState,
        heading_deg: f64,
    ) -> Result<HeadingUtilisation, SiteError> {
        let psi = heading_deg.to_radians();
        let (largest, load, sets) = self.largest_scale(case, w, psi)?;
        let total = largest
            .as_ref()
            .map_or(0.0, |s| utilisation_of_scale(s.value));
        let allocation = if load.iter().all(|&v| v == 0.0) {
            None
        } else if total <= 1.0 {
            // the least-effort allocation, or (where it misses the load by the programs'
            // tolerance, at a limit) the one of the largest scale
            sets.config.allocate(load.map(|v| -v))?.or(largest)
        } else {
            largest
        };
        let mut thrusters = vec![None; self.vessel.thrusters.len()];
        let mut drawn = vec![0.0; sets.pools.len()];
        for (slot, &k) in sets.index.iter().enumerate() {
            let share = allocation.as_ref().map(|a| a.shares[slot]);
            thrusters[k] = Some(share.map_or(0.0, |s| s.utilisation));
            if let (Some(power), Some(s)) = (&sets.config.thrusters[slot].power, share) {
                drawn[power.pool] += s.power_kw;
            }
        }
        let pools = drawn
            .iter()
            .zip(&sets.config.pool_kw)
            .map(|(d, available)| if *available > 0.0 { d / available } else { 0.0 })
            .collect();
        Ok(HeadingUtilisation {
            heading_deg,
            utilisation: total.is_finite().then_some(total),
            thrusters,
            pools,
            design_load: load,
        })
    }
}

/// One condition's utilisation at every heading of one weather state (IMCA M 140's envelope),
/// its best heading and its safe sectors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct Envelope {
    /// `None` intact, else the redundancy group lost.
    pub group: Option<String>,
    pub headings: Vec<HeadingUtilisation>,
    /// The least utilised heading (deg) and its utilisation; null where no heading can hold
    /// the load's direction.
    pub best_heading_deg: Option<f64>,
    pub best_utilisation: Option<f64>,
    /// Runs of consecutive headings (first, last, deg) whose utilisation is at most the limit.
    pub safe_sectors_deg: Vec<[f64; 2]>,
}

impl SiteModel<'_> {
    /// Case `case`'s envelope at weather `w` over `headings_deg`, safe up to `limit`.
    pub fn envelope(
        &self,
        case: usize,
        w: &WeatherState,
        headings_deg: &[f64],
        limit: f64,
    ) -> Result<Envelope, SiteError> {
        let headings = headings_deg
            .iter()
            .map(|&h| self.breakdown(case, w, h))
            .collect::<Result<Vec<_>, _>>()?;
        let totals: Vec<f64> = headings
            .iter()
            .map(|h| h.utilisation.unwrap_or(f64::INFINITY))
            .collect();
        let best = best_heading(headings_deg.iter().copied().zip(totals.iter().copied()))
            .filter(|(_, u)| u.is_finite());
        Ok(Envelope {
            group: self.cases[case].group.clone(),
            headings,
            best_heading_deg: best.map(|b| b.0),
            best_utilisation: best.map(|b| b.1),
            safe_sectors_deg: safe_sectors(headings_deg, &totals, limit)
                .into_iter()
                .map(|(a, b)| [a, b])
                .collect(),
        })
    }
}

/// 1 / lambda, infinite where no scale of the load is balanced.
fn utilisation_of_scale(lambda: f64) -> f64 {
    if lambda > 0.0 {
        1.0 / lambda
    } else {
        f64::INFINITY
    }
}

/// The heading (deg) of `(heading, utilisation)` pairs whose utilisation is least (the first of
/// equals), with that utilisation; NaN (a skipped step) is passed over; `None` for no heading.
pub fn best_heading(pairs: impl IntoIterator<Item = (f64, f64)>) -> Option<(f64, f64)> {
    pairs
        .into_iter()
        .filter(|(_, u)| !u.is_nan())
        .fold(None, |best: Option<(f64, f64)>, (h, u)| match best {
            Some((_, b)) if b <= u => best,
            _ => Some((h, u)),
        })
}

/// The runs of consecutive headings (in list order, the last joining the first where the list
/// goes round the circle) whose utilisation is at most `limit`, as (first, last) heading in deg.
pub fn safe_sectors(headings_deg: &[f64], utilisation: &[f64], limit: f64) -> Vec<(f64, f64)> {
    let n = headings_deg.len();
    let safe: Vec<bool> = utilisation.iter().map(|&u| u <= limit).collect();
    if safe.iter().all(|&s| s) {
        return if n == 0 {
            vec![]
        } else {
            vec![(headings_deg[0], headings_deg[n - 1])]
        };
    }
    let closed = round_the_circle(headings_deg);
    // start after an unsafe heading so that no run is cut by the list's end
    let start = if closed {
        safe.iter().position(|&s| !s).map_or(0, |k| k + 1)
    } else {
        0
    };
    let mut sectors = vec![];
    let mut run: Option<(usize, usize)> = None;
    for step in 0..n {
        let k = (start + step) % n;
        if !closed && step > 0 && k == 0 {
            break;
        }
        if safe[k] {
            run = Some(run.map_or((k, k), |(first, _)| (first, k)));
        } else if let Some((first, last)) = run.take() {
            sectors.push((headings_deg[first], headings_deg[last]));
        }
    }
    if let Some((first, last)) = run {
        sectors.push((headings_deg[first], headings_deg[last]));
    }
    sectors
}

/// Whether evenly spaced headings cover the whole circle (the step after the last one lands on
/// the first).
fn round_the_circle(headings_deg: &[f64]) -> bool {
    let n = headings_deg.len();
    if n < 2 {
        return false;
    }
    let step = headings_deg[1] - headings_deg[0];
    ((headings_deg[n - 1] + step - headings_deg[0]).abs() - 360.0).abs() < 1e-6
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sectors_join_across_north_on_a_full_circle() {
        let h: Vec<f64> = (0..8).map(|k| 45.0 * k as f64).collect();
        let u = [0.5, 0.6, 1.2, 1.3, 0.7, 1.1, 0.9, 0.4];
        assert_eq!(
            safe_sectors(&h, &u, 1.0),
            vec![(180.0, 180.0), (270.0, 45.0)]
        );
        // a half circle does not join its ends
        let u = [0.5, 1.2, 0.7];
        assert_eq!(
            safe_sectors(&[0.0, 45.0, 90.0], &u, 1.0),
            vec![(0.0, 0.0), (90.0, 90.0)]
        );
        assert_eq!(safe_sectors(&h, &[0.1; 8], 1.0), vec![(0.0, 315.0)]);
        let u = [0.5, 0.4, 0.4, 2.0, 1.0, f64::NAN, 1.0, 1.0];
        assert_eq!(best_heading(h.iter().copied().zip(u)), Some((45.0, 0.4)));
        assert_eq!(best_heading([(0.0, f64::NAN)]), None);
    }
}
