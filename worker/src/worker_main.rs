//! `dpcap-worker`: joins zenoh, takes cases from the dpcap server, runs them on its cores.

use std::process::ExitCode;
use std::time::Duration;

use anyhow::Result;
use clap::Parser;

use crate::serve::{WorkerOptions, run_worker};
use crate::zenoh_config::{ZenohArgs, client_config, open};

#[derive(Parser, Debug)]
#[command(
    name = "dpcap-worker",
    version,
    about = "dpcap worker: runs the server's simulation cases over zenoh",
    after_help = "Without --connect the worker connects to the server on this host (tcp/127.0.0.1:7447)."
)]
struct Args {
    #[command(flatten)]
    zenoh: ZenohArgs,
    /// Cases run at once, one per thread (default: one per core).
    #[arg(long)]
    threads: Option<usize>,
    /// On SIGTERM, seconds running cases may take to finish before they are handed back.
    #[arg(long, default_value_t = 30.0)]
    drain_s: f64,
    /// The worker's id (default: its zenoh id).
    #[arg(long)]
    id: Option<String>,
    /// Nice value of the case threads (0-19; Linux): above 0 they yield the cores to the
    /// worker's own threads and to anything else on the host (a worker beside the server:
    /// 10, as the server's embedded workers).
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(i32).range(0..=19))]
    case_nice: i32,
}

pub fn main() -> ExitCode {
    let args = Args::parse();
    crate::process::run_service(work(args))
}

async fn work(args: Args) -> Result<()> {
    if !(args.drain_s.is_finite() && args.drain_s >= 0.0) {
        anyhow::bail!(
            "--drain-s must be a number of seconds >= 0, got {}",
            args.drain_s
        );
    }
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if threads == 0 {
        anyhow::bail!("--threads must be at least 1");
    }
    let config = client_config(&args.zenoh)?;
    tracing::info!(
        "connecting to {} (waits until it is reachable)",
        if args.zenoh.connect.is_empty() {
            "the configured zenoh router".to_string()
        } else {
            args.zenoh.connect.join(", ")
        }
    );
    let session = open(config).await?;
    let id = args.id.unwrap_or_else(|| session.zid().to_string());
    // scripts and tests wait for this line
    println!("worker {id} ready with {threads} threads");
    tracing::info!("worker {id}: {threads} threads");
    let (stop_tx, stop) = tokio::sync::watch::channel(false);
    tokio::spawn(async move {
        crate::process::terminated().await;
        let _ = stop_tx.send(true);
    });
    let options = WorkerOptions {
        id: id.clone(),
        threads,
        drain: Duration::from_secs_f64(args.drain_s),
        case_nice: args.case_nice,
    };
    let stats = run_worker(session.clone(), options, stop).await?;
    tracing::info!(
        "worker {id} stopped: {} cases completed, {} handed back",
        stats.completed,
        stats.handed_back
    );
    let _ = session.close().await;
    Ok(())
}
