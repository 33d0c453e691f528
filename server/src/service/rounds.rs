//! The round planner. A job that grows by rounds (a design study refining its least value) gets
//! its next round once its last case is in, planned from its stored results the way the report
//! replays them (`Study::refinement_round`: a pure function of the variants so far, so the
//! rounds are the command line's whatever worker ran what), or is closed when none is left. It
//! wakes on every change and every few seconds, so a restarted server finds the jobs that were
//! waiting.

use std::time::Duration;

use tokio::task::JoinHandle;
use zenoh::Session;

use super::coordinator::{JobsChanged, announce_work};
use super::planner::JobRequest;
use super::problem::Problem;
use super::routes::results::study::with_stored_study;
use super::store::{RoundOutcome, Store};
use super::study::variant_cases;

/// How often jobs awaiting a round are looked for without a change.
const PERIOD: Duration = Duration::from_secs(2);
/// The least time between two looks: changes come with every result batch (hundreds a second
/// in a study), a round is due only when a job's last case is in.
const SPACING: Duration = Duration::from_millis(50);

/// Plans the rounds of every job awaiting one, until the session ends.
pub fn spawn(store: Store, session: Session, changed: JobsChanged) -> JoinHandle<()> {
    tokio::spawn(async move {
        let mut woken = changed.subscribe();
        loop {
            match store.jobs_awaiting_round().await {
                Ok(jobs) => {
                    for job in jobs {
                        if advance_or_fail(&store, &session, job).await {
                            changed.bump();
                        }
                    }
                }
                Err(e) => tracing::error!("looking for jobs awaiting a round: {e}"),
            }
            tokio::time::sleep(SPACING).await;
            tokio::select! {
                moved = woken.changed() => if moved.is_err() { return },
                () = tokio::time::sleep(PERIOD) => {}
            }
        }
    })
}

/// The job's next round (the workers told of it) or its end; a job whose round cannot be
/// planned fails with the reason. Returns whether the job moved.
async fn advance_or_fail(store: &Store, session: &Session, job: i64) -> bool {
    match advance(store, job).await {
        Ok(RoundOutcome::Stale) => false,
        Ok(RoundOutcome::Closed) => {
            tracing::info!("job {job}: no round left, done");
            true
        }
        Ok(RoundOutcome::Added { cases, reused }) => {
            tracing::info!("job {job}: a round of {cases} cases ({reused} reused)");
            if reused < cases {
                announce_work(session).await;
            }
            true
        }
        Err(problem) => {
            let message = format!("planning the next round: {}", problem.detail);
            tracing::error!("job {job}: {message}");
            if let Err(e) = store.fail_job(job, &message).await {
                tracing::error!("failing job {job}: {e}");
            }
            true
        }
    }
}

async fn advance(store: &Store, id: i64) -> Result<RoundOutcome, Problem> {
    let job = store
        .job(id)
        .await?
        .ok_or_else(|| Problem::not_found(format!("job {id} is gone")))?;
    let JobRequest::Study(request) = JobRequest::from_stored(job.kind, &job.request)? else {
        // only studies have rounds: another kind flagged so closes as it is
        return Ok(store.append_round(id, job.total, &[]).await?);
    };
    let vessel = store
        .revision(&job.vessel, job.revision)
        .await?
        .ok_or_else(|| Problem::not_found(format!("vessel {} is gone", job.vessel)))?
        .vessel;
    let rows = store.results(id).await?;
    let planned_from = rows.len() as i64;
    let cases = with_stored_study(store, request, vessel, &rows, |vessel, study, variants| {
        variant_cases(vessel, &study, &study.refinement_round(&variants))
    })
    .await?;
    Ok(store.append_round(id, planned_from, &cases).await?)
}
