//! The power plant as DNV-ST-0111 Level 1 sees it ([3.1.12]; 2021 [3.12]): switchboards (or prime
//! movers driving a thruster directly) with the power they generate in the DP operating mode,
//! bus-ties open or closed, and the redundancy groups of the DP FMEA (what one single failure
//! loses). Power in kW, as the standard's tables give it.
//!
//! Readings where the standard is silent (docs/model.md):
//! - 10 % of the *electrical* generated power of each redundancy group is reserved for hotel and
//!   other consumers ([3.1.12.3]); switchboards joined by closed bus-ties share one pool, and the
//!   reserve is taken on the pool. A prime mover driving a thruster directly (`electrical =
//!   false`) has no reserve (the text says "electrical generated power").
//! - A thruster fed from several switchboards may draw its power from any live one of them; it is
//!   dead when all of them are lost or when a failure names it.

use serde::{Deserialize, Serialize};

use crate::base::validation::Checker;

/// Share of the electrical generated power left for thrusters: 10 % is reserved.
pub const THRUSTER_SHARE: f64 = 0.9;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct PowerSystem {
    pub switchboards: Vec<Switchboard>,
    #[serde(default)]
    pub bus_ties: Vec<BusTie>,
    /// The DP FMEA's redundancy groups; none: a non-redundant vessel (C and D are NA).
    #[serde(default)]
    pub redundancy_groups: Vec<RedundancyGroup>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct Switchboard {
    pub name: String,
    /// Power generated for this switchboard in the DP operating mode (running sets), kW.
    pub generated_kw: f64,
    /// An electrical switchboard (10 % reserved); false for a prime mover driving a thruster.
    #[serde(default = "yes")]
    pub electrical: bool,
}

fn yes() -> bool {
    true
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct BusTie {
    pub between: [String; 2],
    pub closed: bool,
}

/// What one single failure loses: its switchboards (with every thruster fed only from them) and
/// the thrusters it names.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
#[serde(deny_unknown_fields)]
pub struct RedundancyGroup {
    pub name: String,
    #[serde(default)]
    pub switchboards: Vec<String>,
    #[serde(default)]
    pub thrusters: Vec<String>,
}

/// One operating condition: intact, or one redundancy group lost.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// `None` for the intact vessel.
    pub group: Option<String>,
    pub thruster_alive: Vec<bool>,
    pub switchboard_alive: Vec<bool>,
}

/// A set of live switchboards joined by closed bus-ties, and the power it gives its thrusters.
#[derive(Debug, Clone, PartialEq)]
pub struct Pool {
    /// indices into `PowerSystem::switchboards`
    pub switchboards: Vec<usize>,
    /// kW available to thrusters (after the reserve)
    pub available_kw: f64,
}

impl PowerSystem {
    pub fn switchboard_index(&self, name: &str) -> Option<usize> {
        self.switchboards.iter().position(|s| s.name == name)
    }

    /// The intact vessel and one condition per redundancy group.
    pub fn conditions(&self, thruster_names: &[&str], feeds: &[Vec<usize>]) -> Vec<Condition> {
        let intact = Condition {
            group: None,
            thruster_alive: vec![true; thruster_names.len()],
            switchboard_alive: vec![true; self.switchboards.len()],
        };
        let mut all = vec![intact];
        for g in &self.redundancy_groups {
            let switchboard_alive: Vec<bool> = self
                .switchboards
                .iter()
                .map(|s| !g.switchboards.contains(&s.name))
                .collect();
            let thruster_alive = thruster_names
                .iter()
                .zip(feeds)
                .map(|(name, fed_by)| {
                    let named = g.thrusters.iter().any(|t| t == name);
                    let powered = fed_by.is_empty() || fed_by.iter().any(|&s| switchboard_alive[s]);
                    !named && powered
                })
                .collect();
            all.push(Condition {
                group: Some(g.name.clone()),
                thruster_alive,
                switchboard_alive,
            });
        }
        all
    }

    /// The live switchboards grouped by closed bus-ties, each with its thruster power.
    pub fn pools(&self, switchboard_alive: &[bool]) -> Vec<Pool> {
        let n = self.switchboards.len();
        let mut pool_of: Vec<usize> = (0..n).collect();
        fn root(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        for tie in self.bus_ties.iter().filter(|t| t.closed) {
            let ends = (
                self.switchboard_index(&tie.between[0]),
                self.switchboard_index(&tie.between[1]),
            );
            if let (Some(a), Some(b)) = ends
                && switchboard_alive[a]
                && switchboard_alive[b]
            {
                let (ra, rb) = (root(&mut pool_of, a), root(&mut pool_of, b));
                pool_of[ra] = rb;
            }
        }
        let mut pools: Vec<(usize, Pool)> = vec![];
        for i in (0..n).filter(|&i| switchboard_alive[i]) {
            let r = root(&mut pool_of, i);
            let s = &self.switchboards[i];
            let share = if s.electrical { THRUSTER_SHARE } else { 1.0 };
            match pools.iter_mut().find(|(key, _)| *key == r) {
                Some((_, pool)) => {
                    pool.switchboards.push(i);
                    pool.available_kw += share * s.generated_kw;
                }
                None => pools.push((
                    r,
                    Pool {
                        switchboards: vec![i],
                        available_kw: share * s.generated_kw,
                    },
                )),
            }
        }
        pools.into_iter().map(|(_, p)| p).collect()
    }

    /// Field-named checks; `thruster_names` for the groups' references.
    pub fn check(&self, c: &mut Checker, thruster_names: &[&str]) {
        if self.switchboards.is_empty() {
            c.fail("switchboards", "must list at least one switchboard");
        }
        for (i, s) in self.switchboards.iter().enumerate() {
            c.at(&format!("switchboards[{i}]"), |c| {
                if s.name.trim().is_empty() {
                    c.fail("name", "must not be empty");
                }
                c.positive("generated_kw", s.generated_kw);
            });
            if self.switchboards[..i].iter().any(|o| o.name == s.name) {
                c.fail(
                    &format!("switchboards[{i}].name"),
                    format!("'{}' is used twice", s.name),
                );
            }
        }
        for (i, tie) in self.bus_ties.iter().enumerate() {
            for (k, end) in tie.between.iter().enumerate() {
                if self.switchboard_index(end).is_none() {
                    c.fail(
                        &format!("bus_ties[{i}].between[{k}]"),
                        format!("no switchboard named '{end}'"),
                    );
                }
            }
        }
        for (i, g) in self.redundancy_groups.iter().enumerate() {
            c.at(&format!("redundancy_groups[{i}]"), |c| {
                if g.name.trim().is_empty() {
                    c.fail("name", "must not be empty");
                }
                if g.switchboards.is_empty() && g.thrusters.is_empty() {
                    c.fail("", "must lose at least one switchboard or thruster");
                }
                for (k, s) in g.switchboards.iter().enumerate() {
                    if self.switchboard_index(s).is_none() {
                        c.fail(
                            &format!("switchboards[{k}]"),
                            format!("no switchboard named '{s}'"),
                        );
                    }
                }
                for (k, t) in g.thrusters.iter().enumerate() {
                    if !thruster_names.contains(&t.as_str()) {
                        c.fail(
                            &format!("thrusters[{k}]"),
                            format!("no thruster named '{t}'"),
                        );
                    }
                }
            });
            if self.redundancy_groups[..i].iter().any(|o| o.name == g.name) {
                c.fail(
                    &format!("redundancy_groups[{i}].name"),
                    format!("'{}' is used twice", g.name),
                );
            }
        }
    }
}
