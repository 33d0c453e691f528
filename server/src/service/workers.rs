//! Embedded workers: tasks of the server process that lease cases from the SQLite queue, run
//! them on the blocking pool and store the results once.

use std::time::Duration;

use dpcap_shared::wire::{CaseInput, run_case_input};

use super::store::Store;

/// How long a lease lasts before another worker may take the case, s.
pub const LEASE_S: f64 = 120.0;

/// This process's lease-owner prefix.
pub fn owner_prefix() -> String {
    format!("embedded-{}-", std::process::id())
}

/// Starts `count` workers; they run until the process ends.
pub fn spawn(store: &Store, count: usize) {
    for n in 0..count {
        let store = store.clone();
        let owner = format!("{}{n}", owner_prefix());
        tokio::spawn(async move { work(store, owner).await });
    }
}

async fn work(store: Store, owner: String) {
    loop {
        match store.claim(&owner, LEASE_S).await {
            Ok(Some(case)) => run_one(&store, case.id, case.job_id, case.input).await,
            Ok(None) => tokio::time::sleep(Duration::from_millis(50)).await,
            Err(e) => {
                tracing::error!("{owner}: claiming a case: {e}");
                tokio::time::sleep(Duration::from_secs(1)).await;
            }
        }
    }
}

async fn run_one(store: &Store, case: i64, job: i64, input: String) {
    let outcome = tokio::task::spawn_blocking(move || {
        let input: CaseInput = serde_json::from_str(&input).map_err(|e| e.to_string())?;
        let output = run_case_input(&input).map_err(|e| e.to_string())?;
        let result = serde_json::to_string(&output.result).map_err(|e| e.to_string())?;
        let series = serde_json::to_vec(&output.series).map_err(|e| e.to_string())?;
        Ok::<_, String>((result, series))
    })
    .await;
    match outcome {
        Ok(Ok((result, series))) => {
            if let Err(e) = store.complete(case, &result, &series).await {
                tracing::error!("storing case {case}: {e}");
            }
        }
        Ok(Err(e)) => {
            tracing::error!("case {case} of job {job} cannot run: {e}");
            let _ = store.fail_job(job).await;
        }
        Err(e) => tracing::error!("case {case}: worker task failed: {e}"),
    }
}
