//! The search per direction: the DP number stepped from a start guess until one fails and the
//! one below holds, then the limiting wind bisected between the two rows' winds.

use super::*;

/// One direction's Level 3 limit in one condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "openapi", derive(utoipa::ToSchema))]
pub struct DirectionLimit {
    pub direction_deg: f64,
    pub dp_number: u8,
    /// Highest wind seen to hold (every seed), m/s.
    pub limit_wind_mps: f64,
    /// The worst realisation at the limit (largest position deviation): its statistics.
    pub statistics: Option<DeviationStatistics>,
    /// The worst realisation's failure transient at the limit.
    pub transient: Option<FailureOutcome>,
    /// Every run of the search.
    pub cases: Vec<Level3CaseResult>,
}

/// The search in one direction for one condition (`group` lost, or intact), starting at DP
/// number `start`. `run` runs a batch (one wind, every seed) and returns the results in order;
/// it may stop after the first one lost (`run_until_lost`): the search keeps the results up to
/// that one, whatever came after.
pub fn search_direction<E>(
    direction_deg: f64,
    group: Option<&str>,
    start: u8,
    seeds: u64,
    r: &Resolved,
    mut run: impl FnMut(&[Level3Case]) -> Result<Vec<Level3CaseResult>, E>,
) -> Result<DirectionLimit, E> {
    let mut cases: Vec<Level3CaseResult> = vec![];
    let mut probe = |wind_mps: f64, cases: &mut Vec<Level3CaseResult>| -> Result<bool, E> {
        let batch: Vec<Level3Case> = (1..=seeds.max(1))
            .map(|seed| Level3Case {
                direction_deg,
                wind_mps,
                seed,
                group: group.map(str::to_string),
            })
            .collect();
        let mut results = run(&batch)?;
        // the first realisation lost decides: the seeds after it are not part of the search
        // (a runner may skip them, `run_until_lost`, or run them all in parallel)
        let lost = results.iter().position(|c| !c.passed);
        if let Some(first) = lost {
            results.truncate(first + 1);
        }
        cases.extend(results);
        Ok(lost.is_none())
    };
    let wind = |n: usize| r.rows[n].sea.wind_mps;
    let top = r.rows.len() - 1;
    let mut n = usize::from(start).min(top);
    // the highest number held: up from a holding start, down from a failing one
    let held = if probe(wind(n), &mut cases)? {
        while n < top && probe(wind(n + 1), &mut cases)? {
            n += 1;
        }
        Some(n)
    } else {
        loop {
            if n == 0 {
                break None;
            }
            n -= 1;
            if probe(wind(n), &mut cases)? {
                break Some(n);
            }
        }
    };
    let Some(number) = held else {
        return Ok(finish(direction_deg, 0, 0.0, cases));
    };
    let (mut lo, mut hi) = (
        wind(number),
        if number < top {
            wind(number + 1)
        } else {
            wind(top)
        },
    );
    while hi - lo > r.resolution_mps {
        let mid = 0.5 * (lo + hi);
        if probe(mid, &mut cases)? {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(finish(direction_deg, number as u8, lo, cases))
}

pub(super) fn finish(
    direction_deg: f64,
    dp_number: u8,
    limit: f64,
    cases: Vec<Level3CaseResult>,
) -> DirectionLimit {
    let mut found = DirectionLimit {
        direction_deg,
        dp_number,
        limit_wind_mps: limit,
        statistics: None,
        transient: None,
        cases,
    };
    let worst = found.worst().cloned();
    found.statistics = worst.as_ref().and_then(|c| c.statistics);
    found.transient = worst.and_then(|c| c.failure);
    found
}

impl DirectionLimit {
    /// The condition searched: the redundancy group its runs lose (none: intact). A search
    /// always runs at least one case.
    pub fn group(&self) -> Option<&str> {
        self.cases.first().and_then(|c| c.case.group.as_deref())
    }

    /// The worst realisation at the limiting wind: of the runs that held there, the one with
    /// the largest position deviation (none where nothing holds).
    pub fn worst(&self) -> Option<&Level3CaseResult> {
        self.cases
            .iter()
            .filter(|c| c.passed && c.case.wind_mps == self.limit_wind_mps)
            .max_by(|a, b| a.max_position_error_m.total_cmp(&b.max_position_error_m))
    }
}
