//! DNV-ST-0111 Level 1 results for the API (`GET /api/v1/vessels/{name}/level1` and the `level1`
//! of a sweep's polar): computed off the event loop (`spawn_blocking`, at most as many at once as
//! the machine has cores) and kept in SQLite by content hash (`planner::level1_hash`), so the same
//! inputs are computed once.

use std::sync::{Arc, OnceLock};

use dpcap_shared::Vessel;
use dpcap_shared::capability::level1::capability::{
    Level1Error, Level1Options, Level1Report, level1,
};
use dpcap_shared::thrust::Edition;
use dpcap_shared::work::items::model_version;
use tokio::sync::Semaphore;

use super::planner::level1_hash;
use super::problem::Problem;
use super::store::{NewLevel1, Store};

/// Most directions one request may ask for (1 deg apart around the compass): psv-80 (two
/// redundancy groups) took 3.2 s for 36 directions on the first request here (debug server,
/// shared cores), so 360 is about half a minute.
pub const MAX_DIRECTIONS: usize = 360;

/// The default directions, deg: 0 to 350 in steps of 10 (the standard's).
pub const DEFAULT_DIRECTIONS: &str = "0:350:10";

/// A Level 1 result and the hash it is kept under.
pub struct Level1Result {
    pub content_hash: String,
    /// The report as JSON (what the cache holds).
    pub json: String,
    /// Whether it came from the cache.
    pub cached: bool,
    report: Option<Level1Report>,
}

impl Level1Result {
    /// The report as a value (parsed from the cache when it came from there).
    pub fn report(self) -> Result<Level1Report, Problem> {
        match self.report {
            Some(r) => Ok(r),
            None => serde_json::from_str(&self.json)
                .map_err(|e| Problem::internal(format!("a cached Level 1 result: {e}"))),
        }
    }
}

/// Computations running at once: one per core, so a burst of requests cannot take every core
/// from the coordinator and the embedded workers for long (the site limits share them).
pub(crate) fn permits() -> Arc<Semaphore> {
    static PERMITS: OnceLock<Arc<Semaphore>> = OnceLock::new();
    PERMITS
        .get_or_init(|| {
            let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
            Arc::new(Semaphore::new(cores))
        })
        .clone()
}

/// The problem of a Level 1 computation that cannot be done: the vessel lacks data (422, each
/// missing field named), bad directions (422 naming `directions`), or the solver failed (500).
pub fn level1_problem(vessel: &str, e: Level1Error) -> Problem {
    match e {
        Level1Error::Missing(errors) => Problem {
            title: "no Level 1 data",
            detail: format!(
                "vessel '{vessel}' lacks data DNV-ST-0111 Level 1 needs: {}",
                errors
                    .0
                    .iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join("; ")
            ),
            ..Problem::invalid(&errors)
        },
        Level1Error::Directions(reason) => Problem::field("directions", reason),
        other => Problem::internal(format!("Level 1 of '{vessel}': {other}")),
    }
}

/// The result kept under `content_hash`, if any.
async fn kept(store: &Store, content_hash: &str) -> Result<Option<Level1Result>, Problem> {
    Ok(store
        .level1_result(content_hash)
        .await?
        .map(|json| Level1Result {
            content_hash: content_hash.to_string(),
            json,
            cached: true,
            report: None,
        }))
}

/// The `directions` parameter of the Level 1 and Level 2 routes: a list or range (the default
/// `0:350:10`), at most [`MAX_DIRECTIONS`]; errors name `directions`.
pub fn directions_param(text: Option<&str>) -> Result<Vec<f64>, Problem> {
    let directions = dpcap_shared::work::ranges::parse_list(text.unwrap_or(DEFAULT_DIRECTIONS))
        .map_err(|e| Problem::field("directions", e))?;
    check_count(&directions)?;
    Ok(directions)
}

fn check_count(directions_deg: &[f64]) -> Result<(), Problem> {
    if directions_deg.len() > MAX_DIRECTIONS {
        return Err(Problem::field(
            "directions",
            format!(
                "at most {MAX_DIRECTIONS} directions, got {}",
                directions_deg.len()
            ),
        ));
    }
    Ok(())
}

/// The Level 1 result of a vessel definition: from the cache when these inputs were computed
/// before, else computed (off the async threads) and kept.
pub async fn level1_result(
    store: &Store,
    vessel: &Vessel,
    edition: Edition,
    directions_deg: Vec<f64>,
) -> Result<Level1Result, Problem> {
    check_count(&directions_deg)?;
    let content_hash = level1_hash(vessel, edition, &directions_deg);
    if let Some(kept) = kept(store, &content_hash).await? {
        return Ok(kept);
    }
    let permit = permits().acquire_owned().await.map_err(Problem::internal)?;
    // another request may have computed it while this one waited
    if let Some(kept) = kept(store, &content_hash).await? {
        return Ok(kept);
    }
    let owned = vessel.clone();
    let options = Level1Options {
        edition,
        directions_deg,
        ..Level1Options::default()
    };
    // CPU-bound (about a second for psv-80): never on the event loop; the permit goes with the
    // computation, which finishes even when the client has gone
    let report = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        level1(&owned, &options)
    })
    .await
    .map_err(Problem::internal)?
    .map_err(|e| level1_problem(&vessel.name, e))?;
    let json = serde_json::to_string(&report).map_err(Problem::internal)?;
    store
        .store_level1_result(&NewLevel1 {
            content_hash: &content_hash,
            model_version: &model_version(),
            vessel: &vessel.name,
            edition: edition.as_str(),
            report: &json,
        })
        .await?;
    Ok(Level1Result {
        content_hash,
        json,
        cached: false,
        report: Some(report),
    })
}
