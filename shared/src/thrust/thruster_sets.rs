//! The attainable forces of each live thruster in one Level 1 condition, as convex pieces for the
//! allocator (`allocation/sector.rs`): nominal thrust (Tables 3-1 to 3-4, or the maker's
//! `max_thrust`), beta_misc, ventilation (per sea state and direction), rudders, the forbidden
//! sectors toward working thrusters ([3.1.11.3]), flushing of dead thrusters ([3.1.11.4]) and
//! the skeg ([3.1.11.5]: a forbidden zone in 2016, a loss factor in 2021).
//!
//! Total loss factor: 2016 [3.1.9.5] beta_T = beta_misc beta_vent (dead flushing applied as
//! beta_T times its factor); 2021 [3.11.6] beta_T = beta_misc beta_vent beta_dead beta_skeg. Both
//! are the same product here; the editions differ in which factors exist (skeg) and in the
//! ventilation formula.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use crate::environment::level1_loads::SeaState;
use crate::thrust::Edition;
use crate::thrust::interaction::{
    PlacedThruster, Sector, dead_flush_factor, dead_flushing, flushing_sectors, piecewise_factor,
    skeg_loss_2021, skeg_zone_2016,
};
use crate::thrust::nominal_thrust::{ActuatorSpec, BETA_MISC, nominal_thrust};
use crate::thrust::rudder::rudder_coefficients;
use crate::thrust::sets::{Configuration, Piece, PowerUse, ThrusterSet};
use crate::thrust::ventilation::{VentilationInput, ventilation_factor};
use crate::vessel::power::{Condition, Pool};
use crate::vessel::{ThrusterKind, Vessel};

/// Widest angle (rad) a chord of a loss curve spans: 1 deg. The chords lie inside the curve; the
/// tests bound the thrust they give away (`shared/tests/level1.rs`).
pub const CHORD_ANGLE: f64 = PI / 180.0;
/// Narrowest stretch of thrust directions kept as a piece: 0.1 deg.
pub const SLIVER: f64 = PI / 1800.0;
/// Widest arc piece: a quarter circle keeps the branch-and-bound relaxations tight.
const ARC_ANGLE: f64 = FRAC_PI_2;

/// Nominal thrusts of one thruster, N (maker's `max_thrust` overrides the formula ahead).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nominal {
    pub ahead: f64,
    pub astern: f64,
}

pub fn actuator_spec(t: &crate::vessel::Thruster) -> ActuatorSpec {
    ActuatorSpec {
        kind: t.actuator_type(),
        ducted: t.ducted,
        pitch: t.pitch,
        permanent_magnet: t.permanent_magnet,
        rim_driven: t.rim_driven,
        contra_rotating: t.contra_rotating,
        inlet: t.inlet.unwrap_or_default(),
        diameter: t.diameter,
        power_kw: t.power_kw.unwrap_or(0.0),
    }
}

/// T_nom ahead and astern ([3.1.9.2]); with the maker's thrust, the astern share keeps the
/// standard's eta2 ratio.
pub fn nominal(t: &crate::vessel::Thruster, edition: Edition) -> Nominal {
    let spec = actuator_spec(t);
    let formula = |reverse| nominal_thrust(&spec, edition, reverse);
    match t.max_thrust {
        Some(max) => {
            let ratio = if t.power_kw.is_some() && formula(false) > 0.0 {
                formula(true) / formula(false)
            } else {
                crate::thrust::nominal_thrust::eta2(&spec, true)
                    / crate::thrust::nominal_thrust::eta2(&spec, false)
            };
            Nominal {
                ahead: max,
                astern: max * ratio,
            }
        }
        None => Nominal {
            ahead: formula(false),
            astern: formula(true),
        },
    }
}

pub fn placed(vessel: &Vessel) -> Vec<PlacedThruster> {
    vessel
        .thrusters
        .iter()
        .map(|t| PlacedThruster {
            x: t.x,
            y: t.y,
            z: t.z.unwrap_or(0.0),
            diameter: t.diameter,
            ducted: t.ducted,
            tunnel: t.kind == ThrusterKind::Tunnel,
        })
        .collect()
}

/// A thruster's angular profile in one condition, before ventilation: forbidden sectors and the
/// direction-dependent loss factors.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Profile {
    pub forbidden: Vec<Sector>,
    /// (breakpoints of a factor linear in angle, from skeg_loss_2021)
    pub polar_losses: Vec<Vec<(f64, f64)>>,
    pub dead_flush: Vec<crate::thrust::interaction::DeadFlush>,
}

impl Profile {
    /// The product of every loss factor at thrust angle theta (0 inside a forbidden sector).
    pub fn factor(&self, theta: f64) -> f64 {
        if self.forbidden.iter().any(|s| s.contains(theta)) {
            return 0.0;
        }
        self.loss_factor(theta)
    }

    /// The product of the loss factors at thrust angle theta, forbidden sectors aside: what the
    /// time domain's thrust loses to the skeg and a dead thruster's wake wherever it points.
    pub fn loss_factor(&self, theta: f64) -> f64 {
        let polar: f64 = self
            .polar_losses
            .iter()
            .map(|b| piecewise_factor(b, theta))
            .product();
        let dead: f64 = self
            .dead_flush
            .iter()
            .map(|z| dead_flush_factor(z, theta))
            .product();
        polar * dead
    }
}

/// The profile of every thruster in a condition (`alive` per thruster).
pub fn profiles(vessel: &Vessel, edition: Edition, alive: &[bool]) -> Vec<Profile> {
    let placed = placed(vessel);
    let sectors = flushing_sectors(&placed, alive);
    let dead = dead_flushing(&placed, alive);
    placed
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let mut profile = Profile {
                forbidden: sectors[i].iter().map(|(_, s)| *s).collect(),
                polar_losses: vec![],
                dead_flush: dead[i].clone(),
            };
            for skeg in &vessel.hull.skegs {
                match edition {
                    Edition::Dnv2016 => profile.forbidden.extend(skeg_zone_2016(p, skeg)),
                    Edition::Dnv2021 => profile.polar_losses.extend(skeg_loss_2021(p, skeg)),
                }
            }
            profile
        })
        .collect()
}

/// Breakpoint angles of a profile where its factor changes law, in [0, 2 pi).
fn breakpoints(profile: &Profile) -> Vec<f64> {
    let mut points = vec![];
    for s in &profile.forbidden {
        points.push(s.centre - s.half_width);
        points.push(s.centre + s.half_width);
    }
    for b in &profile.polar_losses {
        points.extend(b.iter().map(|&(theta, _)| theta));
    }
    for z in &profile.dead_flush {
        points.extend([
            z.sector.centre - z.sector.half_width,
            z.sector.centre,
            z.sector.centre + z.sector.half_width,
        ]);
    }
    let mut points: Vec<f64> = points.into_iter().map(|a| a.rem_euclid(TAU)).collect();
    points.sort_by(f64::total_cmp);
    points.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    points
}

/// Whether the factor is exactly `1` on the open interval (a, b) (no loss there).
fn lossless(profile: &Profile, a: f64, b: f64) -> bool {
    let probes = [0.25, 0.5, 0.75].map(|t| a + t * (b - a));
    probes.iter().all(|&p| profile.factor(p) == 1.0)
}

/// Whether the factor on (a, b) is a straight line in the force plane (a dead-flushing half zone
/// alone): one chord is then exact.
fn cartesian_linear(profile: &Profile, a: f64, b: f64) -> bool {
    let mid = 0.5 * (a + b);
    profile
        .polar_losses
        .iter()
        .all(|bp| piecewise_factor(bp, mid) == 1.0)
        && profile
            .dead_flush
            .iter()
            .filter(|z| dead_flush_factor(z, mid) < 1.0)
            .count()
            <= 1
}

/// The pieces of an azimuthing thruster of largest force `radius` (N) with this profile.
pub fn azimuth_pieces(profile: &Profile, radius: f64) -> Vec<Piece> {
    let points = breakpoints(profile);
    if points.is_empty() {
        return vec![Piece::Disk { radius }];
    }
    // start right after the widest forbidden sector, so that the gap of the whole run is it
    let start = profile
        .forbidden
        .iter()
        .max_by(|a, b| a.half_width.total_cmp(&b.half_width))
        .map_or(points[0], |s| (s.centre + s.half_width).rem_euclid(TAU));
    let mut angles: Vec<f64> = points
        .iter()
        .map(|&p| start + (p - start).rem_euclid(TAU))
        .collect();
    angles.sort_by(f64::total_cmp);
    angles.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    angles.push(start + TAU);
    if (angles[0] - start).abs() > 1e-12 {
        angles.insert(0, start);
    }
    let mut pieces = vec![];
    for w in angles.windows(2) {
        let (a, b) = (w[0], w[1]);
        // slivers between two sectors narrower than SLIVER are left out (conservative): as a
        // piece of their own they only make the cone programs ill-conditioned
        if b - a < SLIVER || profile.factor(0.5 * (a + b)) == 0.0 {
            continue;
        }
        if lossless(profile, a, b) {
            let n = ((b - a) / ARC_ANGLE).ceil().max(1.0) as usize;
            let step = (b - a) / n as f64;
            pieces.extend((0..n).map(|k| Piece::Arc {
                from: a + k as f64 * step,
                to: a + (k + 1) as f64 * step,
                radius,
            }));
        } else {
            let n = if cartesian_linear(profile, a, b) {
                1
            } else {
                ((b - a) / CHORD_ANGLE).ceil().max(1.0) as usize
            };
            let step = (b - a) / n as f64;
            // the factor at an interval's ends is its limit from inside the interval
            let inside = 1e-9 * step;
            let points: Vec<(f64, f64)> = (0..=n)
                .map(|k| {
                    let theta = a + k as f64 * step;
                    let probe = theta
                        + if k == 0 {
                            inside
                        } else if k == n {
                            -inside
                        } else {
                            0.0
                        };
                    (theta, radius * profile.factor(probe))
                })
                .collect();
            pieces.extend(convex_polygons(&points));
        }
    }
    pieces
}

/// Splits the boundary points (angle, radius) of a stretch into convex polygons with the origin:
/// a new piece starts where the boundary turns away from the origin or the piece would pass
/// 180 deg.
fn convex_polygons(points: &[(f64, f64)]) -> Vec<Piece> {
    let cartesian = |(a, r): (f64, f64)| (r * a.cos(), r * a.sin());
    let reach = points.iter().map(|p| p.1).fold(0.0, f64::max);
    let mut pieces = vec![];
    let mut current: Vec<(f64, f64)> = vec![];
    for &p in points {
        // a direction with (almost) no thrust ends a piece: the thin triangles beside it are
        // left out (conservative) rather than make an ill-conditioned chord through the origin
        if p.1 <= 1e-6 * reach {
            if current.len() >= 2 {
                pieces.push(Piece::polygon(std::mem::take(&mut current)));
            }
            current.clear();
            continue;
        }
        let turns_in = match current.as_slice() {
            [.., q0, q1] => {
                let (a, b, c) = (cartesian(*q0), cartesian(*q1), cartesian(p));
                (b.0 - a.0) * (c.1 - b.1) - (b.1 - a.1) * (c.0 - b.0)
                    >= -1e-12 * b.0.hypot(b.1).powi(2)
            }
            _ => true,
        };
        if !current.is_empty() && (!turns_in || p.0 - current[0].0 >= PI - 1e-9) {
            let last = current[current.len() - 1];
            pieces.push(Piece::polygon(current));
            current = vec![last];
        }
        current.push(p);
    }
    if current.len() >= 2 {
        pieces.push(Piece::polygon(current));
    }
    pieces.into_iter().filter(|p| p.reach() > 0.0).collect()
}

/// The sets of the live thrusters in `condition` at sea state `sea` from `from` (rad), with
/// their pools, in thruster order; `index[k]` maps set k back to the vessel's thruster.
pub struct ConditionSets {
    pub config: Configuration,
    pub index: Vec<usize>,
    pub pools: Vec<Pool>,
    /// beta_misc beta_vent of each set (the direction-independent part of its loss)
    pub beta: Vec<f64>,
}

/// One condition's thrusters before the weather: per thruster its profile and nominal thrust,
/// and per live thruster its pieces at beta = 1 and its power use, built once; a sea state only
/// scales the pieces by the thruster's beta_misc beta_vent.
pub struct ConditionBase {
    pub profiles: Vec<Profile>,
    pub nominal: Vec<Nominal>,
    pub pools: Vec<Pool>,
    pub alive: Vec<bool>,
    /// (thruster index, its set at beta = 1) of every live thruster
    unit_sets: Vec<(usize, ThrusterSet)>,
}

impl ConditionBase {
    pub fn new(vessel: &Vessel, edition: Edition, condition: &Condition) -> ConditionBase {
        let pools = vessel
            .power
            .as_ref()
            .map_or(vec![], |p| p.pools(&condition.switchboard_alive));
        let mut base = ConditionBase {
            profiles: profiles(vessel, edition, &condition.thruster_alive),
            nominal: vessel
                .thrusters
                .iter()
                .map(|t| nominal(t, edition))
                .collect(),
            pools,
            alive: condition.thruster_alive.clone(),
            unit_sets: vec![],
        };
        let feeds = vessel.feeds();
        base.unit_sets = (0..vessel.thrusters.len())
            .filter(|&k| base.alive[k])
            .map(|k| (k, base.unit_set(vessel, k, &feeds[k])))
            .collect();
        base
    }

    fn unit_set(&self, vessel: &Vessel, k: usize, feeds: &[usize]) -> ThrusterSet {
        let t = &vessel.thrusters[k];
        let power = t.power_kw.and_then(|rated_kw| {
            let pool = feeds
                .iter()
                .find_map(|&s| self.pools.iter().position(|p| p.switchboards.contains(&s)))?;
            Some(PowerUse { pool, rated_kw })
        });
        ThrusterSet {
            name: t.name.clone(),
            x: t.x,
            y: t.y,
            pieces: self.pieces(vessel, k, 1.0),
            power,
            weight: t.allocation_weight,
        }
    }

    /// The allocator's configuration at one sea state and direction.
    pub fn at(
        &self,
        vessel: &Vessel,
        edition: Edition,
        sea: &SeaState,
        from: f64,
    ) -> ConditionSets {
        self.sets(|k, unit| {
            let b = BETA_MISC * ventilation(vessel, edition, k, self.nominal[k].ahead, sea, from);
            (unit.pieces.iter().map(|p| p.scaled(b)).collect(), b)
        })
    }

    /// The time domain's sets of the live thrusters (Level 3, `allocation/tracking/`): as
    /// `at`, but each thruster's largest thrust is the plant's `max_thrust[k]` (N, ahead and
    /// astern) in place of T_nom, and beta_misc is left out: its in-line and cross-flow part is
    /// what the time domain computes from the propellers' inflow. Forbidden sectors, loss
    /// factors, ventilation and the pools are Level 1's.
    pub fn time_domain(
        &self,
        vessel: &Vessel,
        edition: Edition,
        sea: &SeaState,
        from: f64,
        max_thrust: &[f64],
    ) -> ConditionSets {
        self.sets(|k, _| {
            let b = ventilation(vessel, edition, k, self.nominal[k].ahead, sea, from);
            let thrust = max_thrust[k] * b;
            (self.pieces_with(vessel, k, thrust, thrust), b)
        })
    }

    /// The condition's sets with each live thruster's pieces and beta from `set(k, unit set)`.
    fn sets(&self, mut set: impl FnMut(usize, &ThrusterSet) -> (Vec<Piece>, f64)) -> ConditionSets {
        let mut thrusters = vec![];
        let mut beta = vec![];
        for (k, unit) in &self.unit_sets {
            let (pieces, b) = set(*k, unit);
            // field by field: `..unit.clone()` would copy the unit's pieces only to drop them
            thrusters.push(ThrusterSet {
                name: unit.name.clone(),
                x: unit.x,
                y: unit.y,
                pieces,
                power: unit.power,
                weight: unit.weight,
            });
            beta.push(b);
        }
        ConditionSets {
            config: Configuration {
                thrusters,
                pool_kw: self.pools.iter().map(|p| p.available_kw).collect(),
            },
            index: self.unit_sets.iter().map(|(k, _)| *k).collect(),
            pools: self.pools.clone(),
            beta,
        }
    }

    fn pieces(&self, vessel: &Vessel, k: usize, beta: f64) -> Vec<Piece> {
        let n = self.nominal[k];
        self.pieces_with(vessel, k, n.ahead * beta, n.astern * beta)
    }

    /// Thruster k's pieces with `ahead` and `astern` thrust (N) before the profile's losses.
    fn pieces_with(&self, vessel: &Vessel, k: usize, ahead: f64, astern: f64) -> Vec<Piece> {
        let t = &vessel.thrusters[k];
        let profile = &self.profiles[k];
        match t.kind {
            ThrusterKind::Azimuth => azimuth_pieces(profile, ahead),
            ThrusterKind::Tunnel => vec![axis_segment(profile, FRAC_PI_2, ahead, ahead)],
            ThrusterKind::ShaftLine => match &t.rudder {
                None => vec![axis_segment(profile, 0.0, ahead, astern)],
                Some(rudder) => {
                    let (cx, cy) = rudder_coefficients(rudder, t.diameter);
                    let alpha = rudder
                        .max_angle_deg
                        .min(crate::thrust::rudder::MAX_RUDDER_ANGLE_DEG);
                    let tan_max = cy * alpha / (1.0 - cx * alpha * alpha);
                    let ahead = ahead * profile.factor(0.0);
                    let astern = astern * profile.factor(PI);
                    let mut pieces = vec![];
                    if ahead > 0.0 {
                        pieces.push(Piece::RudderFan {
                            t_max: ahead,
                            c: cx / (cy * cy),
                            tan_max,
                        });
                    }
                    if astern > 0.0 {
                        pieces.push(Piece::Segment {
                            axis: PI,
                            lo: 0.0,
                            hi: astern,
                        });
                    }
                    pieces
                }
            },
        }
    }
}

/// A thruster along a fixed axis: [-astern, ahead] along `axis`, each side cut by the profile.
fn axis_segment(profile: &Profile, axis: f64, ahead: f64, astern: f64) -> Piece {
    Piece::Segment {
        axis,
        lo: -astern * profile.factor(axis + PI),
        hi: ahead * profile.factor(axis),
    }
}

/// beta_vent of thruster k ([3.1.9.4]); a thruster without `z` is taken at the keel.
fn ventilation(
    vessel: &Vessel,
    edition: Edition,
    k: usize,
    nominal_thrust_n: f64,
    sea: &SeaState,
    from: f64,
) -> f64 {
    let t = &vessel.thrusters[k];
    if sea.hs_m <= 0.0 {
        return 1.0;
    }
    ventilation_factor(
        edition,
        &VentilationInput {
            submergence: vessel.hull.draft - t.z.unwrap_or(0.0),
            diameter: t.diameter,
            x: t.x,
            lpp: vessel.hull.lpp,
            hs: sea.hs_m,
            tp: sea.tp_s,
            wave_from: from,
            nominal_thrust_n,
        },
    )
}
