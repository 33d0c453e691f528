//! A finished case's time series: the stored one (scenario jobs keep theirs), or computed
//! again from the case's inputs (sweep cases and Level 3 footprints are not stored: a 600 s
//! paper case is 138 kB even in the compact binary form, against under 1 kB for its inputs and
//! summary). Recomputing gives the stored result's series bit for bit only with the model that
//! computed it, so a case computed by another model version answers 410 Gone: its job's rerun
//! computes it with this one.

use std::sync::Arc;

use axum::http::StatusCode;
use dpcap_shared::simulation::runner::TimeSeries;
use dpcap_shared::work::items::{Work, model_version, recompute_series};
use dpcap_worker::protocol::decode_series;
use tokio::sync::Semaphore;

use crate::service::problem::Problem;
use crate::service::store::SeriesRow;

/// Recomputations run at once at most (each takes a core for tens of ms to a second).
pub fn recompute_slots() -> Arc<Semaphore> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    Arc::new(Semaphore::new(cores))
}

/// The series of job `job`'s finished case `case` (its stored row `row`), or a problem saying
/// why there is none.
pub async fn case_series(
    slots: &Arc<Semaphore>,
    job: i64,
    case: i64,
    row: SeriesRow,
) -> Result<TimeSeries, Problem> {
    if let Some(blob) = &row.series {
        return decode_series(blob).map_err(Problem::internal);
    }
    let ours = model_version();
    if row.model_version.as_deref() != Some(ours.as_str()) {
        return Err(Problem::new(
            StatusCode::GONE,
            "time series not kept",
            format!(
                "job {job} case {case}: its time series is not stored, and its result was computed \
                 by {}, not this server's {ours}; rerun the job (POST /api/v1/jobs/{job}/rerun) to \
                 compute it with this model",
                row.model_version.as_deref().unwrap_or("an earlier model")
            ),
        ));
    }
    let work = Work::from_json(&row.work()).map_err(Problem::internal)?;
    let summary = row.summary.unwrap_or_default();
    let permit = slots
        .clone()
        .acquire_owned()
        .await
        .map_err(Problem::internal)?;
    let computed = tokio::task::spawn_blocking(move || {
        let _permit = permit;
        recompute_series(&work, &summary)
    })
    .await
    .map_err(Problem::internal)?
    .map_err(Problem::internal)?;
    computed
        .ok_or_else(|| Problem::not_found(format!("job {job} case {case} records no time series")))
}
