//! `dpcap-server`: the HTTP API over a SQLite file, the zenoh coordinator of the workers, and
//! (by default) embedded workers joining over the same zenoh API as remote ones.

use std::net::SocketAddr;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use anyhow::{Context, Result};
use clap::Parser;
use dpcap_worker::serve::{WorkerOptions, run_worker};
use dpcap_worker::zenoh_config::{ZenohArgs, open, router_config};

use crate::service::app::router;
use crate::service::coordinator::{Coordinator, JobsChanged};
use crate::service::metrics::Metrics;
use crate::service::state::AppState;
use crate::service::store::Store;

#[derive(Parser, Debug)]
#[command(
    name = "dpcap-server",
    version,
    about = "dpcap HTTP service and zenoh coordinator"
)]
struct Args {
    /// Address to listen on (loopback by default; port 0 picks a free one).
    #[arg(long, default_value = "127.0.0.1:8080")]
    listen: SocketAddr,
    /// SQLite database file (created with the migrations applied when missing).
    #[arg(long, default_value = "./dpcap.sqlite", global = true)]
    database: PathBuf,
    /// Embedded worker threads running cases inside this process, over zenoh like remote
    /// workers (default: one per core; 0 = a pure coordinator).
    #[arg(long)]
    workers: Option<usize>,
    /// zenoh: this server is a router, listening on tcp/127.0.0.1:7447 unless told otherwise.
    #[command(flatten)]
    zenoh: ZenohArgs,
    /// On SIGTERM, seconds the embedded workers' running cases may take to finish before they
    /// are handed back to the queue.
    #[arg(long, default_value_t = 30.0)]
    drain_s: f64,
    /// Lease of a case, s: a worker that neither renews it nor returns the result within it is
    /// taken to hang, and the case goes to another.
    #[arg(long, default_value_t = crate::service::coordinator::DEFAULT_LEASE_S)]
    lease_s: f64,
    /// Nice value of the embedded workers' case threads (0-19; Linux): above 0 simulations yield
    /// the cores to HTTP and the coordinator.
    #[arg(long, default_value_t = dpcap_worker::serve::EMBEDDED_CASE_NICE, value_parser = clap::value_parser!(i32).range(0..=19))]
    case_nice: i32,
    /// Stored time series of results whose jobs all ended more than this many days ago are
    /// dropped (hourly); they are computed again on demand while this model version runs.
    /// Default: kept.
    #[arg(long)]
    series_retention_days: Option<f64>,
    /// Bearer token required on every mutating call (POST, PUT, DELETE); also DPCAP_TOKEN.
    #[arg(long, env = "DPCAP_TOKEN", hide_env_values = true)]
    token: Option<String>,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(clap::Subcommand, Debug)]
enum Command {
    /// Copy the database into a new file, consistently, while a server runs on it (SQLite's
    /// online backup API), and check the copy.
    Backup {
        /// The new file (not overwritten if it exists).
        file: PathBuf,
    },
}

pub fn main() -> ExitCode {
    let args = Args::parse();
    match &args.command {
        Some(Command::Backup { file }) => {
            let (from, to) = (args.database.clone(), file.clone());
            dpcap_worker::process::run_service(backup(from, to))
        }
        None => dpcap_worker::process::run_service(serve(args)),
    }
}

async fn backup(database: PathBuf, file: PathBuf) -> Result<()> {
    let stats = crate::service::store::backup(&database, &file).await?;
    println!(
        "backed up {} to {}: {} pages, {} bytes in {:.2} s (quick_check ok)",
        database.display(),
        file.display(),
        stats.pages,
        stats.bytes,
        stats.seconds
    );
    Ok(())
}

async fn serve(args: Args) -> Result<()> {
    if args.token.as_deref().is_some_and(str::is_empty) {
        anyhow::bail!("--token must not be empty");
    }
    if !(args.lease_s.is_finite() && args.lease_s >= 1.0) {
        anyhow::bail!(
            "--lease-s must be a number of seconds >= 1, got {}",
            args.lease_s
        );
    }
    if !(args.drain_s.is_finite() && args.drain_s >= 0.0) {
        anyhow::bail!(
            "--drain-s must be a number of seconds >= 0, got {}",
            args.drain_s
        );
    }
    if let Some(days) = args.series_retention_days
        && !(days.is_finite() && days >= 0.0)
    {
        anyhow::bail!("--series-retention-days must be a number of days >= 0, got {days}");
    }
    let store = Store::open(&args.database)
        .await
        .with_context(|| format!("opening the database {}", args.database.display()))?;
    let session = open(router_config(&args.zenoh)?).await?;
    let changed = JobsChanged::new();
    let metrics = Metrics::new();
    let coordinator = Coordinator::start(
        store.clone(),
        session.clone(),
        args.lease_s,
        changed.clone(),
        metrics.clone(),
    )
    .await?;
    let listener = tokio::net::TcpListener::bind(args.listen)
        .await
        .with_context(|| format!("listening on {}", args.listen))?;
    let address = listener.local_addr()?;
    // the first line on stdout tells scripts and tests where the service is
    println!("listening on http://{address}");
    tracing::info!(
        "dpcap-server on http://{address}, database {}, zenoh id {}",
        args.database.display(),
        session.zid()
    );
    let threads = args
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let (stop, stopped) = tokio::sync::watch::channel(false);
    let embedded = (threads > 0).then(|| {
        let options = WorkerOptions {
            id: format!("embedded-{}-{}", std::process::id(), session.zid()),
            threads,
            drain: Duration::from_secs_f64(args.drain_s),
            case_nice: args.case_nice,
        };
        tracing::info!("{threads} embedded worker threads ({})", options.id);
        tokio::spawn(run_worker(session.clone(), options, stopped.clone()))
    });
    coordinator.announce().await;
    let rounds = crate::service::rounds::spawn(store.clone(), session.clone(), changed.clone());
    let retention = args
        .series_retention_days
        .map(|days| tokio::spawn(drop_old_series(store.clone(), days)));
    let app = router(AppState {
        store: store.clone(),
        shutdown: stopped,
        session: session.clone(),
        token: args.token.clone(),
        workers: coordinator.workers.clone(),
        changed,
        recompute: crate::service::series::recompute_slots(),
        metrics,
        statics: std::sync::Arc::new(crate::service::memo::Memo::new(64)),
        polars: std::sync::Arc::new(crate::service::memo::Memo::new(64)),
        snapshots: Default::default(),
    });
    axum::serve(listener, app)
        .with_graceful_shutdown(async move {
            dpcap_worker::process::terminated().await;
            // ends the open event streams (or the graceful shutdown would wait for them) and
            // tells the embedded workers to finish what they run
            let _ = stop.send(true);
        })
        .await?;
    if let Some(workers) = embedded {
        match workers.await {
            Ok(Ok(stats)) => tracing::info!(
                "embedded workers stopped: {} cases completed, {} handed back",
                stats.completed,
                stats.handed_back
            ),
            Ok(Err(e)) => tracing::error!("embedded workers: {e:#}"),
            Err(e) => tracing::error!("embedded workers: {e}"),
        }
    }
    coordinator.stop();
    rounds.abort();
    if let Some(task) = retention {
        task.abort();
    }
    let _ = session.close().await;
    store.close().await;
    tracing::info!("stopped");
    Ok(())
}

/// The retention of stored series: at start and every hour.
async fn drop_old_series(store: Store, days: f64) {
    loop {
        match store.drop_old_series(days).await {
            Ok(0) => {}
            Ok(n) => tracing::info!("series of {n} results older than {days} days dropped"),
            Err(e) => tracing::warn!("dropping old series: {e}"),
        }
        tokio::time::sleep(Duration::from_secs(3600)).await;
    }
}
