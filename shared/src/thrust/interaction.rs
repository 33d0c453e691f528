//! Thruster interactions of Level 1: thruster-thruster flushing [3.1.11.3], flushing a dead
//! thruster [3.1.11.4] and thruster-skeg [3.1.11.5] of DNV-ST-0111 (2016); [3.11.3]-[3.11.5] in
//! 2021, where the skeg rule is a loss factor (Tables 3-7, 3-8) instead of a forbidden zone.
//!
//! Positions are the crate's body frame (x forward, y to starboard, m from Lpp/2); sectors and
//! thrust angles theta = atan2(Fy, Fx) in it, rad in [0, 2 pi). The skeg formulas are printed in
//! the DNV frame (y to port, angles counter-clockwise); they are evaluated there with
//! y_dnv = -y and their angles mapped back by theta = -alpha.

use std::f64::consts::{FRAC_PI_2, PI, SQRT_2, TAU};

use crate::base::angle::from_dnv_angle;
use crate::base::units::{wrap_pi, wrap_two_pi};
use crate::vessel::Skeg;

/// One actuator's place and the data the interaction rules need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedThruster {
    /// m from Lpp/2, forward.
    pub x: f64,
    /// m from the centreline, to starboard.
    pub y: f64,
    /// Height of the reference point above the keel (base line), m.
    pub z: f64,
    /// m.
    pub diameter: f64,
    pub ducted: bool,
    pub tunnel: bool,
}

/// A range of thrust angles: centre +- half_width (rad, body-frame thrust angle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sector {
    /// rad, in [0, 2 pi).
    pub centre: f64,
    /// rad, >= 0.
    pub half_width: f64,
}

impl Sector {
    /// True when the thrust angle `theta` (rad) lies in the sector, edges included.
    pub fn contains(&self, theta: f64) -> bool {
        self.offset(theta).abs() <= self.half_width
    }

    /// `theta` - centre, in (-pi, pi].
    pub fn offset(&self, theta: f64) -> f64 {
        wrap_pi(theta - self.centre)
    }
}

/// The horizontal distance between two thrusters, m.
fn distance(a: &PlacedThruster, b: &PlacedThruster) -> f64 {
    (a.x - b.x).hypot(a.y - b.y)
}

/// The thrust angle of i that sends its race onto j: along the vector from j to i.
fn toward_from(j: &PlacedThruster, i: &PlacedThruster) -> f64 {
    wrap_two_pi((i.y - j.y).atan2(i.x - j.x))
}

/// Forbidden sectors of thruster-thruster interaction, [3.1.11.3] (2016) / [3.11.3] (2021).
/// Entry i lists (j, sector) for every alive non-tunnel thruster j that alive thruster i must not
/// flush: s < 15 D_i, centre = the direction of the vector from j to i (thrusting that way sends
/// i's race onto j), half width atan(0.1 + D_i / s). Dead thrusters get empty lists.
///
/// Readings: a tunnel thruster flushes like any other (its sectors are computed the same way;
/// a tunnel only pushes along +-y, so they bite only if another thruster sits in line with its
/// axis); coincident thrusters (s = 0) are skipped. A flushed tunnel needs no sector (the rule's
/// exception). `alive` shorter than `thrusters` counts the rest as dead.
pub fn flushing_sectors(thrusters: &[PlacedThruster], alive: &[bool]) -> Vec<Vec<(usize, Sector)>> {
    flushed_by_each(thrusters, alive, true, |ti, s| {
        (s < 15.0 * ti.diameter).then(|| (0.1 + ti.diameter / s).atan())
    })
}

/// For each alive thruster i, the non-tunnel thrusters j that are alive (`flushed_alive`) or dead
/// within the reach `half_width(i, s)` gives (None: out of reach), each with the sector of i's
/// thrust directions that send its race onto j: centred on the vector from j to i. Dead
/// thrusters and coincident pairs (s = 0) get nothing.
fn flushed_by_each(
    thrusters: &[PlacedThruster],
    alive: &[bool],
    flushed_alive: bool,
    half_width: impl Fn(&PlacedThruster, f64) -> Option<f64>,
) -> Vec<Vec<(usize, Sector)>> {
    let is_alive = |k: usize| alive.get(k).copied().unwrap_or(false);
    thrusters
        .iter()
        .enumerate()
        .map(|(i, ti)| {
            if !is_alive(i) {
                return Vec::new();
            }
            thrusters
                .iter()
                .enumerate()
                .filter(|&(j, tj)| j != i && is_alive(j) == flushed_alive && !tj.tunnel)
                .filter_map(|(j, tj)| {
                    let s = distance(ti, tj);
                    let half_width = if s > 0.0 {
                        half_width(ti, s)?
                    } else {
                        return None;
                    };
                    let centre = toward_from(tj, ti);
                    Some((j, Sector { centre, half_width }))
                })
                .collect()
        })
        .collect()
}

/// One dead thruster that an alive one flushes, with the extra loss of [3.1.11.4] (2016) /
/// [3.11.4] (2021).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeadFlush {
    /// Index of the dead (flushed) thruster.
    pub flushed: usize,
    /// Thrust angles of the flushing thruster that send its race onto the dead one.
    pub sector: Sector,
    /// The loss factor pointing straight at it, 1 - 1 / (0.02 (s/D)^2 + 0.25 s/D + 1.2).
    pub centre_factor: f64,
}

/// beta at the centre of a dead-flushing sector for the ratio s / D of the flushing thruster.
pub fn dead_flush_centre_factor(s_over_d: f64) -> f64 {
    1.0 - 1.0 / (0.02 * s_over_d * s_over_d + 0.25 * s_over_d + 1.2)
}

/// Flushing of dead thrusters, [3.1.11.4] (2016) / [3.11.4] (2021): entry i lists, for alive
/// thruster i, each dead non-tunnel thruster j (a dead tunnel may be flushed freely) with
/// s < 8 D_i (i open) or 4 D_i (i ducted): the sector toward it (centre as in
/// [`flushing_sectors`], half width atan(0.6 D/s) open, atan(0.35 D/s) ducted) and the centre
/// factor. Readings: tunnels flush like any thruster; s = 0 is skipped.
pub fn dead_flushing(thrusters: &[PlacedThruster], alive: &[bool]) -> Vec<Vec<DeadFlush>> {
    let zones = flushed_by_each(thrusters, alive, false, |ti, s| {
        let (reach, k) = if ti.ducted { (4.0, 0.35) } else { (8.0, 0.6) };
        (s < reach * ti.diameter).then(|| (k * ti.diameter / s).atan())
    });
    zones
        .into_iter()
        .enumerate()
        .map(|(i, zones)| {
            zones
                .into_iter()
                .map(|(j, sector)| DeadFlush {
                    flushed: j,
                    sector,
                    centre_factor: dead_flush_centre_factor(
                        distance(&thrusters[i], &thrusters[j]) / thrusters[i].diameter,
                    ),
                })
                .collect()
        })
        .collect()
}

/// The dead-flushing factor at thrust angle `theta` (rad): interpolated linearly in Cartesian
/// coordinates (Figure 3-5, 2016 / Figure 3-6, 2021) between the centre point (radius
/// centre_factor at the centre angle) and the edge points (radius 1 at centre +- half width):
/// the radius where the ray at theta meets that straight line. 1 outside the sector.
pub fn dead_flush_factor(z: &DeadFlush, theta: f64) -> f64 {
    let w = z.sector.half_width;
    let phi = z.sector.offset(theta).abs();
    if w <= 0.0 || phi >= w {
        return 1.0;
    }
    let f = z.centre_factor;
    // the line from (f, 0) to (cos w, sin w) met by the ray at phi, in the sector's own axes
    f * w.sin() / ((w - phi).sin() + f * phi.sin())
}

/// Two y closer than this (m) count as in line (a thruster directly behind the skeg).
const SAME_Y: f64 = 1e-9;

/// The shortest distance from the thruster to the vertical plane running forward from the
/// aftmost skeg point, m.
fn distance_to_skeg_plane(t: &PlacedThruster, skeg: &Skeg) -> f64 {
    let dy = (t.y - skeg.y).abs();
    if skeg.x > t.x {
        (skeg.x - t.x).hypot(dy)
    } else {
        dy
    }
}

/// Whether the skeg rule applies at all: not a tunnel, above the base line, within 15 D (open)
/// or 8 D (ducted) of the skeg plane.
fn skeg_rule_applies(t: &PlacedThruster, skeg: &Skeg) -> bool {
    let reach = if t.ducted { 8.0 } else { 15.0 } * t.diameter;
    !t.tunnel && t.z >= 0.0 && distance_to_skeg_plane(t, skeg) < reach
}

/// A DNV-frame interval [lo, hi] (counter-clockwise) as a body-frame sector.
fn dnv_interval_to_sector(lo: f64, hi: f64) -> Sector {
    Sector {
        centre: from_dnv_angle(0.5 * (lo + hi)),
        half_width: 0.5 * (hi - lo),
    }
}

/// The 2016 thruster-skeg forbidden zone, [3.1.11.5] (2016). In the DNV frame, for a thruster on
/// the port side of the skeg: alpha_min = pi/2 + atan((x_skeg - x) / (y - y_skeg)),
/// alpha_max = 3 pi/4; starboard side: alpha_min = 5 pi/4,
/// alpha_max = 3 pi/2 - atan((x_skeg - x) / (y_skeg - y)); the zone is
/// [alpha_min - alpha_jet(s_min), alpha_max + alpha_jet(s_max)] with alpha_jet(s) =
/// atan(0.9 D / s) open, atan(0.6 D / s) ducted; s_min, s_max the distances along the
/// alpha_min and alpha_max races (the skeg end and the 45 deg line to the skeg plane).
/// None: tunnel, below the base line, 15 D (open) / 8 D (ducted) or farther from the skeg plane,
/// or alpha_min > alpha_max.
///
/// Reading: the text gives s_min = s_max = |x_skeg - x| for a thruster in line with the skeg but
/// no angles; there (aft of the skeg) the zone is the race straight forward onto the skeg end,
/// pi +- alpha_jet(|x_skeg - x|) in the DNV frame (thrust astern); a thruster in line but
/// forward of the skeg end (inside the skeg plane) gets None.
pub fn skeg_zone_2016(t: &PlacedThruster, skeg: &Skeg) -> Option<Sector> {
    if !skeg_rule_applies(t, skeg) {
        return None;
    }
    let k = if t.ducted { 0.6 } else { 0.9 };
    let jet = |s: f64| (k * t.diameter / s).atan();
    let dx = skeg.x - t.x;
    // DNV frame: y to port
    let (y_thr, y_skeg) = (-t.y, -skeg.y);
    let direct = dx.hypot(y_thr - y_skeg);
    let (lo, hi) = if (y_thr - y_skeg).abs() <= SAME_Y {
        if dx <= 0.0 {
            return None;
        }
        (PI - jet(dx), PI + jet(dx))
    } else if y_thr > y_skeg {
        let a_min = FRAC_PI_2 + (dx / (y_thr - y_skeg)).atan();
        let a_max = 0.75 * PI;
        if a_min > a_max {
            return None;
        }
        (a_min - jet(direct), a_max + jet(SQRT_2 * (y_thr - y_skeg)))
    } else {
        let a_min = 1.25 * PI;
        let a_max = 1.5 * PI - (dx / (y_skeg - y_thr)).atan();
        if a_min > a_max {
            return None;
        }
        (a_min - jet(SQRT_2 * (y_skeg - y_thr)), a_max + jet(direct))
    };
    Some(dnv_interval_to_sector(lo, hi))
}

/// The 2021 thruster-skeg loss factor, [3.11.5] (2021), Tables 3-7 (port of the skeg) and 3-8
/// (starboard), interpolated linearly in angle (polar coordinates), as breakpoints
/// (theta rad, factor) in the body frame, ascending in theta over the one range where the
/// factor is below 1; the first and the last have factor 1. The first theta is in [0, 2 pi);
/// use [`piecewise_factor`].
///
/// DNV frame: s = the distance to the skeg plane, alpha_jet = atan(0.6 D / s) (open and ducted,
/// as both public transcriptions read it). Port: alpha_flush = pi/2 - atan((x_skeg - x) /
/// (y_skeg - y)), alpha_max = clamp(alpha_flush + alpha_jet, pi/2, pi), factor 1 up to
/// max(alpha_flush - alpha_jet, 0), 2 alpha_max / pi - 1 at alpha_max, 1 from
/// min(alpha_max + 4 alpha_jet, pi). Starboard: alpha_flush = 3 pi/2 - atan((x_skeg - x) /
/// (y_skeg - y)), alpha_max = clamp(alpha_flush - alpha_jet, pi, 3 pi/2), factor 1 up to
/// max(alpha_max - 4 alpha_jet, pi), 3 - 2 alpha_max / pi at alpha_max, 1 from
/// min(alpha_flush + alpha_jet, 2 pi).
/// None: tunnel, below the base line, 15 D (open) / 8 D (ducted) or farther from the skeg plane,
/// or in line with the skeg (directly behind it, or inside its plane).
pub fn skeg_loss_2021(t: &PlacedThruster, skeg: &Skeg) -> Option<Vec<(f64, f64)>> {
    if !skeg_rule_applies(t, skeg) || (t.y - skeg.y).abs() <= SAME_Y {
        return None;
    }
    let s = distance_to_skeg_plane(t, skeg);
    let jet = (0.6 * t.diameter / s).atan();
    let dx = skeg.x - t.x;
    let (y_thr, y_skeg) = (-t.y, -skeg.y);
    let ratio = (dx / (y_skeg - y_thr)).atan();
    let (lo, a_max, f_max, hi) = if y_thr > y_skeg {
        let a_flush = FRAC_PI_2 - ratio;
        let a_max = (a_flush + jet).clamp(FRAC_PI_2, PI);
        let lo = (a_flush - jet).max(0.0);
        let hi = (a_max + 4.0 * jet).min(PI);
        (lo, a_max, 2.0 * a_max / PI - 1.0, hi)
    } else {
        let a_flush = 1.5 * PI - ratio;
        let a_max = (a_flush - jet).clamp(PI, 1.5 * PI);
        let lo = (a_max - 4.0 * jet).max(PI);
        let hi = (a_flush + jet).min(TAU);
        (lo, a_max, 3.0 - 2.0 * a_max / PI, hi)
    };
    // theta = -alpha reverses the order; keep the range contiguous (it may end at 2 pi)
    let base = TAU - hi;
    Some(vec![
        (base, 1.0),
        (base + (hi - a_max), f_max),
        (base + (hi - lo), 1.0),
    ])
}

/// The factor at thrust angle `theta` (rad) of breakpoints (theta, factor) ascending in theta over
/// one contiguous range (which may reach past 2 pi), linear in angle between them; 1 outside the
/// range or with fewer than two breakpoints.
pub fn piecewise_factor(breakpoints: &[(f64, f64)], theta: f64) -> f64 {
    let (Some(first), Some(last)) = (breakpoints.first(), breakpoints.last()) else {
        return 1.0;
    };
    let t0 = wrap_two_pi(theta);
    let Some(t) = [t0, t0 + TAU, t0 - TAU]
        .into_iter()
        .find(|t| *t >= first.0 && *t <= last.0)
    else {
        return 1.0;
    };
    for w in breakpoints.windows(2) {
        let ((a, fa), (b, fb)) = (w[0], w[1]);
        if t >= a && t <= b {
            return if b > a {
                fa + (t - a) / (b - a) * (fb - fa)
            } else {
                fa.min(fb)
            };
        }
    }
    1.0
}
